"""One compiled call per closed-form solve (private): kernel, wrapping, fk check, de-dup.

Calling the family kernel, :func:`._verify.finish` and :func:`._verify.keep_mask` from
one compiled function saves two dispatches and the allocations on the Python side, which
is most of the cost of solving a single pose.

numba's on-disk cache of this module is keyed by this file alone: it does not see a change
in the kernels it calls, so a change there must come with a change here (or a cleared
``__pycache__``). Last kernel change: the Stanford, PUMA and UR kernels share the wrist
centre and the shoulder-offset reach (``_closed_kernels.wrist_centre``, ``offset_reach``);
before that issue 16 (the UR kernel, fid 8, its theta6 at a wrist singularity; finish
retries a value put on a limit strictly inside; the elbow geometry gained a1 and eps2, so
the PUMA's g moved by two).
"""
from __future__ import annotations

import numpy as np

from armkit._accel import njit
from armkit.kinematics.ik import _closed_kernels as K
from armkit.kinematics.ik._ur_kernel import ur
from armkit.kinematics.ik._verify import finish, first_bad_transform, keep_mask

#: family id -> kernel, in the order ``closed.KERNEL_IDS`` uses
KERNELS = (K.planar2, K.elbow3, K.puma, K.stanford, K.scara, K.cylindrical3, K.spherical3,
           K.linear3, ur)


@njit
def solve(fid, Tb, g, qref, tol, sing, B, R4, limit_tol, PF, T, rotmode, tol_r,  # type: ignore
          dup_tol):
    """Check T, run family ``fid``'s kernel on Tb, then finish (and keep_mask for N = 1).

    R4 (4, n): the DH constants, the revolute flags (1.0/0.0), the lower and the upper
    limits. Returns (q, rp, rr, st, why, amount, bad, keep, bad_T) with bad_T the index of
    the first T that is not a rigid transform (then nothing else is computed), or -1."""
    N = Tb.shape[0]
    n = R4.shape[1]
    B0 = B
    badT = first_bad_transform(T, 1e-6)
    if badT >= 0:
        N = 0
        B0 = 0
    const = R4[0]
    rev = R4[1] > 0.5
    lo = R4[2]
    hi = R4[3]
    hold = qref + const
    cand = np.empty((N, B0, n))
    code = np.zeros((N, B0), dtype=np.int8)
    why = np.zeros(N, dtype=np.int8)
    amount = np.zeros(N)
    if N == 0:
        pass
    elif fid == 0:
        K.planar2(Tb, g, hold, tol, sing, cand, code, why, amount)
    elif fid == 1:
        K.elbow3(Tb, g, hold, tol, sing, cand, code, why, amount)
    elif fid == 2:
        K.puma(Tb, g, hold, tol, sing, cand, code, why, amount)
    elif fid == 3:
        K.stanford(Tb, g, hold, tol, sing, cand, code, why, amount)
    elif fid == 4:
        K.scara(Tb, g, hold, tol, sing, cand, code, why, amount)
    elif fid == 5:
        K.cylindrical3(Tb, g, hold, tol, sing, cand, code, why, amount)
    elif fid == 6:
        K.spherical3(Tb, g, hold, tol, sing, cand, code, why, amount)
    elif fid == 7:
        K.linear3(Tb, g, hold, tol, sing, cand, code, why, amount)
    else:
        ur(Tb, g, hold, tol, sing, cand, code, why, amount)
    q, rp, rr, st, bad = finish(cand, code, why, const, rev, lo, hi, qref, limit_tol, PF, T,
                                rotmode, tol, tol_r)
    keep = np.ones((N, B0), dtype=np.bool_)
    if N == 1:
        keep[0] = keep_mask(q[0], st[0], dup_tol)
    return q, rp, rr, st, why, amount, bad, keep, badT


@njit
def solve_one(fid, Tb, g, qref, tol, sing, B, R4, limit_tol, PF, T, rotmode, tol_r,  # type: ignore
              dup_tol):
    """solve() for one target, Tb and T (4, 4), packed for a cheap return (one array):
    F (B, n + 5) holds q, rp, rr, then the status, the limit mask and keep (exact small
    integers as floats); then why, amount and bad_T."""
    q, rp, rr, st, why, amount, bad, keep, badT = solve(fid, Tb.reshape((1, 4, 4)), g, qref,
                                                        tol, sing, B, R4, limit_tol, PF,
                                                        T.reshape((1, 4, 4)), rotmode,
                                                        tol_r, dup_tol)
    n = R4.shape[1]
    if badT >= 0:
        return np.empty((0, n + 5)), 0, 0.0, badT
    F = np.empty((B, n + 5))
    for b in range(B):
        for j in range(n):
            F[b, j] = q[0, b, j]
        F[b, n] = rp[0, b]
        F[b, n + 1] = rr[0, b]
        F[b, n + 2] = st[0, b]
        F[b, n + 3] = bad[0, b]
        F[b, n + 4] = 1.0 if keep[0, b] else 0.0
    return F, why[0], amount[0], badT

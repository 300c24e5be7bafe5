"""One compiled call per closed-form solve (private): kernel, wrapping, fk check, de-dup.

Calling the family kernel, :func:`._verify.finish` and :func:`._verify.keep_mask` from
one compiled function saves two dispatches and the allocations on the Python side, which
is most of the cost of solving a single pose.
"""
from __future__ import annotations

import numpy as np

from armkit._accel import njit
from armkit.kinematics.ik import _closed_kernels as K
from armkit.kinematics.ik._verify import finish, keep_mask

#: family id -> kernel, in the order ``closed.KERNEL_IDS`` uses
KERNELS = (K.planar2, K.elbow3, K.puma, K.stanford, K.scara, K.cylindrical3, K.spherical3,
           K.linear3)


@njit
def solve(fid, Tb, g, hold, tol, sing, B, const, rev, lo, hi, qref, limit_tol, PF, T,  # type: ignore
          rotmode, tol_r, dup_tol):
    """Run family ``fid``'s kernel on Tb, then finish (and keep_mask for N == 1)."""
    N = Tb.shape[0]
    n = const.shape[0]
    cand = np.empty((N, B, n))
    code = np.zeros((N, B), dtype=np.int8)
    why = np.zeros(N, dtype=np.int8)
    amount = np.zeros(N)
    if fid == 0:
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
    else:
        K.linear3(Tb, g, hold, tol, sing, cand, code, why, amount)
    q, rp, rr, st, bad = finish(cand, code, why, const, rev, lo, hi, qref, limit_tol, PF, T,
                                rotmode, tol, tol_r)
    keep = np.ones((N, B), dtype=np.bool_)
    if N == 1:
        keep[0] = keep_mask(q[0], st[0], dup_tol)
    return q, rp, rr, st, why, amount, bad, keep

"""Compiled fk + geometric Jacobian in one pass over the chain (private).

The one compiled implementation of the geometric Jacobian: :func:`armkit.kinematics.
jacobian.jacobian` calls it (and falls back to vectorised numpy without numba), and the
numeric IK solver iterates with it. ``P`` (10, n) is the robot's ``compiled.joint_table``
(a, cos alpha, sin alpha, d, theta, offset, prismatic flag, lower limit, upper limit,
revolute flag; only the first seven rows are read here), ``BT`` (2, 4, 4) its
``compiled.base_tool`` (see :mod:`armkit.model.compiled`). The one-call entry point
:func:`jac_one` takes the record's ``jac_packed`` vector instead (both of them and n and
the convention in one argument: numba's dispatch cost grows with the argument count), is
compiled eagerly for C-contiguous float64 arrays, and checks q's length and finiteness
inside, returning a status code as fk's kernels do.
"""
from __future__ import annotations

from collections.abc import Callable
from typing import Any

from armkit._accel import ENABLED, njit
from armkit.kinematics.dh_kernels import dh_row as _dh_row
from armkit.kinematics.dh_kernels import sincos as _sincos
from armkit.model.compiled import JAC_MOD, JAC_N, JAC_TABLE

# Status codes of jac_one (those of fk's kernels): 0 valid (J written), 1 q holds NaN or
# infinity, 2 q has the wrong number of joint values (J is then untouched).
OK, NONFINITE, BAD_LENGTH = 0, 1, 2


@njit(inline="always")   # (a call passes each array as ~9 scalars through the stack)
def _chain(q, P, BT, modified, J):  # type: ignore
    """The running pose (R, p) through the chain, base included (12 scalars, tool not
    applied); each joint's axis z and origin o left in J's columns (z in rows 3..5, o in
    rows 0..2) until the tool position is known."""
    n = q.shape[0]
    r00, r01, r02, p0 = BT[0, 0, 0], BT[0, 0, 1], BT[0, 0, 2], BT[0, 0, 3]
    r10, r11, r12, p1 = BT[0, 1, 0], BT[0, 1, 1], BT[0, 1, 2], BT[0, 1, 3]
    r20, r21, r22, p2 = BT[0, 2, 0], BT[0, 2, 1], BT[0, 2, 2], BT[0, 2, 3]
    for i in range(n):
        qi = q[i]
        if P[6, i] > 0.5:
            th = P[4, i]
            di = P[3, i] + qi + P[5, i]
        else:
            th = P[4, i] + qi + P[5, i]
            di = P[3, i]
        st, ct = _sincos(th)
        cai, sai, ai = P[1, i], P[2, i], P[0, i]
        if not modified:
            J[3, i], J[4, i], J[5, i] = r02, r12, r22
            J[0, i], J[1, i], J[2, i] = p0, p1, p2
        twist = sai != 0.0 or cai != 1.0
        # (R, p) <- (R, p) A_i by the fk kernels' one DH link step
        r00, r01, r02, p0 = _dh_row(r00, r01, r02, p0, st, ct, ai, cai, sai, di, twist,
                                    modified)
        r10, r11, r12, p1 = _dh_row(r10, r11, r12, p1, st, ct, ai, cai, sai, di, twist,
                                    modified)
        r20, r21, r22, p2 = _dh_row(r20, r21, r22, p2, st, ct, ai, cai, sai, di, twist,
                                    modified)
        if modified:
            J[3, i], J[4, i], J[5, i] = r02, r12, r22
            J[0, i], J[1, i], J[2, i] = p0, p1, p2
    return r00, r01, r02, p0, r10, r11, r12, p1, r20, r21, r22, p2


@njit(inline="always")
def _tool_point(r00, r01, r02, p0, r10, r11, r12, p1, r20, r21, r22, p2,
                BT):  # type: ignore
    """The tool point: p + R t (t the tool's translation)."""
    tx = p0 + r00 * BT[1, 0, 3] + r01 * BT[1, 1, 3] + r02 * BT[1, 2, 3]
    ty = p1 + r10 * BT[1, 0, 3] + r11 * BT[1, 1, 3] + r12 * BT[1, 2, 3]
    tz = p2 + r20 * BT[1, 0, 3] + r21 * BT[1, 1, 3] + r22 * BT[1, 2, 3]
    return tx, ty, tz


@njit(inline="always")
def _columns(P, J, n, tx, ty, tz):  # type: ignore
    """J's columns from the axes and origins _chain left there and the tool point."""
    for i in range(n):
        zx, zy, zz = J[3, i], J[4, i], J[5, i]
        if P[6, i] > 0.5:
            J[0, i], J[1, i], J[2, i] = zx, zy, zz
            J[3, i], J[4, i], J[5, i] = 0.0, 0.0, 0.0
        else:
            dx, dy, dz = tx - J[0, i], ty - J[1, i], tz - J[2, i]
            J[0, i] = zy * dz - zz * dy
            J[1, i] = zz * dx - zx * dz
            J[2, i] = zx * dy - zy * dx


@njit
def fk_jac(q, P, BT, modified, T, J):  # type: ignore
    """Tool pose T (4, 4) and geometric Jacobian J (6, n) in the base frame at q."""
    n = q.shape[0]
    r00, r01, r02, p0, r10, r11, r12, p1, r20, r21, r22, p2 = _chain(q, P, BT, modified, J)
    for c in range(3):
        T[0, c] = r00 * BT[1, 0, c] + r01 * BT[1, 1, c] + r02 * BT[1, 2, c]
        T[1, c] = r10 * BT[1, 0, c] + r11 * BT[1, 1, c] + r12 * BT[1, 2, c]
        T[2, c] = r20 * BT[1, 0, c] + r21 * BT[1, 1, c] + r22 * BT[1, 2, c]
    tx, ty, tz = _tool_point(r00, r01, r02, p0, r10, r11, r12, p1, r20, r21, r22, p2, BT)
    T[0, 3] = tx
    T[1, 3] = ty
    T[2, 3] = tz
    T[3, 0] = 0.0
    T[3, 1] = 0.0
    T[3, 2] = 0.0
    T[3, 3] = 1.0
    _columns(P, J, n, tx, ty, tz)


@njit
def jac_many(Q, P, BT, modified, T, J):  # type: ignore
    """fk_jac for each row of Q (N, n): T (N, 4, 4), J (N, 6, n)."""
    for k in range(Q.shape[0]):
        fk_jac(Q[k], P, BT, modified, T[k], J[k])


@njit(nogil=True)
def jac_rows(Q, P, BT, modified, T, J, k0, k1):  # type: ignore
    """fk_jac for rows k0..k1-1 of Q (a chunk of :func:`armkit._accel.run_rows`)."""
    for k in range(k0, k1):
        fk_jac(Q[k], P, BT, modified, T[k], J[k])


#: below 2 x PARALLEL_MIN rows a batch Jacobian runs on one thread; CHUNK rows per chunk
PARALLEL_MIN = 2048
CHUNK = 512


def _signature() -> list[Any]:
    """jac_one's one eager signature (q C-contiguous read-only, X, J) -> status: writable
    q converts to it at dispatch, so one compiled version serves both."""
    if not ENABLED:
        return []
    from numba import types as nt

    f8 = nt.float64
    return [nt.int64(nt.Array(f8, 1, "C", readonly=True), nt.Array(f8, 1, "C"),
                     nt.Array(f8, 2, "C"))]


def _eager(sigs: list[Any]) -> Callable[[Callable[..., Any]], Any]:
    """Compiled eagerly, without numba's reference-counted memory (NRT: jac_one
    allocates nothing), so that each array argument enters the direct entry as a bare
    pointer instead of a counted record (~0.03 us per array of a ~1 us call)."""
    return njit(sigs, nogil=False, _nrt=False) if sigs else njit(nogil=False)


@_eager(_signature())
def jac_one(q, X, J):  # type: ignore
    """J (6, n) in the base frame for one q, from the record's ``jac_packed`` X, after the
    fused length and finiteness checks; returns a status code (J untouched unless OK)."""
    n = int(X[JAC_N])
    if q.shape[0] != n or J.shape[0] != 6 or J.shape[1] != n or q.strides[0] != 8:
        return BAD_LENGTH            # (a strided q, which the direct entry lets through)
    for i in range(n):
        if q[i] - q[i] != 0.0:
            return NONFINITE
    P = X[JAC_TABLE:JAC_TABLE + 10 * n].reshape(10, n)
    BT = X[JAC_TABLE + 10 * n:JAC_TABLE + 10 * n + 32].reshape(2, 4, 4)
    R = _chain(q, P, BT, X[JAC_MOD] > 0.5, J)    # the tool point only: no T to allocate
    tx, ty, tz = _tool_point(R[0], R[1], R[2], R[3], R[4], R[5], R[6], R[7], R[8], R[9],
                             R[10], R[11], BT)
    _columns(P, J, n, tx, ty, tz)
    return OK

"""Compiled fk + geometric Jacobian in one pass over the chain (private).

The one compiled implementation of the geometric Jacobian: :func:`armkit.kinematics.
jacobian.jacobian` calls it (and falls back to vectorised numpy without numba), and the
numeric IK solver iterates with it. ``P`` (10, n) is the robot's ``compiled.joint_table``
(a, cos alpha, sin alpha, d, theta, offset, prismatic flag, lower limit, upper limit,
revolute flag; only the first seven rows are read here), ``BT`` (2, 4, 4) its
``compiled.base_tool`` (see :mod:`armkit.model.compiled`).
"""
from __future__ import annotations

import numpy as np

from armkit._accel import njit
from armkit.kinematics.dh_kernels import dh_row as _dh_row
from armkit.kinematics.dh_kernels import sincos as _sincos


@njit
def fk_jac(q, P, BT, modified, T, J):  # type: ignore
    """Tool pose T (4, 4) and geometric Jacobian J (6, n) in the base frame at q."""
    n = q.shape[0]
    R = np.empty((3, 3))
    p = np.empty(3)
    for i in range(3):
        for j in range(3):
            R[i, j] = BT[0, i, j]
        p[i] = BT[0, i, 3]
    z = np.empty((n, 3))
    o = np.empty((n, 3))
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
            for m in range(3):
                z[i, m] = R[m, 2]
                o[i, m] = p[m]
        twist = sai != 0.0 or cai != 1.0
        for r in range(3):  # (R, p) <- (R, p) A_i by the fk kernels' one DH link step
            R[r, 0], R[r, 1], R[r, 2], p[r] = _dh_row(R[r, 0], R[r, 1], R[r, 2], p[r], st, ct,
                                                      ai, cai, sai, di, twist, modified)
        if modified:
            for m in range(3):
                z[i, m] = R[m, 2]
                o[i, m] = p[m]
    for r in range(3):
        for c in range(3):
            T[r, c] = R[r, 0] * BT[1, 0, c] + R[r, 1] * BT[1, 1, c] + R[r, 2] * BT[1, 2, c]
        T[r, 3] = p[r] + R[r, 0] * BT[1, 0, 3] + R[r, 1] * BT[1, 1, 3] + R[r, 2] * BT[1, 2, 3]
    T[3, 0] = 0.0
    T[3, 1] = 0.0
    T[3, 2] = 0.0
    T[3, 3] = 1.0
    for i in range(n):
        zx, zy, zz = z[i, 0], z[i, 1], z[i, 2]
        if P[6, i] > 0.5:
            J[0, i], J[1, i], J[2, i] = zx, zy, zz
            J[3, i], J[4, i], J[5, i] = 0.0, 0.0, 0.0
        else:
            dx, dy, dz = T[0, 3] - o[i, 0], T[1, 3] - o[i, 1], T[2, 3] - o[i, 2]
            J[0, i] = zy * dz - zz * dy
            J[1, i] = zz * dx - zx * dz
            J[2, i] = zx * dy - zy * dx
            J[3, i], J[4, i], J[5, i] = zx, zy, zz


@njit
def jac_many(Q, P, BT, modified, T, J):  # type: ignore
    """fk_jac for each row of Q (N, n): T (N, 4, 4), J (N, 6, n)."""
    for k in range(Q.shape[0]):
        fk_jac(Q[k], P, BT, modified, T[k], J[k])


@njit
def jac_one(q, P, BT, modified, T, J):  # type: ignore
    """fk_jac for one q after a fused finiteness check; False (nothing written) if q is not
    finite."""
    for i in range(q.shape[0]):
        if q[i] - q[i] != 0.0:
            return False
    fk_jac(q, P, BT, modified, T, J)
    return True

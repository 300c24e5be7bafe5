"""Mass matrix (composite rigid bodies), L D L^T solve and forward dynamics for one state
(private, compiled).

``_crba``: M[j, i] = S_j . (I_i^c S_i) for j <= i in base-frame coordinates, S the joint
twists and I_i^c the spatial inertia of links i..n, plus G^2 Jm on the diagonal.
``_fd``: qdd = M^-1 (tau - h(q, qd)), h from Newton-Euler reusing CRBA's cos/sin.
"""
from __future__ import annotations

import numpy as np

from armkit.dynamics._jit import inner as _inner
from armkit.dynamics._rne_kernel import _rne


@_inner
def _crba(q, P, M, S):  # type: ignore[no-untyped-def]
    """Mass matrix for one q into M (n, n) (with G^2 Jm on the diagonal); S is (n, SC).
    Leaves cos/sin of the joint angles in S[:, 15:17] for :func:`_rne` (``pre=True``)."""
    n = q.shape[0]
    modified = P[0, 7] > 0.5
    R00, R01, R02 = 1.0, 0.0, 0.0
    R10, R11, R12 = 0.0, 1.0, 0.0
    R20, R21, R22 = 0.0, 0.0, 1.0
    o0, o1, o2 = 0.0, 0.0, 0.0
    fin = 0.0
    for i in range(n):
        qi = q[i]
        fin += qi * 0.0
        if P[i, 6] > 0.5:
            th = P[i, 4]
            di = P[i, 3] + qi + P[i, 5]
        else:
            th = P[i, 4] + qi + P[i, 5]
            di = P[i, 3]
        ct = np.cos(th)
        st = np.sin(th)
        S[i, 15] = ct
        S[i, 16] = st
        ca = P[i, 1]
        sa = P[i, 2]
        a = P[i, 0]
        if not modified:
            # joint axis: z of frame i-1 through its origin
            z0, z1, z2 = R02, R12, R22
            x0, x1, x2 = o0, o1, o2
            # R <- R Rz(theta) Rx(alpha), column by column; o <- o + a x_new + d z_old
            u0 = ct * R00 + st * R01
            u1 = ct * R10 + st * R11
            u2 = ct * R20 + st * R21
            v0 = ct * R01 - st * R00
            v1 = ct * R11 - st * R10
            v2 = ct * R21 - st * R20
            o0 += a * u0 + di * R02
            o1 += a * u1 + di * R12
            o2 += a * u2 + di * R22
            R00, R10, R20 = u0, u1, u2
            R01, R11, R21, R02, R12, R22 = (ca * v0 + sa * R02, ca * v1 + sa * R12,
                                            ca * v2 + sa * R22, ca * R02 - sa * v0,
                                            ca * R12 - sa * v1, ca * R22 - sa * v2)
        else:
            # R <- R Rx(alpha) Rz(theta); o <- o + a x_old + d z_new
            v0 = ca * R01 + sa * R02
            v1 = ca * R11 + sa * R12
            v2 = ca * R21 + sa * R22
            w0_ = ca * R02 - sa * R01
            w1_ = ca * R12 - sa * R11
            w2_ = ca * R22 - sa * R21
            o0 += a * R00 + di * w0_
            o1 += a * R10 + di * w1_
            o2 += a * R20 + di * w2_
            R00, R10, R20, R01, R11, R21 = (ct * R00 + st * v0, ct * R10 + st * v1,
                                            ct * R20 + st * v2, ct * v0 - st * R00,
                                            ct * v1 - st * R10, ct * v2 - st * R20)
            R02, R12, R22 = w0_, w1_, w2_
        if modified:
            z0, z1, z2 = R02, R12, R22
            x0, x1, x2 = o0, o1, o2
        if P[i, 6] > 0.5:
            S[i, 0] = 0.0
            S[i, 1] = 0.0
            S[i, 2] = 0.0
            S[i, 3] = z0
            S[i, 4] = z1
            S[i, 5] = z2
        else:
            S[i, 0] = z0
            S[i, 1] = z1
            S[i, 2] = z2
            S[i, 3] = x1 * z2 - x2 * z1
            S[i, 4] = x2 * z0 - x0 * z2
            S[i, 5] = x0 * z1 - x1 * z0
        m = P[i, 8]
        r0 = P[i, 9]
        r1 = P[i, 10]
        r2 = P[i, 11]
        c0 = o0 + R00 * r0 + R01 * r1 + R02 * r2
        c1 = o1 + R10 * r0 + R11 * r1 + R12 * r2
        c2 = o2 + R20 * r0 + R21 * r1 + R22 * r2
        ixx = P[i, 12]
        iyy = P[i, 13]
        izz = P[i, 14]
        ixy = P[i, 15]
        ixz = P[i, 16]
        iyz = P[i, 17]
        # T = R I, then R I R^T (upper triangle) + m (|c|^2 1 - c c^T)
        if ixy == 0.0 and ixz == 0.0 and iyz == 0.0:  # principal axes: the common case
            T00, T01, T02 = R00 * ixx, R01 * iyy, R02 * izz
            T10, T11, T12 = R10 * ixx, R11 * iyy, R12 * izz
            T20, T21, T22 = R20 * ixx, R21 * iyy, R22 * izz
        else:
            T00 = R00 * ixx + R01 * ixy + R02 * ixz
            T01 = R00 * ixy + R01 * iyy + R02 * iyz
            T02 = R00 * ixz + R01 * iyz + R02 * izz
            T10 = R10 * ixx + R11 * ixy + R12 * ixz
            T11 = R10 * ixy + R11 * iyy + R12 * iyz
            T12 = R10 * ixz + R11 * iyz + R12 * izz
            T20 = R20 * ixx + R21 * ixy + R22 * ixz
            T21 = R20 * ixy + R21 * iyy + R22 * iyz
            T22 = R20 * ixz + R21 * iyz + R22 * izz
        mc0 = m * c0
        mc1 = m * c1
        mc2 = m * c2
        S[i, 6] = mc0
        S[i, 7] = mc1
        S[i, 8] = mc2
        S[i, 9] = T00 * R00 + T01 * R01 + T02 * R02 + mc1 * c1 + mc2 * c2
        S[i, 10] = T10 * R10 + T11 * R11 + T12 * R12 + mc0 * c0 + mc2 * c2
        S[i, 11] = T20 * R20 + T21 * R21 + T22 * R22 + mc0 * c0 + mc1 * c1
        S[i, 12] = T00 * R10 + T01 * R11 + T02 * R12 - mc0 * c1
        S[i, 13] = T00 * R20 + T01 * R21 + T02 * R22 - mc0 * c2
        S[i, 14] = T10 * R20 + T11 * R21 + T12 * R22 - mc1 * c2
    # composite bodies from the tip inward
    Mt = 0.0
    H0 = 0.0
    H1 = 0.0
    H2 = 0.0
    Jxx = 0.0
    Jyy = 0.0
    Jzz = 0.0
    Jxy = 0.0
    Jxz = 0.0
    Jyz = 0.0
    for i in range(n - 1, -1, -1):
        Mt += P[i, 8]
        H0 += S[i, 6]
        H1 += S[i, 7]
        H2 += S[i, 8]
        Jxx += S[i, 9]
        Jyy += S[i, 10]
        Jzz += S[i, 11]
        Jxy += S[i, 12]
        Jxz += S[i, 13]
        Jyz += S[i, 14]
        w0 = S[i, 0]
        w1 = S[i, 1]
        w2 = S[i, 2]
        v0 = S[i, 3]
        v1 = S[i, 4]
        v2 = S[i, 5]
        # L = J w + H x v ; f = Mt v + w x H
        L0 = Jxx * w0 + Jxy * w1 + Jxz * w2 + H1 * v2 - H2 * v1
        L1 = Jxy * w0 + Jyy * w1 + Jyz * w2 + H2 * v0 - H0 * v2
        L2 = Jxz * w0 + Jyz * w1 + Jzz * w2 + H0 * v1 - H1 * v0
        F0 = Mt * v0 + w1 * H2 - w2 * H1
        F1 = Mt * v1 + w2 * H0 - w0 * H2
        F2 = Mt * v2 + w0 * H1 - w1 * H0
        for j in range(i + 1):
            x = (S[j, 0] * L0 + S[j, 1] * L1 + S[j, 2] * L2
                 + S[j, 3] * F0 + S[j, 4] * F1 + S[j, 5] * F2)
            M[j, i] = x
            M[i, j] = x
        M[i, i] += P[i, 18]
    return fin == 0.0


@_inner
def _chol_solve(M, b, x, d):  # type: ignore[no-untyped-def]
    """Solve M x = b for symmetric positive definite M by L D L^T (no square roots): the
    lower triangle of M is overwritten by L D, d (n,) receives 1 / D. Returns False if M is
    not positive definite."""
    n = M.shape[0]
    for j in range(n):
        s = M[j, j]
        for k in range(j):
            s -= M[j, k] * M[j, k] * d[k]
        if not s > 0.0:
            return False
        d[j] = 1.0 / s
        for i in range(j + 1, n):
            s = M[i, j]
            for k in range(j):
                s -= M[i, k] * M[j, k] * d[k]
            M[i, j] = s
    for i in range(n):
        s = b[i]
        for k in range(i):
            s -= M[i, k] * d[k] * x[k]
        x[i] = s
    for i in range(n):
        x[i] *= d[i]
    for i in range(n - 1, -1, -1):
        s = x[i]
        for k in range(i + 1, n):
            s -= M[k, i] * d[i] * x[k]
        x[i] = s
    return True


@_inner
def _fd(q, qd, tau, P, g, out, S, M, h):  # type: ignore[no-untyped-def]
    """Joint accelerations for one state into out; returns 0 ok, 1 not finite, 2 not SPD."""
    n = q.shape[0]
    ok2 = _crba(q, P, M, S)
    ok = _rne(q, qd, qd, P, g, True, h, S, False, True)
    fin = 0.0
    for i in range(n):
        fin += tau[i] * 0.0
        h[i] = tau[i] - h[i]
    if not (ok and ok2 and fin == 0.0):
        return 1
    if not _chol_solve(M, h, out, S[:, 0]):
        return 2
    return 0

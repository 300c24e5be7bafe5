"""Compiled rigid-body dynamics kernels (private): Newton-Euler, composite rigid bodies,
forward dynamics, RK4 integration; one state and batches.

All kernels live in this one file on purpose: numba's on-disk cache checks only the source
file of the function it compiled, so a kernel that inlined helpers from another file would
keep running their old code after an edit there.

* ``_rne``: recursive Newton-Euler in link frames (Luh-Walker-Paul for standard DH as in
  Corke's ``rne_dh``; Craig's outward/inward iterations for modified DH), plus motor
  inertia G^2 Jm qdd, viscous G^2 B qd and Coulomb |G| Tc(sign qd) when ``fric``. Gravity
  enters as an upward acceleration of the base.
* ``_crba``: the joint-space mass matrix from composite rigid bodies in base-frame
  coordinates, M[j, i] = S_j . (I_i^c S_i) for j <= i (S the joint twists, I_i^c the
  spatial inertia of links i..n), plus G^2 Jm on the diagonal.
* ``_fd``: qdd = M^-1 (tau - h(q, qd)) by L D L^T, h from Newton-Euler reusing CRBA's
  cos/sin; ``rk4_const``: a whole fixed-step RK4 run under a constant torque.

``P`` is the (n + 1, NCOL) parameter array of :mod:`armkit.dynamics._params` (gravity in its
last row). Entry points have explicit signatures (C-contiguous float64 arrays), so anything
else is refused at dispatch and the public wrappers take their checking path. Inputs are
checked inside (lengths, finiteness): a bad call raises ShapeError or NonFiniteError with a
short message, which the wrappers replace by a full one. Sine and cosine come from
:func:`armkit.kinematics.dh_kernels.sincos` (armkit's one compiled sincos).

The one-state entries (``rne_one``, ``grav_one``, ``mass_one``, ``fd_one``), which the
public calls enter directly (:func:`armkit._accel.direct`), are compiled without numba's
reference-counted memory (each array then enters as a bare pointer), take their scratch
from their own stack frame, and inline the chain walk (``_rne_w``, ``_grav_w``,
``_crba_w``: the batch kernels inline the same twins, so a single state and a batch row
give the same numbers); a chain too long for the stack scratch returns ``TOO_LONG`` and
the caller runs the heap twin (``rne_heap``, ...).
"""
from __future__ import annotations

from typing import Any

import numpy as np

from armkit._accel import ENABLED, njit
from armkit.errors import NonFiniteError, ShapeError
from armkit.kinematics.dh_kernels import dh_row as _dh_row
from armkit.kinematics.dh_kernels import sincos as _sincos

_V = "float64[::1]"
_M = "float64[:, ::1]"
#: FMA contraction and reassociation only: no "nnan"/"ninf", the finiteness checks must stay
_FM = {"contract", "reassoc", "nsz", "arcp"}
_inner = njit(fastmath=_FM, error_model="numpy")
#: inlined into its caller at numba's IR level: a call passes each array as ~9 scalars
#: through the stack (~0.035 us of a ~0.3 us mass matrix)
_walk = njit(fastmath=_FM, error_model="numpy", inline="always")


def _inlined(kernel: Any) -> Any:
    """An inlined twin of an ``_inner`` kernel (same code), for the one-state and batch
    entries of the public calls; the others (heap twins, forward dynamics, friction,
    Coriolis) call the kernel, which keeps the compile time down."""
    return _walk(getattr(kernel, "py_func", kernel))
SC = 17  # scratch columns per link for _crba (and _fd)
NS = 9  # scratch columns per link for _rne: ct, st, d, F (3), N (3)


def _entry(sig: str, parallel: bool = False) -> Any:
    """Decorator for a compiled entry point with signature ``sig``."""
    return njit(sig, fastmath=_FM, error_model="numpy", parallel=parallel)


@_inner
def _grav(q, P, g, out, S):  # type: ignore[no-untyped-def]
    """Gravity torques for one state into out (n,): :func:`_rne` with qd = qdd = 0 and no
    friction, the terms that vanish left out (every one is an exact zero there, so the
    torques are the same numbers); False if q is not finite."""
    n = q.shape[0]
    modified = P[0, 7] > 0.5
    a0 = -g[0]
    a1 = -g[1]
    a2 = -g[2]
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
        st, ct = _sincos(th)
        ca = P[i, 1]
        sa = P[i, 2]
        S[i, 0] = ct
        S[i, 1] = st
        S[i, 2] = di
        if not modified:
            u0 = ct * a0 + st * a1
            u1 = -st * a0 + ct * a1
            b0, b1, b2 = u0, ca * u1 + sa * a2, -sa * u1 + ca * a2
        else:
            y1 = ca * a1 + sa * a2
            b2 = -sa * a1 + ca * a2
            b0 = ct * a0 + st * y1
            b1 = -st * a0 + ct * y1
        a0, a1, a2 = b0, b1, b2
        m = P[i, 8]
        S[i, 3] = m * a0
        S[i, 4] = m * a1
        S[i, 5] = m * a2
        S[i, 6] = 0.0
        S[i, 7] = 0.0
        S[i, 8] = 0.0
    _inward(q, q, P, False, out, S, False, n, modified)
    return fin == 0.0


@_inner
def _rne(q, qd, qdd, P, g, fric, out, S, acc=True, pre=False):  # type: ignore[no-untyped-def]
    """Joint torques for one state into out (n,); returns False if any input is not finite.

    ``acc=False`` takes qdd as zero (it is not read); ``pre=True`` reads cos/sin of the
    joint angles from S[:, 15:17] (left there by :func:`_crba`) instead of computing them."""
    n = q.shape[0]
    modified = P[0, 7] > 0.5
    w0 = 0.0
    w1 = 0.0
    w2 = 0.0
    e0 = 0.0
    e1 = 0.0
    e2 = 0.0
    a0 = -g[0]
    a1 = -g[1]
    a2 = -g[2]
    fin = 0.0
    for i in range(n):
        qi = q[i]
        vi = qd[i]
        ai = qdd[i] if acc else 0.0
        fin += qi * 0.0 + vi * 0.0 + ai * 0.0
        prism = P[i, 6] > 0.5
        if prism:
            th = P[i, 4]
            di = P[i, 3] + qi + P[i, 5]
        else:
            th = P[i, 4] + qi + P[i, 5]
            di = P[i, 3]
        if pre:
            ct = S[i, 15]
            st = S[i, 16]
        else:
            st, ct = _sincos(th)
        ca = P[i, 1]
        sa = P[i, 2]
        a = P[i, 0]
        S[i, 0] = ct
        S[i, 1] = st
        S[i, 2] = di
        if not modified:
            # p* = origin i in frame i
            p0 = a
            p1 = di * sa
            p2 = di * ca
            if prism:
                x0, x1, x2 = w0, w1, w2
                y0, y1, y2 = e0, e1, e2
            else:
                x0, x1, x2 = w0, w1, w2 + vi
                y0, y1, y2 = e0 + w1 * vi, e1 - w0 * vi, e2 + ai
            # R^T x (R = Rz(th) Rx(alpha))
            u0 = ct * x0 + st * x1
            u1 = -st * x0 + ct * x1
            nw0, nw1, nw2 = u0, ca * u1 + sa * x2, -sa * u1 + ca * x2
            u0 = ct * y0 + st * y1
            u1 = -st * y0 + ct * y1
            ne0, ne1, ne2 = u0, ca * u1 + sa * y2, -sa * u1 + ca * y2
            if prism:
                z0, z1, z2 = a0, a1, a2 + ai
            else:
                z0, z1, z2 = a0, a1, a2
            u0 = ct * z0 + st * z1
            u1 = -st * z0 + ct * z1
            b0, b1, b2 = u0, ca * u1 + sa * z2, -sa * u1 + ca * z2
            # + wd x p* + w x (w x p*)
            c0 = nw1 * p2 - nw2 * p1
            c1 = nw2 * p0 - nw0 * p2
            c2 = nw0 * p1 - nw1 * p0
            b0 += ne1 * p2 - ne2 * p1 + nw1 * c2 - nw2 * c1
            b1 += ne2 * p0 - ne0 * p2 + nw2 * c0 - nw0 * c2
            b2 += ne0 * p1 - ne1 * p0 + nw0 * c1 - nw1 * c0
            if prism:
                # + 2 w x (R^T z qd), R^T z = (0, sa, ca)
                k1 = sa * vi
                k2 = ca * vi
                b0 += 2.0 * (nw1 * k2 - nw2 * k1)
                b1 += 2.0 * (-nw0 * k2)
                b2 += 2.0 * (nw0 * k1)
        else:
            # P = origin i in frame i-1; everything before the rotation is in frame i-1
            p0 = a
            p1 = -sa * di
            p2 = ca * di
            c0 = w1 * p2 - w2 * p1
            c1 = w2 * p0 - w0 * p2
            c2 = w0 * p1 - w1 * p0
            z0 = e1 * p2 - e2 * p1 + w1 * c2 - w2 * c1 + a0
            z1 = e2 * p0 - e0 * p2 + w2 * c0 - w0 * c2 + a1
            z2 = e0 * p1 - e1 * p0 + w0 * c1 - w1 * c0 + a2
            # R^T x (R = Rx(alpha) Rz(th))
            y1 = ca * w1 + sa * w2
            nw2 = -sa * w1 + ca * w2
            nw0 = ct * w0 + st * y1
            nw1 = -st * w0 + ct * y1
            y1 = ca * e1 + sa * e2
            ne2 = -sa * e1 + ca * e2
            ne0 = ct * e0 + st * y1
            ne1 = -st * e0 + ct * y1
            y1 = ca * z1 + sa * z2
            b2 = -sa * z1 + ca * z2
            b0 = ct * z0 + st * y1
            b1 = -st * z0 + ct * y1
            if prism:
                b0 += 2.0 * nw1 * vi
                b1 -= 2.0 * nw0 * vi
                b2 += ai
            else:
                ne0 += nw1 * vi
                ne1 -= nw0 * vi
                ne2 += ai
                nw2 += vi
        w0, w1, w2 = nw0, nw1, nw2
        e0, e1, e2 = ne0, ne1, ne2
        a0, a1, a2 = b0, b1, b2
        # centre-of-mass acceleration, force and moment
        m = P[i, 8]
        r0 = P[i, 9]
        r1 = P[i, 10]
        r2 = P[i, 11]
        c0 = w1 * r2 - w2 * r1
        c1 = w2 * r0 - w0 * r2
        c2 = w0 * r1 - w1 * r0
        v0 = e1 * r2 - e2 * r1 + w1 * c2 - w2 * c1 + a0
        v1 = e2 * r0 - e0 * r2 + w2 * c0 - w0 * c2 + a1
        v2 = e0 * r1 - e1 * r0 + w0 * c1 - w1 * c0 + a2
        S[i, 3] = m * v0
        S[i, 4] = m * v1
        S[i, 5] = m * v2
        ixx = P[i, 12]
        iyy = P[i, 13]
        izz = P[i, 14]
        ixy = P[i, 15]
        ixz = P[i, 16]
        iyz = P[i, 17]
        if ixy == 0.0 and ixz == 0.0 and iyz == 0.0:
            h0 = ixx * w0
            h1 = iyy * w1
            h2 = izz * w2
            S[i, 6] = ixx * e0 + w1 * h2 - w2 * h1
            S[i, 7] = iyy * e1 + w2 * h0 - w0 * h2
            S[i, 8] = izz * e2 + w0 * h1 - w1 * h0
        else:
            h0 = ixx * w0 + ixy * w1 + ixz * w2
            h1 = ixy * w0 + iyy * w1 + iyz * w2
            h2 = ixz * w0 + iyz * w1 + izz * w2
            S[i, 6] = ixx * e0 + ixy * e1 + ixz * e2 + w1 * h2 - w2 * h1
            S[i, 7] = ixy * e0 + iyy * e1 + iyz * e2 + w2 * h0 - w0 * h2
            S[i, 8] = ixz * e0 + iyz * e1 + izz * e2 + w0 * h1 - w1 * h0
    _inward(qd, qdd, P, fric, out, S, acc, n, modified)
    return fin == 0.0


@_walk
def _inward(qd, qdd, P, fric, out, S, acc, n, modified):  # type: ignore[no-untyped-def]
    """The inward recursion of :func:`_rne` (and :func:`_grav`): link forces and moments
    from S[:, 3:9] (and the cos/sin, d of S[:, 0:3]) into the joint torques out."""
    # inward recursion: f, m of link i+1 on link i, in frame i+1
    f0 = 0.0
    f1 = 0.0
    f2 = 0.0
    m0 = 0.0
    m1 = 0.0
    m2 = 0.0
    for i in range(n - 1, -1, -1):
        if i < n - 1:
            # R_{i+1} applied to f and m
            ct = S[i + 1, 0]
            st = S[i + 1, 1]
            ca = P[i + 1, 1]
            sa = P[i + 1, 2]
            if not modified:
                y1 = ca * f1 - sa * f2
                g2 = sa * f1 + ca * f2
                g0 = ct * f0 - st * y1
                g1 = st * f0 + ct * y1
                y1 = ca * m1 - sa * m2
                k2 = sa * m1 + ca * m2
                k0 = ct * m0 - st * y1
                k1 = st * m0 + ct * y1
            else:
                x0 = ct * f0 - st * f1
                y1 = st * f0 + ct * f1
                g0 = x0
                g1 = ca * y1 - sa * f2
                g2 = sa * y1 + ca * f2
                x0 = ct * m0 - st * m1
                y1 = st * m0 + ct * m1
                k0 = x0
                k1 = ca * y1 - sa * m2
                k2 = sa * y1 + ca * m2
        else:
            g0 = 0.0
            g1 = 0.0
            g2 = 0.0
            k0 = 0.0
            k1 = 0.0
            k2 = 0.0
        F0 = S[i, 3]
        F1 = S[i, 4]
        F2 = S[i, 5]
        r0 = P[i, 9]
        r1 = P[i, 10]
        r2 = P[i, 11]
        if not modified:
            sa = P[i, 2]
            ca = P[i, 1]
            di = S[i, 2]
            p0 = P[i, 0]
            p1 = di * sa
            p2 = di * ca
            s0 = p0 + r0
            s1 = p1 + r1
            s2 = p2 + r2
            m0 = k0 + p1 * g2 - p2 * g1 + s1 * F2 - s2 * F1 + S[i, 6]
            m1 = k1 + p2 * g0 - p0 * g2 + s2 * F0 - s0 * F2 + S[i, 7]
            m2 = k2 + p0 * g1 - p1 * g0 + s0 * F1 - s1 * F0 + S[i, 8]
            f0 = g0 + F0
            f1 = g1 + F1
            f2 = g2 + F2
            if P[i, 6] > 0.5:
                t = f1 * sa + f2 * ca
            else:
                t = m1 * sa + m2 * ca
        else:
            if i < n - 1:
                dn = S[i + 1, 2]
                p0 = P[i + 1, 0]
                p1 = -P[i + 1, 2] * dn
                p2 = P[i + 1, 1] * dn
            else:
                p0 = 0.0
                p1 = 0.0
                p2 = 0.0
            m0 = k0 + p1 * g2 - p2 * g1 + r1 * F2 - r2 * F1 + S[i, 6]
            m1 = k1 + p2 * g0 - p0 * g2 + r2 * F0 - r0 * F2 + S[i, 7]
            m2 = k2 + p0 * g1 - p1 * g0 + r0 * F1 - r1 * F0 + S[i, 8]
            f0 = g0 + F0
            f1 = g1 + F1
            f2 = g2 + F2
            if P[i, 6] > 0.5:
                t = f2
            else:
                t = m2
        if fric:
            vi = qd[i]
            if acc:
                t += P[i, 18] * qdd[i]
            t += P[i, 19] * vi
            if vi > 0.0:
                t += P[i, 20]
            elif vi < 0.0:
                t += P[i, 21]
        out[i] = t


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
        st, ct = _sincos(th)
        S[i, 15] = ct
        S[i, 16] = st
        ca = P[i, 1]
        sa = P[i, 2]
        a = P[i, 0]
        if not modified:
            # joint axis: z of frame i-1 through its origin
            z0, z1, z2 = R02, R12, R22
            x0, x1, x2 = o0, o1, o2
        # (R, o) <- (R, o) A_i, row by row: the fk kernels' one DH link step
        twist = sa != 0.0 or ca != 1.0
        R00, R01, R02, o0 = _dh_row(R00, R01, R02, o0, st, ct, a, ca, sa, di, twist, modified)
        R10, R11, R12, o1 = _dh_row(R10, R11, R12, o1, st, ct, a, ca, sa, di, twist, modified)
        R20, R21, R22, o2 = _dh_row(R20, R21, R22, o2, st, ct, a, ca, sa, di, twist, modified)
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


_grav_w = _inlined(_grav)
_rne_w = _inlined(_rne)
_crba_w = _inlined(_crba)


# ----------------------------------------------------------------------------- one state
#: float64 scratch values a one-state kernel takes from its own stack frame (a heap
#: allocation costs ~0.04 us of a ~1 us call): 16 links of the widest scratch
STACK = 16 * SC

if ENABLED:
    from numba import types as _nt
    from numba.core import cgutils as _cgutils
    from numba.extending import intrinsic as _intrinsic
    from numba.np.arrayobj import populate_array as _populate_array

    _A2 = _nt.Array(_nt.float64, 2, "C")

    @_intrinsic
    def _stack_2d(typingctx, n, cols):  # type: ignore[no-untyped-def]
        """An (n, cols) C-contiguous float64 array over STACK values of the calling
        compiled function's own frame (n cols <= STACK; no reference count: it needs no
        NRT, and lives as long as that call)."""
        def impl(context, builder, signature, args):  # type: ignore[no-untyped-def]
            rows, width = args
            ptr = _cgutils.alloca_once(builder, context.get_value_type(_nt.float64),
                                       size=STACK)
            ary = context.make_array(_A2)(context, builder)
            item = context.get_constant(_nt.intp, 8)
            _populate_array(ary, data=ptr, shape=_cgutils.pack_array(builder, [rows, width]),
                            strides=_cgutils.pack_array(builder,
                                                        [builder.mul(width, item), item]),
                            itemsize=item, meminfo=None)
            return ary._getvalue()
        return _A2(_nt.intp, _nt.intp), impl
else:
    def _stack_2d(n: int, cols: int) -> np.ndarray:  # type: ignore[misc]
        return np.empty((n, cols))


def _one(sig: str) -> Any:
    """Decorator for a one-state entry point: compiled without numba's reference-counted
    memory (NRT), so that each array argument enters as a bare pointer (the entry wraps
    each one in a counted record otherwise: ~0.03 us per array of a ~1 us call). Such a
    kernel allocates nothing: its scratch is on its stack (:func:`_stack_2d`), and a
    robot too long for that returns status TOO_LONG for the caller to use the heap twin."""
    return njit(sig, fastmath=_FM, error_model="numpy", _nrt=False)


#: status of the one-state kernels: done, or too many links for the stack scratch (the
#: ``*_heap`` twin then serves the call); bad input raises
DONE, TOO_LONG = 0, 1

# P is (n + 1, NCOL): the link rows, then gravity (base frame) in row n, columns 0..2.
# Single-state kernels write into an output array the caller allocates: returning a
# freshly allocated array from a compiled function costs more than np.empty in Python.
# The checks of the input (lengths, strides: a direct entry lets a strided array in;
# finiteness) are the same in each entry and its heap twin.
@_one(f"int64({_V}, {_V}, {_V}, {_M}, {_V})")
def rne_one(q, qd, qdd, P, out):  # type: ignore[no-untyped-def]
    n = P.shape[0] - 1
    if q.shape[0] != n or qd.shape[0] != n or qdd.shape[0] != n or out.shape[0] != n:
        raise ShapeError("q, qd, qdd: wrong length")
    if q.strides[0] != 8 or qd.strides[0] != 8 or qdd.strides[0] != 8:
        raise TypeError("q, qd, qdd: not contiguous")
    if n * NS > STACK:
        return TOO_LONG
    if not _rne_w(q, qd, qdd, P, P[n, :3], True, out, _stack_2d(n, NS)):
        raise NonFiniteError("q, qd, qdd: not finite")
    return DONE


@_entry(f"void({_V}, {_V}, {_V}, {_M}, {_V})")
def rne_heap(q, qd, qdd, P, out):  # type: ignore[no-untyped-def]
    n = P.shape[0] - 1
    if q.shape[0] != n or qd.shape[0] != n or qdd.shape[0] != n or out.shape[0] != n:
        raise ShapeError("q, qd, qdd: wrong length")
    if q.strides[0] != 8 or qd.strides[0] != 8 or qdd.strides[0] != 8:
        raise TypeError("q, qd, qdd: not contiguous")
    if not _rne(q, qd, qdd, P, P[n, :3], True, out, np.empty((n, NS))):
        raise NonFiniteError("q, qd, qdd: not finite")


@_one(f"int64({_V}, {_M}, {_V})")
def grav_one(q, P, out):  # type: ignore[no-untyped-def]
    n = P.shape[0] - 1
    if q.shape[0] != n or out.shape[0] != n:
        raise ShapeError("q: wrong length")
    if q.strides[0] != 8:
        raise TypeError("q: not contiguous")
    if n * NS > STACK:
        return TOO_LONG
    if not _grav_w(q, P, P[n, :3], out, _stack_2d(n, NS)):
        raise NonFiniteError("q: not finite")
    return DONE


@_entry(f"void({_V}, {_M}, {_V})")
def grav_heap(q, P, out):  # type: ignore[no-untyped-def]
    n = P.shape[0] - 1
    if q.shape[0] != n or out.shape[0] != n:
        raise ShapeError("q: wrong length")
    if q.strides[0] != 8:
        raise TypeError("q: not contiguous")
    if not _grav(q, P, P[n, :3], out, np.empty((n, NS))):
        raise NonFiniteError("q: not finite")


@_one(f"int64({_V}, {_M}, {_M})")
def mass_one(q, P, M):  # type: ignore[no-untyped-def]
    n = P.shape[0] - 1
    if q.shape[0] != n or M.shape[0] != n or M.shape[1] != n:
        raise ShapeError("q: wrong length")
    if q.strides[0] != 8:
        raise TypeError("q: not contiguous")
    if n * SC > STACK:
        return TOO_LONG
    if not _crba_w(q, P, M, _stack_2d(n, SC)):
        raise NonFiniteError("q: not finite")
    return DONE


@_entry(f"void({_V}, {_M}, {_M})")
def mass_heap(q, P, M):  # type: ignore[no-untyped-def]
    n = P.shape[0] - 1
    if q.shape[0] != n or M.shape[0] != n or M.shape[1] != n:
        raise ShapeError("q: wrong length")
    if q.strides[0] != 8:
        raise TypeError("q: not contiguous")
    if not _crba(q, P, M, np.empty((n, SC))):
        raise NonFiniteError("q: not finite")


@_one(f"int64({_V}, {_V}, {_V}, {_M}, {_V})")
def fd_one(q, qd, tau, P, out):  # type: ignore[no-untyped-def]
    n = P.shape[0] - 1
    if q.shape[0] != n or qd.shape[0] != n or tau.shape[0] != n or out.shape[0] != n:
        raise ShapeError("q, qd, tau: wrong length")
    if q.strides[0] != 8 or qd.strides[0] != 8 or tau.strides[0] != 8:
        raise TypeError("q, qd, tau: not contiguous")
    if n * SC > STACK or n * (n + 1) > STACK:
        return TOO_LONG
    Mh = _stack_2d(n + 1, n)     # M in rows 0..n-1, h in row n
    st = _fd(q, qd, tau, P, P[n, :3], out, _stack_2d(n, SC), Mh[:n], Mh[n])
    if st == 1:
        raise NonFiniteError("q, qd, tau: not finite")
    if st == 2:
        raise ValueError("mass matrix is not positive definite")
    return DONE


@_entry(f"void({_V}, {_V}, {_V}, {_M}, {_V})")
def fd_heap(q, qd, tau, P, out):  # type: ignore[no-untyped-def]
    n = P.shape[0] - 1
    if q.shape[0] != n or qd.shape[0] != n or tau.shape[0] != n or out.shape[0] != n:
        raise ShapeError("q, qd, tau: wrong length")
    if q.strides[0] != 8 or qd.strides[0] != 8 or tau.strides[0] != 8:
        raise TypeError("q, qd, tau: not contiguous")
    st = _fd(q, qd, tau, P, P[n, :3], out, np.empty((n, SC)), np.empty((n, n)),
             np.empty(n))
    if st == 1:
        raise NonFiniteError("q, qd, tau: not finite")
    if st == 2:
        raise ValueError("mass matrix is not positive definite")


@_inner
def _coriolis(q, qd, P, C, S, a, b, tmp, z):  # type: ignore[no-untyped-def]
    """C (n, n) for one state by polarisation of the velocity torques c(v) = Gamma(v, v):
    column j = [c(qd + s e_j) - c(qd - s e_j)] / (4 s) = Gamma(qd, e_j)."""
    n = q.shape[0]
    s = 0.0
    fin = 0.0
    for i in range(n):
        s += qd[i] * qd[i]
        z[i] = 0.0
    s = np.sqrt(s)
    if not s > 0.0:
        s = 1.0
    ok = True
    g0 = np.zeros(3)   # no gravity (a 3-vector: z has n entries, and n may be 2)
    for j in range(n):
        for i in range(n):
            tmp[i] = qd[i]
        tmp[j] += s
        ok &= _rne(q, tmp, z, P, g0, False, a, S)
        tmp[j] -= 2.0 * s
        ok &= _rne(q, tmp, z, P, g0, False, b, S)
        for i in range(n):
            C[i, j] = (a[i] - b[i]) / (4.0 * s)
    for i in range(n):
        fin += qd[i] * 0.0
    return ok and fin == 0.0


@_entry(f"void({_V}, {_V}, {_M}, {_M})")
def cor_one(q, qd, P, C):  # type: ignore[no-untyped-def]
    n = P.shape[0] - 1
    if q.shape[0] != n or qd.shape[0] != n or C.shape[0] != n or C.shape[1] != n:
        raise ShapeError("q, qd: wrong length")
    S = np.empty((n, NS))
    if not _coriolis(q, qd, P, C, S, np.empty(n), np.empty(n), np.empty(n), np.empty(n)):
        raise NonFiniteError("q, qd: not finite")


# ----------------------------------------------------------------------------- batches
# Each batch runs through a rows kernel (states k0..k1-1 of arrays the caller allocated).
# Large batches are cut into one part per core and the parts run on Python threads (the
# kernels release the GIL): unlike OpenMP's spinning threads, a thread that waits for a
# core busy with other work then sleeps instead of stalling the call (on a loaded machine
# an OpenMP batch took tens of times its one-thread time).

@_inner
def _rne_rows(q, qd, qdd, P, out, k0, k1):  # type: ignore[no-untyped-def]
    n = P.shape[0] - 1
    S = np.empty((n, NS))
    g = P[n, :3]
    ok = True
    for k in range(k0, k1):
        ok &= _rne_w(q[k], qd[k], qdd[k], P, g, True, out[k], S)
    return ok


@_inner
def _grav_rows(q, P, out, k0, k1):  # type: ignore[no-untyped-def]
    n = P.shape[0] - 1
    S = np.empty((n, NS))
    g = P[n, :3]
    ok = True
    for k in range(k0, k1):
        ok &= _grav_w(q[k], P, g, out[k], S)
    return ok


@_inner
def _mass_rows(q, P, out, k0, k1):  # type: ignore[no-untyped-def]
    n = P.shape[0] - 1
    S = np.empty((n, SC))
    ok = True
    for k in range(k0, k1):
        ok &= _crba_w(q[k], P, out[k], S)
    return ok


@_inner
def _fd_rows(q, qd, tau, P, out, k0, k1):  # type: ignore[no-untyped-def]
    n = P.shape[0] - 1
    S = np.empty((n, SC))
    M = np.empty((n, n))
    h = np.empty(n)
    g = P[n, :3]
    worst = 0
    for k in range(k0, k1):
        worst = max(worst, _fd(q[k], qd[k], tau[k], P, g, out[k], S, M, h))
    return worst


@_inner
def _cor_rows(q, qd, P, out, k0, k1):  # type: ignore[no-untyped-def]
    n = P.shape[0] - 1
    S = np.empty((n, NS))
    a = np.empty(n)
    b = np.empty(n)
    t = np.empty(n)
    z = np.empty(n)
    ok = True
    for k in range(k0, k1):
        ok &= _coriolis(q[k], qd[k], P, out[k], S, a, b, t, z)
    return ok


_SIG3 = f"void({_M}, {_M}, {_M}, {_M}, {_M}, int64, int64)"
_SIG1 = f"void({_M}, {_M}, {_M}, int64, int64)"
_SIGM = f"void({_M}, {_M}, float64[:, :, ::1], int64, int64)"
_SIGC = f"void({_M}, {_M}, {_M}, float64[:, :, ::1], int64, int64)"


@_entry(_SIG3)
def rne_rows(q, qd, qdd, P, out, k0, k1):  # type: ignore[no-untyped-def]
    if not _rne_rows(q, qd, qdd, P, out, k0, k1):
        raise NonFiniteError("q, qd, qdd: not finite")


@_entry(_SIG1)
def grav_rows(q, P, out, k0, k1):  # type: ignore[no-untyped-def]
    if not _grav_rows(q, P, out, k0, k1):
        raise NonFiniteError("q: not finite")


@_entry(_SIGM)
def mass_rows(q, P, out, k0, k1):  # type: ignore[no-untyped-def]
    if not _mass_rows(q, P, out, k0, k1):
        raise NonFiniteError("q: not finite")


@_entry(_SIG3)
def fd_rows(q, qd, tau, P, out, k0, k1):  # type: ignore[no-untyped-def]
    st = _fd_rows(q, qd, tau, P, out, k0, k1)
    if st == 1:
        raise NonFiniteError("q, qd, tau: not finite")
    if st == 2:
        raise ValueError("mass matrix is not positive definite")


@_entry(_SIGC)
def cor_rows(q, qd, P, out, k0, k1):  # type: ignore[no-untyped-def]
    if not _cor_rows(q, qd, P, out, k0, k1):
        raise NonFiniteError("q, qd: not finite")


#: below 2 x PARALLEL_MIN states (about 0.5 ms of work) a batch runs on the calling
#: thread alone; larger ones share chunks of CHUNK states among threads
#: (:func:`armkit._accel.run_rows`, the library's one threading strategy)
PARALLEL_MIN = 1024
CHUNK = 256


def _run(kernel: Any, N: int, *args: Any) -> None:
    """kernel(*args, k0, k1) over 0..N, threads chosen by :func:`armkit._accel.run_rows`."""
    from armkit._accel import run_rows

    run_rows(kernel, N, args, min_rows=PARALLEL_MIN, chunk=CHUNK)


def _check(names: str, n: int, N: int, *arrays: Any) -> None:
    for a in arrays:
        if a.ndim != 2 or a.shape[0] != N or a.shape[1] != n:
            raise ShapeError(f"{names}: wrong shape")


def rne_many(q, qd, qdd, P):  # type: ignore[no-untyped-def]
    """tau (N, n) for a batch."""
    n, N = P.shape[0] - 1, q.shape[0]
    _check("q, qd, qdd", n, N, q, qd, qdd)
    out = np.empty((N, n))
    _run(rne_rows, N, q, qd, qdd, P, out)
    return out


def grav_many(q, P):  # type: ignore[no-untyped-def]
    """Gravity torques (N, n) for a batch."""
    n, N = P.shape[0] - 1, q.shape[0]
    _check("q", n, N, q)
    out = np.empty((N, n))
    _run(grav_rows, N, q, P, out)
    return out


def mass_many(q, P):  # type: ignore[no-untyped-def]
    """Mass matrices (N, n, n) for a batch."""
    n, N = P.shape[0] - 1, q.shape[0]
    _check("q", n, N, q)
    out = np.empty((N, n, n))
    _run(mass_rows, N, q, P, out)
    return out


def fd_many(q, qd, tau, P):  # type: ignore[no-untyped-def]
    """Joint accelerations (N, n) for a batch."""
    n, N = P.shape[0] - 1, q.shape[0]
    _check("q, qd, tau", n, N, q, qd, tau)
    out = np.empty((N, n))
    _run(fd_rows, N, q, qd, tau, P, out)
    return out


def cor_many(q, qd, P):  # type: ignore[no-untyped-def]
    """Coriolis matrices (N, n, n) for a batch."""
    n, N = P.shape[0] - 1, q.shape[0]
    _check("q, qd", n, N, q, qd)
    out = np.empty((N, n, n))
    _run(cor_rows, N, q, qd, P, out)
    return out


@_entry("int64(float64[::1], float64[::1], float64[::1], float64[:, ::1], float64[::1], "
        "float64[:, ::1], float64[:, ::1])")
def rk4_const(q0, qd0, tau, P, t, Q, QD):  # type: ignore[no-untyped-def]
    """Integrate qdd = FD(q, qd, tau) on the grid t; write samples into Q, QD (K, n).

    Returns the number of samples written (K when the run completed; fewer when the state
    stopped being finite or the mass matrix stopped being positive definite)."""
    n = P.shape[0] - 1
    K = t.shape[0]
    g = P[n, :3]
    S = np.empty((n, SC))
    M = np.empty((n, n))
    h = np.empty(n)
    q = np.empty(n)
    v = np.empty(n)
    k1 = np.empty(n)
    k2 = np.empty(n)
    k3 = np.empty(n)
    k4 = np.empty(n)
    for i in range(n):
        Q[0, i] = q0[i]
        QD[0, i] = qd0[i]
    for k in range(K - 1):
        dt = t[k + 1] - t[k]
        x = Q[k]
        xd = QD[k]
        if _fd(x, xd, tau, P, g, k1, S, M, h) != 0:
            return k + 1
        for i in range(n):
            q[i] = x[i] + 0.5 * dt * xd[i]
            v[i] = xd[i] + 0.5 * dt * k1[i]
        if _fd(q, v, tau, P, g, k2, S, M, h) != 0:
            return k + 1
        for i in range(n):
            q[i] = x[i] + 0.5 * dt * (xd[i] + 0.5 * dt * k1[i])
            v[i] = xd[i] + 0.5 * dt * k2[i]
        if _fd(q, v, tau, P, g, k3, S, M, h) != 0:
            return k + 1
        for i in range(n):
            q[i] = x[i] + dt * (xd[i] + 0.5 * dt * k2[i])
            v[i] = xd[i] + dt * k3[i]
        if _fd(q, v, tau, P, g, k4, S, M, h) != 0:
            return k + 1
        fin = 0.0
        for i in range(n):
            # position: q + dt (v1 + 2 v2 + 2 v3 + v4) / 6 with v_j the stage velocities
            Q[k + 1, i] = x[i] + dt * xd[i] + dt * dt / 6.0 * (k1[i] + k2[i] + k3[i])
            QD[k + 1, i] = xd[i] + dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i])
            fin += Q[k + 1, i] * 0.0 + QD[k + 1, i] * 0.0
        if fin != 0.0:
            return k + 1
    return K


# ----------------------------------------------------------------------------- stiction
# Karnopp friction for the simulation (armkit.dynamics.friction): every joint has a mode,
# 0 held (qdd = 0, the friction takes whatever torque holds it), +1 / -1 slipping (kinetic
# Coulomb P[i, 20] / P[i, 21]). Viscous friction always acts. A joint with no Coulomb
# friction is never held (its mode is +1, which adds nothing).
@_inner
def _fric_eval(q, qd, tau, P, g, mode, out, f, S, M, h):  # type: ignore[no-untyped-def]
    """qdd (out) and friction torque f under fixed modes; 0 ok, 1 not finite, 2 not SPD.

    For a held joint f is the torque that holds it (the constraint force); for a slipping
    one, its kinetic Coulomb torque."""
    n = q.shape[0]
    ok2 = _crba(q, P, M, S)
    ok = _rne(q, qd, qd, P, g, False, h, S, False, True)
    fin = 0.0
    nf = 0
    for i in range(n):
        fin += tau[i] * 0.0
        b = tau[i] - h[i] - P[i, 19] * qd[i]
        if mode[i] == 0:
            f[i] = 0.0
        else:
            nf += 1
            f[i] = P[i, 20] if mode[i] > 0 else P[i, 21]
            b -= f[i]
        h[i] = b
    if not (ok and ok2 and fin == 0.0):
        return 1
    idx = np.empty(nf, dtype=np.int64)
    k = 0
    for i in range(n):
        if mode[i] != 0:
            idx[k] = i
            k += 1
    Mr = np.empty((nf, nf))
    br = np.empty(nf)
    for a in range(nf):
        br[a] = h[idx[a]]
        for c in range(nf):
            Mr[a, c] = M[idx[a], idx[c]]
    x = np.empty(nf)
    if nf > 0 and not _chol_solve(Mr, br, x, S[:, 0]):
        return 2
    for i in range(n):
        out[i] = 0.0
    for a in range(nf):
        out[idx[a]] = x[a]
    for i in range(n):
        if mode[i] == 0:
            s = h[i]
            for a in range(nf):
                s -= M[i, idx[a]] * x[a]
            f[i] = s
    return 0


@_entry("int64(float64[::1], float64[::1], float64[::1], float64[:, ::1], int64[::1], "
        "float64[::1], float64[::1])")
def fric_fd(q, qd, tau, P, mode, out, f):  # type: ignore[no-untyped-def]
    """Joint accelerations (out) and friction torques (f) under fixed friction modes;
    returns 0 ok, 1 not finite, 2 mass matrix not positive definite."""
    n = P.shape[0] - 1
    if q.shape[0] != n or qd.shape[0] != n or tau.shape[0] != n or mode.shape[0] != n \
            or out.shape[0] != n or f.shape[0] != n:
        raise ShapeError("q, qd, tau: wrong length")
    S = np.empty((n, SC))
    M = np.empty((n, n))
    h = np.empty(n)
    return _fric_eval(q, qd, tau, P, P[n, :3], mode, out, f, S, M, h)


@_inner
def _fric_select(q, qd, tau, P, g, band, ratio, force, mode, out, f, S, M,
                 h):  # type: ignore[no-untyped-def]
    """The body of :func:`fric_select` (scratch S, M, h from the caller)."""
    n = q.shape[0]
    for i in range(n):
        stick = P[i, 20] > 0.0 or P[i, 21] < 0.0
        if stick and (abs(qd[i]) <= band or force[i] != 0):
            mode[i] = 0
        elif qd[i] < 0.0 and stick:
            mode[i] = -1
        else:
            mode[i] = 1
    for _ in range(n + 1):
        st = _fric_eval(q, qd, tau, P, g, mode, out, f, S, M, h)
        if st != 0:
            return st
        moved = False
        for i in range(n):
            if mode[i] == 0:
                if f[i] > ratio * P[i, 20]:
                    mode[i] = 1
                    moved = True
                elif f[i] < ratio * P[i, 21]:
                    mode[i] = -1
                    moved = True
        if not moved:
            break
    # the impulse that stops the held joints (M is still the mass matrix at q)
    nf = 0
    hit = False
    for i in range(n):
        if mode[i] != 0:
            nf += 1
        elif qd[i] != 0.0:
            hit = True
    if not hit:
        return 0
    idx = np.empty(nf, dtype=np.int64)
    k = 0
    for i in range(n):
        if mode[i] != 0:
            idx[k] = i
            k += 1
    if nf > 0:
        Mr = np.empty((nf, nf))
        br = np.empty(nf)
        for a in range(nf):
            s = 0.0
            for i in range(n):
                if mode[i] == 0:
                    s += M[idx[a], i] * qd[i]
            br[a] = s
            for c in range(nf):
                Mr[a, c] = M[idx[a], idx[c]]
        x = np.empty(nf)
        if not _chol_solve(Mr, br, x, S[:, 0]):
            return 2
        for a in range(nf):
            qd[idx[a]] += x[a]
    for i in range(n):
        if mode[i] == 0:
            qd[i] = 0.0
    return _fric_eval(q, qd, tau, P, g, mode, out, f, S, M, h)


@_entry("int64(float64[::1], float64[::1], float64[::1], float64[:, ::1], float64, float64, "
        "int64[::1], int64[::1], float64[::1], float64[::1])")
def fric_select(q, qd, tau, P, band, ratio, force, mode, out, f):  # type: ignore[no-untyped-def]
    """Choose the friction modes at (q, qd) and apply the sticking impulse (private).

    A joint with Coulomb friction whose |qd| <= band (or whose ``force`` flag is set: its
    velocity just crossed zero) is a candidate to be held. The candidates are held
    together; any whose holding torque lies outside the breakaway range
    [ratio Tc-, ratio Tc+] is released to slip in the direction of that torque, and the
    rest are solved again, until every held joint is within its range. Held joints then
    get the plastic impulse that stops them: qd_S = 0 and (M dqd)_F = 0 (momentum of the
    free coordinates kept), so kinetic energy never rises. ``qd`` is updated in place,
    ``mode`` receives the modes, ``out`` and ``f`` the accelerations and friction torques
    at the new state. Returns 0 ok, 1 not finite, 2 not SPD."""
    n = P.shape[0] - 1
    if q.shape[0] != n or qd.shape[0] != n or tau.shape[0] != n or mode.shape[0] != n \
            or force.shape[0] != n or out.shape[0] != n or f.shape[0] != n:
        raise ShapeError("q, qd, tau: wrong length")
    S = np.empty((n, SC))
    M = np.empty((n, n))
    h = np.empty(n)
    return _fric_select(q, qd, tau, P, P[n, :3], band, ratio, force, mode, out, f, S, M, h)


@_inner
def _fric_stage(x, v, a1, dt, tau, P, g, mode, xo, vo, f, S, M, h, a2, a3, a4, q,
                w):  # type: ignore[no-untyped-def]
    """One RK4 step of length dt under fixed friction modes into (xo, vo); 0 ok."""
    n = x.shape[0]
    for i in range(n):
        q[i] = x[i] + 0.5 * dt * v[i]
        w[i] = v[i] + 0.5 * dt * a1[i]
    st = _fric_eval(q, w, tau, P, g, mode, a2, f, S, M, h)
    if st != 0:
        return st
    for i in range(n):
        q[i] = x[i] + 0.5 * dt * (v[i] + 0.5 * dt * a1[i])
        w[i] = v[i] + 0.5 * dt * a2[i]
    st = _fric_eval(q, w, tau, P, g, mode, a3, f, S, M, h)
    if st != 0:
        return st
    for i in range(n):
        q[i] = x[i] + dt * (v[i] + 0.5 * dt * a2[i])
        w[i] = v[i] + dt * a3[i]
    st = _fric_eval(q, w, tau, P, g, mode, a4, f, S, M, h)
    if st != 0:
        return st
    fin = 0.0
    for i in range(n):
        xo[i] = x[i] + dt * v[i] + dt * dt / 6.0 * (a1[i] + a2[i] + a3[i])
        vo[i] = v[i] + dt / 6.0 * (a1[i] + 2.0 * a2[i] + 2.0 * a3[i] + a4[i])
        fin += xo[i] * 0.0 + vo[i] * 0.0
    return 0 if fin == 0.0 else 1


@_entry("int64(float64[::1], float64[::1], float64[::1], float64[:, ::1], float64[::1], "
        "float64, float64, int64, int64[::1], float64[:, ::1], float64[:, ::1], int64[::1])")
def rk4_fric(q0, qd0, tau, P, t, band, ratio, maxcuts, mode, Q, QD,
             cuts):  # type: ignore[no-untyped-def]
    """RK4 with stiction under a constant torque on the grid t (the compiled twin of the
    Python loop in :mod:`armkit.dynamics.simulate`, which takes a torque callable).

    (q0, qd0) must already have their modes chosen (``mode``, kept across calls); each step
    is cut where a slipping joint's velocity crosses zero (at most ``maxcuts`` cuts) and the
    modes are chosen again there and at the step's end. Returns the samples written to
    Q, QD; ``cuts[0]`` is increased by the cuts made."""
    n = P.shape[0] - 1
    K = t.shape[0]
    g = P[n, :3]
    S = np.empty((n, SC))
    M = np.empty((n, n))
    h = np.empty(n)
    f = np.empty(n)
    a = np.empty(n)
    a2 = np.empty(n)
    a3 = np.empty(n)
    a4 = np.empty(n)
    q = np.empty(n)
    w = np.empty(n)
    x = np.empty(n)
    v = np.empty(n)
    x1 = np.empty(n)
    v1 = np.empty(n)
    none = np.zeros(n, dtype=np.int64)
    force = np.zeros(n, dtype=np.int64)
    for i in range(n):
        x[i] = q0[i]
        v[i] = qd0[i]
        Q[0, i] = x[i]
        QD[0, i] = v[i]
    if _fric_eval(x, v, tau, P, g, mode, a, f, S, M, h) != 0:
        return 1
    for k in range(K - 1):
        s = t[k]
        t1 = t[k + 1]
        here = 0
        while True:
            if _fric_stage(x, v, a, t1 - s, tau, P, g, mode, x1, v1, f, S, M, h, a2, a3, a4,
                           q, w) != 0:
                return k + 1
            if here >= maxcuts:
                break
            best = 2.0
            ib = -1
            for i in range(n):
                m = mode[i]
                if m != 0 and (P[i, 20] > 0.0 or P[i, 21] < 0.0) and m * v[i] > 0.0 \
                        and m * v1[i] < 0.0:
                    th = v[i] / (v[i] - v1[i])
                    if th < best:
                        best = th
                        ib = i
            if ib < 0:
                break
            dt = best * (t1 - s)
            if _fric_stage(x, v, a, dt, tau, P, g, mode, x1, v1, f, S, M, h, a2, a3, a4,
                           q, w) != 0:
                return k + 1
            for i in range(n):
                x[i] = x1[i]
                v[i] = v1[i]
            s += dt
            here += 1
            force[ib] = 1
            st = _fric_select(x, v, tau, P, g, band, ratio, force, mode, a, f, S, M, h)
            force[ib] = 0
            if st != 0:
                return k + 1
        cuts[0] += here
        for i in range(n):
            x[i] = x1[i]
            v[i] = v1[i]
        if _fric_select(x, v, tau, P, g, band, ratio, none, mode, a, f, S, M, h) != 0:
            return k + 1
        for i in range(n):
            Q[k + 1, i] = x[i]
            QD[k + 1, i] = v[i]
    return K

"""Recursive Newton-Euler for one state (private, compiled).

Luh-Walker-Paul in link frames for standard DH (as Corke's ``rne_dh``), Craig's outward and
inward iterations for modified DH; plus motor inertia G^2 Jm qdd, viscous G^2 B qd and
Coulomb |G| Tc(sign qd) when ``fric``. Gravity enters as an upward acceleration of the base.
"""
from __future__ import annotations

import numpy as np

from armkit.dynamics._jit import inner as _inner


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
            ct = np.cos(th)
            st = np.sin(th)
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
    return fin == 0.0

"""Compiled forward-kinematics kernels (private). Scalar code, no allocation per link.

The kernels compute the 3x4 upper part of T = base . A1 ... An . tool. A link's A matrix:

* standard DH:  Rz(theta) Tz(d) Tx(a) Rx(alpha)
* modified DH:  Rx(alpha) Tx(a) Rz(theta) Tz(d)   (row i holds a_{i-1}, alpha_{i-1})
"""
from __future__ import annotations

import numpy as np

from armkit._accel import njit, prange


@njit
def _chain(q, a, ca, sa, d, theta, offset, prism, modified, base, tool, out):  # type: ignore
    """Write T for one q (n,) into out (4, 4); return False if q is not finite."""
    r00, r01, r02, r03 = base[0, 0], base[0, 1], base[0, 2], base[0, 3]
    r10, r11, r12, r13 = base[1, 0], base[1, 1], base[1, 2], base[1, 3]
    r20, r21, r22, r23 = base[2, 0], base[2, 1], base[2, 2], base[2, 3]
    finite = True
    for i in range(q.shape[0]):
        qi = q[i]
        if qi - qi != 0.0:
            finite = False
        if prism[i] > 0.5:
            th = theta[i]
            di = d[i] + qi + offset[i]
        else:
            th = theta[i] + qi + offset[i]
            di = d[i]
        ct = np.cos(th)
        st = np.sin(th)
        cai = ca[i]
        sai = sa[i]
        ai = a[i]
        if modified:
            m00, m01, m02, m03 = ct, -st, 0.0, ai
            m10, m11, m12, m13 = st * cai, ct * cai, -sai, -sai * di
            m20, m21, m22, m23 = st * sai, ct * sai, cai, cai * di
        else:
            m00, m01, m02, m03 = ct, -st * cai, st * sai, ai * ct
            m10, m11, m12, m13 = st, ct * cai, -ct * sai, ai * st
            m20, m21, m22, m23 = 0.0, sai, cai, di
        n00 = r00 * m00 + r01 * m10 + r02 * m20
        n01 = r00 * m01 + r01 * m11 + r02 * m21
        n02 = r00 * m02 + r01 * m12 + r02 * m22
        n03 = r00 * m03 + r01 * m13 + r02 * m23 + r03
        n10 = r10 * m00 + r11 * m10 + r12 * m20
        n11 = r10 * m01 + r11 * m11 + r12 * m21
        n12 = r10 * m02 + r11 * m12 + r12 * m22
        n13 = r10 * m03 + r11 * m13 + r12 * m23 + r13
        n20 = r20 * m00 + r21 * m10 + r22 * m20
        n21 = r20 * m01 + r21 * m11 + r22 * m21
        n22 = r20 * m02 + r21 * m12 + r22 * m22
        n23 = r20 * m03 + r21 * m13 + r22 * m23 + r23
        r00, r01, r02, r03 = n00, n01, n02, n03
        r10, r11, r12, r13 = n10, n11, n12, n13
        r20, r21, r22, r23 = n20, n21, n22, n23
    for i in range(3):
        if i == 0:
            x0, x1, x2, x3 = r00, r01, r02, r03
        elif i == 1:
            x0, x1, x2, x3 = r10, r11, r12, r13
        else:
            x0, x1, x2, x3 = r20, r21, r22, r23
        for j in range(4):
            out[i, j] = x0 * tool[0, j] + x1 * tool[1, j] + x2 * tool[2, j]
        out[i, 3] += x3
    out[3, 0] = 0.0
    out[3, 1] = 0.0
    out[3, 2] = 0.0
    out[3, 3] = 1.0
    return finite


@njit
def fk_one(q, a, ca, sa, d, theta, offset, prism, modified, base, tool):  # type: ignore
    """T (4, 4) for one q (n,), and whether q was finite."""
    out = np.empty((4, 4))
    ok = _chain(q, a, ca, sa, d, theta, offset, prism, modified, base, tool, out)
    return out, ok


@njit(parallel=True)
def fk_many(q, a, ca, sa, d, theta, offset, prism, modified, base, tool):  # type: ignore
    """T (N, 4, 4) for q (N, n), and whether every q was finite."""
    N = q.shape[0]
    out = np.empty((N, 4, 4))
    good = np.ones(N, dtype=np.bool_)
    for k in prange(N):
        good[k] = _chain(q[k], a, ca, sa, d, theta, offset, prism, modified, base, tool, out[k])
    return out, good.all()

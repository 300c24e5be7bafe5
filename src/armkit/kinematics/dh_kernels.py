"""The compiled DH primitives every chain kernel shares: sine and cosine, and one link's
elementary factors applied to a row of the running transform.

fk (:mod:`armkit.kinematics.fk`), the Jacobian, the link frames, the IK verification and
the Newton-Euler kernels of :mod:`armkit.dynamics` all walk the chain with these, so the
results of every layer agree to the last bit. Inlined into their callers (numba); plain
Python without numba.

>>> s, c = sincos(0.5)
>>> bool(abs(s - 0.479425538604203) < 1e-15 and abs(c - 0.8775825618903728) < 1e-15)
True
"""
from __future__ import annotations

import numpy as np

from armkit._accel import njit

# sin and cos: argument reduction by pi/2 in three parts (Cody-Waite, fdlibm's constants;
# exact for |k| < 2**20) and fdlibm's minimax polynomials on [-pi/4, pi/4].
_INVPIO2 = 6.36619772367581382433e-01
_PIO2_1, _PIO2_2, _PIO2_3 = 1.57079632673412561417e+00, 6.07710050630396597660e-11, \
    2.02226624871116645580e-21
_S1, _S2, _S3, _S4, _S5, _S6 = (-1.66666666666666324348e-01, 8.33333333332248946124e-03,
                                -1.98412698298579493134e-04, 2.75573137070700676789e-06,
                                -2.50507602534068634195e-08, 1.58969099521155010221e-10)
_C1, _C2, _C3, _C4, _C5, _C6 = (4.16666666666666019037e-02, -1.38888888888741095749e-03,
                                2.48015872894767294178e-05, -2.75573143513906633035e-07,
                                2.08757232129817482790e-09, -1.13596475577881948265e-11)
#: |angle| up to which the polynomial path is used (libm beyond, NaN and inf included)
SINCOS_MAX = 1.0e5


@njit(inline="always")
def sincos_poly(x):  # type: ignore[no-untyped-def]
    """(sin x, cos x) for |x| <= SINCOS_MAX, branch-free (absolute error <= 1.2e-16)."""
    k = np.rint(x * _INVPIO2)
    r = ((x - k * _PIO2_1) - k * _PIO2_2) - k * _PIO2_3
    z = r * r
    s = r + r * z * (_S1 + z * (_S2 + z * (_S3 + z * (_S4 + z * (_S5 + z * _S6)))))
    c = 1.0 - (0.5 * z - z * z * (_C1 + z * (_C2 + z * (_C3 + z * (_C4 + z * (_C5 + z * _C6))))))
    m = int(k) & 3
    sn = c if m & 1 else s
    cs = s if m & 1 else c
    if m == 1 or m == 2:
        cs = -cs
    if m >= 2:
        sn = -sn
    return sn, cs


@njit(inline="always")
def sincos(x):  # type: ignore[no-untyped-def]
    """(sin x, cos x): the polynomial path, libm for |x| > SINCOS_MAX (and NaN, inf)."""
    if abs(x) <= SINCOS_MAX:
        return sincos_poly(x)
    return np.sin(x), np.cos(x)


@njit(inline="always")
def dh_row(x, y, z, p, st, ct, ai, ca, sa, di, twist, modified):  # type: ignore
    """One row (x, y, z, p) of the running 3x4 transform, times one link's A matrix: the
    one statement of the elementary factors, in the order every kernel applies them.

    standard DH: Rz(theta) Tz(d) Tx(a) Rx(alpha); modified DH: Rx(alpha) Tx(a) Rz(theta)
    Tz(d). ``st, ct`` are sin and cos of theta (joint value and offset included), ``di``
    is d (likewise), ``twist`` is False when alpha is zero (Rx is then skipped)."""
    if modified:
        if twist:
            y, z = ca * y + sa * z, ca * z - sa * y
        p += ai * x
        x, y = ct * x + st * y, ct * y - st * x
        p += di * z
    else:
        x, y = ct * x + st * y, ct * y - st * x
        p += di * z + ai * x
        if twist:
            y, z = ca * y + sa * z, ca * z - sa * y
    return x, y, z, p


__all__ = ["SINCOS_MAX", "dh_row", "sincos", "sincos_poly"]

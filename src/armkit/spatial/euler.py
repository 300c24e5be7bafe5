"""Roll-pitch-yaw and ZYZ Euler angles, both ways, batched.

Conventions (one page of them is in ``docs/conventions.md``):

* **RPY**: angles ``(roll, pitch, yaw)`` in that order; ``R = Rz(yaw) @ Ry(pitch) @ Rx(roll)``
  (rotations about the fixed x, then y, then z axes).
* **ZYZ**: angles ``(o, a, t)``; ``R = Rz(o) @ Ry(a) @ Rz(t)``. These are V+'s yaw/pitch/roll
  and the O, A, T of armkit's VAL. (The original VAL I measured O, A, T from a different zero
  for the tool frame; armkit uses the V+ reading throughout.)

Singular cases: for RPY at pitch = +-pi/2 only yaw -/+ roll (resp. yaw + roll) is defined;
:func:`r2rpy` then returns roll = 0 and puts the whole rotation in yaw. For ZYZ at a = 0 or
a = pi only o + t (resp. o - t) is defined; :func:`r2zyz` returns t = 0. Outside those
cases :func:`r2rpy` returns pitch in [-pi/2, pi/2] and :func:`r2zyz` returns a in [0, pi].

>>> import numpy as np
>>> ang = np.array([0.1, -0.2, 0.3])
>>> np.allclose(r2rpy(rpy2r(ang)), ang)
True
"""
from __future__ import annotations

import numpy as np

from armkit.spatial._check import as_array

#: below this |sin| (or |cos|) of the middle angle an Euler/RPY set counts as singular
SINGULAR_TOL = 1e-10


def rpy2r(rpy: object) -> np.ndarray:
    """Rotation(s) from roll-pitch-yaw: ``R = Rz(yaw) Ry(pitch) Rx(roll)``.

    Parameters
    ----------
    rpy : array_like, shape (..., 3)
        ``(roll, pitch, yaw)`` in radians.

    Returns
    -------
    ndarray, shape (..., 3, 3)

    >>> rpy2r([0, 0, np.pi / 2]).round(12) + 0.0
    array([[ 0., -1.,  0.],
           [ 1.,  0.,  0.],
           [ 0.,  0.,  1.]])
    """
    a = as_array(rpy, "rpy", (3,))
    cr, sr = np.cos(a[..., 0]), np.sin(a[..., 0])
    cp, sp = np.cos(a[..., 1]), np.sin(a[..., 1])
    cy, sy = np.cos(a[..., 2]), np.sin(a[..., 2])
    R = np.empty(a.shape[:-1] + (3, 3))
    R[..., 0, 0] = cy * cp
    R[..., 0, 1] = cy * sp * sr - sy * cr
    R[..., 0, 2] = cy * sp * cr + sy * sr
    R[..., 1, 0] = sy * cp
    R[..., 1, 1] = sy * sp * sr + cy * cr
    R[..., 1, 2] = sy * sp * cr - cy * sr
    R[..., 2, 0] = -sp
    R[..., 2, 1] = cp * sr
    R[..., 2, 2] = cp * cr
    return R


def r2rpy(R: object) -> np.ndarray:
    """Roll-pitch-yaw ``(roll, pitch, yaw)`` of rotation(s) R (..., 3, 3); inverse of
    :func:`rpy2r`. At gimbal lock (pitch = +-pi/2) roll is set to 0.

    >>> r2rpy(rpy2r([0.3, np.pi / 2, 0.2])).round(12) + 0.0   # only yaw - roll is defined
    array([ 0.        ,  1.57079633, -0.1       ])
    """
    a = as_array(R, "R", (3, 3))
    pitch = np.arctan2(-a[..., 2, 0], np.hypot(a[..., 0, 0], a[..., 1, 0]))
    roll = np.arctan2(a[..., 2, 1], a[..., 2, 2])
    yaw = np.arctan2(a[..., 1, 0], a[..., 0, 0])
    sing = np.hypot(a[..., 0, 0], a[..., 1, 0]) < SINGULAR_TOL
    if np.any(sing):
        # R = [[0, s*sr*cy - sy*cr, ...]]; with roll = 0: R01 = -sy, R11 = cy
        yaw_s = np.arctan2(-a[..., 0, 1], a[..., 1, 1])
        roll = np.where(sing, 0.0, roll)
        yaw = np.where(sing, yaw_s, yaw)
    return np.stack([roll, pitch, yaw], axis=-1)


def zyz2r(oat: object) -> np.ndarray:
    """Rotation(s) from ZYZ Euler angles ``(o, a, t)``: ``R = Rz(o) Ry(a) Rz(t)``.

    Parameters
    ----------
    oat : array_like, shape (..., 3), radians

    >>> zyz2r([np.pi / 2, 0, 0]).round(12) + 0.0
    array([[ 0., -1.,  0.],
           [ 1.,  0.,  0.],
           [ 0.,  0.,  1.]])
    """
    a = as_array(oat, "oat", (3,))
    co, so = np.cos(a[..., 0]), np.sin(a[..., 0])
    ca, sa = np.cos(a[..., 1]), np.sin(a[..., 1])
    ct, st = np.cos(a[..., 2]), np.sin(a[..., 2])
    R = np.empty(a.shape[:-1] + (3, 3))
    R[..., 0, 0] = co * ca * ct - so * st
    R[..., 0, 1] = -co * ca * st - so * ct
    R[..., 0, 2] = co * sa
    R[..., 1, 0] = so * ca * ct + co * st
    R[..., 1, 1] = -so * ca * st + co * ct
    R[..., 1, 2] = so * sa
    R[..., 2, 0] = -sa * ct
    R[..., 2, 1] = sa * st
    R[..., 2, 2] = ca
    return R


def r2zyz(R: object) -> np.ndarray:
    """ZYZ Euler angles ``(o, a, t)`` of rotation(s) R, with a in [0, pi]; inverse of
    :func:`zyz2r`. At a = 0 or pi, t is set to 0.

    >>> r2zyz(zyz2r([0.1, 0.2, 0.3])).round(12)
    array([0.1, 0.2, 0.3])
    """
    m = as_array(R, "R", (3, 3))
    sa = np.hypot(m[..., 0, 2], m[..., 1, 2])
    a = np.arctan2(sa, m[..., 2, 2])
    o = np.arctan2(m[..., 1, 2], m[..., 0, 2])
    t = np.arctan2(m[..., 2, 1], -m[..., 2, 0])
    sing = sa < SINGULAR_TOL
    if np.any(sing):
        # a = 0: R = Rz(o + t); a = pi: R = Rz(o) diag(-1, 1, -1) Rz(t) -> o - t from R[1,0], R[1,1]
        up = m[..., 2, 2] > 0
        o_up = np.arctan2(m[..., 1, 0], m[..., 0, 0])
        o_dn = np.arctan2(-m[..., 0, 1], m[..., 1, 1])
        o = np.where(sing, np.where(up, o_up, o_dn), o)
        t = np.where(sing, 0.0, t)
    return np.stack([o, a, t], axis=-1)


def rpy2tr(rpy: object, p: object = (0.0, 0.0, 0.0)) -> np.ndarray:
    """Homogeneous transform(s) from RPY angles (..., 3) and an optional position (..., 3).

    >>> rpy2tr([0, 0, 0], [1, 2, 3])[:3, 3]
    array([1., 2., 3.])
    """
    from armkit.spatial.transforms import rt2tr

    return rt2tr(rpy2r(rpy), p)


def zyz2tr(oat: object, p: object = (0.0, 0.0, 0.0)) -> np.ndarray:
    """Homogeneous transform(s) from ZYZ angles (..., 3) and an optional position (..., 3).

    >>> zyz2tr([0, 0, 0], [1, 2, 3])[:3, 3]
    array([1., 2., 3.])
    """
    from armkit.spatial.transforms import rt2tr

    return rt2tr(zyz2r(oat), p)

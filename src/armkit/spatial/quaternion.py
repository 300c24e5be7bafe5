"""Unit quaternions (scalar first: w, x, y, z), axis-angle, and slerp, batched.

>>> import numpy as np
>>> from armkit.spatial import rotx
>>> q = r2q(rotx(np.pi / 2))
>>> q.round(6)
array([0.707107, 0.707107, 0.      , 0.      ])
>>> np.allclose(q2r(q), rotx(np.pi / 2))
True
"""
from __future__ import annotations

import math

import numpy as np

from armkit.errors import ParameterError
from armkit.spatial._check import as_angles, as_array


def q2r(q: object) -> np.ndarray:
    """Rotation matrix (..., 3, 3) of quaternion(s) (..., 4) = (w, x, y, z), normalised first.

    >>> q2r([1, 0, 0, 0])
    array([[1., 0., 0.],
           [0., 1., 0.],
           [0., 0., 1.]])
    """
    a = as_array(q, "q", (4,))
    n = np.linalg.norm(a, axis=-1, keepdims=True)
    if np.any(n < 1e-12):
        raise ParameterError("q: expected a non-zero quaternion, got one of norm 0")
    w, x, y, z = np.moveaxis(a / n, -1, 0)
    R = np.empty(a.shape[:-1] + (3, 3))
    R[..., 0, 0] = 1 - 2 * (y * y + z * z)
    R[..., 0, 1] = 2 * (x * y - w * z)
    R[..., 0, 2] = 2 * (x * z + w * y)
    R[..., 1, 0] = 2 * (x * y + w * z)
    R[..., 1, 1] = 1 - 2 * (x * x + z * z)
    R[..., 1, 2] = 2 * (y * z - w * x)
    R[..., 2, 0] = 2 * (x * z - w * y)
    R[..., 2, 1] = 2 * (y * z + w * x)
    R[..., 2, 2] = 1 - 2 * (x * x + y * y)
    return R


def r2q(R: object) -> np.ndarray:
    """Unit quaternion(s) (w, x, y, z) of rotation(s) (..., 3, 3), with w >= 0.

    Uses the largest-diagonal branch (Shepperd's method), stable near pi.

    >>> r2q(np.eye(3))
    array([1., 0., 0., 0.])
    """
    m = as_array(R, "R", (3, 3))
    if m.shape == (3, 3):
        return np.array(_r2q_one(m.tolist()))
    t = np.stack([1 + m[..., 0, 0] + m[..., 1, 1] + m[..., 2, 2],
                  1 + m[..., 0, 0] - m[..., 1, 1] - m[..., 2, 2],
                  1 - m[..., 0, 0] + m[..., 1, 1] - m[..., 2, 2],
                  1 - m[..., 0, 0] - m[..., 1, 1] + m[..., 2, 2]], axis=-1)
    k = np.argmax(t, axis=-1)
    s = 2.0 * np.sqrt(np.maximum(np.take_along_axis(t, k[..., None], -1)[..., 0], 1e-300))
    r21, r12 = m[..., 2, 1], m[..., 1, 2]
    r02, r20 = m[..., 0, 2], m[..., 2, 0]
    r10, r01 = m[..., 1, 0], m[..., 0, 1]
    cands = np.stack([
        np.stack([s / 4, (r21 - r12) / s, (r02 - r20) / s, (r10 - r01) / s], -1),
        np.stack([(r21 - r12) / s, s / 4, (r01 + r10) / s, (r02 + r20) / s], -1),
        np.stack([(r02 - r20) / s, (r01 + r10) / s, s / 4, (r12 + r21) / s], -1),
        np.stack([(r10 - r01) / s, (r02 + r20) / s, (r12 + r21) / s, s / 4], -1),
    ], axis=-2)
    q = np.take_along_axis(cands, k[..., None, None], -2)[..., 0, :]
    q = np.where(q[..., :1] < 0, -q, q)
    return q / np.linalg.norm(q, axis=-1, keepdims=True)


def _r2q_one(m: list[list[float]]) -> tuple[float, float, float, float]:
    """r2q of one rotation in plain floats (the same branch rule, no array overhead)."""
    (m00, m01, m02), (m10, m11, m12), (m20, m21, m22) = m
    t = (1 + m00 + m11 + m22, 1 + m00 - m11 - m22, 1 - m00 + m11 - m22,
         1 - m00 - m11 + m22)
    k = t.index(max(t))
    s = 2.0 * math.sqrt(max(t[k], 1e-300))
    if k == 0:
        q = (s / 4, (m21 - m12) / s, (m02 - m20) / s, (m10 - m01) / s)
    elif k == 1:
        q = ((m21 - m12) / s, s / 4, (m01 + m10) / s, (m02 + m20) / s)
    elif k == 2:
        q = ((m02 - m20) / s, (m01 + m10) / s, s / 4, (m12 + m21) / s)
    else:
        q = ((m10 - m01) / s, (m02 + m20) / s, (m12 + m21) / s, s / 4)
    if q[0] < 0:
        q = (-q[0], -q[1], -q[2], -q[3])
    nrm = math.sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3])
    return (q[0] / nrm, q[1] / nrm, q[2] / nrm, q[3] / nrm)


def qmul(a: object, b: object) -> np.ndarray:
    """Hamilton product a * b of quaternions (..., 4) (scalar first).

    >>> qmul([0, 1, 0, 0], [0, 0, 1, 0])   # i * j = k
    array([0., 0., 0., 1.])
    """
    p = as_array(a, "a", (4,))
    q = as_array(b, "b", (4,))
    w1, x1, y1, z1 = np.moveaxis(p, -1, 0)
    w2, x2, y2, z2 = np.moveaxis(q, -1, 0)
    return np.stack([w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2,
                     w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
                     w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
                     w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2], axis=-1)


def qconj(q: object) -> np.ndarray:
    """Conjugate (the inverse of a unit quaternion).

    >>> qconj([1, 2, 3, 4])
    array([ 1., -2., -3., -4.])
    """
    a = as_array(q, "q", (4,))
    return a * np.array([1.0, -1.0, -1.0, -1.0])


def angvec2r(angle: object, axis: object) -> np.ndarray:
    """Rotation(s) by ``angle`` (rad, shape S) about unit ``axis`` (S + (3,)) (Rodrigues).

    >>> from armkit.spatial import rotz
    >>> np.allclose(angvec2r(0.5, [0, 0, 1]), rotz(0.5))
    True
    """
    th = as_angles(angle, "angle")
    v = as_array(axis, "axis", (3,))
    n = np.linalg.norm(v, axis=-1, keepdims=True)
    if np.any(n < 1e-12):
        raise ParameterError("axis: expected a non-zero rotation axis, got a zero vector")
    k = v / n
    K = np.zeros(np.broadcast_shapes(k.shape[:-1], th.shape) + (3, 3))
    K[..., 0, 1], K[..., 0, 2] = -k[..., 2], k[..., 1]
    K[..., 1, 0], K[..., 1, 2] = k[..., 2], -k[..., 0]
    K[..., 2, 0], K[..., 2, 1] = -k[..., 1], k[..., 0]
    s, c = np.sin(th)[..., None, None], np.cos(th)[..., None, None]
    return np.eye(3) + s * K + (1 - c) * (K @ K)


def r2angvec(R: object) -> tuple[np.ndarray, np.ndarray]:
    """Angle (rad, in [0, pi]) and unit axis of rotation(s) R; axis (0, 0, 1) when the angle is 0.

    >>> ang, ax = r2angvec(angvec2r(0.5, [0, 1, 0]))
    >>> round(float(ang), 12), ax.round(12) + 0.0
    (0.5, array([0., 1., 0.]))
    """
    q = r2q(R)
    if q.shape == (4,):                     # one rotation: plain floats
        w, x, y, z = q.tolist()
        n = math.sqrt(x * x + y * y + z * z)
        if n > 1e-15:
            return 2.0 * np.arctan2(n, w), np.array([x / n, y / n, z / n])
        return 2.0 * np.arctan2(n, w), np.array([0.0, 0.0, 1.0])
    v = q[..., 1:]
    s = np.linalg.norm(v, axis=-1)
    angle = 2.0 * np.arctan2(s, q[..., 0])
    safe = np.where(s[..., None] > 1e-15, v / np.maximum(s, 1e-300)[..., None],
                    np.array([0.0, 0.0, 1.0]))
    return angle, safe


def slerp(q0: object, q1: object, s: object) -> np.ndarray:
    """Spherical linear interpolation between unit quaternions along the shorter arc.

    Parameters
    ----------
    q0, q1 : array_like, shape (4,)
    s : array_like, shape S, fractions in [0, 1]

    Returns
    -------
    ndarray, shape S + (4,)

    >>> from armkit.spatial import rotz
    >>> qa, qb = r2q(rotz(0.0)), r2q(rotz(1.0))
    >>> np.allclose(q2r(slerp(qa, qb, 0.5)), rotz(0.5))
    True
    """
    a = as_array(q0, "q0", (4,))
    b = as_array(q1, "q1", (4,))
    a = a / np.linalg.norm(a)
    b = b / np.linalg.norm(b)
    t = as_angles(s, "s")[..., None]
    d = float(np.dot(a, b))
    if d < 0.0:
        b, d = -b, -d
    if d > 1.0 - 1e-12:
        out = a + t * (b - a)
    else:
        om = np.arccos(d)
        out = (np.sin((1 - t) * om) * a + np.sin(t * om) * b) / np.sin(om)
    return out / np.linalg.norm(out, axis=-1, keepdims=True)

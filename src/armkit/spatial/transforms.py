"""Homogeneous transforms and elementary rotations.

Every function works on a single item or a batch over leading dimensions: an angle array
of shape ``S`` gives rotations of shape ``S + (3, 3)``. Poses are named after the frames
they relate, ``T_a_b`` being the pose of frame b in frame a.

>>> import numpy as np
>>> from armkit.spatial import rotz, transl, trinv
>>> T = transl([1.0, 2.0, 3.0]) @ rotz(np.pi / 2, homogeneous=True)
>>> np.allclose(trinv(T) @ T, np.eye(4))
True
"""
from __future__ import annotations

import numpy as np

from armkit.spatial._check import as_angles, as_array


def _rot(theta: object, axis: int, homogeneous: bool) -> np.ndarray:
    t = as_angles(theta, "theta")
    c, s = np.cos(t), np.sin(t)
    size = 4 if homogeneous else 3
    R = np.zeros(t.shape + (size, size))
    i, j = [(1, 2), (2, 0), (0, 1)][axis]
    R[..., axis, axis] = 1.0
    R[..., i, i] = c
    R[..., j, j] = c
    R[..., i, j] = -s
    R[..., j, i] = s
    if homogeneous:
        R[..., 3, 3] = 1.0
    return R


def rotx(theta: object, *, homogeneous: bool = False) -> np.ndarray:
    """Rotation about x by ``theta`` (rad).

    Parameters
    ----------
    theta : array_like, shape S
    homogeneous : bool
        Return 4x4 homogeneous transforms instead of 3x3 rotations.

    Returns
    -------
    ndarray, shape S + (3, 3) or S + (4, 4)

    >>> rotx(np.pi / 2).round(12) + 0.0
    array([[ 1.,  0.,  0.],
           [ 0.,  0., -1.],
           [ 0.,  1.,  0.]])
    """
    return _rot(theta, 0, homogeneous)


def roty(theta: object, *, homogeneous: bool = False) -> np.ndarray:
    """Rotation about y by ``theta`` (rad); shapes as :func:`rotx`.

    >>> roty(np.pi / 2).round(12) + 0.0
    array([[ 0.,  0.,  1.],
           [ 0.,  1.,  0.],
           [-1.,  0.,  0.]])
    """
    return _rot(theta, 1, homogeneous)


def rotz(theta: object, *, homogeneous: bool = False) -> np.ndarray:
    """Rotation about z by ``theta`` (rad); shapes as :func:`rotx`.

    >>> rotz(np.pi / 2).round(12) + 0.0
    array([[ 0., -1.,  0.],
           [ 1.,  0.,  0.],
           [ 0.,  0.,  1.]])
    """
    return _rot(theta, 2, homogeneous)


def transl(p: object) -> np.ndarray:
    """Pure translation transform(s).

    Parameters
    ----------
    p : array_like, shape (..., 3)

    Returns
    -------
    ndarray, shape (..., 4, 4)

    >>> transl([1, 2, 3])[:3, 3]
    array([1., 2., 3.])
    """
    a = as_array(p, "p", (3,))
    T = np.zeros(a.shape[:-1] + (4, 4))
    T[..., 0, 0] = T[..., 1, 1] = T[..., 2, 2] = T[..., 3, 3] = 1.0
    T[..., :3, 3] = a
    return T


def rt2tr(R: object, p: object) -> np.ndarray:
    """Assemble homogeneous transform(s) from rotation(s) ``R`` (..., 3, 3) and ``p`` (..., 3).

    >>> float(rt2tr(np.eye(3), [0, 0, 1])[2, 3])
    1.0
    """
    Ra = as_array(R, "R", (3, 3))
    pa = as_array(p, "p", (3,))
    shape = np.broadcast_shapes(Ra.shape[:-2], pa.shape[:-1])
    T = np.zeros(shape + (4, 4))
    T[..., :3, :3] = Ra
    T[..., :3, 3] = pa
    T[..., 3, 3] = 1.0
    return T


def trinv(T: object) -> np.ndarray:
    """Inverse of rigid transform(s) without a general matrix inverse: (R^T, -R^T p).

    Parameters
    ----------
    T : array_like, shape (..., 4, 4)

    >>> T = transl([1, 0, 0]) @ rotz(0.3, homogeneous=True)
    >>> np.allclose(trinv(T), np.linalg.inv(T))
    True
    """
    a = as_array(T, "T", (4, 4))
    R = a[..., :3, :3]
    Rt = np.swapaxes(R, -1, -2)
    out = np.zeros_like(a)
    out[..., :3, :3] = Rt
    out[..., :3, 3] = -np.einsum("...ij,...j->...i", Rt, a[..., :3, 3])
    out[..., 3, 3] = 1.0
    return out


def is_rotation(R: object, *, tol: float = 1e-9) -> bool:
    """True when every R (..., 3, 3) is orthonormal with determinant +1 within ``tol``.

    >>> is_rotation(rotx(0.4)), is_rotation(2 * np.eye(3))
    (True, False)
    """
    a = np.asarray(R, dtype=np.float64)
    if a.shape[-2:] != (3, 3):
        return False
    eye = np.einsum("...ji,...jk->...ik", a, a)
    return bool(np.all(np.abs(eye - np.eye(3)) <= tol) and np.all(np.abs(np.linalg.det(a) - 1) <= tol))


def is_transform(T: object, *, tol: float = 1e-9) -> bool:
    """True when every T (..., 4, 4) is a rigid homogeneous transform within ``tol``.

    >>> is_transform(transl([1, 2, 3])), is_transform(np.zeros((4, 4)))
    (True, False)
    """
    a = np.asarray(T, dtype=np.float64)
    if a.shape[-2:] != (4, 4):
        return False
    bottom_ok = np.all(np.abs(a[..., 3, :] - np.array([0, 0, 0, 1.0])) <= tol)
    return bool(bottom_ok and is_rotation(a[..., :3, :3], tol=tol))


def check_transform(T: object, name: str = "T", *, tol: float = 1e-6) -> np.ndarray:
    """Validate and return T as float64 (..., 4, 4); raise a ``ShapeError``/``ParameterError``.

    >>> check_transform(np.eye(4)).shape
    (4, 4)
    """
    from armkit.errors import ParameterError

    a = as_array(T, name, (4, 4))
    if not is_transform(a, tol=tol):
        raise ParameterError(f"{name}: expected a rigid homogeneous transform (orthonormal "
                             f"rotation, last row 0 0 0 1), got a matrix that is not one")
    return a


def pose_error(T_a: np.ndarray, T_b: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Position distance (m) and rotation angle (rad) between poses; batched over leading dims.

    >>> dp, dr = pose_error(np.eye(4), transl([0, 0.1, 0]))
    >>> float(dp), float(dr)
    (0.1, 0.0)
    """
    dp = np.linalg.norm(T_a[..., :3, 3] - T_b[..., :3, 3], axis=-1)
    Rr = np.einsum("...ji,...jk->...ik", T_a[..., :3, :3], T_b[..., :3, :3])
    tr = np.clip((np.trace(Rr, axis1=-2, axis2=-1) - 1.0) / 2.0, -1.0, 1.0)
    # arccos is ill-conditioned near 0: use the skew part for small angles
    w = np.stack([Rr[..., 2, 1] - Rr[..., 1, 2], Rr[..., 0, 2] - Rr[..., 2, 0],
                  Rr[..., 1, 0] - Rr[..., 0, 1]], axis=-1)
    dr = np.arctan2(np.linalg.norm(w, axis=-1) / 2.0, tr)
    return dp, dr

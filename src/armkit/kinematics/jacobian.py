"""The geometric Jacobian of the tool point, batched.

Rows are (vx, vy, vz, wx, wy, wz): the linear velocity of the tool point and the angular
velocity of the tool, for unit joint rates. For a revolute joint i with axis z and origin o
(frame i-1 for standard DH, frame i for modified DH), the column is (z x (p - o), z); for a
prismatic joint it is (z, 0). ``frame="tool"`` expresses both parts in the tool frame.

>>> import numpy as np
>>> from armkit.models import get
>>> J = jacobian(get("planar2"), [0.0, np.pi / 2])
>>> J[:2].round(12) + 0.0      # the notes' 2x2 J: [[-s1 - s12, -s12], [c1 + c12, c12]]
array([[-1., -1.],
       [ 1.,  0.]])
"""
from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np

from armkit import _accel
from armkit.errors import ParameterError
from armkit.kinematics.check import check_q
from armkit.kinematics.fk import NO_KERNEL, link_matrices

if TYPE_CHECKING:  # pragma: no cover
    from armkit.model.robot import Robot


def joint_axes(robot: Robot, q: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Joint axes z (..., n, 3), their origins o (..., n, 3) and the tool pose (..., 4, 4),
    all in the world frame, for validated q (..., n)."""
    A = link_matrices(robot, q)
    n = robot.n
    frames = np.empty(q.shape[:-1] + (n + 1, 4, 4))
    frames[..., 0, :, :] = robot.base
    for i in range(n):
        frames[..., i + 1, :, :] = frames[..., i, :, :] @ A[..., i, :, :]
    T = frames[..., n, :, :] @ robot.tool
    sel = frames[..., 1:, :, :] if robot.convention == "modified" else frames[..., :-1, :, :]
    return sel[..., :3, 2], sel[..., :3, 3], T


def jacobian(robot: Robot, q: object, frame: str = "base") -> np.ndarray:
    """Geometric Jacobian of the tool point.

    Parameters
    ----------
    robot : Robot
    q : array_like, shape (n,) or (N, n)
    frame : {"base", "tool"}
        Express the velocities in the world (base) frame or in the tool frame.

    Returns
    -------
    ndarray, shape (6, n) or (N, 6, n)
    """
    # hot path: two attribute tests (the compiled entry is called directly, without numba's
    # dispatch: only float64 with one axis may reach it; anything but an ndarray is refused
    # there with a TypeError), one allocation, one compiled call
    # whose status code says whether q was valid (length, strides, finiteness: checked
    # inside); anything else (including the path without numba, whose stand-in returns
    # NO_KERNEL) takes the checking path below
    try:
        if q.dtype is _F64 and q.ndim == 1 and frame == "base":  # type: ignore[attr-defined]
            c = robot.compiled
            J = _EMPTY(c.jac_shape)
            if not _ONE(q, c.jac_packed, J):
                return J
    except (AttributeError, TypeError):   # no dtype (a list), not an ndarray, not a Robot
        pass
    if frame not in ("base", "tool"):
        raise ParameterError(f"frame must be 'base' or 'tool', got {frame!r}")
    qa = check_q(robot, q)
    if _accel.ENABLED:
        return _compiled(robot, qa, frame)
    z, o, T = joint_axes(robot, qa)
    p = T[..., None, :3, 3]
    prism = robot.compiled.prismatic.astype(bool)
    lin = np.where(prism[:, None], z, np.cross(z, p - o))
    ang = np.where(prism[:, None], 0.0, z)
    J = np.concatenate([np.swapaxes(lin, -1, -2), np.swapaxes(ang, -1, -2)], axis=-2)
    if frame == "tool":
        Rt = np.swapaxes(T[..., :3, :3], -1, -2)
        J = np.concatenate([Rt @ J[..., :3, :], Rt @ J[..., 3:, :]], axis=-2)
    return J


def _load_kernel(q: np.ndarray, X: np.ndarray, J: np.ndarray) -> int:
    """Stand-in for the one-call kernel until the first call: import it (or, without
    numba, put :func:`_no_kernel` in its place) and run it."""
    global _ONE
    if not _accel.ENABLED:
        _ONE = _no_kernel
        return NO_KERNEL
    from armkit.kinematics._jac_kernels import jac_one

    _ONE = _accel.direct(jac_one)
    return int(jac_one(q, X, J))


def _no_kernel(q: np.ndarray, X: np.ndarray, J: np.ndarray) -> int:
    """The kernel's place without numba: always sends the call to the numpy path."""
    return NO_KERNEL


_EMPTY, _F64 = np.empty, np.dtype(np.float64)
_ONE: Any = _load_kernel


def _compiled(robot: Robot, qa: np.ndarray, frame: str) -> np.ndarray:
    """The Jacobian from the compiled fk + Jacobian kernel (same maths as the numpy path)."""
    from armkit.kinematics import _jac_kernels as K

    c = robot.compiled
    n = c.n
    Q = np.ascontiguousarray(qa.reshape(-1, n))
    T = np.empty((Q.shape[0], 4, 4))
    J = np.empty((Q.shape[0], 6, n))
    _accel.run_rows(K.jac_rows, Q.shape[0],
                    (Q, c.joint_table, c.base_tool, c.modified, T, J),
                    min_rows=K.PARALLEL_MIN, chunk=K.CHUNK)
    if frame == "tool":
        Rt = np.swapaxes(T[:, :3, :3], -1, -2)
        J = np.concatenate([Rt @ J[:, :3, :], Rt @ J[:, 3:, :]], axis=-2)
    return J[0] if qa.ndim == 1 else J

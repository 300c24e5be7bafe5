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

from typing import TYPE_CHECKING

import numpy as np

from armkit import _accel
from armkit.errors import ParameterError
from armkit.kinematics.check import check_q
from armkit.kinematics.fk import link_matrices

if TYPE_CHECKING:  # pragma: no cover
    from armkit.model.robot import Robot


def joint_axes(robot: "Robot", q: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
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


_HOT: list[object] = []


def _load_hot() -> None:
    """Bind the compiled kernel once (an import costs ~0.5 us)."""
    from armkit.kinematics._jac_kernels import jac_one

    _HOT.append(jac_one)


def jacobian(robot: "Robot", q: object, frame: str = "base") -> np.ndarray:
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
    if frame not in ("base", "tool"):
        raise ParameterError(f"frame must be 'base' or 'tool', got {frame!r}")
    if (_accel.ENABLED and frame == "base" and type(q) is np.ndarray and q.ndim == 1
            and q.dtype == np.float64 and q.shape[0] == robot.n and q.flags.c_contiguous):
        # hot path: one compiled call, finiteness checked inside the kernel
        if not _HOT:
            _load_hot()
        c = robot.compiled
        T = np.empty((4, 4))
        J = np.empty((6, c.n))
        if _HOT[0](q, c.joint_table, c.base_tool, c.modified, T, J):  # type: ignore
            return J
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


def _compiled(robot: "Robot", qa: np.ndarray, frame: str) -> np.ndarray:
    """The Jacobian from the compiled fk + Jacobian kernel (same maths as the numpy path)."""
    from armkit.kinematics import _jac_kernels as K

    c = robot.compiled
    n = c.n
    Q = np.ascontiguousarray(qa.reshape(-1, n))
    T = np.empty((Q.shape[0], 4, 4))
    J = np.empty((Q.shape[0], 6, n))
    K.jac_many(Q, c.joint_table, c.base_tool, c.modified, T, J)
    if frame == "tool":
        Rt = np.swapaxes(T[:, :3, :3], -1, -2)
        J = np.concatenate([Rt @ J[:, :3, :], Rt @ J[:, 3:, :]], axis=-2)
    return J[0] if qa.ndim == 1 else J

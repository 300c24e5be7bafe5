"""Forward kinematics: A matrices, T = base . A1 ... An . tool, link frames; batched.

>>> import numpy as np
>>> from armkit.models import get
>>> r = get("planar2")
>>> fk(r, [0.0, 0.0])[:3, 3]
array([2., 0., 0.])
>>> fk(r, np.zeros((5, 2))).shape
(5, 4, 4)
"""
from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from armkit.errors import ParameterError, ShapeError
from armkit.kinematics import _fk_kernels as K
from armkit.kinematics.check import check_q, nonfinite

if TYPE_CHECKING:  # pragma: no cover
    from armkit.model.robot import Robot

_F64 = np.dtype(np.float64)


def fk(robot: "Robot", q: object) -> np.ndarray:
    """T = base . A1(q1) ... An(qn) . tool.

    Parameters
    ----------
    q : array_like, shape (n,) or (N, n)

    Returns
    -------
    ndarray, shape (4, 4) or (N, 4, 4)
    """
    p = robot._p
    # fast path: checks fused into the kernel (shape here, finiteness inside)
    if type(q) is not np.ndarray or q.dtype != _F64:
        try:
            q = np.asarray(q, dtype=np.float64)
        except (TypeError, ValueError):
            raise ShapeError(f"q: expected {robot.n} joint values for {robot.name}, got "
                             f"{q!r}") from None
    if q.ndim == 1 and q.shape[0] == robot.n:
        T, ok = K.fk_one(q, p.a, p.ca, p.sa, p.d, p.theta, p.offset, p.prismatic, p.modified,
                         p.base, p.tool)
    elif q.ndim == 2 and q.shape[1] == robot.n:
        T, ok = K.fk_many(np.ascontiguousarray(q), p.a, p.ca, p.sa, p.d, p.theta, p.offset,
                          p.prismatic, p.modified, p.base, p.tool)
    else:
        check_q(robot, q)  # raises with the standard message
        raise AssertionError("unreachable")  # pragma: no cover
    if not ok:
        raise nonfinite("q", q)
    return T


def link_matrices(robot: "Robot", q: np.ndarray) -> np.ndarray:
    """A_i(q_i) for every link: q (..., n) -> (..., n, 4, 4) (vectorised numpy)."""
    p = robot._p
    th = np.where(p.prismatic > 0.5, p.theta, p.theta + q + p.offset)
    dd = np.where(p.prismatic > 0.5, p.d + q + p.offset, p.d)
    ct, st = np.cos(th), np.sin(th)
    ca = np.broadcast_to(p.ca, th.shape)
    sa = np.broadcast_to(p.sa, th.shape)
    a = np.broadcast_to(p.a, th.shape)
    A = np.zeros(th.shape + (4, 4))
    if p.modified:
        A[..., 0, 0], A[..., 0, 1], A[..., 0, 3] = ct, -st, a
        A[..., 1, 0], A[..., 1, 1], A[..., 1, 2], A[..., 1, 3] = st * ca, ct * ca, -sa, -sa * dd
        A[..., 2, 0], A[..., 2, 1], A[..., 2, 2], A[..., 2, 3] = st * sa, ct * sa, ca, ca * dd
    else:
        A[..., 0, 0], A[..., 0, 1], A[..., 0, 2], A[..., 0, 3] = ct, -st * ca, st * sa, a * ct
        A[..., 1, 0], A[..., 1, 1], A[..., 1, 2], A[..., 1, 3] = st, ct * ca, -ct * sa, a * st
        A[..., 2, 1], A[..., 2, 2], A[..., 2, 3] = sa, ca, dd
    A[..., 3, 3] = 1.0
    return A


def link_transform(robot: "Robot", i: int, qi: float) -> np.ndarray:
    """Link i's A matrix (i = 1..n, as in the notes) at joint value qi; shape (4, 4)."""
    if not isinstance(i, (int, np.integer)) or not 1 <= i <= robot.n:
        raise ParameterError(f"link index must be an integer from 1 to {robot.n}, got {i!r}")
    try:
        v = float(qi)  # type: ignore[arg-type]
    except (TypeError, ValueError):
        raise ShapeError(f"qi: expected one joint value, got {qi!r}") from None
    if not np.isfinite(v):
        raise nonfinite("qi", v)
    q = np.zeros(robot.n)
    q[i - 1] = v
    return link_matrices(robot, q)[i - 1]


def link_poses(robot: "Robot", q: object) -> np.ndarray:
    """The base frame then the frame of each link: (n + 1, 4, 4), or (N, n + 1, 4, 4).

    The tool transform is not applied (the last entry is base . A1 ... An).
    """
    a = check_q(robot, q)
    A = link_matrices(robot, a)
    out = np.empty(a.shape[:-1] + (robot.n + 1, 4, 4))
    out[..., 0, :, :] = robot.base
    for i in range(robot.n):
        out[..., i + 1, :, :] = out[..., i, :, :] @ A[..., i, :, :]
    return out

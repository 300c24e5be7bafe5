"""Flat numpy arrays of a robot's kinematic parameters, made once per Robot (private).

The hot kernels (fk, Jacobian, dynamics) read these instead of walking Link objects.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:  # pragma: no cover
    from armkit.model.robot import Robot


@dataclass(frozen=True)
class KinematicParams:
    """Per-joint arrays, shape (n,): a, alpha (with cos/sin), d, theta, offset, prismatic
    flag; ``modified`` for the modified-DH convention; base and tool (4, 4)."""

    a: np.ndarray
    alpha: np.ndarray
    ca: np.ndarray
    sa: np.ndarray
    d: np.ndarray
    theta: np.ndarray
    offset: np.ndarray
    prismatic: np.ndarray  # float 0/1
    modified: bool
    base: np.ndarray
    tool: np.ndarray
    base_is_identity: bool
    tool_is_identity: bool

    @classmethod
    def of(cls, robot: "Robot") -> "KinematicParams":
        L = robot.links
        alpha = np.array([lk.alpha for lk in L])
        ca, sa = np.cos(alpha), np.sin(alpha)
        # exact zeros for the quarter turns the tables use
        ca[np.abs(ca) < 1e-15] = 0.0
        sa[np.abs(sa) < 1e-15] = 0.0
        arrays = dict(
            a=np.array([lk.a for lk in L]), alpha=alpha, ca=ca, sa=sa,
            d=np.array([lk.d for lk in L]), theta=np.array([lk.theta for lk in L]),
            offset=np.array([lk.offset for lk in L]),
            prismatic=np.array([0.0 if lk.revolute else 1.0 for lk in L]),
        )
        for v in arrays.values():
            v.setflags(write=False)
        return cls(modified=robot.convention == "modified", base=robot.base, tool=robot.tool,
                   base_is_identity=bool(np.array_equal(robot.base, np.eye(4))),
                   tool_is_identity=bool(np.array_equal(robot.tool, np.eye(4))), **arrays)

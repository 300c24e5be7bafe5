"""Kinetic and potential energy of the arm (for checks of the dynamics and for users).

K = 1/2 qd^T M(q) qd (M with the motor inertia G^2 Jm, i.e. the rotors' energy too);
P = -sum_i m_i g . c_i with c_i the world position of link i's centre of mass (zero at the
world origin). In free motion without friction K + P is constant.

>>> import numpy as np
>>> from armkit.models import get
>>> r = get("planar2")
>>> float(potential_energy(r, [np.pi / 2, 0.0]))   # both rods straight up: 1*9.81*0.5 + 1*9.81*1.5
19.62
>>> float(kinetic_energy(r, [0.0, 0.0], [1.0, 0.0]).round(6))   # rigid 2 m rod about its end
1.333333
"""
from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from armkit.dynamics._params import C_M, C_R, params
from armkit.dynamics.rne import _states, mass_matrix

if TYPE_CHECKING:  # pragma: no cover
    from armkit.model.robot import Robot


def kinetic_energy(robot: Robot, q: object, qd: object, *, payload: object = None,
                   motor_inertia: bool = True) -> np.ndarray:
    """1/2 qd^T M(q) qd (J); q, qd of shape (n,) or (N, n) -> () or (N,)."""
    a, b = _states(robot, ("q", "qd"), (q, qd))
    M = mass_matrix(robot, a, payload=payload, motor_inertia=motor_inertia)
    return 0.5 * np.einsum("...i,...ij,...j->...", b, M, b)


def potential_energy(robot: Robot, q: object, *, gravity: object = None,
                     payload: object = None) -> np.ndarray:
    """-sum m_i g . c_i (J), world frame; q of shape (n,) or (N, n) -> () or (N,)."""
    (a,) = _states(robot, ("q",), (q,))
    P = params(robot, payload=payload)
    g = robot.gravity if gravity is None else np.asarray(gravity, dtype=np.float64)
    T = robot.link_poses(a)[..., 1:, :, :]              # (..., n, 4, 4)
    n = robot.n
    c = np.einsum("...ij,...j->...i", T[..., :3, :3], P[:n, C_R:C_R + 3]) + T[..., :3, 3]
    return -np.einsum("i,...ij,j->...", P[:n, C_M], c, g)


def mechanical_energy(robot: Robot, q: object, qd: object, *, gravity: object = None,
                      payload: object = None, motor_inertia: bool = True) -> np.ndarray:
    """Kinetic plus potential energy (J); q, qd of shape (n,) or (N, n) -> () or (N,).

    Constant in free motion without friction; with friction it can only fall.

    >>> from armkit.models import get
    >>> round(float(mechanical_energy(get("planar2"), [np.pi / 2, 0.0], [0.0, 0.0])), 2)
    19.62
    """
    return kinetic_energy(robot, q, qd, payload=payload, motor_inertia=motor_inertia) \
        + potential_energy(robot, q, gravity=gravity, payload=payload)

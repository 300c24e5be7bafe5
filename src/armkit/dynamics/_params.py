"""Flat per-link dynamic parameters for the compiled kernels, made once per robot (private).

They are built from the robot's compiled record (:mod:`armkit.model.compiled`: its DH and
inertial arrays) and kept in that record's slot ``dynamics``.

One float64 array ``P`` of shape (n + 1, NCOL) per robot (and per option set); the kernels
read nothing else. Row n holds gravity in the base frame (columns 0..2). Link row columns
(link frame quantities, SI):

==========  =========================================================================
0..7        a, cos(alpha), sin(alpha), d, theta, offset, prismatic (0/1), modified (0/1)
8           mass m
9..11       centre of mass r (link frame)
12..17      inertia about the centre of mass, link axes: Ixx, Iyy, Izz, Ixy, Ixz, Iyz
18          motor inertia reflected to the joint, G^2 Jm
19          viscous friction reflected to the joint, G^2 B
20, 21      Coulomb friction reflected to the joint, |G| Tc[0] (qd > 0), |G| Tc[1] (qd < 0)
==========  =========================================================================

A payload (mass and centre of mass at the tool, optionally its own inertia) is merged into
the last link's rigid body (parallel-axis theorem), so every kernel handles it for free.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np

from armkit.errors import ParameterError, ShapeError

if TYPE_CHECKING:  # pragma: no cover
    from armkit.model.robot import Robot

NCOL = 22
C_M, C_R, C_I, C_JM, C_B, C_TCP, C_TCN = 8, 9, 12, 18, 19, 20, 21


@dataclass(frozen=True)
class Payload:
    """A rigid payload carried at the tool.

    Attributes
    ----------
    mass : float
        kg (>= 0).
    com : ndarray, shape (3,)
        Centre of mass in the tool frame (m); default the tool-frame origin.
    inertia : ndarray, shape (3, 3)
        Inertia about the payload's centre of mass, tool-frame axes (kg m^2); default zero
        (a point mass).

    >>> Payload(2.0, (0, 0, 0.1)).mass
    2.0
    """

    mass: float
    com: Any = (0.0, 0.0, 0.0)
    inertia: Any = field(default=None)

    def __post_init__(self) -> None:
        try:
            m = float(self.mass)
            c = np.array(self.com, dtype=np.float64)
            inertia = np.zeros((3, 3)) if self.inertia is None else np.array(
                self.inertia, dtype=np.float64)
        except (TypeError, ValueError):
            raise ParameterError(f"payload: expected mass (kg), com (3,) and optional inertia "
                                 f"(3, 3); got {self.mass!r}, {self.com!r}, "
                                 f"{self.inertia!r}") from None
        if not np.isfinite(m) or m < 0:
            raise ParameterError(f"payload mass: expected a finite number >= 0 kg, got {m}")
        if c.shape != (3,) or not np.isfinite(c).all():
            raise ShapeError(f"payload com: expected 3 finite numbers (m, tool frame), got "
                             f"{self.com!r}")
        if inertia.shape != (3, 3) or not np.isfinite(inertia).all() or not np.allclose(
                inertia, inertia.T, atol=1e-12):
            raise ShapeError(f"payload inertia: expected a finite symmetric 3x3 matrix, got "
                             f"{self.inertia!r}")
        c.setflags(write=False)
        inertia.setflags(write=False)
        object.__setattr__(self, "mass", m)
        object.__setattr__(self, "com", c)
        object.__setattr__(self, "inertia", inertia)


def as_payload(x: object) -> Payload | None:
    """None, a :class:`Payload`, a mass, or a (mass, com[, inertia]) tuple -> Payload."""
    if x is None or isinstance(x, Payload):
        return x
    if isinstance(x, (int, float, np.floating, np.integer)):
        return Payload(float(x))
    if isinstance(x, dict):
        return Payload(**x)
    try:
        return Payload(*x)  # type: ignore[misc]
    except TypeError:
        raise ParameterError(f"payload: expected a Payload, a mass, or (mass, com[, inertia]);"
                             f" got {x!r}") from None


def _build(robot: Robot, friction: bool, motor_inertia: bool,
           payload: Payload | None) -> np.ndarray:
    c = robot.compiled
    n = c.n
    P = np.zeros((n + 1, NCOL))
    P[:n, 0], P[:n, 1], P[:n, 2], P[:n, 3] = c.a, c.ca, c.sa, c.d
    P[:n, 4], P[:n, 5], P[:n, 6] = c.theta, c.offset, c.prismatic
    P[:n, 7] = 1.0 if c.modified else 0.0
    P[n, :3] = gravity_in_base(robot, None)
    I = c.inertia
    P[:n, C_M] = c.mass
    P[:n, C_R:C_R + 3] = c.com
    P[:n, C_I:C_I + 6] = np.stack([I[:, 0, 0], I[:, 1, 1], I[:, 2, 2], I[:, 0, 1], I[:, 0, 2],
                                   I[:, 1, 2]], axis=1)
    if motor_inertia:
        P[:n, C_JM] = c.G * c.G * c.Jm
    if friction:
        P[:n, C_B] = c.G * c.G * c.B
        P[:n, C_TCP] = np.abs(c.G) * c.Tc[:, 0]
        P[:n, C_TCN] = np.abs(c.G) * c.Tc[:, 1]
    if payload is not None and payload.mass > 0:
        # payload COM and inertia into the last link frame, then combine rigid bodies
        Rt, pt = robot.tool[:3, :3], robot.tool[:3, 3]
        cp = Rt @ payload.com + pt
        Ip = Rt @ payload.inertia @ Rt.T
        m1, r1 = P[n - 1, C_M], P[n - 1, C_R:C_R + 3].copy()
        I1 = c.inertia[n - 1]
        m2 = payload.mass
        m = m1 + m2
        rc = (m1 * r1 + m2 * cp) / m

        def shift(mass: float, d: np.ndarray) -> np.ndarray:
            return mass * (d @ d * np.eye(3) - np.outer(d, d))

        Ic = I1 + shift(m1, r1 - rc) + Ip + shift(m2, cp - rc)
        P[n - 1, C_M] = m
        P[n - 1, C_R:C_R + 3] = rc
        P[n - 1, C_I:C_I + 6] = (Ic[0, 0], Ic[1, 1], Ic[2, 2], Ic[0, 1], Ic[0, 2], Ic[1, 2])
    return P  # writeable: numba types read-only arrays differently


def gravity_in_base(robot: Robot, gravity: object) -> np.ndarray:
    """Gravity (world frame, m/s^2) expressed in the robot's base frame, shape (3,)."""
    if gravity is None:
        g = robot.gravity
    else:
        try:
            g = np.asarray(gravity, dtype=np.float64)
        except (TypeError, ValueError):
            raise ShapeError(f"gravity: expected 3 numbers (m/s^2), got {gravity!r}") from None
        if g.shape != (3,) or not np.isfinite(g).all():
            raise ShapeError(f"gravity: expected 3 finite numbers (m/s^2), got {gravity!r}")
    out = np.ascontiguousarray(robot.base[:3, :3].T @ g)
    return out


def with_gravity(robot: Robot, P: np.ndarray, gravity: object) -> np.ndarray:
    """P with its gravity row replaced (gravity in the world frame; None keeps P)."""
    if gravity is None:
        return P
    out = P.copy()
    out[-1, :3] = gravity_in_base(robot, gravity)
    return out


class Entry:
    """The parameter packs of one robot: ``P`` with friction and motor inertia, and the
    variants without (by (friction, motor_inertia)); kept in its compiled record."""

    __slots__ = ("P", "variants")

    def __init__(self, robot: Robot) -> None:
        self.P = _build(robot, True, True, None)
        self.variants: dict[tuple[bool, bool], np.ndarray] = {}


def entry(robot: Robot) -> Entry:
    """The parameter packs of ``robot`` (built on first use, kept in the slot
    ``dynamics`` of ``robot.compiled``)."""
    try:
        e = robot.compiled.derived.dynamics
    except AttributeError:
        from armkit.model.robot import Robot

        if not isinstance(robot, Robot):
            raise ParameterError(f"robot: expected an armkit Robot, got "
                                 f"{type(robot).__name__}") from None
        raise
    if e is None:
        e = robot.compiled.slot("dynamics", Entry, robot)
    return e  # type: ignore[no-any-return]


def params(robot: Robot, *, friction: bool = True, motor_inertia: bool = True,
           payload: object = None, gravity: object = None) -> np.ndarray:
    """The (n + 1, NCOL) parameter array for these options (cached unless there is a
    payload or a gravity other than the robot's)."""
    return with_gravity(robot, _params(robot, friction, motor_inertia, payload), gravity)


def _params(robot: Robot, friction: bool, motor_inertia: bool,
            payload: object) -> np.ndarray:
    e = entry(robot)
    pl = as_payload(payload)
    if pl is None or pl.mass == 0.0:
        if friction and motor_inertia:
            return e.P
        key = (bool(friction), bool(motor_inertia))
        P = e.variants.get(key)
        if P is None:
            P = e.variants[key] = _build(robot, *key, None)
        return P
    return _build(robot, bool(friction), bool(motor_inertia), pl)

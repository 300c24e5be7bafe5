"""Joint-space controllers to plug into :func:`armkit.simulate` as ``torque=``.

Each is a frozen callable ``(t, q, qd) -> tau`` that tracks a reference: a trajectory
(any callable ``t -> (q_d, qd_d, qdd_d)``, such as an ``armkit.trajectory`` Trajectory) or a
fixed set point (an array of n joint values).

* :class:`PDGravity`: tau = Kp (q_d - q) + Kd (qd_d - qd) + g(q)
  (PD with gravity compensation; with a set point it converges to it exactly).
* :class:`ComputedTorque`: tau = M(q) (qdd_d + Kp e + Kd e') + h(q, qd), computed as one
  Newton-Euler call ``inverse_dynamics(q, qd, qdd_d + Kp e + Kd e')``: with a perfect model
  the error obeys e'' + Kd e' + Kp e = 0.

>>> import numpy as np, armkit
>>> r = armkit.models.get("planar2")
>>> ctl = PDGravity(r, [0.5, -0.5], kp=100.0, kd=20.0)
>>> run = armkit.simulate(r, [0.0, 0.0], [0.0, 0.0], t_end=3.0, dt=0.002, torque=ctl)
>>> bool(np.allclose(run.q[-1], [0.5, -0.5], atol=1e-3))
True
"""
from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from armkit.dynamics.rne import gravity_torque, inverse_dynamics
from armkit.errors import ParameterError, ShapeError

if TYPE_CHECKING:  # pragma: no cover
    from armkit.model.robot import Robot

Reference = Callable[[float], Any]


def _gain(x: object, n: int, name: str) -> np.ndarray:
    try:
        g = np.broadcast_to(np.asarray(x, dtype=np.float64), (n,)).copy()
    except (TypeError, ValueError):
        raise ShapeError(f"{name}: expected a number or {n} numbers, got {x!r}") from None
    if not np.isfinite(g).all() or (g < 0).any():
        raise ParameterError(f"{name}: expected finite gains >= 0, got {g.tolist()}")
    return g


def _reference(ref: object, n: int) -> Reference:
    if callable(ref):
        return ref  # type: ignore[return-value]
    try:
        qd = np.asarray(ref, dtype=np.float64)
    except (TypeError, ValueError):
        qd = None
    if qd is None or qd.shape != (n,) or not np.isfinite(qd).all():
        raise ParameterError(f"reference: expected a callable t -> (q_d, qd_d, qdd_d) or {n} "
                             f"finite joint values, got {ref!r}")
    z = np.zeros(n)
    return lambda t: (qd, z, z)


def _desired(ref: Reference, t: float, n: int) -> tuple[np.ndarray, ...]:
    out = ref(t)
    try:
        q, v, a = (np.asarray(x, dtype=np.float64).reshape(n) for x in out)
    except (TypeError, ValueError):
        raise ShapeError(f"reference({t}): expected (q_d, qd_d, qdd_d), each {n} values") \
            from None
    return q, v, a


@dataclass(frozen=True)
class _Tracking:
    """The fields both controllers share: the robot, the reference and the gains (checked
    and broadcast to (n,) once)."""

    robot: Robot
    reference: Any
    kp: Any = 100.0
    kd: Any = 20.0

    def __post_init__(self) -> None:
        n = self.robot.n
        object.__setattr__(self, "kp", _gain(self.kp, n, "kp"))
        object.__setattr__(self, "kd", _gain(self.kd, n, "kd"))
        object.__setattr__(self, "_ref", _reference(self.reference, n))


@dataclass(frozen=True)
class PDGravity(_Tracking):
    """PD control with gravity compensation: ``tau = Kp e + Kd e' + g(q)``.

    Parameters
    ----------
    robot : Robot
    reference : callable t -> (q_d, qd_d, qdd_d), or array (n,)
    kp, kd : float or array (n,)
        Proportional (N m / rad) and derivative (N m s / rad) gains.
    """

    def __call__(self, t: float, q: np.ndarray, qd: np.ndarray) -> np.ndarray:
        qr, vr, _ = _desired(self._ref, t, self.robot.n)  # type: ignore[attr-defined]
        return self.kp * (qr - q) + self.kd * (vr - qd) + gravity_torque(self.robot, q)


@dataclass(frozen=True)
class ComputedTorque(_Tracking):
    """Computed-torque (inverse dynamics) control:
    ``tau = M(q) (qdd_d + Kp e + Kd e') + h(q, qd)``.

    Parameters
    ----------
    robot : Robot
        The model used by the controller (it may differ from the simulated robot, e.g.
        without the payload, to study model error).
    reference : callable t -> (q_d, qd_d, qdd_d), or array (n,)
    kp, kd : float or array (n,)
        Gains of the error dynamics e'' + Kd e' + Kp e = 0 (1/s^2 and 1/s).
    """

    def __call__(self, t: float, q: np.ndarray, qd: np.ndarray) -> np.ndarray:
        qr, vr, ar = _desired(self._ref, t, self.robot.n)  # type: ignore[attr-defined]
        a = ar + self.kp * (qr - q) + self.kd * (vr - qd)
        return inverse_dynamics(self.robot, q, qd, a)

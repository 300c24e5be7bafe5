"""Simulate a robot's motion under joint torques: fixed-step RK4 or adaptive (scipy).

>>> import numpy as np
>>> import armkit
>>> r = armkit.models.get("planar2")
>>> run = armkit.simulate(r, [0.0, 0.0], [0.0, 0.0], t_end=0.5, dt=0.01)   # falls freely
>>> run.ok, run.q.shape
(True, (51, 2))
>>> bool(run.q[-1, 0] < 0)            # gravity is along -y: the arm swings down
True
"""
from __future__ import annotations

import enum
import math
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np

from armkit.dynamics import _kernels as K
from armkit.dynamics._kernels import rk4_const
from armkit.dynamics.rne import _P, _states
from armkit.errors import NoSolutionError, ParameterError, ShapeError

if TYPE_CHECKING:  # pragma: no cover
    from armkit.model.robot import Robot

Torque = Callable[[float, np.ndarray, np.ndarray], Any]


class SimStatus(enum.Enum):
    """How a simulation ended."""

    COMPLETED = "completed"
    #: the state stopped being finite (or the mass matrix stopped being positive definite)
    DIVERGED = "diverged"
    #: the adaptive solver gave up (step size too small, ...)
    SOLVER_FAILED = "solver failed"


@dataclass(frozen=True)
class SimResult:
    """Samples of a simulated motion.

    Attributes
    ----------
    t : ndarray, shape (K,)
        Sample times (s), from 0 to ``t_end`` in steps of ``dt``.
    q, qd : ndarray, shape (K, n)
        Joint positions and velocities at the samples.
    tau : ndarray, shape (K, n)
        The applied joint torque at each sample.
    status : SimStatus
    message : str
    method : str
        ``"rk4"`` or ``"adaptive"``.
    """

    t: np.ndarray
    q: np.ndarray
    qd: np.ndarray
    tau: np.ndarray
    status: SimStatus
    message: str = ""
    method: str = "rk4"
    nfev: int = field(default=0, compare=False)

    @property
    def ok(self) -> bool:
        """True when the run reached ``t_end``."""
        return self.status is SimStatus.COMPLETED

    def raise_if_failed(self) -> SimResult:
        """Return self, or raise :class:`~armkit.errors.NoSolutionError` if not ok."""
        if not self.ok:
            raise NoSolutionError(f"simulation {self.status.value}: {self.message}", self)
        return self


def _grid(t_end: float, dt: float) -> np.ndarray:
    try:
        t_end, dt = float(t_end), float(dt)
    except (TypeError, ValueError):
        raise ParameterError(f"t_end and dt: expected numbers (s), got {t_end!r}, "
                             f"{dt!r}") from None
    if not (math.isfinite(t_end) and t_end > 0):
        raise ParameterError(f"t_end: expected a positive time (s), got {t_end}")
    if not (math.isfinite(dt) and 0 < dt <= t_end):
        raise ParameterError(f"dt: expected a step in (0, t_end = {t_end}] s, got {dt}")
    steps = math.ceil(t_end / dt - 1e-9)
    t = np.arange(steps + 1) * dt
    t[-1] = t_end
    return t


def _torque_fn(robot: Robot, torque: object) -> tuple[Torque | None, np.ndarray | None]:
    """(callable, None) or (None, constant vector)."""
    if torque is None:
        return None, np.zeros(robot.n)
    if callable(torque):
        return torque, None
    try:
        tau = np.array(torque, dtype=np.float64)
    except (TypeError, ValueError):
        raise ParameterError(f"torque: expected None, a callable (t, q, qd) -> tau or {robot.n}"
                             f" numbers, got {torque!r}") from None
    if tau.shape != (robot.n,) or not np.isfinite(tau).all():
        raise ShapeError(f"torque: expected {robot.n} finite joint torques, got {torque!r}")
    return None, tau


def _call(fn: Torque, t: float, q: np.ndarray, qd: np.ndarray, n: int) -> np.ndarray:
    tau = fn(t, q, qd)
    if type(tau) is not np.ndarray or tau.dtype != np.float64 or tau.shape != (n,):
        tau = np.asarray(tau, dtype=np.float64)
        if tau.shape != (n,):
            raise ShapeError(f"torque callable: expected it to return {n} joint torques, got "
                             f"shape {tau.shape}")
        tau = np.ascontiguousarray(tau)
    return tau


def simulate(robot: Robot, q0: object, qd0: object, *, t_end: float, dt: float,
             torque: object = None, method: str = "rk4", rtol: float = 1e-9,
             atol: float = 1e-11, max_step: float | None = None, gravity: object = None,
             payload: object = None, friction: bool = True,
             motor_inertia: bool = True) -> SimResult:
    """Integrate M(q) qdd + h(q, qd) = tau from (q0, qd0) for ``t_end`` seconds.

    Parameters
    ----------
    robot : Robot
    q0, qd0 : array_like, shape (n,)
        Initial joint positions and velocities.
    t_end, dt : float
        Duration and sample step (s). RK4 integrates with step ``dt``; the adaptive method
        chooses its own steps and reports the state at the same sample times.
    torque : None, array_like (n,), or callable ``(t, q, qd) -> tau``
        None is free motion (zero torque); a vector is held constant; a callable is
        evaluated at every RK4 stage (see :mod:`armkit.dynamics.control` for ready
        controllers).
    method : {"rk4", "adaptive"}
        Fixed-step classical Runge-Kutta, or scipy's ``solve_ivp`` (DOP853) with ``rtol``,
        ``atol`` and ``max_step``.
    gravity, payload, friction, motor_inertia
        As for :func:`armkit.dynamics.inverse_dynamics`.

    Returns
    -------
    SimResult
        ``.t`` (K,), ``.q``, ``.qd``, ``.tau`` (K, n), ``.status``; a run whose state stops
        being finite ends early with status DIVERGED.
    """
    (q0a, qd0a) = _states(robot, ("q0", "qd0"), (q0, qd0))
    if q0a.ndim != 1:
        raise ShapeError(f"q0, qd0: expected one state of shape ({robot.n},), got "
                         f"{q0a.shape}")
    t = _grid(t_end, dt)
    fn, tau_c = _torque_fn(robot, torque)
    P = _P(robot, friction, motor_inertia, payload, gravity)
    if method == "rk4":
        if fn is None:
            return _rk4_const(q0a, qd0a, tau_c, P, t)  # type: ignore[arg-type]
        return _rk4_callable(robot, q0a, qd0a, fn, P, t)
    if method == "adaptive":
        return _adaptive(robot, q0a, qd0a, fn, tau_c, P, t, rtol, atol, max_step)
    raise ParameterError(f"method: expected 'rk4' or 'adaptive', got {method!r}")


def integrate_rk4(f: Callable[[float, np.ndarray], np.ndarray], y0: object,
                  t: object) -> np.ndarray:
    """Classical fixed-step Runge-Kutta for y' = f(t, y) on the sample times t; (K, m).

    A general helper for small ODEs (the robot path uses compiled kernels instead).

    >>> import numpy as np
    >>> y = integrate_rk4(lambda t, y: -y, [1.0], np.linspace(0, 1, 11))
    >>> round(float(y[-1, 0]), 6), round(float(np.exp(-1)), 6)
    (0.36788, 0.367879)
    """
    ts = np.asarray(t, dtype=np.float64)
    y_0 = np.asarray(y0, dtype=np.float64)
    Y = np.empty((ts.shape[0],) + y_0.shape)
    Y[0] = y_0
    for k in range(ts.shape[0] - 1):
        h = ts[k + 1] - ts[k]
        y = Y[k]
        k1 = f(ts[k], y)
        k2 = f(ts[k] + h / 2, y + h / 2 * k1)
        k3 = f(ts[k] + h / 2, y + h / 2 * k2)
        k4 = f(ts[k] + h, y + h * k3)
        Y[k + 1] = y + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    return Y


def _rk4_const(q0: np.ndarray, qd0: np.ndarray, tau: np.ndarray, P: np.ndarray,
               t: np.ndarray) -> SimResult:
    n = q0.shape[0]
    Q = np.empty((t.shape[0], n))
    QD = np.empty((t.shape[0], n))
    k = int(rk4_const(q0, qd0, tau, P, t, Q, QD))
    status, msg = SimStatus.COMPLETED, ""
    if k < t.shape[0]:
        status = SimStatus.DIVERGED
        msg = f"the state stopped being finite after t = {t[k - 1]:.6g} s"
    return SimResult(t[:k], Q[:k], QD[:k], np.broadcast_to(tau, (k, n)).copy(), status, msg,
                     "rk4", 4 * (k - 1))


def _rk4_callable(robot: Robot, q0: np.ndarray, qd0: np.ndarray, fn: Torque,
                  P: np.ndarray, t: np.ndarray) -> SimResult:
    n = robot.n
    Kt = t.shape[0]
    Q = np.empty((Kt, n))
    QD = np.empty((Kt, n))
    TAU = np.zeros((Kt, n))
    Q[0], QD[0] = q0, qd0
    fd1 = K.fd_one

    def fd(q: np.ndarray, v: np.ndarray, tau: np.ndarray, P: np.ndarray) -> np.ndarray:
        out = np.empty(n)
        fd1(q, v, tau, P, out)
        return out

    status, msg = SimStatus.COMPLETED, ""
    k = 0
    try:
        for k in range(Kt - 1):
            h = t[k + 1] - t[k]
            h2 = 0.5 * h
            x, v = Q[k], QD[k]
            tm = t[k] + h2
            tau = _call(fn, t[k], x, v, n)
            TAU[k] = tau
            a1 = fd(x, v, tau, P)
            q2 = x + h2 * v
            v2 = v + h2 * a1
            a2 = fd(q2, v2, _call(fn, tm, q2, v2, n), P)
            q3 = x + h2 * v2
            v3 = v + h2 * a2
            a3 = fd(q3, v3, _call(fn, tm, q3, v3, n), P)
            q4 = x + h * v3
            v4 = v + h * a3
            a4 = fd(q4, v4, _call(fn, t[k + 1], q4, v4, n), P)
            Q[k + 1] = x + (h / 6.0) * (v + 2.0 * (v2 + v3) + v4)
            QD[k + 1] = v + (h / 6.0) * (a1 + 2.0 * (a2 + a3) + a4)
        k = Kt - 1
        TAU[k] = _call(fn, t[k], Q[k], QD[k], n)
    except ValueError as exc:  # non-finite state or torque, or M not positive definite
        if isinstance(exc, ShapeError):
            raise
        status = SimStatus.DIVERGED
        msg = f"stopped at t = {t[k]:.6g} s: {exc}"
    K_ = k + 1
    return SimResult(t[:K_], Q[:K_], QD[:K_], TAU[:K_], status, msg, "rk4", 4 * k)


def _adaptive(robot: Robot, q0: np.ndarray, qd0: np.ndarray, fn: Torque | None,
              tau_c: np.ndarray | None, P: np.ndarray, t: np.ndarray, rtol: float,
              atol: float, max_step: float | None) -> SimResult:
    from scipy.integrate import solve_ivp

    n = robot.n
    fd1 = K.fd_one

    def fd(q: np.ndarray, v: np.ndarray, tau: np.ndarray, P: np.ndarray) -> np.ndarray:
        out = np.empty(n)
        fd1(q, v, tau, P, out)
        return out

    def rhs(tt: float, y: np.ndarray) -> np.ndarray:
        q = np.ascontiguousarray(y[:n])
        qd = np.ascontiguousarray(y[n:])
        tau = tau_c if fn is None else _call(fn, tt, q, qd, n)
        return np.concatenate((qd, fd(q, qd, tau, P)))  # type: ignore[arg-type]

    kw: dict[str, Any] = {}
    if max_step is not None:
        kw["max_step"] = float(max_step)
    try:
        sol = solve_ivp(rhs, (0.0, float(t[-1])), np.concatenate((q0, qd0)), method="DOP853",
                        t_eval=t, rtol=rtol, atol=atol, **kw)
    except ValueError as exc:
        if isinstance(exc, ShapeError):
            raise
        return SimResult(t[:1], q0[None], qd0[None], np.zeros((1, n)), SimStatus.DIVERGED,
                         str(exc), "adaptive")
    Y = sol.y.T
    k = Y.shape[0]
    Q, QD = np.ascontiguousarray(Y[:, :n]), np.ascontiguousarray(Y[:, n:])
    if fn is None:
        TAU = np.broadcast_to(tau_c, (k, n)).copy()  # type: ignore[arg-type]
    else:
        TAU = np.array([_call(fn, float(ti), qi, vi, n) for ti, qi, vi in zip(sol.t, Q, QD)])
        TAU = TAU.reshape(k, n)
    status = SimStatus.COMPLETED if sol.success and k == t.shape[0] else \
        SimStatus.SOLVER_FAILED
    return SimResult(sol.t, Q, QD, TAU, status, "" if status is SimStatus.COMPLETED
                     else str(sol.message), "adaptive", int(sol.nfev))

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
from armkit.dynamics._params import C_TCN, C_TCP
from armkit.dynamics.friction import MAX_EVENTS_PER_STEP, Stiction, as_stiction
from armkit.dynamics.rne import _P, _states
from armkit.errors import NonFiniteError, NoSolutionError, ParameterError, ShapeError

if TYPE_CHECKING:  # pragma: no cover
    from armkit.model.robot import Robot

Torque = Callable[[float, np.ndarray, np.ndarray], Any]
Progress = Callable[[float, float], None]

#: the most samples a run records (``t_end / dt / record_every`` + 1); beyond it
#: :func:`simulate` refuses the call (about 100 bytes per sample and joint)
MAX_SAMPLES = 1_000_000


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
        Sample times (s), from 0 to ``t_end`` in steps of ``dt`` (every
        ``record_every``-th step and the last).
    q, qd : ndarray, shape (K, n)
        Joint positions and velocities at the samples.
    tau : ndarray, shape (K, n)
        The applied joint torque at each sample.
    status : SimStatus
    message : str
    method : str
        ``"rk4"`` or ``"adaptive"``.
    nfev : int
        Evaluations of the forward dynamics.
    steps : int
        Integration steps taken (RK4: the grid steps plus the cuts at friction events;
        adaptive: the solver's accepted steps over all its restarts).
    """

    t: np.ndarray
    q: np.ndarray
    qd: np.ndarray
    tau: np.ndarray
    status: SimStatus
    message: str = ""
    method: str = "rk4"
    nfev: int = field(default=0, compare=False)
    steps: int = field(default=0, compare=False)

    @property
    def ok(self) -> bool:
        """True when the run reached ``t_end``."""
        return self.status is SimStatus.COMPLETED

    def raise_if_failed(self) -> SimResult:
        """Return self, or raise :class:`~armkit.errors.NoSolutionError` if not ok."""
        if not self.ok:
            raise NoSolutionError(f"simulation {self.status.value}: {self.message}", self)
        return self


class _Grid:
    """The sample grid of a run: step k at k dt (the last at t_end), every ``every``-th
    step recorded (and the last), without building the whole grid."""

    def __init__(self, t_end: object, dt: object, every: object) -> None:
        try:
            t_end_f, dt_f = float(t_end), float(dt)  # type: ignore[arg-type]
        except (TypeError, ValueError):
            raise ParameterError(f"t_end and dt: expected numbers (s), got {t_end!r}, "
                                 f"{dt!r}") from None
        if not (math.isfinite(t_end_f) and t_end_f > 0):
            raise ParameterError(f"t_end: expected a positive time (s), got {t_end_f}")
        if not (math.isfinite(dt_f) and 0 < dt_f <= t_end_f):
            raise ParameterError(f"dt: expected a step in (0, t_end = {t_end_f}] s, got "
                                 f"{dt_f}")
        if isinstance(every, (bool, np.bool_)) or not isinstance(every, (int, np.integer)) \
                or every < 1:
            raise ParameterError(f"record_every: expected a whole number >= 1, got "
                                 f"{every!r}")
        self.t_end, self.dt, self.every = t_end_f, dt_f, int(every)
        self.steps = math.ceil(t_end_f / dt_f - 1e-9)
        self.recorded = self.steps // self.every + 1 + (1 if self.steps % self.every else 0)
        if self.recorded > MAX_SAMPLES:
            need = math.ceil(self.steps / (MAX_SAMPLES - 2))
            raise ParameterError(
                f"t_end {t_end_f:g} s at dt {dt_f:g} s gives {self.steps + 1:.4g} samples; "
                f"expected at most {MAX_SAMPLES:,} recorded samples (record_every or "
                f"--record-every >= {need}, or dt >= {t_end_f / (MAX_SAMPLES - 1):.3g} s)")

    def time(self, k: int) -> float:
        """The time of step k (s)."""
        return self.t_end if k >= self.steps else k * self.dt

    def times(self, k0: int, k1: int) -> np.ndarray:
        """The times of steps k0..k1 (inclusive)."""
        t = np.arange(k0, k1 + 1) * self.dt
        if k1 >= self.steps:
            t[-1] = self.t_end
        return t

    def next_kept(self, k: int) -> int:
        """The recorded step after step k (steps + 1 after the last)."""
        return self.steps + 1 if k >= self.steps else min(self.steps,
                                                          (k // self.every + 1) * self.every)

    def kept(self, k: int) -> bool:
        """True if step k is recorded."""
        return k % self.every == 0 or k == self.steps


def _grid(t_end: float, dt: float) -> np.ndarray:
    """Every sample time of a run of ``t_end`` s at step ``dt`` (within :data:`MAX_SAMPLES`)."""
    g = _Grid(t_end, dt, 1)
    return g.times(0, g.steps)


class _Record:
    """The recorded samples of a run (preallocated), and the last valid state."""

    def __init__(self, grid: _Grid, n: int) -> None:
        K = grid.recorded
        self.grid = grid
        self.t = np.empty(K)
        self.q = np.empty((K, n))
        self.qd = np.empty((K, n))
        self.tau = np.empty((K, n))
        self.m = 0
        self.k_last = -1
        self.last: tuple[float, np.ndarray, np.ndarray, np.ndarray] | None = None

    def put(self, k: int, t: float, q: np.ndarray, qd: np.ndarray, tau: np.ndarray) -> None:
        """Step k's state; kept if the grid records step k."""
        if self.grid.kept(k):
            m = self.m
            self.t[m] = t
            self.q[m] = q
            self.qd[m] = qd
            self.tau[m] = tau
            self.m = m + 1
            self.last = None
        else:
            self.last = (t, q, qd, tau)
        self.k_last = k

    def put_rows(self, k0: int, t: np.ndarray, Q: np.ndarray, QD: np.ndarray,
                 tau: np.ndarray) -> None:
        """Steps k0, k0 + 1, ... given as rows (a compiled chunk)."""
        ks = np.arange(k0, k0 + t.shape[0])
        sel = (ks % self.grid.every == 0) | (ks == self.grid.steps)
        c = int(np.count_nonzero(sel))
        m = self.m
        self.t[m:m + c] = t[sel]
        self.q[m:m + c] = Q[sel]
        self.qd[m:m + c] = QD[sel]
        self.tau[m:m + c] = tau
        self.m = m + c
        self.last = None if sel[-1] else (float(t[-1]), Q[-1].copy(), QD[-1].copy(), tau)
        self.k_last = int(ks[-1])

    def result(self, status: SimStatus, msg: str, method: str, nfev: int,
               steps: int) -> SimResult:
        if self.last is not None:  # a run that stopped between recorded steps
            t, q, qd, tau = self.last
            self.put(self.grid.steps, t, q, qd, tau)
        m = self.m
        return SimResult(self.t[:m].copy(), self.q[:m].copy(), self.qd[:m].copy(),
                         self.tau[:m].copy(), status, msg, method, nfev, steps)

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
             payload: object = None, friction: bool = True, motor_inertia: bool = True,
             stiction: object = True, record_every: int = 1,
             progress: Progress | None = None) -> SimResult:
    """Integrate M(q) qdd + h(q, qd) = tau from (q0, qd0) for ``t_end`` seconds.

    Parameters
    ----------
    robot : Robot
    q0, qd0 : array_like, shape (n,)
        Initial joint positions and velocities.
    t_end, dt : float
        Duration and sample step (s). RK4 integrates with step ``dt``; the adaptive method
        chooses its own steps and reports the state at the same sample times. A run
        records at most :data:`MAX_SAMPLES` samples (raise ``record_every`` or ``dt``
        beyond that).
    torque : None, array_like (n,), or callable ``(t, q, qd) -> tau``
        None is free motion (zero torque); a vector is held constant; a callable is
        evaluated at every RK4 stage (see :mod:`armkit.dynamics.control` for ready
        controllers).
    method : {"rk4", "adaptive"}
        Fixed-step classical Runge-Kutta, or scipy's DOP853 with ``rtol``, ``atol`` and
        ``max_step``.
    gravity, payload, friction, motor_inertia
        As for :func:`armkit.dynamics.inverse_dynamics`.
    stiction : bool or Stiction
        With ``friction``, joints with Coulomb friction stick at rest (Karnopp's model, see
        :mod:`armkit.dynamics.friction`): True (default) uses ``Stiction()``; a
        :class:`~armkit.dynamics.friction.Stiction` sets the band and the breakaway
        ratio; False integrates the plain Coulomb term of ``inverse_dynamics`` (which
        chatters at zero velocity).
    record_every : int
        Keep every ``record_every``-th step (and the last): the record of a long run at a
        fine step stays small; the integration itself is unchanged.
    progress : callable, optional
        Called as ``progress(t, t_end)`` now and then during the run (every few thousand
        steps), for progress bars.

    Returns
    -------
    SimResult
        ``.t`` (K,), ``.q``, ``.qd``, ``.tau`` (K, n), ``.status``, ``.steps``; a run whose
        state stops being finite ends early with status DIVERGED.
    """
    (q0a, qd0a) = _states(robot, ("q0", "qd0"), (q0, qd0))
    if q0a.ndim != 1:
        raise ShapeError(f"q0, qd0: expected one state of shape ({robot.n},), got "
                         f"{q0a.shape}")
    grid = _Grid(t_end, dt, record_every)
    if method not in ("rk4", "adaptive"):
        raise ParameterError(f"method: expected 'rk4' or 'adaptive', got {method!r}")
    st = as_stiction(stiction) if friction else None
    fn, tau_c = _torque_fn(robot, torque)
    P = _P(robot, friction, motor_inertia, payload, gravity)
    n = robot.n
    if st is not None and not ((P[:n, C_TCP] > 0).any() or (P[:n, C_TCN] < 0).any()):
        st = None  # no joint has Coulomb friction: nothing can stick
    rec = _Record(grid, n)
    if fn is None:
        tau_v: np.ndarray = tau_c  # type: ignore[assignment]
        fn = lambda t, q, qd: tau_v
        const = True
    else:
        const = False
    if method == "adaptive":
        return _adaptive(n, q0a, qd0a, fn, P, grid, rec, st, rtol, atol, max_step, progress)
    if const:
        return _rk4_const(q0a, qd0a, tau_c, P, grid, rec, progress, st)  # type: ignore[arg-type]
    return _rk4_loop(n, q0a, qd0a, fn, P, grid, rec, st, progress)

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


#: steps of a compiled RK4 chunk (and the steps between ``progress`` calls)
CHUNK_STEPS = 1 << 14


def _rk4_const(q0: np.ndarray, qd0: np.ndarray, tau: np.ndarray, P: np.ndarray,
               grid: _Grid, rec: _Record, progress: Progress | None,
               st: Stiction | None = None) -> SimResult:
    """Constant torque: the compiled RK4 loop (with stiction: its compiled twin of
    :func:`_rk4_loop`), chunk by chunk."""
    n = q0.shape[0]
    Qc = np.empty((CHUNK_STEPS + 1, n))
    QDc = np.empty((CHUNK_STEPS + 1, n))
    x, v = q0, qd0
    status, msg = SimStatus.COMPLETED, ""
    cuts = np.zeros(1, dtype=np.int64)
    if st is not None:
        mode = np.ones(n, dtype=np.int64)
        v = qd0.copy()
        try:
            _status(K.fric_select(q0, v, tau, P, st.band, st.breakaway,
                                  np.zeros(n, dtype=np.int64), mode, np.empty(n), np.empty(n)))
        except ValueError as exc:
            rec.put(0, 0.0, q0, qd0, tau)
            return rec.result(SimStatus.DIVERGED, f"stopped at t = 0 s: {exc}", "rk4", 0, 0)
    rec.put(0, 0.0, x, v, tau)
    k0 = 0
    while k0 < grid.steps:
        k1 = min(grid.steps, k0 + CHUNK_STEPS)
        t = grid.times(k0, k1)
        if st is None:
            k = int(rk4_const(x, v, tau, P, t, Qc, QDc))
        else:
            k = int(K.rk4_fric(x, v, tau, P, t, st.band, st.breakaway, MAX_EVENTS_PER_STEP,
                               mode, Qc, QDc, cuts))
        if k > 1:
            rec.put_rows(k0 + 1, t[1:k], Qc[1:k], QDc[1:k], tau)
        if k < t.shape[0]:
            status = SimStatus.DIVERGED
            msg = f"the state stopped being finite after t = {t[k - 1]:.6g} s"
            break
        x, v = Qc[k - 1].copy(), QDc[k - 1].copy()
        k0 = k1
        if progress is not None:
            progress(grid.time(k0), grid.t_end)
    steps = rec.k_last + int(cuts[0])
    return rec.result(status, msg, "rk4", 4 * steps, steps)


class _Dyn:
    """Joint accelerations for the Python loops: forward dynamics with the plain Coulomb
    term, or with stiction modes (``st``)."""

    def __init__(self, n: int, P: np.ndarray, st: Stiction | None) -> None:
        self.n, self.P, self.st = n, P, st
        self.mode = np.ones(n, dtype=np.int64)
        self.f = np.empty(n)
        self.none = np.zeros(n, dtype=np.int64)
        stick = (P[:n, C_TCP] > 0) | (P[:n, C_TCN] < 0)
        self.stick = stick
        if st is not None:
            self.hi = st.breakaway * P[:n, C_TCP]
            self.lo = st.breakaway * P[:n, C_TCN]

    def acc(self, q: np.ndarray, v: np.ndarray, tau: np.ndarray) -> np.ndarray:
        out = np.empty(self.n)
        if self.st is None:
            if K.fd_one(q, v, tau, self.P, out):    # too many links for its stack
                K.fd_heap(q, v, tau, self.P, out)
        else:
            _status(K.fric_fd(q, v, tau, self.P, self.mode, out, self.f))
        return out

    def select(self, q: np.ndarray, v: np.ndarray, tau: np.ndarray,
               force: np.ndarray | None = None) -> np.ndarray:
        """Accelerations at (q, v); with stiction, choose the modes first (v may change:
        the impulse that stops the joints that stick)."""
        if self.st is None:
            return self.acc(q, v, tau)
        out = np.empty(self.n)
        _status(K.fric_select(q, v, tau, self.P, self.st.band, self.st.breakaway,
                              self.none if force is None else force, self.mode, out, self.f))
        return out

    def release(self, i: int, q: np.ndarray, v: np.ndarray, tau: np.ndarray) -> np.ndarray:
        """Let held joint i slip towards its holding torque (a breakaway event)."""
        if self.mode[i] == 0:
            self.mode[i] = 1 if self.f[i] > 0.5 * (self.hi[i] + self.lo[i]) else -1
        return self.acc(q, v, tau)

    def margins(self, q: np.ndarray, v: np.ndarray, tau: np.ndarray) -> np.ndarray:
        """How far each joint is from a switch of its mode (> 0 inside): mode x speed for a
        slipping joint, the distance of the holding torque to the breakaway range for a
        held one; +inf for joints without Coulomb friction."""
        self.acc(q, v, tau)
        m = np.where(self.mode == 0, np.minimum(self.hi - self.f, self.f - self.lo),
                     self.mode * v)
        m[~self.stick] = np.inf
        return m


def _status(code: int) -> None:
    if code == 1:
        raise NonFiniteError("the state or the torque is not finite")
    if code == 2:
        raise ValueError("mass matrix is not positive definite")


def _rk4_loop(n: int, q0: np.ndarray, qd0: np.ndarray, fn: Torque, P: np.ndarray,
              grid: _Grid, rec: _Record, st: Stiction | None,
              progress: Progress | None) -> SimResult:
    """RK4 in Python: a torque callable, or stiction (the step is cut where a slipping
    joint's velocity crosses zero, and the modes are chosen again there)."""
    dyn = _Dyn(n, P, st)

    def tq(t: float, q: np.ndarray, v: np.ndarray) -> np.ndarray:
        return _call(fn, t, q, v, n)

    def step(x: np.ndarray, v: np.ndarray, a1: np.ndarray, s: float,
             h: float) -> tuple[np.ndarray, np.ndarray]:
        h2 = 0.5 * h
        tm = s + h2
        q2 = x + h2 * v
        v2 = v + h2 * a1
        a2 = dyn.acc(q2, v2, tq(tm, q2, v2))
        q3 = x + h2 * v2
        v3 = v + h2 * a2
        a3 = dyn.acc(q3, v3, tq(tm, q3, v3))
        q4 = x + h * v3
        v4 = v + h * a3
        a4 = dyn.acc(q4, v4, tq(s + h, q4, v4))
        return (x + (h / 6.0) * (v + 2.0 * (v2 + v3) + v4),
                v + (h / 6.0) * (a1 + 2.0 * (a2 + a3) + a4))

    status, msg = SimStatus.COMPLETED, ""
    x, v = q0.copy(), qd0.copy()
    cuts = 0
    k = 0
    t0 = 0.0
    try:
        tau = tq(0.0, x, v)
        a = dyn.select(x, v, tau)
        rec.put(0, 0.0, x, v, tau)
        force = np.zeros(n, dtype=np.int64)
        for k in range(grid.steps):
            t0, t1 = grid.time(k), grid.time(k + 1)
            s, here = t0, 0
            while True:
                x1, v1 = step(x, v, a, s, t1 - s)
                if st is None or here >= MAX_EVENTS_PER_STEP:
                    break
                m = dyn.mode
                cross = dyn.stick & (m != 0) & (m * v > 0) & (m * v1 < 0)
                if not cross.any():
                    break
                theta = np.where(cross, v / np.where(cross, v - v1, 1.0), 2.0)
                i = int(np.argmin(theta))
                h = float(theta[i]) * (t1 - s)
                x, v = step(x, v, a, s, h)
                s += h
                here += 1
                force[:] = 0
                force[i] = 1
                tau = tq(s, x, v)
                a = dyn.select(x, v, tau, force)
            cuts += here
            x, v = x1, v1
            tau = tq(t1, x, v)
            a = dyn.select(x, v, tau)
            rec.put(k + 1, t1, x, v, tau)
            if progress is not None and (k + 1) % CHUNK_STEPS == 0:
                progress(t1, grid.t_end)
    except ValueError as exc:  # non-finite state or torque, or M not positive definite
        if isinstance(exc, ShapeError):
            raise
        status = SimStatus.DIVERGED
        msg = f"stopped at t = {t0:.6g} s: {exc}"
    if progress is not None and status is SimStatus.COMPLETED and grid.steps % CHUNK_STEPS:
        progress(grid.t_end, grid.t_end)
    steps = rec.k_last + cuts
    return rec.result(status, msg, "rk4", 4 * steps, steps)


def _adaptive(n: int, q0: np.ndarray, qd0: np.ndarray, fn: Torque, P: np.ndarray,
              grid: _Grid, rec: _Record, st: Stiction | None, rtol: float, atol: float,
              max_step: float | None, progress: Progress | None) -> SimResult:
    """scipy's DOP853 stepped by hand: samples from its dense output; with stiction, the
    modes stay fixed between events (located on the dense output), where the solver is
    restarted with the new modes."""
    from scipy.integrate import DOP853
    from scipy.optimize import brentq

    dyn = _Dyn(n, P, st)

    def tq(t: float, q: np.ndarray, v: np.ndarray) -> np.ndarray:
        return _call(fn, t, q, v, n)

    def rhs(tt: float, y: np.ndarray) -> np.ndarray:
        q = np.ascontiguousarray(y[:n])
        qd = np.ascontiguousarray(y[n:])
        return np.concatenate((qd, dyn.acc(q, qd, tq(tt, q, qd))))

    def margins(tt: float, y: np.ndarray) -> np.ndarray:
        q = np.ascontiguousarray(y[:n])
        qd = np.ascontiguousarray(y[n:])
        return dyn.margins(q, qd, tq(tt, q, qd))

    kw: dict[str, Any] = {"rtol": rtol, "atol": atol}
    if max_step is not None:
        kw["max_step"] = float(max_step)
    status, msg = SimStatus.COMPLETED, ""
    T = grid.t_end
    k_next = grid.next_kept(0)  # the next recorded step
    nfev = steps = events = 0
    tt = 0.0
    try:
        q, v = q0.copy(), qd0.copy()
        tau = tq(0.0, q, v)
        dyn.select(q, v, tau)
        rec.put(0, 0.0, q, v, tau)
        y = np.concatenate((q, v))
        solver = DOP853(rhs, 0.0, y, T, **kw)
        m_old = margins(0.0, y) if st is not None else None
        while True:
            message = solver.step()
            steps += 1
            if solver.status == "failed":
                status, msg = SimStatus.SOLVER_FAILED, str(message)
                break
            t_old, t_new = float(solver.t_old), float(solver.t)
            sol = solver.dense_output()
            event: tuple[float, int] | None = None
            if st is not None:
                m_new = margins(t_new, solver.y)
                hits = np.flatnonzero((m_old > 0) & (m_new <= 0))  # type: ignore[operator]
                if hits.size:
                    best: tuple[float, int] | None = None
                    for i in hits:
                        def g(tx: float, i: int = int(i), sol: Any = sol) -> float:
                            return float(margins(tx, sol(tx))[i])
                        te = t_new if g(t_new) == 0.0 else float(brentq(
                            g, t_old, t_new, xtol=1e-15 * max(1.0, t_new), rtol=1e-15))
                        if best is None or te < best[0]:
                            best = (te, int(i))
                    event = best
                m_old = m_new
            t_hi = event[0] if event is not None else t_new
            while k_next <= grid.steps and grid.time(k_next) <= t_hi:
                tk = grid.time(k_next)
                yk = solver.y if tk == t_new else sol(tk)
                qk, vk = yk[:n].copy(), yk[n:].copy()
                rec.put(k_next, tk, qk, vk, tq(tk, qk, vk))
                k_next = grid.next_kept(k_next)
            tt = t_hi
            if progress is not None and steps % 256 == 0:
                progress(tt, T)
            if event is not None:
                te, ie = event
                y = sol(te) if te != t_new else solver.y.copy()
                q, v = np.ascontiguousarray(y[:n]), np.ascontiguousarray(y[n:])
                tau = tq(te, q, v)
                if dyn.mode[ie] == 0:     # breakaway of a held joint
                    dyn.select(q, v, tau)
                    dyn.release(ie, q, v, tau)
                else:                     # a slipping joint's velocity crossed zero
                    force = np.zeros(n, dtype=np.int64)
                    force[ie] = 1
                    dyn.select(q, v, tau, force)
                events += 1
                nfev += solver.nfev
                y = np.concatenate((q, v))
                if te >= T:
                    break
                h = min(float(solver.step_size or T), T - te)
                solver = DOP853(rhs, te, y, T, first_step=h if h > 0 else None, **kw)
                m_old = margins(te, y)
                continue
            if solver.status == "finished":
                break
    except ValueError as exc:
        if isinstance(exc, ShapeError):
            raise
        status, msg = SimStatus.DIVERGED, f"stopped at t = {tt:.6g} s: {exc}"
    else:
        nfev += solver.nfev
    if status is SimStatus.COMPLETED and rec.k_last < grid.steps:
        status, msg = SimStatus.SOLVER_FAILED, f"stopped at t = {tt:.6g} s"
    if progress is not None and status is SimStatus.COMPLETED:
        progress(T, T)
    return rec.result(status, msg, "adaptive", nfev, steps)

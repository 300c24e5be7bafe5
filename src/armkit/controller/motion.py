"""Motion planning for the controller: joint moves, via moves, straight lines, the checks.

Every motion is sampled on the controller's clock (a tick every ``dt`` seconds): its
duration is rounded up to whole ticks by slowing it down uniformly, which keeps it within
its limits. A :class:`Motion` holds the samples at ticks 1..K (tick 0 is where it starts).
"""
from __future__ import annotations

import math
import weakref
from dataclasses import dataclass
from typing import Any

import numpy as np

from armkit.controller.faults import in_mm, plan_fault_kind
from armkit.errors import ControllerFault, FaultKind
from armkit.trajectory import Trajectory, trapezoid, trapezoid_time, via
from armkit.units import joints_to_display

LIMIT_TOL = 1e-9      # rad or m: slack on joint-limit checks (rounding of targets)
NULL_MOVE = 1e-12     # rad or m: a joint move this small is no move (takes no time)


@dataclass(frozen=True)
class Motion:
    """A planned motion, sampled on the controller clock.

    Attributes
    ----------
    kind : str
        ``"joint"``, ``"via"``, ``"straight"`` or ``"drive"``.
    q, qd : ndarray, shape (K, n)
        Joint positions and velocities at ticks 1..K after the start.
    ticks : int
        K; the motion lasts ``K * dt`` seconds.
    q_end : ndarray, shape (n,)
    """

    kind: str
    q: np.ndarray
    qd: np.ndarray
    ticks: int
    q_end: np.ndarray

    def halted(self, k: int) -> Motion:
        """The first ``k`` ticks of this motion, at rest at tick k (an instant stop).

        >>> m = joint_motion(np.zeros(1), np.ones(1), np.ones(1), np.ones(1), 0.1)
        >>> h = m.halted(5)
        >>> h.ticks, float(h.qd[-1, 0]), bool(np.allclose(h.q_end, m.q[4]))
        (5, 0.0, True)
        """
        if k >= self.ticks:
            return self
        q, qd = self.q[:k].copy(), self.qd[:k].copy()
        qd[-1] = 0.0
        return Motion(self.kind, q, qd, k, q[-1].copy())

    def stopped(self, k: int, amax: np.ndarray, dt: float, qlim: np.ndarray) -> Motion:
        """This motion interrupted at tick ``k`` (1..ticks): the first k samples, then a
        braking ramp that brings every joint to rest together, each decelerating at most
        at ``amax`` (along the tangent at tick k, which is the path itself for a joint
        move). When the ramp would not end before the motion does, the motion simply
        completes; when it would leave the joint limits, the robot stops at tick k.

        >>> m = joint_motion(np.zeros(1), np.ones(1), np.ones(1), np.ones(1), 0.1)
        >>> b = m.stopped(10, np.ones(1), 0.1, np.array([[-5.0, 5.0]]))
        >>> b.ticks, round(float(b.q_end[0]), 3), float(b.qd[-1, 0])
        (20, 1.0, 0.0)
        """
        if k >= self.ticks:
            return self
        q_k, qd_k = self.q[k - 1], self.qd[k - 1]
        with np.errstate(divide="ignore", invalid="ignore"):
            t_stop = float(np.max(np.where(qd_k != 0, np.abs(qd_k) / amax, 0.0)))
        n_brake = int(math.ceil(t_stop / dt - 1e-9))
        if n_brake >= self.ticks - k:
            return self
        q, qd = self.q[:k], self.qd[:k].copy()
        if n_brake > 0:
            T = n_brake * dt
            t = np.arange(1, n_brake + 1, dtype=np.float64)[:, None] * dt
            qb = q_k + qd_k * (t - t * t / (2 * T))
            qdb = qd_k * (1 - t / T)
            if np.all((qb >= qlim[:, 0] - LIMIT_TOL) & (qb <= qlim[:, 1] + LIMIT_TOL)):
                q = np.ascontiguousarray(np.concatenate([q, qb]))
                qd = np.concatenate([qd, qdb])
        qd[-1] = 0.0
        return Motion(self.kind, q, qd, q.shape[0], q[-1].copy())


def _too_long(duration: float, max_duration: float) -> None:
    if duration > max_duration:
        raise ControllerFault(f"the motion would take {duration:.4g} s, more than the "
                              f"{max_duration:.4g} s left of the time budget",
                              FaultKind.TIME_BUDGET)


def sample(traj: Trajectory, duration: float, dt: float, kind: str, q0: np.ndarray,
           max_duration: float = math.inf) -> Motion:
    """Sample ``traj`` stretched to last ``duration`` (>= its own), rounded up to ticks.

    >>> from armkit.trajectory import trapezoid
    >>> m = sample(trapezoid([0.0], [1.0], vmax=1.0, amax=1.0), 2.0, 0.3, "joint",
    ...            np.zeros(1))
    >>> m.ticks, m.q[-1].tolist(), m.qd[-1].tolist()
    (7, [1.0], [0.0])
    """
    if duration <= 0.0 or traj.duration <= 0.0:
        return Motion(kind, np.zeros((0, q0.size)), np.zeros((0, q0.size)), 0, q0.copy())
    _too_long(duration, max_duration)
    K = max(1, int(math.ceil(duration / dt - 1e-9)))
    s = traj.duration / (K * dt)            # trajectory seconds per clock second
    tau = np.arange(1, K + 1, dtype=np.float64) * (dt * s)
    tau[-1] = traj.duration
    q, qd, _ = traj(tau)
    q = np.ascontiguousarray(q.reshape(K, -1))        # the fk kernels want C order
    return Motion(kind, q, qd.reshape(K, -1) * s, K, q[-1].copy())


def joint_motion(q0: np.ndarray, q1: np.ndarray, vmax: np.ndarray, amax: np.ndarray,
                 dt: float, kind: str = "joint", max_duration: float = math.inf) -> Motion:
    """Synchronised minimum-time move (all joints start and stop together).

    >>> m = joint_motion(np.zeros(2), np.array([1.0, 0.5]), np.ones(2), np.ones(2), 0.01)
    >>> m.ticks, m.q_end.tolist()
    (200, [1.0, 0.5])
    """
    still = np.abs(q1 - q0) <= NULL_MOVE
    if still.all():
        return sample(trapezoid(q0, q0, vmax=vmax), 0.0, dt, kind, q0)
    q1 = np.where(still, q0, q1)          # a joint that (all but) does not move, stays
    traj = trapezoid(q0, q1, vmax=vmax, amax=amax, sync="normalized")
    return sample(traj, traj.duration, dt, kind, q0, max_duration)


def stretch_factor(traj: Trajectory, vmax: np.ndarray, amax: np.ndarray, dt: float) -> float:
    """How much slower ``traj`` must run for its sampled peaks to respect the limits
    (speeds scale with 1/f, accelerations with 1/f^2).

    >>> from armkit.trajectory import cubic
    >>> round(stretch_factor(cubic(0.0, 1.0, 1.0), np.ones(()), np.full((), 100.0), 0.01), 3)
    1.5
    """
    if traj.duration <= 0:
        return 1.0
    k = max(8, int(math.ceil(traj.duration / dt)) * 2)
    t = np.linspace(0.0, traj.duration, k + 1)
    _, qd, qdd = traj(t)
    qd = qd.reshape(t.size, -1)
    qdd = qdd.reshape(t.size, -1)
    fv = float(np.max(np.abs(qd).max(axis=0) / vmax))
    fa = float(np.max(np.abs(qdd).max(axis=0) / amax))
    return max(1.0, fv, math.sqrt(fa))


def via_motion(q0: np.ndarray, qv: np.ndarray, q1: np.ndarray, vmax: np.ndarray,
               amax: np.ndarray, dt: float, max_duration: float = math.inf) -> Motion:
    """A move through ``qv`` without stopping there (cubic pieces, heuristic via velocity),
    slowed until every joint's speed and acceleration are within the limits.

    >>> m = via_motion(np.zeros(1), np.ones(1), np.array([2.0]), np.ones(1), np.ones(1), 0.01)
    >>> m.q_end.tolist(), bool(np.abs(m.qd).max() <= 1.0)
    ([2.0], True)
    """
    pts = np.stack([q0, qv, q1])
    seg = [float(np.max(np.atleast_1d(trapezoid_time(a, b, vmax=vmax, amax=amax))))
           for a, b in ((q0, qv), (qv, q1))]
    seg = [max(h, dt) for h in seg]
    times = np.array([0.0, seg[0], seg[0] + seg[1]])
    _too_long(float(times[-1]), max_duration)
    traj = via(pts, times)
    f = stretch_factor(traj, vmax, amax, dt)
    if f > 1.0:
        traj = via(pts, times * f * (1 + 1e-6))
    return sample(traj, traj.duration, dt, "via", q0, max_duration)


def timed_motion(traj: Trajectory, vmax: np.ndarray, amax: np.ndarray, dt: float, kind: str,
                 q0: np.ndarray, max_duration: float = math.inf) -> Motion:
    """Sample a planned trajectory, slowed uniformly where it would exceed the limits.

    The samples on the tick grid serve as the check: when their speeds and accelerations
    are within the limits they are the motion; otherwise the trajectory is stretched by the
    needed factor (speeds scale with 1/f, accelerations with 1/f^2) and sampled again.

    >>> from armkit.trajectory import cubic
    >>> m = timed_motion(cubic(0.0, 1.0, 1.0), np.ones(()), np.full((), 100.0), 0.01,
    ...                  "straight", np.zeros(1))
    >>> m.ticks, bool(np.abs(m.qd).max() <= 1.0)
    (150, True)
    """
    if traj.duration <= 0.0:
        return sample(traj, 0.0, dt, kind, q0)
    _too_long(traj.duration, max_duration)
    K = max(1, int(math.ceil(traj.duration / dt - 1e-9)))
    s = traj.duration / (K * dt)
    tau = np.arange(1, K + 1, dtype=np.float64) * (dt * s)
    tau[-1] = traj.duration
    q, qd, qdd = traj(np.concatenate([[0.0], tau]))
    qd = qd.reshape(K + 1, -1) * s
    qdd = qdd.reshape(K + 1, -1) * (s * s)
    fv = float(np.max(np.abs(qd).max(axis=0) / vmax))
    fa = float(np.max(np.abs(qdd).max(axis=0) / amax))
    f = max(fv, math.sqrt(fa))
    if f <= 1.0:
        q = np.ascontiguousarray(q.reshape(K + 1, -1)[1:])
        return Motion(kind, q, qd[1:], K, q[-1].copy())
    return sample(traj, K * dt * f, dt, kind, q0, max_duration)


def line_motion(arm: Any, T0: np.ndarray, T1: np.ndarray, q0: np.ndarray, *, duration: float,
                dt: float, plan_dt: float, tolerance: float, vmax: np.ndarray,
                amax: np.ndarray, max_duration: float = math.inf, where: str = "the target"
                ) -> Motion:
    """A straight line of the tool from ``T0`` (at joints ``q0``) to ``T1`` in the world,
    planned by ``trajectory.cartesian_line`` in the start's IK branch and sampled on the
    clock, slowed where a joint would exceed ``vmax`` / ``amax``.

    IK knots are placed every ``plan_dt`` (made denser when the joint spline between them
    leaves the line by more than ``tolerance``); the duration is doubled when a joint
    cannot keep up (up to 5 times). Faults: kind ``"config"`` when the end is reachable
    only in another configuration, ``"singular"``, ``"joint_limit"``, ``"unreachable"``,
    ``"time_budget"``.

    Parameters
    ----------
    arm : Robot
        With the controller's BASE and TOOL folded in.
    duration : float
        The planned duration (s) before any slowing.

    >>> from armkit.models import get
    >>> from armkit.spatial import transl
    >>> puma = get("puma560"); q0 = np.array([0.1, 1.0, -1.2, 0.2, 0.5, -0.3])
    >>> T0 = puma.fk(q0); T1 = transl([0, 0, -0.1]) @ T0
    >>> m = line_motion(puma, T0, T1, q0, duration=0.5, dt=0.01, plan_dt=0.04,
    ...                 tolerance=1e-4, vmax=puma.qd_max, amax=puma.qdd_max)
    >>> m.ticks >= 50, bool(np.allclose(puma.fk(m.q_end), T1))   # >= 0.5 s: may be slowed
    (True, True)
    """
    if duration <= 0.0:
        return sample(trapezoid(q0, q0, vmax=vmax), 0.0, dt, "straight", q0)
    from armkit.trajectory import cartesian_line

    duration = max(duration, dt)
    _too_long(duration, max_duration)
    step = min(max(dt, plan_dt), duration)
    status = ""
    for _ in range(6):
        plan = cartesian_line(arm, T0, T1, duration=duration, dt=step, q0=q0, floor=None,
                              self_collision=False, max_deviation=tolerance)
        status = getattr(plan.status, "name", "")
        if plan.ok:
            break
        if status == "JOINT_STEP":
            duration *= 2.0              # too fast for a joint: give it more time
        elif status == "DEVIATION" and step > dt:
            step = max(dt, step / 4)
        else:
            break
    if not plan.ok or plan.trajectory is None:
        failure = plan.failure
        reason = in_mm(getattr(failure, "reason", None) or str(failure))
        kind = plan_fault_kind(plan.status)
        if kind != FaultKind.SINGULAR:
            current = frozenset(arm.config_of(q0))
            other = arm.ik(T1, q0=q0)
            if other.ok and frozenset(other.config) != current:
                raise ControllerFault(
                    f"the straight line to {where} would need a change of configuration "
                    f"({' '.join(sorted(current))} -> {' '.join(sorted(other.config))}): "
                    f"{reason}", FaultKind.CONFIG)
        raise ControllerFault(f"straight line to {where}: {reason}", kind)
    m = timed_motion(plan.trajectory, vmax, amax, dt, "straight", q0,
                     max_duration=max_duration)
    check_limits(arm.qlim, m.q, "the straight line", arm.joint_types)
    return m


# ------------------------------------------------------------------------------ checks
def check_limits(qlim: np.ndarray, q: np.ndarray, what: str,
                 joint_types: str | None = None) -> None:
    """Raise ``ControllerFault(kind="joint_limit")`` if any row of q leaves ``qlim``.

    The message is in the robot languages' units, one system throughout: degrees for a
    revolute joint, millimetres for a prismatic one (``joint_types``, default all "R").

    >>> check_limits(np.array([[-1.0, 1.0]]), np.array([[0.5], [1.5]]), "the move")
    Traceback (most recent call last):
    ...
    armkit.errors.ControllerFault: the move: joint 1 would reach 85.9 deg, outside [-57.3, 57.3] deg
    >>> check_limits(np.array([[0.0, 0.5]]), np.array([[0.6]]), "DRIVE", "P")
    Traceback (most recent call last):
    ...
    armkit.errors.ControllerFault: DRIVE: joint 1 would reach 600.0 mm, outside [0.0, 500.0] mm
    """
    q = np.atleast_2d(q)
    lo, hi = qlim[:, 0] - LIMIT_TOL, qlim[:, 1] + LIMIT_TOL
    bad = (q < lo) | (q > hi)
    if bad.any():
        k, j = np.argwhere(bad)[0]
        kind = (joint_types or "R" * qlim.shape[0])[j]
        v, a, b = joints_to_display([float(q[k, j]), qlim[j, 0], qlim[j, 1]], kind * 3)
        unit = "mm" if kind == "P" else "deg"
        raise ControllerFault(
            f"{what}: joint {j + 1} would reach {v:.1f} {unit}, outside [{a:.1f}, {b:.1f}] "
            f"{unit}", FaultKind.JOINT_LIMIT)


_SUBCHAINS: weakref.WeakKeyDictionary[Any, list[Any]] = weakref.WeakKeyDictionary()


def link_heights(arm: Any, q: np.ndarray) -> np.ndarray:
    """World z of the origins of links 1..n at joints q (K, n) -> (K, n).

    Each origin is the end of a sub-chain (links 1..i, no tool), evaluated with ``fk``
    (its compiled batch kernel), which is several times faster than ``link_poses`` for the
    hundreds of samples of one motion.

    >>> from armkit.models import get
    >>> link_heights(get("puma560"), np.zeros((1, 6))).round(4).tolist()
    [[0.6718, 0.6718, 0.6718, 1.1036, 1.1036, 1.1036]]
    """
    subs = _SUBCHAINS.get(arm)
    if subs is None:
        from armkit.model.robot import Robot

        subs = [Robot(arm.links[:i], convention=arm.convention, base=arm.base)
                for i in range(1, arm.n + 1)]
        _SUBCHAINS[arm] = subs
    return np.stack([r.fk(np.ascontiguousarray(q[:, :i + 1]))[:, 2, 3]
                     for i, r in enumerate(subs)], axis=1)


def check_floor(arm: Any, q: np.ndarray, floor_z: float, what: str,
                load: tuple[str, np.ndarray, np.ndarray] | None = None) -> None:
    """Raise ``ControllerFault(kind="floor")`` if the tool point or a link origin (links
    1..n; the base frame is mounted, not moving) is at or below ``floor_z`` at any sample,
    or a carried part goes below it.

    Parameters
    ----------
    arm : Robot
        The robot with the controller's BASE and TOOL folded in (world frame).
    q : ndarray, shape (K, n)
    floor_z : float
    what : str
        Names the motion in the message.
    load : (name, T_tool_part (4, 4), half_size (3,)), optional
        A part carried by the tool: a box of those half extents centred on its grasp frame;
        its lowest corner may touch the floor but not go below it.

    >>> from armkit.models import get
    >>> check_floor(get("puma560"), np.zeros((1, 6)), 0.7, "the move")
    Traceback (most recent call last):
    ...
    armkit.errors.ControllerFault: the move: the origin of link 1 would go down to z = 671.8 mm, at or below the floor (z = 700.0 mm)
    """
    if q.shape[0] == 0:
        return
    z_links = link_heights(arm, q)
    T = arm.fk(np.ascontiguousarray(q))
    z_tool = T[:, 2, 3]
    low_links = z_links <= floor_z
    low_tool = z_tool <= floor_z
    if low_links.any() or low_tool.any():
        if low_tool.any():
            k = int(np.argmax(low_tool))
            name, z = "the tool point", float(z_tool[k])
        else:
            k, j = np.argwhere(low_links)[0]
            name, z = f"the origin of link {j + 1}", float(z_links[k, j])
        raise ControllerFault(
            f"{what}: {name} would go down to z = {z * 1e3:.1f} mm, at or below the floor "
            f"(z = {floor_z * 1e3:.1f} mm)", FaultKind.FLOOR)
    if load is not None:
        part, grip, half = load
        P = T @ grip
        lowest = P[:, 2, 3] - np.abs(P[:, 2, :3]) @ half
        k = int(np.argmin(lowest))
        if lowest[k] < floor_z - 1e-9:
            raise ControllerFault(
                f"{what}: the carried part {part} would go down to z = {lowest[k] * 1e3:.1f} "
                f"mm, below the floor (z = {floor_z * 1e3:.1f} mm)", FaultKind.FLOOR)


__all__ = [
    "LIMIT_TOL",
    "Motion",
    "check_floor",
    "check_limits",
    "joint_motion",
    "line_motion",
    "sample",
    "stretch_factor",
    "timed_motion",
    "via_motion",
]

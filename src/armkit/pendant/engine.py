"""The teach pendant: lead the simulated arm slowly through a task, store the locations that
matter, record continuous paths, edit, and play back at a chosen speed (Lecture 7, "lead
through teaching").

The pendant drives an :class:`armkit.controller.Controller` (so every jog is planned and
checked like any motion: reach, joint limits, floor) and keeps what it teaches in a
work-cell store (:mod:`armkit.store`). It is a leaf-side package: it imports the controller,
the trajectory module and the store, and only the leaves (the CLI, the studio) import it. See
``docs/teach.md``.

>>> import os, tempfile, math
>>> import armkit.store as store
>>> cell = store.open(os.path.join(tempfile.mkdtemp(), "cell.db"))
>>> p = Pendant("puma560", cell)
>>> p.set_step(angular=math.radians(5))
>>> p.jog(1, +1).ok
True
>>> round(math.degrees(p.q[0]), 6)
5.0
>>> p.here("P1").name
'P1'
>>> cell.path("TAUGHT").locations
('P1',)
"""
from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

import numpy as np

from armkit.controller.targets import JointTarget, PoseTarget
from armkit.errors import ArmkitError, ControllerFault, ParameterError, UnknownNameError
from armkit.kinematics.ik.labels import ordered
from armkit.pendant.result import PendantResult, PendantStatus
from armkit.store import CellStore, Location, PathPoint, RecordingInfo
from armkit.units import joints_to_display

MODES = ("joint", "world", "tool")
AXES = ("X", "Y", "Z", "RX", "RY", "RZ")
#: default jog speed, percent of the rated joint speed (a slow, safe teaching speed)
JOG_SPEED = 10.0
#: simulated-time budget of a pendant session (s) and the longest single wait or dwell (s)
SESSION_TIME = 86400.0
MAX_WAIT = 600.0
#: slowest playback, percent (slower would make a single motion last for hours)
MIN_PLAY_SPEED = 1.0


def _robot(robot: Any) -> Any:
    if isinstance(robot, str):
        from armkit.models import resolve

        return resolve(robot)
    return robot


def _axis_rotation(axis: int, angle: float) -> np.ndarray:
    from armkit.spatial import rotx, roty, rotz

    return (rotx, roty, rotz)[axis](angle)


class Pendant:
    """A teach pendant on a simulated controller, teaching into a work cell.

    Parameters
    ----------
    robot : Robot or str
        The arm (a zoo name or a robot file works too).
    cell : CellStore
        Where taught locations, paths and recordings go.
    path : str
        The sequence :meth:`here` appends to and :meth:`play` plays (default ``TAUGHT``).
    speed : float
        Jog speed, percent of the rated joint speed (default 10: slow).
    linear_step, angular_step : float
        Jog increments: m (translations, prismatic joints) and rad (rotations, revolute
        joints). Defaults 5 mm and 2 degrees.
    q0 : array_like, optional
        Starting joints (default: the robot's ``ready`` pose).
    by : str, optional
        Who is teaching (default $ARMKIT_USER or the login name).
    sample_dt : float
        The controller's tick (s).
    """

    def __init__(self, robot: Any, cell: CellStore, *, path: str = "TAUGHT",
                 speed: float = JOG_SPEED, linear_step: float = 0.005,
                 angular_step: float = math.radians(2.0), q0: Any = None,
                 by: str | None = None, sample_dt: float = 0.01) -> None:
        from armkit.controller import Controller

        if not isinstance(cell, CellStore):
            raise ParameterError(f"cell: expected an open work cell (armkit.store.open), got "
                                 f"{type(cell).__name__}")
        self.robot = _robot(robot)
        self.cell = cell
        self.by = by
        self._register_robot()
        # a teaching session may jog for hours of simulated time: a day's budget
        self.ctl = Controller(self.robot, cell.description(), sample_dt=sample_dt, q0=q0,
                              max_time=SESSION_TIME)
        self.path_name = path
        self.mode = "joint"
        self.linear_step = 0.0
        self.angular_step = 0.0
        self.set_step(linear=linear_step, angular=angular_step)
        self.speed = 0.0
        self.set_speed(speed)
        self._rec: tuple[str, int, float] | None = None
        self.listeners: list[Callable[[str], None]] = []

    def _register_robot(self) -> None:
        """Make sure the cell knows this robot (stored when it is not the zoo's)."""
        cell, robot = self.cell, self.robot
        try:
            known = cell.robot(robot.name) == robot
        except UnknownNameError:
            known = False
        if not known:
            cell.save_robot(robot, by=self.by)
        if cell.robot_name is None:
            cell.set_robot(robot.name)

    # ------------------------------------------------------------------ state
    @property
    def q(self) -> np.ndarray:
        """Current joints (n,), rad / m."""
        return self.ctl.q

    @property
    def pose(self) -> np.ndarray:
        """Current tool pose (4, 4) in the world, m."""
        return self.ctl.pose

    @property
    def config(self) -> frozenset[str]:
        """Current configuration labels."""
        try:
            return frozenset(self.ctl.config)
        except ArmkitError:  # a robot without configuration labels
            return frozenset()

    @property
    def time(self) -> float:
        """Simulated time (s) since the pendant started."""
        return float(self.ctl.time)

    @property
    def recording(self) -> str | None:
        """The name being recorded, or None."""
        return None if self._rec is None else self._rec[0]

    def set_mode(self, mode: str) -> None:
        """Jog mode: ``"joint"`` (one joint at a time), ``"world"`` (along and about the
        world axes, through the tool point) or ``"tool"`` (the tool's own axes)."""
        m = str(mode).lower()
        if m not in MODES:
            raise ParameterError(f"jog mode: expected one of {', '.join(MODES)}, got {mode!r}")
        self.mode = m

    def set_step(self, *, linear: float | None = None, angular: float | None = None) -> None:
        """Jog increments: ``linear`` in m, ``angular`` in rad (each > 0)."""
        for name, v in (("linear", linear), ("angular", angular)):
            if v is None:
                continue
            x = float(v)
            if not (math.isfinite(x) and x > 0):
                raise ParameterError(f"{name} step: expected a size > 0, got {v!r}")
            setattr(self, f"{name}_step", x)

    def set_speed(self, percent: float) -> None:
        """Jog speed, percent of the rated joint speed, in (0, 100]."""
        x = float(percent)
        if not (math.isfinite(x) and 0 < x <= 100):
            raise ParameterError(f"jog speed: expected a percentage in (0, 100], got "
                                 f"{percent!r}")
        self.speed = x

    # ------------------------------------------------------------------ motion
    def _motion(self, what: str, fn: Callable[[], None], *, monitor: float,
                program: float = 100.0) -> PendantResult:
        ctl = self.ctl
        t0 = ctl.time
        ctl.set_monitor_speed(monitor)
        ctl.set_speed(program)
        try:
            fn()
        except ControllerFault as e:
            return PendantResult(False, PendantStatus.of_fault(e.kind), f"{what}: {e.reason}",
                                 self.q.copy(), float(ctl.time - t0))
        self._notify(what)
        return PendantResult(True, PendantStatus.OK, what, self.q.copy(), float(ctl.time - t0))

    def _notify(self, what: str) -> None:
        for f in self.listeners:
            f(what)

    def jog(self, axis: int | str, direction: float = 1.0, *, steps: float = 1.0
            ) -> PendantResult:
        """Jog one step (times ``steps``) in the current mode, at the jog speed.

        Parameters
        ----------
        axis : int or str
            Joint mode: the joint number, 1 to n. World and tool modes: ``"x"``, ``"y"``,
            ``"z"`` (translate) or ``"rx"``, ``"ry"``, ``"rz"`` (rotate about that axis
            through the tool point).
        direction : {+1, -1}

        Returns
        -------
        PendantResult
            Not ok (and the arm unmoved) when the step would leave the joint limits, the
            reach, hit the floor or need a change of configuration.
        """
        d = float(direction) * float(steps)
        if not math.isfinite(d) or d == 0:
            raise ParameterError(f"jog: direction x steps must be a non-zero number, got "
                                 f"{direction!r} x {steps!r}")
        if self.mode == "joint":
            j = self._joint(axis)
            step = self.angular_step if self.robot.links[j - 1].revolute else self.linear_step
            return self._motion(f"jog joint {j} {'+' if d > 0 else '-'}",
                                lambda: self.ctl.drive(j, d * step, 100.0), monitor=self.speed)
        a = str(axis).upper()
        if a not in AXES:
            raise ParameterError(f"jog in {self.mode} mode: axis must be one of "
                                 f"{', '.join(x.lower() for x in AXES)}, got {axis!r}")
        k = AXES.index(a)
        T = self.pose.copy()
        if k < 3:
            delta = np.zeros(3)
            delta[k] = d * self.linear_step
            if self.mode == "world":
                T[:3, 3] += delta
            else:
                T[:3, 3] += T[:3, :3] @ delta
        else:
            R = _axis_rotation(k - 3, d * self.angular_step)
            T[:3, :3] = R @ T[:3, :3] if self.mode == "world" else T[:3, :3] @ R
        return self._motion(f"jog {self.mode} {a.lower()} {'+' if d > 0 else '-'}",
                            lambda: self.ctl.move_straight(T), monitor=self.speed)

    def _joint(self, axis: Any) -> int:
        try:
            j = int(axis)
        except (TypeError, ValueError):
            j = 0
        if isinstance(axis, bool) or not 1 <= j <= self.robot.n or str(axis).strip() != str(j):
            raise ParameterError(f"jog in joint mode: expected a joint number 1 to "
                                 f"{self.robot.n}, got {axis!r}")
        return j

    def move_to(self, target: str | Location) -> PendantResult:
        """Move (joint-interpolated, at the jog speed) to a stored location, in the
        configuration it was taught in."""
        loc = self.cell.location(target) if isinstance(target, str) else target
        return self._motion(f"move to {loc.name}", lambda: self._go(loc), monitor=self.speed)

    def _go(self, loc: Location) -> None:
        if loc.kind == "precision":
            assert loc.joints is not None
            self.ctl.move(JointTarget(loc.joints))
            return
        if loc.config:
            self.ctl.request_config(set(loc.config))
        assert loc.pose is not None
        self.ctl.move(PoseTarget(loc.pose))

    # ------------------------------------------------------------------ teaching
    def here(self, name: str, *, replace: bool = False, append: bool = True) -> Location:
        """Store the current location as ``name`` (``#name``: a precision point, the joints;
        otherwise a transformation, the tool pose) with the joints and configuration it
        was taught at, and append it to the pendant's path. One transaction.

        A name that exists is refused unless ``replace`` (then the point is moved, keeping
        its place)."""
        with self.cell.transaction():
            loc = self._save(name, replace=replace)
            if append:
                self._path_edit(lambda pts: [*pts, PathPoint(loc.name)])
        self._notify(f"here {loc.name}")
        return loc

    def _save(self, name: str, *, replace: bool) -> Location:
        kw: dict[str, Any] = {"joints": self.q, "config": self.config,
                              "robot": self.robot.name, "by": self.by, "replace": replace}
        if not name.startswith("#"):
            kw["pose"] = self.pose
        return self.cell.save_location(name, **kw)

    def touchup(self, name: str) -> Location:
        """Move an existing point to where the arm is now (re-teach it): same name, same
        place in every path. Jog there first (``move_to`` it, then jog)."""
        old = self.cell.location(name)
        loc = self._save(old.name, replace=True)
        self._notify(f"touchup {loc.name}")
        return loc

    def insert(self, index: int, name: str) -> Location:
        """Store the current location as ``name`` and insert it into the path before
        point ``index`` (1-based; ``len + 1`` appends)."""
        with self.cell.transaction():
            pts = self._points()
            i = self._index(index, len(pts) + 1, "insert")
            loc = self._save(name, replace=False)
            self._path_edit(lambda p: [*p[:i - 1], PathPoint(loc.name), *p[i - 1:]])
        self._notify(f"insert {loc.name}")
        return loc

    def rename(self, old: str, new: str) -> None:
        """Rename a location (every path that uses it follows)."""
        self.cell.rename_location(old, new)
        self._notify(f"rename {old} {new}")

    def delete(self, name: str) -> None:
        """Take a point out of the pendant's path and delete the location (refused when
        another path still uses it)."""
        with self.cell.transaction():
            loc = self.cell.location(name)
            if self._has_path():
                left = [p for p in self._points() if p.location.lower() != loc.name.lower()]
                if left:
                    self._path_edit(lambda _: left)
                else:
                    self.cell.delete_path(self.path_name)
            self.cell.delete_location(loc.name)
        self._notify(f"delete {name}")

    def set_timing(self, point: int | str, *, speed: float | None = None,
                   dwell: float | None = None) -> None:
        """Change the timing of a point of the path (by 1-based index or name): the speed
        (percent) of the motion that reaches it, and the dwell (s) spent there."""
        if speed is not None and not (math.isfinite(speed) and MIN_PLAY_SPEED <= speed <= 100):
            raise ParameterError(f"timing: speed must be {MIN_PLAY_SPEED:g} to 100 %, got "
                                 f"{speed!r}")
        if dwell is not None and not (math.isfinite(dwell) and 0 <= dwell <= MAX_WAIT):
            raise ParameterError(f"timing: dwell must be 0 to {MAX_WAIT:g} s, got {dwell!r}")
        with self.cell.transaction():
            pts = self._points()
            if isinstance(point, str) and not point.strip().isdigit():
                idx = [k for k, p in enumerate(pts, 1) if p.location.lower() == point.lower()]
                if not idx:
                    raise UnknownNameError(f"path {self.path_name} has no point {point!r} "
                                           f"(points: {', '.join(p.location for p in pts)})")
            else:
                idx = [self._index(point, len(pts), "timing")]
            for i in idx:
                p = pts[i - 1]
                pts[i - 1] = PathPoint(p.location, p.speed if speed is None else speed,
                                       p.dwell if dwell is None else dwell)
            self._path_edit(lambda _: pts)
        self._notify("timing")

    def retime(self, recording: str, factor: float, *, new_name: str | None = None
               ) -> RecordingInfo:
        """Change the timing of a recording: every time multiplied by ``factor`` (2: twice
        as slow). Replaces it, or saves a copy as ``new_name``."""
        f = float(factor)
        if not (math.isfinite(f) and f > 0):
            raise ParameterError(f"retime: factor must be > 0, got {factor!r}")
        rec = self.cell.recording(recording)
        rate = None if rec.rate is None else rec.rate / f
        return self.cell.save_recording(new_name or rec.name, (rec.t - rec.t[0]) * f, rec.q,
                                        robot=rec.robot, rate=rate, by=self.by,
                                        replace=new_name is None)

    # ------------------------------------------------------------------ the path
    def _has_path(self) -> bool:
        try:
            self.cell.path(self.path_name)
        except UnknownNameError:
            return False
        return True

    def _points(self) -> list[PathPoint]:
        return list(self.cell.path(self.path_name).points) if self._has_path() else []

    def _path_edit(self, fn: Callable[[list[PathPoint]], list[PathPoint]]) -> None:
        pts = fn(self._points())
        self.cell.save_path(self.path_name, pts, replace=True, by=self.by)

    @staticmethod
    def _index(index: Any, top: int, what: str) -> int:
        try:
            i = int(index)
        except (TypeError, ValueError):
            i = 0
        if not 1 <= i <= top:
            raise ParameterError(f"{what}: point number must be 1 to {top}, got {index!r}")
        return i

    def points(self) -> list[PathPoint]:
        """The pendant's path (the list of taught points), in order."""
        return self._points()

    def use_path(self, name: str) -> None:
        """Teach into (and play) another path."""
        from armkit.store import check_name

        self.path_name = check_name(name, "path")

    # ------------------------------------------------------------------ recording
    def record_start(self, name: str, *, rate: float = 50.0, replace: bool = False) -> None:
        """Start recording the arm's joints (at ``rate`` Hz of simulated time) while you
        jog; :meth:`record_stop` saves it."""
        from armkit.store import check_name

        if self._rec is not None:
            raise ParameterError(f"already recording {self._rec[0]}; stop it first")
        check_name(name, "recording")
        r = float(rate)
        if not (math.isfinite(r) and r > 0):
            raise ParameterError(f"record rate: expected Hz > 0, got {rate!r}")
        if not replace and any(x.name.lower() == name.lower() for x in self.cell.recordings()):
            raise ParameterError(f"recording {name} already exists; choose another name")
        self._rec = (name, len(self.ctl.samples) - 1, r)
        self._notify(f"record {name}")

    def record_stop(self) -> RecordingInfo:
        """Stop recording and save the samples (resampled at the set rate)."""
        if self._rec is None:
            raise ParameterError("not recording (start with record_start)")
        name, k0, rate = self._rec
        self._rec = None
        s = self.ctl.samples
        t, q = s.t[k0:] - s.t[k0], s.q[k0:]
        if t[-1] <= 0:
            raise ParameterError(f"recording {name}: the arm did not move while recording; "
                                 f"nothing saved")
        n = math.floor(t[-1] * rate + 1e-9)
        tt = np.arange(n + 1) / rate
        if tt[-1] < t[-1] - 1e-12:
            tt = np.append(tt, t[-1])
        qq = np.column_stack([np.interp(tt, t, q[:, j]) for j in range(q.shape[1])])
        info = self.cell.save_recording(name, tt, qq, robot=self.robot.name, rate=rate,
                                        by=self.by, replace=True)
        self._notify(f"saved recording {name}")
        return info

    def wait(self, seconds: float) -> PendantResult:
        """Stand still up to :data:`MAX_WAIT` s (the recording, if any, keeps the pause)."""
        s = float(seconds)
        if not (math.isfinite(s) and 0 <= s <= MAX_WAIT):
            raise ParameterError(f"wait: expected 0 to {MAX_WAIT:g} s, got {seconds!r}")
        return self._motion(f"wait {seconds:g} s", lambda: self.ctl.delay(seconds),
                            monitor=100.0)

    # ------------------------------------------------------------------ playback
    def play(self, path: str | None = None, *, speed: float = 100.0) -> PendantResult:
        """Play the taught points of ``path`` (default the pendant's) on the controller at
        ``speed`` percent: each point at its own speed and dwell, each transformation in
        the configuration it was taught in."""
        p = self.cell.path(path or self.path_name)
        locs = [self.cell.location(pp.location) for pp in p.points]
        sp = self._play_speed(speed)
        for i, pp in enumerate(p.points, 1):
            if (pp.speed is not None and pp.speed < MIN_PLAY_SPEED) or pp.dwell > MAX_WAIT:
                raise ParameterError(f"path {p.name}, point {i} ({pp.location}): speed "
                                     f"{pp.speed}% / dwell {pp.dwell} s is outside what the "
                                     f"pendant plays ({MIN_PLAY_SPEED:g}-100 %, dwell <= "
                                     f"{MAX_WAIT:g} s); change its timing")

        def run() -> None:
            for pp, loc in zip(p.points, locs):
                self.ctl.context(0, f"play {p.name}: {loc.name}")
                self.ctl.set_speed(100.0 if pp.speed is None else pp.speed)
                self._go(loc)
                if pp.dwell:
                    self.ctl.delay(pp.dwell)

        return self._motion(f"play {p.name} at {sp:g}%", run, monitor=sp)

    def play_recording(self, name: str, *, speed: float = 100.0) -> PendantResult:
        """Replay a recording at ``speed`` percent of its recorded pace (100: as recorded,
        50: half as fast), slowed further where a joint would exceed its rated speed or
        acceleration. The arm first moves to the recording's start at the jog speed."""
        rec = self.cell.recording(name)
        sp = self._play_speed(speed)
        first = self.move_to(Location("start", "precision", None, None, rec.q[0]))
        if not first.ok:
            return first
        from armkit.trajectory import via

        t = (rec.t - rec.t[0]) * (100.0 / sp)
        keep = np.concatenate([[True], np.diff(t) > 1e-9])
        traj = via(rec.q[keep], t[keep])
        return self._motion(f"play recording {rec.name} at {sp:g}%",
                            lambda: self.ctl.follow(traj, what=f"playback of {rec.name}"),
                            monitor=100.0)

    @staticmethod
    def _play_speed(speed: float) -> float:
        x = float(speed)
        if not (math.isfinite(x) and MIN_PLAY_SPEED <= x <= 100):
            raise ParameterError(f"playback speed: expected a percentage from "
                                 f"{MIN_PLAY_SPEED:g} to 100, got {speed!r}")
        return x

    # ------------------------------------------------------------------ programs
    def to_program(self, name: str, *, path: str | None = None, recording: str | None = None,
                   tol: float = math.radians(0.5), save: bool = True) -> str:
        """Turn the taught points (``path``, default the pendant's) or a ``recording`` into
        a VAL program named ``name``; stored in the cell as a new version unless
        ``save=False``. Returns the program text."""
        from armkit.pendant.program import path_program, recording_program

        if recording is not None:
            text = recording_program(name, self.cell.recording(recording), self.robot,
                                     tol=tol)
        else:
            p = self.cell.path(path or self.path_name)
            text = path_program(name, p, [self.cell.location(x.location) for x in p.points])
        if save:
            self.cell.save_program(name, text, by=self.by, message="from armkit teach")
        return text

    def status_lines(self, *, deg: bool = True, mm: bool = True) -> list[str]:
        """The pendant's display: mode, step, speed, joints, tool pose, the taught list."""
        from armkit.spatial import r2zyz

        A = 180.0 / math.pi if deg else 1.0
        L = 1e3 if mm else 1.0
        au, lu = ("deg", "mm") if (deg, mm) == (True, True) else (
            "deg" if deg else "rad", "mm" if mm else "m")
        shown = joints_to_display(self.q, self.robot.joint_types, angle=au, length=lu)
        joints = "  ".join(f"J{i}={x:8.3f}" for i, x in enumerate(shown, 1))
        T = self.pose
        oat = r2zyz(T[:3, :3]) * A
        pos = T[:3, 3] * L
        rec = f"  RECORDING {self.recording}" if self.recording else ""
        lines = [
            (f"{self.robot.name}  mode {self.mode}  step {self.linear_step * L:g} {lu} / "
             f"{self.angular_step * A:g} {au}  speed {self.speed:g}%  t={self.time:.2f} s{rec}"),
            f"joints ({au}/{lu}): {joints}",
            (f"tool: x={pos[0]:.2f} y={pos[1]:.2f} z={pos[2]:.2f} {lu}  o={oat[0]:.2f} "
             f"a={oat[1]:.2f} t={oat[2]:.2f} {au}  {' '.join(ordered(self.config))}"),
        ]
        pts = self._points()
        lines.append(f"path {self.path_name}: " + (", ".join(
            p.location + (f"@{p.speed:g}%" if p.speed is not None else "")
            + (f"+{p.dwell:g}s" if p.dwell else "") for p in pts) if pts else "(empty)"))
        return lines


__all__ = ["AXES", "JOG_SPEED", "MAX_WAIT", "MIN_PLAY_SPEED", "MODES", "SESSION_TIME",
           "Pendant"]

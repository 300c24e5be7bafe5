"""The simulated robot controller that VAL and AML programs drive.

Time is simulated and advances in ticks of ``sample_dt`` seconds (the controller's clock):
every motion, delay, wait and immediate gripper action lasts a whole number of ticks, and
the trajectory record holds one sample per tick. Nothing ever sleeps in real time.

Each motion is planned, then checked (reach, joint limits, speed, floor) before it starts;
a violation raises :class:`armkit.errors.ControllerFault` and leaves the controller exactly
as it was. See ``docs/cell.md`` and ``notes/controller_api.md``.
"""
from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from typing import Any

import numpy as np

import armkit.cell as cells
from armkit.cell import Cell
from armkit.controller._checks import (
    _actuation,
    _logs_faults,
    _percent,
    _transform,
)
from armkit.controller.collide import CollisionModel, MotionClearance, describe_hit
from armkit.controller.faults import ik_fault_kind, in_mm
from armkit.controller.gripper import Gripper, GripperAction, GripperState
from armkit.controller.io import Signals
from armkit.controller.motion import (
    Motion,
    check_floor,
    check_limits,
    joint_motion,
    line_motion,
    timed_motion,
    via_motion,
)
from armkit.controller.parts import Parts, PartState
from armkit.controller.reactions import Reaction, Watches
from armkit.controller.record import Event, Recorder, SampleRecord
from armkit.controller.targets import JointTarget, as_target
from armkit.errors import (
    ControllerFault,
    FaultKind,
    NonFiniteError,
    ParameterError,
    ShapeError,
)
from armkit.kinematics.ik.labels import PAIRS
from armkit.model.limits import motion_limits
from armkit.spatial import check_transform, pose_error
from armkit.trajectory import Trajectory

NOMINAL_TOOL_SPEED = 0.5     # m/s: straight-line speed at SPEED 100 before SPEED v MMPS
NOMINAL_TURN_SPEED = 1.0     # rad/s: reorientation rate at SPEED 100 (then joint-limited)
MIN_TOOL_SPEED = 1e-5        # m/s: smallest straight-line speed accepted
CONFIG_PAIRS = PAIRS  # owned by armkit.kinematics.ik.labels


class Controller:
    """A simulated robot controller in a work cell.

    Parameters
    ----------
    robot : Robot
    cell : Cell, mapping, YAML path or None
        The work cell (see :func:`armkit.cell.load_cell`); None for an empty cell.
        The floor check uses the cell's ``floor_z``; with no cell, or a cell without
        ``floor_z``, there is no floor (the planar arms, which lie in z = 0, can move).
    speed : float
        Monitor speed, percent (scales every motion, as VAL's monitor ``SPEED``).
    sample_dt : float
        Controller tick (s): motion durations round up to it; one sample per tick.
    max_time : float
        Time budget (s of simulated time): an operation that would end later faults with
        kind ``"time_budget"`` (a runaway loop cannot run forever).
    q0 : array_like, shape (n,), optional
        Starting joints (default: the robot's ``ready`` pose).
    grasp_angle_tol : float
        Largest angle (rad) between the tool's and a part's z axes for a pick.
    line_tolerance : float
        Largest distance (m) the tool may leave a straight line between the IK knots
        (default 0.1 mm).
    plan_dt : float
        Spacing (s) of the IK knots of a straight line (at least ``sample_dt``; made
        denser when the line tolerance needs it).
    reacti_stop : {"halt", "brake"}
        How a REACTI interrupts a motion: ``"halt"`` (default) stops it at the tick of the
        transition, where the robot then stands; ``"brake"`` brakes from there to rest
        within the joints' deceleration limits.
    collisions : {"fault", "report", "off"}
        Every motion is checked along its whole path against the cell's obstacles, the
        floor, the resting parts and the arm itself (:mod:`armkit.controller.collide`):
        ``"fault"`` (default) makes a collision a fault (kind ``"collision"``) before the
        motion; ``"report"`` records it in :attr:`clearances` and moves anyway (``armkit
        check``); ``"off"`` checks nothing but the floor.

    Examples
    --------
    >>> from armkit.models import get
    >>> from armkit.controller import JointTarget
    >>> ctl = Controller(get("puma560"))
    >>> ctl.move(JointTarget([0.3, 1.2, -1.6, 0.0, 0.5, 0.0]))
    >>> ctl.q.round(3).tolist(), round(ctl.time, 2)
    ([0.3, 1.2, -1.6, 0.0, 0.5, 0.0], 0.59)
    """

    def __init__(self, robot: Any, cell: Any = None, *, speed: float = 100.0,
                 sample_dt: float = 0.01, max_time: float = 3600.0, q0: object = None,
                 grasp_angle_tol: float = math.radians(15.0), line_tolerance: float = 1e-4,
                 plan_dt: float = 0.04, reacti_stop: str = "halt",
                 collisions: str = "fault") -> None:
        if collisions not in ("fault", "report", "off"):
            raise ParameterError(f"collisions: expected 'fault', 'report' or 'off', got "
                                 f"{collisions!r}")
        if reacti_stop not in ("halt", "brake"):
            raise ParameterError(f"reacti_stop: expected 'halt' or 'brake', got "
                                 f"{reacti_stop!r}")
        self.reacti_stop = reacti_stop
        self.robot = robot
        self.line_tolerance = float(line_tolerance)
        self.plan_dt = float(plan_dt)
        self.cell: Cell = (Cell() if cell is None else cell if isinstance(cell, Cell)
                           else cells.load_cell(cell))
        self._hint_text: str | None = None       # see _units_hint
        self._monitor = _percent(speed, "monitor speed")
        try:
            dt = float(sample_dt)
        except (TypeError, ValueError):
            dt = float("nan")
        if not (math.isfinite(dt) and dt > 0):
            raise ParameterError(f"sample_dt: expected a time > 0 (s), got {sample_dt!r}")
        self._dt = dt
        mt = float(max_time)
        if not (mt > 0):
            raise ParameterError(f"max_time: expected a time > 0 (s), got {max_time!r}")
        self._max_ticks = int(math.floor(mt / dt + 1e-9)) if math.isfinite(mt) else 2**62
        q = robot.poses["ready"] if q0 is None else q0
        self._q = self._joints(q, "q0").copy()
        self._tick = 0
        self._program_speed = 100.0
        self._tool_speed: float | None = None
        self._accel = (100.0, 100.0)
        self._config_request: frozenset[str] = frozenset()
        self._tool = np.eye(4) if self.cell.tool is None else self.cell.tool.copy()
        self._base = np.eye(4) if self.cell.base is None else self.cell.base.copy()
        #: where the robot stands in the world (the cell's robot_mount), under VAL's BASE
        self._mount = (np.eye(4) if self.cell.robot_mount is None
                       else self.cell.robot_mount.copy())
        self._arm = self._fold()
        self._pose: np.ndarray | None = None
        self._line, self._instruction = 0, ""
        self.log: list[Event] = []
        self._motion = motion_limits(robot)   # the robot's, else armkit's stated defaults
        if self._motion.defaulted:
            self._log(self._motion.note())
        poses = {k: v.value for k, v in self.cell.locations.items() if v.kind == "pose"}
        self._parts = Parts(self.cell.parts, poses, angle_tol=grasp_angle_tol)
        self._specs = {p.name: p for p in self.cell.parts}
        self._collide = CollisionModel(self.cell, collisions)
        self._signals = Signals(self.cell.inputs, self._parts)
        self._gripper = Gripper(self.cell.gripper)
        self._watches = Watches(self._signals, self._dt, self._log)
        self._recorder = Recorder(self._q, self._dt)
        #: (+) a motion guard (AML force monitors, :mod:`armkit.controller.force`): called
        #: with the tool poses (K, 4, 4) of a planned motion's ticks 1..K; a tick number
        #: k (1..K) it returns stops the motion there, at rest. None: no guard.
        self.guard: Callable[[np.ndarray], int | None] | None = None

    # ================================================================== state
    @property
    def q(self) -> np.ndarray:
        """Current joints, shape (n,) (a copy)."""
        return self._q.copy()

    @property
    def pose(self) -> np.ndarray:
        """Current tool pose in the world, (4, 4): BASE . fk(q) . TOOL."""
        if self._pose is None:
            self._pose = self._arm.fk(self._q)
        return self._pose.copy()

    @property
    def time(self) -> float:
        """Simulated time (s)."""
        return self._tick * self._dt

    @property
    def sample_dt(self) -> float:
        """The controller tick (s)."""
        return self._dt

    @property
    def max_time(self) -> float:
        """The time budget (s)."""
        return self._max_ticks * self._dt

    @property
    def gripper(self) -> GripperState:
        """The gripper's state."""
        return self._gripper.state()

    @property
    def outputs(self) -> dict[int, bool]:
        """Output lines that have been set: port -> state."""
        return dict(sorted(self._signals.outputs.items()))

    @property
    def config(self) -> frozenset[str]:
        """Configuration labels of the current joints (``robot.config_of``)."""
        return frozenset(self.robot.config_of(self._q))

    @property
    def requested_config(self) -> frozenset[str]:
        """Labels requested for the next joint-interpolated motion (empty when none)."""
        return self._config_request

    @property
    def parts(self) -> dict[str, PartState]:
        """Every part of the cell: name -> :class:`PartState`."""
        return self._parts.states(self.pose, self.time)

    @property
    def locations(self) -> dict[str, np.ndarray]:
        """The cell's locations in SI: name -> (4, 4) pose or (n,) joints."""
        return self.cell.values(self.robot.joint_types)

    @property
    def speed(self) -> float:
        """The program speed, percent."""
        return self._program_speed

    @property
    def monitor_speed(self) -> float:
        """The monitor speed, percent."""
        return self._monitor

    @property
    def tool(self) -> np.ndarray:
        """The TOOL transform (4, 4)."""
        return self._tool.copy()

    @property
    def base(self) -> np.ndarray:
        """The BASE transform (4, 4)."""
        return self._base.copy()

    @property
    def mount(self) -> np.ndarray:
        """Where the robot stands in the world (4, 4): the cell's ``robot_mount``."""
        return self._mount.copy()

    def pose_of(self, q: object) -> np.ndarray:
        """World pose of the tool at joints q: MOUNT . BASE . fk(q) . TOOL, (4, 4).

        >>> from armkit.models import get
        >>> ctl = Controller(get("planar2"), {"robot_mount": [1000, 0, 0, 0, 0, 0]})
        >>> ctl.pose_of([0.0, 0.0])[:3, 3].round(6).tolist()
        [3.0, 0.0, 0.0]
        """
        return np.asarray(self._arm.fk(self._joints(q, "q")))

    @property
    def samples(self) -> SampleRecord:
        """The trajectory record so far (one sample per tick, from time 0)."""
        return self._recorder.record()

    @property
    def clearances(self) -> list[MotionClearance]:
        """The clearance of every motion so far (:class:`MotionClearance`), in order.

        >>> from armkit.models import get
        >>> ctl = Controller(get("puma560")); ctl.drive(1, 0.5, 50)
        >>> c = ctl.clearances[-1]; c.what, c.collides, round(c.clearance * 1e3, 1), c.nearest
        ('drive', False, 21.4, 'link 2 - link 4')
        """
        return list(self._collide.clearances)

    def snapshot(self) -> dict[str, Any]:
        """The state as plain values: q, pose, time, gripper, outputs, parts, config.

        >>> from armkit.models import get
        >>> sorted(Controller(get("puma560")).snapshot())
        ['config', 'gripper', 'outputs', 'parts', 'pose', 'q', 'time']
        """
        return {"q": self.q, "pose": self.pose, "time": self.time, "gripper": self.gripper,
                "outputs": self.outputs, "parts": self.parts, "config": sorted(self.config)}

    # ================================================================== settings
    def set_speed(self, percent: float, *, always: bool = False) -> None:
        """Program speed: percent of each joint's ``qd_max`` and ``qdd_max`` (times the
        monitor speed / 100). It holds until changed (``always`` is accepted: same meaning).
        A motion whose resulting fraction exceeds 1 faults with kind ``"speed"``.

        >>> from armkit.models import get
        >>> ctl = Controller(get("puma560"), speed=50)
        >>> ctl.set_speed(50); ctl.speed_fraction
        0.25
        """
        self._program_speed = _percent(percent, "SPEED")
        self._log(f"speed {self._program_speed:g}%")

    def set_monitor_speed(self, percent: float) -> None:
        """The monitor speed, percent (the VAL monitor's ``SPEED``).

        >>> from armkit.models import get
        >>> ctl = Controller(get("puma560")); ctl.set_monitor_speed(20); ctl.speed_fraction
        0.2
        """
        self._monitor = _percent(percent, "monitor speed")

    @property
    def speed_fraction(self) -> float:
        """Fraction of the joints' rated speed and acceleration used by joint motions."""
        return self._program_speed / 100.0 * self._monitor / 100.0

    def set_tool_speed(self, mps: float) -> None:
        """Linear tool speed (m/s) of straight-line motions (VAL ``SPEED v MMPS``), scaled by
        the monitor speed; reorientation stays within the joints' limits.

        >>> from armkit.models import get
        >>> ctl = Controller(get("puma560")); ctl.set_tool_speed(0.1)
        >>> ctl.log[-1].message
        'tool speed 100 mm/s'
        """
        v = float(mps)
        if not (math.isfinite(v) and v >= MIN_TOOL_SPEED):
            raise ParameterError(f"tool speed: expected a speed >= {MIN_TOOL_SPEED:g} m/s, "
                                 f"got {mps!r}")
        self._tool_speed = v
        self._log(f"tool speed {v * 1e3:g} mm/s")

    def set_accel(self, accel_percent: float, decel_percent: float | None = None) -> None:
        """Acceleration and deceleration, percent of the rated ones (at most 100). The
        profiles are symmetric, so the smaller of the two is used for both.

        >>> from armkit.models import get
        >>> ctl = Controller(get("puma560")); ctl.set_accel(50, 80)
        >>> ctl.move(("joints", [0.5, 1.2, -1.6, 0, 0, 0])); round(ctl.time, 2)
        0.88
        """
        a = _percent(accel_percent, "ACCEL", upper=100.0)
        d = a if decel_percent is None else _percent(decel_percent, "ACCEL decel", upper=100.0)
        self._accel = (a, d)

    def request_config(self, labels: object) -> None:
        """Ask for configuration labels (LEFTY/RIGHTY, ABOVE/BELOW, FLIP/NOFLIP) at the next
        joint-interpolated motion to a transformation. A later request replaces the earlier
        label of the same pair.

        >>> from armkit.models import get
        >>> ctl = Controller(get("puma560")); ctl.request_config("lefty above")
        >>> sorted(ctl.requested_config)
        ['ABOVE', 'LEFTY']
        """
        from armkit.kinematics.ik.labels import OPPOSITE, parse_config

        new = parse_config(labels)
        keep = {lab for lab in self._config_request if OPPOSITE.get(lab) not in new}
        self._config_request = frozenset(keep | new)
        self._log(f"configuration requested: {' '.join(sorted(self._config_request))}")

    def set_tool(self, T: object) -> None:
        """The TOOL transform (4, 4): the tool frame relative to the robot's last frame.

        >>> from armkit.models import get
        >>> from armkit.spatial import transl
        >>> ctl = Controller(get("puma560")); ctl.set_tool(transl([0, 0, 0.1]))
        >>> ctl.pose[:3, 3].round(4).tolist()
        [0.0203, -0.15, 1.6354]
        """
        self._retool(check_transform(T, "TOOL").copy(), self._base)
        self._log("tool set")

    def set_base(self, T: object) -> None:
        """The BASE transform (4, 4): the robot's base frame in the world.

        >>> from armkit.models import get
        >>> from armkit.spatial import transl
        >>> ctl = Controller(get("puma560")); ctl.set_base(transl([1.0, 0, 0]))
        >>> ctl.pose[:3, 3].round(4).tolist()
        [1.0203, -0.15, 1.5354]
        """
        self._retool(self._tool, check_transform(T, "BASE").copy())
        self._log("base set")

    def context(self, line: int, instruction: str) -> None:
        """Name the program line now running (used in the log).

        >>> from armkit.models import get
        >>> ctl = Controller(get("puma560")); ctl.context(12, "DELAY 1"); ctl.delay(1)
        >>> ctl.log[-1]
        Event(time=1.0, line=12, instruction='DELAY 1', message='delay 1 s')
        """
        self._line, self._instruction = int(line), str(instruction)

    # ================================================================== motion
    @_logs_faults
    def move(self, target: object, *, via: object = None) -> None:
        """Joint-interpolated motion to ``target``, all joints finishing together.

        Parameters
        ----------
        target : JointTarget, PoseTarget, ndarray (4, 4) pose or q (n,)
            (:mod:`armkit.controller.targets`; also the pairs ``("pose", T)`` and
            ``("joints", q)``)
            A transformation is solved by ``robot.ik`` near the current joints (in the
            requested configuration, if any); a precision point is used as it is.
        via : same forms, optional
            A point passed through without stopping (cubic pieces, slowed to the limits).

        Raises
        ------
        ControllerFault
            kind ``"unreachable"``, ``"joint_limit"``, ``"singular"``, ``"speed"``,
            ``"floor"`` or ``"time_budget"``; nothing has moved.

        >>> from armkit.models import get
        >>> from armkit.spatial import zyz2tr
        >>> ctl = Controller(get("puma560"))
        >>> T = zyz2tr(np.radians([0, 180, 0]), [0.6, 0.1, 0.4])    # tool pointing down
        >>> ctl.move(T); bool(np.allclose(ctl.pose, T)), round(ctl.time, 2)
        (True, 1.16)
        """
        q1, used_request = self._target(target, "MOVE")
        vmax, amax = self._limits()
        if via is None:
            m = joint_motion(self._q, q1, vmax, amax, self._dt, max_duration=self._left())
        else:
            qv, _ = self._target(via, "MOVE VIA")
            m = via_motion(self._q, qv, q1, vmax, amax, self._dt, max_duration=self._left())
            check_limits(self.robot.qlim, m.q, "the move through the via point",
                         self.robot.joint_types)
        self._run(m, "move", consume_request=used_request)

    @_logs_faults
    def move_straight(self, T: object) -> None:
        """Straight-line motion of the tool point to pose ``T`` (4, 4) at the tool speed,
        orientation interpolated along the way (``trajectory.cartesian_line``).

        The line keeps the current configuration at every sample (``cartesian_line`` holds
        the IK branch). A line that would need a change of configuration (a pending
        request that differs, or an end pose reachable only in another configuration)
        faults with kind ``"config"``.

        >>> from armkit.models import get
        >>> from armkit.spatial import transl, zyz2tr
        >>> ctl = Controller(get("puma560"))
        >>> ctl.move(zyz2tr(np.radians([0, 180, 0]), [0.6, 0.1, 0.4]))
        >>> ctl.move_straight(transl([0, 0, 0.1]) @ ctl.pose)       # 100 mm straight up
        >>> ctl.pose[:3, 3].round(6).tolist()
        [0.6, 0.1, 0.5]
        """
        T1 = _transform(T, "MOVES target")
        T0 = self.pose
        if self._config_request:
            current = self.config
            if not self._config_request <= current:
                raise self._fault(f"a straight-line motion cannot change the configuration "
                                  f"({' '.join(sorted(current))} -> "
                                  f"{' '.join(sorted(self._config_request))}); use a joint "
                                  f"motion (MOVE) first", FaultKind.CONFIG)
        frac = self._check_speed()
        dist, ang = (float(np.linalg.norm(e)) for e in pose_error(T0, T1))
        v = (self._tool_speed if self._tool_speed is not None
             else NOMINAL_TOOL_SPEED * self._program_speed / 100.0) * self._monitor / 100.0
        # cartesian_line's LSPB profile cruises at 1.5 x the mean speed (blends of T/3)
        duration = 1.5 * max(dist / v, ang / (NOMINAL_TURN_SPEED * frac), 0.0)
        vmax, amax = self._limits()
        try:
            m = line_motion(self._arm, T0, T1, self._q, duration=duration, dt=self._dt,
                            plan_dt=self.plan_dt, tolerance=self.line_tolerance, vmax=vmax,
                            amax=amax, max_duration=self._left(), where=self._where(T1))
        except ControllerFault as f:
            hint = self._units_hint() if f.kind == FaultKind.UNREACHABLE else ""
            if not hint:
                raise
            raise self._fault(f.reason + hint, f.kind) from None
        self._run(m, "line")

    @_logs_faults
    def follow(self, traj: Trajectory, *, what: str = "trajectory") -> None:
        """(+) Follow a joint-space trajectory (e.g. a recording played back), starting
        where the robot is. It is slowed uniformly where a joint would exceed the program
        speed's fraction of its rated speed or acceleration, then checked (joint limits,
        floor, time budget) like any motion.

        Parameters
        ----------
        traj : armkit.trajectory.Trajectory
            Joint shape (n,); its start must be the current joints (within 1e-6).
        what : str
            Names the motion in the log and in faults.

        >>> from armkit.models import get
        >>> from armkit.trajectory import via
        >>> ctl = Controller(get("puma560"))
        >>> q0 = ctl.q; q1 = q0 + [0.3, 0, 0, 0, 0, 0]; q2 = q1 + [0, -0.2, 0, 0, 0, 0]
        >>> ctl.follow(via([q0, q1, q2], [0.0, 1.0, 2.0])); ctl.q.round(3).tolist()
        [0.3, 1.371, -1.571, 0.0, 0.0, 0.0]
        >>> round(ctl.time, 2)
        2.0
        """
        if not isinstance(traj, Trajectory) or traj.shape != (self.robot.n,):
            raise ParameterError(f"follow: expected a Trajectory of {self.robot.n} joints, "
                                 f"got {traj!r}")
        gap = float(np.max(np.abs(traj.start - self._q)))
        if gap > 1e-6:
            raise ParameterError(f"follow: the trajectory starts {gap:.3g} away from the "
                                 f"current joints; move to its start first")
        vmax, amax = self._limits()
        m = timed_motion(traj, vmax, amax, self._dt, "follow", self._q,
                         max_duration=self._left())
        check_limits(self.robot.qlim, m.q, f"the {what}", self.robot.joint_types)
        self._run(m, what)

    @_logs_faults
    def move_joints_delta(self, dq: Mapping[int, float]) -> None:
        """Joint-interpolated move by increments: joint index (1-based) -> change (rad/m).

        >>> from armkit.models import get
        >>> ctl = Controller(get("puma560")); ctl.move_joints_delta({1: 0.5})
        >>> ctl.q.round(3).tolist()
        [0.5, 1.571, -1.571, 0.0, 0.0, 0.0]
        """
        q1 = self._q.copy()
        for j, d in dict(dq).items():
            jj = self._joint_index(j)
            dv = float(d)
            if not math.isfinite(dv):
                raise NonFiniteError(f"DMOVE: joint {j} increment must be finite, got {d!r}")
            q1[jj] += dv
        check_limits(self.robot.qlim, q1[None], "DMOVE", self.robot.joint_types)
        self._run(joint_motion(self._q, q1, *self._limits(), self._dt,
                               max_duration=self._left()), "joint move")

    @_logs_faults
    def drive(self, joint: int, change: float, speed_percent: float) -> None:
        """Move one joint by ``change`` (rad or m) at ``speed_percent`` of its rated speed
        and acceleration (times the monitor speed).

        >>> from armkit.models import get
        >>> ctl = Controller(get("puma560")); ctl.drive(1, 0.5, 50)
        >>> round(float(ctl.q[0]), 3), round(ctl.time, 2)
        (0.5, 0.91)
        """
        j = self._joint_index(joint)
        sp = _percent(speed_percent, "DRIVE speed")
        frac = sp / 100.0 * self._monitor / 100.0
        if frac > 1.0 + 1e-12:
            raise self._fault(f"DRIVE at {sp:g}% x monitor {self._monitor:g}% exceeds joint "
                              f"{joint}'s rated speed", FaultKind.SPEED)
        q1 = self._q.copy()
        q1[j] += float(change)
        check_limits(self.robot.qlim, q1[None], "DRIVE", self.robot.joint_types)
        vmax = self._motion.qd_max * frac
        amax = self._motion.qdd_max * frac * min(self._accel) / 100.0
        self._run(joint_motion(self._q, q1, vmax, amax, self._dt, "drive",
                               max_duration=self._left()), "drive")

    @_logs_faults
    def ready(self) -> None:
        """Joint move to the robot's ``ready`` pose.

        >>> from armkit.models import get
        >>> ctl = Controller(get("puma560"), q0=np.zeros(6)); ctl.ready()
        >>> ctl.q.round(4).tolist()
        [0.0, 1.5708, -1.5708, 0.0, 0.0, 0.0]
        """
        self.move(JointTarget(self.robot.poses["ready"]))

    @_logs_faults
    def delay(self, seconds: float) -> None:
        """Stand still for ``seconds`` (rounded up to ticks); a watched input can cut it short.

        >>> from armkit.models import get
        >>> ctl = Controller(get("puma560")); ctl.delay(0.123); round(ctl.time, 2)
        0.13
        """
        s = float(seconds)
        if not (math.isfinite(s) and s >= 0):
            raise ParameterError(f"DELAY: expected a time >= 0 (s), got {seconds!r}")
        k = self._ticks(s)
        self._budget(k, "DELAY")
        stop = self._watches.first_trigger(self._tick, k)
        self._hold(k if stop is None else stop)
        self._log(f"delay {s:g} s" + ("" if stop is None else " (interrupted)"))
        self._watches.deliver()

    # ================================================================== end effector
    @_logs_faults
    def open_gripper(self, immediate: bool = False, *, seconds: float | None = None) -> None:
        """Open the fingers: at the start of the next motion, or now (then the gripper's
        ``speed_s`` passes, or ``seconds`` (+) when given). A held part is released where
        it is.

        >>> from armkit.models import get
        >>> ctl = Controller(get("puma560")); ctl.close_gripper(True); ctl.open_gripper(True)
        >>> ctl.gripper.open, round(ctl.time, 2), ctl.outputs
        (True, 0.4, {5: True, 6: False})
        """
        act = GripperAction(close=False)
        if immediate:
            self._gripper_now(act, _actuation(self.cell.gripper.speed_s, seconds), "open")
        else:
            self._gripper.pending = act
            self._log("open (at the next motion)")

    @_logs_faults
    def close_gripper(self, immediate: bool = False, *, gap: float | None = None,
                      force: float | None = None, seconds: float | None = None) -> None:
        """Close the fingers, to ``gap`` (m) or fully, with ``force`` (N) or the gripper's
        ``max_force``: at the start of the next motion, or now. A part between the fingers
        at its location is picked (see :meth:`armkit.controller.parts.Parts.pick`).
        ``seconds`` (+): the time an immediate close takes instead of ``speed_s``.

        >>> from armkit.models import get
        >>> ctl = Controller(get("puma560")); ctl.close_gripper(True, gap=0.05, force=20.0)
        >>> g = ctl.gripper; g.open, round(g.gap_m, 3), g.holding
        (False, 0.05, None)
        """
        g = self.cell.gripper
        if gap is not None:
            gv = float(gap)
            if not (math.isfinite(gv) and 0 <= gv <= g.max_gap):
                raise ParameterError(f"CLOSE: gap must be between 0 and {g.max_gap * 1e3:g} "
                                     f"mm, got {gv * 1e3:g} mm")
            gap = gv
        if force is not None:
            fv = float(force)
            if not (math.isfinite(fv) and fv > 0):
                raise ParameterError(f"CLOSE: force must be > 0 (N), got {force!r}")
            force = fv
        act = GripperAction(close=True, gap=gap, force=force)
        if immediate:
            self._gripper_now(act, _actuation(g.speed_s, seconds), "close")
        else:
            self._gripper.pending = act
            self._log("close (at the next motion)")

    @_logs_faults
    def grasp(self, min_gap: float) -> bool:
        """Close now; False when the fingers end below ``min_gap`` (m): nothing was gripped.

        >>> from armkit.models import get
        >>> Controller(get("puma560")).grasp(0.01)      # nothing between the fingers
        False
        """
        self.close_gripper(True)
        ok = self._gripper.gap >= float(min_gap) - 1e-12
        self._log(f"grasp: gap {self._gripper.gap * 1e3:.1f} mm "
                  f"{'>=' if ok else '<'} {float(min_gap) * 1e3:g} mm")
        return ok

    @_logs_faults
    def center(self) -> None:
        """Close slowly until contact (twice the gripper time); a gripped part is re-seated
        with its grasp frame on the tool frame.

        >>> from armkit.models import get
        >>> ctl = Controller(get("puma560")); ctl.center(); round(ctl.time, 2)
        0.4
        """
        self._gripper_now(GripperAction(close=True), 2 * self.cell.gripper.speed_s, "center")
        if self._gripper.holding is not None:
            self._parts.center(self._gripper.holding)

    def relax(self) -> None:
        """Both gripper valves off: no force; the fingers (and any part) stay where they are.

        >>> from armkit.models import get
        >>> ctl = Controller(get("puma560")); ctl.close_gripper(True); ctl.relax()
        >>> ctl.gripper.relaxed, ctl.gripper.force_n, ctl.outputs
        (True, 0.0, {5: False, 6: False})
        """
        g = self.cell.gripper
        for s in (g.open_signal, g.close_signal):
            if s is not None:
                self._signals.set_output(s, False, self.time)
        self._gripper.force = 0.0
        self._gripper.relaxed = True
        self._log("gripper relaxed")
        self._watches.scan_now(self.time)
        self._watches.deliver()

    def operate_tool(self, rpm: float) -> None:
        """Run a powered tool at ``rpm`` (0 stops it).

        >>> from armkit.models import get
        >>> ctl = Controller(get("puma560")); ctl.operate_tool(1500); ctl.gripper.tool_rpm
        1500.0
        """
        r = float(rpm)
        if not math.isfinite(r):
            raise NonFiniteError(f"OPERATE TOOL: rpm must be finite, got {rpm!r}")
        self._gripper.tool_rpm = r
        self._log(f"tool at {r:g} rpm")

    # ================================================================== signals
    def signal(self, n: int, on: bool) -> None:
        """Set output ``n``. Turning on the cell's gripper open / close line opens / closes
        the gripper at once (without waiting for the fingers).

        >>> from armkit.models import get
        >>> ctl = Controller(get("puma560")); ctl.signal(6, True)    # the cell's close line
        >>> ctl.outputs, ctl.gripper.open
        ({6: True}, False)
        """
        port = self._port(n)
        self._signals.set_output(port, bool(on), self.time)
        self._log(f"output {port} {'on' if on else 'off'}")
        g = self.cell.gripper
        if on and port == g.open_signal:
            self._actuate(GripperAction(close=False), valves=False)
        elif on and port == g.close_signal:
            self._actuate(GripperAction(close=True), valves=False)
        self._watches.scan_now(self.time)
        self._watches.deliver()

    def input(self, n: int) -> bool:
        """State of input ``n`` now (from the cell's script; off when not scripted).

        >>> from armkit.models import get
        >>> ctl = Controller(get("puma560"), {"inputs": {3: {"follows": 4}}})
        >>> ctl.input(3), (ctl.signal(4, True), ctl.input(3))[1]
        (False, True)
        """
        return self._signals.input(self._port(n), self.time)

    def set_input(self, n: int, on: bool, *, at: float | None = None) -> None:
        """(+) Input ``n`` turns ``on`` (True) or off at simulated time ``at`` (default: now),
        set from outside the cell's script (an operator, the studio): a WAIT for it
        proceeds then, a REACT watching it fires then. From the first such change on, the
        input follows only these changes. ``at`` may not lie before the present.

        >>> from armkit.models import get
        >>> ctl = Controller(get("puma560"))
        >>> ctl.set_input(12, True, at=2.5); ctl.wait_input(12), ctl.time
        (True, 2.5)
        """
        port = self._port(n)
        t = self.time if at is None else float(at)
        if not (math.isfinite(t) and t >= self.time - 1e-9):
            raise ParameterError(f"input {port}: a change at {at!r} s lies before the "
                                 f"present ({self.time:g} s); simulated time does not run "
                                 "backwards")
        self._signals.set_input(port, bool(on), max(t, self.time))
        self._log(f"input {port} set {'on' if on else 'off'} at {t:.2f} s")
        self._watches.scan_now(self.time)
        self._watches.deliver()

    @_logs_faults
    def wait_input(self, n: int, on: bool = True, *, timeout: float | None = None,
                   until: float | None = None, since: float | None = None) -> bool | None:
        """Advance simulated time until input ``n`` is ``on`` (True) or off (False).

        Returns True when it is (at once if it already is), False when a watched input
        interrupted the wait (see :meth:`watch`). After ``timeout`` seconds (default: the
        cell's ``wait_timeout``) time stands at the deadline and ``ControllerFault`` of kind
        ``"timeout"`` is raised; at the time budget, kind ``"time_budget"``.

        ``until`` (+, s of simulated time) stops the wait there, without a fault, when it
        would last longer: then time stands at ``until`` (rounded up to a tick) and the
        result is None; call again with ``since``, the time the wait began, to go on
        waiting (the timeout counts from ``since``). A resumable program machine uses this.

        >>> from armkit.models import get
        >>> ctl = Controller(get("puma560"), {"inputs": {12: [{"at": 2.0, "on": True}]}})
        >>> ctl.wait_input(12), ctl.time
        (True, 2.0)
        >>> ctl.wait_input(13, timeout=1.5)
        Traceback (most recent call last):
        ...
        armkit.errors.ControllerFault: WAIT: input 13 did not turn on within 1.5 s (simulated)
        >>> ctl.wait_input(13, until=4.0), ctl.time
        (None, 4.0)
        """
        port = self._port(n)
        want = bool(on)
        if self._signals.input(port, self.time) == want:
            return True
        limit = self.cell.wait_timeout if timeout is None else float(timeout)
        if not (limit >= 0):
            raise ParameterError(f"WAIT: timeout must be >= 0 (s), got {timeout!r}")
        t0 = self.time
        waited = 0 if since is None else max(0, self._tick - round(since / self._dt))
        k_max = self._max_ticks - self._tick
        by_timeout = math.isfinite(limit) and self._ticks(limit) - waited <= k_max
        k_limit = max(0, self._ticks(limit) - waited) if by_timeout else k_max
        when = self._signals.first_state(port, want, t0, t0 + k_limit * self._dt)
        k_reach = None if when is None else min(self._tick_after(when - t0), k_limit)
        k = k_limit if k_reach is None else k_reach
        state = "on" if want else "off"
        stop = self._watches.first_trigger(self._tick, k)
        k_until = None if until is None else self._ticks(float(until) - t0)
        if k_until is not None and k_until < k and (stop is None or stop > k_until):
            self._hold(k_until)
            return None
        if stop is not None and (k_reach is None or stop < k_reach):
            self._hold(stop)
            self._log(f"wait for input {port} {state}: interrupted by a reaction")
            self._watches.deliver()
            return False
        self._hold(k)
        if k_reach is not None:
            self._log(f"input {port} {state} after {(waited + k) * self._dt:.2f} s of "
                      "waiting")
            self._watches.deliver()
            return True
        if by_timeout:
            raise self._fault(f"WAIT: input {port} did not turn {state} within "
                              f"{limit:g} s (simulated)", FaultKind.TIMEOUT)
        raise self._fault(f"WAIT: input {port} did not turn {state} before the time budget "
                          f"of {self.max_time:g} s ran out", FaultKind.TIME_BUDGET)

    def watch(self, n: int, callback: Callable[[Reaction], Any] | None = None, *,
              on: bool = True, immediate: bool = False) -> None:
        """Watch input ``n`` for a transition into state ``on`` (REACT / REACTI).

        The input must change after this call (an input already in the state must leave it
        and come back). When it does, the watch is removed and a :class:`Reaction` is queued
        (read it with :meth:`pop_reaction`); ``callback(reaction)``, if given, is called
        when the operation that noticed it returns (an exception from it propagates).

        ``immediate=False`` (REACT): a motion in progress completes first; a delay or a
        wait is cut short at the transition. ``immediate=True`` (REACTI): a motion in
        progress is also interrupted at that tick: it stops there (``reacti_stop="halt"``,
        the default) or brakes from there to rest within the joints' deceleration limits
        (``reacti_stop="brake"``, see :meth:`armkit.controller.motion.Motion.stopped`).

        >>> from armkit.models import get
        >>> ctl = Controller(get("puma560"), {"inputs": {16: [{"at": 0.3, "on": True}]}})
        >>> ctl.watch(16, immediate=True)
        >>> ctl.move(("joints", [1.0, 1.2, -1.6, 0, 0, 0])); round(ctl.time, 2)
        0.3
        >>> ctl.pop_reaction()
        Reaction(port=16, on=True, time=0.3, immediate=True)
        """
        port = self._port(n)
        self._watches.watch(port, callback, on=bool(on), immediate=bool(immediate),
                            now=self.time)

    def unwatch(self, n: int) -> None:
        """Stop watching input ``n`` (IGNORE); no error when it was not watched.

        >>> from armkit.models import get
        >>> ctl = Controller(get("puma560"), {"inputs": {16: [{"at": 0.3, "on": True}]}})
        >>> ctl.watch(16); ctl.unwatch(16); ctl.delay(1.0); ctl.reactions
        []
        """
        self._watches.unwatch(self._port(n))

    def pop_reaction(self) -> Reaction | None:
        """The earliest reaction not yet taken, or None.

        >>> from armkit.models import get
        >>> Controller(get("puma560")).pop_reaction() is None
        True
        """
        return self._watches.pop()

    @property
    def reactions(self) -> list[Reaction]:
        """Reactions noticed and not yet taken (earliest first)."""
        return list(self._watches.reactions)

    # ================================================================== internals
    def _log(self, message: str) -> None:
        self.log.append(Event(self.time, self._line, self._instruction, message))

    def _fault(self, reason: str, kind: FaultKind) -> ControllerFault:
        return ControllerFault(reason, kind)

    def _joints(self, q: object, name: str) -> np.ndarray:
        a = np.asarray(q, dtype=np.float64)
        if a.shape != (self.robot.n,):
            raise ShapeError(f"{name}: expected {self.robot.n} joint values, got shape "
                             f"{a.shape}")
        if not np.isfinite(a).all():
            raise NonFiniteError(f"{name}: joint values must be finite, got {a.tolist()}")
        return a

    def _joint_index(self, j: object) -> int:
        try:
            jj = int(j)  # type: ignore[call-overload]
        except (TypeError, ValueError):
            jj = 0
        if not 1 <= jj <= self.robot.n:
            raise ParameterError(f"joint number must be 1 .. {self.robot.n}, got {j!r}")
        return jj - 1

    def _port(self, n: object) -> int:
        try:
            p = int(n)  # type: ignore[call-overload]
        except (TypeError, ValueError):
            p = 0
        if p < 1:
            raise ParameterError(f"signal number must be a whole number >= 1, got {n!r}")
        return p

    def _ticks(self, seconds: float) -> int:
        return max(0, int(math.ceil(seconds / self._dt - 1e-7)))

    def _tick_after(self, seconds: float) -> int:
        return self._ticks(seconds)

    def _fold(self) -> Any:
        r = self.robot
        if np.array_equal(self._tool, np.eye(4)) and np.array_equal(self._base, np.eye(4)) \
                and np.array_equal(self._mount, np.eye(4)):
            return r
        return r.replace(base=self._mount @ self._base @ r.base, tool=r.tool @ self._tool)

    def _retool(self, tool: np.ndarray, base: np.ndarray) -> None:
        old = self.pose
        self._tool, self._base = tool, base
        self._arm = self._fold()
        self._pose = None
        self._parts.retool(old, self.pose)

    def _units_hint(self) -> str:
        """"; the cell's units are mm, deg ..." for an unreachable target when every location
        of the cell is within a few mm of the origin (:meth:`Cell.units_hint`), else ""."""
        if self._hint_text is None:
            from armkit.kinematics.ik.reach import reach_ball

            text = self.cell.units_hint(reach_ball(self._arm)[1]) if self.cell.locations \
                else ""
            self._hint_text = f"; {text}" if text else ""
        return self._hint_text

    def _where(self, T: np.ndarray) -> str:
        x, y, z = T[:3, 3] * 1e3
        return f"({x:.1f}, {y:.1f}, {z:.1f}) mm"

    def _check_speed(self) -> float:
        frac = self.speed_fraction
        if frac > 1.0 + 1e-12:
            raise self._fault(f"speed {self._program_speed:g}% x monitor {self._monitor:g}% "
                              f"= {frac * 100:g}% of the rated joint speed; at most 100%",
                              FaultKind.SPEED)
        return frac

    def _limits(self) -> tuple[np.ndarray, np.ndarray]:
        frac = self._check_speed()
        return (self._motion.qd_max * frac,
                self._motion.qdd_max * frac * min(self._accel) / 100.0)

    def _target(self, target: object, what: str) -> tuple[np.ndarray, bool]:
        """Joint vector for a motion target; True when it used the configuration request."""
        t = as_target(target, what, self.robot.n)
        if isinstance(t, JointTarget):
            q = self._joints(t.q, f"{what} target")
            check_limits(self.robot.qlim, q[None], f"{what} to the precision point",
                         self.robot.joint_types)
            return q, False
        T = _transform(t.T, f"{what} target")
        request = self._config_request or None
        res = self._arm.ik(T, q0=self._q, config=request)
        if not res.ok:
            status = getattr(res.status, "name", str(res.status))
            cfg = f" in configuration {' '.join(sorted(request))}" if request else ""
            raise self._fault(f"{what}: {self._where(T)} cannot be reached{cfg}: "
                              f"{in_mm(res.message) or status}{self._units_hint()}",
                              ik_fault_kind(res.status))
        return np.asarray(res.q, dtype=np.float64), bool(request)

    def _brake(self) -> np.ndarray:
        """Deceleration limits of a REACTI stop: those of the program speed (or the rated
        ones if the speed is above 100 %)."""
        frac = min(self.speed_fraction, 1.0)
        return self._motion.qdd_max * frac * min(self._accel) / 100.0

    def _left(self) -> float:
        """Seconds left of the time budget."""
        return (self._max_ticks - self._tick) * self._dt + 1e-9

    def _budget(self, ticks: int, what: str) -> None:
        if self._tick + ticks > self._max_ticks:
            raise self._fault(f"{what} would end at {(self._tick + ticks) * self._dt:.2f} s, "
                              f"past the time budget of {self.max_time:g} s",
                              FaultKind.TIME_BUDGET)

    def _run(self, m: Motion, what: str, *, consume_request: bool = False) -> None:
        """Check a planned motion, then perform it (gripper action, samples, reactions)."""
        held = self._gripper.holding
        pending = self._gripper.pending
        if pending is not None and not pending.close:
            held = None                    # an OPEN at the start of this motion lets go
        if self.cell.floor_z is not None:          # no floor_z (or no cell): no floor
            check_floor(self._arm, m.q, self.cell.floor_z, f"the {what}",
                        None if held is None else self._parts.load(held))
        self._check_collision(m, what, held, pending)
        self._budget(m.ticks, f"the {what}")
        if consume_request:
            self._config_request = frozenset()
        if self._gripper.pending is not None:
            act, self._gripper.pending = self._gripper.pending, None
            self._actuate(act, valves=True)
            self._watches.scan_now(self.time)
        planned = m.ticks
        stop = self._watches.first_trigger(self._tick, m.ticks, immediate_only=True)
        if stop is not None and stop < m.ticks:
            m = (m.stopped(stop, self._brake(), self._dt, self.robot.qlim)
                 if self.reacti_stop == "brake" else m.halted(stop))
        guarded = False
        if self.guard is not None and m.ticks:
            k = self.guard(self._arm.fk(np.ascontiguousarray(m.q)))
            if k is not None and 1 <= k < m.ticks:
                m, guarded = m.halted(int(k)), True
        t0 = self.time
        self._append(m)
        note = (" (stopped by a force monitor)" if guarded else
                " (stopped by REACTI)" if m.ticks < planned else "")
        self._log(f"{what} done in {self.time - t0:.2f} s{note}")
        self._watches.deliver()

    def _check_collision(self, m: Motion, what: str, held: str | None,
                         pending: GripperAction | None) -> None:
        """Check the planned motion for collision along its whole path; record its
        clearance; a collision is a fault (kind ``"collision"``) in mode "fault"."""
        col = self._collide
        if m.ticks == 0 or not col.active(self._arm):
            return
        T = self.pose
        parts = self._parts.states(T, self.time)
        exclude: frozenset[str] = frozenset()
        if pending is not None and pending.close and held is None:
            # the part a close at the start of this motion picks is not an obstacle
            exclude = frozenset(n for n, st in parts.items()
                                if not st.held and st.arrived and float(np.linalg.norm(
                                    st.pose[:3, 3] - T[:3, 3]))
                                <= self._specs[n].grasp_tolerance)
        load = None if held is None else self._parts.load(held)
        ck = col.checker(self._arm, parts, self._specs, load, exclude)
        res = col.check(ck, self._q, m.q)
        col.record(self._line, self._instruction, what, self.time, self._dt, m.ticks, res)
        if res.hit is not None:
            text = f"the {what}: {describe_hit(res.hit, self.time, self._dt)}"
            if col.mode == "fault":
                raise self._fault(text, FaultKind.COLLISION)
            self._log(f"collision (reported): {text}")

    def _append(self, m: Motion) -> None:
        if m.ticks == 0:
            return
        self._recorder.append(self._tick, m.q, m.qd)
        window0 = self._tick
        self._tick += m.ticks
        self._q = m.q_end.copy()
        self._pose = None
        self._watches.scan(window0, self._tick)

    def _hold(self, k: int) -> None:
        if k <= 0:
            return
        self._recorder.hold(self._tick, self._q, k)
        window0 = self._tick
        self._tick += k
        self._watches.scan(window0, self._tick)

    def _gripper_now(self, act: GripperAction, seconds: float, what: str) -> None:
        k = self._ticks(seconds)
        self._budget(k, what)
        self._actuate(act, valves=True)
        self._watches.scan_now(self.time)
        self._hold(k)
        self._watches.deliver()

    def _actuate(self, act: GripperAction, *, valves: bool) -> None:
        """Open or close the fingers now, picking or releasing a part."""
        g, spec = self._gripper, self.cell.gripper
        if valves:
            for s, on in ((spec.open_signal, not act.close), (spec.close_signal, act.close)):
                if s is not None:
                    self._signals.set_output(s, on, self.time)
        if not act.close:
            held = g.holding
            g.set_open()
            if held is not None:
                where = self._parts.release(held, self.pose)
                states = self._parts.states(self.pose, self.time)
                fall = self._collide.drop(held, states[held].pose, states, self._specs)
                if fall > 1e-9:
                    where = self._parts.drop(held, fall)
                self._log(f"released {held}" + (f" at {where}" if where else
                                                 f" at {self._where(states[held].pose)}")
                          + (f" (dropped {fall * 1e3:.1f} mm)" if fall > 1e-9 else ""))
            else:
                self._log("gripper open")
            return
        force = spec.max_force if act.force is None else act.force
        target = 0.0 if act.gap is None else act.gap
        if g.holding is not None:
            g.set_closed(g.gap, force, g.holding)
            return
        before = g.gap
        name = self._parts.pick(self.pose, self.time, g.gap, target)
        if name is None:
            g.set_closed(target, force if target == 0.0 else 0.0, None)
            if target > before:   # a servo gripper driven to a wider gap opens
                self._log(f"gripper opened to a gap of {target * 1e3:.1f} mm")
            elif target > 0.0:    # narrower, but still apart, holding nothing
                self._log(f"gripper moved to a gap of {target * 1e3:.1f} mm")
            else:
                self._log(f"gripper closed on nothing (gap {target * 1e3:.1f} mm)")
        else:
            g.set_closed(self._parts.width(name), force, name)
            self._log(f"picked {name}")


__all__ = ["NOMINAL_TOOL_SPEED", "Controller", "Event", "Reaction", "SampleRecord"]

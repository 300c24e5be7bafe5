"""The machine: runs the instruction set (:mod:`armkit.program.isa`) against a simulated
controller (:class:`armkit.controller.Controller`).

It owns the program state (variables, locations, the call stack, REACT watches, the
instruction budget) and converts the user's units (mm, degrees) to SI for the controller.
A run-time problem (a :class:`~armkit.errors.ControllerFault`, or a run-time error such as
a division by zero) stops the program where it happened: the :class:`Outcome` holds the
:class:`~armkit.errors.ValError` (line, column, reason, :class:`~armkit.errors.FaultKind`),
and the controller keeps the state up to the fault. The force-sensing instructions are in
:mod:`armkit.program.force`.

The machine is resumable. After :meth:`Machine.start`, :meth:`~Machine.resume` runs on
until the program ends, a ``PAUSE``, a fault, or one of the stops it is given:

* :meth:`~Machine.run_until` ``(t)`` stops at the first instruction boundary at or after
  simulated time ``t`` (a motion or a DELAY runs whole; a WAIT for an input stops at ``t``
  and goes on waiting when resumed);
* :meth:`~Machine.step` runs one instruction;
* :meth:`~Machine.pause` (from a callback or another thread) stops at the next boundary;
* :meth:`~Machine.set_input` changes an input at a given simulated time (a WAIT for it
  proceeds then).

Each stop returns an :class:`Outcome` with status PAUSED; ``resume()`` continues, and the
pieces add up to the same run as one :meth:`~Machine.run` (today's run to completion).
"""
from __future__ import annotations

import enum
import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

from armkit.controller.targets import JointTarget, PoseTarget
from armkit.errors import ArmkitInputError, ControllerFault, FaultKind, ValError
from armkit.kinematics.ik.labels import GROUP
from armkit.program import isa
from armkit.program import locations as L
from armkit.program.evaluate import Evaluator
from armkit.program.force import ForceSensing
from armkit.spatial import rotz

__all__ = ["DEFAULT_MAX_INSTRUCTIONS", "Machine", "Outcome", "Status"]

#: The instruction budget of one run (``max_instructions``): a program that would run more
#: instructions stops with a fault (kind ``error``, "instruction budget of N exceeded")
#: after exactly this many, so a runaway loop (``10 GOTO 10``) ends in about a second of
#: wall time instead of hanging. Raise it for a long motion-free computation.
DEFAULT_MAX_INSTRUCTIONS = 1_000_000
LB = 4.4482216152605       # N per pound-force
IPS = 0.0254               # m/s per inch/s


class Status(enum.Enum):
    """How a run ended (or stopped)."""

    COMPLETED = "completed"   # ran to its end (or STOP/HALT)
    PAUSED = "paused"         # at a PAUSE, or stopped by run_until/step/pause; resume goes on
    FAULT = "fault"           # a run-time fault; ``error`` says where and why


@dataclass(frozen=True)
class Outcome:
    """Where a run (or a piece of one) ended.

    ``paused_by`` says what stopped a PAUSED run: ``"PAUSE"`` (the instruction),
    ``"until"`` (the time of :meth:`Machine.run_until`), ``"step"`` or ``"pause"``.
    """

    status: Status
    error: ValError | None = None
    cycles: int = 0
    instructions: int = 0
    paused_by: str = ""


class _Pause(Exception):
    pass


class _EndCycle(Exception):
    pass


class _Halt(Exception):
    pass


@dataclass
class _Frame:
    routine: isa.Routine
    pc: int
    kind: str               # "call", "gosub", "block", "react"
    block: str = ""
    data: Any = None        # CallSub: (saved slots, result slots, the call)


#: instructions whose handlers never write the controller's log (nor change the running
#: routine): the machine skips their ``ctl.context`` call, the largest cost of a tight loop
_QUIET = frozenset({isa.Jump, isa.JumpIf, isa.SetReal, isa.Nop})

#: no robot reaches farther than this (m): a target beyond it is unreachable at once
FAR = 1e6


def _sane(T: np.ndarray) -> np.ndarray:
    """T, or a fault when its position is not finite or absurdly far (before the controller
    does arithmetic on it)."""
    p = T[:3, 3]
    if not (np.isfinite(T).all() and float(np.max(np.abs(p))) < FAR):
        raise ControllerFault(f"a target {float(np.max(np.abs(p))) * 1e3:.3g} mm from the "
                              "origin cannot be reached", FaultKind.UNREACHABLE)
    return T


class Machine:
    """Runs compiled VAL (or AML) code on a controller.

    Parameters
    ----------
    ctl : Controller
        The simulated controller (see ``/docs/controller.md``).
    unit : isa.Unit
        The compiled programs.
    locations, reals : dict
        Shared, mutable stores of location values (SI; ``#name`` for precision points) and
        numeric variables; the monitor keeps them between runs.
    max_instructions : int
        Instruction budget of one :meth:`run`; exceeding it is a run-time fault (a
        runaway loop), not a hang.
    """

    def __init__(self, ctl: Any, unit: isa.Unit, *, locations: dict | None = None,
                 reals: dict | None = None,
                 max_instructions: int = DEFAULT_MAX_INSTRUCTIONS) -> None:
        self.ctl = ctl
        self.unit = unit
        self.locations: dict[str, L.Value] = {} if locations is None else locations
        self.reals: dict[str, float] = {} if reals is None else reals
        self.max_instructions = int(max_instructions)
        self.joint_types: str = ctl.robot.joint_types
        self.ev = Evaluator(self.reals, self.locations, self)
        self.typed: list[tuple[float, int, str]] = []
        self.reacts: dict[int, tuple[str, bool]] = {}
        self.config: dict[int, str] = {}
        self.stack: list[_Frame] = []
        self.routine: isa.Routine | None = None
        self.pc = 0
        self.count = 0
        self.cycles_left = 0
        self.cycles_done = 0
        self.current: isa.Instr | None = None
        self._cycle_routine = unit.main_name
        self.force = ForceSensing(ctl, self.ev)   # AML's monitors (armkit.program.force)
        self.outcome: Outcome | None = None
        self._until: float | None = None       # the time horizon of the current resume
        self._wait: tuple[Any, int | None, float] | None = None   # a WAIT cut at it
        self._pause_requested = False
        self._dispatch: dict[type, Callable[[Any], None]] = {
            getattr(isa, k): getattr(self, "x_" + k) for k in dir(isa)
            if isinstance(getattr(isa, k), type) and issubclass(getattr(isa, k), isa.Instr)
            and hasattr(self, "x_" + k)}
        self._dispatch.update(self.force.handlers(self._goto))

    # ------------------------------------------------------------- services for Evaluator
    def here(self) -> np.ndarray:
        return np.asarray(self.ctl.pose)

    def time(self) -> float:
        return float(self.ctl.time)

    def pose_of(self, q: np.ndarray) -> np.ndarray:
        """World pose of the tool at joints q (with the controller's TOOL and BASE)."""
        f = getattr(self.ctl, "pose_of", None)
        if f is not None:
            return np.asarray(f(q))
        return np.asarray(self.ctl.base @ self.ctl.robot.fk(q) @ self.ctl.tool)

    def signal_state(self, n: float, e: isa.Expr) -> bool:
        ch = self._channel(n, e)
        return bool(self.ctl.input(abs(ch))) == (ch > 0)

    @staticmethod
    def _channel(n: float, e: isa.Expr) -> int:
        if not float(n).is_integer() or n == 0:
            raise ValError(f"a signal number is a whole number other than 0, got {n:g}",
                           e.line, e.col)
        return int(n)

    # ------------------------------------------------------------------------- running
    def start(self, name: str | None = None, cycles: int = 1) -> None:
        """Prepare to run routine ``name`` (default: the main one) ``cycles`` times
        (a negative number: until HALT or the budget); :meth:`resume` then runs it."""
        name = (name or self.unit.main_name).upper()
        if name not in self.unit.routines:
            raise ValError(f"no program {name}; known: {', '.join(self.unit.routines)}")
        self.routine = self.unit.routines[name]
        self._cycle_routine = name
        self.pc = 0
        self.stack = []
        self.cycles_left = int(cycles)
        self.cycles_done = 0
        self.count = 0
        self.outcome = None
        self._wait = None
        self._pause_requested = False

    def run(self, name: str | None = None, cycles: int = 1) -> Outcome:
        """Run to the end, a PAUSE or a fault: :meth:`start`, then :meth:`resume`.

        >>> from armkit.controller import Controller
        >>> from armkit.models import get
        >>> from armkit.val.checker import check_source
        >>> ctl = Controller(get("puma560"))
        >>> m = Machine(ctl, check_source("N = 2\\nDMOVE (J1, N * 10)"))
        >>> out = m.run()
        >>> out.status.value, out.instructions, round(float(ctl.q[0]) * 180 / 3.14159265359, 6)
        ('completed', 2, 20.0)
        """
        self.start(name, cycles)
        return self.resume()

    @property
    def done(self) -> bool:
        """True when there is nothing to resume (the program ended, faulted, or never
        started)."""
        return self.routine is None

    def run_until(self, t: float) -> Outcome:
        """Run on until simulated time ``t`` (s): stop at the first instruction boundary
        at or after it (PAUSED, ``paused_by="until"``), or earlier at the end, a PAUSE or
        a fault. A motion or a DELAY runs whole; a WAIT for an input stops at ``t`` and
        goes on waiting (its timeout counted from its start) when resumed.

        >>> from armkit.controller import Controller
        >>> from armkit.models import get
        >>> from armkit.val.checker import check_source
        >>> m = Machine(Controller(get("puma560")), check_source("DELAY 1\\nDELAY 1\\nDELAY 1"))
        >>> m.start(); out = m.run_until(1.5)
        >>> out.status.value, out.paused_by, out.instructions, m.ctl.time
        ('paused', 'until', 2, 2.0)
        >>> m.resume().status.value, m.ctl.time
        ('completed', 3.0)
        """
        return self.resume(until=float(t))

    def step(self) -> Outcome:
        """Run one instruction (and what follows it without one: the end of a routine, a
        REACT's call); PAUSED (``paused_by="step"``) unless the program ended or faulted.

        >>> from armkit.controller import Controller
        >>> from armkit.models import get
        >>> from armkit.val.checker import check_source
        >>> m = Machine(Controller(get("puma560")), check_source("N = 1\\nN = N + 1"))
        >>> m.start(); m.step().instructions, m.reals["N"]
        (1, 1.0)
        >>> m.step().status.value, m.reals["N"]
        ('completed', 2.0)
        """
        return self.resume(steps=1)

    def pause(self) -> None:
        """Ask the machine to stop at the next instruction boundary (PAUSED,
        ``paused_by="pause"``); safe to call from a controller callback or another thread.
        If it is not running, the next :meth:`resume` stops before its first instruction.
        """
        self._pause_requested = True

    def set_input(self, port: int, on: bool, *, at: float | None = None) -> None:
        """Input ``port`` turns ``on`` or off at simulated time ``at`` (default: now; not
        before the present): :meth:`armkit.controller.Controller.set_input`. A WAIT for it
        proceeds at that time.

        >>> from armkit.controller import Controller
        >>> from armkit.models import get
        >>> from armkit.val.checker import check_source
        >>> m = Machine(Controller(get("puma560")), check_source("WAIT SIG(12)\\nDELAY 1"))
        >>> m.start(); m.run_until(1.0).paused_by, m.ctl.time
        ('until', 1.0)
        >>> m.set_input(12, True, at=2.5); m.resume().status.value, m.ctl.time
        ('completed', 3.5)
        """
        self.ctl.set_input(port, on, at=at)

    def resume(self, *, until: float | None = None, steps: int | None = None) -> Outcome:
        """Continue (after :meth:`start`, a PAUSE or any stop) until the end, a PAUSE, a
        fault, simulated time ``until`` (see :meth:`run_until`) or ``steps`` instructions
        (see :meth:`step`). The monitor's PROCEED is ``resume()``."""
        if self.routine is None:
            return self.outcome or Outcome(Status.COMPLETED, None, self.cycles_done,
                                           self.count)
        ctl, dispatch, budget = self.ctl, self._dispatch, self.max_instructions
        context, quiet = ctl.context, _QUIET
        timed = until is not None
        horizon = math.inf if until is None else until - 1e-9
        left = -1 if steps is None else int(steps)
        self._until = until
        try:
            while True:
                try:
                    code = self.routine.code
                    while True:
                        # the hot loop: a few attribute reads per instruction; the clock
                        # is read only under run_until, the controller's log context is
                        # set only for instructions that may log (not those in _QUIET)
                        pc = self.pc
                        if pc >= len(code):
                            self._end_of_routine()
                            code = self.routine.code
                            continue
                        if self._pause_requested or left == 0 or (timed and
                                                                  ctl.time >= horizon):
                            return self._stopped(until, left)
                        ins = code[pc]
                        self.current = ins
                        if self.count >= budget:
                            raise ValError(f"instruction budget of {budget} exceeded: a "
                                           "runaway loop? (raise max_instructions if the "
                                           "program needs more)", ins.line, ins.col)
                        self.pc = pc + 1
                        self.count += 1
                        if left > 0:
                            left -= 1
                        t = type(ins)
                        if t in quiet:
                            dispatch[t](ins)
                        else:
                            context(ins.line, ins.text)
                            dispatch[t](ins)
                            code = self.routine.code
                        if self.reacts:
                            self._check_reacts()
                            code = self.routine.code
                except _EndCycle:
                    self.cycles_done += 1
                    if self.cycles_left > 0:
                        self.cycles_left -= 1
                    if self.cycles_left == 0:
                        return self._end(Outcome(Status.COMPLETED, None, self.cycles_done,
                                                 self.count))
                    self.routine = self.unit.routines[self._cycle_routine]
                    self.pc, self.stack = 0, []
                except _Halt:
                    self.cycles_done += 1
                    return self._end(Outcome(Status.COMPLETED, None, self.cycles_done,
                                             self.count))
                except _Pause:
                    return Outcome(Status.PAUSED, None, self.cycles_done, self.count,
                                   "PAUSE")
                except ControllerFault as f:
                    return self._fault(f"{f.reason}", f.kind)
                except ValError as err:
                    return self._fault(err.reason, FaultKind.ERROR, err)
                except ArmkitInputError as err:   # a bad value reached the controller
                    return self._fault(str(err), FaultKind.ERROR)
                except (ArithmeticError, ValueError) as err:  # e.g. math domain errors
                    return self._fault(f"run-time error: {err}", FaultKind.ERROR)
        finally:
            self._until = None

    def _stopped(self, until: float | None, left: int) -> Outcome:
        if self._pause_requested:
            self._pause_requested = False
            by = "pause"
        else:
            by = "step" if left == 0 else "until"
        return Outcome(Status.PAUSED, None, self.cycles_done, self.count, by)

    def _end(self, out: Outcome) -> Outcome:
        self.routine = None
        self.outcome = out
        return out

    def _goto(self, target: int) -> None:
        self.pc = target

    def _fault(self, reason: str, kind: FaultKind, err: ValError | None = None) -> Outcome:
        ins = self.current
        if err is not None and err.line:
            line, col = err.line, err.column
        else:
            line, col = (ins.line, ins.col) if ins else (0, 0)
        routine = self.routine.name if self.routine else None
        e = ValError(reason, line, col, program=routine, kind=kind)
        return self._end(Outcome(Status.FAULT, e, self.cycles_done, self.count))

    def _end_of_routine(self) -> None:
        if self.stack:
            self._return()
        else:
            raise _EndCycle

    def _return(self) -> None:
        f = self.stack.pop()
        self.routine, self.pc = f.routine, f.pc

    def _push(self, kind: str, block: str = "") -> None:
        assert self.routine is not None
        if len(self.stack) > 1000:
            raise ValError("calls nested more than 1000 deep (a recursion without end?)")
        self.stack.append(_Frame(self.routine, self.pc, kind, block))

    # ------------------------------------------------------------------------ helpers
    def target_of(self, v: L.Value) -> Any:
        """A controller move target from a location value."""
        if isinstance(v, L.PrecisionPoint):
            return JointTarget(v.q)
        if isinstance(v, L.Path):
            raise ValError("expected one location, got a path")
        return PoseTarget(_sane(v))

    def _seq(self, e: isa.Expr) -> tuple[L.Value, ...]:
        v = self.ev.loc(e)
        return v.points if isinstance(v, L.Path) else (v,)

    def _value(self, e: isa.Expr, what: str, *, positive: bool = False) -> float:
        v = self.ev.num(e)
        if positive and v <= 0:
            raise ValError(f"{what} must be greater than 0, got {v:g}", e.line, e.col)
        return v

    # --------------------------------------------------------------------------- motion
    def x_MoveTo(self, i: isa.MoveTo) -> None:
        ctl = self.ctl
        points = self._seq(i.target)
        via = None
        if i.via is not None:
            v = self.ev.loc(i.via)
            if isinstance(v, L.Path):
                raise ValError("VIA needs one location, got a path", i.via.line, i.via.col)
            via = self.target_of(v)
        for p in points:
            if i.approach is not None:
                T = self.pose_of(p.q) if isinstance(p, L.PrecisionPoint) else p
                tgt: Any = PoseTarget(_sane(L.approach(np.asarray(T),
                                                       self.ev.num(i.approach))))
            else:
                tgt = self.target_of(p)
            if i.straight:
                ctl.move_straight(tgt.T if isinstance(tgt, PoseTarget) else
                                  self.pose_of(tgt.q))
            elif via is not None:
                ctl.move(tgt, via=via)
            else:
                ctl.move(tgt)

    def x_Depart(self, i: isa.Depart) -> None:
        T = _sane(L.depart(np.asarray(self.ctl.pose), self.ev.num(i.distance)))
        if i.straight:
            self.ctl.move_straight(T)
        else:
            self.ctl.move(PoseTarget(T))

    def x_Translate(self, i: isa.Translate) -> None:
        d = [self.ev.num(e) for e in i.offsets]
        T = _sane(L.shift(np.asarray(self.ctl.pose), *d))
        self.ctl.move_straight(T)

    def _joint(self, j: float, e: isa.Expr) -> int:
        n = self.ctl.robot.n
        if not float(j).is_integer() or not 1 <= j <= n:
            raise ValError(f"joint number must be 1 to {n} for {self.ctl.robot.name}, got "
                           f"{j:g}", e.line, e.col)
        return int(j)

    def x_MoveJoints(self, i: isa.MoveJoints) -> None:
        scale = L.joint_scale(self.joint_types)
        dq: dict[int, float] = {}
        for j, d in zip(i.joints, i.deltas):
            jj = self._joint(j, d)
            dq[jj] = dq.get(jj, 0.0) + self.ev.num(d) * scale[jj - 1]
        self.ctl.move_joints_delta(dq)

    def x_Drive(self, i: isa.Drive) -> None:
        j = self._joint(self.ev.num(i.joint), i.joint)
        change = self.ev.num(i.change) * L.joint_scale(self.joint_types)[j - 1]
        self.ctl.drive(j, change, self._value(i.speed, "DRIVE's speed", positive=True))

    def x_Ready(self, i: isa.Ready) -> None:
        self.ctl.ready()

    def x_Align(self, i: isa.Align) -> None:
        self.ctl.move(PoseTarget(L.align(np.asarray(self.ctl.pose))))

    def x_Delay(self, i: isa.Delay) -> None:
        s = self.ev.num(i.seconds)
        if s < 0:
            raise ValError(f"DELAY needs a time >= 0 s, got {s:g}", i.seconds.line,
                           i.seconds.col)
        self.ctl.delay(s)

    # ------------------------------------------------------------ speed, configuration
    def x_SetSpeed(self, i: isa.SetSpeed) -> None:
        v = self._value(i.value, "SPEED", positive=True)
        if i.unit == "%":
            self.ctl.set_speed(v, always=i.always)
        else:
            self.ctl.set_tool_speed(v * (IPS if i.unit == "IPS" else L.MM))

    def x_SetAccel(self, i: isa.SetAccel) -> None:
        a = self._value(i.accel, "ACCEL", positive=True)
        d = None if i.decel is None else self._value(i.decel, "ACCEL's deceleration",
                                                  positive=True)
        self.ctl.set_accel(a, d)

    def x_SetConfig(self, i: isa.SetConfig) -> None:
        self.config[GROUP[i.label]] = i.label
        self.ctl.request_config(set(self.config.values()))

    def x_SetTool(self, i: isa.SetTool) -> None:
        T = L.null() if i.loc is None else self.ev.transform(i.loc, "TOOL")
        self.ctl.set_tool(T)

    def x_SetBase(self, i: isa.SetBase) -> None:
        if len(i.args) == 1:
            T = self.ev.transform(i.args[0], "BASE")
        else:
            v = [self.ev.num(e) for e in i.args]
            T = L.trans(*v[:3])
            if len(v) == 4:
                T[:3, :3] = rotz(v[3] * L.DEG)
        self.ctl.set_base(T)

    # -------------------------------------------------------------------- end effector
    def x_Gripper(self, i: isa.Gripper) -> None:
        ctl = self.ctl
        if i.action == "OPEN":
            ctl.open_gripper(i.immediate)
        elif i.action == "CLOSE":
            gap = force = None
            if i.amount is not None:
                v = self.ev.num(i.amount)
                if v < 0 or (i.unit == "LB" and v == 0):
                    raise ValError(f"CLOSE {v:g} {i.unit}: expected a value > 0",
                                   i.amount.line, i.amount.col)
                if i.unit == "MM":
                    gap = v * L.MM
                else:
                    force = v * LB
            ctl.close_gripper(i.immediate, gap=gap, force=force)
        elif i.action == "CENTER":
            ctl.center()
        else:
            ctl.relax()

    def x_Grasp(self, i: isa.Grasp) -> None:
        ok = self.ctl.grasp(self._value(i.width, "GRASP's width") * L.MM)
        if not ok and i.target is not None:
            self.pc = i.target

    def x_OperateTool(self, i: isa.OperateTool) -> None:
        self.ctl.operate_tool(self.ev.num(i.rpm))

    # ------------------------------------------------------------------------- signals
    def _items(self, items: isa.SignalItems) -> list[tuple[int, bool]]:
        out = []
        for e, st in items:
            ch = self._channel(self.ev.num(e), e)
            if st is not None and ch < 0:
                raise ValError(f"signal {ch}: a negative number already means OFF; write "
                               f"{-ch}, {'ON' if st else 'OFF'}", e.line, e.col)
            out.append((abs(ch), ch > 0 if st is None else st))
        return out

    def x_SetSignals(self, i: isa.SetSignals) -> None:
        for ch, on in self._items(i.items):
            self.ctl.signal(ch, on)

    def _cut_wait(self, port: int | None, since: float) -> None:
        """The WAIT now running reached the time horizon of :meth:`run_until`: run it
        again when resumed (not counted twice), waiting on since ``since``."""
        self._wait = (self.current, port, since)
        self.pc -= 1
        self.count -= 1

    def _waited_since(self, port: int | None) -> float | None:
        """When the WAIT now running began waiting on ``port``, if a horizon cut it."""
        w = self._wait
        if w is not None and w[0] is self.current and w[1] == port:
            self._wait = None
            return w[2]
        return None

    def x_WaitSignals(self, i: isa.WaitSignals) -> None:
        items = self._items(i.items)
        for _ in range(1000):
            for ch, on in items:
                since = self._waited_since(ch)
                t0 = self.ctl.time if since is None else since
                got = self.ctl.wait_input(ch, on, until=self._until, since=since)
                if got is None:                       # the horizon of run_until
                    self._cut_wait(ch, t0)
                    return
                if not got:                           # a REACT interrupted the wait:
                    self.pc -= 1                      # wait again after its routine
                    return
            if all(bool(self.ctl.input(ch)) == on for ch, on in items):
                return
        raise ControllerFault("WAIT: the inputs never held their states together",
                              FaultKind.TIMEOUT)

    def x_WaitUntil(self, i: isa.WaitUntil) -> None:
        c = i.cond
        if isinstance(c, isa.Fn) and c.name == "SIG":
            return self.x_WaitSignals(isa.WaitSignals(i.line, i.col, i.text,
                                                      tuple((a, None) for a in c.args)))
        cell = getattr(self.ctl, "cell", None)
        timeout = float(getattr(cell, "wait_timeout", 60.0) or 60.0)
        dt = float(getattr(self.ctl, "sample_dt", 0.01) or 0.01)
        since = self._waited_since(None)
        t0 = self.ctl.time if since is None else since
        horizon = math.inf if self._until is None else self._until - 1e-9
        while not self.ev.truth(c):
            if self.ctl.time - t0 >= timeout:
                raise ControllerFault(f"WAIT: the condition did not come true within "
                                      f"{timeout:g} s", FaultKind.TIMEOUT)
            if self.ctl.time >= horizon:
                self._cut_wait(None, t0)
                return
            self.ctl.delay(dt)

    def x_React(self, i: isa.React) -> None:
        ch = self._channel(self.ev.num(i.signal), i.signal)
        self.reacts[abs(ch)] = (i.routine, i.immediate)
        self.ctl.watch(abs(ch), on=ch > 0, immediate=i.immediate)

    def x_Ignore(self, i: isa.Ignore) -> None:
        ch = abs(self._channel(self.ev.num(i.signal), i.signal))
        self.reacts.pop(ch, None)
        self.ctl.unwatch(ch)

    def _check_reacts(self) -> None:
        """Take the first reaction the controller noticed: call its routine (one-shot, as
        in VAL: the program re-arms it with REACT)."""
        r = self.ctl.pop_reaction()
        while r is not None and r.port not in self.reacts:
            r = self.ctl.pop_reaction()
        if r is None:
            return
        routine, _ = self.reacts.pop(r.port)
        self.ctl.context(self.current.line if self.current else 0,
                         f"REACT {r.port} -> CALL {routine}")
        self._call(routine, "react")

    # ------------------------------------------------------------------ program control
    def x_Jump(self, i: isa.Jump) -> None:
        self.pc = i.target

    def x_JumpIf(self, i: isa.JumpIf) -> None:
        if self.ev.truth(i.cond) == i.when:
            self.pc = i.target

    def x_JumpIfSignals(self, i: isa.JumpIfSignals) -> None:
        if all(bool(self.ctl.input(ch)) == on for ch, on in self._items(i.items)):
            self.pc = i.target

    def _call(self, name: str, kind: str) -> None:
        assert self.routine is not None
        blocks = self.routine.blocks
        if name in blocks:
            self._push("block" if kind == "call" else kind, name)
            self.pc = blocks[name][0] + 1
            return
        r = self.unit.routines.get(name)
        if r is None:
            raise ValError(f"no program or branch named {name}")
        self._push(kind)
        self.routine, self.pc = r, 0

    def x_CallRoutine(self, i: isa.CallRoutine) -> None:
        self._call(i.name, "call")

    def x_Gosub(self, i: isa.Gosub) -> None:
        self._push("gosub")
        self.pc = i.target

    def x_Return(self, i: isa.Return) -> None:
        if self.stack:
            self._return()
        else:
            raise _EndCycle

    def x_EndBlock(self, i: isa.EndBlock) -> None:
        if self.stack:
            f = self.stack[-1]
            if f.block == i.name and f.kind in ("block", "react") and \
                    self.routine is not None and f.routine.name == self.routine.name:
                self._return()

    def x_SetReal(self, i: isa.SetReal) -> None:
        v = self.ev.num(i.expr)
        self.reals[i.name] = float(math.trunc(v)) if i.integer else v

    def x_SetLoc(self, i: isa.SetLoc) -> None:
        e = i.expr
        if i.name.startswith("#"):
            if isinstance(e, isa.Fn) and e.name == "HERE":
                self.locations[i.name] = L.PrecisionPoint(np.array(self.ctl.q, dtype=float))
                return
            v = self.ev.loc(e)
            if not isinstance(v, L.PrecisionPoint):
                raise ValError(f"precision point {i.name} needs joint values (#PPOINT(...), "
                               "another #point or HERE), got a "
                               f"{'path' if isinstance(v, L.Path) else 'transformation'}",
                               e.line, e.col)
        else:
            v = self.ev.loc(e)
            if isinstance(v, L.PrecisionPoint):   # as VAL: the point's transformation
                v = self.pose_of(v.q)
        self.locations[i.name] = v

    def x_Here(self, i: isa.Here) -> None:
        if i.name.startswith("#"):
            self.locations[i.name] = L.PrecisionPoint(np.array(self.ctl.q, dtype=float))
        else:
            self.locations[i.name] = np.array(self.ctl.pose, dtype=float)

    def x_Type(self, i: isa.Type) -> None:
        parts = []
        for e in i.items:
            if isinstance(e, isa.Const) and isinstance(e.value, str):
                parts.append(e.value)
            else:
                parts.append(f"{self.ev.num(e):g}")
        self._print(i, "".join(parts))

    def _print(self, i: isa.Instr, text: str) -> None:
        self.typed.append((float(self.ctl.time), i.line, text))
        log = getattr(self.ctl, "log", None)
        if isinstance(log, list):
            from armkit.controller import Event

            log.append(Event(float(self.ctl.time), i.line, i.text, f"typed: {text}"))

    def x_Pause(self, i: isa.Pause) -> None:
        raise _Pause

    def x_Stop(self, i: isa.Stop) -> None:
        raise _EndCycle

    def x_Halt(self, i: isa.Halt) -> None:
        raise _Halt

    def x_Nop(self, i: isa.Nop) -> None:
        pass

    # ------------------------------------------------- AML instructions (armkit.aml)
    def x_MoveJointsTo(self, i: isa.MoveJointsTo) -> None:
        scale = L.joint_scale(self.joint_types)
        q = np.array(self.ctl.q, dtype=float)
        for j, e in zip(i.joints, i.values):
            jj = self._joint(j, e)
            q[jj - 1] = self.ev.num(e) * scale[jj - 1]
        self.ctl.move(JointTarget(q))

    def x_Query(self, i: isa.Query) -> None:
        w = i.what
        if w == "MONITOR":
            v = 1.0 if self.force.monitor(str(i.arg), i).tripped else 0.0
        elif w == "JOINT":
            j = int(i.arg)  # type: ignore[arg-type]
            self._joint(j, isa.Const(i.line, i.col, float(j)))
            v = float(L.joints_user(self.ctl.q, self.joint_types)[j - 1])
        elif w == "GRIPPER":
            v = self.force.finger_gap_mm()
        elif w in ("X", "Y", "Z"):
            v = float(np.asarray(self.ctl.pose)["XYZ".index(w), 3]) / L.MM
        elif w == "SENSOR":
            assert isinstance(i.arg, isa.Expr)
            v = self.force.read(i.arg)
        else:
            raise ValError(f"unknown query {w}", i.line, i.col)
        self.reals[i.name] = v

    def _store(self, kind: str) -> dict[str, Any]:
        return self.reals if kind == "num" else (self.locations if kind == "loc"
                                                 else self.force.monitors)

    def _arg(self, kind: str, e: isa.Expr, i: isa.Instr) -> Any:
        if kind == "num":
            return self.ev.num(e)
        if kind == "loc":
            return self.ev.loc(e)
        assert isinstance(e, isa.Const)
        return self.force.monitor(str(e.value), i)

    def x_CallSub(self, i: isa.CallSub) -> None:
        vals = [self._arg(k, e, i) for k, e in zip(i.kinds, i.args)]
        missing = object()
        saved = tuple((slot, kind, self._store(kind).pop(slot, missing))
                      for slot, kind in i.saves)
        self._push("call")
        self.stack[-1].data = (saved, missing, i)
        for slot, kind, v in zip(i.params, i.kinds, vals):
            self._store(kind)[slot] = v
        self.routine, self.pc = self.unit.routines[i.routine], 0

    def x_ReturnValues(self, i: isa.ReturnValues) -> None:
        if not self.stack or self.stack[-1].data is None:
            raise _EndCycle
        vals = [self._arg(k, e, i) for k, e in zip(i.kinds, i.values)]
        saved, missing, call = self.stack[-1].data
        self._return()
        for slot, kind, v in saved:
            store = self._store(kind)
            if v is missing:
                store.pop(slot, None)
            else:
                store[slot] = v
        if call.results:
            if len(vals) != len(call.results):
                raise ValError(f"{call.routine} ended without returning a value, and this "
                               "line uses its value", call.line, call.col)
            for slot, kind, v in zip(call.results, call.rkinds, vals):
                self._store(kind)[slot] = v

    def x_Display(self, i: isa.Display) -> None:
        parts = []
        for e, k in zip(i.items, i.kinds):
            v = self.ev.num(e)
            parts.append(i.strings[int(v) - 1] if k == "str" and 1 <= v <= len(i.strings)
                         else f"{v:g}")
        text = ""
        for p in parts:                 # one space between items (unless one is there)
            if text and p and not text[-1].isspace() and not p[0].isspace():
                text += " "
            text += p
        self._print(i, text)

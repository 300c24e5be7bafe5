"""The machine: runs the instruction set (:mod:`armkit.program.isa`) against a simulated
controller (:class:`armkit.controller.Controller`).

It owns the program state (variables, locations, the call stack, REACT watches, the
instruction budget) and converts the user's units (mm, degrees) to SI for the controller.
A run-time problem (a :class:`~armkit.errors.ControllerFault`, or a run-time error such as
a division by zero) stops the program where it happened: the :class:`Outcome` holds the
:class:`~armkit.errors.ValError` (line, column, reason, :class:`~armkit.errors.FaultKind`),
and the controller keeps the state up to the fault.

This module owns the run: the dispatch of each instruction to its handler, the instruction
budget, the stops, the faults. The handlers are in the modules that own their kind of
instruction: :mod:`~armkit.program.motion` (moves, speed, the gripper),
:mod:`~armkit.program.signals` (I/O, WAIT, REACT), :mod:`~armkit.program.flow` (jumps,
calls, variables, printing) and :mod:`~armkit.program.force` (the force-sensing
instructions); the program state they share is :mod:`~armkit.program.state`.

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

from armkit.errors import ArmkitInputError, ControllerFault, FaultKind, ValError
from armkit.program import isa
from armkit.program.evaluate import Evaluator
from armkit.program.flow import CycleEnd, FlowInstructions, ProgramHalt, ProgramPause
from armkit.program.force import ForceSensing
from armkit.program.motion import MotionInstructions
from armkit.program.signals import SignalInstructions

__all__ = ["DEFAULT_MAX_INSTRUCTIONS", "Machine", "Outcome", "Status"]

#: The instruction budget of one run (``max_instructions``): a program that would run more
#: instructions stops with a fault (kind ``error``, "instruction budget of N exceeded")
#: after exactly this many, so a runaway loop (``10 GOTO 10``) ends in about a second of
#: wall time instead of hanging. Raise it for a long motion-free computation.
DEFAULT_MAX_INSTRUCTIONS = 1_000_000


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


#: instructions whose handlers never write the controller's log (nor change the running
#: routine): the machine skips their ``ctl.context`` call, the largest cost of a tight loop
_QUIET = frozenset({isa.Jump, isa.JumpIf, isa.SetReal, isa.Nop})


class Machine(MotionInstructions, SignalInstructions, FlowInstructions):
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
        self.locations = {} if locations is None else locations
        self.reals = {} if reals is None else reals
        self.max_instructions = int(max_instructions)
        self.joint_types = ctl.robot.joint_types
        self.ev = Evaluator(self.reals, self.locations, self)
        self.typed = []
        self.reacts = {}
        self.config = {}
        self.stack = []
        self.routine = None
        self.pc = 0
        self.count = 0
        self.cycles_left = 0
        self.cycles_done = 0
        self.current = None
        self._cycle_routine = unit.main_name
        self.force = ForceSensing(ctl, self.ev)
        self.outcome: Outcome | None = None
        self._until = None
        self._wait = None
        self._pause_requested = False
        self._dispatch: dict[type, Callable[[Any], None]] = {
            getattr(isa, k): getattr(self, "x_" + k) for k in dir(isa)
            if isinstance(getattr(isa, k), type) and issubclass(getattr(isa, k), isa.Instr)
            and hasattr(self, "x_" + k)}
        self._dispatch.update(self.force.handlers(self._goto))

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
                except CycleEnd:
                    self.cycles_done += 1
                    if self.cycles_left > 0:
                        self.cycles_left -= 1
                    if self.cycles_left == 0:
                        return self._end(Outcome(Status.COMPLETED, None, self.cycles_done,
                                                 self.count))
                    self.routine = self.unit.routines[self._cycle_routine]
                    self.pc, self.stack = 0, []
                except ProgramHalt:
                    self.cycles_done += 1
                    return self._end(Outcome(Status.COMPLETED, None, self.cycles_done,
                                             self.count))
                except ProgramPause:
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

    def _fault(self, reason: str, kind: FaultKind, err: ValError | None = None) -> Outcome:
        ins = self.current
        if err is not None and err.line:
            line, col = err.line, err.column
        else:
            line, col = (ins.line, ins.col) if ins else (0, 0)
        routine = self.routine.name if self.routine else None
        e = ValError(reason, line, col, program=routine, kind=kind)
        return self._end(Outcome(Status.FAULT, e, self.cycles_done, self.count))

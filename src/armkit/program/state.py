"""What a running program has, shared by the machine's instruction handlers: the
program state (:class:`ProgramState`: the variables, the routine and program counter, the
call stack, REACT watches) and the services the evaluator reads (the tool pose, the time,
the pose of joints), with the checks of a numeric argument and a joint number.

:class:`armkit.program.machine.Machine` is a :class:`ProgramState` with the instruction
handlers of :mod:`~armkit.program.motion`, :mod:`~armkit.program.signals` and
:mod:`~armkit.program.flow`; its constructor fills the state.

>>> from armkit.controller import Controller
>>> from armkit.models import get
>>> from armkit.program.machine import Machine
>>> from armkit.val.checker import check_source
>>> m = Machine(Controller(get("puma560")), check_source("N = 1"))
>>> m.pose_of(m.ctl.q).shape, m.time()
((4, 4), 0.0)
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from armkit.errors import ValError
from armkit.program import isa
from armkit.program import locations as L
from armkit.program.evaluate import Evaluator
from armkit.program.force import ForceSensing

__all__ = ["Frame", "ProgramState"]


@dataclass
class Frame:
    """One entry of the call stack: where to return to, and why it was entered."""

    routine: isa.Routine
    pc: int
    kind: str               # "call", "gosub", "block", "react"
    block: str = ""
    data: Any = None        # CallSub: (saved slots, result slots, the call)


class ProgramState:
    """The state of a program on a machine (filled by
    :class:`armkit.program.machine.Machine`), and the services its evaluator reads."""

    ctl: Any                                # the controller
    unit: isa.Unit
    locations: dict[str, L.Value]           # SI; ``#name`` for precision points
    reals: dict[str, float]
    joint_types: str
    ev: Evaluator
    force: ForceSensing                     # AML's monitors (armkit.program.force)
    typed: list[tuple[float, int, str]]     # what TYPE printed: (time, line, text)
    reacts: dict[int, tuple[str, bool]]     # port -> (routine, immediate)
    config: dict[int, str]                  # configuration group -> label requested
    stack: list[Frame]
    routine: isa.Routine | None
    pc: int
    count: int
    current: isa.Instr | None
    _until: float | None                    # the time horizon of the current resume
    _wait: tuple[Any, int | None, float] | None   # a WAIT cut at it

    # ------------------------------------------------------------- services for Evaluator
    def here(self) -> np.ndarray:
        """World pose (4, 4) of the tool now (the location function ``HERE``)."""
        return np.asarray(self.ctl.pose)

    def time(self) -> float:
        """Simulated time now (s; the function ``TIMER``)."""
        return float(self.ctl.time)

    def pose_of(self, q: np.ndarray) -> np.ndarray:
        """World pose of the tool at joints q (with the controller's TOOL and BASE)."""
        f = getattr(self.ctl, "pose_of", None)
        if f is not None:
            return np.asarray(f(q))
        return np.asarray(self.ctl.base @ self.ctl.robot.fk(q) @ self.ctl.tool)

    # ------------------------------------------------------------ checks of arguments
    def _value(self, e: isa.Expr, what: str, *, positive: bool = False) -> float:
        v = self.ev.num(e)
        if positive and v <= 0:
            raise ValError(f"{what} must be greater than 0, got {v:g}", e.line, e.col)
        return v

    def _joint(self, j: float, e: isa.Expr) -> int:
        n = self.ctl.robot.n
        if not float(j).is_integer() or not 1 <= j <= n:
            raise ValError(f"joint number must be 1 to {n} for {self.ctl.robot.name}, got "
                           f"{j:g}", e.line, e.col)
        return int(j)

    # ------------------------------------------------------------------ the call stack
    def _push(self, kind: str, block: str = "") -> None:
        assert self.routine is not None
        if len(self.stack) > 1000:
            raise ValError("calls nested more than 1000 deep (a recursion without end?)")
        self.stack.append(Frame(self.routine, self.pc, kind, block))

    def _return(self) -> None:
        f = self.stack.pop()
        self.routine, self.pc = f.routine, f.pc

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

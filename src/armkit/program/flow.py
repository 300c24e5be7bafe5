"""The machine's program control: jumps, calls of routines and named blocks (the call
stack), AML's calls with arguments and returned values, the ends of a cycle (STOP, HALT,
PAUSE), variables (numbers and locations, HERE, AML's queries) and printing (TYPE, AML's
display).

>>> from armkit.controller import Controller
>>> from armkit.models import get
>>> from armkit.program.machine import Machine
>>> from armkit.val.checker import check_source
>>> m = Machine(Controller(get("puma560")), check_source("N = 1\\n10 N = N * 2\\nIF N < 8 THEN 10"))
>>> m.run().status.value, m.reals["N"]
('completed', 8.0)
"""
from __future__ import annotations

import math
from typing import Any

import numpy as np

from armkit.errors import ValError
from armkit.program import isa
from armkit.program import locations as L
from armkit.program.state import ProgramState

__all__ = ["CycleEnd", "FlowInstructions", "ProgramHalt", "ProgramPause"]


class ProgramPause(Exception):
    """Raised by PAUSE: the machine stops, resumable."""


class CycleEnd(Exception):
    """Raised by STOP (or the end of the main routine): this cycle of the program ends."""


class ProgramHalt(Exception):
    """Raised by HALT: the program ends (all cycles)."""


class FlowInstructions(ProgramState):
    """Program control, variables and printing (a part of
    :class:`armkit.program.machine.Machine`)."""

    # ------------------------------------------------------------- the ends of routines
    def _goto(self, target: int) -> None:
        self.pc = target

    def _end_of_routine(self) -> None:
        """Return to the caller, or (in the routine the cycle runs) end the cycle."""
        if self.stack:
            self._return()
        else:
            raise CycleEnd

    # ------------------------------------------------------------------ program control
    def x_Jump(self, i: isa.Jump) -> None:
        self.pc = i.target

    def x_JumpIf(self, i: isa.JumpIf) -> None:
        if self.ev.truth(i.cond) == i.when:
            self.pc = i.target

    def x_CallRoutine(self, i: isa.CallRoutine) -> None:
        self._call(i.name, "call")

    def x_Gosub(self, i: isa.Gosub) -> None:
        self._push("gosub")
        self.pc = i.target

    def x_Return(self, i: isa.Return) -> None:
        self._end_of_routine()

    def x_EndBlock(self, i: isa.EndBlock) -> None:
        if self.stack:
            f = self.stack[-1]
            if f.block == i.name and f.kind in ("block", "react") and \
                    self.routine is not None and f.routine.name == self.routine.name:
                self._return()

    def x_Pause(self, i: isa.Pause) -> None:
        raise ProgramPause

    def x_Stop(self, i: isa.Stop) -> None:
        raise CycleEnd

    def x_Halt(self, i: isa.Halt) -> None:
        raise ProgramHalt

    def x_Nop(self, i: isa.Nop) -> None:
        pass

    # ------------------------------------------------------------------------ variables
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

    # ------------------------------------------------------------------------- printing
    def x_Type(self, i: isa.Type) -> None:
        parts = []
        for e in i.items:
            if isinstance(e, isa.Const) and isinstance(e.value, str):
                parts.append(e.value)
            else:
                parts.append(f"{self.ev.num(e):g}")
        self._print(i, "".join(parts))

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

    def _print(self, i: isa.Instr, text: str) -> None:
        self.typed.append((float(self.ctl.time), i.line, text))
        log = getattr(self.ctl, "log", None)
        if isinstance(log, list):
            from armkit.controller import Event

            log.append(Event(float(self.ctl.time), i.line, i.text, f"typed: {text}"))

    # --------------------------------------------- AML's calls with arguments and values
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
            raise CycleEnd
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

"""The machine's signal instructions: outputs (SIGNAL), WAIT for inputs or a condition
(resumable at the time horizon of :meth:`armkit.program.machine.Machine.run_until`),
REACT and IGNORE (the controller notices the input; the machine calls the routine between
instructions), and jumps on the inputs.

>>> from armkit.controller import Controller
>>> from armkit.models import get
>>> from armkit.program.machine import Machine
>>> from armkit.val.checker import check_source
>>> m = Machine(Controller(get("puma560")), check_source("SIGNAL 3, -4"))
>>> m.run().status.value, m.ctl.outputs[3], m.ctl.outputs[4]
('completed', True, False)
"""
from __future__ import annotations

import math

from armkit.errors import ControllerFault, FaultKind, ValError
from armkit.program import isa
from armkit.program.state import ProgramState

__all__ = ["SignalInstructions"]


class SignalInstructions(ProgramState):
    """The I/O instructions (a part of :class:`armkit.program.machine.Machine`)."""

    def signal_state(self, n: float, e: isa.Expr) -> bool:
        """True when input ``n`` (of expression ``e``) is on (off for a negative
        number): the function ``SIG``."""
        ch = self._channel(n, e)
        return bool(self.ctl.input(abs(ch))) == (ch > 0)

    @staticmethod
    def _channel(n: float, e: isa.Expr) -> int:
        if not float(n).is_integer() or n == 0:
            raise ValError(f"a signal number is a whole number other than 0, got {n:g}",
                           e.line, e.col)
        return int(n)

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

    def x_JumpIfSignals(self, i: isa.JumpIfSignals) -> None:
        if all(bool(self.ctl.input(ch)) == on for ch, on in self._items(i.items)):
            self.pc = i.target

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

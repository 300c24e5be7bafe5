"""The force-sensing instructions of the machine (AML's ``MONITOR``, guarded moves, the
fingers and their sensors), on :mod:`armkit.controller.force`.

:class:`ForceSensing` owns the state these instructions share: the monitors by name and
the ones armed for the next motions. The :class:`~armkit.program.machine.Machine` makes
one and dispatches :class:`~armkit.program.isa.MoveFingers`,
:class:`~armkit.program.isa.SetMonitor`, :class:`~armkit.program.isa.CopyMonitor`,
:class:`~armkit.program.isa.ArmMonitors` and :class:`~armkit.program.isa.DisarmMonitors`
to it (:meth:`ForceSensing.handlers`).

>>> from armkit.controller import Controller
>>> from armkit.models import get
>>> from armkit.program.evaluate import Evaluator
>>> f = ForceSensing(Controller(get("puma560")), Evaluator({}, {}, None))
>>> f.x_SetMonitor(isa.SetMonitor(1, 1, "", "M", (isa.Const(1, 1, 1.0),), isa.Const(1, 1, 1.0),
...                isa.Const(1, 1, -5.0), isa.Const(1, 1, 5.0)))
>>> f.monitors["M"].low, f.monitors["M"].high
(-5.0, 5.0)
"""
from __future__ import annotations

from collections.abc import Callable
from typing import Any

from armkit.errors import ValError
from armkit.program import isa
from armkit.program import locations as L

__all__ = ["ForceSensing"]


class ForceSensing:
    """The force monitors and sensors of one machine.

    Parameters
    ----------
    ctl : Controller
    ev : Evaluator
        For the instructions' expressions.
    """

    def __init__(self, ctl: Any, ev: Any) -> None:
        self.ctl = ctl
        self.ev = ev
        self.monitors: dict[str, Any] = {}
        self.armed: tuple[Any, ...] = ()
        self._sensors: Any = None
        self._jump: Callable[[int], None] = lambda target: None

    def handlers(self, jump: Callable[[int], None]) -> dict[type, Callable[[Any], None]]:
        """Instruction type -> the method that runs it; ``jump(target)`` moves the
        machine's program counter (ARM's branch when a monitor trips at once)."""
        self._jump = jump
        return {isa.MoveFingers: self.x_MoveFingers, isa.SetMonitor: self.x_SetMonitor,
                isa.CopyMonitor: self.x_CopyMonitor, isa.ArmMonitors: self.x_ArmMonitors,
                isa.DisarmMonitors: self.x_DisarmMonitors}

    def sensors(self) -> Any:
        """The force sensors (:class:`armkit.controller.force.Sensors`) of the controller."""
        if self._sensors is None:
            from armkit.controller.force import Sensors

            self._sensors = Sensors(self.ctl)
        return self._sensors

    def monitor(self, name: str, i: isa.Instr) -> Any:
        """Monitor ``name``, or a ValError at ``i`` when it has no value yet."""
        try:
            return self.monitors[name]
        except KeyError:
            raise ValError(f"monitor {name.split('.')[-1]} has no value yet", i.line,
                           i.col) from None

    def read(self, e: isa.Expr) -> float:
        """The reading of the force sensor whose code ``e`` evaluates to."""
        from armkit.controller.force import SENSORS

        n = self.ev.num(e)
        if n not in SENSORS.values():
            raise ValError(f"expected a force sensor ({', '.join(SENSORS)}), got {n:g}",
                           e.line, e.col)
        return self.sensors().read(int(n))

    def finger_gap_mm(self) -> float:
        """The gap between the fingers (mm)."""
        return self.sensors().finger_gap() / L.MM

    def disarm(self) -> None:
        """No monitor guards the motions any more."""
        self.armed = ()
        self.ctl.guard = None

    # ------------------------------------------------------------------ instructions
    def x_MoveFingers(self, i: isa.MoveFingers) -> None:
        s = self.sensors()
        gap = self.ev.num(i.gap) + (s.finger_gap() / L.MM if i.relative else 0.0)
        top = self.ctl.cell.gripper.max_gap / L.MM
        if not -1e-9 <= gap <= top + 1e-9:
            raise ValError(f"the fingers open from 0 to {top:g} mm, asked for {gap:g} mm",
                           i.gap.line, i.gap.col)
        s.move_fingers(gap * L.MM, self.armed)

    def x_SetMonitor(self, i: isa.SetMonitor) -> None:
        from armkit.controller.force import SENSORS, Monitor

        codes = []
        for e in i.sensors:
            v = self.ev.num(e)
            if v not in SENSORS.values():
                raise ValError(f"MONITOR: expected a force sensor ({', '.join(SENSORS)}), got "
                               f"{v:g}", e.line, e.col)
            codes.append(int(v))
        test = self.ev.num(i.test)
        if test not in (1.0, 2.0):
            raise ValError(f"MONITOR: the test is 1 (trip outside [low, high]) or 2 (inside), "
                           f"got {test:g}", i.test.line, i.test.col)
        lo, hi = self.ev.num(i.low), self.ev.num(i.high)
        if lo > hi:
            raise ValError(f"MONITOR: the low limit {lo:g} N is above the high limit {hi:g} N",
                           i.low.line, i.low.col)
        self.monitors[i.name] = Monitor(tuple(codes), int(test), lo, hi)

    def x_CopyMonitor(self, i: isa.CopyMonitor) -> None:
        self.monitors[i.name] = self.monitor(i.source, i)

    def x_ArmMonitors(self, i: isa.ArmMonitors) -> None:
        mons = tuple(self.monitor(n, i) for n in i.monitors)
        for m in mons:
            m.tripped = False
        s = self.sensors()
        if s.trips_now(mons):
            self._jump(i.target)
            return
        self.armed = mons
        self.ctl.guard = s.guard(mons)

    def x_DisarmMonitors(self, i: isa.DisarmMonitors) -> None:
        self.disarm()

"""The language-neutral program runtime that VAL and AML share.

A front end (:mod:`armkit.val`, :mod:`armkit.aml`) parses its language and compiles it to
the instruction set :mod:`~armkit.program.isa`; everything after that lives here:

* :mod:`~armkit.program.checker`: the checks of compiled code before any motion;
* :mod:`~armkit.program.machine`: the resumable :class:`Machine` that runs the
  instructions on a :class:`armkit.controller.Controller` (run to the end, run until a
  simulated time, step, pause, take an input change at a given time), with
  :mod:`~armkit.program.evaluate` (expressions), :mod:`~armkit.program.locations` (the
  location values: transformations, precision points, paths) and
  :mod:`~armkit.program.force` (the force-sensing instructions);
* :mod:`~armkit.program.session`: the neutral :class:`Session` (robot and cell, the
  locations and variables, loading a compiled unit, running and resuming it);
* :mod:`~armkit.program.result`: the :class:`RunResult` of a run.

Run-time faults carry a :class:`armkit.errors.FaultKind`.

>>> from armkit.program import Session, isa
>>> s = Session()
>>> code = (isa.Delay(1, 1, "DELAY 1", isa.Const(1, 7, 1.0)),
...         isa.Delay(2, 1, "DELAY 1", isa.Const(2, 7, 1.0)))
>>> s.load_unit(isa.Unit({"MAIN": isa.Routine("MAIN", code, {}, {})}, "MAIN"))
>>> s.start(); r = s.step()
>>> r.status.value, r.time, s.proceed().time
('paused', 1.0, 2.0)
"""
from __future__ import annotations

from typing import Any

from armkit.errors import FaultKind

__all__ = ["FaultKind", "Machine", "Outcome", "RunResult", "Session", "Status",
           "check_unit", "isa"]

_LAZY = {
    "Machine": "armkit.program.machine", "Outcome": "armkit.program.machine",
    "Status": "armkit.program.machine", "RunResult": "armkit.program.result",
    "Session": "armkit.program.session", "check_unit": "armkit.program.checker",
}


def __getattr__(name: str) -> Any:
    if name == "isa":
        import importlib

        return importlib.import_module("armkit.program.isa")
    if name in _LAZY:
        import importlib

        return getattr(importlib.import_module(_LAZY[name]), name)
    raise AttributeError(f"module 'armkit.program' has no attribute {name!r}")

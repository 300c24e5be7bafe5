"""VAL: a robot programming language interpreter that drives the simulated controller.

``run(source)`` parses and checks a program (any error found before motion raises
:class:`armkit.errors.ValError` with line and column), then runs it on a
:class:`armkit.controller.Controller` in simulated time and returns a :class:`RunResult`
(a run-time fault is in ``result.error``; the result keeps everything up to it).

The pieces, in order: :mod:`~armkit.val.lexer`, :mod:`~armkit.val.parser` (syntax tree
:mod:`~armkit.val.ast`), :mod:`~armkit.val.compiler` (to the language-neutral instruction
set :mod:`armkit.program.isa`), :mod:`~armkit.val.checker`, :mod:`~armkit.val.session`
and :mod:`~armkit.val.monitor` (the REPL). The runtime they share with AML is
:mod:`armkit.program` (the machine, the evaluator, location values, the neutral checks,
the session's neutral part, :class:`RunResult`). The language is documented in
``docs/val.md``.

>>> import armkit.val
>>> r = armkit.val.run('''
... SET P = TRANS(500, 100, 300, 0, 180, 0)
... APPRO P, 50
... MOVES P
... ''')
>>> r.ok, (r.pose[:3, 3] * 1000).round(3).tolist()
(True, [500.0, 100.0, 300.0])
"""
from __future__ import annotations

from typing import Any

from armkit.errors import ValError
from armkit.program.machine import DEFAULT_MAX_INSTRUCTIONS, Status
from armkit.program.result import RunResult

__all__ = ["RunResult", "Session", "Status", "ValError", "check", "parse", "run"]


def run(source: Any, *, robot: Any = None, cell: Any = None, speed: float = 100.0,
        program: str | None = None, cycles: int = 1, sample_dt: float = 0.01,
        max_time: float = 3600.0,
        max_instructions: int = DEFAULT_MAX_INSTRUCTIONS) -> RunResult:
    """Check and run a VAL program.

    Parameters
    ----------
    source : str or path
        Program text, or a ``.val`` file.
    program : str, optional
        Which program of the file to run (default: the first).
    cycles : int
        How many times to run it (VAL's ``EXECUTE prog, cycles``; negative: until HALT).
    robot, cell, speed, sample_dt, max_time, max_instructions
        As for :class:`armkit.program.session.Session`; the cell holds the predefined
        locations, scripted inputs, gripper wiring and parts.

    Returns
    -------
    RunResult

    Raises
    ------
    ValError
        For an error found before any motion (syntax, undefined names, wrong arguments).

    Examples
    --------
    >>> r = run("DMOVE (J1, 30)\\nWAIT 12", cell={"inputs": {12: [{"at": 2.0, "on": True}]}})
    >>> r.ok, r.time, round(float(r.q[0]) * 180 / 3.141592653589793, 6)
    (True, 2.0, 30.0)
    >>> r = run("SET FAR = TRANS(3000, 0, 0)\\nMOVE FAR")
    >>> r.ok, r.error.line, r.error.kind
    (False, 2, 'unreachable')
    """
    from armkit.val.session import Session

    s = Session(robot, cell, speed=speed, sample_dt=sample_dt, max_time=max_time,
                max_instructions=max_instructions)
    s.load(source)
    return s.execute(program, cycles)


def check(source: Any, *, robot: Any = None, cell: Any = None) -> Any:
    """Parse and check a program without running it; returns the compiled unit.

    >>> check("MOVE NOWHERE")
    Traceback (most recent call last):
    ...
    armkit.errors.ValError: line 1, col 6: undefined location NOWHERE
    """
    from armkit.val.session import Session

    return Session(robot, cell).check(source)


def parse(source: str) -> Any:
    """The syntax tree of VAL source (:func:`armkit.val.parser.parse`).

    >>> [type(s).__name__ for s in parse("10 MOVE P\\nGOTO 10").programs[0].body]
    ['Label', 'Motion', 'Goto']
    """
    from armkit.val.parser import parse as _parse

    return _parse(source)


def __getattr__(name: str) -> Any:
    if name == "Session":
        from armkit.val.session import Session

        return Session
    raise AttributeError(f"module 'armkit.val' has no attribute {name!r}")

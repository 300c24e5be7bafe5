"""AML (IBM's A Manufacturing Language): a second robot language on the program runtime.

``run(source)`` parses, compiles and checks an AML program (any error found before motion
raises :class:`armkit.errors.AmlError` with line and column), then runs it on the
language-neutral :class:`armkit.program.machine.Machine`, against the simulated
:class:`armkit.controller.Controller`, and returns a
:class:`armkit.program.result.RunResult` (a run-time fault is in ``result.error``, an
``AmlError``).

The pieces: :mod:`~armkit.aml.lexer`, :mod:`~armkit.aml.parser` (syntax tree
:mod:`~armkit.aml.ast`), :mod:`~armkit.aml.compiler` (with :mod:`~armkit.aml.types` and
:mod:`~armkit.aml.builtins`) to the instruction set :mod:`armkit.program.isa`; the session
is :class:`armkit.program.session.Session`. Force sensing is :mod:`armkit.program.force`
on :mod:`armkit.controller.force`. The language is documented in ``docs/aml.md``.

>>> import armkit.aml
>>> r = armkit.aml.run('''
... MOVE(<J1, J2>, <20, 60>);
... DMOVE(J1, 10);
... DISPLAY('J1 at ', QPOSITION(J1));
... ''')
>>> r.ok, r.typed[0][2]
(True, 'J1 at  30')
"""
from __future__ import annotations

import dataclasses
from typing import Any

from armkit.errors import AmlError, ValError
from armkit.program.machine import DEFAULT_MAX_INSTRUCTIONS
from armkit.program.result import RunResult

__all__ = ["AmlError", "RunResult", "check", "parse", "read_source", "run", "run_in"]


def read_source(source: Any) -> str:
    """Program text from a string or a ``.aml`` path.

    >>> read_source("MOVE(J1, 10);")
    'MOVE(J1, 10);'
    """
    from armkit.program.session import read_source as _read

    return _read(source, suffix=".aml", language="AML", error=AmlError)


def parse(source: str) -> Any:
    """The syntax tree of AML source (:func:`armkit.aml.parser.parse`).

    >>> [type(s).__name__ for s in parse("N: NEW 1; N = N + 1;").body]
    ['Declare', 'Assign']
    """
    from armkit.aml.parser import parse as _parse

    return _parse(source)


def _aml(err: ValError) -> AmlError:
    if isinstance(err, AmlError):
        return err
    return AmlError(err.reason, err.line, err.column, program=err.program, kind=err.kind)


def _compile(session: Any, text: str) -> Any:
    from armkit.aml.compiler import assigned, compile_program

    robot = session.robot
    frames = {k for k, v in session.locations.items() if not k.startswith("#")}
    unit = compile_program(parse(text), n_joints=int(robot.n),
                           robot_name=getattr(robot, "name", ""), locations=frames)
    nums, locs = assigned(unit)
    try:
        session.check_unit(unit, locations=locs, reals=nums)
    except ValError as err:
        raise _aml(err) from None
    return unit


def check(source: Any, *, robot: Any = None, cell: Any = None) -> Any:
    """Parse, compile and check an AML program without running it; returns the compiled
    :class:`armkit.program.isa.Unit`.

    >>> check("MOVE(J7, 10);")
    Traceback (most recent call last):
    ...
    armkit.errors.AmlError: line 1, col 6: MOVE: joint 7 does not exist (puma560 has joints 1 to 6); to move to a position, write MOVE(<X, Y, Z>, <x, y, z>)
    """
    from armkit.program.session import Session

    return _compile(Session(robot, cell), read_source(source))


def run(source: Any, *, robot: Any = None, cell: Any = None, speed: float = 100.0,
        cycles: int = 1, sample_dt: float = 0.01, max_time: float = 3600.0,
        max_instructions: int = DEFAULT_MAX_INSTRUCTIONS) -> RunResult:
    """Check and run an AML program; the same contract as VAL's ``run``.

    Parameters
    ----------
    source : str or path
        Program text, or a ``.aml`` file.
    cycles : int
        How many times to run the program (negative: until the budget), as VAL's.
    robot, cell, speed, sample_dt, max_time, max_instructions
        As for :class:`armkit.program.session.Session`; the cell holds the locations
        (usable as frames), gripper, parts, and the ``force:`` contact model.

    Returns
    -------
    RunResult
        ``error`` is an :class:`AmlError` after a run-time fault.

    Raises
    ------
    AmlError
        For an error found before any motion.

    Examples
    --------
    >>> r = run("MOVE(GRIPPER, 30); DISPLAY(QPOSITION(GRIPPER));")
    >>> r.ok, r.typed[0][2], round(r.gripper.gap_m * 1e3, 6)
    (True, '30', 30.0)
    >>> r = run("DMOVE(J2, 1000);")
    >>> r.ok, r.error.line, r.error.kind, type(r.error).__name__
    (False, 1, 'joint_limit', 'AmlError')
    """
    from armkit.program.session import Session

    s = Session(robot, cell, speed=speed, sample_dt=sample_dt, max_time=max_time,
                max_instructions=max_instructions)
    return run_in(s, source, cycles=cycles)


def run_in(session: Any, source: Any, *, cycles: int = 1) -> RunResult:
    """Check and run an AML program in a :class:`armkit.program.session.Session` (its
    controller, locations and variables; a front end's session built on it will do), as
    :func:`run` does; ``armkit run`` uses it for ``.aml``. The run leaves no force monitor
    armed.

    >>> from armkit.program.session import Session
    >>> s = Session()
    >>> run_in(s, "DMOVE(J1, 5);").ok, run_in(s, "DMOVE(J1, 5);").instructions
    (True, 1)
    """
    result = session.run_unit(_compile(session, read_source(source)), None, cycles)
    if result.error is not None:
        result = dataclasses.replace(result, error=_aml(result.error))
    return result

"""AML (IBM's A Manufacturing Language): a second robot language on the same engine as VAL.

``run(source)`` parses, compiles and checks an AML program (any error found before motion
raises :class:`armkit.errors.AmlError` with line and column), then runs it on the
:class:`armkit.val.interpreter.Machine` that runs VAL, against the same simulated
:class:`armkit.controller.Controller`, and returns the same :class:`armkit.val.RunResult`
(a run-time fault is in ``result.error``, an ``AmlError``).

The pieces: :mod:`~armkit.aml.lexer`, :mod:`~armkit.aml.parser` (syntax tree
:mod:`~armkit.aml.ast`), :mod:`~armkit.aml.compiler` (with :mod:`~armkit.aml.types` and
:mod:`~armkit.aml.builtins`) to the instruction set :mod:`armkit.val.isa`. Force sensing is
:mod:`armkit.controller.force`. The language is documented in ``docs/aml.md``.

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
from armkit.val.interpreter import DEFAULT_MAX_INSTRUCTIONS
from armkit.val.result import RunResult

__all__ = ["AmlError", "RunResult", "check", "parse", "read_source", "run", "run_in"]


def read_source(source: Any) -> str:
    """Program text from a string or a ``.aml`` path.

    >>> read_source("MOVE(J1, 10);")
    'MOVE(J1, 10);'
    """
    from armkit.val.session import read_source as _read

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
    e = AmlError(err.reason, err.line, err.column, program=err.program)
    if hasattr(err, "kind"):
        e.kind = err.kind  # type: ignore[attr-defined]
    return e


def _compile(session: Any, text: str) -> Any:
    from armkit.aml.compiler import assigned, compile_program
    from armkit.val.checker import check_unit

    robot = session.robot
    frames = {k for k, v in session.locations.items() if not k.startswith("#")}
    unit = compile_program(parse(text), n_joints=int(robot.n),
                           robot_name=getattr(robot, "name", ""), locations=frames)
    nums, locs = assigned(unit)
    try:
        check_unit(unit, locations=set(session.locations) | locs, reals=nums, robot=robot,
                   max_gap=session.ctl.cell.gripper.max_gap)
    except ValError as err:
        raise _aml(err) from None
    return unit


def check(source: Any, *, robot: Any = None, cell: Any = None) -> Any:
    """Parse, compile and check an AML program without running it; returns the compiled
    :class:`armkit.val.isa.Unit`.

    >>> check("MOVE(J7, 10);")
    Traceback (most recent call last):
    ...
    armkit.errors.AmlError: line 1, col 6: MOVE: joint 7 does not exist (puma560 has joints 1 to 6); to move to a position, write MOVE(<X, Y, Z>, <x, y, z>)
    """
    from armkit.val.session import Session

    return _compile(Session(robot, cell), read_source(source))


def run(source: Any, *, robot: Any = None, cell: Any = None, speed: float = 100.0,
        cycles: int = 1, sample_dt: float = 0.01, max_time: float = 3600.0,
        max_instructions: int = DEFAULT_MAX_INSTRUCTIONS) -> RunResult:
    """Check and run an AML program; the same contract as :func:`armkit.val.run`.

    Parameters
    ----------
    source : str or path
        Program text, or a ``.aml`` file.
    robot : Robot, zoo name or robot file, optional
        Default: the cell's robot, else the PUMA 560.
    cell : path, YAML text, mapping, Cell or work-cell store, optional
        Locations (usable as frames), gripper, parts, and the ``force:`` contact model.
    speed : float
        Monitor speed, percent.
    cycles : int
        How many times to run the program (negative: until the budget), as VAL's.
    sample_dt, max_time : float
        Controller tick and simulated-time budget (s).
    max_instructions : int
        Instruction budget (a runaway loop becomes a fault).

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
    from armkit.val.session import Session

    s = Session(robot, cell, speed=speed, sample_dt=sample_dt, max_time=max_time,
                max_instructions=max_instructions)
    return run_in(s, source, cycles=cycles)


def run_in(session: Any, source: Any, *, cycles: int = 1) -> RunResult:
    """Check and run an AML program in a :class:`armkit.val.Session` (its controller,
    locations and variables), as :func:`run` does; ``armkit run`` uses it for ``.aml``.

    >>> from armkit.val.session import Session
    >>> s = Session()
    >>> run_in(s, "DMOVE(J1, 5);").ok, run_in(s, "DMOVE(J1, 5);").instructions
    (True, 1)
    """
    session.unit = _compile(session, read_source(source))
    try:
        result = session.execute(None, cycles)
    finally:
        session.ctl.guard = None
    if result.error is not None:
        result = dataclasses.replace(result, error=_aml(result.error))
    return result

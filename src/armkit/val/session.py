"""A VAL session: one controller, its locations and variables, the loaded programs.

:func:`armkit.val.run` uses a session for one program; the monitor (``armkit val``) keeps
one open between commands. Locations and variables persist across runs.
"""
from __future__ import annotations

import os
from pathlib import Path
from typing import Any

import numpy as np

from armkit.errors import ValError
from armkit.val import isa
from armkit.val import locations as L
from armkit.val.checker import check_unit
from armkit.val.compiler import compile_module, compile_statements
from armkit.val.interpreter import DEFAULT_MAX_INSTRUCTIONS, Machine, Outcome, Status
from armkit.val.parser import parse, parse_statement
from armkit.val.result import RunResult

__all__ = ["Session", "is_store_path", "read_source", "resolve_cell", "resolve_robot"]


def resolve_robot(robot: Any, cell: Any = None) -> Any:
    """A Robot from None (the cell's robot, else the PUMA 560), a zoo name, a robot file
    path or a Robot (:func:`armkit.cell.resolve_robot`).

    >>> resolve_robot(None).name
    'puma560'
    """
    from armkit.cell import resolve_robot as resolve

    return resolve(robot, cell)


def is_store_path(cell: Any) -> bool:
    """True when ``cell`` is the path of a work-cell store (:func:`armkit.cell.is_store_path`).

    >>> is_store_path("examples/cells/pick_and_place.yaml"), is_store_path(None)
    (False, False)
    """
    from armkit.cell import is_store_path as is_store

    return is_store(cell)


def resolve_cell(cell: Any) -> Any:
    """A loaded Cell from None, or any cell source :func:`armkit.cell.load_cell` takes (a
    YAML path or text, a mapping, an exported folder, a work-cell store or its file's path,
    a Cell).

    >>> resolve_cell({"locations": {"P": [500, 0, 300, 0, 180, 0]}}).location("p").kind
    'pose'
    """
    from armkit.cell import Cell, load_cell

    if cell is None or isinstance(cell, Cell):
        return cell
    return load_cell(cell)


def read_source(source: Any, *, suffix: str = ".val", language: str = "VAL",
                error: type[ValError] = ValError) -> str:
    """Program text from a string or a path ending in ``suffix`` (AML uses this too,
    with ``.aml`` and ``AmlError``).

    >>> read_source("MOVE P")
    'MOVE P'
    """
    if isinstance(source, os.PathLike) or (isinstance(source, str) and "\n" not in source
                                          and source.lower().endswith(suffix)):
        try:
            return Path(source).read_text(encoding="utf-8")
        except OSError as exc:
            raise error(f"cannot read program file {str(source)!r}: {exc.strerror}") \
                from None
    if not isinstance(source, str):
        article = "an" if language[0] in "AEIOU" else "a"
        raise error(f"{article} {language} program is text or a {suffix} path, got "
                    f"{type(source).__name__}")
    return source


class Session:
    """A controller with VAL's state.

    Parameters
    ----------
    robot : Robot, zoo name, robot file or None
        None: the cell's robot, else the PUMA 560.
    cell : Cell, cell path, mapping, store or None
        Any source :func:`armkit.cell.load_cell` takes, or the Cell it loaded (a command
        opens its cell once and hands the record on). A work-cell store (its file's path,
        or an open ``armkit.store.CellStore``) gives its locations and paths, and its
        robot (which may be stored in the cell, not in the zoo) when ``robot`` is None.
    speed : float
        Monitor speed, percent.
    sample_dt, max_time : float
        The controller's tick and time budget (s).
    max_instructions : int
        Instruction budget of each run.

    >>> s = Session()
    >>> s.load("HERE A\\nDEPART 50")
    ['MAIN']
    >>> r = s.execute()
    >>> round(float(np.linalg.norm(r.locations["A"][:3, 3] - r.pose[:3, 3])) * 1e3, 6)
    50.0
    """

    def __init__(self, robot: Any = None, cell: Any = None, *, speed: float = 100.0,
                 sample_dt: float = 0.01, max_time: float = 3600.0,
                 max_instructions: int = DEFAULT_MAX_INSTRUCTIONS) -> None:
        from armkit.controller import Controller

        c = resolve_cell(cell)            # opened here, unless the caller passed the Cell
        self.robot = resolve_robot(robot, c)
        self.ctl = Controller(self.robot, c, speed=speed, sample_dt=sample_dt,
                              max_time=max_time)
        self.locations: dict[str, L.Value] = {}
        for k, v in self.ctl.locations.items():
            self.locations[k] = (L.PrecisionPoint(np.asarray(v, dtype=float))
                                 if k.startswith("#") or np.ndim(v) == 1 else np.asarray(v))
        self.add_paths(c.paths if c is not None else ())
        self.reals: dict[str, float] = {}
        self.unit = isa.Unit({}, "")
        self.sources: dict[str, str] = {}
        self.max_instructions = int(max_instructions)
        self.machine: Machine | None = None
        self.typed: list[tuple[float, int, str]] = []
        self.last: Outcome | None = None

    def add_paths(self, paths: Any) -> None:
        """Add a work cell's paths (``armkit.cell.CellPath`` records, or the store's
        ``armkit.store.Path`` records, whose points name locations already in the session)
        as VAL paths; a point that names no location of the session is left out."""
        for p in paths:
            names = [pp if isinstance(pp, str) else pp.location for pp in p.points]
            pts = [self.locations[n.upper()] for n in names if n.upper() in self.locations]
            pts = [v for v in pts if not isinstance(v, L.Path)]
            if pts:
                self.locations[p.name.upper()] = L.Path(tuple(pts))

    def program_source(self, name: str) -> str:
        """The text of loaded program ``name`` as one ``.PROGRAM`` block (what the monitor
        STOREs in a work cell).

        >>> s = Session(); _ = s.load("DELAY 1")
        >>> print(s.program_source("MAIN"), end="")
        .PROGRAM MAIN
        DELAY 1
        .END
        """
        text = self.sources[name]
        if _has_directive(text):
            return text if text.endswith("\n") else text + "\n"
        return f".PROGRAM {name}\n{text.rstrip()}\n.END\n"

    # ------------------------------------------------------------------------ programs
    def _compile(self, text: str) -> tuple[isa.Unit, list[str]]:
        """Parse and compile ``text``, merge it with the loaded programs, check the lot."""
        module = parse(text)
        unit = compile_module(module, set(self.locations))
        merged = isa.Unit({**self.unit.routines, **unit.routines}, unit.main_name)
        check_unit(merged, locations=self.locations, reals=self.reals, robot=self.robot,
                   max_gap=self.ctl.cell.gripper.max_gap)
        return merged, [p.name for p in module.programs]

    def check(self, source: Any) -> isa.Unit:
        """Parse, compile and check ``source`` against this session (raises ValError);
        returns the compiled programs, merged with those already loaded."""
        return self._compile(read_source(source))[0]

    def load(self, source: Any) -> list[str]:
        """Check and add the programs of ``source``; returns their names (the first is the
        one :meth:`execute` runs by default).

        >>> Session().load(".PROGRAM A\\n.END\\n.PROGRAM B\\n.END")
        ['A', 'B']
        """
        text = read_source(source)
        unit, names = self._compile(text)
        self.unit = unit
        for name in names:
            self.sources[name] = _program_text(text, name)
        return names

    # ------------------------------------------------------------------------- running
    def _machine(self, unit: isa.Unit) -> Machine:
        m = Machine(self.ctl, unit, locations=self.locations, reals=self.reals,
                    max_instructions=self.max_instructions)
        self.machine = m
        return m

    def execute(self, name: str | None = None, cycles: int = 1) -> RunResult:
        """Run program ``name`` (default: the last loaded main program) ``cycles`` times.

        >>> s = Session()
        >>> s.reals["N"] = 0.0
        >>> _ = s.load("N = N + 1")
        >>> s.execute(cycles=3).variables["N"]
        3.0
        """
        if not self.unit.routines:
            raise ValError("no program loaded")
        m = self._machine(self.unit)
        self.last = m.run(name, cycles)
        return self.result()

    def proceed(self) -> RunResult:
        """Continue a program stopped at PAUSE.

        >>> s = Session()
        >>> _ = s.load("X = 1\\nPAUSE\\nX = 2")
        >>> s.execute().status.value, s.proceed().variables["X"]
        ('paused', 2.0)
        """
        if self.machine is None or self.last is None or self.last.status != Status.PAUSED:
            raise ValError("PROCEED: no program is paused")
        self.last = self.machine.resume()
        return self.result()

    def do(self, line: str) -> RunResult:
        """Run one instruction now (the monitor's ``DO``).

        >>> round(Session().do("DELAY 0.25").time, 2)
        0.25
        """
        stmts = parse_statement(line)
        if not stmts:
            raise ValError("DO needs an instruction")
        routine = compile_statements(stmts, set(self.locations))
        unit = isa.Unit({**self.unit.routines, "DO": routine}, "DO")
        check_unit(unit, locations=self.locations, reals=self.reals, robot=self.robot,
                   max_gap=self.ctl.cell.gripper.max_gap)
        m = self._machine(unit)
        self.last = m.run("DO")
        return self.result()

    def set_speed(self, percent: float) -> None:
        """The monitor speed (percent).

        >>> s = Session(); s.set_speed(50); s.ctl.monitor_speed
        50.0
        """
        self.ctl.set_monitor_speed(percent)

    # -------------------------------------------------------------------------- result
    def result(self) -> RunResult:
        """The session's state as a :class:`RunResult` (of the last run).

        >>> Session().result().ok
        True
        """
        ctl = self.ctl
        out = self.last or Outcome(Status.COMPLETED)
        typed = list(self.machine.typed) if self.machine is not None else []
        locs: dict[str, Any] = {}
        for k, v in self.locations.items():
            if isinstance(v, L.PrecisionPoint):
                locs[k] = v.q.copy()
            elif isinstance(v, L.Path):
                locs[k] = tuple(p.q.copy() if isinstance(p, L.PrecisionPoint) else np.array(p, copy=True)
                                for p in v.points)
            else:
                locs[k] = np.array(v, copy=True)
        snap = ctl.snapshot()
        return RunResult(
            ok=out.status != Status.FAULT, status=out.status, error=out.error,
            q=snap["q"], pose=snap["pose"], time=float(snap["time"]),
            gripper=snap["gripper"], outputs=dict(snap["outputs"]), log=list(ctl.log),
            trajectory=ctl.samples, locations=locs, parts=dict(snap["parts"]),
            typed=typed, variables={k: v for k, v in self.reals.items()
                                    if not k.startswith("%")},
            instructions=out.instructions, config=tuple(snap["config"]))


def _program_text(text: str, name: str) -> str:
    """The source of program ``name`` (its .PROGRAM block; the whole text without one)."""
    if not _has_directive(text):
        return text
    lines, out, on = text.splitlines(), [], False
    for ln in lines:
        head = ln.strip().upper()
        if head.startswith(".PROGRAM") and head[8:].strip().split("(")[0].strip() == name:
            on = True
        if on:
            out.append(ln)
            if head.startswith(".END"):
                break
    return "\n".join(out) + "\n"


def _has_directive(text: str) -> bool:
    return any(ln.strip().upper().startswith(".PROGRAM") for ln in text.splitlines())

"""Export a checked program to a robot controller's language: URScript, ABB RAPID, KUKA
KRL, proved by reading the output back.

:func:`export` (and :func:`to_urscript`, :func:`to_rapid`, :func:`to_krl`) first runs the
program on the simulated controller; a program that faults is not exported. The
program's own structure (loops, IF blocks, BRANCH blocks, programs) is translated from
the compiled instructions (:mod:`~armkit.export.structure`); the run gives the joints
of every target (its configuration data). The file is then parsed by the language's
reader (``read_*``, written from the vendor's grammar, sharing nothing with the writer)
and replayed on armkit's controller: it must reach the same joints and poses in the same
order (1e-6 m, 1e-6 rad), at the same speeds, with the same outputs and waits, or the
export fails naming the line. See ``docs/export.md``.

>>> r = to_rapid("DMOVE (J1, 30)\\nSIGNAL 5")
>>> r.language, sorted(r.files), r.verified
('rapid', ['mMAIN.mod'], True)
>>> "SetDO do5, 1;" in r.text
True
"""
from __future__ import annotations

import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from armkit.errors import ExportError

__all__ = ["LANGUAGES", "ExportResult", "export", "to_krl", "to_rapid", "to_urscript"]

#: the target languages: name -> file extension
LANGUAGES = {"urscript": ".script", "rapid": ".mod", "krl": ".src"}


@dataclass(frozen=True)
class ExportResult:
    """An export: ``files`` (file name -> text), the ``language``, the robot's name,
    ``verified`` (the reader's replay matched the run) and ``written`` (paths, when an
    output was given)."""

    language: str
    files: dict[str, str]
    robot: str
    verified: bool
    written: tuple[str, ...] = field(default_factory=tuple)

    @property
    def text(self) -> str:
        """All files' text, in order (one file for RAPID and URScript)."""
        return "".join(self.files.values())


def _compile(program: Any, robot: Any, cell: Any, dialect: str | None) -> tuple[Any, Any, str]:
    """(session with the unit loaded, unit, source name)."""
    from armkit.program import isa
    from armkit.program.session import Session as Neutral
    from armkit.program.session import read_source

    name = "program"
    if isinstance(program, (str, os.PathLike)) and not (isinstance(program, str)
                                                        and "\n" in program):
        p = str(program)
        if os.path.isfile(p):
            name = os.path.basename(p)
            if dialect is None and p.lower().endswith(".aml"):
                dialect = "aml"
    if isinstance(program, isa.Unit):
        s = Neutral(robot, cell)
        s.check_unit(program)
        s.load_unit(program)
        return s, program, name
    if dialect == "aml":
        from armkit.aml import check
        from armkit.aml import read_source as read_aml

        text = read_aml(program)
        s = Neutral(robot, cell)
        unit = check(text, robot=s.robot, cell=cell)
        s.load_unit(unit)
        return s, unit, name
    from armkit.val.session import Session

    text = read_source(program)
    s = Session(robot, cell)
    s.load(text)
    return s, s.unit, name


def export(program: Any, language: str, *, robot: Any = None, cell: Any = None,
           out: Any = None, dialect: str | None = None, verify: bool = True) -> ExportResult:
    """Export ``program`` to ``language`` ("urscript", "rapid" or "krl").

    Parameters
    ----------
    program : str, path or isa.Unit
        VAL (or AML: a ``.aml`` path, or ``dialect="aml"``) source text or file, or a
        compiled unit.
    robot, cell
        As for ``armkit run``: a zoo name, robot file or Robot; a cell path, store or
        Cell (its robot when ``robot`` is None).
    out : path, optional
        A file (one-file languages) or a folder to write to; nothing is written when the
        export fails.
    verify : bool
        Read the output back and replay it (default); an export that does not
        reproduce the run is an error.

    Raises
    ------
    ExportError
        An unknown language, a robot the language cannot hold, a program that faults in
        simulation, a construct with no translation, or a replay that differs.
    """
    lang = str(language).lower()
    if lang not in LANGUAGES:
        raise ExportError(f"unknown target language {language!r}; expected one of "
                          f"{', '.join(LANGUAGES)}")
    from armkit.cell import Cell, load_cell
    from armkit.program.session import resolve_robot

    c = cell if cell is None or isinstance(cell, Cell) else load_cell(cell)
    rob = resolve_robot(robot, c)
    if int(rob.n) != 6:
        why = ("UR arms have 6 joints" if lang == "urscript" else
               "KRL's Status/Turn and RAPID's confdata describe 6 axes; a 7-joint arm "
               "needs its redundancy parameter")
        raise ExportError(f"{rob.name} has {rob.n} joints; armkit exports 6-axis arms "
                          f"({why})")
    session, unit, name = _compile(program, rob, c, dialect)
    from armkit.export.job import Job
    from armkit.export.trace import compare, run_program
    from armkit.export.vendor import vendor_model

    result, events = run_program(session)
    if not result.ok:
        e = result.error
        raise ExportError(f"the program faults in simulation ({e.kind}: {e.reason}); "
                          "nothing exported", e.line)
    if result.status.value != "completed":
        raise ExportError("the program stops at a PAUSE in simulation; only programs that "
                          "run to their end are exported")
    job = Job(unit, session.robot, c, vendor_model(session.robot), events, name)
    files = _write(lang, job)
    if verify:
        mismatch = compare(events, _replay(lang, files, session.robot, c))
        if mismatch is not None:
            raise ExportError(f"the {lang} export does not reproduce the run: {mismatch}")
    written = _save(files, out, lang) if out is not None else ()
    return ExportResult(lang, files, session.robot.name, verify, written)


def _write(lang: str, job: Any) -> dict[str, str]:
    if lang == "rapid":
        from armkit.export.rapid import write_rapid

        return write_rapid(job)
    if lang == "krl":
        from armkit.export.krl import write_krl

        return write_krl(job)
    from armkit.export.urscript import write_urscript

    return write_urscript(job)


def _replay(lang: str, files: dict[str, str], robot: Any, cell: Any) -> list[Any]:
    if lang == "rapid":
        from armkit.export.read_rapid import replay_rapid

        return replay_rapid(next(iter(files.values())), robot, cell)
    if lang == "krl":
        from armkit.export.read_krl import replay_krl

        return replay_krl(files, robot, cell)
    from armkit.export.read_urscript import replay_urscript

    return replay_urscript(next(iter(files.values())), robot, cell)


def _save(files: dict[str, str], out: Any, lang: str) -> tuple[str, ...]:
    p = Path(out)
    if p.is_dir() or len(files) > 1 or str(out).endswith(("/", os.sep)):
        p.mkdir(parents=True, exist_ok=True)
        paths = [p / n for n in files]
    else:
        if p.parent and not p.parent.exists():
            raise ExportError(f"cannot write {str(out)!r}: its folder does not exist")
        paths = [p]
    for path, text in zip(paths, files.values()):
        path.write_text(text, encoding="utf-8")
    return tuple(str(x) for x in paths)


def to_urscript(program: Any, **kw: Any) -> ExportResult:
    """:func:`export` to URScript (one ``.script`` file)."""
    return export(program, "urscript", **kw)


def to_rapid(program: Any, **kw: Any) -> ExportResult:
    """:func:`export` to ABB RAPID (one ``.mod`` module)."""
    return export(program, "rapid", **kw)


def to_krl(program: Any, **kw: Any) -> ExportResult:
    """:func:`export` to KUKA KRL (a ``.src`` and its ``.dat``)."""
    return export(program, "krl", **kw)

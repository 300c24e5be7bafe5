"""The studio's program editor: the program's text and language (VAL or AML), loading it
from and saving it to the cell's store, and Check (errors at their line and column;
nothing moves).

>>> from armkit.studio.session import StudioSession
>>> s = StudioSession("puma560")
>>> s.set_program("MOVE NOWHERE").ok, s.check().ok
(True, False)
>>> s.close()
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from armkit.errors import ArmkitInputError, ValError
from armkit.studio.reply import Reply, ReplyStatus, accepted, declined
from armkit.studio.state import SESSION_TIME, SessionState, guarded

__all__ = ["CheckReport", "ProgramEditor"]


@dataclass(frozen=True)
class CheckReport:
    """The check of a program: ``ok``, or ``errors`` as (line, column, message)."""

    ok: bool
    errors: tuple[tuple[int, int, str], ...] = ()

    @property
    def message(self) -> str:
        """One line per error (``line 3, col 6: undefined location P``), or "no errors".

        >>> CheckReport(False, ((3, 6, "undefined location P"),)).message
        'line 3, col 6: undefined location P'
        """
        if self.ok:
            return "no errors"
        return "\n".join(f"line {ln}, col {c}: {m}" if ln else m for ln, c, m in self.errors)


class ProgramEditor(SessionState):
    """The editor's program (a part of :class:`armkit.studio.session.StudioSession`)."""

    @guarded()
    def set_program(self, text: str, *, language: str | None = None,
                    client: int | None = None) -> Reply:
        """Put ``text`` in the editor (``language`` "VAL" or "AML"; default unchanged)."""
        if language is not None:
            lang = str(language).upper()
            if lang not in ("VAL", "AML"):
                return declined(ReplyStatus.INVALID, f"language: expected VAL or AML, got "
                                f"{language!r}")
            self.language = lang
        self.program_text = str(text)
        self.notify("program")
        return accepted("program set")

    @guarded()
    def load_program(self, name: str, *, client: int | None = None) -> Reply:
        """Load program ``name`` from the cell into the editor."""
        try:
            p = self.store.program(name)
        except ArmkitInputError as e:
            return declined(ReplyStatus.INVALID, str(e))
        self.program_text, self.program_name = p.source, p.name
        self.notify("program")
        return accepted(f"loaded {p.name} version {p.version}")

    @guarded()
    def save_program(self, name: str | None = None, *, client: int | None = None) -> Reply:
        """Save the editor's text in the cell as program ``name`` (a new version)."""
        nm = (name or self.program_name or "MAIN").strip().upper()
        try:
            p = self.store.save_program(nm, self.program_text, message="from armkit studio")
        except ArmkitInputError as e:
            return declined(ReplyStatus.INVALID, str(e))
        self.program_name = nm
        self.notify("store")
        return accepted(f"saved {nm} version {getattr(p, 'version', '')}".strip())

    def program_session(self, q0: np.ndarray) -> Any:
        """A program session of the editor's language on the cell as stored now, its
        controller starting at joints ``q0`` (where the arm is)."""
        if self.language == "AML":
            from armkit.program.session import Session
        else:
            from armkit.val.session import Session  # type: ignore[assignment]

        cell = self.store.to_cell()
        s = Session(self.robot, cell, max_time=SESSION_TIME)
        s.ctl = self.controller(q0, cell)
        return s

    def load_into(self, s: Any, src: str) -> list[str]:
        """Check ``src`` in program session ``s`` and load it; returns the program names
        (raises :class:`armkit.errors.ValError` for a program with errors)."""
        if self.language == "AML":
            import armkit.aml

            unit = armkit.aml.check(src, robot=self.robot, cell=s.ctl.cell)
            s.load_unit(unit)
            return [unit.main_name]
        return list(s.load(src))

    def check(self, text: str | None = None) -> CheckReport:
        """Check the editor's program (or ``text``) against the cell: errors at their line
        and column; nothing moves.

        >>> from armkit.studio.session import StudioSession
        >>> s = StudioSession("puma560")
        >>> s.check("MOVE NOWHERE").message
        'line 1, col 6: undefined location NOWHERE'
        >>> s.close()
        """
        src = self.program_text if text is None else text
        try:
            self.load_into(self.program_session(self.pendant.q), src)
        except ValError as e:
            return CheckReport(False, ((e.line, e.column, e.reason),))
        return CheckReport(True)

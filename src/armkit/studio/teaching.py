"""The studio's teach operations, those of ``armkit teach``, on the session's SQLite cell:
HERE (name a location), touch-up, delete, go to, record while jogging, play back a path or
a recording at a chosen speed, and turn the taught path into a VAL program.

>>> from armkit.studio.session import StudioSession
>>> s = StudioSession("puma560"); s.here("P1").ok, s.locations()
(True, ['P1'])
>>> s.close()
"""
from __future__ import annotations

from collections.abc import Callable
from typing import Any

from armkit.errors import ArmkitError, ArmkitInputError
from armkit.studio.reply import Reply, ReplyStatus, accepted, declined
from armkit.studio.state import SessionState

__all__ = ["Teaching"]


class Teaching(SessionState):
    """Teaching into the cell (a part of :class:`armkit.studio.session.StudioSession`)."""

    def _teach(self, what: str, fn: Callable[[], Any], client: int | None,
               motion: bool = False) -> Reply:
        """Run the pendant's operation ``fn`` for ``client``; the cell is re-read after."""
        no = self.refusal(client, motion=motion)
        if no:
            return no
        with self.lock:
            try:
                out = fn()
            except ArmkitInputError as e:
                return declined(ReplyStatus.INVALID, str(e))
            except ArmkitError as e:
                return declined(ReplyStatus.FAULT, str(e))
            self.cell = self.store.to_cell()
            self.scrub_time = None
            self.notify("store")
            if hasattr(out, "ok") and not out.ok:
                return declined(ReplyStatus.FAULT, out.message)
            return accepted(what)

    def _teach_motion(self, what: str, fn: Callable[[], Any], client: int | None) -> Reply:
        """A teach operation that moves the arm: the page redraws it after."""
        r = self._teach(what, fn, client, motion=True)
        self.notify("state")
        return r

    def here(self, name: str, *, replace: bool = False, client: int | None = None) -> Reply:
        """HERE: store where the arm is as location ``name`` (``#name``: a precision point)
        in the SQLite cell, and append it to the taught path.

        >>> from armkit.studio.session import StudioSession
        >>> s = StudioSession("puma560"); s.here("P1").ok, s.store.location("P1").kind
        (True, 'trans')
        >>> s.close()
        """
        if self.running:
            return declined(ReplyStatus.REFUSED, "a program is running: stop it before "
                            "teaching")
        return self._teach(f"taught {name}", lambda: self.pendant.here(
            str(name).strip(), replace=replace), client)

    def touchup(self, name: str, *, client: int | None = None) -> Reply:
        """Re-teach location ``name`` where the arm is now."""
        return self._teach(f"touched up {name}", lambda: self.pendant.touchup(str(name)),
                           client, motion=True)

    def delete(self, name: str, *, client: int | None = None) -> Reply:
        """Delete location ``name`` (and take it out of the taught path)."""
        return self._teach(f"deleted {name}", lambda: self.pendant.delete(str(name)), client,
                           motion=True)

    def goto(self, name: str, *, client: int | None = None) -> Reply:
        """Move to a stored location (in the configuration it was taught in)."""
        return self._teach_motion(f"moved to {name}", lambda: self.pendant.move_to(str(name)),
                                  client)

    def record_start(self, name: str, *, client: int | None = None) -> Reply:
        """Start recording the joints while jogging."""
        return self._teach(f"recording {name}", lambda: self.pendant.record_start(
            str(name), replace=True), client, motion=True)

    def record_stop(self, *, client: int | None = None) -> Reply:
        """Stop recording and save it in the cell."""
        return self._teach("recording saved", self.pendant.record_stop, client, motion=True)

    def play(self, path: str | None = None, *, speed: float = 100.0,
             client: int | None = None) -> Reply:
        """Play back the taught path (default the pendant's) at ``speed`` percent."""
        return self._teach_motion("played", lambda: self.pendant.play(path, speed=speed),
                                  client)

    def play_recording(self, name: str, *, speed: float = 100.0,
                       client: int | None = None) -> Reply:
        """Play back a recording at ``speed`` percent of its pace."""
        return self._teach_motion("played", lambda: self.pendant.play_recording(
            name, speed=speed), client)

    def to_program(self, name: str, *, recording: str | None = None,
                   client: int | None = None) -> Reply:
        """Turn the taught path (or a recording) into a VAL program, stored in the cell
        and put in the editor."""
        box: list[str] = []

        def make() -> str:
            box.append(self.pendant.to_program(str(name), recording=recording))
            return box[-1]

        r = self._teach(f"program {name} made", make, client)
        if r.ok:
            self.program_text = box[-1]
            self.program_name = str(name).upper()
            self.notify("program")
        return r

    def locations(self) -> list[str]:
        """Names of the cell's stored locations."""
        return [loc.name for loc in self.store.locations()]

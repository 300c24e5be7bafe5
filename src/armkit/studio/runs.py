"""The studio's program runs: Run (live, paced to the wall clock, see
:mod:`armkit.studio.live`), Pause, Step, Stop, the pace, the inputs of the I/O panel, and
what the program panel shows while a run goes on (:class:`RunView`).

>>> from armkit.studio.session import StudioSession
>>> s = StudioSession("puma560", program="DELAY 0.5", paced=False)
>>> s.run().ok, s.wait_run(30), s.run_view().state.value
(True, True, 'completed')
>>> s.close()
"""
from __future__ import annotations

import re
from dataclasses import dataclass

from armkit.errors import ArmkitInputError
from armkit.studio.editor import ProgramEditor
from armkit.studio.live import LiveRun, RunState, check_rate
from armkit.studio.reply import Reply, ReplyStatus, accepted, declined
from armkit.studio.state import guarded

__all__ = ["RunControl", "RunView"]


@dataclass(frozen=True)
class RunView:
    """What the program panel shows.

    Attributes
    ----------
    state : RunState
    time : float
        Simulated time shown (s).
    line : int
        Program line running (0: none).
    waiting : int or None
        The input a WAIT waits for (0: a condition), None when not waiting.
    outputs, inputs : dict[int, bool]
    gripper : str
        ``"open"``, ``"closed"`` or ``"closed on widget"``.
    log : tuple of str
        The event log, oldest first.
    fault : tuple (line, column, message) or None
    rate : float
    paced : bool
    """

    state: RunState
    time: float
    line: int
    waiting: int | None
    outputs: dict[int, bool]
    inputs: dict[int, bool]
    gripper: str
    log: tuple[str, ...]
    fault: tuple[int, int, str] | None
    rate: float
    paced: bool


#: the input numbers a program names (the I/O panel offers them)
_PORTS = re.compile(r"\b(?:WAIT|REACTI?|IFSIG|SIG)\s*\(?\s*-?(\d+)", re.IGNORECASE)


class RunControl(ProgramEditor):
    """Running the editor's program (a part of
    :class:`armkit.studio.session.StudioSession`)."""

    @guarded()
    def run(self, *, rate: float | None = None, paced: bool | None = None,
            manual_inputs: bool | None = None, client: int | None = None,
            go: bool = True) -> Reply:
        """Check the program, then run it live from where the arm is (see
        :mod:`armkit.studio.live`); with errors nothing moves. ``manual_inputs``: the
        cell's inputs start off and follow only :meth:`set_input` (the page's I/O panel).
        A paused run resumes. ``go=False`` prepares the run without starting it
        (:meth:`step` then runs it one instruction at a time)."""
        with self.lock:
            r = self._live()
            if r is not None:
                if rate is not None:
                    r.set_rate(rate)
                r.start()
                self.notify("run")
                return accepted("resumed")
            if self.pendant.recording:
                return declined(ReplyStatus.REFUSED, "recording: stop the recording first")
            rep = self.check()
            if not rep.ok:
                self.message = rep.message
                self.notify("run")
                return declined(ReplyStatus.INVALID, rep.message)
            if rate is not None:
                self.rate = check_rate(rate)
            if paced is not None:
                self.paced = bool(paced)
            if manual_inputs is not None:
                self.manual_inputs = bool(manual_inputs)
            s = self.program_session(self.pendant.q)
            names = self.load_into(s, self.program_text)
            self.program_name = names[0] if names else self.program_name
            if self.manual_inputs:
                for port in self.input_ports():
                    s.set_input(port, False, at=0.0)
            s.start()
            self.scrub_time = None
            self._timeline = None
            self.run_obj = LiveRun(s, rate=self.rate, paced=self.paced,
                                   on_frame=self._on_frame, lock=self.lock)
            if go:
                self.run_obj.start()
        self.notify("run")
        return accepted("running" if go else "ready to step")

    def _on_frame(self, run: LiveRun) -> None:
        if run.done:
            with self.lock:
                self.pendant.ctl = run.ctl        # jogs go on from where the run ended
                self._timeline = run.timeline()
            self.notify("run")
        self.notify("frame")

    @guarded()
    def pause(self, *, client: int | None = None) -> Reply:
        """Pause the run at the display time."""
        r = self._live()
        if r is None:
            return declined(ReplyStatus.REFUSED, "no program is running")
        r.pause()
        self.notify("run")
        return accepted("paused")

    @guarded()
    def step(self, *, client: int | None = None) -> Reply:
        """Run one instruction (starting the program, paused, if none runs)."""
        with self.lock:
            r = self._live()
            if r is None:
                rep = self.run(client=client, go=False)
                if not rep.ok:
                    return rep
                r = self.run_obj
                assert r is not None
            r.step()
        self.notify("run")
        return accepted("step")

    @guarded()
    def stop(self, *, client: int | None = None) -> Reply:
        """End the run (the arm stays where the controller stopped it)."""
        r = self._live()
        if r is None:
            return declined(ReplyStatus.REFUSED, "no program is running")
        r.stop()
        r.wait(10.0)
        self.notify("run")
        return accepted("stopped")

    @guarded()
    def set_rate(self, rate: float, *, client: int | None = None) -> Reply:
        """The playback pace, times the wall clock (0.25 to 4)."""
        try:
            self.rate = check_rate(rate)
        except ArmkitInputError as e:
            return declined(ReplyStatus.INVALID, str(e))
        r = self._live()
        if r is not None:
            r.set_rate(self.rate)
        self.notify("run")
        return accepted(f"x{self.rate:g}")

    def wait_run(self, timeout: float | None = None) -> bool:
        """Block until the run ends (True) or ``timeout`` s pass (False)."""
        r = self.run_obj
        return True if r is None else r.wait(timeout)

    @guarded()
    def set_input(self, port: int, on: bool, *, client: int | None = None) -> Reply:
        """Input ``port`` turns ``on`` or off now: a WAIT for it continues, a REACT fires."""
        try:
            p = int(port)
        except (TypeError, ValueError):
            return declined(ReplyStatus.INVALID, f"input: expected a port number, got "
                            f"{port!r}")
        r = self._live()
        if r is not None:
            at = r.set_input(p, bool(on))
        else:
            with self.lock:
                at = float(self.pendant.ctl.time)
                self.pendant.ctl.set_input(p, bool(on), at=at)
        self.notify("run")
        return accepted(f"input {p} {'on' if on else 'off'} at {at:.2f} s")

    def input_ports(self) -> list[int]:
        """The inputs the I/O panel offers: the cell's and those the program names.

        >>> from armkit.studio.session import StudioSession
        >>> s = StudioSession("puma560", program="WAIT SIG(12)"); s.input_ports()
        [12]
        >>> s.close()
        """
        ports = set(self.cell.inputs)
        for m in _PORTS.finditer(self.program_text or ""):
            ports.add(int(m.group(1)))
        return sorted(p for p in ports if p > 0)

    def run_view(self, *, log: bool = True) -> RunView:
        """What the program panel shows now (``log=False``: without the event log, for
        the frames of a live run)."""
        with self.lock:
            r = self.run_obj
            ctl = self.ctl
            t = r.display_time if r is not None and not r.done else float(ctl.time)
            ins = {p: bool(ctl.input(p)) for p in self.input_ports()}
            g = ctl.gripper
            grip = ("closed on " + g.holding if g.holding else "open" if g.open
                    else "closed")
            events = tuple(f"{e.time:7.2f} s  line {e.line:>3}  {e.message}"
                           for e in ctl.log if e.time <= t + 1e-9) if log else ()
            fault = None
            line = 0
            state = RunState.IDLE if r is None else r.state
            if r is not None:
                line = r.current_line()
                res = r.result
                err = getattr(res, "error", None) if res is not None else None
                if r.state == RunState.FAULT and err is not None:
                    fault = (int(err.line), int(err.column), str(err.reason))
                elif r.state == RunState.FAULT and r.error is not None:
                    fault = (0, 0, f"internal error: {r.error!r}")
                if fault is not None:
                    line = fault[0]
            return RunView(state, float(t), line, None if r is None else r.waiting,
                           dict(ctl.outputs), ins, grip, events, fault,
                           self.rate, self.paced)

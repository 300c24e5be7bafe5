"""A program run live: the resumable machine (:mod:`armkit.program.machine`) paced to the
wall clock, and the timeline it leaves.

The display time runs at ``rate`` times the wall clock (x0.25 to x4). The machine is kept
just ahead of it: :meth:`~armkit.program.session.Session.run_until` stops at the first
instruction boundary at or after the display time (a motion is planned and checked whole,
as the controller does), and the scene shows the arm at the display time, read from the
controller's samples. An input set from the page acts at the present moment (a ``WAIT``
continues, a ``REACT`` fires at the end of the instruction running, as in VAL).

``paced=False`` runs simulated time as fast as it goes (the same events; for tests),
except while the program waits for an input: then time runs at ``rate`` times the wall
clock, so that someone (or a test) can toggle it.

Nothing here sleeps for a fixed time: the loop waits on a condition with the next frame's
deadline, and pause, step, stop and input changes wake it.
"""
from __future__ import annotations

import bisect
import enum
import threading
import time as _time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any, TypeVar

import numpy as np

from armkit.program import isa
from armkit.program.machine import Status

__all__ = ["FRAME_RATE", "RATES", "LiveRun", "RunState", "Timeline"]

#: scene updates per second of wall time during a live run (30 wanted, 20 % to spare for
#: frames that take longer on a busy machine)
FRAME_RATE = 36.0
#: the playback rates the page offers (times the wall clock)
RATES = (0.25, 0.5, 1.0, 2.0, 4.0)
#: simulated seconds the unpaced mode runs per iteration when the program does not wait
UNPACED_CHUNK = 0.5

T = TypeVar("T")


class RunState(enum.Enum):
    """Where a live run is."""

    IDLE = "idle"              # nothing started
    RUNNING = "running"
    PAUSED = "paused"          # by the page, a step, or the program's PAUSE
    COMPLETED = "completed"
    FAULT = "fault"
    STOPPED = "stopped"        # by the page's Stop


@dataclass
class Keyframe:
    """The cell's state at the end of one piece of the run (parts, gripper)."""

    time: float
    gap: float
    parts: dict[str, tuple[np.ndarray, bool, bool, np.ndarray | None]]


@dataclass
class Timeline:
    """What a run did, to scrub through afterwards.

    ``t`` (K,), ``q`` and ``qd`` (K, n): the controller's samples; ``keys``: the cell's
    state at the end of each piece of the run (a held part keeps its grip, the pose of
    the part in the tool frame, so it follows the arm between keyframes).
    """

    t: np.ndarray
    q: np.ndarray
    qd: np.ndarray
    keys: list[Keyframe] = field(default_factory=list)
    lines: list[tuple[float, int]] = field(default_factory=list)

    @property
    def duration(self) -> float:
        """Simulated seconds covered."""
        return float(self.t[-1]) if self.t.size else 0.0

    def q_at(self, t: float) -> np.ndarray:
        """Joints at simulated time ``t`` (linear between samples, clamped at the ends).

        >>> tl = Timeline(np.array([0.0, 1.0]), np.array([[0.0], [2.0]]), np.zeros((2, 1)))
        >>> tl.q_at(0.25).tolist(), tl.q_at(5).tolist()
        ([0.5], [2.0])
        """
        return interp_q(self.t, self.q, t)

    def key_at(self, t: float) -> Keyframe | None:
        """The cell's state that holds at time ``t``: the first keyframe at or after it."""
        return first_ending(self.keys, [k.time for k in self.keys], t)

    def line_at(self, t: float) -> int:
        """The program line running at time ``t``: that of the first piece of the run
        ending at or after it (0 when nothing ran).

        >>> Timeline(np.zeros(1), np.zeros((1, 1)), np.zeros((1, 1)),
        ...          lines=[(1.0, 3), (2.5, 4)]).line_at(1.7)
        4
        """
        return line_at(self.lines, t)


def line_at(lines: list[tuple[float, int]], t: float) -> int:
    """The line of the first (end time, line) entry ending at or after ``t`` (the last
    one after the end; 0 for none).

    >>> line_at([(1.0, 3), (2.5, 4)], 0.5), line_at([(1.0, 3), (2.5, 4)], 9)
    (3, 4)
    """
    entry = first_ending(lines, [x[0] for x in lines], t)
    return 0 if entry is None else entry[1]


def first_ending(items: Sequence[T], times: Sequence[float], t: float) -> T | None:
    """The first of ``items`` (ending at ``times``, ascending) that ends at or after
    ``t``: the last one after the end; None for no items.

    >>> first_ending("abc", [1.0, 2.0, 3.0], 1.5), first_ending("abc", [1.0, 2.0, 3.0], 9)
    ('b', 'c')
    """
    if not items:
        return None
    i = bisect.bisect_left(times, t - 1e-9)
    return items[min(i, len(items) - 1)]


def interp_q(t: np.ndarray, q: np.ndarray, when: float) -> np.ndarray:
    """Joints of samples (t (K,), q (K, n)) at time ``when``, linear between samples.

    >>> interp_q(np.array([0.0, 0.1]), np.array([[0.0, 1.0], [1.0, 1.0]]), 0.05).tolist()
    [0.5, 1.0]
    """
    if t.size == 0:
        raise ValueError("no samples")
    if when <= t[0]:
        return q[0].copy()
    if when >= t[-1]:
        return q[-1].copy()
    i = int(np.searchsorted(t, when, side="right"))
    t0, t1 = t[i - 1], t[i]
    f = 0.0 if t1 <= t0 else (when - t0) / (t1 - t0)
    return q[i - 1] + f * (q[i] - q[i - 1])


def waiting_port(machine: Any) -> int | None:
    """The input the machine is waiting on at a WAIT (None when it is not at one; 0 for a
    ``WAIT`` on a condition)."""
    ins = getattr(machine, "current", None)
    if isinstance(ins, isa.WaitSignals):
        try:
            return abs(int(machine.ev.num(ins.items[0][0])))
        except Exception:  # noqa: BLE001 - a signal expression that does not evaluate now
            return 0
    if isinstance(ins, isa.WaitUntil):
        return 0
    return None


class LiveRun:
    """One program run on a session's machine, live.

    Parameters
    ----------
    session : armkit.program.session.Session
        With the program loaded and started (:meth:`~armkit.program.session.Session.start`).
    rate : float
        Display time per wall-clock second (0.25 to 4).
    paced : bool
        False: as fast as it goes (see the module's text).
    on_frame : callable, optional
        Called with this run after each scene update (from the run's thread).
    clock : callable
        Wall clock (s), ``time.monotonic``.
    frame_rate : float
        Scene updates per second of wall time.
    lock : threading.RLock, optional
        The lock the run holds while it advances and publishes a frame; pass the owner's
        own (the studio session's), so that there is one lock and no order between two.
    """

    def __init__(self, session: Any, *, rate: float = 1.0, paced: bool = True,
                 on_frame: Callable[[LiveRun], None] | None = None,
                 clock: Callable[[], float] = _time.monotonic,
                 frame_rate: float = FRAME_RATE,
                 lock: threading.RLock | None = None) -> None:
        self.session = session
        self.ctl = session.ctl
        self.machine = session.machine
        self.paced = bool(paced)
        self.rate = check_rate(rate)
        self.on_frame = on_frame
        self.clock = clock
        self.frame_dt = 1.0 / float(frame_rate)
        self.state = RunState.PAUSED
        self.error: Any = None
        self.lock = threading.RLock() if lock is None else lock
        self._wake = threading.Condition(self.lock)
        self._thread: threading.Thread | None = None
        self._stop = False
        self._pause = True
        self._steps = 0
        self._next_frame = 0.0
        self.display_time = float(self.ctl.time)
        self._anchor = (self.display_time, clock())
        self._samples: tuple[np.ndarray, np.ndarray, np.ndarray] | None = None
        self.keys: list[Keyframe] = []
        self._key_times: list[float] = []
        self.lines: list[tuple[float, int]] = []
        self._line_times: list[float] = []
        self.frames = 0
        self.work_s = 0.0           # server seconds spent on the frames (machine + scene)
        self.frame_work: list[float] = []
        self.waiting: int | None = None
        self.finished = threading.Event()
        self.wall_start = 0.0
        self.wall_end = 0.0
        self.result: Any = None
        self._key()

    # ------------------------------------------------------------------ control
    def start(self) -> None:
        """Run (from the start, or resume after a pause) in the run's own thread."""
        with self._wake:
            if self.done:
                return
            self._pause = False
            self._anchor = (self.display_time, self.clock())
            self._next_frame = self.clock()
            self.state = RunState.RUNNING
            self._go()

    def pause(self) -> None:
        """Stop at the display time (the machine stops at its next boundary)."""
        with self._wake:
            if self.done:
                return
            self._pause = True
            self.state = RunState.PAUSED
            self._wake.notify_all()

    def step(self) -> None:
        """Run one instruction (from a pause), then pause again."""
        with self._wake:
            if self.done:
                return
            self._pause = True
            self._steps += 1
            self.state = RunState.PAUSED
            self._go()

    def _go(self) -> None:
        """Start the run's thread (the first time) and wake it (with the lock held)."""
        if self._thread is None:
            self.wall_start = self.clock()
            self._thread = threading.Thread(target=self._loop, name="armkit-studio-run",
                                            daemon=True)
            self._thread.start()
        self._wake.notify_all()

    def stop(self) -> None:
        """End the run where the display is (the arm stays where the controller is)."""
        with self._wake:
            if self.done:
                return
            self._stop = True
            self._wake.notify_all()
        if self._thread is None:
            self._finish(RunState.STOPPED)

    def set_rate(self, rate: float) -> None:
        """Change the pace (0.25 to 4 times the wall clock) from now on."""
        with self._wake:
            self.rate = check_rate(rate)
            self._anchor = (self.display_time, self.clock())
            self._wake.notify_all()

    def set_input(self, port: int, on: bool) -> float:
        """Input ``port`` turns ``on`` or off now (the display time, or the controller's
        time when it is ahead); returns the simulated time it changed at."""
        with self._wake:
            at = max(self.display_time, float(self.ctl.time))
            self.session.set_input(int(port), bool(on), at=at)
            self._wake.notify_all()
            return at

    @property
    def done(self) -> bool:
        """True once the run completed, faulted or was stopped."""
        return self.state in (RunState.COMPLETED, RunState.FAULT, RunState.STOPPED)

    def wait(self, timeout: float | None = None) -> bool:
        """Block until the run is done (True) or ``timeout`` s passed (False)."""
        return self.finished.wait(timeout)

    # ------------------------------------------------------------------ the loop
    def _loop(self) -> None:
        try:
            self._run()
        except BaseException as e:  # noqa: BLE001 - a bug must not leave the page waiting
            self.error = e
            self._finish(RunState.FAULT)

    def _run(self) -> None:
        m, ctl = self.machine, self.ctl
        while True:
            with self._wake:
                if self._stop:
                    self._finish(RunState.STOPPED)
                    return
                if self._pause and self._steps == 0:
                    self._publish()
                    self._wake.wait()
                    continue
                t0 = _time.perf_counter()
                if self._steps:
                    self._steps -= 1
                    self._advance(step=True)
                    self.display_time = max(self.display_time, float(ctl.time))
                    self._anchor = (self.display_time, self.clock())
                else:
                    target = self._target()
                    if not m.done and float(ctl.time) <= target + 1e-9:
                        self._advance(until=target)
                    self.display_time = min(target, float(ctl.time))
                if m.done and self.display_time >= float(ctl.time) - 1e-9:
                    self.display_time = float(ctl.time)
                    self._publish(t0)
                    self._finish(RunState.FAULT if self.session.last is not None and
                                 self.session.last.status == Status.FAULT
                                 else RunState.COMPLETED)
                    return
                if self.last_paused_by == "PAUSE" and float(ctl.time) <= self.display_time:
                    self._pause = True
                    self.state = RunState.PAUSED
                self._publish(t0)
                if not self._pause or self._steps:
                    self._wake.wait(self._next_wait())

    last_paused_by = ""

    def _target(self) -> float:
        t_a, w_a = self._anchor
        now = self.clock()
        if self.paced or self.waiting is not None:
            return t_a + (now - w_a) * self.rate
        return max(float(self.ctl.time), self.display_time) + UNPACED_CHUNK

    def _next_wait(self) -> float:
        """Seconds to the next frame's deadline (frames keep to a fixed rate whatever the
        work of each)."""
        if not self.paced and self.waiting is None:
            return 0.0
        now = self.clock()
        self._next_frame = max(self._next_frame + self.frame_dt, now - self.frame_dt)
        return max(0.0, self._next_frame - now)

    def _advance(self, *, until: float | None = None, step: bool = False) -> None:
        s, ctl = self.session, self.ctl
        was_waiting = self.waiting
        res = s.step() if step else s.run_until(until)
        self.result = res
        last = s.last
        self.last_paused_by = getattr(last, "paused_by", "") if last is not None else ""
        cur = self.machine.current
        if cur is not None:
            self.lines.append((float(ctl.time), int(getattr(cur, "line", 0))))
            self._line_times.append(float(ctl.time))
        self.waiting = (waiting_port(self.machine) if self.last_paused_by == "until"
                        and not self.machine.done else None)
        if not self.paced and self.waiting is not None and was_waiting is None:
            self._anchor = (float(ctl.time), self.clock())   # wait at the wall clock's pace
        if not self.paced and self.waiting is None:
            self._anchor = (float(ctl.time), self.clock())
        self._samples = None
        self._key()

    def _key(self) -> None:
        ctl = self.ctl
        pose = ctl.pose
        inv = np.linalg.inv(pose)
        parts = {}
        for name, p in ctl.parts.items():
            grip = inv @ p.pose if p.held else None
            parts[name] = (p.pose.copy(), bool(p.held), bool(p.arrived), grip)
        g = ctl.gripper
        self.keys.append(Keyframe(float(ctl.time), float(g.gap_m), parts))
        self._key_times.append(float(ctl.time))

    def _publish(self, t0: float | None = None) -> None:
        """One scene update; ``t0``: when this frame's work began (for the work figures)."""
        if self.on_frame is not None:
            self.on_frame(self)
        if t0 is not None:
            self.frames += 1
            self.work_s += _time.perf_counter() - t0
            self.frame_work.append(_time.perf_counter() - t0)

    def current_line(self) -> int:
        """The program line running at the display time."""
        entry = first_ending(self.lines, self._line_times, self.display_time)
        return 0 if entry is None else entry[1]

    def current_key(self) -> Keyframe | None:
        """The cell's state at the display time (parts, gripper)."""
        return first_ending(self.keys, self._key_times, self.display_time)

    def _finish(self, state: RunState) -> None:
        self.state = state
        self.wall_end = self.clock()
        self.waiting = None
        if self.on_frame is not None:
            self.on_frame(self)
        self.finished.set()

    # ------------------------------------------------------------------ reading
    def samples(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The controller's samples so far: t (K,), q (K, n), qd (K, n)."""
        if self._samples is None:
            s = self.ctl.samples
            self._samples = (np.asarray(s.t), np.asarray(s.q), np.asarray(s.qd))
        return self._samples

    def q_display(self) -> np.ndarray:
        """Joints at the display time."""
        t, q, _ = self.samples()
        return interp_q(t, q, self.display_time)

    def timeline(self) -> Timeline:
        """The run so far, to scrub through."""
        t, q, qd = self.samples()
        return Timeline(t, q, qd, list(self.keys), list(self.lines))


def check_rate(rate: float) -> float:
    """A playback rate: 0.25 to 4 times the wall clock.

    >>> check_rate(2)
    2.0
    >>> check_rate(10)
    Traceback (most recent call last):
    ...
    armkit.errors.ParameterError: playback rate: expected 0.25 to 4 (times the wall clock), got 10
    """
    from armkit.errors import ParameterError

    try:
        r = float(rate)
    except (TypeError, ValueError):
        r = float("nan")
    if not (RATES[0] - 1e-12 <= r <= RATES[-1] + 1e-12):
        raise ParameterError(f"playback rate: expected {RATES[0]:g} to {RATES[-1]:g} (times "
                             f"the wall clock), got {rate!r}")
    return r

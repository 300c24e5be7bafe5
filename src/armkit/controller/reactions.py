"""REACT / REACTI support: watched inputs, their transitions, the reactions they queue.

A watch fires once, on a transition of its input into the watched state after the watch was
set. The controller asks :class:`Watches` for the first transition in a time window before
it runs an operation (to cut a wait short or stop a motion there), then records what
happened in the window once the operation has run.
"""
from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from armkit.controller.io import Signals


@dataclass(frozen=True)
class Reaction:
    """A watched input made its transition (see :meth:`Controller.watch`).

    Attributes
    ----------
    port : int
    on : bool
        The state it went into.
    time : float
        When the controller noticed it (a tick time, s).
    immediate : bool
        True for a REACTI watch (the motion in progress was stopped).
    """

    port: int
    on: bool
    time: float
    immediate: bool


class _Watch:
    __slots__ = ("callback", "immediate", "last", "on")

    def __init__(self, on: bool, immediate: bool, callback: Callable[[Reaction], Any] | None,
                 last: bool) -> None:
        self.on, self.immediate, self.callback, self.last = on, immediate, callback, last


class Watches:
    """The watched inputs of one controller and the reactions they fired.

    Parameters
    ----------
    signals : Signals
        Where the inputs' states and change times come from.
    dt : float
        The controller tick (s): transitions are noticed at the tick at or after them.
    log : callable(str)
        Writes an event to the controller's log.

    Examples
    --------
    >>> from armkit.cell import InputSpec
    >>> from armkit.controller.parts import Parts
    >>> sig = Signals({16: InputSpec("schedule", events=((0.25, True),))},
    ...               Parts((), {}, angle_tol=0.2))
    >>> w = Watches(sig, 0.01, lambda msg: None)
    >>> w.watch(16, None, on=True, immediate=False, now=0.0)
    >>> w.first_trigger(0, 100)          # ticks from tick 0 to the transition
    25
    >>> w.scan(0, 100); w.pop()
    Reaction(port=16, on=True, time=0.25, immediate=False)
    """

    def __init__(self, signals: Signals, dt: float, log: Callable[[str], None]) -> None:
        self._signals = signals
        self._dt = dt
        self._log = log
        self._watches: dict[int, _Watch] = {}
        self.reactions: list[Reaction] = []
        self._callbacks: list[tuple[Callable[[Reaction], Any], Reaction]] = []

    def _ticks(self, seconds: float) -> int:
        return max(0, int(math.ceil(seconds / self._dt - 1e-7)))

    def watch(self, port: int, callback: Callable[[Reaction], Any] | None, *, on: bool,
              immediate: bool, now: float) -> None:
        """Watch ``port`` for a transition into ``on`` after time ``now``."""
        self._watches[port] = _Watch(on, immediate, callback, self._signals.input(port, now))

    def unwatch(self, port: int) -> None:
        """Stop watching ``port`` (no error when it was not watched)."""
        self._watches.pop(port, None)

    def pop(self) -> Reaction | None:
        """The earliest reaction not yet taken, or None."""
        return self.reactions.pop(0) if self.reactions else None

    def first_trigger(self, tick: int, k: int, *, immediate_only: bool = False) -> int | None:
        """Ticks after ``tick`` (1..k) to the first transition of a watch, or None."""
        if not self._watches or k <= 0:
            return None
        t0 = tick * self._dt
        t1 = t0 + k * self._dt
        best: int | None = None
        for port, w in self._watches.items():
            if immediate_only and not w.immediate:
                continue
            last = w.last
            for c in self._signals.changes(port, t0, t1):
                st = self._signals.input(port, c)
                if st != last:
                    last = st
                    if st == w.on:
                        kk = max(1, self._ticks(c - t0))
                        best = kk if best is None else min(best, kk)
                        break
        return best

    def scan(self, tick0: int, tick1: int) -> None:
        """Record the transitions of watched inputs in ticks (tick0, tick1] as reactions."""
        if not self._watches:
            return
        t0, t1 = tick0 * self._dt, tick1 * self._dt
        fired = []
        for port, w in self._watches.items():
            for c in self._signals.changes(port, t0, t1):
                st = self._signals.input(port, c)
                if st != w.last:
                    w.last = st
                    if st == w.on:
                        when = (tick0 + max(1, self._ticks(c - t0))) * self._dt
                        fired.append(Reaction(port, w.on, min(when, t1), w.immediate))
                        break
            else:
                w.last = self._signals.input(port, t1)
        self._fire(fired)

    def scan_now(self, now: float) -> None:
        """Transitions caused by something done at this instant (an output, a pick)."""
        fired = []
        for port, w in self._watches.items():
            st = self._signals.input(port, now)
            if st != w.last:
                w.last = st
                if st == w.on:
                    fired.append(Reaction(port, w.on, now, w.immediate))
        self._fire(fired)

    def _fire(self, fired: list[Reaction]) -> None:
        for r in fired:
            w = self._watches.pop(r.port, None)
            self.reactions.append(r)
            if w is not None and w.callback is not None:
                self._callbacks.append((w.callback, r))
            self._log(f"reaction: input {r.port} {'on' if r.on else 'off'}")
        self.reactions.sort(key=lambda r: r.time)

    def deliver(self) -> None:
        """Call the callbacks of the reactions fired since the last delivery."""
        while self._callbacks:
            cb, r = self._callbacks.pop(0)
            cb(r)


__all__ = ["Reaction", "Watches"]

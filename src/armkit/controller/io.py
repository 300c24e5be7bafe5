"""Digital I/O: output lines with their history, scripted input lines.

Inputs are piecewise constant in simulated time. Each kind of input (see
:class:`armkit.cell.InputSpec`) can say its state at any time from now on and the
times in a window at which it may change; the controller uses these to wait for an input
and to detect the transitions that ``REACT`` watches, without stepping through time.
"""
from __future__ import annotations

import bisect

from armkit.cell import InputSpec
from armkit.controller.parts import Parts


class Signals:
    """Output lines (set by the program) and input lines (scripted by the cell).

    Parameters
    ----------
    inputs : dict[int, InputSpec]
        The cell's input scripts; an input without a script is always off.
    parts : Parts
        For sensor inputs (on while a part rests at a location).

    Examples
    --------
    >>> from armkit.controller.parts import Parts
    >>> sig = Signals({13: InputSpec("follows", output=5, delay=0.3)}, Parts((), {},
    ...               angle_tol=0.2))
    >>> sig.set_output(5, True, 1.0)
    >>> sig.input(13, 1.2), sig.input(13, 1.3), sig.changes(13, 0.0, 2.0)
    (False, True, [1.3])
    """

    def __init__(self, inputs: dict[int, InputSpec], parts: Parts) -> None:
        self.specs = dict(inputs)
        self.parts = parts
        self.outputs: dict[int, bool] = {}
        self._times: dict[int, list[float]] = {}     # output n: change times
        self._states: dict[int, list[bool]] = {}     # output n: state from that time on
        self._set: dict[int, list[tuple[float, bool]]] = {}  # input n: changes set from outside

    # ------------------------------------------------------------------ outputs
    def set_output(self, n: int, on: bool, t: float) -> None:
        """Turn output ``n`` on or off at time ``t`` (not earlier than the last change)."""
        self.outputs[n] = bool(on)
        times = self._times.setdefault(n, [])
        states = self._states.setdefault(n, [])
        if times and times[-1] == t:
            states[-1] = bool(on)
        else:
            times.append(t)
            states.append(bool(on))

    def output_at(self, n: int, t: float) -> bool:
        """State of output ``n`` at time ``t`` (off before it was first set)."""
        times = self._times.get(n)
        if not times:
            return False
        i = bisect.bisect_right(times, t + 1e-12) - 1
        return self._states[n][i] if i >= 0 else False

    # ------------------------------------------------------------------ inputs
    def set_input(self, n: int, on: bool, t: float) -> None:
        """Input ``n`` turns ``on`` (True) or off at time ``t``, set from outside the cell's
        script (an operator, the studio). From the first such change on, the input follows
        only the changes set this way; before it, its script.

        >>> from armkit.controller.parts import Parts
        >>> sig = Signals({12: InputSpec("schedule", events=((1.0, True),))},
        ...               Parts((), {}, angle_tol=0.2))
        >>> sig.set_input(12, False, 2.0); sig.set_input(12, True, 3.0)
        >>> [sig.input(12, t) for t in (0.5, 1.5, 2.5, 3.5)], sig.changes(12, 0.0, 5.0)
        ([False, True, False, True], [1.0, 2.0, 3.0])
        """
        changes = self._set.setdefault(n, [])
        bisect.insort(changes, (float(t), bool(on)), key=lambda c: c[0])

    def input(self, n: int, t: float) -> bool:
        """State of input ``n`` at time ``t`` (changes take effect at their own time)."""
        set_ = self._set.get(n)
        if set_ and set_[0][0] <= t + 1e-12:
            state = set_[0][1]
            for when, on in set_:
                if when > t + 1e-12:
                    break
                state = on
            return state
        return self._scripted(n, t)

    def _scripted(self, n: int, t: float) -> bool:
        spec = self.specs.get(n)
        if spec is None:
            return False
        if spec.kind == "schedule":
            state = spec.initial
            for when, on in spec.events:
                if when > t + 1e-12:
                    break
                state = on
            return state
        if spec.kind == "follows":
            return self.output_at(spec.output, t - spec.delay) != spec.invert
        return self.parts.present(spec.location, t)

    def changes(self, n: int, t0: float, t1: float) -> list[float]:
        """Sorted times in (t0, t1] at which input ``n`` may change state.

        For a sensor input this assumes no part is picked or put down in the window (the
        controller does those only at the current time).
        """
        set_ = self._set.get(n)
        if set_:
            first = set_[0][0]
            own = [c for c in self._scripted_changes(n, t0, min(t1, first)) if c < first]
            return own + [w for w, _ in set_ if t0 < w <= t1]
        return self._scripted_changes(n, t0, t1)

    def _scripted_changes(self, n: int, t0: float, t1: float) -> list[float]:
        spec = self.specs.get(n)
        if spec is None or t1 <= t0:
            return []
        if spec.kind == "schedule":
            return [w for w, _ in spec.events if t0 < w <= t1]
        if spec.kind == "follows":
            return [w + spec.delay for w in self._times.get(spec.output, [])
                    if t0 < w + spec.delay <= t1]
        return self.parts.arrivals_at(spec.location, t0, t1)

    def first_state(self, n: int, on: bool, t0: float, t1: float) -> float | None:
        """Earliest time in (t0, t1] at which input ``n`` has state ``on``, or None.

        >>> from armkit.controller.parts import Parts
        >>> sig = Signals({12: InputSpec("schedule", events=((2.0, True),))},
        ...               Parts((), {}, angle_tol=0.2))
        >>> sig.first_state(12, True, 0.0, 5.0), sig.first_state(12, True, 0.0, 1.0)
        (2.0, None)
        """
        for c in self.changes(n, t0, t1):
            if self.input(n, c) == on:
                return c
        return None


__all__ = ["Signals"]

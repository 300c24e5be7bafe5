"""Simulated force sensing: the gripper's pinch force and the tool-tip force, by springs.

The model (documented in ``docs/aml.md``; the cell's ``force:`` section in ``docs/cell.md``):

* **Pinch force.** The fingers move at ``max_gap / speed_s`` (a full stroke in the gripper's
  ``speed_s``). A part of width ``w`` between them is a spring of stiffness
  ``pinch_stiffness``: with the fingers commanded to a gap ``g < w`` the pinch force is
  ``k_pinch (w - g)``, limited by the gripper's ``max_force`` (the fingers stall where the
  force reaches it: ``g = w - max_force / k_pinch``). No part: no pinch force. The left and
  right pinch sensors ``SLP`` and ``SRP`` both read the pinch force (the fingers push with
  equal and opposite forces).
* **Tip force.** The cell's ``surfaces`` are axis-aligned boxes (``at`` is the centre of the
  top face) that the tool can press on; ``holes`` are vertical round holes in their top
  faces. The probe is the tool point, or, while a part is carried, the lowest point of the
  part's box with a round cross-section of diameter ``min(size x, size y)`` (a peg). Over a
  surface (within its footprint widened by the probe's radius) the contact height is the
  top face, or the bottom of a hole when the probe fits in it (distance from the hole axis
  plus the probe's radius within the hole's radius). The force is ``k_tip`` times the
  depth of the probe below the contact height (0 above it), pushing up; the left and right
  finger-tip sensors ``SLT`` and ``SRT`` each carry half of it. Only vertical contact is
  modelled: a probe that enters a box from the side meets its top face's spring at once.

A :class:`Monitor` (AML's ``MONITOR(sensors, test, low, high)``) trips when one of its
sensors leaves ``[low, high]`` (test 1) or enters it (test 2). A motion guarded by monitors
stops at the first sample where one trips (:attr:`armkit.controller.Controller.guard`).

>>> from armkit.models import get
>>> from armkit.controller import Controller
>>> cell = {"force": {"tip_stiffness": 10, "surfaces": [{"at": [500, 0, 300],
...         "size": [200, 200, 100]}]}}
>>> ctl = Controller(get("puma560"), cell)
>>> s = Sensors(ctl)
>>> T = np.eye(4); T[:3, 3] = [0.5, 0.0, 0.298]        # the tool point 2 mm into the block
>>> float(s.tip_forces(T[None])[0].round(6))
20.0
"""
from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from armkit.cell.force import (
    DEFAULT_PINCH_STIFFNESS,
    DEFAULT_TIP_STIFFNESS,
    ForceSpec,
    Hole,
    Surface,
    parse_force,
)

__all__ = [
    "DEFAULT_PINCH_STIFFNESS",
    "DEFAULT_TIP_STIFFNESS",
    "SENSORS",
    "ForceSpec",
    "Hole",
    "Monitor",
    "Sensors",
    "Surface",
    "parse_force",
]

#: sensor names -> numbers (AML programs name them; monitors hold the numbers)
SENSORS: dict[str, int] = {"SLP": 1, "SRP": 2, "SLT": 3, "SRT": 4}
_NAMES = {v: k for k, v in SENSORS.items()}
_PINCH = (1, 2)


# ------------------------------------------------------------------------------ monitors
@dataclass
class Monitor:
    """AML's ``MONITOR(sensors, test, low, high)``: sensor numbers (:data:`SENSORS`), the
    test (1: trip when a reading leaves ``[low, high]``; 2: when it enters it), limits in
    N. ``tripped`` is set by the guarded motion that tripped it (``QMONITOR``).

    >>> m = Monitor((1, 2), 1, 0.0, 5.0)
    >>> m.first_trip({1: np.array([0.0, 4.0, 6.0]), 2: np.zeros(3)})
    2
    """

    sensors: tuple[int, ...]
    test: int
    low: float
    high: float
    tripped: bool = False
    reading: dict[str, float] = field(default_factory=dict)

    def first_trip(self, readings: Mapping[int, np.ndarray]) -> int | None:
        """Index of the first sample at which a sensor trips, or None."""
        first: int | None = None
        for s in self.sensors:
            v = readings[s]
            bad = (v < self.low) | (v > self.high) if self.test == 1 else \
                (v >= self.low) & (v <= self.high)
            if bad.any():
                k = int(np.argmax(bad))
                first = k if first is None else min(first, k)
        return first

    def describe(self) -> str:
        """``MONITOR(<SLP, SRP>, 1, 0, 5)`` style text."""
        names = ", ".join(_NAMES.get(s, str(s)) for s in self.sensors)
        return f"MONITOR(<{names}>, {self.test}, {self.low:g}, {self.high:g})"


# ------------------------------------------------------------------------------- sensors
class Sensors:
    """The force sensors of one controller: readings, guarded finger motion, motion guards.

    Parameters
    ----------
    ctl : Controller
        Its cell's ``force`` section (or the defaults) gives the stiffnesses and surfaces.
    """

    def __init__(self, ctl: Any) -> None:
        self.ctl = ctl
        spec = getattr(ctl.cell, "force", None)
        self.spec: ForceSpec = spec if isinstance(spec, ForceSpec) else ForceSpec()
        self._sizes = {p.name: p.size for p in ctl.cell.parts}

    # ---------------------------------------------------------------- the pinch
    def _width(self, name: str) -> float:
        s = self._sizes[name]
        return float(min(s[0], s[1]))

    def pinch(self) -> float:
        """The pinch force now (N): the grip force on a held part, else 0."""
        g = self.ctl.gripper
        return float(g.force_n) if g.holding is not None else 0.0

    def finger_gap(self) -> float:
        """The fingers' opening (m): on a held part of width w, ``w - force / k_pinch``."""
        g = self.ctl.gripper
        if g.holding is None:
            return float(g.gap_m)
        return max(0.0, self._width(g.holding) - float(g.force_n) / self.spec.pinch_stiffness)

    # ---------------------------------------------------------------- the tip
    def _probe(self, poses: np.ndarray) -> tuple[np.ndarray, float]:
        """Lowest probe points (K, 3) for tool poses (K, 4, 4), and the probe radius."""
        held = self.ctl.gripper.holding
        if held is None:
            return poses[:, :3, 3], 0.0
        part = self.ctl.parts[held]
        G = np.linalg.solve(self.ctl.pose, part.pose)        # T_tool_part
        P = poses @ G
        half = self._sizes[held] / 2.0
        pts = P[:, :3, 3].copy()
        pts[:, 2] -= np.abs(P[:, 2, :3]) @ half
        return pts, self._width(held) / 2.0

    def tip_forces(self, poses: np.ndarray) -> np.ndarray:
        """Tip contact force (N, >= 0) at each tool pose (K, 4, 4) -> (K,).

        The probe (the tool point, or the bottom of a carried part) pressed into a surface
        or a hole's bottom, times ``tip_stiffness``.
        """
        poses = np.asarray(poses, dtype=float)
        pts, r = self._probe(poses)
        depth = np.zeros(len(pts))
        for s in self.spec.surfaces:
            c, half = s.center, s.size / 2.0
            over = (np.abs(pts[:, 0] - c[0]) <= half[0] + r) & \
                   (np.abs(pts[:, 1] - c[1]) <= half[1] + r)
            if not over.any():
                continue
            top = np.full(len(pts), c[2])
            for h in self.spec.holes:
                on = abs(h.center[2] - c[2]) < 1e-6 and \
                    abs(h.center[0] - c[0]) <= half[0] and abs(h.center[1] - c[1]) <= half[1]
                if not on:
                    continue
                d = np.hypot(pts[:, 0] - h.center[0], pts[:, 1] - h.center[1])
                fits = d + r <= h.radius + 1e-12
                top = np.where(fits, np.minimum(top, h.center[2] - h.depth), top)
            pen = np.where(over & (pts[:, 2] >= c[2] - s.size[2]), top - pts[:, 2], 0.0)
            depth = np.maximum(depth, pen)
        return self.spec.tip_stiffness * np.maximum(depth, 0.0)

    def readings(self, poses: np.ndarray | None = None,
                 pinch: np.ndarray | float | None = None) -> dict[int, np.ndarray]:
        """Every sensor's readings (N) at tool ``poses`` (default: now) with ``pinch``."""
        P = np.asarray(self.ctl.pose)[None] if poses is None else poses
        tip = self.tip_forces(P) / 2.0
        p = self.pinch() if pinch is None else pinch
        pin = np.broadcast_to(np.asarray(p, dtype=float), tip.shape) if np.ndim(p) == 0 \
            else np.asarray(p, dtype=float)
        if tip.shape != pin.shape:
            tip = np.broadcast_to(tip, pin.shape)
        return {1: pin, 2: pin, 3: tip, 4: tip}

    def read(self, sensor: int) -> float:
        """One sensor now (N).

        >>> from armkit.models import get
        >>> from armkit.controller import Controller
        >>> Sensors(Controller(get("puma560"))).read(SENSORS["SLP"])
        0.0
        """
        if sensor not in _NAMES:
            from armkit.errors import ParameterError

            raise ParameterError(f"sensor number must be one of {sorted(_NAMES)} "
                                 f"({', '.join(SENSORS)}), got {sensor!r}")
        return float(self.readings()[sensor][0])

    # ---------------------------------------------------------------- guards
    def trips_now(self, monitors: Sequence[Monitor]) -> bool:
        """Check the monitors on the readings now; mark those that trip."""
        r = self.readings()
        hit = False
        for m in monitors:
            if m.first_trip(r) is not None:
                m.tripped, hit = True, True
                self._note(m, {k: v[0] for k, v in r.items()}, 0)
        return hit

    def guard(self, monitors: Sequence[Monitor]) -> Any:
        """A :attr:`Controller.guard` for an arm motion: the first tick (1-based) at which
        one of ``monitors`` trips on the tip readings (pinch held constant)."""

        def g(poses: np.ndarray) -> int | None:
            r = self.readings(poses)
            best: int | None = None
            for m in monitors:
                k = m.first_trip(r)
                if k is not None and (best is None or k < best):
                    best = k
            if best is None:
                return None
            for m in monitors:
                k = m.first_trip(r)
                if k is not None and k == best:
                    m.tripped = True
                    self._note(m, {s: v[best] for s, v in r.items()}, best + 1)
            return best + 1

        return g

    def _note(self, m: Monitor, values: Mapping[int, Any], ticks: int) -> None:
        """Log a trip that happens ``ticks`` ticks from now."""
        from armkit.controller.controller import Event

        m.reading = {_NAMES[s]: float(values[s]) for s in m.sensors}
        text = ", ".join(f"{k} {v:.3g} N" for k, v in m.reading.items())
        ctl = self.ctl
        ctl.log.append(Event(ctl.time + ticks * ctl.sample_dt, getattr(ctl, "_line", 0),
                             getattr(ctl, "_instruction", ""),
                             f"monitor tripped: {m.describe()} ({text})"))

    # ---------------------------------------------------------------- fingers
    def move_fingers(self, gap: float, monitors: Sequence[Monitor] = ()) -> bool:
        """Move the fingers to opening ``gap`` (m) at the gripper's speed, picking a part
        they close on, releasing one they open from; a closing guarded by ``monitors``
        stops at the first tick where one trips (True then).

        >>> from armkit.models import get
        >>> from armkit.controller import Controller
        >>> ctl = Controller(get("puma560"))
        >>> s = Sensors(ctl); s.move_fingers(0.02); round(s.finger_gap(), 6), round(ctl.time, 2)
        False
        (0.02, 0.15)
        """
        ctl, spec = self.ctl, self.ctl.cell.gripper
        target = min(max(float(gap), 0.0), spec.max_gap)
        speed = math.inf if spec.speed_s <= 0 else spec.max_gap / spec.speed_s
        dt = ctl.sample_dt
        g0 = self.finger_gap()
        if target >= g0 - 1e-12:
            return self._open(g0, target, speed, monitors)
        held = ctl.gripper.holding
        if held is None:
            held = self._would_pick(target)
        w = self._width(held) if held is not None else 0.0
        k_p = self.spec.pinch_stiffness
        f_max = spec.max_force
        stall = max(target, w - f_max / k_p) if held is not None else target
        n = 1 if math.isinf(speed) else max(1, math.ceil((g0 - stall) / (speed * dt) - 1e-9))
        gaps = np.maximum(g0 - speed * dt * np.arange(1, n + 1), stall)
        force = np.minimum(f_max, k_p * np.maximum(w - gaps, 0.0)) if held is not None \
            else np.zeros(n)
        stop = None
        trips: list[tuple[Monitor, dict[int, Any]]] = []
        if monitors:
            r = self.readings(np.repeat(np.asarray(ctl.pose)[None], n, axis=0), force)
            for m in monitors:
                k = m.first_trip(r)
                if k is not None and (stop is None or k < stop):
                    stop = k
            if stop is not None:
                for m in monitors:
                    if m.first_trip(r) == stop:
                        m.tripped = True
                        trips.append((m, {s: v[stop] for s, v in r.items()}))
        k = n - 1 if stop is None else stop
        seconds = 0.0 if math.isinf(speed) else (k + 1) * dt
        g_end, f_end = float(gaps[k]), float(force[k])
        if held is None or g_end >= w:        # nothing, or stopped before meeting the part
            ctl.close_gripper(True, gap=g_end, seconds=seconds)
        elif ctl.gripper.holding is None:     # closes on the part: it is picked
            ctl.close_gripper(True, gap=target, force=max(f_end, 1e-9), seconds=seconds)
        else:                                 # squeezes the held part harder
            ctl.close_gripper(True, force=max(f_end, 1e-9), seconds=seconds)
        for m, values in trips:               # logged at the trip, now that time has passed
            self._note(m, values, 0)
        return stop is not None

    def _would_pick(self, gap: float) -> str | None:
        """The part that closing the fingers to ``gap`` now would grip (the controller's
        own rule, :meth:`armkit.controller.parts.Parts.pick`, tried on a copy)."""
        import copy

        ctl = self.ctl
        trial = copy.deepcopy(ctl._parts)
        return trial.pick(ctl.pose, ctl.time, ctl.gripper.gap_m, gap)

    def _open(self, g0: float, target: float, speed: float, monitors: Sequence[Monitor]
              ) -> bool:
        ctl, spec = self.ctl, self.ctl.cell.gripper
        seconds = 0.0 if math.isinf(speed) else (target - g0) / speed
        held = ctl.gripper.holding
        full = target >= spec.max_gap - 1e-12
        if held is None:
            if full:
                ctl.open_gripper(True, seconds=seconds)
            else:                    # from gap g0 up to target: nothing fits between
                ctl.close_gripper(True, gap=target, seconds=seconds)
        elif target < self._width(held):           # still squeezing the part, less
            f = self.spec.pinch_stiffness * (self._width(held) - target)
            ctl.close_gripper(True, force=min(f, spec.max_force), seconds=seconds)
        else:                                      # let go, then stand at the opening
            w = self._width(held)
            ctl.open_gripper(True, seconds=seconds)
            if not full and target > w + 1e-9:
                ctl.close_gripper(True, gap=target, seconds=0.0)
        return self.trips_now(monitors) if monitors else False

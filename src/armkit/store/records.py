"""The frozen records the work-cell store hands out (SI units: m, rad, s).

>>> import numpy as np
>>> p = PathPoint("P1", speed=50.0)
>>> p.location, p.speed, p.dwell
('P1', 50.0, 0.0)
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np


@dataclass(frozen=True, eq=False)  # holds arrays: compared by identity
class Location:
    """A taught location: a transformation (``kind == "trans"``) or a precision point
    (``kind == "precision"``, name starting with ``#``).

    Attributes
    ----------
    name : str
        As VAL writes it: ``"PICK"`` or ``"#SAFE"``.
    kind : {"trans", "precision"}
    pose : ndarray, shape (4, 4), or None
        The transformation (m); None for a precision point.
    trans : ndarray, shape (6,), or None
        ``(x, y, z, o, a, t)`` in m and rad, VAL's ``TRANS``: translation then
        ``Rz(o) Ry(a) Rz(t)``; None for a precision point.
    joints : ndarray, shape (n,), or None
        The joint values (rad or m): the value of a precision point, the joints a
        transformation was taught at (None when it was typed in, not taught).
    config : frozenset of str
        The configuration labels it was taught in (LEFTY, ABOVE, ...).
    robot : str or None
        The robot it was taught with.
    taught_by, taught_at : str or None
        Who stored it, and when (ISO-8601, UTC).
    """

    name: str
    kind: str
    pose: np.ndarray | None
    trans: np.ndarray | None
    joints: np.ndarray | None
    config: frozenset[str] = frozenset()
    robot: str | None = None
    taught_by: str | None = None
    taught_at: str | None = None


@dataclass(frozen=True)
class PathPoint:
    """One point of a path: a location name, an optional speed (percent) for the motion
    that reaches it, and a dwell time (s) spent there."""

    location: str
    speed: float | None = None
    dwell: float = 0.0


@dataclass(frozen=True)
class Path:
    """An ordered list of locations (VAL ``DEFINE PATH1 = PATH(P1, P2, P3)``)."""

    name: str
    points: tuple[PathPoint, ...]
    saved_by: str | None = None
    saved_at: str | None = None

    @property
    def locations(self) -> tuple[str, ...]:
        """The location names in order."""
        return tuple(p.location for p in self.points)


@dataclass(frozen=True, eq=False)  # holds arrays: compared by identity
class Frame:
    """A named frame (VAL ``FRAME(P1, P2, P3)``): its pose and the points that defined it."""

    name: str
    pose: np.ndarray
    points: tuple[str, ...] = ()
    saved_by: str | None = None
    saved_at: str | None = None


@dataclass(frozen=True)
class Program:
    """One version of a stored program."""

    name: str
    version: int
    source: str
    saved_by: str | None = None
    saved_at: str | None = None
    message: str = ""


@dataclass(frozen=True)
class RecordingInfo:
    """What a recording is, without its samples."""

    name: str
    n_samples: int
    n_joints: int
    duration: float
    robot: str | None = None
    rate: float | None = None
    recorded_by: str | None = None
    recorded_at: str | None = None


@dataclass(frozen=True, eq=False)  # holds arrays: compared by identity
class Recording(RecordingInfo):
    """A recorded continuous path: times ``t`` (N,) in s and joints ``q`` (N, n)."""

    t: np.ndarray = field(default_factory=lambda: np.zeros(0))
    q: np.ndarray = field(default_factory=lambda: np.zeros((0, 0)))


@dataclass(frozen=True)
class RunInfo:
    """What a saved run is, without its trajectory and log."""

    id: int
    program: str
    ok: bool
    program_version: int | None = None
    robot: str | None = None
    error: str | None = None
    saved_by: str | None = None
    saved_at: str | None = None


@dataclass(frozen=True, eq=False)  # holds arrays: compared by identity
class Run(RunInfo):
    """A saved run: its result summary, event log and sampled trajectory ``t`` (N,),
    ``q`` (N, n) (empty when none was saved)."""

    result: dict[str, Any] = field(default_factory=dict)
    log: tuple[Any, ...] = ()
    t: np.ndarray = field(default_factory=lambda: np.zeros(0))
    q: np.ndarray = field(default_factory=lambda: np.zeros((0, 0)))
    source: str | None = None


__all__ = [
    "Frame",
    "Location",
    "Path",
    "PathPoint",
    "Program",
    "Recording",
    "RecordingInfo",
    "Run",
    "RunInfo",
]

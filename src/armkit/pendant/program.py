"""Taught motion as VAL programs: a path of taught points, or a recording simplified to the
points that matter (Ramer-Douglas-Peucker in joint space), each motion at the SPEED that
reproduces its taught duration.

>>> import numpy as np
>>> t = np.linspace(0, 2, 201)
>>> q = np.column_stack([np.minimum(t, 1.0), np.zeros_like(t)])   # a ramp, then a stop
>>> simplify(t, q, tol=1e-3).tolist()
[0, 100, 200]
"""
from __future__ import annotations

import itertools
import math
from collections.abc import Sequence
from typing import Any

import numpy as np

from armkit.kinematics.ik.labels import LABELS, ordered
from armkit.model.limits import motion_limits
from armkit.units import joints_to_display
from armkit.store import Location, Path, Recording

#: VAL's configuration words, in the order a program states them


def simplify(t: np.ndarray, q: np.ndarray, *, tol: float) -> np.ndarray:
    """Indices of the samples to keep so that the joint path through them (linear in time)
    stays within ``tol`` (rad or m, every joint) of every recorded sample.

    Parameters
    ----------
    t : ndarray, shape (N,)
    q : ndarray, shape (N, n)
    tol : float

    Returns
    -------
    ndarray of int
        Sorted indices, always with the first and the last.
    """
    n = len(t)
    if n <= 2:
        return np.arange(n)
    keep = np.zeros(n, dtype=bool)
    keep[[0, n - 1]] = True
    stack = [(0, n - 1)]
    while stack:
        a, b = stack.pop()
        if b - a < 2:
            continue
        s = (t[a + 1:b] - t[a]) / (t[b] - t[a])
        line = q[a] + s[:, None] * (q[b] - q[a])
        err = np.abs(q[a + 1:b] - line).max(axis=1)
        k = int(np.argmax(err))
        if err[k] > tol:
            m = a + 1 + k
            keep[m] = True
            stack += [(a, m), (m, b)]
    return np.nonzero(keep)[0]


def segment_speed(robot: Any, q0: np.ndarray, q1: np.ndarray, duration: float) -> float:
    """The VAL ``SPEED`` (percent, 0.1 to 100) at which the controller's joint move from q0
    to q1 (a synchronised trapezoid at that share of ``qd_max`` and ``qdd_max``) takes
    ``duration`` s, or as close as the joints allow.

    >>> from armkit.models import get
    >>> r = get("puma560")
    >>> sp = segment_speed(r, np.zeros(6), np.radians([30, 0, 0, 0, 0, 0]), 3.0)
    >>> from armkit.trajectory import trapezoid
    >>> f = sp / 100
    >>> round(trapezoid(np.zeros(6), np.radians([30, 0, 0, 0, 0, 0]), vmax=r.qd_max * f,
    ...                 amax=r.qdd_max * f, sync="normalized").duration, 3)
    3.0
    """
    from armkit.trajectory import trapezoid

    if np.array_equal(q0, q1) or duration <= 0:
        return 100.0

    lim = motion_limits(robot)

    def time_at(f: float) -> float:
        return float(trapezoid(q0, q1, vmax=lim.qd_max * f, amax=lim.qdd_max * f,
                               sync="normalized").duration)

    lo, hi = 1e-3, 1.0
    if time_at(hi) >= duration:
        return 100.0
    if time_at(lo) <= duration:
        return lo * 100
    for _ in range(50):  # time_at falls as f rises
        mid = math.sqrt(lo * hi)
        if time_at(mid) > duration:
            lo = mid
        else:
            hi = mid
    return round(hi * 100, 3)


def _num(x: float) -> str:
    s = f"{x:.6f}".rstrip("0").rstrip(".")
    return "0" if s in ("-0", "") else s


def _ppoint(robot: Any, q: np.ndarray) -> str:
    vals = joints_to_display(q, robot.joint_types)
    return "#PPOINT(" + ", ".join(_num(v) for v in vals) + ")"


def _config_words(config: frozenset[str]) -> list[str]:
    return [w for w in ordered(config) if w in LABELS]


def path_program(name: str, path: Path, locations: Sequence[Location]) -> str:
    """A VAL program that visits the points of ``path`` in order, with each point's speed
    (``SPEED``), dwell (``DELAY``) and, for a transformation, the configuration it was
    taught in (``LEFTY`` ...). The locations come from the cell (``--cell``).

    >>> from armkit.store import Path, PathPoint, Location
    >>> import numpy as np
    >>> p = Path("P", (PathPoint("A"), PathPoint("#B", 25.0, 0.5)))
    >>> locs = [Location("A", "trans", np.eye(4), np.zeros(6), None, frozenset({"LEFTY"})),
    ...         Location("#B", "precision", None, None, np.zeros(2))]
    >>> print(path_program("DEMO", p, locs))
    .PROGRAM DEMO
    ; taught points of path P (armkit teach); locations from the cell
    LEFTY
    MOVE A
    SPEED 25
    MOVE #B
    DELAY 0.5
    .END
    """
    lines = [f".PROGRAM {name}",
             f"; taught points of path {path.name} (armkit teach); locations from the cell"]
    speed: float | None = 100.0
    config: frozenset[str] = frozenset()
    for pp, loc in zip(path.points, locations):
        sp = 100.0 if pp.speed is None else pp.speed
        if loc.kind == "trans" and loc.config and loc.config != config:
            lines += _config_words(loc.config)
            config = loc.config
        if sp != speed:
            lines.append(f"SPEED {_num(sp)}")
            speed = sp
        lines.append(f"MOVE {loc.name}")
        if pp.dwell:
            lines.append(f"DELAY {_num(pp.dwell)}")
    lines.append(".END")
    return "\n".join(lines) + "\n"


def recording_program(name: str, rec: Recording, robot: Any, *, tol: float) -> str:
    """A VAL program that replays a recording: the samples simplified to the points that
    keep every joint within ``tol`` (rad) of the recorded path, each reached by a joint
    move at the ``SPEED`` that gives its recorded duration (precision points in the
    program, degrees and mm)."""
    keep = simplify(rec.t, rec.q, tol=tol)
    lines = [f".PROGRAM {name}",
             (f"; recording {rec.name}: {rec.n_samples} samples over {rec.duration:.2f} s, "
              f"{len(keep)} points within {math.degrees(tol):g} deg (armkit teach)"),
             "SPEED 20", f"MOVE {_ppoint(robot, rec.q[keep[0]])}"]
    speed = 20.0
    for a, b in itertools.pairwise(keep):
        sp = segment_speed(robot, rec.q[a], rec.q[b], float(rec.t[b] - rec.t[a]))
        if sp != speed:
            lines.append(f"SPEED {_num(sp)}")
            speed = sp
        lines.append(f"MOVE {_ppoint(robot, rec.q[b])}")
    lines.append(".END")
    return "\n".join(lines) + "\n"


__all__ = ["path_program", "recording_program", "segment_speed", "simplify"]

"""Joint encoders: the count (step) of every joint of a robot and the per-joint table.

An :class:`Encoder` says how a joint is measured:

* ``over="range"`` (the default): the 2**bits increments of a k-bit control memory span
  the joint's travel (``qlim``): a step of (hi - lo) / 2**k; for a prismatic joint this is
  the notes' R_t = S / 2**k, for a revolute one their partial rotation phi / 2**k.
* ``over="turn"``: an incremental encoder disc with ``slots`` slots read with ``bits`` bits
  on a shaft geared ``gear_ratio``:1 to the joint: 2 pi / (slots z 2**k) rad per count for a
  revolute joint; a prismatic joint also needs ``lead`` (m of travel per joint-side
  turn of the shaft, e.g. a ball-screw pitch), giving lead / (slots z 2**k) m per count.

The commanded joint value is rounded to the nearest count: counts are anchored at the lower
limit for ``over="range"`` and at zero for ``over="turn"``.

>>> from armkit.models import get
>>> table = resolution_table(get("cylindrical3"), 10)
>>> table.steps.round(6).tolist()
[0.006136, 0.000977, 0.000586]
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from armkit.errors import ParameterError, ShapeError
from armkit.metrics.resolution import angular_resolution, check_bits, control_resolution

if TYPE_CHECKING:  # pragma: no cover
    from armkit.model.robot import Robot


@dataclass(frozen=True)
class Encoder:
    """How one joint is measured and commanded (see the module text).

    >>> Encoder(12, over="turn", slots=4, gear_ratio=50).over
    'turn'
    """

    bits: int
    over: str = "range"
    slots: int = 1
    gear_ratio: float = 1.0
    lead: float | None = None

    def __post_init__(self) -> None:
        check_bits(self.bits, "Encoder.bits")
        if self.over not in ("range", "turn"):
            raise ParameterError(f"Encoder.over must be 'range' or 'turn', got {self.over!r}")
        if not (isinstance(self.slots, (int, np.integer)) and self.slots >= 1):
            raise ParameterError(f"Encoder.slots: expected a whole number >= 1, got "
                                 f"{self.slots!r}")
        if not (math.isfinite(self.gear_ratio) and self.gear_ratio > 0):
            raise ParameterError(f"Encoder.gear_ratio: expected a positive number (z of a "
                                 f"z:1 reduction), got {self.gear_ratio!r}")
        if self.lead is not None and not (math.isfinite(self.lead) and self.lead > 0):
            raise ParameterError(f"Encoder.lead: expected a positive length per turn (m), "
                                 f"got {self.lead!r}")
        if self.over == "range" and (self.slots != 1 or self.gear_ratio != 1.0
                                     or self.lead is not None):
            raise ParameterError("Encoder: slots, gear_ratio and lead apply to over='turn' "
                                 "only; over='range' spreads 2**bits counts over qlim")


@dataclass(frozen=True)
class JointResolution:
    """One row of a :class:`ResolutionTable` (``step`` in rad for R joints, m for P)."""

    joint: int
    kind: str
    encoder: Encoder
    travel: float
    counts: float
    step: float


@dataclass(frozen=True)
class ResolutionTable:
    """Per-joint control resolution of a robot.

    Attributes
    ----------
    robot : str
    rows : tuple of JointResolution
    steps : ndarray, shape (n,)
        One count of every joint (rad or m).
    """

    robot: str
    rows: tuple[JointResolution, ...]
    steps: np.ndarray

    def format(self, *, deg: bool = False, mm: bool = False) -> str:
        """The table as text (angles in degrees with ``deg``, lengths in mm with ``mm``).

        >>> from armkit.models import get
        >>> print(resolution_table(get("cartesian3"), 8).format(mm=True))
        joint  type  encoder                    travel       counts  step
            1  P     8 bits/range                 1000 mm          256  3.90625 mm
            2  P     8 bits/range                 1000 mm          256  3.90625 mm
            3  P     8 bits/range                 1000 mm          256  3.90625 mm
        """
        lines = ["joint  type  encoder                    travel       counts  step"]
        for r in self.rows:
            if r.kind == "R":
                f, u = (180.0 / math.pi, "deg") if deg else (1.0, "rad")
            else:
                f, u = (1e3, "mm") if mm else (1.0, "m")
            e = r.encoder
            enc = f"{e.bits} bits/{e.over}"
            if e.over == "turn":
                enc += f" n={e.slots} z={e.gear_ratio:g}"
            lines.append(f"{r.joint:5d}  {r.kind:<4}  {enc:<25}  {r.travel * f:6.4g} {u:<3}  "
                         f"{r.counts:10.6g}  {r.step * f:.6g} {u}")
        return "\n".join(lines)

    def __str__(self) -> str:
        return self.format()


def encoders_for(robot: "Robot", bits: object) -> tuple[Encoder, ...]:
    """One :class:`Encoder` per joint from ``bits``: an int (the same k-bit range encoder on
    every joint), a sequence of n ints, an Encoder, or a sequence of n Encoders.

    >>> from armkit.models import get
    >>> [e.bits for e in encoders_for(get("scara"), [12, 12, 10, 8])]
    [12, 12, 10, 8]
    """
    n = robot.n
    if isinstance(bits, Encoder):
        encs: list[Any] = [bits] * n
    elif isinstance(bits, (list, tuple)) and bits and all(isinstance(b, Encoder) for b in bits):
        encs = list(bits)
    else:
        k = check_bits(bits)
        if k.ndim == 0:
            encs = [Encoder(int(k))] * n
        elif k.ndim == 1:
            encs = [Encoder(int(v)) for v in k]
        else:
            raise ShapeError(f"bits: expected one number or {n} numbers, got shape {k.shape}")
    if len(encs) != n:
        raise ShapeError(f"bits: {robot.name} has {n} joints; expected 1 or {n} encoders, got "
                         f"{len(encs)}")
    return tuple(encs)


def _travel(robot: "Robot", i: int) -> float:
    lo, hi = robot.qlim[i]
    if not (math.isfinite(lo) and math.isfinite(hi)):
        raise ParameterError(f"{robot.name} joint {i + 1}: an encoder over the range needs "
                             f"finite joint limits, got ({lo}, {hi})")
    return float(hi - lo)


def resolution_table(robot: "Robot", bits: object) -> ResolutionTable:
    """The control resolution (one count) of every joint of ``robot``.

    Parameters
    ----------
    robot : Robot
    bits : int, sequence of int, Encoder or sequence of Encoder
        See :func:`encoders_for`.

    >>> from armkit.models import get
    >>> t = resolution_table(get("puma560"), Encoder(10, over="turn", gear_ratio=62.6111))
    >>> round(math.degrees(t.steps[0]) * 3600, 3)     # arc-seconds per count on joint 1
    20.214
    """
    rows = []
    for i, (lk, e) in enumerate(zip(robot.links, encoders_for(robot, bits))):
        travel = _travel(robot, i)
        if e.over == "range":
            step = float(angular_resolution(e.bits, range=travel)) if lk.revolute and \
                travel > 0 else float(control_resolution(travel, e.bits))
        elif lk.revolute:
            step = float(angular_resolution(e.bits, slots=e.slots, gear_ratio=e.gear_ratio))
        else:
            if e.lead is None:
                raise ParameterError(f"{robot.name} joint {i + 1} is prismatic: an "
                                     f"over='turn' encoder needs lead (m per turn)")
            step = e.lead / (e.slots * e.gear_ratio * 2.0 ** e.bits)
        counts = travel / step if step > 0 else 0.0
        rows.append(JointResolution(i + 1, lk.joint, e, travel, counts, step))
    steps = np.array([r.step for r in rows])
    steps.setflags(write=False)
    return ResolutionTable(robot.name, tuple(rows), steps)


def quantise(robot: "Robot", q: object, bits: object) -> np.ndarray:
    """Round joint values to the nearest count of each joint's encoder, within the limits.

    Parameters
    ----------
    q : array_like, shape (n,) or (N, n)
    bits : see :func:`encoders_for`

    Returns
    -------
    ndarray, same shape as q

    >>> from armkit.models import get
    >>> quantise(get("cartesian3"), [0.1, 0.5, 0.9], 2).tolist()
    [0.0, 0.5, 1.0]
    """
    qa = robot._check_q(q)
    table = resolution_table(robot, bits)
    steps = table.steps
    anchor = np.array([robot.qlim[i, 0] if r.encoder.over == "range" else 0.0
                       for i, r in enumerate(table.rows)])
    safe = np.where(steps > 0, steps, 1.0)
    out = anchor + np.round((qa - anchor) / safe) * safe
    out = np.where(steps > 0, out, qa)
    # a count beyond a limit is not commanded: step back inside
    lo, hi = robot.qlim[:, 0], robot.qlim[:, 1]
    out = np.where(out > hi + 1e-12, out - safe, out)
    out = np.where(out < lo - 1e-12, out + safe, out)
    return np.clip(out, lo, hi)


def count_values(robot: "Robot", bits: object, joint: int, *,
                 limit: int = 1_000_000) -> np.ndarray:
    """Every addressable value of joint ``joint`` (1-based) within its limits, ascending.

    >>> from armkit.models import get
    >>> count_values(get("cartesian3"), 2, 1).tolist()
    [0.0, 0.25, 0.5, 0.75, 1.0]
    """
    if not (isinstance(joint, (int, np.integer)) and 1 <= joint <= robot.n):
        raise ParameterError(f"joint: expected an index from 1 to {robot.n}, got {joint!r}")
    i = int(joint) - 1
    row = resolution_table(robot, bits).rows[i]
    lo, hi = robot.qlim[i]
    if row.step == 0:
        return np.array([lo])
    anchor = lo if row.encoder.over == "range" else 0.0
    k0 = math.ceil((lo - anchor) / row.step - 1e-9)
    k1 = math.floor((hi - anchor) / row.step + 1e-9)
    if k1 - k0 + 1 > limit:
        raise ParameterError(f"joint {joint} has {k1 - k0 + 1} counts, more than {limit}; use "
                             f"fewer bits")
    return np.clip(anchor + np.arange(k0, k1 + 1) * row.step, lo, hi)


def steps_of(robot: "Robot", bits: object) -> np.ndarray:
    """One count of every joint, shape (n,) (rad or m); shorthand for the table's steps.

    >>> from armkit.models import get
    >>> steps_of(get("planar2"), [8, 8]).round(6).tolist()
    [0.024544, 0.023180]
    """
    return resolution_table(robot, bits).steps


def as_joint_vector(robot: "Robot", x: object, what: str) -> np.ndarray:
    """One number for every joint, or n numbers: shape (n,), finite and non-negative."""
    try:
        a = np.asarray(x, dtype=np.float64)
    except (TypeError, ValueError):
        raise ParameterError(f"{what}: expected a number or {robot.n} numbers, got {x!r}") \
            from None
    if a.ndim == 0:
        a = np.full(robot.n, float(a))
    if a.shape != (robot.n,):
        raise ShapeError(f"{what}: expected a number or {robot.n} numbers for {robot.name}, "
                         f"got shape {a.shape}")
    if not np.isfinite(a).all() or np.any(a < 0):
        raise ParameterError(f"{what}: expected finite non-negative values, got {a.tolist()}")
    return a


__all__ = ["Encoder", "JointResolution", "ResolutionTable", "encoders_for",
           "resolution_table", "quantise", "count_values", "steps_of", "as_joint_vector"]

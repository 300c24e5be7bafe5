"""One row of a Denavit-Hartenberg table, with its joint and inertial data (SI units).

>>> row = Link.from_mapping({"joint": "R", "a": 0.5, "alpha": 0.0, "d": 0.0, "theta": 0.0}, 1)
>>> row.joint, row.a, row.G
('R', 0.5, 1.0)
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Mapping

import numpy as np

from armkit.errors import DHTableError

_KNOWN = {"joint", "a", "alpha", "d", "theta", "offset", "qlim", "qd_max", "qdd_max", "mass",
          "com", "inertia", "Jm", "G", "B", "Tc", "radius", "name"}


def _num(row: Mapping[str, Any], key: str, i: int, default: float | None = None) -> float:
    if key not in row or row[key] is None:
        if default is None:
            raise DHTableError(f"DH row {i}: missing field '{key}' (a row needs joint, a, "
                               f"alpha, d, theta)")
        return default
    try:
        v = float(row[key])
    except (TypeError, ValueError):
        raise DHTableError(f"DH row {i}: '{key}' must be a number, got {row[key]!r}") from None
    if not math.isfinite(v):
        raise DHTableError(f"DH row {i}: '{key}' must be finite, got {v}")
    return v


def _vec(row: Mapping[str, Any], key: str, i: int, shape: tuple[int, ...]) -> np.ndarray | None:
    if key not in row or row[key] is None:
        return None
    try:
        v = np.array(row[key], dtype=np.float64)
    except (TypeError, ValueError):
        raise DHTableError(f"DH row {i}: '{key}' must be numbers of shape {shape}, "
                           f"got {row[key]!r}") from None
    if v.shape != shape:
        raise DHTableError(f"DH row {i}: '{key}' must have shape {shape}, got shape {v.shape}")
    if not np.isfinite(v).all():
        raise DHTableError(f"DH row {i}: '{key}' must be finite, got {v.tolist()}")
    return v


@dataclass(frozen=True)
class Link:
    """A DH row. For ``joint == "R"`` the joint variable replaces ``theta``; for ``"P"`` it
    replaces ``d``. ``offset`` is added to the joint variable. SI units, radians.

    Inertial fields default to zero (and ``G`` to 1); ``inertia`` is about the centre of
    mass, in the link frame; ``com`` is in the link frame; ``Tc`` is the Coulomb friction
    (positive-velocity value, negative-velocity value), motor side; ``radius`` is the
    capsule radius used for collision checks.
    """

    joint: str
    a: float
    alpha: float
    d: float
    theta: float
    offset: float = 0.0
    qlim: tuple[float, float] = (-math.pi, math.pi)
    qd_max: float = math.inf
    qdd_max: float = math.inf
    mass: float = 0.0
    com: tuple[float, float, float] = (0.0, 0.0, 0.0)
    inertia: tuple[tuple[float, ...], ...] = ((0.0,) * 3,) * 3
    Jm: float = 0.0
    G: float = 1.0
    B: float = 0.0
    Tc: tuple[float, float] = (0.0, 0.0)
    radius: float = 0.0
    name: str = ""

    @property
    def revolute(self) -> bool:
        """True for a revolute joint."""
        return self.joint == "R"

    @classmethod
    def from_mapping(cls, row: Mapping[str, Any], i: int) -> "Link":
        """Validate one row (a mapping) of a DH table; ``i`` is its 1-based index for messages.

        >>> Link.from_mapping({"joint": "X", "a": 0, "alpha": 0, "d": 0, "theta": 0}, 2)
        Traceback (most recent call last):
        ...
        armkit.errors.DHTableError: DH row 2: unknown joint type 'X' (expected 'R' or 'P')
        """
        if not isinstance(row, Mapping):
            raise DHTableError(f"DH row {i}: expected a mapping with joint, a, alpha, d, theta; "
                               f"got {type(row).__name__}")
        unknown = set(row) - _KNOWN
        if unknown:
            raise DHTableError(f"DH row {i}: unknown field(s) {sorted(unknown)}; known fields "
                               f"are {sorted(_KNOWN)}")
        if "joint" not in row:
            raise DHTableError(f"DH row {i}: missing field 'joint' ('R' or 'P')")
        joint = str(row["joint"]).upper()
        if joint not in ("R", "P"):
            raise DHTableError(f"DH row {i}: unknown joint type {row['joint']!r} "
                               f"(expected 'R' or 'P')")
        a = _num(row, "a", i)
        alpha = _num(row, "alpha", i)
        # the joint variable's own field may be omitted
        d = _num(row, "d", i, 0.0 if joint == "P" else None)
        theta = _num(row, "theta", i, 0.0 if joint == "R" else None)
        qlim_v = _vec(row, "qlim", i, (2,))
        if qlim_v is None:
            qlim = (-math.pi, math.pi) if joint == "R" else (0.0, 1.0)
        else:
            qlim = (float(qlim_v[0]), float(qlim_v[1]))
            if qlim[0] > qlim[1]:
                raise DHTableError(f"DH row {i}: qlim must be (lo, hi) with lo <= hi, "
                                   f"got {list(qlim)}")
        com = _vec(row, "com", i, (3,))
        inertia = _vec(row, "inertia", i, (3, 3))
        if inertia is not None and not np.allclose(inertia, inertia.T, atol=1e-12):
            raise DHTableError(f"DH row {i}: inertia must be symmetric, got {inertia.tolist()}")
        tc = _vec(row, "Tc", i, (2,))
        vals = {k: _num(row, k, i, dflt) for k, dflt in
                (("offset", 0.0), ("qd_max", math.inf), ("qdd_max", math.inf), ("mass", 0.0),
                 ("Jm", 0.0), ("G", 1.0), ("B", 0.0), ("radius", 0.0))}
        for k in ("qd_max", "qdd_max", "mass", "Jm", "radius"):
            if vals[k] < 0 or (k in ("qd_max", "qdd_max") and vals[k] == 0):
                raise DHTableError(f"DH row {i}: '{k}' must be positive, got {vals[k]}")
        if vals["G"] == 0:
            raise DHTableError(f"DH row {i}: gear ratio 'G' must be non-zero, got 0")
        return cls(joint=joint, a=a, alpha=alpha, d=d, theta=theta, qlim=qlim,
                   com=tuple(com.tolist()) if com is not None else (0.0, 0.0, 0.0),
                   inertia=tuple(map(tuple, inertia.tolist())) if inertia is not None
                   else ((0.0,) * 3,) * 3,
                   Tc=(float(tc[0]), float(tc[1])) if tc is not None else (0.0, 0.0),
                   name=str(row.get("name", "")), offset=vals["offset"],
                   qd_max=vals["qd_max"], qdd_max=vals["qdd_max"], mass=vals["mass"],
                   Jm=vals["Jm"], G=vals["G"], B=vals["B"], radius=vals["radius"])

    def to_mapping(self) -> dict[str, Any]:
        """The row as a plain mapping (SI units, radians), the inverse of :meth:`from_mapping`.

        >>> Link("R", 1.0, 0.0, 0.0, 0.0).to_mapping()["a"]
        1.0
        """
        out: dict[str, Any] = {"joint": self.joint, "a": self.a, "alpha": self.alpha,
                               "d": self.d, "theta": self.theta}
        if self.name:
            out["name"] = self.name
        if self.offset:
            out["offset"] = self.offset
        out["qlim"] = list(self.qlim)
        for k in ("qd_max", "qdd_max"):
            if math.isfinite(getattr(self, k)):
                out[k] = getattr(self, k)
        if self.mass:
            out["mass"] = self.mass
        if any(self.com):
            out["com"] = list(self.com)
        if any(any(r) for r in self.inertia):
            out["inertia"] = [list(r) for r in self.inertia]
        for k in ("Jm", "B", "radius"):
            if getattr(self, k):
                out[k] = getattr(self, k)
        if self.G != 1.0:
            out["G"] = self.G
        if any(self.Tc):
            out["Tc"] = list(self.Tc)
        return out

"""VAL location values and the functions that build them.

Three kinds of value (SI inside):

* a **transformation**: an ndarray (4, 4), metres; written ``TRANS(x, y, z, o, a, t)`` with
  x, y, z in mm and o, a, t in degrees, ``T = transl(x, y, z) . Rz(o) . Ry(a) . Rz(t)``
  (:func:`armkit.spatial.zyz2tr`; V+'s yaw/pitch/roll, the notes' wa, wb, wt);
* a **precision point** (:class:`PrecisionPoint`): joint values (rad or m);
* a **path** (:class:`Path`): locations visited in order.

Compound ``a:b`` is ``T_a . T_b`` (b expressed in a's frame). ``SHIFT(a BY dx, dy, dz)``
adds world offsets to a's position and keeps its orientation.

>>> import numpy as np
>>> T = trans(500, 0, 300, 0, 180, 0)
>>> T[:3, 3].tolist(), float(T[2, 2])
([0.5, 0.0, 0.3], -1.0)
>>> decompose(shift(T, 10, 0, -20)).round(6).tolist()
[510.0, 0.0, 280.0, 0.0, 180.0, 0.0]
"""
from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from armkit.errors import ValError
from armkit.spatial import angvec2r, r2zyz, trinv, zyz2tr
from armkit.units import DEG, MM, joint_factors, joints_to_display

__all__ = [
    "Path",
    "PrecisionPoint",
    "Value",
    "align",
    "approach",
    "compose",
    "decompose",
    "depart",
    "describe",
    "frame",
    "inverse",
    "is_transform_value",
    "joint_scale",
    "joints_user",
    "null",
    "ppoint",
    "shift",
    "trans",
]


@dataclass(frozen=True)
class PrecisionPoint:
    """Joint values of a precision point (``#name``): rad for revolute, m for prismatic.

    >>> PrecisionPoint(np.array([0.0, 1.0])).q.tolist()
    [0.0, 1.0]
    """

    q: np.ndarray

    def __eq__(self, other: object) -> bool:
        return isinstance(other, PrecisionPoint) and np.array_equal(self.q, other.q)

    def __hash__(self) -> int:
        return hash(self.q.tobytes())


@dataclass(frozen=True)
class Path:
    """An ordered tuple of locations (transformations or precision points).

    >>> len(Path((null(), null())))
    2
    """

    points: tuple[Value, ...]

    def __len__(self) -> int:
        return len(self.points)


Value = np.ndarray | PrecisionPoint | Path


def is_transform_value(v: object) -> bool:
    """True for a (4, 4) transformation value.

    >>> is_transform_value(null()), is_transform_value(PrecisionPoint(np.zeros(2)))
    (True, False)
    """
    return isinstance(v, np.ndarray) and v.shape == (4, 4)


def trans(x: float = 0.0, y: float = 0.0, z: float = 0.0, o: float = 0.0, a: float = 0.0,
          t: float = 0.0) -> np.ndarray:
    """``TRANS(x, y, z, o, a, t)``: mm and degrees -> (4, 4) in metres.

    >>> trans(100, 200, 300)[:3, 3].tolist()
    [0.1, 0.2, 0.3]
    """
    return zyz2tr(np.array([o, a, t], dtype=float) * DEG,
                  np.array([x, y, z], dtype=float) * MM)


def decompose(T: np.ndarray) -> np.ndarray:
    """(x, y, z, o, a, t) in mm and degrees of a transformation (inverse of :func:`trans`).

    >>> decompose(trans(1, 2, 3, 10, 20, 30)).round(9).tolist()
    [1.0, 2.0, 3.0, 10.0, 20.0, 30.0]
    """
    out = np.empty(6)
    out[:3] = T[:3, 3] / MM
    out[3:] = r2zyz(T[:3, :3]) / DEG
    return out


def shift(T: np.ndarray, dx: float, dy: float, dz: float) -> np.ndarray:
    """``SHIFT(T BY dx, dy, dz)``: T with its position moved by world offsets (mm).

    >>> shift(null(), 60, 80, 0)[:3, 3].tolist()
    [0.06, 0.08, 0.0]
    """
    out = np.array(T, dtype=float, copy=True)
    out[:3, 3] += np.array([dx, dy, dz], dtype=float) * MM
    return out


def frame(p1: np.ndarray, p2: np.ndarray, p3: np.ndarray) -> np.ndarray:
    """``FRAME(p1, p2, p3)``: origin at p1's position, x axis towards p2, p3 in the x-y
    plane on the +y side.

    Raises
    ------
    ValError
        When the three positions are (nearly) on one line.

    >>> F = frame(trans(100, 0, 0), trans(200, 0, 0), trans(100, 50, 0))
    >>> F[:3, 3].tolist(), F[:3, 0].tolist(), F[:3, 1].tolist()
    ([0.1, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0])
    """
    o, a, b = p1[:3, 3], p2[:3, 3], p3[:3, 3]
    x = a - o
    nx = np.linalg.norm(x)
    if nx < 1e-9:
        raise ValError("FRAME: the first two points coincide, so there is no x axis")
    x = x / nx
    z = np.cross(x, b - o)
    nz = np.linalg.norm(z)
    if nz < 1e-9:
        raise ValError("FRAME: the three points lie on one line, so they define no plane")
    z = z / nz
    out = np.eye(4)
    out[:3, 0], out[:3, 1], out[:3, 2], out[:3, 3] = x, np.cross(z, x), z, o
    return out


def inverse(T: np.ndarray) -> np.ndarray:
    """``INVERSE(T)`` (:func:`armkit.spatial.trinv`).

    >>> np.allclose(inverse(trans(1, 2, 3, 40, 50, 60)) @ trans(1, 2, 3, 40, 50, 60), np.eye(4))
    True
    """
    return trinv(T)


def compose(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """``a:b`` = ``a . b``.

    >>> compose(trans(100, 0, 0, 90, 0, 0), trans(10, 0, 0))[:3, 3].round(9).tolist()
    [0.1, 0.01, 0.0]
    """
    return a @ b


def null() -> np.ndarray:
    """``NULL``: the identity transformation.

    >>> null().tolist() == np.eye(4).tolist()
    True
    """
    return np.eye(4)


def approach(T: np.ndarray, d_mm: float) -> np.ndarray:
    """The pose ``d_mm`` back along T's tool z axis (``APPRO T, d``).

    >>> approach(trans(500, 0, 300, 0, 180, 0), 50)[:3, 3].round(9).tolist()
    [0.5, 0.0, 0.35]
    """
    out = np.array(T, dtype=float, copy=True)
    out[:3, 3] -= T[:3, 2] * (d_mm * MM)
    return out


def depart(T: np.ndarray, d_mm: float) -> np.ndarray:
    """``DEPART d`` from pose T: the same as :func:`approach` of T.

    >>> depart(trans(0, 0, 300, 0, 180, 0), 20)[:3, 3].round(9).tolist()
    [0.0, 0.0, 0.32]
    """
    return approach(T, d_mm)


def align(T: np.ndarray) -> np.ndarray:
    """``ALIGN``: T rotated (about its own position) so that its tool z axis lies along the
    nearest world axis (+-x, +-y, +-z), by the smallest rotation.

    >>> R = align(trans(0, 0, 0, 0, 170, 0))
    >>> R[:3, 2].round(9).tolist()
    [0.0, 0.0, -1.0]
    """
    z = T[:3, 2]
    k = int(np.argmax(np.abs(z)))
    target = np.zeros(3)
    target[k] = math.copysign(1.0, z[k])
    axis = np.cross(z, target)
    s, c = np.linalg.norm(axis), float(np.dot(z, target))
    out = np.array(T, dtype=float, copy=True)
    if s > 1e-12:
        out[:3, :3] = angvec2r(math.atan2(s, c), axis / s) @ T[:3, :3]
    return out


def joint_scale(joint_types: str) -> np.ndarray:
    """Factor from user joint units (deg for R, mm for P) to SI, per joint.

    >>> joint_scale("RP").round(6).tolist()
    [0.017453, 0.001]
    """
    return np.array(joint_factors(joint_types))


def ppoint(values: Sequence[float], joint_types: str) -> PrecisionPoint:
    """A precision point from joint values in degrees / mm.

    >>> ppoint([90, 0], "RR").q.round(6).tolist()
    [1.570796, 0.0]
    """
    v = np.asarray(values, dtype=float)
    if v.shape != (len(joint_types),):
        raise ValError(f"a precision point of this robot needs {len(joint_types)} joint "
                       f"values, got {v.size}")
    return PrecisionPoint(v * joint_scale(joint_types))


def joints_user(q: np.ndarray, joint_types: str) -> np.ndarray:
    """Joint values in degrees / mm."""
    return joints_to_display(q, joint_types)


def describe(v: Value, joint_types: str) -> str:
    """One-line text of a location, as LISTL and WHERE print it (mm, degrees).

    >>> describe(trans(500, 0, 300, 0, 180, 0), "RRRRRR")
    'X 500.00  Y 0.00  Z 300.00  O 0.00  A 180.00  T 0.00'
    >>> describe(ppoint([10, 20], "RR"), "RR")
    '#  J1 10.00  J2 20.00'

    Angles are printed in (-180, 180]: -180.00 (a half turn reached from below by
    round-off) is printed 180.00, so the text does not depend on the last bit.

    >>> describe(trans(500, 0, 300, -180, 180, 0), "RRRRRR")
    'X 500.00  Y 0.00  Z 300.00  O 180.00  A 180.00  T 0.00'
    """
    if isinstance(v, PrecisionPoint):
        js = joints_user(v.q, joint_types)
        return "#  " + "  ".join(f"J{i + 1} {x:.2f}" for i, x in enumerate(js))
    if isinstance(v, Path):
        return f"PATH of {len(v)} points"
    d = decompose(v) + 0.0
    out = []
    for k, x in zip("XYZOAT", d):
        s = f"{x:.2f}"
        s = "0.00" if s == "-0.00" else "180.00" if (s == "-180.00" and k in "OAT") else s
        out.append(f"{k} {s}")
    return "  ".join(out)

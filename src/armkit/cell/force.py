"""The cell's ``force:`` section: the contact model of simulated force sensing (SI).

Surfaces are axis-aligned boxes the tool can press on (``center`` of the top face), holes are
vertical round holes in their top faces; the stiffnesses are the tool tip's and the pinch's
springs. The controller's force model (:mod:`armkit.controller.force`) reads them; the section
is documented in ``docs/cell.md`` and the model in ``docs/aml.md``.

>>> from armkit.cell import load_cell
>>> spec = load_cell({"force": {"surfaces": [{"at": [500, 0, 300], "size": [200, 200, 100]}]}}).force
>>> spec.surfaces[0].center.tolist(), spec.tip_stiffness
([0.5, 0.0, 0.3], 10000.0)
"""
from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

if TYPE_CHECKING:  # pragma: no cover
    from armkit.cell.reader import Reader

__all__ = [
    "DEFAULT_PINCH_STIFFNESS",
    "DEFAULT_TIP_STIFFNESS",
    "ForceSpec",
    "Hole",
    "Surface",
    "parse_force",
]

DEFAULT_TIP_STIFFNESS = 1.0e4     # N/m (10 N/mm)
DEFAULT_PINCH_STIFFNESS = 5.0e3   # N/m (5 N/mm)


@dataclass(frozen=True)
class Surface:
    """A box the tool can press on: ``center`` of its top face (m), ``size`` (m)."""

    name: str
    center: np.ndarray
    size: np.ndarray


@dataclass(frozen=True)
class Hole:
    """A vertical round hole: ``center`` of its mouth (m), ``radius``, ``depth`` (m)."""

    name: str
    center: np.ndarray
    radius: float
    depth: float


@dataclass(frozen=True)
class ForceSpec:
    """The cell's contact model (SI: N/m, m).

    >>> ForceSpec().tip_stiffness, ForceSpec().surfaces
    (10000.0, ())
    """

    tip_stiffness: float = DEFAULT_TIP_STIFFNESS
    pinch_stiffness: float = DEFAULT_PINCH_STIFFNESS
    surfaces: tuple[Surface, ...] = ()
    holes: tuple[Hole, ...] = ()

    def to_dict(self, length: float) -> dict[str, Any]:
        """The ``force:`` section in the cell's length unit (``length`` m per unit).

        >>> ForceSpec().to_dict(1e-3)["tip_stiffness"]
        10.0
        """
        L = 1.0 / length

        def xyz(v: np.ndarray) -> list[float]:
            return [round(float(x) * L, 9) + 0.0 for x in v]

        return {
            "tip_stiffness": self.tip_stiffness / L,
            "pinch_stiffness": self.pinch_stiffness / L,
            "surfaces": [{"name": s.name, "at": xyz(s.center), "size": xyz(s.size)}
                         for s in self.surfaces],
            "holes": [{"name": h.name, "at": xyz(h.center), "diameter": 2 * h.radius * L,
                       "depth": h.depth * L} for h in self.holes],
        }


def parse_force(r: Reader, raw: Any, locations: Mapping[str, Any]) -> ForceSpec:
    """Read a cell's ``force:`` section with the cell reader ``r`` (its ``number``,
    ``numbers``, ``fail`` and length unit ``L``); ``locations`` name hole positions.

    >>> from armkit.cell import load_cell
    >>> spec = load_cell({"force": {"holes": [{"at": [500, 0, 100], "diameter": 22,
    ...                                        "depth": 40}]}}).force
    >>> spec.holes[0].radius, spec.holes[0].depth
    (0.011, 0.04)
    """
    if not isinstance(raw, Mapping):
        r.fail("force", f"expected a mapping {{tip_stiffness, pinch_stiffness, surfaces, "
                        f"holes}}, got {raw!r}")
    r.keys("force", raw, ("tip_stiffness", "pinch_stiffness", "surfaces", "holes"))
    k_tip = r.number("force.tip_stiffness", raw.get("tip_stiffness", DEFAULT_TIP_STIFFNESS
                                                    * r.L), positive=True) / r.L
    k_pinch = r.number("force.pinch_stiffness", raw.get(
        "pinch_stiffness", DEFAULT_PINCH_STIFFNESS * r.L), positive=True) / r.L

    def point(key: str, v: Any) -> np.ndarray:
        if isinstance(v, str):
            loc = locations.get(v.upper())
            if loc is None or loc.kind != "pose":
                r.fail(key, f"expected [x, y, z] or a transformation location of the cell, "
                            f"got {v!r}")
            assert loc is not None                # r.fail raised otherwise
            return np.array(loc.value[:3, 3], dtype=float)
        vals = r.numbers(key, v)
        if vals.size not in (3, 6):
            r.fail(key, f"expected [x, y, z], got {vals.size} numbers")
        return vals[:3] * r.L

    surfaces = []
    for i, s in enumerate(_items(r, "force.surfaces", raw.get("surfaces"))):
        key = f"force.surfaces[{i}]"
        if "at" not in s or "size" not in s:
            r.fail(key, f"expected {{name, at: [x, y, z] (top-face centre), size: [sx, sy, "
                        f"sz]}}, got {dict(s)!r}")
        r.keys(key, s, ("name", "at", "size"))
        size = r.numbers(f"{key}.size", s["size"], 3) * r.L
        if np.any(size <= 0):
            r.fail(f"{key}.size", "expected three sizes > 0")
        surfaces.append(Surface(str(s.get("name", f"surface-{i + 1}")),
                                point(f"{key}.at", s["at"]), size))
    holes = []
    for i, h in enumerate(_items(r, "force.holes", raw.get("holes"))):
        key = f"force.holes[{i}]"
        if "at" not in h or "diameter" not in h:
            r.fail(key, f"expected {{name, at: [x, y, z] or LOCATION (mouth centre), "
                        f"diameter, depth}}, got {dict(h)!r}")
        r.keys(key, h, ("name", "at", "diameter", "depth"))
        d = r.number(f"{key}.diameter", h["diameter"], positive=True) * r.L
        depth = r.number(f"{key}.depth", h.get("depth", 1e9), positive=True) * r.L
        holes.append(Hole(str(h.get("name", f"hole-{i + 1}")), point(f"{key}.at", h["at"]),
                          d / 2.0, depth))
    return ForceSpec(k_tip, k_pinch, tuple(surfaces), tuple(holes))


def _items(r: Reader, key: str, v: Any) -> list[Mapping[str, Any]]:
    if v is None:
        return []
    if not isinstance(v, (list, tuple)) or not all(isinstance(x, Mapping) for x in v):
        r.fail(key, f"expected a list of mappings, got {v!r}")
    return list(v)

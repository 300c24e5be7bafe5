"""The cell file's units (the YAML description's ``units``) to and from SI.

A cell keeps its numbers in its own units (default mm and degrees, as VAL writes them) so
that a YAML file imported and exported again is unchanged to the last digit. The Python
API is SI.

>>> u = {"length": "mm", "angle": "deg"}
>>> trans_to_si([1000, 0, 0, 90, 0, 0], u).round(6).tolist()
[1.0, 0.0, 0.0, 1.570796, 0.0, 0.0]
>>> joints_from_si([0.5, 0.25], [True, False], u)
[28.64788975654116, 250.0]
"""
from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from armkit.errors import CellError
from armkit.units import ANGLE, LENGTH, joint_factors

DEFAULT_UNITS = {"length": "mm", "angle": "deg"}


def check_units(units: Any, source: str = "cell") -> dict[str, str]:
    """Validate a ``units`` mapping and return it as a plain dict."""
    if units is None:
        return dict(DEFAULT_UNITS)
    if (not isinstance(units, Mapping) or units.get("length") not in LENGTH
            or units.get("angle") not in ANGLE):
        raise CellError(f"{source}: units must be {{length: m|mm|cm|in, angle: rad|deg}}, got "
                        f"{units!r}")
    return {"length": str(units["length"]), "angle": str(units["angle"])}


def _scale(values: Any, scales: Sequence[float], inverse: bool) -> list[float]:
    if inverse:
        return [float(v) / s if s != 1.0 else float(v) for v, s in zip(values, scales)]
    return [float(v) * s if s != 1.0 else float(v) for v, s in zip(values, scales)]


def _trans_scales(units: Mapping[str, str]) -> list[float]:
    L, A = LENGTH[units["length"]], ANGLE[units["angle"]]
    return [L, L, L, A, A, A]


def _joint_scales(revolute: Sequence[bool], units: Mapping[str, str]) -> list[float]:
    return joint_factors(revolute, angle=units["angle"], length=units["length"])


def pad6(values: Any) -> list[float]:
    """``[x, y, z]`` (the description's short form: no rotation) -> ``[x, y, z, 0, 0, 0]``."""
    v = list(values)
    return v + [0.0, 0.0, 0.0] if len(v) == 3 else v


def trans_to_si(values: Any, units: Mapping[str, str]) -> np.ndarray:
    """``[x, y, z, o, a, t]`` (or ``[x, y, z]``) in the cell's units -> (6,) in m and rad."""
    return np.array(_scale(pad6(values), _trans_scales(units), False))


def trans_from_si(values: Any, units: Mapping[str, str]) -> list[float]:
    """(6,) in m and rad -> ``[x, y, z, o, a, t]`` in the cell's units."""
    return _scale(values, _trans_scales(units), True)


def joints_to_si(values: Any, revolute: Sequence[bool],
                 units: Mapping[str, str]) -> np.ndarray:
    """Joint values in the cell's units (angle for revolute, length for prismatic) -> SI."""
    return np.array(_scale(values, _joint_scales(revolute, units), False))


def joints_from_si(values: Any, revolute: Sequence[bool],
                   units: Mapping[str, str]) -> list[float]:
    """SI joint values -> the cell's units."""
    return _scale(values, _joint_scales(revolute, units), True)


__all__ = [
    "ANGLE",
    "DEFAULT_UNITS",
    "LENGTH",
    "check_units",
    "joints_from_si",
    "joints_to_si",
    "pad6",
    "trans_from_si",
    "trans_to_si",
]

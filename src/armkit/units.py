"""The unit names armkit reads at its edges, and their factors to SI (metres, radians).

Inside armkit everything is SI. Files (robot files, work cells) and the VAL language write
millimetres and degrees; this module is the one table of what those names mean. Each reader
checks the names it accepts against these tables and raises its own error (a robot file a
:class:`~armkit.errors.RobotFileError`, a cell a :class:`~armkit.errors.CellError`).

>>> from armkit.units import ANGLE, DEG, LENGTH, MM
>>> LENGTH["mm"], LENGTH["in"], ANGLE["deg"] == DEG, MM
(0.001, 0.0254, True, 0.001)
>>> 90 * DEG
1.5707963267948966

Joint vectors mix kinds: a revolute joint's value is an angle, a prismatic joint's a length.
:func:`joints_to_display` and :func:`joints_from_display` are the one conversion between SI
joint values and display units by joint type ("R" or "P"), used by the CLI, the plots, the
languages, the pendant and the files:

>>> joints_to_display([math.pi / 2, 0.25], "RP").tolist()
[90.0, 250.0]
>>> joints_from_display([90.0, 250.0], "RP", length="m").round(6).tolist()
[1.570796, 250.0]
"""
from __future__ import annotations

import math
from collections.abc import Iterable, Mapping
from types import MappingProxyType

import numpy as np

__all__ = ["ANGLE", "DEG", "LENGTH", "MM", "joint_factors", "joints_from_display",
           "joints_to_display"]

#: one millimetre in metres
MM = 1e-3
#: one degree in radians
DEG = math.pi / 180.0

#: length unit name -> metres per unit
LENGTH: Mapping[str, float] = MappingProxyType({"m": 1.0, "mm": MM, "cm": 1e-2, "in": 0.0254})
#: angle unit name -> radians per unit
ANGLE: Mapping[str, float] = MappingProxyType({"rad": 1.0, "deg": DEG})


def joint_factors(joint_types: str | Iterable[object], *, angle: str = "deg",
                  length: str = "mm") -> list[float]:
    """SI per display unit of each joint: the ``angle`` factor for a revolute joint, the
    ``length`` factor for a prismatic one.

    Parameters
    ----------
    joint_types : str or iterable
        ``"RRP"`` (a robot's ``joint_types``), or one flag per joint, true for revolute.
    angle, length : str
        Unit names of :data:`ANGLE` and :data:`LENGTH` (default degrees and millimetres).

    >>> joint_factors("RP", angle="rad")
    [1.0, 0.001]
    >>> joint_factors([True, False], length="m")[1]
    1.0
    """
    try:
        a, ln = ANGLE[angle], LENGTH[length]
    except KeyError as exc:
        from armkit.errors import UnknownNameError

        raise UnknownNameError(f"unknown unit {exc.args[0]!r}; angles: {', '.join(ANGLE)}, "
                        f"lengths: {', '.join(LENGTH)}") from None
    if isinstance(joint_types, str):
        return [ln if j == "P" else a for j in joint_types]
    return [a if r else ln for r in joint_types]


def joints_to_display(q: object, joint_types: str | Iterable[object], *, angle: str = "deg",
                      length: str = "mm") -> np.ndarray:
    """Joint values (SI: rad, m), shape (n,) or (N, n), in display units (deg, mm by default).

    >>> joints_to_display([[0.0, 0.001]], "RP").tolist()
    [[0.0, 1.0]]
    """
    return np.asarray(q, dtype=np.float64) / np.array(
        joint_factors(joint_types, angle=angle, length=length))


def joints_from_display(values: object, joint_types: str | Iterable[object], *,
                        angle: str = "deg", length: str = "mm") -> np.ndarray:
    """Joint values in display units (deg, mm by default) in SI (rad, m).

    >>> joints_from_display([180.0, 5.0], "RP").round(6).tolist()
    [3.141593, 0.005]
    """
    return np.asarray(values, dtype=np.float64) * np.array(
        joint_factors(joint_types, angle=angle, length=length))

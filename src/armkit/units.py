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
"""
from __future__ import annotations

import math
from collections.abc import Mapping
from types import MappingProxyType

__all__ = ["ANGLE", "DEG", "LENGTH", "MM"]

#: one millimetre in metres
MM = 1e-3
#: one degree in radians
DEG = math.pi / 180.0

#: length unit name -> metres per unit
LENGTH: Mapping[str, float] = MappingProxyType({"m": 1.0, "mm": MM, "cm": 1e-2, "in": 0.0254})
#: angle unit name -> radians per unit
ANGLE: Mapping[str, float] = MappingProxyType({"rad": 1.0, "deg": DEG})

"""armkit.units: the one table of unit names and their SI factors."""
import math

import pytest

import armkit
from armkit.units import ANGLE, DEG, LENGTH, MM


def test_lazy_attribute_of_the_package() -> None:
    assert armkit.units.LENGTH is LENGTH


def test_factors() -> None:
    assert LENGTH == {"m": 1.0, "mm": 1e-3, "cm": 1e-2, "in": 0.0254}
    assert ANGLE == {"rad": 1.0, "deg": math.pi / 180.0}
    assert MM == LENGTH["mm"] and DEG == ANGLE["deg"]
    assert 180 * DEG == math.pi


def test_tables_are_read_only() -> None:
    with pytest.raises(TypeError):
        LENGTH["ft"] = 0.3048  # type: ignore[index]


def test_the_readers_share_the_table() -> None:
    from armkit.cell import reader as cell
    from armkit.model import files
    from armkit.store import _units
    assert _units.LENGTH is LENGTH and _units.ANGLE is ANGLE
    assert cell.LENGTH_UNITS is LENGTH and cell.ANGLE_UNITS is ANGLE
    assert files._ANG is ANGLE and files._LEN == {"m": 1.0, "mm": 1e-3}

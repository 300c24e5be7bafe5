"""A cell written in metres without ``units:`` (review s22, item 3): its locations are read
as mm, all within a few mm of the origin, and a MOVE to one failed with "(0.5, 0.0, 0.5) mm
... inside the inner boundary" and no word about the units."""
from __future__ import annotations

import pytest

import armkit.val
from armkit.cell import load_cell
from armkit.cell.records import TINY_LOCATION

_HINT = ("the cell's units are mm, deg (the default); a cell in metres needs "
         "`units: {length: m, angle: deg}`")
_IN_METRES = {"robot": "puma560",
              "locations": {"pick": [0.5, 0.0, 0.5, 0, 180, 0], "place": [0.4, 0.2, 0.3]}}


def test_tiny_locations_give_the_hint():
    assert load_cell(_IN_METRES).units_hint(0.9) == _HINT


@pytest.mark.parametrize("raw, reach", [
    ({"locations": {"p": [500, 0, 500, 0, 180, 0]}}, 0.9),            # a real mm cell
    ({"locations": {"p": [0.5, 0, 0.5], "q": [300, 0, 0]}}, 0.9),    # one real location
    ({"units": {"length": "m", "angle": "deg"}, "locations": {"p": [0.5, 0, 0.5]}}, 0.9),
    ({"locations": {"#s": [0, 90, -90, 0, 0, 0]}}, 0.9),              # precision points only
    ({}, 0.9),
    ({"locations": {"p": [0.5, 0, 0.5]}}, 0.05),                      # a tiny robot
])
def test_no_hint(raw, reach):
    assert load_cell(raw).units_hint(reach) == ""


def test_hint_names_the_cells_own_units():
    cell = load_cell({"units": {"length": "cm", "angle": "rad"},
                      "locations": {"p": [0.01, 0, 0.02]}})
    assert cell.units_hint(0.9) == ("the cell's units are cm, rad; a cell in metres needs "
                                    "`units: {length: m, angle: rad}`")
    assert TINY_LOCATION == 5e-3


def test_move_to_a_metres_location_says_the_units():
    r = armkit.val.run("MOVE PICK", cell=_IN_METRES)
    assert r.error.kind == "unreachable"
    msg = str(r.error)
    assert "(0.5, 0.0, 0.5) mm cannot be reached" in msg and msg.endswith("; " + _HINT), msg


def test_straight_line_to_a_metres_location_says_the_units():
    msg = str(armkit.val.run("MOVES PLACE", cell=_IN_METRES).error)
    assert msg.startswith("line 1, col 1: straight line to (0.4, 0.2, 0.3) mm")
    assert msg.endswith("; " + _HINT), msg


def test_a_real_cell_has_no_hint():
    cell = {"robot": "puma560", "locations": {"far": [3000, 0, 500, 0, 180, 0]}}
    msg = str(armkit.val.run("MOVE FAR", cell=cell).error)
    assert "cannot be reached" in msg and "units" not in msg

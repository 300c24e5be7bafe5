"""The controller's fault messages use one unit: positions of a VAL program are in mm,
so a distance a solver reports in m is written in mm too (review s22, item 2: "(2500.0,
0.0, 500.0) mm cannot be reached: target is 1.637 m beyond the reach")."""
from __future__ import annotations

import re

import pytest

import armkit.val
from armkit.controller.faults import in_mm

_METRES = re.compile(r"\d m\b")


def test_move_out_of_reach_says_mm():
    r = armkit.val.run("MOVE TRANS(2500, 0, 500, 0, 180, 0)")
    assert r.error.kind == "unreachable"
    msg = str(r.error)
    assert "(2500.0, 0.0, 500.0) mm cannot be reached: target is 1637 mm beyond the reach " \
           "of puma560" in msg
    assert not _METRES.search(msg), msg


def test_move_inside_the_inner_boundary_says_mm():
    msg = str(armkit.val.run("MOVE TRANS(0, 0, 672, 0, 180, 0)").error)
    assert "target is 150 mm inside the inner boundary" in msg and not _METRES.search(msg)


def test_numeric_robot_says_mm():
    msg = str(armkit.val.run("MOVE TRANS(2500, 0, 500, 0, 180, 0)", robot="panda").error)
    assert "target is at least 1473 mm beyond the reach of panda" in msg, msg
    assert not _METRES.search(msg)


def test_draw_out_of_reach_says_mm():
    r = armkit.val.run("SET P = TRANS(300, 400, 300, 0, 180, 0)\nMOVE P\nDRAW 2000, 0, 0")
    msg = str(r.error)
    assert "straight line to (2300.0, 400.0, 300.0) mm: target is 1495 mm beyond" in msg, msg
    assert "(the path leaves the reach 387 mm from its start)" in msg
    assert not _METRES.search(msg)


@pytest.mark.parametrize("text, want", [
    ("1.637 m beyond", "1637 mm beyond"),
    ("0.0004 m beyond", "0.4 mm beyond"),
    ("0.005 m, 0 rad", "5 mm, 0 rad"),
    ("tol 1e-09 m, 1e-09 rad", "tol 1e-06 mm, 1e-09 rad"),
    ("-0.25 m below", "-250 mm below"),
    ("12 mm stays; 0.5 m/s", "12 mm stays; 500 mm/s"),
    ("joint 3 is outside its limits [-0.1, 0.2] m",
     "joint 3 is outside its limits [-100, 200] mm"),
    ("puma560 m", "puma560 m"),
])
def test_in_mm(text, want):
    assert in_mm(text) == want

"""Without a cell (or with a cell that names no floor_z) there is no floor check: the
planar arms, which lie in the z = 0 plane, move; a cell's floor_z still faults."""
from __future__ import annotations

import math

import numpy as np
import pytest

import armkit.val
from armkit.controller import Cell, Controller, load_cell
from armkit.errors import CellError, ControllerFault
from armkit.models import get


def test_no_cell_means_no_floor(planar):
    assert Cell().floor_z is None
    ctl = Controller(planar)
    assert ctl.cell.floor_z is None
    ctl.move(("joints", [0.5, -0.4]))
    np.testing.assert_allclose(ctl.q, [0.5, -0.4], atol=1e-12)
    assert ctl.time > 0 and abs(ctl.pose[2, 3]) < 1e-12      # it stayed in z = 0


def test_cell_without_floor_z_has_no_floor(planar):
    cell = load_cell({"locations": {"#A": [30, 20]}})
    assert cell.floor_z is None and "floor_z" not in cell.to_dict()
    ctl = Controller(planar, cell)
    ctl.move(("joints", ctl.locations["#A"]))
    np.testing.assert_allclose(ctl.q, np.radians([30, 20]), atol=1e-12)
    assert load_cell({"floor_z": None}).floor_z is None


def test_a_cell_floor_still_faults(planar):
    cell = load_cell({"floor_z": 0})
    assert cell.floor_z == 0.0 and cell.to_dict()["floor_z"] == 0.0
    ctl = Controller(planar, cell)
    with pytest.raises(ControllerFault) as err:
        ctl.move(("joints", [0.5, -0.4]))
    assert err.value.kind == "floor" and ctl.time == 0
    np.testing.assert_allclose(ctl.q, planar.poses["ready"])
    with pytest.raises(CellError, match="floor_z"):
        load_cell({"floor_z": "low"})


def test_val_programs_on_planar2_without_a_cell():
    robot = get("planar2")
    r = armkit.val.run("DMOVE (J1, 30)\nDMOVE (J2, -45)", robot=robot)
    assert r.ok, r.error
    np.testing.assert_allclose(r.q, robot.poses["ready"] + np.radians([30, -45]), atol=1e-9)
    # a transformation in the plane (the tool at joints 30, 60 deg): MOVE reaches it
    x, y = robot.fk(np.radians([30.0, 60.0]))[:2, 3] * 1e3
    r2 = armkit.val.run(f"SET P = TRANS({x:.6f}, {y:.6f}, 0, 90, 0, 0)\nMOVE P\nHERE Q",
                        robot=robot)
    assert r2.ok, r2.error
    np.testing.assert_allclose(r2.pose[:2, 3] * 1e3, [x, y], atol=1e-3)
    np.testing.assert_allclose(r2.locations["Q"][:2, 3] * 1e3, [x, y], atol=1e-3)
    assert math.isclose(r2.pose[2, 3], 0.0, abs_tol=1e-12)

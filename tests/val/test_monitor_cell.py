"""The VAL monitor against a work-cell store: HERE, POINT, TEACH, STORE, LOAD, LISTL, LISTP."""
from __future__ import annotations

import math
import os
from pathlib import Path

import numpy as np
import pytest

from armkit import store
from armkit.model import robot_from_dict, robot_to_dict
from armkit.models import get
from armkit.val.monitor import Monitor
from armkit.val.session import Session

PUMA = get("puma560")
DEG = math.pi / 180
PNP_CELL = str(Path(__file__).resolve().parents[2] / "examples" / "cells" / "pick_and_place.yaml")


@pytest.fixture
def db(tmp_path: Path) -> str:
    path = os.fspath(tmp_path / "cell.db")
    with store.open(path) as c:
        c.set_robot("puma560")
    return path


def test_here_stores_pose_joints_config_who(db: str) -> None:
    with Monitor(cell=db, by="ann") as m:
        assert m.command("DO DMOVE (J1, 20)").startswith("done at")
        assert m.command("HERE pick") == "PICK recorded in the cell"
        assert m.command("HERE #safe") == "#SAFE recorded in the cell"
        q, pose, cfg = m.session.ctl.q, m.session.ctl.pose, m.session.ctl.config
    with store.open(db) as c:
        loc, pp = c.location("PICK"), c.location("#SAFE")
    assert loc.kind == "trans" and pp.kind == "precision"
    np.testing.assert_allclose(loc.pose, pose, atol=1e-9)
    np.testing.assert_allclose(loc.joints, q, atol=1e-12)
    np.testing.assert_allclose(pp.joints, PUMA.poses["ready"] + [20 * DEG, 0, 0, 0, 0, 0],
                               atol=1e-12)
    assert loc.config == cfg and {"RIGHTY", "LEFTY"} & cfg
    assert loc.taught_by == "ann" and loc.robot == "puma560" and loc.taught_at
    # HERE again overwrites (VAL's HERE), keeping one location of that name
    with Monitor(cell=db, by="bob") as m:
        m.command("DO DMOVE (J1, 10)")
        assert m.command("HERE PICK") == "PICK recorded in the cell"
    with store.open(db) as c:
        again = c.location("pick")
        assert [x.name for x in c.locations()] == ["PICK", "#SAFE"]
    assert again.taught_by == "bob"
    assert again.joints[0] == pytest.approx(10 * DEG, abs=1e-12)    # a new monitor: ready


def test_teach_records_points_and_the_path_then_play_it_back(db: str) -> None:
    with Monitor(cell=db) as m:
        m.command("DO DMOVE (J1, 20)")
        assert m.command("TEACH route") == "ROUTE: point 1 taught (ROUTE.1 in the cell)"
        m.command("DO DMOVE (J2, 10)")
        assert m.command("TEACH ROUTE") == "ROUTE: point 2 taught (ROUTE.2 in the cell)"
        end = m.session.ctl.pose
        assert "PATH of 2 points" in m.command("LISTL ROUTE")
    with store.open(db) as c:
        assert c.path("ROUTE").locations == ("ROUTE.1", "ROUTE.2")
        np.testing.assert_allclose(c.location("ROUTE.2").pose, end, atol=1e-9)
        assert c.location("ROUTE.2").joints[1] == pytest.approx(PUMA.poses["ready"][1]
                                                                 + 10 * DEG, abs=1e-12)
    # a new monitor on the cell gets the path and can move along it
    with Monitor(cell=db) as m2:
        m2.session.load("MOVE ROUTE")
        assert m2.command("EXECUTE").startswith("done at")
        np.testing.assert_allclose(m2.session.ctl.pose, end, atol=1e-6)
        assert m2.command("TEACH ROUTE") == "ROUTE: point 3 taught (ROUTE.3 in the cell)"


def test_store_versions_and_load(db: str) -> None:
    with Monitor(cell=db) as m:
        m.session.load(".PROGRAM UP\n  SET LIFT = TRANS(400, 100, 500, 0, 180, 0)\n"
                       "  MOVE LIFT\n.END\n")
        assert m.command("EXECUTE").startswith("done at")
        out = m.command("STORE")
        assert out == f"stored UP v1 and 1 changed location(s) in {db}"
        assert m.command("STORE") == f"stored UP v1 (unchanged) and 0 changed location(s) in {db}"
        m.session.load(".PROGRAM UP\n  DEPART 30\n.END\n")
        assert m.command("STORE UP").startswith("stored UP v2 and 0")
        assert m.command("STORE NOPE").startswith("error: no program NOPE loaded")
        listing = m.command("LISTP")
        assert listing.startswith("UP  v2  saved by ") and "(loaded)" in listing
        assert "DEPART 30" in m.command("LISTP UP") and "v2 of 2" in m.command("LISTP UP")
    with store.open(db) as c:
        assert [p.version for p in c.program_versions("UP")] == [1, 2]
        np.testing.assert_allclose(c.location("LIFT").pose[:3, 3], [0.4, 0.1, 0.5], atol=1e-12)
        assert c.location("LIFT").joints is None           # typed in, not taught
    with Monitor(cell=db) as m2:
        assert m2.command("LISTP").startswith("UP  v2") and "(loaded)" not in m2.command("LISTP")
        assert m2.command("LOAD UP, 1") == f"loaded UP v1 and 1 locations from {db}"
        assert "MOVE LIFT" in m2.session.sources["UP"]
        assert m2.command("EXECUTE").startswith("done at")
        np.testing.assert_allclose(m2.session.ctl.pose[:3, 3], [0.4, 0.1, 0.5], atol=1e-6)
        assert m2.command("LOAD") == f"loaded UP v2 and 1 locations from {db}"
        assert "DEPART 30" in m2.session.sources["UP"]
        assert m2.command("LOAD NOPE").startswith("error: no program named 'NOPE'")
        assert m2.command("LOAD UP, x").startswith("error: LOAD prog, version")


def test_store_paths_and_precision_points_defined_by_programs(db: str) -> None:
    with Monitor(cell=db) as m:
        m.session.load("SET A = TRANS(400, 0, 400, 0, 180, 0)\nSET B = SHIFT(A BY 0, 100, 0)\n"
                       "DEFINE P1 = PATH(A, B)\nPOINT #Q = #PPOINT(10, 80, -80, 0, 10, 0)")
        assert m.command("EXECUTE").startswith("done at")
        assert m.command("STORE").startswith("stored MAIN v1 and 4 changed")   # A, B, #Q, P1
    with store.open(db) as c:
        assert c.path("P1").locations == ("P1.1", "P1.2")
        np.testing.assert_allclose(c.location("P1.2").pose, c.location("B").pose, atol=1e-12)
        np.testing.assert_allclose(c.location("#Q").joints,
                                   np.radians([10, 80, -80, 0, 10, 0]), atol=1e-12)
    with Monitor(cell=db) as m2:           # loaded back unchanged: STORE changes nothing
        m2.command("LOAD")
        assert m2.command("STORE") == f"stored MAIN v1 (unchanged) and 0 changed location(s) in {db}"


def test_a_refused_store_writes_nothing(db: str) -> None:
    with Monitor(cell=db) as m:
        m.session.load(".PROGRAM BAD\n  POINT #FAR = #PPOINT(0, 0, 0, 0, 0, 0)\n.END\n")
        m.command("EXECUTE")
        m.session.locations["#FAR"].q[3] = 10.0          # outside J4's limits
        out = m.command("STORE")
        assert out.startswith("error: #FAR: joint 4") and "limits" in out
    with store.open(db) as c:
        assert c.programs() == [] and c.locations() == []


def test_listl_lists_the_cell_and_session_only_names(db: str) -> None:
    with Monitor(cell=db, by="ann") as m:
        m.command("DO DMOVE (J1, 20)")
        m.command("HERE #S")
        m.command("POINT T = TRANS(400, 0, 300, 0, 180, 0)")
        m.session.do("SET U = TRANS(1, 2, 3)")           # not through the monitor
        out = m.command("LISTL").splitlines()
        assert out[0].startswith("#S  #  J1 20.00") and "taught by ann" in out[0]
        assert out[1].startswith("T  X 400.00") and out[-1].endswith("(STORE keeps them): U")
        assert "this session only" in m.command("LISTL U")
        assert m.command("LISTL NOPE") == "error: no location NOPE in the cell or the session"


def test_a_robot_stored_in_the_cell_and_one_the_cell_lacks(tmp_path: Path) -> None:
    d = robot_to_dict(get("planar2"))
    d["name"] = "myarm"
    arm = robot_from_dict(d, "test")
    path = os.fspath(tmp_path / "c.db")
    with store.open(path) as c:
        c.set_robot(arm)                                  # stored in the cell, not the zoo
    with Monitor(cell=path) as m:
        assert m.session.robot.name == "myarm"
        assert m.command("DO DMOVE (J1, 30)").startswith("done at")   # no floor: it moves
        m.command("HERE #A")
    other = os.fspath(tmp_path / "d.db")
    store.open(other).close()
    d["name"] = "yourarm"
    with Monitor(cell=other, robot=robot_from_dict(d, "test")) as m:
        m.command("HERE #B")
    with store.open(other) as c:
        assert c.robot_name == "yourarm" and "yourarm" in c.robot_files()
        assert c.location("#B").robot == "yourarm"


def test_two_monitors_teach_into_one_cell(db: str) -> None:
    with Monitor(cell=db) as a, Monitor(cell=db) as b:
        for k in range(3):
            a.command(f"HERE A{k}")
            b.command(f"HERE B{k}")
            a.command("TEACH R")
            b.command("TEACH R")
    with store.open(db) as c:
        names = {x.name for x in c.locations()}
        assert {f"A{k}" for k in range(3)} | {f"B{k}" for k in range(3)} <= names
        assert len(c.path("R").points) == 6 and len(set(c.path("R").locations)) == 6


def test_without_a_store_the_commands_use_files(tmp_path: Path) -> None:
    m = Monitor(Session(cell=PNP_CELL), cell=PNP_CELL)      # a YAML cell is not a store
    assert m.cell is None
    assert m.command("HERE A") == "A recorded"
    assert m.command("STORE " + os.fspath(tmp_path / "x")).startswith("stored 0 programs")
    assert (tmp_path / "x.val").exists()


def test_store_file_still_writes_a_file_with_a_cell(db: str, tmp_path: Path) -> None:
    with Monitor(cell=db) as m:
        m.session.load("DELAY 1")
        out = m.command("STORE " + os.fspath(tmp_path / "out.val"))
        assert out.startswith("stored 1 programs") and (tmp_path / "out.val").exists()
        assert m.command("LOAD " + os.fspath(tmp_path / "out.val")) == "loaded MAIN"
    with store.open(db) as c:
        assert c.programs() == []

"""The store's API: locations, paths, frames, programs, recordings, runs; bad input refused
with nothing written."""
import math

import numpy as np
import pytest

from armkit import store
from armkit.errors import CellError, NonFiniteError, ParameterError, ShapeError, UnknownNameError
from armkit.models import get
from armkit.spatial import zyz2tr

PUMA = get("puma560")
Q1 = np.radians([10.0, 20.0, -30.0, 5.0, 15.0, 25.0])


def test_new_cell_defaults(cell_path):
    with store.open(cell_path) as c:
        assert c.units == {"length": "mm", "angle": "deg"}
        assert c.robot_name is None
        assert c.locations() == [] and c.paths() == [] and c.programs() == []
        assert c.schema_version == store.SCHEMA_VERSION
    assert store.is_cell_file(cell_path)


def test_missing_file_without_create(tmp_path):
    with pytest.raises(CellError, match="no cell at"):
        store.open(tmp_path / "nope.db", create=False)
    assert not (tmp_path / "nope.db").exists()


def test_transformation_round_trip(cell):
    T = zyz2tr([0.3, 1.2, -0.4], [0.45, -0.12, 0.33])
    loc = cell.save_location("PICK", pose=T, joints=Q1, config={"lefty", "ABOVE"}, by="ann")
    got = cell.location("pick")
    assert got.name == "PICK" and got.kind == "trans"
    np.testing.assert_allclose(got.pose, T, atol=1e-15)
    np.testing.assert_allclose(got.trans, [0.45, -0.12, 0.33, 0.3, 1.2, -0.4], atol=1e-15)
    np.testing.assert_allclose(got.joints, Q1, rtol=1e-15)
    assert got.config == frozenset({"LEFTY", "ABOVE"})
    assert got.robot == "puma560" and got.taught_by == "ann"
    assert got.taught_at.endswith("+00:00")
    assert loc.taught_at == got.taught_at
    for a in (got.pose, got.trans, got.joints, cell.locations()[0].pose):
        with pytest.raises(ValueError, match="read-only"):
            a[0] = 1.0  # the record is frozen, and so are its arrays


def test_precision_point(cell):
    cell.save_location("#SAFE", joints=Q1)
    got = cell.location("#safe")
    assert got.kind == "precision" and got.pose is None and got.trans is None
    np.testing.assert_allclose(got.joints, Q1, rtol=1e-15)
    # the file keeps degrees
    assert cell.description()["locations"]["#SAFE"] == pytest.approx(
        [10.0, 20.0, -30.0, 5.0, 15.0, 25.0], abs=1e-12)
    # P and #P are different locations, as in VAL
    cell.save_location("SAFE", trans=[0.1, 0.2, 0.3, 0, 0, 0])
    assert {loc.name for loc in cell.locations()} == {"#SAFE", "SAFE"}
    assert [loc.name for loc in cell.locations("precision")] == ["#SAFE"]


def test_prismatic_joints_in_mm():
    robot = get("cartesian3")
    import os
    import tempfile

    with store.open(os.path.join(tempfile.mkdtemp(), "c.db")) as c:
        c.set_robot("cartesian3")
        q = np.clip(np.array([0.1, 0.2, 0.3]), robot.qlim[:, 0], robot.qlim[:, 1])
        c.save_location("#P", joints=q)
        assert c.description()["locations"]["#P"] == pytest.approx((q * 1e3).tolist())
        np.testing.assert_allclose(c.location("#P").joints, q, rtol=1e-15)


def test_teaching_order_and_replace_keeps_place(cell):
    for name in ("A", "B", "C"):
        cell.save_location(name, trans=[0.1, 0, 0.5, 0, 0, 0])
    cell.save_location("b", trans=[0.2, 0, 0.5, 0, 0, 0], replace=True)
    locs = cell.locations()
    assert [x.name for x in locs] == ["A", "b", "C"]
    assert locs[1].trans[0] == pytest.approx(0.2)


def test_duplicate_name_refused_nothing_changed(cell):
    cell.save_location("P1", trans=[0.1, 0, 0.5, 0, 0, 0], by="ann")
    with pytest.raises(ParameterError, match="P1 already exists.*ann"):
        cell.save_location("p1", trans=[0.3, 0, 0.5, 0, 0, 0])
    assert cell.location("P1").trans[0] == pytest.approx(0.1)
    assert len(cell.locations()) == 1


def test_joints_outside_limits_refused(cell):
    q = Q1.copy()
    q[2] = math.radians(100.0)  # puma joint 3 limits [-225, 45] deg
    with pytest.raises(ParameterError, match=r"joint 3 = 100 deg is outside puma560's limits "
                                             r"\[-225, 45\] deg"):
        cell.save_location("#BAD", joints=q)
    with pytest.raises(ParameterError, match="joint 3"):
        cell.save_location("BAD", trans=[0.1, 0, 0.5, 0, 0, 0], joints=q)
    assert cell.locations() == []


def test_bad_shapes_and_values(cell):
    with pytest.raises(ShapeError, match="6 values"):
        cell.save_location("#X", joints=[0.0, 1.0])
    with pytest.raises(NonFiniteError):
        cell.save_location("#X", joints=[0, 0, float("nan"), 0, 0, 0])
    with pytest.raises(ShapeError, match="4x4"):
        cell.save_location("X", pose=np.eye(3))
    with pytest.raises(ParameterError, match="rigid"):
        cell.save_location("X", pose=np.full((4, 4), 2.0))
    with pytest.raises(ParameterError, match="exactly one of pose"):
        cell.save_location("X")
    with pytest.raises(ParameterError, match="precision point"):
        cell.save_location("#X", pose=np.eye(4))
    with pytest.raises(ParameterError, match="name"):
        cell.save_location("1ABC", trans=[0, 0, 0, 0, 0, 0])
    with pytest.raises(ParameterError, match="name"):
        cell.save_location("A B", trans=[0, 0, 0, 0, 0, 0])
    with pytest.raises(ParameterError, match="config"):
        cell.save_location("X", trans=[0, 0, 0, 0, 0, 0], config=["LEFT Y"])
    assert cell.locations() == []


def test_unknown_robot_refused(cell_path):
    with store.open(cell_path) as c:
        with pytest.raises(UnknownNameError, match="unknown robot 'r2d2'.*puma560"):
            c.set_robot("r2d2")
        assert c.robot_name is None
        with pytest.raises(UnknownNameError, match="unknown robot"):
            c.save_location("#A", joints=[0.0], robot="r2d2")
        assert c.locations() == []
        with pytest.raises(UnknownNameError, match="has no robot"):
            c.robot()


def test_stored_robot(cell_path):
    robot = get("planar2").replace(name="myarm")
    with store.open(cell_path) as c:
        c.set_robot(robot)
        assert c.robot_name == "myarm"
        assert c.robot() == robot
        assert "myarm" in c.robot_files()
    with store.open(cell_path) as c:  # a fresh process sees the stored file
        assert c.robot("MYARM") == robot
    assert store.cell_robot(cell_path) == robot


def test_unknown_location_lists_known(cell):
    cell.save_location("P1", trans=[0.1, 0, 0.5, 0, 0, 0])
    with pytest.raises(UnknownNameError, match=r"no location named 'P2'.*known: P1"):
        cell.location("P2")


def test_rename_and_delete(cell):
    cell.save_location("#A", joints=Q1)
    cell.save_location("B", trans=[0.1, 0, 0.5, 0, 0, 0])
    cell.save_path("PATH1", ["#A", "B", "#A"])
    cell.rename_location("#A", "#HOME")
    assert cell.path("PATH1").locations == ("#HOME", "B", "#HOME")
    with pytest.raises(ParameterError, match="keeps its '#'"):
        cell.rename_location("#HOME", "HOME")
    cell.save_location("#X", joints=Q1)
    with pytest.raises(ParameterError, match="#HOME already exists"):
        cell.rename_location("#X", "#HOME")
    cell.rename_location("#HOME", "#home")  # a change of case is a rename
    assert cell.path("PATH1").locations == ("#home", "B", "#home")
    with pytest.raises(ParameterError, match="used by path.*PATH1"):
        cell.delete_location("#HOME")
    cell.delete_path("PATH1")
    cell.delete_location("#HOME")
    assert not cell.has_location("#HOME") and cell.has_location("#X")
    with pytest.raises(UnknownNameError):
        cell.delete_location("#HOME")


def test_paths(cell):
    cell.save_location("P1", trans=[0.1, 0, 0.5, 0, 0, 0])
    cell.save_location("P2", trans=[0.2, 0, 0.5, 0, 0, 0])
    p = cell.save_path("ROUTE", ["P1", store.PathPoint("P2", speed=25, dwell=0.5),
                                 {"location": "P1", "dwell": 1.0}])
    assert p.locations == ("P1", "P2", "P1")
    got = cell.path("route")
    assert got.points == (store.PathPoint("P1"), store.PathPoint("P2", 25.0, 0.5),
                          store.PathPoint("P1", None, 1.0))
    with pytest.raises(UnknownNameError, match="point 2.*'P9'"):
        cell.save_path("BAD", ["P1", "P9"])
    with pytest.raises(ParameterError, match="speed"):
        cell.save_path("BAD", [store.PathPoint("P1", speed=150)])
    with pytest.raises(ParameterError, match="dwell"):
        cell.save_path("BAD", [store.PathPoint("P1", dwell=-1)])
    with pytest.raises(ParameterError, match="already exists"):
        cell.save_path("ROUTE", ["P1"])
    assert [x.name for x in cell.paths()] == ["ROUTE"]
    cell.rename_path("ROUTE", "R2")
    assert cell.path("R2").locations == ("P1", "P2", "P1")


def test_frames(cell):
    T = zyz2tr([0.5, 0.2, 0.1], [0.3, 0.1, 0.0])
    cell.save_frame("FRAME1", T, points=("P1", "P2", "P3"))
    f = cell.frame("frame1")
    np.testing.assert_allclose(f.pose, T, atol=1e-15)
    assert f.points == ("P1", "P2", "P3")
    with pytest.raises(ParameterError, match="already exists"):
        cell.save_frame("FRAME1", T)
    cell.delete_frame("FRAME1")
    assert cell.frames() == []


def test_program_versions(cell):
    assert cell.save_program("PICK", "MOVE A\n", by="ann", message="first") == 1
    assert cell.save_program("PICK", "MOVE A\n") == 1  # unchanged: no new version
    assert cell.save_program("pick", "MOVE B\n", by="bob") == 2
    assert cell.program("PICK").source == "MOVE B\n"
    assert cell.program("PICK", 1).message == "first"
    assert [p.version for p in cell.program_versions("PICK")] == [1, 2]
    assert [(p.name, p.version) for p in cell.programs()] == [("PICK", 2)]
    with pytest.raises(UnknownNameError, match="no version 7.*\\[1, 2\\]"):
        cell.program("PICK", 7)
    with pytest.raises(UnknownNameError, match="no program"):
        cell.program("NOPE")
    cell.delete_program("PICK")
    assert cell.programs() == []


def test_recordings(cell):
    t = np.arange(500) * 0.01
    q = np.tile(Q1, (500, 1)) + 0.001 * np.sin(t)[:, None]
    info = cell.save_recording("R1", t, q, rate=100.0)
    assert (info.n_samples, info.n_joints, info.rate) == (500, 6, 100.0)
    rec = cell.recording("r1")
    assert np.array_equal(rec.t, t) and np.array_equal(rec.q, q)  # bit for bit
    assert cell.recordings()[0].duration == pytest.approx(4.99)
    with pytest.raises(ParameterError, match="already exists"):
        cell.save_recording("R1", t, q)
    with pytest.raises(ParameterError, match="increase"):
        cell.save_recording("R2", t[::-1], q)
    bad = q.copy()
    bad[7, 2] = math.radians(100)
    with pytest.raises(ParameterError, match="sample 7: joint 3"):
        cell.save_recording("R2", t, bad)
    with pytest.raises(ShapeError):
        cell.save_recording("R2", t, q[:, :3])
    cell.rename_recording("R1", "R9")
    assert [r.name for r in cell.recordings()] == ["R9"]
    cell.delete_recording("R9")
    assert cell.recordings() == []


def test_runs(cell):
    t = np.linspace(0, 2, 201)
    q = np.tile(Q1, (201, 1))
    rid = cell.save_run(program="PICK", ok=False, result={"time": 2.0, "q": Q1},
                        log=[{"time": 0.5, "line": 3, "instruction": "MOVE A", "message": "ok"}],
                        t=t, q=q, robot="puma560", program_version=2, source="MOVE A\n",
                        error="line 4, col 1: unreachable")
    run = cell.run(rid)
    assert run.program == "PICK" and not run.ok and run.program_version == 2
    assert run.result["q"] == pytest.approx(Q1.tolist())
    assert run.log[0]["line"] == 3 and run.error.startswith("line 4")
    assert np.array_equal(run.t, t) and np.array_equal(run.q, q)
    rid2 = cell.save_run(program="OTHER", ok=True)
    assert [r.id for r in cell.runs()] == [rid, rid2]
    assert [r.id for r in cell.runs("pick")] == [rid]
    with pytest.raises(UnknownNameError, match="no run 99"):
        cell.run(99)
    with pytest.raises(NonFiniteError):
        cell.save_run(program="X", ok=True, result={"x": float("nan")})
    assert len(cell.runs()) == 2


def test_transaction_all_or_nothing(cell):
    cell.save_location("KEEP", trans=[0.1, 0, 0.5, 0, 0, 0])
    with pytest.raises(ParameterError), cell.transaction():
        cell.save_location("NEW1", trans=[0.1, 0, 0.5, 0, 0, 0])
        cell.save_program("P", "MOVE NEW1\n")
        cell.save_location("KEEP", trans=[0.1, 0, 0.5, 0, 0, 0])  # duplicate
    assert [x.name for x in cell.locations()] == ["KEEP"]
    assert cell.programs() == []


def test_units_change_converts(cell):
    cell.save_location("P", trans=[0.5, 0.1, 0.2, 0.0, math.pi, 0.0])
    cell.save_location("#Q", joints=Q1)
    cell.set_units({"length": "m", "angle": "rad"})
    assert cell.description()["locations"]["P"] == pytest.approx([0.5, 0.1, 0.2, 0, math.pi, 0])
    np.testing.assert_allclose(cell.location("#Q").joints, Q1, rtol=1e-14)
    with pytest.raises(CellError, match="units"):
        cell.set_units({"length": "furlong", "angle": "deg"})


def test_setup_kept_exactly(cell):
    setup = {"inputs": {12: [{"at": 2.0, "on": True}], 13: {"follows": 5, "delay": 0.3}},
             "gripper": {"open_signal": 5, "close_signal": 6, "max_gap": 80},
             "floor_z": 0.0, "wait_timeout": 60}
    cell.set_setup(setup)
    assert cell.setup == setup
    with pytest.raises(CellError, match="not setup sections"):
        cell.set_setup({"locations": {}})


def test_many_locations_batch_read(cell):
    with cell.transaction():
        for i in range(300):
            cell.save_location(f"P{i}", trans=[0.001 * i, 0, 0.5, 0.1, 0.2, 0.3])
    locs = cell.locations()
    assert len(locs) == 300
    np.testing.assert_allclose(locs[123].pose, cell.location("P123").pose, atol=0)


def test_save_a_real_val_run(cell):
    from armkit import val

    src = "SPEED 50\nMOVE #A\nDMOVE (J1, 10)\n"
    cell.save_location("#A", joints=Q1)
    cell.save_program("JOB", src)
    res = val.run(src, cell=cell, robot="puma560")
    assert res.ok, res.error
    rid = cell.save_run_result(res, program="JOB", source=src, robot="puma560")
    run = cell.run(rid)
    assert run.ok and run.program_version == 1 and run.error is None
    assert run.result["time"] == pytest.approx(res.time)
    np.testing.assert_allclose(run.result["q"], res.q)
    assert [e["instruction"] for e in run.log][-1] == res.log[-1].instruction
    np.testing.assert_array_equal(run.q, res.trajectory.q)
    bad = val.run("DMOVE (J3, 500)\n", robot="puma560")
    run2 = cell.run(cell.save_run_result(bad, program="BAD", source="DMOVE (J3, 500)\n"))
    assert not run2.ok and "joint 3" in run2.error and run2.program_version is None

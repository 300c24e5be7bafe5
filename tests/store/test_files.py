"""Export to plain files and import back, losslessly; load_any for every form of --cell."""
import os

import numpy as np
import pytest
import yaml
from hypothesis import given, settings
from hypothesis import strategies as st

from armkit import store
from armkit.errors import CellError, ParameterError, UnknownNameError
from armkit.models import get
from armkit.spatial import zyz2tr

PUMA = get("puma560")

CELL_YAML = """\
armkit_cell: 1
robot: puma560
units: {length: mm, angle: deg}
locations:
  PICK-UP: [500, 100, 200, 0, 180, 0]
  "#SAFE": [0, 45, -90, 0, 0, 0]
  drop: [400.5, -123.4, 250]
  J1: {joints: [0, 10, -20, 0, 0, 0]}
inputs:
  12: [{at: 2.0, "on": true}, {at: 2.5, "on": false}]
  13: {follows: 5, delay: 0.3}
gripper: {open_signal: 5, close_signal: 6, max_gap: 80, speed_s: 0.2}
parts:
  - {name: widget, at: PICK-UP, size: [40, 40, 40], grasp_tolerance: 10, arrive: {input: 12, at: 2.0}}
floor_z: 0.0
wait_timeout: 60
"""


@pytest.fixture
def yaml_file(tmp_path):
    p = tmp_path / "cell.yaml"
    p.write_text(CELL_YAML)
    return os.fspath(p)


def _full_cell(path):
    """A cell with one of everything."""
    c = store.open(path)
    c.set_robot("puma560")
    c.set_setup({"inputs": {12: [{"at": 1.0, "on": True}]}, "floor_z": -5.0})
    q = np.radians([10.0, 20.0, -30.0, 5.0, 15.0, 25.0])
    c.save_location("PICK", pose=zyz2tr([0.3, 2.9, -0.4], [0.45123, -0.12, 0.33]), joints=q,
                    config={"LEFTY", "ABOVE", "NOFLIP"}, by="ann")
    c.save_location("#SAFE", joints=q / 3, by="bob")
    c.save_location("TYPED", trans=[0.1, 0.2, 0.3, 0.0, 0.0, 0.0])
    c.save_path("PATH1", ["PICK", store.PathPoint("#SAFE", 30.0, 0.25), "TYPED"])
    c.save_frame("FRAME1", zyz2tr([0.1, 0.2, 0.3], [0.5, 0.0, 0.1]), points=("PICK", "TYPED",
                                                                             "PICK"))
    c.save_program("PICKPLACE", ".PROGRAM PICKPLACE\nMOVE PICK\n.END\n", by="ann", message="v1")
    c.save_program("PICKPLACE", ".PROGRAM PICKPLACE\r\nMOVE TYPED\r\n.END\r\n", by="bob")
    c.save_program("OTHER", "MOVE #SAFE\n")
    t = np.arange(1000) / 250.0
    qs = q + 0.01 * np.sin(t)[:, None] * np.arange(1, 7)
    c.save_recording("REC1", t, qs, rate=250.0, by="ann")
    c.save_run(program="PICKPLACE", ok=True, result={"time": 3.25, "q": q.tolist()},
               log=[{"time": 0.0, "line": 2, "instruction": "MOVE PICK", "message": "ok"}],
               t=t[:10], q=qs[:10], robot="puma560", program_version=2)
    c.save_run(program="OTHER", ok=False, error="line 1, col 6: unreachable")
    return c


def _dump(c):
    """Everything in a cell, comparable with ==."""
    def arr(x):
        return None if x is None else x.tolist()

    return {
        "desc": c.description(),
        "locs": [(x.name, x.kind, arr(x.trans), arr(x.joints), sorted(x.config), x.robot,
                  x.taught_by, x.taught_at) for x in c.locations()],
        "paths": c.paths(),
        "frames": [(f.name, arr(f.pose), f.points, f.saved_by, f.saved_at) for f in c.frames()],
        "programs": [c.program_versions(p.name) for p in c.programs()],
        "recs": [(r, c.recording(r.name).t.tobytes(), c.recording(r.name).q.tobytes())
                 for r in c.recordings()],
        "runs": [(c.run(r.id).result, c.run(r.id).log, c.run(r.id).t.tobytes(),
                  c.run(r.id).q.tobytes(), r) for r in c.runs()],
        "robot": c.robot_name, "units": c.units,
    }


def test_cell_to_files_to_cell_is_exact(tmp_path):
    a = _full_cell(os.fspath(tmp_path / "a.db"))
    a.export(tmp_path / "out")
    files = sorted(os.path.relpath(os.path.join(d, f), tmp_path / "out")
                   for d, _, fs in os.walk(tmp_path / "out") for f in fs)
    assert files == ["cell.yaml", "programs/OTHER.val", "programs/PICKPLACE.val",
                     "programs/history/PICKPLACE/1.val", "recordings/REC1.csv",
                     "runs/0001.csv", "runs/0001.json", "runs/0002.json", "store.yaml"]
    with store.import_cell(tmp_path / "out", tmp_path / "b.db") as b:
        assert _dump(b) == _dump(a)
        # and once more: files -> cell -> files gives the same files
        b.export(tmp_path / "out2")
    for f in files:
        assert (tmp_path / "out" / f).read_bytes() == (tmp_path / "out2" / f).read_bytes(), f
    a.close()


def test_yaml_to_cell_to_yaml_is_exact(tmp_path, yaml_file):
    with store.import_cell(yaml_file, tmp_path / "c.db") as c:
        c.export(tmp_path / "out")
    got = yaml.safe_load((tmp_path / "out" / "cell.yaml").read_text())
    assert got == yaml.safe_load(CELL_YAML)


def test_exported_yaml_loads_in_the_controller(tmp_path):
    from armkit.cell import load_cell

    with _full_cell(os.fspath(tmp_path / "a.db")) as a:
        a.export(tmp_path / "out")
        want = a.location("PICK").pose
    cell = load_cell(os.fspath(tmp_path / "out" / "cell.yaml"))
    np.testing.assert_allclose(cell.location("PICK").value, want, atol=1e-12)
    cell2 = load_cell(store.load_any(tmp_path / "a.db"))
    np.testing.assert_allclose(cell2.location("pick").value, want, atol=1e-12)
    np.testing.assert_allclose(cell2.values(PUMA.joint_types)["#SAFE"],
                               np.radians([10.0, 20.0, -30.0, 5.0, 15.0, 25.0]) / 3, rtol=1e-13)
    assert cell2.floor_z == pytest.approx(-0.005)


def test_load_any_forms(tmp_path, yaml_file):
    want = yaml.safe_load(CELL_YAML)
    assert store.load_any(yaml_file) == want
    with store.import_cell(yaml_file, tmp_path / "c.db") as c:
        c.export(tmp_path / "out")
    assert store.load_any(tmp_path / "c.db") == want
    assert store.load_any(tmp_path / "out") == want
    with pytest.raises(CellError, match="no cell at"):
        store.load_any(tmp_path / "missing.yaml")
    (tmp_path / "x.yaml").write_text("just: text\n")
    with pytest.raises(CellError, match="armkit_cell"):
        store.load_any(tmp_path / "x.yaml")


def test_load_any_makes_robot_file_absolute(tmp_path):
    get("planar2").save(os.fspath(tmp_path / "arm.yaml"))
    (tmp_path / "c.yaml").write_text("armkit_cell: 1\nrobot: arm.yaml\nlocations: {}\n")
    d = store.load_any(tmp_path / "c.yaml")
    assert d["robot"] == os.fspath(tmp_path / "arm.yaml")
    assert store.cell_robot(tmp_path / "c.yaml") == get("planar2")


def test_import_refuses_duplicates_nothing_written(tmp_path, yaml_file):
    with store.open(tmp_path / "c.db") as c:
        c.set_robot("puma560")
        c.save_location("OTHER", trans=[0.1, 0, 0.3, 0, 0, 0])
        c.save_location("drop", trans=[0.2, 0, 0.3, 0, 0, 0])
        before = _dump(c)
        with pytest.raises(ParameterError, match="location drop is already in.*nothing was "
                                                 "imported"):
            c.import_from(yaml_file)
        assert _dump(c) == before
        c.import_from(yaml_file, replace=True)
        assert c.location("DROP").trans[0] == pytest.approx(0.4005)
        assert [x.name for x in c.locations()][:2] == ["OTHER", "drop"]


def test_import_refuses_bad_input_nothing_written(tmp_path):
    cases = {
        "limits": (CELL_YAML.replace('"#SAFE": [0, 45, -90', '"#SAFE": [0, 45, 90'),
                   ParameterError, "joint 3 = 90 deg is outside"),
        "robot": (CELL_YAML.replace("robot: puma560", "robot: r2d2"), UnknownNameError,
                  "unknown robot 'r2d2'"),
        "short": (CELL_YAML.replace("[400.5, -123.4, 250]", "[400.5, -123.4]"), CellError,
                  "drop: expected"),
        "dup": (CELL_YAML.replace("  drop:", "  pick-up:"), CellError, "defined twice"),
        "yaml": ("armkit_cell: 1\nlocations: [\n", CellError, "not valid YAML"),
        "version": (CELL_YAML.replace("armkit_cell: 1", "armkit_cell: 2"), CellError, "format"),
    }
    for name, (text, exc, msg) in cases.items():
        src = tmp_path / f"{name}.yaml"
        src.write_text(text)
        db = tmp_path / f"{name}.db"
        with store.open(db) as c:
            c.save_location("KEEP", trans=[0.1, 0, 0.3, 0, 0, 0])
            with pytest.raises(exc, match=msg):
                c.import_from(src)
            assert [x.name for x in c.locations()] == ["KEEP"], name
            assert c.robot_name is None and c.setup == {}, name


def test_import_into_cell_with_other_units_converts(tmp_path, yaml_file):
    with store.open(tmp_path / "c.db") as c:
        c.set_units({"length": "m", "angle": "rad"})
        c.save_location("KEEP", trans=[0.1, 0, 0.3, 0, 0, 0])
        c.import_from(yaml_file)
        assert c.units == {"length": "m", "angle": "rad"}
        np.testing.assert_allclose(c.location("PICK-UP").trans,
                                   [0.5, 0.1, 0.2, 0, np.pi, 0], atol=1e-15)
        np.testing.assert_allclose(c.location("#SAFE").joints, np.radians([0, 45, -90, 0, 0, 0]))


def test_hand_written_val_files_import(tmp_path):
    d = tmp_path / "proj"
    (d / "programs").mkdir(parents=True)
    (d / "cell.yaml").write_text("armkit_cell: 1\nlocations: {A: [1, 2, 3]}\n")
    (d / "programs" / "DEMO.val").write_text("MOVE A\n")
    with store.import_cell(d, tmp_path / "c.db") as c:
        assert c.program("DEMO").source == "MOVE A\n"
        assert c.location("A").trans.tolist() == [0.001, 0.002, 0.003, 0.0, 0.0, 0.0]


def test_stored_robot_exports_as_file(tmp_path):
    robot = get("planar2").replace(name="myarm")
    with store.open(tmp_path / "a.db") as a:
        a.set_robot(robot)
        a.save_location("#P", joints=[0.1, 0.2])
        a.export(tmp_path / "out")
    desc = yaml.safe_load((tmp_path / "out" / "cell.yaml").read_text())
    assert desc["robot"] == "robots/myarm.yaml"
    assert store.cell_robot(tmp_path / "out" / "cell.yaml") == robot
    with store.import_cell(tmp_path / "out", tmp_path / "b.db") as b:
        assert b.robot_name == "myarm" and b.robot() == robot


_f = st.floats(-2.0, 2.0, allow_nan=False, allow_subnormal=False)
_a = st.floats(-3.1, 3.1, allow_nan=False, allow_subnormal=False)


@settings(derandomize=True, max_examples=25, deadline=None)
@given(st.lists(st.tuples(_f, _f, _f, _a, _a, _a), min_size=1, max_size=6),
       st.sampled_from([{"length": "mm", "angle": "deg"}, {"length": "m", "angle": "rad"},
                        {"length": "in", "angle": "deg"}]))
def test_round_trip_property(tmp_path_factory, values, units):
    d = tmp_path_factory.mktemp("rt")
    with store.open(d / "a.db") as a:
        a.set_units(units)
        for i, v in enumerate(values):
            a.save_location(f"L{i}", trans=list(v))
        a.export(d / "out")
        with store.import_cell(d / "out", d / "b.db") as b:
            assert b.description() == a.description()
            for x, y in zip(a.locations(), b.locations()):
                assert x.trans.tobytes() == y.trans.tobytes()


def test_re_export_drops_what_was_deleted(tmp_path):
    with _full_cell(os.fspath(tmp_path / "a.db")) as a:
        a.export(tmp_path / "out")
        a.delete_program("OTHER")
        a.delete_recording("REC1")
        a.export(tmp_path / "out")
    assert not (tmp_path / "out" / "programs" / "OTHER.val").exists()
    assert not (tmp_path / "out" / "recordings" / "REC1.csv").exists()
    with store.import_cell(tmp_path / "out", tmp_path / "b.db") as b:
        assert [p.name for p in b.programs()] == ["PICKPLACE"] and b.recordings() == []


def test_export_refuses_a_folder_that_is_not_an_export(tmp_path):
    (tmp_path / "proj").mkdir()
    (tmp_path / "proj" / "notes.txt").write_text("mine")
    with store.open(tmp_path / "a.db") as a, pytest.raises(CellError, match="not empty"):
        a.export(tmp_path / "proj")
    assert (tmp_path / "proj" / "notes.txt").read_text() == "mine"

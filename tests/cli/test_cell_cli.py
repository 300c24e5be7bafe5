"""armkit cell init|show|points|paths|programs|runs|export|import."""
import json
import os

import numpy as np
import pytest
import yaml

from armkit import store
from armkit.cli import main

YAML = """\
armkit_cell: 1
robot: puma560
units: {length: mm, angle: deg}
locations:
  PICK: [500, 100, 200, 0, 180, 0]
  "#SAFE": [0, 45, -90, 0, 0, 0]
inputs:
  12: [{at: 2.0, "on": true}]
"""


@pytest.fixture
def db(tmp_path):
    return os.fspath(tmp_path / "c.db")


def run(capsys, *argv):
    code = main(list(argv))
    out = capsys.readouterr()
    return code, out.out, out.err


def test_init_show(capsys, db):
    code, out, _ = run(capsys, "cell", "init", "--cell", db, "--robot", "scara")
    assert code == 0 and "created cell" in out and "robot scara" in out
    code, out, _ = run(capsys, "cell", "show", "--cell", db, "--json")
    info = json.loads(out)
    assert info["robot"] == "scara" and info["locations"] == 0 and info["schema"] == 3
    code, _, err = run(capsys, "cell", "init", "--cell", db)
    assert code == 2 and "already an armkit cell" in err


def test_init_refuses_unknown_robot_and_makes_nothing(capsys, tmp_path):
    code, _, err = run(capsys, "cell", "init", "--cell", os.fspath(tmp_path / "n.db"),
                       "--robot", "r2d2")
    assert code == 2 and "unknown robot 'r2d2'" in err
    assert not (tmp_path / "n.db").exists()


def test_init_refuses_a_foreign_file(capsys, tmp_path):
    f = tmp_path / "notes.db"
    f.write_text("my notes")
    code, _, err = run(capsys, "cell", "init", "--cell", os.fspath(f))
    assert code == 2 and "not an armkit cell" in err
    assert f.read_text() == "my notes"


def test_import_points_export(capsys, db, tmp_path):
    src = tmp_path / "cell.yaml"
    src.write_text(YAML)
    code, out, _ = run(capsys, "cell", "import", os.fspath(src), "--cell", db)
    assert code == 0 and "2 locations" in out
    code, out, _ = run(capsys, "cell", "points", "--cell", db, "--mm", "--deg", "--json")
    pts = json.loads(out)["locations"]
    assert pts[0]["name"] == "PICK" and pts[0]["trans"] == [500, 100, 200, 0, 180, 0]
    assert pts[1]["joints"] == [0, 45, -90, 0, 0, 0]
    code, out, _ = run(capsys, "cell", "points", "--cell", db)  # SI by default
    assert "0.5 0.1 0.2 0 3.14159 0" in out
    code, out, _ = run(capsys, "cell", "export", os.fspath(tmp_path / "out"), "--cell", db)
    assert code == 0
    assert yaml.safe_load((tmp_path / "out" / "cell.yaml").read_text()) == yaml.safe_load(YAML)
    # read-only actions accept the YAML or the folder as --cell too
    code, out, _ = run(capsys, "cell", "show", "--cell", os.fspath(tmp_path / "out"), "--json")
    assert json.loads(out)["locations"] == 2


def test_import_validates_with_the_controller(capsys, db, tmp_path):
    src = tmp_path / "bad.yaml"
    src.write_text(YAML + "gripper: {max_gap: -3}\n")
    code, _, err = run(capsys, "cell", "import", os.fspath(src), "--cell", db)
    assert code == 2 and "max_gap" in err
    assert not os.path.exists(db) or store.open(db).locations() == []


def test_import_duplicate_refused_then_replace(capsys, db, tmp_path):
    src = tmp_path / "cell.yaml"
    src.write_text(YAML)
    assert run(capsys, "cell", "import", os.fspath(src), "--cell", db)[0] == 0
    code, _, err = run(capsys, "cell", "import", os.fspath(src), "--cell", db)
    assert code == 2 and "already in" in err
    assert run(capsys, "cell", "import", os.fspath(src), "--cell", db, "--replace")[0] == 0


def test_programs_paths_runs(capsys, db):
    with store.open(db) as c:
        c.set_robot("puma560")
        c.save_location("#A", joints=np.zeros(6) + 0.1)
        c.save_path("PATH1", ["#A", store.PathPoint("#A", 20, 1.5)])
        c.save_program("DEMO", "MOVE #A\n", by="ann", message="first")
        c.save_program("DEMO", "MOVE #A\nDELAY 1\n", by="bob")
        c.save_run(program="DEMO", ok=False, error="line 2, col 1: boom",
                   log=[{"time": 0.5, "line": 1, "instruction": "MOVE #A", "message": "ok"}])
    code, out, _ = run(capsys, "cell", "paths", "--cell", db)
    assert out.strip() == "PATH1: #A, #A @20% +1.5s"
    code, out, _ = run(capsys, "cell", "programs", "--cell", db)
    assert "DEMO" in out and "v2" in out
    code, out, _ = run(capsys, "cell", "programs", "DEMO", "--cell", db, "--version", "1")
    assert out == "MOVE #A\n"
    code, out, _ = run(capsys, "cell", "programs", "DEMO", "--cell", db, "--all-versions",
                       "--json")
    assert [p["version"] for p in json.loads(out)] == [1, 2]
    code, out, _ = run(capsys, "cell", "runs", "--cell", db)
    assert "FAULT" in out and "boom" in out
    code, out, _ = run(capsys, "cell", "runs", "1", "--cell", db)
    assert "line 1: MOVE #A: ok" in out
    code, _, err = run(capsys, "cell", "runs", "7", "--cell", db)
    assert code == 2 and "no run 7" in err


def test_missing_cell(capsys, tmp_path):
    code, _, err = run(capsys, "cell", "show", "--cell", os.fspath(tmp_path / "none.db"))
    assert code == 2 and "no cell at" in err

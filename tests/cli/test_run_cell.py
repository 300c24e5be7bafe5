"""armkit run PROGRAM --cell FILE (YAML or SQLite) and armkit val --cell FILE, end to end."""
import io
import json
import os
from pathlib import Path

import numpy as np
import pytest

from armkit import store
from armkit.cli import main
from armkit.model import robot_from_dict, robot_to_dict
from armkit.models import get

ROOT = Path(__file__).resolve().parents[2]
PNP = os.fspath(ROOT / "examples" / "val" / "pick_and_place.val")
PNP_CELL = os.fspath(ROOT / "examples" / "cells" / "pick_and_place.yaml")
UP = ".PROGRAM UP\n  DEPART 20\n  MOVE A\n  TYPE 'at A'\n.END\n"


def run(capsys, *argv):
    code = main(list(argv))
    out = capsys.readouterr()
    return code, out.out, out.err


def val(capsys, monkeypatch, lines, *argv):
    monkeypatch.setattr("sys.stdin", io.StringIO("".join(f"{x}\n" for x in lines)))
    return run(capsys, "val", "--no-history", *argv)


def test_teach_store_run_and_list_the_runs(capsys, monkeypatch, tmp_path):
    db = os.fspath(tmp_path / "c.db")
    prog = tmp_path / "up.val"
    prog.write_text(UP)
    code, out, _ = val(capsys, monkeypatch, ["DO DMOVE (J1, 20)", "HERE A", f"LOAD {prog}",
                                             "STORE", "QUIT"],
                       "--cell", db, "--robot", "puma560", "--user", "ann")
    assert code == 0 and "A recorded in the cell" in out and "stored UP v1" in out
    code, out, err = run(capsys, "run", os.fspath(prog), "--cell", db, "--json")
    assert code == 0, err
    res = json.loads(out)
    assert res["ok"] and res["run_id"] == 1 and res["typed"][0]["text"] == "at A"
    np.testing.assert_allclose(res["joints_deg"][:3], [20.0, 90.0, -90.0], atol=1e-6)
    # the run is in the cell: the program's version, the log, the trajectory
    code, out, _ = run(capsys, "cell", "runs", "--cell", db, "--json")
    runs = json.loads(out)
    assert [(r["id"], r["program"], r["version"], r["ok"]) for r in runs] == [(1, "UP", 1, True)]
    code, out, _ = run(capsys, "cell", "runs", "1", "--cell", db, "--json")
    one = json.loads(out)
    assert one["robot"] == "puma560" and one["samples"] > 10
    assert [e["instruction"] for e in one["log"]][:2] == ["DEPART 20", "MOVE A"]
    with store.open(db) as c:
        saved = c.run(1)
    assert saved.q.shape == (saved.t.size, 6)
    np.testing.assert_allclose(saved.q[-1], np.radians(res["joints_deg"]), atol=1e-9)
    # by name: the program stored in the cell; the plain listing shows both runs
    code, out, _ = run(capsys, "run", "UP", "--cell", db)
    assert code == 0 and "saved as run 2 of UP" in out
    code, out, _ = run(capsys, "cell", "runs", "--cell", db)
    assert code == 0 and [ln.split()[:4] for ln in out.splitlines()] == [
        ["1", "UP", "v1", "ok"], ["2", "UP", "v1", "ok"]]


def test_a_changed_location_in_the_cell_changes_the_run(capsys, monkeypatch, tmp_path):
    db = os.fspath(tmp_path / "c.db")
    prog = tmp_path / "up.val"
    prog.write_text(UP)
    for j1 in (20, -35):
        val(capsys, monkeypatch, [f"DO DMOVE (J1, {j1})", "HERE A"], "--cell", db)
        code, out, _ = run(capsys, "run", os.fspath(prog), "--cell", db, "--json")
        assert code == 0
        p = json.loads(out)["pose"]
        with store.open(db) as c:
            want = c.location("A").trans
        np.testing.assert_allclose([p["x"], p["y"], p["z"]], want[:3] * 1e3, atol=1e-3)
        assert p["o"] == pytest.approx(j1, abs=1e-6)
    with store.open(db) as c:
        assert [r.program_version for r in c.runs()] == [None, None]   # UP not stored


def test_a_fault_is_saved_a_check_error_is_not(capsys, tmp_path):
    db = os.fspath(tmp_path / "c.db")
    with store.open(db) as c:
        c.set_robot("puma560")
        c.save_location("FAR", trans=[3.0, 0.0, 0.0, 0.0, 0.0, 0.0])
    bad = tmp_path / "far.val"
    bad.write_text("MOVE FAR\n")
    code, out, err = run(capsys, "run", os.fspath(bad), "--cell", db)
    assert code == 1 and "saved as run 1 of MAIN" in out and "unreachable" not in out
    with store.open(db) as c:
        r = c.run(1)
    assert not r.ok and "cannot be reached" in r.error
    broken = tmp_path / "broken.val"
    broken.write_text("MOVE NOWHERE\n")
    code, _, err = run(capsys, "run", os.fspath(broken), "--cell", db)
    assert code == 2 and "undefined location NOWHERE" in err
    with store.open(db) as c:
        assert len(c.runs()) == 1


def test_a_robot_stored_in_the_cell_runs(capsys, tmp_path):
    d = robot_to_dict(get("planar2"))
    d["name"] = "myarm"
    db = os.fspath(tmp_path / "c.db")
    with store.open(db) as c:
        c.set_robot(robot_from_dict(d, "test"))
        c.save_location("#P", joints=np.radians([30.0, 40.0]))
        c.save_program("GO", ".PROGRAM GO\n  MOVE #P\n.END\n")
    code, out, err = run(capsys, "run", "GO", "--cell", db, "--json")
    assert code == 0, err
    np.testing.assert_allclose(json.loads(out)["joints_deg"], [30.0, 40.0], atol=1e-6)
    with store.open(db) as c:
        (info,) = c.runs()
    assert (info.program, info.program_version, info.robot) == ("GO", 1, "myarm")


def test_yaml_cell_runs_but_saves_nothing(capsys):
    code, out, err = run(capsys, "run", PNP, "--cell", PNP_CELL, "--json")
    assert code == 0, err
    res = json.loads(out)
    assert res["ok"] and res["run_id"] is None


def test_planar2_without_a_cell(capsys, tmp_path):
    prog = tmp_path / "p.val"
    prog.write_text("DMOVE (J1, 30)\nDMOVE (J2, -45)\n")
    code, out, err = run(capsys, "run", os.fspath(prog), "--robot", "planar2", "--json")
    assert code == 0, err
    np.testing.assert_allclose(json.loads(out)["joints_deg"], [30.0, 45.0], atol=1e-6)


def test_val_creates_a_missing_cell(capsys, monkeypatch, tmp_path):
    db = os.fspath(tmp_path / "new.db")
    code, out, _ = val(capsys, monkeypatch, ["HERE #HOME", "LISTL"], "--cell", db,
                       "--robot", "scara")
    assert code == 0 and "robot scara, cell" in out and "#HOME  #" in out
    with store.open(db) as c:
        assert c.robot_name == "scara" and c.has_location("#HOME")

"""``armkit ik``: exit codes, units, JSON."""
from __future__ import annotations

import json

import numpy as np

from armkit.cli import main
from armkit.models import get


def _json(capsys, argv):
    rc = main(argv)
    return rc, json.loads(capsys.readouterr().out)


def test_puma_all_json_deg(capsys):
    puma = get("puma560")
    q = np.array([0.3, 0.5, -2.0, 0.1, -0.4, 0.2])
    from armkit.spatial import r2rpy

    T = puma.fk(q)
    rpy = np.degrees(r2rpy(T[:3, :3]))
    argv = ["ik", "puma560", *map(repr, T[:3, 3].tolist()), *map(repr, rpy.tolist()), "--deg",
            "--all", "--json"]
    rc, out = _json(capsys, argv)
    assert rc == 0 and out["robot"] == "puma560" and len(out["results"]) == 8
    hit = next(r for r in out["results"] if r["config"] == ["ABOVE", "NOFLIP", "RIGHTY"])
    np.testing.assert_allclose(hit["q"], np.degrees(q), atol=1e-7)
    assert hit["ok"] and hit["status"] == "SOLVED"


def test_config_and_mm(capsys):
    rc, out = _json(capsys, ["ik", "planar2", "1000", "1000", "0", "--mm", "--deg",
                             "--config", "ABOVE", "--json"])
    assert rc == 0
    (r,) = out["results"]
    np.testing.assert_allclose(r["q"], [90.0, -90.0], atol=1e-9)


def test_out_of_reach_exit_1(capsys):
    rc = main(["ik", "planar2", "2.5", "0", "0"])
    out = capsys.readouterr().out
    assert rc == 1 and "0.500 m beyond the reach of planar2" in out
    assert main(["ik", "planar2", "2.5", "0", "0", "--all"]) == 1


def test_bad_input_exit_2(capsys):
    assert main(["ik", "puma560", "0.5", "0.2"]) == 2
    assert main(["ik", "puma560", "0.5", "0.2", "0.3", "0", "0", "0", "--config", "SIDEWAYS"]) == 2
    assert main(["ik", "nosuchrobot", "0", "0", "0"]) == 2
    assert "error" in capsys.readouterr().err


def test_position_only_for_an_oriented_arm(capsys):
    rc, out = _json(capsys, ["ik", "panda", "0.5", "0.0", "0.4", "--json"])
    assert rc == 0 and out["position_only"] and out["results"][0]["task"] == ["x", "y", "z"]
    q = np.array(out["results"][0]["q"])
    np.testing.assert_allclose(get("panda").fk(q)[:3, 3], [0.5, 0, 0.4], atol=1e-9)


def test_text_output(capsys):
    assert main(["ik", "elbow3", "0.3", "0.2", "0.7", "--all"]) == 0
    text = capsys.readouterr().out
    assert text.count("SOLVED") == 4 and "RIGHTY" in text and "LEFTY" in text


def test_planar_arm_takes_x_y(capsys):
    rc, out = _json(capsys, ["ik", "planar2", "1", "1", "--json"])
    assert rc == 0 and out["ok"]
    q = np.array(out["results"][0]["q"])
    np.testing.assert_allclose(get("planar2").fk(q)[:2, 3], [1.0, 1.0], atol=1e-12)
    rc3, out3 = _json(capsys, ["ik", "planar2", "1", "1", "0", "--json"])
    assert out3["results"] == out["results"]


def test_spatial_arm_still_needs_z(capsys):
    assert main(["ik", "puma560", "1", "1"]) == 2
    assert "x y z" in capsys.readouterr().err


def test_deg_output_is_all_degrees(capsys):
    assert main(["ik", "puma560", "0.4", "-0.15", "0.8", "0", "180", "0", "--deg", "--all"]) == 0
    out = capsys.readouterr().out
    assert "is outside its limits" in out and " rad" not in out and "-0.000000" not in out
    rc, js = _json(capsys, ["ik", "puma560", "0.4", "-0.15", "0.8", "0", "180", "0", "--deg",
                            "--all", "--json"])
    msgs = [r["message"] for r in js["results"] if r["status"] == "JOINT_LIMITS"]
    assert msgs and all(m.endswith("deg") for m in msgs)

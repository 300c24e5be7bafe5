"""Robot model: DH validation, frozen-ness, files, the zoo."""
from __future__ import annotations

import math

import numpy as np
import pytest

import armkit
from armkit import Robot, models
from armkit.errors import (DHTableError, NonFiniteError, RobotFileError, ShapeError,
                           UnknownNameError)

ROW = {"joint": "R", "a": 1.0, "alpha": 0.0, "d": 0.0, "theta": 0.0}


def test_from_dh_defaults_and_fields():
    r = Robot.from_dh([ROW, {**ROW, "qlim": (-1, 1), "qd_max": 2.0, "mass": 3.0,
                             "com": (0.1, 0, 0), "G": 50, "Tc": (0.1, -0.2)}], name="x")
    assert r.n == 2 and r.name == "x"
    assert r.qlim.shape == (2, 2) and r.qlim[1].tolist() == [-1, 1]
    assert r.links[0].G == 1.0 and r.links[0].mass == 0.0
    assert r.links[1].Tc == (0.1, -0.2)
    assert "ready" in r.poses


@pytest.mark.parametrize("row, msg", [
    ({**ROW, "joint": "Q"}, "unknown joint type"),
    ({"joint": "R", "a": 1, "alpha": 0, "theta": 0}, "missing field 'd'"),
    ({**ROW, "a": float("nan")}, "must be finite"),
    ({**ROW, "qlim": (1, -1)}, "lo <= hi"),
    ({**ROW, "com": (1, 2)}, "shape"),
    ({**ROW, "inertia": [[1, 2, 0], [0, 1, 0], [0, 0, 1]]}, "symmetric"),
    ({**ROW, "wheels": 4}, "unknown field"),
    ({**ROW, "G": 0}, "non-zero"),
])
def test_bad_rows(row, msg):
    with pytest.raises(DHTableError, match=msg):
        Robot.from_dh([row])


def test_bad_robot_inputs():
    with pytest.raises(ValueError):
        Robot.from_dh([])
    with pytest.raises(ValueError):
        Robot.from_dh([ROW], convention="sideways")
    with pytest.raises(ShapeError):
        Robot.from_dh([ROW], base=np.eye(3))


def test_robot_is_frozen_and_stores_no_state():
    r = models.get("puma560")
    with pytest.raises(AttributeError):
        r.name = "x"  # type: ignore[misc]
    with pytest.raises(ValueError):
        r.qlim[0, 0] = 5
    before = r.fk(np.zeros(6)).copy()
    r.fk(np.ones(6))
    assert np.array_equal(r.fk(np.zeros(6)), before)
    assert not any(k in dir(r) for k in ("q", "qd", "state"))


def test_within_limits_single_and_batch():
    r = models.get("puma560")
    assert r.within_limits(r.pose("ready"))
    Q = np.zeros((3, 6))
    Q[1, 1] = math.radians(230)
    assert r.within_limits(Q).tolist() == [True, False, True]
    with pytest.raises(NonFiniteError):
        r.within_limits([np.nan] * 6)


def test_zoo_names_and_descriptions():
    names = models.names()
    for n in ("planar2", "cylindrical3", "cartesian3", "spherical3", "scara", "elbow3",
              "elbow3_offset", "puma560", "stanford", "panda"):
        assert n in names
        r = models.get(n)
        assert r.description and "ready" in r.poses and r.within_limits(r.pose("ready"))
        assert np.all(np.isfinite(r.qd_max)) and np.all(np.isfinite(r.qdd_max))
    with pytest.raises(UnknownNameError, match="the zoo has"):
        models.get("wall-e")
    assert models.get("panda").convention == "modified"
    assert models.get("planar2").gravity.tolist() == [0, -9.81, 0]


@pytest.mark.parametrize("name", models.names())
@pytest.mark.parametrize("ext, units", [(".yaml", ("m", "rad")), (".toml", ("mm", "deg")),
                                        (".yml", ("mm", "rad"))])
def test_robot_files_round_trip(tmp_path, name, ext, units):
    from armkit.model.files import save_robot

    r = models.get(name)
    path = tmp_path / f"r{ext}"
    save_robot(r, path, length=units[0], angle=units[1])
    back = armkit.load_robot(path)
    q = r.pose("ready")
    assert np.allclose(back.fk(q), r.fk(q), atol=1e-12)
    assert back.n == r.n and back.convention == r.convention and back.family == r.family
    for a, b in zip(back.links, r.links):
        for f in ("a", "d", "alpha", "theta", "mass", "Jm", "G", "B"):
            assert math.isclose(getattr(a, f), getattr(b, f), rel_tol=1e-12, abs_tol=1e-15)
    if units == ("m", "rad"):
        assert back == r  # lossless in SI


def test_robot_file_errors(tmp_path):
    p = tmp_path / "bad.yaml"
    p.write_text("armkit_robot: 1\nname: x\nlinks: [{joint: R, a: 1, alpha: 0, d: 0, theta: 0}]\n")
    with pytest.raises(RobotFileError, match="must state its units"):
        armkit.load_robot(p)
    p.write_text("name: x\n")
    with pytest.raises(RobotFileError, match="not an armkit robot file"):
        armkit.load_robot(p)
    p.write_text("armkit_robot: 1\nunits: {length: m, angle: deg}\nlinks:\n"
                 "  - {joint: Z, a: 1, alpha: 0, d: 0, theta: 0}\n")
    with pytest.raises(RobotFileError, match="unknown joint type"):
        armkit.load_robot(p)
    p.write_text(": : :")
    with pytest.raises(RobotFileError, match="not valid YAML"):
        armkit.load_robot(p)
    with pytest.raises(RobotFileError, match="end in .yaml"):
        armkit.load_robot(tmp_path / "robot.json")
    with pytest.raises(RobotFileError, match="cannot read"):
        armkit.load_robot(tmp_path / "missing.yaml")


def test_degree_file_is_converted():
    r = models.get("puma560")
    assert r.links[0].alpha == math.pi / 2
    assert math.isclose(r.qlim[1, 1], math.radians(225))


def test_display():
    text = models.get("cylindrical3").describe()
    assert "Table 11.4" in text and "q2*" in text
    assert "<table>" in models.get("puma560")._repr_html_()


def test_import_is_light():
    import subprocess
    import sys

    code = ("import sys, armkit; armkit.models.get('puma560'); "
            "bad = [m for m in ('matplotlib', 'sympy', 'numba') if m in sys.modules]; "
            "print(','.join(bad))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True).stdout.strip()
    assert out == ""

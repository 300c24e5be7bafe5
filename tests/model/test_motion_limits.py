"""An arm built from a DH table without speed limits can be programmed: the controller uses
armkit's stated defaults and says so once, in the run log and in ``armkit show``."""
from __future__ import annotations

import numpy as np
import pytest

import armkit.val
from armkit import Robot
from armkit.cli import main
from armkit.model import motion_limits
from armkit.model.limits import DEFAULT_QD_MAX, DEFAULT_QDD_MAX
from armkit.models import get

ROWS = [{"joint": "R", "a": 0.4, "alpha": 0, "d": 0.3, "theta": 0},
        {"joint": "R", "a": 0.3, "alpha": 0, "d": 0, "theta": 0, "qd_max": 2.0},
        {"joint": "P", "a": 0, "alpha": 0, "theta": 0, "qlim": (0, 0.2)}]


def test_defaults_fill_only_missing_limits():
    arm = Robot.from_dh(ROWS, name="mine")
    lim = motion_limits(arm)
    assert lim.qd_max.tolist() == [DEFAULT_QD_MAX["R"], 2.0, DEFAULT_QD_MAX["P"]]
    assert lim.qdd_max.tolist() == [DEFAULT_QDD_MAX["R"], DEFAULT_QDD_MAX["R"],
                                    DEFAULT_QDD_MAX["P"]]
    assert lim.defaulted == (1, 2, 3)
    assert np.isinf(arm.qd_max[0])              # the model keeps what it was given
    puma = get("puma560")
    assert motion_limits(puma).defaulted == () and motion_limits(puma).note() == ""
    np.testing.assert_array_equal(motion_limits(puma).qd_max, puma.qd_max)


def test_val_moves_an_arm_without_limits_and_says_so_once():
    arm = Robot.from_dh(ROWS[:2], name="mine")
    r = armkit.val.run("DMOVE (J1, 30)\nDMOVE (J2, -45)\nDMOVE (J1, -30)", robot=arm)
    assert r.ok, r.error
    np.testing.assert_allclose(np.degrees(r.q), [0.0, -45.0], atol=1e-9)
    notes = [e for e in r.log if "armkit's defaults" in e.message]
    assert len(notes) == 1 and notes[0].time == 0.0 and "J1" in notes[0].message
    # DMOVE is relative. J1 30 deg at the defaults 1 rad/s, 2 rad/s^2: a trapezoid of
    # d/v + v/a; J2 45 deg at its own 2 rad/s (default 2 rad/s^2): a triangle 2 sqrt(d/a)
    d1, d2 = np.radians(30.0), np.radians(45.0)
    expected = 2 * (d1 / 1.0 + 1.0 / 2.0) + 2 * np.sqrt(d2 / 2.0)
    assert r.time == pytest.approx(expected, abs=0.05)


def test_show_states_the_defaults(tmp_path, capsys):
    path = tmp_path / "mine.yaml"
    Robot.from_dh(ROWS, name="mine").save(str(path))
    assert main(["show", str(path)]) == 0
    out = capsys.readouterr().out
    assert "J1, J3 have no speed limits" in out and "0.25 m/s" in out
    assert "J1, J2, J3 have no acceleration limits" in out
    assert main(["show", "puma560"]) == 0
    assert "armkit's defaults" not in capsys.readouterr().out

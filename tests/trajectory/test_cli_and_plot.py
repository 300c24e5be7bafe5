"""``armkit traj ...`` and the trajectory figures (headless)."""
from __future__ import annotations

import json

import numpy as np
import pytest

from armkit.cli import main


def test_cli_cubic_table(capsys):
    assert main(["traj", "cubic", "--q0", "30", "--qf", "75", "--tf", "5", "--dt", "1"]) == 0
    out = capsys.readouterr().out
    assert "[30.0, 0.0, 5.4, -0.72]" in out
    rows = [line.split() for line in out.splitlines()[3:]]
    assert [round(float(r[1]), 2) for r in rows] == [30.0, 34.68, 45.84, 59.16, 70.32, 75.0]


def test_cli_json_vector_and_negative_values(capsys):
    assert main(["traj", "quintic", "--q0", "0", "-1", "--qf", "2", "-3", "--tf", "2",
                 "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["kind"] == "quintic" and data["duration"] == 2.0
    assert np.array(data["q"]).shape == (11, 2)
    np.testing.assert_allclose(data["q"][-1], [2.0, -3.0])
    assert np.array(data["coefficients"]).shape == (2, 6)


def test_cli_lspb_blend_and_error_exit(capsys):
    assert main(["traj", "lspb", "--q0", "30", "--qf", "70", "--tf", "5", "--velocity",
                 "10", "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["blend_time"] == 1.0
    assert main(["traj", "lspb", "--q0", "30", "--qf", "70", "--tf", "5", "--velocity",
                 "20"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "outside" in err[0] and "(8, 16]" in err[0]


def test_cli_bad_number_exits_2(capsys):
    assert main(["traj", "cubic", "--q0", "x", "--qf", "1", "--tf", "1"]) == 2
    assert "expected a number" in capsys.readouterr().err


def test_cli_trapezoid_scurve_via_and_plot(tmp_path, capsys):
    assert main(["traj", "trapezoid", "--q0", "20", "30", "--qf", "40", "80", "--vmax", "10",
                 "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["duration"] == 5.0
    np.testing.assert_allclose(d["qd"][3], [4.0, 10.0])
    png = tmp_path / "s.png"
    assert main(["traj", "scurve", "--q0", "0", "--qf", "10", "--vmax", "2", "--amax", "1",
                 "--jmax", "1", "--plot", str(png)]) == 0
    assert png.stat().st_size > 1000 and "duration 8 s" in capsys.readouterr().out
    assert main(["traj", "via", "--points", "30", "75", "105", "--times", "0", "5", "8",
                 "--velocities", "0", "0", "0", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert round(d["coefficients"][1][3], 3) == -2.222


def test_joint_profiles_figure(tmp_path):
    from armkit.plot.trajectory import joint_profiles
    from armkit.trajectory import lspb

    fig = joint_profiles(lspb([0.0, 1.0], [2.0, -1.0], 2.0), jerk=True, labels=["a", "b"],
                         path=str(tmp_path / "p.png"))
    assert len(fig.axes) == 4 and (tmp_path / "p.png").exists()
    line = fig.axes[2].lines[0]
    # the acceleration step at the blend is drawn as a step
    y = np.asarray(line.get_ydata())
    assert y.max() == pytest.approx(2.25) and y.min() == pytest.approx(-2.25)  # 4.5 D / tf^2


def test_arm_paths_figure():
    import armkit
    from armkit.plot.trajectory import arm_paths

    fig = arm_paths(armkit.models.get("planar2"), [20, 30], [40, 80], vmax=10, deg=True)
    tip = np.column_stack(fig.axes[0].lines[0].get_data())
    robot = armkit.models.get("planar2")
    np.testing.assert_allclose(tip[0], robot.fk(np.radians([20, 30]))[:2, 3], atol=1e-12)
    np.testing.assert_allclose(tip[-1], robot.fk(np.radians([40, 80]))[:2, 3], atol=1e-12)


def test_cli_line_ok_and_no_solution(capsys):
    assert main(["traj", "line", "puma560", "--q0", "46", "34", "11", "17", "40", "-11",
                 "--deg", "--to", "0.25", "-0.06", "1.25", "--duration", "1", "--dt", "0.1",
                 "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["ok"] and len(d["t"]) == 11 and d["max_deviation"] < 1e-4
    np.testing.assert_allclose(d["q"][0], [46, 34, 11, 17, 40, -11], atol=1e-9)
    assert main(["traj", "line", "puma560", "--q0", "46", "34", "11", "17", "40", "-11",
                 "--deg", "--to", "3", "0", "1", "--duration", "1", "--dt", "0.1"]) == 1
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("armkit: no solution: straight line fails")
    assert main(["traj", "line", "puma560", "--to", "1", "2", "--duration", "1"]) == 2


def test_arm_paths_has_the_cartesian_panel():
    import armkit
    from armkit.plot.trajectory import arm_paths

    robot = armkit.models.get("planar2")
    fig = arm_paths(robot, [20, 30], [40, 80], vmax=10, deg=True)
    assert [ax.get_title() for ax in fig.axes][2] == "Cartesian straight line"
    tip = np.column_stack(fig.axes[2].lines[0].get_data())
    a, b = tip[0], tip[-1]
    u, v = tip - a, b - a
    off = np.abs(u[:, 0] * v[1] - u[:, 1] * v[0]) / np.linalg.norm(v)
    assert off.max() < 1e-2                       # a straight line (to the sampling step)

"""armkit workspace / resolution / repeatability on the command line."""
from __future__ import annotations

import io
import json
import math

import pytest

from armkit.cli import main
from armkit.cli.metrics import Progress


def run(capsys, *argv):
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def test_workspace_json_and_plot(capsys, tmp_path):
    png = tmp_path / "env.png"
    code, out, _ = run(capsys, "workspace", "cylindrical3", "--samples", "40000", "--compare",
                       "--plot", str(png), "--json")
    assert code == 0
    d = json.loads(out)
    assert d["reach_horizontal"] == pytest.approx(0.8, abs=2e-3)
    assert d["stroke_vertical"] == pytest.approx(1.0, abs=2e-3)
    assert d["analytic"]["volume"] == pytest.approx(math.pi * 0.6)
    assert d["samples"] == 40000
    assert png.stat().st_size > 10_000


def test_workspace_text_in_mm(capsys):
    code, out, _ = run(capsys, "workspace", "planar2", "--samples", "20000", "--mm",
                       "--voxel", "50")
    assert code == 0
    assert "horizontal reach" in out and " mm" in out
    line = next(s for s in out.splitlines() if "horizontal reach" in s)
    assert float(line.split()[2]) == pytest.approx(2000.0, abs=1.0)


def test_resolution_table_and_tool_point(capsys):
    code, out, _ = run(capsys, "resolution", "cylindrical3", "--bits", "10", "--json")
    assert code == 0
    d = json.loads(out)
    assert [j["step"] for j in d["joints"]] == pytest.approx(
        [2 * math.pi / 1024, 1 / 1024, 0.6 / 1024])
    dT = math.sqrt((0.6 / 1024) ** 2 + (0.8 * 2 * math.pi / 1024) ** 2 + (1 / 1024) ** 2)
    assert d["tool"]["worst"] == pytest.approx(dT, rel=1e-9)
    code, out, _ = run(capsys, "resolution", "puma560", "--bits", "10", "--over", "turn",
                       "--slots", "4", "--gear", "62.6", "--deg", "--samples", "500")
    assert code == 0 and "10 bits/turn n=4 z=62.6" in out and "worst" in out


def test_repeatability_from_joint_values(capsys, tmp_path):
    png = tmp_path / "rep.png"
    code, out, _ = run(capsys, "repeatability", "puma560", "--q", "0", "45", "-180", "0", "45",
                       "0", "--deg", "--bits", "12", "--sigma", "0.01", "--trials", "200",
                       "--mm", "--json", "--plot", str(png))
    assert code == 0
    d = json.loads(out)
    assert d["trials"] == 200 and d["bits"] == [12] * 6
    assert 0 < d["repeatability"] < 2.0 and d["RP"] == pytest.approx(
        d["l_mean"] + 3 * d["S_l"])
    assert d["q"] == pytest.approx([0, 45, -180, 0, 45, 0])
    assert png.stat().st_size > 10_000
    code, out, _ = run(capsys, "repeatability", "cartesian3", "--q", "0.5", "0.5", "0.5",
                       "--bits", "8", "--sigma", "0")
    assert code == 0 and "repeatability +-r_p     0 m" in out


def test_repeatability_from_a_pose(capsys):
    pytest.importorskip("armkit.kinematics.ik")
    code, out, _ = run(capsys, "repeatability", "cylindrical3", "--pose", "0.5", "0", "1.0",
                       "--bits", "10", "--sigma", "1e-4", "--json")
    assert code == 0
    assert json.loads(out)["D"] == pytest.approx([0.5, 0, 1.0], abs=1e-9)


@pytest.mark.parametrize("argv", [
    ["resolution", "r2d2", "--bits", "8"],
    ["resolution", "cartesian3", "--bits", "1.5"],
    ["resolution", "cartesian3", "--bits", "8", "8"],
    ["workspace", "planar2", "--samples", "0"],
    ["workspace", "panda", "--point", "wrist", "--samples", "10"],
    ["workspace", "puma560", "--compare", "--samples", "10"],
    ["repeatability", "cartesian3", "--bits", "8", "--sigma", "0"],
    ["repeatability", "cartesian3", "--q", "1", "2", "--bits", "8", "--sigma", "0"],
    ["repeatability", "cartesian3", "--q", "0", "0", "0", "--bits", "8", "--sigma", "-1"],
    ["repeatability", "cartesian3", "--pose", "1", "2", "--bits", "8", "--sigma", "0"],
])
def test_bad_input_exits_2(capsys, argv):
    code, out, err = run(capsys, *argv)
    assert code == 2 and "error" in err and out == ""


def test_unreachable_pose_exits_1(capsys):
    pytest.importorskip("armkit.kinematics.ik")
    code, _, err = run(capsys, "repeatability", "cylindrical3", "--pose", "5", "0", "1",
                       "--bits", "10", "--sigma", "0")
    assert code == 1 and "no solution" in err


def test_progress_bar_only_after_the_delay():
    s = io.StringIO()
    bar = Progress("job", delay=10.0, stream=s)
    bar(5, 10)
    bar.close()
    assert s.getvalue() == ""
    s = io.StringIO()
    bar = Progress("job", delay=0.0, stream=s)
    bar(10, 10)
    bar.close()
    assert "job [" in s.getvalue() and "100.0%" in s.getvalue() and s.getvalue().endswith("\n")


def test_help_of_each_command(capsys):
    for cmd in ("workspace", "resolution", "repeatability"):
        with pytest.raises(SystemExit) as e:
            main([cmd, "--help"])
        assert e.value.code == 0
        assert "--json" in capsys.readouterr().out

"""What a newcomer meets on the first day: the README's commands run as written, and the usual
mistakes (degrees without --deg, millimetres without --mm, no --cell, --all on an arm
without a closed form) get a message that says what to do."""
from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

from armkit.cli import command_modules, main

ROOT = Path(__file__).resolve().parents[2]
EX = ROOT / "examples"


def test_python_dash_m_armkit_runs_the_cli():
    env = {**os.environ, "PYTHONPATH": str(ROOT / "src")}
    p = subprocess.run([sys.executable, "-m", "armkit", "robots"], capture_output=True,
                       text=True, env=env, timeout=300, check=False)
    assert p.returncode == 0, p.stderr
    assert "puma560" in p.stdout


@pytest.mark.parametrize("command", sorted(command_modules()))
def test_help_shows_no_rest_markup(command, capsys):
    words = command.split()
    with pytest.raises(SystemExit) as e:
        main([*words, "--help"])
    assert e.value.code == 0
    out = capsys.readouterr().out
    assert "``" not in out and ":func:" not in out, out


def test_fk_in_degrees_without_deg_names_the_joints_and_the_flag(capsys):
    assert main(["fk", "puma560", "0", "90", "-90", "0", "0", "0"]) == 0
    out = capsys.readouterr().out
    assert "joint 2 = 90 rad is outside its limits" in out
    assert "did you mean --deg?" in out
    assert main(["fk", "puma560", "0", "90", "-90", "0", "0", "0", "--deg"]) == 0
    assert "note:" not in capsys.readouterr().out


def test_fk_in_millimetres_without_mm_names_the_flag(capsys):
    assert main(["fk", "scara", "0", "0", "100", "0"]) == 0
    out = capsys.readouterr().out
    assert "joint 3 = 100 m is outside its limits" in out and "did you mean --mm?" in out


def test_ik_in_millimetres_without_mm_names_the_flag(capsys):
    assert main(["ik", "puma560", "400", "200", "300", "0", "180", "0", "--deg"]) == 1
    assert "did you mean --mm?" in capsys.readouterr().out
    assert main(["ik", "puma560", "400", "200", "300", "0", "180", "0", "--deg",
                 "--all"]) == 1
    assert "did you mean --mm?" in capsys.readouterr().out


def test_ik_in_degrees_without_deg_names_the_flag(capsys):
    # 180 rad is a valid angle, so this solves: the note says how it was read
    assert main(["ik", "puma560", "0.4", "0.2", "0.3", "0", "180", "0"]) == 0
    assert "did you mean --deg?" in capsys.readouterr().out
    assert main(["ik", "puma560", "0.4", "0.2", "0.3", "0", "3.1416", "0"]) == 0
    assert "note:" not in capsys.readouterr().out


def test_ik_all_on_an_arm_without_closed_form_says_drop_all(capsys):
    assert main(["ik", "panda", "0.4", "0.2", "0.5", "0", "3.1416", "0", "--all"]) == 2
    err = capsys.readouterr().err
    assert "drop --all" in err and "robot.ik" not in err


def test_show_of_a_urdf_robot_says_only_acceleration_is_defaulted(capsys):
    # the URDF gives velocity limits (shown in the table), not accelerations
    assert main(["show", "kr16"]) == 0
    out = capsys.readouterr().out
    assert "no acceleration limits" in out and "speed/acceleration" not in out


def test_run_without_cell_says_where_locations_come_from(capsys):
    prog = str(EX / "val" / "pick_and_place.val")
    for cmd in (["run", prog], ["check", prog], ["export", prog, "--to", "krl"]):
        assert main(cmd) == 2
        err = capsys.readouterr().err
        assert "undefined location INTER" in err and "no --cell given" in err, cmd
    cell = str(EX / "cells" / "pick_and_place.yaml")
    assert main(["run", "nowhere.val", "--cell", cell]) == 2
    assert "no --cell" not in capsys.readouterr().err


def test_run_summary_counts_one_instruction(tmp_path, capsys):
    prog = tmp_path / "one.val"
    prog.write_text("DELAY 0.5\n")
    assert main(["run", str(prog)]) == 0
    assert "(simulated), 1 instruction\n" in capsys.readouterr().out


def test_check_prints_no_negative_zero(capsys):
    # fixtures.val sets the block down on the table: a clearance of -1e-8 m or so
    code = main(["check", str(EX / "val" / "fixtures.val"), "--cell",
                 str(EX / "cells" / "fixtures.yaml")])
    out = capsys.readouterr().out
    assert code == 0
    assert "-0.0 mm" not in out and "0.0 mm" in out


def test_a_misspelt_robot_gets_a_suggestion(capsys):
    assert main(["fk", "pumma560", "0", "0", "0", "0", "0", "0"]) == 2
    err = capsys.readouterr().err
    assert "did you mean puma560?" in err and len(err.strip().splitlines()) == 1


def test_import_urdf_missing_mesh_advice_names_the_flags(tmp_path, capsys):
    pytest.importorskip("yourdfpy")
    urdf = ROOT / "src" / "armkit" / "models" / "data" / "urdf" / "ur5" / "ur5_robot.urdf"
    assert main(["import-urdf", str(urdf), "-o", str(tmp_path / "ur5.yaml")]) == 2
    err = capsys.readouterr().err
    assert "--collision-only" in err and "--no-meshes" in err
    assert "meshes=False" not in err and "package_dirs=" not in err


def test_show_prints_no_round_off_and_names_the_joint_units(capsys):
    assert main(["show", "ur5"]) == 0
    out = capsys.readouterr().out
    assert "e-10" not in out and "e-1" not in out.split("ready pose")[0]
    assert "qlim (deg)" in out and "qd_max (deg/s)" in out
    assert main(["show", "scara"]) == 0
    assert "qd_max (deg/s | m/s)" in capsys.readouterr().out


def test_reach_plot_labels_do_not_overlap():
    # armkit study reach --plot: the first slice's colour-bar label ran into the second
    # slice's y label (a few pixels apart); a tenth of an inch between them reads well
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from armkit.models import get
    from armkit.plot.studies import plot_reachability
    from armkit.studies import reachability

    m = reachability(get("cylindrical3"), voxel=0.2, bounds=((-1, 1), (-1, 1), (0, 2)))
    fig = plot_reachability(m)
    try:
        fig.canvas.draw()
        r = fig.canvas.get_renderer()
        plots = [ax for ax in fig.axes if ax.get_title()]
        bars = [ax for ax in fig.axes if not ax.get_title()]
        label_of_bar = bars[0].yaxis.label.get_window_extent(r)
        label_of_next = plots[1].yaxis.label.get_window_extent(r)
        gap = label_of_next.x0 - label_of_bar.x1
        assert gap >= 0.1 * fig.dpi, (label_of_bar, label_of_next)
    finally:
        plt.close(fig)


def test_a_run_of_an_unstored_program_shows_no_python_none(tmp_path, capsys):
    db = str(tmp_path / "c.db")
    prog = tmp_path / "one.val"
    prog.write_text("DELAY 0.1\n")
    assert main(["cell", "init", "--cell", db]) == 0
    assert main(["run", str(prog), "--cell", db]) == 0
    capsys.readouterr()
    assert main(["cell", "runs", "1", "--cell", db]) == 0
    out = capsys.readouterr().out
    assert "None" not in out and out.startswith("run 1: MAIN v- on puma560: ok")


def test_teach_joints_beyond_the_limits_is_a_refused_motion(tmp_path):
    # docs/teach.md: a refused motion prints FAULT, the script goes on, exit status 1
    env = {**os.environ, "PYTHONPATH": str(ROOT / "src")}
    code = "import sys; from armkit.cli import main; sys.exit(main(sys.argv[1:]))"
    p = subprocess.run([sys.executable, "-c", code, "teach", "puma560", "--cell",
                        str(tmp_path / "c.db")], input="joints 0 300 -90 0 0 0\nhere A\n",
                       capture_output=True, text=True, env=env, timeout=600, check=False)
    assert p.returncode == 1, p.stderr
    assert p.stdout.startswith("FAULT JOINT_LIMIT") and "A taught" in p.stdout


def test_run_animation_tick_labels_do_not_run_together():
    # armkit run --animate: a 6 x 5.6 inch frame at 80 dpi; the x tick labels of the 3D
    # view ran into each other ("-0.8-0.6-0.4-0.2") at matplotlib's default density
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from armkit.models import get
    from armkit.plot.animate import _Scene

    puma = get("puma560")
    scene = _Scene(puma, puma.pose("ready"), view="3d", title=None, gripper=None,
                   size=(6.0, 5.6), dpi=80, trace=False, path_xyz=None, elev=25.0,
                   azim=-60.0)
    try:
        scene.fig.canvas.draw()
        r = scene.fig.canvas.get_renderer()
        for axis in (scene.ax.xaxis, scene.ax.yaxis, scene.ax.zaxis):
            lo, hi = sorted(axis.get_view_interval())
            boxes = [t.label1.get_window_extent(r) for t in axis.get_major_ticks()
                     if t.label1.get_text() and lo <= t.get_loc() <= hi]
            clash = [(a, b) for a, b in zip(boxes, boxes[1:]) if a.overlaps(b)]
            assert len(boxes) >= 3 and not clash, clash
    finally:
        plt.close(scene.fig)


@pytest.mark.parametrize("argv,flag", [
    (["ik", "puma560", "0.4", "0.2", "0.3", "0", "3.1416", "0", "--q0", "0", "0", "0"],
     "--q0"),
    (["simulate", "puma560", "--target", "0", "0"], "--target"),
    (["traj", "line", "puma560", "--q0", "1", "2", "--to", "0.3", "0", "1", "--duration",
      "1"], "--q0")])
def test_a_wrong_number_of_joint_values_names_the_option(argv, flag, capsys):
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert f"{flag}: puma560 has 6 joints; got" in err


def test_a_fault_is_said_once(tmp_path, capsys):
    cell = tmp_path / "far.yaml"
    cell.write_text("armkit_cell: 1\nrobot: puma560\nunits: {length: mm, angle: deg}\n"
                    "locations:\n  FAR: [2500, 0, 500, 0, 180, 0]\n")
    prog = tmp_path / "far.val"
    prog.write_text("MOVE FAR\n")
    assert main(["run", str(prog), "--cell", str(cell)]) == 1
    cap = capsys.readouterr()
    both = cap.out + cap.err
    assert both.count("cannot be reached") == 1, both
    assert "armkit: fault: line 1" in cap.err and cap.out.startswith("fault in 0.00 s")


def test_repeatability_gives_every_length_its_unit(capsys):
    assert main(["repeatability", "puma560", "--q", "0", "45", "-180", "0", "45", "0",
                 "--deg", "--bits", "12", "--sigma", "0.005", "--mm", "--trials", "5"]) == 0
    out = capsys.readouterr().out
    import re

    for label in ("|A - D| =", "half-count bound", "(l =", "S_l ="):
        assert re.search(re.escape(label) + r" [-0-9.e]+ mm", out), (label, out)


def test_study_says_where_its_plot_went(tmp_path, capsys):
    png = tmp_path / "reach.png"
    assert main(["study", "reach", "planar2", "--voxel", "0.5", "--plot", str(png)]) == 0
    assert f"plot written to {png}" in capsys.readouterr().out and png.exists()


def test_configuration_labels_read_shoulder_elbow_wrist_everywhere(tmp_path, capsys):
    # as armkit ik and VAL write them (RIGHTY ABOVE NOFLIP), not sorted alphabetically
    db = str(tmp_path / "c.db")
    env = {**os.environ, "PYTHONPATH": str(ROOT / "src")}
    code = "import sys; from armkit.cli import main; sys.exit(main(sys.argv[1:]))"
    p = subprocess.run([sys.executable, "-c", code, "teach", "puma560", "--cell", db],
                       input="joints 20 30 -150 10 60 0\nhere PICK\nshow\n",
                       capture_output=True, text=True, env=env, timeout=600, check=False)
    assert p.returncode == 0, p.stderr
    assert "deg  RIGHTY ABOVE FLIP" in p.stdout, p.stdout
    assert main(["cell", "points", "--cell", db]) == 0
    assert "RIGHTY ABOVE FLIP" in capsys.readouterr().out


@pytest.mark.parametrize("argv,near", [(["robot"], "robots"), (["study", "rech"], "reach"),
                                       (["cell", "point"], "points")])
def test_a_misspelt_command_gets_a_suggestion(argv, near, capsys):
    with pytest.raises(SystemExit) as e:
        main(argv)
    assert e.value.code == 2
    assert f"did you mean {near!r}?" in capsys.readouterr().err


def test_plot_to_a_gif_points_to_animate(tmp_path, capsys):
    prog = str(EX / "val" / "pick_and_place.val")
    cell = str(EX / "cells" / "pick_and_place.yaml")
    assert main(["run", prog, "--cell", cell, "--plot", str(tmp_path / "p.gif")]) == 2
    assert "--animate" in capsys.readouterr().err


def test_run_of_a_name_the_cell_does_not_hold_lists_its_programs(tmp_path, capsys):
    db = str(tmp_path / "c.db")
    assert main(["cell", "init", "--cell", db]) == 0
    capsys.readouterr()
    assert main(["run", "NOPE", "--cell", db]) == 2
    err = capsys.readouterr().err
    assert "no program of that name" in err and "unknown instruction" not in err


def test_run_of_a_missing_file_without_extension_says_there_is_no_such_file(capsys):
    assert main(["run", "pick_and_place"]) == 2
    assert "there is no file of that name" in capsys.readouterr().err

"""Teaching operations: jog in each mode, HERE, edit, record, play back, VAL programs."""
import math

import numpy as np
import pytest

from armkit import store
from armkit.errors import ParameterError, PlanningError, UnknownNameError
from armkit.pendant import Pendant, PendantStatus, execute, run_script, simplify
from armkit.spatial import rotz

Q0 = np.radians([20.0, 30.0, -150.0, 10.0, 60.0, 0.0])


@pytest.fixture
def cell(tmp_path):
    c = store.open(tmp_path / "cell.db")
    yield c
    c.close()


@pytest.fixture
def pendant(cell):
    return Pendant("puma560", cell, q0=Q0, by="ann")


def test_registers_robot_and_starts_where_told(cell, pendant):
    assert cell.robot_name == "puma560"
    np.testing.assert_allclose(pendant.q, Q0)
    assert pendant.mode == "joint" and pendant.speed == 10.0


def test_stored_robot_file_is_kept_in_the_cell(tmp_path):
    from armkit.models import get

    arm = get("planar2").replace(name="myarm")
    with store.open(tmp_path / "c.db") as c:
        Pendant(arm, c)
        assert c.robot("myarm") == arm and c.robot_name == "myarm"


def test_joint_jog_exact_step_and_slow(pendant):
    pendant.set_step(angular=math.radians(5))
    r = pendant.jog(2, +1, steps=3)
    assert r.ok and r.status is PendantStatus.OK
    np.testing.assert_allclose(pendant.q - Q0, np.radians([0, 15, 0, 0, 0, 0]), atol=1e-12)
    slow = r.time
    pendant.set_speed(100)
    fast = pendant.jog(2, -1, steps=3).time
    assert slow > 3 * fast  # 10 % of the speed and acceleration: >= sqrt(10) x slower
    np.testing.assert_allclose(pendant.q, Q0, atol=1e-12)


def test_joint_jog_refused_at_the_limit(pendant):
    pendant.set_step(angular=math.radians(200))
    before = pendant.q.copy()
    r = pendant.jog(3, +1)  # joint 3 at -150 deg, limit +45
    assert not r.ok and r.status is PendantStatus.JOINT_LIMIT
    assert "joint 3" in r.message
    np.testing.assert_array_equal(pendant.q, before)
    with pytest.raises(PlanningError, match="joint_limit"):
        r.raise_if_failed()


def test_world_jog_translates_along_world_axes(pendant):
    pendant.set_mode("world")
    pendant.set_step(linear=0.01)
    T0 = pendant.pose.copy()
    assert pendant.jog("x", +1).ok and pendant.jog("z", -1, steps=2).ok
    T1 = pendant.pose
    np.testing.assert_allclose(T1[:3, 3] - T0[:3, 3], [0.01, 0, -0.02], atol=1e-6)
    np.testing.assert_allclose(T1[:3, :3], T0[:3, :3], atol=1e-6)


def test_world_rotation_turns_about_the_tool_point(pendant):
    pendant.set_mode("world")
    pendant.set_step(angular=math.radians(10))
    T0 = pendant.pose.copy()
    assert pendant.jog("rz", +1).ok
    T1 = pendant.pose
    np.testing.assert_allclose(T1[:3, 3], T0[:3, 3], atol=1e-6)
    np.testing.assert_allclose(T1[:3, :3], rotz(math.radians(10)) @ T0[:3, :3], atol=1e-6)


def test_tool_jog_moves_along_the_tool_axes(pendant):
    pendant.set_mode("tool")
    pendant.set_step(linear=0.02, angular=math.radians(5))
    T0 = pendant.pose.copy()
    assert pendant.jog("z", +1).ok
    np.testing.assert_allclose(pendant.pose[:3, 3], T0[:3, 3] + 0.02 * T0[:3, 2], atol=1e-6)
    assert pendant.jog("rz", -1).ok
    np.testing.assert_allclose(pendant.pose[:3, :3], T0[:3, :3] @ rotz(math.radians(-5)),
                               atol=1e-6)


def test_bad_jog_input(pendant):
    with pytest.raises(ParameterError, match="joint number 1 to 6"):
        pendant.jog(7, +1)
    pendant.set_mode("world")
    with pytest.raises(ParameterError, match="axis must be one of"):
        pendant.jog("w", +1)
    with pytest.raises(ParameterError, match="jog mode"):
        pendant.set_mode("sideways")
    with pytest.raises(ParameterError, match="step"):
        pendant.set_step(linear=0)
    with pytest.raises(ParameterError, match="jog speed"):
        pendant.set_speed(150)


def test_here_stores_pose_joints_config(cell, pendant):
    loc = pendant.here("PICK")
    got = cell.location("PICK")
    np.testing.assert_allclose(got.pose, pendant.pose, atol=1e-12)
    np.testing.assert_allclose(got.joints, Q0, rtol=1e-12)
    assert got.config == pendant.config == frozenset({"ABOVE", "FLIP", "RIGHTY"})
    assert got.taught_by == "ann" and got.robot == "puma560" and loc.kind == "trans"
    pendant.here("#SAFE")
    assert cell.location("#SAFE").pose is None
    assert cell.path("TAUGHT").locations == ("PICK", "#SAFE")
    with pytest.raises(ParameterError, match="PICK already exists"):
        pendant.here("pick")
    assert cell.path("TAUGHT").locations == ("PICK", "#SAFE")  # nothing half-written
    pendant.jog(1, +1)
    pendant.here("PICK", replace=True, append=False)
    np.testing.assert_allclose(cell.location("PICK").joints, pendant.q, rtol=1e-12)


def test_edit_touchup_insert_rename_delete_timing(cell, pendant):
    pendant.set_step(angular=math.radians(5))
    for name in ("A", "B", "C"):
        pendant.here(name)
        pendant.jog(1, +1)
    # move B by jogging: go there, jog, touch up
    assert pendant.move_to("B").ok
    np.testing.assert_allclose(pendant.q, cell.location("B").joints, atol=1e-9)
    pendant.jog(2, +1)
    pendant.touchup("B")
    np.testing.assert_allclose(cell.location("B").joints[1], Q0[1] + math.radians(5),
                               atol=1e-9)
    pendant.insert(2, "A2")
    pendant.rename("C", "END")
    assert [p.location for p in pendant.points()] == ["A", "A2", "B", "END"]
    pendant.set_timing("B", speed=25, dwell=0.5)
    pendant.set_timing(1, dwell=1.0)
    pts = pendant.points()
    assert (pts[2].speed, pts[2].dwell) == (25.0, 0.5) and pts[0].dwell == 1.0
    pendant.delete("A2")
    assert [p.location for p in pendant.points()] == ["A", "B", "END"]
    assert not cell.has_location("A2")
    with pytest.raises(ParameterError, match="point number must be 1 to 3"):
        pendant.set_timing(9, speed=10)
    with pytest.raises(UnknownNameError):
        pendant.set_timing("NOPE", speed=10)
    with pytest.raises(ParameterError, match="speed must be 1 to 100"):
        pendant.set_timing("B", speed=0)
    with pytest.raises(ParameterError, match="dwell must be 0 to 600"):
        pendant.set_timing("B", dwell=1e9)
    with pytest.raises(ParameterError, match="wait: expected 0 to 600"):
        pendant.wait(1e9)


def test_record_samples_at_the_set_rate(cell, pendant):
    pendant.set_step(angular=math.radians(10))
    pendant.record_start("R1", rate=20)
    assert pendant.recording == "R1"
    pendant.jog(1, +1)
    pendant.wait(0.5)
    pendant.jog(2, -1)
    info = pendant.record_stop()
    rec = cell.recording("R1")
    assert rec.rate == 20 and info.n_samples == rec.t.size
    assert rec.t[0] == 0.0
    np.testing.assert_allclose(np.diff(rec.t)[:-1], 0.05, atol=1e-12)
    assert rec.duration == pytest.approx(pendant.time, abs=1e-9)
    np.testing.assert_allclose(rec.q[0], Q0, atol=1e-12)
    np.testing.assert_allclose(rec.q[-1], pendant.q, atol=1e-12)
    # the pause is in the recording: the arm stands still for 0.5 s
    still = np.all(np.abs(np.diff(rec.q, axis=0)) < 1e-12, axis=1)
    assert still.sum() >= 9
    with pytest.raises(ParameterError, match="already exists"):
        pendant.record_start("R1")
    with pytest.raises(ParameterError, match="not recording"):
        pendant.record_stop()


def test_record_needs_motion(pendant):
    pendant.record_start("R0")
    with pytest.raises(ParameterError, match="did not move"):
        pendant.record_stop()


def test_play_points_at_a_chosen_speed(cell, pendant):
    pendant.set_step(angular=math.radians(15))
    pendant.here("A")
    pendant.jog(1, +1)
    pendant.jog(2, +1)
    pendant.here("#B")
    pendant.move_to("A")
    full = pendant.play(speed=100)
    assert full.ok
    np.testing.assert_allclose(pendant.q, cell.location("#B").joints, atol=1e-9)
    pendant.move_to("A")
    half = pendant.play(speed=50)
    assert half.ok and half.time > 1.35 * full.time  # v and a halved: >= sqrt(2) x longer
    pendant.set_timing("#B", dwell=2.0)
    pendant.move_to("A")
    assert pendant.play(speed=100).time == pytest.approx(full.time + 2.0, abs=0.02)


def test_play_recording_ends_where_it_ended(cell, pendant):
    pendant.set_step(angular=math.radians(10))
    pendant.record_start("R1", rate=50)
    pendant.jog(1, +1)
    pendant.jog(3, +1)
    pendant.record_stop()
    rec = cell.recording("R1")
    pendant.move_to(store.Location("x", "precision", None, None, Q0))
    k0 = len(pendant.ctl.samples)
    r100 = pendant.play_recording("R1", speed=100)
    assert r100.ok
    np.testing.assert_allclose(pendant.q, rec.q[-1], atol=1e-6)
    assert r100.time == pytest.approx(rec.duration, abs=0.011)  # the recorded pace
    played = pendant.ctl.samples
    for j in range(6):  # the same path, sample for sample
        np.testing.assert_allclose(np.interp(rec.t, played.t[k0 - 1:] - played.t[k0 - 1],
                                             played.q[k0 - 1:, j]), rec.q[:, j], atol=1e-3)
    pendant.move_to(store.Location("x", "precision", None, None, Q0))
    r50 = pendant.play_recording("R1", speed=50)
    assert r50.ok and r50.time == pytest.approx(2 * rec.duration, abs=0.011)
    with pytest.raises(ParameterError, match="from 1 to 100"):
        pendant.play_recording("R1", speed=0.01)


def test_retime_recording(cell, pendant):
    pendant.record_start("R1", rate=50)
    pendant.jog(1, +1)
    pendant.record_stop()
    d = cell.recording("R1").duration
    pendant.retime("R1", 2.0, new_name="SLOW")
    assert cell.recording("SLOW").duration == pytest.approx(2 * d)
    assert cell.recording("SLOW").rate == pytest.approx(25.0)
    np.testing.assert_array_equal(cell.recording("SLOW").q, cell.recording("R1").q)


def test_points_become_a_val_program_that_runs(cell, pendant):
    from armkit import val

    pendant.set_step(angular=math.radians(10))
    pendant.here("A")
    pendant.jog(1, +1, steps=2)
    pendant.jog(3, +1)
    pendant.here("#B")
    pendant.set_timing("#B", speed=40, dwell=0.25)
    text = pendant.to_program("DEMO")
    assert text.splitlines()[2:] == ["RIGHTY", "ABOVE", "FLIP", "MOVE A", "SPEED 40",
                                     "MOVE #B", "DELAY 0.25", ".END"]
    assert cell.program("DEMO").source == text
    res = val.run(text, cell=store.load_any(cell.filename), robot="puma560")
    assert res.ok, res.error
    np.testing.assert_allclose(res.q, cell.location("#B").joints, atol=1e-6)


def test_recording_becomes_a_val_program_that_follows_it(cell, pendant):
    from armkit import val

    pendant.set_step(angular=math.radians(10))
    pendant.record_start("R1", rate=50)
    pendant.jog(1, +1, steps=2)
    pendant.jog(2, -1)
    pendant.jog(1, -1)
    pendant.record_stop()
    rec = cell.recording("R1")
    text = pendant.to_program("REC", recording="R1", tol=math.radians(0.5))
    moves = [ln for ln in text.splitlines() if ln.startswith("MOVE")]
    assert 4 <= len(moves) <= 12  # the corners, not every sample
    res = val.run(text, robot="puma560")
    assert res.ok, res.error
    np.testing.assert_allclose(res.q, rec.q[-1], atol=1e-5)
    # every recorded sample is within the tolerance of the program's path (through its knots)
    keep = simplify(rec.t, rec.q, tol=math.radians(0.5))
    for j in range(6):
        line = np.interp(rec.t, rec.t[keep], rec.q[keep, j])
        assert np.max(np.abs(line - rec.q[:, j])) <= math.radians(0.5) + 1e-12


def test_command_script(cell, pendant):
    out = run_script(pendant, """
        ; comments and blank lines are fine
        step 5 deg 10 mm
        jog 1 + 2
        here P1
        mode world
        jog z + 1
        here #P2
        timing P1 speed 50 dwell 0.2
        points
        play 80
    """)
    assert out[0] == "step 10 mm / 5 deg"
    assert out[1].startswith("jog joint 1 +: ok")
    assert cell.path("TAUGHT").locations == ("P1", "#P2")
    assert "  1  P1  speed 50%  dwell 0.2 s" in out[-2]
    assert out[-1].startswith("play TAUGHT at 80%: ok")


def test_command_errors_name_the_line(cell, pendant):
    with pytest.raises(ParameterError, match="line 2: unknown command 'fly'"):
        run_script(pendant, "here A\nfly away\nhere B\n")
    assert cell.has_location("A") and not cell.has_location("B")
    for bad, msg in (("jog 1 up", "direction must be"), ("step 5 parsecs", "step unit"),
                     ("joints 1 2 3", "has 6 joints"), ("here", "usage: here"),
                     ("here 9X", "name"), ("timing P", "usage: timing")):
        with pytest.raises(ParameterError, match=msg):
            execute(pendant, bad)
    out = run_script(pendant, "fly\nhere C\n", keep_going=True)
    assert out[0].startswith("error: line 1") and cell.has_location("C")


def test_fault_is_reported_not_raised(pendant):
    out = execute(pendant, "jog 3 + 100")
    assert out.startswith("FAULT JOINT_LIMIT") and "did not move" in out


def test_the_example_of_docs_teach_md_runs(cell):
    import re
    from pathlib import Path

    text = (Path(__file__).parents[2] / "docs" / "teach.md").read_text()
    block = re.search(r"### Example\n\n```\n(.*?)```", text, re.DOTALL).group(1)
    p = Pendant("puma560", cell)
    out = run_script(p, block)
    assert not [line for line in out if line.startswith(("FAULT", "error"))], out
    assert cell.path("TAUGHT").locations == ("PICK", "#SAFE")
    assert cell.program("PNP").source.count("MOVE") == 2
    assert cell.recording("SWEEP").rate == 50

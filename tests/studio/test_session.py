"""The studio's logic without a browser: control, the pendant, the handle's IK, branches,
teaching into the SQLite cell, live runs (unpaced and paced on a fake clock), inputs,
faults and the timeline."""
from __future__ import annotations

import math
import threading
import time
from pathlib import Path

import numpy as np
import pytest

from armkit.studio import StudioSession
from armkit.studio.live import RunState
from armkit.studio.session import ReplyStatus

PNP_CELL = "examples/cells/pick_and_place.yaml"
PNP = "examples/val/pick_and_place.val"
Q_WORK = np.radians([0, 45, -135, 0, -45, 0])


@pytest.fixture
def s():
    ses = StudioSession("puma560", q0=Q_WORK)
    yield ses
    ses.close()


def _until(pred, timeout=30.0):
    """Wait on the session's own notifications until ``pred()`` holds."""
    t_end = time.monotonic() + timeout
    while not pred():
        if time.monotonic() > t_end:
            raise AssertionError("timed out")
        time.sleep(0.002)


def test_slider_moves_through_the_controller(s):
    r = s.set_joint(2, 60.0)
    assert r.ok
    q = s.q
    assert math.isclose(math.degrees(q[1]), 60.0, abs_tol=1e-9)
    ro = s.readout()
    np.testing.assert_allclose(ro.xyz, s.robot.fk(q)[:3, 3] * 1e3, atol=1e-9)
    bad = s.set_joint(2, 1000.0)
    assert not bad.ok and bad.status == ReplyStatus.FAULT and "outside its limits" in bad.message
    assert math.isclose(math.degrees(s.q[1]), 60.0, abs_tol=1e-9)


def test_readout_is_vals_oat_and_rpy(s):
    from armkit.program.locations import decompose
    from armkit.spatial import r2rpy

    T = s.robot.fk(s.q)
    ro = s.readout()
    np.testing.assert_allclose(ro.oat, decompose(T)[3:], atol=1e-9)
    np.testing.assert_allclose(ro.rpy, np.degrees(r2rpy(T[:3, :3])), atol=1e-9)
    assert ro.config == "RIGHTY ABOVE NOFLIP"


def test_handle_keeps_configuration_and_matches_ik(s):
    T = s.tool_pose()
    T[:3, 3] += [0.03, -0.02, 0.04]
    cfg = s.readout().config
    r = s.drag_handle(T)
    assert r.ok, r.message
    np.testing.assert_allclose(s.robot.fk(s.q), T, atol=1e-9)
    assert s.readout().config == cfg
    ik = s.robot.ik(T, q0=Q_WORK, config=cfg)
    np.testing.assert_allclose(s.q, ik.q, atol=1e-9)


def test_handle_out_of_reach_is_refused_and_arm_stays(s):
    q = s.q
    T = s.tool_pose()
    T[0, 3] += 3.0
    r = s.drag_handle(T)
    assert r.status == ReplyStatus.FAULT and "cannot reach" in r.message
    np.testing.assert_array_equal(s.q, q)


def test_branches_listed_marked_and_switched(s):
    bs = s.branches()
    assert len(bs) == 8
    assert sum(b.current for b in bs) == 1
    assert any(not b.ok for b in bs) and all("outside limits" in b.label for b in bs if not b.ok)
    T = s.tool_pose()
    target = next(b for b in bs if b.ok and not b.current)
    assert s.switch_branch(target.index).ok
    np.testing.assert_allclose(s.robot.fk(s.q), T, atol=1e-9)
    assert s.readout().config == target.config
    bad = next(b for b in s.branches() if not b.ok)
    assert s.switch_branch(bad.index).status == ReplyStatus.FAULT


def test_control_holder_and_watchers(s):
    s.connect(1)
    s.connect(2)
    assert s.holder == 1
    r = s.set_joint(1, 5, client=2)
    assert r.status == ReplyStatus.REFUSED and "watching" in r.message
    assert s.set_joint(1, 5, client=1).ok
    s.take_control(2)
    assert s.set_joint(1, 5, client=1).status == ReplyStatus.REFUSED
    s.disconnect(2)
    assert s.holder == 1


def test_here_goes_to_the_store_that_armkit_cell_lists(tmp_path, capsys):
    from armkit import store
    from armkit.cli import main

    db = tmp_path / "cell.db"
    store.open(db).close()
    s = StudioSession("puma560", cell=str(db), q0=Q_WORK)
    try:
        assert Path(s.store_path).resolve() == db.resolve()   # the file taught points go to
        assert s.here("P1").ok
        assert s.set_joint(1, 20).ok
        assert s.here("P2").ok
        assert not s.here("P2").ok                       # exists: refused, not replaced
        assert s.touchup("P1").ok
        assert s.delete("P2").ok
        assert s.locations() == ["P1"]
    finally:
        s.close()
    assert main(["cell", "points", "--cell", str(db)]) == 0
    out = capsys.readouterr().out
    assert "P1" in out and "P2" not in out


def test_record_play_and_program(s):
    assert s.record_start("R1").ok
    s.set_step(angular_deg=5)
    for _ in range(3):
        assert s.jog(1, +1, mode="joint").ok
    assert s.record_stop().ok
    assert s.here("A").ok
    assert s.set_joint(1, -10).ok
    assert s.here("B").ok
    assert s.play(speed=50).ok
    assert s.play_recording("R1", speed=100).ok
    r = s.to_program("TAUGHT1")
    assert r.ok and "MOVE" in s.program_text
    assert s.check().ok


def test_check_reports_line_and_column(s):
    rep = s.check("DELAY 1\nMOVE NOWHERE\n")
    assert not rep.ok and rep.errors[0][:2] == (2, 6)
    s.set_program("DELAY 1\nMOVE NOWHERE\n")
    q = s.q
    r = s.run()
    assert r.status == ReplyStatus.INVALID and "line 2" in r.message
    np.testing.assert_array_equal(s.q, q)


def test_pick_and_place_unpaced_part_ends_at_the_pallet():
    s = StudioSession(cell=PNP_CELL, program=PNP, paced=False)
    try:
        frames = []
        s.listeners.append(frames.append)
        assert s.run().ok
        assert s.wait_run(60)
        v = s.run_view()
        assert v.state == RunState.COMPLETED and v.fault is None
        st = s.scene_state()
        drop = s.cell.location("DROP").value
        np.testing.assert_allclose(st.parts["widget"][0][:3, 3], drop[:3, 3], atol=1e-6)
        assert not st.parts["widget"][1]
        assert "frame" in frames
        # the same run as armkit.val.run
        import armkit.val

        ref = armkit.val.run(Path(PNP).read_text(), cell=PNP_CELL)
        np.testing.assert_allclose(s.q, ref.q, atol=1e-12)
        assert math.isclose(v.time, ref.time)
        # the timeline: scrub back to the part on its way, then the series
        tl = s.timeline()
        assert tl is not None and math.isclose(tl.duration, ref.time)
        held = [k.time for k in tl.keys if k.parts["widget"][1]]
        assert held
        s.scrub(held[0] - 1e-3)
        st2 = s.scene_state()
        assert st2.parts["widget"][1]
        np.testing.assert_allclose(st2.parts["widget"][0][:3, 3], st2.tool[:3, 3], atol=0.011)
        ser = s.series()
        assert ser["q"].shape == (tl.t.size, 6) and ser["qd"].shape == ser["q"].shape
        s.scrub(None)
        assert s.jog(1, +1, mode="joint").ok          # jogs go on after the run
    finally:
        s.close()


def test_input_toggle_releases_a_wait():
    s = StudioSession(cell=PNP_CELL, program=PNP, paced=False)
    try:
        assert s.run(manual_inputs=True).ok
        _until(lambda: s.run_view().waiting == 12)
        v = s.run_view()
        assert v.line == 9 and v.state == RunState.RUNNING     # WAIT 12
        assert s.jog(1, +1).status == ReplyStatus.REFUSED        # no jog while running
        r = s.set_input(12, True)
        assert r.ok
        assert s.wait_run(60)
        v = s.run_view()
        assert v.state == RunState.COMPLETED
        t_on = float(r.message.split(" at ")[1].split()[0])
        assert any("output 5 on" in e and float(e.split()[0]) >= t_on - 1e-9 for e in v.log)
    finally:
        s.close()


def test_react_fires_when_an_input_is_toggled():
    # unpaced, a WAIT goes at the wall clock's pace: the toggle comes while it waits
    prog = ("REACT 3, GOTIT\nWAIT 4\nTYPE \"late\"\n.END\n.PROGRAM GOTIT\nSIGNAL 9\nHALT\n"
            ".END\n")
    s = StudioSession("puma560", program=".PROGRAM MAIN\n" + prog, paced=False)
    try:
        assert s.run().ok
        _until(lambda: s.run_view().waiting == 4)
        s.set_input(3, True)
        assert s.wait_run(60)
        assert s.run_view().outputs.get(9) is True
    finally:
        s.close()


def test_fault_stops_the_arm_at_its_line():
    s = StudioSession(cell=PNP_CELL, paced=False)
    try:
        s.set_program("MOVE INTER\nSET FAR = SHIFT(INTER BY 5000, 0, 0)\nMOVE FAR\n")
        assert s.run().ok
        assert s.wait_run(60)
        v = s.run_view()
        assert v.state == RunState.FAULT and v.fault[0] == 3 and "cannot be reached" in v.fault[2]
        inter = s.cell.location("INTER").value
        np.testing.assert_allclose(s.tool_pose()[:3, 3], inter[:3, 3], atol=1e-9)
    finally:
        s.close()


def test_pause_step_stop():
    s = StudioSession("puma560", program="DELAY 1\nDELAY 1\nDELAY 1\nDELAY 1\n", paced=False)
    try:
        assert s.step().ok
        _until(lambda: s.run_obj.display_time >= 1.0 - 1e-9)
        assert s.run_view().state == RunState.PAUSED
        assert math.isclose(s.run_obj.ctl.time, 1.0)
        s.step()
        _until(lambda: s.run_obj.display_time >= 2.0 - 1e-9)
        assert math.isclose(s.run_obj.ctl.time, 2.0)
        assert s.stop().ok
        assert s.run_view().state == RunState.STOPPED
        assert s.pause().status == ReplyStatus.REFUSED
    finally:
        s.close()


class FakeClock:
    """A wall clock that moves only when the test says so."""

    def __init__(self):
        self.t = 0.0
        self.lock = threading.Lock()

    def __call__(self):
        with self.lock:
            return self.t

    def advance(self, dt):
        with self.lock:
            self.t += dt


def test_paced_run_follows_the_wall_clock_times_the_rate():
    from armkit.studio.live import LiveRun
    from armkit.val.session import Session

    vs = Session()
    vs.load("DELAY 1\nDELAY 1\nDELAY 1\n")
    vs.start()
    clock = FakeClock()
    seen = []
    run = LiveRun(vs, rate=2.0, paced=True, clock=clock, frame_rate=1000.0,
                  on_frame=lambda r: seen.append((clock(), r.display_time)))
    run.start()
    for _ in range(20):
        clock.advance(0.1)
        n = len(seen)
        _until(lambda n=n: len(seen) > n or run.done)
    assert run.wait(30)
    assert run.state == RunState.COMPLETED
    for wall, shown in seen:
        assert shown <= wall * 2.0 + 1e-9            # never ahead of the wall clock x rate
    assert math.isclose(run.display_time, 3.0)


def test_rates_are_checked(s):
    assert s.set_rate(4).ok
    assert s.set_rate(0.1).status == ReplyStatus.INVALID


def test_the_cells_obstacles_reach_the_scene():
    from armkit.studio.scene import obstacles_of

    s = StudioSession(cell="examples/cells/fixtures.yaml")
    try:
        obs = {o.name: o for o in obstacles_of(s.cell)}
        assert {o.kind for o in obs.values()} == {"box", "cylinder", "capsule", "sphere",
                                                  "mesh"}
        assert obs["post"].mesh is not None and obs["post"].mesh[1].shape[1] == 3
        assert obs["fence post"].radius > 0 and obs["fence post"].length > 0
    finally:
        s.close()


def test_obstacles_read_defensively():
    from types import SimpleNamespace

    from armkit.studio.scene import obstacles_of

    cell = SimpleNamespace(obstacles=(
        {"name": "post", "shape": "cylinder", "radius": 0.05, "length": 1.0, "pose": np.eye(4)},
        SimpleNamespace(name="ball", shape=SimpleNamespace(kind="sphere", radius=0.1),
                        pose=np.eye(4)),
        {"name": "broken", "pose": "nonsense"}))
    obs = obstacles_of(cell)
    assert [(o.name, o.kind) for o in obs] == [("post", "cylinder"), ("ball", "sphere")]
    assert obs[1].radius == 0.1


def test_an_aml_program_checks_and_runs_live():
    import armkit.aml

    s = StudioSession(cell="examples/cells/peg_in_hole.yaml",
                      program="examples/aml/peg_in_hole.aml", paced=False)
    try:
        assert s.language == "AML" and s.check().ok
        assert s.run().ok and s.wait_run(120)
        ref = armkit.aml.run(Path("examples/aml/peg_in_hole.aml").read_text(),
                             cell="examples/cells/peg_in_hole.yaml")
        assert s.run_view().state == RunState.COMPLETED
        assert math.isclose(s.run_view().time, ref.time)
        np.testing.assert_allclose(s.q, ref.q, atol=1e-12)
        s.set_program("MOVE(J7, 10);", language="AML")
        rep = s.check()
        assert not rep.ok and rep.errors[0][:2] == (1, 6)
    finally:
        s.close()


def test_the_handle_never_moves_the_arm_into_an_obstacle():
    s = StudioSession(cell="examples/cells/fixtures.yaml")
    try:
        assert s.goto("PICK").ok
        q = s.q
        T = s.tool_pose()
        T[2, 3] -= 0.05                                  # down into the table
        r = s.drag_handle(T)
        assert r.status == ReplyStatus.FAULT and "hit" in r.message
        np.testing.assert_array_equal(s.q, q)
    finally:
        s.close()

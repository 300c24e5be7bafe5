"""Animations: bounded frames, GIF content, the VAL run timeline (line, gripper, parts)."""
from __future__ import annotations

import os
import shutil
from pathlib import Path

import numpy as np
import pytest
from _images import distinct_colours

import armkit.val
from armkit.errors import ParameterError
from armkit.models import get
from armkit.plot import animate as an
from armkit.plot._timeline import run_timeline
from armkit.trajectory import cartesian_line, quintic

EX = Path(__file__).resolve().parents[2] / "examples"
PNP = (EX / "val" / "pick_and_place.val").read_text()
PNP_CELL = EX / "cells" / "pick_and_place.yaml"


@pytest.fixture(scope="module")
def pnp():
    r = armkit.val.run(PNP, cell=str(PNP_CELL))
    assert r.ok
    return r


def test_frame_times_are_bounded_and_span_the_motion():
    t = an.frame_times(0.0, 20.0, fps=15, max_frames=120)
    assert t.size == 120 and t[0] == 0.0 and t[-1] == 20.0
    assert an.frame_times(0.0, 1.0, fps=10, max_frames=500).size == 11
    assert an.frame_times(2.0, 2.0, fps=10, max_frames=5).tolist() == [2.0]
    for bad in ({"fps": 0, "max_frames": 10}, {"fps": 10, "max_frames": 1}):
        with pytest.raises(ParameterError):
            an.frame_times(0.0, 1.0, **bad)


def test_trajectory_gif_has_the_frames_and_they_change(tmp_path):
    from PIL import Image

    r = get("puma560")
    traj = quintic(r.pose("ready"), r.pose("nominal"), 3.0)
    out = tmp_path / "move.gif"
    a = an.animate_trajectory(r, traj, out, fps=10, max_frames=9)
    assert (a.frames, a.format, a.duration) == (9, "gif", 3.0)
    assert a.frame_s == pytest.approx(3.0 / 8, abs=0.01)
    with Image.open(out) as im:
        assert im.n_frames == 9
        assert im.size == a.size
        im.seek(0)
        first = np.asarray(im.convert("RGB")).copy()
        im.seek(8)
        last = np.asarray(im.convert("RGB")).copy()
    assert (first != last).any(axis=-1).mean() > 0.002      # the arm moved
    assert distinct_colours(out) > 8


def test_planar_arm_is_animated_in_2d(tmp_path):
    r = get("planar2")
    t = np.linspace(0.0, 2.0, 21)
    q = np.column_stack([np.linspace(0.0, 1.0, 21), np.linspace(0.5, 1.5, 21)])
    a = an.animate_joints(r, t, q, tmp_path / "p.gif", max_frames=5,
                          lines=lambda s: f"at {s:.1f}")
    assert a.frames == 5
    with pytest.raises(ParameterError):
        an.animate_joints(r, t[:5], q, tmp_path / "bad.gif")
    with pytest.raises(ParameterError):
        an.animate_joints(r, t[::-1], q, tmp_path / "bad.gif")


def test_cartesian_plan_animation(tmp_path):
    r = get("planar2")
    plan = cartesian_line(r, r.fk([0.3, 1.2]), r.fk([0.9, 0.6]), duration=1.0, dt=0.05,
                          q0=[0.3, 1.2])
    a = an.animate_cartesian(r, plan, tmp_path / "line.gif", max_frames=6)
    assert a.frames == 6 and (tmp_path / "line.gif").stat().st_size > 2000


def test_file_formats(tmp_path, monkeypatch):
    r = get("planar2")
    traj = quintic(r.pose("zero"), r.pose("ready"), 1.0)
    with pytest.raises(ParameterError, match=".gif or .mp4"):
        an.animate_trajectory(r, traj, tmp_path / "x.avi")
    monkeypatch.setattr(shutil, "which", lambda name: None)
    with pytest.raises(ParameterError, match="ffmpeg"):
        an.animate_trajectory(r, traj, tmp_path / "x.mp4")


@pytest.mark.skipif(shutil.which("ffmpeg") is None, reason="ffmpeg is not on PATH")
def test_mp4_with_ffmpeg(tmp_path):
    r = get("planar2")
    a = an.animate_trajectory(r, quintic(r.pose("zero"), r.pose("ready"), 1.0),
                              tmp_path / "x.mp4", max_frames=5)
    assert a.format == "mp4" and (tmp_path / "x.mp4").stat().st_size > 1000


def test_run_timeline_follows_lines_gripper_and_part(pnp):
    tl = run_timeline(pnp, cell=str(PNP_CELL))
    picked = next(e.time for e in pnp.log if e.message.startswith("picked"))
    released = next(e.time for e in pnp.log if e.message.startswith("released"))
    assert tl.line_text(0.0) == "line 8: MOVE INTER"
    assert tl.line_text(1.5) == "line 9: WAIT 12"
    assert tl.line_text(pnp.time) == "line 22: MOVE Z(50)"
    assert tl.gripper_open(1.0) and not tl.gripper_open(picked + 0.1)
    assert tl.gripper_open(released + 0.01)
    assert tl.holding(picked + 0.2) == "widget" and tl.holding(released + 0.1) is None
    pick_up = pnp.locations["PICK-UP"][:3, 3]
    drop = pnp.locations["DROP"][:3, 3]
    # not there before it arrives (2 s), resting at PICK-UP until picked
    assert tl.part_poses(1.0)["widget"] is None
    np.testing.assert_allclose(tl.part_poses(2.2)["widget"][:3, 3], pick_up, atol=1e-3)
    # carried with the tool in between, at DROP after the release
    mid = 0.5 * (picked + released)
    carried = tl.part_poses(mid)["widget"][:3, 3]
    tool = get("puma560").fk(tl.q_at(mid))[:3, 3]
    assert np.linalg.norm(carried - tool) < 0.011         # within the grasp tolerance
    assert np.linalg.norm(carried - pick_up) > 0.05
    np.testing.assert_allclose(tl.part_poses(pnp.time)["widget"][:3, 3], drop, atol=1e-9)


def test_run_gif_is_small_and_bounded(tmp_path, pnp):
    from PIL import Image

    out = tmp_path / "run.gif"
    a = an.animate_run(pnp, out, cell=str(PNP_CELL), fps=10, max_frames=12)
    assert a.frames == 12 and a.duration == pytest.approx(pnp.time)
    with Image.open(out) as im:
        assert im.n_frames == 12
    assert distinct_colours(out, frame=6) > 8


def test_run_on_another_robot_needs_that_robot(tmp_path):
    r = armkit.val.run("DMOVE (J1, 20)", robot="scara")
    with pytest.raises(ParameterError, match="robot"):
        an.animate_run(r, tmp_path / "x.gif")
    assert an.animate_run(r, tmp_path / "x.gif", robot="scara", max_frames=4).frames == 4


def test_a_faulted_run_is_animated_up_to_the_fault(tmp_path, monkeypatch):
    r = armkit.val.run("DMOVE (J1, 30)\nSET FAR = TRANS(3000, 0, 0)\nMOVE FAR")
    assert not r.ok
    captions = []
    original = an._Scene.show

    def spy(self, t, q, *, line="", state="", gripper="keep"):
        captions.append((line, state))
        return original(self, t, q, line=line, state=state, gripper=gripper)

    monkeypatch.setattr(an._Scene, "show", spy)
    a = an.animate_run(r, tmp_path / "fault.gif", max_frames=5)
    assert a.duration == pytest.approx(r.time)
    assert captions[-1][0] == "line 3: FAULT"
    assert "beyond the reach" in captions[-1][1].replace("\n", " ")
    assert captions[1][0] == "line 1: DMOVE (J1, 30)"


def test_mp4_goes_through_ffmpeg_on_path(tmp_path, monkeypatch):
    """A stand-in ffmpeg records its arguments and the bytes piped to it."""
    bindir = tmp_path / "bin"
    bindir.mkdir()
    fake = bindir / "ffmpeg"
    fake.write_text('#!/bin/sh\ncat > "$0.stdin"\necho "$@" > "$0.args"\n'
                    'for a; do last="$a"; done\nprintf mp4 > "$last"\n')
    fake.chmod(0o755)
    monkeypatch.setenv("PATH", f"{bindir}{os.pathsep}{os.environ['PATH']}")
    r = get("planar2")
    out = tmp_path / "x.mp4"
    a = an.animate_trajectory(r, quintic(r.pose("zero"), r.pose("ready"), 1.0), out,
                              max_frames=4)
    assert a.format == "mp4" and out.read_text() == "mp4"
    args = (bindir / "ffmpeg.args").read_text().split()
    w, h = a.size
    assert args[args.index("-s") + 1] == f"{w}x{h}" and "rgb24" in args
    assert (bindir / "ffmpeg.stdin").stat().st_size == 4 * w * h * 3   # 4 RGB frames


def test_palletising_parts_appear_one_after_another():
    cell = EX / "cells" / "palletise.yaml"
    r = armkit.val.run((EX / "val" / "palletise.val").read_text(), cell=str(cell))
    assert r.ok
    tl = run_timeline(r, cell=str(cell))
    arrivals = sorted(p.arrive for p in tl.parts)
    assert len(arrivals) == 12 and np.all(np.diff(arrivals) > 0)
    visible = [sum(v is not None for v in tl.part_poses(t).values())
               for t in np.linspace(0.0, r.time, 40)]
    assert visible[0] <= 1 and visible[-1] == 12 and visible == sorted(visible)
    final = tl.part_poses(r.time)
    for name, state in r.parts.items():
        np.testing.assert_allclose(final[name], state.pose, atol=1e-9)


def test_aml_run_is_titled_aml_and_opening_is_not_closing(tmp_path):
    import armkit.aml
    from armkit.plot.animate import animate_run

    root = Path(__file__).resolve().parents[2] / "examples"
    r = armkit.aml.run(str(root / "aml" / "peg_in_hole.aml"),
                       cell=str(root / "cells" / "peg_in_hole.yaml"))
    msgs = [e.message for e in r.log]
    assert any(m.startswith("gripper opened to a gap of 40.0 mm") for m in msgs)
    titles = []
    import armkit.plot.animate as A

    real = A._Scene.__init__

    def spy(self, *a, **kw):
        titles.append(kw["title"])
        real(self, *a, **kw)

    A._Scene.__init__ = spy
    try:
        animate_run(r, tmp_path / "a.gif", max_frames=3, cell=str(root / "cells" /
                                                                  "peg_in_hole.yaml"),
                    language="AML")
    finally:
        A._Scene.__init__ = real
    assert titles == ["AML run on puma560"]

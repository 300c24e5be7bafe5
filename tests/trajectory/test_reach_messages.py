"""Reach messages say how far the target is out (issue 14, item 5).

A straight line (or VAL's DRAW) to a target metres away used to report the first sample
out of reach, a hair beyond the boundary ("0.0004 m beyond reach"); numeric IK's
NOT_CONVERGED said nothing about the distance.
"""
from __future__ import annotations

import re

import numpy as np
import pytest

from armkit.kinematics.ik.reach import beyond_reach, reach_ball
from armkit.models import get, names
from armkit.spatial import transl
from armkit.trajectory import PlanStatus, cartesian_line


def _metres(msg: str) -> float:
    m = re.search(r"(?:at least )?([0-9.e-]+) m beyond the reach", msg)
    assert m, msg
    return float(m.group(1))


def test_line_to_a_target_2m_out_reports_the_targets_distance():
    puma = get("puma560")
    q0 = puma.poses["ready"]
    T0 = puma.fk(q0)
    T1 = T0.copy()
    T1[0, 3] += 2.0
    plan = cartesian_line(puma, T0, T1, duration=1.0, dt=0.01, q0=q0)
    assert plan.status is PlanStatus.OUT_OF_REACH
    exact = puma.ik(T1)
    assert exact.status.name == "OUT_OF_REACH"
    assert _metres(plan.failure.reason) == pytest.approx(_metres(exact.message))
    assert _metres(plan.failure.reason) > 1.0
    assert "leaves the reach" in plan.failure.reason


def test_val_draw_to_a_target_2m_out():
    import armkit.val

    r = armkit.val.run("SET P = TRANS(300, 400, 300, 0, 180, 0)\nMOVE P\nDRAW 2000, 0, 0")
    assert not r.ok       # the controller writes lengths in mm, as the program's positions
    m = re.search(r"([0-9.]+) mm beyond the reach", str(r.error))
    assert m and float(m.group(1)) > 1000.0, r.error


@pytest.mark.parametrize("name", ["panda", "puma560"])
def test_numeric_out_of_reach_says_how_far_out(name):
    """Since review s22 a target beyond the reach ball is OUT_OF_REACH at once."""
    robot = get(name)
    T = robot.fk(robot.poses["ready"])
    T[0, 3] += 2.0
    r = robot.ik(T, method="numeric", restarts=2)
    assert r.status.name == "OUT_OF_REACH" and r.iterations == 0
    far = _metres(r.message)
    assert far == pytest.approx(beyond_reach(robot, T), abs=1e-3) and far > 0.5
    assert "at least" in r.message
    if name == "puma560":       # a lower bound on the exact distance of the closed form
        assert far <= _metres(robot.ik(T).message) + 1e-3
    batch = robot.ik(np.stack([T, robot.fk(robot.poses["ready"])]), method="numeric",
                     restarts=2)
    assert _metres(batch.messages[0]) == pytest.approx(far) and batch.messages[1] == ""


def test_numeric_within_the_ball_still_says_it_may_be_out_of_reach():
    panda = get("panda")
    r = panda.ik(transl([0.0, 0.0, 0.333]), method="numeric", restarts=1)   # the shoulder
    if not r.ok:
        assert "may be out of reach" in r.message


@pytest.mark.parametrize("name", names())
def test_reach_ball_holds_every_pose(name):
    robot = get(name)
    rng = np.random.default_rng(3)
    Q = rng.uniform(robot.qlim[:, 0], robot.qlim[:, 1], (2000, robot.n))
    centre, radius = reach_ball(robot)
    d = np.linalg.norm(robot.fk(Q)[:, :3, 3] - centre, axis=1)
    assert d.max() <= radius + 1e-12
    assert np.all(beyond_reach(robot, robot.fk(Q)) == 0.0)

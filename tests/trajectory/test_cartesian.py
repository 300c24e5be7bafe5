"""Cartesian straight lines and arcs: IK at every sample, the failures of Fig. 5.3,
deviation from the path, and the capsule collision checks."""
from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import armkit
from armkit.errors import ParameterError, PlanningError, ShapeError
from armkit.spatial import pose_error, q2r, r2q, rotx, slerp, transl
from armkit.trajectory import PlanStatus, cartesian_arc, cartesian_line
from armkit.trajectory.collision import first_collision, segment_distance

PUMA = armkit.models.get("puma560")
Q_START = np.array([0.8, 0.6, 0.2, 0.3, 0.7, -0.2])


@pytest.fixture(scope="module")
def line():
    T0 = PUMA.fk(Q_START)
    T1 = PUMA.fk(Q_START + [0.3, 0.1, -0.2, 0.2, 0.1, 0.3])
    return T0, T1, cartesian_line(PUMA, T0, T1, duration=2.0, dt=0.01, q0=Q_START)


def test_line_follows_the_straight_line(line):
    T0, T1, plan = line
    assert plan.ok and plan.status is PlanStatus.OK and plan.failure is None
    assert plan.raise_if_failed() is plan.trajectory
    s = plan.samples
    assert s.t.size == 201 and s.q.shape == (201, 6)
    # every sample is on the line, with the slerped orientation, to IK precision
    dp, dr = pose_error(PUMA.fk(s.q), plan.poses)
    assert dp.max() < 1e-9 and dr.max() < 1e-9
    p = plan.poses[:, :3, 3]
    d = T1[:3, 3] - T0[:3, 3]
    off = np.cross(p - T0[:3, 3], d) / np.linalg.norm(d)
    assert np.abs(off).max() < 1e-12
    mid = plan.poses[100]
    frac = np.linalg.norm(mid[:3, 3] - T0[:3, 3]) / np.linalg.norm(d)
    assert frac == pytest.approx(0.5)             # the LSPB is symmetric
    np.testing.assert_allclose(mid[:3, :3], q2r(slerp(r2q(T0[:3, :3]), r2q(T1[:3, :3]), 0.5)),
                               atol=1e-12)
    # between samples the interpolated joints stay close to the line
    assert 0.0 < plan.max_deviation < 1e-6 and plan.deviation.shape == (200,)
    np.testing.assert_allclose(plan.samples.qd[[0, -1]], 0.0, atol=1e-9)
    assert np.allclose(plan.trajectory(0.0)[0], Q_START)


def test_line_deviation_shrinks_with_the_step():
    T0 = PUMA.fk(Q_START)
    T1 = PUMA.fk(Q_START + [0.3, 0.1, -0.2, 0.2, 0.1, 0.3])
    coarse = cartesian_line(PUMA, T0, T1, duration=2.0, dt=0.2, q0=Q_START, profile="linear")
    fine = cartesian_line(PUMA, T0, T1, duration=2.0, dt=0.05, q0=Q_START, profile="linear")
    assert coarse.ok and fine.ok
    assert fine.max_deviation < coarse.max_deviation / 4      # about dt^2
    strict = cartesian_line(PUMA, T0, T1, duration=2.0, dt=0.2, q0=Q_START, profile="linear",
                            max_deviation=fine.max_deviation)
    assert not strict.ok and strict.status is PlanStatus.DEVIATION


def test_profiles_and_q0_none():
    T0 = PUMA.fk(Q_START)
    T1 = transl([0.05, 0.0, 0.05]) @ T0
    for profile in ("lspb", "quintic", "linear"):
        plan = cartesian_line(PUMA, T0, T1, duration=1.0, dt=0.02, q0=Q_START, profile=profile)
        assert plan.ok, plan.failure
        assert np.allclose(PUMA.fk(plan.trajectory(1.0)[0]), T1, atol=1e-9)
    labels = PUMA.config_of(Q_START)
    solved = cartesian_line(PUMA, T0, T1, duration=1.0, dt=0.02, config=" ".join(labels))
    assert solved.ok
    np.testing.assert_allclose(solved.samples.q[0], Q_START, atol=1e-9)
    assert all(PUMA.config_of(q) == labels for q in solved.samples.q)


def test_out_of_reach_reports_sample_time_and_partial_trajectory():
    T0 = PUMA.fk(Q_START)
    T1 = T0.copy()
    T1[2, 3] += 2.0                               # 2 m straight up
    plan = cartesian_line(PUMA, T0, T1, duration=1000.0, dt=1.0, q0=Q_START)
    assert not plan.ok and plan.status is PlanStatus.OUT_OF_REACH
    f = plan.failure
    assert f.sample > 100 and f.time == pytest.approx(f.sample) and f.status is plan.status
    assert "beyond the reach" in f.reason
    assert plan.trajectory is not None and plan.trajectory.duration == f.time - 1.0
    assert plan.samples.t.size == f.sample
    with pytest.raises(PlanningError) as info:
        plan.raise_if_failed()
    assert info.value.result is plan and f"sample {f.sample}" in str(info.value)


def test_singularity_joint_limit_and_joint_step():
    qs = np.array([0.0, 0.9, -0.8, 0.0, 0.5, 0.0])
    T0 = PUMA.fk(qs)
    T1 = T0.copy()
    T1[0, 3] = -T0[0, 3]                          # through the wrist singularity
    sing = cartesian_line(PUMA, T0, T1, duration=4.0, dt=0.01, q0=qs)
    assert sing.status is PlanStatus.SINGULARITY and "singular" in sing.failure.reason
    q_end = np.array([0.0, 0.9, -0.8, 0.5, -0.3, 0.4])
    T0 = PUMA.fk(np.array([0.0, 0.9, -0.8, 0.0, 0.3, 0.0]))
    fast = cartesian_line(PUMA, T0, PUMA.fk(q_end), duration=4.0, dt=0.01,
                          q0=np.array([0.0, 0.9, -0.8, 0.0, 0.3, 0.0]))
    assert fast.status in (PlanStatus.JOINT_STEP, PlanStatus.SINGULARITY)
    assert "limit" in fast.failure.reason
    T1 = T0.copy()
    T1[2, 3] = -0.2
    low = cartesian_line(PUMA, PUMA.fk(qs), T1, duration=10.0, dt=0.01, q0=qs)
    assert low.status is PlanStatus.JOINT_LIMITS and "outside its limits" in low.failure.reason


def test_floor_collision():
    base = transl([0.0, 0.0, 1.0]) @ np.block([[rotx(np.pi / 2), np.zeros((3, 1))],
                                               [np.zeros((1, 3)), np.ones((1, 1))]])
    robot = armkit.models.get("planar2").replace(base=base)   # arm in the x-z plane
    q0 = np.array([0.2, -1.2])
    T0 = robot.fk(q0)
    T1 = T0.copy()
    T1[2, 3] = -0.3                               # below the floor
    plan = cartesian_line(robot, T0, T1, duration=5.0, dt=0.01, q0=q0, floor=0.0)
    assert plan.status is PlanStatus.FLOOR and "below the floor" in plan.failure.reason
    tip = robot.fk(plan.samples.q[-1])[2, 3]
    assert 0.0 < tip < 0.1                        # stopped just above the floor
    free = cartesian_line(robot, T0, T1, duration=5.0, dt=0.01, q0=q0)     # no floor
    assert free.status is not PlanStatus.FLOOR and free.failure.sample > plan.failure.sample


def test_self_collision_and_planar_line():
    rows = [{"joint": "R", "a": 1.0, "alpha": 0.0, "d": 0.0, "theta": 0.0, "radius": 0.1}] * 3
    robot = armkit.Robot.from_dh(rows, name="planar3")
    hit = first_collision(robot, np.array([[0.0, 0.0, 0.0], [0.0, 2.6, 2.6]]), floor=None)
    assert hit.sample == 1 and hit.kind == "self" and "link 1 and link 3" in hit.reason
    assert first_collision(robot, np.array([[0.0, 0.3, 0.3]]), floor=None) is None
    # Fig. 5.6: the two-link arm's tool on a straight line
    arm = armkit.models.get("planar2")
    qa, qb = np.radians([20.0, 30.0]), np.radians([40.0, 80.0])
    plan = cartesian_line(arm, arm.fk(qa), arm.fk(qb), duration=5.0, dt=0.1, q0=qa)
    assert plan.ok and plan.max_deviation < 1e-3
    np.testing.assert_allclose(plan.samples.q[-1], qb, atol=1e-9)


def test_arc_through_three_points():
    T0 = PUMA.fk(Q_START)
    mid = T0[:3, 3] + [0.05, 0.05, 0.0]
    T1 = T0.copy()
    T1[:3, 3] += [0.1, 0.0, 0.0]
    plan = cartesian_arc(PUMA, T0, mid, T1, duration=2.0, dt=0.01, q0=Q_START)
    assert plan.ok
    centre = T0[:3, 3] + [0.05, 0.0, 0.0]
    r = np.linalg.norm(PUMA.fk(plan.samples.q)[:, :3, 3] - centre, axis=1)
    np.testing.assert_allclose(r, 0.05, atol=1e-9)
    assert plan.max_deviation < 1e-5
    with pytest.raises(ParameterError, match="one line"):
        cartesian_arc(PUMA, T0, T0[:3, 3] + [0.05, 0, 0], T1, duration=1.0, dt=0.1)


def test_bad_input():
    T0 = PUMA.fk(Q_START)
    with pytest.raises(ParameterError, match="away from T0"):
        cartesian_line(PUMA, T0, T0, duration=1.0, dt=0.1, q0=Q_START + 0.1)
    with pytest.raises(ShapeError):
        cartesian_line(PUMA, T0, T0, duration=1.0, dt=0.1, q0=Q_START[:3])
    with pytest.raises(ParameterError):
        cartesian_line(PUMA, T0, T0, duration=0.0, dt=0.1, q0=Q_START)
    with pytest.raises(ParameterError):
        cartesian_line(PUMA, T0, T0, duration=1.0, dt=0.1, q0=Q_START, profile="cubic")
    with pytest.raises(ValueError):
        cartesian_line(PUMA, np.eye(3), T0, duration=1.0, dt=0.1)


@settings(derandomize=True, max_examples=40, deadline=None)
@given(st.lists(st.floats(-2.0, 2.0), min_size=12, max_size=12))
def test_segment_distance_against_dense_sampling(v):
    p1, q1, p2, q2 = (np.array(v[i:i + 3]) for i in range(0, 12, 3))
    u = np.linspace(0.0, 1.0, 401)
    a = p1 + u[:, None] * (q1 - p1)
    b = p2 + u[:, None] * (q2 - p2)
    brute = np.linalg.norm(a[:, None] - b[None], axis=-1).min()
    d = float(segment_distance(p1, q1, p2, q2))
    assert d <= brute + 1e-12
    assert d >= brute - 0.02 * (np.linalg.norm(q1 - p1) + np.linalg.norm(q2 - p2)) - 1e-12

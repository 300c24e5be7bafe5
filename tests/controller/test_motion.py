"""Joint motion: timing at the commanded speed, synchronisation, samples, the checks."""
from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from armkit.controller import Controller
from armkit.errors import ControllerFault, ParameterError, ShapeError
from armkit.trajectory import trapezoid_time

Q1 = np.array([0.3, 1.2, -1.6, 0.0, 0.5, 0.0])


def test_joint_move_lasts_the_slowest_joints_minimum_time(puma):
    ctl = Controller(puma)
    q0 = ctl.q
    ctl.move(("joints", Q1))
    expect = max(np.atleast_1d(trapezoid_time(q0, Q1, vmax=puma.qd_max, amax=puma.qdd_max)))
    assert ctl.time == pytest.approx(math.ceil(expect / 0.01 - 1e-9) * 0.01)
    assert np.allclose(ctl.q, Q1)
    assert np.allclose(ctl.pose, puma.fk(Q1))


def test_joints_finish_together_and_respect_limits(puma):
    ctl = Controller(puma)
    q0 = ctl.q
    ctl.move(Q1)                              # a bare (n,) vector is a precision point
    s = ctl.samples
    assert s.t[0] == 0 and np.allclose(np.diff(s.t), 0.01)
    frac = (s.q - q0) / (Q1 - q0 + (Q1 == q0))
    moving = Q1 != q0
    # synchronised: every moving joint has covered the same fraction at every sample
    assert np.allclose(frac[:, moving], frac[:, moving][:, :1], atol=1e-9)
    assert np.all(np.abs(s.qd) <= puma.qd_max * (1 + 1e-9))
    assert np.allclose(s.q[-1], Q1) and np.allclose(s.qd[-1], 0)


@pytest.mark.parametrize("program, monitor", [(50, 100), (100, 50), (50, 50)])
def test_speed_percent_scales_time(puma, program, monitor):
    fast = Controller(puma)
    fast.move(Q1)
    slow = Controller(puma, speed=monitor)
    slow.set_speed(program)
    slow.move(Q1)
    frac = program / 100 * monitor / 100
    # both the speed and the acceleration limits scale by frac
    expect = max(trapezoid_time(puma.poses["ready"], Q1, vmax=puma.qd_max * frac,
                                amax=puma.qdd_max * frac))
    assert slow.time == pytest.approx(math.ceil(expect / 0.01 - 1e-9) * 0.01)
    assert slow.time > fast.time
    assert np.all(np.abs(slow.samples.qd) <= puma.qd_max * frac * (1 + 1e-9) + 1e-12)


def test_accel_percent_lengthens_the_move(puma):
    a = Controller(puma)
    a.move(Q1)
    b = Controller(puma)
    b.set_accel(25)
    b.move(Q1)
    assert b.time > a.time
    with pytest.raises(ParameterError, match="ACCEL"):
        b.set_accel(150)


def test_speed_over_rated_faults_before_moving(puma):
    ctl = Controller(puma, speed=100)
    ctl.set_speed(150)
    with pytest.raises(ControllerFault) as err:
        ctl.move(Q1)
    assert err.value.kind == "speed" and "150%" in err.value.reason
    assert ctl.time == 0 and np.allclose(ctl.q, puma.poses["ready"])


def test_joint_limit_fault_leaves_state_unchanged(puma):
    ctl = Controller(puma)
    bad = Q1.copy()
    bad[0] = 3.0                               # joint 1 limit is +-160 deg
    n_samples = len(ctl.samples)
    with pytest.raises(ControllerFault) as err:
        ctl.move(("joints", bad))
    assert err.value.kind == "joint_limit" and "joint 1" in err.value.reason
    assert ctl.time == 0 and len(ctl.samples) == n_samples
    assert np.allclose(ctl.q, puma.poses["ready"])
    assert "fault (joint_limit)" in ctl.log[-1].message


def test_floor_fault(puma):
    ctl = Controller(puma, {"floor_z": 1000})          # a floor 1 m up: the shoulder is at 0.67 m
    with pytest.raises(ControllerFault) as err:
        ctl.move(Q1)
    assert err.value.kind == "floor" and "link" in err.value.reason
    # the tool point hitting the floor: a stretched arm leaning down
    ctl2 = Controller(puma, {"floor_z": 100})
    with pytest.raises(ControllerFault) as err2:
        ctl2.move(("joints", [0, -0.78, -1.57, 0, 0, 0]))
    assert err2.value.kind == "floor"
    assert ctl2.time == 0


def test_unreachable_pose_faults(puma, down):
    ctl = Controller(puma)
    with pytest.raises(ControllerFault) as err:
        ctl.move(down(2000, 0, 300))
    assert err.value.kind == "unreachable" and "(2000.0, 0.0, 300.0) mm" in err.value.reason
    assert ctl.time == 0


def test_pose_target_uses_ik_and_reaches_it(puma, down):
    ctl = Controller(puma)
    T = down(650, 100, 450)
    ctl.move(T)
    assert np.allclose(ctl.pose, T, atol=1e-9)
    ctl.move(("pose", down(650, 100, 400)))
    assert np.allclose(ctl.pose[:3, 3], [0.65, 0.1, 0.4])


def test_config_request_applies_at_next_joint_move(puma):
    ctl = Controller(puma)
    ctl.request_config("LEFTY")
    assert ctl.requested_config == {"LEFTY"}
    ctl.request_config("righty")               # replaces its pair
    assert ctl.requested_config == {"RIGHTY"}
    q = np.array([0.2, 0.5, -2.5, -0.8, -0.6, 0.3])
    T = puma.fk(q)                             # reachable with the wrist FLIP and NOFLIP
    ctl.move(T)
    assert np.allclose(ctl.q, q, atol=1e-9) and "NOFLIP" in ctl.config
    assert ctl.requested_config == frozenset()          # used up by that move
    ctl.request_config("BELOW FLIP")
    ctl.move(("joints", puma.poses["ready"]))           # a precision point does not use it
    assert ctl.requested_config == {"BELOW", "FLIP"}
    ctl.move(T)
    assert {"BELOW", "FLIP"} <= ctl.config
    assert np.allclose(ctl.pose, T, atol=1e-9)
    ctl.move(T @ np.diag([1.0, 1.0, 1.0, 1.0]))        # no request: nearest, keeps it
    assert {"BELOW", "FLIP"} <= ctl.config
    ctl.request_config("LEFTY")
    with pytest.raises(ControllerFault) as err:         # that branch is outside the limits
        ctl.move(T)
    assert err.value.kind == "joint_limit" and "LEFTY" in err.value.reason


def test_move_joints_delta_and_drive(puma):
    ctl = Controller(puma)
    q0 = ctl.q
    ctl.move_joints_delta({1: 0.2, 3: -0.1})
    assert np.allclose(ctl.q - q0, [0.2, 0, -0.1, 0, 0, 0])
    t = ctl.time
    ctl.drive(2, -0.3, 50)
    assert np.allclose(ctl.q - q0, [0.2, -0.3, -0.1, 0, 0, 0])
    # one joint at 50 %: a triangle or trapezoid at half its rated limits
    tt = trapezoid_time(0.0, 0.3, vmax=puma.qd_max[1] * 0.5, amax=puma.qdd_max[1] * 0.5)
    assert ctl.time - t == pytest.approx(tt, abs=0.011)
    with pytest.raises(ParameterError, match="joint number"):
        ctl.drive(7, 0.1, 50)
    with pytest.raises(ControllerFault) as err:
        ctl.drive(1, 0.1, 150)
    assert err.value.kind == "speed"


def test_ready_and_via(puma):
    ctl = Controller(puma)
    ctl.move(Q1)
    ctl.ready()
    assert np.allclose(ctl.q, puma.poses["ready"])
    qv = (Q1 + puma.poses["ready"]) / 2 + np.array([0.2, 0, 0, 0, 0, 0])
    t0 = ctl.time
    ctl.move(Q1, via=("joints", qv))
    assert np.allclose(ctl.q, Q1)
    s = ctl.samples
    seg = s.q[s.t > t0 + 1e-9]
    # the path passes (close to) the via point and stays within the speed limits
    assert np.min(np.linalg.norm(seg - qv, axis=1)) < 0.02
    assert np.all(np.abs(s.qd) <= puma.qd_max * (1 + 1e-6))


def test_zero_length_move_takes_no_time(puma):
    ctl = Controller(puma)
    ctl.move(ctl.q)
    assert ctl.time == 0


def test_bad_targets_are_input_errors(puma):
    ctl = Controller(puma)
    with pytest.raises(ShapeError):
        ctl.move(("joints", [0, 1]))
    with pytest.raises(ParameterError, match="target kind"):
        ctl.move(("frame", np.eye(4)))
    with pytest.raises(ValueError):
        ctl.move(np.ones((4, 4)))
    with pytest.raises(ParameterError):
        Controller(puma, sample_dt=0)
    with pytest.raises(ParameterError):
        ctl.set_speed(-5)


def test_time_budget(puma):
    ctl = Controller(puma, max_time=0.3)
    with pytest.raises(ControllerFault) as err:
        ctl.move(Q1)
    assert err.value.kind == "time_budget" and ctl.time == 0
    with pytest.raises(ControllerFault) as err:
        ctl.delay(1.0)
    assert err.value.kind == "time_budget"


def test_tool_and_base_transforms(puma, down):
    from armkit.spatial import transl

    ctl = Controller(puma)
    ctl.set_tool(transl([0, 0, 0.1]))
    assert np.allclose(ctl.pose, puma.fk(ctl.q) @ transl([0, 0, 0.1]))
    ctl.set_base(transl([1.0, 0, 0]))
    assert np.allclose(ctl.pose, transl([1, 0, 0]) @ puma.fk(ctl.q) @ transl([0, 0, 0.1]))
    T = down(1650, 100, 450)                    # 1 m further in the world = reachable
    ctl.move(T)
    assert np.allclose(ctl.pose, T, atol=1e-9)


def test_determinism(puma):
    def run():
        ctl = Controller(puma, {"inputs": {12: [{"at": 0.7, "on": True}]}})
        ctl.move(Q1)
        ctl.wait_input(12)
        ctl.move_joints_delta({1: -0.5})
        return ctl.samples, ctl.log

    (s1, l1), (s2, l2) = run(), run()
    assert np.array_equal(s1.t, s2.t) and np.array_equal(s1.q, s2.q)
    assert l1 == l2


@settings(derandomize=True, max_examples=30, deadline=None)
@given(st.lists(st.floats(-1, 1), min_size=6, max_size=6), st.floats(5, 100))
def test_random_moves_never_exceed_limits(puma, u, speed):
    lo, hi = puma.qlim[:, 0], puma.qlim[:, 1]
    q = lo + (np.array(u) + 1) / 2 * (hi - lo)
    ctl = Controller(puma, {"floor_z": -100})
    ctl.set_speed(speed)
    ctl.move(("joints", q))
    s = ctl.samples
    frac = speed / 100
    assert np.all(np.abs(s.qd) <= puma.qd_max * frac * (1 + 1e-9) + 1e-12)
    assert np.all((s.q >= lo - 1e-9) & (s.q <= hi + 1e-9))
    assert np.allclose(ctl.q, q)


def test_unreadable_target_is_a_shape_error(puma):
    ctl = Controller(puma)
    with pytest.raises(ShapeError, match="expected a"):
        ctl.move("PICK-UP")
    with pytest.raises(ShapeError):
        ctl.move(("joints", [[1, 2], [3]]))


def test_follow_a_trajectory(puma):
    from armkit.trajectory import via

    ctl = Controller(puma)
    q0 = ctl.q
    q1 = q0 + np.array([0.3, -0.2, 0.1, 0, 0.2, 0])
    slow = via([q0, q1], [0.0, 2.0])
    ctl.follow(slow, what="playback")
    assert np.allclose(ctl.q, q1) and ctl.time == pytest.approx(2.0)
    assert "playback done" in ctl.log[-1].message
    fast = via([q1, q0], [0.0, 0.05])                 # far beyond the rated speeds: slowed
    ctl.follow(fast)
    assert np.allclose(ctl.q, q0) and ctl.time > 2.2
    assert np.all(np.abs(ctl.samples.qd) <= puma.qd_max * (1 + 1e-6))
    with pytest.raises(ParameterError, match="move to its start"):
        ctl.follow(fast)                              # starts at q1, the robot is at q0
    bad = via([q0, q0 + np.array([3.5, 0, 0, 0, 0, 0])], [0.0, 5.0])
    with pytest.raises(ControllerFault) as err:
        ctl.follow(bad)
    assert err.value.kind == "joint_limit" and np.allclose(ctl.q, q0)


def test_floor_is_checked_along_the_motion_not_only_at_its_ends(puma):
    qa = np.array([0.0, 0.0, np.radians(-100), 0, 0, 0])
    qb = np.array([0.0, 0.0, np.radians(-220), 0, 0, 0])      # the forearm swings through down
    probe = Controller(puma, {"floor_z": -10000}, q0=qa)
    probe.move(("joints", qb))
    z = puma.fk(probe.samples.q)[:, 2, 3]
    z_ends, z_min = min(z[0], z[-1]), z.min()
    assert z_min < z_ends - 0.1
    floor_mm = (z_ends + z_min) / 2 * 1e3
    ctl = Controller(puma, {"floor_z": floor_mm}, q0=qa)
    with pytest.raises(ControllerFault) as err:
        ctl.move(("joints", qb))
    assert err.value.kind == "floor" and ctl.time == 0

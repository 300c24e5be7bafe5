"""The numeric solver refuses a target that is provably beyond the reach (review s22,
item 1): ``armkit ik puma560 3 0 0`` spent 101 attempts and 2020 iterations to say
NOT_CONVERGED, although the message already knew the target was at least 2.059 m out.

The bound is :func:`armkit.kinematics.ik.reach.reach_ball` (a sum of link lengths), so
a target within it, or within ``tol`` of it, is still tried.
"""
from __future__ import annotations

import math

import numpy as np
import pytest

from armkit.kinematics.ik.numeric import _POS_W, _POSE_W, refused
from armkit.kinematics.ik.reach import beyond_reach, reach_ball
from armkit.models import get, names
from armkit.spatial import transl


def test_puma_position_only_far_target_is_out_of_reach_at_once():
    puma = get("puma560")
    r = puma.ik(transl([3.0, 0.0, 0.0]), position_only=True)
    assert r.status.name == "OUT_OF_REACH" and not r.ok
    assert r.iterations == 0 and r.q is None
    assert r.message == ("target is at least 2.059 m beyond the reach of puma560 (farther "
                         "from its shoulder than its links reach)")
    assert r.residual == (math.inf, 0.0) and r.solver == "numeric:lm"


def test_panda_far_pose_is_out_of_reach_at_once():
    panda = get("panda")
    r = panda.ik(transl([3.0, 0.0, 0.0]))
    assert r.status.name == "OUT_OF_REACH" and r.iterations == 0
    assert "at least 1.986 m beyond the reach of panda" in r.message
    with pytest.raises(Exception, match="OUT_OF_REACH"):
        r.raise_if_failed()


def test_bad_options_are_still_refused_for_a_far_target():
    from armkit.errors import ParameterError

    with pytest.raises(ParameterError, match="restarts"):
        get("panda").ik(transl([3.0, 0.0, 0.0]), restarts=-1)


def test_batch_skips_only_the_far_targets():
    panda = get("panda")
    T_ok = panda.fk(panda.poses["ready"])
    far = transl([3.0, 0.0, 0.0])
    b = panda.ik(np.stack([far, T_ok, far]), restarts=2)
    st = np.asarray(b.status)
    assert st.tolist() == [2, 0, 2]
    assert np.asarray(b.iterations)[[0, 2]].tolist() == [0, 0]
    assert np.isnan(np.asarray(b.q)[0]).all() and np.asarray(b.ok).tolist() == [False, True,
                                                                               False]
    assert "at least 1.986 m beyond the reach of panda" in b.messages[0]
    assert b.messages[1] == ""
    # the reachable target's answer is the one it gets alone (same seed: k + seed)
    alone = panda.ik(np.stack([T_ok, T_ok, T_ok]), restarts=2)
    np.testing.assert_array_equal(np.asarray(b.q)[1], np.asarray(alone.q)[1])


def test_warm_start_batch_with_a_far_target_in_the_middle():
    panda = get("panda")
    q0 = np.asarray(panda.poses["ready"])
    T0 = panda.fk(q0)
    T1 = panda.fk(q0 + 0.05)
    b = panda.ik(np.stack([T0, transl([0.0, 3.0, 0.5]), T1]), warm_start=True)
    assert np.asarray(b.status).tolist() == [0, 2, 0]


@pytest.mark.parametrize("name", ["panda", "puma560", "planar2", "stanford"])
def test_targets_just_inside_the_bound_are_tried(name):
    robot = get(name)
    centre, radius = reach_ball(robot)
    for direction in ([1.0, 0.0, 0.0], [0.0, 0.6, 0.8], [-0.6, 0.0, -0.8]):
        u = np.asarray(direction)
        for extra in (-1e-3, 0.0, 0.5e-9):        # inside, on the ball, within tol of it
            T = transl(centre + (radius + extra) * u)
            far, no = refused(robot, T, _POS_W, 1e-9)
            assert not no, (name, direction, extra, far)
            r = robot.ik(T, method="numeric", position_only=True, restarts=0, max_iter=3)
            assert r.status.name != "OUT_OF_REACH"
            assert r.iterations > 0
        T = transl(centre + (radius + 1e-3) * u)     # 1 mm beyond: refused
        assert refused(robot, T, _POS_W, 1e-9)[1]
        r = robot.ik(T, method="numeric", position_only=True)
        assert r.status.name == "OUT_OF_REACH" and r.iterations == 0


def test_planar2_stretched_on_the_bound_still_solves():
    planar = get("planar2")
    T = planar.fk([0.0, 0.0])
    assert beyond_reach(planar, T) < 1e-12
    r = planar.ik(T, method="numeric", position_only=True)
    assert r.status.name != "OUT_OF_REACH" and r.iterations > 0
    assert r.residual[0] < 1e-6


@pytest.mark.parametrize("name", names())
def test_no_fk_pose_is_ever_refused(name):
    robot = get(name)
    rng = np.random.default_rng(7)
    lo, hi = robot.qlim[:, 0], robot.qlim[:, 1]
    Q = rng.uniform(lo, hi, (500, robot.n))
    Q = np.concatenate([Q, lo[None], hi[None]])
    T = robot.fk(Q)
    assert not refused(robot, T, _POSE_W, 0.0)[1].any()


def test_a_task_without_z_is_not_refused():
    """Only x and y weighed: the ball in 3-D says nothing, so the solver still tries."""
    puma = get("puma560")
    T = transl([0.3, 0.0, 5.0])
    assert not refused(puma, T, np.array([1.0, 1, 0, 0, 0, 0]), 1e-9)[1]
    r = puma.ik(T, weights=[1, 1, 0, 0, 0, 0], restarts=1)
    assert r.status.name != "OUT_OF_REACH" and r.iterations > 0

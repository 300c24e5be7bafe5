"""Out of reach, boundary, singular targets; determinism; bad input; result records."""
from __future__ import annotations

import math

import numpy as np
import pytest

from armkit import Robot
from armkit.errors import (
    IKFailedError,
    NoClosedFormError,
    NonFiniteError,
    ParameterError,
    ShapeError,
    UnknownNameError,
)
from armkit.kinematics.ik import IKBatchResult, IKStatus, config_of, ik, ik_all, parse_config
from armkit.models import get
from armkit.spatial import rotx, transl

PUMA_BETA = math.atan2(0.4318, 0.0203)


def test_planar_out_of_reach_says_by_how_much():
    arm = get("planar2")
    assert ik_all(arm, transl([2.5, 0, 0])) == []
    r = ik(arm, transl([0, 2.5, 0]))
    assert not r.ok and r.status == IKStatus.OUT_OF_REACH and r.q is None
    assert r.message == "target is 0.500 m beyond the reach of planar2"
    with pytest.raises(IKFailedError, match="OUT_OF_REACH: target is 0.500 m"):
        r.raise_if_failed()


def test_planar_fully_stretched_has_exactly_one_solution():
    arm = get("planar2")
    sols = ik_all(arm, transl([0, 2.0, 0]))
    assert len(sols) == 1
    s = sols[0]
    assert s.ok and s.status == IKStatus.SINGULAR
    np.testing.assert_allclose(s.q, [math.pi / 2, 0.0], atol=1e-12)
    # a hair beyond full stretch, within tol: still the one solution; beyond tol: none
    assert ik(arm, transl([0, 2.0 + 5e-10, 0])).ok
    assert ik(arm, transl([0, 2.0 + 5e-9, 0])).status == IKStatus.OUT_OF_REACH


def test_planar_off_plane_is_not_ok():
    r = ik(get("planar2"), transl([1.0, 1.0, 0.1]))
    assert not r.ok and r.status == IKStatus.OUT_OF_REACH
    assert r.message == "target is 0.100 m off the plane of planar2"


def test_puma_out_of_reach_amount():
    puma = get("puma560")
    T = puma.fk([0, 0, -PUMA_BETA, 0, 0, 0])    # forearm in line with the upper arm
    full = ik(puma, T)
    assert full.ok and full.status == IKStatus.SINGULAR
    T2 = T.copy()
    T2[0, 3] += 0.132
    r = ik(puma, T2)
    assert r.message == "target is 0.132 m beyond the reach of puma560"
    assert ik_all(puma, T2) == []


def test_puma_inside_offset_cylinder():
    puma = get("puma560")
    r = ik(puma, transl([0.05, 0.0, 0.9]))
    assert r.status == IKStatus.OUT_OF_REACH and "inside" in r.message
    assert r.message.startswith("target is 0.100 m inside")


def test_elbow_singular_wrist_centre_on_z0_holds_theta1():
    arm = get("elbow3")
    T = transl([0.0, 0.0, 1.0])
    r = ik(arm, T, q0=[0.7, 0.0, 0.0])
    assert r.ok and r.status == IKStatus.SINGULAR and r.q[0] == pytest.approx(0.7)
    np.testing.assert_allclose(arm.fk(r.q)[:3, 3], [0, 0, 1.0], atol=1e-12)
    sols = ik_all(arm, T, q0=[-0.4, 0.0, 0.0])
    assert len(sols) == 4 and all(s.status == IKStatus.SINGULAR for s in sols)
    assert {round(math.remainder(s.q[0] + 0.4, math.pi), 12) for s in sols} == {0.0}
    # default q0 is the ready pose (theta1 = 0)
    assert ik(arm, T).q[0] == pytest.approx(0.0)


def test_puma_wrist_singularity_theta5_zero():
    puma = get("puma560")
    q = np.array([0.2, 0.3, -1.0, 0.5, 0.0, 0.4])
    T = puma.fk(q)
    r = ik(puma, T, q0=[0.2, 0.3, -1.0, 0.1, 0.0, 0.0])
    assert r.ok and r.status == IKStatus.SINGULAR
    assert r.q[3] == pytest.approx(0.1) and abs(r.q[4]) < 1e-12
    assert r.q[3] + r.q[5] == pytest.approx(0.9)    # theta4 + theta6 is what is fixed
    np.testing.assert_allclose(puma.fk(r.q), T, atol=1e-12)


def test_scara_orientation_it_cannot_take():
    sc = get("scara")
    T = sc.fk([0.3, 0.5, 0.1, 0.2])
    r = ik(sc, T @ rotx(0.01, homogeneous=True))
    assert not r.ok and r.status == IKStatus.OUT_OF_REACH and "orientation" in r.message
    assert ik(sc, T).task == ("x", "y", "z", "rz")


def test_joint_limits_branch_reported():
    sols = ik_all(get("puma560"), get("puma560").fk([0.3, 0.5, -2.0, 0.1, -0.4, 0.2]))
    bad = [s for s in sols if s.status == IKStatus.JOINT_LIMITS]
    assert bad and all(not s.ok and s.q is not None and "outside its limits" in s.message
                       for s in bad)


def test_wrap_into_limits():
    """Angles are moved by 2 pi into the limits where an equivalent angle exists."""
    sc = get("scara")                      # joint 4 has limits +-360 deg
    q = np.array([0.3, 0.5, 0.1, 5.5])
    r = ik(sc, sc.fk(q), q0=q)
    np.testing.assert_allclose(r.q, q, atol=1e-12)
    r2 = ik(sc, sc.fk(q), q0=[0.3, 0.5, 0.1, 0.0])
    assert r2.q[3] == pytest.approx(5.5 - 2 * math.pi)


def test_config_selects_branch_and_errors():
    puma = get("puma560")
    T = puma.fk([0.3, 0.5, -2.0, 0.1, -0.4, 0.2])
    for cfg in ("RIGHTY ABOVE NOFLIP", "righty,above,noflip", ["RIGHTY", "UP", "NOFLIP"]):
        assert ik(puma, T, config=cfg).config == frozenset({"RIGHTY", "ABOVE", "NOFLIP"})
    r = ik(puma, T, config="LEFTY")
    assert "LEFTY" in r.config
    with pytest.raises(UnknownNameError, match="unknown configuration label 'SIDEWAYS'"):
        ik(puma, T, config="SIDEWAYS")
    with pytest.raises(ParameterError, match="both LEFTY and RIGHTY"):
        parse_config("LEFTY RIGHTY")
    with pytest.raises(ParameterError, match="names no configuration"):
        ik(get("planar2"), transl([1, 1, 0]), config="FLIP")
    with pytest.raises(ParameterError, match="numeric solver"):
        ik(get("panda"), get("panda").fk(get("panda").poses["ready"]), config="LEFTY")


def test_no_closed_form_and_dh_mismatch():
    panda = get("panda")
    with pytest.raises(NoClosedFormError):
        ik_all(panda, panda.fk(panda.poses["ready"]))
    assert config_of(panda, panda.poses["ready"]) == frozenset()
    # a PUMA-family robot whose table breaks the closed form's assumptions: numeric
    # (a shoulder offset a1 is a PUMA-like arm since issue 16; a4 != 0 is not spherical)
    rows = get("puma560").dh_table()
    rows[3]["a"] = 0.05
    odd = Robot.from_dh(rows, name="odd", family="puma")
    with pytest.raises(NoClosedFormError, match="a4 = a5 = 0"):
        ik_all(odd, odd.fk(np.zeros(6)))
    q = np.array([0.1, 0.6, -1.5, 0.2, -0.4, 0.3])
    r = ik(odd, odd.fk(q), q0=q + 0.02)
    assert r.ok and r.solver == "numeric:lm"
    with pytest.raises(NoClosedFormError):
        ik(odd, odd.fk(q), method="closed")


def test_numeric_is_deterministic():
    panda = get("panda")
    T = panda.fk([1.0, 0.5, -0.8, -1.2, 0.7, 2.1, -0.9])
    a = ik(panda, T, q0=np.zeros(7) + [0, 0, 0, -1.5, 0, 1.5, 0])
    b = ik(panda, T, q0=np.zeros(7) + [0, 0, 0, -1.5, 0, 1.5, 0])
    np.testing.assert_array_equal(a.q, b.q)
    assert a.iterations == b.iterations
    c = ik(panda, T, seed=5)
    assert c.ok


def test_numeric_unreachable_reports_not_converged():
    """A task without z is not refused by the reach ball: the caps are used up."""
    panda = get("panda")
    r = ik(panda, transl([2.0, 0, 0.5]), restarts=3, max_iter=20, weights=[1, 1, 0, 0, 0, 0])
    assert not r.ok and r.status == IKStatus.NOT_CONVERGED
    assert r.iterations == 80 and "after 4 attempts" in r.message


def test_numeric_beyond_the_reach_ball_is_out_of_reach_without_iterating():
    panda = get("panda")
    r = ik(panda, transl([2.0, 0, 0.5]), restarts=3, max_iter=20)
    assert not r.ok and r.status == IKStatus.OUT_OF_REACH
    assert r.iterations == 0 and "at least 0.974 m beyond the reach of panda" in r.message


def test_caps_and_tolerances_are_used():
    panda = get("panda")
    T = panda.fk([0.4, 0.2, -0.3, -2.0, 0.2, 1.9, 0.3])
    loose = ik(panda, T, tol=1e-3, rot_tol=1e-3)
    tight = ik(panda, T)
    assert loose.ok and tight.ok and loose.iterations < tight.iterations
    assert loose.residual[0] <= 1e-3 and tight.residual[0] <= 1e-9
    one = ik(panda, T, max_iter=1, restarts=0)
    assert one.iterations == 1 and not one.ok


def test_bad_input():
    puma = get("puma560")
    with pytest.raises(ShapeError):
        ik(puma, np.eye(3))
    with pytest.raises(NonFiniteError):
        ik(puma, np.full((4, 4), np.nan))
    with pytest.raises(ParameterError):
        ik(puma, 2 * np.eye(4))
    with pytest.raises(ParameterError, match="unknown option"):
        ik(puma, np.eye(4), weigths=[1] * 6)
    with pytest.raises(ParameterError):
        ik(puma, np.eye(4), tol=-1.0)
    with pytest.raises(ShapeError):
        ik(puma, np.eye(4), q0=[0, 0])
    with pytest.raises(ParameterError):
        ik(get("panda"), np.eye(4), max_iter=0)
    with pytest.raises(ParameterError):
        ik(get("panda"), np.eye(4), weights=[0, 0, 0, 1, 1, 1])


def test_batch_record_and_iteration():
    puma = get("puma560")
    Q = np.array([[0.3, 0.5, -2.0, 0.1, -0.4, 0.2], [0.0, 0.0, -PUMA_BETA, 0, 0, 0]])
    T = puma.fk(Q)
    T[1, 0, 3] += 0.5
    b = ik(puma, T)
    assert isinstance(b, IKBatchResult) and len(b) == 2
    assert b.ok.tolist() == [True, False]
    assert b.status.tolist() == [IKStatus.SOLVED, IKStatus.OUT_OF_REACH]
    assert np.isnan(b.q[1]).all() and b.messages[1].startswith("target is 0.500 m beyond")
    items = list(b)
    assert items[0].ok and items[1].q is None and items[1].message == b.messages[1]
    with pytest.raises(IKFailedError, match="1 of 2 targets failed"):
        b.raise_if_failed()
    assert b[-1].status == IKStatus.OUT_OF_REACH
    np.testing.assert_allclose(b[0].raise_if_failed(), Q[0], atol=1e-12)


def test_warm_start_follows_a_path():
    panda = get("panda")
    q0 = np.array([0.1, -0.3, 0.1, -2.0, 0.1, 1.8, 0.6])
    T0 = panda.fk(q0)
    poses = np.repeat(T0[None], 30, axis=0)
    poses[:, 0, 3] += np.linspace(0.0, 0.15, 30)
    path = ik(panda, poses, q0=q0, warm_start=True)
    assert path.all_ok
    steps = np.abs(np.diff(np.vstack([q0, path.q]), axis=0)).max(axis=1)
    assert steps.max() < 0.1     # no jump to another branch along the path


@pytest.mark.parametrize("name", ["puma560", "panda", "planar2"])
def test_bad_targets_raise_for_every_solver(name):
    robot = get(name)
    T = np.repeat(np.eye(4)[None], 3, axis=0)
    T[2, 0, 0] = np.nan
    with pytest.raises(NonFiniteError):
        ik(robot, T)
    T[2] = np.diag([1.0, 1.0, -1.0, 1.0])      # a reflection
    with pytest.raises(ParameterError, match=r"T\[2\]"):
        ik(robot, T)
    if name != "panda":
        with pytest.raises(ParameterError):
            ik_all(robot, T)

"""Differential motion: Jacobian vs finite differences, reference data, manipulability,
singularities, analytic Jacobian, velocities both ways, null space, symbolic Jacobian."""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from armkit.errors import NoSolutionError, ParameterError, ShapeError
from armkit.kinematics.differential import (
    analytic_jacobian,
    condition_number,
    damping_factor,
    joint_rates,
    limit_avoidance,
    manipulability,
    singular_values,
    singularity_report,
    task_rows,
    twist,
)
from armkit.models import get, names
from armkit.spatial import r2rpy, r2zyz

DATA = Path(__file__).resolve().parents[2] / "data"
ROBOTS = sorted(names())


def rand_q(r, seed):  # type: ignore[no-untyped-def]
    return np.random.default_rng(seed).uniform(r.qlim[:, 0], r.qlim[:, 1])


@settings(derandomize=True, max_examples=30, deadline=None)
@given(st.sampled_from(ROBOTS), st.integers(0, 10 ** 6))
def test_twist_matches_central_differences_of_fk(name: str, seed: int) -> None:
    r = get(name)
    q = rand_q(r, seed)
    qd = np.random.default_rng(seed + 1).uniform(-1, 1, r.n)
    h = 1e-6
    Tp, Tm = r.fk(q + h * qd), r.fk(q - h * qd)
    v = (Tp[:3, 3] - Tm[:3, 3]) / (2 * h)
    Rdot = (Tp[:3, :3] - Tm[:3, :3]) / (2 * h)
    W = Rdot @ r.fk(q)[:3, :3].T
    w = np.array([W[2, 1], W[0, 2], W[1, 0]])
    np.testing.assert_allclose(twist(r, q, qd), np.r_[v, w], atol=1e-7)


def test_puma_jacobian_reference_and_twist_batch() -> None:
    d = json.loads((DATA / "puma560_jacobian.json").read_text())
    r = get("puma560")
    Q, J = np.array(d["q"]), np.array(d["J"])
    qd = np.linspace(-1, 1, 6)
    np.testing.assert_allclose(twist(r, Q, np.tile(qd, (len(Q), 1))), J @ qd, atol=1e-12)
    np.testing.assert_allclose(manipulability(r, Q), np.abs(np.linalg.det(J)), atol=1e-12)


def test_planar2_measures_as_in_lecture_8() -> None:
    r = get("planar2")
    for q2 in (0.3, 1.0, 2.0, -0.7):
        q = [0.4, q2]
        assert manipulability(r, q, task="vx vy") == pytest.approx(abs(np.sin(q2)), abs=1e-12)
        s = singular_values(r, q, task="vx vy")
        assert condition_number(r, q, task="vx vy") == pytest.approx(s[0] / s[1])
    assert condition_number(r, [0.4, 0.0], task="vx vy") == np.inf
    assert condition_number(r, [0.4, 1e-13], task="vx vy", tol=0.0) > 1e12


def test_singularity_report_names_lost_directions() -> None:
    r = get("planar2")
    rep = singularity_report(r, [0.3, 0.0], task="vx vy")
    assert rep.singular and rep.rank == 1 and not rep.ok
    assert rep.lost[0].name.startswith("radial")
    np.testing.assert_allclose(np.abs(rep.lost[0].vector), np.abs([np.cos(.3), np.sin(.3)]),
                               atol=1e-9)
    with pytest.raises(NoSolutionError, match="lost direction"):
        rep.raise_if_failed()
    ok = singularity_report(r, [0.3, 1.0], task="vx vy")
    assert ok.ok and ok.lost == () and "regular" in str(ok)
    # PUMA wrist singularity (q5 = 0): one direction lost, the joint null space rotates
    # joints 4 and 6 oppositely
    rep = singularity_report(get("puma560"), [0.1, 0.5, -0.3, 0.2, 0.0, 0.4])
    assert rep.singular and len(rep.lost) == 1
    v = rep.stuck_joints[0]
    assert abs(v[3]) == pytest.approx(abs(v[5]), abs=1e-9) and abs(v[3]) > 0.5


@pytest.mark.parametrize("rep,conv", [("RPY", r2rpy), ("ZYZ", r2zyz)])
def test_analytic_jacobian_matches_angle_differences(rep: str, conv) -> None:  # type: ignore[no-untyped-def]
    r = get("puma560")
    q = np.array([0.1, 0.6, -0.4, 0.3, 0.5, 0.2])
    qd = np.array([0.3, -0.2, 0.5, 0.1, -0.4, 0.6])
    Ja = analytic_jacobian(r, q, representation=rep).raise_if_failed()
    h = 1e-6
    ang_rate = (conv(r.fk(q + h * qd)[:3, :3]) - conv(r.fk(q - h * qd)[:3, :3])) / (2 * h)
    np.testing.assert_allclose(Ja[3:] @ qd, ang_rate, atol=1e-7)


def test_analytic_jacobian_gimbal_lock_is_reported() -> None:
    r = get("puma560")
    # ready pose: tool z straight up, ZYZ a = 0
    res = analytic_jacobian(r, r.poses["ready"], representation="ZYZ")
    assert not res.ok and np.isnan(res.J[3:]).all()
    with pytest.raises(NoSolutionError, match="gimbal"):
        res.raise_if_failed()
    batch = analytic_jacobian(r, np.array([r.poses["ready"], [0.1, 0.6, -0.4, 0.3, 0.5, 0.2]]),
                              representation="ZYZ")
    assert batch.ok.tolist() == [False, True]
    with pytest.raises(ParameterError):
        analytic_jacobian(r, r.poses["ready"], representation="XYZ")


def test_joint_rates_invert_twist_and_damping() -> None:
    r = get("puma560")
    q = np.array([0.1, 0.6, -0.4, 0.3, 0.5, 0.2])
    qd = np.array([0.3, -0.2, 0.5, 0.1, -0.4, 0.6])
    v = twist(r, q, qd)
    np.testing.assert_allclose(joint_rates(r, q, v), qd, atol=1e-10)
    # at the wrist singularity the damped solution stays bounded
    qs = np.array([0.1, 0.6, -0.4, 0.3, 0.0, 0.2])
    rep = singularity_report(r, qs)
    bad = rep.lost[0].vector
    out = joint_rates(r, qs, bad)
    assert np.linalg.norm(out) <= 1 / (2 * 0.05) + 1e-9
    assert damping_factor(0.06) == 0.0 and damping_factor(0.0) == pytest.approx(0.05 ** 2)


def test_null_space_motion_keeps_the_tool_still() -> None:
    r = get("panda")   # 7 joints: redundant
    q = np.array([0.2, 0.3, -0.1, -1.8, 0.1, 2.0, 0.5])
    z = limit_avoidance(r, q, gain=5.0)
    qd = joint_rates(r, q, np.zeros(6), secondary=z)
    assert np.linalg.norm(qd) > 1e-4
    np.testing.assert_allclose(twist(r, q, qd), np.zeros(6), atol=1e-12)
    # it moves the joints toward the middle of their ranges
    mid = r.qlim.mean(axis=1)
    span = r.qlim[:, 1] - r.qlim[:, 0]
    H = lambda x: (((x - mid) / span) ** 2).sum()
    assert H(q + 0.01 * qd) < H(q)


def test_task_rows_and_errors() -> None:
    assert task_rows("all") == (0, 1, 2, 3, 4, 5)
    assert task_rows(["wz", "vx"]) == (0, 5)
    with pytest.raises(ParameterError):
        task_rows("vq")
    with pytest.raises(ShapeError):
        joint_rates(get("planar2"), [0, 1], [1.0, 2.0, 3.0], task="vx vy")


def test_symbolic_planar_jacobian_homework() -> None:
    from armkit.kinematics.symbolic_jacobian import jacobian_symbolic

    sj = jacobian_symbolic(get("planar2"), task="vx vy", lengths="l")
    import sympy as sp

    l1, l2, c1, c12, s1, s12 = sp.symbols("l1 l2 c1 c12 s1 s12", real=True)
    assert sp.simplify(sj.J - sp.Matrix([[-l1 * s1 - l2 * s12, -l2 * s12],
                                         [l1 * c1 + l2 * c12, l2 * c12]])) == sp.zeros(2, 2)
    assert "l1 c1 + l2 c12" in str(sj)
    q = np.array([0.4, -1.1])
    np.testing.assert_allclose(sj.evaluate(q, {"l1": 1.0, "l2": 1.0}),
                               get("planar2").jacobian(q)[:2], atol=1e-14)


@pytest.mark.parametrize("name", ["cylindrical3", "scara", "stanford"])
def test_symbolic_jacobian_equals_numeric(name: str) -> None:
    from armkit.kinematics.symbolic_jacobian import jacobian_symbolic

    r = get(name)
    sj = jacobian_symbolic(r, numeric=True)
    q = rand_q(r, 4)
    np.testing.assert_allclose(sj.evaluate(q), r.jacobian(q), atol=1e-12)

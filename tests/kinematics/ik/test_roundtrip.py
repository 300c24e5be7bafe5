"""Round trips q -> fk -> ik_all (every closed-form zoo robot) and q -> fk -> ik (Panda)."""
from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from armkit.kinematics.ik import IKStatus, config_of, ik, ik_all
from armkit.models import get

CLOSED = ["planar2", "cartesian3", "cylindrical3", "spherical3", "scara", "elbow3",
          "elbow3_offset", "puma560", "stanford"]


def _q(robot, u):
    lo, hi = robot.qlim[:, 0], robot.qlim[:, 1]
    return lo + (hi - lo) * np.asarray(u)


def _unit(n):
    return st.lists(st.floats(0.0, 1.0), min_size=n, max_size=n)


@pytest.mark.parametrize("name", CLOSED)
def test_original_q_among_solutions(name):
    robot = get(name)

    @settings(derandomize=True, max_examples=40, deadline=None)
    @given(_unit(robot.n))
    def check(u):
        q = _q(robot, u)
        T = robot.fk(q)
        sols = ik_all(robot, T, q0=q)
        hits = [s for s in sols if s.q is not None and np.allclose(s.q, q, atol=1e-7)]
        if not hits:
            # within rounding of a singular surface (the shoulder-offset arm's wrist point on
            # the cylinder r = d) the data fix an angle only to about sqrt(rounding) / distance:
            # there, and only there, accept the branch that reproduces T to 1e-9 with q
            # within 1e-3
            sv = np.linalg.svd(robot.jacobian(q)[:3], compute_uv=False)
            if sv[-1] < 1e-3 * sv[0]:
                hits = [s for s in sols if s.q is not None and s.residual[0] <= 1e-9
                        and np.allclose(np.angle(np.exp(1j * (s.q - q))), 0.0, atol=1e-3)]
        assert hits, f"{name}: q={q.tolist()} not among {sols}"
        sv = np.linalg.svd(robot.jacobian(q)[:3], compute_uv=False)
        if sv[-1] < 1e-3 * sv[0] and not hits[0].ok:
            # q on a joint limit and within rounding of a singular surface (u = 0 puts the
            # Stanford arm's wrist on its shoulder cylinder): the data fix the joints only
            # to ~sqrt(rounding), so a branch may land 1e-8 outside the limit, reported
            # honestly as JOINT_LIMITS; it must then be just outside, and reproduce T
            lo, hi = robot.qlim[:, 0], robot.qlim[:, 1]
            over = np.maximum(lo - hits[0].q, hits[0].q - hi).max()
            assert hits[0].status == IKStatus.JOINT_LIMITS and over < 1e-6, hits[0]
            assert hits[0].residual[0] <= 1e-9
        else:
            assert hits[0].ok
        for s in sols:
            # never a wrong answer: ok means within limits and reproduces T
            if s.ok:
                assert robot.within_limits(s.q)
                assert s.residual[0] <= 1e-9 and s.residual[1] <= 1e-9
            if s.status == IKStatus.SOLVED:
                assert config_of(robot, s.q) == s.config
        assert config_of(robot, q) == hits[0].config or hits[0].status == IKStatus.SINGULAR

    check()


@pytest.mark.parametrize("name", CLOSED)
def test_batch_equals_single(name):
    robot = get(name)
    rng = np.random.default_rng(7)
    Q = _q(robot, rng.random((25, robot.n)))
    T = robot.fk(Q)
    q0 = robot.poses["ready"]
    batch = ik(robot, T, q0=q0)
    assert len(batch) == 25 and batch.q.shape == (25, robot.n)
    for k, r in enumerate(batch):
        one = ik(robot, T[k], q0=q0)
        assert one.status == r.status and one.config == r.config
        np.testing.assert_array_equal(one.q, r.q)
    per_branch = ik_all(robot, T, q0=q0)
    singles = [ik_all(robot, T[k], q0=q0, unique=False) for k in range(25)]
    for b, br in enumerate(per_branch):
        for k in range(25):
            s = singles[k]
            if s:
                assert br[k].status == s[b].status
                np.testing.assert_array_equal(br[k].q, s[b].q)


def test_puma_matches_rtb_ikine_a(data):
    """All 8 branches agree with roboticstoolbox-python's ikine_a (modulo 2 pi), and the
    labels agree with its letters."""
    ref = data("puma560_ikine_a.json")
    letters = {"l": "LEFTY", "r": "RIGHTY", "u": "ABOVE", "d": "BELOW", "n": "NOFLIP",
               "f": "FLIP"}
    puma = get("puma560")
    for case in ref["cases"]:
        T = np.array(case["T"])
        sols = ik_all(puma, T, unique=False)
        if not case["reachable"]:
            assert sols == [] and not ik(puma, T).ok
            assert ik(puma, T).status == IKStatus.OUT_OF_REACH
            continue
        mine = {s.config: s for s in sols}
        for cfg, sol in case["solutions"].items():
            s = mine[frozenset(letters[c] for c in cfg)]
            d = (s.q - np.array(sol["q"]) + np.pi) % (2 * np.pi) - np.pi
            assert np.max(np.abs(d)) < 1e-9
            assert s.ok == sol["within_qlim_mod_2pi"]
        q_true = np.array(case["q_true"])
        want = frozenset(letters[c] for c in case["configs_matching_q_true"][0])
        assert config_of(puma, q_true) == want
        r = ik(puma, T, config=want)
        d = (r.q - q_true + np.pi) % (2 * np.pi) - np.pi
        assert np.max(np.abs(d)) < 1e-9


def test_panda_numeric_round_trip():
    panda = get("panda")
    rng = np.random.default_rng(3)
    Q = _q(panda, rng.random((40, 7)))
    T = panda.fk(Q)
    res = ik(panda, T)
    assert res.all_ok, res.messages
    assert panda.within_limits(res.q).all()
    np.testing.assert_allclose(panda.fk(res.q), T, atol=3e-9)
    assert np.all(res.residual <= 1e-9)
    assert res.solver == "numeric:lm" and res.task == ("x", "y", "z", "rx", "ry", "rz")


@pytest.mark.parametrize("name, q", [
    ("puma560", [0.4, 0.6, -2.2, 0.3, -0.5, 0.2]), ("stanford", [0.3, -0.4, 0.7, 0.2, 0.6, -0.1]),
    ("scara", [0.5, 1.1, 0.12, -0.4]), ("elbow3_offset", [0.3, 0.8, -1.4])])
def test_numeric_agrees_with_closed_form(name, q):
    """The numeric solver, started near q, lands on q's branch (solutions are isolated)."""
    robot = get(name)
    q = np.array(q)
    T = robot.fk(q)
    kw = {"position_only": True} if robot.n == 3 else {}
    r = ik(robot, T, q0=q + 0.01, method="numeric", **kw)
    assert r.ok
    np.testing.assert_allclose(r.q, q, atol=1e-6)


def test_numeric_prismatic_and_position_only():
    cyl = get("cylindrical3")
    q = np.array([0.7, 0.3, 0.5])
    r = ik(cyl, cyl.fk(q), method="numeric", position_only=True)
    assert r.ok and r.task == ("x", "y", "z")
    np.testing.assert_allclose(r.q, q, atol=1e-8)


def test_weights_scale_the_task():
    panda = get("panda")
    T = panda.fk([0.2, -0.2, 0.1, -1.8, 0.1, 1.6, 0.5])
    r = ik(panda, T, weights=[1, 1, 1, 0, 0, 0.5])
    assert r.ok and r.task == ("x", "y", "z", "rz")
    assert np.linalg.norm(panda.fk(r.q)[:3, 3] - T[:3, 3]) <= 1e-9


@pytest.mark.parametrize("name", CLOSED)
def test_base_and_tool_are_removed(name):
    """A base transform (and a tool, where the closed form allows one) is taken out
    before solving."""
    from armkit.spatial import rotx, rotz, transl

    robot = get(name)
    base = transl([0.1, -0.2, 0.3])
    base[:3, :3] = rotz(0.4) @ rotx(0.2)
    tool = transl([0.01, 0.02, 0.1]) if robot.n > 3 or name == "cartesian3" else np.eye(4)
    moved = robot.replace(base=base, tool=tool)
    rng = np.random.default_rng(4)
    for _ in range(10):
        q = _q(robot, rng.random(robot.n))
        sols = ik_all(moved, moved.fk(q), q0=q)
        assert any(s.ok and np.allclose(s.q, q, atol=1e-7) for s in sols)

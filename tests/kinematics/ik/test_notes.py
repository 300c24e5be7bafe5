"""Lecture 11's formulas and figures, and the slips of the notes (see docs/ik.md)."""
from __future__ import annotations

import math

import numpy as np
import pytest

from armkit.kinematics.ik import config_of, ik_all
from armkit.models import get
from armkit.spatial import notes_atan2, transl


def test_fig_11_1_two_elbow_solutions():
    """Fig. 11.1: a reachable point of the two-link arm has an elbow-up and an elbow-down
    solution. a1 = a2 = 1, target (1, 1): theta = (90, -90) deg and (0, 90) deg."""
    arm = get("planar2")
    sols = ik_all(arm, transl([1.0, 1.0, 0.0]))
    assert [sorted(s.config) for s in sols] == [["ABOVE"], ["BELOW"]]
    up, down = (np.degrees(s.q) for s in sols)
    np.testing.assert_allclose(up, [90.0, -90.0], atol=1e-12)
    np.testing.assert_allclose(down, [0.0, 90.0], atol=1e-12)
    for s in sols:
        assert s.ok and s.status.name == "SOLVED" and s.task == ("x", "y")
        np.testing.assert_allclose(arm.fk(s.q)[:3, 3], [1, 1, 0], atol=1e-12)


def test_planar_law_of_cosines_D():
    """cos(theta2) = (x^2 + y^2 - a1^2 - a2^2) / (2 a1 a2) := D."""
    arm = get("planar2")
    x, y = 1.3, 0.4
    D = (x * x + y * y - 2.0) / 2.0
    for s in ik_all(arm, transl([x, y, 0.0])):
        assert math.cos(s.q[1]) == pytest.approx(D, abs=1e-14)


def test_slip_planar_theta1_needs_atan2():
    """The notes' theta1 = tan^-1(y/x) - ... is wrong for x < 0; atan2 is right."""
    a1 = a2 = 1.0
    x, y = -1.2, 0.5
    D = (x * x + y * y - a1 * a1 - a2 * a2) / (2 * a1 * a2)
    t2 = math.atan2(math.sqrt(1 - D * D), D)
    naive = math.atan(y / x) - math.atan2(a2 * math.sin(t2), a1 + a2 * math.cos(t2))
    right = math.atan2(y, x) - math.atan2(a2 * math.sin(t2), a1 + a2 * math.cos(t2))
    arm = get("planar2")
    p_naive = arm.fk([naive, t2])[:2, 3]
    p_right = arm.fk([right, t2])[:2, 3]
    assert np.linalg.norm(p_naive - [x, y]) > 1.0
    np.testing.assert_allclose(p_right, [x, y], atol=1e-12)
    assert any(np.allclose(s.q, [right, t2], atol=1e-12)
               for s in ik_all(arm, transl([x, y, 0.0])))


def test_elbow_theta1_two_ways_and_theta3_from_D():
    """theta1 = Atan2(xc, yc) and pi + Atan2(xc, yc) (notes' argument order); theta3 =
    Atan2(D, +-sqrt(1 - D^2)); theta2 on the pi + ... branches needs -r (a slip)."""
    arm = get("elbow3")
    d1, a2, a3 = 0.5, 0.4, 0.4
    xc, yc, zc = 0.3, 0.2, 0.7
    sols = ik_all(arm, transl([xc, yc, zc]))
    assert len(sols) == 4
    phi = float(notes_atan2(xc, yc))
    r, s = math.hypot(xc, yc), zc - d1
    D = (r * r + s * s - a2 * a2 - a3 * a3) / (2 * a2 * a3)
    t1s = sorted({round(math.remainder(x.q[0], 2 * math.pi), 12) for x in sols})
    assert t1s == sorted([round(phi, 12), round(math.remainder(phi + math.pi, 2 * math.pi), 12)])
    for x in sols:
        assert math.cos(x.q[2]) == pytest.approx(D, abs=1e-12)
    # theta2 = Atan2(r, s) - Atan2(a2 + a3 c3, a3 s3) on the first branch ...
    t3 = math.atan2(math.sqrt(1 - D * D), D)
    t2 = math.atan2(s, r) - math.atan2(a3 * math.sin(t3), a2 + a3 * math.cos(t3))
    np.testing.assert_allclose(arm.fk([phi, t2, t3])[:3, 3], [xc, yc, zc], atol=1e-12)
    # ... but with theta1 = pi + phi the formula as printed misses; -r fixes it
    t1b = phi + math.pi
    printed = math.atan2(s, r) - math.atan2(a3 * math.sin(t3), a2 + a3 * math.cos(t3))
    fixed = math.atan2(s, -r) - math.atan2(a3 * math.sin(t3), a2 + a3 * math.cos(t3))
    assert np.linalg.norm(arm.fk([t1b, printed, t3])[:3, 3] - [xc, yc, zc]) > 0.1
    np.testing.assert_allclose(arm.fk([t1b, fixed, t3])[:3, 3], [xc, yc, zc], atol=1e-12)


def test_offset_phi_minus_alpha_and_right_arm_slip():
    """Left/right arm with a shoulder offset d: theta1 = phi - alpha. With the zoo's table
    (d along +z1) alpha = Atan2(+-sqrt(r^2 - d^2), -d) (notes' order); the right-arm
    formula as printed (phi - Atan2(-sqrt, -d)) disagrees with its own derivation
    theta1 = alpha + beta, beta = Atan2(-sqrt, -d)."""
    arm = get("elbow3_offset")
    d = 0.15
    xc, yc, zc = 0.35, 0.25, 0.8
    r = math.hypot(xc, yc)
    e = math.sqrt(r * r - d * d)
    phi = float(notes_atan2(xc, yc))
    sols = ik_all(arm, transl([xc, yc, zc]))
    assert len(sols) == 4 and all(s.ok for s in sols)
    t1 = {frozenset(s.config & {"LEFTY", "RIGHTY"}): s.q[0] for s in sols}
    righty = phi - float(notes_atan2(e, -d))
    lefty = phi - float(notes_atan2(-e, -d))
    assert math.remainder(t1[frozenset({"RIGHTY"})] - righty, 2 * math.pi) == pytest.approx(0, abs=1e-12)
    assert math.remainder(t1[frozenset({"LEFTY"})] - lefty, 2 * math.pi) == pytest.approx(0, abs=1e-12)
    # the derivation with d -> -d (the notes measure d the other way): alpha + beta
    derived = phi + float(notes_atan2(-e, d))
    printed = phi - float(notes_atan2(-e, d))
    assert math.remainder(derived - lefty, 2 * math.pi) == pytest.approx(0, abs=1e-12)
    assert abs(math.remainder(printed - lefty, 2 * math.pi)) > 0.1
    # the wrist centre lies on the offset line: x s1 - y c1 = d for both arms
    for s in sols:
        assert xc * math.sin(s.q[0]) - yc * math.cos(s.q[0]) == pytest.approx(d, abs=1e-12)


def test_offset_r_means_two_things():
    """r = sqrt(xc^2 + yc^2) in the theta1 formula, sqrt(xc^2 + yc^2 - d^2) in D."""
    arm = get("elbow3_offset")
    xc, yc, zc = 0.35, 0.25, 0.8
    D = (xc ** 2 + yc ** 2 - 0.15 ** 2 + (zc - 0.5) ** 2 - 0.32) / (2 * 0.16)
    for s in ik_all(arm, transl([xc, yc, zc])):
        assert math.cos(s.q[2]) == pytest.approx(D, abs=1e-12)


@pytest.mark.parametrize("where", ["d2", "d3"])
def test_offset_on_link_2_or_3(where):
    """'d2 = d, and d3 = d' reads 'or': the offset may sit on either link."""
    base = get("elbow3_offset")
    rows = base.dh_table()
    rows[1]["d"], rows[2]["d"] = (0.15, 0.0) if where == "d2" else (0.0, 0.15)
    from armkit import Robot

    arm = Robot.from_dh(rows, name="e", family="elbow3_offset")
    q = np.array([0.4, 0.9, -1.2])
    sols = ik_all(arm, arm.fk(q))
    assert any(np.allclose(s.q, q, atol=1e-10) for s in sols)


def test_fig_11_10_puma_four_arm_solutions():
    """Fig. 11.10: four solutions of the PUMA's inverse position kinematics (left/right x
    elbow up/down), each putting the wrist centre at the same point."""
    puma = get("puma560")
    q = np.array([0.4, 0.6, -2.2, 0.3, -0.5, 0.2])
    T = puma.fk(q)
    sols = ik_all(puma, T)
    assert len(sols) == 8
    arms = {}
    for s in sols:
        key = frozenset(s.config & {"LEFTY", "RIGHTY", "ABOVE", "BELOW"})
        arms.setdefault(key, s.q[:3])
        np.testing.assert_allclose(puma.fk(s.q), T, atol=1e-12)
    assert len(arms) == 4
    # the four arm solutions are distinct
    vals = list(arms.values())
    for i in range(4):
        for j in range(i):
            assert np.max(np.abs(vals[i] - vals[j])) > 0.1
    # and q itself is one of them, named by config_of
    assert config_of(puma, q) in {s.config for s in sols if np.allclose(s.q, q)}


def test_puma_effective_forearm():
    """The PUMA's forearm is sqrt(a3^2 + d4^2): the wrist centre is at that distance from
    the elbow for every solution."""
    puma = get("puma560")
    L = math.hypot(0.0203, 0.4318)
    T = puma.fk([0.1, 0.7, -1.9, 0.2, -0.3, 0.4])
    for s in ik_all(puma, T):
        frames = puma.link_poses(s.q)
        elbow = frames[2][:3, 3]
        wrist = frames[4][:3, 3]
        # distance measured in the arm plane (the offset d3 is across it)
        z2 = frames[2][:3, 2]
        v = wrist - elbow
        assert np.linalg.norm(v - (v @ z2) * z2) == pytest.approx(L, abs=1e-12)


def test_table_11_4_cylindrical_arm():
    """Table 11.4: T = [[c1, 0, -s1, -s1 d3], [s1, 0, c1, c1 d3], [0, -1, 0, d1 + d2]];
    inverting the last column: theta1 = Atan2(y, -x) (notes' order: Atan2(c1 d3, s1 d3)),
    d2 = z - d1, d3 = sqrt(x^2 + y^2)."""
    arm = get("cylindrical3")
    t1, d2, d3 = 0.8, 0.35, 0.6
    s1, c1 = math.sin(t1), math.cos(t1)
    T = np.array([[c1, 0, -s1, -s1 * d3], [s1, 0, c1, c1 * d3], [0, -1, 0, 0.5 + d2],
                  [0, 0, 0, 1.0]])
    np.testing.assert_allclose(arm.fk([t1, d2, d3]), T, atol=1e-12)
    (sol,) = ik_all(arm, T)
    assert sol.ok and sol.config == frozenset() and sol.task == ("x", "y", "z")
    np.testing.assert_allclose(sol.q, [t1, d2, d3], atol=1e-12)
    x, y = T[0, 3], T[1, 3]
    assert float(notes_atan2(y, -x)) == pytest.approx(t1, abs=1e-14)

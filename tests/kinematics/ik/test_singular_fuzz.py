"""Every branch at a singularity (issue 14, item 4): reachable near-singular targets are solved.

The seeded fuzz of :mod:`ik_fuzz` on every closed-form robot of the zoo, singular classes
included (the big run is in tests/test_soak.py), and the three cases the issue names.
"""
from __future__ import annotations

import math
import sys
from pathlib import Path

import numpy as np
import pytest

from armkit.kinematics.ik import IKStatus, ik, ik_all
from armkit.models import get

sys.path.insert(0, str(Path(__file__).resolve().parent))
import ik_fuzz


@pytest.mark.parametrize("name", ik_fuzz.ROBOTS)
def test_every_reachable_target_is_solved_and_every_ok_is_right(name):
    counts = ik_fuzz.fuzz(40, 14, robots=(name,))
    for (robot, cls), c in counts.items():
        assert c["wrong"] == 0, (robot, cls, c)
        assert c["ik"] == c["ik_q0"] == c["all"] == c["n"], (robot, cls, c)


@pytest.mark.parametrize("name,q", [
    # the elbow-with-offset arm folded: the wrist centre at the shoulder, where
    # sqrt(r^2 - d^2) is a few nm of rounding; holding theta2 there moved it 2.6e-9 m
    ("elbow3_offset", [-0.1902831826868785, -1.2698905293443286, -math.pi]),
    ("elbow3_offset", [-1.0697578687815206, -1.8501169466589464, -3.141592652589793]),
    # near the fold sqrt(1 - D^2) from D loses half the digits (4e-9 m)
    ("elbow3", [-1.8408907502277565, 1.5827994677093287, -3.141592643589793]),
    ("elbow3", [-1.0053358815167872, -3.1175629197231687, -3.1415925535897933]),
    # the wrist centre within 1e-9 m of z0: theta1 held at q0's value missed by 1e-9 m
    ("elbow3", [-2.411705822667159, 1.1953951948836505, 0.7508022618224919]),
    ("spherical3", [-2.0865506875478017, 1e-09, 0.7701007622805078]),
    ("spherical3", [-0.9652643745016709, -1e-09, 0.7140533115460063]),
])
def test_near_singular_position_is_solved(name, q):
    arm = get(name)
    T = arm.fk(q)
    for r in (ik(arm, T), ik(arm, T, q0=q)):
        # SOLVED where the rounding of T puts it farther than singular_tol from the
        # singularity (the folded arm's theta2 is then set by that rounding)
        assert r.ok and r.status in (IKStatus.SINGULAR, IKStatus.SOLVED), r
        assert r.residual[0] <= 1e-9 and arm.within_limits(r.q)
    assert all(s.ok for s in ik_all(arm, T) if s.status != IKStatus.JOINT_LIMITS)


def test_exactly_on_the_axis_the_free_angle_is_held_at_q0():
    arm = get("spherical3")
    r0 = ik(arm, arm.fk([0.0, 0.0, 0.7]), q0=[0.4, 0.3, 0.5])
    assert r0.ok and r0.status == IKStatus.SINGULAR and r0.q[0] == pytest.approx(0.4)


@pytest.mark.parametrize("name,q", [
    ("stanford", [0.3, 0.4, 0.7, 0.3, 0.0, 2.9]),
    ("stanford", [-0.5, -1.2, 0.5, -0.4, 0.0, -2.8]),
    ("puma560", [0.2, 0.3, -1.0, 2.9, 0.0, 4.6]),
])
def test_wrist_at_theta5_zero_keeps_theta4_and_theta6_within_limits(name, q):
    # only theta4 + theta6 is fixed; theta4 held at q0's value (0) would put theta6
    # outside its limits (and FLIP's theta4 = pi is outside theta4's), so theta4 moves
    # just enough to bring both within them
    robot = get(name)
    T = robot.fk(q)
    lo, hi = robot.qlim[:, 0], robot.qlim[:, 1]
    for q0 in (np.array(q), np.clip(np.array(q) + 0.05, lo, hi)):
        q0[3] = 0.0
        r = ik(robot, T, q0=q0)
        assert r.ok and r.status == IKStatus.SINGULAR, r
        assert robot.within_limits(r.q)
        assert abs(r.q[4]) < 1e-12
        assert math.remainder(r.q[3] + r.q[5] - q[3] - q[5], 2 * math.pi) == \
            pytest.approx(0.0, abs=1e-12)
    same_arm = [s for s in ik_all(robot, T) if s.q is not None
                and np.allclose(s.q[:3], q[:3], atol=1e-9)]
    assert len(same_arm) == 2 and all(s.ok and s.status == IKStatus.SINGULAR for s in same_arm)


def test_wrist_at_theta5_zero_holds_theta4_where_it_can():
    for name in ("puma560", "stanford"):
        robot = get(name)
        q = np.array(robot.poses["ready"], dtype=float)
        q[3], q[4], q[5] = 0.3, 0.0, 0.2
        q0 = q.copy()
        q0[3] = 0.1
        r = ik(robot, robot.fk(q), q0=q0)
        assert r.ok and r.status == IKStatus.SINGULAR
        assert r.q[3] == pytest.approx(0.1) and r.q[3] + r.q[5] == pytest.approx(0.5)

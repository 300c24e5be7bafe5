"""Straight lines from a singular start: the PUMA's ready pose has the wrist singular
(q5 = 0), and a line straight down from it exists with joint 4 held. The planner, VAL's
MOVES and a world jog of the pendant all follow it (they failed at sample 1, blaming joint
4's limit)."""
from __future__ import annotations

import numpy as np

import armkit.val
from armkit import store
from armkit.models import get
from armkit.trajectory import cartesian_line


def _down():
    puma = get("puma560")
    q0 = puma.pose("ready")
    T0 = puma.fk(q0)
    T1 = T0.copy()
    T1[:3, 3] = [0.0203, -0.15005, 1.4]
    return puma, q0, T0, T1


def test_line_from_the_singular_ready_pose():
    puma, q0, T0, T1 = _down()
    plan = cartesian_line(puma, T0, T1, duration=1.0, dt=0.01, q0=q0)
    assert plan.ok, plan.failure
    q = plan.samples.q
    np.testing.assert_allclose(q[:, 3], q0[3], atol=1e-9)     # joint 4 held
    np.testing.assert_allclose(puma.fk(q[-1]), T1, atol=1e-9)
    assert np.abs(np.diff(q, axis=0)).max() < 0.05            # continuous


def test_an_explicit_configuration_is_kept():
    puma, q0, T0, T1 = _down()
    plan = cartesian_line(puma, T0, T1, duration=1.0, dt=0.01, q0=q0,
                          config="RIGHTY ABOVE NOFLIP")
    assert not plan.ok            # the user asked for this branch: no silent change


def test_val_moves_from_ready():
    r = armkit.val.run("READY\nHERE A\nSET B = SHIFT(A BY 0, 0, -135.43)\nMOVES B")
    assert r.ok, r.error
    np.testing.assert_allclose(r.pose[:3, 3], [0.0203, -0.15005, 1.4], atol=1e-6)


def test_pendant_world_jog_from_ready(tmp_path):
    from armkit.pendant import Pendant

    puma = get("puma560")
    with store.open(tmp_path / "c.db") as cell:
        cell.set_robot("puma560")
        p = Pendant(puma, cell, q0=puma.pose("ready"))
        p.set_mode("world")
        r = p.jog("z", -1)
        assert r.ok, r
        assert p.pose[2, 3] < puma.fk(puma.pose("ready"))[2, 3] - 0.004

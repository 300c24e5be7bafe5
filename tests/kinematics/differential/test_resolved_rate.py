"""Resolved-rate motion with drift correction and its stop statuses."""
from __future__ import annotations

import numpy as np
import pytest

from armkit.errors import NoSolutionError, ParameterError
from armkit.kinematics.resolved_rate import RateStatus, resolved_rate
from armkit.models import get


def test_constant_twist_line_without_drift() -> None:
    r = get("puma560")
    q0 = r.poses["nominal"]
    v = [0.05, -0.02, 0.03, 0.0, 0.0, 0.1]
    res = resolved_rate(r, q0, twist=v, duration=1.0, dt=0.01)
    assert res.ok and res.status is RateStatus.COMPLETED
    T0 = r.fk(q0)
    for k in (25, 50, 100):
        T = r.fk(res.q[k])
        np.testing.assert_allclose(T[:3, 3], T0[:3, 3] + np.array(v[:3]) * res.t[k],
                                   atol=1e-5)
    assert res.position_error < 1e-5 and res.rotation_error < 1e-5
    # without drift correction the first-order integration drifts measurably more
    raw = resolved_rate(r, q0, twist=v, duration=1.0, dt=0.01, gain=0.0)
    assert raw.position_error > 10 * res.position_error


def test_toward_a_pose() -> None:
    r = get("puma560")
    q0 = r.poses["nominal"]
    target = r.fk(q0 + np.array([0.2, -0.1, 0.15, 0.3, -0.2, 0.4]))
    res = resolved_rate(r, q0, target=target, duration=2.0, dt=0.01)
    assert res.ok
    np.testing.assert_allclose(res.T, target, atol=1e-5)


def test_stops_at_joint_limit_naming_the_joint() -> None:
    r = get("planar2")
    q0 = np.array([np.radians(170), np.radians(60)])
    res = resolved_rate(r, q0, twist=[0.0, 0.0, 0, 0, 0, 1.5], task="all", duration=2.0,
                        dt=0.01, gain=0.0, sigma_tol=0.0)
    res = resolved_rate(r, q0, twist=[-0.8, 0.0], task="vx vy", duration=3.0, dt=0.01)
    assert res.status in (RateStatus.JOINT_LIMIT, RateStatus.SINGULARITY)
    lim = resolved_rate(r, [np.radians(175), 1.0], twist=[0.0, -1.0], task="vx vy",
                        duration=2.0, dt=0.01)
    assert lim.status is RateStatus.JOINT_LIMIT and lim.joint == 1
    assert "joint 1" in lim.message
    assert r.within_limits(lim.q).all()
    with pytest.raises(NoSolutionError):
        lim.raise_if_failed()


def test_stops_at_singularity() -> None:
    r = get("planar2")
    res = resolved_rate(r, [0.0, 0.6], twist=[0.5, 0.0], task="vx vy", duration=2.0, dt=0.005)
    assert res.status is RateStatus.SINGULARITY and "singular" in res.message
    assert res.t[-1] < 2.0


def test_bad_calls() -> None:
    r = get("planar2")
    with pytest.raises(ParameterError):
        resolved_rate(r, [0, 1], duration=1.0)
    with pytest.raises(ParameterError):
        resolved_rate(r, [0, 1], twist=[1, 0], target=np.eye(4), task="vx vy", duration=1.0)
    with pytest.raises(ParameterError):
        resolved_rate(r, [0, 1], twist=[1, 0], task="vx vy", duration=-1.0)

"""Property tests (Hypothesis, derandomised): limits, boundary conditions, batch shapes."""
from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from armkit.trajectory import (
    cubic,
    cubic_time,
    lspb,
    quintic,
    scurve,
    scurve_time,
    trapezoid,
    trapezoid_time,
)

pos = st.floats(-100.0, 100.0, allow_nan=False)
lim = st.floats(0.05, 50.0)
joints = st.lists(pos, min_size=1, max_size=6)
SLACK = 1e-9


def _dense(traj, n=2001):
    t = np.linspace(0.0, traj.duration, n)
    return t, traj(t), traj.jerk(t)


def _within(value, limit):
    return np.all(np.abs(value) <= limit * (1 + SLACK) + SLACK)


@settings(derandomize=True, max_examples=80, deadline=None)
@given(q0=joints, dq=st.lists(pos, min_size=6, max_size=6), v=lim, a=lim, j=lim,
       sync=st.sampled_from(["normalized", "time", "none"]))
def test_scurve_never_exceeds_its_limits(q0, dq, v, a, j, sync):
    q0 = np.array(q0)
    qf = q0 + np.array(dq[:q0.size])
    traj = scurve(q0, qf, vmax=v, amax=a, jmax=j, sync=sync)
    _, (q, qd, qdd), jerk = _dense(traj)
    assert _within(qd, v) and _within(qdd, a) and _within(jerk, j)
    pk = traj.peaks()
    assert _within(pk.velocity, v) and _within(pk.acceleration, a) and _within(pk.jerk, j)
    np.testing.assert_allclose(q[0], q0, atol=1e-9)
    np.testing.assert_allclose(q[-1], qf, atol=1e-9 * (1 + np.abs(qf)).max())
    np.testing.assert_allclose(qd[[0, -1]], 0.0, atol=1e-9 * max(1.0, v))
    np.testing.assert_allclose(qdd[[0, -1]], 0.0, atol=1e-9 * max(1.0, a))
    if sync != "normalized":
        assert np.isclose(traj.duration, np.max(scurve_time(q0, qf, vmax=v, amax=a, jmax=j)),
                          rtol=1e-12, atol=0.0)
    if sync == "time":                  # every moving joint still moves until the end
        moving = np.abs(qf - q0) > 1e-9
        late = traj(traj.duration * (1 - 1e-3))[1]
        assert np.all(np.abs(late[moving]) > 0)


@settings(derandomize=True, max_examples=60, deadline=None)
@given(q0=joints, dq=st.lists(pos, min_size=6, max_size=6), v=lim, a=lim,
       sync=st.sampled_from(["normalized", "time", "none"]))
def test_trapezoid_never_exceeds_its_limits(q0, dq, v, a, sync):
    q0 = np.array(q0)
    qf = q0 + np.array(dq[:q0.size])
    traj = trapezoid(q0, qf, vmax=v, amax=a, sync=sync)
    _, (q, qd, qdd), _ = _dense(traj)
    assert _within(qd, v) and _within(qdd, a)
    np.testing.assert_allclose(q[-1], qf, atol=1e-9 * (1 + np.abs(qf)).max())
    if sync != "normalized":
        assert abs(traj.duration - np.max(trapezoid_time(q0, qf, vmax=v, amax=a))) <= (
            1e-9 * traj.duration)


@settings(derandomize=True, max_examples=60, deadline=None)
@given(q0=joints, dq=st.lists(pos, min_size=6, max_size=6), amax=lim)
def test_shortest_cubic_respects_the_acceleration_limit(q0, dq, amax):
    q0 = np.array(q0)
    qf = q0 + np.array(dq[:q0.size])
    tf = float(np.max(cubic_time(q0, qf, amax=amax)))
    if tf == 0.0:
        return
    traj = cubic(q0, qf, tf)
    assert _within(traj.peaks().acceleration, amax)
    assert np.isclose(np.max(traj.peaks().acceleration), amax, rtol=1e-9)


@settings(derandomize=True, max_examples=60, deadline=None)
@given(q0=pos, qf=pos, tf=st.floats(0.1, 20.0), frac=st.floats(0.001, 1.0))
def test_lspb_velocity_anywhere_in_its_range(q0, qf, tf, frac):
    D = abs(qf - q0)
    if D < 1e-6:
        return
    w = D / tf * (1.0 + frac)            # inside (D/tf, 2D/tf]
    traj = lspb(q0, qf, tf, velocity=w)
    assert 0.0 < traj.blend_time <= tf / 2 + 1e-12
    q, qd, _qdd = traj(np.array([0.0, traj.blend_time, tf / 2, tf]))
    assert np.isclose(q[0], q0) and np.isclose(q[-1], qf)
    assert np.isclose(abs(qd[1]), w) and np.isclose(abs(qd[2]), w)
    assert np.allclose(qd[[0, -1]], 0.0, atol=1e-9 * w)
    _, (_, qd_all, _), _ = _dense(traj)
    assert _within(qd_all, w)


@settings(derandomize=True, max_examples=40, deadline=None)
@given(shape=st.sampled_from([(), (1,), (4,), (2, 3)]),
       tshape=st.sampled_from([(), (5,), (2, 4)]),
       tf=st.floats(0.1, 10.0), seed=st.integers(0, 2**16))
def test_batch_shapes_and_boundaries(shape, tshape, tf, seed):
    rng = np.random.default_rng(seed)
    q0 = rng.normal(size=shape)
    qf = rng.normal(size=shape)
    v0 = rng.normal(size=shape)
    for traj in (cubic(q0, qf, tf, v0=v0), quintic(q0, qf, tf, vf=v0, a0=v0), lspb(q0, qf, tf),
                 scurve(q0, qf, vmax=1.0, amax=2.0, jmax=3.0)):
        t = rng.uniform(-1.0, traj.duration + 1.0, size=tshape)
        out = traj(t)
        for arr in (*out, traj.jerk(t)):
            assert arr.shape == tshape + shape and arr.dtype == np.float64
        np.testing.assert_allclose(traj(0.0)[0], q0, atol=1e-12)
        np.testing.assert_allclose(traj(traj.duration)[0], qf, atol=1e-9)
        assert traj.coefficients.shape[:len(shape)] == shape

"""The notes' worked examples 5.1 to 5.4 and Figs. 5.4/5.5, to the printed digits."""
from __future__ import annotations

import numpy as np
import pytest

from armkit.trajectory import concatenate, cubic, lspb, quintic, trapezoid, trapezoid_time, via


def test_example_5_1_cubic():
    traj = cubic(30.0, 75.0, 5.0)
    assert traj.coefficients.shape == (4,)
    np.testing.assert_allclose(traj.coefficients, [30.0, 0.0, 5.4, -0.72], atol=1e-12)
    q, qd, qdd = traj(np.array([1.0, 2.0, 3.0, 4.0]))
    assert np.round(q, 2).tolist() == [34.68, 45.84, 59.16, 70.32]
    # velocity 10.8 t - 2.16 t^2, acceleration 10.8 at the start and -10.8 at the end
    np.testing.assert_allclose(qd, 10.8 * np.arange(1, 5) - 2.16 * np.arange(1, 5) ** 2)
    q, qd, qdd = traj(np.array([0.0, 5.0]))
    np.testing.assert_allclose(qdd, [10.8, -10.8])
    np.testing.assert_allclose(qd, [0.0, 0.0], atol=1e-12)


def test_example_5_2_second_segment():
    second = cubic(75.0, 105.0, 3.0)
    c = second.coefficients
    assert c[0] == 75.0 and c[1] == 0.0
    assert round(c[2], 3) == 10.0
    assert round(c[3], 3) == -2.222
    # the same segment inside a via-point trajectory that stops at the via
    traj = via([30.0, 75.0, 105.0], [0.0, 5.0, 8.0], velocities=[0.0, 0.0, 0.0])
    assert traj.coefficients.shape == (2, 4)
    np.testing.assert_allclose(traj.coefficients[0], [30.0, 0.0, 5.4, -0.72], atol=1e-12)
    np.testing.assert_allclose(traj.coefficients[1], c, atol=1e-12)
    # acceleration jumps at the via (20 - (-10.8)): the figure's "instantaneous change"
    eps = 1e-9
    a_before = traj(5.0 - eps)[2]
    a_after = traj(5.0 + eps)[2]
    assert round(float(a_before), 3) == -10.8 and round(float(a_after), 3) == 20.0
    # Example 5.1 followed by 5.2 by concatenation gives the same trajectory
    both = concatenate([cubic(30.0, 75.0, 5.0), second])
    t = np.linspace(0, 8, 81)
    for x, y in zip(both(t), traj(t)):
        np.testing.assert_allclose(x, y, atol=1e-12)


def test_example_5_3_quintic():
    traj = quintic(30.0, 75.0, 5.0, a0=5.0, af=-5.0)
    assert traj.coefficients.shape == (6,)
    np.testing.assert_allclose(traj.coefficients, [30.0, 0.0, 2.5, 1.6, -0.58, 0.0464],
                               atol=1e-12)
    assert round(float(traj.peaks().acceleration), 1) == 8.7
    q, qd, qdd = traj(np.array([0.0, 5.0]))
    np.testing.assert_allclose(q, [30.0, 75.0])
    np.testing.assert_allclose(qd, [0.0, 0.0], atol=1e-12)
    np.testing.assert_allclose(qdd, [5.0, -5.0], atol=1e-12)


def test_example_5_4_lspb():
    traj = lspb(30.0, 70.0, 5.0, velocity=10.0)
    assert traj.blend_time == 1.0
    np.testing.assert_allclose(traj.breaks, [0.0, 1.0, 4.0, 5.0])
    # theta = 30 + 5 t^2;  theta_A + 10 (t - t_b);  70 - 5 (5 - t)^2
    t1 = np.linspace(0.0, 1.0, 11)
    t2 = np.linspace(1.0, 4.0, 31)
    t3 = np.linspace(4.0, 5.0, 11)
    np.testing.assert_allclose(traj(t1)[0], 30 + 5 * t1**2)
    np.testing.assert_allclose(traj(t1)[1], 10 * t1)
    np.testing.assert_allclose(traj(t1[:-1])[2], 10.0)
    np.testing.assert_allclose(traj(t2)[0], 35 + 10 * (t2 - 1.0))
    np.testing.assert_allclose(traj(t2)[1], 10.0)
    np.testing.assert_allclose(traj(t3)[0], 70 - 5 * (5 - t3) ** 2)
    np.testing.assert_allclose(traj(t3)[1], 10 * (5 - t3), atol=1e-12)
    np.testing.assert_allclose(traj(t3[1:])[2], -10.0)
    np.testing.assert_allclose(traj.coefficients,
                               [[30.0, 0.0, 5.0], [35.0, 10.0, 0.0], [65.0, 10.0, -5.0]])


def test_fig_5_4_non_normalized():
    q0, qf = [20.0, 30.0], [40.0, 80.0]
    assert trapezoid_time(q0, qf, vmax=10.0).tolist() == [2.0, 5.0]
    traj = trapezoid(q0, qf, vmax=10.0, sync="none")
    assert traj.duration == 5.0
    q, qd, _ = traj(np.array([1.0, 2.0, 3.0, 5.0]))
    np.testing.assert_allclose(q, [[30, 40], [40, 50], [40, 60], [40, 80]])
    np.testing.assert_allclose(qd, [[10, 10], [0, 10], [0, 10], [0, 10]])


def test_fig_5_5_normalized():
    traj = trapezoid([20.0, 30.0], [40.0, 80.0], vmax=10.0)
    assert traj.duration == 5.0
    _q, qd, _ = traj(np.array([0.5, 2.5, 4.5]))
    np.testing.assert_allclose(qd, [[4.0, 10.0]] * 3)
    np.testing.assert_allclose(traj(5.0)[0], [40.0, 80.0])


def test_fig_5_5_normalized_with_acceleration_and_scurve():
    from armkit.trajectory import scurve
    for traj in (trapezoid([20.0, 30.0], [40.0, 80.0], vmax=10.0, amax=20.0),
                 scurve([20.0, 30.0], [40.0, 80.0], vmax=10.0, amax=20.0, jmax=100.0)):
        t = np.linspace(0, traj.duration, 201)
        q, qd, _ = traj(t)
        # all joints start and stop together on a straight line; beta at its limit
        np.testing.assert_allclose(qd[:, 0] * 50.0, qd[:, 1] * 20.0, atol=1e-9)
        assert abs(qd[:, 1]).max() == pytest.approx(10.0)
        np.testing.assert_allclose(q[-1], [40.0, 80.0])


def test_time_synchronized_trapezoid():
    traj = trapezoid([20.0, 30.0], [40.0, 80.0], vmax=10.0, amax=20.0, sync="time")
    assert traj.duration == pytest.approx(5.5)              # 50/10 + 10/20 for beta
    q, qd, qdd = traj(np.linspace(0, 5.5, 1101))
    np.testing.assert_allclose(q[-1], [40.0, 80.0])
    assert np.abs(qdd).max() <= 20.0 + 1e-9 and np.abs(qd[:, 1]).max() == pytest.approx(10.0)
    # alpha keeps its acceleration limit and cruises slower, finishing with beta
    assert np.abs(qd[-2, 0]) > 0 and np.abs(qdd[:, 0]).max() == pytest.approx(20.0)

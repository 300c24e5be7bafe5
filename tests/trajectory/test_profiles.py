"""Boundary conditions, continuity at knots, shapes, clamping and errors."""
from __future__ import annotations

import numpy as np
import pytest

from armkit.errors import NonFiniteError, ParameterError, ShapeError, TrajectoryError
from armkit.trajectory import (
    Trajectory,
    concatenate,
    cubic,
    cubic_time,
    heuristic_velocities,
    lspb,
    quintic,
    scurve,
    scurve_time,
    trapezoid,
    trapezoid_time,
    via,
)

Q0 = np.array([0.0, 1.0, -2.0])
QF = np.array([1.5, -1.0, -2.0])


def _continuity(traj: Trajectory, eps: float = 1e-9, derivs: int = 2):
    """Largest jump of q (and qd[, qdd]) across the interior knots."""
    knots = traj.breaks[1:-1]
    left = traj(knots - eps)
    right = traj(knots + eps)
    return [float(np.abs(a - b).max()) if knots.size else 0.0
            for a, b in zip(left[:derivs], right[:derivs])]


def test_cubic_boundary_velocities():
    traj = cubic(Q0, QF, 2.0, v0=[1.0, 0.0, 0.5], vf=-0.25)
    q, qd, _ = traj(np.array([0.0, 2.0]))
    np.testing.assert_allclose(q, [Q0, QF], atol=1e-12)
    np.testing.assert_allclose(qd, [[1.0, 0.0, 0.5], [-0.25] * 3], atol=1e-12)
    assert traj.coefficients.shape == (3, 4)
    assert traj.jerk(1.0).shape == (3,)


def test_quintic_boundary_conditions_general():
    traj = quintic(Q0, QF, 1.5, v0=0.2, vf=[0.0, 0.1, -0.3], a0=-1.0, af=[2.0, 0.0, 1.0])
    q, qd, qdd = traj(np.array([0.0, 1.5]))
    np.testing.assert_allclose(q, [Q0, QF], atol=1e-12)
    np.testing.assert_allclose(qd, [[0.2] * 3, [0.0, 0.1, -0.3]], atol=1e-12)
    np.testing.assert_allclose(qdd, [[-1.0] * 3, [2.0, 0.0, 1.0]], atol=1e-12)
    assert traj.coefficients.shape == (3, 6)


def test_output_shapes():
    traj = quintic(np.zeros((2, 3)), np.ones((2, 3)), 1.0)
    for t, shape in ((0.3, (2, 3)), (np.zeros(7), (7, 2, 3)), (np.zeros((4, 5)), (4, 5, 2, 3))):
        q, qd, qdd = traj(t)
        assert q.shape == qd.shape == qdd.shape == traj.jerk(t).shape == shape
    assert traj.coefficients.shape == (2, 3, 6)
    scalar = lspb(0.0, 1.0, 1.0)
    assert scalar(0.5)[0].shape == () and scalar(np.zeros(4))[0].shape == (4,)
    assert scalar.coefficients.shape == (3, 3)


def test_clamping_outside_the_duration():
    traj = cubic(30.0, 75.0, 5.0, vf=2.0)
    q, qd, _qdd = traj(np.array([-1.0, 0.0, 5.0, 9.0]))
    assert q.tolist()[0] == q.tolist()[1] == 30.0
    assert q[2] == q[3] and qd[2] == qd[3] == pytest.approx(2.0)


def test_sample_includes_the_end():
    s = lspb(0.0, 1.0, 1.05).sample(0.1)
    assert s.t[0] == 0.0 and s.t[-1] == 1.05 and s.t.size == 12
    assert s.q.shape == s.qd.shape == s.qdd.shape == (12,)
    assert s.q[-1] == pytest.approx(1.0)
    with pytest.raises(ParameterError):
        lspb(0.0, 1.0, 1.0).sample(0.0)


@pytest.mark.parametrize("make", [
    lambda: lspb(Q0, QF, 2.0, velocity=[1.0, 1.5, 3.0]),
    lambda: lspb(Q0, QF, 2.0, acceleration=8.0),
    lambda: trapezoid(Q0, QF, vmax=[1.0, 2.0, 1.0], amax=3.0, sync="none"),
    lambda: scurve(Q0, QF, vmax=1.0, amax=2.0, jmax=[5.0, 20.0, 1.0], sync="none"),
    lambda: scurve(Q0, QF, vmax=1.0, amax=2.0, jmax=5.0),
    lambda: via([[0, 0], [1, 2], [3, 1], [2, 2]], [0, 1, 2.5, 4.0]),
])
def test_position_and_velocity_continuous_at_knots(make):
    traj = make()
    dq, dqd = _continuity(traj)
    assert dq < 1e-7 and dqd < 1e-7


def test_scurve_and_spline_acceleration_continuous():
    for traj in (scurve(Q0, QF, vmax=1.0, amax=2.0, jmax=5.0, sync="none"),
                 via([0.0, 1.0, 3.0, 2.0], [0.0, 1.0, 2.0, 3.5], mode="spline")):
        assert _continuity(traj, derivs=3)[2] < 1e-6


def test_spline_end_velocities_zero_and_passes_points():
    pts = np.array([[0.0, 1.0], [2.0, 0.0], [1.0, 1.0], [3.0, 3.0]])
    times = np.array([0.0, 1.0, 2.0, 4.0])
    traj = via(pts, times, mode="spline")
    q, qd, _ = traj(times)
    np.testing.assert_allclose(q, pts, atol=1e-12)
    np.testing.assert_allclose(qd[[0, -1]], 0.0, atol=1e-12)
    assert traj.coefficients.shape == (2, 3, 4)


def test_heuristic_via_velocities():
    v = heuristic_velocities(np.array([[0.0], [10.0], [30.0], [20.0], [20.0]]),
                             np.array([0.0, 1.0, 2.0, 3.0, 4.0]))
    assert v.ravel().tolist() == [0.0, 15.0, 0.0, 0.0, 0.0]
    traj = via([0.0, 10.0, 30.0, 20.0], [0.0, 1.0, 2.0, 3.0])
    assert traj(1.0)[1] == pytest.approx(15.0) and traj(2.0)[1] == pytest.approx(0.0)


def test_via_hold_before_first_time():
    traj = via([1.0, 2.0], [1.0, 2.0])
    assert traj.duration == 2.0 and traj(0.5)[0] == 1.0 and traj(2.0)[0] == 2.0


def test_zero_length_moves_are_constant():
    for traj in (lspb(5.0, 5.0, 2.0), lspb(5.0, 5.0, 2.0, velocity=1.0),
                 lspb([5.0, 0.0], [5.0, 1.0], 2.0, velocity=0.75)):
        q, qd, _qdd = traj(np.linspace(0, 2, 9))
        np.testing.assert_allclose(q[..., 0] if q.ndim > 1 else q, 5.0)
        np.testing.assert_allclose(qd[..., 0] if q.ndim > 1 else qd, 0.0)
    assert lspb([5.0, 0.0], [5.0, 1.0], 2.0, velocity=0.75).blend_time.tolist() == [0.0, 2 / 3]
    still = scurve(1.0, 1.0, vmax=1.0, amax=1.0, jmax=1.0)
    assert still.duration == 0.0 and still(3.0)[0] == 1.0
    assert trapezoid([1.0, 2.0], [1.0, 2.0], vmax=1.0).duration == 0.0


def test_lspb_negative_moves_and_signed_velocity():
    down = lspb(70.0, 30.0, 5.0, velocity=-10.0)
    assert down.blend_time == 1.0 and down(2.5)[1] == pytest.approx(-10.0)
    assert lspb(70.0, 30.0, 5.0, velocity=10.0)(2.5)[0] == pytest.approx(50.0)
    tri = lspb(0.0, 10.0, 2.0, velocity=10.0)      # upper end: a triangle
    assert tri.blend_time == 1.0 and tri(1.0)[1] == pytest.approx(10.0)


@pytest.mark.parametrize("kwargs, match", [
    ({"velocity": 8.0}, r"outside \(\|qf - q0\|/tf, 2\|qf - q0\|/tf\] = \(8, 16\]"),
    ({"velocity": 16.5}, "t_b would exceed tf/2"),
    ({"velocity": -10.0}, "moves the other way"),
    ({"acceleration": 6.0}, "below 4"),
    ({"velocity": 10.0, "acceleration": 10.0}, "not both"),
])
def test_lspb_errors(kwargs, match):
    with pytest.raises(TrajectoryError, match=match):
        lspb(30.0, 70.0, 5.0, **kwargs)


def test_lspb_error_names_the_joint():
    with pytest.raises(TrajectoryError, match="joint 2"):
        lspb([0.0, 0.0], [1.0, 10.0], 1.0, velocity=1.5)


@pytest.mark.parametrize("call, error", [
    (lambda: cubic(0.0, 1.0, 0.0), ParameterError),
    (lambda: cubic(0.0, 1.0, -1.0), ParameterError),
    (lambda: quintic(0.0, float("nan"), 1.0), NonFiniteError),
    (lambda: cubic(0.0, 1.0, float("inf")), NonFiniteError),
    (lambda: cubic([0.0, 1.0], [1.0, 2.0, 3.0], 1.0), ShapeError),
    (lambda: cubic([0.0, 1.0], [1.0, 2.0], 1.0, v0=[1.0, 2.0, 3.0]), ShapeError),
    (lambda: quintic(0.0, 1.0, 1.0, a0=float("nan")), NonFiniteError),
    (lambda: scurve(0.0, 1.0, vmax=0.0, amax=1.0, jmax=1.0), ParameterError),
    (lambda: scurve(0.0, 1.0, vmax=1.0, amax=1.0, jmax=1.0, sync="time-ish"), ParameterError),
    (lambda: trapezoid(0.0, 1.0, vmax=-1.0), ParameterError),
    (lambda: via([0.0, 1.0], [0.0, 0.0]), ParameterError),
    (lambda: via([0.0, 1.0], [0.0, 1.0, 2.0]), ShapeError),
    (lambda: via([0.0, 1.0], [0.0, 1.0], velocities=[0.0, 0.0], mode="spline"), ParameterError),
    (lambda: via([0.0, 1.0], [0.0, 1.0], velocities=[0.0]), ShapeError),
    (lambda: cubic(0.0, 1.0, 1.0)(float("nan")), NonFiniteError),
    (lambda: cubic_time(0.0, 1.0, amax=0.0), ParameterError),
])
def test_bad_input_raises_value_errors(call, error):
    with pytest.raises(error) as info:
        call()
    assert isinstance(info.value, ValueError) and str(info.value)


def test_concatenate_checks_continuity_and_shape():
    with pytest.raises(TrajectoryError, match="starts at"):
        concatenate([cubic(0.0, 1.0, 1.0), cubic(2.0, 3.0, 1.0)])
    with pytest.raises(ShapeError):
        concatenate([cubic(0.0, 1.0, 1.0), cubic([1.0, 1.0], [2.0, 2.0], 1.0)])
    mixed = cubic(0.0, 1.0, 1.0).then(lspb(1.0, 3.0, 2.0)).then(quintic(3.0, 0.0, 1.0))
    assert mixed.duration == 4.0 and mixed.kind == "piecewise" and mixed.order == 5
    np.testing.assert_allclose(mixed(np.array([0.0, 1.0, 3.0, 4.0]))[0], [0, 1, 3, 0])


def test_time_helpers():
    assert cubic_time(30.0, 75.0, amax=10.8) == pytest.approx(5.0)
    # the cubic of the shortest time touches the limit and no more
    tf = cubic_time([0.0, 0.0], [1.0, -3.0], amax=[2.0, 2.0])
    traj = cubic(0.0, -3.0, float(tf[1]))
    assert float(traj.peaks().acceleration) == pytest.approx(2.0)
    assert cubic_time(0.0, 1.0, amax=100.0, vmax=1.0) == pytest.approx(1.5)
    assert trapezoid_time(0.0, 10.0, vmax=2.0, amax=1.0) == pytest.approx(7.0)
    assert trapezoid_time(0.0, 1.0, vmax=2.0, amax=1.0) == pytest.approx(2.0)
    assert scurve_time([0.0, 0.0], [10.0, 0.0], vmax=2.0, amax=1.0, jmax=1.0).tolist() == [8.0, 0.0]


def test_min_time_trapezoid_hits_its_limits():
    traj = trapezoid(0.0, 10.0, vmax=2.0, amax=1.0)
    pk = traj.peaks()
    assert traj.duration == pytest.approx(7.0) and traj.blend_time == pytest.approx(2.0)
    assert float(pk.velocity) == pytest.approx(2.0) and float(pk.acceleration) == pytest.approx(1)


def test_non_normalized_joints_finish_at_their_own_time():
    traj = scurve([0.0, 0.0], [1.0, 4.0], vmax=1.0, amax=1.0, jmax=1.0, sync="none")
    t1, t2 = scurve_time([0.0, 0.0], [1.0, 4.0], vmax=1.0, amax=1.0, jmax=1.0)
    assert traj.duration == pytest.approx(t2)
    q, qd, _qdd = traj(np.array([t1, (t1 + t2) / 2]))
    np.testing.assert_allclose(q[:, 0], 1.0)
    np.testing.assert_allclose(qd[:, 0], 0.0, atol=1e-12)


def test_peaks_exact_for_cubic():
    pk = cubic(30.0, 75.0, 5.0).peaks()
    assert float(pk.velocity) == pytest.approx(1.5 * 45 / 5)
    assert float(pk.acceleration) == pytest.approx(10.8)
    assert float(pk.jerk) == pytest.approx(4.32)


def test_blend_time_only_on_lspb():
    with pytest.raises(AttributeError, match="only for lspb"):
        _ = cubic(0.0, 1.0, 1.0).blend_time


def test_unsorted_times_give_the_same_values():
    traj = scurve(Q0, QF, vmax=1.0, amax=2.0, jmax=5.0, sync="none")
    t = np.linspace(0, traj.duration, 101)
    perm = np.random.default_rng(0).permutation(t.size)
    for a, b in zip(traj(t), traj(t[perm])):
        np.testing.assert_allclose(a[perm], b, atol=1e-12)
    long = via(np.arange(40.0) % 3, np.arange(40.0))      # many pieces: the gather path
    for a, b in zip(long(t), long(t[perm])):
        np.testing.assert_allclose(a[perm], b, atol=1e-12)

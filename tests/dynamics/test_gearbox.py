"""The notes' geared one-link arm: its equation, its one-link Robot, Lagrange."""
from __future__ import annotations

import numpy as np
import pytest

import armkit
from armkit.dynamics.gearbox import GearedLink
from armkit.errors import ParameterError

LINK = GearedLink(Jm=1e-4, Jl=0.1, Bm=1e-3, Bl=0.01, r=20.0, M=1.2, L=0.5)


def test_totals_use_r_squared_for_damping() -> None:
    assert LINK.J == pytest.approx(20.0 ** 2 * 1e-4 + 0.1)
    assert LINK.B == pytest.approx(20.0 ** 2 * 1e-3 + 0.01)   # not r Bm + Bl = 0.03


def test_model_equals_one_link_robot_motion() -> None:
    rob = LINK.to_robot()
    tau_m = lambda t, th, thd: 0.02 * np.sin(3 * t)
    a = LINK.simulate(1.0, 0.5, t_end=2.0, dt=1e-3, tau_m=tau_m)
    b = armkit.simulate(rob, [1.0], [0.5], t_end=2.0, dt=1e-3,
                        torque=lambda t, q, qd: np.array([LINK.r * tau_m(t, q[0], qd[0])]))
    np.testing.assert_allclose(a.q, b.q, atol=1e-12)
    np.testing.assert_allclose(a.qd, b.qd, atol=1e-11)
    np.testing.assert_allclose(a.tau, b.tau, atol=1e-14)


def test_inverse_dynamics_and_mass_matrix_match() -> None:
    rob = LINK.to_robot()
    for th, thd, thdd in [(0.3, 0.2, 0.1), (-1.0, -2.0, 3.0), (2.5, 0.0, 0.0)]:
        u = LINK.r * LINK.motor_torque(th, thd, thdd)
        np.testing.assert_allclose(rob.inverse_dynamics([th], [thd], [thdd]), [u],
                                   rtol=1e-13, atol=1e-13)
    np.testing.assert_allclose(rob.mass_matrix([0.7]), [[LINK.J]], rtol=1e-14)
    # hanging at rest at theta = 0: no torque needed
    assert rob.gravity_torque([0.0])[0] == pytest.approx(0.0, abs=1e-15)


def test_small_oscillation_period() -> None:
    """Undamped, tiny swing: period 2 pi sqrt(J / (M g L / 2))."""
    link = GearedLink(Jm=1e-4, Jl=None, Bm=0.0, Bl=0.0, r=10.0, M=2.0, L=0.6)
    run = link.simulate(1e-3, t_end=3.0, dt=1e-3)
    th = run.q[:, 0]
    ups = np.where((th[:-1] < 0) & (th[1:] >= 0))[0]
    period = np.diff(run.t[ups]).mean()
    assert period == pytest.approx(2 * np.pi * np.sqrt(link.J / (link.M * link.g * link.L / 2)),
                                   rel=1e-3)


def test_bad_parameters() -> None:
    with pytest.raises(ParameterError):
        GearedLink(r=0.0)
    with pytest.raises(ParameterError):
        GearedLink(Jl=0.001, M=1.0, L=1.0)    # less than a point mass at L/2
    with pytest.raises(ParameterError):
        GearedLink(L=-1.0)

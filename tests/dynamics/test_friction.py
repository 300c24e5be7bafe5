"""Stiction in the simulation (issue 14, item 1): an arm at rest stays at rest, friction
never adds energy, and the adaptive integrator is not slowed down by the switching."""
from __future__ import annotations

import numpy as np
import pytest

import armkit
from armkit.dynamics import Stiction
from armkit.dynamics.energy import mechanical_energy
from armkit.errors import ParameterError
from armkit.models import get

PUMA = get("puma560")
#: a state in motion from which every joint comes to rest within a few seconds
V0 = np.array([0.3, -0.2, 0.2, 0.5, -0.5, 0.5])


def rises(E: np.ndarray) -> float:
    """The largest increase of E over any earlier value."""
    return float(np.max(E - np.minimum.accumulate(E)))


@pytest.mark.parametrize("method", ["rk4", "adaptive"])
def test_arm_at_rest_stays_at_rest_for_100_s(method: str) -> None:
    # at 'ready' friction can hold every joint (gravity torque 0.78 N m on joint 2 against
    # 7.7 N m of breakaway); plain Coulomb friction chatters and drifts 3.5 rad in 100 s
    q0 = PUMA.poses["ready"]
    run = armkit.simulate(PUMA, q0, np.zeros(6), t_end=100.0, dt=1e-2, method=method,
                          record_every=100)
    assert run.ok and run.t[-1] == 100.0 and run.q.shape == (101, 6)
    assert np.abs(run.q - q0).max() < 1e-9
    assert np.abs(run.qd).max() < 1e-9


def test_plain_coulomb_still_drifts_at_rest() -> None:
    q0 = PUMA.poses["ready"]
    run = armkit.simulate(PUMA, q0, np.zeros(6), t_end=10.0, dt=1e-2, stiction=False)
    assert np.abs(run.q[-1] - q0).max() > 1e-3


@pytest.mark.parametrize("method", ["rk4", "adaptive"])
def test_friction_never_adds_energy(method: str) -> None:
    q0 = PUMA.poses["ready"]
    t_end = 5.0 if method == "rk4" else 3.0
    free = armkit.simulate(PUMA, q0, V0, t_end=t_end, dt=1e-3, friction=False, method=method)
    E_free = mechanical_energy(PUMA, free.q, free.qd)
    own_error = float(np.abs(E_free - E_free[0]).max())      # the integrator's own error
    run = armkit.simulate(PUMA, q0, V0, t_end=t_end, dt=1e-3, method=method)
    E = mechanical_energy(PUMA, run.q, run.qd)
    assert run.ok and E[-1] < E[0] - 0.1
    assert rises(E) <= own_error + 1e-12
    assert np.abs(run.qd[-1]).max() == 0.0                   # and it comes to rest, held


def test_plain_coulomb_adds_energy() -> None:  # the defect stiction removes
    q0 = PUMA.poses["ready"]
    run = armkit.simulate(PUMA, q0, V0, t_end=5.0, dt=1e-3, stiction=False)
    assert rises(mechanical_energy(PUMA, run.q, run.qd)) > 1e-6


@pytest.mark.parametrize("start", ["nominal", "ready"])
def test_adaptive_with_friction_takes_about_the_frictionless_steps(start: str) -> None:
    q0 = PUMA.poses[start]
    v0 = np.array([0.5, -0.3, 0.4, 1.0, -1.0, 1.0])
    free = armkit.simulate(PUMA, q0, v0, t_end=1.0, dt=1e-3, method="adaptive",
                           friction=False)
    run = armkit.simulate(PUMA, q0, v0, t_end=1.0, dt=1e-3, method="adaptive")
    assert free.ok and run.ok and run.t.shape == (1001,)
    assert run.steps <= 2 * free.steps + 4, (run.steps, free.steps)


def test_rk4_and_adaptive_agree_with_stiction() -> None:
    q0 = PUMA.poses["nominal"]
    a = armkit.simulate(PUMA, q0, V0, t_end=1.0, dt=1e-4, record_every=10)
    b = armkit.simulate(PUMA, q0, V0, t_end=1.0, dt=1e-3, method="adaptive")
    np.testing.assert_allclose(a.q, b.q, atol=1e-6)


def test_breakaway_ratio_and_band_are_honoured() -> None:
    # joint 2 at "zero" needs -37.5 N m to hold it; its kinetic Coulomb (qd < 0) is -7.65 N m
    q0 = PUMA.poses["zero"]
    falls = armkit.simulate(PUMA, q0, np.zeros(6), t_end=0.2, dt=1e-3)
    held = armkit.simulate(PUMA, q0, np.zeros(6), t_end=0.2, dt=1e-3,
                           stiction=Stiction(breakaway=5.0))
    assert abs(falls.q[-1, 1] - q0[1]) > 1e-3
    assert np.abs(held.q - q0).max() == 0.0
    # a torque below the breakaway does not move a joint at rest; one above does
    g = PUMA.gravity_torque(PUMA.poses["ready"])
    tau = g + np.array([20.0, 0, 0, 0, 0, 0])          # |G| Tc of joint 1: +24.7 / -27.2 N m
    still = armkit.simulate(PUMA, PUMA.poses["ready"], np.zeros(6), t_end=0.2, dt=1e-3,
                            torque=tau)
    moves = armkit.simulate(PUMA, PUMA.poses["ready"], np.zeros(6), t_end=0.2, dt=1e-3,
                            torque=tau + np.array([10.0, 0, 0, 0, 0, 0]))
    assert np.abs(still.q - PUMA.poses["ready"]).max() == 0.0
    assert moves.q[-1, 0] > 1e-3
    # a wide band catches a slow joint without a zero crossing
    slow = armkit.simulate(PUMA, PUMA.poses["ready"], np.array([0, 0, 0, 0, 0, 1e-3]),
                           t_end=0.01, dt=1e-3, stiction=Stiction(band=1e-2))
    assert slow.qd[1:, 5].max() == 0.0


def test_stiction_input_checks() -> None:
    with pytest.raises(ParameterError):
        Stiction(breakaway=0.5)
    with pytest.raises(ParameterError):
        Stiction(band=float("nan"))
    with pytest.raises(ParameterError):
        armkit.simulate(PUMA, PUMA.poses["ready"], np.zeros(6), t_end=0.1, dt=0.01,
                        stiction="yes")


def test_inverse_and_forward_dynamics_keep_plain_coulomb() -> None:
    q, qd, qdd = PUMA.poses["nominal"], np.array([0.1, -0.2, 0.3, 0, 0.1, -0.1]), np.ones(6)
    tau = PUMA.inverse_dynamics(q, qd, qdd)
    np.testing.assert_allclose(PUMA.forward_dynamics(q, qd, tau), qdd, atol=1e-9)
    rigid = PUMA.inverse_dynamics(q, qd, qdd, friction=False)
    coulomb = np.array([lk.Tc[0] if v > 0 else lk.Tc[1] if v < 0 else 0.0
                        for lk, v in zip(PUMA.links, qd)]) * np.abs([lk.G for lk in PUMA.links])
    viscous = np.array([lk.G ** 2 * lk.B for lk in PUMA.links]) * qd
    np.testing.assert_allclose(tau - rigid - viscous, coulomb, atol=1e-9)


def test_compiled_and_python_stiction_loops_agree() -> None:
    q0 = PUMA.poses["ready"]
    tau = PUMA.gravity_torque(q0) * 0.5
    a = armkit.simulate(PUMA, q0, V0, t_end=3.0, dt=1e-3, torque=tau)
    b = armkit.simulate(PUMA, q0, V0, t_end=3.0, dt=1e-3, torque=lambda t, q, qd: tau)
    np.testing.assert_allclose(a.q, b.q, rtol=0, atol=1e-10)
    np.testing.assert_allclose(a.qd, b.qd, rtol=0, atol=1e-9)
    assert a.steps == b.steps > 3000

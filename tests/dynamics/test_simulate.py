"""Simulation: energy conservation, RK4 vs adaptive, controllers, statuses."""
from __future__ import annotations

import numpy as np
import pytest

import armkit
from armkit.dynamics.control import ComputedTorque, PDGravity
from armkit.dynamics.energy import kinetic_energy, potential_energy
from armkit.dynamics.simulate import SimStatus
from armkit.errors import NoSolutionError, ParameterError, ShapeError
from armkit.models import get


@pytest.mark.parametrize("name", ["planar2", "puma560", "panda", "scara"])
def test_energy_conserved_in_free_motion(name: str) -> None:
    r = get(name)
    q0 = np.clip(np.full(r.n, 0.4), r.qlim[:, 0], r.qlim[:, 1])
    qd0 = np.linspace(-0.5, 0.5, r.n)
    run = armkit.simulate(r, q0, qd0, t_end=1.0, dt=1e-3, friction=False)
    assert run.ok and run.q.shape == (1001, r.n)
    E = kinetic_energy(r, run.q, run.qd) + potential_energy(r, run.q)
    scale = max(1.0, float(np.abs(E).max()))
    assert np.abs(E - E[0]).max() < 1e-6 * scale


def test_friction_dissipates() -> None:
    r = get("puma560")
    run = armkit.simulate(r, r.poses["nominal"], np.full(6, 0.5), t_end=0.5, dt=1e-3)
    E = kinetic_energy(r, run.q, run.qd) + potential_energy(r, run.q)
    assert E[-1] < E[0]


def test_rk4_compiled_python_and_adaptive_agree() -> None:
    r = get("puma560")
    q0, qd0 = r.poses["nominal"], np.full(6, 0.2)
    a = armkit.simulate(r, q0, qd0, t_end=0.5, dt=1e-3, friction=False)
    b = armkit.simulate(r, q0, qd0, t_end=0.5, dt=1e-3, friction=False,
                        torque=lambda t, q, qd: np.zeros(6))
    c = armkit.simulate(r, q0, qd0, t_end=0.5, dt=1e-3, friction=False, method="adaptive")
    np.testing.assert_allclose(a.q, b.q, atol=1e-12)
    np.testing.assert_allclose(a.q, c.q, atol=1e-7)
    assert c.method == "adaptive" and c.ok
    np.testing.assert_allclose(a.t, np.arange(501) * 1e-3, atol=1e-15)


def test_rk4_converges_at_fourth_order() -> None:
    r = get("planar2")
    ref = armkit.simulate(r, [0.3, 0.2], [0, 0], t_end=0.5, dt=1e-3, method="adaptive",
                          rtol=1e-12, atol=1e-12)
    errs = []
    for dt in (0.02, 0.01):
        run = armkit.simulate(r, [0.3, 0.2], [0, 0], t_end=0.5, dt=dt)
        errs.append(np.abs(run.q[-1] - ref.q[-1]).max())
    assert 10 < errs[0] / errs[1] < 24     # 2^4 = 16


def test_constant_torque_holds_arm_still() -> None:
    r = get("puma560")
    q0 = r.poses["nominal"]
    run = armkit.simulate(r, q0, np.zeros(6), t_end=0.3, dt=1e-3,
                          torque=r.gravity_torque(q0))
    np.testing.assert_allclose(run.q, np.broadcast_to(q0, run.q.shape), atol=1e-12)
    np.testing.assert_allclose(run.tau[0], r.gravity_torque(q0))


def test_pd_gravity_reaches_set_point() -> None:
    r = get("planar2")
    ctl = PDGravity(r, [0.5, -0.5], kp=[100, 50], kd=20.0)
    run = armkit.simulate(r, [0, 0], [0, 0], t_end=4.0, dt=2e-3, torque=ctl)
    np.testing.assert_allclose(run.q[-1], [0.5, -0.5], atol=1e-4)


def test_computed_torque_tracks_a_trajectory_exactly() -> None:
    r = get("puma560")
    q0 = r.poses["nominal"]
    q1 = q0 + np.array([0.4, -0.3, 0.2, 0.5, -0.4, 0.6])
    T = 1.0

    def ref(t):  # quintic rest-to-rest
        s = min(max(t / T, 0.0), 1.0)
        p, v, a = 10 * s**3 - 15 * s**4 + 6 * s**5, (30 * s**2 - 60 * s**3 + 30 * s**4) / T, \
            (60 * s - 180 * s**2 + 120 * s**3) / T**2
        return q0 + p * (q1 - q0), v * (q1 - q0), a * (q1 - q0)

    ctl = ComputedTorque(r, ref, kp=400.0, kd=40.0)
    # exact tracking needs the plant's friction to be the controller's model: plain Coulomb
    # (zero at rest); with stiction the arm would stay held until the torque breaks away
    run = armkit.simulate(r, q0, np.zeros(6), t_end=1.2, dt=1e-3, torque=ctl, stiction=False)
    err = max(np.abs(run.q[k] - ref(t)[0]).max() for k, t in enumerate(run.t))
    assert err < 1e-6
    # the same controller with a model that misses a 3 kg payload tracks worse
    heavy = armkit.simulate(r, q0, np.zeros(6), t_end=1.2, dt=1e-3, torque=ctl, payload=3.0,
                            stiction=False)
    err_h = max(np.abs(heavy.q[k] - ref(t)[0]).max() for k, t in enumerate(heavy.t))
    assert 1e-4 < err_h < 0.1


def test_diverging_run_stops_with_status() -> None:
    r = get("planar2")
    run = armkit.simulate(r, [0, 0], [0, 0], t_end=1.0, dt=1e-2,
                          torque=lambda t, q, qd: np.array([1e300, 0.0]) * (1 + t * 1e10))
    assert not run.ok and run.status is SimStatus.DIVERGED
    with pytest.raises(NoSolutionError):
        run.raise_if_failed()
    assert run.q.shape[0] < 101


def test_simulate_bad_input() -> None:
    r = get("planar2")
    with pytest.raises(ParameterError):
        armkit.simulate(r, [0, 0], [0, 0], t_end=-1, dt=0.01)
    with pytest.raises(ParameterError):
        armkit.simulate(r, [0, 0], [0, 0], t_end=1, dt=0.01, method="euler")
    with pytest.raises(ShapeError):
        armkit.simulate(r, [0, 0, 0], [0, 0], t_end=1, dt=0.01)
    with pytest.raises(ShapeError):
        armkit.simulate(r, [0, 0], [0, 0], t_end=1, dt=0.01, torque=lambda t, q, qd: [1.0])
    with pytest.raises(ShapeError):
        armkit.simulate(r, [0, 0], [0, 0], t_end=1, dt=0.01, torque=[1.0, 2.0, 3.0])


def test_last_step_lands_on_t_end() -> None:
    run = armkit.simulate(get("planar2"), [0, 0], [0, 0], t_end=0.105, dt=0.01)
    assert run.t[-1] == 0.105 and run.t.shape == (12,)


def test_controllers_track_an_armkit_trajectory() -> None:
    from armkit.trajectory import quintic

    r = get("puma560")
    q0 = np.array(r.poses["nominal"])
    q1 = q0 + 0.3
    traj = quintic(q0, q1, 1.0)
    ct = armkit.simulate(r, q0, np.zeros(6), t_end=1.2, dt=1e-3, stiction=False,
                         torque=ComputedTorque(r, traj, kp=400, kd=40))
    np.testing.assert_allclose(ct.q[-1], q1, atol=1e-9)
    # PD + gravity settles on the set point without friction; with Coulomb friction
    # (|G| Tc = 25 N m on joint 1) it stops short by about Tc / kp
    pd = armkit.simulate(r, q0, np.zeros(6), t_end=3.0, dt=1e-3, friction=False,
                         torque=PDGravity(r, traj, kp=400, kd=40))
    np.testing.assert_allclose(pd.q[-1], q1, atol=1e-3)
    pdf = armkit.simulate(r, q0, np.zeros(6), t_end=3.0, dt=1e-3,
                          torque=PDGravity(r, traj, kp=400, kd=40))
    assert 0.01 < abs(pdf.q[-1, 0] - q1[0]) < 25.0 / 400 + 1e-3

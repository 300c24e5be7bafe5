"""PUMA 560 (standard DH) and Panda (modified DH) against the peer reference data
(tests/data/*_dynamics.json: roboticstoolbox-python 1.5.0, cross-checked with pin 4.1.0)."""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from armkit.models import get

DATA = Path(__file__).resolve().parents[1] / "data"


def load(name: str) -> dict:
    return json.loads((DATA / f"{name}_dynamics.json").read_text())


@pytest.fixture(scope="module", params=["puma560", "panda"])
def case(request):  # type: ignore[no-untyped-def]
    d = load(request.param)
    return get(request.param), d


RIGID = {"friction": False, "motor_inertia": False}


def test_rigid_set(case) -> None:  # type: ignore[no-untyped-def]
    r, d = case
    q, qd, qdd = (np.array(d[k]) for k in ("q", "qd", "qdd"))
    g = np.array(d["gravity"])
    s = d["rigid"]
    np.testing.assert_allclose(r.inverse_dynamics(q, qd, qdd, gravity=g, **RIGID), s["tau"],
                               rtol=1e-10, atol=1e-10)
    np.testing.assert_allclose(r.mass_matrix(q, motor_inertia=False), s["M"], rtol=1e-10,
                               atol=1e-10)
    np.testing.assert_allclose(r.gravity_torque(q, gravity=g), s["g"], rtol=1e-10, atol=1e-10)
    c = np.einsum("kij,kj->ki", r.coriolis(q, qd), qd)
    np.testing.assert_allclose(c, s["c"], rtol=1e-10, atol=1e-10)


def test_with_motor_and_friction_set(case) -> None:  # type: ignore[no-untyped-def]
    r, d = case
    q, qd, qdd = (np.array(d[k]) for k in ("q", "qd", "qdd"))
    s = d["with_motor_and_friction"]
    np.testing.assert_allclose(r.inverse_dynamics(q, qd, qdd), s["tau"], rtol=1e-10,
                               atol=1e-10)
    np.testing.assert_allclose(r.mass_matrix(q), s["M"], rtol=1e-10, atol=1e-10)
    np.testing.assert_allclose(r.gravity_torque(q), s["g"], rtol=1e-10, atol=1e-10)
    c = r.inverse_dynamics(q, qd, np.zeros_like(qd), gravity=[0, 0, 0])
    np.testing.assert_allclose(c, s["c"], rtol=1e-10, atol=1e-10)


def test_single_states_equal_batch(case) -> None:  # type: ignore[no-untyped-def]
    r, d = case
    q, qd, qdd = (np.array(d[k]) for k in ("q", "qd", "qdd"))
    s = d["with_motor_and_friction"]
    for k in range(0, len(q), 7):
        np.testing.assert_allclose(r.inverse_dynamics(q[k], qd[k], qdd[k]), s["tau"][k],
                                   rtol=1e-10, atol=1e-10)
        np.testing.assert_allclose(r.mass_matrix(q[k]), s["M"][k], rtol=1e-10, atol=1e-10)
        # lists take the checking path and give the same numbers
        np.testing.assert_allclose(r.inverse_dynamics(q[k].tolist(), qd[k].tolist(),
                                                       qdd[k].tolist()), s["tau"][k],
                                   rtol=1e-10, atol=1e-10)


def test_forward_dynamics_inverts_reference(case) -> None:  # type: ignore[no-untyped-def]
    r, d = case
    q, qd, qdd = (np.array(d[k]) for k in ("q", "qd", "qdd"))
    tau = np.array(d["with_motor_and_friction"]["tau"])
    np.testing.assert_allclose(r.forward_dynamics(q, qd, tau), qdd, rtol=1e-9, atol=1e-9)

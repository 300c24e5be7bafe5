"""Every public entry point raises an armkit.errors class (a ValueError) for a wrong type:
complex joint vectors are refused, never cut to their real part; None where a table or a
path belongs is named."""
from __future__ import annotations

import warnings

import numpy as np
import pytest

import armkit
import armkit.trajectory as T
from armkit import Robot, store
from armkit.errors import ArmkitInputError
from armkit.models import get

PUMA = get("puma560")
Q = np.zeros(6) + 0j
TC = PUMA.fk(np.zeros(6)).astype(complex)
TR = PUMA.fk(np.zeros(6))

CALLS = {
    "fk": lambda: PUMA.fk(Q),
    "fk list": lambda: PUMA.fk([1j] * 6),
    "fk batch": lambda: PUMA.fk(np.zeros((3, 6)) + 0j),
    "jacobian": lambda: PUMA.jacobian(Q),
    "link_poses": lambda: PUMA.link_poses(Q),
    "within_limits": lambda: PUMA.within_limits(Q),
    "config_of": lambda: PUMA.config_of(Q),
    "ik T": lambda: PUMA.ik(TC),
    "ik q0": lambda: PUMA.ik(TR, q0=Q),
    "ik_all": lambda: PUMA.ik_all(TC),
    "inverse_dynamics": lambda: PUMA.inverse_dynamics(Q, Q, Q),
    "mass_matrix": lambda: PUMA.mass_matrix(Q),
    "gravity_torque": lambda: PUMA.gravity_torque(Q),
    "coriolis": lambda: PUMA.coriolis(Q, Q),
    "forward_dynamics": lambda: PUMA.forward_dynamics(Q, Q, Q),
    "simulate": lambda: armkit.simulate(PUMA, Q, Q, t_end=0.1, dt=0.01),
    "cubic": lambda: T.cubic(1j, 2.0, 1.0),
    "quintic": lambda: T.quintic(np.zeros(2) + 1j, 1.0, 1.0),
    "lspb": lambda: T.lspb(np.zeros(2) + 1j, 1.0, 1.0),
    "scurve": lambda: T.scurve(0j, 1.0, vmax=1.0, amax=1.0, jmax=1.0),
    "cartesian_line": lambda: T.cartesian_line(PUMA, TC, TR, duration=1.0, dt=0.1),
    "from_dh None": lambda: Robot.from_dh(None),
    "from_dh number": lambda: Robot.from_dh(3),
    "store.open None": lambda: store.open(None),
}


@pytest.mark.parametrize("name", sorted(CALLS))
def test_wrong_type_is_an_armkit_error(name):
    with warnings.catch_warnings():
        warnings.simplefilter("error")            # a ComplexWarning would be a silent cut
        with pytest.raises(ArmkitInputError) as e:
            CALLS[name]()
    assert isinstance(e.value, ValueError)
    assert "complex" in str(e.value) or "expected" in str(e.value)

"""Bad input raises a ValueError subclass naming what was expected and what arrived."""
from __future__ import annotations

import numpy as np
import pytest

from armkit.errors import NonFiniteError, ParameterError, ShapeError
from armkit.models import get

r = get("puma560")
z = np.zeros(6)


@pytest.mark.parametrize("call", [
    lambda: r.inverse_dynamics(np.zeros(5), z, z),
    lambda: r.inverse_dynamics(z, np.zeros((2, 6)), np.zeros((3, 6))),
    lambda: r.mass_matrix(np.zeros((2, 5))),
    lambda: r.forward_dynamics(z, z, [1, 2]),
    lambda: r.coriolis("abc", z),
    lambda: r.inverse_dynamics(z, z, z, gravity=[0, 0]),
])
def test_shape_errors(call) -> None:  # type: ignore[no-untyped-def]
    with pytest.raises(ShapeError, match="expected"):
        call()


@pytest.mark.parametrize("call", [
    lambda: r.inverse_dynamics(np.full(6, np.nan), z, z),
    lambda: r.inverse_dynamics(z, z, np.array([0, 0, np.inf, 0, 0, 0.0])),
    lambda: r.mass_matrix(np.full((3, 6), np.nan)),
    lambda: r.gravity_torque([np.nan] * 6),
    lambda: r.forward_dynamics(z, z, np.full(6, np.nan)),
    lambda: r.coriolis(z, np.full(6, np.inf)),
])
def test_nonfinite_errors(call) -> None:  # type: ignore[no-untyped-def]
    with pytest.raises(NonFiniteError, match="finite"):
        call()


def test_read_only_and_int_inputs_are_accepted() -> None:
    q = r.poses["ready"]  # read-only array
    assert not q.flags.writeable
    np.testing.assert_allclose(r.gravity_torque(q), r.gravity_torque(q.copy()))
    np.testing.assert_allclose(r.inverse_dynamics([0] * 6, [0] * 6, [0] * 6),
                               r.gravity_torque(z))
    qs = np.zeros((4, 12))[:, ::2]  # non-contiguous batch
    assert r.mass_matrix(qs).shape == (4, 6, 6)


def test_bad_payload() -> None:
    with pytest.raises(ParameterError):
        r.gravity_torque(z, payload=-1.0)
    with pytest.raises(ShapeError):
        r.gravity_torque(z, payload=(1.0, (0, 0)))


def test_massless_robot_forward_dynamics_is_explained() -> None:
    from armkit import Robot

    bare = Robot.from_dh([{"joint": "R", "a": 1, "alpha": 0, "d": 0, "theta": 0}])
    with pytest.raises(ParameterError, match="positive definite"):
        bare.forward_dynamics([0.0], [0.0], [1.0])


def test_pure_python_kernels_give_the_same_numbers() -> None:
    """With ARMKIT_NO_NUMBA=1 the kernels run as plain Python and agree with the compiled."""
    import json
    import os
    import subprocess
    import sys

    code = ("import json, numpy as np; from armkit.models import get; r = get('puma560'); "
            "q = np.array([0.1, 0.5, -0.4, 0.2, 0.3, 0.1]); v = np.full(6, 0.5); "
            "print(json.dumps([r.inverse_dynamics(q, v, v).tolist(), "
            "r.mass_matrix(q).tolist(), r.forward_dynamics(q, v, v).tolist(), "
            "r.coriolis(q, v).tolist()]))")
    env = dict(os.environ, ARMKIT_NO_NUMBA="1")
    out = subprocess.run([sys.executable, "-W", "ignore", "-c", code], env=env,
                         capture_output=True, text=True, timeout=120, check=True)
    tau, M, qdd, C = (np.array(x) for x in json.loads(out.stdout))
    q = np.array([0.1, 0.5, -0.4, 0.2, 0.3, 0.1])
    v = np.full(6, 0.5)
    np.testing.assert_allclose(tau, r.inverse_dynamics(q, v, v), rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(M, r.mass_matrix(q), rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(qdd, r.forward_dynamics(q, v, v), rtol=1e-10, atol=1e-10)
    np.testing.assert_allclose(C, r.coriolis(q, v), rtol=1e-10, atol=1e-10)

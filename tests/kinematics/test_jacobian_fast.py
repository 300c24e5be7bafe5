"""The one-call Jacobian path (fused checks in one compiled call) against the kept reference
paths in the same process: the batch kernel and the vectorised numpy path."""
from __future__ import annotations

import numpy as np
import pytest

from armkit import _accel, models
from armkit.errors import NonFiniteError, ShapeError
from armkit.kinematics import jacobian as JM
from armkit.spatial import rotx, rotz, transl

BASE = transl([0.3, -0.2, 0.5]) @ rotz(0.7, homogeneous=True) @ rotx(-0.4, homogeneous=True)
TOOL = transl([0.01, 0.02, 0.15]) @ rotx(1.1, homogeneous=True)


def _numpy_reference(robot, q):
    """The numpy path of jacobian (what runs without numba)."""
    z, o, T = JM.joint_axes(robot, q)
    prism = robot.compiled.prismatic.astype(bool)
    lin = np.where(prism[:, None], z, np.cross(z, T[:3, 3] - o))
    ang = np.where(prism[:, None], 0.0, z)
    return np.concatenate([lin.T, ang.T], axis=0)


@pytest.mark.parametrize("name", models.names())
def test_one_call_matches_batch_and_numpy(name):
    rng = np.random.default_rng(3)
    for r in (models.get(name), models.get(name).replace(base=BASE, tool=TOOL)):
        Q = rng.uniform(-3, 3, (20, r.n))
        batch = JM.jacobian(r, Q)
        for k, q in enumerate(Q):
            J = r.jacobian(q)
            assert J.shape == (6, r.n)
            assert np.array_equal(J, batch[k])          # same kernel maths, bit for bit
            np.testing.assert_allclose(J, _numpy_reference(r, q), rtol=0, atol=1e-12)


def test_one_call_checks_are_kept():
    r = models.get("puma560")
    with pytest.raises(NonFiniteError):
        r.jacobian(np.array([0.0, np.nan, 0, 0, 0, 0]))
    with pytest.raises(NonFiniteError):
        r.jacobian(np.array([0.0, 0, 0, np.inf, 0, 0]))
    with pytest.raises(ShapeError):
        r.jacobian(np.zeros(5))
    with pytest.raises(ShapeError):
        r.jacobian(np.zeros(7))
    q = np.linspace(-1, 1, 12)[::2]                       # not contiguous
    assert np.array_equal(r.jacobian(q), r.jacobian(q.copy()))
    assert np.array_equal(r.jacobian(q.astype(np.float32)),
                          r.jacobian(q.astype(np.float32).astype(np.float64)))
    assert np.array_equal(r.jacobian(list(q)), r.jacobian(q.copy()))


@pytest.mark.skipif(not _accel.ENABLED, reason="numba kernels disabled")
def test_packed_vector_holds_table_and_base_tool():
    c = models.get("panda").compiled
    assert np.shares_memory(c.joint_table, c.jac_packed)
    assert np.shares_memory(c.base_tool, c.jac_packed)
    assert c.jac_shape == (6, c.n)

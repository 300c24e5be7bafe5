"""The LM kernel's fused fk + Jacobian agrees with armkit's fk and jacobian."""
from __future__ import annotations

import numpy as np
import pytest

from armkit.kinematics.ik import _lm_kernel as K
from armkit.kinematics.ik.numeric import pack
from armkit.models import get


@pytest.mark.parametrize("name", ["puma560", "panda", "stanford", "scara", "cylindrical3"])
def test_fk_jac_matches_fk_and_jacobian(name):
    robot = get(name)
    P, BT, _ = pack(robot)
    rng = np.random.default_rng(0)
    lo, hi = robot.qlim[:, 0], robot.qlim[:, 1]
    for _ in range(5):
        q = lo + (hi - lo) * rng.random(robot.n)
        T = np.empty((4, 4))
        J = np.empty((6, robot.n))
        K.fk_jac(q, P, BT, robot.convention == "modified", T, J)
        np.testing.assert_allclose(T, robot.fk(q), atol=1e-14)
        np.testing.assert_allclose(J, robot.jacobian(q), atol=1e-13)


def test_pose_err_is_the_angle_axis_error():
    from armkit.spatial import angvec2r, pose_error, transl

    T = transl([0.1, 0.2, 0.3])
    U = T.copy()
    U[:3, :3] = angvec2r(0.7, [0.0, 0.6, 0.8])
    U[:3, 3] += [0.01, 0.0, -0.02]
    e = np.empty(6)
    K.pose_err(U, T, e)
    np.testing.assert_allclose(e[:3], [0.01, 0.0, -0.02], atol=1e-15)
    np.testing.assert_allclose(e[3:], 0.7 * np.array([0.0, 0.6, 0.8]), atol=1e-14)
    assert np.linalg.norm(e[3:]) == pytest.approx(float(pose_error(U, T)[1]), abs=1e-14)

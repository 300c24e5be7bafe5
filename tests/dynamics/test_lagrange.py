"""Symbolic Lagrange equations equal the Newton-Euler numbers; the notes' 1-DOF examples."""
from __future__ import annotations

import numpy as np
import pytest

from armkit.dynamics.lagrange import geared_link_1dof, lagrange, particle_1dof
from armkit.errors import ParameterError
from armkit.models import get


def test_particle_as_in_the_notes() -> None:
    e = particle_1dof()
    assert str(e.equation) == "m*y'' = f - g*m"
    assert str(e.K) == "m*y'**2/2" and str(e.P) == "g*m*y"


def test_geared_link_as_in_the_notes() -> None:
    import sympy as sp

    e = geared_link_1dof()
    assert str(e.equation) == "J*theta_l'' + B*theta_l' + L*M*g*sin(theta_l)/2 = u"
    Jm, Jl, r, M, g, L = sp.symbols("J_m J_l r M g L", positive=True)
    th, thdd = sp.symbols("theta_l theta_l''", real=True)
    # the Euler-Lagrange left side is (r^2 Jm + Jl) theta'' + (M g L / 2) sin theta
    assert sp.simplify(e.derived - ((r ** 2 * Jm + Jl) * thdd + M * g * L / 2 * sp.sin(th))) == 0
    assert "r**2*B_m + B_l" in str(e) and "r*B_m + B_l" in str(e)


@pytest.mark.parametrize("name", ["planar2", "cylindrical3", "spherical3", "cartesian3"])
def test_symbolic_equals_newton_euler(name: str) -> None:
    r = get(name)
    eom = lagrange(r)
    rng = np.random.default_rng(3)
    for _ in range(3):
        q = rng.uniform(r.qlim[:, 0], r.qlim[:, 1])
        qd, qdd = rng.uniform(-1, 1, r.n), rng.uniform(-1, 1, r.n)
        np.testing.assert_allclose(eom.evaluate(q, qd, qdd), r.inverse_dynamics(q, qd, qdd),
                                   rtol=1e-10, atol=1e-10)


def test_elbow3_unsimplified_equals_newton_euler() -> None:
    r = get("elbow3")
    eom = lagrange(r, simplify=False)
    q, qd, qdd = np.array([0.3, 0.7, -1.1]), np.array([0.5, -0.4, 1.0]), np.array([1, 2, -1.])
    np.testing.assert_allclose(eom.evaluate(q, qd, qdd), r.inverse_dynamics(q, qd, qdd),
                               rtol=1e-10, atol=1e-10)


def test_planar2_printed_in_shorthand() -> None:
    eom = lagrange(get("planar2"))
    text = str(eom)
    assert "c12" in text and "c2" in text and "theta1''" in text and "s2" in text
    assert "cos(" not in text
    # the gravity vector of the notes' two-link arm: G2 = m2 g (a2 + r2_x) c12
    assert str(eom.shorthand(eom.G[1])) == "c12*g*m2*(a2 + r2_x)"


def test_numeric_parameters() -> None:
    eom = lagrange(get("planar2"), numeric=True)
    assert not eom.values
    np.testing.assert_allclose(eom.evaluate([0, 0], [0, 0], [0, 0]), [19.62, 4.905])


def test_too_many_joints() -> None:
    with pytest.raises(ParameterError, match="up to 3"):
        lagrange(get("puma560"))

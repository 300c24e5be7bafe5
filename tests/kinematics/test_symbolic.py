"""Symbolic forward kinematics against the notes and against numeric fk."""
from __future__ import annotations

import numpy as np
import pytest

sp = pytest.importorskip("sympy")

from armkit import models  # noqa: E402


def test_table_11_4_exactly_as_printed():
    f = models.get("cylindrical3").fk_symbolic()
    c1, s1, d1, d2, d3 = sp.symbols("c1 s1 d1 d2 d3", real=True)
    assert f.A[0] == sp.Matrix([[c1, -s1, 0, 0], [s1, c1, 0, 0], [0, 0, 1, d1], [0, 0, 0, 1]])
    assert f.A[1] == sp.Matrix([[1, 0, 0, 0], [0, 0, 1, 0], [0, -1, 0, d2], [0, 0, 0, 1]])
    assert f.A[2] == sp.Matrix([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, d3], [0, 0, 0, 1]])
    assert f.T == sp.Matrix([[c1, 0, -s1, -s1 * d3], [s1, 0, c1, c1 * d3],
                             [0, -1, 0, d1 + d2], [0, 0, 0, 1]])
    assert "T_3^0" in str(f)
    assert r"\left[" in f.latex()


def test_planar_shorthand_c12():
    f = models.get("planar2").fk_symbolic()
    c1, s1, c12, s12, a1, a2 = sp.symbols("c1 s1 c12 s12 a1 a2", real=True)
    assert sp.simplify(f.T[0, 3] - (a1 * c1 + a2 * c12)) == 0
    assert sp.simplify(f.T[1, 3] - (a1 * s1 + a2 * s12)) == 0


@pytest.mark.parametrize("name", ["planar2", "cylindrical3", "elbow3_offset", "scara",
                                  "spherical3"])
def test_symbolic_equals_numeric(name):
    r = models.get(name)
    f = r.fk_symbolic(numeric=True)
    q = r.pose("ready") + 0.1
    assert np.allclose(f.evaluate(q), r.fk(q), atol=1e-12)

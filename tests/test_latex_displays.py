"""Jupyter displays: symbolic results render as LaTeX, a robot as an HTML DH table."""
from __future__ import annotations

import pytest

pytest.importorskip("sympy")

from armkit import models  # noqa: E402


def test_symbolic_results_have_latex_displays():
    from armkit.dynamics.lagrange import geared_link_1dof, lagrange
    from armkit.kinematics.symbolic_jacobian import jacobian_symbolic

    r = models.get("planar2")
    shown = [r.fk_symbolic()._repr_latex_(), jacobian_symbolic(r)._repr_latex_(),
             lagrange(r)._repr_latex_(), geared_link_1dof()._repr_latex_()]
    for text in shown:
        assert text.startswith("$") and text.endswith("$") and len(text) > 10
    assert "c_{12}" in shown[1] or "c12" in shown[1]
    assert r"\sin" in shown[3] and "u" in shown[3]


def test_robot_html_table():
    html = models.get("puma560")._repr_html_()
    assert html.count("<tr>") == 7 and "puma560" in html

"""The Lecture 6 figures render (headless) with the marks they promise."""
from __future__ import annotations

import subprocess
import sys

import pytest

from armkit.metrics import addressable_grid, analytic_envelope, repeatability, workspace
from armkit.models import get

pytest.importorskip("matplotlib")


@pytest.fixture(autouse=True)
def _close_figures():
    yield
    import matplotlib.pyplot as plt

    plt.close("all")


def test_envelope_top_and_side_views(tmp_path):
    from armkit.plot.metrics import plot_envelope

    r = get("cylindrical3")
    ws = workspace(r, samples=20_000)
    fig = plot_envelope(ws, analytic=analytic_envelope(r), path=tmp_path / "e.png", mm=True)
    top, side = fig.axes
    assert top.get_title().endswith("top view") and side.get_title().endswith("side view")
    texts = " ".join(t.get_text() for t in side.texts)
    assert "horizontal reach 800" in texts and "stroke" in texts
    assert side.get_xlim()[1] > 800  # the reach arrows are inside the view
    assert (tmp_path / "e.png").stat().st_size > 10_000


def test_repeatability_scatter_marks_D_and_A(tmp_path):
    from armkit.plot.metrics import plot_repeatability

    r = get("puma560")
    res = repeatability(r, r.pose("nominal"), bits=10, sigma=1e-4, trials=100)
    fig = plot_repeatability(res, path=tmp_path / "r.png")
    labels = [t.get_text() for t in fig.axes[0].get_legend().get_texts()]
    assert labels[:4] == ["attained R", "achievable A", "desired D", "mean of R"]
    assert any(lab.startswith("r_p = ") for lab in labels)
    assert (tmp_path / "r.png").exists()


def test_addressable_grid_figure(tmp_path):
    from armkit.plot.metrics import plot_addressable_grid

    g = addressable_grid(get("cartesian3"), 3, joints=(2, 3))
    fig = plot_addressable_grid(g, target=[0.3, 0.3, 0.5], path=tmp_path / "g.png")
    ax = fig.axes[0]
    assert ax.get_xlabel() == "x (m)" and ax.get_ylabel() == "y (m)"
    assert any("nearest A" in t.get_text() for t in ax.get_legend().get_texts())


def test_importing_metrics_cli_and_plot_modules_loads_no_heavy_module():
    code = ("import sys, armkit.metrics, armkit.cli.metrics, armkit.plot.metrics; "
            "print(any(m.startswith(('matplotlib', 'sympy', 'numba')) for m in sys.modules))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True).stdout
    assert out.strip() == "False"

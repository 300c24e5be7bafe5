"""One unit system per output, labelled: trajectory plots carry their units, and
``traj line --deg`` plots degrees as it prints them."""
from __future__ import annotations

import numpy as np
import pytest

pytest.importorskip("matplotlib")


def test_traj_line_deg_plots_degrees(tmp_path, monkeypatch, capsys):
    import armkit.plot.trajectory as pt
    from armkit.cli import main

    seen = {}
    real = pt.joint_profiles

    def spy(traj, **kw):
        fig = real(traj, **kw)
        seen["fig"], seen["traj"] = fig, traj
        return fig

    monkeypatch.setattr(pt, "joint_profiles", spy)
    rc = main(["traj", "line", "puma560", "--q0", "0", "45", "-120", "0", "30", "0", "--deg",
               "--to", "0.4", "-0.15", "0.8", "--duration", "3",
               "--plot", str(tmp_path / "line.png")])
    assert rc == 0
    fig, traj = seen["fig"], seen["traj"]
    labels = [ax.get_ylabel() for ax in fig.axes]
    assert labels == ["position (deg)", "velocity (deg/s)", "acceleration (deg/s²)"]
    y = fig.axes[0].lines[2].get_ydata()          # joint 3, in degrees as printed
    assert y[0] == pytest.approx(-120.0)
    t = fig.axes[1].lines[2].get_xdata()
    np.testing.assert_allclose(fig.axes[1].lines[2].get_ydata(),
                               np.degrees(traj(t)[1][:, 2]), rtol=1e-12, atol=1e-9)


def test_profile_axes_say_their_unit(tmp_path, monkeypatch):
    import armkit.plot.trajectory as pt
    from armkit.cli import main

    seen = {}
    real = pt.joint_profiles
    monkeypatch.setattr(pt, "joint_profiles",
                        lambda traj, **kw: seen.setdefault("fig", real(traj, **kw)))
    assert main(["traj", "cubic", "--q0", "0", "--qf", "1", "--tf", "2",
                 "--plot", str(tmp_path / "c.png")]) == 0
    assert all("(" in ax.get_ylabel() for ax in seen["fig"].axes)

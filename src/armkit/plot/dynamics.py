"""Dynamics figures: a simulated motion against time, and the notes' geared one-link arm.

matplotlib is imported inside the functions (headless-safe through ``armkit.plot.figure``).
"""
from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from armkit.errors import ParameterError


def simulation(run: Any, *, joints: Sequence[int] | None = None, torque: bool = True,
               title: str | None = None, deg: bool = False, path: str | None = None) -> Any:
    """Joint positions, velocities (and torques) of a :class:`~armkit.dynamics.simulate.SimResult`.

    Parameters
    ----------
    run : SimResult
        From :func:`armkit.simulate` (or ``GearedLink.simulate``).
    joints : sequence of int, optional
        0-based joint indices to draw (default all).
    torque : bool
        Add a panel with the applied torques.
    deg : bool
        Show positions and velocities in degrees (all joints are treated as revolute).
    path : str, optional
        Save the figure there (PNG, SVG, PDF by extension).

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> import armkit
    >>> run = armkit.simulate(armkit.models.get("planar2"), [0, 0], [0, 0], t_end=0.5, dt=0.01)
    >>> fig = simulation(run, title="planar2 falling")
    >>> [ax.get_ylabel() for ax in fig.axes]
    ['q (rad)', 'qd (rad/s)', 'tau (N m)']
    """
    from armkit.plot import figure

    n = run.q.shape[1]
    idx = list(range(n)) if joints is None else list(joints)
    if any(not 0 <= j < n for j in idx):
        raise ParameterError(f"joints: expected indices in 0..{n - 1}, got {list(joints or [])}")
    k = 180.0 / np.pi if deg else 1.0
    unit = "deg" if deg else "rad"
    panels = [(f"q ({unit})", run.q * k), (f"qd ({unit}/s)", run.qd * k)]
    if torque:
        panels.append(("tau (N m)", run.tau))
    fig: Any = figure(figsize=(7, 2.2 * len(panels) + 0.6))
    axes = fig.subplots(len(panels), 1, sharex=True)
    for ax, (label, data) in zip(np.atleast_1d(axes), panels):
        for j in idx:
            ax.plot(run.t, data[:, j], label=f"joint {j + 1}")
        ax.set_ylabel(label)
        ax.grid(True, alpha=0.3)
    np.atleast_1d(axes)[0].legend(loc="upper left", bbox_to_anchor=(1.01, 1.0),
                                  fontsize="small")      # beside the curves, not over them
    np.atleast_1d(axes)[-1].set_xlabel("t (s)")
    status = "" if run.ok else f" [{run.status.value}]"
    fig.suptitle((title or f"simulation ({run.method})") + status)
    fig.tight_layout()
    if path:
        fig.savefig(path, bbox_inches="tight")
    return fig


def geared_link(link: Any, theta0: float = 1.0, *, t_end: float = 5.0, dt: float = 1e-3,
                tau_m: Any = 0.0, path: str | None = None) -> Any:
    """Simulate and draw the notes' one-link arm through a gearbox: theta and theta' against
    time, the notes' equation in the title.

    >>> from armkit.dynamics.gearbox import GearedLink
    >>> fig = geared_link(GearedLink(), 0.8, t_end=1.0)
    >>> fig.axes[0].get_ylabel()
    'theta (rad)'
    """
    from armkit.plot import figure

    run = link.simulate(theta0, 0.0, t_end=t_end, dt=dt, tau_m=tau_m)
    fig: Any = figure(figsize=(7, 4.6))
    a1, a2 = fig.subplots(2, 1, sharex=True)
    a1.plot(run.t, run.q[:, 0])
    a1.set_ylabel("theta (rad)")
    a2.plot(run.t, run.qd[:, 0], color="C1")
    a2.set_ylabel("theta' (rad/s)")
    a2.set_xlabel("t (s)")
    for ax in (a1, a2):
        ax.grid(True, alpha=0.3)
    fig.suptitle(f"J theta'' + B theta' + (M g L/2) sin theta = r tau_m   "
                 f"(J = {link.J:.4g}, B = {link.B:.4g}, r = {link.r:g})", fontsize="medium")
    fig.tight_layout()
    if path:
        fig.savefig(path)
    return fig

"""Trajectory figures: joint profiles against time (notes' Figs. 5.7 to 5.11) and the
end-effector path of a two-link arm for joint-space and Cartesian moves (Figs. 5.4 to 5.6).

matplotlib is imported inside the functions (headless-safe through ``armkit.plot.figure``).
"""
from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from armkit.errors import ParameterError


def joint_profiles(traj: Any, *, samples: int = 400, joints: Sequence[int] | None = None,
                   labels: Sequence[str] | None = None, jerk: bool = False,
                   title: str | None = None, path: str | None = None,
                   unit: str | None = None, scale: Any = None) -> Any:
    """Position, velocity and acceleration (and optionally jerk) of each joint against time.

    Parameters
    ----------
    traj : Trajectory
    samples : int
        Points per curve (the knots are always included, so steps in acceleration show).
    joints : sequence of int, optional
        0-based indices of the joints to draw (default all).
    labels : sequence of str, optional
        Legend labels, one per drawn joint.
    jerk : bool
        Add a fourth panel with the jerk.
    title : str, optional
    path : str, optional
        Save the figure there (PNG, SVG, PDF by extension).
    unit : str, optional
        The position unit, written on every axis (``"deg"`` gives "position (deg)",
        "velocity (deg/s)", ...); default: no unit (a unit-agnostic trajectory).
    scale : float or array_like, shape (n,), optional
        Factor applied to every series before drawing, per joint (e.g. rad -> deg).

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> from armkit.trajectory import cubic
    >>> fig = joint_profiles(cubic(30.0, 75.0, 5.0), title="Example 5.1")
    >>> [ax.get_ylabel() for ax in fig.axes]
    ['position', 'velocity', 'acceleration']
    >>> fig = joint_profiles(cubic(30.0, 75.0, 5.0), unit="deg", jerk=True)
    >>> [ax.get_ylabel() for ax in fig.axes]
    ['position (deg)', 'velocity (deg/s)', 'acceleration (deg/s²)', 'jerk (deg/s³)']
    >>> import matplotlib.pyplot as plt; plt.close("all")
    """
    from armkit.plot import figure

    if samples < 2:
        raise ParameterError(f"samples must be >= 2; got {samples}")
    knots = traj.breaks
    t = np.linspace(0.0, traj.duration, samples)
    # each knot twice, just before and just after, so jumps are drawn as jumps
    eps = 1e-9 * max(1.0, traj.duration)
    t = np.unique(np.concatenate([t, knots[1:-1] - eps, knots[1:-1] + eps]).clip(
        0.0, traj.duration))
    q, qd, qdd = traj(t)
    series = [("position", q), ("velocity", qd), ("acceleration", qdd)]
    if jerk:
        series.append(("jerk", traj.jerk(t)))
    if unit:
        powers = ("", "/s", "/s²", "/s³")
        series = [(f"{nm} ({unit}{powers[k]})", y) for k, (nm, y) in enumerate(series)]
    n = int(np.prod(traj.shape)) if traj.shape else 1
    pick = list(range(n)) if joints is None else [int(j) for j in joints]
    for j in pick:
        if not 0 <= j < n:
            raise ParameterError(f"joint index {j} is outside 0..{n - 1}")
    if labels is not None and len(labels) != len(pick):
        raise ParameterError(f"{len(labels)} labels for {len(pick)} joints")
    names = list(labels) if labels is not None else [f"joint {j + 1}" for j in pick]
    fig: Any = figure(figsize=(7.0, 2.2 * len(series)))
    axes = fig.subplots(len(series), 1, sharex=True)
    factor = None if scale is None else np.broadcast_to(np.asarray(scale, dtype=float), (n,))
    for ax, (name, y) in zip(axes, series):
        y2 = y.reshape(t.size, -1) if factor is None else y.reshape(t.size, -1) * factor
        for j, lab in zip(pick, names):
            ax.plot(t, y2[:, j], label=lab)
        if len(knots) <= 42:  # a sampled spline has a knot per sample: no lines then
            for k in knots[1:-1]:
                ax.axvline(k, color="0.85", lw=0.8, zorder=0)
        ax.set_ylabel(name)
        ax.grid(True, alpha=0.3)
    axes[-1].set_xlabel("time (s)")
    if n > 1 or labels is not None:
        axes[0].legend(loc="best", fontsize="small")
    if title:
        fig.suptitle(title)
    fig.tight_layout()
    if path:
        fig.savefig(path, dpi=110)
    return fig


def _arm_points(robot: Any, q: np.ndarray) -> np.ndarray:
    """(N, n + 1, 2) x-y of the base and each link frame for joint rows q (N, n)."""
    return np.stack([robot.link_poses(qi)[:, :2, 3] for qi in q])


def arm_paths(robot: Any, q0: Any, qf: Any, *, vmax: float, steps: int = 5,
              path: str | None = None, deg: bool = False) -> Any:
    """The end-effector path of a planar arm: non-normalised and normalised joint-space
    moves (Figs. 5.4, 5.5) beside a Cartesian straight line from fk(q0) to fk(qf) (Fig. 5.6,
    drawn when the robot's IK can follow it).

    Parameters
    ----------
    robot : Robot
        A planar arm (for example ``armkit.models.get("planar2")``).
    q0, qf : array_like, shape (n,)
        Start and end joints (radians, or degrees with ``deg=True``).
    vmax : float
        Joint speed limit (same angle unit), as in the notes' 10 deg/s.
    steps : int
        Number of equal time steps at which the arm is drawn.
    path : str, optional
        Save the figure there.
    deg : bool
        ``q0``, ``qf`` and ``vmax`` are in degrees.

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> import armkit
    >>> fig = arm_paths(armkit.models.get("planar2"), [20, 30], [40, 80], vmax=10, deg=True)
    >>> [ax.get_title() for ax in fig.axes][:2]
    ['joint space, non-normalized', 'joint space, normalized']
    """
    from armkit.plot import figure
    from armkit.trajectory import trapezoid

    if steps < 1:
        raise ParameterError(f"steps must be >= 1; got {steps}")
    f = np.pi / 180.0 if deg else 1.0
    a = np.asarray(q0, dtype=float) * f
    b = np.asarray(qf, dtype=float) * f
    free = trapezoid(a, b, vmax=vmax * f, sync="none")
    together = trapezoid(a, b, vmax=vmax * f)
    panels = [("joint space, non-normalized", free), ("joint space, normalized", together)]
    line = None
    try:
        from armkit.trajectory.cartesian import cartesian_line

        plan = cartesian_line(robot, robot.fk(a), robot.fk(b), duration=together.duration,
                              dt=together.duration / max(steps * 20, 1), q0=a,
                              profile="linear")
        if plan.ok:
            line = plan.trajectory
    except Exception:  # noqa: BLE001 (no IK for this robot: draw the joint-space panels)
        line = None
    if line is not None:
        panels.append(("Cartesian straight line", line))
    fig: Any = figure(figsize=(4.0 * len(panels), 4.0))
    axes = fig.subplots(1, len(panels))
    for ax, (name, traj) in zip(np.atleast_1d(axes), panels):
        dense = traj(np.linspace(0.0, traj.duration, 300))[0]
        tip = robot.fk(dense)[:, :2, 3]
        ax.plot(tip[:, 0], tip[:, 1], color="C3", lw=1.5, label="tool path")
        marks = traj(np.linspace(0.0, traj.duration, steps + 1))[0]
        for pts in _arm_points(robot, marks):
            ax.plot(pts[:, 0], pts[:, 1], "-o", color="0.4", lw=1.0, ms=2.5)
        ax.plot(tip[[0, -1], 0], tip[[0, -1], 1], "k*", ms=8)
        ax.set_title(name)
        ax.set_aspect("equal")
        ax.grid(True, alpha=0.3)
    fig.tight_layout()
    if path:
        fig.savefig(path, dpi=110)
    return fig

"""Figures of Lecture 6: the work envelope (Fig. 6.1), repeated visits around D and A
(Fig. 6.2) and the grid of addressable points (Fig. 6.5).

Each function returns the matplotlib figure and, with ``path``, also saves it there.
matplotlib is imported only when one of them runs.
"""
from __future__ import annotations

import math
from typing import TYPE_CHECKING, Any

import numpy as np

from armkit.plot import figure

if TYPE_CHECKING:  # pragma: no cover
    from armkit.metrics.analytic import AnalyticEnvelope
    from armkit.metrics.envelope import WorkspaceResult
    from armkit.metrics.servo import AddressableGrid, RepeatabilityResult


def _save(fig: Any, path: object) -> None:
    if path is not None:
        fig.savefig(str(path), dpi=120, bbox_inches="tight")


def _arrow(ax: Any, p0: tuple[float, float], p1: tuple[float, float], text: str,
           color: str) -> None:
    """A double arrow with its label; a vertical arrow's label runs along it (upright text
    beside a neighbouring arrow would be covered by that one's label)."""
    ax.annotate("", xy=p1, xytext=p0, arrowprops=dict(arrowstyle="<->", color=color, lw=1.2))
    upright = p0[0] == p1[0]
    ax.text((p0[0] + p1[0]) / 2, (p0[1] + p1[1]) / 2, text, color=color, fontsize=8,
            ha="center", va="center" if upright else "bottom", rotation=90 if upright else 0,
            backgroundcolor="white")


def plot_envelope(ws: "WorkspaceResult", *, analytic: "AnalyticEnvelope | None" = None,
                  path: object = None, max_points: int = 40_000, mm: bool = False) -> Any:
    """Top view (x, y) and side view (r = distance from the base z axis, z) of a sampled
    envelope, with the horizontal and vertical reach and stroke marked (Fig. 6.1).

    >>> from armkit.models import get
    >>> from armkit.metrics import workspace
    >>> fig = plot_envelope(workspace(get("cylindrical3"), samples=5000))
    >>> [ax.get_title() for ax in fig.axes]
    ['cylindrical3: top view', 'cylindrical3: side view']
    """
    f = 1e3 if mm else 1.0
    unit = "mm" if mm else "m"
    p = ws.points[:max_points] * f
    r = np.hypot(p[:, 0], p[:, 1])
    fig: Any = figure(figsize=(11, 5))
    top, side = fig.add_subplot(1, 2, 1), fig.add_subplot(1, 2, 2)
    top.scatter(p[:, 0], p[:, 1], s=0.5, alpha=0.3, color="tab:blue", rasterized=True)
    t = np.linspace(0, 2 * math.pi, 361)
    for rad, style in ((ws.reach_horizontal, "-"), (ws.r_min, "--")):
        top.plot(rad * f * np.cos(t), rad * f * np.sin(t), style, color="tab:red", lw=0.8)
    top.plot([0], [0], "k+", ms=10)
    top.set_aspect("equal")
    top.set_xlabel(f"x ({unit})")
    top.set_ylabel(f"y ({unit})")
    top.set_title(f"{ws.robot}: top view")
    side.scatter(r, p[:, 2], s=0.5, alpha=0.3, color="tab:blue", rasterized=True)
    side.axvline(0.0, color="k", lw=0.8)
    rh, rl = ws.reach_horizontal * f, ws.r_min * f
    zh, zl = ws.reach_vertical * f, ws.z_min * f
    pad = 0.06 * max(rh, zh - min(zl, 0.0), 1e-9)
    _arrow(side, (0.0, zh + 2 * pad), (rh, zh + 2 * pad), f"horizontal reach {rh:.4g} {unit}",
           "tab:red")
    _arrow(side, (rl, zl - pad), (rh, zl - pad), f"horizontal stroke {rh - rl:.4g} {unit}",
           "tab:green")
    _arrow(side, (rh + 2 * pad, 0.0), (rh + 2 * pad, zh), f"vertical reach {zh:.4g} {unit}",
           "tab:red")
    _arrow(side, (rh + 4.5 * pad, zl), (rh + 4.5 * pad, zh),
           f"vertical stroke {zh - zl:.4g} {unit}", "tab:green")
    if analytic is not None:
        _outline(side, analytic, f)
    side.set_xlim(min(0.0, rl) - pad, rh + 6 * pad)
    side.set_ylim(min(zl, 0.0) - 2 * pad, zh + 3 * pad)
    side.set_aspect("equal")
    side.set_xlabel(f"r, distance from the base z axis ({unit})")
    side.set_ylabel(f"z ({unit})")
    side.set_title(f"{ws.robot}: side view")
    fig.suptitle(f"work envelope, {ws.samples} samples ({ws.point} point); volume "
                 f"{ws.volume_estimate:.4g} m^3 (voxel {ws.voxel * f:.3g} {unit})", fontsize=10)
    _save(fig, path)
    return fig


def _outline(ax: Any, env: "AnalyticEnvelope", f: float) -> None:
    """The closed-form envelope's section in the (r, z) side view (dashed)."""
    P = env.params
    style = {"ls": "--", "color": "k", "lw": 1.0}
    if env.kind == "cylinder shell":
        r = np.array([P["r_lo"], P["r_hi"], P["r_hi"], P["r_lo"], P["r_lo"]]) * f
        z = np.array([P["z_lo"], P["z_lo"], P["z_hi"], P["z_hi"], P["z_lo"]]) * f
        ax.plot(r, z, **style)
    elif env.kind == "sphere shell":
        zc = P["centre_z"]
        for a, b in P["polar"]:
            t = np.linspace(a, b, 181)
            for rho in (P["rho_lo"], P["rho_hi"]):
                ax.plot(rho * np.sin(t) * f, (zc + rho * np.cos(t)) * f, **style)
            for th in (a, b):
                rr = np.array([P["rho_lo"], P["rho_hi"]])
                ax.plot(rr * math.sin(th) * f, (zc + rr * math.cos(th)) * f, **style)


def _plane(points: np.ndarray, first: np.ndarray) -> np.ndarray:
    """Two orthonormal in-plane axes (2, 3): ``first`` (if non-zero) and the principal
    direction of the points orthogonal to it."""
    c = points - points.mean(axis=0)
    _, _, vt = np.linalg.svd(c if len(c) > 1 else np.eye(3), full_matrices=True)
    if not np.linalg.norm(first) > 0:
        return vt[:2]
    e1 = first / np.linalg.norm(first)
    for v in vt:
        e2 = v - (v @ e1) * e1
        if np.linalg.norm(e2) > 1e-6:
            return np.stack([e1, e2 / np.linalg.norm(e2)])
    return vt[:2]  # pragma: no cover


def plot_repeatability(res: "RepeatabilityResult", *, path: object = None,
                       mm: bool = True) -> Any:
    """The attained points R around the achievable point A and the desired point D, with the
    repeatability sphere +-r_p and the ISO RP circle about their mean (Fig. 6.2). The view is
    the plane through A that holds the direction D -> A and the main spread of the points.

    >>> from armkit.models import get
    >>> from armkit.metrics import repeatability
    >>> r = get("cylindrical3")
    >>> fig = plot_repeatability(repeatability(r, [0.3, 0.4, 0.5], bits=8, sigma=1e-3,
    ...                                        trials=200))
    >>> fig.axes[0].get_title()
    'cylindrical3: repeatability (200 visits)'
    """
    f = 1e3 if mm else 1.0
    unit = "mm" if mm else "m"
    E = _plane(res.points, res.A - res.D)
    xy = (res.points - res.A) @ E.T * f
    d = (res.D - res.A) @ E.T * f
    m = (res.mean - res.A) @ E.T * f
    fig: Any = figure(figsize=(8.5, 6))
    ax = fig.add_subplot(1, 1, 1)
    ax.scatter(xy[:, 0], xy[:, 1], s=4, alpha=0.5, color="tab:blue", label="attained R")
    ax.plot([0], [0], "x", color="tab:green", ms=10, mew=2, label="achievable A")
    ax.plot([d[0]], [d[1]], "*", color="tab:red", ms=12, label="desired D")
    ax.plot([m[0]], [m[1]], "o", color="k", ms=4, label="mean of R")
    t = np.linspace(0, 2 * math.pi, 361)
    for rad, style, lab in ((res.repeatability, "-", f"r_p = {res.repeatability * f:.3g}"),
                            (res.RP, "--", f"ISO RP = {res.RP * f:.3g}")):
        ax.plot(m[0] + rad * f * np.cos(t), m[1] + rad * f * np.sin(t), style, color="0.4",
                lw=0.9, label=f"{lab} {unit}")
    ax.set_aspect("equal")
    ax.set_xlabel(f"along D -> A ({unit})")
    ax.set_ylabel(f"across ({unit})")
    ax.set_title(f"{res.robot}: repeatability ({res.trials} visits)")
    ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.02, 1.0))  # clear of D, A
    ax.text(0.02, 0.02, f"accuracy {res.accuracy * f:.3g} {unit}", transform=ax.transAxes,
            fontsize=8)
    _save(fig, path)
    return fig


def plot_addressable_grid(grid: "AddressableGrid", *, target: object = None,
                          path: object = None, mm: bool = False) -> Any:
    """The addressable points of two joints (Fig. 6.5), drawn on the two world axes along
    which they spread most; with ``target`` (a point, m) also the nearest addressable point
    and the distance to it.

    >>> from armkit.models import get
    >>> from armkit.metrics import addressable_grid
    >>> fig = plot_addressable_grid(addressable_grid(get("planar2"), 4), target=[1.0, 0.5, 0])
    >>> fig.axes[0].get_xlabel()
    'x (m)'
    """
    f = 1e3 if mm else 1.0
    unit = "mm" if mm else "m"
    P = grid.points
    ax_i = sorted(np.argsort(np.ptp(P, axis=0))[-2:].tolist())  # the two widest world axes
    names = "xyz"
    xy = P[:, ax_i] * f
    fig: Any = figure(figsize=(6.5, 6))
    ax = fig.add_subplot(1, 1, 1)
    ax.scatter(xy[:, 0], xy[:, 1], s=6, color="tab:blue", label="addressable points")
    if target is not None:
        tp = np.asarray(target, dtype=np.float64).reshape(3)
        k = int(np.argmin(np.linalg.norm(P - tp, axis=1)))
        t2 = tp[ax_i] * f
        ax.plot([t2[0]], [t2[1]], "*", color="tab:red", ms=12, label="target D")
        ax.plot([xy[k, 0]], [xy[k, 1]], "x", color="tab:green", ms=10, mew=2,
                label=f"nearest A ({np.linalg.norm(P[k] - tp) * f:.3g} {unit})")
    ax.set_aspect("equal")
    ax.set_xlabel(f"{names[ax_i[0]]} ({unit})")
    ax.set_ylabel(f"{names[ax_i[1]]} ({unit})")
    ax.set_title(f"{grid.robot}: addressable points of joints {grid.joints[0]} and "
                 f"{grid.joints[1]}")
    ax.legend(fontsize=8, loc="best")
    _save(fig, path)
    return fig


__all__ = ["plot_envelope", "plot_repeatability", "plot_addressable_grid"]

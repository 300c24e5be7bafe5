"""Figures of the cell studies: reachability slices, inverse base maps, placement scores.

Each function returns the matplotlib figure and, with ``path``, also saves it there.
matplotlib is imported only when one of them runs.
"""
from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

import numpy as np

from armkit.plot import figure

if TYPE_CHECKING:  # pragma: no cover
    from armkit.studies.placement import PlacementResult
    from armkit.studies.reach import BaseMap, ReachabilityMap


def _save(fig: Any, path: object) -> None:
    if path is not None:
        fig.savefig(str(path), dpi=120, bbox_inches="tight")


def _edges(c: np.ndarray, h: float) -> np.ndarray:
    return np.concatenate([c - h / 2, c[-1:] + h / 2]) if c.size else np.array([0.0, h])


def plot_reachability(m: ReachabilityMap, *, slices: Sequence[tuple[str, float]] = (
        ("z", 0.0), ("y", 0.0)), path: object = None, manipulability: bool = False) -> Any:
    """Slices of a reachability map: the share of orientations reached (or the mean
    manipulability) in the voxel layers nearest each (axis, value) (m, base frame).

    >>> from armkit.models import get
    >>> from armkit.studies import reachability
    >>> m = reachability(get("cylindrical3"), voxel=0.2, bounds=((-1, 1), (-1, 1), (0, 2)))
    >>> fig = plot_reachability(m, slices=[("z", 1.0), ("y", 0.0)])
    >>> [ax.get_title() for ax in fig.axes if ax.get_title()]
    ['cylindrical3: z = 1 m', 'cylindrical3: y = 0 m']
    >>> import matplotlib.pyplot as plt; plt.close(fig)
    """
    fig: Any = figure(figsize=(5.5 * len(slices), 4.8), layout="constrained")  # room for the colour bars
    what = "mean manipulability" if manipulability else "share of orientations reached"
    for k, (axis, value) in enumerate(slices):
        ax = fig.add_subplot(1, len(slices), k + 1)
        u, v, f, w = m.slice(axis, value)
        names = [a for a in "xyz" if a != axis]
        layer = "xyz".find(axis)
        at = m.axes()[layer][int(np.argmin(np.abs(m.axes()[layer] - value)))]
        data = w if manipulability else f
        im = ax.pcolormesh(_edges(u, m.voxel), _edges(v, m.voxel), data.T,
                           vmin=0.0, vmax=None if manipulability else 1.0, cmap="viridis",
                           shading="flat")
        ax.set_aspect("equal")
        ax.set_xlabel(f"{names[0]} (m)")
        ax.set_ylabel(f"{names[1]} (m)")
        ax.set_title(f"{m.robot}: {axis} = {at:g} m")
        fig.colorbar(im, ax=ax, label=what, shrink=0.8)
    _save(fig, path)
    return fig


def plot_base_map(b: BaseMap, *, path: object = None) -> Any:
    """The base positions (world x, y) that reach the task pose, shaded by manipulability,
    with the target marked.

    >>> from armkit.models import get
    >>> from armkit.spatial import transl
    >>> from armkit.studies import base_map
    >>> fig = plot_base_map(base_map(get("planar2"), transl([1.0, 0, 0]),
    ...                              region=((-2, 3), (-2, 2)), step=0.5))
    >>> fig.axes[0].get_title()
    'planar2: bases that reach the target'
    >>> import matplotlib.pyplot as plt; plt.close(fig)
    """
    fig: Any = figure(figsize=(6, 5))
    ax = fig.add_subplot(1, 1, 1)
    h = float(b.x[1] - b.x[0]) if b.x.size > 1 else 1.0
    k = float(b.y[1] - b.y[0]) if b.y.size > 1 else 1.0
    data = np.where(b.reached, b.manipulability, np.nan)
    im = ax.pcolormesh(_edges(b.x, h), _edges(b.y, k), data.T, cmap="viridis", shading="flat")
    ax.plot([b.target[0, 3]], [b.target[1, 3]], "r*", ms=12, label="target")
    ax.set_aspect("equal")
    ax.set_xlabel("base x (m)")
    ax.set_ylabel("base y (m)")
    ax.set_title(f"{b.robot}: bases that reach the target")
    ax.legend(loc="upper right")
    fig.colorbar(im, ax=ax, label="manipulability", shrink=0.8)
    _save(fig, path)
    return fig


def plot_placement(p: PlacementResult, *, path: object = None) -> Any:
    """The placement score over the grid (best yaw per position), infeasible positions
    blank, the targets and the best candidates marked.

    >>> import numpy as np
    >>> from armkit.models import get
    >>> from armkit.spatial import transl
    >>> from armkit.studies import placement
    >>> T = np.array([transl([1.0, 0.5, 0]), transl([1.0, -0.5, 0])])
    >>> fig = plot_placement(placement(get("planar2"), T, None, region=((0, 1), (-1, 1)),
    ...                                step=0.5))
    >>> fig.axes[0].get_title()
    'planar2: placement score'
    >>> import matplotlib.pyplot as plt; plt.close(fig)
    """
    fig: Any = figure(figsize=(6, 5))
    ax = fig.add_subplot(1, 1, 1)
    xs, ys = np.unique(p.x), np.unique(p.y)
    grid = np.full((xs.size, ys.size), -np.inf)
    i, j = np.searchsorted(xs, p.x), np.searchsorted(ys, p.y)
    np.maximum.at(grid, (i, j), p.score)
    grid[~np.isfinite(grid)] = np.nan
    h = float(xs[1] - xs[0]) if xs.size > 1 else 1.0
    k = float(ys[1] - ys[0]) if ys.size > 1 else 1.0
    im = ax.pcolormesh(_edges(xs, h), _edges(ys, k), grid.T, cmap="viridis", shading="flat")
    ax.plot(p.targets[:, 0, 3], p.targets[:, 1, 3], "rx", label="targets")
    for r, c in enumerate(p.best):
        ax.plot([c.x], [c.y], "o", mfc="none", mec="white" if r else "red", ms=10,
                label="best" if r == 0 else None)
    ax.set_aspect("equal")
    ax.set_xlabel("mount x (m)")
    ax.set_ylabel("mount y (m)")
    ax.set_title(f"{p.robot}: placement score")
    ax.legend(loc="upper right")
    fig.colorbar(im, ax=ax, label="score", shrink=0.8)
    _save(fig, path)
    return fig


__all__ = ["plot_base_map", "plot_placement", "plot_reachability"]

"""The envelope's per-chunk accumulation (private): one pass over the tool points of a chunk
updates the reach/stroke statistics and counts the samples per voxel (``grid``: uint8,
saturating at 255).

``stats`` holds, in the base frame: r_max, r_min, z_max, z_min, x_min, x_max, y_min, y_max.
The call returns the chunk indices (i_r, i_z) where r_max or z_max grew, or -1.

With numba the pass is a compiled loop (cached on disk by the shim); without it the same
update runs as vectorised numpy, as the fk kernels do.
"""
from __future__ import annotations

import numpy as np

from armkit._accel import ENABLED, njit


@njit
def _accumulate_loop(T, Rb, tb, origin, h, m, grid, stats):  # type: ignore[no-untyped-def]
    i_r = -1
    i_z = -1
    for k in range(T.shape[0]):
        px = T[k, 0, 3] - tb[0]
        py = T[k, 1, 3] - tb[1]
        pz = T[k, 2, 3] - tb[2]
        x = Rb[0, 0] * px + Rb[1, 0] * py + Rb[2, 0] * pz
        y = Rb[0, 1] * px + Rb[1, 1] * py + Rb[2, 1] * pz
        z = Rb[0, 2] * px + Rb[1, 2] * py + Rb[2, 2] * pz
        r = np.sqrt(x * x + y * y)
        if r > stats[0]:
            stats[0] = r
            i_r = k
        if r < stats[1]:
            stats[1] = r
        if z > stats[2]:
            stats[2] = z
            i_z = k
        if z < stats[3]:
            stats[3] = z
        if x < stats[4]:
            stats[4] = x
        if x > stats[5]:
            stats[5] = x
        if y < stats[6]:
            stats[6] = y
        if y > stats[7]:
            stats[7] = y
        ix = min(max(int((x - origin) / h), 0), m - 1)
        iy = min(max(int((y - origin) / h), 0), m - 1)
        iz = min(max(int((z - origin) / h), 0), m - 1)
        j = (ix * m + iy) * m + iz
        if grid[j] < 255:
            grid[j] += 1
    return i_r, i_z


def _accumulate_numpy(T: np.ndarray, Rb: np.ndarray, tb: np.ndarray, origin: float, h: float,
                      m: int, grid: np.ndarray, stats: np.ndarray) -> tuple[int, int]:
    pb = (T[:, :3, 3] - tb) @ Rb
    r = np.hypot(pb[:, 0], pb[:, 1])
    i, j = int(np.argmax(r)), int(np.argmax(pb[:, 2]))
    i_r = i if r[i] > stats[0] else -1
    i_z = j if pb[j, 2] > stats[2] else -1
    stats[0] = max(stats[0], r[i])
    stats[1] = min(stats[1], r.min())
    stats[2] = max(stats[2], pb[j, 2])
    stats[3] = min(stats[3], pb[:, 2].min())
    stats[4] = min(stats[4], pb[:, 0].min())
    stats[5] = max(stats[5], pb[:, 0].max())
    stats[6] = min(stats[6], pb[:, 1].min())
    stats[7] = max(stats[7], pb[:, 1].max())
    idx = np.clip(((pb - origin) / h).astype(np.int64), 0, m - 1)
    flat = (idx[:, 0] * m + idx[:, 1]) * m + idx[:, 2]
    u, k = np.unique(flat, return_counts=True)
    grid[u] = np.minimum(grid[u].astype(np.int64) + k, 255).astype(np.uint8)
    return i_r, i_z


def new_stats() -> np.ndarray:
    """The starting statistics (every extreme not yet seen)."""
    return np.array([-np.inf, np.inf, -np.inf, np.inf, np.inf, -np.inf, np.inf, -np.inf])


def accumulate(T: np.ndarray, Rb: np.ndarray, tb: np.ndarray, origin: float, h: float,
               m: int, grid: np.ndarray, stats: np.ndarray) -> tuple[int, int]:
    """Update ``stats`` and ``grid`` with the tool points of T (N, 4, 4); see the module."""
    if ENABLED:
        i_r, i_z = _accumulate_loop(T, np.ascontiguousarray(Rb), np.ascontiguousarray(tb),
                                    float(origin), float(h), int(m), grid, stats)
        return int(i_r), int(i_z)
    return _accumulate_numpy(T, Rb, tb, origin, h, m, grid, stats)

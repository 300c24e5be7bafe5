"""The envelope's per-chunk pass (private): one pass over the tool points of a chunk gives
the reach/stroke statistics and the voxel of each point (:func:`chunk_voxels`); the reduce
adds the counts to the grid (uint8, saturating at 255: :func:`add_counts`).

``stats`` holds, in the base frame: r_max, r_min, z_max, z_min, x_min, x_max, y_min, y_max;
(i_r, i_z) are the chunk indices of r_max and z_max.

With numba the pass is a compiled loop (cached on disk by the shim); without it the same
pass runs as vectorised numpy, as the fk kernels do. The boundary fits
(:func:`fit_boundary`) follow.
"""
from __future__ import annotations

import numpy as np

from armkit._accel import ENABLED, njit, run_rows


@njit
def _chunk_loop(T, Rb, tb, origin, h, m, flat, stats):  # type: ignore[no-untyped-def]
    """Fresh ``stats`` (:func:`new_stats`) updated with the tool points of T (N, 4, 4),
    the voxel index of each point in ``flat`` (N,); returns (i_r, i_z)."""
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
        flat[k] = (ix * m + iy) * m + iz
    return i_r, i_z


def chunk_voxels(T: np.ndarray, Rb: np.ndarray, tb: np.ndarray, origin: float, h: float,
                 m: int) -> tuple[np.ndarray, int, int, np.ndarray, np.ndarray]:
    """One chunk on its own: (stats, i_r, i_z, voxels, counts) with fresh ``stats`` and the
    sorted voxel indices the points of T fall in and their counts (capped at 255: the grid
    saturates there anyway; :func:`add_counts` adds them to the grid)."""
    stats = new_stats()
    if ENABLED:
        flat = np.empty(T.shape[0], dtype=np.int64)
        i_r, i_z = _chunk_loop(T, np.ascontiguousarray(Rb), np.ascontiguousarray(tb),
                               float(origin), float(h), int(m), flat, stats)
        u, k = np.unique(flat, return_counts=True)
        return stats, int(i_r), int(i_z), _compact(u, m), np.minimum(k, 255).astype(np.uint8)
    pb = (T[:, :3, 3] - tb) @ Rb
    r = np.hypot(pb[:, 0], pb[:, 1])
    i, j = int(np.argmax(r)), int(np.argmax(pb[:, 2]))
    stats[:] = [r[i], r.min(), pb[j, 2], pb[:, 2].min(), pb[:, 0].min(), pb[:, 0].max(),
                pb[:, 1].min(), pb[:, 1].max()]
    idx = np.clip(((pb - origin) / h).astype(np.int64), 0, m - 1)
    flat = (idx[:, 0] * m + idx[:, 1]) * m + idx[:, 2]
    u, k = np.unique(flat, return_counts=True)
    return stats, i, j, _compact(u, m), np.minimum(k, 255).astype(np.uint8)


def _compact(u: np.ndarray, m: int) -> np.ndarray:
    """Voxel indices in 4 bytes when the grid allows (what travels from a worker)."""
    return u.astype(np.int32) if m ** 3 < 2 ** 31 else u


def add_counts(grid: np.ndarray, voxels: np.ndarray, counts: np.ndarray) -> None:
    """``grid[voxels] += counts``, saturating at 255 (grid uint8, voxels unique)."""
    grid[voxels] = np.minimum(grid[voxels].astype(np.int64) + counts, 255).astype(np.uint8)


def new_stats() -> np.ndarray:
    """The starting statistics (every extreme not yet seen)."""
    return np.array([-np.inf, np.inf, -np.inf, np.inf, np.inf, -np.inf, np.inf, -np.inf])


@njit
def _chol_solve7(H, g, x):  # type: ignore[no-untyped-def]
    """Solve H x = g for a small symmetric positive definite H (overwritten); False if not."""
    p = H.shape[0]
    for j in range(p):
        s = H[j, j]
        for k in range(j):
            s -= H[j, k] * H[j, k]
        if not s > 0.0:
            return False
        d = np.sqrt(s)
        H[j, j] = d
        for i in range(j + 1, p):
            s = H[i, j]
            for k in range(j):
                s -= H[i, k] * H[j, k]
            H[i, j] = s / d
    for i in range(p):
        s = g[i]
        for k in range(i):
            s -= H[i, k] * x[k]
        x[i] = s / H[i, i]
    for i in range(p - 1, -1, -1):
        s = x[i]
        for k in range(i + 1, p):
            s -= H[k, i] * x[k]
        x[i] = s / H[i, i]
    return True


@njit(nogil=True)
def _fit_rows(Cp, Rp, bflat, offs_flat, D, prior, iterations, min_n, sat, ref_mean,
              frac, var_count, sd_fit, b0, b1):  # type: ignore[no-untyped-def]
    """Boundary voxels b0..b1-1 (a chunk of :func:`armkit._accel.run_rows`)."""
    _fit_part(Cp, Rp, bflat, offs_flat, D, prior, iterations, min_n, sat, ref_mean,
              frac, var_count, sd_fit, b0, b1, offs_flat.shape[0], D.shape[1])


#: below 2 x PARALLEL_MIN boundary voxels the fits run on one thread; CHUNK per chunk
PARALLEL_MIN = 256
CHUNK = 64


@njit
def _fit_part(Cp, Rp, bflat, offs_flat, D, prior, iterations, min_n, sat, ref_mean,
              frac, var_count, sd_fit, b0, b1, K, p):  # type: ignore[no-untyped-def]
    cs = np.empty(K)
    rows = np.empty(K, dtype=np.int64)
    beta = np.empty(p)
    H = np.empty((p, p))
    g = np.empty(p)
    x = np.empty(p)
    for b in range(b0, b1):
        j0 = bflat[b]
        cb = float(Cp[j0])
        n = 0
        cw = 0.0
        for k in range(K):
            j = j0 + offs_flat[k]
            if Rp[j]:
                cs[n] = float(Cp[j])
                rows[n] = k
                cw += cs[n]
                n += 1
        f = 1.0
        v = 0.0
        s = 0.0
        if n >= min_n and cw > 0.0:
            for i in range(p):
                beta[i] = 0.0
            beta[0] = np.log(cw / n)
            ok = True
            for it in range(iterations + 1):
                for i in range(p):
                    g[i] = -prior[i] * beta[i]
                    for j in range(p):
                        H[i, j] = 0.0
                    H[i, i] = prior[i]
                for m in range(n):
                    k = rows[m]
                    e = 0.0
                    for i in range(p):
                        e += beta[i] * D[k, i]
                    mu = np.exp(min(e, 700.0))
                    r = cs[m] - mu
                    for i in range(p):
                        di = D[k, i]
                        g[i] += r * di
                        for j in range(i + 1):
                            H[i, j] += mu * di * D[k, j]
                for i in range(p):
                    for j in range(i):
                        H[j, i] = H[i, j]
                if it == iterations:
                    for i in range(p):
                        g[i] = 0.0
                    g[0] = 1.0
                if not _chol_solve7(H, g, x):
                    ok = False
                    break
                if it == iterations:
                    break
                for i in range(p):
                    beta[i] += x[i]
            if ok:
                lam = np.exp(beta[0])
                f = cb / lam
                v = cb / (lam * lam)
                s = f * np.sqrt(max(x[0], 0.0))      # x = H^-1 e0: var of log lambda
            else:
                n = 0
        if not (n >= min_n and cw > 0.0):
            if cw > 0.0:
                lam = cw / n
                f = cb / lam
                v = cb / (lam * lam)
            elif ref_mean > 0.0:
                f = cb / ref_mean
                v = cb / (ref_mean * ref_mean)
        if cb >= sat:
            f = 1.0
        frac[b] = f
        var_count[b] = v
        sd_fit[b] = s


def fit_boundary(Cp: np.ndarray, Rp: np.ndarray, bflat: np.ndarray, offs_flat: np.ndarray,
                 D: np.ndarray, prior: np.ndarray, iterations: int, min_n: int, sat: int,
                 ref_mean: float) -> tuple[np.ndarray, np.ndarray, np.ndarray] | None:
    """The compiled boundary fits of :mod:`armkit.metrics.voxels` (fraction inside, Poisson
    variance, sd of the fitted level per boundary voxel), or None without numba."""
    if not ENABLED:
        return None
    N = bflat.shape[0]
    frac, var_count, sd_fit = np.ones(N), np.zeros(N), np.zeros(N)
    run_rows(_fit_rows, N, (Cp, Rp, bflat, offs_flat, D, prior, int(iterations), int(min_n),
                            float(sat), float(ref_mean), frac, var_count, sd_fit),
             min_rows=PARALLEL_MIN, chunk=CHUNK)
    return frac, var_count, sd_fit

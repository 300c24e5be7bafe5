"""The envelope volume from voxel sample counts, corrected for the boundary layer.

Counting occupied voxels over-estimates a volume by the voxels the surface cuts: each is
counted whole though only part of it lies inside (+13 % for the cylindrical arm's shell at
400,000 samples). Here every voxel whose 26 neighbours are all occupied counts whole, and
every other occupied voxel (the boundary layer) counts the fraction ``c / lambda`` of
itself: its sample count over the count expected of a full voxel there. ``lambda`` comes
from the full voxels around it (within ``window`` voxels): the sampling density of a robot
is smooth but far from uniform (uniform joint samples crowd near a revolute axis, as
1 / r for a cylindrical arm and 1 / (rho^2 sin(phi)) for a spherical one), so log lambda is
fitted as a quadratic in the offset (no cross terms) by Poisson maximum likelihood (Newton's
method) and evaluated at the boundary voxel. The estimate is unbiased where the density is
smooth at the scale of the window; ``volume_stderr`` is its statistical uncertainty (the
Poisson noise of the boundary counts and of the fits). Voxels whose count saturated
(:data:`SATURATED`) count whole.

Measured on the three basic arms (analytic volumes in :mod:`armkit.metrics.analytic`) at the
default voxel (about 20 samples per voxel), seeds 0 and 1: box (cartesian3) +0.15 to
+0.17 %, cylinder shell (cylindrical3) +0.4 to +0.7 %, sphere shell (spherical3) -0.1 to
+0.02 % at 400,000 samples (occupied voxels: +16 %, +12 %, +6 %); within 0.7 % at 100,000
and 0.12 % at 2 M.

>>> import numpy as np
>>> rng = np.random.default_rng(0)
>>> p = rng.uniform(0.013, 0.987, (200_000, 3))          # a cube of volume 0.9486
>>> c = np.zeros((12, 12, 12), dtype=np.uint8)
>>> np.add.at(c, tuple(np.floor(p / 0.1).astype(int).T + 1), 1)
>>> v, se = volume_from_counts(c, 0.1)
>>> bool(abs(v / 0.974 ** 3 - 1) < 0.01), int((c > 0).sum()) * 0.001     # occupied: 1.0
(True, 1.0)
"""
from __future__ import annotations

import math

import numpy as np

from armkit.errors import ParameterError

#: the largest count a voxel holds (counts are one byte each)
SATURATED = 255
#: boundary voxels fitted per block (bounds the memory: about 8 kB each)
BLOCK = 8192
#: boundary voxels over which the errors of the density fits count as fully correlated
CORRELATED = 9
#: precisions of a weak Gaussian prior on the fit's coefficients (level, 3 slopes, 3
#: curvatures of log lambda per voxel): it keeps a fit whose full voxels do not determine
#: every coefficient (all on one side, in two layers) well posed, and barely moves the rest
PRIOR = np.array([0.0, 1.0, 1.0, 1.0, 100.0, 100.0, 100.0])
#: fits need at least this many full voxels in the window per parameter
MIN_PER_PARAM = 3


def _neighbours_occupied(occ: np.ndarray) -> np.ndarray:
    """Voxels that are occupied and whose 26 neighbours are occupied too."""
    P = np.pad(occ, 1)
    a, b, c = occ.shape
    inner = occ.copy()
    for dx in (0, 1, 2):
        for dy in (0, 1, 2):
            for dz in (0, 1, 2):
                inner &= P[dx:dx + a, dy:dy + b, dz:dz + c]
    return inner


def volume_from_counts(counts: np.ndarray, h: float, *, window: int = 2,
                       iterations: int = 3) -> tuple[float, float]:
    """(volume, stderr) in m^3 from a grid of per-voxel sample counts (see the module).

    Parameters
    ----------
    counts : ndarray, shape (a, b, c), unsigned integers
        Samples per voxel (saturating at :data:`SATURATED`).
    h : float
        The voxel edge (m).
    window : int
        Full voxels within this many voxels (a cube of 2 window + 1) fit the density.
    iterations : int
        Newton iterations of the Poisson fit.
    """
    if not (math.isfinite(h) and h > 0) or window < 1 or iterations < 0:
        raise ParameterError(f"volume_from_counts: expected h > 0, window >= 1 and "
                             f"iterations >= 0, got {h}, {window}, {iterations}")
    occ = counts > 0
    if not occ.any():
        return 0.0, 0.0
    # crop to the occupied box (and a margin for the windows)
    nz = np.nonzero(occ.any(axis=(1, 2)))[0], np.nonzero(occ.any(axis=(0, 2)))[0], \
        np.nonzero(occ.any(axis=(0, 1)))[0]
    sl = tuple(slice(int(i[0]), int(i[-1]) + 1) for i in nz)
    C = counts[sl]
    occ = occ[sl]
    inner = _neighbours_occupied(occ)
    ref = inner & (C < SATURATED)
    W = window
    Cp = np.pad(C, W).ravel()          # one byte per voxel; blocks are converted below
    Rp = np.pad(ref, W).ravel()
    st = np.array([(C.shape[1] + 2 * W) * (C.shape[2] + 2 * W), C.shape[2] + 2 * W, 1])
    r = np.arange(-W, W + 1)
    offs = np.stack(np.meshgrid(r, r, r, indexing="ij"), axis=-1).reshape(-1, 3)
    offs = offs[np.any(offs != 0, axis=1)]
    D = np.concatenate([np.ones((offs.shape[0], 1)), offs, offs ** 2], axis=1)  # (K, 7)
    npar = D.shape[1]
    offs_flat = offs @ st
    DD = (D[:, :, None] * D[:, None, :]).reshape(D.shape[0], -1)  # (K, npar^2)
    bnd = np.argwhere(occ & ~inner)
    c_all = C[occ & ~inner].astype(np.float64)
    ref_mean = float(C[ref].mean()) if ref.any() else math.nan
    from armkit.metrics._kernels import fit_boundary

    fit = fit_boundary(Cp, Rp, (bnd + W) @ st, offs_flat, D, PRIOR, iterations,
                       MIN_PER_PARAM * npar, SATURATED, ref_mean if math.isfinite(ref_mean)
                       else 0.0)
    if fit is not None:
        frac, var_count, sd_fit = fit
        bnd = bnd[:0]                   # done: skip the numpy blocks below
    else:
        frac = np.ones(bnd.shape[0])
        var_count = np.zeros(bnd.shape[0])  # Poisson noise of each boundary count
        sd_fit = np.zeros(bnd.shape[0])     # error of each fitted level (shared by neighbours)
    for b0 in range(0, bnd.shape[0], BLOCK):
        bi = bnd[b0:b0 + BLOCK]
        cb = c_all[b0:b0 + BLOCK]
        ix = ((bi + W) @ st)[:, None] + offs_flat[None]
        c = Cp[ix].astype(np.float64)
        w = Rp[ix].astype(np.float64)
        n = w.sum(axis=1)
        cw = (c * w).sum(axis=1)
        good = (n >= MIN_PER_PARAM * npar) & (cw > 0)
        beta = np.zeros((bi.shape[0], npar))
        beta[:, 0] = np.log(np.where(good, cw, 1.0) / np.maximum(n, 1.0))
        cg, wg, bg = c[good], w[good], beta[good]
        Hinv = np.zeros((bg.shape[0], npar, npar))
        for it in range(iterations + 1):
            mu = np.exp(np.minimum(bg @ D.T, 700.0))
            H = ((mu * wg) @ DD).reshape(-1, npar, npar) + np.diag(PRIOR)
            if it == iterations:
                Hinv = np.linalg.inv(H)
                break
            g = ((cg - mu) * wg) @ D - PRIOR * bg
            bg = bg + np.linalg.solve(H, g[..., None])[..., 0]
        lam = np.exp(bg[:, 0])
        f = np.ones(bi.shape[0])
        v = np.zeros(bi.shape[0])
        s = np.zeros(bi.shape[0])
        f[good] = cb[good] / lam
        v[good] = cb[good] / lam ** 2
        s[good] = f[good] * np.sqrt(np.maximum(Hinv[:, 0, 0], 0.0))  # sd of log lambda
        # too few full voxels around: the mean of the window's full voxels, or of all
        fb = ~good & (cw > 0)
        f[fb] = cb[fb] / (cw[fb] / n[fb])
        v[fb] = cb[fb] / (cw[fb] / n[fb]) ** 2
        rest = ~good & ~(cw > 0)
        if math.isfinite(ref_mean) and ref_mean > 0:
            f[rest] = cb[rest] / ref_mean
            v[rest] = cb[rest] / ref_mean ** 2
        f[cb >= SATURATED] = 1.0
        frac[b0:b0 + BLOCK] = f
        var_count[b0:b0 + BLOCK] = v
        sd_fit[b0:b0 + BLOCK] = s
    vox = h ** 3
    volume = (int(np.count_nonzero(inner)) + float(frac.sum())) * vox
    # neighbouring fits share their full voxels: their errors are taken as fully correlated
    # over a patch of the surface one window across, CORRELATED boundary voxels
    stderr = math.sqrt(float(var_count.sum()) + CORRELATED * float((sd_fit ** 2).sum())) * vox
    return volume, stderr


__all__ = ["SATURATED", "volume_from_counts"]

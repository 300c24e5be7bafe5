"""Compiled kernels for the capsule checks (through the ``armkit._accel`` shim; plain Python
when numba is missing). Private: use :mod:`armkit.trajectory.collision`."""
from __future__ import annotations

import math

import numpy as np

from armkit._accel import njit


@njit
def _dist(p1: np.ndarray, q1: np.ndarray, p2: np.ndarray, q2: np.ndarray) -> float:
    """Shortest distance between segments p1-q1 and p2-q2 (each (3,)), Ericson's method."""
    d1x, d1y, d1z = q1[0] - p1[0], q1[1] - p1[1], q1[2] - p1[2]
    d2x, d2y, d2z = q2[0] - p2[0], q2[1] - p2[1], q2[2] - p2[2]
    rx, ry, rz = p1[0] - p2[0], p1[1] - p2[1], p1[2] - p2[2]
    a = d1x * d1x + d1y * d1y + d1z * d1z
    e = d2x * d2x + d2y * d2y + d2z * d2z
    f = d2x * rx + d2y * ry + d2z * rz
    tiny = 1e-18
    if a <= tiny and e <= tiny:
        s = 0.0
        t = 0.0
    elif a <= tiny:
        s = 0.0
        t = min(max(f / e, 0.0), 1.0)
    else:
        c = d1x * rx + d1y * ry + d1z * rz
        if e <= tiny:
            t = 0.0
            s = min(max(-c / a, 0.0), 1.0)
        else:
            b = d1x * d2x + d1y * d2y + d1z * d2z
            denom = a * e - b * b
            s = min(max((b * f - c * e) / denom, 0.0), 1.0) if denom > tiny * a * e else 0.0
            t = (b * s + f) / e
            if t < 0.0:
                t = 0.0
                s = min(max(-c / a, 0.0), 1.0)
            elif t > 1.0:
                t = 1.0
                s = min(max((b - c) / a, 0.0), 1.0)
    gx = rx + s * d1x - t * d2x
    gy = ry + s * d1y - t * d2y
    gz = rz + s * d1z - t * d2z
    return math.sqrt(gx * gx + gy * gy + gz * gz)


@njit
def distances(p1: np.ndarray, q1: np.ndarray, p2: np.ndarray, q2: np.ndarray,
              out: np.ndarray) -> None:
    """out[i] = distance between segments i of (N, 3) arrays."""
    for i in range(out.shape[0]):
        out[i] = _dist(p1[i], q1[i], p2[i], q2[i])


@njit
def first_contact(F: np.ndarray, tp: np.ndarray, radii: np.ndarray, use_floor: bool,
                  floor: float, I: np.ndarray, J: np.ndarray, reach: np.ndarray
                  ) -> tuple[int, int, int, float]:
    """The first sample that hits the floor or overlaps itself, in one pass.

    F: link frames (K, n + 1, 4, 4); capsule c < n runs from frame c's origin to frame
    c + 1's, capsule n (the tool) from frame n's origin to F[k, n] @ tp (tp: the tool
    point, (4,)). radii (n + 1,). Floor: capsules 1..n with a radius, and the tool always,
    whose lowest point (min z of the ends - radius) is below ``floor``. Self: the pairs
    (I[p], J[p]) closer than reach[p]; a pair whose bounding spheres (around the segment
    midpoints) are reach[p] apart or more is skipped without the exact distance.

    Returns (kind, sample, index, value): kind 0 none, 1 floor (index: the capsule,
    value: its lowest point), 2 self (index: the pair, value: the distance).
    """
    K = F.shape[0]
    m = F.shape[1]
    S = np.empty((m, 3))
    E = np.empty((m, 3))
    C = np.empty((m, 3))
    H = np.empty(m)
    for k in range(K):
        for c in range(m):
            for r in range(3):
                S[c, r] = F[k, c, r, 3]
                if c + 1 < m:
                    E[c, r] = F[k, c + 1, r, 3]
                else:
                    E[c, r] = (F[k, c, r, 0] * tp[0] + F[k, c, r, 1] * tp[1]
                               + F[k, c, r, 2] * tp[2] + F[k, c, r, 3] * tp[3])
        if use_floor:
            for c in range(1, m):
                if radii[c] > 0.0 or c == m - 1:
                    low = min(S[c, 2], E[c, 2]) - radii[c]
                    if low < floor:
                        return 1, k, c, low
        if I.shape[0] == 0:
            continue
        for c in range(m):
            hx = 0.0
            for r in range(3):
                C[c, r] = 0.5 * (S[c, r] + E[c, r])
                hx += (E[c, r] - S[c, r]) ** 2
            H[c] = 0.5 * math.sqrt(hx)
        for p in range(I.shape[0]):
            a = I[p]
            b = J[p]
            cc = math.sqrt((C[a, 0] - C[b, 0]) ** 2 + (C[a, 1] - C[b, 1]) ** 2
                           + (C[a, 2] - C[b, 2]) ** 2)
            if cc - H[a] - H[b] >= reach[p] * (1.0 + 1e-12) + 1e-12:
                continue            # the segments are at least cc - H[a] - H[b] apart
            d = _dist(S[a], E[a], S[b], E[b])
            if d < reach[p]:
                return 2, k, p, d
    return 0, -1, -1, 0.0

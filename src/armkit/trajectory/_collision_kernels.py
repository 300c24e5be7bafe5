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
def first_overlap(starts: np.ndarray, ends: np.ndarray, I: np.ndarray, J: np.ndarray,
                  reach: np.ndarray) -> tuple[int, int, float]:
    """First (sample, pair, distance) with distance < reach[pair]; (-1, -1, 0) if none.

    starts, ends: (K, m, 3) capsule end points; I, J, reach: (npairs,).
    """
    for k in range(starts.shape[0]):
        for p in range(I.shape[0]):
            d = _dist(starts[k, I[p]], ends[k, I[p]], starts[k, J[p]], ends[k, J[p]])
            if d < reach[p]:
                return k, p, d
    return -1, -1, 0.0

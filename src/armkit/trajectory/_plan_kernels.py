"""Compiled joint checks of a Cartesian plan (private; see :mod:`.cartesian`).

One pass over the IK samples that does what the numpy steps of the planner do, in the same
arithmetic order: unwrap the revolute angles (each sample nearest the previous), shift
whole turns so that sample 0 is nearest the start joints, then find the first sample
outside the joint limits and, before it, the first joint step too large for the speed
limits. Plain Python (slow, same results) without numba.
"""
from __future__ import annotations

import math

import numpy as np

from armkit._accel import njit

TWO_PI = 2.0 * math.pi


@njit
def joint_checks(q, qs, rev, lo_tol, hi_tol, t, qd_max, finite, max_step, good,
                 out):  # type: ignore[no-untyped-def]
    """q (K, n) raw IK samples (the first ``good`` valid) -> out (K, n) unwrapped.

    Returns (good_limits, j_limit, k_step, j_step): the first sample (< good) with a joint
    outside [lo_tol, hi_tol] and that joint (good and -1 if none), then the first sample
    before that whose step from the previous one (from ``qs`` for sample 0) exceeds its
    allowance qd_max dt (max_step where qd_max is not finite), and the joint with the
    largest step / allowance (-1, -1 if none).
    """
    K, n = q.shape
    for j in range(n):
        out[0, j] = q[0, j]
    if K >= 2:
        for j in range(n):
            if rev[j]:
                acc = 0.0
                for k in range(1, K):
                    d = q[k, j] - q[k - 1, j]
                    d -= TWO_PI * np.round(d / TWO_PI)
                    acc += d
                    out[k, j] = q[0, j] + acc
            else:
                for k in range(1, K):
                    out[k, j] = q[k, j]
    if good > 0:
        for j in range(n):
            if rev[j]:
                turns = np.round((qs[j] - out[0, j]) / TWO_PI)
                if turns != 0.0:
                    for k in range(K):
                        out[k, j] = out[k, j] + TWO_PI * turns
    gl = good
    jl = -1
    for k in range(good):
        for j in range(n):
            if out[k, j] < lo_tol[j] or out[k, j] > hi_tol[j]:
                gl = k
                jl = j
                break
        if jl >= 0:
            break
    ks = -1
    js = -1
    for k in range(gl):
        if k == 0:
            dt = max(t[0], t[1] - t[0] if t.shape[0] > 1 else 1.0)
        else:
            dt = t[k] - t[k - 1]
        worst = -1.0
        over = False
        for j in range(n):
            allow = qd_max[j] * dt if finite[j] else max_step
            prev = qs[j] if k == 0 else out[k - 1, j]
            step = abs(out[k, j] - prev)
            if step > allow * (1 + 1e-9) + 1e-12:
                over = True
            if allow > 0.0:
                r = step / allow
            else:
                r = math.inf if step > 0.0 else 0.0
            if r > worst:
                worst = r
                js = j
        if over:
            ks = k
            break
    if ks < 0:
        js = -1
    return gl, jl, ks, js

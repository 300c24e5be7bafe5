"""Compiled Levenberg-Marquardt IK kernel (private), with joint limits and seeded restarts.

Per iteration: fk and the geometric Jacobian in one pass over the chain (:func:`fk_jac`),
the pose error e = (p_target - p, angle-axis of R_target R^T), and the damped step

    (J^T W J + (lam E + mu) I) dq = J^T W e,   E = e^T W e / 2

(Sugihara's damping, which makes the step Gauss-Newton near the solution and
gradient-like far from it); q is then wrapped (revolute) and clipped into the limits. An
attempt ends when the error is within tolerance (verified again by armkit's fk chain,
:func:`armkit.kinematics.ik._verify.fk3x4`) or after ``max_iter`` iterations; then the next
start is drawn from a xorshift generator seeded with ``seed`` (uniform within the limits),
so the same call always gives the same answer.

``P`` (10, n) is the robot's ``compiled.joint_table`` (a, cos alpha, sin alpha, d, theta,
offset, prismatic flag, lower limit, upper limit, revolute flag), ``BT`` (2, 4, 4) its
``compiled.base_tool`` (base and tool).
"""
from __future__ import annotations

import math

import numpy as np

from armkit._accel import njit
from armkit.kinematics._jac_kernels import fk_jac
from armkit.kinematics.ik._verify import fk3x4, wrap_into


@njit
def pose_err(Tt, T, e):  # type: ignore
    """e (6,) = (p_t - p, angle-axis vector of R_t R^T) in the base frame."""
    for i in range(3):
        e[i] = Tt[i, 3] - T[i, 3]
    # Rr = Rt R^T
    r = np.empty((3, 3))
    for i in range(3):
        for j in range(3):
            r[i, j] = Tt[i, 0] * T[j, 0] + Tt[i, 1] * T[j, 1] + Tt[i, 2] * T[j, 2]
    lx, ly, lz = r[2, 1] - r[1, 2], r[0, 2] - r[2, 0], r[1, 0] - r[0, 1]
    ln = math.sqrt(lx * lx + ly * ly + lz * lz)
    tr = r[0, 0] + r[1, 1] + r[2, 2]
    if ln < 1e-14:
        if tr > 0.0:
            e[3], e[4], e[5] = 0.0, 0.0, 0.0
        else:  # a half turn: axis from the diagonal
            e[3] = math.pi / 2 * (r[0, 0] + 1.0)
            e[4] = math.pi / 2 * (r[1, 1] + 1.0)
            e[5] = math.pi / 2 * (r[2, 2] + 1.0)
    else:
        f = math.atan2(ln, tr - 1.0) / ln
        e[3], e[4], e[5] = f * lx, f * ly, f * lz


@njit
def _xorshift(s):  # type: ignore
    s ^= (s << np.uint64(13)) & np.uint64(0xFFFFFFFFFFFFFFFF)
    s ^= s >> np.uint64(7)
    s ^= (s << np.uint64(17)) & np.uint64(0xFFFFFFFFFFFFFFFF)
    return s


@njit
def _project(q, P):  # type: ignore
    for j in range(q.shape[0]):
        lo, hi = P[7, j], P[8, j]
        x = q[j]
        if P[9, j] > 0.5 and (x < lo or x > hi):
            x = wrap_into(x, x, lo, hi, 0.0)
        q[j] = min(max(x, lo), hi)


@njit
def lm_solve(Tt, q0, P, BT, PF, modified, w, tol_p, tol_r, max_iter, restarts,  # type: ignore
             seed, lam, mu):
    """Solve one target. Returns (q, ok, iterations, attempts, pos_err, rot_err)."""
    n = q0.shape[0]
    q = q0.copy()
    _project(q, P)
    best = q.copy()
    best_E = np.inf
    best_p = np.inf
    best_r = np.inf
    T = np.empty((4, 4))
    J = np.empty((6, n))
    e = np.empty(6)
    ev = np.empty(6)
    A = np.empty((n, n))
    g = np.empty(n)
    Lc = np.empty((n, n))
    y = np.empty(n)
    use_rot = (w[3] + w[4] + w[5]) > 0.0
    s = np.uint64(seed) * np.uint64(2654435761) + np.uint64(0x9E3779B97F4A7C15)
    if s == np.uint64(0):
        s = np.uint64(88172645463325252)
    iters = 0
    Tf = np.empty((3, 4))
    for attempt in range(restarts + 1):
        if attempt > 0:
            for j in range(n):
                s = _xorshift(s)
                u = float(s >> np.uint64(11)) / 9007199254740992.0
                lo, hi = P[7, j], P[8, j]
                if not (math.isfinite(lo) and math.isfinite(hi)):
                    span = math.pi if P[9, j] > 0.5 else 1.0
                    lo = max(lo, -span)
                    hi = min(hi, span)
                q[j] = lo + u * (hi - lo)
        for it in range(max_iter):
            iters += 1
            fk_jac(q, P, BT, modified, T, J)
            pose_err(Tt, T, e)
            ep = 0.0
            er = 0.0
            E = 0.0
            for i in range(3):
                if w[i] > 0.0:
                    ep += e[i] * e[i]
                if w[i + 3] > 0.0:
                    er += e[i + 3] * e[i + 3]
            for i in range(6):
                E += 0.5 * w[i] * e[i] * e[i]
            ep = math.sqrt(ep)
            er = math.sqrt(er) if use_rot else 0.0
            if E < best_E:
                best_E = E
                best[:] = q
                best_p = ep
                best_r = er
            if ep <= tol_p and er <= tol_r:
                # verify with armkit's fk chain (the one fk() uses), on the same components
                fk3x4(q, PF, Tf)
                for i in range(3):
                    for j in range(4):
                        T[i, j] = Tf[i, j]
                pose_err(Tt, T, ev)
                vp = 0.0
                vr = 0.0
                for i in range(3):
                    if w[i] > 0.0:
                        vp += ev[i] * ev[i]
                    if w[i + 3] > 0.0:
                        vr += ev[i + 3] * ev[i + 3]
                vp = math.sqrt(vp)
                vr = math.sqrt(vr)
                if vp <= tol_p and vr <= tol_r:
                    return q, True, iters, attempt + 1, vp, vr
            damp = lam * E + mu
            for r in range(n):
                acc = 0.0
                for i in range(6):
                    acc += J[i, r] * w[i] * e[i]
                g[r] = acc
                for c in range(r + 1):
                    acc = 0.0
                    for i in range(6):
                        acc += J[i, r] * w[i] * J[i, c]
                    A[r, c] = acc
                A[r, r] += damp
            # Cholesky A = L L^T, then L y = g, L^T dq = y
            okc = True
            for r in range(n):
                for c in range(r + 1):
                    acc = A[r, c]
                    for m in range(c):
                        acc -= Lc[r, m] * Lc[c, m]
                    if r == c:
                        if acc <= 0.0:
                            okc = False
                            acc = 1e-300
                        Lc[r, r] = math.sqrt(acc)
                    else:
                        Lc[r, c] = acc / Lc[c, c]
            if not okc:
                break
            for r in range(n):
                acc = g[r]
                for m in range(r):
                    acc -= Lc[r, m] * y[m]
                y[r] = acc / Lc[r, r]
            for r in range(n - 1, -1, -1):
                acc = y[r]
                for m in range(r + 1, n):
                    acc -= Lc[m, r] * g[m]
                g[r] = acc / Lc[r, r]
            for r in range(n):
                q[r] += g[r]
            _project(q, P)
    return best, False, iters, restarts + 1, best_p, best_r


@njit
def lm_many(Tt, q0, P, BT, PF, modified, w, tol_p, tol_r, max_iter, restarts, seed, lam,  # type: ignore
            mu, warm, skip):
    """lm_solve for N targets Tt (N, 4, 4) from q0 (N, n); target k uses seed + k. With
    warm, target k > 0 starts from the solution of target k - 1 when that one was solved
    (a path of nearby targets stays on one branch). A target with ``skip[k]`` (N,) is not
    attempted: q NaN, not ok, no iterations or attempts, errors inf."""
    N, n = q0.shape
    q = np.empty((N, n))
    ok = np.empty(N, dtype=np.bool_)
    it = np.empty(N, dtype=np.int64)
    att = np.empty(N, dtype=np.int64)
    ep = np.empty(N)
    er = np.empty(N)
    for k in range(N):
        if skip[k]:
            q[k] = np.nan
            ok[k] = False
            it[k] = 0
            att[k] = 0
            ep[k] = np.inf
            er[k] = np.inf
            continue
        start = q[k - 1] if (warm and k > 0 and ok[k - 1]) else q0[k]
        qk, ok[k], it[k], att[k], ep[k], er[k] = lm_solve(
            Tt[k], start, P, BT, PF, modified, w, tol_p, tol_r, max_iter, restarts, seed + k,
            lam, mu)
        q[k] = qk
    return q, ok, it, att, ep, er

"""Compiled fixed-step RK4 integration of the forward dynamics (private).

Used by :func:`armkit.dynamics.simulate.simulate` when the torque is None (free motion) or a
constant vector, so the whole run stays inside one compiled loop.
"""
from __future__ import annotations

import numpy as np

from armkit.dynamics._crba_kernel import _fd
from armkit.dynamics._jit import SC
from armkit.dynamics._jit import entry as _entry


@_entry("int64(float64[::1], float64[::1], float64[::1], float64[:, ::1], float64[::1], "
        "float64[:, ::1], float64[:, ::1])")
def rk4_const(q0, qd0, tau, P, t, Q, QD):  # type: ignore[no-untyped-def]
    """Integrate qdd = FD(q, qd, tau) on the grid t; write samples into Q, QD (K, n).

    Returns the number of samples written (K when the run completed; fewer when the state
    stopped being finite or the mass matrix stopped being positive definite)."""
    n = P.shape[0] - 1
    K = t.shape[0]
    g = P[n, :3]
    S = np.empty((n, SC))
    M = np.empty((n, n))
    h = np.empty(n)
    q = np.empty(n)
    v = np.empty(n)
    k1 = np.empty(n)
    k2 = np.empty(n)
    k3 = np.empty(n)
    k4 = np.empty(n)
    for i in range(n):
        Q[0, i] = q0[i]
        QD[0, i] = qd0[i]
    for k in range(K - 1):
        dt = t[k + 1] - t[k]
        x = Q[k]
        xd = QD[k]
        if _fd(x, xd, tau, P, g, k1, S, M, h) != 0:
            return k + 1
        for i in range(n):
            q[i] = x[i] + 0.5 * dt * xd[i]
            v[i] = xd[i] + 0.5 * dt * k1[i]
        if _fd(q, v, tau, P, g, k2, S, M, h) != 0:
            return k + 1
        for i in range(n):
            q[i] = x[i] + 0.5 * dt * (xd[i] + 0.5 * dt * k1[i])
            v[i] = xd[i] + 0.5 * dt * k2[i]
        if _fd(q, v, tau, P, g, k3, S, M, h) != 0:
            return k + 1
        for i in range(n):
            q[i] = x[i] + dt * (xd[i] + 0.5 * dt * k2[i])
            v[i] = xd[i] + dt * k3[i]
        if _fd(q, v, tau, P, g, k4, S, M, h) != 0:
            return k + 1
        fin = 0.0
        for i in range(n):
            # position: q + dt (v1 + 2 v2 + 2 v3 + v4) / 6 with v_j the stage velocities
            Q[k + 1, i] = x[i] + dt * xd[i] + dt * dt / 6.0 * (k1[i] + k2[i] + k3[i])
            QD[k + 1, i] = xd[i] + dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i])
            fin += Q[k + 1, i] * 0.0 + QD[k + 1, i] * 0.0
        if fin != 0.0:
            return k + 1
    return K

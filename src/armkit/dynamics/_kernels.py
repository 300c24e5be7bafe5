"""Compiled dynamics entry points (private): one state and batches.

``P`` is the (n + 1, NCOL) parameter array of :mod:`armkit.dynamics._params` (gravity in its
last row). The maths is in :mod:`armkit.dynamics._rne_kernel` (Newton-Euler) and
:mod:`armkit.dynamics._crba_kernel` (mass matrix, forward dynamics); here are the checked
entry points. Inputs are checked inside (lengths, finiteness): a bad call raises ShapeError
or NonFiniteError with a short message, which the public wrappers replace by a full one.
"""
from __future__ import annotations

import numpy as np

from armkit._accel import prange
from armkit.dynamics._crba_kernel import _crba, _fd
from armkit.dynamics._jit import M2 as _M
from armkit.dynamics._jit import NS, SC
from armkit.dynamics._jit import V as _V
from armkit.dynamics._jit import entry as _entry
from armkit.dynamics._jit import inner as _inner
from armkit.dynamics._rne_kernel import _rne
from armkit.errors import NonFiniteError, ShapeError


# ----------------------------------------------------------------------------- one state
# P is (n + 1, NCOL): the link rows, then gravity (base frame) in row n, columns 0..2.
# Single-state kernels write into an output array the caller allocates: returning a
# freshly allocated array from a compiled function costs more than np.empty in Python.
@_entry(f"void({_V}, {_V}, {_V}, {_M}, {_V})")
def rne_one(q, qd, qdd, P, out):  # type: ignore[no-untyped-def]
    n = P.shape[0] - 1
    if q.shape[0] != n or qd.shape[0] != n or qdd.shape[0] != n or out.shape[0] != n:
        raise ShapeError("q, qd, qdd: wrong length")
    S = np.empty((n, NS))
    if not _rne(q, qd, qdd, P, P[n, :3], True, out, S):
        raise NonFiniteError("q, qd, qdd: not finite")


@_entry(f"void({_V}, {_M}, {_V})")
def grav_one(q, P, out):  # type: ignore[no-untyped-def]
    n = P.shape[0] - 1
    if q.shape[0] != n or out.shape[0] != n:
        raise ShapeError("q: wrong length")
    S = np.empty((n, NS))
    z = np.zeros(n)
    if not _rne(q, z, z, P, P[n, :3], False, out, S):
        raise NonFiniteError("q: not finite")


@_entry(f"void({_V}, {_M}, {_M})")
def mass_one(q, P, M):  # type: ignore[no-untyped-def]
    n = P.shape[0] - 1
    if q.shape[0] != n or M.shape[0] != n or M.shape[1] != n:
        raise ShapeError("q: wrong length")
    S = np.empty((n, SC))
    if not _crba(q, P, M, S):
        raise NonFiniteError("q: not finite")


@_entry(f"void({_V}, {_V}, {_V}, {_M}, {_V})")
def fd_one(q, qd, tau, P, out):  # type: ignore[no-untyped-def]
    n = P.shape[0] - 1
    if q.shape[0] != n or qd.shape[0] != n or tau.shape[0] != n or out.shape[0] != n:
        raise ShapeError("q, qd, tau: wrong length")
    S = np.empty((n, SC))
    M = np.empty((n, n))
    h = np.empty(n)
    st = _fd(q, qd, tau, P, P[n, :3], out, S, M, h)
    if st == 1:
        raise NonFiniteError("q, qd, tau: not finite")
    if st == 2:
        raise ValueError("mass matrix is not positive definite")


@_inner
def _coriolis(q, qd, P, C, S, a, b, tmp, z):  # type: ignore[no-untyped-def]
    """C (n, n) for one state by polarisation of the velocity torques c(v) = Gamma(v, v):
    column j = [c(qd + s e_j) - c(qd - s e_j)] / (4 s) = Gamma(qd, e_j)."""
    n = q.shape[0]
    s = 0.0
    fin = 0.0
    for i in range(n):
        s += qd[i] * qd[i]
        z[i] = 0.0
    s = np.sqrt(s)
    if not s > 0.0:
        s = 1.0
    ok = True
    for j in range(n):
        for i in range(n):
            tmp[i] = qd[i]
        tmp[j] += s
        ok &= _rne(q, tmp, z, P, z, False, a, S)
        tmp[j] -= 2.0 * s
        ok &= _rne(q, tmp, z, P, z, False, b, S)
        for i in range(n):
            C[i, j] = (a[i] - b[i]) / (4.0 * s)
    for i in range(n):
        fin += qd[i] * 0.0
    return ok and fin == 0.0


@_entry(f"void({_V}, {_V}, {_M}, {_M})")
def cor_one(q, qd, P, C):  # type: ignore[no-untyped-def]
    n = P.shape[0] - 1
    if q.shape[0] != n or qd.shape[0] != n or C.shape[0] != n or C.shape[1] != n:
        raise ShapeError("q, qd: wrong length")
    S = np.empty((n, NS))
    if not _coriolis(q, qd, P, C, S, np.empty(n), np.empty(n), np.empty(n), np.empty(n)):
        raise NonFiniteError("q, qd: not finite")


# ----------------------------------------------------------------------------- batches
# prange over chunks of rows, one scratch array per chunk
@_inner
def _chunks(N):  # type: ignore[no-untyped-def]
    c = (N + 63) // 64
    return c


@_entry(f"{_M}({_M}, {_M}, {_M}, {_M})", parallel=True)
def rne_many(q, qd, qdd, P):  # type: ignore[no-untyped-def]
    n = P.shape[0] - 1
    N = q.shape[0]
    if (q.shape[1] != n or qd.shape[1] != n or qdd.shape[1] != n or qd.shape[0] != N
            or qdd.shape[0] != N):
        raise ShapeError("q, qd, qdd: wrong shape")
    out = np.empty((N, n))
    C = _chunks(N)
    good = np.empty(C, dtype=np.bool_)
    g = P[n, :3]
    for c in prange(C):
        S = np.empty((n, NS))
        ok = True
        for k in range(c * 64, min(N, c * 64 + 64)):
            ok &= _rne(q[k], qd[k], qdd[k], P, g, True, out[k], S)
        good[c] = ok
    if not good.all():
        raise NonFiniteError("q, qd, qdd: not finite")
    return out


@_entry(f"{_M}({_M}, {_M})", parallel=True)
def grav_many(q, P):  # type: ignore[no-untyped-def]
    n = P.shape[0] - 1
    N = q.shape[0]
    if q.shape[1] != n:
        raise ShapeError("q: wrong shape")
    out = np.empty((N, n))
    C = _chunks(N)
    good = np.empty(C, dtype=np.bool_)
    z = np.zeros(n)
    g = P[n, :3]
    for c in prange(C):
        S = np.empty((n, NS))
        ok = True
        for k in range(c * 64, min(N, c * 64 + 64)):
            ok &= _rne(q[k], z, z, P, g, False, out[k], S)
        good[c] = ok
    if not good.all():
        raise NonFiniteError("q: not finite")
    return out


@_entry(f"float64[:, :, ::1]({_M}, {_M})", parallel=True)
def mass_many(q, P):  # type: ignore[no-untyped-def]
    n = P.shape[0] - 1
    N = q.shape[0]
    if q.shape[1] != n:
        raise ShapeError("q: wrong shape")
    out = np.empty((N, n, n))
    C = _chunks(N)
    good = np.empty(C, dtype=np.bool_)
    for c in prange(C):
        S = np.empty((n, SC))
        ok = True
        for k in range(c * 64, min(N, c * 64 + 64)):
            ok &= _crba(q[k], P, out[k], S)
        good[c] = ok
    if not good.all():
        raise NonFiniteError("q: not finite")
    return out


@_entry(f"{_M}({_M}, {_M}, {_M}, {_M})", parallel=True)
def fd_many(q, qd, tau, P):  # type: ignore[no-untyped-def]
    n = P.shape[0] - 1
    N = q.shape[0]
    if (q.shape[1] != n or qd.shape[1] != n or tau.shape[1] != n or qd.shape[0] != N
            or tau.shape[0] != N):
        raise ShapeError("q, qd, tau: wrong shape")
    out = np.empty((N, n))
    C = _chunks(N)
    st = np.zeros(C, dtype=np.int64)
    g = P[n, :3]
    for c in prange(C):
        S = np.empty((n, SC))
        M = np.empty((n, n))
        h = np.empty(n)
        worst = 0
        for k in range(c * 64, min(N, c * 64 + 64)):
            worst = max(worst, _fd(q[k], qd[k], tau[k], P, g, out[k], S, M, h))
        st[c] = worst
    if (st == 1).any():
        raise NonFiniteError("q, qd, tau: not finite")
    if (st == 2).any():
        raise ValueError("mass matrix is not positive definite")
    return out


@_entry(f"float64[:, :, ::1]({_M}, {_M}, {_M})", parallel=True)
def cor_many(q, qd, P):  # type: ignore[no-untyped-def]
    n = P.shape[0] - 1
    N = q.shape[0]
    if q.shape[1] != n or qd.shape[1] != n or qd.shape[0] != N:
        raise ShapeError("q, qd: wrong shape")
    out = np.empty((N, n, n))
    C = _chunks(N)
    good = np.empty(C, dtype=np.bool_)
    for c in prange(C):
        S = np.empty((n, NS))
        a = np.empty(n)
        b = np.empty(n)
        t = np.empty(n)
        z = np.empty(n)
        ok = True
        for k in range(c * 64, min(N, c * 64 + 64)):
            ok &= _coriolis(q[k], qd[k], P, out[k], S, a, b, t, z)
        good[c] = ok
    if not good.all():
        raise NonFiniteError("q, qd: not finite")
    return out

"""Compiled forward-kinematics kernels (private).

The kernels compute T = base . A1 ... An . tool into a caller-supplied output and return
a status (valid, not finite, wrong length). A link's A matrix:

* standard DH:  Rz(theta) Tz(d) Tx(a) Rx(alpha)
* modified DH:  Rx(alpha) Tx(a) Rz(theta) Tz(d)   (row i holds a_{i-1}, alpha_{i-1})

All of a robot's parameters travel in one packed float64 vector (model data:
``robot.compiled.fk_packed``, see :func:`armkit.model.compiled.pack_fk`), so a
call passes three arrays: numba's dispatch cost grows with the argument count. The
kernels are compiled eagerly for C-contiguous float64 arrays only (q typed read-only, which
writable arrays convert to); any other layout raises ``TypeError`` at dispatch, and the
caller copies. Large
batches share their rows among threads through :func:`armkit._accel.run_rows` (the one
threading strategy of the library: chunks handed out one at a time, so that a core busy
with another process does not stall the call).

Batches run link by link over blocks of configurations (:func:`_rows`), so that the
compiler vectorises the arithmetic across configurations; sine and cosine come from
:func:`_sincos` (fdlibm's kernels, branch-free, so they vectorise too) and agree with libm
to 1.2e-16 absolute. One configuration runs the same operations in the same order
(:func:`_chain`), so a batch row and a single call give bit-identical results. The
elementary DH step and the sine are :mod:`armkit.kinematics.dh_kernels`' (shared with the
Jacobian, link-frame, IK and dynamics kernels).

Without numba (or with ``ARMKIT_NO_NUMBA=1``) the same functions run as plain Python; the
public ``fk`` then uses the vectorised numpy path instead.
"""
from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np

from armkit._accel import ENABLED, njit
from armkit.kinematics.dh_kernels import SINCOS_MAX
from armkit.kinematics.dh_kernels import dh_row as _dh_row
from armkit.kinematics.dh_kernels import sincos as _sincos
from armkit.kinematics.dh_kernels import sincos_poly as _sincos_poly
from armkit.model.compiled import (FK_BASE, FK_BASE_ID, FK_LINKS, FK_MOD, FK_N, FK_STRIDE,
                                   FK_TOOL, FK_TOOL_ID, pack_fk)

# layout of the packed parameter vector (made by armkit.model.compiled.pack_fk, model data)
_N, _MOD, _BASE_ID, _TOOL_ID = FK_N, FK_MOD, FK_BASE_ID, FK_TOOL_ID
_BASE, _TOOL, _LINKS, _STRIDE = FK_BASE, FK_TOOL, FK_LINKS, FK_STRIDE
pack = pack_fk  # the record's fk vector is robot.compiled.fk_packed; this packs a record

#: below this many configurations (about 0.6 ms of work) a batch runs on one thread: on a
#: busy machine a thread that waits for a core can stall a threaded call by a time slice
PARALLEL_MIN = 16384


#: a block of a batch takes the vector path when every |q| and every |theta| + |offset|
#: is at most this (so that every angle is within SINCOS_MAX)
_BLOCK_Q_MAX = 4.0e4


@njit(inline="always")
def _link(P, i, qi):  # type: ignore[no-untyped-def]
    """Link i's factors at joint value qi from the packed vector: (st, ct, a, cos alpha,
    sin alpha, d, twist) as :func:`_dh_row` takes them (the joint value and offset added
    to theta or to d)."""
    j = _LINKS + _STRIDE * i
    if P[j + 6] > 0.5:  # prismatic
        th = P[j + 4]
        di = P[j + 3] + qi + P[j + 5]
    else:
        th = P[j + 4] + qi + P[j + 5]
        di = P[j + 3]
    st, ct = _sincos(th)
    ca = P[j + 1]
    sa = P[j + 2]
    return st, ct, P[j], ca, sa, di, sa != 0.0 or ca != 1.0


@njit(inline="always")
def _base(P):  # type: ignore[no-untyped-def]
    """Rows 0..2 of the base transform from the packed vector as a 12-tuple, row-major
    (x0, y0, z0, p0, x1, ...): where every chain walk starts."""
    if P[_BASE_ID] > 0.5:
        return 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0
    b = _BASE
    return (P[b], P[b + 1], P[b + 2], P[b + 3], P[b + 4], P[b + 5], P[b + 6], P[b + 7],
            P[b + 8], P[b + 9], P[b + 10], P[b + 11])


@njit(inline="always")
def _chain(q, s, P):  # type: ignore[no-untyped-def]
    """T for the joint values q[s:s+n] (q flat); returns (finite, rows 0..2 of T as a
    12-tuple, row-major). armkit's one compiled fk chain (the IK kernels use it too).

    The running transform is kept as its columns x (c0), y (c1), z (c2) and position p,
    and each link is applied as its elementary factors (Rz(theta) is a plane rotation of
    x and y, Rx(alpha) one of y and z, Tz(d) adds d z to p, Tx(a) adds a x), which takes
    about two thirds of the flops of a general 3x4 product.
    """
    n = int(P[_N])
    modified = P[_MOD] > 0.5
    x0, y0, z0, p0, x1, y1, z1, p1, x2, y2, z2, p2 = _base(P)
    finite = True
    for i in range(n):
        qi = q[s + i]
        if qi - qi != 0.0:  # NaN or infinity
            finite = False
        st, ct, ai, ca, sa, di, twist = _link(P, i, qi)
        x0, y0, z0, p0 = _dh_row(x0, y0, z0, p0, st, ct, ai, ca, sa, di, twist, modified)
        x1, y1, z1, p1 = _dh_row(x1, y1, z1, p1, st, ct, ai, ca, sa, di, twist, modified)
        x2, y2, z2, p2 = _dh_row(x2, y2, z2, p2, st, ct, ai, ca, sa, di, twist, modified)
    if P[_TOOL_ID] < 0.5:
        t = _TOOL
        t00, t01, t02, t03 = P[t], P[t + 1], P[t + 2], P[t + 3]
        t10, t11, t12, t13 = P[t + 4], P[t + 5], P[t + 6], P[t + 7]
        t20, t21, t22, t23 = P[t + 8], P[t + 9], P[t + 10], P[t + 11]
        x0, y0, z0, p0 = (x0 * t00 + y0 * t10 + z0 * t20, x0 * t01 + y0 * t11 + z0 * t21,
                          x0 * t02 + y0 * t12 + z0 * t22, x0 * t03 + y0 * t13 + z0 * t23 + p0)
        x1, y1, z1, p1 = (x1 * t00 + y1 * t10 + z1 * t20, x1 * t01 + y1 * t11 + z1 * t21,
                          x1 * t02 + y1 * t12 + z1 * t22, x1 * t03 + y1 * t13 + z1 * t23 + p1)
        x2, y2, z2, p2 = (x2 * t00 + y2 * t10 + z2 * t20, x2 * t01 + y2 * t11 + z2 * t21,
                          x2 * t02 + y2 * t12 + z2 * t22, x2 * t03 + y2 * t13 + z2 * t23 + p2)
    return finite, (x0, y0, z0, p0, x1, y1, z1, p1, x2, y2, z2, p2)


@njit(inline="always")
def _store(o, s, R):  # type: ignore[no-untyped-def]
    """Write the 12 values R and the row (0, 0, 0, 1) as a 4x4 matrix into o[s:s+16]."""
    o[s], o[s + 1], o[s + 2], o[s + 3] = R[0], R[1], R[2], R[3]
    o[s + 4], o[s + 5], o[s + 6], o[s + 7] = R[4], R[5], R[6], R[7]
    o[s + 8], o[s + 9], o[s + 10], o[s + 11] = R[8], R[9], R[10], R[11]
    o[s + 12], o[s + 13], o[s + 14], o[s + 15] = 0.0, 0.0, 0.0, 1.0


#: configurations per block of a batch; the block state lives in one scratch vector W:
#: W[r * _B + j] holds entry r of the 3x4 (x0 y0 z0 p0 x1 ... p2) for row j of the block,
#: then the block's joint values link by link from W[_WQ + i * _B + j]
_B = 64
_WQ = 12 * _B


@njit(inline="always")
def _block(W, m, n, P):  # type: ignore[no-untyped-def]
    """T rows 0..2 of the m (<= _B) configurations of a block, from W's joint values into
    W's state: the operations of :func:`_chain` in the same order (bit-identical), but
    link by link over the block, so that each loop over the block vectorises."""
    modified = P[_MOD] > 0.5
    for r in range(12):
        v = P[_BASE + r] if P[_BASE_ID] < 0.5 else (1.0 if r == 0 or r == 5 or r == 10
                                                     else 0.0)
        for j in range(m):
            W[r * _B + j] = v
    for i in range(n):
        L = _LINKS + _STRIDE * i
        prism = P[L + 6] > 0.5
        ai, ca, sa, d0, th0, off = P[L], P[L + 1], P[L + 2], P[L + 3], P[L + 4], P[L + 5]
        twist = sa != 0.0 or ca != 1.0
        qo = _WQ + i * _B
        for j in range(m):
            qi = W[qo + j]
            th = th0 if prism else th0 + qi + off
            di = d0 + qi + off if prism else d0
            st, ct = _sincos_poly(th)
            x0, y0, z0, p0 = W[j], W[_B + j], W[2 * _B + j], W[3 * _B + j]
            x1, y1, z1, p1 = W[4 * _B + j], W[5 * _B + j], W[6 * _B + j], W[7 * _B + j]
            x2, y2, z2, p2 = W[8 * _B + j], W[9 * _B + j], W[10 * _B + j], W[11 * _B + j]
            x0, y0, z0, p0 = _dh_row(x0, y0, z0, p0, st, ct, ai, ca, sa, di, twist, modified)
            x1, y1, z1, p1 = _dh_row(x1, y1, z1, p1, st, ct, ai, ca, sa, di, twist, modified)
            x2, y2, z2, p2 = _dh_row(x2, y2, z2, p2, st, ct, ai, ca, sa, di, twist, modified)
            W[j], W[_B + j], W[2 * _B + j], W[3 * _B + j] = x0, y0, z0, p0
            W[4 * _B + j], W[5 * _B + j], W[6 * _B + j], W[7 * _B + j] = x1, y1, z1, p1
            W[8 * _B + j], W[9 * _B + j], W[10 * _B + j], W[11 * _B + j] = x2, y2, z2, p2
    if P[_TOOL_ID] < 0.5:
        t = _TOOL
        t00, t01, t02, t03 = P[t], P[t + 1], P[t + 2], P[t + 3]
        t10, t11, t12, t13 = P[t + 4], P[t + 5], P[t + 6], P[t + 7]
        t20, t21, t22, t23 = P[t + 8], P[t + 9], P[t + 10], P[t + 11]
        for r in range(0, 12, 4):
            for j in range(m):
                x, y, z, p = W[r * _B + j], W[(r + 1) * _B + j], W[(r + 2) * _B + j], \
                    W[(r + 3) * _B + j]
                W[r * _B + j] = x * t00 + y * t10 + z * t20
                W[(r + 1) * _B + j] = x * t01 + y * t11 + z * t21
                W[(r + 2) * _B + j] = x * t02 + y * t12 + z * t22
                W[(r + 3) * _B + j] = x * t03 + y * t13 + z * t23 + p


@njit
def _rows(q, n, P, o, k0, k1):  # type: ignore[no-untyped-def]
    """T for rows k0..k1-1 of the flat q (rows of n) into the flat o; False if any row
    is not finite. Blocks of _B rows whose joint values are all finite and moderate
    (the polynomial sine's range) go through :func:`_block`, any other block row by row
    through :func:`_chain`. A plain call in the threaded kernel: its work stays out of
    the parallel-loop analysis, and the arrays are passed once per chunk."""
    W = np.empty(_WQ + n * _B)
    big = 0.0
    for i in range(n):
        big = max(big, abs(P[_LINKS + _STRIDE * i + 4]) + abs(P[_LINKS + _STRIDE * i + 5]))
    good = True
    for b in range(k0, k1, _B):
        m = min(_B, k1 - b)
        inside = big <= _BLOCK_Q_MAX
        for j in range(m):
            for i in range(n):
                qi = q[(b + j) * n + i]
                W[_WQ + i * _B + j] = qi
                inside &= abs(qi) <= _BLOCK_Q_MAX  # False for NaN too
        if inside:
            _block(W, m, n, P)
            for j in range(m):
                s = 16 * (b + j)
                for r in range(12):
                    o[s + r] = W[r * _B + j]
                o[s + 12], o[s + 13], o[s + 14], o[s + 15] = 0.0, 0.0, 0.0, 1.0
        else:
            for k in range(b, b + m):
                ok, R = _chain(q, k * n, P)
                _store(o, 16 * k, R)
                good &= ok
    return good


def _signatures(ndim: int) -> list[Any]:
    """The one eager signature (q C-contiguous read-only, P, out) -> status: writable q
    converts to it at dispatch, so one compiled version serves both."""
    if not ENABLED:
        return []
    from numba import types as nt

    f8 = nt.float64
    q = nt.Array(f8, ndim, "C", readonly=True)
    return [nt.int64(q, nt.Array(f8, 1, "C"), nt.Array(f8, ndim + 1, "C"))]


def _eager(*sigs: Any, **kw: Any) -> Callable[[Callable[..., Any]], Any]:
    return njit(list(sigs), **kw) if sigs else njit(**kw)


# Status codes of the kernels: 0 valid (out holds T), 1 q holds NaN or infinity, 2 q has
# the wrong number of joint values (out is then untouched).
OK, NONFINITE, BAD_LENGTH = 0, 1, 2


#: rows per task of the threaded kernel
CHUNK = 2048


# without numba's reference-counted memory (NRT: fk_one allocates nothing), so that each
# array argument enters as a bare pointer instead of a counted record (~0.03 us each)
@_eager(*_signatures(1), nogil=False, _nrt=False)
def fk_one(q, P, out):  # type: ignore[no-untyped-def]
    """T (4, 4) for q (n,) into out; returns a status code."""
    if q.shape[0] != int(P[_N]):
        return BAD_LENGTH
    ok, R = _chain(q, 0, P)
    _store(out.reshape(16), 0, R)
    return OK if ok else NONFINITE


@_eager(*_signatures(2), nogil=False)
def fk_serial(Q, P, out):  # type: ignore[no-untyped-def]
    """T (N, 4, 4) for Q (N, n) into out, on one thread; returns a status code."""
    n = Q.shape[1]
    if n != int(P[_N]):
        return BAD_LENGTH
    ok = _rows(Q.reshape(Q.size), n, P, out.reshape(out.size), 0, Q.shape[0])
    return OK if ok else NONFINITE


def _rows_signature() -> list[Any]:
    """fk_rows' eager signature (Q (N, n) read-only, P, out (N, 4, 4), k0, k1) -> status."""
    if not ENABLED:
        return []
    from numba import types as nt

    f8 = nt.float64
    return [nt.int64(nt.Array(f8, 2, "C", readonly=True), nt.Array(f8, 1, "C"),
                     nt.Array(f8, 3, "C"), nt.int64, nt.int64)]


@_eager(*_rows_signature(), nogil=True)
def fk_rows(Q, P, out, k0, k1):  # type: ignore[no-untyped-def]
    """T for rows k0..k1-1 of Q (N, n) into out (N, 4, 4), without the GIL (a chunk of
    :func:`armkit._accel.run_rows`); the caller checked n. Returns a status code."""
    n = Q.shape[1]
    ok = _rows(Q.reshape(Q.size), n, P, out.reshape(out.size), k0, k1)
    return OK if ok else NONFINITE


def fk_parallel() -> Callable[..., Any]:
    """The batch kernel that shares rows among threads (:func:`armkit._accel.run_rows`,
    the library's one threading strategy): same arguments and status as fk_serial."""
    if not _PARALLEL:
        from armkit._accel import run_rows

        def threaded(Q: np.ndarray, P: np.ndarray, out: np.ndarray) -> int:
            if Q.shape[1] != int(P[_N]):
                return BAD_LENGTH
            return run_rows(fk_rows, Q.shape[0], (Q, P, out), min_rows=PARALLEL_MIN // 2,
                            chunk=CHUNK)

        _PARALLEL.append(threaded)
    return _PARALLEL[0]


_PARALLEL: list[Callable[..., Any]] = []

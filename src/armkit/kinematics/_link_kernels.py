"""Compiled kernel of ``link_poses`` (private): every link frame of a batch of joints.

It walks the chain as :func:`armkit.kinematics._fk_kernels._chain` does (the same packed
parameters, the same ``_link`` and ``_dh_row``), and stores the running transform after
the base and after each link, so the last frame is bit-identical to fk without the tool. Imported on the first ``link_poses`` call only.
"""
from __future__ import annotations

from armkit._accel import njit
from armkit.kinematics._fk_kernels import _BASE, _BASE_ID, _MOD, _N, _link
from armkit.kinematics.dh_kernels import dh_row as _dh_row


@njit
def link_frames(Q, P, out):  # type: ignore[no-untyped-def]
    """Frames (N, n + 1, 4, 4) for Q (N, n) into out; returns 0, or 1 when Q holds NaN or
    infinity (out is then partly written)."""
    n = int(P[_N])
    modified = P[_MOD] > 0.5
    o = out.reshape(out.size)
    for k in range(Q.shape[0]):
        if P[_BASE_ID] > 0.5:
            x0, x1, x2 = 1.0, 0.0, 0.0
            y0, y1, y2 = 0.0, 1.0, 0.0
            z0, z1, z2 = 0.0, 0.0, 1.0
            p0, p1, p2 = 0.0, 0.0, 0.0
        else:
            b = _BASE
            x0, y0, z0, p0 = P[b], P[b + 1], P[b + 2], P[b + 3]
            x1, y1, z1, p1 = P[b + 4], P[b + 5], P[b + 6], P[b + 7]
            x2, y2, z2, p2 = P[b + 8], P[b + 9], P[b + 10], P[b + 11]
        s = k * (n + 1) * 16
        for i in range(n + 1):
            if i > 0:
                qi = Q[k, i - 1]
                if qi - qi != 0.0:  # NaN or infinity
                    return 1
                st, ct, ai, ca, sa, di, twist = _link(P, i - 1, qi)
                x0, y0, z0, p0 = _dh_row(x0, y0, z0, p0, st, ct, ai, ca, sa, di, twist,
                                         modified)
                x1, y1, z1, p1 = _dh_row(x1, y1, z1, p1, st, ct, ai, ca, sa, di, twist,
                                         modified)
                x2, y2, z2, p2 = _dh_row(x2, y2, z2, p2, st, ct, ai, ca, sa, di, twist,
                                         modified)
            m = s + 16 * i
            o[m], o[m + 1], o[m + 2], o[m + 3] = x0, y0, z0, p0
            o[m + 4], o[m + 5], o[m + 6], o[m + 7] = x1, y1, z1, p1
            o[m + 8], o[m + 9], o[m + 10], o[m + 11] = x2, y2, z2, p2
            o[m + 12], o[m + 13], o[m + 14], o[m + 15] = 0.0, 0.0, 0.0, 1.0
    return 0

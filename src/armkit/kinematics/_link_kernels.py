"""Compiled kernel of ``link_poses`` (private): every link frame of a batch of joints.

It walks the chain as :func:`armkit.kinematics._fk_kernels._chain` does (the same packed
parameters, the same ``_base``, ``_link``, ``_dh_row`` and ``_store``), and stores the
running transform after the base and after each link, so the last frame is bit-identical
to fk without the tool. Imported on the first ``link_poses`` call only.
"""
from __future__ import annotations

from armkit._accel import njit
from armkit.kinematics._fk_kernels import _MOD, _N, _base, _link, _store
from armkit.kinematics.dh_kernels import dh_row as _dh_row


@njit
def link_frames(Q, P, out):  # type: ignore[no-untyped-def]
    """Frames (N, n + 1, 4, 4) for Q (N, n) into out; returns 0, or 1 when Q holds NaN or
    infinity (out is then partly written)."""
    n = int(P[_N])
    modified = P[_MOD] > 0.5
    o = out.reshape(out.size)
    for k in range(Q.shape[0]):
        x0, y0, z0, p0, x1, y1, z1, p1, x2, y2, z2, p2 = _base(P)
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
            _store(o, s + 16 * i, (x0, y0, z0, p0, x1, y1, z1, p1, x2, y2, z2, p2))
    return 0

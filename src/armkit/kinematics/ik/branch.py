"""IK of a path on one closed-form branch (the Cartesian planner's fast path,
:mod:`armkit.trajectory.cartesian`).

When the configuration labels name exactly one branch of the robot's closed form, ``ik``
returns that branch at every target whatever its status (``_verify.pick`` has a single
candidate), so only that branch needs the wrapping into the limits and the fk check:
this runs the family kernel and then the wrapping and fk check of ``ik`` on the one
branch, which is what ``robot.ik(poses, q0=q0, config=config)`` computes for it, at
a fraction of the cost (fk verification of one branch instead of all eight). Every other
case (no closed form, labels naming several branches, no numba) returns None and the
caller uses ``robot.ik``. The tolerances are ``ik``'s defaults,
:data:`armkit.kinematics.ik.solve.DEFAULT_TOL`.

>>> import numpy as np
>>> from armkit.models import get
>>> puma = get("puma560")
>>> q = np.array([0.3, 0.5, -2.0, 0.1, -0.4, 0.2])
>>> one = branch_of(puma, puma.config_of(q))
>>> if one is not None:      # with numba
...     qs, ok = solve_branch(one[0], one[1], puma.fk(q[None]), q)
...     assert ok[0] and np.allclose(qs[0], q)
"""
from __future__ import annotations

from typing import Any

import numpy as np

from armkit.kinematics.ik.solve import DEFAULT_TOL as _TOL


def branch_of(robot: Any, config: Any) -> tuple[Any, int] | None:
    """(closed form, branch index) when ``config`` names exactly one branch, else None."""
    from armkit import _accel

    if not _accel.ENABLED or not config:
        return None
    from armkit.kinematics.ik.closed import closed_form_or_none
    from armkit.kinematics.ik.labels import parse_config

    cf = closed_form_or_none(robot)
    if cf is None:
        return None
    wanted = parse_config(config)
    hits = [b for b, lab in enumerate(cf.labels) if wanted <= lab]
    return (cf, hits[0]) if len(hits) == 1 else None


def solve_branch(cf: Any, b: int, poses: np.ndarray, qref: np.ndarray
                 ) -> tuple[np.ndarray, np.ndarray] | None:
    """(q (K, n), ok (K,)) of branch ``b`` for the poses (K, 4, 4), as ``ik`` gives them
    for labels that name only that branch; None when a pose is not a rigid transform (the
    caller's ``ik`` then raises the error)."""
    from armkit.kinematics.ik import _verify as V
    from armkit.kinematics.ik._driver import KERNELS

    A = np.ascontiguousarray(poses)
    if V.first_bad_transform(A, 1e-6) >= 0:
        return None
    ar = cf.arrays
    Tb = V.bare(A, ar["binv"], ar["tinv"], ar["use_base"], ar["use_tool"]) \
        if cf.bare and (ar["use_base"] or ar["use_tool"]) else A
    R4 = ar["R4"]
    N, B, n = A.shape[0], len(cf.labels), R4.shape[1]
    cand = np.empty((N, B, n))
    code = np.zeros((N, B), dtype=np.int8)
    why = np.zeros(N, dtype=np.int8)
    amount = np.zeros(N)
    KERNELS[ar["fid"]](Tb, cf.geom, qref + R4[0], _TOL, _TOL, cand, code, why, amount)
    q, _rp, _rr, st, _bad = V.finish(np.ascontiguousarray(cand[:, b:b + 1]),
                                     np.ascontiguousarray(code[:, b:b + 1]), why, R4[0],
                                     R4[1] > 0.5, R4[2], R4[3], qref, _TOL, ar["PF"], A,
                                     cf.rotmode, _TOL, _TOL)
    return q[:, 0], st[:, 0] <= V.SINGULAR


__all__ = ["branch_of", "solve_branch"]

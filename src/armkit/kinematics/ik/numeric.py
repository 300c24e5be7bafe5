"""Numeric IK for any serial chain: damped least squares (Levenberg-Marquardt) with joint
limits and deterministic, seeded restarts (the kernel is :mod:`._lm_kernel`).

Works for revolute and prismatic joints, redundant arms (the Panda), the full pose or the
position only, and per-component weights. Every tolerance and cap is a named parameter:

* ``tol`` (m) and ``rot_tol`` (rad): success when fk(q) is this close to T on the task;
* ``max_iter`` (default 20): iterations per attempt; ``restarts`` (default 100): further
  attempts from random starts drawn uniformly within the limits by a generator seeded
  with ``seed`` (default 0);
* ``warm_start`` (batches only): start each target from the previous target's solution;
* ``lam`` (default 0.1) and ``mu`` (default 1e-10): the damping lam * E + mu (E = half
  the weighted squared error). The defaults were chosen on 1,000 random PUMA 560, Panda
  and Stanford targets (100 % solved, from the ready pose and from random starts).

>>> import numpy as np
>>> from armkit.models import get
>>> panda = get("panda")
>>> T = panda.fk([0.1, -0.3, 0.2, -2.0, 0.1, 1.8, 0.6])
>>> q, ok, it, att, ep, er = solve_numeric(panda, T[None], panda.poses["ready"][None])
>>> bool(ok[0]), bool(np.allclose(panda.fk(q[0]), T, atol=1e-9))
(True, True)
"""
from __future__ import annotations

import math
from typing import TYPE_CHECKING, Any

import numpy as np

from armkit.errors import ParameterError, ShapeError
from armkit.kinematics.ik import _lm_kernel as K
from armkit.kinematics.ik.reach import beyond_reach

if TYPE_CHECKING:  # pragma: no cover
    from armkit.model.robot import Robot

DEFAULTS = {"max_iter": 20, "restarts": 100, "seed": 0, "lam": 0.1, "mu": 1e-10}


def pack(robot: Robot) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The arrays the LM kernel takes, all the robot's model data (``robot.compiled``):
    the joint table P (10, n), base and tool BT (2, 4, 4) and fk's packed vector PF."""
    c = robot.compiled
    return c.joint_table, c.base_tool, c.fk_packed


_POSE_W = np.ones(6)
_POS_W = np.array([1.0, 1, 1, 0, 0, 0])


def weights_of(weights: object, position_only: bool) -> np.ndarray:
    """The 6 task weights (vx, vy, vz, wx, wy, wz) >= 0, validated (do not modify the
    returned array: the defaults are shared)."""
    if weights is None:
        w = _POS_W if position_only else _POSE_W
    elif isinstance(weights, np.ndarray) and (weights is _POS_W or weights is _POSE_W):
        w = weights
    else:
        try:
            w = np.array(weights, dtype=np.float64).reshape(-1)
        except (TypeError, ValueError):
            raise ShapeError(f"weights: expected 6 numbers (x, y, z, rx, ry, rz), got "
                             f"{weights!r}") from None
        if w.shape != (6,) or not np.isfinite(w).all() or (w < 0).any() or not w[:3].any():
            raise ParameterError(f"weights: expected 6 finite numbers >= 0 with some weight on "
                                 f"position, got {np.asarray(weights).tolist()}")
        if position_only:
            w = w.copy()
            w[3:] = 0.0
    return w


def task_of(w: np.ndarray) -> tuple[str, ...]:
    """The task components with a positive weight."""
    return tuple(c for c, x in zip(("x", "y", "z", "rx", "ry", "rz"), w) if x > 0)


def check_caps(max_iter: object, restarts: object, seed: object, lam: object,
               mu: object) -> tuple[int, int, int, float, float]:
    """Validate the iteration caps and damping."""
    for name, v, lo in (("max_iter", max_iter, 1), ("restarts", restarts, 0), ("seed", seed, 0)):
        if not isinstance(v, (int, np.integer)) or isinstance(v, bool) or v < lo:
            raise ParameterError(f"{name}: expected an integer >= {lo}, got {v!r}")
    for name, v in (("lam", lam), ("mu", mu)):
        if not isinstance(v, (int, float)) or not math.isfinite(v) or v < 0:
            raise ParameterError(f"{name}: expected a finite number >= 0, got {v!r}")
    return int(max_iter), int(restarts), int(seed), float(lam), float(mu)  # type: ignore


def refused(robot: Robot, T: np.ndarray, w: np.ndarray, tol: float) -> tuple[Any, Any]:
    """(far, refuse) for validated targets T (4, 4) or (N, 4, 4) and weights w (6,): far
    (m, a float or (N,)) is :func:`.reach.beyond_reach`, a lower bound on the distance
    from T's position to any position the robot can put its tool at; refuse says the
    numeric solver need not try, because no joint vector can bring the position within
    ``tol`` of T (only when the task weighs x, y and z: a task without one of them may
    still be met farther away). A margin of 1e-9 m covers rounding in the bound.

    >>> from armkit.models import get
    >>> from armkit.spatial import transl
    >>> puma = get("puma560")
    >>> far, no = refused(puma, transl([3.0, 0.0, 0.0]), _POS_W, 1e-9)
    >>> round(float(far), 3), bool(no)
    (2.059, True)
    >>> bool(refused(puma, transl([3.0, 0.0, 0.0]), np.array([1.0, 1, 0, 0, 0, 0]), 1e-9)[1])
    False
    """
    far = beyond_reach(robot, T)
    every = bool(w[0] > 0.0 and w[1] > 0.0 and w[2] > 0.0)
    return far, (far > tol + 1e-9) & every


def solve_one(robot: Robot, T: np.ndarray, q0: np.ndarray, w: np.ndarray, tol: float,
              rot_tol: float, *, max_iter: int = DEFAULTS["max_iter"],  # type: ignore
              restarts: int = DEFAULTS["restarts"],  # type: ignore[assignment]
              seed: int = 0, lam: float = 0.1, mu: float = 1e-10) -> tuple[Any, ...]:
    """One validated target T (4, 4) from q0 (n,) with validated weights w (6,).

    Returns (q, ok, iterations, attempts, position error, rotation error)."""
    max_iter, restarts, seed, lam, mu = check_caps(max_iter, restarts, seed, lam, mu)
    c = robot.compiled
    return K.lm_solve(T, q0, c.joint_table, c.base_tool, c.fk_packed, c.modified, w, tol,
                      rot_tol, max_iter,
                      restarts, seed, lam, mu)


def solve_numeric(robot: Robot, T: np.ndarray, q0: np.ndarray, *, weights: object = None,
                  position_only: bool = False, tol: float = 1e-9, rot_tol: float = 1e-9,
                  max_iter: int = DEFAULTS["max_iter"],  # type: ignore[assignment]
                  restarts: int = DEFAULTS["restarts"],  # type: ignore[assignment]
                  seed: int = 0, lam: float = 0.1, mu: float = 1e-10,
                  warm_start: bool = False,
                  skip: np.ndarray | None = None) -> tuple[np.ndarray, ...]:
    """Solve validated targets T (N, 4, 4) from starts q0 (N, n).

    Returns
    -------
    q (N, n), ok (N,), iterations (N,), attempts (N,), position error (N,),
    rotation error (N,) (the errors on the task components, verified by fk when ok).
    Target k uses the seed ``seed + k``. ``warm_start``: target k > 0 starts from the
    solution of target k - 1 when that was solved (for a path of nearby poses).
    ``skip`` (N,) bool: targets not to attempt (see :func:`refused`): q NaN, not ok, 0
    iterations and attempts, errors inf.
    """
    w = weights_of(weights, position_only)
    max_iter, restarts, seed, lam, mu = check_caps(max_iter, restarts, seed, lam, mu)
    c = robot.compiled
    N = T.shape[0]
    sk = np.zeros(N, dtype=np.bool_) if skip is None else np.asarray(skip, dtype=np.bool_)
    if sk.shape != (N,):
        raise ShapeError(f"skip: expected ({N},) flags, got shape {sk.shape}")
    return K.lm_many(T, q0, c.joint_table, c.base_tool, c.fk_packed, c.modified, w,
                     float(tol), float(rot_tol), max_iter, restarts, seed, lam, mu,
                     bool(warm_start), sk)


__all__ = ["DEFAULTS", "pack", "refused", "solve_numeric", "solve_one", "task_of", "weights_of"]

"""Resolved-rate motion: move the tool along a constant twist, or toward a pose, by
integrating damped-pseudo-inverse joint rates with drift correction.

At each step (period ``dt``) the wanted pose T_d(t) is p_d = p0 + v t, R_d = exp([w] t) R0
(v, w constant, world frame, about the tool point). The commanded twist is the feed-forward
twist plus ``gain`` times the pose error (position error and the rotation vector of
R_d R^T), restricted to the ``task`` rows, so the integration error does not accumulate.
The motion stops, with a status, when the next joint vector leaves the joint limits or the
smallest singular value of J falls below ``sigma_tol``.

>>> import numpy as np
>>> from armkit.models import get
>>> r = get("planar2")
>>> res = resolved_rate(r, [0.3, 1.2], twist=[0.1, 0.0], task="vx vy", duration=1.0, dt=0.01)
>>> res.ok, res.status.name, round(float(res.position_error), 9)
(True, 'COMPLETED', 0.0)
>>> res = resolved_rate(r, [0.0, 0.4], twist=[0.5, 0.0], task="vx vy", duration=2.0, dt=0.01)
>>> res.status.name, res.ok                    # pulled straight: the elbow singularity
('SINGULARITY', False)
>>> bool(res.q[-1, 1] < 0.05)
True
"""
from __future__ import annotations

import enum
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from armkit.errors import NoSolutionError, ParameterError, ShapeError
from armkit.kinematics.check import check_q
from armkit.kinematics.differential import _dls, task_rows
from armkit.kinematics.jacobian import jacobian

if TYPE_CHECKING:  # pragma: no cover
    from armkit.model.robot import Robot


class RateStatus(enum.Enum):
    """How a resolved-rate motion ended."""

    COMPLETED = "completed"
    JOINT_LIMIT = "joint limit"
    SINGULARITY = "singularity"


@dataclass(frozen=True)
class RateResult:
    """Samples of a resolved-rate motion.

    Attributes
    ----------
    status : RateStatus
    t : ndarray (K,); q : ndarray (K, n)
        The samples up to the stop (the last one is within limits and away from the
        singularity).
    T : ndarray (4, 4)
        Tool pose at the last sample.
    position_error, rotation_error : float
        Distance (m) and angle (rad) between the last pose and the wanted one, on the task.
    joint : int or None
        The joint (1-based) that would have left its limits.
    message : str
    """

    status: RateStatus
    t: np.ndarray
    q: np.ndarray
    T: np.ndarray
    position_error: float
    rotation_error: float
    joint: int | None
    message: str

    @property
    def ok(self) -> bool:
        """True when the whole motion was carried out."""
        return self.status is RateStatus.COMPLETED

    def raise_if_failed(self) -> np.ndarray:
        """The joint samples q (K, n), or NoSolutionError if the motion stopped early."""
        if not self.ok:
            raise NoSolutionError(f"resolved-rate motion stopped: {self.message}", self)
        return self.q


def _rotvec(R: np.ndarray) -> np.ndarray:
    from armkit.spatial import r2angvec

    ang, ax = r2angvec(R)
    return float(ang) * ax


def _vec(x: object, k: int, name: str) -> np.ndarray:
    try:
        a = np.asarray(x, dtype=np.float64)
    except (TypeError, ValueError):
        raise ShapeError(f"{name}: expected {k} numbers, got {x!r}") from None
    if a.shape != (k,) or not np.isfinite(a).all():
        raise ShapeError(f"{name}: expected {k} finite numbers, got {x!r}")
    return a


def resolved_rate(robot: Robot, q0: object, *, twist: object = None, target: object = None,
                  duration: float, dt: float = 0.01, task: object = "all",
                  frame: str = "base", gain: float | None = None, sigma_tol: float = 1e-3,
                  eps: float = 0.05, lambda_max: float = 0.05,
                  limit_gain: float = 0.0) -> RateResult:
    """Move the tool along a constant twist (or to a pose) for ``duration`` seconds.

    Parameters
    ----------
    q0 : array_like, shape (n,)
    twist : array_like, shape (m,)
        The task rows of (vx, vy, vz, wx, wy, wz), m/s and rad/s; ``frame="tool"`` reads it
        in the initial tool frame.
    target : array_like, shape (4, 4)
        Alternatively a pose to reach in ``duration`` along a straight line (and a rotation
        about a fixed axis).
    task : rows to control (``"vx vy"`` for a planar arm); the others are left free.
    gain : float, optional
        Drift correction, 1/s: the commanded twist adds ``gain`` times the pose error.
        Default 1 / dt (dead-beat: each step aims at the wanted pose of the next sample,
        so the error stays at the one-step integration error and never accumulates);
        0 switches the correction off.
    sigma_tol : float
        Stop when the smallest singular value of the task Jacobian falls below this.
    eps, lambda_max : damping of :func:`~armkit.kinematics.differential.joint_rates`.
    limit_gain : float
        Weight of the joint-limit avoidance in the null space (redundant arms).

    Returns
    -------
    RateResult
    """
    from armkit.kinematics.differential import limit_avoidance

    qa = check_q(robot, q0, "q0")
    if qa.ndim != 1:
        raise ShapeError(f"q0: expected one joint vector ({robot.n},), got shape {qa.shape}")
    if (twist is None) == (target is None):
        raise ParameterError("resolved_rate: give exactly one of twist= or target=")
    if not (np.isfinite(duration) and duration > 0 and np.isfinite(dt) and 0 < dt <= duration):
        raise ParameterError(f"duration and dt: expected 0 < dt <= duration, got "
                             f"{duration!r}, {dt!r}")
    rows = list(task_rows(task))
    if gain is None:
        gain = 1.0 / dt
    T0 = robot.fk(qa)
    p0, R0 = T0[:3, 3].copy(), T0[:3, :3].copy()
    if twist is not None:
        tw = np.zeros(6)
        tw[rows] = _vec(twist, len(rows), "twist")
        if frame == "tool":
            tw = np.concatenate([R0 @ tw[:3], R0 @ tw[3:]])
        elif frame != "base":
            raise ParameterError(f"frame must be 'base' or 'tool', got {frame!r}")
    else:
        from armkit.spatial import check_transform

        Tt = check_transform(target, "target")
        tw = np.concatenate([(Tt[:3, 3] - p0), _rotvec(Tt[:3, :3] @ R0.T)]) / duration
        tw[[i for i in range(6) if i not in rows]] = 0.0
    from armkit.spatial import angvec2r

    steps = int(np.ceil(duration / dt - 1e-9))
    t = np.minimum(np.arange(steps + 1) * dt, duration)
    Q = np.empty((steps + 1, robot.n))
    Q[0] = qa
    w = tw[3:]
    wn = float(np.linalg.norm(w))

    def wanted(tt: float) -> tuple[np.ndarray, np.ndarray]:
        Rd = R0 if wn == 0 else angvec2r(wn * tt, w / wn) @ R0
        return p0 + tw[:3] * tt, Rd

    def errors(q: np.ndarray, tt: float) -> tuple[np.ndarray, np.ndarray]:
        T = robot.fk(q)
        pd, Rd = wanted(tt)
        e = np.concatenate([pd - T[:3, 3], _rotvec(Rd @ T[:3, :3].T)])
        return e, T

    status, joint, msg = RateStatus.COMPLETED, None, "completed"
    k = 0
    for k in range(steps):
        q = Q[k]
        e, _ = errors(q, t[k])
        J = jacobian(robot, q)[rows]
        s = np.linalg.svd(J, compute_uv=False)
        if s[-1] < sigma_tol:
            status, msg = RateStatus.SINGULARITY, (
                f"near a singularity at t = {t[k]:.3g} s (sigma_min = {s[-1]:.3g} < "
                f"{sigma_tol:g})")
            break
        v = tw[rows] + gain * e[rows]
        z = limit_avoidance(robot, q, gain=limit_gain) if limit_gain else None
        qn = q + dt * _dls(J, v, eps, lambda_max, z)
        out = (qn < robot.qlim[:, 0]) | (qn > robot.qlim[:, 1])
        if out.any():
            joint = int(np.argmax(out)) + 1
            status, msg = RateStatus.JOINT_LIMIT, (
                f"joint {joint} would leave its limits {robot.qlim[joint - 1].tolist()} at "
                f"t = {t[k + 1]:.3g} s")
            break
        Q[k + 1] = qn
    else:
        k = steps
    e, T = errors(Q[k], t[k])
    ep = np.zeros(6)
    ep[rows] = e[rows]
    return RateResult(status, t[:k + 1].copy(), Q[:k + 1].copy(), T,
                      float(np.linalg.norm(ep[:3])), float(np.linalg.norm(ep[3:])), joint, msg)

"""Differential motion (Lecture 8): manipulability, singularities, velocities both ways,
the analytic Jacobian, and resolved-rate motion.

All of it builds on the geometric Jacobian ``J = jacobian(robot, q)`` (rows vx, vy, vz,
wx, wy, wz of the tool point). ``task`` picks the rows that matter: ``"all"`` (default), or
names such as ``"vx vy"`` for a planar arm, ``"v"`` (vx vy vz) or ``"w"`` (wx wy wz).

**Damped pseudo-inverse.** :func:`joint_rates` solves J qd = v in the least-squares sense
with damping that switches on only near a singularity (Nakamura and Hanafusa; Maciejewski
and Klein): with sigma_min the smallest singular value of J,

    lambda^2 = 0                                          if sigma_min >= eps
    lambda^2 = (1 - (sigma_min / eps)^2) * lambda_max^2   otherwise

    qd = sum_k sigma_k / (sigma_k^2 + lambda^2) (u_k . v) v_k

so qd equals the exact pseudo-inverse solution away from singularities and stays bounded at
them (at most |v| / (2 lambda_max) along a lost direction). Defaults: ``eps = 0.05``,
``lambda_max = 0.05`` (units of J: m/rad for the linear rows).

>>> import numpy as np
>>> from armkit.models import get
>>> r = get("planar2")
>>> round(float(manipulability(r, [0.0, np.pi / 2], task="vx vy")), 12)   # l1 l2 |s2|
1.0
>>> singularity_report(r, [0.3, 0.0], task="vx vy").lost[0].name      # arm stretched out
'radial (0.96 vx + 0.30 vy)'
"""
from __future__ import annotations

import enum
from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from armkit.errors import NoSolutionError, ParameterError, ShapeError
from armkit.kinematics.check import check_q
from armkit.kinematics.jacobian import jacobian

if TYPE_CHECKING:  # pragma: no cover
    from armkit.model.robot import Robot

ROWS = ("vx", "vy", "vz", "wx", "wy", "wz")


def task_rows(task: object) -> tuple[int, ...]:
    """Row indices for a task spec: "all", "v", "w", or names like "vx vy wz".

    >>> task_rows("vx vy"), task_rows("w")
    ((0, 1), (3, 4, 5))
    """
    if task is None or task == "all":
        return (0, 1, 2, 3, 4, 5)
    names: Sequence[str] = task.replace(",", " ").split() if isinstance(task, str) else task  # type: ignore[assignment]
    out: list[int] = []
    for nm in names:
        if nm == "v":
            out += [0, 1, 2]
        elif nm == "w":
            out += [3, 4, 5]
        elif nm in ROWS:
            out.append(ROWS.index(nm))
        else:
            raise ParameterError(f"task: expected 'all', 'v', 'w' or row names from {ROWS}, "
                                 f"got {task!r}")
    if len(set(out)) != len(out) or not out:
        raise ParameterError(f"task: rows must be distinct and non-empty, got {task!r}")
    return tuple(sorted(out))


def _J(robot: Robot, q: object, task: object, frame: str = "base") -> np.ndarray:
    return jacobian(robot, q, frame=frame)[..., list(task_rows(task)), :]


def singular_values(robot: Robot, q: object, *, task: object = "all",
                    frame: str = "base") -> np.ndarray:
    """Singular values of J (descending): shape (min(m, n),) or (N, min(m, n)).

    >>> from armkit.models import get
    >>> singular_values(get("planar2"), [0.0, 0.0], task="vx vy").round(6) + 0.0
    array([2.236068, 0.      ])
    """
    return np.linalg.svd(_J(robot, q, task, frame), compute_uv=False)


def manipulability(robot: Robot, q: object, *, task: object = "all") -> Any:
    """Yoshikawa's manipulability w = sqrt(det(J J^T)) of the task rows (the product of the
    singular values; for n < m rows, sqrt(det(J^T J))). Zero at a singularity.

    >>> import numpy as np
    >>> from armkit.models import get
    >>> round(float(manipulability(get("planar2"), [0.0, 0.5], task="vx vy")), 12)
    0.479425538604
    """
    s = singular_values(robot, q, task=task)
    return np.prod(s, axis=-1)


def condition_number(robot: Robot, q: object, *, task: object = "all",
                     tol: float = 1e-12) -> Any:
    """sigma_max / sigma_min of the task rows; inf at a singularity, i.e. where
    sigma_min <= tol * sigma_max (rounding leaves sigma_min ~ 1e-17 there, not 0).

    >>> import numpy as np
    >>> from armkit.models import get
    >>> round(float(condition_number(get("planar2"), [0.0, np.pi / 2], task="vx vy")), 6)
    2.618034
    """
    s = singular_values(robot, q, task=task)
    good = s[..., -1] > tol * s[..., 0]
    return np.where(good, s[..., 0] / np.where(good, s[..., -1], 1.0), np.inf)


class Regularity(enum.Enum):
    """Whether J has full rank (for the task rows) at q."""

    REGULAR = "regular"
    SINGULAR = "singular"


@dataclass(frozen=True)
class LostDirection:
    """A task-space direction the tool cannot move along at q (a left singular vector of J
    whose singular value is below the tolerance), with a readable name."""

    name: str
    vector: np.ndarray
    sigma: float


@dataclass(frozen=True)
class SingularityReport:
    """Singular values, rank and the lost directions of J at q.

    Attributes
    ----------
    status : Regularity
    rank : int
        Numerical rank (singular values above ``tol * max(1, sigma_max)``).
    sigma : ndarray
        Singular values, descending.
    lost : tuple of LostDirection
        Task directions lost (empty when regular).
    stuck_joints : ndarray, shape (k, n)
        Joint-rate directions that move the tool not at all (null space), unit rows.
    rows : tuple of str
    """

    status: Regularity
    rank: int
    sigma: np.ndarray
    lost: tuple[LostDirection, ...]
    stuck_joints: np.ndarray
    rows: tuple[str, ...]
    manipulability: float
    condition: float

    @property
    def singular(self) -> bool:
        """True at a singularity."""
        return self.status is Regularity.SINGULAR

    @property
    def ok(self) -> bool:
        """True when J has full rank."""
        return self.status is Regularity.REGULAR

    def raise_if_failed(self) -> SingularityReport:
        """Return self, or raise NoSolutionError at a singularity."""
        if not self.ok:
            raise NoSolutionError(str(self), self)
        return self

    def __str__(self) -> str:
        if self.ok:
            return f"regular: rank {self.rank}, sigma = {np.round(self.sigma, 6).tolist()}"
        names = "; ".join(d.name for d in self.lost)
        return f"singular: rank {self.rank} of {len(self.sigma)}; lost direction(s): {names}"


def _name_direction(u: np.ndarray, rows: tuple[str, ...], robot: Robot, q: np.ndarray,
                    rowidx: tuple[int, ...]) -> str:
    u = u * (1.0 if u[np.argmax(np.abs(u))] > 0 else -1.0)
    parts = [f"{abs(c):.2f} {rows[i]}" for i, c in enumerate(u) if abs(c) >= 0.05]
    text = parts[0] if parts else "0"
    for (i, c), p in zip([(i, c) for i, c in enumerate(u) if abs(c) >= 0.05][1:], parts[1:]):
        text += (" + " if c > 0 else " - ") + p
    if len(parts) == 1 and text.startswith("1.00 "):
        text = rows[int(np.argmax(np.abs(u)))]
    # a linear lost direction along the line from the base to the tool is "radial"
    lin = [k for k, r in enumerate(rowidx) if r < 3]
    if lin and np.linalg.norm(u[lin]) > 0.99:
        p = robot.fk(q)[:3, 3] - robot.base[:3, 3]
        v = np.zeros(3)
        v[[rowidx[k] for k in lin]] = u[lin]
        pn = np.linalg.norm(p)
        if pn > 1e-9 and abs(v @ p) / pn > 0.99:
            return f"radial ({text})"
    return text


def singularity_report(robot: Robot, q: object, *, task: object = "all",
                       tol: float = 1e-6, frame: str = "base") -> SingularityReport:
    """Rank, singular values and the directions lost at q (one configuration).

    Parameters
    ----------
    q : array_like, shape (n,)
    task : rows of J to consider (see module docstring)
    tol : float
        A singular value below ``tol * max(1, sigma_max)`` counts as zero.

    >>> import numpy as np
    >>> from armkit.models import get
    >>> rep = singularity_report(get("puma560"), [0.0, 0.5, -0.3, 0.0, 0.0, 0.0])
    >>> rep.singular, [d.name for d in rep.lost]       # wrist axes 4 and 6 aligned
    (True, ['0.54 vy + 0.83 wx + 0.17 wz'])
    """
    qa = check_q(robot, q)
    if qa.ndim != 1:
        raise ShapeError(f"q: singularity_report takes one configuration ({robot.n},), got "
                         f"shape {qa.shape}")
    rowidx = task_rows(task)
    rows = tuple(ROWS[i] for i in rowidx)
    J = jacobian(robot, qa, frame=frame)[list(rowidx), :]
    U, s, Vt = np.linalg.svd(J)
    k = min(J.shape)
    thresh = tol * max(1.0, float(s[0]) if s.size else 1.0)
    rank = int((s > thresh).sum())
    lost = tuple(LostDirection(_name_direction(U[:, i], rows, robot, qa, rowidx), U[:, i].copy(),
                               float(s[i])) for i in range(rank, k))
    stuck = Vt[rank:].copy()
    w = float(np.prod(s))
    cond = float(s[0] / s[-1]) if s[-1] > 0 else float("inf")
    return SingularityReport(Regularity.SINGULAR if rank < k else Regularity.REGULAR, rank,
                             s, lost, stuck, rows, w, cond)


# ---------------------------------------------------------------------- analytic Jacobian
def _rate_matrix(rep: str, ang: np.ndarray) -> np.ndarray:
    """B(phi) with omega = B(phi) phi' (world frame), shape (..., 3, 3)."""
    B = np.zeros(ang.shape[:-1] + (3, 3))
    if rep == "RPY":  # R = Rz(y) Ry(p) Rx(r); columns for (r', p', y')
        p, y = ang[..., 1], ang[..., 2]
        cp, sp_, cy, sy = np.cos(p), np.sin(p), np.cos(y), np.sin(y)
        B[..., 0, 0], B[..., 1, 0], B[..., 2, 0] = cy * cp, sy * cp, -sp_
        B[..., 0, 1], B[..., 1, 1] = -sy, cy
        B[..., 2, 2] = 1.0
    else:  # ZYZ: R = Rz(o) Ry(a) Rz(t); columns for (o', a', t')
        o, a = ang[..., 0], ang[..., 1]
        co, so, ca, sa = np.cos(o), np.sin(o), np.cos(a), np.sin(a)
        B[..., 2, 0] = 1.0
        B[..., 0, 1], B[..., 1, 1] = -so, co
        B[..., 0, 2], B[..., 1, 2], B[..., 2, 2] = co * sa, so * sa, ca
    return B


class AnalyticStatus(enum.Enum):
    """Whether the angle rates are defined at this orientation."""

    OK = "ok"
    REPRESENTATION_SINGULAR = "representation singular"


@dataclass(frozen=True)
class AnalyticJacobian:
    """J_a with rows (x', y', z', phi1', phi2', phi3') for the Euler/RPY angles ``angles``.

    ``J`` is NaN in the angle rows where the representation is singular (RPY at
    pitch = +-pi/2, ZYZ at a = 0 or pi): there the angle rates are not defined.
    """

    J: np.ndarray
    angles: np.ndarray
    representation: str
    status: Any

    @property
    def ok(self) -> Any:
        """True (or a bool array) where the angle rates are defined."""
        if isinstance(self.status, AnalyticStatus):
            return self.status is AnalyticStatus.OK
        return np.array([s is AnalyticStatus.OK for s in self.status])

    def raise_if_failed(self) -> np.ndarray:
        """J_a, or NoSolutionError where the representation is singular."""
        if not np.all(self.ok):
            raise NoSolutionError(f"the {self.representation} rates are not defined at "
                                  f"angles {np.round(self.angles, 6).tolist()} (gimbal lock)",
                                  self)
        return self.J


def analytic_jacobian(robot: Robot, q: object, *, representation: str = "RPY",
                      tol: float = 1e-9) -> AnalyticJacobian:
    """The analytic Jacobian J_a = diag(1, B(phi)^-1) J for RPY or ZYZ angle rates.

    Conventions as in :mod:`armkit.spatial.euler`: RPY R = Rz(yaw) Ry(pitch) Rx(roll),
    ZYZ R = Rz(o) Ry(a) Rz(t).

    >>> import numpy as np
    >>> from armkit.models import get
    >>> r = get("puma560")
    >>> Ja = analytic_jacobian(r, [0.1, 0.6, -0.4, 0.3, 0.5, 0.2]).raise_if_failed()
    >>> Ja.shape
    (6, 6)
    """
    from armkit.spatial import r2rpy, r2zyz

    rep = representation.upper()
    if rep not in ("RPY", "ZYZ"):
        raise ParameterError(f"representation: expected 'RPY' or 'ZYZ', got "
                             f"{representation!r}")
    qa = check_q(robot, q)
    J = jacobian(robot, qa)
    R = robot.fk(qa)[..., :3, :3]
    ang = r2rpy(R) if rep == "RPY" else r2zyz(R)
    B = _rate_matrix(rep, ang)
    det = np.linalg.det(B)
    bad = np.abs(det) < tol
    Binv = np.linalg.inv(np.where(bad[..., None, None], np.eye(3), B))
    Ja = np.concatenate([J[..., :3, :], Binv @ J[..., 3:, :]], axis=-2)
    Ja[..., 3:, :] = np.where(bad[..., None, None], np.nan, Ja[..., 3:, :])
    status: Any = (AnalyticStatus.REPRESENTATION_SINGULAR if bad else AnalyticStatus.OK) \
        if bad.ndim == 0 else tuple(AnalyticStatus.REPRESENTATION_SINGULAR if b else
                                    AnalyticStatus.OK for b in bad)
    return AnalyticJacobian(Ja, ang, rep, status)


# ---------------------------------------------------------------------- velocities
def twist(robot: Robot, q: object, qd: object, *, frame: str = "base") -> np.ndarray:
    """Tool twist (vx, vy, vz, wx, wy, wz) = J(q) qd; shape (6,) or (N, 6).

    >>> import numpy as np
    >>> from armkit.models import get
    >>> twist(get("planar2"), [0.0, np.pi / 2], [1.0, 0.0]).round(12) + 0.0
    array([-1.,  1.,  0.,  0.,  0.,  1.])
    """
    J = jacobian(robot, q, frame=frame)
    v = check_q(robot, qd, "qd")
    return np.einsum("...ij,...j->...i", J, v)


def damping_factor(sigma_min: Any, *, eps: float = 0.05, lambda_max: float = 0.05) -> Any:
    """lambda^2 of the damped pseudo-inverse (module docstring): 0 away from singularities.

    >>> damping_factor(1.0), damping_factor(0.0)
    (0.0, 0.0025000000000000005)
    """
    s = np.asarray(sigma_min, dtype=np.float64)
    lam2 = np.where(s >= eps, 0.0, (1.0 - (s / eps) ** 2) * lambda_max ** 2)
    return float(lam2) if lam2.ndim == 0 else lam2


def _dls(J: np.ndarray, v: np.ndarray, eps: float, lambda_max: float,
         z: np.ndarray | None) -> np.ndarray:
    U, s, Vt = np.linalg.svd(J, full_matrices=True)
    k = s.shape[-1]
    lam2 = damping_factor(s[..., -1], eps=eps, lambda_max=lambda_max)
    lam2 = np.asarray(lam2)[..., None]
    with np.errstate(divide="ignore", invalid="ignore"):
        f = np.where(s > 0, s / (s * s + lam2), 0.0)
    c = np.einsum("...ji,...j->...i", U[..., :, :k], v) * f
    qd = np.einsum("...ij,...i->...j", Vt[..., :k, :], c)
    if z is not None:
        # project the secondary motion onto the null space of J (rank from sigma > 1e-12)
        keep = s > 1e-12 * np.maximum(1.0, s[..., :1])
        Vr = Vt[..., :k, :] * keep[..., :, None]
        zn = z - np.einsum("...ij,...i->...j", Vr, np.einsum("...ij,...j->...i", Vr, z))
        qd = qd + zn
    return qd


def joint_rates(robot: Robot, q: object, v: object, *, task: object = "all",
                frame: str = "base", eps: float = 0.05, lambda_max: float = 0.05,
                secondary: object = None) -> np.ndarray:
    """Joint rates for a wanted tool twist by the damped pseudo-inverse (module docstring).

    Parameters
    ----------
    q : array_like, shape (n,) or (N, n)
    v : array_like, shape (m,) or (N, m)
        The wanted values of the task rows (all six by default).
    eps, lambda_max : float
        Where the damping switches on (sigma_min < eps) and its largest value.
    secondary : array_like, shape (n,), optional
        A joint velocity to project onto the null space of J (redundant arms): it changes
        the posture without moving the tool, e.g. :func:`limit_avoidance`.

    Returns
    -------
    ndarray, shape (n,) or (N, n)

    >>> import numpy as np
    >>> from armkit.models import get
    >>> r = get("planar2")
    >>> joint_rates(r, [0.0, np.pi / 2], [-1.0, 1.0], task="vx vy").round(12) + 0.0
    array([1., 0.])
    """
    J = _J(robot, q, task, frame)
    m = J.shape[-2]
    try:
        va = np.asarray(v, dtype=np.float64)
    except (TypeError, ValueError):
        raise ShapeError(f"v: expected {m} twist components, got {v!r}") from None
    if va.shape[-1:] != (m,) or not np.isfinite(va).all():
        raise ShapeError(f"v: expected {m} finite twist components {task_rows(task)}, got "
                         f"shape {va.shape}")
    z = None if secondary is None else check_q(robot, secondary, "secondary")
    return _dls(J, va, eps, lambda_max, z)


def limit_avoidance(robot: Robot, q: object, *, gain: float = 1.0) -> np.ndarray:
    """A joint velocity away from the joint limits: -gain * grad H, with
    H(q) = 1/(2n) sum ((q_i - mid_i) / (hi_i - lo_i))^2 (Liegeois). Feed it to
    :func:`joint_rates` as ``secondary``; joints without finite limits get zero.

    >>> from armkit.models import get
    >>> limit_avoidance(get("planar2"), [1.0, 0.0]).round(6) + 0.0
    array([-0.012665,  0.      ])
    """
    qa = check_q(robot, q)
    lo, hi = robot.qlim[:, 0], robot.qlim[:, 1]
    span = np.where(np.isfinite(hi - lo) & (hi > lo), hi - lo, np.inf)
    mid = np.where(np.isfinite(span), (lo + hi) / 2.0, 0.0)
    return -gain * (qa - mid) / (robot.n * span ** 2)

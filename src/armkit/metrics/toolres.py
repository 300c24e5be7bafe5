"""Tool-point resolution from the joint resolution, across the work envelope.

One count of joint i moves the tool point by v_i = J_i * step_i (J_i the linear part of
column i of the geometric Jacobian). With every joint able to step by one count, the
addressable points near q form a grid whose cells are parallelepipeds with edges v_i; the
**tool-point resolution** at q is the longest diagonal of that cell,

    d(q) = max over signs s_i = +-1 of | sum_i s_i v_i |,

which for orthogonal edges is the notes' dT = [(dr)^2 + (R dphi)^2 + (dz)^2]^(1/2). Half of
it, the tool displacement of half a count on every joint, bounds how far a target may lie
from the nearest addressable point (the accuracy bound, to first order in the step).

>>> from armkit.models import get
>>> r = get("cylindrical3")
>>> d = resolution_at(r, [0.0, 0.5, 0.8], 10)     # at the outer reach R = 0.8 m
>>> round(float(d) * 1e3, 4)
5.0391
"""
from __future__ import annotations

import itertools
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from armkit.metrics.encoders import steps_of
from armkit.metrics.envelope import check_samples, joint_box, sample_joints

if TYPE_CHECKING:  # pragma: no cover
    from armkit.model.robot import Robot

#: configurations per Jacobian batch
CHUNK = 20_000


def _signs(n: int) -> np.ndarray:
    """The 2**(n-1) sign vectors with s_0 = +1 (the rest are their negatives)."""
    rows = [(1.0, *r) for r in itertools.product((1.0, -1.0), repeat=n - 1)]
    return np.array(rows, dtype=np.float64).reshape(len(rows), n)


def count_vectors(robot: "Robot", q: object, bits: object) -> np.ndarray:
    """The tool displacement of one count of each joint, v_i = J_i step_i.

    Returns
    -------
    ndarray, shape (n, 3) or (N, n, 3)

    >>> from armkit.models import get
    >>> count_vectors(get("cartesian3"), [0.5, 0.5, 0.5], 8).round(6) + 0.0
    array([[0.      , 0.      , 0.003906],
           [0.      , 0.003906, 0.      ],
           [0.003906, 0.      , 0.      ]])
    """
    steps = steps_of(robot, bits)
    J = np.asarray(robot.jacobian(q))
    return np.swapaxes(J[..., :3, :], -1, -2) * steps[:, None]


def diagonal(v: np.ndarray) -> Any:
    """The longest diagonal max_s |sum_i s_i v_i| of cells with edges v (..., n, 3).

    >>> diagonal(np.array([[3.0, 0, 0], [0, 4.0, 0]]))
    5.0
    """
    S = _signs(v.shape[-2])
    d = np.einsum("kn,...nj->...kj", S, v)
    out = np.sqrt((d * d).sum(axis=-1).max(axis=-1))
    return float(out) if np.ndim(out) == 0 else out


def resolution_at(robot: "Robot", q: object, bits: object) -> Any:
    """Tool-point resolution d(q) (m): the longest diagonal of the addressable-point cell
    at q, for q of shape (n,) (a float) or (N, n) (an array of N values)."""
    return diagonal(count_vectors(robot, q, bits))


def quantisation_bound(robot: "Robot", q: object, bits: object) -> Any:
    """The tool displacement of half a count on every joint, d(q) / 2 (m): the accuracy
    bound of a noise-free quantised robot near q (first order in the step).

    >>> from armkit.models import get
    >>> round(float(quantisation_bound(get("cartesian3"), [0.5, 0.5, 0.5], 8)), 6)
    0.003383
    """
    return resolution_at(robot, q, bits) / 2.0


@dataclass(frozen=True)
class ToolResolution:
    """Tool-point resolution across the envelope (m).

    Attributes
    ----------
    worst, best, median : float
        The largest and smallest d(q) found (sampled configurations, the corners of the
        joint-limit box, then a local search from the extreme ones) and the median of the
        sample.
    q_worst, q_best : ndarray, shape (n,)
        Where they occur (joint space) ...
    p_worst, p_best : ndarray, shape (3,)
        ... and the tool points there (world frame).
    samples : int
    """

    worst: float
    best: float
    median: float
    q_worst: np.ndarray
    q_best: np.ndarray
    p_worst: np.ndarray
    p_best: np.ndarray
    samples: int


def _refine(robot: "Robot", bits: object, q: np.ndarray, d: np.ndarray, sign: float,
            rng: np.random.Generator, rounds: int) -> tuple[np.ndarray, np.ndarray]:
    """Random local search (within the limits) that raises sign * d from each start q."""
    lo, span = joint_box(robot)
    q, d = q.copy(), d.copy()
    K = 32
    for r in range(rounds):
        scale = 0.1 * 0.8 ** r
        trial = q[:, None, :] + rng.normal(0.0, scale, (q.shape[0], K, robot.n)) * span
        trial = np.clip(trial, lo, lo + span).reshape(-1, robot.n)
        dt = np.asarray(resolution_at(robot, trial, bits)).reshape(q.shape[0], K)
        k = np.argmax(sign * dt, axis=1)
        pick = dt[np.arange(q.shape[0]), k]
        better = sign * pick > sign * d
        q[better] = trial.reshape(q.shape[0], K, robot.n)[better, k[better]]
        d[better] = pick[better]
    return q, d


def tool_resolution(robot: "Robot", bits: object, *, samples: int = 20_000,
                    seed: int = 0, refine: int = 20) -> ToolResolution:
    """Worst, best and median tool-point resolution over the envelope, and where.

    The joint space is sampled uniformly (``samples`` configurations) and the 2**n corners
    of the joint-limit box are added, where the extremes of simple arms lie; then
    ``refine`` rounds of a random local search (within the limits) start from the eight
    worst and the eight best of them (``refine=0``: none).

    >>> from armkit.models import get
    >>> res = tool_resolution(get("cylindrical3"), 10, samples=2000)
    >>> round(res.worst * 1e3, 4), round(res.best * 1e3, 4)   # at R = 0.8 m and r = 0.2 m
    (5.0391, 1.6742)
    >>> float(res.q_worst[2])
    0.8
    """
    samples = check_samples(samples)
    lo, span = joint_box(robot)
    steps_of(robot, bits)  # validate bits before any work
    corners = lo + span * np.array(list(itertools.product((0.0, 1.0), repeat=robot.n)))
    chunks = [corners, *sample_joints(robot, samples, seed=seed, chunk=CHUNK)]
    vals, qs = [], []
    for q in chunks:
        vals.append(resolution_at(robot, q, bits))
        qs.append(q)
    d = np.concatenate(vals)
    Q = np.concatenate(qs)
    median = float(np.median(d))
    if refine > 0:
        rng = np.random.default_rng([int(seed), 1])
        order = np.argsort(d)
        for idx, sign in ((order[-8:], 1.0), (order[:8], -1.0)):
            q2, d2 = _refine(robot, bits, Q[idx], d[idx], sign, rng, int(refine))
            Q = np.concatenate([Q, q2])
            d = np.concatenate([d, d2])
    iw, ib = int(np.argmax(d)), int(np.argmin(d))
    P = robot.fk(Q[[iw, ib]])[:, :3, 3]
    return ToolResolution(float(d[iw]), float(d[ib]), median, Q[iw].copy(), Q[ib].copy(),
                          P[0], P[1], samples)


__all__ = ["count_vectors", "diagonal", "resolution_at", "quantisation_bound",
           "ToolResolution", "tool_resolution"]

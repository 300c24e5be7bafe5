"""Multi-segment cubic trajectories through via points."""
from __future__ import annotations

import math
from typing import Any

import numpy as np

from armkit.errors import NonFiniteError, ParameterError, ShapeError
from armkit.trajectory._core import Trajectory, _make

VIA_MODES = ("heuristic", "given", "spline")


def _hermite(p: np.ndarray, v: np.ndarray, h: np.ndarray) -> np.ndarray:
    """Cubic pieces (S, 4, J) through positions p (M, J) with velocities v (M, J)."""
    dp = p[1:] - p[:-1]
    hh = h[:, None]
    c = np.empty((h.size, 4, p.shape[1]))
    c[:, 0] = p[:-1]
    c[:, 1] = v[:-1]
    c[:, 2] = 3.0 * dp / hh**2 - (2.0 * v[:-1] + v[1:]) / hh
    c[:, 3] = -2.0 * dp / hh**3 + (v[:-1] + v[1:]) / hh**2
    return c


def spline_velocities(points: np.ndarray, times: np.ndarray, v0: float = 0.0,
                      vf: float = 0.0) -> np.ndarray:
    """Knot velocities of the C2 cubic spline through ``points`` (M, J) at ``times`` (M,)
    with end velocities ``v0`` and ``vf`` (a tridiagonal solve).

    Examples
    --------
    >>> spline_velocities(np.array([[0.0], [1.0], [0.0]]), np.array([0.0, 1.0, 2.0])).ravel()
    array([0., 0., 0.])
    """
    M = points.shape[0]
    v = np.empty_like(points)
    v[0], v[-1] = v0, vf
    if M == 2:
        return v
    h = times[1:] - times[:-1]
    delta = (points[1:] - points[:-1]) / h[:, None]
    rhs = 3.0 * (h[1:, None] * delta[:-1] + h[:-1, None] * delta[1:])
    rhs[0] -= h[1] * v[0]
    rhs[-1] -= h[-2] * v[-1]
    diag = 2.0 * (h[:-1] + h[1:])
    if M == 3:
        v[1] = rhs[0] / diag[0]
        return v
    # the tridiagonal system (LAPACK gtsv, as scipy's solve_banded uses for one band
    # either side): row i is h_i m_{i-1} + 2 (h_{i-1} + h_i) m_i + h_{i-1} m_{i+1}
    from scipy.linalg.lapack import dgtsv

    *_, x, info = dgtsv(h[2:], diag, h[:-2].copy(), rhs, 1, 1, 1, 1)
    if info != 0:  # pragma: no cover - the matrix is diagonally dominant for h > 0
        raise ParameterError(f"spline: the knot times give a singular system (info {info})")
    v[1:-1] = x
    return v


def heuristic_velocities(points: np.ndarray, times: np.ndarray) -> np.ndarray:
    """Via velocities by the usual rule: zero where the slope changes sign (or is zero),
    the average of the two neighbouring slopes otherwise; zero at both ends.

    Parameters
    ----------
    points : ndarray, shape (M, J)
    times : ndarray, shape (M,)

    Returns
    -------
    ndarray, shape (M, J)

    Examples
    --------
    >>> heuristic_velocities(np.array([[0.0], [10.0], [30.0], [20.0]]),
    ...                      np.array([0.0, 1.0, 2.0, 3.0])).ravel().tolist()
    [0.0, 15.0, 0.0, 0.0]
    """
    slope = np.diff(points, axis=0) / np.diff(times)[:, None]
    v = np.zeros_like(points)
    left, right = slope[:-1], slope[1:]
    same = np.sign(left) * np.sign(right) > 0
    v[1:-1] = np.where(same, 0.5 * (left + right), 0.0)
    return v


def via(points: Any, times: Any, *, velocities: Any = None, mode: str | None = None
        ) -> Trajectory:
    """Cubic pieces through via points at absolute knot times.

    Positions and velocities are continuous at every knot (accelerations too with
    ``mode="spline"``).

    Parameters
    ----------
    points : array_like, shape (M,) or (M,) + joint shape
        Positions at the knots, M >= 2.
    times : array_like, shape (M,)
        Absolute, strictly increasing knot times (s), times[0] >= 0. When times[0] > 0 the
        trajectory holds points[0] until then.
    velocities : array_like, shape like ``points``, optional
        The velocity at every knot (ends included).
    mode : {"heuristic", "given", "spline"}, optional
        ``"heuristic"`` (the default without ``velocities``): zero velocity where the slope
        changes sign, the average of the neighbouring slopes otherwise, zero at the ends.
        ``"given"`` (the default with ``velocities``). ``"spline"``: a C2 cubic spline with
        zero velocity at both ends.

    Returns
    -------
    Trajectory
        ``.coefficients`` has shape ``joint shape + (M - 1, 4)``; ``.breaks`` are the times.

    Examples
    --------
    Example 5.2 of the notes: 30 -> 75 in 5 s, then on to 105 in 3 s, stopping at the via.

    >>> traj = via([30.0, 75.0, 105.0], [0.0, 5.0, 8.0], velocities=[0.0, 0.0, 0.0])
    >>> traj.coefficients[1].round(3).tolist()
    [75.0, 0.0, 10.0, -2.222]
    """
    p = np.asarray(points, dtype=np.float64)
    t = np.asarray(times, dtype=np.float64)
    if p.ndim == 0 or p.shape[0] < 2:
        raise ShapeError(f"points must have shape (M, ...) with M >= 2; got shape {p.shape}")
    if t.shape != (p.shape[0],):
        raise ShapeError(f"times must have shape ({p.shape[0]},), one per point; "
                         f"got shape {t.shape}")
    if not math.isfinite(float(p.sum()) + float(t.sum())):
        raise NonFiniteError("points and times must be finite")
    h = np.diff(t)
    if not np.all(h > 0):
        raise ParameterError(f"times must be strictly increasing; got {t.tolist()}")
    if t[0] < 0:
        raise ParameterError(f"times must start at 0 or later; got times[0] = {t[0]}")
    if mode is None:
        mode = "heuristic" if velocities is None else "given"
    if mode not in VIA_MODES:
        raise ParameterError(f"mode must be one of {VIA_MODES}; got {mode!r}")
    if (velocities is not None) != (mode == "given"):
        raise ParameterError(f"velocities are used with mode='given' only; got mode={mode!r} "
                             f"and velocities={'given' if velocities is not None else 'None'}")
    shape = p.shape[1:]
    P = p.reshape(p.shape[0], -1)
    if mode == "spline":
        c = _hermite(P, spline_velocities(P, t), h)
    else:
        if mode == "given":
            v = np.asarray(velocities, dtype=np.float64)
            if v.shape != p.shape:
                raise ShapeError(f"velocities must have the shape of points {p.shape}; "
                                 f"got {v.shape}")
            if not math.isfinite(float(v.sum())):
                raise NonFiniteError("velocities must be finite")
            Vel = v.reshape(P.shape)
        else:
            Vel = heuristic_velocities(P, t)
        c = _hermite(P, Vel, h)
    breaks = t
    if t[0] > 0:
        hold = np.zeros((1, 4, P.shape[1]))
        hold[0, 0] = P[0]
        c = np.concatenate([hold, c])
        breaks = np.concatenate([[0.0], t])
    return _make(breaks.copy(), c, shape, "via")


__all__ = ["heuristic_velocities", "spline_velocities", "via"]

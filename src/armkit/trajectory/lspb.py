"""Linear segments with parabolic blends (notes, section 4.3) and minimum-time trapezoids."""
from __future__ import annotations

from typing import Any

import numpy as np

from armkit.errors import ParameterError, TrajectoryError
from armkit.trajectory import _checks
from armkit.trajectory._core import Trajectory, _from_joint_pieces, _joint_label, _scaled

SYNC_MODES = ("normalized", "time", "none")
_ZEROS33 = np.zeros((3, 3))


def _speed(value: Any, shape: tuple[int, ...], sign: np.ndarray, name: str) -> np.ndarray:
    """A magnitude from a speed or a signed value that must point the way the joint moves."""
    v = np.broadcast_to(np.asarray(_checks.per_joint(value, shape, name)), shape)
    wrong = ((v < 0) & (sign > 0)).reshape(-1)
    if wrong.any():
        i = int(np.flatnonzero(wrong)[0])
        raise TrajectoryError(
            f"lspb {name}{_joint_label(shape, i)} is {v.reshape(-1)[i]:g} but the joint moves "
            f"the other way; give a speed (> 0) or a value with the sign of qf - q0")
    return np.abs(v)


def _pieces(q0: np.ndarray, qf: np.ndarray, tb: np.ndarray, w: np.ndarray,
            T: np.ndarray, total: float) -> tuple[np.ndarray, np.ndarray]:
    """Per-joint knots (J, 5) and coefficients (J, 4, 3) of a trapezoid ending at T <= total.

    The fourth piece holds the end position until ``total``.
    """
    a = q0.reshape(-1)
    b = qf.reshape(-1)
    tb = tb.reshape(-1)
    T = T.reshape(-1)
    sig = np.sign(b - a)
    vel = sig * w.reshape(-1)
    acc = np.divide(vel, tb, out=np.zeros_like(vel), where=tb > 0)
    J = a.size
    knots = np.empty((J, 5))
    knots[:, 0] = 0.0
    knots[:, 1] = tb
    knots[:, 2] = T - tb
    knots[:, 3] = T
    knots[:, 4] = total
    c = np.zeros((J, 4, 3))
    half = 0.5 * acc * tb * tb
    c[:, 0, 0] = a
    c[:, 0, 2] = 0.5 * acc
    c[:, 1, 0] = a + half
    c[:, 1, 1] = vel
    c[:, 2, 0] = b - half
    c[:, 2, 1] = vel
    c[:, 2, 2] = -0.5 * acc
    c[:, 3, 0] = b
    return knots, c


def lspb(q0: Any, qf: Any, tf: float, *, velocity: Any = None,
         acceleration: Any = None) -> Trajectory:
    """Linear segment with parabolic blends, from ``q0`` at t = 0 to ``qf`` at ``tf``.

    Give the cruise ``velocity`` omega (then t_b = (q0 - qf + omega tf) / omega, the notes'
    formula), or the blend ``acceleration`` (then t_b = tf/2 - sqrt(tf^2/4 - |qf - q0| / a)),
    or neither: the default cruise speed is 1.5 |qf - q0| / tf, the middle of the valid range,
    which gives t_b = tf / 3.

    Parameters
    ----------
    q0, qf : float or array_like, shape (n,) (any shape, the same for both)
        Start and end positions.
    tf : float
        Duration (s), > 0.
    velocity : float or array_like, optional
        Cruise speed |omega| (or omega with the sign of the motion), scalar or per joint.
        It must lie in (|qf - q0| / tf, 2 |qf - q0| / tf]; at the upper end the profile is a
        triangle (t_b = tf / 2).
    acceleration : float or array_like, optional
        Blend acceleration magnitude, at least 4 |qf - q0| / tf^2.

    Returns
    -------
    Trajectory
        Three pieces per joint; ``.blend_time`` gives t_b (joint shape). A joint whose start
        equals its end stays still (t_b reported as 0).

    Raises
    ------
    TrajectoryError
        The velocity or acceleration is outside its valid range, or both are given.

    Examples
    --------
    Example 5.4 of the notes (30 to 70 degrees in 5 s at 10 deg/s):

    >>> traj = lspb(30.0, 70.0, 5.0, velocity=10.0)
    >>> traj.blend_time
    1.0
    >>> traj.breaks.tolist()
    [0.0, 1.0, 4.0, 5.0]
    >>> traj.coefficients.tolist()     # the pieces, time from each piece's start
    [[30.0, 0.0, 5.0], [35.0, 10.0, 0.0], [65.0, 10.0, -5.0]]
    """
    a, b, h = _checks.joints(q0, qf)
    T = _checks.duration(tf)
    shape = a.shape
    if velocity is None and acceleration is None:
        # default cruise speed 1.5 |h| / T: t_b = T/3 for every joint, one shared shape
        w0, t0 = 1.5 / T, T / 3.0
        half = 0.5 * w0 / t0
        s = _ZEROS33.copy()
        s[0, 2] = half
        s[1, 0] = s[2, 0] = 0.5 * w0 * t0
        s[2, 0] = 1.0 - s[2, 0]
        s[1, 1] = s[2, 1] = w0
        s[2, 2] = -half

        def blend_of() -> Any:
            tb = np.where(h != 0, t0, 0.0)
            return float(tb) if not shape else tb

        return _scaled(np.array([0.0, t0, T - t0, T]), s, a, h, "lspb",
                       {"blend_time": blend_of}, clean=True)
    D = np.abs(h)
    sig = np.sign(h)
    moving = D > 0
    tb: Any
    if velocity is not None and acceleration is not None:
        raise TrajectoryError("lspb takes velocity or acceleration, not both (either one "
                              "fixes the blend time)")
    if velocity is not None:
        w = _speed(velocity, shape, sig, "velocity")
        lo, hi = D / T, 2.0 * D / T
        bad = (moving & ((w <= lo) | (w > hi * (1 + 1e-12)))).reshape(-1)
        if bad.any():
            i = int(np.flatnonzero(bad)[0])
            wi, li, hi_ = w.reshape(-1)[i], lo.reshape(-1)[i], hi.reshape(-1)[i]
            why = ("t_b would exceed tf/2" if wi > hi_ else
                   "t_b would be <= 0 (infinite acceleration)")
            raise TrajectoryError(
                f"lspb velocity{_joint_label(shape, i)} is {wi:g}, outside "
                f"(|qf - q0|/tf, 2|qf - q0|/tf] = ({li:g}, {hi_:g}]: {why}")
        w = np.minimum(w, hi)
        tb = np.divide(w * T - D, w, out=np.zeros_like(D), where=moving)
    else:
        acc = _speed(acceleration, shape, sig, "acceleration")
        need = 4.0 * D / T**2
        bad = (moving & (acc < need * (1 - 1e-12))).reshape(-1)
        if bad.any():
            i = int(np.flatnonzero(bad)[0])
            raise TrajectoryError(
                f"lspb acceleration{_joint_label(shape, i)} is {acc.reshape(-1)[i]:g}, below "
                f"4|qf - q0|/tf^2 = {need.reshape(-1)[i]:g}: t_b would exceed tf/2")
        safe = np.where(moving, acc, 1.0)
        tb = np.where(moving, T / 2 - np.sqrt(np.maximum(T * T / 4 - D / safe, 0.0)), 0.0)
        w = acc * tb
    tb = np.asarray(tb, dtype=np.float64)
    blend: Any = float(tb) if tb.ndim == 0 else tb
    if moving.all() and np.all(tb == tb.reshape(-1)[0]):
        t0 = float(tb.reshape(-1)[0])
        # one normalised shape shared by every joint: s(t) with unit cruise speed / D
        omega = 1.0 / (T - t0)
        s = np.array([[0.0, 0.0, 0.5 * omega / t0],
                      [0.5 * omega * t0, omega, 0.0],
                      [1.0 - 0.5 * omega * t0, omega, -0.5 * omega / t0]])
        breaks = np.array([0.0, t0, T - t0, T])
        return _scaled(breaks, s, a, h, "lspb", {"blend_time": blend})
    # joints that do not move borrow another joint's knots, so no extra pieces appear
    tb_knots = tb.copy()
    if moving.any():
        tb_knots[~moving] = tb[moving].reshape(-1)[0]
    else:
        tb_knots[...] = T / 3.0
    Tarr = np.full(shape, T)
    knots, c = _pieces(a, b, tb_knots, np.broadcast_to(w, shape), Tarr, T)
    return _from_joint_pieces(knots[:, :4], c[:, :3], shape, "lspb", {"blend_time": blend})


def trapezoid_time(q0: Any, qf: Any, *, vmax: Any, amax: Any = None) -> np.ndarray | float:
    """Minimum time of a rest-to-rest move under velocity and acceleration limits.

    A trapezoid when the joint can reach ``vmax`` (|qf - q0| >= vmax^2 / amax):
    tf = |qf - q0| / vmax + vmax / amax; otherwise a triangle: tf = 2 sqrt(|qf - q0| / amax).
    Without ``amax`` the acceleration is unlimited: tf = |qf - q0| / vmax.

    Parameters
    ----------
    q0, qf : float or array_like
        Start and end positions.
    vmax, amax : float or array_like
        Limits (> 0), scalar or one per joint.

    Returns
    -------
    float or ndarray, joint shape

    Examples
    --------
    >>> trapezoid_time([20.0, 30.0], [40.0, 80.0], vmax=10.0).tolist()   # Fig. 5.4
    [2.0, 5.0]
    >>> trapezoid_time(0.0, 1.0, vmax=2.0, amax=1.0)                      # a triangle
    2.0
    """
    a, _, h = _checks.joints(q0, qf)
    V = _checks.positive_limit(vmax, a.shape, "vmax")
    D = np.abs(h)
    if amax is None:
        tf = D / V
    else:
        A = _checks.positive_limit(amax, a.shape, "amax")
        tf = np.where(D * A >= V * V, D / V + V / A, 2.0 * np.sqrt(D / A))
    return float(tf) if tf.ndim == 0 else tf


def _trapezoid_shape(D: np.ndarray, V: np.ndarray, A: np.ndarray | None
                     ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Blend time, cruise speed and duration of the minimum-time profile (per joint)."""
    if A is None:
        return np.zeros_like(D), V, D / V
    full = D * A >= V * V
    tb = np.where(full, V / A, np.sqrt(D / A))
    w = np.where(full, V, A * tb)
    T = np.where(full, D / V + V / A, 2.0 * tb)
    return tb, w, T


def trapezoid(q0: Any, qf: Any, *, vmax: Any, amax: Any = None,
              sync: str = "normalized") -> Trajectory:
    """Minimum-time rest-to-rest move: trapezoid or triangle velocity, one per joint.

    Parameters
    ----------
    q0, qf : float or array_like, shape (n,)
        Start and end positions.
    vmax : float or array_like
        Velocity limit (> 0), scalar or per joint.
    amax : float or array_like, optional
        Acceleration limit (> 0). Without it the acceleration is unlimited: every joint runs
        at constant speed and its velocity jumps at the ends (Figs. 5.4 and 5.5 of the notes).
    sync : {"normalized", "time", "none"}
        ``"normalized"`` (default): all joints start and stop together; each runs a scaled
        copy of one profile (a straight line in joint space) and the slowest joint sets the
        pace. ``"time"``: all joints start and stop together, each keeping its acceleration
        limit and cruising slower (the path in joint space is not straight). ``"none"``:
        every joint moves at its own maximum rate and finishes at its own time, then holds
        its end position (Fig. 5.4).

    Returns
    -------
    Trajectory
        ``.blend_time`` gives each joint's t_b.

    Examples
    --------
    The notes' two-link arm: alpha 20 -> 40 degrees, beta 30 -> 80 degrees, 10 deg/s.

    >>> free = trapezoid([20.0, 30.0], [40.0, 80.0], vmax=10.0, sync="none")
    >>> free.duration, free(1.0)[1].tolist(), free(3.0)[1].tolist()
    (5.0, [10.0, 10.0], [0.0, 10.0])
    >>> together = trapezoid([20.0, 30.0], [40.0, 80.0], vmax=10.0)
    >>> together.duration, together(1.0)[1].tolist()
    (5.0, [4.0, 10.0])
    """
    a, b, h = _checks.joints(q0, qf)
    shape = a.shape
    V = np.broadcast_to(_checks.positive_limit(vmax, shape, "vmax"), shape)
    A = None if amax is None else np.broadcast_to(
        _checks.positive_limit(amax, shape, "amax"), shape)
    if sync not in SYNC_MODES:
        raise ParameterError(f"sync must be one of {SYNC_MODES}; got {sync!r}")
    D = np.abs(h)
    moving = D > 0
    if not moving.any():
        breaks = np.array([0.0, 0.0])
        return _scaled(breaks, np.zeros((1, 1)), a, h, "trapezoid",
                       {"blend_time": 0.0 if not shape else np.zeros(shape)})
    if sync == "normalized" or a.size == 1:
        Dm = D[moving]
        Vs = float(np.min(V[moving] / Dm))
        As = None if A is None else np.array(float(np.min(A[moving] / Dm)))
        tb, w, T = (float(x) for x in _trapezoid_shape(np.array(1.0), np.array(Vs), As))
        if tb > 0:
            acc = w / tb
            s = np.array([[0.0, 0.0, 0.5 * acc],
                          [0.5 * acc * tb * tb, w, 0.0],
                          [1.0 - 0.5 * acc * tb * tb, w, -0.5 * acc]])
            breaks = np.array([0.0, tb, T - tb, T])
        else:
            s = np.array([[0.0, w]])
            breaks = np.array([0.0, T])
        blend = np.where(moving, tb, 0.0)
        return _scaled(breaks, s, a, h, "trapezoid",
                       {"blend_time": float(blend) if not shape else blend})
    tbj, wj, Tj = _trapezoid_shape(D, V, A)
    Tj = np.where(moving, Tj, 0.0)
    total = float(Tj.max())
    if sync == "time":        # stretch the faster joints: lower cruise speed, same limits
        if A is None:
            wj = np.where(moving, D / total, 0.0)
        else:
            root = np.sqrt(np.maximum(A * A * total * total - 4.0 * A * D, 0.0))
            wj = np.where(moving, 0.5 * (A * total - root), 0.0)
            tbj = np.where(moving, wj / A, 0.0)
        Tj = np.where(moving, total, 0.0)
    tbj = np.where(moving, tbj, 0.0)
    knots, c = _pieces(a, b, tbj, np.where(moving, wj, 0.0), Tj, total)
    return _from_joint_pieces(knots, c, shape, "trapezoid", {"blend_time": tbj})


__all__ = ["lspb", "trapezoid", "trapezoid_time"]

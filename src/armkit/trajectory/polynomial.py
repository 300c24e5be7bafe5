"""Third- and fifth-order polynomial segments (notes, sections 4.1 and 4.2)."""
from __future__ import annotations

from typing import Any

import numpy as np

from armkit.trajectory import _checks
from armkit.trajectory._core import Trajectory, _make, _scaled


def cubic(q0: Any, qf: Any, tf: float, *, v0: Any = 0.0, vf: Any = 0.0) -> Trajectory:
    """Third-order polynomial from ``q0`` at t = 0 to ``qf`` at ``tf``.

    theta(t) = c0 + c1 t + c2 t^2 + c3 t^3 with c0 = q0, c1 = v0,
    c2 = 3 (qf - q0) / tf^2 - (2 v0 + vf) / tf, c3 = -2 (qf - q0) / tf^3 + (v0 + vf) / tf^2.

    Parameters
    ----------
    q0, qf : float or array_like, shape (n,) (any shape, the same for both)
        Start and end positions (any unit: degrees in, degrees out).
    tf : float
        Duration (s), > 0.
    v0, vf : float or array_like, optional
        Start and end velocities (default 0), scalar or one per joint.

    Returns
    -------
    Trajectory
        ``.coefficients`` has shape ``q0.shape + (4,)``.

    Examples
    --------
    Example 5.1 of the notes (30 to 75 degrees in 5 s):

    >>> traj = cubic(30.0, 75.0, 5.0)
    >>> traj.coefficients.tolist()
    [30.0, 0.0, 5.4, -0.72]
    >>> traj([1, 2, 3, 4])[0].round(2).tolist()
    [34.68, 45.84, 59.16, 70.32]
    """
    a, _b, h = _checks.joints(q0, qf)
    T = _checks.duration(tf)
    va = _checks.per_joint(v0, a.shape, "v0")
    vb = _checks.per_joint(vf, a.shape, "vf")
    c = np.empty((1, 4, a.size))
    c[0, 0] = a.reshape(-1)
    c[0, 1] = np.reshape(va, -1)
    c[0, 2] = (3.0 * h / T**2 - (2.0 * va + vb) / T).reshape(-1)
    c[0, 3] = (-2.0 * h / T**3 + (va + vb) / T**2).reshape(-1)
    return _make(np.array([0.0, T]), c, a.shape, "cubic")


def quintic(q0: Any, qf: Any, tf: float, *, v0: Any = 0.0, vf: Any = 0.0,
            a0: Any = 0.0, af: Any = 0.0) -> Trajectory:
    """Fifth-order polynomial with position, velocity and acceleration at both ends.

    Parameters
    ----------
    q0, qf : float or array_like, shape (n,) (any shape, the same for both)
        Start and end positions.
    tf : float
        Duration (s), > 0.
    v0, vf, a0, af : float or array_like, optional
        Boundary velocities and accelerations (default 0), scalar or one per joint.

    Returns
    -------
    Trajectory
        ``.coefficients`` has shape ``q0.shape + (6,)``.

    Examples
    --------
    Example 5.3 of the notes (Example 5.1 with 5 deg/s^2 at the start, -5 at the end):

    >>> traj = quintic(30.0, 75.0, 5.0, a0=5.0, af=-5.0)
    >>> traj.coefficients.round(4).tolist()
    [30.0, 0.0, 2.5, 1.6, -0.58, 0.0464]
    """
    a, _b, h = _checks.joints(q0, qf)
    T = _checks.duration(tf)
    shape = a.shape
    va = _checks.per_joint(v0, shape, "v0")
    vb = _checks.per_joint(vf, shape, "vf")
    aa = _checks.per_joint(a0, shape, "a0")
    ab = _checks.per_joint(af, shape, "af")
    T2 = T * T
    if (type(va) is float and type(vb) is float and type(aa) is float
                     and type(ab) is float and va == vb == aa == ab == 0.0):
        # rest to rest: every joint follows q0 + h s(t), s = 10 u^3 - 15 u^4 + 6 u^5
        s = np.array([[0.0, 0.0, 0.0, 10.0 / (T2 * T), -15.0 / (T2 * T2), 6.0 / (T2 * T2 * T)]])
        return _scaled(np.array([0.0, T]), s, a, h, "quintic")
    c = np.empty((1, 6, a.size))
    c[0, 0] = a.reshape(-1)
    c[0, 1] = np.reshape(va, -1)
    c[0, 2] = np.reshape(0.5 * aa, -1)
    c[0, 3] = ((20.0 * h - (8.0 * vb + 12.0 * va) * T - (3.0 * aa - ab) * T2)
               / (2.0 * T2 * T)).reshape(-1)
    c[0, 4] = ((-30.0 * h + (14.0 * vb + 16.0 * va) * T + (3.0 * aa - 2.0 * ab) * T2)
               / (2.0 * T2 * T2)).reshape(-1)
    c[0, 5] = ((12.0 * h - 6.0 * (vb + va) * T + (ab - aa) * T2)
               / (2.0 * T2 * T2 * T)).reshape(-1)
    return _make(np.array([0.0, T]), c, shape, "quintic")


def cubic_time(q0: Any, qf: Any, *, amax: Any, vmax: Any = None) -> np.ndarray | float:
    """Shortest duration of a rest-to-rest cubic under an acceleration limit.

    The cubic's largest acceleration is |6 (qf - q0) / tf^2| (at both ends), so
    tf = sqrt(6 |qf - q0| / amax). With ``vmax`` also given, the peak velocity
    1.5 |qf - q0| / tf must stay below it too.

    Parameters
    ----------
    q0, qf : float or array_like
        Start and end positions.
    amax : float or array_like
        Acceleration limit (> 0), scalar or one per joint.
    vmax : float or array_like, optional
        Velocity limit (> 0).

    Returns
    -------
    float or ndarray, joint shape
        The shortest tf of each joint (0 for a joint that does not move). For joints moving
        together use the largest.

    Examples
    --------
    >>> round(cubic_time(30.0, 75.0, amax=10.8), 6)    # Example 5.1 peaks at 10.8 deg/s^2
    5.0
    """
    a, b, h = _checks.joints(q0, qf)
    acc = _checks.positive_limit(amax, a.shape, "amax")
    h = np.abs(b - a)
    tf = np.sqrt(6.0 * h / acc)
    if vmax is not None:
        vel = _checks.positive_limit(vmax, a.shape, "vmax")
        tf = np.maximum(tf, 1.5 * h / vel)
    return float(tf) if tf.ndim == 0 else tf


__all__ = ["cubic", "cubic_time", "quintic"]

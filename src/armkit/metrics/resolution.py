"""Resolution and accuracy by formula (Lecture 6, section 3 of the notes).

Every function works on plain numbers or on numpy arrays (broadcast); a scalar in gives a
Python float out. Units follow the inputs: a stroke in metres gives metres per count, an
angle in radians gives radians per count.

>>> control_resolution(1.0, 8)          # a 1 m stroke through an 8-bit controller
0.00390625
>>> spatial_resolution(0.00390625, 0.0005)
0.00690625
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from armkit.errors import ParameterError

#: the largest bit count accepted (2**bits stays exact in float64 well beyond this)
MAX_BITS = 64


def _out(x: np.ndarray) -> Any:
    return float(x) if x.ndim == 0 else x


def check_bits(bits: object, what: str = "bits") -> np.ndarray:
    """Bits as an int64 array (each a whole number from 0 to :data:`MAX_BITS`)."""
    if isinstance(bits, (bool, np.bool_)):
        raise ParameterError(f"{what}: expected a whole number of bits, got {bits!r}")
    try:
        a = np.asarray(bits, dtype=np.float64)
    except (TypeError, ValueError):
        raise ParameterError(f"{what}: expected a whole number of bits, got {bits!r}") from None
    if a.dtype == object or not np.isfinite(a).all() or np.any(a != np.round(a)) or \
            np.any(a < 0) or np.any(a > MAX_BITS):
        raise ParameterError(f"{what}: expected whole numbers from 0 to {MAX_BITS}, got "
                             f"{np.asarray(bits).tolist()!r}")
    return a.astype(np.int64)


def _nonneg(x: object, what: str, *, positive: bool = False) -> np.ndarray:
    try:
        a = np.asarray(x, dtype=np.float64)
    except (TypeError, ValueError):
        raise ParameterError(f"{what}: expected a number, got {x!r}") from None
    bad = (a <= 0) if positive else (a < 0)
    if not np.isfinite(a).all() or np.any(bad):
        kind = "positive" if positive else "non-negative"
        raise ParameterError(f"{what}: expected a finite {kind} number, got {a.tolist()!r}")
    return a


def addressable_points(bits: object) -> Any:
    """The number of addressable points (increments) of a k-bit control memory, i = 2**k.

    >>> addressable_points(12)
    4096
    >>> addressable_points([8, 10]).tolist()
    [256, 1024]
    """
    k = check_bits(bits)
    i = np.left_shift(np.int64(1), k) if np.all(k < 63) else 2.0 ** k
    return int(i) if k.ndim == 0 else i


def control_resolution(stroke: object, bits: object) -> Any:
    """Control resolution of a prismatic joint, R_t = S / 2**k (same unit as the stroke).

    Parameters
    ----------
    stroke : float or array_like
        S, the range of travel (m).
    bits : int or array_like of int
        k, the bits of the control memory.

    >>> control_resolution(0.5, 10) * 1e3   # mm per count of a 0.5 m stroke, 10 bits
    0.48828125
    """
    s = _nonneg(stroke, "stroke")
    k = check_bits(bits)
    return _out(s / 2.0 ** k)


def angular_resolution(bits: object, *, slots: object = 1, gear_ratio: object = 1.0,
                       range: object = None) -> Any:  # noqa: A002 (the INTERFACE name)
    """Angular control resolution of a revolute joint (radians per count).

    A_c = 2 pi / (n 2**k) for an encoder disc with n slots on the joint shaft;
    2 pi / (n z 2**k) through a z:1 gear reduction (encoder on the motor side);
    phi / 2**k for a partial rotation phi (``range``, radians; ``slots`` and
    ``gear_ratio`` are then not used and must keep their defaults).

    >>> round(math.degrees(angular_resolution(8)), 6)        # 360 / 256
    1.40625
    >>> round(math.degrees(angular_resolution(8, slots=4, gear_ratio=10)), 6)
    0.035156
    >>> round(math.degrees(angular_resolution(8, range=math.radians(270))), 6)
    1.054688
    """
    k = check_bits(bits)
    if range is not None:
        if not (np.all(np.asarray(slots) == 1) and np.all(np.asarray(gear_ratio) == 1.0)):
            raise ParameterError("angular_resolution: give either range (a partial rotation) "
                                 "or slots/gear_ratio, not both")
        phi = _nonneg(range, "range", positive=True)
        return _out(phi / 2.0 ** k)
    n = _nonneg(slots, "slots", positive=True)
    if np.any(n != np.round(n)):
        raise ParameterError(f"slots: expected a whole number of slots, got {n.tolist()!r}")
    z = _nonneg(gear_ratio, "gear_ratio", positive=True)
    return _out(2.0 * np.pi / (n * z * 2.0 ** k))


def spatial_resolution(control_resolution: object, sigma: object) -> Any:
    """Spatial resolution R_s = R_t + 6 sigma: the control resolution widened by the
    +-3 sigma spread of the mechanical errors (same unit as both inputs).

    >>> spatial_resolution(0.001, 0.0001)
    0.0016
    """
    rt = _nonneg(control_resolution, "control_resolution")
    s = _nonneg(sigma, "sigma")
    return _out(rt + 6.0 * s)


def accuracy_bound(control_resolution: object) -> Any:
    """The best accuracy when the mechanical errors are neglected: control resolution / 2
    (a target between two addressable points is at most half a step from one of them).

    >>> accuracy_bound(0.004)
    0.002
    """
    rt = _nonneg(control_resolution, "control_resolution")
    return _out(rt / 2.0)


@dataclass(frozen=True)
class CylindricalResolution:
    """Resolution of a cylindrical robot's grid element at radius R (lengths in the unit of
    ``dr``; ``dphi`` in radians).

    Attributes
    ----------
    radial : float
        dr.
    angular : float
        R dphi, the arc of one angular count at radius R (the worst at the outer reach, the
        best, r dphi, at the inner one).
    horizontal : float
        sqrt(dr^2 + (R dphi)^2).
    vertical : float
        dz.
    total : float
        dT = sqrt(dr^2 + (R dphi)^2 + dz^2).
    """

    radial: float
    angular: float
    horizontal: float
    vertical: float
    total: float


def cylindrical_resolution(dr: float, dphi: float, dz: float, R: float) -> CylindricalResolution:
    """The notes' resolution of a cylindrical robot at radius R.

    >>> res = cylindrical_resolution(0.001, math.radians(0.1), 0.002, 0.8)
    >>> round(res.angular * 1e3, 4), round(res.horizontal * 1e3, 4), round(res.total * 1e3, 4)
    (1.3963, 1.7174, 2.6362)
    """
    vals = [float(_nonneg(v, name)) for v, name in
            ((dr, "dr"), (dphi, "dphi"), (dz, "dz"), (R, "R"))]
    dr_, dphi_, dz_, R_ = vals
    ang = R_ * dphi_
    return CylindricalResolution(radial=dr_, angular=ang, horizontal=math.hypot(dr_, ang),
                                 vertical=dz_, total=math.sqrt(dr_ ** 2 + ang ** 2 + dz_ ** 2))


__all__ = ["addressable_points", "control_resolution", "angular_resolution",
           "spatial_resolution", "accuracy_bound", "cylindrical_resolution",
           "CylindricalResolution"]

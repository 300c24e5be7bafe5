"""Input checks shared by the trajectory builders (validate once, at the public boundary)."""
from __future__ import annotations

import math
from typing import Any

import numpy as np

from armkit.errors import NonFiniteError, ParameterError, ShapeError
from armkit.spatial import real_array


def joints(q0: Any, qf: Any) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Start, end (float64 arrays of one shape, scalar or any) and the displacement qf - q0."""
    a = real_array(q0, "q0")
    b = real_array(qf, "qf")
    if a.shape != b.shape:
        raise ShapeError(
            f"q0 and qf must have the same shape (one entry per joint); got q0 of shape "
            f"{a.shape} and qf of shape {b.shape}")
    h = b - a
    # NaN or infinity anywhere in a or b shows in the sum (a plain-float sum for a few
    # joints: cheaper than the array reduction)
    if not math.isfinite(sum(h.tolist()) if h.ndim == 1 and h.size <= 64 else float(h.sum())):
        raise NonFiniteError(f"q0 and qf must be finite; got q0={a.tolist()}, qf={b.tolist()}")
    return a, b, h


def per_joint(value: Any, shape: tuple[int, ...], name: str) -> Any:
    """A scalar (returned as a float) or an array of the joints' shape (float64)."""
    if type(value) is float or type(value) is int:
        if not math.isfinite(value):
            raise NonFiniteError(f"{name} must be finite; got {value}")
        return float(value)
    v = real_array(value, name)
    if v.shape != shape:
        try:
            v = np.broadcast_to(v, shape)
        except ValueError:
            raise ShapeError(
                f"{name} must be a scalar or have the joints' shape {shape}; "
                f"got shape {v.shape}") from None
    if not math.isfinite(float(v.sum())):
        raise NonFiniteError(f"{name} must be finite; got {v.tolist()}")
    return v


def positive_limit(value: Any, shape: tuple[int, ...], name: str) -> Any:
    """A strictly positive finite limit: a float, or an array of the joints' shape."""
    if value is None:
        raise ParameterError(f"{name} is required (a positive number or one per joint)")
    v = per_joint(value, shape, name)
    if type(v) is float:
        if not v > 0:
            raise ParameterError(f"{name} must be > 0; got {v}")
        return v
    if not np.all(v > 0):
        raise ParameterError(f"{name} must be > 0; got {v.tolist()}")
    return v


def duration(tf: Any, name: str = "tf") -> float:
    """A finite, strictly positive duration (scalar)."""
    try:
        value = float(tf)
    except (TypeError, ValueError):
        raise ParameterError(f"{name} must be a positive number of seconds; got {tf!r}") from None
    if not math.isfinite(value):
        raise NonFiniteError(f"{name} must be finite; got {value}")
    if value <= 0.0:
        raise ParameterError(f"{name} must be > 0; got {value}")
    return value


def limit_list(value: Any, shape: tuple[int, ...], name: str) -> list[float]:
    """A strictly positive finite limit per joint, as a flat list of floats (fast for few
    joints)."""
    n = math.prod(shape)
    if type(value) is float or type(value) is int:
        v = float(value)
        if not (0.0 < v < math.inf):
            raise ParameterError(f"{name} must be a finite number > 0; got {value}")
        return [v] * n
    if value is None:
        raise ParameterError(f"{name} is required (a positive number or one per joint)")
    arr = real_array(value, name)
    if arr.shape != shape:
        try:
            arr = np.broadcast_to(arr, shape)
        except ValueError:
            raise ShapeError(f"{name} must be a scalar or have the joints' shape {shape}; "
                             f"got shape {arr.shape}") from None
    out = arr.reshape(-1).tolist()
    if not all(0.0 < x < math.inf for x in out):
        raise ParameterError(f"{name} must be finite and > 0; got {out}")
    return out

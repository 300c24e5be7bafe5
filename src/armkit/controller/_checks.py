"""Small checks and helpers shared by the controller's operations (private)."""
from __future__ import annotations

import functools
import math
from collections.abc import Callable
from typing import Any

import numpy as np

from armkit.errors import ControllerFault, ParameterError
from armkit.spatial import check_transform

MIN_PERCENT = 1e-3           # smallest speed / acceleration percentage accepted


def _transform(T: object, name: str) -> np.ndarray:
    """A (4, 4) rigid transform, checked cheaply (shape, finite, bottom row, R^T R = I)."""
    a = np.asarray(T, dtype=np.float64)
    if a.shape == (4, 4) and np.isfinite(a).all():
        R = a[:3, :3]
        if (abs(a[3, 0]) + abs(a[3, 1]) + abs(a[3, 2]) + abs(a[3, 3] - 1.0) < 1e-9
                and np.abs(R.T @ R - _I3).max() < 1e-6 and np.linalg.det(R) > 0):
            return a
    return check_transform(a, name)           # raises with its detailed message


_I3 = np.eye(3)


def _logs_faults(fn: Callable[..., Any]) -> Callable[..., Any]:
    """Log a ControllerFault raised by a public operation (once), then let it propagate."""

    @functools.wraps(fn)
    def wrapper(self: Any, *args: Any, **kwargs: Any) -> Any:
        try:
            return fn(self, *args, **kwargs)
        except ControllerFault as fault:
            if not getattr(fault, "_armkit_logged", False):
                self._log(f"fault ({fault.kind}): {fault.reason}")
                fault._armkit_logged = True  # type: ignore[attr-defined]
            raise

    return wrapper


def _actuation(default: float, seconds: float | None) -> float:
    """The time (s) of an immediate gripper action: ``seconds`` if given (>= 0)."""
    if seconds is None:
        return default
    s = float(seconds)
    if not (math.isfinite(s) and s >= 0):
        raise ParameterError(f"gripper: expected a time >= 0 (s), got {seconds!r}")
    return s


def _percent(value: object, name: str, *, upper: float | None = None) -> float:
    try:
        v = float(value)  # type: ignore[arg-type]
    except (TypeError, ValueError):
        raise ParameterError(f"{name}: expected a number (percent), got {value!r}") from None
    if 0 < v < MIN_PERCENT:
        raise ParameterError(f"{name}: expected a percentage of at least {MIN_PERCENT:g}, "
                             f"got {value!r}")
    if not math.isfinite(v) or v <= 0 or (upper is not None and v > upper):
        rng = f"in (0, {upper:g}]" if upper is not None else "> 0"
        raise ParameterError(f"{name}: expected a percentage {rng}, got {value!r}")
    return v

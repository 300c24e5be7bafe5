"""Validation of joint vectors at the public boundary (private)."""
from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from armkit.errors import NonFiniteError, ShapeError
from armkit.spatial import real_array

if TYPE_CHECKING:  # pragma: no cover
    from armkit.model.robot import Robot


def check_q(robot: "Robot", q: object, name: str = "q") -> np.ndarray:
    """q as float64 of shape (n,) or (N, n), finite; raise ShapeError / NonFiniteError."""
    try:
        a = real_array(q, name)
    except ShapeError:
        raise ShapeError(f"{name}: expected {robot.n} joint values for {robot.name}, got "
                         f"{q!r}") from None
    if a.ndim not in (1, 2) or a.shape[-1] != robot.n:
        raise ShapeError(f"{name}: expected shape ({robot.n},) or (N, {robot.n}) for "
                         f"{robot.name}, got shape {a.shape}")
    if not np.isfinite(a).all():
        raise NonFiniteError(f"{name}: expected finite joint values, got {a.tolist()}")
    return a


def nonfinite(name: str, q: object) -> NonFiniteError:
    """The error for a joint vector holding NaN or infinity."""
    return NonFiniteError(f"{name}: expected finite joint values, got "
                          f"{np.asarray(q).tolist()}")

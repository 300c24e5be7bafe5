"""Boundary checks shared by the spatial functions (private)."""
from __future__ import annotations

import numpy as np

from armkit.errors import NonFiniteError, ShapeError


def as_array(x: object, name: str, tail: tuple[int, ...]) -> np.ndarray:
    """Return ``x`` as a float64 array whose trailing shape is ``tail``; raise otherwise."""
    a = np.asarray(x, dtype=np.float64)
    if a.shape[a.ndim - len(tail):] != tail or a.ndim < len(tail):
        want = "(..., " + ", ".join(map(str, tail)) + ")"
        raise ShapeError(f"{name}: expected an array of shape {want}, got shape {a.shape}")
    if not np.isfinite(a).all():
        raise NonFiniteError(f"{name}: expected finite numbers, got NaN or infinity")
    return a


def as_angles(x: object, name: str) -> np.ndarray:
    """Return ``x`` as a finite float64 array of any shape."""
    a = np.asarray(x, dtype=np.float64)
    if not np.isfinite(a).all():
        raise NonFiniteError(f"{name}: expected finite angles, got NaN or infinity")
    return a

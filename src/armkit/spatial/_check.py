"""Boundary checks shared by the spatial functions (private)."""
from __future__ import annotations

import numpy as np

from armkit.errors import NonFiniteError, ParameterError, ShapeError

_F64 = np.dtype(np.float64)


def real_array(x: object, name: str, *, copy: bool = False) -> np.ndarray:
    """``x`` as a float64 array: numbers only, and real ones. A complex value is an error,
    not silently cut to its real part (numpy's cast would only warn); anything that is not
    numbers is a ShapeError naming ``name``.

    >>> real_array([1, 2.5], "q").tolist()
    [1.0, 2.5]
    >>> real_array([1 + 2j, 0], "q")
    Traceback (most recent call last):
    ...
    armkit.errors.ParameterError: q: expected real numbers, got complex values [(1+2j), 0j]
    """
    if type(x) is np.ndarray and x.dtype == _F64:
        return x.copy() if copy else x
    try:
        a = np.array(x, copy=True) if copy else np.asarray(x)
    except (TypeError, ValueError):
        raise ShapeError(f"{name}: expected numbers, got {x!r}") from None
    if a.dtype.kind == "c":
        raise ParameterError(f"{name}: expected real numbers, got complex values "
                             f"{a.tolist()}")
    try:
        return a.astype(np.float64, copy=False)
    except (TypeError, ValueError):
        raise ShapeError(f"{name}: expected numbers, got {x!r}") from None


def as_array(x: object, name: str, tail: tuple[int, ...]) -> np.ndarray:
    """Return ``x`` as a float64 array whose trailing shape is ``tail``; raise otherwise."""
    a = real_array(x, name)
    if a.shape[a.ndim - len(tail):] != tail or a.ndim < len(tail):
        want = "(..., " + ", ".join(map(str, tail)) + ")"
        raise ShapeError(f"{name}: expected an array of shape {want}, got shape {a.shape}")
    if not np.isfinite(a).all():
        raise NonFiniteError(f"{name}: expected finite numbers, got NaN or infinity")
    return a


def as_angles(x: object, name: str) -> np.ndarray:
    """Return ``x`` as a finite float64 array of any shape."""
    a = real_array(x, name)
    if not np.isfinite(a).all():
        raise NonFiniteError(f"{name}: expected finite angles, got NaN or infinity")
    return a

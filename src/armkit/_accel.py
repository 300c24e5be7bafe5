"""The one shim between armkit and its compiled kernels (numba), private.

``njit`` compiles with numba (cached on disk) when numba is installed and the environment
variable ``ARMKIT_NO_NUMBA`` is not set; otherwise it returns the plain Python function, so
every kernel also runs (slowly) as pure Python/numpy. ``prange`` falls back to ``range``.
"""
from __future__ import annotations

import os
from typing import Any, Callable

ENABLED = False
prange: Any = range

if not os.environ.get("ARMKIT_NO_NUMBA"):
    try:
        import numba as _numba

        ENABLED = True
        prange = _numba.prange
    except ImportError:  # pragma: no cover - exercised on machines without numba
        ENABLED = False


def njit(*args: Any, **kwargs: Any) -> Callable[..., Any]:
    """``numba.njit(cache=True, ...)`` when available, else the identity decorator."""
    if ENABLED:
        kwargs.setdefault("cache", True)
        kwargs.setdefault("nogil", True)
        return _numba.njit(*args, **kwargs)
    if args and callable(args[0]):
        return args[0]
    return lambda f: f

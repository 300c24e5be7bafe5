"""The compile options shared by the dynamics kernels (private).

Kernels go through :mod:`armkit._accel` (numba, cached; plain Python with
``ARMKIT_NO_NUMBA=1``). ``inner`` compiles helpers called from other kernels, ``entry``
the entry points, with explicit signatures so that anything that is not a C-contiguous
float64 array is refused at once (the public wrappers then take the checking path).
"""
from __future__ import annotations

from typing import Any

from armkit._accel import njit

V = "float64[::1]"
M2 = "float64[:, ::1]"
#: FMA contraction and reassociation only: no "nnan"/"ninf", the finiteness checks must stay
FM = {"contract", "reassoc", "nsz", "arcp"}
inner = njit(fastmath=FM, error_model="numpy")
SC = 17  # scratch columns per link for _crba (and _fd)
NS = 9  # scratch columns per link for _rne: ct, st, d, F (3), N (3)


def entry(sig: str, parallel: bool = False) -> Any:
    """Decorator for a compiled entry point with signature ``sig``."""
    return njit(sig, fastmath=FM, error_model="numpy", parallel=parallel)

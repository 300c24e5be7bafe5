"""Forward kinematics: A matrices, T = base . A1 ... An . tool, link frames; batched.

>>> import numpy as np
>>> from armkit.models import get
>>> r = get("planar2")
>>> fk(r, [0.0, 0.0])[:3, 3]
array([2., 0., 0.])
>>> fk(r, np.zeros((5, 2))).shape
(5, 4, 4)
"""
from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np

from armkit.errors import ParameterError, ShapeError
from armkit.kinematics.check import check_q, nonfinite
from armkit.spatial import real_array

if TYPE_CHECKING:  # pragma: no cover
    from armkit.model.robot import Robot

_F64 = np.dtype(np.float64)


def fk(robot: "Robot", q: object) -> np.ndarray:
    """T = base . A1(q1) ... An(qn) . tool.

    Parameters
    ----------
    q : array_like, shape (n,) or (N, n)

    Returns
    -------
    ndarray, shape (4, 4) or (N, 4, 4)

    Raises
    ------
    ShapeError
        q is not n joint values (or N rows of them).
    NonFiniteError
        q holds NaN or infinity.

    Notes
    -----
    Compiled with numba (kernels cached on disk, numba imported on the first call, a
    threaded kernel for batches of ``_fk_kernels.PARALLEL_MIN`` or more); with
    ``ARMKIT_NO_NUMBA=1`` the same results come from vectorised numpy.

    Examples
    --------
    >>> from armkit.models import get
    >>> puma = get("puma560")
    >>> fk(puma, np.zeros(6))[:3, 3].round(4)
    array([ 0.4521, -0.15  ,  1.1036])
    >>> fk(puma, np.zeros((3, 6))).shape
    (3, 4, 4)
    """
    # hot path: a few type tests, one allocation, one compiled call. The length and
    # finiteness checks are fused into the kernel, which returns 0 when q was valid; any
    # other case (and the path without numba, whose stand-in kernel returns NO_KERNEL)
    # goes to _fk_checked.
    P = robot.compiled.fk_packed
    if type(q) is not _NDARRAY or (q.dtype is not _F64 and q.dtype != _F64):
        q = _as_q(robot, q)
    if q.ndim == 1:
        out = _EMPTY(_SHAPE44)
        try:
            status = _ONE(q, P, out)
        except TypeError:  # not C-contiguous: the kernel is compiled for that only
            status = _ONE(np.ascontiguousarray(q), P, out)
        if not status:
            return out
    elif q.ndim == 2:
        out = _EMPTY((q.shape[0], 4, 4))
        kernel = _SERIAL if q.shape[0] < _PARALLEL_MIN else _parallel()
        if not q.flags.c_contiguous:  # a failed typed dispatch costs ~0.3 ms: avoid it
            q = np.ascontiguousarray(q)
        try:
            status = kernel(q, P, out)
        except TypeError:
            status = kernel(np.ascontiguousarray(q), P, out)
        if not status:
            return out
    return _fk_checked(robot, q)


# --- private helpers of fk: lazy kernel loading, packed parameters, numpy path ----------
def _load_kernels(q: np.ndarray, P: np.ndarray, out: np.ndarray) -> int:
    """Stand-in for the kernels until the first call: import numba and the kernels (or,
    without numba, put :func:`_no_kernel` in their place)."""
    global _ONE, _SERIAL, _PARALLEL_MIN
    from armkit import _accel

    if not _accel.ENABLED:
        _ONE = _SERIAL = _no_kernel
        return NO_KERNEL
    from armkit.kinematics import _fk_kernels as K

    _ONE, _SERIAL, _PARALLEL_MIN = K.fk_one, K.fk_serial, K.PARALLEL_MIN
    return int(K.fk_one(q, P, out) if q.ndim == 1 else K.fk_serial(q, P, out))


#: the status of the stand-in kernel without numba (the kernels' own codes are 0, 1, 2)
NO_KERNEL = 3


def _no_kernel(q: np.ndarray, P: np.ndarray, out: np.ndarray) -> int:
    """The kernels' place without numba: always sends fk to the numpy path."""
    return NO_KERNEL


_NDARRAY, _EMPTY, _SHAPE44 = np.ndarray, np.empty, (4, 4)
_ONE: Any = _load_kernels
_SERIAL: Any = _load_kernels
_PARALLEL_MIN = 1 << 62  # until the kernels are loaded
#: [True] once the compiled kernels are loaded, [False] without numba, [] before
_ENABLED: list[bool] = []


def _kernels_enabled() -> bool:
    """True when the compiled kernels run (numba imported on the first call)."""
    if not _ENABLED:
        from armkit import _accel

        _ENABLED.append(_accel.ENABLED)
    return _ENABLED[0]


def _parallel() -> Any:
    from armkit.kinematics import _fk_kernels as K

    return K.fk_parallel()


def _as_q(robot: Robot, q: object) -> np.ndarray:
    try:
        return real_array(q, "q")
    except ShapeError:
        raise ShapeError(f"q: expected {robot.n} joint values for {robot.name}, got "
                         f"{q!r}") from None


def _fk_checked(robot: Robot, q: np.ndarray) -> np.ndarray:
    """fk in vectorised numpy after the full checks: the path without numba, and the one
    that raises ShapeError / NonFiniteError for what the kernels rejected."""
    q = check_q(robot, q)
    A = link_matrices(robot, q)
    T = np.broadcast_to(robot.base, q.shape[:-1] + (4, 4))
    for i in range(robot.n):
        T = T @ A[..., i, :, :]
    return T @ robot.tool


def link_matrices(robot: "Robot", q: np.ndarray) -> np.ndarray:
    """A_i(q_i) for every link: q (..., n) -> (..., n, 4, 4) (vectorised numpy)."""
    p = robot.compiled
    th = np.where(p.prismatic > 0.5, p.theta, p.theta + q + p.offset)
    dd = np.where(p.prismatic > 0.5, p.d + q + p.offset, p.d)
    ct, st = np.cos(th), np.sin(th)
    ca = np.broadcast_to(p.ca, th.shape)
    sa = np.broadcast_to(p.sa, th.shape)
    a = np.broadcast_to(p.a, th.shape)
    A = np.zeros(th.shape + (4, 4))
    if p.modified:
        A[..., 0, 0], A[..., 0, 1], A[..., 0, 3] = ct, -st, a
        A[..., 1, 0], A[..., 1, 1], A[..., 1, 2], A[..., 1, 3] = st * ca, ct * ca, -sa, -sa * dd
        A[..., 2, 0], A[..., 2, 1], A[..., 2, 2], A[..., 2, 3] = st * sa, ct * sa, ca, ca * dd
    else:
        A[..., 0, 0], A[..., 0, 1], A[..., 0, 2], A[..., 0, 3] = ct, -st * ca, st * sa, a * ct
        A[..., 1, 0], A[..., 1, 1], A[..., 1, 2], A[..., 1, 3] = st, ct * ca, -ct * sa, a * st
        A[..., 2, 1], A[..., 2, 2], A[..., 2, 3] = sa, ca, dd
    A[..., 3, 3] = 1.0
    return A


def link_transform(robot: "Robot", i: int, qi: float) -> np.ndarray:
    """Link i's A matrix (i = 1..n, as in the notes) at joint value qi; shape (4, 4)."""
    if not isinstance(i, (int, np.integer)) or not 1 <= i <= robot.n:
        raise ParameterError(f"link index must be an integer from 1 to {robot.n}, got {i!r}")
    try:
        v = float(qi)  # type: ignore[arg-type]
    except (TypeError, ValueError):
        raise ShapeError(f"qi: expected one joint value, got {qi!r}") from None
    if not np.isfinite(v):
        raise nonfinite("qi", v)
    q = np.zeros(robot.n)
    q[i - 1] = v
    return link_matrices(robot, q)[i - 1]


def link_poses(robot: "Robot", q: object) -> np.ndarray:
    """The base frame then the frame of each link: (n + 1, 4, 4), or (N, n + 1, 4, 4).

    The tool transform is not applied (the last entry is base . A1 ... An).

    Notes
    -----
    Compiled with numba (the kernel is imported on the first call); with
    ``ARMKIT_NO_NUMBA=1`` the same frames come from vectorised numpy.

    Examples
    --------
    >>> from armkit.models import get
    >>> puma = get("puma560")
    >>> F = link_poses(puma, np.zeros((2, 6)))
    >>> F.shape, bool(np.allclose(F[0, -1] @ puma.tool, fk(puma, np.zeros(6))))
    ((2, 7, 4, 4), True)
    """
    if _kernels_enabled():
        P = robot.compiled.fk_packed
        a = q if type(q) is _NDARRAY and q.dtype is _F64 else _as_q(robot, q)
        if 1 <= a.ndim <= 2 and a.shape[-1] == robot.n:
            a2 = a if a.ndim == 2 and a.flags.c_contiguous else \
                np.ascontiguousarray(a.reshape(-1, robot.n))
            out = _EMPTY((a2.shape[0], robot.n + 1, 4, 4))
            if not _frames_kernel()(a2, P, out):
                return out if a.ndim == 2 else out[0]
    a = check_q(robot, q)           # raises for a wrong shape or non-finite values
    A = link_matrices(robot, a)
    out = np.empty(a.shape[:-1] + (robot.n + 1, 4, 4))
    out[..., 0, :, :] = robot.base
    for i in range(robot.n):
        out[..., i + 1, :, :] = out[..., i, :, :] @ A[..., i, :, :]
    return out


_FRAMES: list[Any] = [None]


def _frames_kernel() -> Any:
    """link_poses' compiled kernel, imported on first use."""
    k = _FRAMES[0]
    if k is None:
        from armkit.kinematics._link_kernels import link_frames as k

        _FRAMES[0] = k
    return k

"""Inverse and forward dynamics, mass matrix, Coriolis matrix and gravity torque.

Every function takes a single state (q of shape (n,)) or a batch (q of shape (N, n)) and
returns float64 arrays; they run compiled kernels (recursive Newton-Euler and composite
rigid bodies, see :mod:`armkit.dynamics._kernels`) with the input checks fused in.

The joint torque of a row with motor data follows Corke's toolbox::

    tau = tau_rigid(q, qd, qdd) + G^2 Jm qdd + G^2 B qd + |G| Tc(sign qd)

with ``Tc[0]`` for qd > 0, ``Tc[1]`` (negative) for qd < 0 and nothing at qd = 0, so that
``gravity_torque(q) == inverse_dynamics(q, 0, 0)``. ``friction=False`` drops the viscous and
Coulomb terms, ``motor_inertia=False`` the G^2 Jm term. ``payload`` (a
:class:`~armkit.dynamics.Payload`, a mass, or ``(mass, com)`` with com in the tool frame) is
carried rigidly at the tool. ``gravity`` (m/s^2) is given in the world frame (the frame the
robot's base transform is expressed in); None means ``robot.gravity``.

>>> import numpy as np
>>> from armkit.models import get
>>> r = get("planar2")                       # 1 kg, 1 m rods, gravity along -y
>>> inverse_dynamics(r, [0.0, 0.0], [0.0, 0.0], [0.0, 0.0]).round(6)   # holding it level
array([19.62 ,  4.905])
>>> mass_matrix(r, [0.0, 0.0]).round(6)
array([[2.666667, 0.833333],
       [0.833333, 0.333333]])
"""
from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np

from armkit import _accel
from armkit.dynamics import _kernels as K
from armkit.dynamics._params import params
from armkit.errors import NonFiniteError, ParameterError, ShapeError
from armkit.spatial import real_array

if TYPE_CHECKING:  # pragma: no cover
    from armkit.model.robot import Robot

#: exceptions that send a call from the compiled fast path to the checking slow path
_SLOW = (TypeError, AttributeError, IndexError, ValueError)

__all__ = [
    "coriolis",
    "forward_dynamics",
    "gravity_torque",
    "inverse_dynamics",
    "mass_matrix",
]


def _states(robot: Robot, names: Sequence[str], values: Sequence[object]) -> list[np.ndarray]:
    """Validate joint-space arrays: each (n,) or (N, n), finite; broadcast to one shape."""
    n = robot.n
    arrs = []
    for name, v in zip(names, values):
        try:
            a = np.ascontiguousarray(real_array(v, name, copy=True))
        except ShapeError:
            raise ShapeError(f"{name}: expected {n} numbers per state for {robot.name}, got "
                             f"{v!r}") from None
        if a.ndim not in (1, 2) or a.shape[-1] != n:
            raise ShapeError(f"{name}: expected shape ({n},) or (N, {n}) for {robot.name}, "
                             f"got shape {a.shape}")
        if not np.isfinite(a).all():
            raise NonFiniteError(f"{name}: expected finite values, got {a.tolist()}")
        arrs.append(a)
    lead = {a.shape[0] for a in arrs if a.ndim == 2}
    if len(lead) > 1:
        raise ShapeError(f"{', '.join(names)}: expected batches of one size N (or single "
                         f"states), got shapes {[a.shape for a in arrs]}")
    if lead:
        N = lead.pop()
        arrs = [a if a.ndim == 2 else np.broadcast_to(a, (N, n)).copy() for a in arrs]
    return arrs


_empty = np.empty
_F64 = np.dtype(np.float64)
# the one-state kernels called without numba's type dispatch (armkit._accel.direct): the
# hot paths pass them only float64 1-D ndarrays (the kernels check lengths and strides);
# a true status (K.TOO_LONG: too many links for their stack scratch) sends the call to
# the kernel's heap twin
_GRAV_ONE = _accel.direct(K.grav_one)
_MASS_ONE = _accel.direct(K.mass_one)
_RNE_ONE = _accel.direct(K.rne_one)
_FD_ONE = _accel.direct(K.fd_one)


def _rne1(q: object, qd: object, qdd: object, P: np.ndarray, out: np.ndarray) -> None:
    if K.rne_one(q, qd, qdd, P, out):
        K.rne_heap(q, qd, qdd, P, out)


def _grav1(q: object, P: np.ndarray, out: np.ndarray) -> None:
    if K.grav_one(q, P, out):
        K.grav_heap(q, P, out)


def _mass1(q: object, P: np.ndarray, out: np.ndarray) -> None:
    if K.mass_one(q, P, out):
        K.mass_heap(q, P, out)


def _fd1(q: object, qd: object, tau: object, P: np.ndarray, out: np.ndarray) -> None:
    if K.fd_one(q, qd, tau, P, out):
        K.fd_heap(q, qd, tau, P, out)


def _P(robot: Robot, friction: bool, motor_inertia: bool, payload: object,
       gravity: object) -> np.ndarray:
    """The kernels' parameter array; the common case is three attribute reads."""
    try:
        e = robot.compiled.derived.dynamics
    except AttributeError:  # not a Robot: params() says so
        e = None
    if e is not None and payload is None and gravity is None and \
            friction is True and motor_inertia is True:
        return e.P
    return params(robot, friction=friction, motor_inertia=motor_inertia, payload=payload,
                  gravity=gravity)


def inverse_dynamics(robot: Robot, q: object, qd: object, qdd: object, *,
                     gravity: object = None, payload: object = None, friction: bool = True,
                     motor_inertia: bool = True) -> np.ndarray:
    """Joint torques/forces by recursive Newton-Euler (standard or modified DH).

    Parameters and returns as for :meth:`armkit.model.robot.Robot.inverse_dynamics`, with
    the robot first.

    >>> from armkit.models import get
    >>> r = get("planar2")
    >>> inverse_dynamics(r, [0.0, 0.0], [0.0, 0.0], [1.0, 0.0], gravity=[0, 0, 0]).round(6)
    array([2.666667, 0.833333])
    """
    try:
        e = robot.compiled.derived.dynamics   # the robot's packs, once built
    except AttributeError:                    # not a Robot: _P says so
        e = None
    if e is not None and gravity is None and payload is None and friction is True and \
            motor_inertia is True:
        P = e.P
    else:
        P = _P(robot, friction, motor_inertia, payload, gravity)
    try:
        # float64 and one axis each (anything else with a dtype and an ndim that reaches
        # the direct entry is refused there with a TypeError: not an ndarray)
        if (q.dtype is qd.dtype is qdd.dtype is _F64  # type: ignore[attr-defined]
                and q.ndim == qd.ndim == qdd.ndim == 1):  # type: ignore[attr-defined]
            out = _empty(robot.compiled.n)
            if _RNE_ONE(q, qd, qdd, P, out):  # the direct entry: only such arrays reach it
                K.rne_heap(q, qd, qdd, P, out)
            return out
        if getattr(q, "ndim", 1) == 2:
            return K.rne_many(q, qd, qdd, P)  # type: ignore[no-any-return]
        out = _empty(robot.n)
        _rne1(q, qd, qdd, P, out)
        return out
    except _SLOW:
        pass
    a, b, c = _states(robot, ("q", "qd", "qdd"), (q, qd, qdd))
    if a.ndim == 1:
        out = _empty(robot.n)
        _rne1(a, b, c, P, out)
        return out
    return K.rne_many(a, b, c, P)  # type: ignore[no-any-return]


def gravity_torque(robot: Robot, q: object, *, gravity: object = None,
                   payload: object = None) -> np.ndarray:
    """The joint torques that hold the arm still at q: ``inverse_dynamics(q, 0, 0)``.

    Parameters
    ----------
    q : array_like, shape (n,) or (N, n)

    Returns
    -------
    ndarray, shape (n,) or (N, n)

    >>> from armkit.models import get
    >>> gravity_torque(get("planar2"), [0.0, 1.5707963267948966]).round(6)
    array([14.715,  0.   ])
    """
    if gravity is None and payload is None:
        # hot path: the robot's packs (AttributeError until built, or for a non-Robot),
        # one allocation, one compiled call that checks q (refused or raising: _SLOW)
        try:
            c = robot.compiled
            P = c.derived.dynamics.P
            if q.dtype is _F64 and q.ndim == 1:  # type: ignore[attr-defined]
                out = _empty(c.n)
                if _GRAV_ONE(q, P, out):   # the direct entry: only such a q may reach it
                    K.grav_heap(q, P, out)
                return out
            if q.ndim == 2:  # type: ignore[attr-defined]
                return K.grav_many(q, P)  # type: ignore[no-any-return]
        except _SLOW:
            pass
    P = _P(robot, True, True, payload, gravity)
    try:
        if getattr(q, "ndim", 1) == 2:
            return K.grav_many(q, P)  # type: ignore[no-any-return]
        out = _empty(robot.n)
        _grav1(q, P, out)
        return out
    except _SLOW:
        pass
    (a,) = _states(robot, ("q",), (q,))
    if a.ndim == 1:
        out = _empty(robot.n)
        _grav1(a, P, out)
        return out
    return K.grav_many(a, P)  # type: ignore[no-any-return]


def mass_matrix(robot: Robot, q: object, *, payload: object = None,
                motor_inertia: bool = True) -> np.ndarray:
    """Joint-space mass (inertia) matrix M(q), symmetric positive definite.

    Includes G^2 Jm on the diagonal unless ``motor_inertia=False``.

    Parameters
    ----------
    q : array_like, shape (n,) or (N, n)

    Returns
    -------
    ndarray, shape (n, n) or (N, n, n)

    >>> from armkit.models import get
    >>> mass_matrix(get("planar2"), [0.0, 1.5707963267948966]).round(6)
    array([[1.666667, 0.333333],
           [0.333333, 0.333333]])
    """
    if payload is None and motor_inertia is True:
        # hot path, as gravity_torque's
        try:
            c = robot.compiled
            P = c.derived.dynamics.P
            if q.dtype is _F64 and q.ndim == 1:  # type: ignore[attr-defined]
                out = _empty(c.mass_shape)
                if _MASS_ONE(q, P, out):   # as gravity_torque's
                    K.mass_heap(q, P, out)
                return out
            if q.ndim == 2:  # type: ignore[attr-defined]
                return K.mass_many(q, P)  # type: ignore[no-any-return]
        except _SLOW:
            pass
    P = _P(robot, True, motor_inertia, payload, None)
    n = robot.n
    try:
        if getattr(q, "ndim", 1) == 2:
            return K.mass_many(q, P)  # type: ignore[no-any-return]
        out = _empty((n, n))
        _mass1(q, P, out)
        return out
    except _SLOW:
        pass
    (a,) = _states(robot, ("q",), (q,))
    if a.ndim == 1:
        out = _empty((n, n))
        _mass1(a, P, out)
        return out
    return K.mass_many(a, P)  # type: ignore[no-any-return]


def coriolis(robot: Robot, q: object, qd: object, *, payload: object = None) -> np.ndarray:
    """The Coriolis/centrifugal matrix C(q, qd) of the rigid bodies.

    ``C @ qd`` is the velocity-dependent torque ``inverse_dynamics(q, qd, 0, gravity=0,
    friction=False)``, and C is built from the Christoffel symbols of M, so that
    ``dM/dt - 2 C`` is skew-symmetric. Friction is not part of C.

    Parameters
    ----------
    q, qd : array_like, shape (n,) or (N, n)

    Returns
    -------
    ndarray, shape (n, n) or (N, n, n)

    >>> from armkit.models import get
    >>> coriolis(get("planar2"), [0.0, 1.5707963267948966], [1.0, 0.0]).round(6) + 0.0
    array([[ 0. , -0.5],
           [ 0.5,  0. ]])
    """
    P = _P(robot, True, True, payload, None)
    try:
        if getattr(q, "ndim", 1) == 2:
            return K.cor_many(q, qd, P)  # type: ignore[no-any-return]
        out = _empty((robot.n, robot.n))
        K.cor_one(q, qd, P, out)
        return out
    except _SLOW:
        pass
    a, b = _states(robot, ("q", "qd"), (q, qd))
    if a.ndim == 1:
        out = _empty((robot.n, robot.n))
        K.cor_one(a, b, P, out)
        return out
    return K.cor_many(a, b, P)  # type: ignore[no-any-return]


def forward_dynamics(robot: Robot, q: object, qd: object, tau: object, *,
                     gravity: object = None, payload: object = None, friction: bool = True,
                     motor_inertia: bool = True) -> np.ndarray:
    """Joint accelerations qdd = M(q)^-1 (tau - h(q, qd)), h the Newton-Euler bias torques.

    Parameters
    ----------
    q, qd, tau : array_like, shape (n,) or (N, n)
    gravity, payload, friction, motor_inertia
        As for :func:`inverse_dynamics` (the two are exact inverses).

    Returns
    -------
    ndarray, shape (n,) or (N, n)

    >>> import numpy as np
    >>> from armkit.models import get
    >>> r = get("planar2")
    >>> q, qd, qdd = np.array([0.3, -0.4]), np.array([0.5, 1.0]), np.array([-1.0, 2.0])
    >>> tau = inverse_dynamics(r, q, qd, qdd)
    >>> bool(np.allclose(forward_dynamics(r, q, qd, tau), qdd, atol=1e-12))
    True
    """
    try:
        e = robot.compiled.derived.dynamics   # the robot's packs, once built
    except AttributeError:                    # not a Robot: _P says so
        e = None
    if e is not None and gravity is None and payload is None and friction is True and \
            motor_inertia is True:
        P = e.P
    else:
        P = _P(robot, friction, motor_inertia, payload, gravity)
    try:
        if (q.dtype is qd.dtype is tau.dtype is _F64  # type: ignore[attr-defined]
                and q.ndim == qd.ndim == tau.ndim == 1):  # type: ignore[attr-defined]
            out = _empty(robot.compiled.n)
            if _FD_ONE(q, qd, tau, P, out):  # the direct entry, as inverse_dynamics'
                K.fd_heap(q, qd, tau, P, out)
            return out
        if getattr(q, "ndim", 1) == 2:
            return K.fd_many(q, qd, tau, P)  # type: ignore[no-any-return]
        out = _empty(robot.n)
        _fd1(q, qd, tau, P, out)
        return out
    except _SLOW as exc:
        if isinstance(exc, ValueError) and "positive definite" in str(exc):
            raise _not_spd(robot) from None
    a, b, c = _states(robot, ("q", "qd", "tau"), (q, qd, tau))
    try:
        if a.ndim == 1:
            out = _empty(robot.n)
            _fd1(a, b, c, P, out)
            return out
        return K.fd_many(a, b, c, P)  # type: ignore[no-any-return]
    except ValueError as exc:
        if "positive definite" in str(exc):
            raise _not_spd(robot) from None
        raise


def _not_spd(robot: Robot) -> ParameterError:
    return ParameterError(f"{robot.name}: the mass matrix is not positive definite (a joint "
                          f"moves no mass and has no motor inertia); give the links mass "
                          f"and inertia, or Jm and G")

"""Checks and small helpers shared by the store's modules."""
from __future__ import annotations

import datetime
import functools
import getpass
import json
import math
import os
import re
from typing import Any

import numpy as np

from armkit.errors import NonFiniteError, ParameterError, ShapeError

_NAME = re.compile(r"^[A-Za-z][A-Za-z0-9_.\-]{0,99}$")


def check_name(name: Any, what: str, *, allow_hash: bool = False) -> str:
    """A VAL-style name: a letter, then letters, digits, ``_ . -`` (``#`` first for a
    precision point when ``allow_hash``); returns it, or raises ``ParameterError``
    naming ``what``. Public as ``armkit.store.check_name``.

    >>> check_name("PICK-1", "location"), check_name("#P", "location", allow_hash=True)
    ('PICK-1', '#P')
    """
    if not isinstance(name, str):
        raise ParameterError(f"{what} name: expected a string, got {name!r}")
    body = name[1:] if allow_hash and name.startswith("#") else name
    if not _NAME.match(body):
        hint = " (a leading '#' marks a precision point)" if allow_hash else ""
        raise ParameterError(f"{what} name: expected a letter then letters, digits, '_', '.' "
                             f"or '-'{hint}, got {name!r}")
    return name


def vector(x: Any, what: str, n: int | None = None) -> np.ndarray:
    """A finite float64 vector (of length n when given)."""
    try:
        a = np.asarray(x, dtype=np.float64)
    except (TypeError, ValueError):
        raise ShapeError(f"{what}: expected numbers, got {x!r}") from None
    if a.ndim != 1 or (n is not None and a.shape[0] != n) or a.size == 0:
        want = f"{n} values" if n is not None else "a 1-D list of values"
        raise ShapeError(f"{what}: expected {want}, got shape {a.shape}")
    if not np.isfinite(a).all():
        raise NonFiniteError(f"{what}: expected finite numbers, got {a.tolist()}")
    return a


def pose_matrix(T: Any, what: str) -> np.ndarray:
    """A finite (4, 4) homogeneous transform."""
    from armkit.spatial import check_transform

    try:
        a = np.asarray(T, dtype=np.float64)
    except (TypeError, ValueError):
        raise ShapeError(f"{what}: expected a 4x4 pose, got {T!r}") from None
    if a.shape != (4, 4):
        raise ShapeError(f"{what}: expected a 4x4 pose, got shape {a.shape}")
    if not np.isfinite(a).all():
        raise NonFiniteError(f"{what}: the pose holds NaN or infinity")
    return check_transform(a, what)


def check_limits(robot: Any, q: np.ndarray, what: str) -> None:
    """Refuse joint values outside the robot's limits, naming the joint (in deg / mm)."""
    if q.shape != (robot.n,):
        raise ShapeError(f"{what}: {robot.name} has {robot.n} joints, got {q.size} values")
    for i, (v, (lo, hi), lk) in enumerate(zip(q, robot.qlim, robot.links), start=1):
        if v < lo - 1e-12 or v > hi + 1e-12:
            if lk.revolute:
                s, u = 180.0 / math.pi, "deg"
            else:
                s, u = 1e3, "mm"
            raise ParameterError(f"{what}: joint {i} = {v * s:.6g} {u} is outside "
                                 f"{robot.name}'s limits [{lo * s:.6g}, {hi * s:.6g}] {u}")


@functools.lru_cache(maxsize=1)
def _login() -> str:
    try:
        return getpass.getuser()
    except (OSError, KeyError, ImportError):  # pragma: no cover - no login name
        return "unknown"


def who(by: str | None) -> str:
    """The user to record: ``by``, else $ARMKIT_USER, else the login name."""
    if by:
        return str(by)
    env = os.environ.get("ARMKIT_USER")
    if env:
        return env
    return _login()


def now() -> str:
    """The time now, ISO-8601 UTC with milliseconds."""
    return datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="milliseconds")


def dumps(x: Any) -> str:
    """JSON with exact floats (numpy arrays and scalars converted)."""
    def default(o: Any) -> Any:
        if isinstance(o, np.ndarray):
            return o.tolist()
        if isinstance(o, (np.floating, np.integer, np.bool_)):
            return o.item()
        if isinstance(o, (set, frozenset)):
            return sorted(o)
        raise TypeError(f"cannot store {type(o).__name__} {o!r} in a cell (JSON values only)")

    try:
        return json.dumps(x, default=default, allow_nan=False, separators=(",", ":"))
    except ValueError as e:  # NaN
        raise NonFiniteError(f"cannot store a non-finite number in a cell: {e}") from None
    except TypeError as e:
        raise ParameterError(str(e)) from None


loads = json.loads

"""Motion targets: the records a program hands to :meth:`Controller.move
<armkit.controller.Controller.move>`.

A :class:`JointTarget` is a joint vector used as it is (a VAL precision point); a
:class:`PoseTarget` is a tool pose in the world that the controller solves by inverse
kinematics (in the requested configuration, if any). :func:`as_target` reads the other
forms the controller accepts at its boundary: a (4, 4) array, a joint vector (n,), and the
tagged pairs ``("pose", T)`` and ``("joints", q)``.

>>> t = as_target(("joints", [0.0, 1.0]))
>>> type(t).__name__, t.q.tolist()
('JointTarget', [0.0, 1.0])
>>> type(as_target(np.eye(4))).__name__
'PoseTarget'
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from armkit.errors import ParameterError, ShapeError

__all__ = ["JointTarget", "PoseTarget", "Target", "as_target"]


@dataclass(frozen=True, eq=False)
class JointTarget:
    """Go to these joint values (rad / m), shape (n,)."""

    q: np.ndarray


@dataclass(frozen=True, eq=False)
class PoseTarget:
    """Bring the tool to this world pose, shape (4, 4), metres."""

    T: np.ndarray


Target = JointTarget | PoseTarget


def as_target(target: object, what: str = "MOVE", n: int | None = None) -> Target:
    """The target record for ``target``: a record (returned as it is), ``("joints", q)``,
    ``("pose", T)``, a (4, 4) pose or a joint vector (n,) (arrays as float64; the
    controller checks their shapes and values; ``n``, the number of joints, is for the
    message of a value that is not numbers).

    >>> as_target(("speed", 1))
    Traceback (most recent call last):
    ...
    armkit.errors.ParameterError: MOVE: target kind must be 'pose' or 'joints', got 'speed'
    """
    if isinstance(target, (JointTarget, PoseTarget)):
        return target
    kind, value = "pose", target
    if isinstance(target, tuple) and len(target) == 2 and isinstance(target[0], str):
        kind, value = target
    try:
        arr = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError):
        joints = "joint values" if n is None else f"{n} joint values"
        raise ShapeError(f"{what}: expected a (4, 4) pose or {joints}, got "
                         f"{value!r}") from None
    if kind not in ("pose", "joints"):
        raise ParameterError(f"{what}: target kind must be 'pose' or 'joints', got {kind!r}")
    if kind == "joints" or arr.ndim == 1:
        return JointTarget(arr)
    return PoseTarget(arr)

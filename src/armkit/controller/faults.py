"""Which :class:`~armkit.errors.FaultKind` a failed solver status becomes: the one place
where the statuses of inverse kinematics and of Cartesian planning are mapped to the
controller's fault kinds.

>>> from armkit.kinematics.ik import IKStatus
>>> ik_fault_kind(IKStatus.OUT_OF_REACH), ik_fault_kind(IKStatus.JOINT_LIMITS)
('unreachable', 'joint_limit')
>>> from armkit.trajectory import PlanStatus
>>> plan_fault_kind(PlanStatus.SINGULARITY), plan_fault_kind(PlanStatus.DEVIATION)
('singular', 'unreachable')
"""
from __future__ import annotations

import re

from armkit.errors import FaultKind
from armkit.kinematics.ik import IKStatus
from armkit.trajectory import PlanStatus

__all__ = ["FaultKind", "ik_fault_kind", "in_mm", "plan_fault_kind"]

#: a failed IK status -> fault kind (any other failure: UNREACHABLE)
IK_FAULT_KINDS: dict[IKStatus, FaultKind] = {
    IKStatus.OUT_OF_REACH: FaultKind.UNREACHABLE,
    IKStatus.JOINT_LIMITS: FaultKind.JOINT_LIMIT,
    IKStatus.SINGULAR: FaultKind.SINGULAR,
}

#: a failed Cartesian plan status -> fault kind (any other failure: UNREACHABLE)
PLAN_FAULT_KINDS: dict[PlanStatus, FaultKind] = {
    PlanStatus.SINGULARITY: FaultKind.SINGULAR,
    PlanStatus.JOINT_LIMITS: FaultKind.JOINT_LIMIT,
    PlanStatus.JOINT_STEP: FaultKind.SINGULAR,
}


def ik_fault_kind(status: IKStatus) -> FaultKind:
    """The fault kind of a target whose IK ended with ``status``."""
    return IK_FAULT_KINDS.get(status, FaultKind.UNREACHABLE)


def plan_fault_kind(status: PlanStatus) -> FaultKind:
    """The fault kind of a straight line whose plan ended with ``status``."""
    return PLAN_FAULT_KINDS.get(status, FaultKind.UNREACHABLE)


#: a length in metres as the solvers write it: "1.637 m", "1e-09 m", "0.5 m/s"
_METRES = re.compile(r"(?<![\w.])(-?\d+(?:\.\d*)?(?:e[-+]?\d+)?) m\b")


#: a range in metres: "[-0.1, 0.2] m" (a prismatic joint's limits)
_RANGE = re.compile(r"\[(-?\d+(?:\.\d*)?(?:e[-+]?\d+)?), (-?\d+(?:\.\d*)?(?:e[-+]?\d+)?)\] m\b")


def _num(text: str) -> str:
    v = float(text) * 1e3
    return f"{v:.0f}" if abs(v) >= 10.0 or v == 0.0 else f"{v:.3g}"


def _mm(match: re.Match[str]) -> str:
    return f"{_num(match.group(1))} mm"


def _mm_range(match: re.Match[str]) -> str:
    return f"[{_num(match.group(1))}, {_num(match.group(2))}] mm"


def in_mm(text: str) -> str:
    """A solver's message (SI: lengths in m) with every length in mm, as the controller's
    messages write positions (a VAL program's unit). Lengths of 10 mm or more are whole
    millimetres (the solvers give metres to 3 decimals), smaller ones 3 significant digits.

    >>> in_mm("target is 1.637 m beyond the reach of puma560")
    'target is 1637 mm beyond the reach of puma560'
    >>> in_mm("best residual 2.22 m, 0 rad; tol 1e-09 m, 1e-09 rad; 0.0004 m; 3 mm stays")
    'best residual 2220 mm, 0 rad; tol 1e-06 mm, 1e-09 rad; 0.4 mm; 3 mm stays'
    >>> in_mm("joint 3 is outside its limits [0, 0.3] m")
    'joint 3 is outside its limits [0, 300] mm'
    """
    return _METRES.sub(_mm, _RANGE.sub(_mm_range, text))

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

from armkit.errors import FaultKind
from armkit.kinematics.ik import IKStatus
from armkit.trajectory import PlanStatus

__all__ = ["FaultKind", "ik_fault_kind", "plan_fault_kind"]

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

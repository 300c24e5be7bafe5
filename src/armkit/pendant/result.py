"""The pendant's result record: every motion the pendant asks of the controller (a jog, a
move to a point, a playback) returns one, never raises for a motion that cannot be made.

>>> r = PendantResult(False, PendantStatus.JOINT_LIMIT, "joint 3 would leave its limits")
>>> r.ok, r.status.name
(False, 'JOINT_LIMIT')
"""
from __future__ import annotations

import enum
from dataclasses import dataclass, field

import numpy as np

from armkit.errors import PlanningError


class PendantStatus(enum.Enum):
    """Why a pendant motion ended."""

    OK = "ok"
    UNREACHABLE = "unreachable"
    JOINT_LIMIT = "joint_limit"
    SINGULAR = "singular"
    SPEED = "speed"
    FLOOR = "floor"
    CONFIG = "config"
    TIME_BUDGET = "time_budget"
    FAULT = "fault"

    @classmethod
    def of_fault(cls, kind: str) -> PendantStatus:
        """The status for a ``ControllerFault.kind``."""
        try:
            return cls(kind)
        except ValueError:
            return cls.FAULT


@dataclass(frozen=True)
class PendantResult:
    """What a jog, move or playback did.

    Attributes
    ----------
    ok : bool
    status : PendantStatus
    message : str
        What happened, or why the arm did not move (the arm stays where it was).
    q : ndarray, shape (n,)
        Joints afterwards.
    time : float
        Simulated seconds the motion took.
    """

    ok: bool
    status: PendantStatus
    message: str = ""
    q: np.ndarray = field(default_factory=lambda: np.zeros(0))
    time: float = 0.0

    def raise_if_failed(self) -> PendantResult:
        """Return self when ok, else raise :class:`armkit.errors.PlanningError`."""
        if not self.ok:
            raise PlanningError(f"{self.status.name.lower()}: {self.message}", self)
        return self


__all__ = ["PendantResult", "PendantStatus"]

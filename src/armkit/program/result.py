"""The record of a run (VAL or AML): :class:`RunResult`."""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from armkit.errors import RunFailedError, ValError
from armkit.program.machine import Status

__all__ = ["RunResult", "Status"]


@dataclass(frozen=True)
class RunResult:
    """What a run did, up to its end or its fault.

    Attributes
    ----------
    ok : bool
        False after a run-time fault.
    status : Status
        COMPLETED, PAUSED (at a PAUSE, or stopped by the session's ``run_until``, ``step``
        or ``pause``; ``proceed`` continues) or FAULT.
    error : ValError or None
        The fault: ``.line``, ``.column``, ``.reason`` and ``.kind``, a
        :class:`armkit.errors.FaultKind` (a ``str``: the controller's fault kind
        "unreachable", "joint_limit", "singular", "floor", "timeout", "speed", "config",
        "time_budget"; "error" for a run-time error of the program, such as a division by
        zero or the instruction budget).
    q : ndarray, shape (n,)
        Final joints (rad / m).
    pose : ndarray, shape (4, 4)
        Final tool pose in the world (m).
    time : float
        Simulated time at the end (s).
    gripper : GripperState
    outputs : dict[int, bool]
    log : list of Event
        (time, line, instruction, message), from the controller.
    trajectory : SampleRecord
        The sampled joint trajectory (``.t``, ``.q``, ``.qd``), one row per tick.
    locations : dict[str, ndarray or tuple]
        Every location at the end: (4, 4) poses, ``#name`` -> joint vector (n,), a path ->
        tuple of its points.
    parts : dict[str, PartState]
        Where every part of the cell is.
    typed : list of (time, line, text)
        What TYPE printed.
    variables : dict[str, float]
    instructions : int
        Instructions executed.
    config : tuple of str
        Configuration labels at the end.
    clearances : tuple of MotionClearance
        Every motion's smallest clearance to the obstacles, resting parts and the arm
        itself, with its program line (:class:`armkit.controller.MotionClearance`).
    """

    ok: bool
    status: Status
    error: ValError | None
    q: np.ndarray
    pose: np.ndarray
    time: float
    gripper: Any
    outputs: dict[int, bool]
    log: list[Any]
    trajectory: Any
    locations: dict[str, Any]
    parts: dict[str, Any]
    typed: list[tuple[float, int, str]] = field(default_factory=list)
    variables: dict[str, float] = field(default_factory=dict)
    instructions: int = 0
    config: tuple[str, ...] = ()
    clearances: tuple[Any, ...] = ()

    def raise_if_failed(self) -> RunResult:
        """Return self, or raise :class:`armkit.errors.RunFailedError` after a fault.

        >>> import armkit.val
        >>> armkit.val.run("DMOVE (J2, 1000)").raise_if_failed()
        Traceback (most recent call last):
        ...
        armkit.errors.RunFailedError: line 1, col 1: DMOVE: joint 2 would reach ...
        """
        if not self.ok:
            raise RunFailedError(str(self.error), self)
        return self

    def summary(self) -> str:
        """A few lines for people: status, time, pose, parts, the error.

        >>> import armkit.val
        >>> print(armkit.val.run("DELAY 1.5").summary().splitlines()[0])
        completed in 1.50 s (simulated), 1 instruction
        """
        from armkit.program.locations import describe

        head = (f"{self.status.value} in {self.time:.2f} s (simulated), "
                f"{self.instructions} instruction{'' if self.instructions == 1 else 's'}")
        lines = [head]
        lines.append("tool at " + describe(self.pose, "R"))
        for name, p in self.parts.items():
            where = ("held" if p.held else (p.location or
                     "at ({:.1f}, {:.1f}, {:.1f}) mm".format(*(p.pose[:3, 3] * 1e3))))
            lines.append(f"part {name}: {where}")
        if self.error is not None:
            lines.append(f"error: {self.error}")
        return "\n".join(lines)

"""One export's facts: the checked program, its run, the robot and the cell as the
controller sees them, and the numbers and constant expressions the files write.

:class:`Job` is built once per export from the run (:mod:`armkit.export.trace`) and read
by the writers (:mod:`armkit.export.writer`); the readers (``read_*``) share nothing with
this module.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from armkit.export.trace import Move
from armkit.export.vendor import VendorModel
from armkit.model.limits import motion_limits
from armkit.program import isa

__all__ = ["Job", "absolute_position", "consts", "cval", "deg", "fmt"]


def fmt(v: float, digits: int = 12) -> str:
    """A number as the files write it: up to ``digits`` significant digits, no ``-0``.

    >>> fmt(0.1 + 0.2), fmt(-0.0), fmt(250.0), fmt(1e-13)
    ('0.3', '0', '250', '0')
    """
    x = float(v)
    if abs(x) < 1e-11:
        return "0"
    s = f"{x:.{digits}g}"
    if "e" in s:
        s = f"{x:.{digits}f}".rstrip("0").rstrip(".")
    return s


@dataclass
class Job:
    """One export: the unit, the robot and cell, the controller's view, the run."""

    unit: isa.Unit
    robot: Any
    cell: Any
    vendor: VendorModel
    events: list[Any]
    source_name: str = "program"
    #: (routine, index) -> the motions that instruction made, in order
    moves: dict[tuple[str, int], list[Move]] = field(default_factory=dict)

    def __post_init__(self) -> None:
        for e in self.events:
            if isinstance(e, Move) and e.key is not None:
                self.moves.setdefault(e.key, []).append(e)
        lim = motion_limits(self.robot)
        self.qd_ref = float(np.min(lim.qd_max))
        self.qdd_ref = float(np.min(lim.qdd_max))
        self.cell_base = (np.eye(4) if self.cell is None or self.cell.base is None
                          else np.asarray(self.cell.base, dtype=float))
        self.cell_tool = (np.eye(4) if self.cell is None or self.cell.tool is None
                          else np.asarray(self.cell.tool, dtype=float))
        vals = {} if self.cell is None else self.cell.values(self.robot.joint_types)
        self.cell_poses = {k: np.asarray(v) for k, v in vals.items() if np.ndim(v) == 2}
        self.cell_joints = {k: np.asarray(v) for k, v in vals.items() if np.ndim(v) == 1}
        self.gripper = None if self.cell is None else self.cell.gripper

    def work_frame(self, base: np.ndarray | None = None) -> np.ndarray:
        """The world frame in the controller's base frame, with the robot's base at
        ``base`` in the world (default: the cell's): RAPID's work object, KRL's $BASE."""
        B = self.cell_base if base is None else base
        return np.linalg.inv(self.vendor.base) @ np.linalg.inv(B)

    def controller_pose(self, T_world: np.ndarray) -> np.ndarray:
        """A world pose (4, 4) of the tool point in the controller's base frame."""
        return self.vendor.pose(np.linalg.solve(self.cell_base, T_world))

    def tcp(self) -> np.ndarray:
        """The tool point in the flange frame (the robot's tool times the cell's TOOL)."""
        return np.asarray(self.robot.tool, dtype=float) @ self.cell_tool

    def conf_q(self, name: str) -> np.ndarray | None:
        """The joints the run had at cell location ``name``: those of the first motion
        whose target is built on it, joint motions first (see ``docs/export.md``)."""
        best: np.ndarray | None = None
        for r in self.unit.routines.values():
            for k, ins in enumerate(r.code):
                if not isinstance(ins, isa.MoveTo) or _base_name(ins.target) != name:
                    continue
                runs = self.moves.get((r.name, k), [])
                if not runs:
                    continue
                if not ins.straight and ins.approach is None:
                    return runs[0].q
                if best is None:
                    best = runs[0].q
        if best is None:
            best = self.nearest_reach(name)
        return best

    def nearest_reach(self, name: str) -> np.ndarray | None:
        """Joints of any motion that ended at cell location ``name`` (None when none did)."""
        T = self.cell_poses.get(name)
        if T is None:
            return None
        for e in self.events:
            if isinstance(e, Move) and np.allclose(e.pose, T, atol=1e-9):
                return e.q
        return None


def absolute_position(e: isa.Expr) -> tuple[isa.Expr, isa.Expr, isa.Expr] | None:
    """(x, y, z) when ``e`` is AML's move to a position with the present orientation,
    ``SHIFT(HERE BY x - DX(HERE), y - DY(HERE), z - DZ(HERE))``, else None."""
    if not (isinstance(e, isa.Fn) and e.name == "SHIFT" and isinstance(e.args[0], isa.Fn)
            and e.args[0].name == "HERE"):
        return None
    out = []
    for d, fn in zip(e.args[1:], ("DX", "DY", "DZ")):
        if not (isinstance(d, isa.Op) and d.op == "-" and isinstance(d.args[1], isa.Fn)
                and d.args[1].name == fn and isinstance(d.args[1].args[0], isa.Fn)
                and d.args[1].args[0].name == "HERE"):
            return None
        out.append(d.args[0])
    return out[0], out[1], out[2]


def _base_name(e: isa.Expr) -> str | None:
    if isinstance(e, isa.Loc):
        return e.name
    if isinstance(e, isa.Fn) and e.name == "SHIFT":
        return _base_name(e.args[0])
    if isinstance(e, isa.Op) and e.op == "COMPOSE":
        return _base_name(e.args[0])
    return None


def deg(x: float) -> float:
    return math.degrees(float(x))


def cval(e: isa.Expr) -> float:
    """The value of a numeric constant expression."""
    assert isinstance(e, isa.Const) and not isinstance(e.value, str)
    return float(e.value)


def consts(args: tuple[isa.Expr, ...]) -> list[float] | None:
    """The values of ``args`` when all are numeric constants, else None."""
    if all(isinstance(a, isa.Const) and isinstance(a.value, (int, float)) for a in args):
        return [cval(a) for a in args]
    return None

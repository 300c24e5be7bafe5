"""The machine's motion instructions: moves to locations (joint-interpolated or
straight, with APPRO's approach and VIA), DEPART, joint moves and DRIVE, READY, ALIGN,
DELAY; speed, acceleration, configuration, TOOL and BASE; the gripper and the tool.
Values arrive in the user's units (mm, degrees) and go to the controller in SI.

>>> from armkit.controller import Controller
>>> from armkit.models import get
>>> from armkit.program.machine import Machine
>>> from armkit.val.checker import check_source
>>> m = Machine(Controller(get("puma560")), check_source("DRIVE 1, 30, 50"))
>>> m.run().status.value, round(float(np.degrees(m.ctl.q[0])), 6)
('completed', 30.0)
"""
from __future__ import annotations

from typing import Any

import numpy as np

from armkit.controller.targets import JointTarget, PoseTarget
from armkit.errors import ControllerFault, FaultKind, ValError
from armkit.kinematics.ik.labels import GROUP
from armkit.program import isa
from armkit.program import locations as L
from armkit.program.state import ProgramState
from armkit.spatial import rotz

__all__ = ["FAR", "IPS", "LB", "MotionInstructions", "sane"]

LB = 4.4482216152605       # N per pound-force
IPS = 0.0254               # m/s per inch/s
#: no robot reaches farther than this (m): a target beyond it is unreachable at once
FAR = 1e6


def sane(T: np.ndarray) -> np.ndarray:
    """T, or a fault when its position is not finite or absurdly far (before the controller
    does arithmetic on it).

    >>> float(sane(np.eye(4))[0, 0])
    1.0
    """
    p = T[:3, 3]
    if not (np.isfinite(T).all() and float(np.max(np.abs(p))) < FAR):
        raise ControllerFault(f"a target {float(np.max(np.abs(p))) * 1e3:.3g} mm from the "
                              "origin cannot be reached", FaultKind.UNREACHABLE)
    return T


class MotionInstructions(ProgramState):
    """The motion, speed and end-effector instructions (a part of
    :class:`armkit.program.machine.Machine`)."""

    def target_of(self, v: L.Value) -> Any:
        """A controller move target from a location value."""
        if isinstance(v, L.PrecisionPoint):
            return JointTarget(v.q)
        if isinstance(v, L.Path):
            raise ValError("expected one location, got a path")
        return PoseTarget(sane(v))

    def _seq(self, e: isa.Expr) -> tuple[L.Value, ...]:
        v = self.ev.loc(e)
        return v.points if isinstance(v, L.Path) else (v,)

    # --------------------------------------------------------------------------- motion
    def x_MoveTo(self, i: isa.MoveTo) -> None:
        ctl = self.ctl
        points = self._seq(i.target)
        via = None
        if i.via is not None:
            v = self.ev.loc(i.via)
            if isinstance(v, L.Path):
                raise ValError("VIA needs one location, got a path", i.via.line, i.via.col)
            via = self.target_of(v)
        for p in points:
            if i.approach is not None:
                T = self.pose_of(p.q) if isinstance(p, L.PrecisionPoint) else p
                tgt: Any = PoseTarget(sane(L.approach(np.asarray(T),
                                                       self.ev.num(i.approach))))
            else:
                tgt = self.target_of(p)
            if i.straight:
                ctl.move_straight(tgt.T if isinstance(tgt, PoseTarget) else
                                  self.pose_of(tgt.q))
            elif via is not None:
                ctl.move(tgt, via=via)
            else:
                ctl.move(tgt)

    def x_Depart(self, i: isa.Depart) -> None:
        T = sane(L.depart(np.asarray(self.ctl.pose), self.ev.num(i.distance)))
        if i.straight:
            self.ctl.move_straight(T)
        else:
            self.ctl.move(PoseTarget(T))

    def x_Translate(self, i: isa.Translate) -> None:
        d = [self.ev.num(e) for e in i.offsets]
        T = sane(L.shift(np.asarray(self.ctl.pose), *d))
        self.ctl.move_straight(T)

    def x_MoveJoints(self, i: isa.MoveJoints) -> None:
        scale = L.joint_scale(self.joint_types)
        dq: dict[int, float] = {}
        for j, d in zip(i.joints, i.deltas):
            jj = self._joint(j, d)
            dq[jj] = dq.get(jj, 0.0) + self.ev.num(d) * scale[jj - 1]
        self.ctl.move_joints_delta(dq)

    def x_MoveJointsTo(self, i: isa.MoveJointsTo) -> None:
        scale = L.joint_scale(self.joint_types)
        q = np.array(self.ctl.q, dtype=float)
        for j, e in zip(i.joints, i.values):
            jj = self._joint(j, e)
            q[jj - 1] = self.ev.num(e) * scale[jj - 1]
        self.ctl.move(JointTarget(q))

    def x_Drive(self, i: isa.Drive) -> None:
        j = self._joint(self.ev.num(i.joint), i.joint)
        change = self.ev.num(i.change) * L.joint_scale(self.joint_types)[j - 1]
        self.ctl.drive(j, change, self._value(i.speed, "DRIVE's speed", positive=True))

    def x_Ready(self, i: isa.Ready) -> None:
        self.ctl.ready()

    def x_Align(self, i: isa.Align) -> None:
        self.ctl.move(PoseTarget(L.align(np.asarray(self.ctl.pose))))

    def x_Delay(self, i: isa.Delay) -> None:
        s = self.ev.num(i.seconds)
        if s < 0:
            raise ValError(f"DELAY needs a time >= 0 s, got {s:g}", i.seconds.line,
                           i.seconds.col)
        self.ctl.delay(s)

    # ------------------------------------------------------------ speed, configuration
    def x_SetSpeed(self, i: isa.SetSpeed) -> None:
        v = self._value(i.value, "SPEED", positive=True)
        if i.unit == "%":
            self.ctl.set_speed(v, always=i.always)
        else:
            self.ctl.set_tool_speed(v * (IPS if i.unit == "IPS" else L.MM))

    def x_SetAccel(self, i: isa.SetAccel) -> None:
        a = self._value(i.accel, "ACCEL", positive=True)
        d = None if i.decel is None else self._value(i.decel, "ACCEL's deceleration",
                                                  positive=True)
        self.ctl.set_accel(a, d)

    def x_SetConfig(self, i: isa.SetConfig) -> None:
        self.config[GROUP[i.label]] = i.label
        self.ctl.request_config(set(self.config.values()))

    def x_SetTool(self, i: isa.SetTool) -> None:
        T = L.null() if i.loc is None else self.ev.transform(i.loc, "TOOL")
        self.ctl.set_tool(T)

    def x_SetBase(self, i: isa.SetBase) -> None:
        if len(i.args) == 1:
            T = self.ev.transform(i.args[0], "BASE")
        else:
            v = [self.ev.num(e) for e in i.args]
            T = L.trans(*v[:3])
            if len(v) == 4:
                T[:3, :3] = rotz(v[3] * L.DEG)
        self.ctl.set_base(T)

    # -------------------------------------------------------------------- end effector
    def x_Gripper(self, i: isa.Gripper) -> None:
        ctl = self.ctl
        if i.action == "OPEN":
            ctl.open_gripper(i.immediate)
        elif i.action == "CLOSE":
            gap = force = None
            if i.amount is not None:
                v = self.ev.num(i.amount)
                if v < 0 or (i.unit == "LB" and v == 0):
                    raise ValError(f"CLOSE {v:g} {i.unit}: expected a value > 0",
                                   i.amount.line, i.amount.col)
                if i.unit == "MM":
                    gap = v * L.MM
                else:
                    force = v * LB
            ctl.close_gripper(i.immediate, gap=gap, force=force)
        elif i.action == "CENTER":
            ctl.center()
        else:
            ctl.relax()

    def x_Grasp(self, i: isa.Grasp) -> None:
        ok = self.ctl.grasp(self._value(i.width, "GRASP's width") * L.MM)
        if not ok and i.target is not None:
            self.pc = i.target

    def x_OperateTool(self, i: isa.OperateTool) -> None:
        self.ctl.operate_tool(self.ev.num(i.rpm))

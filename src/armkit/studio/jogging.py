"""The studio's pendant motions: the joint sliders, world / tool / joint jog steps, the
tool handle (armkit's IK in the current configuration) and the closed-form branches.

Each motion goes through the controller's checks (:class:`armkit.pendant.Pendant` on
:class:`armkit.controller.Controller`): the arm never enters a limit or the floor
silently; a jog while a program runs is refused; a handle drag that would make a joint
jump (a singularity between the two poses) is refused.

>>> from armkit.studio.session import StudioSession
>>> s = StudioSession("puma560")
>>> s.set_joint(2, 30.0).ok, round(math.degrees(float(s.q[1])), 6)
(True, 30.0)
>>> s.close()
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from armkit.errors import ArmkitError, ArmkitInputError
from armkit.studio.reply import Reply, ReplyStatus, accepted, declined
from armkit.studio.state import guarded
from armkit.studio.view import SessionView

__all__ = ["MAX_HANDLE_JUMP", "Branch", "Jogging"]

#: largest change (rad) of a revolute joint that one handle drag may cause: a larger one is
#: a jump through a singularity, refused (move the handle in smaller steps, or pick a
#: branch)
MAX_HANDLE_JUMP = math.radians(45.0)


@dataclass(frozen=True)
class Branch:
    """One closed-form IK branch of the current tool pose.

    ``ok`` is False for a branch outside the joint limits (``status`` says why);
    ``current`` marks the branch the arm is in.
    """

    index: int
    config: str
    q: np.ndarray
    ok: bool
    status: str
    current: bool

    @property
    def label(self) -> str:
        """What the drop-down shows: ``"RIGHTY ABOVE NOFLIP"``, marked when outside the
        limits or current."""
        mark = "" if self.ok else f"  [outside limits: {self.status}]"
        return f"{self.index + 1}: {self.config or '(no labels)'}{mark}" + \
            ("  (current)" if self.current else "")


def _wrap(d: np.ndarray, types: str) -> np.ndarray:
    """Joint differences ``d`` with the revolute ones wrapped to [-pi, pi)."""
    out = d.copy()
    for i, t in enumerate(types):
        if t == "R":
            out[i] = (out[i] + math.pi) % (2 * math.pi) - math.pi
    return out


class Jogging(SessionView):
    """The pendant's motions (a part of :class:`armkit.studio.session.StudioSession`)."""

    def _move_q(self, q: np.ndarray, what: str) -> Reply:
        from armkit.store import Location

        res = self.pendant.move_to(Location(what, "precision", None, None, q))
        self.scrub_time = None
        if not res.ok:
            self.message = res.message
            self.notify("state")
            return declined(ReplyStatus.FAULT, res.message)
        self.message = what
        self.notify("state")
        return accepted(what)

    def _say_fault(self, msg: str) -> Reply:
        """Show ``msg`` and refuse (the arm stays)."""
        self.message = msg
        self.notify("state")
        return declined(ReplyStatus.FAULT, msg)

    @guarded(motion=True)
    def set_joints(self, q: Any, *, client: int | None = None) -> Reply:
        """Move the arm to joints ``q`` (rad / m) at the jog speed (the sliders), through
        the controller's checks.

        >>> from armkit.studio.session import StudioSession
        >>> s = StudioSession("puma560")
        >>> s.set_joints([0, 0, 0, 0, 0, 10]).message
        'joint 6: 10 rad is outside its limits (-266 to 266 deg)'
        >>> s.close()
        """
        try:
            qq = np.asarray(q, dtype=float).reshape(-1)
        except (TypeError, ValueError):
            return declined(ReplyStatus.INVALID, f"joints: expected {self.robot.n} numbers, "
                            f"got {q!r}")
        if qq.size != self.robot.n or not np.isfinite(qq).all():
            return declined(ReplyStatus.INVALID, f"joints: expected {self.robot.n} finite "
                            f"numbers, got {np.asarray(q).tolist()}")
        lim = np.asarray(self.robot.qlim)
        for i, (v, (lo, hi)) in enumerate(zip(qq, lim), 1):
            if not lo - 1e-12 <= v <= hi + 1e-12:
                rev = self.robot.joint_types[i - 1] == "R"
                f, u = (180 / math.pi, "deg") if rev else (1e3, "mm")
                return declined(ReplyStatus.FAULT, f"joint {i}: {v:g} "
                                f"{'rad' if rev else 'm'} is outside its limits "
                                f"({lo * f:.0f} to {hi * f:.0f} {u})")
        with self.lock:
            return self._move_q(qq, "joints set")

    def set_joint(self, joint: int, value: float, *, client: int | None = None) -> Reply:
        """Move joint ``joint`` (1-based) to ``value`` in degrees (revolute) or mm
        (prismatic): one slider."""
        j = int(joint)
        if not 1 <= j <= self.robot.n:
            return declined(ReplyStatus.INVALID, f"joint must be 1 to {self.robot.n}, got "
                            f"{joint}")
        q = self.pendant.q.copy()
        rev = self.robot.joint_types[j - 1] == "R"
        q[j - 1] = math.radians(float(value)) if rev else float(value) * 1e-3
        return self.set_joints(q, client=client)

    @guarded(motion=True)
    def jog(self, axis: int | str, direction: float = 1.0, *, mode: str | None = None,
            client: int | None = None) -> Reply:
        """One jog step: ``mode`` "joint" (axis: joint number), "world" or "tool" (axis
        x, y, z, rx, ry, rz), in the set step (:meth:`set_step`) and speed.

        >>> from armkit.studio.session import StudioSession
        >>> s = StudioSession("puma560", q0=np.radians([0, 45, -135, 0, -45, 0]))
        >>> z0 = s.tool_pose()[2, 3]
        >>> s.set_step(linear_mm=10); s.jog("z", +1, mode="world").ok
        True
        >>> round(float(s.tool_pose()[2, 3] - z0) * 1e3, 6)
        10.0
        >>> s.close()
        """
        with self.lock:
            try:
                if mode is not None:
                    self.pendant.set_mode(mode)
                res = self.pendant.jog(axis, direction)
            except ArmkitInputError as e:
                return declined(ReplyStatus.INVALID, str(e))
            self.scrub_time = None
            self.message = res.message
            self.notify("state")
            return accepted(res.message) if res.ok else declined(ReplyStatus.FAULT,
                                                                 res.message)

    def set_step(self, *, linear_mm: float | None = None,
                 angular_deg: float | None = None) -> None:
        """The jog steps: mm (translations, prismatic joints) and degrees."""
        self.pendant.set_step(linear=None if linear_mm is None else linear_mm * 1e-3,
                              angular=None if angular_deg is None else
                              math.radians(angular_deg))

    def set_jog_speed(self, percent: float) -> None:
        """The jog speed, percent of the rated joint speed."""
        self.pendant.set_speed(percent)

    @guarded(motion=True)
    def drag_handle(self, T: Any, *, client: int | None = None,
                    max_jump: float = MAX_HANDLE_JUMP) -> Reply:
        """Move the tool to world pose ``T`` (4, 4, m): the handle at the tool. Solved by
        armkit's IK in the current configuration, near the current joints; refused (the
        arm stays) when the pose is out of reach, outside the limits in this
        configuration, or would make a revolute joint jump by more than ``max_jump`` rad
        (a singularity between the two poses).

        >>> from armkit.studio.session import StudioSession
        >>> s = StudioSession("puma560", q0=np.radians([0, 45, -135, 0, -45, 0]))
        >>> T = s.tool_pose(); T[0, 3] += 0.05
        >>> s.drag_handle(T).ok, bool(np.allclose(s.tool_pose(), T, atol=1e-9))
        (True, True)
        >>> T[0, 3] += 5; s.drag_handle(T).status.value
        'fault'
        >>> s.close()
        """
        from armkit.spatial import check_transform

        try:
            TT = check_transform(T, "handle pose")
        except ArmkitInputError as e:
            return declined(ReplyStatus.INVALID, str(e))
        with self.lock:
            q0 = self.pendant.q
            cfg = self._config(q0)
            res = self.world_arm().ik(TT, q0=q0, config=cfg or None)
            if not res.ok:
                why = getattr(res, "message", "") or res.status.name
                return self._say_fault(
                    f"handle: cannot reach ({TT[0, 3] * 1e3:.1f}, {TT[1, 3] * 1e3:.1f}, "
                    f"{TT[2, 3] * 1e3:.1f}) mm in {' '.join(sorted(cfg)) or 'any'} "
                    f"configuration: {why}")
            q1 = np.asarray(res.q, dtype=float)
            d = _wrap(q1 - q0, self.robot.joint_types)
            rev = [i for i, t in enumerate(self.robot.joint_types) if t == "R"]
            if rev:
                k = max(rev, key=lambda i: abs(d[i]))
                if abs(d[k]) > max_jump:
                    return self._say_fault(
                        f"handle: joint {k + 1} would jump {math.degrees(d[k]):+.0f} deg "
                        "(a singularity lies between): move the handle in smaller steps "
                        "or choose a branch")
            return self._move_q(q1, "handle")

    def _config(self, q: np.ndarray) -> frozenset[str]:
        try:
            return frozenset(self.robot.config_of(q))
        except ArmkitError:
            return frozenset()

    def branches(self) -> list[Branch]:
        """Every closed-form IK branch of the current tool pose (``robot.ik_all``), the
        ones outside the joint limits included and marked; empty for a robot without a
        closed form.

        >>> from armkit.studio.session import StudioSession
        >>> s = StudioSession("puma560", q0=np.radians([0, 45, -135, 0, -45, 0]))
        >>> [b.config for b in s.branches() if b.current]
        ['RIGHTY ABOVE NOFLIP']
        >>> s.close()
        """
        from armkit.kinematics.ik.labels import ordered

        with self.lock:
            q = self.pendant.q
            T = self.tool_pose(q)
            try:
                sols = self.world_arm().ik_all(T)
            except ArmkitError:
                return []
            out = []
            best, best_d = -1, math.inf
            for i, s in enumerate(sols):
                if s.q is None:
                    continue
                dq = float(np.max(np.abs(_wrap(np.asarray(s.q) - q,
                                                self.robot.joint_types))))
                if dq < best_d:
                    best, best_d = i, dq
            for i, s in enumerate(sols):
                if s.q is None:
                    continue
                labels = " ".join(ordered(s.config)) if s.config else ""
                out.append(Branch(i, labels, np.asarray(s.q, dtype=float), bool(s.ok),
                                  s.status.name, i == best and best_d < 1e-6))
            return out

    @guarded(motion=True)
    def switch_branch(self, index: int, *, client: int | None = None) -> Reply:
        """Move to branch ``index`` of :meth:`branches` (a joint motion through the
        controller's checks); a branch outside the limits is refused."""
        with self.lock:
            bs = {b.index: b for b in self.branches()}
            b = bs.get(int(index))
            if b is None:
                return declined(ReplyStatus.INVALID, f"no branch {index}; there are "
                                f"{len(bs)}")
            if not b.ok:
                return declined(ReplyStatus.FAULT, f"branch {b.config} is outside the joint "
                                f"limits ({b.status})")
            return self._move_q(b.q, f"branch {b.config}")

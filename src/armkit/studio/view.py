"""What the studio shows of the arm: the tool pose in the world (the controller's BASE and
TOOL folded in), the pose readout, and where everything that moves is (the scene state).

>>> from armkit.studio.session import StudioSession
>>> s = StudioSession("puma560")
>>> s.tool_pose().shape, s.readout().config
((4, 4), 'RIGHTY ABOVE NOFLIP')
>>> s.close()
"""
from __future__ import annotations

from typing import Any

import numpy as np

from armkit.studio.readout import Readout, readout
from armkit.studio.scene import SceneState
from armkit.studio.state import SessionState

__all__ = ["SessionView"]


class SessionView(SessionState):
    """The arm as the page shows it (a part of
    :class:`armkit.studio.session.StudioSession`)."""

    _arm_key: bytes = b""
    _arm: Any = None

    def world_arm(self) -> Any:
        """The robot with the controller's BASE and TOOL folded in (what the controller
        solves IK on)."""
        ctl = self.ctl
        base, tool = ctl.base, ctl.tool
        key = base.tobytes() + tool.tobytes()
        if key != self._arm_key:
            r = self.robot
            self._arm = (r if np.array_equal(base, np.eye(4)) and np.array_equal(
                tool, np.eye(4)) else r.replace(base=base @ r.base, tool=r.tool @ tool))
            self._arm_key = key
        return self._arm

    def tool_pose(self, q: np.ndarray | None = None) -> np.ndarray:
        """World pose (4, 4) of the tool at ``q`` (default: the joints shown)."""
        return np.asarray(self.world_arm().fk(self.q if q is None else q))

    def readout(self, q: np.ndarray | None = None) -> Readout:
        """The pose readout of the joints shown (or ``q``)."""
        qq = self.q if q is None else np.asarray(q, dtype=float)
        return readout(self.robot, qq, self.tool_pose(qq))

    def scene_state(self) -> SceneState:
        """Where everything that moves is now (the scene's poses)."""
        with self.lock:
            q = self.q
            ctl = self.ctl
            frames = ctl.base @ np.asarray(self.robot.link_poses(q))
            tool = self.tool_pose(q)
            r = self._live()
            line = 0
            key = None
            if r is not None:
                key = r.current_key()
                line = r.current_line()
                t = r.display_time
            elif self.scrub_time is not None and self._timeline is not None:
                key = self._timeline.key_at(self.scrub_time)
                line = self._timeline.line_at(self.scrub_time)
                t = self.scrub_time
            else:
                t = float(ctl.time)
            if key is not None:
                parts = {n: ((tool @ g) if held and g is not None else P, held, arrived)
                         for n, (P, held, arrived, g) in key.parts.items()}
                gap = key.gap
            else:
                parts = {n: (p.pose, bool(p.held), bool(p.arrived))
                         for n, p in ctl.parts.items()}
                gap = float(ctl.gripper.gap_m)
            return SceneState(float(t), q, frames, tool, gap, parts, line)

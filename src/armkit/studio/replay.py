"""The studio's view of the last finished run: its timeline (:class:`armkit.studio.live.
Timeline`), scrubbing through it, and the joint series the plot panel draws.

>>> from armkit.studio.session import StudioSession
>>> s = StudioSession("puma560", program="DRIVE 1, 10, 50", paced=False)
>>> s.run().ok, s.wait_run(30), s.scrub(0.0).ok, s.series()["q"].shape[1]
(True, True, True, 6)
>>> s.close()
"""
from __future__ import annotations

import numpy as np

from armkit.studio.live import Timeline
from armkit.studio.reply import Reply, ReplyStatus, accepted, declined
from armkit.studio.state import SessionState

__all__ = ["Replay"]


class Replay(SessionState):
    """The last run, afterwards (a part of :class:`armkit.studio.session.StudioSession`)."""

    def timeline(self) -> Timeline | None:
        """The last finished run's timeline (None before one)."""
        return self._timeline

    def scrub(self, t: float | None) -> Reply:
        """Show the last run at simulated time ``t`` (None: back to the arm as it is)."""
        if self.running:
            return declined(ReplyStatus.REFUSED, "a program is running")
        if t is None or self._timeline is None:
            self.scrub_time = None
        else:
            self.scrub_time = float(min(max(t, 0.0), self._timeline.duration))
        self.notify("state")
        return accepted("")

    def series(self) -> dict[str, np.ndarray]:
        """The last run's joint series for the plot: ``t`` (K,) s, ``q`` (K, n) and
        ``qd`` (K, n) in degrees (mm) and per second."""
        tl = self._timeline
        if tl is None:
            return {"t": np.zeros(0), "q": np.zeros((0, self.robot.n)),
                    "qd": np.zeros((0, self.robot.n))}
        from armkit.units import joint_factors

        f = np.asarray(joint_factors(self.robot.joint_types, angle="deg", length="mm"))
        return {"t": tl.t, "q": tl.q / f, "qd": tl.qd / f}

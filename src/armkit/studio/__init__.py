"""The armkit studio: the robot, its cell and its program live in the browser.

The studio's logic is plain Python and lives here, apart from the web page:

* :mod:`~armkit.studio.session`: :class:`StudioSession`, one session that several browser
  tabs watch (one holds control), made of parts, each in the module that owns it:
  :mod:`~armkit.studio.state` (the shared state, the listeners, the control holder),
  :mod:`~armkit.studio.reply` (the answer to a request), :mod:`~armkit.studio.view` (tool
  pose, readout, scene state), :mod:`~armkit.studio.jogging` (sliders, jogs, the tool
  handle's IK, the closed-form branches), :mod:`~armkit.studio.teaching` (HERE /
  touch-up / record / play back on the SQLite cell), :mod:`~armkit.studio.editor` (the
  program's text, load, save, check), :mod:`~armkit.studio.runs` (run live, pause, step,
  stop, inputs, the run's view) and :mod:`~armkit.studio.replay` (the last run's
  timeline and plot series);
* :mod:`~armkit.studio.live`: the live run, paced to the wall clock on the resumable
  machine (:mod:`armkit.program.machine`), and its timeline;
* :mod:`~armkit.studio.readout`: the pose readout (mm, VAL's O, A, T, RPY, configuration);
* :mod:`~armkit.studio.scene`: what the scene shows, as poses (link capsules, frames,
  parts, locations, obstacles), independent of any viewer;
* :mod:`~armkit.studio.app`: the web page, on viser (optional extra ``web``), imported only
  by ``armkit studio``.

A leaf layer: nothing in armkit imports it.

>>> from armkit.studio import StudioSession
>>> s = StudioSession("puma560")
>>> s.readout().config
'RIGHTY ABOVE NOFLIP'
>>> s.close()
"""
from __future__ import annotations

from typing import Any

__all__ = ["Reply", "StudioSession"]


def __getattr__(name: str) -> Any:
    if name in ("StudioSession", "Reply"):
        from armkit.studio import session

        return getattr(session, name)
    raise AttributeError(f"module 'armkit.studio' has no attribute {name!r}")

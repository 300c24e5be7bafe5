"""The studio's session: one arm in its cell, watched by several browser tabs.

Everything the page can do is a method of :class:`StudioSession`, so it is tested without
a browser. The session is made of parts, each in the module that owns it:

* :mod:`~armkit.studio.state`: the shared state, the listeners and the control holder:
  tabs connect (:meth:`~StudioSession.connect`); one holds control (the first, or the one
  that takes it with :meth:`~StudioSession.take_control`); the others watch, and what
  they ask to change is refused with a message (:mod:`~armkit.studio.reply`);
* :mod:`~armkit.studio.view`: the tool pose, the readout, the scene state;
* :mod:`~armkit.studio.jogging`: the pendant: :meth:`~StudioSession.set_joints` (the
  sliders), :meth:`~StudioSession.jog` (world / tool / joint steps),
  :meth:`~StudioSession.drag_handle` (the tool handle: IK keeping the current
  configuration), :meth:`~StudioSession.branches` and
  :meth:`~StudioSession.switch_branch` (every closed-form branch, those outside the limits
  marked). Each motion goes through the controller's checks
  (:class:`armkit.pendant.Pendant` on :class:`armkit.controller.Controller`): the arm
  never enters a limit or the floor silently; a jog while a program runs is refused;
* :mod:`~armkit.studio.teaching`: the teach operations of ``armkit teach`` on the same
  SQLite cell (:meth:`~StudioSession.here`, touch-up, delete, record, play back, to a VAL
  program);
* :mod:`~armkit.studio.editor`: the program's text, load and save,
  :meth:`~StudioSession.check` (errors with line and column);
* :mod:`~armkit.studio.runs`: :meth:`~StudioSession.run` live
  (:class:`armkit.studio.live.LiveRun`), pause, step, stop,
  :meth:`~StudioSession.set_input`, and the run's view (:meth:`~StudioSession.run_view`:
  line, log, outputs, gripper, fault);
* :mod:`~armkit.studio.replay`: afterwards, the run's timeline
  (:meth:`~StudioSession.scrub`, :meth:`~StudioSession.series`).

>>> s = StudioSession("puma560")
>>> s.set_joint(1, 30.0).ok, round(float(s.readout().joints[0]), 6)
(True, 30.0)
>>> s.close()
"""
from __future__ import annotations

import os
import tempfile
import threading
from typing import Any

import numpy as np

from armkit.errors import CellError
from armkit.studio.editor import CheckReport
from armkit.studio.jogging import MAX_HANDLE_JUMP, Branch, Jogging
from armkit.studio.live import check_rate
from armkit.studio.replay import Replay
from armkit.studio.reply import Reply, ReplyStatus
from armkit.studio.runs import RunControl, RunView
from armkit.studio.state import SESSION_TIME
from armkit.studio.teaching import Teaching

__all__ = ["MAX_HANDLE_JUMP", "SESSION_TIME", "Branch", "CheckReport", "Reply", "ReplyStatus",
           "RunView", "StudioSession"]


class StudioSession(Jogging, Teaching, RunControl, Replay):
    """The state of one studio: the arm, its cell store, the pendant, the program.

    Parameters
    ----------
    robot : Robot, zoo name, robot file or None
        None: the cell's robot, else the PUMA 560.
    cell : path, mapping, CellStore or None
        A YAML cell description, an exported folder, a SQLite work cell (its path or an
        open :class:`armkit.store.CellStore`), or None for an empty cell.
    store : path, optional
        The SQLite work cell that teaching writes to when ``cell`` is not one: created
        (with ``cell`` imported into it) when missing. Default: ``cell`` itself when it is
        a SQLite cell, else a new file in a temporary folder (:attr:`store_path` says
        where; the taught points are lost with it).
    program : str or path, optional
        A VAL program for the editor (text or a ``.val`` file), or an AML one (a ``.aml``
        file; :meth:`set_program` with ``language="AML"`` for text).
    rate : float
        Playback pace, times the wall clock (0.25 to 4).
    paced : bool
        False: runs go as fast as they can (the same events; see
        :mod:`armkit.studio.live`).
    q0 : array_like, optional
        The joints to start at (default the robot's ``ready`` pose).
    by : str, optional
        Who is teaching (stored with each location).
    """

    def __init__(self, robot: Any = None, cell: Any = None, *, store: Any = None,
                 program: Any = None, rate: float = 1.0, paced: bool = True,
                 q0: Any = None, by: str | None = None) -> None:
        import armkit.store as st
        from armkit.pendant import Pendant
        from armkit.program.session import read_source, resolve_robot

        self.lock = threading.RLock()
        self.listeners = []
        self._own_store = False
        self._tmp: tempfile.TemporaryDirectory[str] | None = None
        if isinstance(cell, st.CellStore):
            self.store = cell
        elif isinstance(cell, (str, os.PathLike)) and str(cell).lower().endswith(
                (".db", ".sqlite")) or (isinstance(cell, (str, os.PathLike))
                                        and st.is_cell_file(cell)):
            if not os.path.exists(cell):
                raise CellError(f"cell {str(cell)!r}: there is no such file")
            self.store = st.open(cell, create=False)
            self._own_store = True
        else:
            if store is None:
                self._tmp = tempfile.TemporaryDirectory(prefix="armkit-studio-")
                store = os.path.join(self._tmp.name, "studio.db")
            new = not os.path.exists(store)
            self.store = st.open(store)
            self._own_store = True
            if cell is not None and new:
                self._import(cell)
        self.store_path = str(self.store.filename)
        self.cell = self.store.to_cell()
        self.robot = resolve_robot(robot, self.cell)
        self.pendant = Pendant(self.robot, self.store, by=by)
        self.pendant.ctl = self.controller(self.robot_ready() if q0 is None else
                                           np.asarray(q0, dtype=float))
        self.rate = check_rate(rate)
        self.paced = bool(paced)
        self.manual_inputs = False
        self.language = "AML" if isinstance(program, (str, os.PathLike)) and str(
            program).lower().endswith(".aml") else "VAL"
        self.program_text = "" if program is None else read_source(
            program, suffix=".aml" if self.language == "AML" else ".val",
            language=self.language)
        self.program_name = "MAIN"
        self.run_obj = None
        self._timeline = None
        self.scrub_time = None
        self.clients = []
        self.holder = None
        self.message = ""

    def _import(self, cell: Any) -> None:
        from armkit.cell import load_cell
        from armkit.store.importer import import_cell

        if isinstance(cell, (str, os.PathLike)) and os.path.exists(cell):
            import_cell(cell, self.store, replace=True, take_robot=True)
            return
        c = load_cell(cell)              # a mapping or YAML text: write it as a file first
        import yaml

        d = tempfile.mkdtemp(prefix="armkit-studio-cell-")
        path = os.path.join(d, "cell.yaml")
        with open(path, "w", encoding="utf-8") as f:
            yaml.safe_dump(c.to_dict(), f)
        import_cell(path, self.store, replace=True, take_robot=True)

    @property
    def temporary_store(self) -> bool:
        """True when taught points go to a temporary cell (lost when the session closes)."""
        return self._tmp is not None

    def robot_ready(self) -> np.ndarray:
        """The joints a new session starts at: the robot's ``ready`` pose."""
        return np.asarray(self.robot.poses["ready"], dtype=float)

    def close(self) -> None:
        """Stop a run and close the store (when the session opened it)."""
        r = self._live()
        if r is not None:
            r.stop()
            r.wait(5.0)
        if self._own_store:
            self.store.close()
        if self._tmp is not None:
            self._tmp.cleanup()
            self._tmp = None

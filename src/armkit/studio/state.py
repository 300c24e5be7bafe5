"""What every part of a studio session shares: its state, the listeners (the page), and
the control holder (which tab may change things).

:class:`SessionState` declares the state that the parts of
:class:`armkit.studio.session.StudioSession` read and write (the pendant's motions in
:mod:`~armkit.studio.jogging`, teaching in :mod:`~armkit.studio.teaching`, the program in
:mod:`~armkit.studio.editor` and :mod:`~armkit.studio.runs`, the last run in
:mod:`~armkit.studio.replay`); the session's constructor fills it. Tabs connect
(:meth:`~SessionState.connect`); one holds control (the first, or the one that takes it
with :meth:`~SessionState.take_control`); the others watch, and what they ask to change is
refused with a message (:func:`guarded`).

>>> from armkit.studio.session import StudioSession
>>> s = StudioSession(); s.connect(1); s.connect(2)
>>> s.holder, s.set_joint(1, 10, client=2).status.value
(1, 'refused')
>>> s.close()
"""
from __future__ import annotations

import functools
import threading
from collections.abc import Callable
from typing import Any, TypeVar, cast

import numpy as np

from armkit.studio.live import LiveRun, Timeline
from armkit.studio.reply import Reply, ReplyStatus, accepted, declined

__all__ = ["SESSION_TIME", "SessionState", "guarded"]

#: a day of simulated time: the budget of a studio session's controller
SESSION_TIME = 86400.0

F = TypeVar("F", bound=Callable[..., Reply])


def guarded(*, motion: bool = False) -> Callable[[F], F]:
    """Decorate a request of the page (a method with a keyword ``client``): refused
    unless ``client`` (None: the Python caller) holds control, and with ``motion`` also
    while a program runs (:meth:`SessionState.refusal`)."""
    def wrap(f: F) -> F:
        @functools.wraps(f)
        def request(self: SessionState, *args: Any, **kwargs: Any) -> Reply:
            no = self.refusal(kwargs.get("client"), motion=motion)
            return no if no is not None else f(self, *args, **kwargs)
        return cast(F, request)
    return wrap


class SessionState:
    """The state of one studio session (filled by
    :class:`armkit.studio.session.StudioSession`), its listeners and its control holder."""

    lock: threading.RLock
    listeners: list[Callable[[str], None]]
    store: Any                      # armkit.store.CellStore
    store_path: str
    cell: Any                       # armkit.cell.Cell, re-read after teaching
    robot: Any                      # armkit.Robot
    pendant: Any                    # armkit.pendant.Pendant, on its own controller
    rate: float
    paced: bool
    manual_inputs: bool
    language: str                   # "VAL" or "AML"
    program_text: str
    program_name: str
    run_obj: LiveRun | None
    _timeline: Timeline | None
    scrub_time: float | None
    clients: list[int]
    holder: int | None
    message: str

    def notify(self, what: str) -> None:
        """Tell the listeners (the page) that ``what`` changed: ``"state"`` (the arm),
        ``"store"`` (taught data), ``"run"``, ``"program"``, ``"control"``."""
        for f in list(self.listeners):
            f(what)

    def controller(self, q0: np.ndarray, cell: Any = None) -> Any:
        """A controller for the session's robot in its cell (or ``cell``) at joints
        ``q0``, with a day of simulated time (:data:`SESSION_TIME`)."""
        from armkit.controller import Controller

        return Controller(self.robot, self.cell if cell is None else cell, q0=q0,
                          max_time=SESSION_TIME)

    # ------------------------------------------------------------------ control
    def connect(self, client: int) -> None:
        """A tab connected; the first one holds control."""
        with self.lock:
            if client not in self.clients:
                self.clients.append(client)
            if self.holder is None:
                self.holder = client
        self.notify("control")

    def disconnect(self, client: int) -> None:
        """A tab left; control passes to the tab connected longest."""
        with self.lock:
            if client in self.clients:
                self.clients.remove(client)
            if self.holder == client:
                self.holder = self.clients[0] if self.clients else None
        self.notify("control")

    def take_control(self, client: int) -> Reply:
        """Tab ``client`` takes control; the others watch.

        >>> from armkit.studio.session import StudioSession
        >>> s = StudioSession(); s.connect(1); s.connect(2)
        >>> s.set_joint(1, 10, client=2).message
        'this tab is watching: take control first'
        >>> s.take_control(2).ok, s.holder
        (True, 2)
        >>> s.close()
        """
        with self.lock:
            if client not in self.clients:
                self.clients.append(client)
            self.holder = client
        self.notify("control")
        return accepted("you have control")

    def refusal(self, client: int | None, *, motion: bool = False) -> Reply | None:
        """Why a request of ``client`` is refused now (None: it is not): another tab
        holds control, or (``motion``) a program runs."""
        if client is not None and client != self.holder:
            return declined(ReplyStatus.REFUSED, "this tab is watching: take control first")
        if motion and self.running:
            return declined(ReplyStatus.REFUSED, "a program is running: pause and stop it "
                            "before jogging")
        return None

    def _live(self) -> LiveRun | None:
        """The run under way (running or paused), else None."""
        r = self.run_obj
        return r if r is not None and not r.done else None

    @property
    def running(self) -> bool:
        """True while a program run is under way (running or paused)."""
        return self._live() is not None

    # ------------------------------------------------------------------ what is shown
    @property
    def ctl(self) -> Any:
        """The controller the arm is on now (a run's while it runs)."""
        r = self._live()
        return self.pendant.ctl if r is None else r.ctl

    @property
    def q(self) -> np.ndarray:
        """The joints shown (rad / m): the run's at its display time while one runs, the
        timeline's while scrubbing, else the arm's."""
        r = self._live()
        if r is not None:
            return r.q_display()
        if self.scrub_time is not None and self._timeline is not None:
            return self._timeline.q_at(self.scrub_time)
        return self.pendant.q

"""A vendor controller played by armkit's simulated one, for the readers' replays.

The readers (:mod:`~armkit.export.read_rapid`, :mod:`~armkit.export.read_krl`,
:mod:`~armkit.export.read_urscript`) parse an exported file and run it here: targets in
the controller's base frame, joints in the vendor's convention, a Cartesian joint move
solved among all the arm's solutions (every closed-form branch, every turn of a joint
within its limits) for the one the file's configuration data accepts (the nearest to the
present joints among those), the way a controller uses confdata or Status and Turn. A
:class:`~armkit.export.trace.Recorder` writes the events that are compared with the
original run. :class:`Replay` is what the readers' replays share (the statement loop,
interrupts, calls, blends); each reader keeps its language. Nothing here is shared with
the writers.

>>> from armkit.models import get
>>> vc = VendorController(get("puma560"))
>>> vc.move_joints(np.radians([10, 80, -90, 0, 30, 0])); len(vc.events)
1
"""
from __future__ import annotations

import abc
import itertools
import math
from collections.abc import Callable
from typing import Any

import numpy as np

from armkit.controller import Controller, JointTarget
from armkit.errors import ExportError, NoClosedFormError
from armkit.export.trace import Recorder
from armkit.export.vendor import vendor_model

__all__ = ["NUMERIC_SEEDS", "End", "Replay", "Return", "VendorController"]

#: spread seeds of the numeric IK for a robot without a closed form (see
#: :meth:`VendorController.candidates`)
NUMERIC_SEEDS = 24


class VendorController:
    """Replays motions and I/O on a :class:`~armkit.controller.Controller` of ``robot``
    in ``cell`` (a loaded Cell or None)."""

    def __init__(self, robot: Any, cell: Any = None) -> None:
        self.robot = robot
        self.vm = vendor_model(robot)
        self.ctl = Controller(robot, cell)
        self.rec = Recorder(self.ctl)
        self.events = self.rec.events
        self._speed: tuple[float, float, float] | None = None
        self._flange_tcp = np.asarray(robot.tool, dtype=float) @ self.ctl.tool
        self.line = 0
        #: called when a watched input interrupts a wait or a delay (a reader's
        #: interrupt handling); the wait or delay then goes on, as on a controller
        self.on_interrupt: Callable[[], None] | None = None

    # ------------------------------------------------------------------- frames
    def world(self, T_ctrl: np.ndarray) -> np.ndarray:
        """A pose in the controller's base frame, in the world."""
        return self.ctl.base @ self.vm.base @ T_ctrl

    def here(self) -> np.ndarray:
        """The tool point now, in the controller's base frame."""
        return np.linalg.solve(self.ctl.base @ self.vm.base, self.ctl.pose)

    def vendor_joints(self) -> np.ndarray:
        return self.vm.sign * self.ctl.q + self.vm.offset

    def armkit_joints(self, v: np.ndarray) -> np.ndarray:
        return (np.asarray(v, dtype=float) - self.vm.offset) / self.vm.sign

    def set_tcp(self, T_flange_tcp: np.ndarray) -> None:
        """The tool point in the flange frame (the file's tool data)."""
        T = np.asarray(T_flange_tcp, dtype=float)
        if not np.allclose(T, self._flange_tcp, atol=1e-12):
            self.ctl.set_tool(np.linalg.solve(np.asarray(self.robot.tool, dtype=float), T))
            self._flange_tcp = T

    def pose_of(self, v: np.ndarray, T_flange_tcp: np.ndarray | None = None) -> np.ndarray:
        """Controller-frame pose of the tool point at vendor joints ``v``."""
        q = self.armkit_joints(v)
        T = self.robot.fk(q)
        if T_flange_tcp is not None:
            T = T @ np.linalg.solve(np.asarray(self.robot.tool, dtype=float), T_flange_tcp)
        else:
            T = T @ self.ctl.tool
        return np.linalg.solve(self.vm.base, T)

    # ------------------------------------------------------------------- speed
    def speed(self, fraction: float, line_mps: float, accel_pct: float = 100.0) -> None:
        """The joint-speed fraction of rated, the straight-line speed (m/s) and the
        acceleration (percent) of the following motions."""
        s = (float(fraction), float(line_mps), float(accel_pct))
        if s != self._speed:
            self.ctl.set_speed(s[0] * 100.0)
            self.ctl.set_tool_speed(s[1])
            self.ctl.set_accel(s[2])
            self._speed = s

    # ------------------------------------------------------------------ motion
    def candidates(self, T_world: np.ndarray) -> list[np.ndarray]:
        """Every joint solution (within the limits) that puts the tool point at world pose
        ``T_world``."""
        r = self.robot
        T = np.linalg.solve(self.ctl.base, T_world) @ np.linalg.inv(self.ctl.tool)
        try:
            sols = [s.q for s in r.ik_all(T) if s.q is not None]
        except NoClosedFormError:
            sols = self._numeric_solutions(T)
        out = []
        lim = np.asarray(r.qlim, dtype=float)
        for q in sols:
            options = []
            for j, x in enumerate(q):
                if r.joint_types[j] != "R":
                    options.append([x] if lim[j, 0] - 1e-9 <= x <= lim[j, 1] + 1e-9 else [])
                    continue
                options.append([x + 2 * math.pi * k for k in (-2, -1, 0, 1, 2)
                                if lim[j, 0] - 1e-9 <= x + 2 * math.pi * k <= lim[j, 1] + 1e-9])
            for combo in itertools.product(*options):
                out.append(np.array(combo, dtype=float))
        return [q for q in out if np.allclose(r.fk(q), T, atol=1e-7)]

    def _numeric_solutions(self, T_robot: np.ndarray) -> list[np.ndarray]:
        """A robot without a closed form: numeric IK from the present joints, the present
        joints with the wrist flipped, and a fixed set of spread seeds (a controller
        knows every solution; this finds the ones near those seeds)."""
        r, q0 = self.robot, self.ctl.q
        lim = np.asarray(r.qlim, dtype=float)
        flip = q0.copy()
        if r.n >= 6:
            flip[3] += math.pi
            flip[4] = -flip[4]
            flip[5] += math.pi
        rng = np.random.default_rng(0)
        seeds = [q0, flip, *rng.uniform(np.maximum(lim[:, 0], -math.pi),
                                        np.minimum(lim[:, 1], math.pi), (NUMERIC_SEEDS, r.n))]
        out: list[np.ndarray] = []
        for s in seeds:
            res = r.ik(T_robot, q0=s)
            if res.ok and not any(np.allclose(res.q, o, atol=1e-6) for o in out):
                out.append(np.asarray(res.q))
        return out

    def solve(self, T_ctrl: np.ndarray, accept: Callable[[np.ndarray], bool] | None,
              what: str = "") -> np.ndarray:
        """The joints of a pose that ``accept`` takes (None: any), nearest the present
        joints."""
        ok = [q for q in self.candidates(self.world(T_ctrl)) if accept is None or accept(q)]
        if not ok:
            raise ExportError(f"replay: no solution of the target matches its "
                              f"configuration data ({what})", self.line)
        q0 = self.ctl.q
        return min(ok, key=lambda s: float(np.max(np.abs(s - q0))))

    def move_pose(self, T_ctrl: np.ndarray, accept: Callable[[np.ndarray], bool] | None,
                  *, via: np.ndarray | None = None, what: str = "") -> None:
        """Joint move to a pose (see :meth:`solve`)."""
        self.move_joints(self.solve(T_ctrl, accept, what), via=via)

    def move_joints(self, q: np.ndarray, *, via: np.ndarray | None = None) -> None:
        """Joint move to armkit joints ``q`` (``via``: armkit joints passed)."""
        if via is None:
            self.ctl.move(JointTarget(np.asarray(q, dtype=float)))
        else:
            self.ctl.move(JointTarget(np.asarray(q, dtype=float)),
                          via=JointTarget(np.asarray(via, dtype=float)))

    def move_line(self, T_ctrl: np.ndarray) -> None:
        self.ctl.move_straight(self.world(T_ctrl))

    # --------------------------------------------------------------------- I/O
    def out(self, port: int, on: bool) -> None:
        self.ctl.signal(int(port), bool(on))

    def wait(self, port: int, on: bool) -> None:
        while not self.ctl.wait_input(int(port), bool(on)):
            if self.on_interrupt is not None:
                self.on_interrupt()

    def input(self, port: int) -> bool:
        return bool(self.ctl.input(int(port)))

    def delay(self, seconds: float) -> None:
        end = self.ctl.time + float(seconds)
        self.ctl.delay(float(seconds))
        while self.ctl.time < end - 1e-9:          # cut short by a watched input
            if self.on_interrupt is not None:
                self.on_interrupt()
            self.ctl.delay(end - self.ctl.time)


# ---------------------------------------------------------------- the readers' glue
class Return(Exception):
    """A routine's RETURN: the routine ends (the program, when it is the main one)."""


class End(Exception):
    """The program ends (RAPID's EXIT, URScript's halt)."""


class Replay(abc.ABC):
    """What a reader's replay of its parsed program shares with the others: statements
    run one by one on a :class:`VendorController`, the routines of the interrupts the
    controller noticed run between them (and during waits and delays), a call that a
    RETURN ends, a joint move that blends into the next.

    A reader subclasses it with its statements (:meth:`stmt`), its expressions and what an
    interrupt runs (:meth:`reaction`).
    """

    def __init__(self, prog: Any, vc: VendorController) -> None:
        self.prog = prog
        self.vc = vc
        self.robot = vc.robot
        self.vars: dict[str, Any] = {}
        #: the joints of a move that blends into the next (a via point), or None
        self.via: np.ndarray | None = None
        vc.on_interrupt = self.interrupts

    def play(self, body: list[Any]) -> list[Any]:
        """Run the main routine ``body`` to its end; the recorded events."""
        try:
            self.run(body)
        except (Return, End):
            pass
        return self.vc.events

    def run(self, body: list[Any]) -> None:
        for s in body:
            self.stmt(s)
            self.interrupts()

    @abc.abstractmethod
    def stmt(self, s: Any) -> None:
        """Run one statement."""

    @abc.abstractmethod
    def eval(self, e: Any) -> Any:
        """The value of an expression."""

    def call_routine(self, body: list[Any]) -> None:
        """Run a routine's ``body``; its RETURN ends it."""
        try:
            self.run(body)
        except Return:
            pass

    def branch(self, arms: list[tuple[Any, list[Any]]], orelse: list[Any]) -> None:
        """IF ... ELSEIF ... ELSE: run the body of the first true condition, else
        ``orelse``."""
        for cond, body in arms:
            if self.eval(cond):
                self.run(body)
                return
        self.run(orelse)

    def wait_until(self, cond: Any) -> None:
        """Wait until condition ``cond`` holds, checked every 10 ms."""
        while not self.eval(cond):
            self.vc.delay(0.01)

    def interrupts(self) -> None:
        """Take every reaction the controller noticed (an input's watched edge), in
        order."""
        r = self.vc.ctl.pop_reaction()
        while r is not None:
            self.reaction(r.port)
            r = self.vc.ctl.pop_reaction()

    def reaction(self, port: int) -> None:
        """What the program does when watched input ``port`` made its transition."""

    def move_joints(self, q: np.ndarray, blend: bool = False) -> None:
        """A joint move to ``q``; ``blend``: it only passes there, on to the next move."""
        if blend:
            self.via = q
            return
        via, self.via = self.via, None
        self.vc.move_joints(q, via=via)

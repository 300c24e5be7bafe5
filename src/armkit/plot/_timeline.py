"""What a VAL run looked like at any time: joints, program line, gripper and parts (private).

A :class:`armkit.val.RunResult` keeps the sampled joints, the event log (time, line,
instruction, message) and where every part ended. From these the timeline rebuilds, for any
time t:

* the program line in progress: the first logged event at or after t (motions are logged
  when they finish, so that is the instruction being carried out);
* the gripper: open at the start, then as the controller's ``picked ...`` /
  ``gripper closed ...`` (closed) and ``released ...`` / ``gripper open ...`` / ``gripper
  relaxed`` / ``gripper moved ...`` (apart, holding nothing) events say;
* each part: a part is rigidly held by the flange from its ``picked NAME`` event to its
  ``released NAME`` event. Working backwards from its final pose, each grip offset is
  G = inv(T_flange(t_release)) . P_after_release, and before a pick the part rests at
  T_flange(t_pick) . G. Parts that were never picked stay at their final pose.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from armkit.errors import ParameterError

_CLOSE = ("picked ", "gripper closed")
_OPEN = ("released ", "gripper open", "gripper relaxed", "gripper moved")


@dataclass(frozen=True)
class PartTrack:
    """One part over the run: held intervals and the pose pieces between them."""

    name: str
    size: np.ndarray
    arrive: float
    #: (t_start, t_end, kind, M): kind "rest" (M = world pose) or "held" (M = grip offset)
    pieces: tuple[tuple[float, float, str, np.ndarray], ...]


@dataclass(frozen=True)
class RunTimeline:
    """The run at any time (see the module docstring)."""

    robot: Any
    t: np.ndarray
    q: np.ndarray
    events: tuple[Any, ...]
    gripper: tuple[tuple[float, bool], ...]
    parts: tuple[PartTrack, ...] = field(default_factory=tuple)

    @property
    def duration(self) -> float:
        return float(self.t[-1] - self.t[0]) if self.t.size else 0.0

    def q_at(self, t: float) -> np.ndarray:
        """Joints at time t, linear between samples."""
        return np.array([np.interp(t, self.t, self.q[:, j]) for j in range(self.q.shape[1])])

    def flange_at(self, t: float) -> np.ndarray:
        return np.asarray(self.robot.fk(self.q_at(t)))

    def event_at(self, t: float) -> Any:
        """The event in progress at t (the first at or after it; the last one after the end)."""
        for e in self.events:
            if e.time >= t - 1e-9:
                return e
        return self.events[-1] if self.events else None

    def line_text(self, t: float) -> str:
        e = self.event_at(t)
        if e is None:
            return ""
        return f"line {e.line}: {e.instruction}" if e.line else e.instruction

    def gripper_open(self, t: float) -> bool:
        state = True
        for when, is_open in self.gripper:
            if when <= t + 1e-9:
                state = is_open
        return state

    def holding(self, t: float) -> str | None:
        for p in self.parts:
            for a, b, kind, _ in p.pieces:
                if kind == "held" and a <= t + 1e-9 and t < b - 1e-9:
                    return p.name
        return None

    def part_poses(self, t: float) -> dict[str, np.ndarray | None]:
        """World pose (4, 4) of every part at t (None before it arrives)."""
        out: dict[str, np.ndarray | None] = {}
        for p in self.parts:
            if t < p.arrive - 1e-9:
                out[p.name] = None
                continue
            piece = p.pieces[-1]
            for pc in p.pieces:
                if pc[0] - 1e-9 <= t < pc[1] - 1e-9:
                    piece = pc
                    break
            out[p.name] = self.flange_at(t) @ piece[3] if piece[2] == "held" else piece[3]
        return out


def _robot_for(result: Any, robot: Any, cell: Any) -> Any:
    from armkit.cell import resolve_robot

    robot = resolve_robot(robot if robot is not None else getattr(result, "robot", None),
                          cell)
    n = np.asarray(result.q).shape[-1]
    if robot.n != n:
        raise ParameterError(f"the run has {n} joints but {robot.name} has {robot.n}: pass "
                             "the run's robot (robot=...)")
    return robot


def run_timeline(result: Any, *, robot: Any = None, cell: Any = None) -> RunTimeline:
    """Build the :class:`RunTimeline` of a run result (``robot``: the robot it ran on, a
    Robot, zoo name or robot file, default the cell's robot, else the PUMA 560; ``cell``:
    the cell it ran in: the loaded :class:`armkit.cell.Cell`, or any source
    :func:`armkit.cell.load_cell` takes, for part sizes and arrivals).

    Examples
    --------
    >>> import armkit.val
    >>> r = armkit.val.run("DMOVE (J1, 30)\\nDELAY 1")
    >>> tl = run_timeline(r)
    >>> tl.line_text(0.1), tl.line_text(tl.duration)
    ('line 1: DMOVE (J1, 30)', 'line 2: DELAY 1')
    """
    from armkit.cell import Cell, load_cell

    loaded = cell if cell is None or isinstance(cell, Cell) else load_cell(cell)
    robot = _robot_for(result, robot, loaded)
    tr = result.trajectory
    t = np.asarray(tr.t, dtype=np.float64)
    q = np.asarray(tr.q, dtype=np.float64).reshape(t.size, -1)
    if t.size == 0:
        t, q = np.array([0.0]), np.asarray(result.q, dtype=np.float64)[None, :]
    events = tuple(e for e in result.log if e.line or e.instruction)
    grip: list[tuple[float, bool]] = []
    picks: dict[str, list[tuple[str, float]]] = {}
    for e in result.log:
        m = e.message
        if m.startswith(_CLOSE):
            grip.append((e.time, False))
        elif m.startswith(_OPEN):
            grip.append((e.time, True))
        for head, kind in (("picked ", "pick"), ("released ", "release")):
            if m.startswith(head):
                name = m[len(head):].split(" at ")[0].strip()
                picks.setdefault(name, []).append((kind, e.time))
    specs = {p.name: p for p in loaded.parts} if loaded is not None else {}
    tl = RunTimeline(robot, t, q, events, tuple(grip))
    tracks = []
    t_end = float(t[-1])
    for name, state in result.parts.items():
        spec = specs.get(name)
        size = np.asarray(spec.size, dtype=float) if spec is not None else np.full(3, 0.04)
        arrive = _arrival(spec, picks)
        if not getattr(state, "arrived", True):
            arrive = np.inf
        tracks.append(PartTrack(name, size, arrive,
                                _pieces(tl, picks.get(name, []), np.asarray(state.pose),
                                        t_end)))
    return RunTimeline(robot, t, q, events, tuple(grip), tuple(tracks))


def _arrival(spec: Any, picks: dict[str, list[tuple[str, float]]]) -> float:
    """When a part appears (s): its ``arrive_at``, or ``arrive_delay`` after the first pick
    of the part it follows (never, if that part was never picked); 0 without a cell."""
    if spec is None:
        return 0.0
    if spec.arrive_after:
        first = [t for kind, t in picks.get(spec.arrive_after, []) if kind == "pick"]
        return first[0] + float(spec.arrive_delay) if first else float("inf")
    return float(spec.arrive_at)


def _pieces(tl: RunTimeline, marks: list[tuple[str, float]], final: np.ndarray,
            t_end: float) -> tuple[tuple[float, float, str, np.ndarray], ...]:
    """Rest/held pieces of one part from its pick/release marks, built backwards."""
    held: list[list[float]] = []
    for kind, when in marks:
        if kind == "pick":
            held.append([when, np.inf])
        elif held and held[-1][1] == np.inf:
            held[-1][1] = when
    pieces: list[tuple[float, float, str, np.ndarray]] = []
    after = final                      # the pose the part has after the current interval
    nxt = t_end
    for a, b in reversed(held):
        if b == np.inf:                # held at the end
            G = np.linalg.inv(tl.flange_at(t_end)) @ final
            pieces.append((a, max(t_end, a), "held", G))
        else:
            pieces.append((b, nxt, "rest", after))
            G = np.linalg.inv(tl.flange_at(b)) @ after
            pieces.append((a, b, "held", G))
        after = tl.flange_at(a) @ G
        nxt = a
    pieces.append((-np.inf, nxt, "rest", after))
    return tuple(reversed(pieces))

"""The work cell: named locations, scripted inputs, the gripper, parts, the floor.

A cell is read from a YAML file (or a mapping of the same shape) by :func:`load_cell` and
held as a frozen :class:`Cell` in SI units. :meth:`Cell.to_dict` writes it back in
millimetres and degrees, in the same format (see ``docs/cell.md``).
"""
from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, NoReturn

import numpy as np

from armkit.errors import CellError
from armkit.spatial import r2zyz, zyz2tr
from armkit.units import ANGLE as ANGLE_UNITS
from armkit.units import LENGTH as LENGTH_UNITS

FORMAT_VERSION = 1


# ------------------------------------------------------------------------------ records
@dataclass(frozen=True)
class Location:
    """A named location of the cell.

    Attributes
    ----------
    name : str
        Upper-case name; precision points keep their leading ``#``.
    kind : {"pose", "joints"}
        A transformation (``value`` is a (4, 4) pose, metres) or a precision point
        (``value`` holds joint values in the cell's units, see :meth:`joints_for`).
    value : ndarray, shape (4, 4) or (n,)
    angle_scale, length_scale : float
        Factors from the cell's units to radians and metres (precision points only).
    """

    name: str
    kind: str
    value: np.ndarray
    angle_scale: float = 1.0
    length_scale: float = 1.0

    def joints_for(self, joint_types: str) -> np.ndarray:
        """Joint values in SI for a robot with these joint letters (``"RRPRRR"``).

        >>> loc = Location("#A", "joints", np.array([90.0, 100.0]), math.pi / 180, 1e-3)
        >>> loc.joints_for("RP").round(4).tolist()
        [1.5708, 0.1]
        """
        if self.kind != "joints":
            raise CellError(f"location {self.name} is a transformation, not a precision point")
        if len(joint_types) != self.value.size:
            raise CellError(f"precision point {self.name} has {self.value.size} joint values; "
                            f"the robot has {len(joint_types)} joints")
        scale = np.array([self.length_scale if j == "P" else self.angle_scale
                          for j in joint_types])
        return self.value * scale


@dataclass(frozen=True)
class InputSpec:
    """How one digital input behaves.

    kind ``"schedule"``: ``events`` of (time s, on) pairs, ``initial`` before the first;
    kind ``"follows"``: the state of output ``output`` ``delay`` s earlier (``invert`` flips);
    kind ``"sensor"``: on while a part rests (not held) at location ``location``.
    """

    kind: str
    events: tuple[tuple[float, bool], ...] = ()
    initial: bool = False
    output: int = 0
    delay: float = 0.0
    invert: bool = False
    location: str = ""


@dataclass(frozen=True)
class GripperSpec:
    """The gripper: output lines that drive it, finger travel, actuation time, force.

    Attributes
    ----------
    open_signal, close_signal : int or None
        Output lines whose turning on opens / closes the gripper (``SIGNAL 5`` / ``6``).
    max_gap : float
        Finger opening when fully open (m).
    speed_s : float
        Time to open or close fully (s); ``CENTER`` takes twice as long.
    max_force : float
        Grip force when closing without a stated force (N).
    """

    open_signal: int | None = 5
    close_signal: int | None = 6
    max_gap: float = 0.08
    speed_s: float = 0.2
    max_force: float = 100.0


@dataclass(frozen=True)
class PartSpec:
    """A part of the cell.

    Attributes
    ----------
    name : str
    at : str or None
        The location it starts at (its grasp pose), or None for an explicit pose.
    pose : ndarray, shape (4, 4)
        World pose of its grasp frame (m).
    size : ndarray, shape (3,)
        Box size (m); the fingers close on ``min(size[0], size[1])``.
    grasp_tolerance : float
        Largest distance (m) between the tool point and the grasp frame for a pick.
    arrive_at : float
        Time (s) it appears at its location (0: there from the start).
    arrive_after : str or None
        If set, it appears ``arrive_delay`` s after part ``arrive_after`` was picked up.
    arrive_delay : float
    """

    name: str
    at: str | None
    pose: np.ndarray
    size: np.ndarray
    grasp_tolerance: float
    arrive_at: float = 0.0
    arrive_after: str | None = None
    arrive_delay: float = 0.0


@dataclass(frozen=True)
class Cell:
    """A work cell in SI units (build it with :func:`load_cell`).

    Attributes
    ----------
    locations : dict[str, Location]
        Upper-case names.
    inputs : dict[int, InputSpec]
    gripper : GripperSpec
    parts : tuple[PartSpec, ...]
    floor_z : float or None
        Height (m, world frame) of the collision plane; None (no cell, or a cell without
        ``floor_z``) means no floor check, so a robot working in or below its base plane
        (the planar arms lie in z = 0) can move.
    wait_timeout : float
        Default ``WAIT`` timeout (s of simulated time).
    robot : str or None
        Zoo name or robot file named by the cell.
    tool, base : ndarray (4, 4) or None
        Initial TOOL and BASE transforms.
    name, description : str
    """

    locations: dict[str, Location] = field(default_factory=dict)
    inputs: dict[int, InputSpec] = field(default_factory=dict)
    gripper: GripperSpec = field(default_factory=GripperSpec)
    parts: tuple[PartSpec, ...] = ()
    floor_z: float | None = None
    wait_timeout: float = 60.0
    robot: str | None = None
    tool: np.ndarray | None = None
    base: np.ndarray | None = None
    name: str = ""
    description: str = ""
    units: tuple[str, str] = ("mm", "deg")
    force: Any = None          # (+) armkit.controller.force.ForceSpec or None (section force:)

    def location(self, name: str) -> Location:
        """The location ``name`` (case-insensitive); an error lists the known names.

        >>> cell = load_cell({"locations": {"p": [500, 0, 300, 0, 180, 0]}})
        >>> cell.location("P").value[:3, 3].round(3).tolist()
        [0.5, 0.0, 0.3]
        """
        key = str(name).upper()
        try:
            return self.locations[key]
        except KeyError:
            raise CellError(f"the cell has no location {name!r}; known: "
                            f"{sorted(self.locations)}") from None

    def values(self, joint_types: str) -> dict[str, np.ndarray]:
        """Every location in SI: name -> (4, 4) pose or (n,) joints for ``joint_types``.

        >>> load_cell({"locations": {"#s": [0, 90]}}).values("RR")["#S"].round(4).tolist()
        [0.0, 1.5708]
        """
        return {k: (loc.value.copy() if loc.kind == "pose" else loc.joints_for(joint_types))
                for k, loc in self.locations.items()}

    def to_dict(self) -> dict[str, Any]:
        """The cell in the file format, in the units it was written in, for ``yaml.dump``.

        >>> d = load_cell({"locations": {"A": [500, 0, 300, 0, 180, 0]}}).to_dict()
        >>> d["units"], d["locations"]["A"]
        ({'length': 'mm', 'angle': 'deg'}, [500.0, 0.0, 300.0, 0.0, 180.0, 0.0])
        """
        lu, au = self.units
        L, A = 1.0 / LENGTH_UNITS[lu], 1.0 / ANGLE_UNITS[au]

        def pose(T: np.ndarray) -> list[float]:
            vals = [*(T[:3, 3] * L), *(r2zyz(T[:3, :3]) * A)]
            return [round(float(v), 9) + 0.0 for v in vals]

        out: dict[str, Any] = {"armkit_cell": FORMAT_VERSION}
        if self.name:
            out["name"] = self.name
        if self.description:
            out["description"] = self.description
        if self.robot:
            out["robot"] = self.robot
        out["units"] = {"length": lu, "angle": au}
        out["locations"] = {k: pose(loc.value) if loc.kind == "pose" else
                            (loc.value.tolist() if k.startswith("#")
                             else {"joints": loc.value.tolist()})
                            for k, loc in self.locations.items()}
        ins: dict[int, Any] = {}
        for n, spec in self.inputs.items():
            if spec.kind == "schedule":
                ev = [{"at": t, "on": on} for t, on in spec.events]
                ins[n] = {"initial": spec.initial, "events": ev} if spec.initial else ev
            elif spec.kind == "follows":
                ins[n] = {"follows": spec.output, "delay": spec.delay, "invert": spec.invert}
            else:
                ins[n] = {"sensor": spec.location}
        out["inputs"] = ins
        g = self.gripper
        out["gripper"] = {"open_signal": g.open_signal, "close_signal": g.close_signal,
                          "max_gap": g.max_gap * L, "speed_s": g.speed_s,
                          "max_force": g.max_force}
        parts = []
        for p in self.parts:
            d: dict[str, Any] = {"name": p.name, "at": p.at if p.at else pose(p.pose),
                                 "size": (p.size * L).tolist(),
                                 "grasp_tolerance": p.grasp_tolerance * L}
            if p.arrive_after:
                d["arrive"] = {"after": p.arrive_after, "delay": p.arrive_delay}
            elif p.arrive_at:
                d["arrive"] = {"at": p.arrive_at}
            parts.append(d)
        out["parts"] = parts
        if self.floor_z is not None:
            out["floor_z"] = self.floor_z * L
        out["wait_timeout"] = self.wait_timeout
        if self.tool is not None:
            out["tool"] = pose(self.tool)
        if self.base is not None:
            out["base"] = pose(self.base)
        if self.force is not None:
            out["force"] = self.force.to_dict(1.0 / L)
        return out


# ------------------------------------------------------------------------------ reading
class _Reader:
    """Converts the raw mapping, naming the key at fault in every error."""

    def __init__(self, raw: Mapping[str, Any], source: str) -> None:
        self.raw = raw
        self.source = source
        units = raw.get("units", {}) or {}
        if not isinstance(units, Mapping):
            self.fail("units", f"expected a mapping like {{length: mm, angle: deg}}, "
                               f"got {units!r}")
        lu, au = units.get("length", "mm"), units.get("angle", "deg")
        if lu not in LENGTH_UNITS:
            self.fail("units.length", f"expected one of {sorted(LENGTH_UNITS)}, got {lu!r}")
        if au not in ANGLE_UNITS:
            self.fail("units.angle", f"expected one of {sorted(ANGLE_UNITS)}, got {au!r}")
        self.L = LENGTH_UNITS[lu]
        self.A = ANGLE_UNITS[au]
        self.units = (str(lu), str(au))

    def fail(self, key: str, why: str) -> NoReturn:
        raise CellError(f"{self.source}: {key}: {why}")

    def number(self, key: str, v: Any, *, positive: bool = False, nonneg: bool = False
               ) -> float:
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
            self.fail(key, f"expected a finite number, got {v!r}")
        x = float(v)
        if positive and x <= 0:
            self.fail(key, f"expected a number > 0, got {v!r}")
        if nonneg and x < 0:
            self.fail(key, f"expected a number >= 0, got {v!r}")
        return x

    def numbers(self, key: str, v: Any, count: int | None = None) -> np.ndarray:
        if not isinstance(v, (list, tuple)):
            self.fail(key, f"expected a list of numbers, got {v!r}")
        vals = np.array([self.number(f"{key}[{i}]", x) for i, x in enumerate(v)])
        if count is not None and vals.size != count:
            self.fail(key, f"expected {count} numbers, got {vals.size}")
        return vals

    def pose(self, key: str, v: Any) -> np.ndarray:
        """[x, y, z, o, a, t] (ZYZ) or [x, y, z] (o = a = t = 0) in the cell's units."""
        vals = self.numbers(key, v)
        if vals.size not in (3, 6):
            self.fail(key, f"expected [x, y, z, o, a, t] (6 numbers) or [x, y, z], got "
                           f"{vals.size} numbers")
        oat = vals[3:] * self.A if vals.size == 6 else np.zeros(3)
        return zyz2tr(oat, vals[:3] * self.L)

    def location(self, name: str, v: Any) -> Location:
        key = f"locations.{name}"
        if isinstance(v, Mapping):
            if "joints" in v:
                return Location(name, "joints", self.numbers(f"{key}.joints", v["joints"]),
                                self.A, self.L)
            if "trans" in v:
                return Location(name, "pose", self.pose(f"{key}.trans", v["trans"]))
            self.fail(key, "expected a list [x, y, z, o, a, t], {trans: [...]} or "
                           "{joints: [...]}")
        if name.startswith("#"):
            return Location(name, "joints", self.numbers(key, v), self.A, self.L)
        return Location(name, "pose", self.pose(key, v))

    def port(self, key: str, v: Any) -> int:
        try:
            n = int(v)
        except (TypeError, ValueError):
            n = -1
        if isinstance(v, bool) or n < 1 or (isinstance(v, float) and v != n):
            self.fail(key, f"expected a signal number >= 1, got {v!r}")
        return n


def _events(r: _Reader, key: str, v: Any) -> tuple[tuple[float, bool], ...]:
    if not isinstance(v, (list, tuple)):
        r.fail(key, f"expected a list of {{at: s, on: true|false}}, got {v!r}")
    out = []
    for i, e in enumerate(v):
        if not isinstance(e, Mapping) or "at" not in e:
            r.fail(f"{key}[{i}]", f"expected {{at: s, on: true|false}}, got {e!r}")
        on = e.get("on", e.get(True, True))  # YAML 1.1 reads a bare `on:` key as True
        if not isinstance(on, bool):
            r.fail(f"{key}[{i}].on", f"expected true or false, got {on!r}")
        out.append((r.number(f"{key}[{i}].at", e["at"], nonneg=True), on))
    out.sort(key=lambda x: x[0])
    return tuple(out)


def _input(r: _Reader, key: str, v: Any) -> InputSpec:
    if isinstance(v, Mapping):
        if "follows" in v:
            return InputSpec("follows", output=r.port(f"{key}.follows", v["follows"]),
                             delay=r.number(f"{key}.delay", v.get("delay", 0.0), nonneg=True),
                             invert=bool(v.get("invert", False)))
        if "sensor" in v:
            return InputSpec("sensor", location=str(v["sensor"]).upper())
        if "events" in v:
            init = v.get("initial", False)
            if not isinstance(init, bool):
                r.fail(f"{key}.initial", f"expected true or false, got {init!r}")
            return InputSpec("schedule", events=_events(r, f"{key}.events", v["events"]),
                             initial=init)
        r.fail(key, "expected a list of {at, on} events, {events: [...], initial: ...}, "
                    "{follows: output, delay: s} or {sensor: LOCATION}")
    return InputSpec("schedule", events=_events(r, key, v))


def _part(r: _Reader, key: str, v: Any, locations: dict[str, Location],
          inputs: dict[int, InputSpec]) -> PartSpec:
    if not isinstance(v, Mapping) or "name" not in v or "at" not in v:
        r.fail(key, f"expected {{name: ..., at: LOCATION or [x, y, z, o, a, t], ...}}, "
                    f"got {v!r}")
    at = v["at"]
    if isinstance(at, str):
        loc = locations.get(at.upper())
        if loc is None or loc.kind != "pose":
            r.fail(f"{key}.at", f"expected a transformation location of the cell, got {at!r} "
                                f"(known: {sorted(k for k in locations if k[0] != '#')})")
        pose, at_name = loc.value, at.upper()
    else:
        pose, at_name = r.pose(f"{key}.at", at), None
    size = r.numbers(f"{key}.size", v.get("size", [40, 40, 40]), 3) * r.L
    if np.any(size <= 0):
        r.fail(f"{key}.size", "expected three sizes > 0")
    tol = r.number(f"{key}.grasp_tolerance", v.get("grasp_tolerance", 10.0 * 1e-3 / r.L),
                   positive=True) * r.L
    arrive = v.get("arrive", 0.0)
    at_t, after, delay = 0.0, None, 0.0
    if isinstance(arrive, Mapping):
        if "after" in arrive:
            after = str(arrive["after"])
            delay = r.number(f"{key}.arrive.delay", arrive.get("delay", 0.0), nonneg=True)
        else:
            at_t = r.number(f"{key}.arrive.at", arrive.get("at", 0.0), nonneg=True)
        if "input" in arrive:
            n = r.port(f"{key}.arrive.input", arrive["input"])
            if at_name is None:
                r.fail(f"{key}.arrive.input", "a sensed part needs a named location in `at`")
            inputs.setdefault(n, InputSpec("sensor", location=at_name))
    else:
        at_t = r.number(f"{key}.arrive", arrive, nonneg=True)
    return PartSpec(str(v["name"]), at_name, pose, size, tol, at_t, after, delay)


def _feeder(r: _Reader, key: str, v: Any, locations: dict[str, Location],
            inputs: dict[int, InputSpec]) -> list[PartSpec]:
    if not isinstance(v, Mapping) or "at" not in v:
        r.fail(key, f"expected {{name, at: LOCATION, count, first, interval, ...}}, got {v!r}")
    count = v.get("count", 1)
    if isinstance(count, bool) or not isinstance(count, int) or count < 1:
        r.fail(f"{key}.count", f"expected a whole number >= 1, got {count!r}")
    base = str(v.get("name", "part"))
    first = r.number(f"{key}.first", v.get("first", 0.0), nonneg=True)
    interval = r.number(f"{key}.interval", v.get("interval", 0.0), nonneg=True)
    common = {k: v[k] for k in ("at", "size", "grasp_tolerance") if k in v}
    out = []
    for i in range(count):
        arrive: dict[str, Any] = ({"at": first} if i == 0 else
                                  {"after": f"{base}-{i}", "delay": interval})
        if "sensor" in v:
            arrive["input"] = v["sensor"]
        out.append(_part(r, f"{key}", {"name": f"{base}-{i + 1}", "arrive": arrive, **common},
                         locations, inputs))
    return out


def load_cell(source: Any) -> Cell:
    """Read a cell description: a YAML file path, YAML text, a mapping, or a :class:`Cell`.

    Parameters
    ----------
    source : str, Path, Mapping or Cell

    Returns
    -------
    Cell
        In SI units; location names upper-case.

    Raises
    ------
    CellError
        A malformed description; the message names the key and what was expected.

    Examples
    --------
    >>> cell = load_cell({"units": {"length": "mm", "angle": "deg"},
    ...                   "locations": {"PICK-UP": [500, 100, 200, 0, 180, 0]},
    ...                   "inputs": {12: [{"at": 2.0, "on": True}]},
    ...                   "parts": [{"name": "w", "at": "PICK-UP", "size": [40, 40, 40]}]})
    >>> cell.location("pick-up").value[:3, 3].round(3).tolist(), cell.inputs[12].events
    ([0.5, 0.1, 0.2], ((2.0, True),))
    >>> cell.parts[0].size.tolist()
    [0.04, 0.04, 0.04]
    """
    if isinstance(source, Cell):
        return source
    name = "cell"
    if isinstance(source, Path) or (isinstance(source, str) and "\n" not in source
                                    and (source.endswith((".yaml", ".yml"))
                                         or _is_file(source))):
        path = Path(source)
        try:
            text = path.read_text(encoding="utf-8")
        except OSError as exc:
            raise CellError(f"cannot read cell file {str(path)!r}: {exc.strerror}") from None
        name, raw = path.name, _yaml(text, path.name)
    elif isinstance(source, str):
        raw = _yaml(source, "cell text")
    elif isinstance(source, Mapping):
        raw = source
    else:
        raise CellError(f"a cell is a YAML path, YAML text or a mapping; got "
                        f"{type(source).__name__}")
    if not isinstance(raw, Mapping):
        raise CellError(f"{name}: expected a mapping at the top level, got {type(raw).__name__}")
    return _build(raw, name)


def _is_file(text: str) -> bool:
    try:
        return Path(text).is_file()
    except (OSError, ValueError):          # too long for a file name, NUL bytes, ...
        return False


def _yaml(text: str, where: str) -> Any:
    import yaml

    try:
        return yaml.safe_load(text)
    except yaml.YAMLError as exc:
        raise CellError(f"{where}: not valid YAML: {exc}") from None


def _force(r: _Reader, raw: Any, locations: dict[str, Location]) -> Any:
    """(+) The ``force:`` section (contact model for force sensing), or None."""
    if raw is None:
        return None
    from armkit.controller.force import parse_force

    return parse_force(r, raw, locations)


def _mapping(r: _Reader, raw: Mapping[str, Any], key: str) -> Mapping[Any, Any]:
    v = raw.get(key)
    if v is None:
        return {}
    if not isinstance(v, Mapping):
        r.fail(key, f"expected a mapping, got {v!r}")
    return v


def _sequence(r: _Reader, raw: Mapping[str, Any], key: str) -> list[Any]:
    v = raw.get(key)
    if v is None:
        return []
    if not isinstance(v, (list, tuple)):
        r.fail(key, f"expected a list, got {v!r}")
    return list(v)


def _build(raw: Mapping[str, Any], source: str) -> Cell:
    version = raw.get("armkit_cell", FORMAT_VERSION)
    if version != FORMAT_VERSION:
        raise CellError(f"{source}: armkit_cell: expected {FORMAT_VERSION}, got {version!r}")
    known = {"armkit_cell", "name", "description", "robot", "units", "locations", "inputs",
             "force",
             "gripper", "parts", "feeders", "floor_z", "wait_timeout", "tool", "base"}
    extra = set(raw) - known
    if extra:
        raise CellError(f"{source}: unknown key(s) {sorted(map(str, extra))}; known: "
                        f"{sorted(known)}")
    r = _Reader(raw, source)
    locations: dict[str, Location] = {}
    for k, v in _mapping(r, raw, "locations").items():
        key = str(k).upper()
        if key in locations:
            r.fail(f"locations.{k}", "defined twice (names are case-insensitive)")
        locations[key] = r.location(key, v)
    inputs: dict[int, InputSpec] = {}
    for k, v in _mapping(r, raw, "inputs").items():
        inputs[r.port(f"inputs.{k}", k)] = _input(r, f"inputs.{k}", v)
    g = _mapping(r, raw, "gripper")
    sig = {}
    for s, default in (("open_signal", 5), ("close_signal", 6)):
        val = g.get(s, default)
        sig[s] = None if val is None else r.port(f"gripper.{s}", val)
    gripper = GripperSpec(
        sig["open_signal"], sig["close_signal"],
        r.number("gripper.max_gap", g.get("max_gap", 0.08 / r.L), positive=True) * r.L,
        r.number("gripper.speed_s", g.get("speed_s", 0.2), nonneg=True),
        r.number("gripper.max_force", g.get("max_force", 100.0), positive=True))
    parts: list[PartSpec] = []
    for i, p in enumerate(_sequence(r, raw, "parts")):
        parts.append(_part(r, f"parts[{i}]", p, locations, inputs))
    for i, f in enumerate(_sequence(r, raw, "feeders")):
        parts.extend(_feeder(r, f"feeders[{i}]", f, locations, inputs))
    names = [p.name for p in parts]
    dup = sorted({n for n in names if names.count(n) > 1})
    if dup:
        r.fail("parts", f"part names must be unique; repeated: {dup}")
    for p in parts:
        if p.arrive_after is not None and p.arrive_after not in names:
            r.fail(f"parts.{p.name}.arrive.after", f"no part named {p.arrive_after!r}")
    for n, spec in inputs.items():
        if spec.kind == "sensor" and spec.location not in locations:
            r.fail(f"inputs.{n}.sensor", f"no location {spec.location!r} in the cell")
    robot = raw.get("robot")
    return Cell(
        locations=locations, inputs=inputs, gripper=gripper, parts=tuple(parts),
        floor_z=(None if raw.get("floor_z") is None
                 else r.number("floor_z", raw["floor_z"]) * r.L),
        wait_timeout=r.number("wait_timeout", raw.get("wait_timeout", 60.0), positive=True),
        robot=None if robot is None else str(robot),
        tool=None if raw.get("tool") is None else r.pose("tool", raw["tool"]),
        base=None if raw.get("base") is None else r.pose("base", raw["base"]),
        name=str(raw.get("name", "")), description=str(raw.get("description", "")),
        units=r.units, force=_force(r, raw.get("force"), locations))


__all__ = ["Cell", "GripperSpec", "InputSpec", "Location", "PartSpec", "load_cell"]

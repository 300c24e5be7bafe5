"""The records of a work cell, in SI units: locations, inputs, gripper, parts, paths, force.

A :class:`Cell` is built by :func:`armkit.cell.load_cell` (from any cell source) and never
changed afterwards. :meth:`Cell.to_dict` writes it back in the units it was written in, in
the same format (see ``docs/cell.md``).
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np

from armkit.errors import CellError
from armkit.spatial import r2zyz
from armkit.units import ANGLE as ANGLE_UNITS
from armkit.units import LENGTH as LENGTH_UNITS

if TYPE_CHECKING:  # pragma: no cover
    from armkit.cell.force import ForceSpec
    from armkit.cell.obstacles import Obstacle, Shape
    from armkit.model import Robot

#: the ``armkit_cell:`` format version this armkit reads and writes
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

        >>> loc = Location("#A", "joints", np.array([90.0, 100.0]), np.pi / 180, 1e-3)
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
    shape : Shape or None
        Its solid for collision checks and drawings (centred on the grasp frame); None: the
        box of ``size``.
    """

    name: str
    at: str | None
    pose: np.ndarray
    size: np.ndarray
    grasp_tolerance: float
    arrive_at: float = 0.0
    arrive_after: str | None = None
    arrive_delay: float = 0.0
    shape: Shape | None = None


@dataclass(frozen=True)
class CellPath:
    """A named path of a work cell: the names of the locations it passes, in order.

    >>> CellPath("ROUND", ("A", "#B")).points
    ('A', '#B')
    """

    name: str
    points: tuple[str, ...] = ()


#: below this (m), in every coordinate of every pose location, a cell looks as if written
#: in metres with the default mm (see :meth:`Cell.units_hint`)
TINY_LOCATION = 5e-3


@dataclass(frozen=True)
class Cell:
    """A work cell in SI units (build it with :func:`armkit.cell.load_cell`).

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
        Initial TOOL and BASE transforms (the program's, VAL's ``TOOL`` and ``BASE``).
    robot_mount : ndarray (4, 4) or None
        Where the robot stands: the pose of its base frame in the cell's world frame (key
        ``robot_mount``; None: at the world origin). Distinct from VAL's BASE, which a
        program sets on top of it; the floor, the parts, the obstacles and the locations
        stay in the world frame. ``armkit.studies.placement`` writes it.
    name, description : str
    units : (str, str)
        The length and angle units the source was written in (what :meth:`to_dict` writes).
    force : ForceSpec or None
        The ``force:`` section (contact model for force sensing), None without one.
    paths : tuple of CellPath
        Named paths (a SQLite work cell keeps them; a YAML description has none).
    robot_model : Robot or None
        The robot itself when the source holds it (a robot stored in a SQLite work cell,
        which may not be in the zoo); None: ``robot`` names it.
    obstacles : tuple of Obstacle
        The fixed solids of the cell (:mod:`armkit.cell.obstacles`), checked for collision
        with every motion.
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
    force: ForceSpec | None = None
    paths: tuple[CellPath, ...] = ()
    robot_model: Robot | None = None
    obstacles: tuple[Obstacle, ...] = ()
    robot_mount: np.ndarray | None = None

    def location(self, name: str) -> Location:
        """The location ``name`` (case-insensitive); an error lists the known names.

        >>> from armkit.cell import load_cell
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

    def units_hint(self, reach: float) -> str:
        """A hint for a target out of reach when the cell's units look wrong, else ``""``:
        every coordinate of every pose location is below :data:`TINY_LOCATION` (5 mm)
        while the robot reaches ``reach`` m (at least 20 times that): most likely a cell
        written in metres without a ``units:`` key (the default is mm, deg).

        >>> from armkit.cell import load_cell
        >>> hint = load_cell({"locations": {"p": [0.5, 0, 0.5, 0, 180, 0]}}).units_hint(0.9)
        >>> for part in hint.split("; "):
        ...     print(part)
        the cell's units are mm, deg (the default)
        a cell in metres needs `units: {length: m, angle: deg}`
        >>> load_cell({"locations": {"p": [500, 0, 500, 0, 180, 0]}}).units_hint(0.9)
        ''
        """
        poses = [loc.value[:3, 3] for loc in self.locations.values() if loc.kind == "pose"]
        length, angle = self.units
        if not poses or length == "m" or not reach >= 20 * TINY_LOCATION or \
                float(np.abs(np.array(poses)).max()) >= TINY_LOCATION:
            return ""
        default = " (the default)" if self.units == ("mm", "deg") else ""
        return (f"the cell's units are {length}, {angle}{default}; a cell in metres needs "
                f"`units: {{length: m, angle: {angle}}}`")

    def values(self, joint_types: str) -> dict[str, np.ndarray]:
        """Every location in SI: name -> (4, 4) pose or (n,) joints for ``joint_types``.

        >>> from armkit.cell import load_cell
        >>> load_cell({"locations": {"#s": [0, 90]}}).values("RR")["#S"].round(4).tolist()
        [0.0, 1.5708]
        """
        return {k: (loc.value.copy() if loc.kind == "pose" else loc.joints_for(joint_types))
                for k, loc in self.locations.items()}

    def to_dict(self) -> dict[str, Any]:
        """The cell in the file format, in the units it was written in, for ``yaml.dump``.

        >>> from armkit.cell import load_cell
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
            if p.shape is not None:
                d["shape"] = p.shape.to_dict(1.0 / L)
            parts.append(d)
        out["parts"] = parts
        if self.floor_z is not None:
            out["floor_z"] = self.floor_z * L
        out["wait_timeout"] = self.wait_timeout
        if self.tool is not None:
            out["tool"] = pose(self.tool)
        if self.base is not None:
            out["base"] = pose(self.base)
        if self.robot_mount is not None:
            out["robot_mount"] = pose(self.robot_mount)
        if self.force is not None:
            out["force"] = self.force.to_dict(1.0 / L)
        if self.obstacles:
            out["obstacles"] = [{"name": o.name, "shape": o.shape.to_dict(1.0 / L),
                                 "pose": o.at if o.at else pose(o.pose)}
                                for o in self.obstacles]
        return out


__all__ = ["FORMAT_VERSION", "Cell", "CellPath", "GripperSpec", "InputSpec", "Location",
           "PartSpec"]

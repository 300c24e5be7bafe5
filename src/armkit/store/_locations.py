"""Locations, paths and frames of a work cell (mixed into :class:`CellStore`).

Numbers are kept in the cell's units; the records handed out are SI.
"""
from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from typing import TYPE_CHECKING, Any

import numpy as np

from armkit.errors import ParameterError, UnknownNameError
from armkit.store import _units
from armkit.store._common import (
    check_limits,
    check_name,
    dumps,
    loads,
    now,
    pose_matrix,
    vector,
    who,
)
from armkit.store.records import Frame, Location, Path, PathPoint

if TYPE_CHECKING:  # pragma: no cover
    from armkit.store._db import Database

_LOC_COLS = "name, kind, value, joints, config, robot, taught_by, taught_at"


def _config_text(config: Any) -> str | None:
    if config is None:
        return None
    labels = [config] if isinstance(config, str) else list(config)
    for c in labels:
        if not isinstance(c, str) or not c.replace("_", "").isalnum():
            raise ParameterError(f"config: expected labels such as 'LEFTY', got {c!r}")
    return ",".join(sorted({c.upper() for c in labels}))


def _trans_of_pose(T: np.ndarray) -> np.ndarray:
    from armkit.spatial import r2zyz

    return np.concatenate([T[:3, 3], r2zyz(T[:3, :3])])


def _pose_of_trans(tr: np.ndarray) -> np.ndarray:
    from armkit.spatial import zyz2tr

    return zyz2tr(tr[..., 3:], tr[..., :3])


def _path_point(p: Any, i: int) -> PathPoint:
    if isinstance(p, PathPoint):
        pp = p
    elif isinstance(p, str):
        pp = PathPoint(p)
    elif isinstance(p, Mapping) and "location" in p:
        pp = PathPoint(p["location"], p.get("speed"), p.get("dwell", 0.0) or 0.0)
    else:
        raise ParameterError(f"path point {i}: expected a location name, a PathPoint or "
                             f"{{location, speed, dwell}}, got {p!r}")
    check_name(pp.location, f"path point {i} location", allow_hash=True)
    speed = None if pp.speed is None else float(pp.speed)
    if speed is not None and not 0.0 < speed <= 100.0:
        raise ParameterError(f"path point {i}: speed must be a percentage in (0, 100], got "
                             f"{pp.speed!r}")
    dwell = float(pp.dwell)
    if not dwell >= 0.0 or dwell == float("inf"):
        raise ParameterError(f"path point {i}: dwell must be a time >= 0 s, got {pp.dwell!r}")
    return PathPoint(pp.location, speed, dwell)


def _frozen(a: np.ndarray | None) -> np.ndarray | None:
    if a is not None:
        a.setflags(write=False)
    return a


def _number_lists(texts: Sequence[str | None]) -> list[Any]:
    """JSON lists of numbers (or None) -> float64 arrays (or None), parsed in one go."""
    present = [t for t in texts if t]
    if not present:
        return [None] * len(texts)
    flat = np.fromstring(",".join(t[1:-1] for t in present), sep=",")
    lens = [t.count(",") + 1 for t in present]
    if flat.size != sum(lens):  # something unexpected in the text: take the slow road
        return [None if t is None else np.array(loads(t), dtype=np.float64) for t in texts]
    if min(lens) == max(lens):  # the usual case: all of one length, no slicing needed
        parts = iter(flat.reshape(len(lens), lens[0]))
    else:
        parts = iter(np.split(flat, np.cumsum(lens)[:-1]))
    return [next(parts) if t else None for t in texts]


class LocationsMixin:
    """Locations, paths, frames."""

    _db: Database
    filename: str

    if TYPE_CHECKING:  # pragma: no cover
        @property
        def units(self) -> dict[str, str]: ...
        @property
        def robot_name(self) -> str | None: ...
        def robot(self, name: str | None = None) -> Any: ...
        def _robot_or_none(self, name: str | None) -> Any: ...

    # ------------------------------------------------------------------ helpers
    def _revolute(self, robot_name: str | None, n: int) -> list[bool]:
        """Which joints are revolute (all, when the robot is unknown)."""
        try:
            robot = self._robot_or_none(robot_name)
        except UnknownNameError:
            robot = None
        if robot is None or robot.n != n:
            return [True] * n
        return [lk.revolute for lk in robot.links]

    def _record(self, row: Sequence[Any], units: Mapping[str, str]) -> Location:
        name, kind, value, joints, config, robot, by, at = row
        cfg = frozenset(config.split(",")) if config else frozenset()
        q = None
        if joints is not None:
            jv = loads(joints)
            q = _units.joints_to_si(jv, self._revolute(robot, len(jv)), units)
        if kind == "precision":
            v = loads(value)
            q = _units.joints_to_si(v, self._revolute(robot, len(v)), units)
            return Location(name, kind, None, None, _frozen(q), cfg, robot, by, at)
        tr = _units.trans_to_si(loads(value), units)
        return Location(name, kind, _frozen(_pose_of_trans(tr)), _frozen(tr), _frozen(q), cfg,
                        robot, by, at)

    def _loc_row(self, name: str) -> Any:
        rows = self._db.query(f"SELECT id, {_LOC_COLS} FROM locations WHERE name = ?", (name,))
        return rows[0] if rows else None

    # ------------------------------------------------------------------ locations
    def save_location(self, name: str, *, pose: Any = None, trans: Any = None,
                      joints: Any = None, config: Iterable[str] | None = None,
                      robot: str | None = None, by: str | None = None,
                      replace: bool = False) -> Location:
        """Store a location taught (or typed in) now.

        A name starting with ``#`` is a precision point: give its ``joints``. Any other
        name is a transformation: give ``pose`` (4, 4) or ``trans`` (6,) = (x, y, z, o, a,
        t) in m and rad, and optionally the ``joints`` and ``config`` it was taught at.

        Parameters
        ----------
        robot : str, optional
            The robot taught with (default the cell's); joints are checked against its
            limits.
        replace : bool
            Overwrite a location of the same name (it keeps its place in the list);
            otherwise a duplicate name is refused.

        Raises
        ------
        ParameterError
            Duplicate name, joints outside the limits, a bad name.
        UnknownNameError
            Unknown robot.

        >>> import tempfile, os
        >>> from armkit.store import open as open_cell
        >>> cell = open_cell(os.path.join(tempfile.mkdtemp(), "c.db"))
        >>> cell.set_robot("planar2")
        >>> cell.save_location("#P1", joints=[0.1, 9.0])
        Traceback (most recent call last):
        ...
        armkit.errors.ParameterError: #P1: joint 2 = 515.662 deg is outside planar2's limits [-170, 170] deg
        """
        check_name(name, "location", allow_hash=True)
        precision = name.startswith("#")
        rob = self._robot_or_none(robot)
        rname = robot if robot is not None else self.robot_name
        q = None
        if joints is not None:
            q = vector(joints, f"{name}: joints", rob.n if rob is not None else None)
            if rob is not None:
                check_limits(rob, q, name)
        units = self.units
        rev = [lk.revolute for lk in rob.links] if rob is not None else (
            [True] * (0 if q is None else q.size))
        if precision:
            if pose is not None or trans is not None:
                raise ParameterError(f"{name} is a precision point (leading '#'): give its "
                                     f"joints, not a pose")
            if q is None:
                raise ParameterError(f"{name} is a precision point: joints are needed")
            value, jtext = dumps(_units.joints_from_si(q, rev, units)), None
            kind = "precision"
        else:
            if (pose is None) == (trans is None):
                raise ParameterError(f"{name} is a transformation: give exactly one of pose "
                                     f"(4x4) or trans (x, y, z, o, a, t); got "
                                     f"{'both' if pose is not None else 'neither'}")
            tr = (_trans_of_pose(pose_matrix(pose, f"{name}: pose")) if pose is not None
                  else vector(trans, f"{name}: trans", 6))
            value = dumps(_units.trans_from_si(tr, units))
            jtext = None if q is None else dumps(_units.joints_from_si(q, rev, units))
            kind = "trans"
        cfg, by, at = _config_text(config), who(by), now()
        with self._db.write():
            old = self._loc_row(name)
            if old is not None and not replace:
                raise ParameterError(f"location {old[1]} already exists (taught by {old[7]} "
                                     f"at {old[8]}); choose another name or replace it")
            if old is None:
                self._db.execute(f"INSERT INTO locations ({_LOC_COLS}) VALUES "
                                 f"(?, ?, ?, ?, ?, ?, ?, ?)",
                                 (name, kind, value, jtext, cfg, rname, by, at))
            else:
                self._db.execute("UPDATE locations SET name = ?, value = ?, joints = ?, "
                                 "config = ?, robot = ?, taught_by = ?, taught_at = ? "
                                 "WHERE id = ?", (name, value, jtext, cfg, rname, by, at,
                                                  old[0]))
        return self._record((name, kind, value, jtext, cfg, rname, by, at), units)

    def location(self, name: str) -> Location:
        """A stored location by name (case-insensitive; ``#NAME`` for a precision point)."""
        row = self._loc_row(name)
        if row is None:
            raise UnknownNameError(self._unknown("location", name, "locations"))
        return self._record(row[1:], self.units)

    def has_location(self, name: str) -> bool:
        """Is there a location of this name?"""
        return self._loc_row(name) is not None

    def locations(self, kind: str | None = None) -> list[Location]:
        """Every location in teaching order (``kind`` "trans" or "precision" to filter).

        Transformations are converted in one batch, so 10,000 load in a few ms."""
        if kind not in (None, "trans", "precision"):
            raise ParameterError(f"kind: expected 'trans', 'precision' or None, got {kind!r}")
        with self._db.read():
            units = self.units
            sql = f"SELECT {_LOC_COLS} FROM locations"
            rows = self._db.query(sql + (" WHERE kind = ?" if kind else "") + " ORDER BY id",
                                  (kind,) if kind else ())
        if not rows:
            return []
        # values are JSON lists of numbers: parse them all in one C call, then slice
        values = _number_lists([r[2] for r in rows])
        joints = _number_lists([r[3] for r in rows])
        trans = [i for i, r in enumerate(rows) if r[1] == "trans"]
        poses: dict[int, tuple[np.ndarray, np.ndarray]] = {}
        if trans:
            tr = np.array([values[i] if values[i].size == 6 else _units.pad6(values[i])
                           for i in trans], dtype=np.float64)
            scale = np.array(_units._trans_scales(units))
            tr = np.where(scale != 1.0, tr * scale, tr)
            T = _pose_of_trans(tr)
            T.setflags(write=False)  # the records are frozen: so are their arrays
            tr.setflags(write=False)
            poses = {i: (T[k], tr[k]) for k, i in enumerate(trans)}
        qs: dict[int, np.ndarray] = {}
        groups: dict[tuple[Any, int], list[int]] = {}
        for i, r in enumerate(rows):
            jv = values[i] if r[1] == "precision" else joints[i]
            if jv is not None:
                groups.setdefault((r[5], len(jv)), []).append(i)
        for (robot, n), idx in groups.items():
            scale = np.array(_units._joint_scales(self._revolute(robot, n), units))
            a = np.array([values[i] if rows[i][1] == "precision" else joints[i] for i in idx],
                         dtype=np.float64)
            a = np.where(scale != 1.0, a * scale, a)
            a.setflags(write=False)
            qs.update(zip(idx, a))
        out: list[Location] = []
        empty: frozenset[str] = frozenset()
        for i, (name, kind_, _, _, config, robot, by, at) in enumerate(rows):
            cfg = frozenset(config.split(",")) if config else empty
            pose, trv = poses.get(i, (None, None))
            out.append(Location(name, kind_, pose, trv, qs.get(i), cfg, robot, by, at))
        return out

    def rename_location(self, old: str, new: str) -> None:
        """Rename a location; paths that use it follow. The kind cannot change."""
        check_name(new, "location", allow_hash=True)
        if old.startswith("#") != new.startswith("#"):
            raise ParameterError(f"rename {old} -> {new}: a precision point keeps its '#' and "
                                 f"a transformation has none")
        with self._db.write():
            row = self._loc_row(old)
            if row is None:
                raise UnknownNameError(self._unknown("location", old, "locations"))
            clash = self._loc_row(new)
            if clash is not None and clash[0] != row[0]:
                raise ParameterError(f"cannot rename {old} to {new}: {clash[1]} already exists")
            self._db.execute("UPDATE locations SET name = ? WHERE id = ?", (new, row[0]))
            for p in self.paths():
                if any(pp.location.lower() == old.lower() for pp in p.points):
                    pts = [PathPoint(new, pp.speed, pp.dwell) if pp.location.lower()
                           == old.lower() else pp for pp in p.points]
                    self._write_path(p.name, pts, p.saved_by, p.saved_at, replace=True)
            for f in self.frames():
                if any(x.lower() == old.lower() for x in f.points):
                    fpts = [new if x.lower() == old.lower() else x for x in f.points]
                    self._db.execute("UPDATE frames SET points = ? WHERE name = ?",
                                     (dumps(fpts), f.name))

    def delete_location(self, name: str) -> None:
        """Delete a location; refused while a path uses it."""
        with self._db.write():
            row = self._loc_row(name)
            if row is None:
                raise UnknownNameError(self._unknown("location", name, "locations"))
            users = [p.name for p in self.paths()
                     if any(pp.location.lower() == name.lower() for pp in p.points)]
            if users:
                raise ParameterError(f"location {row[1]} is used by path(s) "
                                     f"{', '.join(users)}; edit or delete them first")
            self._db.execute("DELETE FROM locations WHERE id = ?", (row[0],))

    def _unknown(self, what: str, name: str, table: str) -> str:
        col = "name"
        names = [r[0] for r in self._db.query(f"SELECT DISTINCT {col} FROM {table} "
                                               f"ORDER BY {col} LIMIT 21")]
        more = ", ..." if len(names) > 20 else ""
        known = ", ".join(names[:20]) + more if names else "none yet"
        return f"no {what} named {name!r} in {self.filename} (known: {known})"

    # ------------------------------------------------------------------ paths
    def save_path(self, name: str, points: Iterable[Any], *, replace: bool = False,
                  by: str | None = None) -> Path:
        """Store a path: an ordered list of location names (or :class:`PathPoint` with a
        speed % and a dwell time). Every location must exist.

        >>> import tempfile, os
        >>> from armkit.store import open as open_cell
        >>> cell = open_cell(os.path.join(tempfile.mkdtemp(), "c.db"))
        >>> _ = cell.save_location("#A", joints=[0.0]); _ = cell.save_location("#B", joints=[1.0])
        >>> cell.save_path("PATH1", ["#A", "#B"]).locations
        ('#A', '#B')
        """
        check_name(name, "path")
        pts = [_path_point(p, i) for i, p in enumerate(points, start=1)]
        if not pts:
            raise ParameterError(f"path {name}: needs at least one point")
        with self._db.write():
            for i, pp in enumerate(pts, start=1):
                if self._loc_row(pp.location) is None:
                    raise UnknownNameError(f"path {name}, point {i}: " + self._unknown(
                        "location", pp.location, "locations"))
            return self._write_path(name, pts, who(by), now(), replace=replace)

    def _write_path(self, name: str, pts: Sequence[PathPoint], by: str | None,
                    at: str | None, *, replace: bool) -> Path:
        rows = self._db.query("SELECT name FROM paths WHERE name = ?", (name,))
        if rows and not replace:
            raise ParameterError(f"path {rows[0][0]} already exists; choose another name or "
                                 f"replace it")
        text = dumps([[p.location, p.speed, p.dwell] for p in pts])
        self._db.execute("INSERT INTO paths (name, points, saved_by, saved_at) VALUES "
                         "(?, ?, ?, ?) ON CONFLICT(name) DO UPDATE SET name = excluded.name, "
                         "points = excluded.points, saved_by = excluded.saved_by, "
                         "saved_at = excluded.saved_at", (name, text, by, at))
        return Path(name, tuple(pts), by, at)

    @staticmethod
    def _path_record(row: Sequence[Any]) -> Path:
        name, pts, by, at = row
        return Path(name, tuple(PathPoint(a, b, c) for a, b, c in loads(pts)), by, at)

    def path(self, name: str) -> Path:
        """A stored path by name."""
        rows = self._db.query("SELECT name, points, saved_by, saved_at FROM paths WHERE "
                              "name = ?", (name,))
        if not rows:
            raise UnknownNameError(self._unknown("path", name, "paths"))
        return self._path_record(rows[0])

    def paths(self) -> list[Path]:
        """Every stored path, by name."""
        return [self._path_record(r) for r in self._db.query(
            "SELECT name, points, saved_by, saved_at FROM paths ORDER BY name")]

    def rename_path(self, old: str, new: str) -> None:
        """Rename a path."""
        check_name(new, "path")
        with self._db.write():
            p = self.path(old)
            if new.lower() != old.lower() and self._db.query(
                    "SELECT 1 FROM paths WHERE name = ?", (new,)):
                raise ParameterError(f"cannot rename path {old} to {new}: {new} exists")
            self._db.execute("UPDATE paths SET name = ? WHERE name = ?", (new, p.name))

    def delete_path(self, name: str) -> None:
        """Delete a path (its locations stay)."""
        with self._db.write():
            self.path(name)
            self._db.execute("DELETE FROM paths WHERE name = ?", (name,))

    # ------------------------------------------------------------------ frames
    def save_frame(self, name: str, pose: Any, *, points: Sequence[str] = (),
                   replace: bool = False, by: str | None = None) -> Frame:
        """Store a frame: its pose (4, 4) and, optionally, the location names that defined
        it (VAL ``FRAME(P1, P2, P3)``; the caller computes the pose)."""
        check_name(name, "frame")
        T = pose_matrix(pose, f"frame {name}")
        pts = tuple(check_name(p, f"frame {name} point", allow_hash=True) for p in points)
        value = dumps(_units.trans_from_si(_trans_of_pose(T), self.units))
        by, at = who(by), now()
        with self._db.write():
            rows = self._db.query("SELECT name FROM frames WHERE name = ?", (name,))
            if rows and not replace:
                raise ParameterError(f"frame {rows[0][0]} already exists; choose another "
                                     f"name or replace it")
            self._db.execute("INSERT INTO frames (name, value, points, saved_by, saved_at) "
                             "VALUES (?, ?, ?, ?, ?) ON CONFLICT(name) DO UPDATE SET value = "
                             "excluded.value, points = excluded.points, saved_by = "
                             "excluded.saved_by, saved_at = excluded.saved_at",
                             (name, value, dumps(list(pts)), by, at))
        return self.frame(name)

    def _frame_record(self, row: Sequence[Any], units: Mapping[str, str]) -> Frame:
        name, value, pts, by, at = row
        T = _pose_of_trans(_units.trans_to_si(loads(value), units))
        return Frame(name, T, tuple(loads(pts)), by, at)

    def frame(self, name: str) -> Frame:
        """A stored frame by name."""
        rows = self._db.query("SELECT name, value, points, saved_by, saved_at FROM frames "
                              "WHERE name = ?", (name,))
        if not rows:
            raise UnknownNameError(self._unknown("frame", name, "frames"))
        return self._frame_record(rows[0], self.units)

    def frames(self) -> list[Frame]:
        """Every stored frame, by name."""
        units = self.units
        return [self._frame_record(r, units) for r in self._db.query(
            "SELECT name, value, points, saved_by, saved_at FROM frames ORDER BY name")]

    def delete_frame(self, name: str) -> None:
        """Delete a frame."""
        with self._db.write():
            self.frame(name)
            self._db.execute("DELETE FROM frames WHERE name = ?", (name,))

    # ------------------------------------------------------------------ units
    def _convert_units(self, old: Mapping[str, str], new: Mapping[str, str]) -> None:
        for id_, kind, value, joints, robot in self._db.query(
                "SELECT id, kind, value, joints, robot FROM locations"):
            v = loads(value)
            if kind == "trans":
                v = _units.trans_from_si(_units.trans_to_si(v, old), new)
            else:
                rev = self._revolute(robot, len(v))
                v = _units.joints_from_si(_units.joints_to_si(v, rev, old), rev, new)
            j = loads(joints) if joints else None
            if j is not None:
                rev = self._revolute(robot, len(j))
                j = _units.joints_from_si(_units.joints_to_si(j, rev, old), rev, new)
            self._db.execute("UPDATE locations SET value = ?, joints = ? WHERE id = ?",
                             (dumps(v), None if j is None else dumps(j), id_))
        for name, value in self._db.query("SELECT name, value FROM frames"):
            v = _units.trans_from_si(_units.trans_to_si(loads(value), old), new)
            self._db.execute("UPDATE frames SET value = ? WHERE name = ?", (dumps(v), name))

"""The work cell: one SQLite file holding robots, locations, paths, frames, programs,
recordings and runs (see :mod:`armkit.store`).

>>> import os, tempfile
>>> import numpy as np
>>> from armkit.store import open as open_cell
>>> cell = open_cell(os.path.join(tempfile.mkdtemp(), "cell.db"))
>>> cell.set_robot("planar2")
>>> loc = cell.save_location("#HOME", joints=[0.0, 0.5])
>>> cell.location("#home").joints.round(3).tolist()
[0.0, 0.5]
>>> cell.close()
"""
from __future__ import annotations

import contextlib
import os
from collections.abc import Iterator, Mapping
from typing import Any

from armkit.cell import Cell, CellPath, cell_from_mapping
from armkit.errors import CellError, ParameterError, UnknownNameError
from armkit.store import _units
from armkit.store._common import check_name, dumps, loads, now, who
from armkit.store._db import Database
from armkit.store._history import HistoryMixin
from armkit.store._locations import LocationsMixin

#: the description keys the store keeps as the cell's setup (everything but these)
_NOT_SETUP = ("armkit_cell", "robot", "units", "locations")


class CellStore(LocationsMixin, HistoryMixin):
    """An open work cell. Get one with :func:`armkit.store.open`.

    Every method that changes the cell is one transaction; group several with
    :meth:`transaction`. Values in and out are SI (m, rad, s).
    """

    def __init__(self, path: str | os.PathLike[str] = "armkit.db", *, create: bool = True,
                 check: bool = True, timeout: float | None = None) -> None:
        if not isinstance(path, (str, os.PathLike)):
            from armkit.errors import ParameterError

            raise ParameterError(f"a work cell is opened by its file's path: expected a str "
                                 f"or os.PathLike, got {type(path).__name__}")
        kw: dict[str, Any] = {} if timeout is None else {"timeout": timeout}
        self._db = Database(path, create=create, check=check, **kw)
        self.filename = self._db.path
        self._robots: dict[str, Any] = {}
        self._meta_cache: tuple[int, dict[str, Any]] = (-1, {})

    # ------------------------------------------------------------------ lifetime
    def close(self) -> None:
        """Close the file."""
        self._db.close()

    def __enter__(self) -> CellStore:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def __repr__(self) -> str:
        return f"CellStore({self.filename!r})"

    @contextlib.contextmanager
    def transaction(self) -> Iterator[CellStore]:
        """Group several changes into one transaction: all are kept, or none.

        >>> import tempfile, os
        >>> from armkit.store import open as open_cell
        >>> cell = open_cell(os.path.join(tempfile.mkdtemp(), "c.db"))
        >>> try:
        ...     with cell.transaction():
        ...         _ = cell.save_location("#A", joints=[0.0])
        ...         raise RuntimeError("changed my mind")
        ... except RuntimeError:
        ...     pass
        >>> cell.has_location("#A")
        False
        """
        with self._db.write():
            yield self

    @property
    def schema_version(self) -> int:
        """The file's schema version."""
        return self._db.version

    # ------------------------------------------------------------------ meta
    def _meta(self, key: str, default: Any = None) -> Any:
        # inside a transaction nobody else can change the meta table: read each key once
        inside = self._db._depth > 0
        if inside and self._meta_cache[0] == self._db.tx and key in self._meta_cache[1]:
            value = self._meta_cache[1][key]
        else:
            rows = self._db.query("SELECT value FROM meta WHERE key = ?", (key,))
            value = loads(rows[0][0]) if rows else None
            if inside:
                if self._meta_cache[0] != self._db.tx:
                    self._meta_cache = (self._db.tx, {})
                self._meta_cache[1][key] = value
        return default if value is None else value

    def _set_meta(self, key: str, value: Any) -> None:
        with self._db.write():
            self._db.execute("INSERT INTO meta (key, value) VALUES (?, ?) ON CONFLICT(key) "
                             "DO UPDATE SET value = excluded.value", (key, dumps(value)))
            self._meta_cache = (-1, {})

    @property
    def units(self) -> dict[str, str]:
        """The units the file keeps its numbers in (``{"length": "mm", "angle": "deg"}``
        unless set at init or by an import)."""
        return _units.check_units(self._meta("units"), self.filename)

    def set_units(self, units: Mapping[str, str]) -> None:
        """Change the file's units, converting every stored location and frame."""
        new = _units.check_units(units, "units")
        with self._db.write():
            old = self.units
            if old != new:
                self._convert_units(old, new)
            self._set_meta("units", new)

    @property
    def setup(self) -> dict[str, Any]:
        """The rest of the cell description (inputs, gripper, parts, floor_z, wait_timeout,
        ...) exactly as the YAML has it, in the cell's units."""
        import yaml

        return dict(yaml.safe_load(self._meta("setup", "{}")) or {})

    def set_setup(self, setup: Mapping[str, Any]) -> None:
        """Replace the cell description's other sections (see :attr:`setup`)."""
        if not isinstance(setup, Mapping):
            raise CellError(f"setup: expected a mapping of description sections, got "
                            f"{type(setup).__name__}")
        bad = [k for k in setup if k in _NOT_SETUP]
        if bad:
            raise CellError(f"setup: {bad} are not setup sections (use set_robot, set_units, "
                            f"save_location)")
        import yaml

        # YAML, not JSON: keeps integer keys (input numbers) and every value as written
        try:
            text = yaml.safe_dump({str(k): v for k, v in setup.items()}, sort_keys=False)
        except yaml.YAMLError as e:
            raise CellError(f"setup: cannot store {e}") from None
        self._set_meta("setup", text)

    # ------------------------------------------------------------------ robots
    @property
    def robot_name(self) -> str | None:
        """The cell's robot: a zoo name or the name of a robot stored in the cell."""
        return self._meta("robot")

    def set_robot(self, robot: Any) -> None:
        """Make ``robot`` the cell's robot: a zoo name, a robot file path, or a
        :class:`~armkit.model.Robot` (whose file is then stored in the cell)."""
        from armkit.model import Robot
        from armkit.models import is_robot_file, resolve

        with self._db.write():
            if isinstance(robot, str) and is_robot_file(robot):
                robot = resolve(robot)
            if isinstance(robot, Robot):
                name = self.save_robot(robot)
            elif isinstance(robot, str):
                self.robot(robot)  # refuses an unknown name
                name = robot
            else:
                raise ParameterError(f"robot: expected a zoo name, a robot file or a Robot, "
                                     f"got {type(robot).__name__}")
            self._set_meta("robot", name)

    def save_robot(self, robot: Any, *, by: str | None = None) -> str:
        """Store a robot's file in the cell under its name; returns the name."""
        from armkit.model import Robot, robot_to_dict

        if not isinstance(robot, Robot):
            raise ParameterError(f"save_robot: expected a Robot, got {type(robot).__name__}")
        name = check_name(getattr(robot, "name", "") or "", "robot")
        import yaml

        text = yaml.safe_dump(robot_to_dict(robot), sort_keys=False)
        with self._db.write():
            self._db.execute("INSERT INTO robots (name, file, saved_by, saved_at) VALUES "
                             "(?, ?, ?, ?) ON CONFLICT(name) DO UPDATE SET file = "
                             "excluded.file, saved_by = excluded.saved_by, saved_at = "
                             "excluded.saved_at", (name, text, who(by), now()))
        self._robots.pop(name.lower(), None)
        return name

    def robot_files(self) -> dict[str, str]:
        """The robot files stored in the cell: name -> YAML text."""
        return {n: f for n, f in self._db.query("SELECT name, file FROM robots ORDER BY name")}

    def robot(self, name: str | None = None) -> Any:
        """A robot by name (the cell's robot when ``name`` is None): a robot stored in the
        cell first, else the zoo. Raises UnknownNameError for an unknown name."""
        if name is None:
            name = self.robot_name
            if name is None:
                raise UnknownNameError(f"cell {self.filename} has no robot; set one with "
                                       f"'armkit cell init --robot NAME' or set_robot()")
        key = name.lower()
        if key in self._robots:
            return self._robots[key]
        rows = self._db.query("SELECT file FROM robots WHERE name = ?", (name,))
        if rows:
            import yaml

            from armkit.model import robot_from_dict

            robot = robot_from_dict(yaml.safe_load(rows[0][0]), f"robot {name} in {self.filename}")
        else:
            from armkit import models

            if name not in models.names():
                raise UnknownNameError(f"unknown robot {name!r}: not stored in {self.filename} "
                                       f"and not in the zoo ({', '.join(models.names())})")
            robot = models.get(name)
        self._robots[key] = robot
        return robot

    def _robot_or_none(self, name: str | None) -> Any:
        if name is None and self.robot_name is None:
            return None
        return self.robot(name)

    # ------------------------------------------------------------------ description
    def description(self) -> dict[str, Any]:
        """The cell as a cell description dict (issue-7 YAML format, in the cell's units):
        ``armkit_cell``, ``robot``, ``units``, ``locations`` and the setup sections (the SI
        record is :meth:`to_cell`).

        >>> import tempfile, os
        >>> from armkit.store import open as open_cell
        >>> cell = open_cell(os.path.join(tempfile.mkdtemp(), "c.db"))
        >>> _ = cell.save_location("P1", trans=[0.5, 0.1, 0.2, 0.0, 3.141592653589793, 0.0])
        >>> cell.description()["locations"]
        {'P1': [500.0, 100.0, 200.0, 0.0, 180.0, 0.0]}
        """
        with self._db.read():
            out: dict[str, Any] = {"armkit_cell": 1}
            if self.robot_name is not None:
                out["robot"] = self.robot_name
            out["units"] = self.units
            rows = self._db.query("SELECT name, kind, value FROM locations ORDER BY id")
            values = loads("[" + ",".join(r[2] for r in rows) + "]")
            out["locations"] = {
                n: v if (k == "trans") == (not n.startswith("#")) else {"joints": v}
                for (n, k, _), v in zip(rows, values)}
            out.update(self.setup)
        return out

    def to_cell(self) -> Cell:
        """The cell as the SI record :class:`armkit.cell.Cell`, read in one snapshot: the
        description's locations and setup, the paths, and the cell's robot (which may be
        stored in the cell, not in the zoo) as ``robot_model``. What
        :func:`armkit.cell.load_cell` returns for a store.

        >>> import tempfile, os
        >>> from armkit.store import open as open_cell
        >>> cell = open_cell(os.path.join(tempfile.mkdtemp(), "c.db"))
        >>> cell.set_robot("planar2")
        >>> _ = cell.save_location("#A", joints=[0.0, 0.5])
        >>> _ = cell.save_path("ROUND", ["#A"])
        >>> c = cell.to_cell()
        >>> c.values("RR")["#A"].tolist(), c.paths[0].points, c.robot_model.name
        ([0.0, 0.5], ('#A',), 'planar2')
        """
        with self._db.read():
            desc = self.description()
            paths = tuple(CellPath(p.name, tuple(pp.location for pp in p.points))
                          for p in self.paths())
            robot = None if self.robot_name is None else self.robot()
        return cell_from_mapping(desc, "cell", paths=paths, robot_model=robot)


__all__ = ["CellStore"]

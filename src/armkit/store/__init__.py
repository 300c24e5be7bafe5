"""The work-cell store: one SQLite file per cell (default ``./armkit.db``) holding robots,
taught locations (transformations and precision points, with the joints and configuration
they were taught at, who and when), paths, frames, programs with their versions,
recordings (timed joint samples) and runs.

Every change is one transaction (WAL journal, ``BEGIN IMMEDIATE``, a busy timeout), so
several processes can read and write one cell at once without losing a change; a file that
is not an armkit cell, or is damaged, is refused with :class:`~armkit.errors.CellError` and
never written to. A cell exports to plain files (the YAML cell description, ``.val``
programs, CSV samples) and imports back unchanged. The API is SI (m, rad, s).

The store imports only :mod:`armkit.spatial`, :mod:`armkit.model` and :mod:`armkit.cell`
(``CellStore.to_cell()`` returns the SI :class:`armkit.cell.Cell`): callers pass in the poses
and joints; it never runs kinematics. See ``docs/cell.md`` and ``docs/teach.md``.

>>> import os, tempfile
>>> import numpy as np
>>> import armkit.store as store
>>> path = os.path.join(tempfile.mkdtemp(), "cell.db")
>>> with store.open(path) as cell:
...     cell.set_robot("puma560")
...     _ = cell.save_location("#SAFE", joints=np.radians([0, 45, -180, 0, 45, 0]))
>>> store.load_any(path)["locations"]["#SAFE"]
[0.0, 45.0, -180.0, 0.0, 45.0, 0.0]
"""
from __future__ import annotations

import os

from armkit.store._common import check_name
from armkit.store._db import SCHEMA_VERSION
from armkit.store._db import identify as _identify
from armkit.store.cell import CellStore
from armkit.store.export import export_cell
from armkit.store.files import cell_robot, load_any, read_description
from armkit.store import records
from armkit.store.importer import import_cell as _import_into
from armkit.store.records import (
    Frame,
    Location,
    Path,
    PathPoint,
    Program,
    Recording,
    RecordingInfo,
    Run,
    RunInfo,
)

DEFAULT_PATH = "armkit.db"


def open(path: str | os.PathLike[str] = DEFAULT_PATH, *, create: bool = True,
         check: bool = True, timeout: float | None = None) -> CellStore:
    """Open the work cell at ``path`` (created when missing, unless ``create=False``).

    Parameters
    ----------
    check : bool
        Run SQLite's quick integrity check first (refuses a damaged file at once).
    timeout : float, optional
        Seconds a change waits for another process's transaction (default 30).

    Raises
    ------
    CellError
        The file is not an armkit cell (another SQLite database, a YAML file, anything
        else), is damaged, or comes from a newer armkit. It is left untouched.

    >>> import tempfile, os
    >>> path = os.path.join(tempfile.mkdtemp(), "notes.txt")
    >>> _ = __builtins__["open"](path, "w").write("not a cell")
    >>> open(path)
    Traceback (most recent call last):
    ...
    armkit.errors.CellError: ... is not an armkit cell (not a SQLite database: ...
    """
    return CellStore(path, create=create, check=check, timeout=timeout)


def identify(path: str | os.PathLike[str]) -> str:
    """What the file at ``path`` is, from its header alone (nothing is opened for writing):
    ``"missing"``, ``"empty"`` (zero bytes), ``"armkit"`` (an armkit cell), ``"sqlite"``
    (another SQLite database) or ``"other"``.

    >>> import tempfile
    >>> identify(tempfile.mkdtemp() + "/nothing.db")
    'missing'
    """
    return _identify(path)


def is_cell_file(path: str | os.PathLike[str]) -> bool:
    """True when ``path`` is an armkit SQLite cell (from its header; cheap).

    >>> is_cell_file("no/such/file.db")
    False
    """
    return _identify(path) == "armkit"


def import_cell(source: str | os.PathLike[str], path: str | os.PathLike[str] = DEFAULT_PATH,
                *, replace: bool = False, take_robot: bool = False) -> CellStore:
    """Import an exported folder (or a YAML cell description) into the cell at ``path``
    (created if missing), in one transaction; returns the open cell.

    >>> import tempfile, os
    >>> d = tempfile.mkdtemp()
    >>> with open(os.path.join(d, "a.db")) as a:
    ...     _ = a.save_location("P1", trans=[0.1, 0.2, 0.3, 0.0, 0.0, 0.0])
    ...     a.export(os.path.join(d, "out"))
    >>> with import_cell(os.path.join(d, "out"), os.path.join(d, "b.db")) as b:
    ...     b.location("P1").pose[:3, 3].tolist()
    [0.1, 0.2, 0.3]
    """
    cell = CellStore(path, create=True)
    try:
        _import_into(source, cell, replace=replace, take_robot=take_robot)
    except BaseException:
        cell.close()
        raise
    return cell


def _export(self: CellStore, directory: str | os.PathLike[str]) -> None:
    """Export the cell to plain files in ``directory`` (see :mod:`armkit.store.export`)."""
    export_cell(self, directory)


def _import(self: CellStore, source: str | os.PathLike[str], *, replace: bool = False,
            take_robot: bool = False) -> None:
    """Import an exported folder or a YAML cell description into this cell (a cell that has
    a robot keeps it unless ``take_robot``)."""
    _import_into(source, self, replace=replace, take_robot=take_robot)


CellStore.export = _export  # type: ignore[attr-defined]
CellStore.import_from = _import  # type: ignore[attr-defined]

__all__ = [
    "DEFAULT_PATH",
    "SCHEMA_VERSION",
    "CellStore",
    "check_name",
    *records.__all__,  # the record types: Frame, Location, Path, ..., Run, RunInfo
    "cell_robot",
    "export_cell",
    "identify",
    "import_cell",
    "is_cell_file",
    "load_any",
    "open",
    "read_description",
]

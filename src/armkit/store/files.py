"""Loading what ``--cell`` names: a YAML cell description, an exported folder or a SQLite
cell, as the description dict the controller reads; the robot a cell names.

>>> import os, tempfile
>>> p = os.path.join(tempfile.mkdtemp(), "cell.yaml")
>>> _ = open(p, "w").write("armkit_cell: 1\\nlocations: {A: [1, 2, 3]}\\n")
>>> load_any(p)["locations"]
{'A': [1, 2, 3]}
"""
from __future__ import annotations

import os
from collections.abc import Mapping
from typing import Any

from armkit.errors import CellError
from armkit.models import is_robot_file
from armkit.store import _units
from armkit.store._db import identify
from armkit.store._plain import FORMAT, _yaml_load


def read_description(path: str | os.PathLike[str]) -> dict[str, Any]:
    """Read and check a YAML cell description (the issue-7 format)."""
    p = os.fspath(path)
    data = _yaml_load(p)
    if not isinstance(data, Mapping) or "armkit_cell" not in data:
        raise CellError(f"{p}: not an armkit cell description (expected a mapping with "
                        f"'armkit_cell: 1' at the top)")
    if data["armkit_cell"] != FORMAT:
        raise CellError(f"{p}: armkit_cell format {data['armkit_cell']!r}; this armkit reads "
                        f"format {FORMAT}")
    locs = data.get("locations") or {}
    if not isinstance(locs, Mapping):
        raise CellError(f"{p}: 'locations' must map names to lists of numbers, got "
                        f"{type(locs).__name__}")
    _units.check_units(data.get("units"), p)
    return dict(data)


def load_any(path: str | os.PathLike[str]) -> dict[str, Any]:
    """The cell description (a dict in the issue-7 YAML format) from a YAML file, an
    exported directory, or a SQLite work cell; what ``--cell`` accepts everywhere.

    :func:`armkit.cell.load_cell` reads the same sources into the SI cell record. A relative
    robot file path in the dict is made absolute (relative to the YAML file's folder).

    Raises
    ------
    CellError
        Neither a cell description nor an armkit cell (a damaged file included).
    """
    p = os.fspath(path)
    kind = identify(p)
    if kind == "armkit":
        from armkit.store.cell import CellStore

        with CellStore(p, create=False) as cell:
            return cell.description()
    if os.path.isdir(p):
        p = os.path.join(p, "cell.yaml")
        if not os.path.exists(p):
            raise CellError(f"{os.path.dirname(p)}: a folder without cell.yaml is not an "
                            f"exported cell")
    elif kind == "missing":
        raise CellError(f"no cell at {p} (expected a YAML cell description or an armkit "
                        f"cell file)")
    elif kind == "sqlite":
        raise CellError(f"{p} is a SQLite database but not an armkit cell")
    desc = read_description(p)
    rob = desc.get("robot")
    if isinstance(rob, str) and is_robot_file(rob) and not os.path.isabs(rob):
        desc["robot"] = os.path.join(os.path.dirname(os.path.abspath(p)), rob)
    return desc


def cell_robot(path: str | os.PathLike[str]) -> Any:
    """The robot a cell names (a robot stored in a SQLite cell, a zoo robot, or a robot
    file next to a YAML description), or None when it names none.

    >>> import os, tempfile
    >>> from armkit.store import open as open_cell
    >>> p = os.path.join(tempfile.mkdtemp(), "c.db")
    >>> with open_cell(p) as c:
    ...     c.set_robot("scara")
    >>> cell_robot(p).name
    'scara'
    """
    p = os.fspath(path)
    if identify(p) == "armkit":
        from armkit.store.cell import CellStore

        with CellStore(p, create=False) as cell:
            return cell.robot() if cell.robot_name else None
    rob = load_any(p).get("robot")
    if rob is None:
        return None
    from armkit.models import resolve

    return resolve(str(rob))


__all__ = ["cell_robot", "load_any", "read_description"]

"""The model zoo: ready robots, each kept as a robot file in ``armkit/models/data``.

>>> from armkit import models
>>> "puma560" in models.names()
True
>>> models.get("puma560").n
6
"""
from __future__ import annotations

import functools
import os
from typing import TYPE_CHECKING

from armkit.errors import UnknownNameError

if TYPE_CHECKING:  # pragma: no cover
    from armkit.model.robot import Robot

_DATA = os.path.join(os.path.dirname(__file__), "data")

#: zoo order: the notes' arms first, then the industrial ones
_ORDER = ("planar2", "cartesian3", "cylindrical3", "spherical3", "scara", "elbow3",
          "elbow3_offset", "puma560", "stanford", "panda", "ur5", "ur10", "iiwa14", "kr16")


def names() -> list[str]:
    """The zoo's robot names.

    >>> names()[:3]
    ['planar2', 'cartesian3', 'cylindrical3']
    """
    extra = sorted(f[:-5] for f in os.listdir(_DATA) if f.endswith(".yaml")
                   and f[:-5] not in _ORDER)
    return [n for n in _ORDER if os.path.exists(os.path.join(_DATA, n + ".yaml"))] + extra


@functools.lru_cache(maxsize=None)
def _load(name: str) -> "Robot":
    path = os.path.join(_DATA, name + ".yaml")
    twin = os.path.join(_DATA, "parsed", name + ".json")
    if os.path.exists(twin):
        # the file's parsed twin (armkit.models._twins, tested equal to the YAML parse):
        # the same robot without PyYAML's import and parser
        import json

        from armkit.model.files import robot_from_dict

        with open(twin, encoding="utf-8") as fh:
            return robot_from_dict(json.load(fh), path, os.path.dirname(os.path.abspath(path)))
    from armkit.model.files import load_robot

    return load_robot(path)


def get(name: str) -> "Robot":
    """The zoo robot ``name`` (case-insensitive; ``-`` and ``_`` alike). Robots are frozen,
    so the same object is shared between calls.

    >>> get("PUMA560").name
    'puma560'
    >>> get("r2d2")
    Traceback (most recent call last):
    ...
    armkit.errors.UnknownNameError: unknown robot 'r2d2'; the zoo has: planar2, cartesian3, cylindrical3, spherical3, scara, elbow3, elbow3_offset, puma560, stanford, panda, ur5, ur10, iiwa14, kr16
    >>> get("pumma560")
    Traceback (most recent call last):
    ...
    armkit.errors.UnknownNameError: unknown robot 'pumma560' (did you mean puma560?); the zoo has: ...
    """
    if not isinstance(name, str):
        raise UnknownNameError(f"robot name must be a string, got {name!r}")
    key = name.strip().lower().replace("-", "_")
    if key not in names():
        import difflib

        near = difflib.get_close_matches(key, names(), n=1)
        hint = f" (did you mean {near[0]}?)" if near else ""
        raise UnknownNameError(f"unknown robot {name!r}{hint}; the zoo has: "
                               f"{', '.join(names())}")
    return _load(key)


#: the endings of robot files (:func:`armkit.load_robot` reads them)
ROBOT_FILE_SUFFIXES = (".yaml", ".yml", ".toml", ".urdf")


def is_robot_file(name: str | os.PathLike[str]) -> bool:
    """True when ``name`` names a robot file rather than a zoo robot: it ends in .yaml,
    .yml or .toml, or holds a path separator.

    >>> is_robot_file("scara"), is_robot_file("arms/my_arm.yaml"), is_robot_file("a.TOML")
    (False, True, True)
    """
    s = os.fspath(name)
    return s.lower().endswith(ROBOT_FILE_SUFFIXES) or os.sep in s or (
        os.altsep is not None and os.altsep in s)


def resolve(name: str | os.PathLike[str]) -> Robot:
    """The robot a user names: a URDF file (``.urdf``, converted with
    :func:`armkit.model.urdf.robot_from_urdf`, visual meshes that are not found left out;
    needs the ``urdf`` extra), a robot file (see
    :func:`is_robot_file`), else the zoo robot of that name. What ``--robot`` and a cell's
    ``robot:`` accept.

    Raises
    ------
    UnknownNameError
        Neither a robot file nor a zoo name (the message lists the zoo).
    RobotFileError
        The robot file cannot be read.
    UrdfError
        The URDF cannot be converted (or a mesh is found nowhere).

    >>> resolve("scara").name
    'scara'
    >>> import os, tempfile
    >>> p = os.path.join(tempfile.mkdtemp(), "arm.yaml")
    >>> get("planar2").save(p)
    >>> resolve(p).n
    2
    """
    if not isinstance(name, (str, os.PathLike)):
        raise UnknownNameError(f"robot: expected a zoo name or a robot file path, got "
                               f"{type(name).__name__} {name!r}")
    if os.fspath(name).lower().endswith(".urdf"):
        from armkit.model.urdf import robot_from_urdf

        return robot_from_urdf(os.fspath(name), meshes="collision")
    if is_robot_file(name):
        from armkit.model.files import load_robot

        return load_robot(os.fspath(name))
    return get(os.fspath(name))


def describe() -> list[tuple[str, int, str, str]]:
    """(name, n, joint types, description) for every zoo robot.

    >>> describe()[0][:3]
    ('planar2', 2, 'RR')
    """
    return [(r.name, r.n, r.joint_types, r.description) for r in map(get, names())]


__all__ = ["ROBOT_FILE_SUFFIXES", "describe", "get", "is_robot_file", "names", "resolve"]

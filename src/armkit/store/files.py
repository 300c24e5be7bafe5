"""A work cell as plain files, and back, losslessly; loading ``--cell`` from either form.

Export layout (friendly to version control; see ``docs/cell.md`` and ``docs/teach.md``)::

    DIR/cell.yaml                   the cell description (issue-7 format): robot, units,
                                    locations, inputs, gripper, parts, floor_z, ...
    DIR/store.yaml                  what the description has no place for: who taught each
                                    location when, at which joints and configuration; paths;
                                    frames; program versions; recordings; runs
    DIR/programs/NAME.val           the latest version of each program
    DIR/programs/history/NAME/V.val earlier versions
    DIR/recordings/NAME.csv         t, q1..qn (s, rad/m), every digit kept
    DIR/runs/ID.json, DIR/runs/ID.csv   a run's result and log; its trajectory
    DIR/robots/NAME.yaml            robot files stored in the cell

Numbers in cell.yaml and store.yaml are written in the cell's units exactly as the store
keeps them, so file -> cell -> file and cell -> file -> cell change nothing.

>>> import os, tempfile
>>> from armkit.store import open as open_cell
>>> d = tempfile.mkdtemp()
>>> with open_cell(os.path.join(d, "a.db")) as cell:
...     _ = cell.save_location("P1", trans=[0.5, 0.0, 0.3, 0.0, 3.14159, 0.0])
...     export_cell(cell, os.path.join(d, "out"))
>>> sorted(os.listdir(os.path.join(d, "out")))
['cell.yaml', 'store.yaml']
>>> load_any(os.path.join(d, "out", "cell.yaml"))["locations"]["P1"][0]
500.0
"""
from __future__ import annotations

import json
import os
from collections.abc import Mapping
from typing import TYPE_CHECKING, Any

import numpy as np

from armkit.errors import CellError, ParameterError
from armkit.store import _units
from armkit.store._common import check_limits, check_name, dumps, loads, vector
from armkit.store._db import identify

if TYPE_CHECKING:  # pragma: no cover
    from armkit.store.cell import CellStore

FORMAT = 1  # armkit_cell / armkit_store format version


def _yaml_dump(data: Any, path: str) -> None:
    import yaml

    with open(path, "w", encoding="utf-8") as f:
        yaml.safe_dump(data, f, sort_keys=False, default_flow_style=None, allow_unicode=True,
                       width=100)


def _yaml_load(path: str) -> Any:
    import yaml

    loader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)  # the C loader is 5-10x faster
    try:
        with open(path, encoding="utf-8") as f:
            return yaml.load(f, Loader=loader)
    except yaml.YAMLError as e:
        raise CellError(f"{path}: not valid YAML ({e})") from None
    except UnicodeDecodeError:
        raise CellError(f"{path}: not a text file (a SQLite cell with another name, or a "
                        f"damaged file?)") from None


def _csv_write(path: str, t: np.ndarray, q: np.ndarray, header: str) -> None:
    data = np.column_stack([t, q]) if t.size else np.zeros((0, 1 + q.shape[1]))
    np.savetxt(path, data, fmt="%.17g", delimiter=",", header=header, comments="# ")


def _csv_read(path: str, n_joints: int) -> tuple[np.ndarray, np.ndarray]:
    try:
        data = np.loadtxt(path, delimiter=",", comments="#", ndmin=2, dtype=np.float64)
    except (OSError, ValueError) as e:
        raise CellError(f"{path}: cannot read samples ({e})") from None
    if data.size == 0:
        return np.zeros(0), np.zeros((0, n_joints))
    if data.shape[1] != n_joints + 1:
        raise CellError(f"{path}: expected {n_joints + 1} columns (t, q1..q{n_joints}), got "
                        f"{data.shape[1]}")
    return np.ascontiguousarray(data[:, 0]), np.ascontiguousarray(data[:, 1:])


# ---------------------------------------------------------------------------- export
#: what an export writes, folder -> file endings (a re-export replaces exactly these)
_MANAGED = {"programs": (".val",), "recordings": (".csv",), "runs": (".json", ".csv"),
            "robots": (".yaml",)}


def _prepare_folder(d: str) -> None:
    """Create the export folder, or clear the files a previous export wrote there (so that a
    program or recording deleted since does not linger and come back on import). A folder
    with other content that is not an export is refused."""
    if os.path.isdir(d) and os.listdir(d):
        if not os.path.exists(os.path.join(d, "store.yaml")):
            raise CellError(f"{d} is not empty and is not an exported cell (no store.yaml); "
                            f"export into a new or empty folder")
        for sub, ends in _MANAGED.items():
            for root, _, files in os.walk(os.path.join(d, sub)):
                for f in files:
                    if f.endswith(ends):
                        os.remove(os.path.join(root, f))
    os.makedirs(d, exist_ok=True)


def export_cell(cell: CellStore, directory: str | os.PathLike[str]) -> None:
    """Write the cell to ``directory`` (created if needed) as plain files (layout above).

    Everything is read in one snapshot, so a cell being changed by another process is
    exported as it was at one instant."""
    d = os.fspath(directory)
    db = cell._db
    with db.read():
        desc = cell.description()
        rows = db.query("SELECT name, joints, config, robot, taught_by, taught_at FROM "
                        "locations ORDER BY id")
        taught = {n: {k: v for k, v in (("joints", loads(j) if j else None),
                                        ("config", c.split(",") if c else None),
                                        ("robot", r), ("by", b), ("at", a)) if v is not None}
                  for n, j, c, r, b, a in rows if (j, c, r, b, a) != (None,) * 5}
        paths = {n: {"points": loads(p), "by": b, "at": a} for n, p, b, a in db.query(
            "SELECT name, points, saved_by, saved_at FROM paths ORDER BY name")}
        frames = {n: {"value": loads(v), "points": loads(p), "by": b, "at": a}
                  for n, v, p, b, a in db.query("SELECT name, value, points, saved_by, "
                                                "saved_at FROM frames ORDER BY name")}
        programs: dict[str, list[dict[str, Any]]] = {}
        sources: dict[tuple[str, int], str] = {}
        for n, v, src, b, a, m in db.query("SELECT name, version, source, saved_by, "
                                           "saved_at, message FROM programs ORDER BY name, "
                                           "version"):
            programs.setdefault(n, []).append({"version": v, "by": b, "at": a, "message": m})
            sources[(n, v)] = src
        recs = db.query("SELECT name, robot, rate, n_samples, n_joints, t, q, recorded_by, "
                        "recorded_at FROM recordings ORDER BY name")
        runs = db.query("SELECT id, program, program_version, robot, ok, error, result, log, "
                        "n_samples, n_joints, t, q, source, saved_by, saved_at FROM runs "
                        "ORDER BY id")
        robots = cell.robot_files()
    _prepare_folder(d)
    if desc.get("robot") in robots:
        desc["robot"] = f"robots/{desc['robot']}.yaml"
    _yaml_dump(desc, os.path.join(d, "cell.yaml"))
    meta: dict[str, Any] = {"armkit_store": FORMAT, "robot": cell.robot_name,
                            "taught": taught, "paths": paths, "frames": frames,
                            "programs": programs, "recordings": {}, "runs": []}
    if programs:
        pdir = os.path.join(d, "programs")
        os.makedirs(pdir, exist_ok=True)
        for name, versions in programs.items():
            last = versions[-1]["version"]
            with open(os.path.join(pdir, f"{name}.val"), "w", encoding="utf-8",
                      newline="") as f:
                f.write(sources[(name, last)])
            for v in versions[:-1]:
                h = os.path.join(pdir, "history", name)
                os.makedirs(h, exist_ok=True)
                with open(os.path.join(h, f"{v['version']}.val"), "w", encoding="utf-8",
                          newline="") as f:
                    f.write(sources[(name, v["version"])])
    if recs:
        rdir = os.path.join(d, "recordings")
        os.makedirs(rdir, exist_ok=True)
        for name, robot, rate, n, m, tb, qb, by, at in recs:
            t = np.frombuffer(tb, dtype="<f8")
            q = np.frombuffer(qb, dtype="<f8").reshape(n, m)
            _csv_write(os.path.join(rdir, f"{name}.csv"), t, q,
                       "t [s], " + ", ".join(f"q{i + 1} [rad or m]" for i in range(m)))
            meta["recordings"][name] = {"robot": robot, "rate": rate, "samples": n,
                                        "joints": m, "by": by, "at": at}
    if runs:
        udir = os.path.join(d, "runs")
        os.makedirs(udir, exist_ok=True)
        for (id_, prog, ver, robot, ok, err, res, lg, n, m, tb, qb, src, by, at) in runs:
            rec = {"id": id_, "program": prog, "program_version": ver, "robot": robot,
                   "ok": bool(ok), "error": err, "by": by, "at": at, "samples": n,
                   "joints": m, "source": src, "result": loads(res), "log": loads(lg)}
            with open(os.path.join(udir, f"{id_:04d}.json"), "w", encoding="utf-8") as f:
                json.dump(rec, f, indent=1)
            if n:
                t = np.frombuffer(tb, dtype="<f8")
                q = np.frombuffer(qb, dtype="<f8").reshape(n, m)
                _csv_write(os.path.join(udir, f"{id_:04d}.csv"), t, q, "t [s], q [rad or m]")
            meta["runs"].append(id_)
    if robots:
        bdir = os.path.join(d, "robots")
        os.makedirs(bdir, exist_ok=True)
        for name, text in robots.items():
            with open(os.path.join(bdir, f"{name}.yaml"), "w", encoding="utf-8") as f:
                f.write(text)
    _yaml_dump(meta, os.path.join(d, "store.yaml"))


# ---------------------------------------------------------------------------- load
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

    Give the dict to ``armkit.controller.load_cell``. A relative robot file path in it is
    made absolute (relative to the YAML file's folder).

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
    if isinstance(rob, str) and rob.lower().endswith((".yaml", ".yml", ".toml")) and \
            not os.path.isabs(rob):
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
    if str(rob).lower().endswith((".yaml", ".yml", ".toml")):
        from armkit.model import load_robot

        return load_robot(str(rob))
    from armkit import models

    return models.get(str(rob))


# ---------------------------------------------------------------------------- import
def _location_form(name: str, value: Any, src: str) -> tuple[str, list[Any]]:
    """The kind and the numbers of a description entry: ``[...]``, ``{joints: [...]}`` or
    ``{trans: [...]}``."""
    if isinstance(value, Mapping):
        if "joints" in value and len(value) == 1:
            vector(value["joints"], f"{src}: {name}.joints")
            return "precision", list(value["joints"])
        if "trans" in value and len(value) == 1:
            value = value["trans"]
        else:
            raise CellError(f"{src}: locations.{name}: expected [x, y, z, o, a, t], "
                            f"{{trans: [...]}} or {{joints: [...]}}, got {value!r}")
    if not isinstance(value, (list, tuple)):
        raise CellError(f"{src}: locations.{name}: expected a list of numbers, got {value!r}")
    if name.startswith("#"):
        return "precision", list(value)
    if len(value) not in (3, 6):
        raise CellError(f"{src}: locations.{name}: expected [x, y, z, o, a, t] or [x, y, z], "
                        f"got {len(value)} numbers")
    return "trans", list(value)


def _check_location(cell: CellStore, name: str, kind: str, value: Any, joints: Any,
                    robot: Any, units: Mapping[str, str], src: str) -> None:
    check_name(name, f"{src}: location", allow_hash=True)
    if kind == "precision":
        v = vector(value, f"{src}: {name}")
        if robot is not None:
            q = _units.joints_to_si(v, [lk.revolute for lk in robot.links] if robot.n == v.size
                                    else [True] * v.size, units)
            check_limits(robot, q, f"{src}: {name}")
    else:
        vector(value, f"{src}: {name} (x, y, z, o, a, t)")
    if joints is not None:
        v = vector(joints, f"{src}: {name} taught joints")
        if robot is not None:
            q = _units.joints_to_si(v, [lk.revolute for lk in robot.links] if robot.n == v.size
                                    else [True] * v.size, units)
            check_limits(robot, q, f"{src}: {name} taught joints")


def import_cell(source: str | os.PathLike[str], cell: CellStore, *,
                replace: bool = False) -> None:
    """Read an exported directory (or a lone YAML cell description) into ``cell``, in one
    transaction: everything is imported or nothing.

    A name that is already in the cell is refused unless ``replace``. An empty cell takes
    the file's units; otherwise the values are converted to the cell's units.
    """
    src = os.fspath(source)
    base = src if os.path.isdir(src) else os.path.dirname(os.path.abspath(src))
    desc_path = os.path.join(src, "cell.yaml") if os.path.isdir(src) else src
    if not os.path.exists(desc_path):
        raise CellError(f"{src}: expected an exported cell folder (with cell.yaml) or a YAML "
                        f"cell description")
    desc = read_description(desc_path)
    meta_path = os.path.join(base, "store.yaml") if os.path.isdir(src) else None
    meta: dict[str, Any] = {}
    if meta_path and os.path.exists(meta_path):
        m = _yaml_load(meta_path)
        if not isinstance(m, Mapping) or m.get("armkit_store") != FORMAT:
            raise CellError(f"{meta_path}: expected 'armkit_store: {FORMAT}' at the top")
        meta = dict(m)
    units = _units.check_units(desc.get("units"), desc_path)
    db = cell._db
    with db.write():
        empty = not db.query("SELECT 1 FROM locations LIMIT 1") and not db.query(
            "SELECT 1 FROM frames LIMIT 1")
        if empty:
            cell.set_units(units)
        # robots: stored files first, then the cell's robot
        bdir = os.path.join(base, "robots")
        if os.path.isdir(src) and os.path.isdir(bdir):
            import yaml

            from armkit.model import robot_from_dict

            for fn in sorted(os.listdir(bdir)):
                if fn.endswith(".yaml"):
                    with open(os.path.join(bdir, fn), encoding="utf-8") as f:
                        text = f.read()
                    robot = robot_from_dict(yaml.safe_load(text), os.path.join(bdir, fn))
                    name = check_name(fn[:-5], "robot")
                    db.execute("INSERT OR REPLACE INTO robots (name, file, saved_by, saved_at) "
                               "VALUES (?, ?, ?, ?)", (name, text, None, None))
                    cell._robots.pop(name.lower(), None)
                    del robot
        rob = meta.get("robot") or desc.get("robot")
        if isinstance(rob, str):
            if rob.lower().endswith((".yaml", ".yml", ".toml")):
                stem = os.path.splitext(os.path.basename(rob))[0]
                if db.query("SELECT 1 FROM robots WHERE name = ?", (stem,)):
                    cell._set_meta("robot", stem)
                else:
                    cell.set_robot(rob if os.path.isabs(rob) else os.path.join(base, rob))
            else:
                cell.set_robot(rob)
        elif rob is not None:
            raise CellError(f"{desc_path}: robot must be a zoo name or a robot file, got "
                            f"{rob!r}")
        robot = cell._robot_or_none(None)
        cell_units = cell.units
        taught = meta.get("taught") or {}
        seen: dict[str, str] = {}
        for name in (desc.get("locations") or {}):
            if str(name).lower() in seen:
                first = seen[str(name).lower()]
                raise CellError(f"{desc_path}: locations.{name}: defined twice ({first} "
                                f"and {name}; names are case-insensitive)")
            seen[str(name).lower()] = str(name)
        for name, value in (desc.get("locations") or {}).items():
            name = str(name)
            t = taught.get(name) or {}
            r_name = t.get("robot")
            r = cell.robot(r_name) if r_name else robot
            kind, v = _location_form(name, value, desc_path)
            _check_location(cell, name, kind, v, t.get("joints"), r, units, desc_path)
            j = t.get("joints")
            if cell_units != units:
                rev = [True] * len(v) if r is None or r.n != len(v) else [
                    lk.revolute for lk in r.links]
                if kind == "trans":
                    v = _units.trans_from_si(_units.trans_to_si(v, units), cell_units)
                else:
                    v = _units.joints_from_si(_units.joints_to_si(v, rev, units), rev,
                                              cell_units)
                if j is not None:
                    j = _units.joints_from_si(_units.joints_to_si(j, rev, units), rev,
                                              cell_units)
            old = cell._loc_row(name)
            if old is not None and not replace:
                raise ParameterError(f"{desc_path}: location {name} is already in "
                                     f"{cell.filename}; nothing was imported (use --replace)")
            cfg = ",".join(t["config"]) if t.get("config") else None
            row = (name, kind, dumps(v), None if j is None else dumps(j), cfg, r_name,
                   t.get("by"), t.get("at"))
            if old is None:
                db.execute("INSERT INTO locations (name, kind, value, joints, config, robot, "
                           "taught_by, taught_at) VALUES (?, ?, ?, ?, ?, ?, ?, ?)", row)
            else:
                db.execute("UPDATE locations SET name = ?, kind = ?, value = ?, joints = ?, "
                           "config = ?, robot = ?, taught_by = ?, taught_at = ? WHERE id = ?",
                           (*row, old[0]))
        setup = {k: v for k, v in desc.items() if k not in ("armkit_cell", "robot", "units",
                                                            "locations")}
        if setup:
            cell.set_setup({**cell.setup, **setup} if not empty else setup)
        _import_meta(cell, meta, base, units, replace)


def _import_meta(cell: CellStore, meta: Mapping[str, Any], base: str,
                 units: Mapping[str, str], replace: bool) -> None:
    from armkit.store.records import PathPoint

    db = cell._db
    for name, p in (meta.get("paths") or {}).items():
        pts = [PathPoint(a, b, c) for a, b, c in p["points"]]
        for pp in pts:
            if cell._loc_row(pp.location) is None:
                raise CellError(f"store.yaml: path {name} uses unknown location {pp.location}")
        cell._write_path(str(name), pts, p.get("by"), p.get("at"), replace=replace)
    cell_units = cell.units
    for name, f in (meta.get("frames") or {}).items():
        check_name(str(name), "frame")
        v = vector(f["value"], f"store.yaml: frame {name}", 6).tolist()
        if cell_units != units:
            v = _units.trans_from_si(_units.trans_to_si(v, units), cell_units)
        if db.query("SELECT 1 FROM frames WHERE name = ?", (name,)) and not replace:
            raise ParameterError(f"store.yaml: frame {name} is already in {cell.filename}")
        db.execute("INSERT OR REPLACE INTO frames (name, value, points, saved_by, saved_at) "
                   "VALUES (?, ?, ?, ?, ?)", (str(name), dumps(v), dumps(f.get("points") or []),
                                              f.get("by"), f.get("at")))
    pdir = os.path.join(base, "programs")
    listed = meta.get("programs") or {}
    names = dict(listed)
    if os.path.isdir(pdir):  # .val files not listed (hand-written): version 1
        for fn in sorted(os.listdir(pdir)):
            if fn.endswith(".val") and fn[:-4] not in names:
                names[fn[:-4]] = [{"version": 1}]
    for name, versions in names.items():
        check_name(str(name), "program")
        if db.query("SELECT 1 FROM programs WHERE name = ?", (name,)):
            if not replace:
                raise ParameterError(f"program {name} is already in {cell.filename}")
            db.execute("DELETE FROM programs WHERE name = ?", (name,))
        last = versions[-1]["version"]
        for v in versions:
            fn = (os.path.join(pdir, f"{name}.val") if v["version"] == last
                  else os.path.join(pdir, "history", str(name), f"{v['version']}.val"))
            try:
                with open(fn, encoding="utf-8", newline="") as fh:
                    text = fh.read()
            except OSError as e:
                raise CellError(f"program {name} version {v['version']}: {e}") from None
            db.execute("INSERT INTO programs (name, version, source, saved_by, saved_at, "
                       "message) VALUES (?, ?, ?, ?, ?, ?)",
                       (str(name), int(v["version"]), text, v.get("by"), v.get("at"),
                        v.get("message") or ""))
    for name, r in (meta.get("recordings") or {}).items():
        t, q = _csv_read(os.path.join(base, "recordings", f"{name}.csv"), int(r["joints"]))
        if db.query("SELECT 1 FROM recordings WHERE name = ?", (name,)) and not replace:
            raise ParameterError(f"recording {name} is already in {cell.filename}")
        db.execute("INSERT OR REPLACE INTO recordings (name, robot, rate, n_samples, n_joints, "
                   "t, q, recorded_by, recorded_at) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?)",
                   (str(name), r.get("robot"), r.get("rate"), t.size, int(r["joints"]),
                    t.astype("<f8").tobytes(), q.astype("<f8").tobytes(), r.get("by"),
                    r.get("at")))
    for id_ in meta.get("runs") or []:
        fn = os.path.join(base, "runs", f"{int(id_):04d}.json")
        try:
            with open(fn, encoding="utf-8") as fh:
                rec = json.load(fh)
        except (OSError, ValueError) as e:
            raise CellError(f"{fn}: {e}") from None
        m = int(rec["joints"])
        t, q = (_csv_read(fn[:-5] + ".csv", m) if rec["samples"]
                else (np.zeros(0), np.zeros((0, m))))
        keep_id = not db.query("SELECT 1 FROM runs WHERE id = ?", (int(rec["id"]),))
        db.execute("INSERT INTO runs (id, program, program_version, robot, ok, error, result, "
                   "log, n_samples, n_joints, t, q, source, saved_by, saved_at) VALUES "
                   "(?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)",
                   (int(rec["id"]) if keep_id else None, rec["program"],
                    rec.get("program_version"), rec.get("robot"), int(bool(rec["ok"])),
                    rec.get("error"), dumps(rec.get("result") or {}), dumps(rec.get("log") or []),
                    t.size, m, t.astype("<f8").tobytes(), q.astype("<f8").tobytes(),
                    rec.get("source"), rec.get("by"), rec.get("at")))


__all__ = ["cell_robot", "export_cell", "import_cell", "load_any", "read_description"]

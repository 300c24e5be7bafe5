"""A work cell exported as plain files (read back by :mod:`armkit.store.importer`).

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
>>> from armkit.store import open as open_cell, load_any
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
from typing import TYPE_CHECKING, Any

import numpy as np

from armkit.errors import CellError
from armkit.store._common import loads
from armkit.store._plain import FORMAT, _csv_write, _yaml_dump

if TYPE_CHECKING:  # pragma: no cover
    from armkit.store.cell import CellStore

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


__all__ = ["export_cell"]

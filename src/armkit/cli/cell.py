"""``armkit cell``: the work-cell store (one SQLite file per cell, default ./armkit.db).

    armkit cell init [--robot NAME] [--units mm,deg]    create a cell
    armkit cell show                                    what is in it
    armkit cell points [--deg] [--mm]                   taught locations
    armkit cell paths | programs [NAME [--version V]] | runs [ID]
    armkit cell export DIR                              plain files (cell.yaml, .val, CSV)
    armkit cell import SOURCE [--replace]               an exported folder or a YAML file

Every sub-command takes ``--cell FILE`` and ``--json``. A file that is not an armkit cell,
or is damaged, is refused (exit 2) and left untouched.
"""
from __future__ import annotations

import argparse
import math
import os
import sys
from typing import Any

from armkit.cli._common import add_unit_flags, display_units, help_text, print_json
from armkit.errors import CellError, UnknownNameError
from armkit.units import joints_to_display

EXIT_OK, EXIT_BAD = 0, 2


def _open(args: argparse.Namespace) -> Any:
    """The cell to read: a SQLite cell, or a YAML description / exported folder read into a
    temporary cell (so every read-only action accepts either form of --cell)."""
    import tempfile

    from armkit import store

    if store.is_cell_file(args.cell) or not os.path.exists(args.cell):
        return store.open(args.cell, create=False)
    tmp = tempfile.mkdtemp(prefix="armkit-cell-")
    cell = store.import_cell(args.cell, os.path.join(tmp, "cell.db"))
    cell.filename = args.cell
    return cell


def cmd_init(args: argparse.Namespace) -> int:
    from armkit import store

    kind = store.identify(args.cell)
    if kind == "armkit":
        raise CellError(f"{args.cell} is already an armkit cell (see 'armkit cell show "
                        f"--cell {args.cell}')")
    units = None
    if args.units:
        parts = [u.strip() for u in args.units.split(",")]
        if len(parts) != 2:
            raise CellError(f"--units: expected LENGTH,ANGLE such as mm,deg; got "
                            f"{args.units!r}")
        units = {"length": parts[0], "angle": parts[1]}
    if args.robot:
        from armkit.cli._common import get_robot

        robot = get_robot(args.robot)  # an unknown robot is refused before the file is made
    with store.open(args.cell) as cell:
        with cell.transaction():
            if units:
                cell.set_units(units)
            if args.robot:
                cell.set_robot(robot if os.sep in args.robot or args.robot.lower().endswith(
                    (".yaml", ".yml", ".toml")) else args.robot)
        info = _summary(cell)
    if args.json:
        print_json(info)
    else:
        print(f"created cell {args.cell} (robot {info['robot'] or 'not set'}, units "
              f"{info['units']['length']}, {info['units']['angle']})")
    return EXIT_OK


def _summary(cell: Any) -> dict[str, Any]:
    return {"cell": cell.filename, "schema": cell.schema_version, "robot": cell.robot_name,
            "units": cell.units, "locations": len(cell.locations()),
            "paths": len(cell.paths()), "frames": len(cell.frames()),
            "programs": len(cell.programs()), "recordings": len(cell.recordings()),
            "runs": len(cell.runs()), "setup": sorted(cell.setup)}


def cmd_show(args: argparse.Namespace) -> int:
    with _open(args) as cell:
        info = _summary(cell)
    if args.json:
        print_json(info)
        return EXIT_OK
    print(f"cell {info['cell']} (schema {info['schema']})")
    print(f"  robot      {info['robot'] or '(not set)'}")
    print(f"  units      {info['units']['length']}, {info['units']['angle']}")
    for k in ("locations", "paths", "frames", "programs", "recordings", "runs"):
        print(f"  {k:<10} {info[k]}")
    if info["setup"]:
        print(f"  setup      {', '.join(info['setup'])}")
    return EXIT_OK


def _fmt(values: Any, scales: list[float]) -> list[float]:
    return [round(float(v) * s, 9) + 0.0 for v, s in zip(values, scales)]


def cmd_points(args: argparse.Namespace) -> int:
    L = 1e3 if args.mm else 1.0
    A = 180.0 / math.pi if args.deg else 1.0
    lu, au = ("mm" if args.mm else "m"), ("deg" if args.deg else "rad")
    from armkit.kinematics.ik.labels import ordered

    with _open(args) as cell:
        locs = cell.locations()
        rows = []
        for loc in locs:
            rev = None
            if loc.joints is not None:
                try:
                    rev = [lk.revolute for lk in cell.robot(loc.robot).links]
                except UnknownNameError:
                    rev = [True] * loc.joints.size
            js = None if loc.joints is None or rev is None else [
                round(float(x), 9) + 0.0
                for x in joints_to_display(loc.joints, rev, **display_units(args))]
            rows.append({"name": loc.name, "kind": loc.kind,
                         "trans": None if loc.trans is None else _fmt(loc.trans,
                                                                       [L] * 3 + [A] * 3),
                         "joints": js, "config": ordered(loc.config), "robot": loc.robot,
                         "taught_by": loc.taught_by, "taught_at": loc.taught_at})
    if args.json:
        print_json({"units": {"length": lu, "angle": au}, "locations": rows})
        return EXIT_OK
    if not rows:
        print("no locations")
        return EXIT_OK
    print(f"{'name':<16} {'kind':<9} value (x y z {lu}, o a t {au} | joints {au}/{lu})")
    for r in rows:
        vals = r["trans"] if r["kind"] == "trans" else r["joints"]
        extra = " ".join(r["config"])
        who = f"  [{r['taught_by']} {r['taught_at'][:19]}]" if r["taught_at"] else ""
        print(f"{r['name']:<16} {r['kind']:<9} " + " ".join(f"{v:.6g}" for v in vals)
              + (f"  {extra}" if extra else "") + who)
    return EXIT_OK


def cmd_paths(args: argparse.Namespace) -> int:
    with _open(args) as cell:
        paths = cell.paths()
    data = [{"name": p.name, "points": [{"location": x.location, "speed": x.speed,
                                         "dwell": x.dwell} for x in p.points],
             "saved_by": p.saved_by, "saved_at": p.saved_at} for p in paths]
    if args.json:
        print_json(data)
        return EXIT_OK
    if not data:
        print("no paths")
    for p in paths:
        print(f"{p.name}: " + ", ".join(
            x.location + (f" @{x.speed:g}%" if x.speed is not None else "")
            + (f" +{x.dwell:g}s" if x.dwell else "") for x in p.points))
    return EXIT_OK


def cmd_programs(args: argparse.Namespace) -> int:
    with _open(args) as cell:
        if args.name:
            if args.all_versions:
                progs = cell.program_versions(args.name)
            else:
                progs = [cell.program(args.name, args.version)]
        else:
            progs = cell.programs()
    if args.json:
        print_json([{"name": p.name, "version": p.version, "saved_by": p.saved_by,
                     "saved_at": p.saved_at, "message": p.message,
                     **({"source": p.source} if args.name else {})} for p in progs])
        return EXIT_OK
    if args.name and not args.all_versions:
        sys.stdout.write(progs[0].source)
        return EXIT_OK
    if not progs:
        print("no programs")
    for p in progs:
        print(f"{p.name:<20} v{p.version:<4} {p.saved_by or '':<10} {p.saved_at or ''}"
              + (f"  {p.message}" if p.message else ""))
    return EXIT_OK


def cmd_runs(args: argparse.Namespace) -> int:
    with _open(args) as cell:
        if args.id is not None:
            r = cell.run(args.id)
            data: Any = {"id": r.id, "program": r.program, "version": r.program_version,
                         "robot": r.robot, "ok": r.ok, "error": r.error, "saved_by": r.saved_by,
                         "saved_at": r.saved_at, "result": r.result, "log": list(r.log),
                         "samples": int(r.t.size)}
        else:
            data = [{"id": r.id, "program": r.program, "version": r.program_version,
                     "ok": r.ok, "error": r.error, "saved_at": r.saved_at}
                    for r in cell.runs(args.program)]
    if args.json:
        print_json(data)
        return EXIT_OK
    if isinstance(data, dict):
        version = data["version"] or "-"          # a run of a program the cell does not hold
        print(f"run {data['id']}: {data['program']} v{version} on {data['robot']}: "
              f"{'ok' if data['ok'] else 'FAULT ' + str(data['error'])} "
              f"({data['samples']} samples, saved {data['saved_at']})")
        for e in data["log"]:
            if isinstance(e, dict):
                print(f"  {e.get('time', 0):8.2f} s  line {e.get('line', 0)}: "
                      f"{e.get('instruction', '')}: {e.get('message', '')}")
            else:
                print(f"  {e}")
        return EXIT_OK
    if not data:
        print("no runs")
    for r in data:
        print(f"{r['id']:>5}  {r['program']:<20} v{r['version'] or '-':<4} "
              f"{'ok' if r['ok'] else 'FAULT':<6} {r['saved_at']}"
              + ("" if r["ok"] or not r["error"] else f"  {r['error']}"))
    return EXIT_OK


def cmd_export(args: argparse.Namespace) -> int:
    with _open(args) as cell:
        try:
            cell.export(args.directory)
        except OSError as e:
            raise CellError(f"export: cannot write into {args.directory!r} "
                            f"({e.strerror or e})") from None
    files = sorted(os.path.relpath(os.path.join(d, f), args.directory)
                   for d, _, fs in os.walk(args.directory) for f in fs)
    if args.json:
        print_json({"directory": args.directory, "files": files})
    else:
        print(f"exported {args.cell} to {args.directory}: {len(files)} files")
    return EXIT_OK


def cmd_import(args: argparse.Namespace) -> int:
    from armkit import store
    from armkit.cell import load_cell

    # the description must also load as a cell (its inputs, gripper, parts ...)
    load_cell(store.load_any(args.source))
    with store.import_cell(args.source, args.cell, replace=args.replace,
                           take_robot=args.take_robot) as cell:
        info = _summary(cell)
    if args.json:
        print_json(info)
    else:
        print(f"imported {args.source} into {args.cell}: {info['locations']} locations, "
              f"{info['paths']} paths, {info['programs']} programs, {info['recordings']} "
              f"recordings, {info['runs']} runs")
    return EXIT_OK


#: the sub-commands this module registers (read from the source by armkit.cli, which
#: then imports only the module of the command asked for)
COMMANDS = ("cell",)


def register(subparsers: Any) -> None:
    """Add the ``cell`` sub-command and its actions."""
    p = subparsers.add_parser("cell", help="the work-cell store (locations, programs, runs)",
                              description=help_text(__doc__),
                              formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = p.add_subparsers(dest="action", metavar="ACTION", parser_class=type(p))
    p.set_defaults(func=lambda a: (p.print_help(), EXIT_BAD)[1])

    def action(name: str, help_: str, func: Any, *, units: bool = False) -> Any:
        q = sub.add_parser(name, help=help_, description=help_)
        q.add_argument("--cell", default="armkit.db", help="the cell file (default ./armkit.db)")
        if units:
            add_unit_flags(q)
        else:
            q.add_argument("--json", action="store_true", help="print JSON on standard output")
        q.set_defaults(func=func)
        return q

    q = action("init", "create a new cell", cmd_init)
    q.add_argument("--robot", help="zoo name or robot file")
    q.add_argument("--units", help="units the file keeps numbers in, e.g. mm,deg (default)")
    action("show", "what the cell holds", cmd_show)
    action("points", "taught locations (metres/radians unless --mm/--deg)", cmd_points,
           units=True)
    action("paths", "paths (taught sequences)", cmd_paths)
    q = action("programs", "programs; with NAME, print its source", cmd_programs)
    q.add_argument("name", nargs="?", help="a program to print")
    q.add_argument("--version", type=int, default=None, help="which version (default latest)")
    q.add_argument("--all-versions", action="store_true", help="list every version of NAME")
    q = action("runs", "saved runs; with ID, one run with its log", cmd_runs)
    q.add_argument("id", nargs="?", type=int, help="a run id")
    q.add_argument("--program", help="only runs of this program")
    q = action("export", "write the cell as plain files into DIR", cmd_export)
    q.add_argument("directory", help="output folder (created)")
    q = action("import", "read an exported folder or a YAML description into the cell",
               cmd_import)
    q.add_argument("source", help="exported folder or YAML cell description")
    q.add_argument("--replace", action="store_true", help="overwrite names already present")
    q.add_argument("--take-robot", action="store_true",
                   help="let the imported description change the cell's robot (refused "
                   "otherwise)")

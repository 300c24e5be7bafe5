"""``armkit val``: the VAL monitor, an interactive prompt with history.

Type HELP for the commands: EXECUTE, PROCEED, DO, HERE, WHERE, POINT, TEACH, LISTL, LISTP,
SPEED, STORE, LOAD, QUIT. Programs given on the command line are loaded first.

With ``--cell FILE.db`` (a work-cell store; created when missing) HERE, POINT and TEACH
write to the cell, STORE / LOAD save and load programs (with versions) and locations there,
LISTL / LISTP list it. A YAML ``--cell`` only gives the starting locations and setup.
"""
from __future__ import annotations

import argparse
import os
from typing import Any

from armkit.cli._common import help_text


def cmd_val(args: argparse.Namespace) -> int:
    from armkit.errors import ParameterError
    from armkit.val.monitor import Monitor

    for f in args.programs:  # a program named on the command line must exist, before anything
        if not (os.path.isfile(f) or os.path.isfile(f + ".val")):
            tried = f"{f!r}" if f.lower().endswith(".val") else f"{f!r} or {f + '.val'!r}"
            raise ParameterError(f"val: no program file {tried}"
                                 + (" (a directory)" if os.path.isdir(f) else ""))
    cell = args.cell
    if cell is not None and not os.path.exists(cell) and not str(cell).lower().endswith(
            (".yaml", ".yml")):
        from armkit import store

        with store.open(cell) as new:               # a new work cell for teaching
            if args.robot is not None:
                new.set_robot(args.robot)
    with Monitor(cell=cell, robot=args.robot, speed=args.speed, by=args.user) as m:
        for f in args.programs:
            out = m.command(f"LOAD {f}")
            if out.lower().startswith("error"):
                raise ParameterError(f"val: {f}: {out.split(':', 1)[1].strip()}")
            print(out)
        where = f", cell {m.cell.filename}" if m.cell is not None else ""
        print(f"armkit VAL monitor, robot {m.session.robot.name}{where}; HELP lists the "
              f"commands")
        m.loop(history=not args.no_history)
    return 0


#: the sub-commands this module registers (read from the source by armkit.cli, which
#: then imports only the module of the command asked for)
COMMANDS = ("val",)


def register(subparsers: Any) -> None:
    """Add the ``val`` sub-command."""
    p = subparsers.add_parser("val", help="the VAL monitor (interactive prompt)",
                              description=help_text(__doc__),
                              formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("programs", nargs="*", help="VAL files to LOAD first")
    p.add_argument("--robot", default=None, help="zoo name or robot file")
    p.add_argument("--cell", default=None, help="work cell: a SQLite cell file (HERE, TEACH, "
                   "STORE, LOAD, LISTL, LISTP use it; created when missing) or a YAML "
                   "description")
    p.add_argument("--speed", type=float, default=100.0, help="monitor speed, percent")
    p.add_argument("--user", default=None, help="who is teaching (default $ARMKIT_USER, "
                   "else the login name)")
    p.add_argument("--no-history", action="store_true", help="do not read or write history")
    p.set_defaults(func=cmd_val)

"""``armkit val``: the VAL monitor, an interactive prompt with history.

Type HELP for the commands: EXECUTE, PROCEED, DO, HERE, WHERE, POINT, TEACH, LISTL, LISTP,
SPEED, STORE, LOAD, QUIT. Programs given on the command line are loaded first.
"""
from __future__ import annotations

import argparse
from typing import Any


def cmd_val(args: argparse.Namespace) -> int:
    from armkit.val.monitor import Monitor
    from armkit.val.session import Session

    m = Monitor(Session(args.robot, args.cell, speed=args.speed))
    for f in args.programs:
        print(m.command(f"LOAD {f}"))
    print(f"armkit VAL monitor, robot {m.session.robot.name}; HELP lists the commands")
    m.loop(history=not args.no_history)
    return 0


def register(subparsers: Any) -> None:
    """Add the ``val`` sub-command."""
    p = subparsers.add_parser("val", help="the VAL monitor (interactive prompt)",
                              description=__doc__,
                              formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("programs", nargs="*", help="VAL files to LOAD first")
    p.add_argument("--robot", default=None, help="zoo name or robot file")
    p.add_argument("--cell", default=None, help="work-cell YAML file")
    p.add_argument("--speed", type=float, default=100.0, help="monitor speed, percent")
    p.add_argument("--no-history", action="store_true", help="do not read or write history")
    p.set_defaults(func=cmd_val)

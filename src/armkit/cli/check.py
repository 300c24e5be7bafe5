"""``armkit check PROGRAM``: run a VAL (or AML) program on the simulated controller and print
the clearance of every motion: the smallest distance between the arm (or the part it
carries) and the cell's obstacles, the resting parts and the arm itself.

A collision does not stop the check: it is reported (which link hits what, when, where,
how deep) and the motion runs on, so every collision of the program is listed. Exit status:
0 when no motion collides, 1 when one does (or the run faults otherwise), 2 for bad input
(a file that cannot be read, a program that fails its checks, an unknown robot or cell
key). ``--json`` prints the rows as JSON on standard output.
"""
from __future__ import annotations

import argparse
import math
import sys
from typing import Any

from armkit.cli._common import cell_hint, help_text, mm_text, print_json
from armkit.errors import ValError

EXIT_OK, EXIT_FAULT, EXIT_BAD = 0, 1, 2


def clearance_table(clearances: Any) -> str:
    """The clearance rows as a table for people.

    >>> import armkit.val
    >>> print(clearance_table(armkit.val.run("DMOVE (J1, 30)").clearances))
    line  time (s)  motion      clearance  nearest
       1      0.00  joint move   ...
    """
    lines = [f"{'line':>4}  {'time (s)':>8}  {'motion':<10}  {'clearance':>9}  nearest"]
    for c in clearances:
        clear = "-" if not math.isfinite(c.clearance) else mm_text(c.clearance)
        row = (f"{c.line:>4}  {c.start:>8.2f}  {c.what:<10}  {clear:>9}  {c.nearest}")
        if c.hit is not None:
            h = c.hit
            x, y, z = h.point * 1e3
            row += (f"  COLLISION at {c.hit_time:.2f} s: {h.link} hits {h.other} at "
                    f"({x:.1f}, {y:.1f}, {z:.1f}) mm, {h.depth * 1e3:.1f} mm deep")
        lines.append(row)
    return "\n".join(lines)


def cmd_check(args: argparse.Namespace) -> int:
    """Run the program with collisions reported, not faulted; print the table."""
    from armkit.cell import load_cell, resolve_robot
    from armkit.cli.run import clearances_json
    from armkit.program.session import read_source
    from armkit.val.session import Session

    try:
        cell = None if args.cell is None else load_cell(args.cell)
        robot = resolve_robot(args.robot, cell)
        s = Session(robot, cell, collisions="report")
        if str(args.program).lower().endswith(".aml"):
            from armkit.aml import read_source as read_aml
            from armkit.aml import run_in

            result = run_in(s, read_aml(args.program))
        else:
            s.load(read_source(args.program))
            result = s.execute()
    except ValError as e:
        print(f"armkit: error: {args.program}: {e}{cell_hint(args.cell, str(e))}",
              file=sys.stderr)
        return EXIT_BAD
    hits = [c for c in result.clearances if c.hit is not None]
    finite = [c.clearance for c in result.clearances if math.isfinite(c.clearance)]
    if args.json:
        print_json({"ok": result.ok and not hits, "collisions": len(hits),
                    "min_clearance_mm": min(finite) * 1e3 if finite else None,
                    "motions": clearances_json(result.clearances),
                    "error": None if result.error is None else str(result.error)})
    else:
        print(clearance_table(result.clearances))
        least = mm_text(min(finite)) if finite else "-"
        print(f"{len(result.clearances)} motions, {len(hits)} colliding; smallest clearance "
              f"{least}")
        if result.error is not None:
            print(f"armkit: fault: {result.error}", file=sys.stderr)
    return EXIT_FAULT if hits or not result.ok else EXIT_OK


#: the sub-commands this module registers (read from the source by armkit.cli, which
#: then imports only the module of the command asked for)
COMMANDS = ("check",)


def register(subparsers: Any) -> None:
    """Add the ``check`` sub-command."""
    p = subparsers.add_parser("check", help="clearance of every motion of a program "
                              "(collisions with obstacles, parts, the arm itself)",
                              description=help_text(__doc__),
                              formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("program", help="VAL program file (.val) or AML program file (.aml)")
    p.add_argument("--robot", default=None, help="zoo name or robot file (default: the "
                   "cell's robot, else puma560)")
    p.add_argument("--cell", default=None, help="work cell: YAML description, exported "
                   "folder or SQLite cell file")
    p.add_argument("--json", action="store_true", help="print the rows as JSON")
    p.set_defaults(func=cmd_check)

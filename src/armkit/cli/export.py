"""``armkit export PROGRAM --to urscript|rapid|krl``: translate a checked program into a
robot controller's language.

The program is first run on the simulated controller (with the cell's scripted inputs); a
program that faults, an unknown language, a robot the language cannot hold (a 7-joint arm
to KRL or RAPID) or a construct with no translation is one line on standard error and exit
status 2, and nothing is written. The output is then read back by armkit's own reader of
that language and replayed: only an export that reaches the same joints and poses, at the
same speeds, with the same outputs and waits, is written. ``-o OUT`` is a file or a folder
(KRL writes a ``.src`` and a ``.dat``: give a folder); without it the text goes to
standard output; ``--json`` prints the files, the paths written and whether the replay
agreed (or the error). Checked by armkit, not on a vendor controller: see docs/export.md.
"""
from __future__ import annotations

import argparse
import sys
from typing import Any

EXIT_OK, EXIT_BAD = 0, 2


def cmd_export(args: argparse.Namespace) -> int:
    """Export, read back, replay; write the files (or print them, or the JSON).

    >>> from armkit.cli import main
    >>> main(["export", "DELAY 1", "--to", "cobol"])
    2
    """
    from armkit.cli._common import cell_hint, print_json
    from armkit.errors import ArmkitInputError, ExportError
    from armkit.export import export

    try:
        r = export(args.program, args.to, robot=args.robot, cell=args.cell, out=args.out)
    except ArmkitInputError as e:
        if args.json:
            print_json({"ok": False, "error": {"message": str(e), "line": getattr(
                e, "line", 0), "reason": e.reason if isinstance(e, ExportError) else str(e)}})
        print(f"armkit: error: {args.program}: {e}{cell_hint(args.cell, str(e))}",
              file=sys.stderr)
        return EXIT_BAD
    if args.json:
        print_json({"ok": True, "language": r.language, "robot": r.robot,
                    "verified": r.verified, "files": r.files, "written": list(r.written)})
    elif args.out is None:
        for name, text in r.files.items():
            if len(r.files) > 1:
                print(f"; ---- {name}")
            sys.stdout.write(text)
    else:
        for p in r.written:
            print(f"armkit export: wrote {p} ({r.language}, {r.robot}; read back and "
                  "replayed: same motions and I/O)", file=sys.stderr)
    return EXIT_OK


#: the sub-commands this module registers (read from the source by armkit.cli, which
#: then imports only the module of the command asked for)
COMMANDS = ("export",)


def register(subparsers: Any) -> None:
    """Add the ``export`` sub-command."""
    from armkit.cli._common import help_text

    p = subparsers.add_parser("export", help="export a checked VAL/AML program to URScript, "
                              "RAPID or KRL", description=help_text(__doc__),
                              formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("program", help="VAL (.val) or AML (.aml) program file")
    p.add_argument("--to", required=True, help="target language: urscript, rapid or krl")
    p.add_argument("--robot", default=None, help="zoo name or robot file (default: the "
                   "cell's robot, else puma560)")
    p.add_argument("--cell", default=None, help="work cell (YAML or SQLite)")
    p.add_argument("-o", "--out", default=None, help="output file or folder (default: "
                   "standard output)")
    p.add_argument("--json", action="store_true", help="print the result as JSON (the "
                   "files' text, the paths written, or the error)")
    p.set_defaults(func=cmd_export)

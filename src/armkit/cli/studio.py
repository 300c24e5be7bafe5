"""``armkit studio [ROBOT] [--cell FILE] [--program FILE] [--port N]``: the robot, its cell
and its program live in the browser.

Starts a local web server (viser; install ``armkit[web]``), prints the page's address and
serves until Ctrl-C. It listens on 127.0.0.1 only, unless ``--host`` names another address
(then it warns: anyone who reaches that address can move the simulated arm and write to
the cell). ROBOT defaults to the cell's robot, else the PUMA 560.

``--cell`` is a YAML cell description, an exported folder or a SQLite work cell; teaching
(HERE, touch-up, record) writes to the SQLite cell, or to ``--store FILE`` (created with
the YAML cell imported), or else to a temporary cell that is lost when the studio ends.

Exit status: 0 after Ctrl-C or a SIGTERM (kill PID; the temporary cell is removed either
way); 2 for a cell, robot or program that cannot be read, a port in use, or a missing
``web`` extra (all before any server starts).
"""
from __future__ import annotations

import argparse
import sys
from typing import Any

EXIT_OK, EXIT_BAD = 0, 2


def cmd_studio(args: argparse.Namespace) -> int:
    from armkit.errors import ArmkitError

    def bad(msg: str) -> int:
        print(f"armkit studio: error: {msg}", file=sys.stderr)
        return EXIT_BAD

    try:
        import viser  # noqa: F401
    except ImportError:
        return bad("the studio needs the web extra: pip install 'armkit[web]'")
    from armkit.studio.app import StudioApp, port_in_use, serve
    from armkit.studio.session import StudioSession

    if not 0 < args.port < 65536:
        return bad(f"--port: expected 1 to 65535, got {args.port}")
    if port_in_use(args.host, args.port):
        return bad(f"port {args.port} on {args.host} is in use (another studio?); choose "
                   "another with --port")
    program = None
    if args.program:
        from armkit.program.session import read_source

        try:
            program = read_source(args.program) if args.program else None
        except ArmkitError as e:
            return bad(f"--program: {e}")
    try:
        session = StudioSession(args.robot, args.cell, store=args.store, program=program,
                                rate=args.speed)
    except (ArmkitError, OSError) as e:
        return bad(str(e).splitlines()[0] if str(e) else type(e).__name__)
    if program is not None:
        rep = session.check()
        if not rep.ok:
            session.close()
            return bad(f"--program {args.program}: {rep.message.splitlines()[0]}")
    if args.host not in ("127.0.0.1", "localhost", "::1"):
        print(f"armkit studio: warning: listening on {args.host}: anyone who can reach it "
              "can move the arm and write to the cell", file=sys.stderr)
    try:
        app = StudioApp(session, host=args.host, port=args.port)
    except ArmkitError as e:
        session.close()
        return bad(str(e))
    import signal

    def stop(signum: int, frame: Any) -> None:   # a kill ends it as Ctrl-C does: cleaned up
        raise KeyboardInterrupt

    before = signal.signal(signal.SIGTERM, stop)
    try:
        print(f"armkit studio: {session.robot.name} at {app.url}  (Ctrl-C ends)")
        if session.temporary_store:
            where = session.store_path
            print(f"armkit studio: taught points go to a temporary cell ({where}); give "
                  "--cell cell.db or --store cell.db to keep them")
        sys.stdout.flush()
        serve(app)
    except KeyboardInterrupt:
        pass
    finally:
        signal.signal(signal.SIGTERM, before)
        app.close()
        session.close()
    return EXIT_OK


#: the sub-commands this module registers (read from the source by armkit.cli, which
#: then imports only the module of the command asked for)
COMMANDS = ("studio",)


def register(subparsers: Any) -> None:
    """Add the ``studio`` sub-command."""
    from armkit.cli._common import help_text

    p = subparsers.add_parser("studio", help="the robot, its cell and its program in the "
                              "browser (needs armkit[web])", description=help_text(__doc__),
                              formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("robot", nargs="?", default=None,
                   help="zoo name or robot file (default: the cell's robot, else puma560)")
    p.add_argument("--cell", help="YAML cell description, exported folder or SQLite cell")
    p.add_argument("--store", help="SQLite cell that teaching writes to (default: --cell "
                   "when it is one, else a temporary cell)")
    p.add_argument("--program", help="a VAL program to open in the editor")
    p.add_argument("--port", type=int, default=8080, help="port (default 8080)")
    p.add_argument("--host", default="127.0.0.1",
                   help="address to listen on (default 127.0.0.1: this machine only)")
    p.add_argument("--speed", type=float, default=1.0,
                   help="playback pace, times the wall clock (0.25 to 4; default 1)")
    p.set_defaults(func=cmd_studio)

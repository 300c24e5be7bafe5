"""``armkit run PROGRAM``: check and run a VAL program on the simulated controller.

Exit status: 0 when the program completes, 2 for an error found before any motion (syntax,
an undefined name, a wrong argument), 1 for a run-time fault (unreachable, joint limit,
floor collision, WAIT timeout, runaway loop). With ``--json`` the result goes to standard
output as JSON: final joints in degrees (prismatic joints in mm), the pose in mm and
degrees (ZYZ o, a, t as VAL's TRANS), the time, gripper, outputs, parts, the log and the
error (line, column, reason, kind) or null.

``--cell FILE`` is a YAML cell description or a work-cell store (SQLite; see ``armkit
cell``): the run takes the cell's locations, paths and setup, and its robot (which may be
stored in the cell) unless ``--robot`` says otherwise. With a SQLite cell the run is saved
there (result, log, trajectory; ``armkit cell runs`` lists them), and PROGRAM may also name
a program stored in the cell. A program that fails its check before any motion is not
saved.
"""
from __future__ import annotations

import argparse
import os
import sys
from typing import Any

import numpy as np

from armkit.cli._common import cell_hint, help_text, print_json
from armkit.errors import ValError

EXIT_OK, EXIT_FAULT, EXIT_BAD = 0, 1, 2


def _pose_json(T: np.ndarray) -> dict[str, Any]:
    from armkit.program.locations import decompose

    d = decompose(np.asarray(T)) + 0.0
    return {"x": d[0], "y": d[1], "z": d[2], "o": d[3], "a": d[4], "t": d[5],
            "units": "mm, deg (TRANS x, y, z, o, a, t)"}


def _error_json(e: ValError | None) -> Any:
    if e is None:
        return None
    return {"line": e.line, "column": e.column, "reason": e.reason,
            "kind": e.kind, "program": e.program, "message": str(e)}


def result_json(result: Any, robot: Any) -> dict[str, Any]:
    """The JSON form of a :class:`armkit.val.RunResult`.

    >>> import armkit.val
    >>> from armkit.models import get
    >>> d = result_json(armkit.val.run("DMOVE (J1, 30)"), get("puma560"))
    >>> d["ok"], [round(v, 6) for v in d["joints_deg"][:2]]
    (True, [30.0, 90.0])
    """
    from armkit.program.locations import joints_user

    g = result.gripper
    return {
        "ok": result.ok, "status": result.status.value,
        "joints_deg": joints_user(result.q, robot.joint_types).tolist(),
        "pose": _pose_json(result.pose), "time": result.time,
        "gripper": {"open": g.open, "gap_mm": g.gap_m * 1e3, "force_n": g.force_n,
                    "holding": g.holding},
        "outputs": {str(k): v for k, v in result.outputs.items()},
        "parts": {n: {**_pose_json(p.pose), "held": p.held, "location": p.location}
                  for n, p in result.parts.items()},
        "typed": [{"time": t, "line": ln, "text": s} for t, ln, s in result.typed],
        "log": [{"time": e.time, "line": e.line, "instruction": e.instruction,
                 "message": e.message} for e in result.log],
        "error": _error_json(result.error), "instructions": result.instructions,
        "clearances": clearances_json(result.clearances),
    }


def clearances_json(clearances: Any) -> list[dict[str, Any]]:
    """The motions' clearances as JSON rows (mm; null where nothing was checked).

    >>> import armkit.val
    >>> clearances_json(armkit.val.run("DMOVE (J1, 30)").clearances)[0]["what"]
    'joint move'
    """
    import math

    rows = []
    for c in clearances:
        h = c.hit
        rows.append({
            "line": c.line, "instruction": c.instruction, "what": c.what,
            "start": c.start, "end": c.end,
            "clearance_mm": c.clearance * 1e3 if math.isfinite(c.clearance) else None,
            "nearest": c.nearest, "collides": h is not None,
            "hit": None if h is None else {
                "link": h.link, "other": h.other, "kind": h.kind,
                "time": c.hit_time,
                "point_mm": (h.point * 1e3).tolist(), "depth_mm": h.depth * 1e3}})
    return rows


def plot_run(result: Any, robot: Any, path: str) -> None:
    """Joint angles against time and the tool path (x, y, z in mm) of a run, to ``path``."""
    from armkit.plot import figure

    tr = result.trajectory
    t, q = np.asarray(tr.t), np.asarray(tr.q)
    fig: Any = figure(figsize=(10, 4.5))
    ax1 = fig.add_subplot(1, 2, 1)
    from armkit.units import joints_to_display

    shown = joints_to_display(q, robot.joint_types)
    for j in range(q.shape[1]):
        ax1.plot(t, shown[:, j], label=f"J{j + 1}")
    ax1.set_xlabel("time (s)")
    ax1.set_ylabel("joint (deg or mm)")
    ax1.legend(fontsize="small")
    ax1.set_title("joints")
    ax2 = fig.add_subplot(1, 2, 2, projection="3d")
    step = max(1, len(t) // 2000)
    P = np.asarray(robot.fk(q[::step]))[:, :3, 3] * 1e3
    ax2.plot(P[:, 0], P[:, 1], P[:, 2], lw=1)
    for name, p in result.parts.items():
        x, y, z = p.pose[:3, 3] * 1e3
        ax2.scatter([x], [y], [z], s=12)
        ax2.text(x, y, z, name, fontsize=6)
    ax2.set_xlabel("x (mm)")
    ax2.set_ylabel("y (mm)")
    ax2.set_zlabel("z (mm)")
    ax2.set_title("tool path" + ("" if result.ok else " (to the fault)"))
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    import matplotlib.pyplot as plt

    plt.close(fig)


def _stored_program(store: Any, name: str) -> str | None:
    """The source of program ``name`` stored in the open SQLite cell ``store``, or None."""
    import os

    from armkit.errors import UnknownNameError

    if store is None or os.path.exists(name):
        return None
    try:
        return store.program(name).source
    except UnknownNameError:
        return None


def _looks_like_a_name(program: str) -> bool:
    """True for a bare word that is no file (``PNP``): meant as a stored program's name,
    not as one line of VAL text.

    >>> _looks_like_a_name("PNP"), _looks_like_a_name("DELAY 1"), _looks_like_a_name("a.val")
    (True, False, False)
    """
    import os
    import re

    return (not os.path.exists(program)
            and re.fullmatch(r"[A-Za-z][A-Za-z0-9_.-]*", program) is not None
            and not program.lower().endswith((".val", ".aml")))


def save_run(store: Any, s: Any, result: Any, program: str, text: str) -> int:
    """Save a run in the open SQLite cell ``store``; returns the run id. When the cell
    holds the program that ran with the same text (as the monitor's STORE keeps it), the
    run records that version."""
    from armkit.errors import UnknownNameError

    source = text
    if program in s.sources:
        own = s.program_source(program)
        try:
            if any(p.source == own for p in store.program_versions(program)):
                source = own
        except UnknownNameError:           # the cell does not hold this program
            pass
    return store.save_run_result(result, program=program, source=source, robot=s.robot.name)


def cmd_run(args: argparse.Namespace) -> int:
    """Check and run the program; a SQLite cell is opened once, for the whole command."""
    import contextlib

    from armkit.cell import is_store_path
    from armkit.cli._common import output_file

    output_file(args.plot)                 # a bad output path is bad input, found before the run
    output_file(getattr(args, "animate", None), "--animate")
    if args.cycles == 0:
        from armkit.errors import ParameterError

        raise ParameterError("--cycles: expected a number of runs >= 1 (or a negative number: "
                             "until the program HALTs), got 0")
    with contextlib.ExitStack() as stack:
        st = None
        if is_store_path(args.cell):
            from armkit import store

            st = stack.enter_context(store.open(args.cell, create=False))
        return _run(args, st)


def _run(args: argparse.Namespace, st: Any) -> int:
    """``armkit run`` with the cell's store ``st`` open (None when --cell is no store): the
    cell is loaded once, here, and the Cell and its robot go to the session and the plots."""
    from armkit.cell import load_cell, resolve_robot
    from armkit.program.session import read_source
    from armkit.val.session import Session

    try:
        cell = None if args.cell is None else load_cell(st if st is not None else args.cell)
        robot = resolve_robot(args.robot, cell)
        s = Session(robot, cell, speed=args.speed, max_instructions=args.max_instructions)
        stored = _stored_program(st, str(args.program))
        if stored is None and st is not None and _looks_like_a_name(str(args.program)):
            known = ", ".join(p.name for p in st.programs()) or "none"
            raise ValError(f"no file {str(args.program)!r} and no program of that name in "
                           f"{args.cell} (its programs: {known})")
        if str(args.program).lower().endswith(".aml"):      # AML: same engine, same result
            from armkit.aml import read_source as read_aml
            from armkit.aml import run_in

            if args.name:
                raise ValError("--program-name: an AML file holds one program")
            text = read_aml(args.program)
            result = run_in(s, text, cycles=args.cycles)
            name = s.unit.main_name
        else:
            text = stored if stored is not None else read_source(args.program)
            names = s.load(text)
            result = s.execute(args.name, args.cycles)
            name = (args.name or names[0]).upper()
    except ValError as e:
        if args.json:
            print_json({"ok": False, "status": "error", "error": _error_json(e)})
        hint = cell_hint(args.cell, str(e))
        if st is None and _looks_like_a_name(str(args.program)) and "unknown instruction" in str(e):
            hint = " (read as one line of VAL: there is no file of that name)"
        print(f"armkit: error: {args.program}: {e}{hint}", file=sys.stderr)
        return EXIT_BAD
    run_id = save_run(st, s, result, name, text) if st is not None else None
    if args.plot:
        plot_run(result, s.robot, args.plot)
        print(f"armkit run: plot written to {args.plot}", file=sys.stderr)
    if args.animate:
        from armkit.plot.animate import animate_run

        lang = "AML" if str(args.program).lower().endswith(".aml") else "VAL"
        anim = animate_run(result, args.animate, robot=s.robot, cell=cell, language=lang,
                           title=f"{lang} run on {s.robot.name}: "
                                 f"{os.path.basename(str(args.program))}")
        print(f"armkit run: animation {anim.path}: {anim.frames} frames", file=sys.stderr)
    if args.json:
        print_json({**result_json(result, s.robot), "run_id": run_id})
    else:
        for t, ln, typed in result.typed:
            print(f"{t:8.2f} s  line {ln}: {typed}")
        # a fault is said once, on standard error below, not also in the summary
        said = f"error: {result.error}" if result.error is not None else None
        print("\n".join(x for x in result.summary().splitlines() if x != said))
        if run_id is not None:
            print(f"saved as run {run_id} of {name} in {args.cell}")
    if not result.ok:
        if not args.json:
            print(f"armkit: fault: {result.error}", file=sys.stderr)
        return EXIT_FAULT
    return EXIT_OK


#: the sub-commands this module registers (read from the source by armkit.cli, which
#: then imports only the module of the command asked for)
COMMANDS = ("run",)


def register(subparsers: Any) -> None:
    """Add the ``run`` sub-command."""
    p = subparsers.add_parser("run", help="run a VAL program on the simulated controller",
                              description=help_text(__doc__),
                              formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("program", help="VAL program file (.val) or AML program file (.aml), or "
                   "the name of a program stored in the SQLite --cell")
    p.add_argument("--robot", default=None, help="zoo name or robot file (default: the "
                   "cell's robot, else puma560)")
    p.add_argument("--cell", default=None, help="work cell: YAML description or SQLite cell "
                   "file (the run is saved in a SQLite cell)")
    p.add_argument("--json", action="store_true", help="print the result as JSON")
    p.add_argument("--plot", metavar="OUT.png", help="write joints and tool path to a PNG")
    p.add_argument("--animate", metavar="OUT.gif", help="animate the run to a GIF (or .mp4 "
                   "when ffmpeg is on PATH): the arm, gripper, parts, time and program line")
    p.add_argument("--speed", type=float, default=100.0, help="monitor speed, percent")
    p.add_argument("--program-name", dest="name", default=None,
                   help="which program of the file to run (default: the first)")
    p.add_argument("--cycles", type=int, default=1, help="run it this many times (>= 1; "
                   "negative: until the program HALTs)")
    p.add_argument("--max-instructions", type=int, default=1_000_000,
                   help="instruction budget (a runaway loop becomes a fault)")
    p.set_defaults(func=cmd_run)

"""``armkit study reach ROBOT ...`` and ``armkit study place ROBOT --cell FILE ...``: the
cell studies of :mod:`armkit.studies`, in-process or on Dask (``--backend dask`` starts a
local cluster of ``--workers`` processes, ``--scheduler tcp://host:port`` uses a running
one; same result either way).

Lengths in metres unless ``--mm``, angles in radians unless ``--deg``. Runs longer than a
second draw a progress bar on standard error; ``--json`` prints the result on standard
output; ``-o OUT.npz`` writes the arrays and their metadata (whole or not at all).
"""
from __future__ import annotations

import argparse
import math
import time
from typing import Any

import numpy as np

from armkit.cli._common import (
    add_engine_flags,
    add_unit_flags,
    engine_options,
    get_robot,
    npz_output,
    numbers,
    output_file,
    print_json,
)
from armkit.cli.metrics import Progress
from armkit.errors import ParameterError


def _length(args: argparse.Namespace) -> float:
    return 1e-3 if args.mm else 1.0


def _angle(args: argparse.Namespace) -> float:
    return math.pi / 180.0 if args.deg else 1.0


def _reach(args: argparse.Namespace) -> int:
    from armkit.studies import reachability

    robot = get_robot(args.robot)
    out = npz_output(args.output)
    output_file(args.plot)
    L = _length(args)
    bounds = None
    if args.bounds:
        b = numbers(args.bounds, "--bounds")
        if b.size != 6:
            raise ParameterError(f"--bounds: expected X0 X1 Y0 Y1 Z0 Z1, got {b.size} values")
        bounds = (b * L).reshape(3, 2)
    if args.voxel is None or not args.voxel > 0:
        raise ParameterError(f"--voxel: expected an edge > 0, got {args.voxel}")
    orientations: Any = args.orientations
    if args.approach:
        a = numbers(args.approach, "--approach")
        if a.size % 3:
            raise ParameterError(f"--approach: expected X Y Z triples, got {a.size} values")
        orientations = a.reshape(-1, 3)
    bar = Progress(f"study reach {robot.name}")
    t0 = time.perf_counter()
    try:
        m = reachability(robot, voxel=args.voxel * L, orientations=orientations,
                         bounds=bounds, config=args.config, chunk=args.chunk, progress=bar,
                         path=out, **engine_options(args))
    finally:
        bar.close()
    elapsed = time.perf_counter() - t0
    if args.plot:
        from armkit.plot.studies import plot_reachability

        slices = [(s[0], float(s[1]) * L) for s in (args.slice or [])] or [("z", 0.0),
                                                                             ("y", 0.0)]
        plot_reachability(m, slices=slices, path=args.plot)
    s = m.summary()
    s["seconds"] = elapsed
    s["backend"] = engine_options(args)["backend"]
    if out:
        s["output"] = out
    if args.plot:
        s["plot"] = args.plot
    if args.json:
        print_json(s)
        return 0
    print(f"reachability of {robot.name}: voxel {args.voxel:g} {'mm' if args.mm else 'm'}, "
          f"{s['shape'][0]} x {s['shape'][1]} x {s['shape'][2]} voxels, "
          f"{s['orientations']} orientation(s){' (position only)' if m.orientation_free else ''}"
          f", {elapsed:.2f} s on {s['backend']}")
    print(f"  reached voxels     {s['reached_voxels']}  ({s['reached_volume']:.4g} m^3)")
    print(f"  fully dexterous    {s['full_voxels']}")
    print(f"  mean share reached {s['mean_fraction_reached']:.3f}")
    if out:
        print(f"  written to {out}")
    if args.plot:
        print(f"  plot written to {args.plot}")
    return 0


def _place(args: argparse.Namespace) -> int:
    from armkit.cell import load_cell
    from armkit.studies import placement, write_mount

    robot = get_robot(args.robot)
    out = npz_output(args.output)
    output_file(args.plot)
    cell = load_cell(args.cell)
    L, A = _length(args), _angle(args)
    r = numbers(args.region, "--region")
    if r.size != 4:
        raise ParameterError(f"--region: expected X0 X1 Y0 Y1, got {r.size} values")
    yaws = numbers(args.yaw, "--yaw") * A if args.yaw else np.zeros(1)
    if args.step is None or not args.step > 0:
        raise ParameterError(f"--step: expected a spacing > 0, got {args.step}")
    bar = Progress(f"study place {robot.name}")
    t0 = time.perf_counter()
    try:
        p = placement(robot, args.targets or None, cell, region=(r * L).reshape(2, 2),
                      step=args.step * L, z=args.z * L, yaws=yaws, config=args.config,
                      program=args.program, top=args.top, chunk=args.chunk, progress=bar,
                      path=out, **engine_options(args))
    finally:
        bar.close()
    elapsed = time.perf_counter() - t0
    if args.plot:
        from armkit.plot.studies import plot_placement

        plot_placement(p, path=args.plot)
    written = None
    if args.write_cell is not None and p.ok:
        src = args.cell
        dest = None if args.write_cell == "" else args.write_cell
        written = write_mount(src, p.mount, dest)
    s = p.summary()
    s["seconds"] = elapsed
    s["backend"] = engine_options(args)["backend"]
    f, g = 1.0 / L, 1.0 / A
    for c in s["best"]:
        c["x"], c["y"], c["z"], c["yaw"] = c["x"] * f, c["y"] * f, c["z"] * f, c["yaw"] * g
        c["q"] = [[v * (g if lk.revolute else f) for v, lk in zip(row, robot.links)]
                  for row in c["q"]]
    s["units"] = {"length": "mm" if args.mm else "m", "angle": "deg" if args.deg else "rad"}
    if out:
        s["output"] = out
    if written:
        s["cell_written"] = written
    if args.plot:
        s["plot"] = args.plot
    if args.json:
        print_json(s)
    else:
        lu, au = s["units"]["length"], s["units"]["angle"]
        print(f"placement of {robot.name}: {s['candidates']} candidates, {s['feasible']} "
              f"feasible, {len(p.targets)} targets, {elapsed:.2f} s on {s['backend']}")
        if not p.obstacles_checked:
            print("  note: the cell's obstacles are not checked yet (floor and self only)")
        for k, c in enumerate(s["best"]):
            ct = "" if c["cycle_time"] is None else f"  cycle {c['cycle_time']:.3f} s"
            print(f"  {k + 1}. x {c['x']:.4g} y {c['y']:.4g} z {c['z']:.4g} {lu}, yaw "
                  f"{c['yaw']:.4g} {au}: score {c['score']:.3f}  margin {c['margin']:.3f}  "
                  f"manipulability {c['manipulability']:.3g}{ct}")
        if written:
            print(f"  robot_mount written to {written}")
        if out:
            print(f"  written to {out}")
        if args.plot:
            print(f"  plot written to {args.plot}")
    p.raise_if_failed()
    return 0


def _engine_flags(p: argparse.ArgumentParser) -> None:
    add_engine_flags(p)
    p.add_argument("--plot", metavar="OUT.png", help="draw the result")


#: the sub-commands this module registers (read from the source by armkit.cli, which
#: then imports only the module of the command asked for)
COMMANDS = ("study",)


def register(sub: Any) -> None:
    """Add the ``study`` sub-command (``reach``, ``place``)."""
    p = sub.add_parser("study", help="cell studies: reachability maps, robot placement",
                       description="Cell studies in chunks, in-process or on Dask, with the "
                       "same result: 'reach' maps the share of tool orientations reached per "
                       "voxel; 'place' scores mounting poses of the robot for a cell.")
    ss = p.add_subparsers(dest="study", metavar="STUDY")
    ss.required = True

    r = ss.add_parser("reach", help="reachability map of a robot",
                      description="For each voxel around the robot, the share of a uniform "
                      "set of tool orientations (super-Fibonacci) reached within the limits, "
                      "and the mean manipulability.")
    r.add_argument("robot", help="zoo name or robot file")
    r.add_argument("--voxel", type=float, required=True, help="voxel edge (m, or mm with --mm)")
    r.add_argument("--orientations", type=int, default=32,
                   help="orientations per voxel (super-Fibonacci set; 32)")
    r.add_argument("--approach", nargs="+", metavar="V",
                   help="approach directions X Y Z ... instead (tool z axis, base frame)")
    r.add_argument("--bounds", nargs=6, metavar="B", help="X0 X1 Y0 Y1 Z0 Z1 of the voxel "
                   "centres (base frame); default the cube about the reach")
    r.add_argument("--config", help="count only branches with these labels ('LEFTY ABOVE')")
    r.add_argument("--slice", nargs=2, action="append", metavar=("AXIS", "VALUE"),
                   help="a slice to draw with --plot (repeatable; default z 0 and y 0)")
    r.add_argument("--chunk", type=int, default=2048, help="voxels per chunk (2048)")
    _engine_flags(r)
    add_unit_flags(r)
    r.set_defaults(func=_reach)

    q = ss.add_parser("place", help="score mounting poses of a robot for a cell",
                      description="Candidate mounts on a grid over --region, each scored: "
                      "every target reached (on --config's branch), free of collision (floor, "
                      "self), joint-limit margin, manipulability and, with --program, the "
                      "cycle time of the program on the simulated controller.")
    q.add_argument("robot", help="zoo name or robot file")
    q.add_argument("--cell", required=True, help="the cell (YAML file, folder or store)")
    q.add_argument("--program", help="a VAL (or .aml) program to time on the best candidates")
    q.add_argument("--region", nargs=4, required=True, metavar="R",
                   help="X0 X1 Y0 Y1 of the candidate positions (world)")
    q.add_argument("--step", type=float, required=True, help="grid spacing")
    q.add_argument("--z", type=float, default=0.0, help="mounting height (0)")
    q.add_argument("--yaw", nargs="+", metavar="A", help="turns about world z to try (0)")
    q.add_argument("--targets", nargs="+", metavar="NAME",
                   help="the cell's locations to reach (default: every pose location)")
    q.add_argument("--config", help="the branch every target must be reached on")
    q.add_argument("--top", type=int, default=5, help="best candidates to time and report")
    q.add_argument("--write-cell", nargs="?", const="", metavar="OUT.yaml",
                   help="write the best mount as the cell's robot_mount (to OUT.yaml, or "
                   "into the cell itself)")
    q.add_argument("--chunk", type=int, default=256, help="candidates per chunk (256)")
    _engine_flags(q)
    add_unit_flags(q)
    q.set_defaults(func=_place)

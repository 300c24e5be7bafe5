"""``armkit ik ROBOT x y z [roll pitch yaw]``: inverse kinematics from the command line.

A planar arm (``planar2``) also takes just ``x y``.

Lengths in metres unless ``--mm``, angles in radians unless ``--deg``; the orientation is
roll, pitch, yaw (R = Rz(yaw) Ry(pitch) Rx(roll)). Without an orientation, an arm that
controls its orientation is solved for the position only (numerically). Exit status 0 when
a solution is found (with ``--all``: at least one branch is ok), 1 when there is none, 2 on
bad input.
"""
from __future__ import annotations

import argparse
import math
from typing import Any

from armkit.cli._common import (
    add_unit_flags,
    get_robot,
    joints_in,
    joints_out,
    limits_message,
    numbers,
    print_json,
    robot_command,
    shown,
)


def _target(args: argparse.Namespace, task: tuple[str, ...]) -> tuple[Any, bool]:
    import numpy as np

    from armkit.errors import ParameterError
    from armkit.spatial import rpy2tr

    v = numbers(args.pose, "pose")
    planar = "z" not in task
    if planar and v.size == 2:  # a planar arm's target is x y (z = 0: its plane)
        v = np.append(v, 0.0)
    if v.size not in (3, 6):
        forms = "x y, x y z or x y z roll pitch yaw" if planar else \
            "x y z or x y z roll pitch yaw"
        raise ParameterError(f"ik: expected {forms}, got {v.size} numbers")
    p = v[:3] * (1e-3 if args.mm else 1.0)
    rpy = v[3:] * (math.pi / 180.0 if args.deg else 1.0) if v.size == 6 else [0.0, 0.0, 0.0]
    return rpy2tr(rpy, p), v.size == 6


def _labels(config: Any) -> list[str]:
    """Configuration labels shoulder, elbow, wrist (the order --config is written in)."""
    from armkit.kinematics.ik.labels import ordered

    return ordered(config)


def _message(robot: Any, r: Any, args: argparse.Namespace) -> str | None:
    """The result's message, with joint limits in the output's own units."""
    if r.status.name == "JOINT_LIMITS" and r.q is not None:
        return limits_message(robot, r.q, args) or r.message
    return r.message


def _row(robot: Any, r: Any, args: argparse.Namespace) -> dict[str, Any]:
    return {"ok": r.ok, "status": r.status.name,
            "q": None if r.q is None else joints_out(robot, r.q, args),
            "config": sorted(r.config), "residual": {"position_m": r.residual[0],
                                                     "rotation_rad": r.residual[1]},
            "task": list(r.task), "iterations": r.iterations, "solver": r.solver,
            "message": _message(robot, r, args)}


def _ik(args: argparse.Namespace) -> int:
    from armkit.errors import ParameterError
    from armkit.kinematics.ik.closed import closed_form

    robot = get_robot(args.robot)
    try:
        task = closed_form(robot).task
        has_closed_form = True
    except Exception:  # noqa: BLE001 - no closed form: numeric
        task = ("x", "y", "z", "rx", "ry", "rz")
        has_closed_form = False
    T, oriented = _target(args, task)
    q0 = joints_in(robot, args.q0, args, "--q0") if args.q0 else None
    pos_only = not oriented and any(c.startswith("r") for c in task)
    if args.all:
        if not has_closed_form:
            raise ParameterError(f"--all lists the closed-form branches, and {robot.name} has "
                                 "no closed form (it is solved numerically): drop --all, or "
                                 "give --q0 to choose the solution near it")
        if pos_only:
            raise ParameterError(f"--all needs an orientation (roll pitch yaw): {robot.name} "
                                 f"controls its tool orientation")
        results = robot.ik_all(T, q0=q0)
        if args.config:
            from armkit.kinematics.ik.labels import parse_config

            want = parse_config(args.config)
            results = [r for r in results if want <= r.config]
    elif pos_only:
        if args.config:
            raise ParameterError("--config needs an orientation (roll pitch yaw) for "
                                 f"{robot.name}; without one it is solved numerically")
        results = [robot.ik(T, q0=q0, position_only=True)]
    else:
        results = [robot.ik(T, q0=q0, config=args.config)]
    ok = any(r.ok for r in results)
    if args.json:
        print_json({"robot": robot.name, "ok": ok, "position_only": pos_only,
                    "units": {"length": "mm" if args.mm else "m",
                              "angle": "deg" if args.deg else "rad"},
                    "results": [_row(robot, r, args) for r in results]})
        return 0 if ok else 1
    hint = _units_hint(args)
    if not results:
        print(f"{robot.name}: no solution: the target is out of reach (try without --all for "
              f"by how much)" + (f"; {hint}" if hint.startswith("lengths") else ""))
        return 1
    unit_a = "deg" if args.deg else "rad"
    unit_l = "mm" if args.mm else "m"
    for r in results:
        cfg = " ".join(_labels(r.config)) or "-"
        print(f"{r.status.name:<13} ok={r.ok!s:<5} config={cfg}")
        if r.q is not None:
            vals = shown(joints_out(robot, r.q, args))
            print("  q = [" + ", ".join(f"{x:.6f}" for x in vals)
                  + f"]  ({unit_a} for revolute, {unit_l} for prismatic joints)")
            rp = r.residual[0] * (1e3 if args.mm else 1.0)
            rr = math.degrees(r.residual[1]) if args.deg else r.residual[1]
            print(f"  residual: {rp:.3g} {unit_l}, {rr:.3g} {unit_a} (task {' '.join(r.task)})")
        msg = _message(robot, r, args)
        if msg:
            print(f"  {msg}")
    if hint and (not ok or hint.startswith("angles")):
        print(f"note: {hint}")
    return 0 if ok else 1


def _units_hint(args: argparse.Namespace) -> str:
    """A note for a pose typed in millimetres without --mm (a position component beyond
    10 m) or in degrees without --deg (an angle beyond 2 pi rad), else ``""``.

    >>> ns = argparse.Namespace(pose=["400", "200", "300", "0", "180", "0"], mm=False,
    ...                         deg=True)
    >>> _units_hint(ns)
    'lengths are read as metres: did you mean --mm?'
    >>> _units_hint(argparse.Namespace(pose=["0.4", "0.2", "0.3", "0", "180", "0"],
    ...                                mm=False, deg=False))
    'angles are read as radians (180 rad is 28.6 turns): did you mean --deg?'
    """
    v = numbers(args.pose, "pose")
    if not args.mm and v.size and abs(v[:3]).max() > 10.0:
        return "lengths are read as metres: did you mean --mm?"
    if not args.deg and v.size == 6 and abs(v[3:]).max() > 2 * math.pi:
        big = float(v[3:][abs(v[3:]).argmax()])
        return (f"angles are read as radians ({big:g} rad is "
                f"{abs(big) / (2 * math.pi):.1f} turns): did you mean --deg?")
    return ""


#: the sub-commands this module registers (read from the source by armkit.cli, which
#: then imports only the module of the command asked for)
COMMANDS = ("ik",)


def register(sub: Any) -> None:
    """Add the ``ik`` sub-command."""
    p = robot_command(sub, "ik", help="inverse kinematics",
                      description="Inverse kinematics of ROBOT for the tool at x y z (and "
                      "roll pitch yaw). Closed form where the robot has one, numeric "
                      "otherwise. Exit 0 when solved, 1 when there is no solution.")
    p.add_argument("pose", nargs="+", metavar="X",
                   help="the tool pose: x y z, or x y z roll pitch yaw (R = Rz(yaw) "
                   "Ry(pitch) Rx(roll)); x y for a planar arm")
    p.add_argument("--all", action="store_true",
                   help="every closed-form branch (out-of-limit ones included)")
    p.add_argument("--config", default=None,
                   help="configuration labels, e.g. LEFTY,ABOVE,NOFLIP")
    p.add_argument("--q0", nargs="+", default=None, metavar="Q",
                   help="start / reference joint values (default: the ready pose)")
    add_unit_flags(p)
    p.set_defaults(func=_ik)

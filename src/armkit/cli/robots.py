"""``armkit robots``, ``armkit show ROBOT`` and ``armkit fk ROBOT q1 ... qn``."""
from __future__ import annotations

import argparse
from typing import Any

import numpy as np

from armkit.cli._common import (
    add_unit_flags,
    get_robot,
    joints_in,
    limits_message,
    numbers,
    pose_out,
    print_json,
    robot_command,
    shown,
    units_hint,
)


def _robots(args: argparse.Namespace) -> int:
    from armkit import models

    rows = models.describe()
    if args.json:
        print_json([{"name": n, "joints": k, "types": t, "description": d}
                    for n, k, t, d in rows])
        return 0
    w = max(len(r[0]) for r in rows)
    for name, n, types, desc in rows:
        print(f"{name:<{w}}  {n}  {types:<7}  {desc}")
    return 0


def _show(args: argparse.Namespace) -> int:
    robot = get_robot(args.robot)
    if args.json:
        from armkit.model.files import robot_to_dict

        print_json(robot_to_dict(robot, length="mm" if args.mm else "m",
                                 angle="deg" if args.deg else "rad"))
        return 0
    print(robot.describe(deg=True))
    from armkit.units import joints_to_display

    shown = joints_to_display(robot.pose("ready"), robot.joint_types,
                              length="mm" if args.mm else "m")
    ready = ", ".join(f"{x:g}" for x in shown)
    print(f"ready pose: [{ready}] (deg for revolute joints, {'mm' if args.mm else 'm'} for "
          "prismatic)")
    from armkit.model import motion_limits

    note = motion_limits(robot).note()
    if note:
        print(f"motion: {note}")
    if robot.urdf is not None:
        u = robot.urdf
        meshes = sum(1 for s in u.shapes if s.kind == "mesh")
        print(f"URDF: {u.robot_name}, {u.base_link} -> {u.tip_link}; joints "
              f"{', '.join(u.joints)}; {len(u.frames)} link frames, {meshes} meshes, "
              f"{len(u.capsules)} fitted capsules")
        print(f"URDF base: {', '.join(u.base_joints) or 'identity'}; tool: "
              f"{', '.join(u.tool_joints) or '-'}")
        for n in u.notes:
            print(f"URDF note: {n}")
    if robot.controller_base is not None:
        from armkit.spatial import r2rpy

        cb = robot.controller_base
        rpy = ", ".join(f"{v:g}" for v in np.degrees(r2rpy(cb[:3, :3])).round(9) + 0.0)
        xyz = ", ".join(f"{v:g}" for v in cb[:3, 3].round(12) + 0.0)
        print(f"controller base in the world frame: xyz [{xyz}] m, RPY [{rpy}] deg")
    return 0


def _fk(args: argparse.Namespace) -> int:
    robot = get_robot(args.robot)
    if args.symbolic:
        fks = robot.fk_symbolic()
        if args.json:

            print_json({"A": [str(m.tolist()) for m in fks.A], "T": str(fks.T.tolist()),
                        "latex": fks.latex(), "shorthand": {str(k): str(v) for k, v
                                                             in fks.shorthand.items()}})
        else:
            print(fks)
        if not args.q:
            return 0
    if not args.q:
        from armkit.errors import ParameterError

        raise ParameterError(f"fk needs {robot.n} joint values for {robot.name} (or --symbolic)")
    q = joints_in(robot, args.q, args)
    args_q = numbers(args.q, "joint values")      # as typed, for the units hint
    T = robot.fk(q)
    out: dict[str, Any] = pose_out(T, args)
    out["robot"] = robot.name
    out["within_limits"] = bool(robot.within_limits(q))
    if args.json:
        print_json(out)
        return 0
    L = "mm" if args.mm else "m"
    A = "deg" if args.deg else "rad"
    M = shown(out["matrix"])
    cells = [[f"{v:.6f}" for v in row] for row in M]
    w = max(len(c) for row in cells for c in row)
    print(f"T_base_tool of {robot.name}:")
    for row in cells:
        print("  [ " + "  ".join(c.rjust(w) for c in row) + " ]")
    for label, key in ((f"position ({L})", "position"), (f"RPY ({A})", "rpy"),
                       (f"ZYZ o,a,t ({A})", "zyz")):
        print(f"{label + ':':<17}" + ", ".join(f"{v:.6f}" for v in shown(out[key])))
    if not out["within_limits"]:
        which = limits_message(robot, q, args) or "q is outside the joint limits"
        print(f"note: {which}{units_hint(robot, np.asarray(args_q, dtype=float), args)}")
    return 0


#: the sub-commands this module registers (read from the source by armkit.cli, which
#: then imports only the module of the command asked for)
COMMANDS = ("robots", "show", "fk")


def register(sub: Any) -> None:
    """Add the ``robots``, ``show`` and ``fk`` sub-commands."""
    p = sub.add_parser("robots", help="list the model zoo",
                       description="List the robots of the model zoo.")
    p.add_argument("--json", action="store_true", help="print JSON on standard output")
    p.set_defaults(func=_robots)

    p = robot_command(sub, "show", help="show a robot's DH table and limits",
                      description="Show a robot's DH table, limits and ready pose. The "
                      "table gives angles in degrees and lengths in metres; --mm gives the "
                      "ready pose's prismatic joints in mm, and --deg / --mm set the units "
                      "of --json.", robot_help="zoo name or robot file (.yaml/.toml)")
    add_unit_flags(p)
    p.set_defaults(func=_show)

    p = robot_command(sub, "fk", help="forward kinematics",
                      description="Forward kinematics T = base A1 ... An tool. Joint values "
                      "in radians (revolute) and metres (prismatic) unless --deg / --mm.")
    p.add_argument("q", nargs="*", help="joint values q1 ... qn")
    p.add_argument("--symbolic", action="store_true",
                   help="print the symbolic A matrices and T in the notes' shorthand")
    add_unit_flags(p)
    p.set_defaults(func=_fk)

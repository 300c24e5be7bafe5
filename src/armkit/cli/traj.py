"""``armkit traj cubic|quintic|lspb|trapezoid|scurve|via|line ...``: plan a trajectory and
print it as a table (or ``--json``), optionally drawing it with ``--plot out.png``.

Joint-space profiles are unit-agnostic: the numbers come out in the unit they went in
(degrees in, degrees out). ``line`` works on a robot, so there lengths are metres unless
``--mm`` and angles radians unless ``--deg``.
"""
from __future__ import annotations

import argparse
import math
import sys
from typing import Any

import numpy as np

from armkit.cli._common import add_unit_flags, help_text, numbers, output_file, print_json
from armkit.errors import ParameterError


def _vec(values: list[str] | None, what: str) -> Any:
    if values is None:
        return None
    v = numbers(values, what)
    return float(v[0]) if v.size == 1 else v


def _common(p: argparse.ArgumentParser) -> None:
    p.add_argument("--dt", type=float, default=None,
                   help="sample step in seconds (default: duration / 10)")
    p.add_argument("--json", action="store_true", help="print JSON on standard output")
    p.add_argument("--plot", metavar="PNG", default=None,
                   help="also draw position, velocity and acceleration to this image file")


def _ends(p: argparse.ArgumentParser, tf: bool = True) -> None:
    p.add_argument("--q0", nargs="+", required=True, metavar="Q",
                   help="start position(s), one per joint")
    p.add_argument("--qf", nargs="+", required=True, metavar="Q",
                   help="end position(s), one per joint")
    if tf:
        p.add_argument("--tf", type=float, required=True, help="duration in seconds")


def _build(args: argparse.Namespace) -> Any:
    from armkit import trajectory as tr

    kind = args.profile
    if kind == "via":
        pts = numbers(args.points, "points")
        times = numbers(args.times, "times")
        if pts.size % times.size:
            raise ParameterError(f"{pts.size} points do not split into {times.size} knots")
        pts = pts.reshape(times.size, -1)
        if pts.shape[1] == 1:
            pts = pts[:, 0]
        vel = None
        if args.velocities is not None:
            vel = numbers(args.velocities, "velocities").reshape(pts.shape)
        return tr.via(pts, times, velocities=vel, mode=args.mode)
    q0, qf = _vec(args.q0, "q0"), _vec(args.qf, "qf")
    if kind == "cubic":
        return tr.cubic(q0, qf, args.tf, v0=_vec(args.v0, "v0"), vf=_vec(args.vf, "vf"))
    if kind == "quintic":
        return tr.quintic(q0, qf, args.tf, v0=_vec(args.v0, "v0"), vf=_vec(args.vf, "vf"),
                          a0=_vec(args.a0, "a0"), af=_vec(args.af, "af"))
    if kind == "lspb":
        return tr.lspb(q0, qf, args.tf, velocity=_vec(args.velocity, "velocity"),
                       acceleration=_vec(args.acceleration, "acceleration"))
    if kind == "trapezoid":
        return tr.trapezoid(q0, qf, vmax=_vec(args.vmax, "vmax"),
                            amax=_vec(args.amax, "amax"), sync=args.sync)
    return tr.scurve(q0, qf, vmax=_vec(args.vmax, "vmax"), amax=_vec(args.amax, "amax"),
                     jmax=_vec(args.jmax, "jmax"), sync=args.sync)


def _samples(traj: Any, dt: float | None) -> Any:
    if dt is None:
        dt = traj.duration / 10 if traj.duration > 0 else 1.0
    _check_dt(dt, traj.duration)
    return traj.sample(dt)


MAX_SAMPLES = 1_000_000


def _check_dt(dt: float, duration: float) -> None:
    if not (math.isfinite(dt) and dt > 0):
        raise ParameterError(f"--dt must be a positive number of seconds; got {dt}")
    if duration / dt > MAX_SAMPLES:
        raise ParameterError(f"--dt {dt:g} s gives {duration / dt:.3g} samples over "
                             f"{duration:g} s; expected at most {MAX_SAMPLES:,} (--dt >= "
                             f"{duration / MAX_SAMPLES:.3g} s)")


def _table(s: Any, names: tuple[str, ...] = ("q", "qd", "qdd")) -> str:
    q = s.q.reshape(s.t.size, -1)
    n = q.shape[1]
    cols = ["t"] + [f"{nm}{j + 1}" if n > 1 else nm for nm in names for j in range(n)]
    data = np.column_stack([s.t] + [getattr(s, nm).reshape(s.t.size, -1) for nm in names])
    tiny = np.abs(data) < 1e-9 * max(1.0, float(np.abs(data).max()))
    data[tiny] = 0.0                                   # round-off, e.g. -3.6e-15 at rest
    w = max(10, *(len(c) for c in cols))
    lines = ["  ".join(c.rjust(w) for c in cols)]
    lines += ["  ".join(f"{x:{w}.6g}" for x in row) for row in data]
    return "\n".join(lines)


def _describe(traj: Any) -> dict[str, Any]:
    out: dict[str, Any] = {"kind": traj.kind, "duration": traj.duration,
                           "segments": traj.segments, "order": traj.order,
                           "breaks": traj.breaks, "coefficients": traj.coefficients}
    try:
        out["blend_time"] = traj.blend_time
    except AttributeError:
        pass
    pk = traj.peaks()
    out["peaks"] = {"velocity": pk.velocity, "acceleration": pk.acceleration, "jerk": pk.jerk}
    return out


def _profile(args: argparse.Namespace) -> int:
    output_file(args.plot)
    traj = _build(args)
    s = _samples(traj, args.dt)
    if args.plot:
        from armkit.plot.trajectory import joint_profiles

        joint_profiles(traj, path=args.plot, title=f"{traj.kind} trajectory",
                       unit="unit of --q0")
    if args.json:
        print_json({**_describe(traj), "t": s.t, "q": s.q, "qd": s.qd, "qdd": s.qdd})
        return 0
    d = _describe(traj)
    head = f"{traj.kind}: duration {traj.duration:.6g} s, {traj.segments} piece(s), order " \
           f"{traj.order}"
    if "blend_time" in d:
        head += f", blend time {np.round(d['blend_time'], 6).tolist()} s"
    print(head)
    if traj.segments == 1:
        print(f"coefficients c0..c{traj.order}: {np.round(traj.coefficients, 6).tolist()}")
    print(_table(s))
    if args.plot:
        print(f"plot written to {args.plot}")
    return 0


def _line(args: argparse.Namespace) -> int:
    from armkit.cli._common import get_robot, joints_in, joints_out
    from armkit.spatial import rpy2r
    from armkit.trajectory.cartesian import cartesian_line

    robot = get_robot(args.robot)
    output_file(args.plot)
    q0 = joints_in(robot, args.q0, args, "--q0") if args.q0 else np.asarray(robot.pose("ready"))
    T0 = robot.fk(q0)
    T1 = T0.copy()
    L = 1e-3 if args.mm else 1.0
    A = math.pi / 180 if args.deg else 1.0
    to = numbers(args.to, "--to")
    if to.size not in (3, 6):
        raise ParameterError(f"--to takes X Y Z [ROLL PITCH YAW]; got {to.size} numbers")
    T1[:3, 3] = to[:3] * L
    if to.size == 6:
        T1[:3, :3] = rpy2r(to[3:] * A)
    if math.isfinite(args.duration) and args.duration > 0:
        _check_dt(args.dt, args.duration)
    floor = None if args.floor is None else float(args.floor) * L
    plan = cartesian_line(robot, T0, T1, duration=args.duration, dt=args.dt, q0=q0,
                          profile=args.speed, floor=floor)
    out: dict[str, Any] = {"ok": plan.ok, "status": plan.status.name,
                           "max_deviation": plan.max_deviation * (1e3 if args.mm else 1.0)}
    if plan.failure is not None:
        f = plan.failure
        out["failure"] = {"sample": f.sample, "time": f.time, "reason": f.reason}
    if plan.ok:
        s = plan.samples
        q = np.array([joints_out(robot, qi, args) for qi in s.q])
        out["t"] = s.t
        out["q"] = q
        if args.plot:
            from armkit.plot.trajectory import joint_profiles

            from armkit.units import joint_factors

            au, lu = ("deg" if args.deg else "rad"), ("mm" if args.mm else "m")
            types = set(robot.joint_types)
            unit = au if types == {"R"} else lu if types == {"P"} else f"{au} or {lu}"
            joint_profiles(plan.trajectory, path=args.plot, title=f"{robot.name} straight line",
                           unit=unit, scale=1.0 / np.array(
                               joint_factors(robot.joint_types, angle=au, length=lu)))
    if args.json:
        print_json(out)
    elif plan.ok:
        unit = "mm" if args.mm else "m"
        print(f"{robot.name}: straight line, {len(out['t'])} samples, duration "
              f"{args.duration:g} s, max deviation {out['max_deviation']:.3g} {unit}")
        cols = ["t"] + [f"q{j + 1}" for j in range(robot.n)]
        print("  ".join(c.rjust(10) for c in cols))
        rows = np.column_stack([out["t"], out["q"]])
        rows[np.abs(rows) < 1e-12 * max(1.0, float(np.abs(rows).max()))] = 0.0  # round-off
        for row in rows:
            print("  ".join(f"{x:10.6g}" for x in row))
        if args.plot:
            print(f"plot written to {args.plot}")
    elif plan.failure is not None:
        f = plan.failure
        print(f"armkit: no solution: straight line fails at sample {f.sample} (t = "
              f"{f.time:.4g} s): {f.reason}", file=sys.stderr)
    return 0 if plan.ok else 1


#: the sub-commands this module registers (read from the source by armkit.cli, which
#: then imports only the module of the command asked for)
COMMANDS = ("traj",)


def register(subparsers: Any) -> None:
    """Add the ``traj`` sub-command."""
    p = subparsers.add_parser(
        "traj", help="plan a trajectory (cubic, quintic, lspb, trapezoid, scurve, via, line)",
        description=help_text(__doc__), formatter_class=argparse.RawDescriptionHelpFormatter)
    kinds = p.add_subparsers(dest="profile", metavar="PROFILE", parser_class=type(p))
    unitless = (" Positions come out in the unit they go in (degrees in, degrees out); times "
                "in seconds.")

    def add(name: str, help_: str, more: str = unitless) -> argparse.ArgumentParser:
        return kinds.add_parser(name, help=help_,
                                description=help_[0].upper() + help_[1:] + "." + more)
    p.set_defaults(func=lambda a: (p.print_help(), 2)[1])

    c = add("cubic", "third-order polynomial (notes 4.1)",
            unitless + " Example 5.1 of the notes: armkit traj cubic --q0 30 --qf 75 --tf 5")
    _ends(c)
    c.add_argument("--v0", nargs="+", default=["0"], help="start velocity (default 0)")
    c.add_argument("--vf", nargs="+", default=["0"], help="end velocity (default 0)")
    _common(c)

    q = add("quintic", "fifth-order polynomial (notes 4.2)")
    _ends(q)
    for name in ("v0", "vf", "a0", "af"):
        q.add_argument(f"--{name}", nargs="+", default=["0"], help=f"{name} (default 0)")
    _common(q)

    lp = add("lspb", "linear segment with parabolic blends (notes 4.3)")
    _ends(lp)
    g = lp.add_mutually_exclusive_group()
    g.add_argument("--velocity", nargs="+", help="cruise speed (default 1.5 |qf - q0| / tf)")
    g.add_argument("--acceleration", nargs="+", help="blend acceleration")
    _common(lp)

    tz = add("trapezoid", "minimum-time trapezoid/triangle under limits")
    _ends(tz, tf=False)
    tz.add_argument("--vmax", nargs="+", required=True, help="velocity limit(s)")
    tz.add_argument("--amax", nargs="+", help="acceleration limit(s) (default: unlimited)")
    tz.add_argument("--sync", choices=("normalized", "time", "none"), default="normalized",
                    help="normalized: all joints start and stop together on a straight "
                         "line (default); time: together, each with its own profile; none: "
                         "each joint at its own maximum rate")
    _common(tz)

    sc = add("scurve", "jerk-limited minimum-time S-curve")
    _ends(sc, tf=False)
    for name, what in (("vmax", "velocity"), ("amax", "acceleration"), ("jmax", "jerk")):
        sc.add_argument(f"--{name}", nargs="+", required=True, help=f"{what} limit(s)")
    sc.add_argument("--sync", choices=("normalized", "time", "none"), default="normalized",
                    help="normalized (default), time or none, as for trapezoid")
    _common(sc)

    v = add("via", "cubic pieces through via points")
    v.add_argument("--points", nargs="+", required=True,
                   help="positions at the knots (M values, or M x n joint by joint per knot)")
    v.add_argument("--times", nargs="+", required=True, help="absolute knot times (s)")
    v.add_argument("--velocities", nargs="+", help="velocity at every knot")
    v.add_argument("--mode", choices=("heuristic", "given", "spline"), default=None,
                   help="via velocities: heuristic (default), given, or a C2 spline")
    _common(v)
    for sp in (c, q, lp, tz, sc, v):
        sp.set_defaults(func=_profile)

    ln = add("line", "Cartesian straight line for a robot (IK per sample)",
             " Lengths in metres unless --mm, angles in radians unless --deg; exit 1 when a "
             "sample has no solution.")
    ln.add_argument("robot", help="zoo name or robot file")
    ln.add_argument("--q0", nargs="+", metavar="Q", help="start joints (default: ready pose)")
    ln.add_argument("--to", nargs="+", required=True, metavar="V",
                    help="target X Y Z [ROLL PITCH YAW] (orientation kept when omitted)")
    ln.add_argument("--duration", type=float, required=True, help="seconds")
    ln.add_argument("--dt", type=float, default=0.01, help="sample step (s, default 0.01)")
    ln.add_argument("--speed", choices=("lspb", "quintic"), default="lspb",
                    help="speed profile along the path (default lspb)")
    ln.add_argument("--floor", type=float, default=None, metavar="Z",
                    help="check the links against a floor at this height (default: none)")
    ln.add_argument("--plot", metavar="PNG", default=None, help="draw the joint profiles")
    add_unit_flags(ln)
    ln.set_defaults(func=_line)

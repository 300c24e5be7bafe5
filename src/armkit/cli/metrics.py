"""``armkit workspace``, ``armkit resolution`` and ``armkit repeatability`` (Lecture 6).

Lengths are printed in metres (millimetres with ``--mm``); joint steps of revolute joints
in radians (degrees with ``--deg``). Runs longer than a second draw a progress bar on
standard error.
"""
from __future__ import annotations

import argparse
import math
import sys
import time
from typing import Any, Callable

import numpy as np

from armkit.cli._common import (add_engine_flags, add_unit_flags, engine_options, get_robot,
                                joints_in, joints_out, npz_output, numbers, output_file,
                                print_json, robot_command)
from armkit.errors import NoSolutionError, ParameterError


class Progress:
    """A progress bar on standard error, drawn only once the run has taken a second."""

    def __init__(self, label: str, *, delay: float = 1.0, stream: Any = None) -> None:
        self.label = label
        self.delay = delay
        self.stream = sys.stderr if stream is None else stream
        self.t0 = time.perf_counter()
        self.last = -1.0
        self.drawn = False

    def __call__(self, done: int, total: int) -> None:
        t = time.perf_counter() - self.t0
        if t < self.delay or (t - self.last < 0.2 and done < total):
            return
        self.last = t
        frac = done / total if total else 1.0
        bar = "#" * int(30 * frac)
        self.stream.write(f"\r{self.label} [{bar:<30}] {100 * frac:5.1f}% {t:6.1f} s")
        self.stream.flush()
        self.drawn = True

    def close(self) -> None:
        if self.drawn:
            self.stream.write("\n")
            self.stream.flush()


def _bits(args: argparse.Namespace, robot: Any) -> Any:
    """Encoders from --bits (and --over/--slots/--gear/--lead)."""
    from armkit.metrics import Encoder

    k = numbers(args.bits, "--bits")
    if np.any(k != np.round(k)) or np.any(k < 0):
        raise ParameterError(f"--bits: expected whole numbers >= 0, got {args.bits}")
    n = robot.n
    if k.size not in (1, n):
        raise ParameterError(f"--bits: {robot.name} has {n} joints; give 1 or {n} values, got "
                             f"{k.size}")
    over = getattr(args, "over", "range")
    if over == "range":
        return [int(v) for v in np.broadcast_to(k, (n,))]

    def per_joint(vals: list[str] | None, what: str, default: float) -> np.ndarray:
        if not vals:
            return np.full(n, default)
        v = numbers(vals, what)
        if v.size not in (1, n):
            raise ParameterError(f"{what}: give 1 or {n} values, got {v.size}")
        return np.broadcast_to(v, (n,)).astype(float)

    slots = per_joint(args.slots, "--slots", 1)
    gear = per_joint(args.gear, "--gear", 1.0)
    lead = per_joint(args.lead, "--lead", math.nan)
    if args.mm:
        lead = lead * 1e-3
    if np.any(slots != np.round(slots)):
        raise ParameterError(f"--slots: expected whole numbers, got {args.slots}")
    return [Encoder(int(b), over="turn", slots=int(s), gear_ratio=float(z),
                    lead=None if lk.revolute or not math.isfinite(ld) else float(ld))
            for b, s, z, ld, lk in zip(np.broadcast_to(k, (n,)), slots, gear, lead,
                                       robot.links)]


def _workspace(args: argparse.Namespace) -> int:
    from armkit.metrics import workspace

    robot = get_robot(args.robot)
    output_file(args.plot)
    npz_output(args.output)
    engine = engine_options(args)
    if args.samples < 1:
        raise ParameterError(f"--samples: expected a number >= 1, got {args.samples}")
    voxel = None if args.voxel is None else args.voxel * (1e-3 if args.mm else 1.0)
    bar = Progress(f"workspace {robot.name}")
    t0 = time.perf_counter()
    try:
        ws = workspace(robot, samples=args.samples, seed=args.seed, voxel=voxel,
                       point=args.point, progress=bar, **engine)
    finally:
        bar.close()
    if args.output:
        ws.save(args.output)
    elapsed = time.perf_counter() - t0
    comparison = None
    if args.compare:
        from armkit.metrics import analytic_envelope

        comparison = analytic_envelope(robot)
    if args.plot:
        from armkit.plot.metrics import plot_envelope

        plot_envelope(ws, analytic=comparison, path=args.plot, mm=args.mm)
    out: dict[str, Any] = ws.summary(mm=args.mm)
    f = 1e3 if args.mm else 1.0
    out["bounds"] = (ws.bounds * f).tolist()
    out["extent"] = (ws.extent * f).tolist()
    out["q_reach_horizontal"] = joints_out(robot, ws.q_reach_horizontal, args)
    out["q_reach_vertical"] = joints_out(robot, ws.q_reach_vertical, args)
    out["seconds"] = elapsed
    out["units"] = {"length": "mm" if args.mm else "m", "volume": "m^3"}
    if comparison is not None:
        out["analytic"] = {"kind": comparison.kind, "volume": comparison.volume,
                           **{k: getattr(comparison, k) * f for k in
                              ("reach_horizontal", "reach_vertical", "stroke_horizontal",
                               "stroke_vertical")}}
    if args.json:
        print_json(out)
        return 0
    L = "mm" if args.mm else "m"
    print(f"work envelope of {robot.name} ({ws.point} point), {ws.samples} samples, seed "
          f"{args.seed}, {elapsed:.2f} s")
    rows = [("horizontal reach", "reach_horizontal"), ("vertical reach", "reach_vertical"),
            ("horizontal stroke", "stroke_horizontal"), ("vertical stroke", "stroke_vertical")]
    for label, key in rows:
        extra = f"   (analytic {out['analytic'][key]:.6g})" if comparison is not None else ""
        print(f"  {label:<18} {out[key]:12.6g} {L}{extra}")
    print(f"  {'volume':<18} {ws.volume_estimate:12.6g} m^3 +- {ws.volume_stderr:.2g}  (voxels: "
          f"{ws.volume_inner:.6g} inner .. {ws.volume:.6g} occupied, voxel {out['voxel']:.4g} "
          f"{L})")
    if comparison is not None:
        print(f"  analytic {comparison.kind} volume {comparison.volume:.6g} m^3 "
              f"({100 * (ws.volume_estimate / comparison.volume - 1):+.2f} %)")
    if args.plot:
        print(f"plot written to {args.plot}")
    return 0


def _one(robot: Any, i: int, value: float, args: argparse.Namespace) -> float:
    """One joint's value in the display units of the flags."""
    q = np.zeros(robot.n)
    q[i] = value
    return joints_out(robot, q, args)[i]


def _resolution(args: argparse.Namespace) -> int:
    from armkit.metrics import resolution_table, tool_resolution

    robot = get_robot(args.robot)
    enc = _bits(args, robot)
    table = resolution_table(robot, enc)
    t0 = time.perf_counter()
    tr = tool_resolution(robot, enc, samples=args.samples, seed=args.seed)
    f = 1e3 if args.mm else 1.0
    L = "mm" if args.mm else "m"
    joints = [{"joint": r.joint, "type": r.kind, "bits": r.encoder.bits,
               "over": r.encoder.over, "slots": r.encoder.slots,
               "gear_ratio": r.encoder.gear_ratio, "counts": r.counts,
               "travel": _one(robot, r.joint - 1, r.travel, args),
               "step": _one(robot, r.joint - 1, r.step, args)}
              for r in table.rows]
    tool = {"worst": tr.worst * f, "best": tr.best * f, "median": tr.median * f,
            "accuracy_bound_worst": tr.worst * f / 2,
            "q_worst": joints_out(robot, tr.q_worst, args),
            "q_best": joints_out(robot, tr.q_best, args),
            "p_worst": (tr.p_worst * f).tolist(), "p_best": (tr.p_best * f).tolist(),
            "samples": tr.samples, "seconds": time.perf_counter() - t0}
    if args.json:
        print_json({"robot": robot.name, "joints": joints, "tool": tool,
                    "units": {"length": L, "angle": "deg" if args.deg else "rad"}})
        return 0
    print(f"control resolution of {robot.name}:")
    print(table.format(deg=args.deg, mm=args.mm))
    print(f"tool-point resolution over the envelope ({tr.samples} samples, joint-limit "
          f"corners, local search; one count on every joint):")
    fmt = ", ".join
    print(f"  worst  {tool['worst']:.6g} {L} at q = [{fmt(f'{v:.4g}' for v in tool['q_worst'])}]"
          f", tool point [{fmt(f'{v:.4g}' for v in tool['p_worst'])}] {L}")
    print(f"  best   {tool['best']:.6g} {L} at q = [{fmt(f'{v:.4g}' for v in tool['q_best'])}]"
          f", tool point [{fmt(f'{v:.4g}' for v in tool['p_best'])}] {L}")
    print(f"  median {tool['median']:.6g} {L}; accuracy bound (half a count on every joint) "
          f"at worst {tool['accuracy_bound_worst']:.6g} {L}")
    return 0


def _target_q(args: argparse.Namespace, robot: Any) -> np.ndarray:
    if (args.q is None) == (args.pose is None):
        raise ParameterError("repeatability: give the target as --pose X Y Z [R P Y] or as "
                             "--q q1 ... qn (one of them)")
    if args.q is not None:
        return joints_in(robot, args.q, args, "--q")
    v = numbers(args.pose, "--pose")
    if v.size not in (3, 6):
        raise ParameterError(f"--pose: expected X Y Z or X Y Z ROLL PITCH YAW, got {v.size} "
                             f"numbers")
    from armkit.spatial import rpy2tr

    p = v[:3] * (1e-3 if args.mm else 1.0)
    rpy = np.radians(v[3:]) if args.deg else v[3:]
    T = rpy2tr(rpy if rpy.size else np.zeros(3), p)
    try:
        res = robot.ik(T)
    except ImportError:
        raise ParameterError("--pose needs inverse kinematics (armkit.kinematics.ik), which "
                             "is not available in this installation; give --q instead") \
            from None
    if not res.ok:
        why = f"{res.status.name}: {res.message}" if res.message else res.status.name
        raise NoSolutionError(f"--pose: no inverse-kinematics solution ({why})", res)
    return np.asarray(res.q, dtype=float)


def _repeatability(args: argparse.Namespace) -> int:
    from armkit.metrics import repeatability

    robot = get_robot(args.robot)
    output_file(args.plot)
    npz_output(args.output)
    engine_options(args)
    q = _target_q(args, robot)
    enc = _bits(args, robot)
    sig = numbers(args.sigma, "--sigma")
    if sig.size not in (1, robot.n):
        raise ParameterError(f"--sigma: give 1 or {robot.n} values, got {sig.size}")
    sig = np.broadcast_to(sig, (robot.n,)).astype(float)
    for i, lk in enumerate(robot.links):
        if lk.revolute and args.deg:
            sig[i] = math.radians(sig[i])
        elif not lk.revolute and args.mm:
            sig[i] *= 1e-3
    link_sigma = args.link_sigma * (1e-3 if args.mm else 1.0)
    res = repeatability(robot, q, bits=enc, sigma=sig, trials=args.trials, seed=args.seed,
                        link_sigma=link_sigma, **engine_options(args))
    if args.output:
        res.save(args.output)
    if args.plot:
        from armkit.plot.metrics import plot_repeatability

        plot_repeatability(res, path=args.plot, mm=True)
    out = res.summary(mm=args.mm)
    out["q"] = joints_out(robot, res.q, args)
    out["q_commanded"] = joints_out(robot, res.q_commanded, args)
    out["units"] = {"length": "mm" if args.mm else "m", "angle": "deg" if args.deg else "rad"}
    if args.json:
        print_json(out)
        return 0
    L = "mm" if args.mm else "m"
    fmt: Callable[[list[float]], str] = lambda v: ", ".join(f"{x:.6g}" for x in v)  # noqa: E731
    print(f"repeatability of {robot.name}: {res.trials} visits, bits {list(res.bits)}, "
          f"seed {res.seed}")
    print(f"  desired D     [{fmt(out['D'])}] {L}")
    print(f"  achievable A  [{fmt(out['A'])}] {L}  (|A - D| = {out['control_error']:.6g} {L}, "
          f"half-count bound {out['bound']:.6g} {L})")
    print(f"  mean of R     [{fmt(out['mean'])}] {L}")
    print(f"  accuracy (ISO AP)       {out['accuracy']:.6g} {L}")
    print(f"  repeatability +-r_p     {out['repeatability']:.6g} {L}")
    print(f"  ISO RP = l + 3 S_l      {out['RP']:.6g} {L}  (l = {out['l_mean']:.6g} {L}, "
          f"S_l = {out['S_l']:.6g} {L})")
    if args.plot:
        print(f"plot written to {args.plot}")
    return 0


def _encoder_flags(p: argparse.ArgumentParser) -> None:
    p.add_argument("--bits", nargs="+", required=True, metavar="K",
                   help="encoder bits: one value for every joint, or one per joint")
    p.add_argument("--over", choices=("range", "turn"), default="range",
                   help="range: 2^K counts over each joint's travel (default); turn: K-bit "
                   "encoder disc with --slots slots through a --gear z:1 reduction")
    p.add_argument("--slots", nargs="+", metavar="N", help="encoder slots (with --over turn)")
    p.add_argument("--gear", nargs="+", metavar="Z", help="gear ratio z of z:1 (--over turn)")
    p.add_argument("--lead", nargs="+", metavar="L",
                   help="travel per turn of a prismatic joint's shaft (--over turn; m or mm)")


#: the sub-commands this module registers (read from the source by armkit.cli, which
#: then imports only the module of the command asked for)
COMMANDS = ("workspace", "resolution", "repeatability")


def register(sub: Any) -> None:
    """Add the ``workspace``, ``resolution`` and ``repeatability`` sub-commands."""
    p = robot_command(sub, "workspace", help="sample the work envelope: reach, stroke, volume",
                      description="Sample the joint space uniformly within the limits and "
                      "report horizontal reach (largest distance from the base z axis), "
                      "vertical reach (highest point), horizontal and vertical stroke "
                      "(largest minus smallest) and the envelope volume from occupied voxels.")
    p.add_argument("--samples", type=int, default=1_000_000, help="joint samples (1000000)")
    p.add_argument("--seed", type=int, default=0, help="random seed (0)")
    p.add_argument("--voxel", type=float, help="voxel edge (m, or mm with --mm); default from "
                   "the sample count")
    p.add_argument("--point", choices=("tool", "wrist"), default="tool",
                   help="sample the tool point or the wrist centre")
    p.add_argument("--compare", action="store_true",
                   help="compare with the analytic envelope (cartesian, cylindrical, "
                   "spherical arms)")
    p.add_argument("--plot", metavar="OUT.png", help="write top and side views")
    add_engine_flags(p)
    add_unit_flags(p)
    p.set_defaults(func=_workspace)

    p = robot_command(sub, "resolution", help="control resolution per joint and at the tool",
                      description="Per-joint control resolution from the encoders (2^K "
                      "counts over each joint's range, or a slotted disc through a gear) and "
                      "the resulting tool-point resolution across the envelope.")
    _encoder_flags(p)
    p.add_argument("--samples", type=int, default=20_000,
                   help="configurations sampled for the tool-point resolution (20000)")
    p.add_argument("--seed", type=int, default=0, help="random seed (0)")
    add_unit_flags(p)
    p.set_defaults(func=_resolution)

    p = robot_command(sub, "repeatability", help="Monte Carlo of repeated visits to a target",
                      description="Command the target through K-bit joint encoders with a "
                      "Gaussian joint error and report accuracy, repeatability +-r_p and the "
                      "ISO 9283 AP and RP. The target is a pose (solved by IK) or joint "
                      "values.")
    p.add_argument("--pose", nargs="+", metavar="V",
                   help="target X Y Z [ROLL PITCH YAW] (m or mm; rad or deg)")
    p.add_argument("--q", nargs="+", metavar="Q", help="target joint values q1 ... qn")
    _encoder_flags(p)
    p.add_argument("--sigma", nargs="+", required=True, metavar="S",
                   help="joint error standard deviation: one value or one per joint (rad or "
                   "deg for revolute, m or mm for prismatic joints)")
    p.add_argument("--link-sigma", type=float, default=0.0,
                   help="standard deviation of link-length errors (m or mm), drawn once")
    p.add_argument("--trials", type=int, default=30, help="visits (30, as ISO 9283)")
    p.add_argument("--seed", type=int, default=0, help="random seed (0)")
    p.add_argument("--plot", metavar="OUT.png", help="plot the attained points around D and A")
    add_engine_flags(p)
    add_unit_flags(p)
    p.set_defaults(func=_repeatability)

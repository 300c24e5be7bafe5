"""``armkit jacobian``, ``armkit dynamics`` and ``armkit simulate``: differential motion and
dynamics from the command line.

* ``armkit jacobian ROBOT q... [--frame tool] [--task "vx vy"]``: the geometric Jacobian,
  its singular values, manipulability, condition number and a singularity report.
* ``armkit dynamics ROBOT q... [--qd ...] [--qdd ...] [--payload KG]``: joint torques
  (Newton-Euler), the mass matrix, gravity torque and Coriolis matrix.
* ``armkit simulate ROBOT [--q0 ...] [--qd0 ...] [--t-end S] [--dt S] [--hold | --target
  ...] [--record-every K] [--plot out.png]``: free motion, holding still (gravity
  compensation) or a PD + gravity move to a target; prints the final state, plots the run.
  Friction sticks at rest (``--no-stiction``: plain Coulomb). At most 1,000,000 samples are
  recorded (``--record-every`` thins the record); runs of 100,000 steps or more report
  their progress on standard error.

Angles in radians unless ``--deg`` (revolute joints), lengths in metres unless ``--mm``
(prismatic joints). Exit 0 on success, 1 when a run diverges or the arm is singular
(``--strict``), 2 on bad input.
"""
from __future__ import annotations

import argparse
import math
import sys
from typing import Any

import numpy as np

from armkit.cli._common import (
    add_unit_flags,
    get_robot,
    joints_in,
    joints_out,
    numbers,
    output_file,
    print_json,
    robot_command,
    shown,
)


def _rates_in(robot: Any, values: list[str] | None, args: argparse.Namespace,
              what: str) -> np.ndarray:
    if not values:
        return np.zeros(robot.n)
    return joints_in(robot, values, args) if len(values) == robot.n else \
        _bad(f"{what}: expected {robot.n} values, got {len(values)}")


def _bad(msg: str) -> np.ndarray:
    from armkit.errors import ParameterError

    raise ParameterError(msg)


def _fmt(M: np.ndarray) -> str:
    return "\n".join("  [" + " ".join(f"{x:11.5g}" for x in row) + " ]"
                     for row in np.atleast_2d(shown(M)))


def _vec(v: np.ndarray) -> str:
    return " ".join(f"{x:.6g}" for x in shown(v))


def _jacobian(args: argparse.Namespace) -> int:
    from armkit.kinematics.differential import singularity_report

    robot = get_robot(args.robot)
    q = joints_in(robot, args.q, args)
    J = robot.jacobian(q, frame=args.frame)
    rep = singularity_report(robot, q, task=args.task, frame=args.frame)
    if args.json:
        print_json({"robot": robot.name, "frame": args.frame, "J": J,
                    "rows": ["vx", "vy", "vz", "wx", "wy", "wz"], "task": list(rep.rows),
                    "singular_values": rep.sigma, "manipulability": rep.manipulability,
                    "condition_number": rep.condition if math.isfinite(rep.condition)
                    else None, "singular": rep.singular, "rank": rep.rank,
                    "lost_directions": [{"name": d.name, "vector": d.vector,
                                         "sigma": d.sigma} for d in rep.lost]})
    else:
        print(f"{robot.name}: geometric Jacobian ({args.frame} frame), rows vx vy vz wx wy wz "
              f"(m/s and rad/s per unit joint rate)")
        print(_fmt(J))
        print(f"task rows: {' '.join(rep.rows)}")
        print("singular values: " + _vec(rep.sigma))
        print(f"manipulability (Yoshikawa): {rep.manipulability:.6g}")
        print(f"condition number: {rep.condition:.6g}")
        print(str(rep))
    return 1 if (args.strict and rep.singular) else 0


def _dynamics(args: argparse.Namespace) -> int:
    robot = get_robot(args.robot)
    q = joints_in(robot, args.q, args)
    qd = _rates_in(robot, args.qd, args, "--qd")
    qdd = _rates_in(robot, args.qdd, args, "--qdd")
    kw: dict[str, Any] = {}
    if args.payload:
        kw["payload"] = float(numbers([args.payload], "--payload")[0])
    tau = robot.inverse_dynamics(q, qd, qdd, **kw)
    M = robot.mass_matrix(q, **kw)
    g = robot.gravity_torque(q, **kw)
    C = robot.coriolis(q, qd, **kw)
    if args.json:
        print_json({"robot": robot.name, "q": joints_out(robot, q, args),
                    "qd": joints_out(robot, qd, args), "qdd": joints_out(robot, qdd, args),
                    "tau": tau, "M": M, "gravity_torque": g, "C": C,
                    "units": "SI: N m (revolute), N (prismatic); M in kg m^2 / kg"})
        return 0
    print(f"{robot.name}: inverse dynamics (Newton-Euler, motor inertia and friction "
          f"included){' with a ' + args.payload + ' kg payload' if args.payload else ''}")
    print("tau = " + _vec(tau) + "   (N m / N)")
    print("gravity torque = " + _vec(g) + "   (N m / N)")
    print("M(q) =")
    print(_fmt(M))
    print("C(q, qd) =")
    print(_fmt(C))
    return 0


#: runs of at least this many steps report their progress on standard error
LONG_RUN_STEPS = 100_000


class _Progress:
    """``simulate: t = 12.5 s of 100 s (12 %)`` on standard error, at most twice a second
    (and at the start and the end)."""

    def __init__(self, every: float = 0.5) -> None:
        import time

        self.clock = time.monotonic
        self.every = every
        self.last = -math.inf
        self.shown = False

    def __call__(self, t: float, t_end: float) -> None:
        now = self.clock()
        if now - self.last >= self.every:
            self.last = now
            self.shown = True
            print(f"simulate: t = {t:.6g} s of {t_end:g} s ({100 * t / t_end:.0f} %)",
                  file=sys.stderr, flush=True)

    def done(self) -> None:
        if self.shown:
            print("simulate: done", file=sys.stderr, flush=True)


def _simulate(args: argparse.Namespace) -> int:
    import armkit
    from armkit.dynamics.control import PDGravity
    from armkit.errors import ParameterError

    robot = get_robot(args.robot)
    output_file(args.plot)
    q0 = joints_in(robot, args.q0, args, "--q0") if args.q0 else np.array(robot.poses["ready"])
    qd0 = _rates_in(robot, args.qd0, args, "--qd0")
    torque: Any = None
    if args.hold and args.target:
        raise ParameterError("simulate: give --hold or --target, not both")
    if args.hold:
        torque = robot.gravity_torque(q0)
    elif args.target:
        target = joints_in(robot, args.target, args, "--target")
        torque = PDGravity(robot, target, kp=args.kp, kd=args.kd)
    steps = args.t_end / args.dt if args.dt > 0 else 0.0
    progress = _Progress() if steps >= LONG_RUN_STEPS else None
    run = armkit.simulate(robot, q0, qd0, t_end=args.t_end, dt=args.dt, torque=torque,
                          method=args.method, friction=not args.no_friction,
                          stiction=not args.no_stiction, record_every=args.record_every,
                          progress=progress)
    if progress is not None:
        progress.done()
    if args.plot:
        from armkit.plot.dynamics import simulation

        simulation(run, title=f"{robot.name}: {args.method}, dt = {args.dt:g} s",
                   deg=bool(args.deg), path=args.plot)
    if args.json:
        print_json({"robot": robot.name, "ok": run.ok, "status": run.status.name,
                    "message": run.message, "t_end": float(run.t[-1]),
                    "samples": int(run.t.shape[0]),
                    "q_final": joints_out(robot, run.q[-1], args),
                    "qd_final": joints_out(robot, run.qd[-1], args),
                    "plot": args.plot})
    else:
        print(f"{robot.name}: simulated {run.t[-1]:.6g} s ({run.t.shape[0]} samples, "
              f"{args.method}): {run.status.value}{': ' + run.message if run.message else ''}")
        print("q(t_end) = " + " ".join(f"{x:.6g}" for x in joints_out(robot, run.q[-1], args)))
        print("qd(t_end) = " + " ".join(f"{x:.6g}" for x in
                                         joints_out(robot, run.qd[-1], args)))
        if args.plot:
            print(f"plot written to {args.plot}")
    return 0 if run.ok else 1


#: the sub-commands this module registers (read from the source by armkit.cli, which
#: then imports only the module of the command asked for)
COMMANDS = ("jacobian", "dynamics", "simulate")


def register(sub: Any) -> None:
    """Add the ``jacobian``, ``dynamics`` and ``simulate`` sub-commands."""
    p = robot_command(sub, "jacobian", help="geometric Jacobian and singularity report",
                      description="The geometric Jacobian of ROBOT at joint values q, its "
                      "singular values, manipulability, condition number and the directions "
                      "lost at a singularity.")
    p.add_argument("q", nargs="+", help="joint values")
    p.add_argument("--frame", choices=("base", "tool"), default="base",
                   help="express J in the base frame (default) or the tool frame")
    p.add_argument("--task", default="all",
                   help='rows that matter, e.g. "vx vy" for a planar arm (default all)')
    p.add_argument("--strict", action="store_true", help="exit 1 at a singularity")
    add_unit_flags(p)
    p.set_defaults(func=_jacobian)

    p = robot_command(sub, "dynamics", help="inverse dynamics, mass matrix, gravity torque",
                      description="Joint torques by Newton-Euler at (q, qd, qdd), with the "
                      "mass matrix, gravity torque and Coriolis matrix.")
    p.add_argument("q", nargs="+", help="joint values")
    p.add_argument("--qd", nargs="+", default=None, help="joint velocities (default 0)")
    p.add_argument("--qdd", nargs="+", default=None, help="joint accelerations (default 0)")
    p.add_argument("--payload", default=None, help="payload mass at the tool origin, kg")
    add_unit_flags(p)
    p.set_defaults(func=_dynamics)

    p = robot_command(sub, "simulate", help="simulate the arm's motion under torques",
                      description="Integrate the dynamics from (q0, qd0): free motion, "
                      "holding still with gravity compensation (--hold), or a PD + gravity "
                      "move to --target. Exit 1 if the run diverges.")
    p.add_argument("--q0", nargs="+", default=None, help="initial joints (default ready)")
    p.add_argument("--qd0", nargs="+", default=None, help="initial joint rates (default 0)")
    p.add_argument("--t-end", type=float, default=1.0, help="duration, s (default 1)")
    p.add_argument("--dt", type=float, default=1e-3, help="sample/RK4 step, s (default 1e-3)")
    p.add_argument("--method", choices=("rk4", "adaptive"), default="rk4",
                   help="fixed-step RK4 at --dt (default) or adaptive solve_ivp sampled at "
                   "--dt")
    p.add_argument("--hold", action="store_true", help="apply the gravity torque of q0")
    p.add_argument("--target", nargs="+", default=None, help="PD + gravity set point")
    p.add_argument("--kp", type=float, default=100.0, help="PD proportional gain")
    p.add_argument("--kd", type=float, default=20.0, help="PD derivative gain")
    p.add_argument("--no-friction", action="store_true", help="drop viscous/Coulomb friction")
    p.add_argument("--no-stiction", action="store_true",
                   help="plain Coulomb friction (no sticking at rest; it chatters there)")
    p.add_argument("--record-every", type=int, default=1, metavar="K",
                   help="keep every K-th step (and the last); at most 1,000,000 samples "
                   "are recorded")
    p.add_argument("--plot", default=None, metavar="OUT.png", help="save a plot of the run")
    add_unit_flags(p)
    p.set_defaults(func=_simulate)

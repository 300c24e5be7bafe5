"""Simulated controller benchmark: programs against their cells, faster than real time.

    .venv-bench/bin/python bench/bench_controller.py [--quick]

Issue 7 asks the palletising program, its trajectory sampled at 100 Hz, to simulate at least
200x faster than real time. Rows:

* the three example programs run by ``armkit.val.run`` against their example cells
  (parse, check, interpret, plan, check every motion, sample at 100 Hz);
* the palletising motions driven through the controller API directly (no interpreter);
* one synchronised 6-joint rest-to-rest move of the PUMA 560: armkit's controller (plan with
  ``trapezoid``, check limits and floor, sample at 100 Hz) against ruckig (plan with
  ``Ruckig.calculate``, infinite jerk so the profiles are trapezoids, then sample at 100 Hz
  with ``Trajectory.at_time``); and planning alone (``trapezoid`` against ``calculate``).

``x real time`` is simulated time over wall time (best of several rounds); ``cpu x`` the same
over process CPU time, which is what the machine can do when other jobs share its cores.
``x armkit`` is the peer's time over armkit's (> 1: armkit is faster).
"""
from __future__ import annotations

import sys
import time
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from peers import bench_args, load_peers, print_table, ratio, timeit_us

ROOT = Path(__file__).resolve().parent.parent
PROGRAMS = ("palletise", "pick_and_place", "chute_to_box")


def best(fn: Callable[[], Any], rounds: int) -> tuple[float, float, Any]:
    """(best wall s, best CPU s, last result) of ``fn()`` over ``rounds`` runs."""
    fn()                                            # warm up (imports, compiled kernels)
    wall = cpu = float("inf")
    out = None
    for _ in range(rounds):
        w0, c0 = time.perf_counter(), time.process_time()
        out = fn()
        wall = min(wall, time.perf_counter() - w0)
        cpu = min(cpu, time.process_time() - c0)
    return wall, cpu, out


def palletise_by_api(robot: Any, cell: Any) -> Any:
    """The palletising motions of examples/val/palletise.val, through the controller API."""
    from armkit.controller import Controller
    from armkit.spatial import transl

    ctl = Controller(robot, cell)
    L = ctl.locations
    up = transl([0, 0, -0.05])
    ctl.signal(7, False)
    ctl.open_gripper(True)
    for row in range(4):
        for col in range(3):
            ctl.wait_input(12)
            ctl.move(L["CHUTE"] @ up)
            ctl.move_straight(L["CHUTE"])
            ctl.close_gripper(True)
            ctl.move_straight(ctl.pose @ up)
            spot = transl([0.06 * col, 0.08 * row, 0]) @ L["PALLET"]
            ctl.move(spot @ up)
            ctl.move_straight(spot)
            ctl.open_gripper(True)
            ctl.move_straight(ctl.pose @ up)
    ctl.signal(7, True)
    return ctl


def main(argv: Sequence[str] | None = None) -> None:
    args = bench_args(argv, __doc__ or "")
    rounds = 3 if args.quick else 7
    from armkit import val
    from armkit.cell import load_cell
    from armkit.controller import Controller, JointTarget
    from armkit.models import get

    puma = get("puma560")
    rows = []
    for name in PROGRAMS:
        src = (ROOT / "examples" / "val" / f"{name}.val").read_text(encoding="utf-8")
        cell = load_cell(ROOT / "examples" / "cells" / f"{name}.yaml")
        wall, cpu, res = best(lambda s=src, c=cell: val.run(s, cell=c), rounds)
        if not res.ok:
            raise SystemExit(f"{name}.val failed: {res.error}")
        rows.append((f"{name}.val (armkit.val.run)", res.time, len(res.trajectory.t),
                     wall * 1e3, res.time / wall, res.time / cpu))
    cell = load_cell(ROOT / "examples" / "cells" / "palletise.yaml")
    wall, cpu, ctl = best(lambda: palletise_by_api(puma, cell), rounds)
    rows.append(("palletise, controller API", ctl.time, len(ctl.samples), wall * 1e3,
                 ctl.time / wall, ctl.time / cpu))
    print_table(rows, ["run (100 Hz samples)", "simulated s", "samples", "wall ms",
                       "x real time", "cpu x"],
                title="controller: programs against their cells")

    q0 = puma.poses["ready"]
    q1 = np.array([0.9, 0.3, -2.6, 0.8, -0.9, 1.2])
    vmax, amax = puma.qd_max, puma.qdd_max

    def armkit_move() -> Any:
        ctl = Controller(puma, q0=q0)
        ctl.move(JointTarget(q1))
        return ctl.samples

    from armkit.trajectory import trapezoid

    t_move = timeit_us(armkit_move, repeat=rounds)
    t_plan = timeit_us(lambda: trapezoid(q0, q1, vmax=vmax, amax=amax), repeat=rounds)
    peers = load_peers(["ruckig"])
    rk = peers.get("ruckig")
    t_rk_move = t_rk_plan = None
    if rk is not None:
        otg = rk.Ruckig(6)
        inp = rk.InputParameter(6)
        inp.current_position = q0.tolist()
        inp.target_position = q1.tolist()
        inp.max_velocity = vmax.tolist()
        inp.max_acceleration = amax.tolist()
        inp.max_jerk = [float("inf")] * 6
        traj = rk.Trajectory(6)

        def rk_plan() -> Any:
            otg.calculate(inp, traj)
            return traj

        def rk_move() -> Any:
            otg.calculate(inp, traj)
            ts = np.arange(0.0, traj.duration + 1e-12, 0.01)
            return np.array([traj.at_time(t)[0] for t in ts])

        t_rk_plan = timeit_us(rk_plan, repeat=rounds)
        t_rk_move = timeit_us(rk_move, repeat=rounds)
    print_table([
        ("plan + check + sample at 100 Hz", t_move, t_rk_move, ratio(t_rk_move, t_move)),
        ("plan only", t_plan, t_rk_plan, ratio(t_rk_plan, t_plan)),
    ], ["one 6-joint synchronised PTP move (PUMA 560)", "armkit us", "ruckig us", "x armkit"],
        title="controller: one joint move")


if __name__ == "__main__":
    main()

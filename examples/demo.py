"""armkit's main demo (``make demo``): a tour from DH tables to a VAL program.

Each section uses only the public API. Images go to ``out/demo/``.
"""
from __future__ import annotations

import os
import sys
from pathlib import Path

import numpy as np

import armkit
from armkit import models

OUT = Path(os.environ.get("ARMKIT_DEMO_OUT", "out/demo"))


def section(title: str) -> None:
    print()
    print(title)
    print("-" * len(title))


def zoo() -> None:
    section("1. The model zoo (armkit robots)")
    for name, n, types, desc in models.describe():
        print(f"  {name:<14} {n} {types:<8} {desc}")


def forward() -> None:
    section("2. Forward kinematics of the PUMA 560 at its ready pose (armkit fk)")
    puma = models.get("puma560")
    q = puma.pose("ready")
    T = puma.fk(q)
    np.set_printoptions(precision=4, suppress=True)
    print(f"  q (deg) = {np.degrees(q).round(1).tolist()}")
    print("  T_base_tool =")
    for row in T:
        print("    " + "  ".join(f"{v:9.5f}" for v in row))
    section("3. Table 11.4's cylindrical robot, symbolically (armkit fk --symbolic)")
    try:
        print("\n".join("  " + ln for ln in str(models.get("cylindrical3").fk_symbolic())
                        .splitlines()))
    except ImportError:
        print("  (sympy is not installed: pip install 'armkit[symbolic]')")


def inverse() -> None:
    section("4. Every closed-form IK branch of the PUMA 560 (armkit ik puma560 ... --all)")
    puma = models.get("puma560")
    q_true = np.radians([10, 40, -150, 20, 30, 40])
    T = puma.fk(q_true)
    order = ["LEFTY", "RIGHTY", "ABOVE", "BELOW", "FLIP", "NOFLIP"]  # shoulder, elbow, wrist
    for sol in puma.ik_all(T):
        label = " ".join(sorted(sol.config, key=order.index))
        mark = "ok " if sol.ok else "-- "
        print(f"  {mark}{label:<22} q (deg) = {np.degrees(sol.q).round(2).tolist()}"
              f"  {sol.status.name}")
    print("  (-- : a branch outside the joint limits, returned but not ok)")


def trajectories() -> None:
    from armkit import trajectory

    section("5. Example 5.1: a cubic from 30 to 75 deg in 5 s (armkit traj cubic)")
    cub = trajectory.cubic(30.0, 75.0, 5.0)
    print(f"  coefficients c0..c3 = {cub.coefficients.round(4).tolist()}")
    q, _, _ = cub(np.array([1.0, 2.0, 3.0, 4.0]))
    print(f"  theta(1..4) = {q.round(2).tolist()}   (notes: 34.68, 45.84, 59.16, 70.32)")
    lin = trajectory.lspb(30.0, 70.0, 5.0, velocity=10.0)
    print(f"  Example 5.4: LSPB blend time t_b = {lin.blend_time:g} s (notes: 1 s)")


def performance() -> None:
    from armkit import metrics

    section("6. Resolution (Lecture 6)")
    print(f"  a 12-bit prismatic joint over 1 m: R_t = {metrics.control_resolution(1.0, 12) * 1e3:.4f} mm")
    cyl = metrics.cylindrical_resolution(0.001, 0.0015, 0.001, 0.8)
    print(f"  cylindrical robot, dr = dz = 1 mm, dphi = 1.5 mrad at R = 0.8 m: "
          f"dT = {cyl.total * 1e3:.3f} mm")


def dynamics() -> None:
    section("7. Dynamics of the PUMA 560 (armkit dynamics)")
    puma = models.get("puma560")
    q = np.radians([0, 45, -90, 0, 30, 0])
    print(f"  gravity torque at q = (0, 45, -90, 0, 30, 0) deg: "
          f"{puma.gravity_torque(q).round(3).tolist()} N m")
    M = puma.mass_matrix(q)
    print(f"  mass matrix diagonal: {np.diag(M).round(3).tolist()} kg m^2")


def val_program() -> None:
    from armkit import val
    from armkit.cli.run import plot_run

    section("8. The notes' pick-and-place program in VAL on the simulated PUMA 560")
    here = Path(__file__).parent
    src = (here / "val" / "pick_and_place.val").read_text()
    result = val.run(src, cell=str(here / "cells" / "pick_and_place.yaml"))
    for ev in result.log[:12]:
        print(f"  t={ev.time:6.2f} s  line {ev.line:>2}  {ev.instruction:<14} {ev.message}")
    print(f"  ... finished ok={result.ok} after {result.time:.2f} s of simulated time")
    for name, part in result.parts.items():
        print(f"  part {name!r} ended at {part.location or part.pose[:3, 3].round(3).tolist()}")
    OUT.mkdir(parents=True, exist_ok=True)
    plot_run(result, models.get("puma560"), str(OUT / "pick_and_place.png"))
    print(f"  wrote {OUT / 'pick_and_place.png'}")


def main() -> int:
    print(f"armkit {armkit.__version__}")
    zoo()
    forward()
    inverse()
    trajectories()
    performance()
    dynamics()
    val_program()
    return 0


if __name__ == "__main__":
    sys.exit(main())

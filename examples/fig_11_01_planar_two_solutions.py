"""Fig. 11.1 of the notes: the two-link planar arm reaches a point inside its workspace
in two ways, elbow up and elbow down (``robot.ik_all``); exactly one at full stretch; none
out of reach.

Run:  python examples/fig_11_01_planar_two_solutions.py [--out out/figures]
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

NAMES = {"ABOVE": "elbow up (ABOVE)", "BELOW": "elbow down (BELOW)"}


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default="out/figures", help="directory for the PNGs")
    args = ap.parse_args(argv)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)

    import matplotlib

    matplotlib.use("Agg")
    from armkit.metrics import workspace
    from armkit.models import get
    from armkit.plot import figure
    from armkit.plot.robot import draw_planar, overlay_workspace
    from armkit.spatial import transl

    arm = get("planar2")
    target = np.array([1.2, 0.9, 0.0])
    sols = arm.ik_all(transl(target))
    fig = figure(figsize=(12.0, 5.6))
    ax1, ax2 = fig.add_subplot(1, 2, 1), fig.add_subplot(1, 2, 2)
    for sol, color in zip(sols, ("tab:blue", "tab:green")):
        label = NAMES.get(next(iter(sol.config)), " ".join(sol.config))
        deg = np.degrees(sol.q)
        draw_planar(arm, sol.q, ax=ax1, color=color, angles=True,
                    label=f"{label}: theta1 = {deg[0]:.1f}, theta2 = {deg[1]:.1f} deg")
        print(f"{label}: q = {np.round(deg, 3).tolist()} deg, residual "
              f"{sol.residual[0]:.1e} m, {sol.status.name}")
    ax1.plot(*target[:2], "*", color="tab:red", ms=14, zorder=5, label="target A (1.2, 0.9) m")
    ax1.set_title("Fig. 11.1: two solutions of the inverse kinematics", fontsize=10)
    ax1.legend(loc="lower left", fontsize=8)
    ax1.set_xlim(-0.6, 2.1)
    ax1.set_ylim(-0.6, 2.1)

    ws = workspace(arm, samples=60_000, seed=0)
    draw_planar(arm, [0.35, 0.0], ax=ax2, color="0.35", lw=3.0)
    overlay_workspace(ax2, ws, max_points=20_000, color="tab:blue", alpha=0.15, size=1.0,
                      label="reachable (sampled)")
    cases = [((1.2, 0.9), "tab:red"), ((2.0 * np.cos(0.35), 2.0 * np.sin(0.35)), "tab:orange"),
             ((-1.4, 1.7), "k")]
    for (x, y), color in cases:
        n = len(arm.ik_all(transl([x, y, 0.0])))
        print(f"target ({x:.3f}, {y:.3f}) m: {n} solution{'s' if n != 1 else ''}")
        ax2.plot(x, y, "*", color=color, ms=13, zorder=5,
                 label=f"({x:.2f}, {y:.2f}) m: {n} solution{'s' if n != 1 else ''}")
    ax2.set_title("Fig. 11.1: two solutions inside, one at full stretch, none outside",
                  fontsize=10)
    ax2.legend(loc="lower left", fontsize=8)
    fig.suptitle("Two-link planar arm, a1 = a2 = 1 m (armkit.models 'planar2'), "
                 "robot.ik_all(T)", fontsize=10)
    fig.tight_layout()
    path = out / "fig_11_01_planar_two_solutions.png"
    fig.savefig(path, dpi=110)
    print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

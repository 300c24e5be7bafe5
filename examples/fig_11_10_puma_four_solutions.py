"""Fig. 11.10 of the notes: four solutions of the inverse position kinematics of the PUMA:
left arm / right arm (LEFTY / RIGHTY) x elbow up / elbow down (ABOVE / BELOW), all reaching
the same tool pose (``robot.ik_all`` returns 8 branches: each of these with the wrist
flipped or not; the one within the joint limits is drawn, NOFLIP first).

Run:  python examples/fig_11_10_puma_four_solutions.py [--out out/figures]
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

#: a tool pose in front of the robot with all four arm solutions within the joint limits
Q_TARGET_DEG = [-6.7, -1.9, -26.7, -78.2, -21.8, 8.9]
ORDER = [("LEFTY", "ABOVE"), ("LEFTY", "BELOW"), ("RIGHTY", "ABOVE"), ("RIGHTY", "BELOW")]
WORDS = {"LEFTY": "left arm", "RIGHTY": "right arm", "ABOVE": "elbow up",
         "BELOW": "elbow down"}


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default="out/figures", help="directory for the PNGs")
    args = ap.parse_args(argv)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)

    import matplotlib

    matplotlib.use("Agg")
    from matplotlib.ticker import MaxNLocator

    from armkit.models import get
    from armkit.plot import figure
    from armkit.plot.robot import draw_robot

    puma = get("puma560")
    T = puma.fk(np.radians(Q_TARGET_DEG))
    branches = puma.ik_all(T)
    print(f"{len(branches)} branches, {sum(b.ok for b in branches)} within the limits")
    fig = figure(figsize=(16.0, 4.9))
    colours = ("tab:blue", "tab:green", "tab:purple", "tab:orange")
    for k, ((arm, elbow), colour) in enumerate(zip(ORDER, colours)):
        cands = [b for b in branches if arm in b.config and elbow in b.config and b.ok]
        if not cands:
            raise SystemExit(f"no {arm} {elbow} solution within the limits")
        sol = min(cands, key=lambda b: "FLIP" in b.config)      # NOFLIP first
        ax = fig.add_subplot(1, 4, k + 1, projection="3d")
        d = draw_robot(puma, sol.q, ax=ax, color=colour, gripper="open")
        ax.plot(*T[:3, 3], "*", color="tab:red", ms=12)
        ax.view_init(elev=22, azim=-50)
        ax.set_xlim(-0.45, 0.95)
        ax.set_ylim(-0.7, 0.7)
        ax.set_zlim(0.0, 1.4)
        for axis in (ax.xaxis, ax.yaxis, ax.zaxis):
            axis.set_major_locator(MaxNLocator(4))
        q = np.degrees(sol.q)
        labels = [c for c in ("LEFTY", "RIGHTY", "ABOVE", "BELOW", "FLIP", "NOFLIP")
                  if c in sol.config]
        ax.set_title(f"{WORDS[arm]}, {WORDS[elbow]} ({' '.join(labels)})\nq = "
                     + ", ".join(f"{v:.0f}" for v in q) + " deg", fontsize=9)
        err = np.linalg.norm(d.tool_pose() - T)
        print(f"{arm} {elbow}: q = {np.round(q, 2).tolist()} deg ({sol.status.name}), "
              f"|fk(q) - T| = {err:.1e}")
    fig.suptitle("Fig. 11.10: four solutions of the inverse position kinematics of the "
                 "PUMA 560, one tool pose (red star at "
                 f"{', '.join(f'{v:.3f}' for v in T[:3, 3])} m)", fontsize=11)
    fig.subplots_adjust(left=0.01, right=0.99, top=0.83, bottom=0.04, wspace=0.05)
    path = out / "fig_11_10_puma_four_solutions.png"
    fig.savefig(path, dpi=100)
    print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

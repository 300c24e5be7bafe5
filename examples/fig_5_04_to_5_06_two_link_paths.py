"""Figs. 5.4 to 5.6 of the notes: moving a 2-DOF arm from A (alpha = 20, beta = 30 deg) to
B (alpha = 40, beta = 80 deg) with both joints able to move at 10 deg/s.

* Fig. 5.4, joint space, non-normalised: each joint at its full rate, alpha finishes after
  2 s, beta after 5 s; the tool path is irregular.
* Fig. 5.5, joint space, normalised: both joints start and stop together, alpha at 4 deg/s
  and beta at 10 deg/s.
* Fig. 5.6, Cartesian space: a straight line from A to B, the joints found by IK at each
  sample (here in five equal segments as in the notes, and densely).

Run:  python examples/fig_5_04_to_5_06_two_link_paths.py [--out out/figures]
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default="out/figures", help="directory for the PNGs")
    args = ap.parse_args(argv)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)

    import matplotlib

    matplotlib.use("Agg")
    from armkit.models import get
    from armkit.plot.trajectory import arm_paths
    from armkit.trajectory import trapezoid

    arm = get("planar2")
    A, B = [20.0, 30.0], [40.0, 80.0]
    free = trapezoid(np.radians(A), np.radians(B), vmax=np.radians(10.0), sync="none")
    together = trapezoid(np.radians(A), np.radians(B), vmax=np.radians(10.0))
    rates = np.degrees(together(together.duration / 2)[1])
    print(f"non-normalised: the joints finish at {free.duration:.1f} s (beta); normalised: "
          f"alpha at {rates[0]:.1f} deg/s, beta at {rates[1]:.1f} deg/s, "
          f"{together.duration:.1f} s")
    fig = arm_paths(arm, A, B, vmax=10.0, steps=5, deg=True)
    titles = ["Fig. 5.4: joint space, non-normalized", "Fig. 5.5: joint space, normalized",
              "Fig. 5.6: Cartesian space (straight line)"]
    for ax, title in zip(fig.axes, titles):
        ax.set_title(title, fontsize=10)
        ax.set_xlabel("x (m)")
        ax.set_ylabel("y (m)")
        ax.annotate("A", arm.fk(np.radians(A))[:2, 3], xytext=(6, -12),
                    textcoords="offset points", weight="bold")
        ax.annotate("B", arm.fk(np.radians(B))[:2, 3], xytext=(6, 4),
                    textcoords="offset points", weight="bold")
    fig.suptitle("Two-link arm (a1 = a2 = 1 m) from A (20, 30 deg) to B (40, 80 deg) at "
                 "10 deg/s; arm drawn at 6 equal instants", fontsize=10)
    fig.tight_layout()
    path = out / "fig_5_04_to_5_06_two_link_paths.png"
    fig.savefig(path, dpi=110)
    print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

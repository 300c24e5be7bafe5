"""The model zoo drawn: every robot of ``armkit.models`` as a stick figure with its DH frames
at a typical pose (the notes' basic configurations first: planar, Cartesian, cylindrical,
spherical, SCARA, elbow; then the PUMA 560, the Stanford arm and the Panda).

Run:  python examples/fig_zoo_gallery.py [--out out/figures]
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

#: the pose drawn for each robot: a named pose, or joint values (rad, m); default "ready"
POSE = {"puma560": "nominal", "stanford": [0.5, 1.1, 0.6, 0.0, 0.7, 0.0],
        "planar2": [0.5, 1.2]}


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default="out/figures", help="directory for the PNGs")
    args = ap.parse_args(argv)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)

    import matplotlib

    matplotlib.use("Agg")
    from matplotlib.ticker import MaxNLocator

    from armkit import models
    from armkit.plot import figure
    from armkit.plot.robot import draw_robot

    names = models.names()
    cols = 5
    rows = -(-len(names) // cols)
    fig = figure(figsize=(3.4 * cols, 3.6 * rows))
    for k, name in enumerate(names):
        r = models.get(name)
        pose = POSE.get(name, "ready")
        q = r.pose(pose) if isinstance(pose, str) else np.asarray(pose, dtype=float)
        ax = fig.add_subplot(rows, cols, k + 1, projection="3d")
        draw_robot(r, q, ax=ax, frames=True, gripper="open")
        ax.view_init(elev=22, azim=-55)
        for axis in (ax.xaxis, ax.yaxis, ax.zaxis):
            axis.set_major_locator(MaxNLocator(3))
            axis.label.set_visible(False)
        ax.tick_params(labelsize=6)
        ax.set_title(f"{name} ({r.joint_types})", fontsize=9)
        shown = [f"{np.degrees(v):.0f}" if j == "R" else f"{v:.2f} m"
                 for v, j in zip(q, r.joint_types)]
        print(f"{name:<14} {r.joint_types:<8} q = {', '.join(shown)}")
    fig.suptitle("The armkit model zoo with the DH frames (x red, y green, z blue), axes in m",
                 fontsize=11)
    fig.subplots_adjust(left=0.01, right=0.99, top=0.92, bottom=0.02, wspace=0.05,
                        hspace=0.15)
    path = out / "fig_zoo_gallery.png"
    fig.savefig(path, dpi=90)
    print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

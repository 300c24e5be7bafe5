"""Fig. 6.5 of the notes: control resolution and accuracy. The addressable points of two
joints of the Cartesian robot (2-bit encoders over 1 m strokes: a 0.25 m grid) form a grid
of nodes the tool can visit; a desired point half-way between two nodes is reached at best
to half the grid size, the accuracy bound (control resolution / 2).

Run:  python examples/fig_6_05_resolution_grid.py [--out out/figures]
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default="out/figures", help="directory for the PNGs")
    ap.add_argument("--bits", type=int, default=2, help="encoder bits of the two joints")
    args = ap.parse_args(argv)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)

    import matplotlib

    matplotlib.use("Agg")
    from armkit.metrics import accuracy_bound, addressable_grid, control_resolution
    from armkit.models import get
    from armkit.plot.metrics import plot_addressable_grid

    arm = get("cartesian3")
    g = addressable_grid(arm, args.bits, joints=(1, 2))
    nj = int(g.counts[:, 1].max()) + 1
    node = lambda i, j: g.points[i * nj + j]
    target = node(1, 1) + 0.5 * (node(2, 1) - node(1, 1))  # half-way between two nodes
    stroke = float(np.ptp(arm.qlim[0]))
    rt = control_resolution(stroke, args.bits)
    best = accuracy_bound(rt)
    print(f"control resolution R_t = S / 2^k = {stroke:g} / 2^{args.bits} = {rt:g} m; "
          f"best accuracy R_t / 2 = {best:g} m")
    fig = plot_addressable_grid(g, target=target)
    ax = fig.axes[0]
    ax.set_title(f"Fig. 6.5: control resolution and accuracy ({arm.name}, joints 1 and 2, "
                 f"{args.bits}-bit)", fontsize=10)
    ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.02, 1.0))
    ax.set_xlabel(ax.get_xlabel() + f"\n\ngrid size R_t = S / 2^k = {rt:g} m;  best accuracy "
                  f"= R_t / 2 = {best:g} m")
    ax.margins(0.08)
    path = out / "fig_6_05_resolution_grid.png"
    fig.savefig(path, dpi=110, bbox_inches="tight")
    print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

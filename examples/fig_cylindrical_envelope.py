"""Fig. 6.4 of the notes: the work envelope of the cylindrical robot (Table 11.4's arm:
theta1 in [-180, 180] deg, d2 in [0, 1] m vertical, d3 in [0.2, 0.8] m radial, d1 = 0.5 m)
and its elemental sweep.

* fig_6_04a_cylindrical_envelope.png: sampled envelope, top and side views, with the
  closed-form cylinder shell dashed and the horizontal/vertical reach and stroke marked;
* fig_6_04b_cylindrical_sweep.png: the addressable points of theta1 and d3 (a few bits):
  the grid elements are sectors, larger at the outer reach (R dphi) than at the inner (r dphi);
* fig_6_04c_cylindrical_robot.png: the robot drawn in 3D with its frames inside the
  sampled envelope and the closed-form shell (dashed wireframe).

Run:  python examples/fig_cylindrical_envelope.py [--out out/figures]
"""
from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

import numpy as np


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default="out/figures", help="directory for the PNGs")
    ap.add_argument("--samples", type=int, default=200_000, help="envelope samples")
    args = ap.parse_args(argv)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)

    import matplotlib

    matplotlib.use("Agg")
    from armkit.metrics import (
        addressable_grid,
        analytic_envelope,
        angular_resolution,
        compare_envelope,
        control_resolution,
        cylindrical_resolution,
        workspace,
    )
    from armkit.models import get
    from armkit.plot.metrics import plot_addressable_grid, plot_envelope
    from armkit.plot.robot import draw_robot, overlay_envelope, overlay_workspace

    arm = get("cylindrical3")
    ws = workspace(arm, samples=args.samples, seed=0)
    env = analytic_envelope(arm)
    cmp = compare_envelope(arm, samples=args.samples, seed=0)
    print(f"sampled volume {ws.volume_estimate:.4f} m^3, closed form {env.volume:.4f} m^3 "
          f"({env.kind}); reach {ws.reach_horizontal:.3f} m horizontal, "
          f"{ws.reach_vertical:.3f} m vertical; outside the shell: {cmp.outside:g}")
    written = []
    fig = plot_envelope(ws, analytic=env)
    fig.suptitle(f"Fig. 6.4(a): work envelope of the cylindrical robot ({ws.samples} samples;"
                 f" dashed: closed-form cylinder shell, {env.volume:.3f} m$^3$)", fontsize=10)
    written.append(("fig_6_04a_cylindrical_envelope.png", fig))

    bits = 4
    g = addressable_grid(arm, bits, joints=(1, 3), q=[0.0, 0.5, 0.5])
    fig = plot_addressable_grid(g)
    dphi = angular_resolution(bits, range=float(np.ptp(arm.qlim[0])))
    dr = control_resolution(float(np.ptp(arm.qlim[2])), bits)
    dz = control_resolution(float(np.ptp(arm.qlim[1])), bits)
    r_in, R = float(arm.qlim[2, 0]), float(arm.qlim[2, 1])
    inner, outer = (cylindrical_resolution(dr, dphi, dz, x) for x in (r_in, R))
    ax = fig.axes[0]
    ax.set_title(f"Fig. 6.4(b): elemental sweep, theta1 and d3 with {bits}-bit encoders",
                 fontsize=10)
    ax.set_xlabel(ax.get_xlabel() + f"\n\ndr = {dr * 1e3:.1f} mm, dphi = "
                  f"{math.degrees(dphi):.1f} deg: r dphi = {inner.angular * 1e3:.0f} mm at "
                  f"r = {r_in} m, R dphi = {outer.angular * 1e3:.0f} mm at R = {R} m;\n"
                  f"dT = [dr^2 + (R dphi)^2 + dz^2]^1/2 = {outer.total * 1e3:.0f} mm "
                  f"(dz = {dz * 1e3:.1f} mm)")
    print(f"dr {dr * 1e3:.2f} mm, r dphi {inner.angular * 1e3:.1f} mm, R dphi "
          f"{outer.angular * 1e3:.1f} mm, dT {outer.total * 1e3:.1f} mm")
    written.append(("fig_6_04b_cylindrical_sweep.png", fig))

    d = draw_robot(arm, [math.radians(-60.0), 0.6, 0.6], frames=True, labels=True,
                   gripper="open")
    overlay_workspace(d.ax, ws, max_points=6000, color="tab:blue", alpha=0.08, size=1.0)
    overlay_envelope(d.ax, env, base=arm.base)
    d.ax.view_init(elev=20, azim=-55)
    d.ax.set_title("Fig. 6.4: the cylindrical robot (Table 11.4) at theta1 = -60 deg, "
                   "d2 = 0.6 m, d3 = 0.6 m,\nits DH frames, inside its sampled and closed-form envelope",
                   fontsize=10)
    written.append(("fig_6_04c_cylindrical_robot.png", d.fig))

    for name, fig in written:
        fig.savefig(out / name, dpi=110, bbox_inches="tight")
        print(f"wrote {out / name}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

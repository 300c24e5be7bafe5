"""Figs. 5.7 to 5.11 of the notes: joint position, velocity and acceleration of Examples
5.1 to 5.4, and the scheme of a linear segment with parabolic blends.

* Fig. 5.7, Example 5.1: a cubic from 30 to 75 deg in 5 s (theta(1..4) = 34.68, 45.84,
  59.16, 70.32 deg; acceleration 10.8 deg/s^2 at the start, -10.8 at the end).
* Fig. 5.8, Example 5.2: it continues to 105 deg in another 3 s (c2 = 10, c3 = -2.222).
* Fig. 5.9, Example 5.3: a quintic, 5 deg/s^2 at the start and -5 at the end; peak 8.7.
* Fig. 5.10: the LSPB scheme (parabolic blends up to t_b and after t_f - t_b).
* Fig. 5.11, Example 5.4: LSPB from 30 to 70 deg in 5 s cruising at 10 deg/s (t_b = 1 s).

Run:  python examples/fig_5_07_to_5_11_profiles.py [--out out/figures]
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

UNITS = ("position (deg)", "velocity (deg/s)", "acceleration (deg/s$^2$)")


def _units(fig) -> None:
    for ax, label in zip(fig.axes, UNITS):
        ax.set_ylabel(label)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default="out/figures", help="directory for the PNGs")
    args = ap.parse_args(argv)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)

    import matplotlib

    matplotlib.use("Agg")
    from armkit.plot import figure
    from armkit.plot.trajectory import joint_profiles
    from armkit.trajectory import concatenate, cubic, lspb, quintic

    written = []

    # Fig. 5.7 (Example 5.1)
    c = cubic(30.0, 75.0, 5.0)
    fig = joint_profiles(c, labels=["joint 1"],
                         title="Fig. 5.7 (Example 5.1): cubic, 30 -> 75 deg in 5 s")
    _units(fig)
    ts = np.array([1.0, 2.0, 3.0, 4.0])
    th = c(ts)[0]
    fig.axes[0].plot(ts, th, "o", color="tab:red", ms=4)
    for t, v in zip(ts, th):
        fig.axes[0].annotate(f"{v:.2f}", (t, v), xytext=(5, -12), textcoords="offset points",
                             fontsize=8)
    a0, af = c(np.array([0.0, 5.0]))[2]
    fig.axes[2].annotate(f"{a0:.1f}", (0, a0), xytext=(8, -4), textcoords="offset points",
                         fontsize=8)
    fig.axes[2].annotate(f"{af:.1f}", (5, af), xytext=(-28, 2), textcoords="offset points",
                         fontsize=8)
    print("Example 5.1: coefficients", np.round(c.coefficients, 4).tolist(),
          "theta(1..4) =", np.round(th, 2).tolist())
    written.append(("fig_5_07_example_5_1.png", fig))

    # Fig. 5.8 (Example 5.2)
    two = concatenate([c, cubic(75.0, 105.0, 3.0)])
    fig = joint_profiles(two, labels=["joint 1"],
                         title="Fig. 5.8 (Example 5.2): 30 -> 75 deg in 5 s, then -> 105 deg "
                               "in 3 s")
    _units(fig)
    fig.axes[0].plot([0, 5, 8], [30, 75, 105], "o", color="tab:red", ms=4)
    print("Example 5.2: second segment", np.round(cubic(75.0, 105.0, 3.0).coefficients, 3)
          .tolist())
    written.append(("fig_5_08_example_5_2.png", fig))

    # Fig. 5.9 (Example 5.3)
    q5 = quintic(30.0, 75.0, 5.0, a0=5.0, af=-5.0)
    fig = joint_profiles(q5, labels=["joint 1"],
                         title="Fig. 5.9 (Example 5.3): quintic, 5 deg/s$^2$ at start, "
                               "-5 at end")
    _units(fig)
    t = np.linspace(0, 5, 2001)
    acc = q5(t)[2]
    k = int(np.argmax(acc))
    fig.axes[2].plot(t[k], acc[k], "o", color="tab:red", ms=4)
    fig.axes[2].annotate(f"max {acc[k]:.1f} deg/s$^2$ at t = {t[k]:.2f} s", (t[k], acc[k]),
                         xytext=(10, -10), textcoords="offset points", fontsize=8)
    print("Example 5.3: coefficients", np.round(q5.coefficients, 4).tolist(),
          f"peak acceleration {acc[k]:.2f}")
    written.append(("fig_5_09_example_5_3.png", fig))

    # Fig. 5.10: the LSPB scheme
    ls = lspb(30.0, 70.0, 5.0, velocity=10.0)
    tb = float(ls.blend_time)
    fig = figure(figsize=(7.0, 4.2))
    ax = fig.add_subplot(1, 1, 1)
    t = np.linspace(0, 5, 501)
    q = ls(t)[0]
    for lo, hi, col, name in ((0, tb, "tab:orange", "parabolic blend"),
                              (tb, 5 - tb, "tab:blue", "linear segment"),
                              (5 - tb, 5, "tab:orange", None)):
        m = (t >= lo) & (t <= hi)
        ax.plot(t[m], q[m], color=col, lw=2.2, label=name)
    qa, qb = ls(np.array([tb, 5 - tb]))[0]
    ax.plot([tb, 5 - tb], [qa, qb], "ko", ms=5)
    ax.annotate("A", (tb, qa), xytext=(-14, 6), textcoords="offset points", weight="bold")
    ax.annotate("B", (5 - tb, qb), xytext=(6, -12), textcoords="offset points", weight="bold")
    for x, lab in ((tb, "$t_b$"), (5 - tb, "$t_f - t_b$"), (5.0, "$t_f$")):
        ax.axvline(x, color="0.7", lw=0.8, ls="--")
        ax.text(x, 28.5, lab, ha="center", va="top", fontsize=9)
    ax.text(0.05, 31.5, r"$\theta_i$", fontsize=10)
    ax.text(4.85, 67.0, r"$\theta_f$", fontsize=10)
    ax.set_ylim(26.5, 72)
    ax.set_xlabel("time (s)")
    ax.set_ylabel("position (deg)")
    ax.set_title("Fig. 5.10: linear segment with parabolic blends, "
                 r"$t_b = (\theta_i - \theta_f + \omega t_f) / \omega$ = 1 s "
                 r"($\omega$ = 10 deg/s)", fontsize=10)
    ax.legend(loc="upper left", fontsize=8)
    ax.grid(True, alpha=0.3)
    fig.tight_layout()
    written.append(("fig_5_10_lspb_scheme.png", fig))

    # Fig. 5.11 (Example 5.4)
    fig = joint_profiles(ls, labels=["joint 1"],
                         title=f"Fig. 5.11 (Example 5.4): LSPB 30 -> 70 deg in 5 s at 10 deg/s "
                               f"(t_b = {tb:g} s)")
    _units(fig)
    for ax in fig.axes:
        for x in (tb, 5 - tb):
            ax.axvline(x, color="tab:orange", lw=0.8, ls="--")
    print(f"Example 5.4: t_b = {tb:g} s")
    written.append(("fig_5_11_example_5_4.png", fig))

    for name, fig in written:
        fig.savefig(out / name, dpi=110)
        print(f"wrote {out / name}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

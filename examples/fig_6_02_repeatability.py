"""Fig. 6.2 of the notes: repeatability. The desired point D, the point A the controller can
address (the joint commands quantised by 10-bit encoders), and the points R the PUMA 560
actually reaches on 300 visits with a Gaussian joint error of 0.2 mrad (1 sigma): the
repeatability +-r_p is the radius of the sphere about their mean holding them all; the
ISO 9283 RP = l + 3 S_l beside it; the accuracy is the distance from D to the mean.

Run:  python examples/fig_6_02_repeatability.py [--out out/figures]
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default="out/figures", help="directory for the PNGs")
    ap.add_argument("--trials", type=int, default=300, help="visits of the target")
    args = ap.parse_args(argv)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)

    import matplotlib

    matplotlib.use("Agg")
    from armkit.metrics import repeatability
    from armkit.models import get
    from armkit.plot.metrics import plot_repeatability

    puma = get("puma560")
    res = repeatability(puma, puma.pose("nominal"), bits=10, sigma=2e-4, trials=args.trials,
                        seed=1)
    print(f"accuracy {res.accuracy * 1e3:.3f} mm, repeatability +-{res.repeatability * 1e3:.3f}"
          f" mm, ISO AP {res.AP * 1e3:.3f} mm, RP {res.RP * 1e3:.3f} mm, "
          f"|A - D| = {res.control_error * 1e3:.3f} mm (bound {res.bound * 1e3:.3f} mm)")
    fig = plot_repeatability(res)
    fig.axes[0].set_title(f"Fig. 6.2: repeatability of the PUMA 560 ({res.trials} visits, "
                          "10-bit encoders, joint sigma 0.2 mrad)", fontsize=9)
    path = out / "fig_6_02_repeatability.png"
    fig.savefig(path, dpi=110, bbox_inches="tight")
    print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

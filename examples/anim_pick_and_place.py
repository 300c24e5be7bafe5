"""Animate the notes' pick-and-place program (Lecture 7) running on the simulated PUMA 560:
the arm waits at INTER for the part on the chute, opens the gripper, picks the part at
PICK-UP, carries it to the pallet and sets it down at DROP. Every frame shows the simulated
time, the program line being carried out and the gripper state.

Run:  python examples/anim_pick_and_place.py [--out out/figures] [--max-frames 120]
(the same as ``armkit run examples/val/pick_and_place.val --cell
examples/cells/pick_and_place.yaml --animate out.gif``)
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default="out/figures", help="directory for the animation")
    ap.add_argument("--max-frames", type=int, default=120, help="cap on the frames")
    ap.add_argument("--format", choices=("gif", "mp4"), default="gif",
                    help="mp4 needs ffmpeg on PATH")
    args = ap.parse_args(argv)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)

    import matplotlib

    matplotlib.use("Agg")
    import armkit.val
    from armkit.plot.animate import animate_run

    cell = HERE / "cells" / "pick_and_place.yaml"
    result = armkit.val.run(HERE / "val" / "pick_and_place.val", cell=cell)
    print(result.summary())
    path = out / f"pick_and_place.{args.format}"
    anim = animate_run(result, path, cell=cell, max_frames=args.max_frames,
                       title="The notes' pick-and-place program (VAL) on the PUMA 560")
    print(f"wrote {path}: {anim.frames} frames of {anim.frame_s * 1e3:.0f} ms, "
          f"{anim.size[0]}x{anim.size[1]} px, {anim.duration:.2f} s simulated")
    return 0


if __name__ == "__main__":
    sys.exit(main())

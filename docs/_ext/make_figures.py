"""Regenerate docs/figures/ from the example scripts (run from the repository root):

    .venv/bin/python docs/_ext/make_figures.py

Each ``examples/fig_*.py`` writes its PNGs into a temporary directory; they are stored here
as 256-colour PNGs (a third of the size, no visible loss on these plots), with the
pick-and-place animation as a GIF of at most 60 frames.
"""
from __future__ import annotations

import os
import runpy
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
FIGURES = ROOT / "docs" / "figures"


def main() -> int:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from PIL import Image

    FIGURES.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory() as tmp:
        for script in sorted((ROOT / "examples").glob("fig_*.py")):
            runpy.run_path(str(script), run_name="armkit_example")["main"](["--out", tmp])
            plt.close("all")
        runpy.run_path(str(ROOT / "examples" / "anim_pick_and_place.py"),
                       run_name="armkit_example")["main"](["--out", tmp, "--max-frames",
                                                           "60"])
        for name in sorted(os.listdir(tmp)):
            src = Path(tmp) / name
            dst = FIGURES / name
            if name.endswith(".png"):
                with Image.open(src) as im:
                    im.convert("RGB").quantize(256).save(dst, optimize=True)
            else:
                dst.write_bytes(src.read_bytes())
            print(f"{dst.relative_to(ROOT)}: {dst.stat().st_size // 1024} kB")
    return 0


if __name__ == "__main__":
    sys.exit(main())

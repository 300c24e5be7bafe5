"""armkit's main demo (``make demo``): a tour from DH tables to a VAL program.

Each section uses only the public API. Images go to ``out/demo/``.
"""
from __future__ import annotations

import os
import sys
from pathlib import Path

import numpy as np

import armkit
from armkit import models

OUT = Path(os.environ.get("ARMKIT_DEMO_OUT", "out/demo"))


def section(title: str) -> None:
    print()
    print(title)
    print("-" * len(title))


def zoo() -> None:
    section("1. The model zoo (armkit robots)")
    for name, n, types, desc in models.describe():
        print(f"  {name:<14} {n} {types:<8} {desc}")


def forward() -> None:
    section("2. Forward kinematics of the PUMA 560 at its ready pose (armkit fk)")
    puma = models.get("puma560")
    q = puma.pose("ready")
    T = puma.fk(q)
    np.set_printoptions(precision=4, suppress=True)
    print(f"  q (deg) = {np.degrees(q).round(1).tolist()}")
    print("  T_base_tool =")
    for row in T:
        print("    " + "  ".join(f"{v:9.4f}" for v in row))
    section("3. Table 11.4's cylindrical robot, symbolically (armkit fk --symbolic)")
    try:
        print("\n".join("  " + ln for ln in str(models.get("cylindrical3").fk_symbolic())
                        .splitlines()))
    except ImportError:
        print("  (sympy is not installed: pip install 'armkit[symbolic]')")


def main() -> int:
    print(f"armkit {armkit.__version__}")
    zoo()
    forward()
    return 0


if __name__ == "__main__":
    sys.exit(main())

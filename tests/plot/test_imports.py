"""Importing the plotting modules loads neither matplotlib nor PIL (they load when used)."""
from __future__ import annotations

import subprocess
import sys


def test_plot_modules_import_without_matplotlib():
    code = ("import sys, armkit.plot.robot, armkit.plot.animate, armkit.plot.teach_view, "
            "armkit.plot._timeline; "
            "print([m for m in ('matplotlib', 'PIL', 'sympy') if m in sys.modules])")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True).stdout.strip()
    assert out == "[]"

"""`make demo` runs examples/demo.py: it must keep working and print the notes' numbers."""
from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def test_demo_runs_and_prints_the_notes_numbers(tmp_path):
    env = {**os.environ, "MPLBACKEND": "Agg", "ARMKIT_DEMO_OUT": str(tmp_path)}
    out = subprocess.run([sys.executable, str(ROOT / "examples" / "demo.py")], env=env,
                         capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stderr
    text = out.stdout
    assert "[34.68, 45.84, 59.16, 70.32]" in text
    assert "t_b = 1 s" in text
    assert "c1 d3" in text and "d1 + d2" in text
    assert "ended at DROP" in text
    png = tmp_path / "pick_and_place.png"
    assert png.exists() and png.stat().st_size > 10_000

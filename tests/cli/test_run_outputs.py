"""armkit run: output paths are checked before the run (exit 2, one line, no traceback)."""
from __future__ import annotations

from pathlib import Path

from armkit.cli import main

ROOT = Path(__file__).resolve().parents[2]
PROG = str(ROOT / "examples" / "val" / "pick_and_place.val")
CELL = str(ROOT / "examples" / "cells" / "pick_and_place.yaml")


def test_plot_to_a_missing_folder_is_bad_input(tmp_path, capsys):
    code = main(["run", PROG, "--cell", CELL, "--plot", str(tmp_path / "no" / "p.png")])
    err = capsys.readouterr().err
    assert code == 2
    assert "--plot: cannot write" in err and "does not exist" in err
    assert "Traceback" not in err


def test_plot_is_written_and_said(tmp_path, capsys):
    out = tmp_path / "p.png"
    assert main(["run", PROG, "--cell", CELL, "--plot", str(out)]) == 0
    assert out.stat().st_size > 10_000
    assert "plot written to" in capsys.readouterr().err

"""An output path that cannot be written, or a format the flag does not write, is one error
line (exit 2) before any work, on every command that plots or animates."""
from __future__ import annotations

from pathlib import Path

import pytest

from armkit.cli import main

ROOT = Path(__file__).resolve().parents[2]
PALLET = str(ROOT / "examples" / "val" / "palletise.val")
PALLET_CELL = str(ROOT / "examples" / "cells" / "palletise.yaml")

COMMANDS = {
    "traj cubic": ["traj", "cubic", "--q0", "0", "--qf", "1", "--tf", "2"],
    "traj line": ["traj", "line", "puma560", "--to", "0.5", "0", "0.5", "--duration", "1"],
    "workspace": ["workspace", "cylindrical3", "--samples", "1000"],
    "repeatability": ["repeatability", "puma560", "--bits", "12", "--sigma", "1e-5",
                      "--trials", "10"],
    "simulate": ["simulate", "planar2", "--t-end", "0.1"],
    "run": ["run", PALLET, "--cell", PALLET_CELL],
}


@pytest.mark.parametrize("name", sorted(COMMANDS))
@pytest.mark.parametrize("bad", ["out.txt", "out", "missing-folder/out.png"])
def test_bad_plot_path_is_refused_before_the_work(name, bad, tmp_path, capsys, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert main([*COMMANDS[name], "--plot", bad]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "--plot" in err and bad in err
    assert not (tmp_path / bad).exists()


def test_animation_formats(tmp_path, capsys):
    assert main(["run", PALLET, "--cell", PALLET_CELL, "--animate",
                 str(tmp_path / "a.png")]) == 2
    assert "use .gif or .mp4" in capsys.readouterr().err


def test_zero_cycles_is_refused(capsys):
    assert main(["run", PALLET, "--cell", PALLET_CELL, "--cycles", "0"]) == 2
    assert "--cycles" in capsys.readouterr().err

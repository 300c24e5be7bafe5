"""``armkit run PROGRAM --animate OUT.gif``."""
from __future__ import annotations

from pathlib import Path

from armkit.cli import main

EX = Path(__file__).resolve().parents[2] / "examples"


def test_run_animate_writes_a_gif(tmp_path, capsys):
    from PIL import Image

    out = tmp_path / "pnp.gif"
    code = main(["run", str(EX / "val" / "pick_and_place.val"), "--cell",
                 str(EX / "cells" / "pick_and_place.yaml"), "--animate", str(out)])
    assert code == 0
    err = capsys.readouterr().err
    assert f"animation {out}" in err
    with Image.open(out) as im:
        assert 2 <= im.n_frames <= 150


def test_run_animate_bad_extension_is_bad_input(tmp_path, capsys):
    code = main(["run", str(EX / "val" / "pick_and_place.val"), "--cell",
                 str(EX / "cells" / "pick_and_place.yaml"), "--animate",
                 str(tmp_path / "x.avi")])
    assert code == 2
    assert ".gif or .mp4" in capsys.readouterr().err

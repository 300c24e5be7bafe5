"""Program files: a path that exists is read as a program whatever its extension; a missing
one, a folder, a YAML/JSON file or a binary file is an error that says so."""
from __future__ import annotations

from pathlib import Path

import pytest

import armkit.aml
import armkit.val
from armkit.cli import main
from armkit.errors import AmlError, ValError
from armkit.program.session import read_source

ROOT = Path(__file__).resolve().parents[2]
PALLET = ROOT / "examples" / "val" / "palletise.val"
CELL = str(ROOT / "examples" / "cells" / "palletise.yaml")


def test_any_extension_is_read_as_a_program(tmp_path):
    txt = tmp_path / "pnp.txt"
    txt.write_text(PALLET.read_text())
    assert read_source(str(txt)) == PALLET.read_text()
    r = armkit.val.run(str(txt), cell=CELL)
    assert r.ok


@pytest.mark.parametrize("text", ["MOVE P", "X=1.5", "N = 1.5", "HALT", "10 GOTO 10"])
def test_program_text_stays_text(text):
    assert read_source(text) == text


def test_aml_text_stays_text():
    assert read_source("MOVE(J1, 10);", suffix=".aml", language="AML", error=AmlError) \
        == "MOVE(J1, 10);"


@pytest.mark.parametrize("make,message", [
    (lambda d: d / "missing.txt", "there is no such file"),
    (lambda d: d / "sub" / "prog", "there is no such file"),
    (lambda d: d, "is a folder"),
    (lambda d: Path(CELL), "is a YAML file"),
])
def test_a_wrong_path_says_what_it_is(tmp_path, make, message):
    with pytest.raises(ValError, match=message):
        read_source(str(make(tmp_path)))


def test_binary_file(tmp_path):
    b = tmp_path / "prog.val"
    b.write_bytes(b"\xff\xfe\x00binary")
    with pytest.raises(ValError, match="not a text file"):
        read_source(str(b))
    with pytest.raises(AmlError, match="not a text file"):
        armkit.aml.run(str(b.with_suffix(".aml").write_bytes(b"\xff\x00") and
                           b.with_suffix(".aml")))


def test_cli_run(tmp_path, capsys):
    assert main(["run", str(tmp_path / "pnp.txt")]) == 2
    assert "there is no such file" in capsys.readouterr().err
    assert main(["run", CELL]) == 2
    assert "YAML file" in capsys.readouterr().err
    txt = tmp_path / "pnp.txt"
    txt.write_text(PALLET.read_text())
    assert main(["run", str(txt), "--cell", CELL]) == 0

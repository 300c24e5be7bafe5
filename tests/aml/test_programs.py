"""The example programs against their cells, and ``armkit run`` on .aml files."""
from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from armkit import aml

ARMKIT = [sys.executable, "-c",
          "import sys; from armkit.cli import main; sys.exit(main(sys.argv[1:]))"]


def _run(examples: Path, prog: str, cell: str) -> aml.RunResult:
    r = aml.run(examples / "aml" / f"{prog}.aml",
                cell=examples / "cells" / f"{cell}.yaml")
    assert r.ok, r.error
    return r


def test_peg_goes_into_the_hole(examples: Path) -> None:
    r = _run(examples, "peg_in_hole", "peg_in_hole")
    assert [t for _, _, t in r.typed] == ["PEG IN HOLE"]
    peg = r.parts["peg"]
    assert not peg.held and peg.location == "IN-HOLE"
    assert np.allclose(peg.pose[:3, 3], [0.6, -0.15, 0.24], atol=1e-6)
    msgs = [e.message for e in r.log]
    # the first grasp closes on nothing (taught too high), the retry picks the peg
    first = msgs.index("picked peg")
    assert any("gripper closed on nothing (gap 0.0 mm)" in m for m in msgs[:first])
    assert sum("monitor tripped" in m for m in msgs) == 1        # only the pinch monitor
    assert r.gripper.holding is None


def test_no_hole_reports_no_hole(examples: Path) -> None:
    r = _run(examples, "peg_in_hole", "peg_in_hole_no_hole")
    assert [t for _, _, t in r.typed] == ["NO HOLE"]
    assert r.parts["peg"].held                                   # still holding it
    trips = [e for e in r.log if "monitor tripped" in e.message]
    assert len(trips) == 2 and "SLT" in trips[1].message
    assert (trips[0].line, trips[1].line) == (35, 58)     # GRASP's close, INSERT's descent
    # it stopped on the block's top face (z 250): the peg's bottom a little below it
    z_bottom = r.parts["peg"].pose[2, 3] - 0.03
    assert 0.245 < z_bottom < 0.25


def test_no_hole_program_puts_the_peg_back(examples: Path) -> None:
    r = _run(examples, "peg_in_hole_no_hole", "peg_in_hole_no_hole")
    assert [t for _, _, t in r.typed] == ["NO HOLE"]
    assert r.parts["peg"].location == "PEG" and not r.parts["peg"].held
    r = _run(examples, "peg_in_hole_no_hole", "peg_in_hole")   # with a hole: it goes in
    assert [t for _, _, t in r.typed] == ["PEG IN HOLE"]
    assert r.parts["peg"].location == "IN-HOLE"


def test_no_part_when_there_is_no_peg(examples: Path) -> None:
    import yaml

    raw = yaml.safe_load((examples / "cells" / "peg_in_hole.yaml").read_text())
    raw["parts"] = []
    r = aml.run(examples / "aml" / "peg_in_hole.aml", cell=raw)
    assert r.ok and [t for _, _, t in r.typed] == ["NO PART"]
    assert sum("closed on nothing (gap 0.0 mm)" in e.message for e in r.log) == 3


@pytest.mark.parametrize("prog, cell, code, text", [
    ("peg_in_hole", "peg_in_hole", 0, "PEG IN HOLE"),
    ("peg_in_hole", "peg_in_hole_no_hole", 0, "NO HOLE"),
])
def test_cli_runs_aml(examples: Path, prog: str, cell: str, code: int, text: str) -> None:
    out = subprocess.run([*ARMKIT, "run",
                          str(examples / "aml" / f"{prog}.aml"), "--cell",
                          str(examples / "cells" / f"{cell}.yaml"), "--json"],
                         capture_output=True, text=True, timeout=120, check=False)
    assert out.returncode == code, out.stderr
    d = json.loads(out.stdout)
    assert d["ok"] and [t["text"] for t in d["typed"]] == [text]


def test_cli_exit_codes_for_aml_errors(tmp_path: Path) -> None:
    bad = tmp_path / "bad.aml"
    bad.write_text("X = 1;\nMOVE(J9, 10);\n")
    out = subprocess.run([*ARMKIT, "run", str(bad)],
                         capture_output=True, text=True, timeout=120, check=False)
    assert out.returncode == 2 and "line 2, col 6: MOVE: joint 9 does not exist" in out.stderr
    fault = tmp_path / "fault.aml"
    fault.write_text("DMOVE(J2, 1000);\n")
    out = subprocess.run([*ARMKIT, "run", str(fault)],
                         capture_output=True, text=True, timeout=120, check=False)
    assert out.returncode == 1 and "line 1" in out.stderr


def test_docs_show_the_runs_and_every_built_in(examples: Path) -> None:
    from armkit.aml.builtins import FUNCTIONS, STATEMENTS
    from armkit.program.locations import describe

    doc = (examples.parent / "docs" / "aml.md").read_text()
    for prog, cell in (("peg_in_hole", "peg_in_hole"),
                       ("peg_in_hole_no_hole", "peg_in_hole_no_hole")):
        r = _run(examples, prog, cell)
        t, line, text = r.typed[-1]
        assert f"{t:8.2f} s  line {line}: {text}" in doc
        assert r.summary().splitlines()[0] in doc
        assert "tool at " + describe(r.pose, "R") in doc
    for name in sorted(STATEMENTS | FUNCTIONS):
        assert f"`{name}" in doc, name
    for row in ("| language base | LISP, Pascal | BASIC |",
                "| sensing control | Position | Position, Force |",
                "| robot application | IBM arm | PUMA |"):
        assert row in doc


def test_cycles_and_cli_options(tmp_path: Path) -> None:
    r = aml.run("DMOVE(J1, 5);", cycles=3)
    assert r.ok and r.instructions == 3
    prog = tmp_path / "p.aml"
    prog.write_text("DMOVE(J1, 5);\n")
    out = subprocess.run([*ARMKIT, "run", str(prog), "--cycles", "2", "--json"],
                         capture_output=True, text=True, timeout=120, check=False)
    assert out.returncode == 0 and json.loads(out.stdout)["instructions"] == 2
    out = subprocess.run([*ARMKIT, "run", str(prog), "--program-name", "X"],
                         capture_output=True, text=True, timeout=120, check=False)
    assert out.returncode == 2 and "an AML file holds one program" in out.stderr

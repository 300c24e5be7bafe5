"""The monitor (REPL) and the ``armkit run`` / ``armkit val`` commands."""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from armkit.cli import main
from armkit.val.monitor import Monitor
from armkit.val.session import Session

ROOT = Path(__file__).resolve().parents[2]
EX = ROOT / "examples"
PNP = str(EX / "val" / "pick_and_place.val")
PNP_CELL = str(EX / "cells" / "pick_and_place.yaml")


def test_monitor_commands(tmp_path: Path) -> None:
    prog = tmp_path / "p.val"
    prog.write_text(".PROGRAM UP\n  DEPART 20\n  TYPE 'up'\n.END\n")
    m = Monitor(Session(cell=PNP_CELL))
    assert m.command("LOAD " + str(prog)) == "loaded UP"
    assert m.command("LISTP") == "UP"
    assert "DEPART 20" in m.command("LISTP UP")
    assert m.command("DO MOVE INTER").startswith("done at")
    assert "X 250.00  Y -600.00  Z 500.00" in m.command("WHERE")
    assert m.command("HERE A") == "A recorded"
    out = m.command("EXECUTE UP, 2")
    assert out.splitlines()[0].endswith("up") and "done at" in out
    assert "Z 540.00" in m.command("WHERE")
    assert m.command("POINT B = SHIFT(A BY 0, 0, 10)").startswith("B = X 250.00")
    assert m.command("TEACH ROUTE") == "ROUTE: point 1 taught"
    assert m.command("TEACH ROUTE") == "ROUTE: point 2 taught"
    assert "PATH of 2 points" in m.command("LISTL ROUTE")
    assert m.command("SPEED 50") == "monitor speed 50%"
    assert m.session.ctl.monitor_speed == 50
    assert m.command("LISTL NOPE") == "error: no location NOPE"
    assert m.command("FROB").startswith("unknown monitor command FROB")
    assert m.command("DO MOVE NOWHERE") == "error: line 1, col 6: undefined location NOWHERE"
    assert "fault:" in m.command("DO DMOVE (J2, 900)")
    assert "EXECUTE" in m.command("HELP")
    assert m.command("; just a comment") == ""


def test_monitor_pause_proceed() -> None:
    m = Monitor()
    m.session.load("X = 1\nPAUSE\nX = 2")
    assert "paused at" in m.command("EXECUTE")
    assert m.command("PROCEED").startswith("done at")
    assert m.session.reals["X"] == 2
    assert m.command("PROCEED") == "error: PROCEED: no program is paused"


def test_store_and_load_round_trip(tmp_path: Path) -> None:
    m = Monitor(Session(cell=PNP_CELL))
    m.command(f"LOAD {PNP}")
    m.command("DO DMOVE (J1, 20)")
    m.command("HERE #Q")
    m.command("POINT T = TRANS(1, 2, 3, 10, 20, 30)")
    out = m.command(f"STORE {tmp_path / 'cell'}")
    assert out.startswith("stored 1 programs")
    text = (tmp_path / "cell.val").read_text()
    assert ".PROGRAM PICK-AND-PLACE" in text and ".PROGRAM LOCATIONS" in text
    m2 = Monitor(Session(cell=PNP_CELL))
    assert m2.command(f"LOAD {tmp_path / 'cell.val'}") == "loaded PICK-AND-PLACE"
    a, b = m.session.locations, m2.session.locations
    assert np.allclose(a["T"], b["T"]) and np.allclose(a["#Q"].q, b["#Q"].q)
    assert np.allclose(a["PICK-UP"], b["PICK-UP"])
    assert m2.command("EXECUTE").startswith("done at")
    assert m2.session.result().parts["widget"].location == "DROP"


def test_monitor_loop_reads_until_quit() -> None:
    lines = iter(["DO DMOVE (J1, 5)", "QUIT", "DO DMOVE (J1, 5)"])
    out: list[str] = []
    m = Monitor()
    m.loop(lambda prompt: next(lines), out.append, history=False)
    assert out == ["done at 0.37 s"] or out[0].startswith("done at")
    assert np.isclose(m.session.ctl.q[0], np.radians(5))


def test_cli_run_json(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["run", PNP, "--cell", PNP_CELL, "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["ok"] and d["error"] is None and d["status"] == "completed"
    assert d["parts"]["widget"]["location"] == "DROP"
    assert d["pose"]["z"] == pytest.approx(450.0) and d["pose"]["a"] == pytest.approx(180.0)
    assert len(d["joints_deg"]) == 6 and d["time"] > 2
    assert d["outputs"]["5"] is True and d["gripper"]["open"] is True
    assert any(e["instruction"] == "SIGNAL 6" for e in d["log"])


def test_cli_exit_codes(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    bad = tmp_path / "bad.val"
    bad.write_text("MOVE INTER\nAPPRO PICK-UP\n")
    assert main(["run", str(bad), "--cell", PNP_CELL, "--json"]) == 2
    d = json.loads(capsys.readouterr().out)
    assert d["error"]["line"] == 2 and "APPRO needs a distance" in d["error"]["reason"]
    fault = tmp_path / "fault.val"
    fault.write_text("MOVE INTER\nSET FAR = TRANS(3000, 0, 0)\nMOVE FAR\n")
    assert main(["run", str(fault), "--cell", PNP_CELL, "--json"]) == 1
    d = json.loads(capsys.readouterr().out)
    assert not d["ok"] and d["error"]["line"] == 3 and d["error"]["kind"] == "unreachable"
    assert d["pose"]["z"] == pytest.approx(500.0)       # where the last motion left it
    assert main(["run", str(fault), "--cell", PNP_CELL]) == 1
    assert "fault: line 3, col 1" in capsys.readouterr().err


def test_cli_run_plot(tmp_path: Path) -> None:
    out = tmp_path / "pnp.png"
    assert main(["run", PNP, "--cell", PNP_CELL, "--plot", str(out)]) == 0
    assert out.stat().st_size > 10_000


def test_cli_val_monitor(monkeypatch: pytest.MonkeyPatch,
                         capsys: pytest.CaptureFixture[str]) -> None:
    lines = iter(["DO DMOVE (J1, 5)", "WHERE"])

    def fake_input(prompt: str) -> str:
        try:
            return next(lines)
        except StopIteration:
            raise EOFError from None

    monkeypatch.setattr("builtins.input", fake_input)
    assert main(["val", "--no-history", "--cell", PNP_CELL, PNP]) == 0
    out = capsys.readouterr().out
    assert "loaded PICK-AND-PLACE" in out and "J1 5.00" in out


def test_monitor_file_errors_are_messages(tmp_path: Path) -> None:
    m = Monitor()
    assert m.command(f"STORE {tmp_path / 'no' / 'such' / 'dir' / 'x.val'}").startswith("error:")
    assert m.command(f"LOAD {tmp_path / 'missing.val'}").startswith("error: cannot read")
    assert m.command(f"LOAD {tmp_path}").startswith("error:")
    assert m.command("STORE").startswith("error: STORE needs a file name")
    assert m.command("EXECUTE MAIN, x").startswith("error: EXECUTE prog, cycles")
    assert m.command("SPEED fast").startswith("error: SPEED needs a percentage")
    assert m.command("SPEED 0").startswith("error: monitor speed")
    assert m.command("TEACH #P").startswith("error: TEACH needs a path name")



WORDS = ["EXECUTE", "PROCEED", "DO", "HERE", "WHERE", "POINT", "TEACH", "LISTL", "LISTP",
         "SPEED", "HELP", "MOVE", "#A", "A", "=", ",", "TRANS(1,2,3)", "10", "-5", "DMOVE",
         "(J1,", "5)", "X", "PAUSE", "SIGNAL"]


@settings(derandomize=True, max_examples=150, deadline=None)
@given(st.lists(st.lists(st.sampled_from(WORDS), min_size=1, max_size=5).map(" ".join),
                min_size=1, max_size=6))
def test_monitor_never_raises(lines: list[str]) -> None:
    m = Monitor()
    for line in lines:
        assert isinstance(m.command(line), str)


def test_history_goes_where_the_environment_says(tmp_path, monkeypatch):
    pytest.importorskip("readline")
    from armkit.val.monitor import Monitor

    hist = tmp_path / "hist"
    monkeypatch.setenv("ARMKIT_VAL_HISTORY", str(hist))
    lines = iter(["SPEED 50", "QUIT"])
    Monitor().loop(lambda prompt: next(lines), lambda s: None)
    assert hist.exists()
    monkeypatch.setenv("ARMKIT_VAL_HISTORY", "")
    hist.unlink()
    lines = iter(["QUIT"])
    Monitor().loop(lambda prompt: next(lines), lambda s: None)
    assert not hist.exists()


def test_the_suite_keeps_history_out_of_home(tmp_path, monkeypatch):
    import os

    pytest.importorskip("readline")
    monkeypatch.setenv("HOME", str(tmp_path))         # as if tmp_path were the real home
    hist = os.environ["ARMKIT_VAL_HISTORY"]           # set by tests/conftest.py
    lines = iter(["SPEED 40", "QUIT"])
    Monitor().loop(lambda prompt: next(lines), lambda s: None)
    assert not (tmp_path / ".armkit_val_history").exists()
    assert os.path.isfile(hist) and not hist.startswith(str(tmp_path))


def test_val_refuses_a_missing_or_broken_program_file(tmp_path, capsys):
    assert main(["val", str(tmp_path / "GARBAGE"), "--no-history"]) == 2
    assert "no program file" in capsys.readouterr().err
    bad = tmp_path / "bad.val"
    bad.write_text("MOVE\n")
    assert main(["val", str(bad), "--no-history"]) == 2
    assert "line 1" in capsys.readouterr().err


def test_help_is_plain_text():
    text = Monitor().command("HELP")
    assert "``" not in text and "=====" not in text
    assert text.splitlines()[0].startswith("EXECUTE [prog][, n]")

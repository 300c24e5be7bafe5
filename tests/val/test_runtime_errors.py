"""Run-time errors of programs: each message, with its line and column, and the result kept."""
from __future__ import annotations

from pathlib import Path

import pytest

import armkit.val
from armkit.errors import ValError
from armkit.val.session import Session

RUNTIME = [
    # (source, line, col, message fragment)
    ("SET A = PATH(NULL)\nSET B = PATH(NULL)\nSET C = A:B", 3, 9, "two paths cannot be compounded"),
    ("SET A = PATH(NULL)\nSET B = SHIFT(A BY 1, 2, 3)", 2, 15, "SHIFT needs one location, got a path"),
    ("SET A = PATH(NULL)\nSET B = INVERSE(A)", 2, 17, "INVERSE needs one location, got a path"),
    ("SET A = PATH(NULL)\nX = DX(A)", 2, 8, "DX needs one location, got a path"),
    ("SET A = PATH(TRANS(500, 0, 500, 0, 180, 0))\nMOVE A VIA A", 2, 12,
     "VIA needs one location, got a path"),
    ("SET A = PATH(TRANS(500, 0, 500, 0, 180, 0))\nTOOL A", 2, 6, "TOOL needs one location"),
    ("J = 9\nDRIVE J, 10, 50", 2, 7, "joint number must be 1 to 6 for puma560, got 9"),
    ("N = -4\nSIGNAL N, ON", 2, 8, "a negative number already means OFF; write 4, ON"),
    ("N = 0\nSIGNAL N", 2, 8, "a signal number is a whole number other than 0, got 0"),
    ("N = 2.5\nWAIT N", 2, 6, "a signal number is a whole number other than 0, got 2.5"),
    ("W = -3\nCLOSEI W MM", 2, 8, "CLOSE -3 MM: expected a value > 0"),
    ("T = -1\nDELAY T", 2, 7, "DELAY needs a time >= 0 s, got -1"),
    ("V = 0\nSPEED V", 2, 7, "SPEED must be greater than 0, got 0"),
    ("V = 0\nSPEED V MMPS", 2, 7, "SPEED must be greater than 0, got 0"),
    ("V = 0\nDRIVE 1, 10, V", 2, 14, "DRIVE's speed must be greater than 0"),
    ("A = 0\nACCEL A", 2, 7, "ACCEL must be greater than 0"),
    ("W = 100\nCLOSEI W MM", 2, 1, "CLOSE: gap must be between 0 and 80 mm"),
    ("A = 150\nACCEL A\nDMOVE (J1, 1)", 2, 1, "ACCEL: expected a percentage in (0, 100]"),
    ("IF 1 THEN 10\nHERE P\n10 MOVE P", 3, 9, "location P is not defined"),
    ("IF 1 THEN 10\nHERE #P\n10 MOVE #P", 3, 9, "location #P is not defined"),
    (".PROGRAM R\nCALL R\n.END", 2, 1, "calls nested more than 1000 deep"),
    ("GOSUB 10\n10 GOSUB 10", 2, 4, "calls nested more than 1000 deep"),
]


@pytest.mark.parametrize("src,line,col,msg", RUNTIME)
def test_runtime_errors(src: str, line: int, col: int, msg: str) -> None:
    r = armkit.val.run(src, max_instructions=100_000)
    assert not r.ok and r.error is not None
    assert msg in r.error.reason, r.error.reason
    assert (r.error.line, r.error.column) == (line, col), str(r.error)
    assert str(r.error).startswith(f"line {line}, col {col}: ")


def test_session_errors(tmp_path: Path) -> None:
    s = Session()
    with pytest.raises(ValError, match="no program loaded"):
        s.execute()
    with pytest.raises(ValError, match="DO needs an instruction"):
        s.do("")
    with pytest.raises(ValError, match="PROCEED: no program is paused"):
        s.proceed()
    with pytest.raises(ValError, match="cannot read program file"):
        s.load(str(tmp_path / "missing.val"))
    with pytest.raises(ValError, match="a VAL program is text or a .val path, got int"):
        s.load(42)
    s.load("NOP")
    with pytest.raises(ValError, match="no program NOPE; known: MAIN"):
        s.execute("nope")
    with pytest.raises(ValError, match="the number 1e999 is too large"):
        armkit.val.run("X = 1e999")
    with pytest.raises(ValError, match="VAL source must be a string"):
        from armkit.val.lexer import tokenize

        tokenize(b"MOVE P")  # type: ignore[arg-type]


def test_ppoint_with_the_wrong_joint_count_at_run_time() -> None:
    from armkit.program.locations import ppoint

    with pytest.raises(ValError, match="needs 6 joint values, got 2"):
        ppoint([1, 2], "RRRRRR")

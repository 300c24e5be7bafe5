"""The checks before motion: every message of armkit.val.checker, with its position."""
from __future__ import annotations

import pytest

import armkit.val
from armkit.errors import ValError
from armkit.models import get
from armkit.val.checker import check_source

PUMA = get("puma560")
KNOWN = {"P", "PICK-UP", "#SAFE"}

CHECK_ERRORS = [
    ("MOVE PALLETT", 1, 6, "undefined location PALLETT"),
    ("MOVE #HOME", 1, 6, "undefined precision point #HOME"),
    ("TYPE N", 1, 6, "undefined variable N"),
    ("N = 3\nTYPE N-1", 2, 6,
     "undefined variable N-1 (names may contain '-': to subtract, write N - 1)"),
    ("MOVE PICK-UPP", 1, 6, "undefined location PICK-UPP"),
    ("CALL NOWHERE", 1, 1, "CALL: no program or BRANCH named NOWHERE"),
    ("REACT 3, SAFETY", 1, 1, "REACT: no program or BRANCH named SAFETY"),
    ("DMOVE (J7, 10)", 1, 1, "DMOVE: joint 7 does not exist (puma560 has joints 1 to 6)"),
    ("DMOVE (J0, 10)", 1, 1, "DMOVE: joint 0 does not exist"),
    ("DRIVE 9, 10, 50", 1, 7, "DRIVE: joint 9 does not exist"),
    ("DRIVE 1, 10, 0", 1, 14, "DRIVE's speed needs a value > 0, got 0"),
    ("SPEED 0", 1, 7, "SPEED needs a value > 0, got 0"),
    ("SPEED -5", 1, 7, "SPEED needs a value > 0, got -5"),
    ("ACCEL 150", 1, 7, "ACCEL takes at most 100, got 150"),
    ("ACCEL 50, 0", 1, 11, "ACCEL's deceleration needs a value > 0"),
    ("DELAY -1", 1, 7, "DELAY needs a value >= 0, got -1"),
    ("CLOSE 100 MM", 1, 7, "CLOSE ... MM takes at most 80, got 100"),
    ("CLOSEI -1 MM", 1, 8, "CLOSE ... MM needs a value >= 0"),
    ("CLOSE 0 LB", 1, 7, "CLOSE ... LB needs a value > 0, got 0"),
    ("GRASP -3", 1, 7, "GRASP's width needs a value >= 0"),
    ("SIGNAL 0", 1, 8, "SIGNAL: a signal number is a whole number other than 0, got 0"),
    ("SIGNAL 2.5", 1, 8, "got 2.5"),
    ("SIGNAL -4, ON", 1, 8, "a negative number already means OFF; write 4, ON"),
    ("WAIT 0", 1, 6, "WAIT: a signal number is a whole number other than 0"),
    ("WAIT SIG(0)", 1, 10, "SIG: a signal number"),
    ("IFSIG 0 THEN 10\n10 NOP", 1, 7, "IFSIG: a signal number"),
    ("REACT 0, P2\n.END", 1, 7, "REACT: a signal number"),
    ("IGNORE 0", 1, 8, "IGNORE: a signal number"),
    ("SET #A = #PPOINT(1, 2, 3)", 1, 10, "#PPOINT needs 6 joint values for puma560, got 3"),
    ("SET #A = P", 1, 10, "precision point #A needs joint values"),
    ("SET #A = TRANS(1, 2, 3)", 1, 10, "precision point #A needs joint values"),
    ("MOVE #SAFE:P", 1, 6, "a precision point cannot be part of a compound transformation"),
    ("MOVE P:#SAFE", 1, 8, "a precision point cannot be part of a compound transformation"),
    ("SET Q = SHIFT(PATH(P, P) BY 1, 2, 3)", 1, 15, "SHIFT needs a transformation, got a PATH"),
    ("TOOL PATH(P)", 1, 6, "TOOL and BASE need a transformation, got a PATH"),
]


@pytest.mark.parametrize("src,line,col,msg", CHECK_ERRORS)
def test_check_errors(src: str, line: int, col: int, msg: str) -> None:
    if src.startswith("REACT 0"):
        src = ".PROGRAM M\nREACT 0, P2\n.END\n.PROGRAM P2\n.END"
        line = 2
    with pytest.raises(ValError) as exc:
        check_source(src, locations=KNOWN, robot=PUMA, max_gap=0.08)
    e = exc.value
    assert msg in e.reason, e.reason
    assert (e.line, e.column) == (line, col), str(e)


def test_defined_anywhere_counts() -> None:
    # a location set later in the text (reached by a jump) is defined
    check_source("GOTO 10\n20 MOVE A\nHALT\n10 HERE A\nGOTO 20", robot=PUMA)
    # a BRANCH can be called by name; programs by name
    check_source(".PROGRAM M\nCALL B\nCALL OTHER\nBRANCH B\nEND BRANCH\n.END\n"
                 ".PROGRAM OTHER\n.END", robot=PUMA)


def test_run_raises_before_any_motion() -> None:
    with pytest.raises(ValError, match="line 2, col 6: undefined location NOWHERE"):
        armkit.val.run("DMOVE (J1, 10)\nMOVE NOWHERE")


def test_cell_locations_are_known() -> None:
    cell = {"locations": {"PICK-UP": [500, 100, 300, 0, 180, 0], "#SAFE": [0, 90, -90, 0, 0, 0]}}
    unit = armkit.val.check("MOVE #SAFE\nAPPRO PICK-UP, 50", cell=cell)
    assert set(unit.routines) == {"MAIN"}

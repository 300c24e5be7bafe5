"""Error messages: found before motion (AmlError raised, with line and column) and at run
time (the result's error, an AmlError with line, column and kind)."""
from __future__ import annotations

import pytest

from armkit import aml
from armkit.errors import AmlError, RunFailedError, ValError

CHECK = [
    ("X = NOWHERE;", 1, 5, "undefined variable NOWHERE"),
    ("X = J1;", 1, 5, "J1 is not a variable: it names an axis"),
    ("X: NEW 1;\nX: NEW 2;", 2, 1, "X is already declared (line 1)"),
    ("X: NEW 1;\nX = 'A';", 2, 1, "X holds a number; it cannot take a string"),
    ("MOVE(J7, 1);", 1, 6, "MOVE: joint 7 does not exist (puma560 has joints 1 to 6)"),
    ("MOVE(5000);", 1, 6, "joint 5000 does not exist"),
    ("MOVE(<J1, GRIPPER>, <1, 2>);", 1, 6, "one kind at a time"),
    ("MOVE(<J1, J1>, <1, 2>);", 1, 11, "MOVE: an axis is named twice"),
    ("MOVE(<J1, J2>, 5);", 1, 16, "MOVE of 2 axes needs 2 numbers, got a number"),
    ("MOVE(GRIPPER, 'A');", 1, 15, "MOVE of 1 axis needs a number, got a string"),
    ("MOVE(J1);", 1, 1, "MOVE takes (axes, values[, monitors]), got 1 argument"),
    ("DMOVE(P, 1);", 1, 1, "DMOVE takes (axes, increments[, monitors])"),
    ("MOVE(<J1>, <1>, 5);", 1, 17, "MOVE's last argument needs a monitor"),
    ("F: SUBR(A);\n RETURN(A);\nEND;\nX = F(1, 2);", 4, 5, "F takes 1 argument (A), got 2"),
    ("F: SUBR(A);\n RETURN(A);\nEND;\nX = F(1);\nY = F('A');", 5, 5,
     "F was first called (line 4) with (number); here with (string)"),
    ("F: SUBR;\nEND;\nX = F;", 3, 5, "F gives no value: it has no RETURN(value)"),
    ("F: SUBR(A);\n IF A THEN RETURN(1);\n RETURN('x');\nEND;\nX = F(1);", 3, 9,
     "F returns a number elsewhere; here a string"),
    ("F: SUBR(N);\n RETURN(F(N + 1));\nEND;\nX = F(1);", 2, 9,
     "put a RETURN(value) before the recursive call"),
    ("F: SUBR(A); RETURN(A); END;\nF: SUBR(B); END;", 2, 1, "SUBR F is defined twice"),
    ("MOVE: SUBR;\nEND;", 1, 1, "MOVE is a built-in name"),
    ("SLP = 1;", 1, 1, "SLP names a built-in; a variable needs another name"),
    ("X = FRAME(<1, 2>);", 1, 5, "FRAME's position <x, y, z> needs 3 numbers"),
    ("X = FRAME(<1, 2, 3>) + 1;", 1, 22, "frames combine with DOT(a, b)"),
    ("X = DOT(<1, 2, 3>);", 1, 5, "DOT takes 2 to 99 arguments, got 1"),
    ("X = 'A' LT 'B';", 1, 9, "LT cannot compare strings (only EQ and NE can)"),
    ("X = 1 EQ 'A';", 1, 7, "EQ compares values of one type, got a number and a string"),
    ("X = 1 AND 'A';", 1, 7, "AND needs numbers (comparisons), got a string"),
    ("X = -'A';", 1, 5, "'-' needs numbers, got a string"),
    ("X = <1, 2> + <1, 2, 3>;", 1, 12, "'+' of aggregates of 2 and 3 elements"),
    ("M: NEW MONITOR(<SLP>, 1, 0, 1);\nX = M + 1;", 2, 7, "'+' cannot take a monitor"),
    ("IF 'A' THEN X = 1;", 1, 4, "IF needs a number or a comparison, got a string"),
    ("X = MOVE(J1, 1);", 1, 5, "MOVE is a statement; it has no value"),
    ("FOO(1);", 1, 1, "unknown subroutine or function FOO"),
    ("X = 1;\nX(1);", 2, 1, "X(...) is a value, not a statement"),
    ("P: NEW <1, 2>;\nX = P(3);", 2, 7, "P(3): index out of range 1 to 2"),
    ("DISPLAY(FRAME(<1, 2, 3>));", 1, 9, "DISPLAY shows numbers and strings, got a frame"),
    ("X = QMONITOR(1);", 1, 5, "QMONITOR needs a monitor, got a number"),
    ("X = QPOSITION(1, 2);", 1, 5, "QPOSITION takes one axis"),
    ("X = APPLY(1, <1>);", 1, 11, "APPLY's first argument is $name"),
    ("X = $FOO;", 1, 5, "$FOO: no subroutine or function FOO"),
    ("X = MONITOR(<SLP>, 1, 0);", 1, 5, "MONITOR takes 4 arguments, got 3"),
    ("X = SIN(1, 2);", 1, 5, "SIN takes 1 argument, got 2"),
    ("RETURN(1);", 1, 1, "RETURN with a value outside a SUBR"),
    ("SPEED(0);", 1, 7, "SPEED needs a value > 0, got 0"),
    ("DELAY(-1);", 1, 7, "DELAY needs a value >= 0, got -1"),
]


@pytest.mark.parametrize("src, line, col, text", CHECK)
def test_errors_before_motion(src: str, line: int, col: int, text: str) -> None:
    with pytest.raises(AmlError) as e:
        aml.run(src)
    assert text in e.value.reason, e.value.reason
    assert (e.value.line, e.value.column) == (line, col), str(e.value)
    assert isinstance(e.value, ValError) and isinstance(e.value, ValueError)


RUNTIME = [
    ("DMOVE(J2, 1000);", {}, 1, 1, "joint_limit", "DMOVE: joint 2 would reach"),
    ("X: NEW 0;\nY: NEW 1 / X;", {}, 2, 10, "error", "division by zero"),
    ("MOVE(GRIPPER, 100);", {}, 1, 15, "error",
     "the fingers open from 0 to 80 mm, asked for 100 mm"),
    ("M: NEW MONITOR(<9>, 1, 0, 1);", {}, 1, 17, "error",
     "expected a force sensor (SLP, SRP, SLT, SRT), got 9"),
    ("M: NEW MONITOR(<SLP>, 3, 0, 1);", {}, 1, 23, "error", "the test is 1"),
    ("M: NEW MONITOR(<SLP>, 1, 5, 1);", {}, 1, 26, "error", "the low limit 5 N is above"),
    ("X = QFORCE(7);", {}, 1, 12, "error", "expected a force sensor"),
    ("WHILE 1 DO X = 1;", {"max_instructions": 1000}, 1, 12, "error",
     "instruction budget of 1000 exceeded"),
    ("F: SUBR(N);\n IF N LT 0 THEN RETURN(0);\n RETURN(F(N + 1));\nEND;\nX = F(1);", {},
     3, 9, "error", "calls nested more than 1000 deep"),
    ("F: SUBR(N);\n IF N GT 0 THEN RETURN(1);\nEND;\nX = F(0);", {}, 4, 5, "error",
     "F ended without returning a value"),
    ("MOVE(FRAME(<3000, 0, 0>));", {}, 1, 1, "unreachable", "cannot be reached"),
    ("X = SQRT(-1);", {}, 1, 5, "error", "SQRT of a negative number"),
]


@pytest.mark.parametrize("src, kw, line, col, kind, text", RUNTIME)
def test_run_time_faults(src: str, kw: dict, line: int, col: int, kind: str,
                         text: str) -> None:
    r = aml.run(src, **kw)
    assert not r.ok and isinstance(r.error, AmlError)
    assert text in r.error.reason, r.error.reason
    assert (r.error.line, r.error.column, r.error.kind) == (line, col, kind)
    with pytest.raises(RunFailedError):
        r.raise_if_failed()


def test_fault_keeps_the_state_up_to_it() -> None:
    r = aml.run("DMOVE(J1, 10);\nN: NEW 3;\nDMOVE(J2, 1000);\nN = 4;")
    assert not r.ok and r.variables["N"] == 3.0 and r.error.line == 3
    assert r.time > 0


def test_bad_source_types() -> None:
    with pytest.raises(AmlError, match="an AML program is text or a .aml path"):
        aml.run(42)
    with pytest.raises(AmlError, match="cannot read program file"):
        aml.run("/nonexistent/prog.aml")


def test_big_values_and_deep_programs_do_not_crash() -> None:
    r = aml.run("A: NEW <" + ", ".join(["1"] * 400) + ">;\nB: NEW A;\nC: NEW A EQ B;\n"
                "M: NEW MONITOR(<SLP>, 1, 0, 1);\nD: NEW QMONITOR(<" + ", ".join(["M"] * 300)
                + ">);")
    assert r.ok and r.variables["C"] == 1.0 and r.variables["D"] == 0.0
    chain = "".join(f"S{i}: SUBR(X); RETURN(S{i + 1}(X) + 1); END;\n" for i in range(300))
    with pytest.raises(AmlError, match="nests too deeply to compile"):
        aml.run(chain + "S300: SUBR(X); RETURN(X); END;\nY: NEW S0(1);")
    ok = "".join(f"S{i}: SUBR(X); RETURN(S{i + 1}(X) + 1); END;\n" for i in range(20))
    assert aml.run(ok + "S20: SUBR(X); RETURN(X); END;\nY: NEW S0(1);").variables["Y"] == 21.0

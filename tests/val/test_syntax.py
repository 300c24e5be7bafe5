"""Lexer, parser and compiler: the syntax tree, positions, and every syntax error message."""
from __future__ import annotations

import pytest

from armkit.errors import ValError
from armkit.program import isa
from armkit.val import ast
from armkit.val.compiler import compile_module
from armkit.val.lexer import tokenize
from armkit.val.parser import parse, parse_expression, parse_statement


def first(src: str) -> ast.Stmt:
    return parse(src).programs[0].body[0]


def test_tokens_case_comments_and_dash_names() -> None:
    toks = tokenize("move Pick-Up ; a comment\n  appro p1, 50")
    assert [(t.kind, t.value, t.line, t.col) for t in toks] == [
        ("NAME", "MOVE", 1, 1), ("NAME", "PICK-UP", 1, 6), ("NEWLINE", "\n", 1, 25),
        ("NAME", "APPRO", 2, 3), ("NAME", "P1", 2, 9), ("OP", ",", 2, 11),
        ("NUMBER", 50.0, 2, 13), ("NEWLINE", "\n", 2, 15), ("EOF", "", 2, 15)]


def test_subtraction_needs_spaces() -> None:
    e = parse_expression("N-1")
    assert isinstance(e, ast.Name) and e.name == "N-1"
    e = parse_expression("N - 1")
    assert isinstance(e, ast.Binary) and e.op == "-"


def test_precedence() -> None:
    e = parse_expression("1 + 2 * 3 ^ 2 > 4 AND NOT 0")
    assert isinstance(e, ast.Binary) and e.op == "AND"
    left = e.left
    assert isinstance(left, ast.Binary) and left.op == ">"
    assert isinstance(left.left, ast.Binary) and left.left.op == "+"
    mul = left.left.right
    assert isinstance(mul, ast.Binary) and mul.op == "*"
    assert isinstance(mul.right, ast.Binary) and mul.right.op == "^"


def test_compound_is_left_to_right() -> None:
    e = parse_expression("A:B:C")
    assert isinstance(e, ast.Compound) and isinstance(e.left, ast.Compound)
    assert isinstance(e.right, ast.Name) and e.right.name == "C"


def test_nodes_know_line_and_column() -> None:
    mod = parse(".PROGRAM T\n  SET P = SHIFT(A BY 1, 2, 3)\n  APPRO P, 50\n.END\n")
    s0, s1 = mod.programs[0].body
    assert (s0.line, s0.col) == (2, 3)
    assert isinstance(s0, ast.Assign) and isinstance(s0.expr, ast.Shift)
    assert (s0.expr.line, s0.expr.col) == (2, 11)
    assert (s0.expr.loc.line, s0.expr.loc.col) == (2, 17)
    assert isinstance(s1, ast.Motion) and (s1.args[0].line, s1.args[0].col) == (3, 12)
    assert s1.text == "APPRO P, 50"


def test_several_programs_and_labels() -> None:
    mod = parse(".PROGRAM A\n10 CALL B\nLOOP: GOTO 10\n.END\n.program b\n TYPE 'b'\n.end\n")
    assert [p.name for p in mod.programs] == ["A", "B"]
    body = mod.programs[0].body
    assert isinstance(body[0], ast.Label) and body[0].name == "10"
    assert isinstance(body[2], ast.Label) and body[2].name == "LOOP"
    assert isinstance(body[3], ast.Goto) and body[3].label == "10"


def test_notes_forms() -> None:
    assert isinstance(first("MOVE Z (-50)"), ast.AxisMove)
    s = first("DMOVE (J1, J2, J3) (10, 20, 30)")
    assert isinstance(s, ast.DMove) and s.joints == (1, 2, 3) and len(s.deltas) == 3
    s = first("DMOVE (J4, 5)")
    assert isinstance(s, ast.DMove) and s.joints == (4,)
    s = first("SIGNAL 4, ON")
    assert isinstance(s, ast.Signal) and s.items[0][1] is True
    s = first("SIGNAL 4, OFF")
    assert isinstance(s, ast.Signal) and s.items[0][1] is False
    s = first("WAIT 13, ON")
    assert isinstance(s, ast.Wait) and s.items[0][1] is True
    s = first("CLOSE 50 MM")
    assert isinstance(s, ast.Hand) and s.unit == "MM"
    s = first("CLOSE 5 LB")
    assert isinstance(s, ast.Hand) and s.unit == "LB"
    s = first("OPERATE TOOL (SPEED 300 RPM)")
    assert isinstance(s, ast.Operate)
    s = first("SPEED 2 IPS")
    assert isinstance(s, ast.Speed) and s.unit == "IPS"
    s = first("DEFINE PATH 1 = PATH(P1, P2, P3)")
    assert isinstance(s, ast.Assign) and s.name == "PATH1"
    s = first("MOVE ROUTE: FRAME 1")
    assert isinstance(s, ast.Motion) and isinstance(s.target, ast.Compound)
    assert isinstance(s.target.right, ast.Name) and s.target.right.name == "FRAME1"
    s = first("REACT 16, SAFETY")
    assert isinstance(s, ast.React) and s.program == "SAFETY"
    s = first("BRANCH PICK\nMOVE INTER\nEND BRANCH")
    assert isinstance(s, ast.Branch) and s.name == "PICK" and len(s.body) == 1


def test_block_structures() -> None:
    src = """
IF N > 1 THEN
  TYPE "a"
ELSE
  TYPE "b"
END
DO
  N = N + 1
UNTIL N >= 3
WHILE N > 0 DO
  N = N - 1
END
FOR I = 1 TO 10 STEP 2
  TYPE I
END
"""
    body = parse(src).programs[0].body
    assert [type(s).__name__ for s in body] == ["IfBlock", "DoUntil", "While", "For"]
    assert len(body[0].then) == 1 and len(body[0].orelse) == 1  # type: ignore[attr-defined]


def test_monitor_line_and_expression_helpers() -> None:
    assert isinstance(parse_statement("HERE #A")[0], ast.Here)
    with pytest.raises(ValError, match="one instruction per line"):
        parse_statement("TYPE 1\nTYPE 2")


# Every syntax error: (source, line, col, message fragment)
SYNTAX_ERRORS = [
    ("APPRO P1", 1, 9, "APPRO needs a distance after the location"),
    ("APPROS P1", 1, 10, "APPROS needs a distance after the location"),
    ("APPRO P1,", 1, 10, "APPRO needs a distance (mm) after the comma"),
    ("MOVE", 1, 5, "MOVE needs a location"),
    ("MOVE P1 VIA", 1, 12, "needs a location after VIA"),
    ("MOVE P1 P2", 1, 9, "after the MOVE instruction"),
    ("DEPART", 1, 7, "DEPART needs a distance in mm"),
    ("DRAW 1, 2, 3, 4", 1, 15, "DRAW takes at most three distances"),
    ("DMOVE J1, 10", 1, 7, "DMOVE (J1, change)"),
    ("DMOVE (J1, J2) (1)", 1, 1, "names 2 joints but gives 1 changes"),
    ("DMOVE (J1, 2, 3)", 1, 1, "needs one joint and one change"),
    ("DMOVE (X, 10)", 1, 8, "expected a joint such as J1"),
    ("DRIVE 1, 2", 1, 1, "DRIVE needs three values"),
    ("SPEED", 1, 6, "SPEED needs a value"),
    ("ACCEL 1, 2, 3", 1, 13, "ACCEL takes acceleration[, deceleration]"),
    ("BASE 1, 2", 1, 1, "BASE needs a transformation or dx, dy, dz"),
    ("CLOSE 50", 1, 9, "say MM (finger gap) or LB (grip force)"),
    ("OPERATE TOOL 300", 1, 14, "OPERATE TOOL (SPEED n RPM)"),
    ("OPERATE (SPEED 3 RPM)", 1, 9, "expected TOOL"),
    ("SIGNAL", 1, 7, "SIGNAL needs a signal number"),
    ("WAIT 12, MAYBE", 1, 10, "expected ON or OFF"),
    ("REACT 16", 1, 9, "REACT needs a program name after the input number"),
    ("REACT 16, 3", 1, 11, "needs the name of the program to call"),
    ("IFSIG 1, 2", 1, 11, "IFSIG signals needs THEN label"),
    ("GOTO", 1, 5, "GOTO needs a label"),
    ("IF N > 1", 1, 9, "IF condition needs THEN"),
    ("IF N > 1 THEN\nTYPE 1", 1, 1, "IF (opened here) needs END"),
    ("IF N THEN\nELSE\nTYPE 1", 2, 1, "IF ... ELSE (opened here) needs END"),
    ("DO\nTYPE 1", 1, 1, "DO (opened here) needs UNTIL"),
    ("WHILE N\nTYPE 1", 1, 1, "WHILE (opened here) needs END"),
    ("FOR I = 1 TO\nEND", 1, 13, "FOR ... TO needs a stop value"),
    ("FOR I 1 TO 3\nEND", 1, 7, "FOR variable = start TO stop"),
    ("FOR I = 1, 3\nEND", 1, 10, "expected TO"),
    ("BRANCH PICK\nMOVE A", 1, 1, "BRANCH PICK (opened here) needs END BRANCH"),
    ("END BRANCH", 1, 1, "END BRANCH without BRANCH"),
    ("END", 1, 1, "END without an open IF, WHILE or FOR"),
    ("ELSE", 1, 1, "ELSE without IF"),
    ("UNTIL X", 1, 1, "UNTIL without DO"),
    ("CALL", 1, 5, "CALL needs a program or branch name"),
    ("SET = 3", 1, 5, "SET needs a name"),
    ("SET P TRANS(1)", 1, 7, "SET P = value"),
    ("SETI N", 1, 7, "SETI N = value"),
    ("HERE", 1, 5, "HERE needs a location name"),
    ("FROB 3", 1, 1, "unknown instruction 'FROB'"),
    ("X 3", 1, 1, "unknown instruction 'X'"),
    ("X + 3", 1, 3, "expected '=' after 'X'"),
    ("TYPE (1 + 2", 1, 12, "unbalanced parentheses"),
    ("TYPE 1 +", 1, 9, "expected an expression after '+'"),
    ("TYPE @", 1, 6, "unexpected character '@'"),
    ("TYPE \"open", 1, 6, "a string is not closed"),
    ("10.5 TYPE 1", 1, 1, "a line label must be a whole number"),
    ("SET P = SHIFT(A 1, 2, 3)", 1, 17, "SHIFT(location BY dx, dy, dz)"),
    (".PROGRAM A\nTYPE 1", 1, 1, ".PROGRAM A (opened here) needs .END"),
    (".PROGRAM A\n.END\nTYPE 1", 3, 1, "expected .PROGRAM name"),
    ("TYPE 1\n.PROGRAM A\n.END", 2, 1, "put every instruction inside .PROGRAM"),
    (".PROGRAM A\n.END\n.PROGRAM a\n.END", 3, 10, "program A is defined twice"),
    (".PROGRAM\n.END", 1, 9, ".PROGRAM needs a name"),
    ("THEN", 1, 1, "THEN cannot start an instruction"),
    ("= 3", 1, 1, "expected an instruction"),
]


@pytest.mark.parametrize("src,line,col,msg", SYNTAX_ERRORS)
def test_syntax_errors(src: str, line: int, col: int, msg: str) -> None:
    with pytest.raises(ValError) as exc:
        parse(src)
    e = exc.value
    assert msg in e.reason, e.reason
    assert (e.line, e.column) == (line, col), str(e)
    assert str(e).startswith(f"line {line}, col {col}: ")


# Compile errors: types of expressions and labels
COMPILE_ERRORS = [
    ("MOVE 3", 1, 6, "MOVE needs a location, got a number"),
    ("MOVES \"here\"", 1, 7, "MOVES needs a location, got a string"),
    ("APPRO P, P2:P3", 1, 10, "APPRO's distance needs a number, got a location"),
    ("DEPART #SAFE", 1, 8, "but #SAFE is a precision point"),
    ("DELAY TRANS(1)", 1, 7, "but TRANS(...) is a location"),
    ("SET P = SIN(3)", 1, 9, "but SIN(...) is a number"),
    ("TYPE FOO(1)", 1, 6, "unknown function FOO"),
    ("SET P = FOO(1)", 1, 9, "unknown location function FOO"),
    ("TYPE SIN(1, 2)", 1, 6, "SIN takes 1 argument, got 2"),
    ("SET P = TRANS(1, 2, 3, 4, 5, 6, 7)", 1, 9, "TRANS takes 0 to 6 arguments, got 7"),
    ("SET P = FRAME(A, B)", 1, 9, "FRAME takes 3 arguments, got 2"),
    ("SET P = SHIFT(A BY 1, 2)", 1, 9, "SHIFT needs three offsets"),
    ("GOTO 99", 1, 1, "undefined label 99"),
    ("IF 1 THEN NOWHERE", 1, 1, "undefined label NOWHERE"),
    ("GRASP 10, 20", 1, 1, "undefined label 20"),
    ("10 TYPE 1\n10 TYPE 2", 2, 1, "label 10 is defined twice (first at line 1)"),
    ("BRANCH A\nEND BRANCH\nBRANCH A\nEND BRANCH", 3, 1, "BRANCH A is defined twice"),
    ("FOR I = 1 TO 3 STEP 0\nEND", 1, 21, "FOR ... STEP 0 never ends"),
    ("PROCEED", 1, 1, "PROCEED is a monitor command"),
    ("IF NULL THEN 10\n10 NOP", 1, 4, "but NULL is a location"),
    ("SET P = TRUE", 1, 9, "needs a location, got TRUE"),
]


@pytest.mark.parametrize("src,line,col,msg", COMPILE_ERRORS)
def test_compile_errors(src: str, line: int, col: int, msg: str) -> None:
    with pytest.raises(ValError) as exc:
        compile_module(parse(src))
    e = exc.value
    assert msg in e.reason, e.reason
    assert (e.line, e.column) == (line, col), str(e)


def test_compiled_control_flow_targets() -> None:
    unit = compile_module(parse("N = 0\nWHILE N < 3\n  N = N + 1\nEND\nTYPE N"))
    code = unit.main.code
    kinds = [type(i).__name__ for i in code]
    assert kinds == ["SetReal", "JumpIf", "SetReal", "Jump", "Type"]
    assert code[1].target == 4 and code[1].when is False  # type: ignore[attr-defined]
    assert code[3].target == 1  # type: ignore[attr-defined]


def test_auto_assignment_types() -> None:
    unit = compile_module(parse("SET A = NULL\nB = A\nC = 3\nD = A:B\nE = #P"))
    code = unit.main.code
    assert [type(i).__name__ for i in code] == ["SetLoc", "SetLoc", "SetReal", "SetLoc",
                                                "SetLoc"]
    assert isinstance(code[3].expr, isa.Op) and code[3].expr.op == "COMPOSE"  # type: ignore


def test_docs_table_lists_every_instruction() -> None:
    import re
    from pathlib import Path

    from armkit.val.parser import _Parser

    doc = (Path(__file__).resolve().parents[2] / "docs" / "val.md").read_text()
    rows = "\n".join(ln for ln in doc.splitlines() if ln.startswith("| `"))
    verbs = sorted(k[2:] for k in dir(_Parser) if k.startswith("s_") and k[2:].isupper())
    missing = [v for v in verbs if v not in ("END", "ELSE", "UNTIL")
               and not re.search(rf"`{v}\b", rows)]
    assert not missing, missing
    assert len(verbs) > 50

"""AML lexer and parser: tokens, the syntax tree with positions, syntax errors."""
from __future__ import annotations

import pytest

from armkit.aml import ast as A
from armkit.aml.lexer import tokenize
from armkit.aml.parser import parse
from armkit.errors import AmlError, ValError


def test_tokens_positions_case_comments() -> None:
    toks = tokenize("move(<J1, j2>, <10, 2.5e1>); -- a comment\n  x = 'it''s';")
    kinds = [(t.kind, t.value) for t in toks]
    assert kinds[:4] == [("NAME", "MOVE"), ("OP", "("), ("OP", "<"), ("NAME", "J1")]
    assert ("NUMBER", 25.0) in kinds
    x = next(t for t in toks if t.value == "X")
    assert (x.line, x.col, x.text) == (2, 3, "x")
    s = next(t for t in toks if t.kind == "STRING")
    assert s.value == "it's"
    assert toks[-1].kind == "EOF"
    assert not any(t.value == "COMMENT" or "comment" in str(t.value) for t in toks)


def test_aggregate_brackets_are_single_tokens() -> None:
    ops = [t.value for t in tokenize("<<1, 2>>") if t.kind == "OP"]
    assert ops == ["<", "<", ",", ">", ">"]


@pytest.mark.parametrize("src, line, col, text", [
    ("A = 1 @ 2;", 1, 7, "unexpected character '@'"),
    ("A = 'open;", 1, 5, "string ('...') is not closed"),
])
def test_lexer_errors(src: str, line: int, col: int, text: str) -> None:
    with pytest.raises(AmlError) as e:
        tokenize(src)
    assert (e.value.line, e.value.column) == (line, col)
    assert text in e.value.reason
    assert isinstance(e.value, ValError)


def test_tree_nodes_and_positions() -> None:
    p = parse("P: NEW <1, 2>;\nF: SUBR(A, B);\n  RETURN(A + B);\nEND;\nX = F(1, 2);")
    d, f, x = p.body
    assert isinstance(d, A.Declare) and isinstance(d.value, A.Agg) and len(d.value.items) == 2
    assert isinstance(f, A.Subr) and f.params == ("A", "B") and (f.line, f.col) == (2, 1)
    ret = f.body[0]
    assert isinstance(ret, A.Return) and (ret.line, ret.col) == (3, 3)
    assert isinstance(ret.value, A.Binary) and ret.value.op == "+"
    assert isinstance(x, A.Assign) and isinstance(x.value, A.Call) and x.value.name == "F"


def test_precedence() -> None:
    e = parse("X = 1 + 2 * 3 ** 2 EQ 19 AND NOT 0;").body[0].value
    assert isinstance(e, A.Binary) and e.op == "AND"
    cmp = e.left
    assert cmp.op == "EQ" and cmp.left.op == "+" and cmp.left.right.op == "*"
    assert cmp.left.right.right.op == "**"
    assert isinstance(e.right, A.Unary) and e.right.op == "NOT"
    assert parse("X = A = B;").body[0].value.op == "EQ"        # '=' in a value is EQ


def test_if_else_without_semicolon_and_blocks() -> None:
    p = parse("IF A GT 1 THEN B = 1 ELSE B = 2;\nIF A THEN BEGIN B = 3; C = 4; END;\n"
              "WHILE A LT 3 DO A = A + 1;\nREPEAT A = A - 1; UNTIL A LE 0;")
    i, j, w, r = p.body
    assert isinstance(i, A.If) and isinstance(i.else_, A.Assign)
    assert isinstance(j.then, A.Block) and len(j.then.body) == 2 and j.else_ is None
    assert isinstance(w, A.While) and isinstance(r, A.Repeat) and r.cond.op == "LE"


def test_frames_in_the_notes_forms() -> None:
    a = parse("B: NEW FRAME<<1, 2, 3>> EULER ROT(<0, 0, 90>);").body[0].value
    assert isinstance(a, A.FrameLit) and isinstance(a.rotation, A.EulerRot)
    b = parse("F: NEW DOT(B, <<1, 2, 3>> EULER ROT(<0, 0, 90>));").body[0].value
    assert isinstance(b.args[1], A.FrameLit)
    c = parse("F: NEW FRAME(<<1, 2, 3>>, EULER ROT(<1, 2, 3>));").body[0].value
    assert isinstance(c, A.Call) and isinstance(c.args[1], A.EulerRot)


def test_conditional_value_and_subref() -> None:
    e = parse("R = IF Q LE 1 THEN 'NO' ELSE 'YES';").body[0].value
    assert isinstance(e, A.IfExpr) and e.then.value == "NO"
    a = parse("M: NEW APPLY($MONITOR, <<SLP, SRP>, 1, 0, 5>);").body[0].value
    assert isinstance(a.args[0], A.SubRef) and a.args[0].name == "MONITOR"


@pytest.mark.parametrize("src, line, col, text", [
    ("MOVE(J1, 10)", 1, 13, "expected ';' after the statement, got the end of the program"),
    ("MOVE(J1 10);", 1, 9, "expected ',' or ')' in the argument list, got '10'"),
    ("X = <1, 2;", 1, 10, "expected ',' or '>' in the aggregate"),
    ("X = 1 < 2;", 1, 7, "expected ';' after the statement, got '<'"),
    ("IF X THEN", 1, 10, "expected a statement, got the end of the program"),
    ("IF X Y = 1;", 1, 6, "expected THEN after IF's condition, got 'Y'"),
    ("S: SUBR(A, A); END;", 1, 12, "parameter A is named twice"),
    ("S: SUBR(A); RETURN(A);", 1, 23, "expected END, got the end of the program"),
    ("S: SUBR; T: SUBR; END; END;", 1, 13, "a SUBR is defined at the top level"),
    ("END;", 1, 1, "END without a matching BEGIN or SUBR"),
    ("ELSE X = 1;", 1, 1, "ELSE without a matching IF ... THEN"),
    ("X: OLD 1;", 1, 4, "expected SUBR or NEW after 'X:', got 'OLD'"),
    ("NEW = 1;", 1, 1, "NEW is a reserved word"),
    ("X = IF A THEN 1;", 1, 16, "expected ELSE: a conditional value needs both branches"),
    ("X = EULER(1);", 1, 10, "expected ROT after EULER"),
    ("X = EULER ROT(1, 2);", 1, 5, "EULER ROT takes one aggregate"),
    ("X = $1;", 1, 6, "expected a subroutine name after '$'"),
    ("MOVE;\n  FOO BAR;", 2, 7, "expected '(' or ';' after FOO (a call)"),
    ("X = (1 + 2;", 1, 11, "expected ')'"),
])
def test_syntax_errors(src: str, line: int, col: int, text: str) -> None:
    with pytest.raises(AmlError) as e:
        parse(src)
    assert text in e.value.reason, e.value.reason
    assert (e.value.line, e.value.column) == (line, col), str(e.value)
    assert str(e.value).startswith(f"line {line}, col {col}: ")


@pytest.mark.parametrize("src", [
    "X = " + "(" * 500 + "1" + ")" * 500 + ";",
    "X = " + "- " * 500 + "1;",
    "X = " + "<" * 300 + "1" + ">" * 300 + ";",
    "IF 1 THEN " * 300 + "X = 1;",
])
def test_deep_nesting_is_an_error_not_a_crash(src: str) -> None:
    with pytest.raises(AmlError, match="nesting deeper than 40 levels"):
        parse(src)

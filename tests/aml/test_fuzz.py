"""Fuzzing: random, generated and mutated programs give a result or an AmlError, never any
other exception (seeded, derandomized)."""
from __future__ import annotations

from pathlib import Path

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from armkit import aml
from armkit.errors import AmlError
from armkit.program.result import RunResult

ROOT = Path(__file__).resolve().parents[2]
CELL = str(ROOT / "examples" / "cells" / "peg_in_hole.yaml")
PEG = (ROOT / "examples" / "aml" / "peg_in_hole.aml").read_text()
LIMITS = {"max_instructions": 3000, "max_time": 60.0}
SETTINGS = settings(derandomize=True, max_examples=100, deadline=None, database=None,
                    suppress_health_check=list(HealthCheck))


SEEN: dict[str, int] = {"checked": 0, "ran": 0, "faulted": 0}


def outcome(src: str, **kw: object) -> None:
    try:
        r = aml.run(src, **LIMITS, **kw)  # type: ignore[arg-type]
    except AmlError as e:
        assert e.line >= 0 and e.reason
        SEEN["checked"] += 1
        return
    assert isinstance(r, RunResult)
    SEEN["ran" if r.ok else "faulted"] += 1
    if not r.ok:
        assert isinstance(r.error, AmlError)


WORDS = ["MOVE", "DMOVE", "IF", "THEN", "ELSE", "BEGIN", "END", "WHILE", "DO", "REPEAT",
         "UNTIL", "RETURN", "SUBR", "NEW", "FRAME", "EULER", "ROT", "DOT", "MONITOR", "APPLY",
         "QMONITOR", "QPOSITION", "QFORCE", "GRIPPER", "J1", "J2", "J9", "X", "Y", "Z", "SLP",
         "SRT", "EQ", "LT", "AND", "NOT", "DISPLAY", "DELAY", "SPEED", "F", "A", "P", "XYZ",
         "0", "1", "-3", "1e9", "90", "'NO HOLE'", "<", ">", "(", ")", ",", ";", ":", "=", "+",
         "-", "*", "/", "**", "$", "--", "\n"]


@settings(SETTINGS, max_examples=300)
@given(st.lists(st.sampled_from(WORDS), min_size=1, max_size=30))
def test_token_soup(tokens: list[str]) -> None:
    outcome(" ".join(tokens))


def _expr(depth: int) -> st.SearchStrategy[str]:
    leaf = st.one_of(st.integers(-400, 400).map(str), st.sampled_from(
        ["A", "B", "P(1)", "QPOSITION(J1)", "QPOSITION(GRIPPER)", "QFORCE(SLP)", "PI",
         "QMONITOR(M)", "'S'"]))
    if depth == 0:
        return leaf
    sub = _expr(depth - 1)
    return st.one_of(
        leaf,
        st.tuples(sub, st.sampled_from(["+", "-", "*", "/", "EQ", "LT", "AND"]), sub).map(
            lambda t: f"({t[0]} {t[1]} {t[2]})"),
        st.tuples(sub, sub, sub).map(lambda t: f"<{t[0]}, {t[1]}, {t[2]}>"),
        st.tuples(sub, sub, sub).map(lambda t: f"IF {t[0]} THEN {t[1]} ELSE {t[2]}"),
        sub.map(lambda e: f"SIN({e})"),
    )


EXPR = _expr(2)


def _stmt(depth: int) -> st.SearchStrategy[str]:
    simple = st.one_of(
        EXPR.map(lambda e: f"A = {e};"),
        EXPR.map(lambda e: f"MOVE(J{1 + abs(hash(e)) % 6}, {e});"),
        EXPR.map(lambda e: f"DMOVE(<J1, J2>, <{e}, 5>);"),
        EXPR.map(lambda e: f"DMOVE(Z, {e}, M);"),
        EXPR.map(lambda e: f"MOVE(GRIPPER, {e}, M);"),
        EXPR.map(lambda e: f"MOVE(FRAME({e}, EULER ROT(<180, 0, 0>)));"),
        EXPR.map(lambda e: f"MOVE(<X, Y, Z>, {e});"),
        EXPR.map(lambda e: f"DISPLAY({e});"),
        EXPR.map(lambda e: f"B = F({e});"),
        EXPR.map(lambda e: f"M = MONITOR(<SLP, SLT>, 1, 0, {e});"),
        st.just("RETURN;"),
    )
    if depth == 0:
        return simple
    sub = _stmt(depth - 1)
    return st.one_of(
        simple,
        st.tuples(EXPR, sub, sub).map(lambda t: f"IF {t[0]} THEN {t[1]} ELSE {t[2]}"),
        st.tuples(EXPR, sub).map(lambda t: f"WHILE {t[0]} DO {t[1]}"),
        st.lists(sub, max_size=3).map(lambda b: "BEGIN " + " ".join(b) + " END;"),
    )


PRELUDE = ("A: NEW 1; B: NEW 2; P: NEW <600, 150, 320>; M: NEW MONITOR(<SLP>, 1, 0, 10);\n"
           "F: SUBR(V); IF V GT 100 THEN RETURN(V - 100); RETURN(V * 2); END;\n")


@settings(SETTINGS, max_examples=200)
@given(st.lists(_stmt(2), min_size=1, max_size=6))
def test_generated_programs(stmts: list[str]) -> None:
    outcome(PRELUDE + "\n".join(stmts), cell=CELL)


@settings(SETTINGS, max_examples=150)
@given(st.data())
def test_mutated_peg_in_hole(data: st.DataObject) -> None:
    src = PEG
    for _ in range(data.draw(st.integers(1, 3))):
        i = data.draw(st.integers(0, len(src)))
        j = data.draw(st.integers(i, min(len(src), i + 40)))
        op = data.draw(st.sampled_from(["delete", "duplicate", "insert"]))
        if op == "delete":
            src = src[:i] + src[j:]
        elif op == "duplicate":
            src = src[:j] + src[i:j] + src[j:]
        else:
            src = src[:i] + data.draw(st.sampled_from(WORDS)) + src[i:]
    outcome(src, cell=CELL)


def test_the_generators_reach_every_outcome() -> None:
    """The fuzzing above produced compile errors, clean runs and run-time faults."""
    if min(SEEN.values()) == 0:
        test_generated_programs()
        test_mutated_peg_in_hole()
    assert min(SEEN.values()) > 0, SEEN

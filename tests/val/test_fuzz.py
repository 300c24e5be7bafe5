"""Fuzzing: random and mutated programs give a RunResult or a ValError, never anything else."""
from __future__ import annotations

from pathlib import Path

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import armkit.val
from armkit.errors import ValError
from armkit.val.parser import parse

ROOT = Path(__file__).resolve().parents[2]
CELL = {"locations": {"P": [500, 100, 400, 0, 180, 0], "Q": [450, -100, 350, 0, 180, 0],
                      "#SAFE": [0, 90, -90, 0, 0, 0]},
        "inputs": {12: [{"at": 0.5, "on": True}], 13: {"follows": 5, "delay": 0.1}},
        "parts": [{"name": "w", "at": "P"}], "wait_timeout": 2}
EXAMPLES = [(ROOT / "examples" / "val" / f"{n}.val").read_text()
            for n in ("pick_and_place", "chute_to_box", "palletise")]
FUZZ = settings(derandomize=True, max_examples=60, deadline=None,
                suppress_health_check=[HealthCheck.too_slow])


def outcome(src: str) -> str:
    """Run; a ValError (before motion) or a result (ok or a fault) are the only outcomes."""
    try:
        r = armkit.val.run(src, cell=CELL, max_instructions=300, max_time=30)
    except ValError as e:
        assert e.line >= 0 and e.column >= 0 and e.reason
        return "error"
    assert isinstance(r, armkit.val.RunResult)
    if not r.ok:
        assert r.error is not None and r.error.line >= 1 and r.error.reason
    return "ok" if r.ok else "fault"


num = st.one_of(st.integers(-400, 900).map(str),
                st.floats(-1e3, 1e3, allow_nan=False).map(lambda x: f"{x:.3f}"))
name = st.sampled_from(["P", "Q", "R", "N", "#SAFE", "#X", "I", "PICK-UP", "NULL", "HERE"])
loc = st.one_of(name, st.builds(lambda *a: "TRANS(" + ", ".join(a) + ")", num, num, num),
                st.builds(lambda a, b, c, d: f"SHIFT({a} BY {b}, {c}, {d})", name, num, num,
                          num),
                st.builds(lambda a, b: f"{a}:{b}", name, name),
                st.builds(lambda a: f"INVERSE({a})", name))
expr = st.one_of(num, name, st.builds(lambda a, o, b: f"{a} {o} {b}", num,
                                      st.sampled_from(["+", "-", "*", "/", "MOD", "^", "<",
                                                       "==", "AND"]), name),
                 st.builds(lambda f, a: f"{f}({a})",
                           st.sampled_from(["SIN", "COS", "SQRT", "ABS", "INT", "SIG"]), num))
TEMPLATES = [
    (st.tuples(loc), "MOVE {}"), (st.tuples(loc), "MOVES {}"), (st.tuples(loc, num), "APPRO {}, {}"),
    (st.tuples(loc, num), "APPROS {}, {}"), (st.tuples(num), "DEPART {}"),
    (st.tuples(num, num, num), "DRAW {}, {}, {}"), (st.tuples(num), "MOVE Z({})"),
    (st.tuples(st.integers(0, 8), num), "DMOVE (J{}, {})"), (st.tuples(num), "SPEED {}"),
    (st.tuples(num), "DELAY {}"), (st.tuples(st.integers(-14, 14)), "SIGNAL {}"),
    (st.tuples(st.integers(-14, 14)), "WAIT {}"), (st.tuples(name, loc), "SET {} = {}"),
    (st.tuples(name, expr), "{} = {}"), (st.tuples(expr), "TYPE {}"),
    (st.tuples(name), "HERE {}"), (st.tuples(st.integers(1, 30)), "GOTO {}"),
    (st.tuples(expr, st.integers(1, 30)), "IF {} THEN {}"),
    (st.tuples(st.sampled_from(["OPENI", "CLOSEI", "OPEN", "CLOSE", "READY", "ALIGN",
                                "LEFTY", "RIGHTY", "ABOVE", "BELOW", "STOP", "HALT",
                                "RETURN", "CENTER", "RELAX"])), "{}"),
    (st.tuples(num), "CLOSEI {} MM"), (st.tuples(num, st.integers(1, 30)), "GRASP {}, {}"),
    (st.tuples(expr), "WHILE {}\nN = 1\nEND"), (st.tuples(num, num), "FOR I = {} TO {}\nEND"),
    (st.tuples(expr), "DO\nNOP\nUNTIL {}"), (st.tuples(st.integers(1, 30)), "GOSUB {}"),
]
line = st.one_of(*[args.map(lambda a, f=fmt: f.format(*a)) for args, fmt in TEMPLATES])
PREAMBLE = "N = 1\nI = 2\nSET R = P\nHERE #X\n"
program = st.lists(line, min_size=1, max_size=10).map(
    lambda ls: PREAMBLE + "\n".join(f"{10 * (i + 1) if i % 3 == 0 else ''} {x}" for i, x in
                         enumerate(ls)))


@settings(FUZZ, max_examples=100)
@given(program)
def test_random_programs(src: str) -> None:
    outcome(src)


@st.composite
def mutated(draw: st.DrawFn) -> str:
    src = draw(st.sampled_from(EXAMPLES))
    for _ in range(draw(st.integers(1, 4))):
        kind = draw(st.sampled_from(["delete", "insert", "line", "swap", "number"]))
        if not src:
            break
        i = draw(st.integers(0, len(src) - 1))
        if kind == "delete":
            src = src[:i] + src[i + draw(st.integers(1, 8)):]
        elif kind == "insert":
            src = src[:i] + draw(st.sampled_from(list(",:;()=-#.\n\"'*0123 ENDIF"))) + src[i:]
        else:
            lines = src.splitlines()
            j, k = (draw(st.integers(0, len(lines) - 1)) for _ in range(2))
            if kind == "line":
                del lines[j]
            elif kind == "swap":
                lines[j], lines[k] = lines[k], lines[j]
            else:
                lines[j] = lines[j].replace("50", draw(st.sampled_from(["-5000", "0", "1e9"])))
            src = "\n".join(lines)
    return src


@FUZZ
@given(mutated())
def test_mutated_examples(src: str) -> None:
    outcome(src.replace("CHUTE", "P").replace("PALLET", "Q").replace("INTER", "Q")
            .replace("PICK-UP", "P").replace("BOX", "Q").replace("PART", "P"))


@settings(derandomize=True, max_examples=300, deadline=None)
@given(st.text(alphabet=st.sampled_from(list("MOVE APPRO ,:;()=+-*/#.\n\"'0123456789 ")),
               max_size=80) | st.text(max_size=40))
def test_random_text_only_raises_valerror(text: str) -> None:
    try:
        parse(text)
    except ValError as e:
        assert e.reason


def test_deep_nesting_is_a_valerror() -> None:
    try:
        parse("TYPE " + "(" * 2000 + "1" + ")" * 2000)
    except ValError as e:
        assert "nested too deeply" in e.reason
    else:  # pragma: no cover
        raise AssertionError("expected a ValError")

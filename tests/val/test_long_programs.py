"""Issue 14, item 10: the language front ends are linear in the program's size.

Long flat expressions (``1 + 1 + ... + 1``) parse, compile, check and run without any
recursion that grows with their length; real nesting beyond the documented limit is an
error at its place; a runaway loop ends by its instruction budget, after exactly that many
instructions.
"""
from __future__ import annotations

import inspect
import sys
import time

import pytest

from armkit import aml, val
from armkit.aml.parser import MAX_NESTING as AML_MAX_NESTING
from armkit.errors import AmlError, ValError
from armkit.program.machine import DEFAULT_MAX_INSTRUCTIONS
from armkit.val.checker import check_source
from armkit.val.parser import MAX_NESTING


def _sum(n: int, term: str = "1") -> str:
    return " + ".join([term] * n)


class _shallow:
    """Run a block with the recursion limit a little above the current stack depth: any
    recursion that grows with the program's length raises RecursionError in it."""

    def __init__(self, headroom: int = 200) -> None:
        self.headroom = headroom

    def __enter__(self) -> None:
        self.old = sys.getrecursionlimit()
        sys.setrecursionlimit(len(inspect.stack(0)) + self.headroom)

    def __exit__(self, *exc: object) -> None:
        sys.setrecursionlimit(self.old)


@pytest.mark.parametrize("n", [1_000, 10_000, 100_000])
def test_long_sums_compile_and_run(n: int) -> None:
    r = val.run(f"N = {_sum(n)}")
    assert r.ok and r.variables["N"] == float(n)


@pytest.mark.parametrize("n", [1_000, 10_000, 100_000])
def test_long_aml_sums_compile_and_run(n: int) -> None:
    r = aml.run(f"N: NEW {_sum(n)};")
    assert r.ok and r.variables["N"] == float(n)


def test_long_chains_of_every_operator_keep_their_order_and_values() -> None:
    n = 20_000
    src = "\n".join([
        "A = 10 - " + " - ".join(["1"] * n),                # left to right: 10 - n
        "B = " + " * ".join(["1"] * n) + " / 4",
        "C = " + " AND ".join(["1"] * n) + " AND 0",
        "D = " + " OR ".join(["0"] * n) + " OR 1",
        "E = 2 * " + " + ".join(["3 * 2 - 1"] * n),
        "SET L = NULL", "SET M = " + ":".join(["L"] * n),
        "F = DX(M)",
    ])
    r = val.run(src)
    assert r.ok, r.error
    v = r.variables
    assert (v["A"], v["B"], v["C"], v["D"], v["F"]) == (10.0 - n, 0.25, 0.0, 1.0, 0.0)
    assert v["E"] == 2 * 3 * 2 - 1 + (n - 1) * 5


def test_no_recursion_grows_with_the_length() -> None:
    """Parse, compile, check and run 10^4 terms with only 200 frames to spare."""
    vsrc = f"N = {_sum(10_000)}\nSET L = NULL\nSET M = " + ":".join(["L"] * 10_000)
    asrc = f"N: NEW {_sum(10_000)};"
    with _shallow(200):
        unit = check_source(vsrc)
        r = val.run(vsrc)
        ra = aml.run(asrc)
    assert len(unit.main.code) == 3
    assert r.ok and r.variables["N"] == 10_000.0
    assert ra.ok and ra.variables["N"] == 10_000.0


@pytest.mark.parametrize("src, line, col", [
    ("N = " + "(" * 10_000 + "1" + ")" * 10_000, 1, 4 + MAX_NESTING),
    ("N = " + "SIN(" * 10_000 + "1" + ")" * 10_000, 1, 8 + 4 * (MAX_NESTING - 1)),
    ("N = " + "- " * 10_000 + "1", 1, 5 + 2 * (MAX_NESTING - 1)),
    ("N = " + "^".join(["2"] * 10_000), 1, 2 * MAX_NESTING + 4),
    ("IF 1 THEN\n" * 10_000 + "NOP\n" + "END\n" * 10_000, MAX_NESTING, 1),
])
def test_deep_nesting_is_an_error_at_its_place(src: str, line: int, col: int) -> None:
    with pytest.raises(ValError, match=f"nesting deeper than {MAX_NESTING} levels") as e:
        check_source(src)
    assert (e.value.line, e.value.column) == (line, col), str(e.value)


def test_nesting_up_to_the_limit_works_with_the_default_recursion_limit() -> None:
    depth = MAX_NESTING - 2          # the program's body and the assignment take two
    src = "N = " + "ABS(" * (depth // 2) + "(1 + 1)" + ")" * (depth // 2)
    assert val.run(src).variables["N"] == 2.0
    r = val.run("N = " + "(" * (MAX_NESTING - 1) + "7" + ")" * (MAX_NESTING - 1))
    assert r.variables["N"] == 7.0


def test_deep_aml_nesting_is_an_error_at_its_place() -> None:
    with pytest.raises(AmlError, match=f"nesting deeper than {AML_MAX_NESTING} levels") as e:
        aml.run("N: NEW " + "(" * 10_000 + "1" + ")" * 10_000 + ";")
    assert e.value.line == 1 and e.value.column > 0
    with pytest.raises(AmlError, match="nesting deeper than"):
        aml.run("N: NEW " + "2 ** " * 10_000 + "1;")


def test_long_lines_are_linear() -> None:
    """A line of 10^6 characters (string, comment) and a line of 10^5 statements (AML)."""
    t0 = time.process_time()
    assert val.run('TYPE "' + "x" * 1_000_000 + '"').ok
    assert val.run("NOP ; " + "x" * 1_000_000).ok
    assert aml.run("X: NEW 0; " + "X = X + 1; " * 20_000).variables["X"] == 20_000.0
    assert time.process_time() - t0 < 30   # quadratic steps took minutes


def test_a_runaway_loop_stops_after_exactly_its_budget() -> None:
    for budget in (1, 7, 5_000):
        r = val.run("10 GOTO 10", max_instructions=budget)
        assert not r.ok and r.instructions == budget
        assert r.error.kind == "error" and r.error.line == 1
        assert r.error.reason == (f"instruction budget of {budget} exceeded: a runaway "
                                  "loop? (raise max_instructions if the program needs more)")
    assert val.run("N = 1\nN = 2", max_instructions=2).ok     # exactly the budget: fine
    ra = aml.run("WHILE 1 DO X = 1;", max_instructions=1000)
    assert not ra.ok and ra.instructions == 1000


def test_the_default_budget_ends_a_runaway_loop() -> None:
    r = val.run("10 GOTO 10")
    assert not r.ok and r.instructions == DEFAULT_MAX_INSTRUCTIONS == 1_000_000
    assert "instruction budget of 1000000 exceeded" in r.error.reason

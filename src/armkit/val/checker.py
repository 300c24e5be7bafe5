"""VAL's checks before motion: parse (syntax), compile (types of expressions, labels), then
the language-neutral checks of the compiled code (:func:`armkit.program.checker.check_unit`).

>>> check_source("MOVE PICK")
Traceback (most recent call last):
...
armkit.errors.ValError: line 1, col 6: undefined location PICK
>>> unit = check_source("MOVE PICK", locations={"PICK"})
>>> unit.main.code[0].target.name
'PICK'
"""
from __future__ import annotations

from collections.abc import Iterable
from typing import Any

from armkit.program import isa
from armkit.program.checker import check_unit
from armkit.program.gc_pause import paused_gc
from armkit.val.compiler import compile_module
from armkit.val.parser import parse

__all__ = ["check_source"]

def check_source(source: str, *, locations: Iterable[str] = (), reals: Iterable[str] = (),
                 robot: Any = None, max_gap: float | None = None) -> isa.Unit:
    """Parse, compile and check VAL source; returns the compiled :class:`isa.Unit`.

    Raises
    ------
    ValError
        The first problem found, with its line and column.
    """
    locs = {str(n).upper() for n in locations}
    with paused_gc():        # a long program is a big tree of small records, no cycles
        unit = compile_module(parse(source), locs)
        return check_unit(unit, locations=locs, reals=reals, robot=robot, max_gap=max_gap)

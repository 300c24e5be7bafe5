"""Static types and compile-time values of the AML compiler.

AML is dynamically typed; armkit gives every variable, parameter and subroutine result one
type, found from its first assignment (or first call), so that a misuse is an error before
the robot moves. The types: ``NUM`` (a number), ``STR`` (a string), ``FRAME`` (a
transformation), ``MON`` (a force monitor), ``SUB`` (``$NAME``, only for ``APPLY``) and
aggregates: a tuple of the element types.

>>> type_name((NUM, NUM, (NUM, STR)))
'an aggregate <number, number, <number, string>>'
>>> [s for s, k in leaf_slots((NUM, FRAME), "P")]
['P[1]', 'P[2]']
"""
from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass, field
from typing import Any

from armkit.program import isa

__all__ = ["FRAME", "MON", "NUM", "STR", "SUB", "V", "Var", "kind_of", "leaf_slots",
           "type_name"]

NUM, STR, FRAME, MON, SUB = "num", "str", "frame", "mon", "sub"
_NAMES = {NUM: "number", STR: "string", FRAME: "frame", MON: "monitor", SUB: "subroutine"}

Type = Any    # a str above or a tuple of types


def type_name(t: Type, article: bool = True) -> str:
    """English for a type ('a number', 'an aggregate <number, frame>')."""
    if isinstance(t, tuple):
        inner = ", ".join(type_name(x, False) for x in t)
        return f"an aggregate <{inner}>" if article else f"<{inner}>"
    n = _NAMES[t]
    return (("an " if n[0] in "aeiou" else "a ") + n) if article else n


def kind_of(t: Type) -> str:
    """Where a leaf of type t lives in the machine: "num" (numbers and strings), "loc"
    (frames) or "mon" (monitors)."""
    return {NUM: "num", STR: "num", FRAME: "loc", MON: "mon"}[t]


def leaf_slots(t: Type, base: str) -> Iterator[tuple[str, Type]]:
    """(slot name, leaf type) of every leaf of a value of type t stored under ``base``;
    strings are hidden (``%`` prefix) because the machine keeps them as numbers."""
    if isinstance(t, tuple):
        for i, x in enumerate(t):
            yield from leaf_slots(x, f"{base}[{i + 1}]")
    elif t == STR and not base.startswith("%"):
        yield "%" + base, t
    else:
        yield base, t


@dataclass(frozen=True)
class V:
    """A compiled value: an instruction-set expression (numbers, strings as their number
    in the string table, frames), a monitor's slot, or the items of an aggregate."""

    type: Type
    expr: isa.Expr | None = None
    slot: str = ""
    items: tuple[V, ...] = ()
    sub: str = ""

    def leaves(self) -> list[V]:
        """The scalar values in order (an aggregate flattened)."""
        if isinstance(self.type, tuple):
            return [x for it in self.items for x in it.leaves()]
        return [self]


@dataclass
class Var:
    """A variable: its type and the machine slots of its leaves."""

    name: str
    type: Type
    base: str
    line: int = 0
    slots: list[tuple[str, Type]] = field(default_factory=list)

    def __post_init__(self) -> None:
        self.slots = list(leaf_slots(self.type, self.base))

    def value(self, line: int, col: int) -> V:
        """The variable as a compiled value."""
        it = iter(self.slots)
        return _build(self.type, it, line, col)


def _build(t: Type, it: Iterator[tuple[str, Type]], line: int, col: int) -> V:
    if isinstance(t, tuple):
        return V(t, items=tuple(_build(x, it, line, col) for x in t))
    slot, _ = next(it)
    if t == MON:
        return V(t, slot=slot)
    if t == FRAME:
        return V(t, isa.Loc(line, col, slot))
    return V(t, isa.Real(line, col, slot))

"""AML syntax tree: what :mod:`armkit.aml.parser` builds. Every node knows its ``line``
and ``col`` (1-based, where its first token starts).

These nodes describe AML's *syntax*; :mod:`armkit.aml.compiler` turns them into the
language-neutral instruction set :mod:`armkit.program.isa` that VAL compiles to.

>>> from armkit.aml.parser import parse
>>> s = parse("MOVE(GRIPPER, 40);").body[0]
>>> type(s).__name__, s.call.name, s.line, s.col
('CallStmt', 'MOVE', 1, 1)
"""
from __future__ import annotations

from dataclasses import dataclass

__all__ = [
    "Agg", "Assign", "Binary", "Block", "Call", "CallStmt", "Declare", "EulerRot", "Expr",
    "FrameLit", "If", "IfExpr", "Name", "Node", "Num", "Program", "Repeat", "Return",
    "Stmt", "Str", "SubRef", "Subr", "Unary", "While",
]


@dataclass(frozen=True)
class Node:
    line: int
    col: int


# --------------------------------------------------------------------------- expressions
@dataclass(frozen=True)
class Expr(Node):
    pass


@dataclass(frozen=True)
class Num(Expr):
    value: float


@dataclass(frozen=True)
class Str(Expr):
    value: str


@dataclass(frozen=True)
class Name(Expr):
    name: str


@dataclass(frozen=True)
class Call(Expr):
    """``NAME(args)``: a built-in, a subroutine, or an element of an aggregate variable."""

    name: str
    args: tuple[Expr, ...]


@dataclass(frozen=True)
class Agg(Expr):
    """An aggregate ``<a, b, c>``."""

    items: tuple[Expr, ...]


@dataclass(frozen=True)
class Unary(Expr):
    op: str          # "-" or "NOT"
    operand: Expr


@dataclass(frozen=True)
class Binary(Expr):
    """``+ - * / **``, comparisons ``EQ NE LT LE GT GE`` (``=`` is EQ), ``AND OR``."""

    op: str
    left: Expr
    right: Expr


@dataclass(frozen=True)
class IfExpr(Expr):
    """``IF cond THEN a ELSE b`` as a value."""

    cond: Expr
    then: Expr
    else_: Expr


@dataclass(frozen=True)
class SubRef(Expr):
    """``$NAME``: a subroutine as a value (for ``APPLY``)."""

    name: str


@dataclass(frozen=True)
class EulerRot(Expr):
    """``EULER ROT(<rx, ry, rz>)``: a rotation, degrees (R = Rz(rz) Ry(ry) Rx(rx))."""

    angles: Expr


@dataclass(frozen=True)
class FrameLit(Expr):
    """The notes' ``FRAME <<x, y, z>> EULER ROT(<...>)`` and ``<<x, y, z>> EULER ROT(...)``."""

    position: Expr
    rotation: Expr | None


# ---------------------------------------------------------------------------- statements
@dataclass(frozen=True)
class Stmt(Node):
    pass


@dataclass(frozen=True)
class Declare(Stmt):
    """``NAME: NEW expr;`` (``STATIC`` is read the same way)."""

    name: str
    value: Expr


@dataclass(frozen=True)
class Assign(Stmt):
    name: str
    value: Expr


@dataclass(frozen=True)
class CallStmt(Stmt):
    call: Call


@dataclass(frozen=True)
class If(Stmt):
    cond: Expr
    then: Stmt
    else_: Stmt | None


@dataclass(frozen=True)
class Block(Stmt):
    """``BEGIN ... END;``"""

    body: tuple[Stmt, ...]


@dataclass(frozen=True)
class While(Stmt):
    cond: Expr
    body: Stmt


@dataclass(frozen=True)
class Repeat(Stmt):
    body: tuple[Stmt, ...]
    cond: Expr


@dataclass(frozen=True)
class Return(Stmt):
    value: Expr | None


@dataclass(frozen=True)
class Subr(Stmt):
    """``NAME: SUBR(params); body END;``"""

    name: str
    params: tuple[str, ...]
    body: tuple[Stmt, ...]


@dataclass(frozen=True)
class Program(Node):
    """A source file: its statements in order (subroutine definitions among them)."""

    body: tuple[Stmt, ...]
    source: str = ""

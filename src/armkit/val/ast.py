"""VAL syntax tree: what the parser builds. Every node knows its ``line`` and ``col``
(1-based, where its first token starts).

These nodes describe VAL's *syntax*. What the interpreter runs is the language-neutral
instruction set of :mod:`armkit.program.isa`, produced from this tree by
:mod:`armkit.val.compiler`.

>>> from armkit.val.parser import parse
>>> mod = parse("MOVE P1")
>>> stmt = mod.programs[0].body[0]
>>> type(stmt).__name__, stmt.verb, stmt.target.name, stmt.line, stmt.col
('Motion', 'MOVE', 'P1', 1, 1)
"""
from __future__ import annotations

from dataclasses import dataclass

__all__ = [
    "Accel",
    "Assign",
    "AxisMove",
    "Base",
    "Binary",
    "Branch",
    "Call",
    "CallProg",
    "Compound",
    "Config",
    "DMove",
    "DoUntil",
    "Drive",
    "Expr",
    "For",
    "Gosub",
    "Goto",
    "Grasp",
    "Hand",
    "Here",
    "IfBlock",
    "IfGoto",
    "IfSig",
    "Ignore",
    "Label",
    "Module",
    "Motion",
    "Name",
    "Node",
    "Num",
    "Operate",
    "PName",
    "Program",
    "React",
    "Return",
    "Shift",
    "Signal",
    "Simple",
    "Speed",
    "Stmt",
    "Str",
    "Tool",
    "TypeOut",
    "Unary",
    "Wait",
    "While",
]


@dataclass(frozen=True)
class Node:
    """Base of every syntax node."""

    line: int
    col: int


# ------------------------------------------------------------------ expressions
@dataclass(frozen=True)
class Expr(Node):
    """Base of expressions (numbers, names, locations)."""


@dataclass(frozen=True)
class Num(Expr):
    value: float


@dataclass(frozen=True)
class Str(Expr):
    value: str


@dataclass(frozen=True)
class Name(Expr):
    """A name: a real variable or a transformation/path, depending on context."""

    name: str


@dataclass(frozen=True)
class PName(Expr):
    """A precision-point name, ``#name`` (stored with the ``#``)."""

    name: str


@dataclass(frozen=True)
class Call(Expr):
    """``NAME(arg, ...)``: a function (SIN, TRANS, FRAME, POINT, PATH, SIG, ...)."""

    name: str
    args: tuple[Expr, ...]


@dataclass(frozen=True)
class Shift(Expr):
    """``SHIFT(loc BY dx, dy, dz)``."""

    loc: Expr
    offsets: tuple[Expr, ...]


@dataclass(frozen=True)
class Unary(Expr):
    op: str
    operand: Expr


@dataclass(frozen=True)
class Binary(Expr):
    op: str
    left: Expr
    right: Expr


@dataclass(frozen=True)
class Compound(Expr):
    """``a:b``: b expressed in a (``T_a . T_b``)."""

    left: Expr
    right: Expr


# ------------------------------------------------------------------- statements
@dataclass(frozen=True)
class Stmt(Node):
    """Base of statements. ``text`` is the instruction's source line (for the log)."""

    text: str


@dataclass(frozen=True)
class Label(Stmt):
    name: str


@dataclass(frozen=True)
class Motion(Stmt):
    """MOVE, MOVES, APPRO, APPROS, DEPART, DEPARTS, DRAW, READY, ALIGN, DELAY."""

    verb: str
    target: Expr | None = None
    via: Expr | None = None
    args: tuple[Expr, ...] = ()


@dataclass(frozen=True)
class AxisMove(Stmt):
    """The notes' ``MOVE Z(-50)``: a straight move along a world axis."""

    axis: str
    distance: Expr


@dataclass(frozen=True)
class DMove(Stmt):
    joints: tuple[int, ...]
    deltas: tuple[Expr, ...]


@dataclass(frozen=True)
class Drive(Stmt):
    joint: Expr
    change: Expr
    speed: Expr


@dataclass(frozen=True)
class Speed(Stmt):
    value: Expr
    unit: str          # "%", "IPS" or "MMPS"
    always: bool


@dataclass(frozen=True)
class Accel(Stmt):
    accel: Expr
    decel: Expr | None


@dataclass(frozen=True)
class Config(Stmt):
    label: str         # LEFTY, RIGHTY, ABOVE, BELOW, FLIP, NOFLIP


@dataclass(frozen=True)
class Tool(Stmt):
    loc: Expr | None


@dataclass(frozen=True)
class Base(Stmt):
    args: tuple[Expr, ...]   # one location, or dx, dy, dz[, z rotation]


@dataclass(frozen=True)
class Hand(Stmt):
    """OPEN, OPENI, CLOSE, CLOSEI (optionally ``n MM`` or ``n LB``), CENTER, RELAX."""

    verb: str
    amount: Expr | None = None
    unit: str = ""     # "", "MM" or "LB"


@dataclass(frozen=True)
class Grasp(Stmt):
    width: Expr
    label: str | None


@dataclass(frozen=True)
class Operate(Stmt):
    rpm: Expr


@dataclass(frozen=True)
class Signal(Stmt):
    """``SIGNAL n, -m`` or ``SIGNAL n, ON``: (channel expression, explicit state or None)."""

    items: tuple[tuple[Expr, bool | None], ...]


@dataclass(frozen=True)
class Wait(Stmt):
    """``WAIT n``, ``WAIT n, ON|OFF`` (items) or ``WAIT condition`` (cond)."""

    items: tuple[tuple[Expr, bool | None], ...] = ()
    cond: Expr | None = None


@dataclass(frozen=True)
class React(Stmt):
    signal: Expr
    program: str
    immediate: bool


@dataclass(frozen=True)
class Ignore(Stmt):
    signal: Expr


@dataclass(frozen=True)
class IfSig(Stmt):
    items: tuple[tuple[Expr, bool | None], ...]
    label: str


@dataclass(frozen=True)
class Goto(Stmt):
    label: str


@dataclass(frozen=True)
class IfGoto(Stmt):
    cond: Expr
    label: str


@dataclass(frozen=True)
class IfBlock(Stmt):
    cond: Expr
    then: tuple[Stmt, ...]
    orelse: tuple[Stmt, ...]


@dataclass(frozen=True)
class DoUntil(Stmt):
    body: tuple[Stmt, ...]
    cond: Expr


@dataclass(frozen=True)
class While(Stmt):
    cond: Expr
    body: tuple[Stmt, ...]


@dataclass(frozen=True)
class For(Stmt):
    var: str
    start: Expr
    stop: Expr
    step: Expr | None
    body: tuple[Stmt, ...]


@dataclass(frozen=True)
class CallProg(Stmt):
    """``CALL name``: another program, or a BRANCH by name."""

    name: str


@dataclass(frozen=True)
class Gosub(Stmt):
    label: str


@dataclass(frozen=True)
class Return(Stmt):
    pass


@dataclass(frozen=True)
class Branch(Stmt):
    """The notes' ``BRANCH name`` ... ``END BRANCH``."""

    name: str
    body: tuple[Stmt, ...]


@dataclass(frozen=True)
class Assign(Stmt):
    """``SET``/``POINT``/``DEFINE`` (kind "loc"), ``SETI`` ("int"), ``name = expr``
    ("auto": a real unless the right side is clearly a location)."""

    name: str
    expr: Expr
    kind: str
    name_col: int = 0


@dataclass(frozen=True)
class Here(Stmt):
    name: str


@dataclass(frozen=True)
class TypeOut(Stmt):
    items: tuple[Expr, ...]


@dataclass(frozen=True)
class Simple(Stmt):
    """An instruction without arguments: PAUSE, STOP, HALT, PROCEED, NOP."""

    verb: str


@dataclass(frozen=True)
class Program(Node):
    name: str
    body: tuple[Stmt, ...]


@dataclass(frozen=True)
class Module(Node):
    """A parsed file: one or more programs (the first is the main one)."""

    programs: tuple[Program, ...]

    def program(self, name: str) -> Program:
        """The program called ``name`` (case-insensitive)."""
        for p in self.programs:
            if p.name == name.upper():
                return p
        from armkit.errors import UnknownNameError

        raise UnknownNameError(f"no program {name!r}; the file has "
                               f"{', '.join(p.name for p in self.programs)}")


Stmts = tuple[Stmt, ...]
AnyNode = Expr | Stmt

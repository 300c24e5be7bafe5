"""The AML compiler: syntax tree -> the instruction set of :mod:`armkit.program.isa`.

The same instructions VAL compiles to, run by the same :class:`armkit.program.machine.
Machine` on the same controller. Types are static (:mod:`armkit.aml.types`): each variable
keeps the type of its first value, each subroutine the types of its first call. What the
compiler finds (an undefined name, a wrong type, a joint the robot lacks, a wrong number of
arguments) raises :class:`armkit.errors.AmlError` with the line and column.

How AML maps onto the instructions:

* variables: numbers in the machine's numeric variables (an aggregate ``P`` as ``P[1]``,
  ``P[2]``, ...), frames in its locations, monitors in its monitor table; strings as their
  number in the program's string table (hidden, ``%`` names); a subroutine's locals are
  ``%NAME.x`` and are saved and restored around each call, so recursion works;
* a call of a subroutine inside an expression runs before the statement that contains it
  (left to right), its result in a hidden temporary: ``AND`` and ``OR`` evaluate both sides;
* frames are compositions of VAL's ``TRANS``: ``EULER ROT(<rx, ry, rz>)`` =
  Rz(rz) . Ry(ry) . Rx(rx) (:func:`armkit.spatial.rpy2r` with roll rx, pitch ry, yaw rz).

>>> from armkit.aml.parser import parse
>>> unit = compile_program(parse("N: NEW 2; DMOVE(J1, N * 10);"))
>>> [type(i).__name__ for i in unit.main.code]
['SetReal', 'MoveJoints']
"""
from __future__ import annotations

import dataclasses
from collections.abc import Iterable
from typing import Any

from armkit.aml import ast as A
from armkit.aml import builtins as B
from armkit.aml.types import FRAME, MON, NUM, STR, SUB, V, Var, kind_of, type_name
from armkit.errors import AmlError
from armkit.program import isa
from armkit.program.gc_pause import paused_gc

__all__ = ["Compiler", "assigned", "compile_program"]

MAIN = "MAIN"
_ARITH = {"+": "+", "-": "-", "*": "*", "/": "/", "**": "^"}
_CMP = {"EQ": "==", "NE": "<>", "LT": "<", "LE": "<=", "GT": ">", "GE": ">="}


class _Sub:
    """A subroutine: its definition, its signature (from its first call), its code."""

    def __init__(self, node: A.Subr) -> None:
        self.node = node
        self.name = node.name
        self.sig: tuple[Any, ...] | None = None
        self.first_call = 0
        self.ret: Any = None
        self.state = "new"            # "new", "compiling", "done"
        self.scope: _Scope | None = None
        self.code: list[isa.Instr | None] = []


class _Scope:
    def __init__(self, prefix: str, sub: _Sub | None) -> None:
        self.prefix = prefix
        self.sub = sub
        self.vars: dict[str, Var] = {}
        self.temps = 0
        self.slots: dict[str, str] = {}     # slot -> kind (saved around calls)

    def add(self, name: str, t: Any, line: int, *, temp: bool = False) -> Var:
        base = self.prefix + name
        v = Var(name, t, base, line)
        if not temp:
            self.vars[name] = v
        for slot, lt in v.slots:
            self.slots[slot] = kind_of(lt)
        return v

    def temp(self, t: Any) -> Var:
        self.temps += 1
        return self.add(f"%T{self.temps}", t, 0, temp=True)


class Compiler:
    """Compiles one AML program. ``n_joints``: the robot's joint count (for ``J7``-style
    checks); ``locations``: names of the cell's frames (usable as frame values)."""

    def __init__(self, *, n_joints: int | None = None, robot_name: str = "",
                 locations: Iterable[str] = ()) -> None:
        self.n_joints = n_joints
        self.robot_name = robot_name or "the robot"
        self.cell_locations = {str(n).upper() for n in locations if not str(n).startswith("#")}
        self.strings: list[str] = []
        self.subs: dict[str, _Sub] = {}
        self.globals = _Scope("", None)
        self.scope = self.globals
        self.code: list[isa.Instr | None] = []
        self.text = ""
        self.line = self.col = 1
        self.slots: dict[str, str] = {}
        self.lines: list[str] = []
        self._texts: dict[int, str] = {}
        self._string_ids: dict[str, int] = {}

    # ------------------------------------------------------------------ helpers
    def error(self, msg: str, node: A.Node | None = None) -> AmlError:
        line, col = (node.line, node.col) if node is not None else (self.line, self.col)
        return AmlError(msg, line, col)

    def emit(self, ins: isa.Instr) -> int:
        self.code.append(ins)
        return len(self.code) - 1

    def hole(self) -> int:
        self.code.append(None)
        return len(self.code) - 1

    def here(self) -> int:
        return len(self.code)

    def at(self) -> tuple[int, int, str]:
        return self.line, self.col, self.text

    def line_text(self, line: int) -> str:
        """The source line (stripped, at most 80 characters) for the log; cut once per
        line, not once per statement (a long line may hold many statements)."""
        text = self._texts.get(line)
        if text is None:
            text = self._texts[line] = self.lines[line - 1].strip()[:80]
        return text

    def intern(self, s: str) -> float:
        n = self._string_ids.get(s)
        if n is None:
            self.strings.append(s)
            n = self._string_ids[s] = len(self.strings)
        return float(n)

    def temp(self, t: Any) -> Var:
        v = self.scope.temp(t)
        self.slots.update({s: kind_of(lt) for s, lt in v.slots})
        return v

    def declare(self, name: str, t: Any, node: A.Node) -> Var:
        v = self.scope.add(name, t, node.line)
        self.slots.update({s: kind_of(lt) for s, lt in v.slots})
        return v

    def lookup(self, name: str) -> Var | None:
        return self.scope.vars.get(name) or self.globals.vars.get(name)

    # ------------------------------------------------------------------ program
    def program(self, prog: A.Program) -> isa.Unit:
        self.lines = prog.source.splitlines()
        for st in prog.body:
            if isinstance(st, A.Subr):
                if st.name in self.subs:
                    raise self.error(f"SUBR {st.name} is defined twice (first at line "
                                     f"{self.subs[st.name].node.line})", st)
                if st.name == MAIN or st.name in B.RESERVED_NAMES:
                    raise self.error(f"{st.name} is a built-in name; call the subroutine "
                                     "something else", st)
                self.subs[st.name] = _Sub(st)
        for st in prog.body:
            if not isinstance(st, A.Subr):
                self.stmt(st)
        routines = {MAIN: self.routine(MAIN, self.code, 1)}
        for s in self.subs.values():
            if s.state == "done":
                routines[s.name] = self.routine(s.name, s.code, s.node.line)
        return isa.Unit(routines, MAIN)

    def routine(self, name: str, code: list[isa.Instr | None], line: int) -> isa.Routine:
        out = []
        strings = tuple(self.strings)
        for ins in code:
            assert ins is not None
            if isinstance(ins, isa.CallSub):
                sc = self.subs[ins.routine].scope
                assert sc is not None
                ins = dataclasses.replace(ins, saves=tuple(sc.slots.items()))
            elif isinstance(ins, isa.Display):
                ins = dataclasses.replace(ins, strings=strings)
            out.append(ins)
        return isa.Routine(name, tuple(out), {}, {}, line)

    # ------------------------------------------------------------------ statements
    def stmt(self, st: A.Stmt) -> None:
        self.line, self.col = st.line, st.col
        if 0 < st.line <= len(self.lines):
            self.text = self.line_text(st.line)
        if isinstance(st, A.Declare):
            v = self.expr(st.value)
            if st.name in self.scope.vars:
                raise self.error(f"{st.name} is already declared (line "
                                 f"{self.scope.vars[st.name].line})", st)
            self.check_name(st.name, st)
            self.store(self.declare(st.name, v.type, st), v, st)
        elif isinstance(st, A.Assign):
            v = self.expr(st.value)
            var = self.lookup(st.name)
            if var is None:
                self.check_name(st.name, st)
                var = self.declare(st.name, v.type, st)
            self.store(var, v, st)
        elif isinstance(st, A.CallStmt):
            self.call(st.call, want=False)
        elif isinstance(st, A.If):
            c = self.cond(st.cond, "IF")
            j = self.hole()
            self.stmt(st.then)
            if st.else_ is not None:
                k = self.hole()
                self.code[j] = isa.JumpIf(st.line, st.col, "IF", c, self.here(), False)
                self.stmt(st.else_)
                self.code[k] = isa.Jump(st.line, st.col, "ELSE", self.here())
            else:
                self.code[j] = isa.JumpIf(st.line, st.col, "IF", c, self.here(), False)
        elif isinstance(st, A.Block):
            for s in st.body:
                self.stmt(s)
        elif isinstance(st, A.While):
            top = self.here()
            c = self.cond(st.cond, "WHILE")
            j = self.hole()
            self.stmt(st.body)
            self.emit(isa.Jump(st.line, st.col, "WHILE", top))
            self.code[j] = isa.JumpIf(st.line, st.col, "WHILE", c, self.here(), False)
        elif isinstance(st, A.Repeat):
            top = self.here()
            for s in st.body:
                self.stmt(s)
            c = self.cond(st.cond, "UNTIL")
            self.emit(isa.JumpIf(st.line, st.col, "UNTIL", c, top, False))
        elif isinstance(st, A.Return):
            self.ret(st)
        elif isinstance(st, A.Subr):
            raise self.error("a SUBR is defined at the top level of the program", st)
        else:  # pragma: no cover - the parser makes no other statements
            raise self.error(f"unknown statement {type(st).__name__}", st)

    def check_name(self, name: str, node: A.Node) -> None:
        if name in self.subs or name in B.RESERVED_NAMES:
            raise self.error(f"{name} names a {'subroutine' if name in self.subs else 'built-in'}"
                             "; a variable needs another name", node)

    def cond(self, e: A.Expr, what: str) -> isa.Expr:
        v = self.expr(e)
        if v.type != NUM:
            raise self.error(f"{what} needs a number or a comparison, got {type_name(v.type)}",
                             e)
        assert v.expr is not None
        return v.expr

    def ret(self, st: A.Return) -> None:
        sub = self.scope.sub
        if sub is None:
            if st.value is not None:
                raise self.error("RETURN with a value outside a SUBR", st)
            self.emit(isa.Stop(*self.at()))
            return
        if st.value is None:
            self.emit(isa.ReturnValues(*self.at()))
            return
        v = self.expr(st.value)
        if sub.ret is None:
            sub.ret = v.type
        elif sub.ret != v.type:
            raise self.error(f"{sub.name} returns {type_name(sub.ret)} elsewhere; here "
                             f"{type_name(v.type)}", st.value)
        leaves = v.leaves()
        self.emit(isa.ReturnValues(*self.at(), tuple(self.arg_expr(x) for x in leaves),
                                   tuple(kind_of(x.type) for x in leaves)))

    def arg_expr(self, v: V) -> isa.Expr:
        if v.type == MON:
            return isa.Const(self.line, self.col, v.slot)
        if v.type == SUB:
            raise self.error(f"${v.sub} is only an argument of APPLY")
        assert v.expr is not None
        return v.expr

    def store(self, var: Var, v: V, node: A.Node) -> None:
        if var.type != v.type:
            raise self.error(f"{var.name} holds {type_name(var.type)}; it cannot take "
                             f"{type_name(v.type)}", node)
        leaves = v.leaves()
        targets = {s for s, _ in var.slots}
        if len(leaves) > 1 and any(_uses(x, targets) for x in leaves):
            tmp = self.temp(v.type)
            self.store(tmp, v, node)
            v = tmp.value(node.line, node.col)
            leaves = v.leaves()
        for (slot, t), x in zip(var.slots, leaves):
            if t == MON:
                self.emit(isa.CopyMonitor(*self.at(), slot, x.slot))
            elif t == FRAME:
                self.emit(isa.SetLoc(*self.at(), slot, self.arg_expr(x)))
            else:
                self.emit(isa.SetReal(*self.at(), slot, self.arg_expr(x)))

    # ------------------------------------------------------------------ calls
    def call(self, c: A.Call, want: bool) -> V | None:
        name = c.name
        if name in self.subs:
            args = [self.expr(a) for a in c.args]
            return self.user_call(self.subs[name], args, c, want)
        var = self.lookup(name)
        if var is not None:
            return B.element(self, var, c, want)
        return B.builtin(self, c, want)

    def user_call(self, sub: _Sub, args: list[V], node: A.Node, want: bool) -> V | None:
        params = sub.node.params
        if len(args) != len(params):
            raise self.error(f"{sub.name} takes {len(params)} argument"
                             f"{'' if len(params) == 1 else 's'} ({', '.join(params)}), got "
                             f"{len(args)}", node)
        sig = tuple(a.type for a in args)
        if SUB in sig:
            raise self.error("a $subroutine is only an argument of APPLY", node)
        if sub.sig is None:
            sub.sig, sub.first_call = sig, node.line
            self.compile_sub(sub)
        elif sub.sig != sig:
            raise self.error(
                f"{sub.name} was first called (line {sub.first_call}) with "
                f"({', '.join(type_name(t, False) for t in sub.sig)}); here with "
                f"({', '.join(type_name(t, False) for t in sig)})", node)
        assert sub.scope is not None
        slots, kinds = [], []
        for p in params:
            for s, t in sub.scope.vars[p].slots:
                slots.append(s)
                kinds.append(kind_of(t))
        flat = [x for a in args for x in a.leaves()]
        results: tuple[str, ...] = ()
        rkinds: tuple[str, ...] = ()
        out = None
        if want:
            if sub.ret is None:
                why = ("its value is used before any RETURN(value) of it is compiled: "
                       "put a RETURN(value) before the recursive call"
                       if sub.state == "compiling" else "it has no RETURN(value)")
                raise self.error(f"{sub.name} gives no value: {why}", node)
            tmp = self.temp(sub.ret)
            results = tuple(s for s, _ in tmp.slots)
            rkinds = tuple(kind_of(t) for _, t in tmp.slots)
            out = tmp.value(node.line, node.col)
        self.emit(isa.CallSub(node.line, node.col, self.text, sub.name,
                              tuple(self.arg_expr(x) for x in flat), tuple(slots),
                              tuple(kinds), (), results, rkinds))
        return out

    def compile_sub(self, sub: _Sub) -> None:
        saved = (self.code, self.scope, self.line, self.col, self.text)
        self.code = []
        sc = _Scope(f"%{sub.name}.", sub)
        sub.scope, self.scope = sc, sc
        assert sub.sig is not None
        for p, t in zip(sub.node.params, sub.sig):
            self.declare(p, t, sub.node)
        sub.state = "compiling"
        for st in sub.node.body:
            self.stmt(st)
        end = sub.node
        self.emit(isa.ReturnValues(end.line, end.col, f"END of {sub.name}"))
        sub.code, sub.state = self.code, "done"
        self.code, self.scope, self.line, self.col, self.text = saved

    # ------------------------------------------------------------------ expressions
    def expr(self, e: A.Expr) -> V:
        if isinstance(e, A.Num):
            return V(NUM, isa.Const(e.line, e.col, e.value))
        if isinstance(e, A.Str):
            return V(STR, isa.Const(e.line, e.col, self.intern(e.value)))
        if isinstance(e, A.Name):
            return self.name(e)
        if isinstance(e, A.Call):
            v = self.call(e, want=True)
            assert v is not None
            return v
        if isinstance(e, A.Agg):
            items = tuple(self.expr(x) for x in e.items)
            return V(tuple(x.type for x in items), items=items)
        if isinstance(e, A.Unary):
            return self.unary(e)
        if isinstance(e, A.Binary):
            return self.binary(e)
        if isinstance(e, A.IfExpr):
            return self.if_expr(e)
        if isinstance(e, A.SubRef):
            if e.name not in self.subs and e.name not in B.APPLICABLE:
                raise self.error(f"${e.name}: no subroutine or function {e.name}", e)
            return V(SUB, sub=e.name)
        if isinstance(e, A.EulerRot):
            return B.euler_rot(self, self.expr(e.angles), e)
        if isinstance(e, A.FrameLit):
            rot = None if e.rotation is None else self.expr(e.rotation)
            return B.frame(self, self.expr(e.position), rot, e)
        raise self.error(f"unknown expression {type(e).__name__}", e)  # pragma: no cover

    def name(self, e: A.Name) -> V:
        var = self.lookup(e.name)
        if var is not None:
            return var.value(e.line, e.col)
        if e.name in self.subs:
            v = self.user_call(self.subs[e.name], [], e, True)
            assert v is not None
            return v
        const = B.constant(e.name, e)
        if const is not None:
            return const
        if e.name in self.cell_locations:
            return V(FRAME, isa.Loc(e.line, e.col, e.name))
        if B.designator_name(e.name):
            raise self.error(f"{e.name} is not a variable: it names an axis (in the first "
                             "argument of MOVE, DMOVE or QPOSITION)", e)
        raise self.error(f"undefined variable {e.name}", e)

    def unary(self, e: A.Unary) -> V:
        v = self.expr(e.operand)
        op = "NEG" if e.op == "-" else "NOT"
        return self.map_num(v, lambda x: isa.Op(e.line, e.col, op, (x,)),
                            f"'{e.op}'", e)

    def map_num(self, v: V, f: Any, what: str, node: A.Node) -> V:
        if v.type == NUM:
            assert v.expr is not None
            return V(NUM, f(v.expr))
        if isinstance(v.type, tuple):
            items = tuple(self.map_num(x, f, what, node) for x in v.items)
            return V(v.type, items=items)
        raise self.error(f"{what} needs numbers, got {type_name(v.type)}", node)

    def binary(self, e: A.Binary) -> V:
        """An operator and the ones down its left operand (``1 + 1 + ... + 1`` is a
        left-deep tree): the spine walked with a list, not recursion, in the same order
        (the leftmost operand first, then each right operand)."""
        spine = [e]
        left = e.left
        while type(left) is A.Binary:
            spine.append(left)
            left = left.left
        a = self.expr(left)
        for node in reversed(spine):
            a = self.combine(node, a, self.expr(node.right))
        return a

    def combine(self, e: A.Binary, a: V, b: V) -> V:
        """``a e.op b``, both operands compiled."""
        op = e.op
        if op in ("AND", "OR"):
            if a.type != NUM or b.type != NUM:
                bad = a if a.type != NUM else b
                raise self.error(f"{op} needs numbers (comparisons), got "
                                 f"{type_name(bad.type)}", e)
            assert a.expr is not None and b.expr is not None
            return V(NUM, isa.Op(e.line, e.col, op, (a.expr, b.expr)))
        if op in _CMP:
            return self.compare(e, _CMP[op], a, b)
        return self.arith(e, _ARITH[op], a, b)

    def arith(self, e: A.Binary, op: str, a: V, b: V) -> V:
        if a.type == NUM and b.type == NUM:
            assert a.expr is not None and b.expr is not None
            return V(NUM, isa.Op(e.line, e.col, op, (a.expr, b.expr)))
        ta, tb = isinstance(a.type, tuple), isinstance(b.type, tuple)
        if ta and tb and op in "+-":
            if len(a.items) != len(b.items):
                raise self.error(f"'{e.op}' of aggregates of {len(a.items)} and "
                                 f"{len(b.items)} elements", e)
            items = tuple(self.arith(e, op, x, y) for x, y in zip(a.items, b.items))
            return V(tuple(x.type for x in items), items=items)
        if ta and b.type == NUM and op in "*/":
            items = tuple(self.arith(e, op, x, b) for x in a.items)
            return V(tuple(x.type for x in items), items=items)
        if tb and a.type == NUM and op == "*":
            items = tuple(self.arith(e, op, a, x) for x in b.items)
            return V(tuple(x.type for x in items), items=items)
        if FRAME in (a.type, b.type):
            raise self.error("frames combine with DOT(a, b), not with arithmetic", e)
        raise self.error(f"'{e.op}' cannot take {type_name(a.type)} and "
                         f"{type_name(b.type)}", e)

    def compare(self, e: A.Binary, op: str, a: V, b: V) -> V:
        if a.type != b.type:
            raise self.error(f"{e.op} compares values of one type, got {type_name(a.type)} "
                             f"and {type_name(b.type)}", e)
        if a.type == NUM or (a.type == STR and op in ("==", "<>")):
            assert a.expr is not None and b.expr is not None
            return V(NUM, isa.Op(e.line, e.col, op, (a.expr, b.expr)))
        if isinstance(a.type, tuple) and op in ("==", "<>") and a.items:
            parts = [self.compare(e, "==", x, y).expr for x, y in zip(a.items, b.items)]
            acc = balanced(e.line, e.col, "AND", parts)  # type: ignore[arg-type]
            return V(NUM, acc if op == "==" else isa.Op(e.line, e.col, "NOT", (acc,)))
        plural = {STR: "strings (only EQ and NE can)", FRAME: "frames", MON: "monitors"}
        raise self.error(f"{e.op} cannot compare " + plural.get(a.type, "empty aggregates"),
                         e)

    def if_expr(self, e: A.IfExpr) -> V:
        c = self.cond(e.cond, "IF")
        j = self.hole()
        a = self.expr(e.then)
        tmp = self.temp(a.type)
        self.store(tmp, a, e)
        k = self.hole()
        self.code[j] = isa.JumpIf(e.line, e.col, "IF", c, self.here(), False)
        b = self.expr(e.else_)
        if b.type != a.type:
            raise self.error(f"the two branches of IF ... THEN ... ELSE give "
                             f"{type_name(a.type)} and {type_name(b.type)}", e.else_)
        self.store(tmp, b, e)
        self.code[k] = isa.Jump(e.line, e.col, "IF", self.here())
        return tmp.value(e.line, e.col)


def balanced(line: int, col: int, op: str, items: list[isa.Expr]) -> isa.Expr:
    """``a op b op c ...`` as a balanced tree (the evaluator recurses on depth)."""
    while len(items) > 1:
        nxt: list[isa.Expr] = [isa.Op(line, col, op, (items[i], items[i + 1]))
                               for i in range(0, len(items) - 1, 2)]
        if len(items) % 2:
            nxt.append(items[-1])
        items = nxt
    return items[0]


def _uses(v: V, slots: set[str]) -> bool:
    if v.type == MON:
        return v.slot in slots
    if v.expr is None:
        return False
    from armkit.program.checker import expressions

    return any(isinstance(x, (isa.Real, isa.Loc)) and x.name in slots
               for x in expressions(v.expr))


def compile_program(prog: A.Program, *, n_joints: int | None = None, robot_name: str = "",
                    locations: Iterable[str] = ()) -> isa.Unit:
    """Compile a parsed AML program to an :class:`armkit.program.isa.Unit` (routine ``MAIN``
    and one routine per subroutine that is called).

    Raises
    ------
    AmlError
        The first problem found, with its line and column.

    >>> from armkit.aml.parser import parse
    >>> compile_program(parse("X: NEW <1, 2> + 3;"))
    Traceback (most recent call last):
    ...
    armkit.errors.AmlError: line 1, col 15: '+' cannot take an aggregate <number, number> and a number
    """
    try:
        with paused_gc():    # a long program is a big tree of small records, no cycles
            return Compiler(n_joints=n_joints, robot_name=robot_name,
                            locations=locations).program(prog)
    except RecursionError:
        raise AmlError("the program nests too deeply to compile (subroutines calling "
                       "subroutines, or values within values): flatten it") from None


def assigned(unit: isa.Unit) -> tuple[set[str], set[str]]:
    """Names of the numeric variables and of the locations that ``unit``'s instructions
    assign (for :func:`armkit.program.checker.check_unit`).

    >>> from armkit.aml.parser import parse
    >>> assigned(compile_program(parse("N: NEW 1; F: NEW FRAME(<0, 0, 1>);")))
    ({'N'}, {'F'})
    """
    nums: set[str] = set()
    locs: set[str] = set()
    for r in unit.routines.values():
        for ins in r.code:
            if isinstance(ins, (isa.SetReal, isa.Query)):
                nums.add(ins.name)
            elif isinstance(ins, isa.SetLoc):
                locs.add(ins.name)
            elif isinstance(ins, isa.CallSub):
                for slot, kind in [*zip(ins.params, ins.kinds), *zip(ins.results, ins.rkinds)]:
                    (nums if kind == "num" else locs if kind == "loc" else set()).add(slot)
    return nums, locs

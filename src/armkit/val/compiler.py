"""Compile the VAL syntax tree (:mod:`armkit.val.ast`) into the language-neutral
instruction set (:mod:`armkit.program.isa`).

Here each expression gets its type from its context: a location (MOVE's target, SET's
value, ...) or a number (distances, speeds, conditions). Mismatches, undefined labels and
duplicate labels raise :class:`armkit.errors.ValError` with the line and column.

>>> from armkit.val.parser import parse
>>> unit = compile_module(parse("APPRO P1, 50\\nGOTO 10\\n10 TYPE 'done'"))
>>> [type(i).__name__ for i in unit.main.code]
['MoveTo', 'Jump', 'Nop', 'Type']
>>> unit.main.code[1].target
2
"""
from __future__ import annotations

import dataclasses

from armkit.errors import ValError
from armkit.program import isa
from armkit.program.gc_pause import paused_gc
from armkit.val import ast

__all__ = ["compile_module", "compile_statements", "location_names"]

_CONSTANTS = {"TRUE": True, "FALSE": False, "ON": True, "OFF": False}
_NUM_OPS = {"+", "-", "*", "/", "^", "MOD", "==", "<>", "<", ">", "<=", ">=", "AND", "OR"}


def _is_loc_syntax(e: ast.Expr, loc_names: set[str]) -> bool:
    if isinstance(e, (ast.Compound, ast.Shift, ast.PName)):
        return True
    if isinstance(e, ast.Call):
        return e.name in isa.LOCATION_FUNCTIONS
    if isinstance(e, ast.Name):
        return e.name in ("NULL", "HERE") or e.name in loc_names
    return False


def location_names(module: ast.Module) -> set[str]:
    """Names assigned a location anywhere in the module (SET, POINT, DEFINE, HERE, and
    ``name = <location expression>``).

    >>> from armkit.val.parser import parse
    >>> sorted(location_names(parse("SET A = NULL\\nB = A\\nHERE #C\\nN = 3")))
    ['#C', 'A', 'B']
    """
    out: set[str] = set()

    def walk(body: tuple[ast.Stmt, ...]) -> None:
        for s in body:
            if isinstance(s, ast.Assign) and (s.kind == "loc" or (
                    s.kind == "auto" and _is_loc_syntax(s.expr, out))) or isinstance(s, ast.Here):
                out.add(s.name)
            for f in ("then", "orelse", "body"):
                sub = getattr(s, f, None)
                if isinstance(sub, tuple):
                    walk(sub)

    for _ in range(2):  # twice: `A = B` after B's definition further down
        for p in module.programs:
            walk(p.body)
    return out


class _Compiler:
    def __init__(self, loc_names: set[str]) -> None:
        self.loc_names = loc_names
        self.code: list[isa.Instr] = []
        self.labels: dict[str, int] = {}
        self.label_lines: dict[str, int] = {}
        self.blocks: dict[str, tuple[int, int]] = {}
        self.fixups: list[tuple[int, str, str, int, int]] = []  # (index, field, label, l, c)
        self.n_internal = 0

    # ---------------------------------------------------------------------- expressions
    def num(self, e: ast.Expr, what: str) -> isa.Expr:
        t = type(e)
        if t is ast.Binary:
            return self.chain(e, what)  # type: ignore[arg-type]
        L, C = e.line, e.col
        if t is ast.Num:
            return isa.Const(L, C, e.value)  # type: ignore[attr-defined]
        if isinstance(e, ast.Name):
            if e.name in _CONSTANTS:
                return isa.Const(L, C, _CONSTANTS[e.name])
            if e.name == "PI":
                return isa.Fn(L, C, "PI", ())
            if e.name in ("NULL", "HERE"):
                raise ValError(f"{what} needs a number, but {e.name} is a location", L, C)
            return isa.Real(L, C, e.name)
        if isinstance(e, ast.Str):
            raise ValError(f"{what} needs a number, got a string", L, C)
        if isinstance(e, ast.PName):
            raise ValError(f"{what} needs a number, but {e.name} is a precision point", L, C)
        if isinstance(e, (ast.Compound, ast.Shift)):
            raise ValError(f"{what} needs a number, got a location", L, C)
        if isinstance(e, ast.Call):
            if e.name in isa.LOCATION_FUNCTIONS:
                raise ValError(f"{what} needs a number, but {e.name}(...) is a location", L, C)
            if e.name not in isa.FUNCTIONS:
                known = ", ".join(sorted(isa.FUNCTIONS))
                raise ValError(f"unknown function {e.name}; the functions are {known}", L, C)
            self.arity(e, isa.FUNCTIONS[e.name])
            if e.name in ("DX", "DY", "DZ", "DISTANCE"):
                args = tuple(self.loc(a, f"{e.name}()") for a in e.args)
            else:
                args = tuple(self.num(a, f"{e.name}()") for a in e.args)
            return isa.Fn(L, C, e.name, args)
        if isinstance(e, ast.Unary):
            return isa.Op(L, C, "NEG" if e.op == "-" else "NOT", (self.num(e.operand, what),))
        raise ValError(f"{what} needs a number", L, C)  # pragma: no cover

    def chain(self, e: ast.Binary, what: str) -> isa.Expr:
        """A binary operation and the ones down its left operand (``1 + 1 + ... + 1`` is
        a left-deep tree): the spine walked with a list, not recursion, compiled in the
        same order (leftmost operand first, then each right operand)."""
        spine = [e]
        left = e.left
        while type(left) is ast.Binary:
            spine.append(left)  # type: ignore[arg-type]
            left = left.left  # type: ignore[attr-defined]
        acc = self.num(left, what)
        num, Op, Const, Num = self.num, isa.Op, isa.Const, ast.Num
        for b in reversed(spine):
            r = b.right
            rc = Const(r.line, r.col, r.value) if type(r) is Num else num(r, what)  # type: ignore
            acc = Op(b.line, b.col, b.op, (acc, rc))
        return acc

    @staticmethod
    def arity(e: ast.Call, bounds: tuple[int, int]) -> None:
        lo, hi = bounds
        n = len(e.args)
        if not lo <= n <= hi:
            want = f"{lo}" if lo == hi else (f"{lo} to {hi}" if hi < 99 else
                                             f"at least {lo}" if n < lo else f"at most {hi}")
            raise ValError(f"{e.name} takes {want} argument{'s' if hi != 1 else ''}, got {n}",
                           e.line, e.col)

    def loc(self, e: ast.Expr, what: str) -> isa.Expr:
        L, C = e.line, e.col
        if isinstance(e, ast.Name):
            if e.name in ("NULL", "HERE"):
                return isa.Fn(L, C, e.name, ())
            if e.name in _CONSTANTS:
                raise ValError(f"{what} needs a location, got {e.name}", L, C)
            return isa.Loc(L, C, e.name)
        if isinstance(e, ast.PName):
            return isa.Loc(L, C, e.name)
        if isinstance(e, ast.Compound):   # A:B:C... walked down its left spine
            spine = [e]
            left = e.left
            while isinstance(left, ast.Compound):
                spine.append(left)
                left = left.left
            acc = self.loc(left, what)
            for c in reversed(spine):
                acc = isa.Op(c.line, c.col, "COMPOSE", (acc, self.loc(c.right, what)))
            return acc
        if isinstance(e, ast.Shift):
            if len(e.offsets) != 3:
                raise ValError(f"SHIFT needs three offsets dx, dy, dz after BY, got "
                               f"{len(e.offsets)}", L, C)
            return isa.Fn(L, C, "SHIFT", (self.loc(e.loc, "SHIFT"),
                                          *(self.num(o, "SHIFT's offset") for o in e.offsets)))
        if isinstance(e, ast.Call):
            if e.name in isa.FUNCTIONS:
                raise ValError(f"{what} needs a location, but {e.name}(...) is a number", L, C)
            if e.name not in isa.LOCATION_FUNCTIONS:
                raise ValError(f"unknown location function {e.name}; use TRANS, SHIFT, "
                               "FRAME, INVERSE, POINT, PATH, #PPOINT or NULL", L, C)
            self.arity(e, isa.LOCATION_FUNCTIONS[e.name])
            if e.name in ("TRANS", "POINT", "PPOINT") and not (
                    e.name == "POINT" and len(e.args) == 1 and not isinstance(
                        e.args[0], (ast.Num, ast.Unary, ast.Binary))):
                if e.name == "POINT" and len(e.args) > 6:
                    raise ValError(f"POINT(x, y, z, o, a, t) takes at most 6 values, got "
                                   f"{len(e.args)}", L, C)
                args = tuple(self.num(a, f"{e.name}()") for a in e.args)
            else:
                args = tuple(self.loc(a, f"{e.name}()") for a in e.args)
                if e.name == "POINT":     # POINT(loc): the location itself
                    return args[0]
            return isa.Fn(L, C, e.name, args)
        kind = "a string" if isinstance(e, ast.Str) else "a number"
        raise ValError(f"{what} needs a location, got {kind}", L, C)

    # ---------------------------------------------------------------------- statements
    def emit(self, ins: isa.Instr) -> int:
        self.code.append(ins)
        return len(self.code) - 1

    def jump_to(self, ins: isa.Instr, label: str, line: int, col: int,
                fld: str = "target") -> int:
        i = self.emit(ins)
        self.fixups.append((i, fld, label, line, col))
        return i

    def internal(self) -> str:
        self.n_internal += 1
        return f"%{self.n_internal}"

    def place(self, label: str) -> None:
        self.labels[label] = len(self.code)

    def user_label(self, s: ast.Label) -> None:
        if s.name in self.labels:
            raise ValError(f"label {s.name} is defined twice (first at line "
                           f"{self.label_lines[s.name]})", s.line, s.col)
        self.labels[s.name] = len(self.code)
        self.label_lines[s.name] = s.line
        self.emit(isa.Nop(s.line, s.col, s.text))

    def body(self, stmts: tuple[ast.Stmt, ...]) -> None:
        for s in stmts:
            self.stmt(s)

    def stmt(self, s: ast.Stmt) -> None:
        P = (s.line, s.col, s.text)
        if isinstance(s, ast.Label):
            self.user_label(s)
        elif isinstance(s, ast.Motion):
            self.motion(s)
        elif isinstance(s, ast.AxisMove):
            d = self.num(s.distance, f"MOVE {s.axis}()")
            zero = isa.Const(s.line, s.col, 0.0)
            offs = tuple(d if a == s.axis else zero for a in "XYZ")
            self.emit(isa.Translate(*P, offs))  # type: ignore[arg-type]
        elif isinstance(s, ast.DMove):
            self.emit(isa.MoveJoints(*P, s.joints, tuple(self.num(d, "DMOVE's change")
                                                       for d in s.deltas)))
        elif isinstance(s, ast.Drive):
            self.emit(isa.Drive(*P, self.num(s.joint, "DRIVE's joint"),
                                self.num(s.change, "DRIVE's change"),
                                self.num(s.speed, "DRIVE's speed")))
        elif isinstance(s, ast.Speed):
            self.emit(isa.SetSpeed(*P, self.num(s.value, "SPEED"), s.unit, s.always))
        elif isinstance(s, ast.Accel):
            self.emit(isa.SetAccel(*P, self.num(s.accel, "ACCEL"),
                                   None if s.decel is None else self.num(s.decel, "ACCEL")))
        elif isinstance(s, ast.Config):
            self.emit(isa.SetConfig(*P, s.label))
        elif isinstance(s, ast.Tool):
            self.emit(isa.SetTool(*P, None if s.loc is None else self.loc(s.loc, "TOOL")))
        elif isinstance(s, ast.Base):
            if len(s.args) == 1:
                args: tuple[isa.Expr, ...] = (self.loc(s.args[0], "BASE"),)
            else:
                args = tuple(self.num(a, "BASE") for a in s.args)
            self.emit(isa.SetBase(*P, args))
        elif isinstance(s, ast.Hand):
            action = {"OPENI": "OPEN", "CLOSEI": "CLOSE"}.get(s.verb, s.verb)
            amount = None if s.amount is None else self.num(s.amount, s.verb)
            self.emit(isa.Gripper(*P, action, s.verb.endswith("I") or s.verb in (
                "CENTER", "RELAX"), amount, s.unit))
        elif isinstance(s, ast.Grasp):
            g = isa.Grasp(*P, self.num(s.width, "GRASP"), None)
            if s.label is None:
                self.emit(g)
            else:
                self.jump_to(g, s.label, s.line, s.col)
        elif isinstance(s, ast.Operate):
            self.emit(isa.OperateTool(*P, self.num(s.rpm, "OPERATE TOOL")))
        elif isinstance(s, ast.Signal):
            self.emit(isa.SetSignals(*P, self.items(s.items, "SIGNAL")))
        elif isinstance(s, ast.Wait):
            if s.cond is not None:
                self.emit(isa.WaitUntil(*P, self.num(s.cond, "WAIT")))
            else:
                self.emit(isa.WaitSignals(*P, self.items(s.items, "WAIT")))
        elif isinstance(s, ast.React):
            self.emit(isa.React(*P, self.num(s.signal, "REACT"), s.program, s.immediate))
        elif isinstance(s, ast.Ignore):
            self.emit(isa.Ignore(*P, self.num(s.signal, "IGNORE")))
        elif isinstance(s, ast.IfSig):
            self.jump_to(isa.JumpIfSignals(*P, self.items(s.items, "IFSIG"), -1), s.label,
                         s.line, s.col)
        elif isinstance(s, ast.Goto):
            self.jump_to(isa.Jump(*P, -1), s.label, s.line, s.col)
        elif isinstance(s, ast.IfGoto):
            self.jump_to(isa.JumpIf(*P, self.num(s.cond, "IF"), -1, True), s.label,
                         s.line, s.col)
        else:
            self.control(s, P)

    def control(self, s: ast.Stmt, P: tuple[int, int, str]) -> None:
        if isinstance(s, ast.IfBlock):
            other, end = self.internal(), self.internal()
            self.jump_to(isa.JumpIf(*P, self.num(s.cond, "IF"), -1, False), other, *P[:2])
            self.body(s.then)
            if s.orelse:
                self.jump_to(isa.Jump(*P, -1), end, *P[:2])
            self.place(other)
            self.body(s.orelse)
            self.place(end)
        elif isinstance(s, ast.DoUntil):
            top = self.internal()
            self.place(top)
            self.body(s.body)
            self.jump_to(isa.JumpIf(s.cond.line, s.cond.col, f"UNTIL ({P[2]})",
                                    self.num(s.cond, "UNTIL"), -1, False), top, *P[:2])
        elif isinstance(s, ast.While):
            top, end = self.internal(), self.internal()
            self.place(top)
            self.jump_to(isa.JumpIf(*P, self.num(s.cond, "WHILE"), -1, False), end, *P[:2])
            self.body(s.body)
            self.jump_to(isa.Jump(*P, -1), top, *P[:2])
            self.place(end)
        elif isinstance(s, ast.For):
            self.for_loop(s, P)
        elif isinstance(s, ast.CallProg):
            self.emit(isa.CallRoutine(*P, s.name))
        elif isinstance(s, ast.Gosub):
            self.jump_to(isa.Gosub(*P, -1), s.label, s.line, s.col)
        elif isinstance(s, ast.Return):
            self.emit(isa.Return(*P))
        elif isinstance(s, ast.Branch):
            if s.name in self.blocks:
                raise ValError(f"BRANCH {s.name} is defined twice", s.line, s.col)
            start = self.emit(isa.Nop(*P))
            self.body(s.body)
            last = self.emit(isa.EndBlock(*P, s.name))
            self.blocks[s.name] = (start, last)
        elif isinstance(s, ast.Assign):
            self.assign(s, P)
        elif isinstance(s, ast.Here):
            self.emit(isa.Here(*P, s.name))
        elif isinstance(s, ast.TypeOut):
            self.emit(isa.Type(*P, tuple(isa.Const(i.line, i.col, i.value)
                                         if isinstance(i, ast.Str) else self.num(i, "TYPE")
                                         for i in s.items)))
        elif isinstance(s, ast.Simple):
            if s.verb == "PROCEED":
                raise ValError("PROCEED is a monitor command (it continues a PAUSEd "
                               "program); it cannot appear in a program", s.line, s.col)
            cls = {"PAUSE": isa.Pause, "STOP": isa.Stop, "HALT": isa.Halt, "NOP": isa.Nop}
            self.emit(cls[s.verb](*P))
        else:  # pragma: no cover - every node type is handled above
            raise ValError(f"cannot compile {type(s).__name__}", s.line, s.col)

    def motion(self, s: ast.Motion) -> None:
        P = (s.line, s.col, s.text)
        v = s.verb
        if v in ("MOVE", "MOVES"):
            assert s.target is not None
            self.emit(isa.MoveTo(*P, self.loc(s.target, v), v == "MOVES", None,
                                 None if s.via is None else self.loc(s.via, "VIA")))
        elif v in ("APPRO", "APPROS"):
            assert s.target is not None
            self.emit(isa.MoveTo(*P, self.loc(s.target, v), v == "APPROS",
                                 self.num(s.args[0], f"{v}'s distance")))
        elif v in ("DEPART", "DEPARTS"):
            self.emit(isa.Depart(*P, self.num(s.args[0], f"{v}'s distance"), v == "DEPARTS"))
        elif v == "DRAW":
            offs = [self.num(a, "DRAW") for a in s.args]
            offs += [isa.Const(s.line, s.col, 0.0)] * (3 - len(offs))
            self.emit(isa.Translate(*P, tuple(offs)))  # type: ignore[arg-type]
        elif v == "READY":
            self.emit(isa.Ready(*P))
        elif v == "ALIGN":
            self.emit(isa.Align(*P))
        elif v == "DELAY":
            self.emit(isa.Delay(*P, self.num(s.args[0], "DELAY")))

    def for_loop(self, s: ast.For, P: tuple[int, int, str]) -> None:
        L, C = s.line, s.col
        k = self.n_internal + 1
        stop_v, step_v = f"%STOP{k}", f"%STEP{k}"
        top, end = self.internal(), self.internal()
        var = isa.Real(L, C, s.var)
        self.emit(isa.SetReal(*P, s.var, self.num(s.start, "FOR's start")))
        self.emit(isa.SetReal(*P, stop_v, self.num(s.stop, "FOR's stop")))
        step = isa.Const(L, C, 1.0) if s.step is None else self.num(s.step, "STEP")
        if isinstance(step, isa.Const) and step.value == 0:
            raise ValError("FOR ... STEP 0 never ends", step.line, step.col)
        self.emit(isa.SetReal(*P, step_v, step))
        self.place(top)
        st, sp, zero = isa.Real(L, C, stop_v), isa.Real(L, C, step_v), isa.Const(L, C, 0.0)
        done = isa.Op(L, C, "OR", (
            isa.Op(L, C, "AND", (isa.Op(L, C, ">=", (sp, zero)), isa.Op(L, C, ">", (var, st)))),
            isa.Op(L, C, "AND", (isa.Op(L, C, "<", (sp, zero)), isa.Op(L, C, "<", (var, st))))))
        self.jump_to(isa.JumpIf(*P, done, -1, True), end, L, C)
        self.body(s.body)
        self.emit(isa.SetReal(L, C, f"END ({P[2]})", s.var, isa.Op(L, C, "+", (var, sp))))
        self.jump_to(isa.Jump(L, C, f"END ({P[2]})", -1), top, L, C)
        self.place(end)

    def assign(self, s: ast.Assign, P: tuple[int, int, str]) -> None:
        kind = s.kind
        if kind == "auto":
            kind = "loc" if _is_loc_syntax(s.expr, self.loc_names) else "real"
        if kind == "loc":
            self.emit(isa.SetLoc(*P, s.name, self.loc(s.expr, f"{s.name} =")))
        else:
            self.emit(isa.SetReal(*P, s.name, self.num(s.expr, f"{s.name} ="),
                                  kind == "int"))

    def items(self, items: tuple[tuple[ast.Expr, bool | None], ...], what: str
              ) -> isa.SignalItems:
        return tuple((self.num(e, what), st) for e, st in items)

    def finish(self, name: str, line: int) -> isa.Routine:
        code = self.code
        for i, fld, label, L, C in self.fixups:
            if label not in self.labels:
                raise ValError(f"undefined label {label}", L, C)
            code[i] = dataclasses.replace(code[i], **{fld: self.labels[label]})  # type: ignore
        labels = {k: v for k, v in self.labels.items() if not k.startswith("%")}
        return isa.Routine(name, tuple(code), labels, dict(self.blocks), line)


def compile_module(module: ast.Module, loc_names: set[str] | None = None) -> isa.Unit:
    """Compile every program of ``module``; the first is the main one.

    ``loc_names``: extra names known to be locations (cell, monitor), for ``A = B``.
    """
    names = location_names(module) | set(loc_names or ())
    routines: dict[str, isa.Routine] = {}
    with paused_gc():
        for p in module.programs:
            c = _Compiler(names)
            c.body(p.body)
            routines[p.name] = c.finish(p.name, p.line)
    return isa.Unit(routines, module.programs[0].name)


def compile_statements(stmts: list[ast.Stmt], loc_names: set[str] | None = None
                       ) -> isa.Routine:
    """Compile statements typed at the monitor into a routine named ``DO``.

    >>> from armkit.val.parser import parse_statement
    >>> type(compile_statements(parse_statement("DEPART 50")).code[0]).__name__
    'Depart'
    """
    c = _Compiler(set(loc_names or ()))
    c.body(tuple(stmts))
    return c.finish("DO", stmts[0].line if stmts else 1)

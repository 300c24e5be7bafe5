"""The VAL parser: tokens -> syntax tree (:mod:`armkit.val.ast`).

Syntax errors raise :class:`armkit.errors.ValError` with the line, the column and what was
expected. The grammar is documented in ``docs/val.md``.

>>> mod = parse('''
... .PROGRAM DEMO
...   APPRO PICK-UP, 50
... .END''')
>>> mod.programs[0].name, mod.programs[0].body[0].verb
('DEMO', 'APPRO')
>>> parse("APPRO P1")
Traceback (most recent call last):
...
armkit.errors.ValError: line 1, col 9: APPRO needs a distance after the location
"""
from __future__ import annotations

import re
from collections.abc import Callable

from armkit.errors import ValError
from armkit.program.gc_pause import paused_gc
from armkit.val import ast
from armkit.val.lexer import Token, tokenize

__all__ = ["KEYWORDS", "MAX_NESTING", "parse", "parse_expression", "parse_statement"]

KEYWORDS = frozenset(["MOVE", "MOVES", "APPRO", "APPROS", "DEPART", "DEPARTS", "DRAW", "READY", "ALIGN", "DELAY", "DMOVE", "DRIVE", "SPEED", "ACCEL", "LEFTY", "RIGHTY", "ABOVE", "BELOW", "FLIP", "NOFLIP", "TOOL", "BASE", "OPEN", "OPENI", "CLOSE", "CLOSEI", "CENTER", "RELAX", "GRASP", "OPERATE", "SIGNAL", "WAIT", "REACT", "REACTI", "IGNORE", "IFSIG", "GOTO", "IF", "THEN", "ELSE", "END", "DO", "UNTIL", "WHILE", "FOR", "TO", "STEP", "CALL", "GOSUB", "RETURN", "BRANCH", "SET", "SETI", "POINT", "DEFINE", "HERE", "TYPE", "PAUSE", "PROCEED", "STOP", "HALT", "NOP", "VIA", "BY", "AND", "OR", "NOT", "MOD", "ALWAYS"])
_VALUE_WORDS = ("POINT", "HERE")      # instructions that are also location functions
_JOINT_REF = re.compile(r"^J(\d+)$")
_CMP = ("==", "=", "<>", "<", ">", "<=", ">=")
_ADD = ("+", "-")
_MUL = ("*", "/")
_AFTER = {op: f"expected an expression after {op!r}" for op in ("+", "-", "*", "/")}

def _binds(t: Token) -> bool:
    """Whether ``t`` takes the operand before it (``*``, ``/``, ``MOD``, ``^``)."""
    return (t.kind == "OP" and t.value in ("*", "/", "^")) or (t.kind == "NAME"
                                                               and t.value == "MOD")


#: How deeply a VAL program may nest: parentheses, function arguments, signs, exponents,
#: the right operand of an operator of lower precedence, and blocks (IF, WHILE, FOR, DO,
#: BRANCH) inside one another. Deeper is a :class:`ValError` at the place where the limit
#: is crossed. Long flat chains (``1 + 1 + ... + 1``, ``A:B:C``) and long programs are not
#: nesting: they have no limit. Documented in ``docs/val.md``.
MAX_NESTING = 50


class _Parser:
    def __init__(self, source: str) -> None:
        self.toks: list[Token] = tokenize(source)
        self.pos = 0
        self.depth = 0
        self.lines = source.splitlines()

    # ------------------------------------------------------------------ token helpers
    @property
    def tok(self) -> Token:
        return self.toks[self.pos]

    def ahead(self, k: int = 1) -> Token:
        return self.toks[min(self.pos + k, len(self.toks) - 1)]

    def advance(self) -> Token:
        t = self.toks[self.pos]
        if t.kind != "EOF":
            self.pos += 1
        return t

    def is_word(self, *words: str, tok: Token | None = None) -> bool:
        t = tok or self.tok
        return t.kind == "NAME" and t.value in words

    def is_op(self, *ops: str) -> bool:
        return self.tok.kind == "OP" and self.tok.value in ops

    def at_eol(self) -> bool:
        return self.tok.kind in ("NEWLINE", "EOF")

    def fail(self, message: str, tok: Token | None = None) -> ValError:
        t = tok or self.tok
        return ValError(message, t.line, t.col)

    @staticmethod
    def describe(t: Token) -> str:
        if t.kind in ("NEWLINE", "EOF"):
            return "the end of the line"
        if t.kind == "NUMBER":
            return f"the number {t.text}"
        if t.kind == "STRING":
            return f"the string {t.text}"
        return repr(t.text or str(t.value))

    def expect_op(self, op: str, what: str) -> Token:
        if not self.is_op(op):
            raise self.fail(f"{what}: expected {op!r}, got {self.describe(self.tok)}")
        return self.advance()

    def expect_word(self, word: str, what: str) -> Token:
        if not self.is_word(word):
            raise self.fail(f"{what}: expected {word}, got {self.describe(self.tok)}")
        return self.advance()

    def expect_name(self, what: str, *, allow_pname: bool = False) -> Token:
        t = self.tok
        if t.kind == "NAME" or (allow_pname and t.kind == "PNAME"):
            self.advance()
            return self._joined(t)
        raise self.fail(f"{what}, got {self.describe(t)}")

    def _joined(self, t: Token) -> Token:
        """The notes write ``PATH 1`` and ``FRAME 1``: the names PATH, FRAME and ROUTE
        followed by digits on the same line are read as one name (``PATH1``)."""
        n = self.tok
        if (n.kind == "NUMBER" and n.text.isdigit() and n.line == t.line
                and t.kind == "NAME" and t.value in ("PATH", "FRAME", "ROUTE")):
            self.advance()
            return Token(t.kind, f"{t.value}{n.text}", t.line, t.col, t.text + n.text)
        return t

    def end_of(self, verb: str) -> None:
        if not self.at_eol():
            raise self.fail(f"unexpected {self.describe(self.tok)} after the {verb} "
                            "instruction (one instruction per line)")

    def text_of(self, line: int) -> str:
        s = self.lines[line - 1] if 0 < line <= len(self.lines) else ""
        return s.split(";", 1)[0].strip()

    # -------------------------------------------------------------------- expressions
    # Chains of one precedence (``1 + 1 + ... + 1``) are parsed by loops into left-deep
    # trees, whatever their length; what recurses is real nesting (parentheses, function
    # arguments, signs, exponents, the right operand of an operator of lower precedence,
    # blocks), counted in ``depth`` and refused beyond MAX_NESTING before Python's
    # recursion limit is near. (A syntax error ends the parse, so ``depth`` is not
    # restored on the way out of one.)
    def nest(self, t: Token) -> None:
        self.depth += 1
        if self.depth > MAX_NESTING:
            raise ValError(f"the program is nested too deeply: nesting deeper than "
                           f"{MAX_NESTING} levels (parentheses, function calls, operators, "
                           "blocks); split it with variables", t.line, t.col)

    def expression(self, what: str = "expected an expression") -> ast.Expr:
        left = self.or_expr(what)
        while self.is_op(":"):
            t = self.advance()
            self.nest(t)
            right = self.or_expr("expected a location after ':'")
            self.depth -= 1
            left = ast.Compound(left.line, left.col, left, right)
        return left

    def or_expr(self, what: str) -> ast.Expr:
        left = self.and_expr(what)
        while self.is_word("OR"):
            t = self.advance()
            self.nest(t)
            right = self.and_expr("expected an expression after OR")
            self.depth -= 1
            left = ast.Binary(left.line, left.col, "OR", left, right)
        return left

    def and_expr(self, what: str) -> ast.Expr:
        left = self.not_expr(what)
        while self.is_word("AND"):
            t = self.advance()
            self.nest(t)
            right = self.not_expr("expected an expression after AND")
            self.depth -= 1
            left = ast.Binary(left.line, left.col, "AND", left, right)
        return left

    def not_expr(self, what: str) -> ast.Expr:
        if self.is_word("NOT"):
            t = self.advance()
            self.nest(t)
            operand = self.not_expr("expected an expression after NOT")
            self.depth -= 1
            return ast.Unary(t.line, t.col, "NOT", operand)
        return self.comparison(what)

    def comparison(self, what: str) -> ast.Expr:
        left = self.sum(what)
        if self.is_op(*_CMP):
            t = self.advance()
            op = "==" if t.value == "=" else str(t.value)
            self.nest(t)
            right = self.sum(f"expected an expression after {t.value!r}")
            self.depth -= 1
            left = ast.Binary(left.line, left.col, op, left, right)
        return left

    def sum(self, what: str) -> ast.Expr:
        left = self.term(what)
        toks = self.toks
        while True:
            t = toks[self.pos]
            if t.kind != "OP" or t.value not in _ADD:
                return left
            self.pos += 1
            o = toks[self.pos]
            if o.kind == "NUMBER" and not _binds(toks[self.pos + 1]):
                self.pos += 1        # a plain number: what term() would return, faster
                right: ast.Expr = ast.Num(o.line, o.col, o.value)  # type: ignore[arg-type]
            else:
                self.nest(t)
                right = self.term(_AFTER[t.value])  # type: ignore[index]
                self.depth -= 1
            left = ast.Binary(left.line, left.col, t.value, left, right)  # type: ignore

    def term(self, what: str) -> ast.Expr:
        left = self.unary(what)
        toks = self.toks
        while True:
            t = toks[self.pos]
            if not ((t.kind == "OP" and t.value in _MUL) or (t.kind == "NAME"
                                                            and t.value == "MOD")):
                return left
            self.pos += 1
            self.nest(t)
            right = self.unary(_AFTER.get(t.value) or  # type: ignore[arg-type]
                               f"expected an expression after {t.value!r}")
            self.depth -= 1
            left = ast.Binary(left.line, left.col, str(t.value), left, right)

    def unary(self, what: str) -> ast.Expr:
        t = self.toks[self.pos]
        if t.kind == "OP" and t.value in _ADD:
            self.pos += 1
            self.nest(t)
            operand = self.unary(_AFTER[t.value])  # type: ignore[index]
            self.depth -= 1
            if t.value == "+":
                return operand
            if isinstance(operand, ast.Num):
                return ast.Num(t.line, t.col, -operand.value)
            return ast.Unary(t.line, t.col, "-", operand)
        base = self.primary(what)
        t = self.toks[self.pos]
        if t.kind == "OP" and t.value == "^":
            self.pos += 1
            self.nest(t)
            exponent = self.unary("expected an exponent after '^'")
            self.depth -= 1
            return ast.Binary(base.line, base.col, "^", base, exponent)
        return base

    def primary(self, what: str) -> ast.Expr:
        t = self.toks[self.pos]
        kind = t.kind
        if kind == "NUMBER":
            self.pos += 1
            return ast.Num(t.line, t.col, float(t.value))
        if kind == "STRING":
            self.advance()
            return ast.Str(t.line, t.col, str(t.value))
        if kind == "PNAME":
            self.advance()
            if t.value == "#PPOINT" and self.is_op("("):
                return self.call(Token("NAME", "PPOINT", t.line, t.col, t.text))
            return ast.PName(t.line, t.col, str(t.value))
        if self.is_op("("):
            self.advance()
            self.nest(t)
            e = self.expression()
            self.expect_op(")", "unbalanced parentheses")
            self.depth -= 1
            return e
        if kind == "NAME" and (t.value not in KEYWORDS or t.value in _VALUE_WORDS):
            self.advance()
            if self.is_op("("):
                return self.call(t)
            t = self._joined(t)
            return ast.Name(t.line, t.col, str(t.value))
        raise self.fail(f"{what}, got {self.describe(t)}")

    def call(self, t: Token) -> ast.Expr:
        self.nest(self.advance())  # (
        e = self._call(t)
        self.depth -= 1
        return e

    def _call(self, t: Token) -> ast.Expr:
        fn = str(t.value)
        args: list[ast.Expr] = []
        if fn == "SHIFT":
            loc = self.expression("SHIFT needs a location")
            self.expect_word("BY", "SHIFT(location BY dx, dy, dz)")
            offs = self.expr_list("SHIFT needs offsets dx, dy, dz after BY")
            self.expect_op(")", "SHIFT(location BY dx, dy, dz)")
            return ast.Shift(t.line, t.col, loc, tuple(offs))
        if not self.is_op(")"):
            args = self.expr_list(f"{fn}( needs an argument")
        self.expect_op(")", f"arguments of {fn}")
        return ast.Call(t.line, t.col, fn, tuple(args))

    def expr_list(self, what: str) -> list[ast.Expr]:
        out = [self.expression(what)]
        while self.is_op(","):
            self.advance()
            out.append(self.expression(f"expected an expression after ',' ({what})"))
        return out

    def signal_items(self, verb: str) -> tuple[tuple[ast.Expr, bool | None], ...]:
        items: list[tuple[ast.Expr, bool | None]] = []
        while True:
            e = self.expression(f"{verb} needs a signal number")
            state: bool | None = None
            if self.is_op(",") and self.is_word("ON", "OFF", tok=self.ahead()):
                self.advance()
                state = self.advance().value == "ON"
            items.append((e, state))
            if not self.is_op(","):
                return tuple(items)
            self.advance()

    def label_ref(self, what: str) -> str:
        t = self.tok
        if t.kind == "NUMBER" and t.text.isdigit():
            self.advance()
            return str(int(t.text))
        if t.kind == "NAME" and t.value not in KEYWORDS:
            self.advance()
            return str(t.value)
        raise self.fail(f"{what} needs a label (a number or a name), got {self.describe(t)}")

    # --------------------------------------------------------------------- statements
    def block(self, ends: Callable[[], bool], opener: Token, what: str,
              closer: str = "") -> list[ast.Stmt]:
        body: list[ast.Stmt] = []
        self.nest(opener)
        while True:
            while self.tok.kind == "NEWLINE":
                self.advance()
            if self.tok.kind == "EOF" or self.tok.kind == "DIRECTIVE":
                if ends():
                    self.depth -= 1
                    return body
                need = f"needs {closer}" if closer else "is not closed"
                raise ValError(f"{what} (opened here) {need}", opener.line, opener.col)
            if ends():
                self.depth -= 1
                return body
            body.extend(self.line())

    def line(self) -> list[ast.Stmt]:
        """One source line: an optional label, then an optional instruction."""
        out: list[ast.Stmt] = []
        t = self.tok
        if t.kind == "NUMBER":
            if not t.text.isdigit():
                raise self.fail(f"a line label must be a whole number, got {t.text}")
            self.advance()
            out.append(ast.Label(t.line, t.col, self.text_of(t.line), str(int(t.text))))
        elif (t.kind == "NAME" and t.value not in KEYWORDS and self.ahead().kind == "OP"
              and self.ahead().value == ":"):
            self.advance()
            self.advance()
            out.append(ast.Label(t.line, t.col, self.text_of(t.line), str(t.value)))
        if not self.at_eol():
            out.append(self.statement())
        if not self.at_eol():
            raise self.fail(f"unexpected {self.describe(self.tok)}: one instruction per line")
        return out

    def statement(self) -> ast.Stmt:
        t = self.tok
        if t.kind == "PNAME" or (t.kind == "NAME" and t.value not in KEYWORDS):
            name = self.expect_name("expected a name", allow_pname=True)
            if not self.is_op("="):
                if name.kind == "NAME" and self.tok.kind != "OP":
                    raise self.fail(f"unknown instruction {name.text!r}", name)
                raise self.fail(f"expected '=' after {name.text!r}, got "
                                f"{self.describe(self.tok)}")
            self.advance()
            e = self.expression(f"expected a value after '{name.text} ='")
            kind = "loc" if name.kind == "PNAME" else "auto"
            return ast.Assign(t.line, t.col, self.text_of(t.line), str(name.value), e, kind,
                              name.col)
        if t.kind != "NAME":
            raise self.fail(f"expected an instruction, got {self.describe(t)}")
        handler = getattr(self, "s_" + str(t.value), None)
        if handler is None:
            raise self.fail(f"{t.value} cannot start an instruction here")
        self.advance()
        stmt: ast.Stmt = handler(t, self.text_of(t.line))
        return stmt

    # motion -----------------------------------------------------------------------
    def s_MOVE(self, t: Token, text: str, verb: str = "MOVE") -> ast.Stmt:
        if (verb == "MOVE" and self.is_word("X", "Y", "Z") and self.ahead().kind == "OP"
                and self.ahead().value == "("):
            axis = str(self.advance().value)
            self.advance()
            d = self.expression(f"MOVE {axis}( needs a distance in mm")
            self.expect_op(")", f"MOVE {axis}(distance)")
            self.end_of(verb)
            return ast.AxisMove(t.line, t.col, text, axis, d)
        target = self.expression(f"{verb} needs a location")
        via = None
        if verb == "MOVE" and self.is_word("VIA"):
            self.advance()
            via = self.expression("MOVE ... VIA needs a location after VIA")
        self.end_of(verb)
        return ast.Motion(t.line, t.col, text, verb, target, via)

    def s_MOVES(self, t: Token, text: str) -> ast.Stmt:
        return self.s_MOVE(t, text, "MOVES")

    def s_APPRO(self, t: Token, text: str, verb: str = "APPRO") -> ast.Stmt:
        target = self.expression(f"{verb} needs a location")
        if not self.is_op(","):
            raise self.fail(f"{verb} needs a distance after the location")
        self.advance()
        d = self.expression(f"{verb} needs a distance (mm) after the comma")
        self.end_of(verb)
        return ast.Motion(t.line, t.col, text, verb, target, None, (d,))

    def s_APPROS(self, t: Token, text: str) -> ast.Stmt:
        return self.s_APPRO(t, text, "APPROS")

    def s_DEPART(self, t: Token, text: str, verb: str = "DEPART") -> ast.Stmt:
        d = self.expression(f"{verb} needs a distance in mm")
        self.end_of(verb)
        return ast.Motion(t.line, t.col, text, verb, None, None, (d,))

    def s_DEPARTS(self, t: Token, text: str) -> ast.Stmt:
        return self.s_DEPART(t, text, "DEPARTS")

    def s_DRAW(self, t: Token, text: str) -> ast.Stmt:
        args = self.expr_list("DRAW needs distances dx[, dy[, dz]] in mm")
        if len(args) > 3:
            raise ValError("DRAW takes at most three distances (dx, dy, dz)", args[3].line,
                           args[3].col)
        self.end_of("DRAW")
        return ast.Motion(t.line, t.col, text, "DRAW", None, None, tuple(args))

    def _noarg(self, t: Token, text: str) -> ast.Stmt:
        self.end_of(str(t.value))
        return ast.Motion(t.line, t.col, text, str(t.value))

    s_READY = s_ALIGN = _noarg

    def s_DELAY(self, t: Token, text: str) -> ast.Stmt:
        d = self.expression("DELAY needs a time in seconds")
        self.end_of("DELAY")
        return ast.Motion(t.line, t.col, text, "DELAY", None, None, (d,))

    def s_DMOVE(self, t: Token, text: str) -> ast.Stmt:
        self.expect_op("(", "DMOVE (J1, change) or DMOVE (J1, J2) (change1, change2)")
        first = self.expr_list("DMOVE needs joints and changes")
        self.expect_op(")", "DMOVE's list")
        if self.is_op("("):
            self.advance()
            deltas = self.expr_list("DMOVE needs one change per joint")
            self.expect_op(")", "DMOVE's list of changes")
            joints = [self.joint_ref(e) for e in first]
            if len(deltas) != len(joints):
                raise ValError(f"DMOVE names {len(joints)} joints but gives {len(deltas)} "
                               "changes", t.line, t.col)
        else:
            if len(first) != 2:
                raise ValError("DMOVE (J1, change) needs one joint and one change; for "
                               "several joints write DMOVE (J1, J2) (c1, c2)", t.line, t.col)
            joints, deltas = [self.joint_ref(first[0])], [first[1]]
        self.end_of("DMOVE")
        return ast.DMove(t.line, t.col, text, tuple(joints), tuple(deltas))

    @staticmethod
    def joint_ref(e: ast.Expr) -> int:
        if isinstance(e, ast.Name):
            m = _JOINT_REF.match(e.name)
            if m:
                return int(m.group(1))
        if isinstance(e, ast.Num) and float(e.value).is_integer():
            return int(e.value)
        raise ValError("expected a joint such as J1 or 1", e.line, e.col)

    def s_DRIVE(self, t: Token, text: str) -> ast.Stmt:
        args = self.expr_list("DRIVE needs joint, change, speed")
        if len(args) != 3:
            raise ValError("DRIVE needs three values: joint, change, speed (percent)",
                           t.line, t.col)
        self.end_of("DRIVE")
        return ast.Drive(t.line, t.col, text, *args)

    # speed and configuration --------------------------------------------------------
    def s_SPEED(self, t: Token, text: str) -> ast.Stmt:
        v = self.expression("SPEED needs a value (percent, or a tool speed with IPS/MMPS)")
        unit = "%"
        if self.is_word("IPS", "MMPS"):
            unit = str(self.advance().value)
        always = False
        if self.is_word("ALWAYS"):
            self.advance()
            always = True
        self.end_of("SPEED")
        return ast.Speed(t.line, t.col, text, v, unit, always)

    def s_ACCEL(self, t: Token, text: str) -> ast.Stmt:
        args = self.expr_list("ACCEL needs an acceleration percent")
        if len(args) > 2:
            raise ValError("ACCEL takes acceleration[, deceleration] percent", args[2].line,
                           args[2].col)
        self.end_of("ACCEL")
        return ast.Accel(t.line, t.col, text, args[0], args[1] if len(args) > 1 else None)

    def _config(self, t: Token, text: str) -> ast.Stmt:
        self.end_of(str(t.value))
        return ast.Config(t.line, t.col, text, str(t.value))

    s_LEFTY = s_RIGHTY = s_ABOVE = s_BELOW = s_FLIP = s_NOFLIP = _config

    def s_TOOL(self, t: Token, text: str) -> ast.Stmt:
        loc = None if self.at_eol() else self.expression("TOOL needs a transformation")
        self.end_of("TOOL")
        return ast.Tool(t.line, t.col, text, loc)

    def s_BASE(self, t: Token, text: str) -> ast.Stmt:
        args = self.expr_list("BASE needs a transformation or dx, dy, dz[, z rotation]")
        if len(args) not in (1, 3, 4):
            raise ValError("BASE needs a transformation or dx, dy, dz[, z rotation]",
                           t.line, t.col)
        self.end_of("BASE")
        return ast.Base(t.line, t.col, text, tuple(args))

    # end effector ---------------------------------------------------------------------
    def _hand(self, t: Token, text: str) -> ast.Stmt:
        verb = str(t.value)
        amount, unit = None, ""
        if verb in ("CLOSE", "CLOSEI") and not self.at_eol():
            amount = self.expression(f"{verb} takes a finger gap (MM) or a force (LB)")
            if not self.is_word("MM", "LB"):
                raise self.fail(f"{verb} {'n'}: say MM (finger gap) or LB (grip force) after "
                                "the number")
            unit = str(self.advance().value)
        self.end_of(verb)
        return ast.Hand(t.line, t.col, text, verb, amount, unit)

    s_OPEN = s_OPENI = s_CLOSE = s_CLOSEI = s_CENTER = s_RELAX = _hand

    def s_GRASP(self, t: Token, text: str) -> ast.Stmt:
        w = self.expression("GRASP needs the smallest finger gap (mm) that holds a part")
        label = None
        if self.is_op(","):
            self.advance()
            label = self.label_ref("GRASP width,")
        self.end_of("GRASP")
        return ast.Grasp(t.line, t.col, text, w, label)

    def s_OPERATE(self, t: Token, text: str) -> ast.Stmt:
        self.expect_word("TOOL", "OPERATE TOOL (SPEED n RPM)")
        paren = self.is_op("(")
        if paren:
            self.advance()
        self.expect_word("SPEED", "OPERATE TOOL (SPEED n RPM)")
        rpm = self.expression("OPERATE TOOL (SPEED n RPM) needs a speed")
        self.expect_word("RPM", "OPERATE TOOL (SPEED n RPM)")
        if paren:
            self.expect_op(")", "OPERATE TOOL (SPEED n RPM)")
        self.end_of("OPERATE")
        return ast.Operate(t.line, t.col, text, rpm)

    # signals ------------------------------------------------------------------------
    def s_SIGNAL(self, t: Token, text: str) -> ast.Stmt:
        items = self.signal_items("SIGNAL")
        self.end_of("SIGNAL")
        return ast.Signal(t.line, t.col, text, items)

    def s_WAIT(self, t: Token, text: str) -> ast.Stmt:
        e = self.expression("WAIT needs an input number or a condition")
        if self.is_op(","):
            self.advance()
            if not self.is_word("ON", "OFF"):
                raise self.fail("WAIT n, ...: expected ON or OFF")
            state = self.advance().value == "ON"
            self.end_of("WAIT")
            return ast.Wait(t.line, t.col, text, ((e, state),))
        self.end_of("WAIT")
        cond_like = (isinstance(e, ast.Call) and e.name == "SIG") or (
            isinstance(e, ast.Binary) and e.op in ("==", "<>", "<", ">", "<=", ">=", "AND",
                                                   "OR")) or (
            isinstance(e, ast.Unary) and e.op == "NOT")
        if cond_like:
            return ast.Wait(t.line, t.col, text, (), e)
        return ast.Wait(t.line, t.col, text, ((e, None),))

    def s_REACT(self, t: Token, text: str, immediate: bool = False) -> ast.Stmt:
        verb = "REACTI" if immediate else "REACT"
        sig = self.expression(f"{verb} needs an input number")
        if not self.is_op(","):
            raise self.fail(f"{verb} needs a program name after the input number")
        self.advance()
        prog = self.expect_name(f"{verb} n, needs the name of the program to call")
        self.end_of(verb)
        return ast.React(t.line, t.col, text, sig, str(prog.value), immediate)

    def s_REACTI(self, t: Token, text: str) -> ast.Stmt:
        return self.s_REACT(t, text, True)

    def s_IGNORE(self, t: Token, text: str) -> ast.Stmt:
        sig = self.expression("IGNORE needs an input number")
        self.end_of("IGNORE")
        return ast.Ignore(t.line, t.col, text, sig)

    def s_IFSIG(self, t: Token, text: str) -> ast.Stmt:
        items = self.signal_items("IFSIG")
        if not self.is_word("THEN", "GOTO"):
            raise self.fail("IFSIG signals needs THEN label")
        self.advance()
        label = self.label_ref("IFSIG ... THEN")
        self.end_of("IFSIG")
        return ast.IfSig(t.line, t.col, text, items, label)

    # program control ------------------------------------------------------------------
    def s_GOTO(self, t: Token, text: str) -> ast.Stmt:
        label = self.label_ref("GOTO")
        self.end_of("GOTO")
        return ast.Goto(t.line, t.col, text, label)

    def s_IF(self, t: Token, text: str) -> ast.Stmt:
        cond = self.expression("IF needs a condition")
        if self.is_word("GOTO") or (self.is_word("THEN") and not self.ahead().kind in (
                "NEWLINE", "EOF")):
            self.advance()
            label = self.label_ref("IF ... THEN")
            self.end_of("IF")
            return ast.IfGoto(t.line, t.col, text, cond, label)
        if not self.is_word("THEN"):
            raise self.fail(f"IF condition needs THEN, got {self.describe(self.tok)}")
        self.advance()
        then = self.block(lambda: self.is_word("ELSE", "END"), t, "IF", "END")
        if self.tok.kind in ("EOF", "DIRECTIVE"):
            raise ValError("IF (opened here) needs END", t.line, t.col)
        orelse: list[ast.Stmt] = []
        if self.is_word("ELSE"):
            e = self.advance()
            self.end_of("ELSE")
            orelse = self.block(lambda: self.is_word("END"), e, "IF ... ELSE", "END")
            if not self.is_word("END"):
                raise ValError("IF ... ELSE (opened here) needs END", e.line, e.col)
        self.close_end(t, "IF")
        return ast.IfBlock(t.line, t.col, text, cond, tuple(then), tuple(orelse))

    def close_end(self, opener: Token, what: str) -> None:
        end = self.tok
        if not self.is_word("END") or self.is_word("BRANCH", tok=self.ahead()):
            raise ValError(f"{what} (opened here) needs END", opener.line, opener.col)
        self.advance()
        self.end_of("END")
        del end

    def s_DO(self, t: Token, text: str) -> ast.Stmt:
        self.end_of("DO (a loop: DO, then instructions on the next lines, then UNTIL)")
        body = self.block(lambda: self.is_word("UNTIL"), t, "DO", "UNTIL condition")
        if not self.is_word("UNTIL"):
            raise ValError("DO (opened here) needs UNTIL condition", t.line, t.col)
        self.advance()
        cond = self.expression("UNTIL needs a condition")
        self.end_of("UNTIL")
        return ast.DoUntil(t.line, t.col, text, tuple(body), cond)

    def s_WHILE(self, t: Token, text: str) -> ast.Stmt:
        cond = self.expression("WHILE needs a condition")
        if self.is_word("DO"):
            self.advance()
        self.end_of("WHILE")
        body = self.block(lambda: self.is_word("END"), t, "WHILE", "END")
        self.close_end(t, "WHILE")
        return ast.While(t.line, t.col, text, cond, tuple(body))

    def s_FOR(self, t: Token, text: str) -> ast.Stmt:
        var = self.expect_name("FOR needs a loop variable")
        self.expect_op("=", "FOR variable = start TO stop")
        start = self.expression("FOR needs a start value")
        self.expect_word("TO", "FOR variable = start TO stop")
        stop = self.expression("FOR ... TO needs a stop value")
        step = None
        if self.is_word("STEP"):
            self.advance()
            step = self.expression("STEP needs a value")
        self.end_of("FOR")
        body = self.block(lambda: self.is_word("END"), t, "FOR", "END")
        self.close_end(t, "FOR")
        return ast.For(t.line, t.col, text, str(var.value), start, stop, step, tuple(body))

    def s_CALL(self, t: Token, text: str) -> ast.Stmt:
        name = self.expect_name("CALL needs a program or branch name")
        self.end_of("CALL")
        return ast.CallProg(t.line, t.col, text, str(name.value))

    def s_GOSUB(self, t: Token, text: str) -> ast.Stmt:
        label = self.label_ref("GOSUB")
        self.end_of("GOSUB")
        return ast.Gosub(t.line, t.col, text, label)

    def s_RETURN(self, t: Token, text: str) -> ast.Stmt:
        self.end_of("RETURN")
        return ast.Return(t.line, t.col, text)

    def s_BRANCH(self, t: Token, text: str) -> ast.Stmt:
        name = self.expect_name("BRANCH needs a name")
        self.end_of("BRANCH")
        body = self.block(lambda: self.is_word("END") and self.is_word(
            "BRANCH", tok=self.ahead()), t, f"BRANCH {name.value}", "END BRANCH")
        self.advance()
        self.advance()
        self.end_of("END BRANCH")
        return ast.Branch(t.line, t.col, text, str(name.value), tuple(body))

    def s_END(self, t: Token, text: str) -> ast.Stmt:
        if self.is_word("BRANCH"):
            raise self.fail("END BRANCH without BRANCH", t)
        raise self.fail("END without an open IF, WHILE or FOR", t)

    def s_ELSE(self, t: Token, text: str) -> ast.Stmt:
        raise self.fail("ELSE without IF ... THEN", t)

    def s_UNTIL(self, t: Token, text: str) -> ast.Stmt:
        raise self.fail("UNTIL without DO", t)

    # assignments ----------------------------------------------------------------------
    def _assign(self, t: Token, text: str, kind: str, verb: str) -> ast.Stmt:
        name = self.expect_name(f"{verb} needs a name", allow_pname=kind == "loc")
        if kind == "loc" and verb == "POINT" and self.at_eol():
            return ast.Here(t.line, t.col, text, str(name.value))
        self.expect_op("=", f"{verb} {name.text} = value")
        e = self.expression(f"{verb} {name.text} = needs a value")
        self.end_of(verb)
        return ast.Assign(t.line, t.col, text, str(name.value), e, kind, name.col)

    def s_SET(self, t: Token, text: str) -> ast.Stmt:
        return self._assign(t, text, "loc", "SET")

    def s_POINT(self, t: Token, text: str) -> ast.Stmt:
        return self._assign(t, text, "loc", "POINT")

    def s_DEFINE(self, t: Token, text: str) -> ast.Stmt:
        return self._assign(t, text, "loc", "DEFINE")

    def s_SETI(self, t: Token, text: str) -> ast.Stmt:
        return self._assign(t, text, "int", "SETI")

    def s_HERE(self, t: Token, text: str) -> ast.Stmt:
        name = self.expect_name("HERE needs a location name", allow_pname=True)
        self.end_of("HERE")
        return ast.Here(t.line, t.col, text, str(name.value))

    def s_TYPE(self, t: Token, text: str) -> ast.Stmt:
        items = [] if self.at_eol() else self.expr_list("TYPE needs text or values")
        self.end_of("TYPE")
        return ast.TypeOut(t.line, t.col, text, tuple(items))

    def _simple(self, t: Token, text: str) -> ast.Stmt:
        self.end_of(str(t.value))
        return ast.Simple(t.line, t.col, text, str(t.value))

    s_PAUSE = s_PROCEED = s_STOP = s_HALT = s_NOP = _simple

    # ------------------------------------------------------------------------ programs
    def module(self) -> ast.Module:
        while self.tok.kind == "NEWLINE":
            self.advance()
        if self.tok.kind != "DIRECTIVE":
            first = self.tok
            body = self.block(lambda: self.tok.kind in ("EOF", "DIRECTIVE"), first, "program")
            if self.tok.kind == "DIRECTIVE":
                raise self.fail(f"{self.tok.text} after instructions: put every instruction "
                                "inside .PROGRAM name ... .END, or use no .PROGRAM at all")
            return ast.Module(1, 1, (ast.Program(1, 1, "MAIN", tuple(body)),))
        programs: list[ast.Program] = []
        while self.tok.kind != "EOF":
            d = self.tok
            if d.kind != "DIRECTIVE" or d.value != ".PROGRAM":
                raise self.fail(f"expected .PROGRAM name, got {self.describe(d)} (every "
                                "instruction belongs inside .PROGRAM ... .END)")
            self.advance()
            name = self.expect_name(".PROGRAM needs a name")
            if self.is_op("("):  # VAL II argument lists are accepted only when empty
                self.advance()
                self.expect_op(")", "program parameters are not supported")
            self.end_of(".PROGRAM")
            if any(p.name == name.value for p in programs):
                raise self.fail(f"program {name.value} is defined twice", name)
            body = self.block(lambda: self.tok.kind == "DIRECTIVE", d,
                              f".PROGRAM {name.value}", ".END")
            if self.tok.value != ".END":
                raise ValError(f".PROGRAM {name.value} (opened here) needs .END", d.line,
                               d.col)
            self.advance()
            self.end_of(".END")
            while self.tok.kind == "NEWLINE":
                self.advance()
            programs.append(ast.Program(d.line, d.col, str(name.value), tuple(body)))
        return ast.Module(1, 1, tuple(programs))


def parse(source: str) -> ast.Module:
    """Parse VAL source into a :class:`~armkit.val.ast.Module` (syntax only; see
    :func:`armkit.val.checker.check` for names and arguments).

    Raises
    ------
    ValError
        With line and column, on a syntax error.
    """
    try:
        with paused_gc():
            return _Parser(source).module()
    except RecursionError:  # pragma: no cover - MAX_NESTING stops it first
        raise ValError("the program is nested too deeply (parentheses or blocks)") from None


def parse_statement(source: str) -> list[ast.Stmt]:
    """Parse one line (as typed at the monitor or after ``DO``).

    >>> parse_statement("SPEED 50")[0].unit
    '%'
    """
    p = _Parser(source)
    out = p.line()
    if p.tok.kind == "NEWLINE":
        p.advance()
    if p.tok.kind != "EOF":
        raise p.fail("one instruction per line")
    return out


def parse_expression(source: str) -> ast.Expr:
    """Parse an expression alone.

    >>> parse_expression("1 + 2 * 3").op
    '+'
    """
    p = _Parser(source)
    e = p.expression()
    if not p.at_eol():
        raise p.fail(f"unexpected {p.describe(p.tok)} after the expression")
    return e

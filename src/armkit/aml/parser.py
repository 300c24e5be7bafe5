"""The AML parser: tokens -> syntax tree (:mod:`armkit.aml.ast`), every node with its line
and column. A syntax error raises :class:`armkit.errors.AmlError` naming what was expected.

Statements (each simple one ends with ``;``, which may be left out before ``ELSE``)::

    NAME: SUBR(p1, p2); statements END;     -- a subroutine
    NAME: NEW expr;                         -- a new variable (STATIC: the same)
    NAME = expr;                            -- assignment
    NAME(args);                             -- a call: MOVE(...), DMOVE(...), a SUBR, ...
    IF expr THEN statement [ELSE statement]
    BEGIN statements END;
    WHILE expr DO statement
    REPEAT statements UNTIL expr;
    RETURN(expr);  RETURN;

>>> p = parse("IF N GT 1 THEN MOVE(J1, 10) ELSE DMOVE(J1, -5);")
>>> s = p.body[0]; type(s.then).__name__, s.else_.call.name, s.cond.op
('CallStmt', 'DMOVE', 'GT')
>>> parse("MOVE(J1, 10)")
Traceback (most recent call last):
...
armkit.errors.AmlError: line 1, col 13: expected ';' after the statement, got the end of the program
"""
from __future__ import annotations

from armkit.aml import ast as A
from armkit.aml.lexer import Token, tokenize
from armkit.errors import AmlError
from armkit.program.gc_pause import paused_gc

__all__ = ["MAX_EXPR_DEPTH", "MAX_NESTING", "parse"]

COMPARISONS = {"EQ", "NE", "LT", "LE", "GT", "GE"}
#: words that cannot name a variable
RESERVED = {"IF", "THEN", "ELSE", "BEGIN", "END", "WHILE", "DO", "REPEAT", "UNTIL",
            "RETURN", "SUBR", "NEW", "STATIC", "AND", "OR", "NOT", "EULER", "ROT",
            *COMPARISONS}
#: How deeply an AML program may nest: statements in statements (IF, WHILE, BEGIN, ...),
#: parentheses, aggregates, signs, NOT and ``**``. Deeper is an :class:`AmlError` at the
#: place where the limit is crossed. Long flat chains (``1 + 1 + ... + 1``) and long
#: programs are not nesting: they have no limit. Documented in ``docs/aml.md``.
MAX_NESTING = 40
#: levels of one expression tree, a chain of operators (its left-deep spine) counting as
#: one level: the compiler and the evaluator recurse on the rest
MAX_EXPR_DEPTH = 60


def _show(t: Token) -> str:
    if t.kind == "EOF":
        return "the end of the program"
    if t.kind == "STRING":
        return repr(t.text)
    return f"'{t.text}'"


class _Parser:
    def __init__(self, source: str) -> None:
        self.toks = tokenize(source)
        self.i = 0
        self.depth = 0
        self.level = 0

    # ------------------------------------------------------------------ helpers
    @property
    def tok(self) -> Token:
        return self.toks[self.i]

    def peek(self, k: int = 1) -> Token:
        return self.toks[min(self.i + k, len(self.toks) - 1)]

    def next(self) -> Token:
        t = self.toks[self.i]
        if t.kind != "EOF":
            self.i += 1
        return t

    def fail(self, what: str, t: Token | None = None) -> AmlError:
        t = t or self.tok
        return AmlError(f"expected {what}, got {_show(t)}", t.line, t.col)

    def is_op(self, op: str, t: Token | None = None) -> bool:
        t = t or self.tok
        return t.kind == "OP" and t.value == op

    def is_word(self, w: str, t: Token | None = None) -> bool:
        t = t or self.tok
        return t.kind == "NAME" and t.value == w

    def expect_op(self, op: str, what: str) -> Token:
        if not self.is_op(op):
            raise self.fail(what)
        return self.next()

    def expect_word(self, w: str, what: str) -> Token:
        if not self.is_word(w):
            raise self.fail(what)
        return self.next()

    def end_simple(self) -> None:
        """The ``;`` that ends a simple statement (optional before ELSE)."""
        if self.is_op(";"):
            self.next()
        elif not self.is_word("ELSE"):
            raise self.fail("';' after the statement")

    def enter(self, t: Token) -> None:
        self.depth += 1
        if self.depth > MAX_NESTING:
            raise AmlError(f"nesting deeper than {MAX_NESTING} levels (statements, "
                           "parentheses, aggregates, signs): split it with variables or "
                           "subroutines", t.line, t.col)

    # ------------------------------------------------------------------ statements
    def program(self, source: str) -> A.Program:
        body = []
        while self.tok.kind != "EOF":
            body.append(self.statement(top=True))
        return A.Program(1, 1, tuple(body), source)

    def statements(self, *ends: str) -> tuple[A.Stmt, ...]:
        body = []
        while not any(self.is_word(e) for e in ends):
            if self.tok.kind == "EOF":
                raise self.fail(" or ".join(ends))
            body.append(self.statement())
        return tuple(body)

    def statement(self, top: bool = False) -> A.Stmt:
        t = self.tok
        self.enter(t)
        try:
            return self._statement(t, top)
        finally:
            self.depth -= 1

    def _statement(self, t: Token, top: bool) -> A.Stmt:
        if self.is_op(";"):
            self.next()
            return A.Block(t.line, t.col, ())
        if t.kind != "NAME":
            raise self.fail("a statement")
        w = str(t.value)
        if w == "IF":
            self.next()
            cond = self.expr()
            self.expect_word("THEN", "THEN after IF's condition")
            then = self.statement()
            else_ = None
            if self.is_word("ELSE"):
                self.next()
                else_ = self.statement()
            return A.If(t.line, t.col, cond, then, else_)
        if w == "BEGIN":
            self.next()
            body = self.statements("END")
            self.next()
            self.end_simple()
            return A.Block(t.line, t.col, body)
        if w == "WHILE":
            self.next()
            cond = self.expr()
            self.expect_word("DO", "DO after WHILE's condition")
            return A.While(t.line, t.col, cond, self.statement())
        if w == "REPEAT":
            self.next()
            body = self.statements("UNTIL")
            self.next()
            cond = self.expr()
            self.end_simple()
            return A.Repeat(t.line, t.col, body, cond)
        if w == "RETURN":
            self.next()
            value = None
            if not self.is_op(";") and not self.is_word("ELSE"):
                value = self.expr()
            self.end_simple()
            return A.Return(t.line, t.col, value)
        if w in ("END", "ELSE", "THEN", "UNTIL", "DO"):
            raise AmlError(f"{w} without a matching "
                           f"{ {'END': 'BEGIN or SUBR', 'ELSE': 'IF ... THEN', 'THEN': 'IF', 'UNTIL': 'REPEAT', 'DO': 'WHILE'}[w] }",
                           t.line, t.col)
        nxt = self.peek()
        if self.is_op(":", nxt):
            return self.definition(t, top)
        if self.is_op("=", nxt):
            self.name_ok(t)
            self.next()
            self.next()
            value = self.expr()
            self.end_simple()
            return A.Assign(t.line, t.col, w, value)
        if w in RESERVED:
            raise self.fail("a statement")
        self.next()
        args: tuple[A.Expr, ...] = ()
        if self.is_op("("):
            args = self.arguments()
        elif not self.is_op(";"):
            raise self.fail(f"'(' or ';' after {t.text} (a call), or '=' or ':' (a "
                            "variable)")
        self.end_simple()
        return A.CallStmt(t.line, t.col, A.Call(t.line, t.col, w, args))

    def name_ok(self, t: Token) -> None:
        if t.value in RESERVED:
            raise AmlError(f"{t.value} is a reserved word; it cannot name a variable or "
                           "a subroutine", t.line, t.col)

    def definition(self, t: Token, top: bool) -> A.Stmt:
        self.name_ok(t)
        self.next()
        self.next()                          # ':'
        if self.is_word("SUBR"):
            s = self.tok
            if not top:
                raise AmlError("a SUBR is defined at the top level of the program, not "
                               "inside a subroutine or a block", s.line, s.col)
            self.next()
            params: list[str] = []
            if self.is_op("("):
                self.next()
                while not self.is_op(")"):
                    p = self.tok
                    if p.kind != "NAME" or p.value in RESERVED:
                        raise self.fail("a parameter name")
                    if p.value in params:
                        raise AmlError(f"parameter {p.value} is named twice", p.line, p.col)
                    params.append(str(p.value))
                    self.next()
                    if self.is_op(","):
                        self.next()
                    elif not self.is_op(")"):
                        raise self.fail("',' or ')' in the parameter list")
                self.next()
            self.expect_op(";", f"';' after SUBR{'(...)' if params else ''}")
            body = self.statements("END")
            self.next()
            if self.is_op(";"):
                self.next()
            return A.Subr(t.line, t.col, str(t.value), tuple(params), body)
        if self.is_word("NEW") or self.is_word("STATIC"):
            self.next()
            value = self.expr()
            self.end_simple()
            return A.Declare(t.line, t.col, str(t.value), value)
        raise self.fail(f"SUBR or NEW after '{t.text}:'")

    # ------------------------------------------------------------------ expressions
    def arguments(self) -> tuple[A.Expr, ...]:
        self.expect_op("(", "'('")
        args = []
        if not self.is_op(")"):
            while True:
                args.append(self.expr())
                if self.is_op(","):
                    self.next()
                    continue
                if not self.is_op(")"):
                    raise self.fail("',' or ')' in the argument list")
                break
        self.next()
        return tuple(args)

    def expr(self) -> A.Expr:
        t = self.tok
        self.level += 1
        try:
            e = self._expr()
        finally:
            self.level -= 1
        if self.level == 0 and _tree_depth(e) > MAX_EXPR_DEPTH:
            raise AmlError(f"an expression nested more than {MAX_EXPR_DEPTH} deep: split it "
                           "with variables", t.line, t.col)
        return e

    def _expr(self) -> A.Expr:
        t = self.tok
        self.enter(t)
        try:
            if self.is_word("IF"):
                self.next()
                cond = self.expr()
                self.expect_word("THEN", "THEN in the conditional value IF ... THEN ... "
                                 "ELSE ...")
                a = self.expr()
                self.expect_word("ELSE", "ELSE: a conditional value needs both branches")
                return A.IfExpr(t.line, t.col, cond, a, self.expr())
            return self.disjunction()
        finally:
            self.depth -= 1

    def disjunction(self) -> A.Expr:
        left = self.conjunction()
        while self.is_word("OR"):
            t = self.next()
            left = A.Binary(t.line, t.col, "OR", left, self.conjunction())
        return left

    def conjunction(self) -> A.Expr:
        left = self.negation()
        while self.is_word("AND"):
            t = self.next()
            left = A.Binary(t.line, t.col, "AND", left, self.negation())
        return left

    def negation(self) -> A.Expr:
        if self.is_word("NOT"):
            t = self.next()
            self.enter(t)
            try:
                return A.Unary(t.line, t.col, "NOT", self.negation())
            finally:
                self.depth -= 1
        return self.comparison()

    def comparison(self) -> A.Expr:
        left = self.sum()
        t = self.tok
        if (t.kind == "NAME" and t.value in COMPARISONS) or self.is_op("="):
            self.next()
            op = "EQ" if t.value == "=" else str(t.value)
            return A.Binary(t.line, t.col, op, left, self.sum())
        return left

    def sum(self) -> A.Expr:
        left = self.term()
        while self.is_op("+") or self.is_op("-"):
            t = self.next()
            left = A.Binary(t.line, t.col, str(t.value), left, self.term())
        return left

    def term(self) -> A.Expr:
        left = self.unary()
        while self.is_op("*") or self.is_op("/"):
            t = self.next()
            left = A.Binary(t.line, t.col, str(t.value), left, self.unary())
        return left

    def unary(self) -> A.Expr:
        if self.is_op("-") or self.is_op("+"):
            t = self.next()
            self.enter(t)
            try:
                e = self.unary()
            finally:
                self.depth -= 1
            return e if t.value == "+" else A.Unary(t.line, t.col, "-", e)
        base = self.postfix()
        if self.is_op("**"):
            t = self.next()
            self.enter(t)
            try:
                return A.Binary(t.line, t.col, "**", base, self.unary())
            finally:
                self.depth -= 1
        return base

    def postfix(self) -> A.Expr:
        e = self.primary()
        if self.is_word("EULER"):
            t = self.tok
            rot = self.euler()
            if not isinstance(e, (A.Agg, A.Name, A.Call)):
                raise AmlError("EULER ROT follows a position <x, y, z>", t.line, t.col)
            return A.FrameLit(e.line, e.col, e, rot)
        return e

    def euler(self) -> A.EulerRot:
        t = self.next()                      # EULER
        self.expect_word("ROT", "ROT after EULER (EULER ROT(<rx, ry, rz>))")
        args = self.arguments()
        if len(args) != 1:
            raise AmlError(f"EULER ROT takes one aggregate <rx, ry, rz>, got {len(args)} "
                           "arguments", t.line, t.col)
        return A.EulerRot(t.line, t.col, args[0])

    def primary(self) -> A.Expr:
        t = self.tok
        if t.kind == "NUMBER":
            self.next()
            return A.Num(t.line, t.col, float(t.value))
        if t.kind == "STRING":
            self.next()
            return A.Str(t.line, t.col, str(t.value))
        if self.is_op("("):
            self.next()
            e = self.expr()
            self.expect_op(")", "')'")
            return e
        if self.is_op("<"):
            self.next()
            items = []
            if not self.is_op(">"):
                while True:
                    items.append(self.expr())
                    if self.is_op(","):
                        self.next()
                        continue
                    if not self.is_op(">"):
                        raise self.fail("',' or '>' in the aggregate <...> (compare with "
                                        "LT, GT, LE, GE: '<' and '>' are brackets)")
                    break
            self.next()
            return A.Agg(t.line, t.col, tuple(items))
        if self.is_op("$"):
            self.next()
            n = self.tok
            if n.kind != "NAME":
                raise self.fail("a subroutine name after '$'")
            self.next()
            return A.SubRef(t.line, t.col, str(n.value))
        if t.kind == "NAME":
            if t.value == "EULER":
                return self.euler()
            if t.value == "FRAME" and self.is_op("<", self.peek()):
                self.next()
                pos = self.primary()
                rot = self.euler() if self.is_word("EULER") else None
                return A.FrameLit(t.line, t.col, pos, rot)
            if t.value in RESERVED:
                raise self.fail("a value")
            self.next()
            if self.is_op("("):
                return A.Call(t.line, t.col, str(t.value), self.arguments())
            return A.Name(t.line, t.col, str(t.value))
        raise self.fail("a value")


def _tree_depth(e: A.Node) -> int:
    """Depth of an expression tree, the left operand of an operator at its operator's
    level (a left-deep chain ``1 + 1 + ... + 1`` is one level: the compiler walks it with a
    list). Iterative: the tree may be long."""
    best, stack = 0, [(e, 1)]
    while stack:
        n, d = stack.pop()
        best = max(best, d)
        if type(n) is A.Binary:
            stack.append((n.left, d))
            stack.append((n.right, d + 1))
            continue
        for f in getattr(n, "__dataclass_fields__", {}):
            v = getattr(n, f)
            for x in (v if isinstance(v, tuple) else (v,)):
                if isinstance(x, A.Node):
                    stack.append((x, d + 1))
    return best


def parse(source: str) -> A.Program:
    """The syntax tree of AML source.

    Raises
    ------
    AmlError
        The first syntax error, with its line and column.

    >>> [type(s).__name__ for s in parse("P: NEW <1, 2>; F: SUBR(A); RETURN(A); END;").body]
    ['Declare', 'Subr']
    """
    with paused_gc():        # a long program is a big tree of small records, no cycles
        return _Parser(source).program(source)

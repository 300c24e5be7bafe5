"""Evaluation of instruction-set expressions (:mod:`armkit.program.isa`) for the machine.

Numbers are floats (a comparison gives 1.0 or 0.0; any non-zero value is true); angles of
SIN, COS, TAN and ATAN2 are in degrees; DX, DY, DZ and DISTANCE give mm. Location values
are described in :mod:`armkit.program.locations`.

>>> from armkit.program import isa
>>> ev = Evaluator(reals={"N": 3.0}, locations={}, machine=None)
>>> ev.num(isa.Op(1, 1, "*", (isa.Real(1, 1, "N"), isa.Fn(1, 5, "COS", (isa.Const(1, 9, 60.0),)))))
1.5
"""
from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

import numpy as np

from armkit.errors import ValError
from armkit.program import isa
from armkit.program import locations as L
from armkit.units import DEG as _DEG

__all__ = ["Evaluator"]


#: the numeric operators with two operands (COMPOSE, of locations, is not one)
_BINARY = frozenset({"+", "-", "*", "/", "^", "MOD", "==", "<>", "<", ">", "<=", ">=",
                     "AND", "OR"})
_CMP: dict[str, Callable[[float, float], bool]] = {
    "==": lambda p, q: p == q, "<>": lambda p, q: p != q, "<": lambda p, q: p < q,
    ">": lambda p, q: p > q, "<=": lambda p, q: p <= q, ">=": lambda p, q: p >= q}


def _finite(x: float, e: isa.Expr) -> float:
    if not math.isfinite(x):
        raise ValError("arithmetic overflow (the value is not a finite number)", e.line, e.col)
    return x


class Evaluator:
    """Evaluates expressions against variables, locations and (through ``machine``) the
    controller's state (HERE, SIG, TIMER).

    ``machine`` provides ``here()`` (4, 4), ``here_joints()`` (n,), ``input(n)`` -> bool,
    ``time()`` -> float, ``pose_of(q)`` (4, 4) and ``joint_types``.
    """

    def __init__(self, reals: dict[str, float], locations: dict[str, L.Value],
                 machine: Any) -> None:
        self.reals = reals
        self.locations = locations
        self.m = machine

    # ---------------------------------------------------------------------------- numbers
    def num(self, e: isa.Expr) -> float:
        """Value of a numeric expression (plain float arithmetic: an overflow is caught by
        the finiteness checks; numpy work happens only inside location functions)."""
        return self._num(e)

    def _num(self, e: isa.Expr) -> float:
        t = type(e)
        if t is isa.Const:
            v = e.value  # type: ignore[attr-defined]
            if isinstance(v, str):
                raise ValError("a string is not a number", e.line, e.col)
            return float(v)
        if t is isa.Real:
            try:
                return self.reals[e.name]  # type: ignore[attr-defined]
            except KeyError:
                raise ValError(f"variable {e.name} has no value yet"  # type: ignore
                               + self._dash_hint(e.name), e.line, e.col) from None  # type: ignore
        if t is isa.Op:
            return self._op(e)  # type: ignore[arg-type]
        if t is isa.Fn:
            return self._fn(e)  # type: ignore[arg-type]
        raise ValError("expected a number, got a location", e.line, e.col)

    @staticmethod
    def _dash_hint(name: str) -> str:
        return (f" (names may contain '-': write subtraction with spaces, "
                f"{name.replace('-', ' - ')})" if "-" in name else "")

    def truth(self, e: isa.Expr) -> bool:
        return self.num(e) != 0.0

    def _truth(self, e: isa.Expr) -> bool:
        return self._num(e) != 0.0

    def _op(self, e: isa.Op) -> float:
        op, a = e.op, e.args
        if op == "NEG":
            return -self._num(a[0])
        if op == "NOT":
            return 0.0 if self._truth(a[0]) else 1.0
        left = a[0]
        if type(left) is not isa.Op or left.op not in _BINARY:  # type: ignore[attr-defined]
            return self._apply(e, self._num(left))
        # ``1 + 1 + ... + 1`` is a left-deep tree: walk its left spine with a list, then
        # apply the operators from the bottom up (the same order and short-circuits as
        # the recursion, without a Python frame per term)
        spine = [e]
        while type(left) is isa.Op and left.op in _BINARY:  # type: ignore[attr-defined]
            spine.append(left)  # type: ignore[arg-type]
            left = left.args[0]  # type: ignore[attr-defined]
        acc = self._num(left)
        apply = self._apply
        for node in reversed(spine):
            acc = apply(node, acc)
        return acc

    def _apply(self, e: isa.Op, x: float) -> float:
        """``x op right`` for a binary numeric ``e``, ``x`` the value of its left operand."""
        op, y_e = e.op, e.args[1]
        if op == "AND":
            return 1.0 if x != 0.0 and self._truth(y_e) else 0.0
        if op == "OR":
            return 1.0 if x != 0.0 or self._truth(y_e) else 0.0
        y = self._num(y_e)
        if op == "+":
            return _finite(x + y, e)
        if op == "-":
            return _finite(x - y, e)
        if op == "*":
            return _finite(x * y, e)
        if op in ("/", "MOD"):
            if y == 0.0:
                raise ValError("division by zero" if op == "/" else "MOD by zero",
                               e.line, e.col)
            return _finite(x / y, e) if op == "/" else math.fmod(x, y)
        if op == "^":
            try:
                r = x ** y
            except (OverflowError, ZeroDivisionError):
                raise ValError("arithmetic overflow in '^'", e.line, e.col) from None
            if isinstance(r, complex):
                raise ValError("a negative number to a fractional power has no real value",
                               e.line, e.col)
            return _finite(float(r), e)
        return 1.0 if _CMP[op](x, y) else 0.0

    def _fn(self, e: isa.Fn) -> float:
        n, a = e.name, e.args
        if n in ("DX", "DY", "DZ"):
            T = self._transform(a[0], n)
            return float(T["XYZ".index(n[1]), 3] / L.MM)
        if n == "DISTANCE":
            p, q = self._transform(a[0], n), self._transform(a[1], n)
            return _finite(math.dist(p[:3, 3].tolist(), q[:3, 3].tolist()) / L.MM, e)
        if n == "PI":
            return math.pi
        if n == "TIMER":
            return float(self.m.time())
        if n == "SIG":
            return 1.0 if all(self.m.signal_state(self._num(x), x) for x in a) else 0.0
        v = [self._num(x) for x in a]
        if n == "SIN":
            return math.sin(v[0] * _DEG)
        if n == "COS":
            return math.cos(v[0] * _DEG)
        if n == "TAN":
            return _finite(math.tan(v[0] * _DEG), e)
        if n == "ATAN2":
            return math.atan2(v[0], v[1]) / _DEG
        if n == "SQRT":
            if v[0] < 0:
                raise ValError(f"SQRT of a negative number ({v[0]:g})", e.line, e.col)
            return math.sqrt(v[0])
        if n == "ABS":
            return abs(v[0])
        if n == "INT":
            return float(math.trunc(v[0]))
        if n == "SIGN":
            return float(np.sign(v[0]))
        if n == "MAX":
            return max(v)
        if n == "MIN":
            return min(v)
        raise ValError(f"unknown function {n}", e.line, e.col)

    # -------------------------------------------------------------------------- locations
    def transform(self, e: isa.Expr, what: str) -> np.ndarray:
        """A location expression that must be one transformation (a precision point is
        converted through the robot's forward kinematics)."""
        try:
            with np.errstate(all="raise"):
                return self._transform(e, what)
        except FloatingPointError as err:
            raise ValError(f"arithmetic overflow ({err})", e.line, e.col) from None

    def _transform(self, e: isa.Expr, what: str) -> np.ndarray:
        v = self._loc(e)
        if isinstance(v, L.PrecisionPoint):
            return np.asarray(self.m.pose_of(v.q))
        if isinstance(v, L.Path):
            raise ValError(f"{what} needs one location, got a path", e.line, e.col)
        return v

    def loc(self, e: isa.Expr) -> L.Value:
        """Value of a location expression."""
        try:
            with np.errstate(all="raise"):
                return self._loc(e)
        except FloatingPointError as err:
            raise ValError(f"arithmetic overflow ({err})", e.line, e.col) from None

    def _loc(self, e: isa.Expr) -> L.Value:
        t = type(e)
        if t is isa.Loc:
            try:
                return self.locations[e.name]  # type: ignore[attr-defined]
            except KeyError:
                raise ValError(f"location {e.name} is not defined"  # type: ignore
                               + self._dash_hint(e.name), e.line, e.col) from None  # type: ignore
        if t is isa.Op and e.op == "COMPOSE":  # type: ignore[attr-defined]
            return self._compose(e)  # type: ignore[arg-type]
        if t is isa.Fn:
            try:
                return self._loc_fn(e)  # type: ignore[arg-type]
            except ValError as err:
                if err.line:
                    raise
                raise ValError(err.reason, e.line, e.col) from None
        raise ValError("expected a location, got a number", e.line, e.col)

    def _compose(self, e: isa.Op) -> L.Value:
        # ``A:B:C:...`` is a left-deep tree: its spine walked with a list (left first)
        spine = [e]
        left = e.args[0]
        while type(left) is isa.Op and left.op == "COMPOSE":  # type: ignore[attr-defined]
            spine.append(left)  # type: ignore[arg-type]
            left = left.args[0]  # type: ignore[attr-defined]
        acc = self._loc(left)
        for node in reversed(spine):
            acc = self._compose2(node, acc, self._loc(node.args[1]))
        return acc

    def _compose2(self, e: isa.Op, a: L.Value, b: L.Value) -> L.Value:
        if isinstance(a, L.PrecisionPoint) or isinstance(b, L.PrecisionPoint):
            raise ValError("a precision point cannot be part of a compound transformation",
                           e.line, e.col)
        if isinstance(a, L.Path) and isinstance(b, L.Path):
            raise ValError("two paths cannot be compounded", e.line, e.col)
        if isinstance(a, L.Path) or isinstance(b, L.Path):
            path, F = (a, b) if isinstance(a, L.Path) else (b, a)
            assert isinstance(path, L.Path) and isinstance(F, np.ndarray)
            pts = []
            for p in path.points:
                if isinstance(p, L.PrecisionPoint):
                    raise ValError("a path with precision points cannot be expressed in a "
                                   "frame", e.line, e.col)
                pts.append(F @ p)
            return L.Path(tuple(pts))
        return a @ b  # type: ignore[operator]

    def _loc_fn(self, e: isa.Fn) -> L.Value:
        n, a = e.name, e.args
        if n in ("TRANS", "POINT"):
            return L.trans(*[self._num(x) for x in a])
        if n == "PPOINT":
            return L.ppoint([self._num(x) for x in a], self.m.joint_types)
        if n == "NULL":
            return L.null()
        if n == "HERE":
            return np.array(self.m.here(), dtype=float)
        if n == "SHIFT":
            return L.shift(self._transform(a[0], "SHIFT"), *[self._num(x) for x in a[1:]])
        if n == "FRAME":
            return L.frame(*[self._transform(x, "FRAME") for x in a])
        if n == "INVERSE":
            return L.inverse(self._transform(a[0], "INVERSE"))
        if n == "PATH":
            pts: list[L.Value] = []
            for x in a:
                v = self._loc(x)
                pts.extend(v.points if isinstance(v, L.Path) else (v,))
            return L.Path(tuple(pts))
        raise ValError(f"unknown location function {n}", e.line, e.col)

"""A reader of the URScript subset armkit writes, and its replay.

Written from Universal Robots' *The URScript Programming Language* manual (the syntax of
``def``/``end``, ``if``/``elif``/``else``, ``while``, ``global``; the motion functions
``movej``, ``movel`` with ``a``, ``v``, ``r``; ``pose_trans``, ``pose_add``,
``get_actual_tcp_pose``, ``get_actual_joint_positions``, ``set_tcp``; the I/O functions
``set_digital_out``, ``get_digital_in``; ``sleep``, ``sync``, ``textmsg``, ``str_cat``,
``to_str``), not from the
writer: it shares no code with :mod:`armkit.export.urscript`. A pose is ``p[x, y, z, rx,
ry, rz]`` (metres, rotation vector). ``movej`` to a pose is solved, as the controller
does, for the solution nearest the present joints.

>>> prog = parse_urscript("def m():\\n  sleep(1)\\nend\\n")
>>> prog.main, prog.defs["m"][0][0]
('m', 'expr')
"""
from __future__ import annotations

import math
import re
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from armkit.errors import ExportError
from armkit.export.reader import Cursor, Tok, tokens
from armkit.export.replay import End, Replay, Return, VendorController

__all__ = ["UrProgram", "parse_urscript", "replay_urscript"]

_TOKEN = re.compile(r"""
    (?P<ws>[ \t\r]+) | (?P<nl>\n) | (?P<comment>\#[^\n]*) |
    (?P<num>\d+\.\d*(?:[eE][+-]?\d+)?|\.\d+(?:[eE][+-]?\d+)?|\d+(?:[eE][+-]?\d+)?) |
    (?P<str>"[^"\n]*") | (?P<id>[A-Za-z_][A-Za-z0-9_]*) |
    (?P<op>==|!=|<=|>=|[-+*/%=<>()\[\],:])
""", re.VERBOSE)
_READER = "URScript reader"
_KW = {"def", "end", "if", "elif", "else", "while", "global", "and", "or", "not", "True",
       "False", "return", "None", "halt"}


def _tokens(text: str) -> list[Tok]:
    return tokens(text, _TOKEN, _KW, _READER, fold_case=False)


@dataclass
class UrProgram:
    main: str = ""
    defs: dict[str, list[Any]] = field(default_factory=dict)


class _Parser(Cursor):
    def __init__(self, text: str, prog: UrProgram) -> None:
        super().__init__(_tokens(text), _READER)
        self.prog = prog

    def program(self) -> None:
        self.skip_nl()
        name = self.define()
        self.prog.main = name
        self.skip_nl()
        if self.peek().kind != "eof":        # a call of the program after its def
            self.stmt()

    def define(self) -> str:
        self.expect("def")
        name = self.next().text
        self.expect("(")
        self.expect(")")
        self.expect(":")
        self.eol()
        self.prog.defs[name] = self.stmts({"end"})
        self.expect("end")
        return name

    def stmts(self, ends: set[str]) -> list[Any]:
        out: list[Any] = []
        while True:
            self.skip_nl()
            if self.peek().text in ends:
                return out
            if self.peek().kind == "eof":
                raise ExportError("URScript reader: the file ends inside a block",
                                  self.peek().line)
            if self.peek().text == "def":
                self.define()
                continue
            out.append(self.stmt())

    def stmt(self) -> Any:
        tok = self.peek()
        line = tok.line
        if self.accept("if"):
            arms = []
            cond = self.expr()
            self.expect(":")
            arms.append((cond, self.stmts({"elif", "else", "end"})))
            orelse: list[Any] = []
            while True:
                if self.accept("elif"):
                    c = self.expr()
                    self.expect(":")
                    arms.append((c, self.stmts({"elif", "else", "end"})))
                elif self.accept("else"):
                    self.expect(":")
                    orelse = self.stmts({"end"})
                else:
                    break
            self.expect("end")
            return ("if", line, arms, orelse)
        if self.accept("while"):
            cond = self.expr()
            self.expect(":")
            body = self.stmts({"end"})
            self.expect("end")
            return ("while", line, cond, body)
        if self.accept("global"):
            self.next()
            self.eol()
            return ("pass", line)
        if self.accept("return"):
            self.expr()
            self.eol()
            return ("return", line)
        if self.accept("halt"):
            self.eol()
            return ("halt", line)
        if tok.kind == "id" and self.peek(1).text in ("=", "["):
            j = self.k
            name = self.next().text
            index = None
            if self.accept("["):
                index = self.expr()
                self.expect("]")
            if self.accept("="):
                value = self.expr()
                self.eol()
                return ("assign", line, name, index, value)
            self.k = j
        e = self.expr()
        self.eol()
        return ("expr", line, e)

    # -------------------------------------------------------------- expressions
    def expr(self) -> Any:
        return self.binary(("or",), self.conj)

    def conj(self) -> Any:
        return self.binary(("and",), self.neg)

    def neg(self) -> Any:
        if self.accept("not"):
            return ("not", self.neg())
        return self.rel()

    def rel(self) -> Any:
        return self.binary(("==", "!=", "<", ">", "<=", ">="), self.add)

    def add(self) -> Any:
        return self.binary(("+", "-"), self.mul)

    def mul(self) -> Any:
        return self.binary(("*", "/", "%"), self.unary)

    def unary(self) -> Any:
        if self.accept("-"):
            return ("neg", self.unary())
        return self.postfix()

    def postfix(self) -> Any:
        node = self.primary()
        while self.accept("["):
            node = ("index", node, self.expr())
            self.expect("]")
        return node

    def items(self, end: str) -> tuple[list[Any], dict[str, Any]]:
        args: list[Any] = []
        kw: dict[str, Any] = {}
        while not self.accept(end):
            if self.peek().kind == "id" and self.peek(1).text == "=":
                key = self.next().text
                self.next()
                kw[key] = self.expr()
            else:
                args.append(self.expr())
            self.accept(",")
        return args, kw

    def primary(self) -> Any:
        tok = self.next()
        if tok.kind == "num":
            return ("num", float(tok.text))
        if tok.kind == "str":
            return ("str", tok.text[1:-1])
        if tok.text in ("True", "False"):
            return ("num", tok.text == "True")
        if tok.text == "None":
            return ("num", None)
        if tok.text == "(":
            e = self.expr()
            self.expect(")")
            return e
        if tok.text == "[":
            args, _ = self.items("]")
            return ("list", args)
        if tok.kind == "id":
            if tok.text == "p" and self.accept("["):
                args, _ = self.items("]")
                return ("pose", args)
            if self.accept("("):
                args, kw = self.items(")")
                return ("call", tok.text, args, kw)
            return ("var", tok.text)
        raise ExportError(f"URScript reader: unexpected {tok.text!r}", tok.line)


def parse_urscript(text: str) -> UrProgram:
    """Parse one program (a ``def`` with nested ``def``\\ s)."""
    prog = UrProgram()
    _Parser(text, prog).program()
    return prog


# ============================================================================ replay
def _rotvec_R(r: list[float]) -> np.ndarray:
    v = np.asarray(r, dtype=float)
    th = float(np.linalg.norm(v))
    if th < 1e-15:
        return np.eye(3)
    k = v / th
    K = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + math.sin(th) * K + (1 - math.cos(th)) * K @ K


def _R_rotvec(R: np.ndarray) -> list[float]:
    c = max(-1.0, min(1.0, (float(np.trace(R)) - 1) / 2))
    th = math.acos(c)
    if th < 1e-12:
        return [0.0, 0.0, 0.0]
    if math.pi - th < 1e-6:
        M = (R + np.eye(3)) / 2
        i = int(np.argmax(np.diag(M)))
        k = M[:, i] / math.sqrt(M[i, i])
        return list(k * th)
    w = np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]]) / (2 * math.sin(th))
    return list(w * th)


@dataclass
class _Pose:
    v: list[float]

    def T(self) -> np.ndarray:
        T = np.eye(4)
        T[:3, :3] = _rotvec_R(self.v[3:])
        T[:3, 3] = self.v[:3]
        return T

    def __getitem__(self, k: int) -> float:
        return self.v[k]

    @staticmethod
    def of(T: np.ndarray) -> _Pose:
        return _Pose([float(x) for x in T[:3, 3]] + _R_rotvec(T[:3, :3]))


class _Replay(Replay):
    def __init__(self, prog: UrProgram, vc: VendorController) -> None:
        from armkit.model.limits import motion_limits

        super().__init__(prog, vc)
        lim = motion_limits(vc.robot)
        self.w = float(np.min(lim.qd_max))
        self.acc = float(np.min(lim.qdd_max))

    def eval(self, e: Any) -> Any:
        k = e[0]
        if k in ("num", "str"):
            return e[1]
        if k == "list":
            return [self.eval(x) for x in e[1]]
        if k == "pose":
            return _Pose([float(self.eval(x)) for x in e[1]])
        if k == "var":
            if e[1] not in self.vars:
                raise ExportError(f"URScript reader: unknown variable {e[1]}")
            return self.vars[e[1]]
        if k == "index":
            return self.eval(e[1])[int(self.eval(e[2]))]
        if k == "neg":
            return -self.eval(e[1])
        if k == "not":
            return not self.eval(e[1])
        if k == "op":
            op = e[1]
            a = self.eval(e[2])
            if op == "and":
                return bool(a) and bool(self.eval(e[3]))
            if op == "or":
                return bool(a) or bool(self.eval(e[3]))
            b = self.eval(e[3])
            return {"+": lambda: a + b, "-": lambda: a - b, "*": lambda: a * b,
                    "/": lambda: a / b, "%": lambda: a % b, "==": lambda: a == b,
                    "!=": lambda: a != b, "<": lambda: a < b, ">": lambda: a > b,
                    "<=": lambda: a <= b, ">=": lambda: a >= b}[op]()
        if k == "call":
            return self.call(e[1], e[2], e[3])
        raise ExportError(f"URScript reader: cannot evaluate {k}")

    def call(self, name: str, args: list[Any], kw: dict[str, Any]) -> Any:
        if name in self.prog.defs:
            self.call_routine(self.prog.defs[name])
            return None
        a = [self.eval(x) for x in args]
        k = {key: self.eval(v) for key, v in kw.items()}
        vc = self.vc
        if name in ("sin", "cos", "tan", "sqrt", "atan2"):
            return getattr(math, name)(*a)
        if name == "d2r":
            return math.radians(a[0])
        if name == "r2d":
            return math.degrees(a[0])
        if name == "norm":
            return abs(a[0])
        if name == "pow":
            return a[0] ** a[1]
        if name == "to_str":
            return str(a[0])
        if name == "str_cat":
            return f"{a[0]}{a[1]}"
        if name in ("textmsg", "sync"):
            return None
        if name == "sleep":
            vc.delay(a[0])
            return None
        if name == "get_actual_tcp_pose":
            return _Pose.of(vc.here())
        if name == "get_actual_joint_positions":
            return [float(x) for x in vc.vendor_joints()]
        if name == "pose_trans":
            return _Pose.of(a[0].T() @ a[1].T())
        if name == "pose_add":
            T = np.eye(4)
            T[:3, 3] = a[0].T()[:3, 3] + a[1].T()[:3, 3]
            T[:3, :3] = a[1].T()[:3, :3] @ a[0].T()[:3, :3]
            return _Pose.of(T)
        if name == "set_tcp":
            vc.set_tcp(a[0].T())
            return None
        if name == "set_digital_out":
            vc.out(int(a[0]), bool(a[1]))
            return None
        if name == "get_digital_in":
            return vc.input(int(a[0]))
        if name in ("movej", "movel"):
            v = float(k.get("v", a[2] if len(a) > 2 else 1.05))
            acc = float(k.get("a", a[1] if len(a) > 1 else 1.4))
            r = float(k.get("r", 0.0))
            frac = round(v / self.w, 9) if name == "movej" else self.last_frac
            if name == "movej":
                self.last_frac = frac
                self.last_acc = round(100.0 * acc / (frac * self.acc), 6)
            else:                    # movel: a percent of 1.2 m/s^2 (armkit's reading)
                self.last_acc = round(100.0 * acc / 1.2, 6)
            vc.speed(frac, v if name == "movel" else self.last_line, self.last_acc)
            target = a[0]
            if name == "movel":
                if self.via is not None:
                    raise ExportError("URScript replay: a movel after a blend")
                vc.move_line(target.T())
                return None
            if isinstance(target, _Pose):
                q = vc.solve(target.T(), None, "nearest")
            else:
                q = vc.armkit_joints(np.asarray(target, dtype=float))
            self.move_joints(q, blend=r > 0)
            return None
        raise ExportError(f"URScript reader: unknown function {name}")

    last_frac = 1.0
    last_acc = 100.0
    last_line = 0.5

    def stmt(self, s: Any) -> None:
        k = s[0]
        self.vc.line = s[1]
        if k == "if":
            self.branch(s[2], s[3])
        elif k == "while":
            cond, body = s[2], s[3]
            port = self.wait_port(cond, body)
            if port is not None:
                self.vc.wait(port[0], port[1])
                return
            while self.eval(cond):
                self.run(body)
        elif k == "assign":
            _k, _l, name, index, value = s
            v = self.eval(value)
            if index is None:
                self.vars[name] = v
                if name == "v_line":
                    self.last_line = float(v)
            else:
                self.vars[name][int(self.eval(index))] = v
        elif k == "expr":
            self.eval(s[2])
        elif k == "return":
            raise Return
        elif k == "halt":
            raise End

    @staticmethod
    def wait_port(cond: Any, body: list[Any]) -> tuple[int, bool] | None:
        """``while [not] get_digital_in(n): sync() end``: a wait for input n."""
        if len(body) != 1 or body[0][0] != "expr" or body[0][2][:2] != ("call", "sync"):
            return None
        neg = cond[0] == "not"
        c = cond[1] if neg else cond
        if c[0] == "call" and c[1] == "get_digital_in" and c[2][0][0] == "num":
            return int(c[2][0][1]), neg
        return None


def replay_urscript(text: str, robot: Any, cell: Any = None) -> list[Any]:
    """Parse URScript ``text`` and run its program on a
    :class:`~armkit.export.replay.VendorController`; returns the recorded events."""
    prog = parse_urscript(text)
    return _Replay(prog, VendorController(robot, cell)).play(prog.defs[prog.main])

"""A reader of the KRL subset armkit writes, and its replay.

Written from KUKA's *KUKA System Software 8 Operating and Programming Instructions for
System Integrators* (the ``DEF``/``END`` and ``DEFDAT``/``ENDDAT`` file structure, the
data types ``POS``, ``E6AXIS``, ``FRAME``, the geometric operator ``:``, ``PTP``, ``LIN``,
``WAIT FOR``, ``WAIT SEC``, the system variables ``$VEL_AXIS``, ``$ACC_AXIS``,
``$VEL.CP``, ``$OUT``, ``$IN``, ``$POS_ACT``, ``$AXIS_ACT``, ``$TOOL``), not from the
writer: it shares no code with :mod:`armkit.export.krl`. ``PTP`` to a ``POS`` picks the
arm's solution whose Status and Turn equal the target's (armkit's reading: Status bit 0
overhead area (LEFTY), bit 1 BELOW, bit 2 axis 5 negative; Turn bit i axis i + 1
negative); ``LIN`` keeps the configuration; the result of ``a:b`` takes the Status and
Turn of its ``POS`` operand (the left one when both are).

>>> p = parse_krl({"M.src": "DEF M( )\\n  WAIT SEC 1\\nEND\\n", "M.dat": "DEFDAT M\\nENDDAT\\n"})
>>> p.main, p.defs["M"][0][0]
('M', 'wait_sec')
"""
from __future__ import annotations

import math
import re
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from armkit.errors import ExportError
from armkit.export.reader import Cursor, Tok, tokens
from armkit.export.replay import Replay, Return, VendorController

__all__ = ["KrlProgram", "parse_krl", "replay_krl"]

_TOKEN = re.compile(r"""
    (?P<ws>[ \t\r]+) | (?P<nl>\n) | (?P<comment>;[^\n]*) | (?P<header>&[^\n]*) |
    (?P<num>\d+\.\d*(?:[eE][+-]?\d+)?|\.\d+(?:[eE][+-]?\d+)?|\d+(?:[eE][+-]?\d+)?) |
    (?P<id>[$A-Za-z_][A-Za-z0-9_]*) | (?P<op>==|<>|<=|>=|[-+*/=<>()\[\]{},.:])
""", re.VERBOSE)
_READER = "KRL reader"
_KW = {"DEF", "END", "DEFDAT", "ENDDAT", "DECL", "IF", "THEN", "ELSE", "ENDIF", "WHILE",
       "ENDWHILE", "REPEAT", "UNTIL", "FOR", "TO", "STEP", "ENDFOR", "WAIT", "SEC", "PTP",
       "LIN", "C_PTP", "AND", "OR", "NOT", "EXOR", "TRUE", "FALSE", "RETURN", "HALT",
       "INTERRUPT", "WHEN", "ON", "OFF"}


def _tokens(text: str) -> list[Tok]:
    return tokens(text, _TOKEN, _KW, _READER)


@dataclass
class KrlProgram:
    """``data`` name -> (type, initial value expression or None); ``defs`` name ->
    statements; ``main`` the first DEF of the .src."""

    main: str = ""
    data: dict[str, tuple[str, Any]] = field(default_factory=dict)
    defs: dict[str, list[Any]] = field(default_factory=dict)


class _Parser(Cursor):
    def __init__(self, text: str) -> None:
        super().__init__(_tokens(text), _READER)

    def dat(self, prog: KrlProgram) -> None:
        self.skip_nl()
        self.expect("DEFDAT")
        self.ident()
        self.eol()
        while True:
            self.skip_nl()
            if self.accept("ENDDAT"):
                return
            self.expect("DECL")
            typ = self.ident().upper()
            name = self.ident()
            init = self.expr() if self.accept("=") else None
            self.eol()
            prog.data[name.upper()] = (typ, init)

    def src(self, prog: KrlProgram) -> None:
        while True:
            self.skip_nl()
            if self.peek().kind == "eof":
                return
            self.expect("DEF")
            name = self.ident().upper()
            self.expect("(")
            self.expect(")")
            self.eol()
            prog.main = prog.main or name
            prog.defs[name] = self.stmts({"END"})
            self.expect("END")

    def stmts(self, ends: set[str]) -> list[Any]:
        out: list[Any] = []
        while True:
            self.skip_nl()
            if self.peek().text in ends:
                return out
            if self.peek().kind == "eof":
                raise ExportError("KRL reader: the file ends inside a DEF", self.peek().line)
            out.append(self.stmt())

    def stmt(self) -> Any:
        tok = self.peek()
        line = tok.line
        if self.accept("IF"):
            cond = self.expr()
            self.expect("THEN")
            then = self.stmts({"ELSE", "ENDIF"})
            orelse = self.stmts({"ENDIF"}) if self.accept("ELSE") else []
            self.expect("ENDIF")
            return ("if", line, cond, then, orelse)
        if self.accept("WHILE"):
            cond = self.expr()
            self.eol()
            body = self.stmts({"ENDWHILE"})
            self.expect("ENDWHILE")
            return ("while", line, cond, body)
        if self.accept("REPEAT"):
            self.eol()
            body = self.stmts({"UNTIL"})
            self.expect("UNTIL")
            return ("repeat", line, body, self.expr())
        if self.accept("FOR"):
            var = self.ident().upper()
            self.expect("=")
            a = self.expr()
            self.expect("TO")
            b = self.expr()
            step = self.expr() if self.accept("STEP") else ("num", 1.0)
            self.eol()
            body = self.stmts({"ENDFOR"})
            self.expect("ENDFOR")
            return ("for", line, var, a, b, step, body)
        if self.accept("WAIT"):
            if self.accept("SEC"):
                return ("wait_sec", line, self.expr())
            self.expect("FOR")
            return ("wait_for", line, self.expr())
        if tok.text in ("PTP", "LIN"):
            self.next()
            target = self.expr()
            cont = self.accept("C_PTP")
            return (tok.text.lower(), line, target, cont)
        if self.accept("INTERRUPT"):
            if self.accept("DECL"):
                prio = int(float(self.next().text))
                self.expect("WHEN")
                cond = self.expr()
                self.expect("DO")
                isr = self.ident().upper()
                self.expect("(")
                self.expect(")")
                return ("int_decl", line, prio, cond, isr)
            on = self.next().text == "ON"
            return ("int_on" if on else "int_off", line, int(float(self.next().text)))
        if self.accept("RETURN"):
            return ("return", line)
        if self.accept("HALT"):
            return ("halt", line)
        name = self.ident().upper()
        if self.accept("("):
            self.expect(")")
            return ("call", line, name)
        lhs: Any = ("var", name)
        while True:
            if self.accept("."):
                lhs = ("field", lhs, self.ident().upper())
            elif self.accept("["):
                lhs = ("index", lhs, self.expr())
                self.expect("]")
            else:
                break
        self.expect("=")
        return ("assign", line, lhs, self.expr())

    # -------------------------------------------------------------- expressions
    def expr(self) -> Any:
        return self.binary(("OR",), self.exor)

    def exor(self) -> Any:
        return self.binary(("EXOR",), self.conj)

    def conj(self) -> Any:
        return self.binary(("AND",), self.rel)

    def rel(self) -> Any:
        return self.binary(("==", "<>", "<", ">", "<=", ">="), self.add)

    def add(self) -> Any:
        return self.binary(("+", "-"), self.mul)

    def mul(self) -> Any:
        return self.binary(("*", "/"), self.unary)

    def unary(self) -> Any:
        if self.accept("NOT"):
            return ("not", self.unary())
        if self.accept("-"):
            return ("neg", self.unary())
        return self.geo()

    def geo(self) -> Any:
        left = self.postfix()
        while self.accept(":"):
            left = ("geo", left, self.postfix())
        return left

    def postfix(self) -> Any:
        node = self.primary()
        while True:
            if self.peek().text == "." and self.peek(1).kind == "id":
                self.next()
                node = ("field", node, self.ident().upper())
            elif self.accept("["):
                node = ("index", node, self.expr())
                self.expect("]")
            else:
                return node

    def primary(self) -> Any:
        tok = self.next()
        if tok.kind == "num":
            return ("num", float(tok.text))
        if tok.text in ("TRUE", "FALSE"):
            return ("bool", tok.text == "TRUE")
        if tok.text == "(":
            e = self.expr()
            self.expect(")")
            return e
        if tok.text == "{":
            comps = []
            while not self.accept("}"):
                comp = self.ident().upper()
                neg = self.accept("-")
                v = self.next()
                if v.kind != "num":
                    raise ExportError("KRL reader: an aggregate holds constants", v.line)
                comps.append((comp, -float(v.text) if neg else float(v.text)))
                self.accept(",")
            return ("agg", comps)
        if tok.kind == "id":
            if self.accept("("):
                args = []
                while not self.accept(")"):
                    args.append(self.expr())
                    self.accept(",")
                return ("fn", tok.text.upper(), args)
            return ("var", tok.text.upper())
        raise ExportError(f"KRL reader: unexpected {tok.text!r} in an expression", tok.line)


def parse_krl(files: dict[str, str]) -> KrlProgram:
    """Parse a ``.src`` and its ``.dat`` (file name -> text)."""
    prog = KrlProgram()
    for name, text in files.items():
        if name.lower().endswith(".dat"):
            _Parser(text).dat(prog)
    for name, text in files.items():
        if name.lower().endswith(".src"):
            _Parser(text).src(prog)
    if not prog.main:
        raise ExportError("KRL reader: no DEF in the .src file")
    return prog


# ============================================================================ replay
def _abc_R(a: float, b: float, c: float) -> np.ndarray:
    """KUKA's orientation: R = Rz(A) Ry(B) Rx(C), degrees."""
    A, B, C = (math.radians(x) for x in (a, b, c))
    Rz = np.array([[math.cos(A), -math.sin(A), 0], [math.sin(A), math.cos(A), 0], [0, 0, 1]])
    Ry = np.array([[math.cos(B), 0, math.sin(B)], [0, 1, 0], [-math.sin(B), 0, math.cos(B)]])
    Rx = np.array([[1, 0, 0], [0, math.cos(C), -math.sin(C)], [0, math.sin(C), math.cos(C)]])
    return Rz @ Ry @ Rx


def _R_abc(R: np.ndarray) -> tuple[float, float, float]:
    b = math.atan2(-R[2, 0], math.hypot(R[0, 0], R[1, 0]))
    if math.hypot(R[0, 0], R[1, 0]) < 1e-12:
        a, c = math.atan2(-R[0, 1], R[1, 1]), 0.0
    else:
        a, c = math.atan2(R[1, 0], R[0, 0]), math.atan2(R[2, 1], R[2, 2])
    return math.degrees(a), math.degrees(b), math.degrees(c)


def _frame_T(v: dict[str, float]) -> np.ndarray:
    T = np.eye(4)
    T[:3, :3] = _abc_R(v.get("A", 0.0), v.get("B", 0.0), v.get("C", 0.0))
    T[:3, 3] = [v.get("X", 0.0) / 1000.0, v.get("Y", 0.0) / 1000.0, v.get("Z", 0.0) / 1000.0]
    return T


def _T_frame(T: np.ndarray, like: dict[str, float] | None = None) -> dict[str, float]:
    a, b, c = _R_abc(T[:3, :3])
    out = {"X": T[0, 3] * 1000.0, "Y": T[1, 3] * 1000.0, "Z": T[2, 3] * 1000.0,
           "A": a, "B": b, "C": c}
    if like is not None:
        for k in ("S", "T"):
            if k in like:
                out[k] = like[k]
    return out


def _areas(robot: Any, q: np.ndarray, robroot: np.ndarray) -> tuple[bool, bool]:
    """KUKA's areas for a robot without armkit's labels: (overhead: the wrist point at
    negative x of the A1 coordinate system, the robot root turned with axis 1; elbow
    below the line from axis 2 to the wrist point)."""
    T = np.asarray(robot.link_poses(q))
    pts, dirs = T[:, :3, 3], T[:, :3, 2]
    # wrist point: nearest points of axes 4 and 5, averaged
    p, u, r, v = pts[3], dirs[3], pts[4], dirs[4]
    uv = float(u @ v)
    den = 1.0 - uv * uv
    w0 = p - r
    if den > 1e-12:
        sc = (uv * float(v @ w0) - float(u @ w0)) / den
        tc = (float(v @ w0) - uv * float(u @ w0)) / den
        wrist = ((p + sc * u) + (r + tc * v)) / 2
    else:
        wrist = r
    k = dirs[0]
    x = robroot[:3, 0] - float(robroot[:3, 0] @ k) * k
    th = float(q[0])
    x_a1 = x * math.cos(th) + np.cross(k, x) * math.sin(th) + k * float(k @ x) * (1 - math.cos(th))
    overhead = float((wrist - pts[0]) @ x_a1) < 0
    line = wrist - pts[1]
    line = line / (np.linalg.norm(line) or 1.0)
    up = k - float(k @ line) * line
    return overhead, float((pts[2] - pts[1]) @ up) < 0


class _Replay(Replay):
    def __init__(self, prog: KrlProgram, vc: VendorController) -> None:
        super().__init__(prog, vc)
        self.sys: dict[str, Any] = {"$VEL_AXIS": {}, "$ACC_AXIS": {}, "$OUT": {},
                                    "$VEL": {"CP": 2.0}, "$APO": {"CPTP": 0.0},
                                    "$TOOL": {}, "$BASE": {}}
        self.interrupts_decl: dict[int, tuple[int, bool, str]] = {}  # prio -> port, on, isr
        self.watching: dict[int, int] = {}                          # port -> prio
        for name, (typ, init) in prog.data.items():
            self.vars[name] = self.eval(init) if init is not None else \
                (0.0 if typ in ("REAL", "INT") else False if typ == "BOOL" else {})

    # ------------------------------------------------------------- configuration
    def status_turn(self, q: np.ndarray) -> tuple[int, int]:
        v = self.vc.vm.sign * q + self.vc.vm.offset
        labels = self.robot.config_of(q)
        if {"LEFTY", "RIGHTY"} & labels and {"ABOVE", "BELOW"} & labels:
            over, low = "LEFTY" in labels, "BELOW" in labels
        else:
            over, low = _areas(self.robot, q, self.vc.vm.base)
        s = (1 if over else 0) | (2 if low else 0) | (4 if v[4] < -1e-9 else 0)
        t = 0
        for k in range(6):
            if v[k] < -1e-9:           # |angle| below 1e-9 rad: zero, not negative
                t |= 1 << k
        return s, t

    def base(self) -> np.ndarray:
        """$BASE: the frame the Cartesian targets are in, in the robot's base frame."""
        b = self.sys["$BASE"]
        return _frame_T(b) if b else np.eye(4)

    def pos_act(self) -> dict[str, float]:
        T = np.linalg.solve(self.base(), self.vc.here())
        out = _T_frame(T)
        out["S"], out["T"] = (float(x) for x in self.status_turn(self.vc.ctl.q))
        return out

    def axis_act(self) -> dict[str, float]:
        v = self.vc.vendor_joints()
        return {f"A{k + 1}": (math.degrees(x) if t == "R" else x * 1000.0)
                for k, (x, t) in enumerate(zip(v, self.robot.joint_types))}

    # --------------------------------------------------------------- expressions
    def eval(self, e: Any) -> Any:
        k = e[0]
        if k in ("num", "bool"):
            return e[1]
        if k == "agg":
            return dict(e[1])
        if k == "var":
            n = e[1]
            if n == "$POS_ACT":
                return self.pos_act()
            if n == "$AXIS_ACT":
                return self.axis_act()
            if n == "$NULLFRAME":
                return {"X": 0.0, "Y": 0.0, "Z": 0.0, "A": 0.0, "B": 0.0, "C": 0.0}
            if n in self.sys:
                return self.sys[n]
            if n in self.vars:
                return self.vars[n]
            raise ExportError(f"KRL reader: unknown variable {n}")
        if k == "field":
            return self.eval(e[1])[e[2]]
        if k == "index":
            base = e[1]
            idx = int(self.eval(e[2]))
            if base == ("var", "$IN"):
                return self.vc.input(idx)
            return self.eval(base)[idx]
        if k == "neg":
            return -self.eval(e[1])
        if k == "not":
            return not self.eval(e[1])
        if k == "geo":
            a, b = self.eval(e[1]), self.eval(e[2])
            T = _frame_T(a) @ _frame_T(b)
            like = a if "S" in a else b if "S" in b else None
            return _T_frame(T, like)
        if k == "op":
            a, b, op = self.eval(e[2]), self.eval(e[3]), e[1]
            return {"+": lambda: a + b, "-": lambda: a - b, "*": lambda: a * b,
                    "/": lambda: a / b, "==": lambda: a == b, "<>": lambda: a != b,
                    "<": lambda: a < b, ">": lambda: a > b, "<=": lambda: a <= b,
                    ">=": lambda: a >= b, "AND": lambda: bool(a) and bool(b),
                    "OR": lambda: bool(a) or bool(b), "EXOR": lambda: bool(a) != bool(b)}[op]()
        if k == "fn":
            a = [self.eval(x) for x in e[2]]
            n = e[1]
            if n in ("SIN", "COS", "TAN"):
                return getattr(math, n.lower())(math.radians(a[0]))
            if n == "ATAN2":
                return math.degrees(math.atan2(a[0], a[1]))
            if n == "SQRT":
                return math.sqrt(a[0])
            if n == "ABS":
                return abs(a[0])
            raise ExportError(f"KRL reader: unknown function {n}")
        raise ExportError(f"KRL reader: cannot evaluate {k}")

    def assign(self, target: Any, value: Any) -> None:
        if isinstance(value, dict):
            value = dict(value)
        if target[0] == "var":
            n = target[1]
            if n in self.sys:
                self.sys[n] = value
            else:
                self.vars[n] = value
            return
        holder = self.eval(target[1])
        key = target[2] if target[0] == "field" else int(self.eval(target[2]))
        if target[1] == ("var", "$OUT"):
            self.vc.out(key, bool(value))
        holder[key] = value

    # ---------------------------------------------------------------- statements
    def reaction(self, port: int) -> None:
        """Run the interrupt routine of the switched-on interrupt on input ``port``."""
        prio = self.watching.pop(port, None)
        if prio is not None:
            self.run(self.prog.defs[self.interrupts_decl[prio][2]])

    def stmt(self, s: Any) -> None:
        k = s[0]
        self.vc.line = s[1]
        if k == "if":
            self.branch([(s[2], s[3])], s[4])
        elif k == "while":
            while self.eval(s[2]):
                self.run(s[3])
        elif k == "repeat":
            while True:
                self.run(s[2])
                if self.eval(s[3]):
                    break
        elif k == "for":
            a, b, step = self.eval(s[3]), self.eval(s[4]), self.eval(s[5])
            x = a
            while (step >= 0 and x <= b) or (step < 0 and x >= b):
                self.vars[s[2]] = x
                self.run(s[6])
                x += step
            self.vars[s[2]] = x
        elif k == "wait_sec":
            self.vc.delay(self.eval(s[2]))
        elif k == "wait_for":
            self.wait_for(s[2])
        elif k in ("ptp", "lin"):
            self.motion(k, s[2], s[3])
        elif k == "assign":
            self.assign(s[2], self.eval(s[3]))
        elif k == "call":
            self.call_routine(self.prog.defs[s[2]])
        elif k == "return":
            raise Return
        elif k == "halt":
            pass
        elif k == "int_decl":
            cond = s[3]
            if not (cond[0] == "op" and cond[1] == "==" and cond[2][0] == "index"
                    and cond[2][1] == ("var", "$IN") and cond[3][0] == "bool"):
                raise ExportError("KRL reader: an interrupt condition other than "
                                  "$IN[n] == TRUE/FALSE", s[1])
            self.interrupts_decl[s[2]] = (int(self.eval(cond[2][2])), cond[3][1], s[4])
        elif k == "int_on":
            port, on, _isr = self.interrupts_decl[s[2]]
            self.watching[port] = s[2]
            self.vc.ctl.watch(port, on=on)
        elif k == "int_off":
            port = self.interrupts_decl[s[2]][0]
            if self.watching.pop(port, None) is not None:
                self.vc.ctl.unwatch(port)

    def wait_for(self, cond: Any) -> None:
        c = cond
        neg = False
        if c[0] == "not":
            c, neg = c[1], True
        if c[0] == "index" and c[1] == ("var", "$IN"):
            self.vc.wait(int(self.eval(c[2])), not neg)
            return
        self.wait_until(cond)

    def motion(self, kind: str, target: Any, cont: bool) -> None:
        vc = self.vc
        tool = self.sys["$TOOL"]
        vc.set_tcp(_frame_T(tool))
        va, aa = self.sys["$VEL_AXIS"], self.sys["$ACC_AXIS"]
        frac = min(va.get(k, 100.0) for k in range(1, 7)) / 100.0
        acc = min(aa.get(k, 100.0) for k in range(1, 7))
        vc.speed(frac, float(self.sys["$VEL"]["CP"]), acc)
        t = self.eval(target)
        if "A1" in t:                                   # an E6AXIS: joints
            cur = self.axis_act()
            vals = [t.get(f"A{k + 1}", cur[f"A{k + 1}"]) for k in range(self.robot.n)]
            v = np.array([math.radians(x) if jt == "R" else x / 1000.0
                          for x, jt in zip(vals, self.robot.joint_types)])
            q = vc.armkit_joints(v)
        elif kind == "lin":
            vc.move_line(self.base() @ _frame_T(t))
            return
        else:
            want = (int(t["S"]), int(t["T"]))
            q = vc.solve(self.base() @ _frame_T(t), lambda qq: self.status_turn(qq) == want,
                         f"S {want[0]} T {want[1]}")
        self.move_joints(q, blend=cont)


def replay_krl(files: dict[str, str], robot: Any, cell: Any = None) -> list[Any]:
    """Parse the KRL files and run the main DEF on a
    :class:`~armkit.export.replay.VendorController`; returns the recorded events."""
    prog = parse_krl(files)
    return _Replay(prog, VendorController(robot, cell)).play(prog.defs[prog.main])

"""A reader of the RAPID subset armkit writes, and its replay.

Written from ABB's *Technical reference manual, RAPID Instructions, Functions and Data
types* and *RAPID overview* (the module, routine and statement syntax; the data types
``robtarget``, ``jointtarget``, ``confdata``, ``speeddata``, ``tooldata``; the
instructions and functions listed in ``docs/export.md``), not from armkit's writer: it
shares no code with :mod:`armkit.export.rapid`. The replay runs the parsed module on a
:class:`~armkit.export.replay.VendorController`: ``MoveJ`` picks the arm's solution whose
``confdata`` equals the target's (quarter turns of axes 1, 4 and 6, and cfx), ``MoveL``
keeps the configuration, ``VelSet`` scales ``vmax`` and the TCP speed.

>>> prog = parse_rapid("MODULE M\\n PROC main()\\n  WaitTime 1;\\n ENDPROC\\nENDMODULE\\n")
>>> sorted(prog.procs), prog.procs["main"][0][0]
(['main'], 'call')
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

__all__ = ["RapidProgram", "parse_rapid", "replay_rapid"]

_TOKEN = re.compile(r"""
    (?P<ws>[ \t\r]+) | (?P<nl>\n) | (?P<comment>![^\n]*) |
    (?P<num>\d+\.\d*(?:[eE][+-]?\d+)?|\.\d+(?:[eE][+-]?\d+)?|\d+(?:[eE][+-]?\d+)?) |
    (?P<str>"[^"\n]*") | (?P<id>[A-Za-z][A-Za-z0-9_]*) |
    (?P<op>:=|<>|<=|>=|[-+*/=<>()\[\],;.\\:])
""", re.VERBOSE)
_READER = "RAPID reader"
_KEYWORDS = {"MODULE", "ENDMODULE", "PROC", "ENDPROC", "CONST", "VAR", "PERS", "IF", "THEN",
             "ELSE", "ELSEIF", "ENDIF", "WHILE", "DO", "ENDWHILE", "FOR", "FROM", "TO",
             "STEP", "ENDFOR", "AND", "OR", "NOT", "XOR", "TRUE", "FALSE", "DIV", "MOD",
             "RETURN", "EXIT", "TRAP", "ENDTRAP", "CONNECT", "WITH"}
#: record fields of the data types the subset uses (component index)
_FIELDS = {"speeddata": {"v_tcp": 0, "v_ori": 1, "v_leax": 2, "v_reax": 3},
           "tooldata": {"robhold": 0, "tframe": 1, "tload": 2},
           "robtarget": {"trans": 0, "rot": 1, "robconf": 2, "extax": 3},
           "jointtarget": {"robax": 0, "extax": 1},
           "robjoint": {f"rax_{k}": k - 1 for k in range(1, 7)},
           "pose": {"trans": 0, "rot": 1},
           "pos": {"x": 0, "y": 1, "z": 2},
           "wobjdata": {"robhold": 0, "ufprog": 1, "ufmec": 2, "uframe": 3, "oframe": 4}}
_SUBTYPE = {("jointtarget", "robax"): "robjoint", ("tooldata", "tframe"): "pose",
            ("robtarget", "trans"): "pos"}


def _tokens(text: str) -> list[Tok]:
    return tokens(text, _TOKEN, _KEYWORDS, _READER, newlines=False)


@dataclass
class RapidProgram:
    """A parsed module: ``data`` name -> (storage, type, initial expression or None);
    ``procs`` name -> statement list."""

    name: str
    data: dict[str, tuple[str, str, Any]] = field(default_factory=dict)
    procs: dict[str, list[Any]] = field(default_factory=dict)
    traps: dict[str, list[Any]] = field(default_factory=dict)


class _Parser(Cursor):
    def __init__(self, text: str) -> None:
        super().__init__(_tokens(text), _READER)

    # ------------------------------------------------------------------ module
    def module(self) -> RapidProgram:
        self.expect("MODULE")
        prog = RapidProgram(self.ident())
        while self.peek().text in ("CONST", "VAR", "PERS"):
            storage = self.next().text
            typ = self.ident()
            name = self.ident()
            init = self.expr() if self.accept(":=") else None
            self.expect(";")
            prog.data[name] = (storage, typ, init)
        while self.peek().text in ("PROC", "TRAP"):
            if self.accept("TRAP"):
                name = self.ident()
                prog.traps[name] = self.stmts({"ENDTRAP"})
                self.expect("ENDTRAP")
                continue
            self.expect("PROC")
            name = self.ident()
            self.expect("(")
            self.expect(")")
            prog.procs[name] = self.stmts({"ENDPROC"})
            self.expect("ENDPROC")
        self.expect("ENDMODULE")
        return prog

    def stmts(self, ends: set[str]) -> list[Any]:
        out: list[Any] = []
        while self.peek().text not in ends:
            if self.peek().kind == "eof":
                raise ExportError("RAPID reader: the file ends inside a routine",
                                  self.peek().line)
            out.append(self.stmt())
        return out

    def stmt(self) -> Any:
        tok = self.peek()
        line = tok.line
        if self.accept("IF"):
            cond = self.expr()
            if not self.accept("THEN"):            # compact IF: one statement
                return ("if", line, [(cond, [self.stmt()])], [])
            arms = [(cond, self.stmts({"ELSEIF", "ELSE", "ENDIF"}))]
            orelse: list[Any] = []
            while True:
                if self.accept("ELSEIF"):
                    c = self.expr()
                    self.expect("THEN")
                    arms.append((c, self.stmts({"ELSEIF", "ELSE", "ENDIF"})))
                elif self.accept("ELSE"):
                    orelse = self.stmts({"ENDIF"})
                else:
                    break
            self.expect("ENDIF")
            return ("if", line, arms, orelse)
        if self.accept("WHILE"):
            cond = self.expr()
            self.expect("DO")
            body = self.stmts({"ENDWHILE"})
            self.expect("ENDWHILE")
            return ("while", line, cond, body)
        if self.accept("FOR"):
            var = self.ident()
            self.expect("FROM")
            a = self.expr()
            self.expect("TO")
            b = self.expr()
            step = self.expr() if self.accept("STEP") else ("num", 1.0)
            self.expect("DO")
            body = self.stmts({"ENDFOR"})
            self.expect("ENDFOR")
            return ("for", line, var, a, b, step, body)
        if self.accept("RETURN"):
            self.expect(";")
            return ("return", line)
        if self.accept("EXIT"):
            self.expect(";")
            return ("exit", line)
        if self.accept("CONNECT"):
            irq = self.ident()
            self.expect("WITH")
            trap = self.ident()
            self.expect(";")
            return ("connect", line, irq, trap)
        name = self.ident()
        if self.peek().text in (":=", "."):
            path = [name]
            while self.accept("."):
                path.append(self.ident())
            self.expect(":=")
            value = self.expr()
            self.expect(";")
            return ("assign", line, path, value)
        args, switches = self.arguments(";")
        self.expect(";")
        return ("call", line, name, args, switches)

    def arguments(self, end: str) -> tuple[list[Any], dict[str, Any]]:
        args: list[Any] = []
        switches: dict[str, Any] = {}
        while self.peek().text != end:
            if self.accept("\\"):
                sw = self.ident()
                switches[sw] = self.expr() if self.accept(":=") else True
            else:
                args.append(self.expr())
            if not self.accept(","):
                if self.peek().text == "\\":
                    continue
                break
        return args, switches

    # -------------------------------------------------------------- expressions
    def expr(self) -> Any:
        return self.binary(("OR", "XOR"), self.conj)

    def conj(self) -> Any:
        return self.binary(("AND",), self.neg)

    def neg(self) -> Any:
        if self.accept("NOT"):
            return ("not", self.neg())
        return self.rel()

    def rel(self) -> Any:
        return self.binary(("=", "<>", "<", ">", "<=", ">="), self.add)

    def add(self) -> Any:
        return self.binary(("+", "-"), self.mul)

    def mul(self) -> Any:
        return self.binary(("*", "/", "DIV", "MOD"), self.unary)

    def unary(self) -> Any:
        if self.accept("-"):
            return ("neg", self.unary())
        if self.accept("+"):
            return self.unary()
        return self.primary()

    def primary(self) -> Any:
        tok = self.next()
        if tok.kind == "num":
            return ("num", float(tok.text))
        if tok.kind == "str":
            return ("str", tok.text[1:-1])
        if tok.text in ("TRUE", "FALSE"):
            return ("bool", tok.text == "TRUE")
        if tok.text == "(":
            e = self.expr()
            self.expect(")")
            return e
        if tok.text == "[":
            items = []
            if not self.accept("]"):
                while True:
                    items.append(self.expr())
                    if self.accept("]"):
                        break
                    self.expect(",")
            return ("agg", items)
        if tok.kind == "id":
            if self.accept("("):
                args, switches = self.arguments(")")
                self.expect(")")
                return ("fn", tok.text, args, switches)
            node: Any = ("var", tok.text)
            while self.peek().text == "." and self.peek(1).kind == "id":
                self.next()
                node = ("field", node, self.ident())
            return node
        raise ExportError(f"RAPID reader: unexpected {tok.text!r} in an expression", tok.line)


def parse_rapid(text: str) -> RapidProgram:
    """Parse one module of the subset (see the module's doc)."""
    return _Parser(text).module()


# ============================================================================ replay
@dataclass
class _Rec:
    """A record value: its RAPID type and its components."""

    type: str
    items: list[Any]


def _quat_to_R(q: list[float]) -> np.ndarray:
    """RAPID's orient [q1, q2, q3, q4], q1 the scalar part, normalised."""
    w, x, y, z = (float(v) for v in q)
    n = math.sqrt(w * w + x * x + y * y + z * z)
    w, x, y, z = w / n, x / n, y / n, z / n
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                     [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                     [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


def _R_to_quat(R: np.ndarray) -> list[float]:
    t = float(np.trace(R))
    if t > 0:
        s = math.sqrt(t + 1.0) * 2
        q = [0.25 * s, (R[2, 1] - R[1, 2]) / s, (R[0, 2] - R[2, 0]) / s, (R[1, 0] - R[0, 1]) / s]
    else:
        i = int(np.argmax(np.diag(R)))
        j, k = (i + 1) % 3, (i + 2) % 3
        s = math.sqrt(1.0 + R[i, i] - R[j, j] - R[k, k]) * 2
        v = [0.0, 0.0, 0.0]
        v[i] = 0.25 * s
        v[j] = (R[j, i] + R[i, j]) / s
        v[k] = (R[k, i] + R[i, k]) / s
        q = [(R[k, j] - R[j, k]) / s, *v]
    return q


def _pose(rec: Any) -> np.ndarray:
    """(4, 4) of a robtarget or pose record, metres."""
    items = rec.items if isinstance(rec, _Rec) else rec
    T = np.eye(4)
    T[:3, :3] = _quat_to_R(items[1])
    T[:3, 3] = np.asarray(items[0], dtype=float) / 1000.0
    return T


def _plain(v: Any) -> Any:
    if isinstance(v, _Rec):
        return [_plain(x) for x in v.items]
    if isinstance(v, list):
        return [_plain(x) for x in v]
    return v


def _geometry(robot: Any, q: np.ndarray, base: np.ndarray) -> tuple[bool, bool]:
    """ABB's reading of the arm, for a robot without armkit's labels: (wrist centre behind
    axis 1, wrist centre behind the lower arm, i.e. the elbow below the shoulder-wrist
    line)."""
    frames = np.asarray(robot.link_poses(q))
    o = [f[:3, 3] for f in frames]
    z = [f[:3, 2] for f in frames]
    # the wrist centre: midpoint of the common perpendicular of axes 4 and 5
    n = np.cross(z[3], z[4])
    nn = float(n @ n)
    if nn < 1e-18:
        wc = o[4]
    else:
        t4 = float(np.cross(o[4] - o[3], z[4]) @ n) / nn
        t5 = float(np.cross(o[4] - o[3], z[3]) @ n) / nn
        wc = ((o[3] + t4 * z[3]) + (o[4] + t5 * z[4])) / 2
    a1 = z[0]
    fwd = base[:3, 0] - float(base[:3, 0] @ a1) * a1
    c, s = math.cos(q[0]), math.sin(q[0])
    fwd = fwd * c + np.cross(a1, fwd) * s + a1 * float(a1 @ fwd) * (1 - c)
    behind_axis1 = float((wc - o[0]) @ fwd) < 0
    line = (wc - o[1]) / (np.linalg.norm(wc - o[1]) or 1.0)
    up = a1 - float(a1 @ line) * line
    return behind_axis1, float((o[2] - o[1]) @ up) < 0


class _Replay(Replay):
    def __init__(self, prog: RapidProgram, vc: VendorController) -> None:
        super().__init__(prog, vc)
        self.types: dict[str, str] = {}
        self.override = 100.0
        self.accel = 100.0
        self.connected: dict[str, str] = {}      # interrupt -> trap routine
        self.ordered: dict[int, str] = {}        # input port -> interrupt (ISignalDI)
        for name, (_s, typ, init) in prog.data.items():
            self.types[name] = typ
            self.vars[name] = self.typed(typ, self.eval(init)) if init is not None else \
                self.default(typ)
        tool = self.vars.get("tArmkit")
        frame = self.tframe(tool) if tool is not None else None
        if frame is not None:
            vc.set_tcp(frame)

    def default(self, typ: str) -> Any:
        if typ == "num":
            return 0.0
        if typ == "bool":
            return False
        return None

    def typed(self, typ: str, v: Any) -> Any:
        if isinstance(v, list):
            return _Rec(typ, v)
        return v

    # -------------------------------------------------------------- confdata
    def confdata(self, q: np.ndarray) -> list[int]:
        """ABB's rule on the vendor joints (the reader's own reading of it)."""
        v = np.degrees(self.vc.vm.sign * q + self.vc.vm.offset)
        labels = self.robot.config_of(q)
        if {"LEFTY", "RIGHTY"} & labels and {"ABOVE", "BELOW"} & labels:
            behind1, behind2 = "LEFTY" in labels, "BELOW" in labels
        else:
            behind1, behind2 = _geometry(self.robot, q, self.vc.vm.base)
        neg5 = v[4] < -1e-9 * 180 / math.pi        # within 1e-9 rad of zero: not negative
        cfx = 4 * behind1 + 2 * behind2 + (1 if neg5 else 0)
        return [math.floor(v[0] / 90.0 + 1e-12), math.floor(v[3] / 90.0 + 1e-12),
                math.floor(v[5] / 90.0 + 1e-12), cfx]

    # ------------------------------------------------------------ expressions
    def eval(self, e: Any) -> Any:
        k = e[0]
        if k in ("num", "str", "bool"):
            return e[1]
        if k == "agg":
            return [self.eval(x) for x in e[1]]
        if k == "var":
            n = e[1]
            if n == "pi":
                return math.pi
            if n in self.vars:
                return self.vars[n]
            if n in ("vmax", "fine", "z10", "tool0", "wobj0"):
                return n
            if re.fullmatch(r"d[io]\d+", n):
                return n
            if n.startswith("ir"):
                return n
            raise ExportError(f"RAPID reader: unknown data {n}")
        if k == "field":
            rec = self.eval(e[1])
            return rec.items[_FIELDS[rec.type][e[2]]]
        if k == "neg":
            return -self.eval(e[1])
        if k == "not":
            return not self.eval(e[1])
        if k == "op":
            a, b = self.eval(e[2]), self.eval(e[3])
            op = e[1]
            return {"+": lambda: a + b, "-": lambda: a - b, "*": lambda: a * b,
                    "/": lambda: a / b, "=": lambda: a == b, "<>": lambda: a != b,
                    "<": lambda: a < b, ">": lambda: a > b, "<=": lambda: a <= b,
                    ">=": lambda: a >= b, "AND": lambda: bool(a) and bool(b),
                    "OR": lambda: bool(a) or bool(b), "XOR": lambda: bool(a) != bool(b),
                    "DIV": lambda: float(int(a // b)), "MOD": lambda: float(a % b)}[op]()
        if k == "fn":
            return self.function(e[1], [self.eval(a) for a in e[2]],
                                 {s: self.eval(v) if not isinstance(v, bool) else v
                                  for s, v in e[3].items()})
        raise ExportError(f"RAPID reader: cannot evaluate {k}")

    def function(self, name: str, a: list[Any], sw: dict[str, Any]) -> Any:
        if name in ("Sin", "Cos", "Tan"):
            return getattr(math, name.lower())(math.radians(a[0]))
        if name == "ATan2":
            return math.degrees(math.atan2(a[0], a[1]))
        if name == "Sqrt":
            return math.sqrt(a[0])
        if name == "Abs":
            return abs(a[0])
        if name == "Trunc":
            return float(math.trunc(a[0]))
        if name == "Pow":
            return float(a[0]) ** float(a[1])
        if name == "Min":
            return min(a)
        if name == "NumToStr":
            return f"{a[0]:.{int(a[1])}f}"
        if name == "DInput":
            return 1.0 if self.vc.input(int(a[0][2:])) else 0.0
        if name == "Offs":
            rt = _plain(a[0])
            p = [rt[0][0] + a[1], rt[0][1] + a[2], rt[0][2] + a[3]]
            return _Rec("robtarget", [p, rt[1], rt[2], rt[3]])
        if name == "RelTool":
            rt = _plain(a[0])
            R = _quat_to_R(rt[1])
            d = R @ np.array([a[1], a[2], a[3]], dtype=float)
            p = [rt[0][i] + float(d[i]) for i in range(3)]
            return _Rec("robtarget", [p, rt[1], rt[2], rt[3]])
        if name == "CRobT":
            tool = sw.get("Tool")
            T = self.vc.pose_of(self.vc.vendor_joints(), self.tframe(tool))
            T = np.linalg.solve(self.wframe(sw.get("WObj")), T)
            return _Rec("robtarget", [list(T[:3, 3] * 1000.0), _R_to_quat(T[:3, :3]),
                                      self.confdata(self.vc.ctl.q), [9e9] * 6])
        if name == "CJointT":
            v = self.vc.vendor_joints()
            vals = [math.degrees(x) if t == "R" else x * 1000.0
                    for x, t in zip(v, self.robot.joint_types)]
            return _Rec("jointtarget", [_Rec("robjoint", vals), [9e9] * 6])
        if name == "CalcRobT":
            v = self.joints_si(a[0])
            T = np.linalg.solve(self.wframe(sw.get("WObj")), self.vc.pose_of(v, self.tframe(a[1])))
            q = self.vc.armkit_joints(v)
            return _Rec("robtarget", [list(T[:3, 3] * 1000.0), _R_to_quat(T[:3, :3]),
                                      self.confdata(q), [9e9] * 6])
        raise ExportError(f"RAPID reader: unknown function {name}")

    def wframe(self, wobj: Any) -> np.ndarray:
        """The work object's frame (user frame times object frame) in the controller's
        base frame; wobj0 (none given) is the base frame itself."""
        if wobj is None or wobj == "wobj0":
            return np.eye(4)
        w = _plain(wobj)
        return _pose(w[3]) @ _pose(w[4])

    def tframe(self, tool: Any) -> np.ndarray | None:
        if tool is None or tool == "tool0":
            return None if tool is None else np.eye(4)
        return _pose(_plain(tool)[1])

    def joints_si(self, jt: Any) -> np.ndarray:
        vals = _plain(jt)[0]
        return np.array([math.radians(x) if t == "R" else x / 1000.0
                         for x, t in zip(vals[:self.robot.n], self.robot.joint_types)])

    # ------------------------------------------------------------- statements
    def reaction(self, port: int) -> None:
        """Run the trap routine of the interrupt ordered on input ``port`` (ISignalDI
        \\Single: once, then the interrupt is no longer ordered)."""
        irq = self.ordered.pop(port, None)
        if irq is not None and irq in self.connected:
            for s in self.prog.traps[self.connected[irq]]:
                self.stmt(s)

    def stmt(self, s: Any) -> None:
        k = s[0]
        self.vc.line = s[1]
        if k == "if":
            self.branch(s[2], s[3])
        elif k == "while":
            guard = 0
            while self.eval(s[2]):
                self.run(s[3])
                guard += 1
                if guard > 100000:
                    raise ExportError("RAPID replay: a WHILE loop does not end", s[1])
        elif k == "for":
            var, a, b, step = s[2], self.eval(s[3]), self.eval(s[4]), self.eval(s[5])
            saved = self.vars.get(var)
            x = a
            while (step >= 0 and x <= b) or (step < 0 and x >= b):
                self.vars[var] = x
                self.run(s[6])
                x += step
            if saved is None:
                self.vars.pop(var, None)
            else:
                self.vars[var] = saved
        elif k == "assign":
            path, value = s[2], self.eval(s[3])
            if len(path) == 1:
                self.vars[path[0]] = self.typed(self.types.get(path[0], ""), value)
            else:
                rec = self.vars[path[0]]
                for f in path[1:-1]:
                    idx = _FIELDS[rec.type][f]
                    sub = rec.items[idx]
                    if not isinstance(sub, _Rec):
                        sub = _Rec(_SUBTYPE.get((rec.type, f), ""), list(sub))
                        rec.items[idx] = sub
                    rec = sub
                rec.items[_FIELDS[rec.type][path[-1]]] = _plain(value) if \
                    isinstance(value, _Rec) and rec.type == "tooldata" else value
        elif k == "return":
            raise Return
        elif k == "exit":
            raise End
        elif k == "connect":
            self.connected[s[2]] = s[3]
        else:
            self.call(s)

    def call(self, s: Any) -> None:
        _k, line, name, args, sw_exprs = s
        if name in self.prog.procs:
            self.call_routine(self.prog.procs[name])
            return
        a = [self.eval(x) for x in args]
        vc = self.vc
        sw = {key: self.eval(v) if not isinstance(v, bool) else v
              for key, v in sw_exprs.items()}
        if name in ("MoveJ", "MoveL", "MoveAbsJ"):
            target, speed, zone, tool = a[:4]
            wf = self.wframe(sw.get("WObj"))
            frame = self.tframe(tool)
            vc.set_tcp(np.eye(4) if frame is None else frame)
            if speed == "vmax":
                line_v = self.vtcp() * self.override / 100.0 / 1000.0
            else:
                line_v = float(_plain(speed)[0]) * self.override / 100.0 / 1000.0
            vc.speed(self.override / 100.0, line_v, self.accel)
            if name == "MoveAbsJ":
                q = vc.armkit_joints(self.joints_si(target))
                if zone != "fine":
                    raise ExportError("RAPID replay: a MoveAbsJ corner zone", line)
                self.move_joints(q)
                return
            rt = _plain(target)
            T = wf @ _pose(rt)
            if name == "MoveL":
                if self.via is not None:
                    raise ExportError("RAPID replay: a MoveL after a corner zone", line)
                vc.move_line(T)
                return
            cf = [int(c) for c in rt[2]]
            q = vc.solve(T, lambda qq: self.confdata(qq) == cf, f"confdata {cf}")
            self.move_joints(q, blend=zone != "fine")
        elif name == "SetDO":
            vc.out(int(a[0][2:]), bool(a[1]))
        elif name == "WaitDI":
            vc.wait(int(a[0][2:]), bool(a[1]))
        elif name == "WaitTime":
            vc.delay(a[0])
        elif name == "WaitUntil":
            self.wait_until(args[0])
        elif name == "VelSet":
            self.override = float(a[0])
        elif name == "AccSet":
            self.accel = float(a[0])
        elif name == "ISignalDI":
            port, irq = int(a[0][2:]), args[2][1]
            self.ordered[port] = irq
            vc.ctl.watch(port, on=bool(a[1]))
        elif name == "IDelete":
            irq = args[0][1]
            for port in [p for p, i in self.ordered.items() if i == irq]:
                del self.ordered[port]
                vc.ctl.unwatch(port)
            self.connected.pop(irq, None)
        elif name in ("TPWrite", "Stop", "ConfL", "ConfJ"):
            pass
        else:
            raise ExportError(f"RAPID reader: unknown instruction {name}", line)

    def vtcp(self) -> float:
        v = self.vars.get("vTool")
        return float(_plain(v)[0]) if v is not None else 500.0


def replay_rapid(text: str, robot: Any, cell: Any = None) -> list[Any]:
    """Parse RAPID ``text`` and run its ``main`` on a
    :class:`~armkit.export.replay.VendorController` of ``robot`` in ``cell``; returns
    the recorded events (:mod:`armkit.export.trace`)."""
    prog = parse_rapid(text)
    if "main" not in prog.procs:
        raise ExportError("RAPID reader: the module has no PROC main()")
    return _Replay(prog, VendorController(robot, cell)).play(prog.procs["main"])

"""AML's built-in statements and functions, compiled to :mod:`armkit.program.isa`.

Statements: ``MOVE``, ``DMOVE``, ``DELAY``, ``SPEED``, ``DISPLAY``. Functions: ``FRAME``,
``EULER ROT``, ``DOT``, ``INVERSE``, ``XYZ``, ``MONITOR``, ``APPLY``, ``QMONITOR``,
``QPOSITION``, ``QFORCE`` and the numeric ``SIN COS TAN ATAN2 SQRT ABS INT MAX MIN``
(angles in degrees). Axes (the first argument of ``MOVE``, ``DMOVE``, ``QPOSITION``):
``J1`` .. ``Jn`` or ``1`` .. ``n`` (the robot's joints: degrees, mm for prismatic ones),
``GRIPPER`` (or ``JAW``: the finger opening, mm), ``X``, ``Y``, ``Z`` (the tool point along
the world axes, mm: straight-line motion, like the linear joints of IBM's 7565 arm that
AML was written for). Constants: the force sensors ``SLP``, ``SRP`` (left and right pinch),
``SLT``, ``SRT`` (left and right finger tip) and ``PI``.

>>> from armkit.aml.parser import parse
>>> from armkit.aml.compiler import compile_program
>>> code = compile_program(parse("MOVE(<J1, J3>, <10, -20>); DMOVE(Z, -5);")).main.code
>>> [type(i).__name__ for i in code], code[0].joints
(['MoveJointsTo', 'Translate'], (1, 3))
"""
from __future__ import annotations

import re
from typing import TYPE_CHECKING

from armkit.aml import ast as A
from armkit.aml.types import FRAME, MON, NUM, STR, V, Var, type_name
from armkit.controller.force import SENSORS
from armkit.program import isa

if TYPE_CHECKING:
    from armkit.aml.compiler import Compiler

__all__ = ["APPLICABLE", "RESERVED_NAMES", "STATEMENTS", "builtin", "constant",
           "designator_name", "element", "euler_rot", "frame"]

STATEMENTS = {"MOVE", "DMOVE", "DELAY", "SPEED", "DISPLAY"}
MATH = {k: v for k, v in isa.FUNCTIONS.items()
        if k in ("SIN", "COS", "TAN", "ATAN2", "SQRT", "ABS", "INT", "MAX", "MIN")}
FUNCTIONS = {"FRAME", "DOT", "INVERSE", "XYZ", "MONITOR", "APPLY", "QMONITOR", "QPOSITION",
             "QFORCE", *MATH}
APPLICABLE = FUNCTIONS - {"APPLY", "QPOSITION"}
RESERVED_NAMES = STATEMENTS | FUNCTIONS | set(SENSORS) | {"PI", "EULER", "ROT"}
_JOINT = re.compile(r"J([1-9][0-9]?)$")


def designator_name(name: str) -> bool:
    """True for an axis name: J1 .. J99, GRIPPER, JAW, X, Y, Z."""
    return bool(_JOINT.match(name)) or name in ("GRIPPER", "JAW", "X", "Y", "Z")


def constant(name: str, node: A.Node) -> V | None:
    """A sensor name (its number) or PI, else None."""
    if name in SENSORS:
        return V(NUM, isa.Const(node.line, node.col, float(SENSORS[name])))
    if name == "PI":
        return V(NUM, isa.Fn(node.line, node.col, "PI", ()))
    return None


def _num(c: Compiler, v: V, what: str, node: A.Node) -> isa.Expr:
    if v.type != NUM:
        raise c.error(f"{what} needs a number, got {type_name(v.type)}", node)
    assert v.expr is not None
    return v.expr


def _nums(c: Compiler, v: V, n: int | None, what: str, node: A.Node) -> list[isa.Expr]:
    """n numbers from a number (n = 1) or an aggregate of numbers; the notes' <<x, y, z>>
    (an aggregate holding one aggregate) counts as <x, y, z>."""
    if isinstance(v.type, tuple) and len(v.items) == 1 and isinstance(v.items[0].type, tuple):
        v = v.items[0]
    items = v.items if isinstance(v.type, tuple) else (v,)
    if n is not None and len(items) != n:
        raise c.error(f"{what} needs {n} number{'s' if n != 1 else ''}, got "
                      f"{type_name(v.type)}", node)
    return [_num(c, x, what, node) for x in items]


# --------------------------------------------------------------------------- frames
def _trans(line: int, col: int, *a: isa.Expr) -> isa.Expr:
    return isa.Fn(line, col, "TRANS", tuple(a))


def _compose(line: int, col: int, a: isa.Expr, b: isa.Expr) -> isa.Expr:
    return isa.Op(line, col, "COMPOSE", (a, b))


def euler_rot(c: Compiler, angles: V, node: A.Node) -> V:
    """``EULER ROT(<rx, ry, rz>)`` (degrees) = Rz(rz) . Ry(ry) . Rx(rx), built from VAL's
    ``TRANS`` (ZYZ): Rz(rz) Ry(ry) = TRANS(0,0,0, rz, ry, 0) and Rx(rx) = Ry(90) Rz(rx)
    Ry(-90)."""
    rx, ry, rz = _nums(c, angles, 3, "EULER ROT", node)
    ln, cl = node.line, node.col
    z = isa.Const(ln, cl, 0.0)
    e = _trans(ln, cl, z, z, z, rz, ry, z)
    if not (isinstance(rx, isa.Const) and rx.value == 0.0):
        rxe = _compose(ln, cl, _compose(ln, cl, _trans(ln, cl, z, z, z, z, isa.Const(
            ln, cl, 90.0)), _trans(ln, cl, z, z, z, rx)), _trans(ln, cl, z, z, z, z, isa.Const(
                ln, cl, -90.0)))
        e = _compose(ln, cl, e, rxe)
    return V(FRAME, e)


def _as_frame(c: Compiler, v: V, what: str, node: A.Node) -> isa.Expr:
    if v.type == FRAME:
        assert v.expr is not None
        return v.expr
    if isinstance(v.type, tuple):
        return _trans(node.line, node.col, *_nums(c, v, 3, what, node))
    raise c.error(f"{what} needs a frame or a position <x, y, z>, got {type_name(v.type)}",
                  node)


def frame(c: Compiler, pos: V, rot: V | None, node: A.Node) -> V:
    """``FRAME(<x, y, z>[, rotation])``: translation (mm) then the rotation (an
    ``EULER ROT(...)`` frame or angles <rx, ry, rz>)."""
    if pos.type == FRAME and rot is None:
        return pos
    p = _trans(node.line, node.col, *_nums(c, pos, 3, "FRAME's position <x, y, z>", node))
    if rot is None:
        return V(FRAME, p)
    r = rot if rot.type == FRAME else euler_rot(c, rot, node)
    assert r.expr is not None
    return V(FRAME, _compose(node.line, node.col, p, r.expr))


# --------------------------------------------------------------------------- axes
def _axes(c: Compiler, e: A.Expr, verb: str) -> list[tuple[str, int]] | None:
    """The axes named by MOVE/DMOVE/QPOSITION's first argument, or None (not axes)."""
    items = e.items if isinstance(e, A.Agg) else (e,)
    out: list[tuple[str, int]] = []
    for i, x in enumerate(items):
        ax: tuple[str, int] | None = None
        if isinstance(x, A.Name) and designator_name(x.name):
            m = _JOINT.match(x.name)
            ax = ("J", int(m.group(1))) if m else (
                ("G", 0) if x.name in ("GRIPPER", "JAW") else ("W", "XYZ".index(x.name)))
        elif isinstance(x, A.Num) and float(x.value).is_integer() and x.value >= 1:
            ax = ("J", int(x.value))
        if ax is None:
            if i == 0:
                return None
            raise c.error(f"{verb}: expected an axis (J1 .. Jn, GRIPPER, X, Y or Z), got "
                          "a value", x)
        if ax[0] == "J" and c.n_joints is not None and ax[1] > c.n_joints:
            raise c.error(f"{verb}: joint {ax[1]} does not exist ({c.robot_name} has "
                          f"joints 1 to {c.n_joints}); to move to a position, write "
                          f"MOVE(<X, Y, Z>, <x, y, z>)", x)
        if ax in out:
            raise c.error(f"{verb}: an axis is named twice", x)
        out.append(ax)
    if len({k for k, _ in out}) > 1:
        raise c.error(f"{verb} moves joints, the gripper or the axes X, Y, Z: one kind at a "
                      "time", e)
    if out and out[0][0] == "G" and len(out) > 1:  # pragma: no cover - caught above
        raise c.error(f"{verb}: GRIPPER alone", e)
    return out


def _motion(c: Compiler, call: A.Call, relative: bool) -> None:
    verb = call.name
    args = call.args
    line, col, text = c.at()
    axes = _axes(c, args[0], verb) if args else None
    mons: A.Expr | None = None
    if axes is None:
        if relative or not args or len(args) > 2:
            form = ("(axes, increments[, monitors])" if relative else
                    "(axes, values[, monitors]) or (frame[, monitors])")
            raise c.error(f"{verb} takes {form}", call)
        target = _as_frame(c, c.expr(args[0]), verb, args[0])
        body: isa.Instr = isa.MoveTo(line, col, text, target)
        mons = args[1] if len(args) == 2 else None
    else:
        if len(args) not in (2, 3):
            raise c.error(f"{verb} takes (axes, {'increments' if relative else 'values'}"
                          f"[, monitors]), got {len(args)} argument"
                          f"{'s' if len(args) != 1 else ''}", call)
        vals = _nums(c, c.expr(args[1]), len(axes), f"{verb} of {len(axes)} ax"
                     f"{'is' if len(axes) == 1 else 'es'}", args[1])
        mons = args[2] if len(args) == 3 else None
        kind = axes[0][0]
        if kind == "J":
            js = tuple(j for _, j in axes)
            body = (isa.MoveJoints(line, col, text, js, tuple(vals)) if relative else
                    isa.MoveJointsTo(line, col, text, js, tuple(vals)))
        elif kind == "G":
            body = isa.MoveFingers(line, col, text, vals[0], relative)
        else:
            off: list[isa.Expr] = [isa.Const(line, col, 0.0)] * 3
            here = isa.Fn(line, col, "HERE", ())
            for (_, k), v in zip(axes, vals):
                off[k] = v if relative else isa.Op(line, col, "-", (v, isa.Fn(
                    line, col, ("DX", "DY", "DZ")[k], (here,))))
            if relative:
                body = isa.Translate(line, col, text, (off[0], off[1], off[2]))
            else:
                body = isa.MoveTo(line, col, text, isa.Fn(line, col, "SHIFT", (
                    here, off[0], off[1], off[2])), straight=True)
    _guarded(c, mons, body)


def _monitor_slots(c: Compiler, e: A.Expr, what: str) -> tuple[str, ...]:
    v = c.expr(e)
    leaves = v.leaves()
    if not leaves or any(x.type != MON for x in leaves):
        raise c.error(f"{what} needs a monitor (MONITOR(...)) or an aggregate of monitors, "
                      f"got {type_name(v.type)}", e)
    return tuple(x.slot for x in leaves)


def _guarded(c: Compiler, mons: A.Expr | None, body: isa.Instr) -> None:
    if mons is None:
        c.emit(body)
        return
    slots = _monitor_slots(c, mons, f"{body.text.split('(')[0] or 'MOVE'}'s last argument")
    j = c.hole()
    c.emit(body)
    k = c.emit(isa.DisarmMonitors(*c.at()))
    c.code[j] = isa.ArmMonitors(*c.at(), slots, k + 1)


def _qposition(c: Compiler, call: A.Call) -> V:
    if len(call.args) != 1:
        raise c.error(f"QPOSITION takes one axis or an aggregate of axes, got "
                      f"{len(call.args)} arguments", call)
    axes = _axes(c, call.args[0], "QPOSITION")
    if not axes:
        raise c.error("QPOSITION needs an axis: J1 .. Jn, GRIPPER, X, Y or Z",
                      call.args[0])
    out = []
    for kind, k in axes:
        t = c.temp(NUM)
        slot = t.slots[0][0]
        if kind == "J":
            c.emit(isa.Query(*c.at(), slot, "JOINT", k))
        elif kind == "G":
            c.emit(isa.Query(*c.at(), slot, "GRIPPER"))
        else:
            c.emit(isa.Query(*c.at(), slot, "XYZ"[k]))
        out.append(t.value(call.line, call.col))
    if isinstance(call.args[0], A.Agg):
        return V(tuple(NUM for _ in out), items=tuple(out))
    return out[0]


# --------------------------------------------------------------------------- dispatch
def element(c: Compiler, var: Var, call: A.Call, want: bool) -> V:
    """``P(i)``: element i (1-based, a constant) of aggregate variable P."""
    if not want:
        raise c.error(f"{var.name}(...) is a value, not a statement", call)
    if not isinstance(var.type, tuple):
        raise c.error(f"{var.name} is {type_name(var.type)}, not an aggregate or a "
                      "subroutine", call)
    v = var.value(call.line, call.col)
    for a in call.args or (None,):
        if not (isinstance(a, A.Num) and float(a.value).is_integer()):
            raise c.error(f"{var.name}(i): the index is a whole number written in the "
                          "program", a or call)
        if not isinstance(v.type, tuple) or not 1 <= a.value <= len(v.items):
            size = len(v.items) if isinstance(v.type, tuple) else 0
            raise c.error(f"{var.name}({a.value:g}): index out of range 1 to {size}", a)
        v = v.items[int(a.value) - 1]
    return v


def builtin(c: Compiler, call: A.Call, want: bool) -> V | None:
    """Compile a call of a built-in (or fail with 'unknown subroutine')."""
    n = call.name
    if n in STATEMENTS:
        if want:
            raise c.error(f"{n} is a statement; it has no value", call)
        _statement(c, call)
        return None
    if n == "QPOSITION":
        return _qposition(c, call)
    if n == "APPLY":
        if len(call.args) != 2:
            raise c.error(f"APPLY takes ($subroutine, arguments), got {len(call.args)} "
                          "arguments", call)
        f = c.expr(call.args[0])
        if f.type != "sub":
            raise c.error(f"APPLY's first argument is $name (a subroutine), got "
                          f"{type_name(f.type)}", call.args[0])
        a = c.expr(call.args[1])
        args = list(a.items) if isinstance(a.type, tuple) else [a]
        if f.sub in c.subs:
            return c.user_call(c.subs[f.sub], args, call, want)
        return function(c, f.sub, args, call, want)
    if n in FUNCTIONS:
        return function(c, n, [c.expr(a) for a in call.args], call, want)
    if designator_name(n) or n in SENSORS:
        raise c.error(f"{n} is not a subroutine", call)
    raise c.error(f"unknown subroutine or function {n}", call)


def _count(c: Compiler, name: str, args: list[V], lo: int, hi: int, node: A.Node) -> None:
    if not lo <= len(args) <= hi:
        want = f"{lo}" if lo == hi else f"{lo} to {hi}"
        raise c.error(f"{name} takes {want} argument{'s' if hi != 1 else ''}, got "
                      f"{len(args)}", node)


def function(c: Compiler, n: str, args: list[V], call: A.Call, want: bool) -> V:
    """A built-in function of already compiled arguments."""
    ln, cl = call.line, call.col
    if n in MATH:
        lo, hi = MATH[n]
        _count(c, n, args, lo, hi, call)
        return V(NUM, isa.Fn(ln, cl, n, tuple(_num(c, a, n, call) for a in args)))
    if n == "FRAME":
        _count(c, n, args, 1, 2, call)
        return frame(c, args[0], args[1] if len(args) == 2 else None, call)
    if n == "DOT":
        _count(c, n, args, 2, 99, call)
        e = _as_frame(c, args[0], "DOT", call)
        for a in args[1:]:
            e = _compose(ln, cl, e, _as_frame(c, a, "DOT", call))
        return V(FRAME, e)
    if n == "INVERSE":
        _count(c, n, args, 1, 1, call)
        return V(FRAME, isa.Fn(ln, cl, "INVERSE", (_as_frame(c, args[0], n, call),)))
    if n == "XYZ":
        _count(c, n, args, 1, 1, call)
        f = _as_frame(c, args[0], n, call)
        return V((NUM, NUM, NUM), items=tuple(V(NUM, isa.Fn(ln, cl, d, (f,)))
                                              for d in ("DX", "DY", "DZ")))
    if n == "MONITOR":
        _count(c, n, args, 4, 4, call)
        sensors = _nums(c, args[0], None, "MONITOR's sensors", call)
        t = c.temp(MON)
        slot = t.slots[0][0]
        c.emit(isa.SetMonitor(ln, cl, c.text, slot, tuple(sensors),
                              _num(c, args[1], "MONITOR's test", call),
                              _num(c, args[2], "MONITOR's low limit", call),
                              _num(c, args[3], "MONITOR's high limit", call)))
        return V(MON, slot=slot)
    if n == "QMONITOR":
        _count(c, n, args, 1, 1, call)
        leaves = args[0].leaves()
        if not leaves or any(x.type != MON for x in leaves):
            raise c.error(f"QMONITOR needs a monitor, got {type_name(args[0].type)}", call)
        flags: list[isa.Expr] = []
        for x in leaves:
            t = c.temp(NUM)
            c.emit(isa.Query(*c.at(), t.slots[0][0], "MONITOR", x.slot))
            r = t.value(ln, cl).expr
            assert r is not None
            flags.append(r)
        from armkit.aml.compiler import balanced

        return V(NUM, balanced(ln, cl, "OR", flags))
    if n == "QFORCE":
        _count(c, n, args, 1, 1, call)
        out = []
        for e in _nums(c, args[0], None, "QFORCE", call):
            t = c.temp(NUM)
            c.emit(isa.Query(*c.at(), t.slots[0][0], "SENSOR", e))
            out.append(t.value(ln, cl))
        return out[0] if not isinstance(args[0].type, tuple) else V(
            tuple(NUM for _ in out), items=tuple(out))
    raise c.error(f"{n} cannot be used with APPLY", call)  # pragma: no cover


def _statement(c: Compiler, call: A.Call) -> None:
    n, args = call.name, call.args
    line, col, text = c.at()
    if n in ("MOVE", "DMOVE"):
        _motion(c, call, n == "DMOVE")
    elif n == "DELAY":
        if len(args) != 1:
            raise c.error(f"DELAY takes one time (s), got {len(args)} arguments", call)
        c.emit(isa.Delay(line, col, text, _num(c, c.expr(args[0]), "DELAY", args[0])))
    elif n == "SPEED":
        if len(args) != 1:
            raise c.error(f"SPEED takes one percentage, got {len(args)} arguments", call)
        c.emit(isa.SetSpeed(line, col, text, _num(c, c.expr(args[0]), "SPEED", args[0])))
    else:                                                          # DISPLAY
        items: list[isa.Expr] = []
        kinds: list[str] = []
        for a in args:
            for x in c.expr(a).leaves():
                if x.type not in (NUM, STR):
                    raise c.error(f"DISPLAY shows numbers and strings, got "
                                  f"{type_name(x.type)} (XYZ(frame) gives a position)", a)
                assert x.expr is not None
                items.append(x.expr)
                kinds.append("str" if x.type == STR else "num")
        c.emit(isa.Display(line, col, text, tuple(items), tuple(kinds)))

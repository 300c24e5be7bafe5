"""Checks before motion that need only the compiled code: the language-neutral checks.

:func:`check_unit` checks a compiled :class:`~armkit.program.isa.Unit` (from any front
end): undefined locations, variables, programs and branches; constant arguments out of
range (a joint the robot lacks, a SPEED of 0, signal 0, a precision point with the wrong
number of joints, ...). Each problem raises :class:`armkit.errors.ValError` with the line,
the column and what was expected. A front end parses and compiles first (VAL:
:func:`armkit.val.checker.check_source`).

>>> from armkit.program import isa
>>> r = isa.Routine("MAIN", (isa.MoveTo(1, 1, "MOVE PICK", isa.Loc(1, 6, "PICK")),), {}, {})
>>> check_unit(isa.Unit({"MAIN": r}, "MAIN"))
Traceback (most recent call last):
...
armkit.errors.ValError: line 1, col 6: undefined location PICK
>>> check_unit(isa.Unit({"MAIN": r}, "MAIN"), locations={"PICK"}).main.code[0].target.name
'PICK'
"""
from __future__ import annotations

from collections.abc import Iterable, Iterator
from typing import Any

from armkit.errors import ValError
from armkit.program import isa

__all__ = ["check_unit", "expressions"]


def _exprs_of(ins: isa.Instr) -> Iterator[isa.Expr]:
    for name in ins.__dataclass_fields__:  # type: ignore[attr-defined]
        v = getattr(ins, name)
        if isinstance(v, isa.Expr):
            yield v
        elif isinstance(v, tuple):
            for x in v:
                if isinstance(x, isa.Expr):
                    yield x
                elif isinstance(x, tuple):
                    yield from (y for y in x if isinstance(y, isa.Expr))


def expressions(e: isa.Expr) -> Iterator[isa.Expr]:
    """``e`` and every sub-expression, depth first.

    >>> e = isa.Op(1, 1, "+", (isa.Const(1, 1, 1.0), isa.Real(1, 5, "N")))
    >>> [type(x).__name__ for x in expressions(e)]
    ['Op', 'Const', 'Real']
    """
    stack = [e]            # an explicit stack: no recursion, however deep the tree
    pop, push, Fn, Op = stack.pop, stack.extend, isa.Fn, isa.Op
    while stack:
        x = pop()
        yield x
        t = type(x)
        if t is Op or t is Fn:
            push(reversed(x.args))  # type: ignore[attr-defined]


def _const(e: isa.Expr | None) -> float | None:
    """The value of a constant number expression (with unary minus), else None."""
    if isinstance(e, isa.Const) and not isinstance(e.value, str):
        return float(e.value)
    if isinstance(e, isa.Op) and e.op == "NEG":
        v = _const(e.args[0])
        return None if v is None else -v
    return None


def _dash_hint(name: str) -> str:
    return (f" (names may contain '-': to subtract, write {name.replace('-', ' - ')})"
            if "-" in name else "")


def check_unit(unit: isa.Unit, *, locations: Iterable[str] = (), reals: Iterable[str] = (),
               robot: Any = None, max_gap: float | None = None) -> isa.Unit:
    """Check compiled code; returns ``unit`` unchanged or raises :class:`ValError`.

    Parameters
    ----------
    locations, reals : iterable of str
        Names already defined (the cell's locations, the monitor's variables).
    robot : Robot, optional
        For joint numbers and the size of precision points.
    max_gap : float, optional
        The gripper's largest finger gap (m), for ``CLOSE n MM``.

    >>> r = isa.Routine("MAIN", (isa.SetSpeed(1, 1, "SPEED 0", isa.Const(1, 7, 0.0)),), {}, {})
    >>> check_unit(isa.Unit({"MAIN": r}, "MAIN"))
    Traceback (most recent call last):
    ...
    armkit.errors.ValError: line 1, col 7: SPEED needs a value > 0, got 0
    """
    locs = {str(n).upper() for n in locations}
    nums = {str(n).upper() for n in reals}
    for r in unit.routines.values():
        for ins in r.code:
            if isinstance(ins, (isa.SetLoc, isa.Here)):
                locs.add(ins.name)
            elif isinstance(ins, isa.SetReal):
                nums.add(ins.name)
    n_joints = None if robot is None else int(robot.n)
    rname = "" if robot is None else (getattr(robot, "name", "") or "the robot")
    for r in unit.routines.values():
        for ins in r.code:
            for top in _exprs_of(ins):
                for e in expressions(top):
                    if type(e) is not isa.Const:     # nothing to check in a constant
                        _check_expr(e, locs, nums, n_joints, rname)
            _check_instr(ins, r, unit, n_joints, rname, max_gap)
    return unit


def _check_expr(e: isa.Expr, locs: set[str], nums: set[str], n: int | None,
                rname: str) -> None:
    if isinstance(e, isa.Loc) and e.name not in locs:
        kind = "precision point" if e.name.startswith("#") else "location"
        raise ValError(f"undefined {kind} {e.name}{_dash_hint(e.name)}", e.line, e.col)
    if isinstance(e, isa.Real) and e.name not in nums:
        raise ValError(f"undefined variable {e.name}{_dash_hint(e.name)}", e.line, e.col)
    if isinstance(e, isa.Op) and e.op == "COMPOSE":
        for a in e.args:
            if isinstance(a, isa.Loc) and a.name.startswith("#") or (
                    isinstance(a, isa.Fn) and a.name == "PPOINT"):
                raise ValError("a precision point cannot be part of a compound "
                               "transformation", a.line, a.col)
    if isinstance(e, isa.Fn):
        if e.name == "PPOINT" and n is not None and len(e.args) != n:
            raise ValError(f"#PPOINT needs {n} joint values for {rname}, got {len(e.args)}",
                           e.line, e.col)
        if e.name == "SIG":
            for a in e.args:
                _check_signal(a, "SIG")
        if e.name in ("SHIFT", "FRAME", "INVERSE"):
            for a in e.args:
                if isinstance(a, isa.Fn) and a.name == "PATH":
                    raise ValError(f"{e.name} needs a transformation, got a PATH", a.line,
                                   a.col)


def _check_signal(e: isa.Expr, what: str) -> None:
    v = _const(e)
    if v is not None and (v == 0 or not v.is_integer()):
        raise ValError(f"{what}: a signal number is a whole number other than 0, got {v:g}",
                       e.line, e.col)


def _check_joint(j: float | None, e_line: int, e_col: int, what: str, n: int | None,
                 rname: str) -> None:
    if j is None:
        return
    if not j.is_integer() or j < 1 or (n is not None and j > n):
        rng = f"1 to {n}" if n is not None else "1 or more"
        raise ValError(f"{what}: joint {j:g} does not exist ({rname or 'the robot'} has "
                       f"joints {rng})", e_line, e_col)


def _positive(e: isa.Expr | None, what: str, *, upper: float | None = None,
              allow_zero: bool = False) -> None:
    v = _const(e)
    if v is None or e is None:
        return
    if v < 0 or (v == 0 and not allow_zero):
        raise ValError(f"{what} needs a value {'>= 0' if allow_zero else '> 0'}, got {v:g}",
                       e.line, e.col)
    if upper is not None and v > upper:
        raise ValError(f"{what} takes at most {upper:g}, got {v:g}", e.line, e.col)


def _check_instr(ins: isa.Instr, r: isa.Routine, unit: isa.Unit, n: int | None,
                 rname: str, max_gap: float | None) -> None:
    if isinstance(ins, isa.React):
        _check_signal(ins.signal, "REACTI" if ins.immediate else "REACT")
    if isinstance(ins, (isa.CallRoutine, isa.React)):
        name = ins.name if isinstance(ins, isa.CallRoutine) else ins.routine
        if name not in r.blocks and name not in unit.routines:
            verb = "CALL" if isinstance(ins, isa.CallRoutine) else "REACT"
            known = sorted(set(r.blocks) | set(unit.routines))
            raise ValError(f"{verb}: no program or BRANCH named {name} (known: "
                           f"{', '.join(known)})", ins.line, ins.col)
    elif isinstance(ins, isa.MoveJoints):
        for j, d in zip(ins.joints, ins.deltas):
            _check_joint(float(j), ins.line, ins.col, "DMOVE", n, rname)
    elif isinstance(ins, isa.Drive):
        _check_joint(_const(ins.joint), ins.joint.line, ins.joint.col, "DRIVE", n, rname)
        _positive(ins.speed, "DRIVE's speed")
    elif isinstance(ins, isa.SetSpeed):
        _positive(ins.value, "SPEED")
    elif isinstance(ins, isa.SetAccel):
        _positive(ins.accel, "ACCEL", upper=100.0)
        _positive(ins.decel, "ACCEL's deceleration", upper=100.0)
    elif isinstance(ins, isa.Delay):
        _positive(ins.seconds, "DELAY", allow_zero=True)
    elif isinstance(ins, isa.Gripper) and ins.amount is not None:
        if ins.unit == "MM":
            _positive(ins.amount, "CLOSE ... MM", allow_zero=True,
                      upper=None if max_gap is None else max_gap * 1e3)
        else:
            _positive(ins.amount, "CLOSE ... LB")
    elif isinstance(ins, isa.Grasp):
        _positive(ins.width, "GRASP's width", allow_zero=True)
    elif isinstance(ins, (isa.SetSignals, isa.WaitSignals, isa.JumpIfSignals)):
        what = {isa.SetSignals: "SIGNAL", isa.WaitSignals: "WAIT"}.get(type(ins), "IFSIG")
        for e, st in ins.items:
            _check_signal(e, what)
            v = _const(e)
            if st is not None and v is not None and v < 0:
                raise ValError(f"{what} {v:g}, {'ON' if st else 'OFF'}: a negative number "
                               f"already means OFF; write {-v:g}, {'ON' if st else 'OFF'}",
                               e.line, e.col)
    elif isinstance(ins, (isa.React, isa.Ignore)):
        _check_signal(ins.signal, type(ins).__name__.upper())
    elif isinstance(ins, isa.SetLoc) and ins.name.startswith("#"):
        e = ins.expr
        if isinstance(e, isa.Op) or (isinstance(e, isa.Fn) and e.name not in (
                "PPOINT", "HERE")) or (isinstance(e, isa.Loc) and not e.name.startswith("#")):
            raise ValError(f"precision point {ins.name} needs joint values (#PPOINT(...), "
                           "another #point or HERE), not a transformation", e.line, e.col)
    elif isinstance(ins, (isa.MoveTo, isa.SetTool, isa.SetBase)):
        for e in _exprs_of(ins):
            if isinstance(ins, isa.MoveTo) and e is ins.approach:
                continue
            if isinstance(ins, (isa.SetTool, isa.SetBase)) and (
                    isinstance(e, isa.Fn) and e.name == "PATH"):
                raise ValError("TOOL and BASE need a transformation, got a PATH", e.line,
                               e.col)

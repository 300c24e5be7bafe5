"""What the three writers share: names, the walk over the program's structure and every
instruction whose shape is the same in the three languages (the export's facts, the run
and the cell, are :class:`~armkit.export.job.Job`'s).

:class:`Writer` holds the walk (routines, BRANCH blocks, constructs), the expressions,
the location expressions and every instruction whose shape is the same in the three
languages; a language writer (:mod:`~armkit.export.rapid`, :mod:`~armkit.export.krl`,
:mod:`~armkit.export.urscript`) subclasses it with its syntax: class attributes (words,
comparisons, the present pose, the constructs' keywords) and hook methods (a pose or joint
literal, a move, an output, a wait), and the instructions that are its own. The readers
(``read_*``) share nothing with this module.
"""
from __future__ import annotations

import abc
import math
import re
from collections.abc import Iterator, Mapping
from typing import Any, ClassVar

import numpy as np

from armkit.errors import ExportError
from armkit.export.job import Job, absolute_position, consts, cval, deg, fmt
from armkit.export.structure import Block, Cond, For, If, Ins, Repeat, Sigs, While, structure
from armkit.export.trace import Move
from armkit.program import isa
from armkit.program import locations as L

__all__ = ["AxisPosition", "FlagRepeat", "Job", "Writer", "absolute_position", "consts", "cval", "deg", "fmt"]


class Writer(abc.ABC):
    """Base of the language writers (see the module's doc).

    It owns the walk (:meth:`routines`, :meth:`node`, the constructs), the expressions
    (:meth:`num`, :meth:`truth`), the location expressions (:meth:`loc`) and the
    instructions whose shape is the same in the three languages; a writer gives the
    syntax: the class attributes below and the hook methods marked abstract.
    """

    language = ""
    comment = "!"
    indent_unit = "  "
    #: the longest identifier the language takes
    max_name = 64
    #: the prefix of the identifiers of precision points (``#P``)
    joint_prefix = "j_"
    #: the words of the language's logic
    words: ClassVar[Mapping[str, str]] = {"TRUE": "TRUE", "FALSE": "FALSE", "AND": "AND",
                                          "OR": "OR", "NOT": "NOT"}
    #: VAL's comparisons in the language
    cmp_ops: ClassVar[Mapping[str, str]] = {}
    #: the power function (None: no translation of ``^``)
    pow_fn: str | None = None
    #: the present tool pose and joints, as expressions
    here_pose = ""
    here_joints = ""
    #: the variable a joint edit (DMOVE, ...) fills in before it moves
    joint_tmp = ""
    #: the variable a move to a position with the present orientation fills in
    pose_tmp = ""
    #: the constructs: ``{}`` stands for the condition
    if_open = "IF {} THEN"
    else_word = "ELSE"
    if_close = "ENDIF"
    while_open = "WHILE {}"
    while_close = "ENDWHILE"
    #: True inside a BRANCH block's routine (see :meth:`routines`)
    in_block = False
    #: where a CONFIG (LEFTY, ...) goes, said in a comment at its place
    config_note = ""
    #: the statements that end the program (STOP, HALT) and return from a routine
    end_line = ""
    return_line = ""

    def __init__(self, job: Job) -> None:
        self.job = job
        self.robot = job.robot
        self.lines: list[str] = []
        self.depth = 0
        self.names: dict[str, str] = {}
        self.routine: isa.Routine | None = None
        self.uses_mmps = any(isinstance(i, isa.SetSpeed) and i.unit != "%"
                             for r in job.unit.routines.values() for i in r.code)
        self.uses_ptmp = False
        self.loc_vars: dict[str, str] = {}     # assigned location -> "pose" | "joints"
        self.real_vars: set[str] = set()
        self.used_targets: set[str] = set()
        for r in job.unit.routines.values():
            for i in r.code:
                if isinstance(i, (isa.SetLoc, isa.Here)):
                    self.loc_vars[i.name] = "joints" if i.name.startswith("#") else "pose"
                elif isinstance(i, isa.SetReal) and not i.name.startswith("%"):
                    self.real_vars.add(i.name)
        self.blocks: dict[str, tuple[str, list[Any]]] = {}
        self.variants: dict[str, dict[str, str]] = {}
        #: port -> (routine, state) of the program's REACTs (see :meth:`react_ports`)
        self.reacts: dict[int, tuple[str, bool]] = {}
        for r in job.unit.routines.values():
            for i in r.code:
                if isinstance(i, isa.React) and isinstance(i.signal, isa.Const) \
                        and not isinstance(i.signal.value, (str, bool)):
                    n = int(i.signal.value)
                    self.reacts.setdefault(abs(n), (i.routine, n > 0))

    # ----------------------------------------------------------------------- naming
    def ident(self, name: str, prefix: str = "", kind: str = "") -> str:
        """A legal identifier for VAL name ``name`` (stable, unique per ``kind``)."""
        key = kind + ":" + prefix + name
        if key in self.names:
            return self.names[key]
        base = prefix + re.sub(r"\W", "_", name.lstrip("#"))
        if not re.match(r"[A-Za-z]", base):
            base = "v" + base
        base = base[:self.max_name]
        out, k = base, 1
        while out.upper() in {v.upper() for v in self.names.values()} or \
                out.upper() in self.reserved():
            k += 1
            out = f"{base[:self.max_name - len(str(k)) - 1]}_{k}"
        self.names[key] = out
        return out

    def var_ident(self, name: str) -> str:
        """The identifier of location variable ``name`` (a precision point: ``#P``)."""
        return self.ident(name, self.joint_prefix if name.startswith("#") else "")

    def reserved(self) -> set[str]:
        return set()

    # ------------------------------------------------------------------------ output
    def put(self, text: str) -> None:
        self.lines.append(self.indent_unit * self.depth + text if text else "")

    def note(self, text: str) -> None:
        """A comment line holding an instruction's text."""
        self.put(f"{self.comment} {text.strip()}")

    def assign(self, lhs: str, rhs: str) -> str:
        """The statement ``lhs = rhs`` in the language."""
        return f"{lhs} = {rhs}"

    def fail(self, ins: isa.Instr | isa.Expr, why: str) -> ExportError:
        text = getattr(ins, "text", "").strip()
        return ExportError(f"{text + ': ' if text else ''}{why} in {self.language}",
                           ins.line)

    # ------------------------------------------------------------------ the walk
    def routines(self) -> Iterator[tuple[str, list[str], bool]]:
        """Write each routine of the unit, the main one first, each followed by the
        BRANCH blocks met so far: yields (name, lines, is the main routine) as each is
        written (the caller names it then, so identifiers keep the order of the file)."""
        unit = self.job.unit
        order = [unit.main_name] + [n for n in unit.routines if n != unit.main_name]
        done: set[str] = set()
        for rn in order:
            self.routine = unit.routines[rn]
            self.lines, self.depth = [], 1
            if rn == unit.main_name:
                self.prologue()
            self.body(self.structured(self.routine))
            yield rn, self.lines, rn == unit.main_name
            while True:
                todo = [b for b in self.blocks if b not in done]
                if not todo:
                    break
                for b in todo:
                    done.add(b)
                    rname, body = self.blocks[b]
                    self.routine = unit.routines[rname]
                    self.lines, self.depth = [], 1
                    self.in_block = True
                    self.body(body)
                    self.in_block = False
                    yield b, self.lines, False

    def prologue(self) -> None:
        """The first lines of the main routine (none by default)."""

    def body(self, nodes: list[Any]) -> None:
        for n in nodes:
            self.node(n)

    def indented(self, nodes: list[Any]) -> None:
        self.depth += 1
        self.body(nodes)
        self.depth -= 1

    def node(self, n: Any) -> None:
        if isinstance(n, Ins):
            ins = n.instr
            self.current = n
            f = getattr(self, "i_" + type(ins).__name__, None)
            if f is None:
                raise self.fail(ins, f"{type(ins).__name__} has no translation")
            f(ins)
            if self.reacts and isinstance(ins, _TAKES_TIME):
                self.w_react_check()
        elif isinstance(n, If):
            self.w_if(n)
        elif isinstance(n, While):
            self.w_while(n)
        elif isinstance(n, Repeat):
            self.w_repeat(n)
        elif isinstance(n, For):
            self.w_for(n)
        elif isinstance(n, Block):
            assert self.routine is not None
            self.blocks[n.name] = (self.routine.name, n.body)
            self.w_call_block(n.name, n.line)

    def structured(self, r: isa.Routine) -> list[Any]:
        return structure(r)

    # ------------------------------------------------------------ constructs
    def w_if(self, n: If) -> None:
        self.put(self.if_open.format(self.test_text(n.test)))
        self.indented(n.then)
        if n.orelse:
            self.put(self.else_word)
            self.indented(n.orelse)
        self.put(self.if_close)

    def w_while(self, n: While) -> None:
        self.put(self.while_open.format(self.test_text(n.test)))
        self.indented(n.body)
        self.put(self.while_close)

    @abc.abstractmethod
    def w_repeat(self, n: Repeat) -> None:
        """DO ... UNTIL: a language's own loop, or :class:`FlagRepeat`'s WHILE on a flag."""

    @abc.abstractmethod
    def w_for(self, n: For) -> None:
        """Written by each language's writer."""

    @abc.abstractmethod
    def w_call_block(self, name: str, line: int) -> None:
        """Written by each language's writer."""

    def w_react_check(self) -> None:
        """After an instruction that takes time or sets outputs: call the program of
        each REACT whose input made its transition meanwhile (VAL checks between
        instructions)."""
        for port, (routine, _) in sorted(self.reacts.items()):
            flag = self.react_flag(port)
            self.put(self.if_open.format(flag))
            self.depth += 1
            self.put(self.assign(flag, self.words["FALSE"]))
            self.w_call_block(routine, 0)
            self.depth -= 1
            self.put(self.if_close)

    def react_flag(self, port: int) -> str:
        """The flag the interrupt of REACT input ``port`` sets."""
        raise self.fail(self.current.instr, "REACT has no translation")

    def react_of(self, i: isa.React | isa.Ignore) -> tuple[int, bool, str]:
        """(port, state, routine) of a REACT or IGNORE with a literal signal number; one
        routine and one state per port in a program."""
        port, on = self.const_signal(i.signal, None)
        routine, state = self.reacts.get(port, ("", on))
        if isinstance(i, isa.React):
            if i.immediate:
                raise self.fail(i, "REACTI (stopping the motion at the transition) has no "
                                "translation yet")
            if (i.routine, on) != (routine, state):
                raise self.fail(i, f"a second REACT on input {port} with another program "
                                "or state has no translation")
        return port, state, routine

    # ----------------------------------------------------------------- expressions
    def num(self, e: isa.Expr) -> str:
        """A numeric expression."""
        if isinstance(e, isa.Const):
            if isinstance(e.value, bool):
                return "1" if e.value else "0"
            if isinstance(e.value, str):
                raise self.fail(e, "a string in a number")
            return fmt(e.value)
        if isinstance(e, isa.Real):
            return self.ident(e.name)
        if isinstance(e, isa.Fn):
            return self.num_fn(e)
        if isinstance(e, isa.Op):
            if e.op == "NEG":
                return f"-{self.atom(e.args[0])}"
            if e.op in ("+", "-", "*", "/"):
                return f"{self.atom(e.args[0])} {e.op} {self.atom(e.args[1])}"
            if e.op == "^" and self.pow_fn is not None:
                return f"{self.pow_fn}({self.num(e.args[0])}, {self.num(e.args[1])})"
            raise self.fail(e, f"the operator {e.op} in a number has no translation")
        raise self.fail(e, "this expression has no translation")

    @abc.abstractmethod
    def num_fn(self, e: isa.Fn) -> str:
        """A function call in a number (SIN, ATAN2, PI, ...)."""

    def atom(self, e: isa.Expr) -> str:
        s = self.num(e)
        return f"({s})" if isinstance(e, isa.Op) and e.op != "NEG" else s

    def truth(self, e: isa.Expr) -> str:
        """A condition."""
        if isinstance(e, isa.Op) and e.op in self.cmp_ops:
            return f"{self.atom(e.args[0])} {self.cmp_ops[e.op]} {self.atom(e.args[1])}"
        if isinstance(e, isa.Op) and e.op in ("AND", "OR"):
            return f"({self.truth(e.args[0])}) {self.words[e.op]} ({self.truth(e.args[1])})"
        if isinstance(e, isa.Op) and e.op == "NOT":
            return self.not_(self.truth(e.args[0]))
        if isinstance(e, isa.Fn) and e.name == "SIG":
            return self.and_([self.sig_test(a, None) for a in e.args])
        if isinstance(e, isa.Const) and isinstance(e.value, bool):
            return self.words["TRUE"] if e.value else self.words["FALSE"]
        return f"{self.atom(e)} {self.cmp_ops['<>']} 0"

    def not_(self, s: str) -> str:
        return f"{self.words['NOT']} ({s})"

    def and_(self, parts: list[str]) -> str:
        return f" {self.words['AND']} ".join(f"({p})" for p in parts) if len(parts) > 1 \
            else parts[0]

    @abc.abstractmethod
    def sig_test(self, e: isa.Expr, state: bool | None) -> str:
        """The test of one input signal (``state`` None: the sign of its number)."""

    def test_text(self, t: Cond | Sigs) -> str:
        if isinstance(t, Cond):
            s = self.truth(t.expr)
            return s if t.want else self.not_(s)
        s = self.and_([self.sig_test(e, st) for e, st in t.items])
        return s if t.want else self.not_(s)

    # -------------------------------------------------------------------- locations
    def loc(self, e: isa.Expr) -> tuple[str, str]:
        """(text, kind "pose" | "joints") of a location expression."""
        xyz = absolute_position(e)
        if xyz is not None:                       # AML: a position, the present orientation
            return self.loc_position(xyz), "pose"
        if isinstance(e, isa.Loc):
            n = e.name
            if n in self.loc_vars:
                return self.var_ident(n), self.loc_vars[n]
            if n in self.job.cell_joints:
                return self.joint_name(n), "joints"
            if n in self.job.cell_poses:
                return self.target_name(n, e), "pose"
            raise self.fail(e, f"location {n} is neither in the cell nor set by the program")
        if isinstance(e, isa.Fn):
            if e.name == "HERE":
                return self.here_pose, "pose"
            if e.name == "SHIFT":
                base, kind = self.loc(e.args[0])
                if kind != "pose":
                    raise self.fail(e, "SHIFT of a precision point has no translation")
                return self.shift_text(base, e.args[1:]), "pose"
            if e.name == "TRANS" and all(isinstance(a, isa.Const) for a in e.args):
                T = L.trans(*[cval(a) for a in e.args])  # type: ignore[union-attr]
                return self.pose_literal(self.target_pose(T), e), "pose"
            if e.name == "PPOINT" and all(isinstance(a, isa.Const) for a in e.args):
                q = L.ppoint([cval(a) for a in e.args],  # type: ignore[union-attr]
                             self.robot.joint_types).q
                return self.joints_text(q), "joints"
        if isinstance(e, isa.Op) and e.op == "COMPOSE":
            return self.compose_text(e)
        raise self.fail(e, "this location expression has no translation")

    @abc.abstractmethod
    def loc_position(self, xyz: tuple[isa.Expr, isa.Expr, isa.Expr]) -> str:
        """The present pose with its position set to ``xyz`` (mm): a language's own, or
        :class:`AxisPosition`'s assignments to :attr:`pose_tmp`."""

    @abc.abstractmethod
    def shift_text(self, base: str, offsets: tuple[isa.Expr, ...]) -> str:
        """Pose ``base`` shifted by ``offsets`` (mm) along the world axes."""

    @abc.abstractmethod
    def tool_shift(self, base: str, distance: isa.Expr) -> str:
        """Pose ``base`` moved ``distance`` (mm) back along the tool's z axis."""

    @abc.abstractmethod
    def compose_text(self, e: isa.Op) -> tuple[str, str]:
        """(text, kind) of a compound transformation ``A:B``."""

    @abc.abstractmethod
    def pose_literal(self, T: np.ndarray, what: Any) -> str:
        """A pose literal (as the file writes it) for ``what``, an expression."""

    @abc.abstractmethod
    def joints_text(self, q: np.ndarray) -> str:
        """A joint literal of armkit joints ``q`` (n,)."""

    @abc.abstractmethod
    def joint_decl(self, ident: str, text: str) -> str:
        """The declaration of a joint target constant."""

    @abc.abstractmethod
    def target_name(self, name: str, what: Any, q: np.ndarray | None = None) -> str:
        """The constant of cell location ``name`` (joints ``q``: the configuration)."""

    def joint_name(self, name: str) -> str:
        """The constant of cell precision point ``name``, declared at its first use."""
        n = self.ident(name, self.joint_prefix)
        if name not in self.used_targets:
            self.used_targets.add(name)
            self.decl_target(self.joint_decl(n, self.joints_text(self.job.cell_joints[name])))
        return n

    @abc.abstractmethod
    def decl_target(self, line: str) -> None:
        """Keep the declaration ``line`` of a target for the file's head."""

    def run_q(self) -> np.ndarray | None:
        """The joints that give a pose literal of the instruction being written its
        configuration: where its first motion ended, or for a SET, where the run was at
        the location (:meth:`Job.conf_q`)."""
        runs = self.runs_of()
        if runs:
            return runs[0].q
        if isinstance(self.current.instr, isa.SetLoc):
            return self.job.conf_q(self.current.instr.name)
        return None

    # ------------------------------------------------------------------- motion
    @abc.abstractmethod
    def move(self, straight: bool, target: str, kind: str) -> None:
        """A joint or a straight move to ``target`` of ``kind`` "pose" | "joints"."""

    @abc.abstractmethod
    def via_move(self, target: str, kind: str) -> None:
        """The move to a VIA point (no stop there)."""

    def i_MoveTo(self, i: isa.MoveTo) -> None:
        self.note(i.text)
        if i.via is not None:
            vq = (self.via_joints(i.via.name) if isinstance(i.via, isa.Loc)
                  and i.via.name not in self.loc_vars else None)
            if vq is not None:
                vt, vk = self.target_name(i.via.name, i, vq), "pose"  # type: ignore
            else:
                vt, vk = self.loc(i.via)
            self.via_move(vt, vk)
        t, k = self.loc(i.target)
        runs = self.runs_of()
        if (isinstance(i.target, isa.Loc) and i.target.name in self.job.cell_poses
                and i.target.name not in self.loc_vars and i.approach is None
                and not i.straight and runs):
            t = self.target_name(i.target.name, i, runs[0].q)
        if i.approach is not None:
            t, k = self.approach_target(t, k, i)
        self.move(i.straight, t, k)

    def approach_target(self, t: str, k: str, i: isa.MoveTo) -> tuple[str, str]:
        """(text, kind) of APPRO's point above target ``t``."""
        assert i.approach is not None
        if k != "pose":
            raise self.fail(i, "APPRO to a precision point has no translation")
        return self.tool_shift(t, i.approach), k

    def i_Depart(self, i: isa.Depart) -> None:
        self.note(i.text)
        self.move(i.straight, self.tool_shift(self.here_pose, i.distance), "pose")

    def i_Translate(self, i: isa.Translate) -> None:
        self.note(i.text)
        self.move(True, self.shift_text(self.here_pose, i.offsets), "pose")

    def joint_edit(self, joints: tuple[int, ...], vals: tuple[isa.Expr, ...],
                   relative: bool, text: str) -> None:
        """Joint moves of some joints (``relative``: by ``vals``, else to them): read the
        present joints into :attr:`joint_tmp`, change them, move."""
        self.note(text)
        self.put(self.assign(self.joint_tmp, self.here_joints))
        for j, e in zip(joints, vals):
            if j < 1 or j > self.robot.n:
                raise self.fail(e, f"joint {j} does not exist")
            v = self.joint_change(j, e)
            ax = self.joint_tmp_axis(j)
            if relative:
                self.put(self.assign(ax, f"{ax} + {v}"))
            else:
                off = self.joint_zero(j)
                self.put(self.assign(ax, f"{v}{f' + {fmt(off)}' if off else ''}"))
        self.move(False, self.joint_tmp, "joints")

    def joint_change(self, j: int, e: isa.Expr) -> str:
        """The value ``e`` of armkit joint ``j`` (1-based) in the controller's sense."""
        return self.times(float(self.job.vendor.sign[j - 1]), self.num(e))

    def joint_zero(self, j: int) -> float:
        """The controller's value of armkit joint ``j`` at armkit's zero (file units)."""
        off = self.job.vendor.offset[j - 1]
        return float(deg(off) if self.robot.joint_types[j - 1] == "R" else off * 1e3)

    @abc.abstractmethod
    def joint_tmp_axis(self, j: int) -> str:
        """Joint ``j`` (1-based) of :attr:`joint_tmp`."""

    def i_MoveJoints(self, i: isa.MoveJoints) -> None:
        self.joint_edit(i.joints, i.deltas, True, i.text)

    def i_MoveJointsTo(self, i: isa.MoveJointsTo) -> None:
        self.joint_edit(i.joints, i.values, False, i.text)

    def i_Ready(self, i: isa.Ready) -> None:
        self.note(i.text)
        self.move(False, self.joints_text(np.asarray(self.robot.poses["ready"])), "joints")

    def i_Delay(self, i: isa.Delay) -> None:
        self.put(self.sleep_line(self.num(i.seconds)))

    @abc.abstractmethod
    def sleep_line(self, seconds: str) -> str:
        """Wait ``seconds`` (an expression)."""

    # ------------------------------------------------------------------- settings
    def i_SetConfig(self, i: isa.SetConfig) -> None:
        self.put(f"{self.comment} {i.text.strip()}: {self.config_note}")

    def i_SetTool(self, i: isa.SetTool) -> None:
        e = i.loc
        if e is None:
            T = np.eye(4)
        elif isinstance(e, isa.Loc) and e.name in self.job.cell_poses:
            T = self.job.cell_poses[e.name]
        elif isinstance(e, isa.Fn) and e.name == "TRANS" and all(isinstance(a, isa.Const)
                                                                 for a in e.args):
            T = L.trans(*[cval(a) for a in e.args])  # type: ignore[union-attr]
        else:
            raise self.fail(i, "a TOOL computed at run time has no translation")
        self.put(self.set_tool(self.job.robot.tool @ T))

    @abc.abstractmethod
    def set_tool(self, T_flange_tool: np.ndarray) -> str:
        """Set the tool point (4, 4) in the flange frame."""

    # ----------------------------------------------------------- gripper, signals
    def i_Gripper(self, i: isa.Gripper) -> None:
        o, c = self.gripper_ports(i)
        if i.amount is not None or i.action == "CENTER":
            raise self.fail(i, "a gripper opening or force has no translation to two "
                            "output signals")
        self.note(i.text)
        if i.action == "RELAX":
            self.put(self.set_output(o, False))
            self.put(self.set_output(c, False))
            return
        on, off = (o, c) if i.action == "OPEN" else (c, o)
        self.put(self.set_output(off, False))
        self.put(self.set_output(on, True))
        if i.immediate:
            self.put(self.sleep_line(fmt(self.gripper_seconds())))

    def i_SetSignals(self, i: isa.SetSignals) -> None:
        for e, st in i.items:
            self.put(self.set_output(*self.const_signal(e, st)))

    @abc.abstractmethod
    def set_output(self, port: int, on: bool) -> str:
        """Set output ``port`` on or off."""

    # ---------------------------------------------------------------- values
    def i_SetReal(self, i: isa.SetReal) -> None:
        self.put(self.assign(self.ident(i.name), self.num(i.expr)))

    def i_SetLoc(self, i: isa.SetLoc) -> None:
        t, k = self.loc(i.expr)
        want = self.loc_vars[i.name]
        if k != want:
            raise self.fail(i, f"a {k} value assigned to a {want} location")
        self.put(self.assign(self.var_ident(i.name), t))

    def i_Here(self, i: isa.Here) -> None:
        here = self.here_joints if i.name.startswith("#") else self.here_pose
        self.put(self.assign(self.var_ident(i.name), here))

    def type_parts(self, i: isa.Type, number: str) -> list[str]:
        """The items of a TYPE: strings quoted, numbers as ``number`` (``{}`` stands for
        the number)."""
        parts = []
        for e in i.items:
            if isinstance(e, isa.Const) and isinstance(e.value, str):
                parts.append('"' + e.value.replace('"', "'") + '"')
            else:
                parts.append(number.format(self.num(e)))
        return parts

    def i_Stop(self, i: isa.Stop) -> None:
        self.end_program(i)

    def i_Halt(self, i: isa.Halt) -> None:
        self.end_program(i)

    def end_program(self, i: isa.Instr) -> None:
        """STOP / HALT."""
        self.put(self.end_line)

    def i_Return(self, i: isa.Return) -> None:
        self.put(self.return_line)

    def i_CallRoutine(self, i: isa.CallRoutine) -> None:
        self.w_call_block(i.name, i.line)

    # --------------------------------------------------------------- run facts
    def runs_of(self) -> list[Move]:
        """The motions of the instruction being written."""
        assert self.routine is not None
        return self.job.moves.get((self.routine.name, self.current.index), [])

    # ------------------------------------------------------------- shared helpers
    def const_signal(self, e: isa.Expr, st: bool | None) -> tuple[int, bool]:
        """(port, state) of a signal item with a literal number."""
        if not isinstance(e, isa.Const) or not isinstance(e.value, (int, float)) \
                or isinstance(e.value, bool):
            raise self.fail(e, "a signal number computed at run time has no translation")
        n = int(e.value)
        return abs(n), (n > 0) if st is None else bool(st)

    def gripper_ports(self, ins: isa.Instr) -> tuple[int, int]:
        g = self.job.gripper
        if g is None or g.open_signal is None or g.close_signal is None:
            raise self.fail(ins, "the cell's gripper has no open and close signals, so the "
                            "gripper has no translation")
        return int(g.open_signal), int(g.close_signal)

    def gripper_seconds(self) -> float:
        g = self.job.gripper
        return float(g.speed_s) if g is not None else 0.0

    #: True: targets are written in the world frame and a work frame (RAPID's wobj,
    #: KRL's $BASE) places them; False: in the controller's base frame (URScript)
    targets_in_world = False

    def target_pose(self, T_world: np.ndarray) -> np.ndarray:
        """A world pose as the file writes it."""
        return T_world if self.targets_in_world else self.job.controller_pose(T_world)

    def pose_value(self, name: str) -> np.ndarray:
        """A cell location (world) as the file writes it."""
        return self.target_pose(self.job.cell_poses[name])

    def base_value(self, i: isa.SetBase) -> np.ndarray:
        """The robot's base in the world set by a BASE of constants (VAL: one location, or
        dx, dy, dz in mm and a rotation about z in degrees)."""
        from armkit.spatial import rotz

        if len(i.args) == 1:
            e = i.args[0]
            if isinstance(e, isa.Loc) and e.name in self.job.cell_poses:
                return self.job.cell_poses[e.name]
            if isinstance(e, isa.Fn) and e.name == "TRANS" and consts(e.args) is not None:
                return L.trans(*consts(e.args))  # type: ignore[misc]
            raise self.fail(i, "a BASE computed at run time has no translation")
        v = consts(i.args)
        if v is None:
            raise self.fail(i, "a BASE computed at run time has no translation")
        T = L.trans(*v[:3])
        if len(v) == 4:
            T[:3, :3] = rotz(math.radians(v[3]))
        return T

    def joint_value(self, q: np.ndarray) -> np.ndarray:
        return self.job.vendor.joints(q)

    def world_offsets(self, d: list[str]) -> list[str]:
        """Offsets (dx, dy, dz) along the world axes (expression texts), along the axes of
        the controller's base frame: R^T d, R the rotation of that frame in the world."""
        R = (self.job.cell_base[:3, :3] @ self.job.vendor.base[:3, :3])
        if self.targets_in_world or np.allclose(R, np.eye(3), atol=1e-12):
            return d
        out = []
        for i in range(3):
            terms = []
            for j in range(3):
                c = float(R[j, i])
                if abs(c) < 1e-12 or d[j] == "0":
                    continue
                terms.append(d[j] if abs(c - 1) < 1e-12 else f"-({d[j]})" if abs(c + 1) < 1e-12
                             else f"{fmt(c)} * ({d[j]})")
            out.append(" + ".join(terms) or "0")
        return out

    def via_joints(self, name: str) -> np.ndarray | None:
        """The joints at cell location ``name`` passed as the VIA point of the motion
        being written: the controller's solution near the joints the motion started
        from (the run records where motions end, not their via points)."""
        runs = self.runs_of()
        if not runs or name not in self.job.cell_poses:
            return None
        k = next(n for n, e in enumerate(self.job.events) if e is runs[0])
        start = next((e.q for e in reversed(self.job.events[:k]) if isinstance(e, Move)),
                     np.asarray(self.robot.poses["ready"], dtype=float))
        T = np.linalg.solve(self.job.cell_base, self.job.cell_poses[name])
        res = self.robot.ik(T @ np.linalg.inv(self.job.cell_tool), q0=start)
        return np.asarray(res.q) if res.ok else None

    @staticmethod
    def times(sign: float, text: str) -> str:
        """``sign * (text)``, written without the factor when it is 1 or -1."""
        if sign == 1:
            return text if re.fullmatch(r"[\w.]+", text) else f"({text})"
        if sign == -1:
            return f"-({text})"
        return f"{fmt(sign)} * ({text})"

    def variant(self, name: str, text: str, declare: Any) -> str:
        """The identifier of cell location ``name`` holding ``text`` (its value with one
        configuration): the plain name for the first, ``NAME_2``, ... for others."""
        seen = self.variants.setdefault(name, {})
        if text not in seen:
            n = self.ident(name) if not seen else self.ident(f"{name}_{len(seen) + 1}")
            seen[text] = n
            self.decl_target(declare(n))
        return seen[text]

    def number(self, v: float) -> str:
        return fmt(v)


#: instructions after which a REACT's transition may be pending
_TAKES_TIME = (isa.MoveTo, isa.Depart, isa.Translate, isa.MoveJoints, isa.MoveJointsTo,
               isa.Drive, isa.Ready, isa.Align, isa.Delay, isa.Gripper, isa.SetSignals,
               isa.WaitSignals, isa.WaitUntil)


class FlagRepeat(Writer):
    """DO ... UNTIL written as a WHILE on a boolean flag, for a language without a
    loop that tests at its end (RAPID, URScript)."""

    def w_repeat(self, n: Repeat) -> None:
        """DO ... UNTIL as a WHILE on a flag (:meth:`new_flag`)."""
        f = self.new_flag()
        self.put(self.assign(f, self.words["TRUE"]))
        self.put(self.while_open.format(f))
        self.depth += 1
        self.body(n.body)
        self.put(self.assign(f, self.not_(self.test_text(n.until))))
        self.depth -= 1
        self.put(self.while_close)

    @abc.abstractmethod
    def new_flag(self) -> str:
        """A new boolean variable, the loop's flag."""


class AxisPosition(Writer):
    """A position move written as assignments to the coordinates of :attr:`pose_tmp`,
    for a language whose pose has settable x, y, z (RAPID, KRL)."""

    def loc_position(self, xyz: tuple[isa.Expr, isa.Expr, isa.Expr]) -> str:
        """The present pose with its position set to ``xyz`` (mm), in :attr:`pose_tmp`."""
        self.uses_ptmp = True
        self.put(self.assign(self.pose_tmp, self.here_pose))
        for ax, v in zip("xyz", xyz):
            self.put(self.assign(self.pose_tmp_axis(ax), self.num(v)))
        return self.pose_tmp

    @abc.abstractmethod
    def pose_tmp_axis(self, ax: str) -> str:
        """The coordinate ``ax`` ("x", "y", "z") of :attr:`pose_tmp`."""

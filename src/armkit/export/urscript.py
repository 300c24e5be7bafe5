"""URScript from a checked program: one ``.script`` file, a ``def`` holding the targets,
the variables, one nested ``def`` per program and BRANCH, and the main body.

URScript has no configuration data, so a joint move whose target is the same every time
it runs goes to the joints the simulator used (``movej([...])``); a joint move to a pose
computed at run time is ``movej(pose)``, which the controller solves nearest the present
joints (the replay checks that this is the branch the run took). Straight moves
``movel``; APPRO and DEPART ``pose_trans``; SHIFT and MOVE X/Y/Z ``pose_add``; speeds
``v``/``a`` in rad/s, rad/s^2 (joints: the fraction of the slowest joint's rated speed)
and m/s; SIGNAL ``set_digital_out``; WAIT a loop on ``get_digital_in``; DELAY ``sleep``.
"""
from __future__ import annotations

from collections.abc import Mapping
from typing import Any, ClassVar

import numpy as np

from armkit.export.job import Job, cval, fmt
from armkit.export.writer import FlagRepeat
from armkit.program import isa
from armkit.program import locations as L
from armkit.spatial import r2angvec

__all__ = ["UrscriptWriter", "write_urscript"]

_RESERVED = {"DEF", "END", "IF", "ELIF", "ELSE", "WHILE", "GLOBAL", "TRUE", "FALSE", "AND",
             "OR", "NOT", "RETURN", "BREAK", "THREAD", "P", "Q_TMP", "SPEED_PCT", "ACCEL_PCT",
             "V_J", "A_J", "V_LINE", "TOOL_MMS"}
_NUM_FN = {"SQRT": "sqrt", "ABS": "norm"}
#: movel's tool acceleration at ACCEL 100 (m/s^2, URScript's default): ACCEL a is a% of it
LINE_ACCEL = 1.2
_CMP = {"==": "==", "<>": "!=", "<": "<", ">": ">", "<=": "<=", ">=": ">="}


class UrscriptWriter(FlagRepeat):
    language = "URScript"
    comment = "#"
    joint_prefix = "j_"
    words: ClassVar[Mapping[str, str]] = {"TRUE": "True", "FALSE": "False", "AND": "and",
                                          "OR": "or", "NOT": "not"}
    cmp_ops = _CMP
    pow_fn = "pow"
    here_pose = "get_actual_tcp_pose()"
    here_joints = "get_actual_joint_positions()"
    joint_tmp = "q_tmp"
    if_open = "if {}:"
    else_word = "else:"
    if_close = "end"
    while_open = "while {}:"
    while_close = "end"
    config_note = "the joint targets of the next moves hold it"
    end_line = "halt"
    return_line = "return None"

    def reserved(self) -> set[str]:
        return _RESERVED

    def num_fn(self, e: isa.Fn) -> str:
        if e.name in ("SIN", "COS", "TAN"):
            return f"{e.name.lower()}(d2r({self.num(e.args[0])}))"
        if e.name == "ATAN2":
            return f"r2d(atan2({self.num(e.args[0])}, {self.num(e.args[1])}))"
        if e.name in _NUM_FN:
            return f"{_NUM_FN[e.name]}({self.num(e.args[0])})"
        if e.name == "PI":
            return "3.14159265358979"
        raise self.fail(e, f"{e.name}() has no translation")

    def sig_test(self, e: isa.Expr, state: bool | None) -> str:
        port, on = self.const_signal(e, state)
        return f"get_digital_in({port})" if on else f"not get_digital_in({port})"

    # ---------------------------------------------------------------- targets
    def pose(self, T: np.ndarray) -> str:
        ang, ax = r2angvec(T[:3, :3])
        rv = np.asarray(ax) * float(ang)
        return "p[" + ", ".join(fmt(v) for v in (*T[:3, 3], *rv)) + "]"

    def pose_literal(self, T: np.ndarray, what: Any) -> str:
        return self.pose(T)

    def joints_text(self, q: np.ndarray) -> str:
        return "[" + ", ".join(fmt(x) for x in self.joint_value(q)) + "]"

    def target_name(self, name: str, what: Any, q: np.ndarray | None = None) -> str:
        """The variable of cell location ``name`` (URScript has no configuration data:
        ``q`` is not written)."""
        n = self.ident(name)
        if name not in self.used_targets:
            self.used_targets.add(name)
            self.decl.append(self.assign(n, self.pose(self.pose_value(name))))
        return n

    def joint_decl(self, ident: str, text: str) -> str:
        return self.assign(ident, text)

    def decl_target(self, line: str) -> None:
        self.decl.append(line)

    def world_pose_offset(self, d: list[str]) -> str:
        """A pose of offsets along the world axes (mm expressions), in metres."""
        return "p[" + ", ".join(f"{x} / 1000" if x != "0" else "0"
                                for x in self.world_offsets(d)) + ", 0, 0, 0]"

    def tool_offset(self, e: isa.Expr) -> str:
        if isinstance(e, isa.Const) and isinstance(e.value, (int, float)):
            return f"p[0, 0, {fmt(-float(e.value) / 1000.0)}, 0, 0, 0]"
        return f"p[0, 0, -({self.num(e)}) / 1000, 0, 0, 0]"

    def tool_shift(self, base: str, distance: isa.Expr) -> str:
        return f"pose_trans({base}, {self.tool_offset(distance)})"

    def shift_text(self, base: str, offsets: tuple[isa.Expr, ...]) -> str:
        return f"pose_add({base}, {self.world_pose_offset([self.atom(a) for a in offsets])})"

    def loc_position(self, xyz: tuple[isa.Expr, isa.Expr, isa.Expr]) -> str:
        if not np.allclose(self.job.controller_pose(np.eye(4)), np.eye(4), atol=1e-12):
            raise self.fail(self.current.instr, "a move to a world position with a "
                            "moved controller base is not translated to URScript yet")
        self.put(self.assign("pose_tmp", self.here_pose))
        xs = ", ".join(f"{self.atom(v)} / 1000" for v in xyz)
        return f"p[{xs}, pose_tmp[3], pose_tmp[4], pose_tmp[5]]"

    def compose_text(self, e: isa.Op) -> tuple[str, str]:
        a, ka = self.loc(e.args[0])
        r = e.args[1]
        if ka == "pose" and isinstance(r, isa.Fn) and r.name == "TRANS" and all(
                isinstance(x, isa.Const) for x in r.args):
            T = L.trans(*[cval(x) for x in r.args])  # type: ignore[union-attr]
            return f"pose_trans({a}, {self.pose(T)})", "pose"
        b, kb = self.loc(r)
        if ka == kb == "pose":
            return f"pose_trans({a}, {b})", "pose"
        raise self.fail(e, "this compound transformation has no translation")

    # ------------------------------------------------------------------- motion
    def joint_move(self, target: str, r: float = 0.0) -> None:
        self.put(f"movej({target}, a=a_j, v=v_j{f', r={fmt(r)}' if r else ''})")

    def line_move(self, target: str) -> None:
        self.put(f"movel({target}, a=a_line, v=v_line)")

    def move(self, straight: bool, target: str, kind: str) -> None:
        if straight:
            self.line_move(target)
        else:
            self.joint_move(target)

    def via_move(self, target: str, kind: str) -> None:
        self.joint_move(target, 0.001)

    def fixed_joints(self) -> np.ndarray | None:
        """The joints every run of this motion ended at, when they are the same."""
        runs = self.runs_of()
        if runs and all(np.allclose(m.q, runs[0].q, atol=1e-12) for m in runs):
            return runs[0].q
        return None

    def i_MoveTo(self, i: isa.MoveTo) -> None:
        self.note(i.text)
        t, k = self.loc(i.target)
        if i.approach is not None:
            t, k = self.approach_target(t, k, i)
        if i.straight:
            if k == "joints":
                raise self.fail(i, "a straight move to a precision point has no translation")
            self.line_move(t)
            return
        if i.via is not None:
            self.via_move(*self.loc(i.via))
        q = self.fixed_joints()
        if k == "pose" and q is not None:
            self.joint_move(self.joints_text(q))
        else:
            self.joint_move(t)

    def i_Depart(self, i: isa.Depart) -> None:
        self.note(i.text)
        t = self.tool_shift(self.here_pose, i.distance)
        if i.straight:
            self.line_move(t)
        else:
            q = self.fixed_joints()
            self.joint_move(self.joints_text(q) if q is not None else t)

    def joint_tmp_axis(self, j: int) -> str:
        return f"q_tmp[{j - 1}]"

    def joint_change(self, j: int, e: isa.Expr) -> str:
        """Radians or metres from VAL's degrees or millimetres, in the controller's sense."""
        sign = self.job.vendor.sign[j - 1]
        unit = "d2r" if self.robot.joint_types[j - 1] == "R" else "0.001 *"
        v = f"{unit}({self.num(e)})" if unit == "d2r" else f"0.001 * ({self.num(e)})"
        return v if sign == 1 else f"{fmt(sign)} * {v}"

    def joint_zero(self, j: int) -> float:
        return float(self.job.vendor.offset[j - 1])

    def sleep_line(self, seconds: str) -> str:
        return f"sleep({seconds})"

    # --------------------------------------------------------------- settings
    def speeds(self) -> None:
        self.put(f"v_j = speed_pct / 100 * {fmt(self.job.qd_ref)}")
        self.put(f"a_j = speed_pct / 100 * accel_pct / 100 * {fmt(self.job.qdd_ref)}")

    def i_SetAccel(self, i: isa.SetAccel) -> None:
        if i.decel is not None:
            raise self.fail(i, "ACCEL with a separate deceleration has no translation")
        self.put(f"accel_pct = {self.num(i.accel)}")
        self.speeds()
        self.put(f"a_line = accel_pct / 100 * {fmt(LINE_ACCEL)}")

    def i_SetSpeed(self, i: isa.SetSpeed) -> None:
        if i.unit == "%":
            self.put(f"speed_pct = {self.num(i.value)}")
            self.speeds()
            if self.uses_mmps:
                self.put("if tool_mms <= 0:")
                self.put("  v_line = 0.5 * speed_pct / 100")
                self.put("end")
            else:
                self.put("v_line = 0.5 * speed_pct / 100")
        else:
            v = self.num(i.value) if i.unit == "MMPS" else f"25.4 * {self.atom(i.value)}"
            self.put(f"tool_mms = {v}")
            self.put("v_line = tool_mms / 1000")

    def i_SetBase(self, i: isa.SetBase) -> None:
        raise self.fail(i, "BASE (a moved robot base) has no translation: a URScript "
                        "program has no work-object frame")

    def set_tool(self, T_flange_tool: np.ndarray) -> str:
        return f"set_tcp({self.pose(T_flange_tool)})"

    # ---------------------------------------------------------- gripper, signals
    def set_output(self, port: int, on: bool) -> str:
        return f"set_digital_out({port}, {'True' if on else 'False'})"

    def i_WaitSignals(self, i: isa.WaitSignals) -> None:
        for e, st in i.items:
            port, on = self.const_signal(e, st)
            self.put(f"while {'not ' if on else ''}get_digital_in({port}):")
            self.put("  sync()")
            self.put("end")

    def i_WaitUntil(self, i: isa.WaitUntil) -> None:
        self.put(f"while not ({self.truth(i.cond)}):")
        self.put("  sync()")
        self.put("end")

    # ---------------------------------------------------------------- values
    def i_Type(self, i: isa.Type) -> None:
        parts = self.type_parts(i, "to_str({})")
        text = parts[0] if parts else '""'
        for p in parts[1:]:
            text = f"str_cat({text}, {p})"
        self.put(f"textmsg({text})")

    def i_React(self, i: isa.React) -> None:
        raise self.fail(i, "REACT has no translation: a URScript thread runs beside the "
                        "program, not between its instructions")

    # ------------------------------------------------------------ constructs
    def new_flag(self) -> str:
        self.n_flags += 1
        return f"loop_{self.n_flags}"

    def w_for(self, n: Any) -> None:
        v = self.ident(n.var)
        if not isinstance(n.step, isa.Const):
            raise self.fail(self.current.instr, "FOR with a step computed at run time has no "
                            "translation")
        step = cval(n.step)
        self.n_flags += 1
        stop = f"stop_{self.n_flags}"
        self.put(f"{v} = {self.num(n.start)}")
        self.put(f"{stop} = {self.num(n.stop)}")
        self.put(f"while {v} {'<=' if step >= 0 else '>='} {stop}:")
        self.depth += 1
        self.body(n.body)
        self.put(f"{v} = {v} + {fmt(step)}")
        self.depth -= 1
        self.put("end")

    def w_call_block(self, name: str, line: int) -> None:
        self.put(f"{self.ident(name, kind='proc')}()")

    # ------------------------------------------------------------------ file
    def write(self) -> str:
        job = self.job
        self.decl: list[str] = []
        self.n_flags = 0
        name = self.ident(job.unit.main_name.lower(), kind="module")
        defs: list[list[str]] = []
        main: list[str] = []
        for rn, lines, is_main in self.routines():
            if is_main:
                main = lines
            else:
                defs.append([f"def {self.ident(rn, kind='proc')}():", *lines, "end"])
        gl = sorted({self.ident(n) for n in self.real_vars}
                    | {self.var_ident(n) for n in self.loc_vars}
                    | {"q_tmp", "speed_pct", "accel_pct", "v_j", "a_j", "v_line", "a_line",
                       "pose_tmp"} | ({"tool_mms"} if self.uses_mmps else set()))
        out = [f"def {name}():",
               f"  # Exported by armkit from {job.source_name} for {job.robot.name}.",
               ("  # Checked by armkit's URScript reader and simulator, not on a UR "
                "controller:"),
               "  # see docs/export.md before running it at full speed.",
               f"  set_tcp({self.pose(job.tcp())})",
               "  speed_pct = 100", "  accel_pct = 100"]
        if self.uses_mmps:
            out.append("  tool_mms = 0")
        out += [f"  v_j = {fmt(job.qd_ref)}", f"  a_j = {fmt(job.qdd_ref)}",
                "  v_line = 0.5", f"  a_line = {fmt(LINE_ACCEL)}",
                "  q_tmp = get_actual_joint_positions()",
                "  pose_tmp = get_actual_tcp_pose()"]
        out += [f"  {d}" for d in self.decl]
        for n in sorted(self.real_vars):
            out.append(f"  {self.ident(n)} = 0")
        for n, kind in sorted(self.loc_vars.items()):
            here = self.here_joints if kind == "joints" else self.here_pose
            out.append(f"  {self.assign(self.var_ident(n), here)}")
        for d in defs:
            out.append("")
            out.append("  " + d[0])
            out += [f"    global {g}" for g in gl]
            out += ["  " + s for s in d[1:-1]]
            out.append("  " + d[-1])
        out.append("")
        out += main
        out.append("end")
        return "\n".join(out) + "\n"


def write_urscript(job: Job) -> dict[str, str]:
    """{file name: text} of the URScript program of ``job``."""
    w = UrscriptWriter(job)
    text = w.write()
    return {f"{w.ident(job.unit.main_name.lower(), kind='module')}.script": text}

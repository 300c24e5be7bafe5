"""ABB RAPID from a checked program: one module (``.mod``) with the targets as
``robtarget`` / ``jointtarget`` constants and one ``PROC`` per program and per BRANCH.

Translation (see ``docs/export.md`` for the table and the manual sections): joint moves
``MoveJ`` (``MoveAbsJ`` to joint targets), straight moves ``MoveL``, all to ``fine``
points except a VIA point (``z10``); APPRO and DEPART ``RelTool``, SHIFT and MOVE X/Y/Z
``Offs``; SPEED n ``VelSet n`` over ``vmax`` (joint moves) and the tool speed
``vTool`` (500 mm/s at 100 %, or SPEED n MMPS); ACCEL ``AccSet``; SIGNAL ``SetDO``,
WAIT ``WaitDI`` / ``WaitUntil``; the gripper as its two output signals; DELAY
``WaitTime``; IF, WHILE, FOR; DO ... UNTIL as a WHILE with a flag.
"""
from __future__ import annotations

from typing import Any

import numpy as np

from armkit.export.job import Job, cval, deg, fmt
from armkit.export.vendor import rapid_confdata
from armkit.export.writer import AxisPosition, FlagRepeat
from armkit.program import isa
from armkit.spatial import r2q

__all__ = ["RapidWriter", "write_rapid"]

_RESERVED = {"MODULE", "PROC", "IF", "THEN", "ELSE", "ENDIF", "WHILE", "FOR", "FROM", "TO",
             "DO", "STEP", "RETURN", "EXIT", "TRUE", "FALSE", "AND", "OR", "NOT", "MAIN",
             "CONST", "VAR", "PERS", "TOOL0", "WOBJ0", "VMAX", "FINE", "PI", "TEST"}
_NUM_FN = {"SIN": "Sin", "COS": "Cos", "TAN": "Tan", "ATAN2": "ATan2", "SQRT": "Sqrt",
           "ABS": "Abs"}
_CMP = {"==": "=", "<>": "<>", "<": "<", ">": ">", "<=": "<=", ">=": ">="}
_EXT = "[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]"


class RapidWriter(FlagRepeat, AxisPosition):
    language = "RAPID"
    targets_in_world = True
    comment = "!"
    max_name = 32
    joint_prefix = "j"
    cmp_ops = _CMP
    pow_fn = "Pow"
    here_pose = "CRobT(\\Tool:=tArmkit \\WObj:=wArmkit)"
    here_joints = "CJointT()"
    joint_tmp = "jTmp"
    pose_tmp = "pTmp"
    while_open = "WHILE {} DO"
    config_note = "held by the confdata of the next targets"
    end_line = "EXIT;"
    return_line = "RETURN;"

    def reserved(self) -> set[str]:
        return _RESERVED

    def assign(self, lhs: str, rhs: str) -> str:
        return f"{lhs} := {rhs};"

    # ---------------------------------------------------------------- expressions
    def num_fn(self, e: isa.Fn) -> str:
        if e.name in _NUM_FN:
            return f"{_NUM_FN[e.name]}({', '.join(self.num(a) for a in e.args)})"
        if e.name == "INT":
            return f"Trunc({self.num(e.args[0])})"
        if e.name == "PI":
            return "pi"
        raise self.fail(e, f"{e.name}() has no translation")

    def neg(self, e: isa.Expr) -> str:
        if isinstance(e, isa.Const) and isinstance(e.value, (int, float)):
            return fmt(-float(e.value))
        return f"-({self.num(e)})"

    def sig_test(self, e: isa.Expr, state: bool | None) -> str:
        port, on = self.const_signal(e, state)
        return f"DInput(di{port}) = {1 if on else 0}"

    # ---------------------------------------------------------------- targets
    def robtarget(self, T: np.ndarray, q: np.ndarray | None, what: Any) -> str:
        p = T[:3, 3] * 1e3
        qq = r2q(T[:3, :3])
        if qq[0] < 0:
            qq = -qq
        if q is None:
            raise self.fail(what, "no motion of the run reached this target, so its "
                            "configuration is unknown")
        cf = rapid_confdata(self.robot, q, self.job.vendor)
        return (f"[[{','.join(fmt(v) for v in p)}],[{','.join(fmt(v, 15) for v in qq)}],"
                f"[{','.join(str(c) for c in cf)}],{_EXT}]")

    def pose_literal(self, T: np.ndarray, what: Any) -> str:
        return self.robtarget(T, self.run_q(), what)

    def joints_text(self, q: np.ndarray) -> str:
        v = self.joint_value(q)
        vals = [deg(x) if t == "R" else x * 1e3 for x, t in zip(v, self.robot.joint_types)]
        return f"[[{','.join(fmt(x) for x in vals)}],{_EXT}]"

    def target_name(self, name: str, what: Any, q: np.ndarray | None = None) -> str:
        """The constant of cell location ``name`` with the configuration of joints ``q``
        (default: the run's first, :meth:`Job.conf_q`); one constant per configuration."""
        q = self.job.conf_q(name) if q is None else q
        text = self.robtarget(self.pose_value(name), q, what)
        return self.variant(name, text, lambda n: f"CONST robtarget {n} := {text};")

    def decl_target(self, line: str) -> None:
        self.decl.append(line)

    def joint_decl(self, ident: str, text: str) -> str:
        return f"CONST jointtarget {ident} := {text};"

    def pose_tmp_axis(self, ax: str) -> str:
        return f"pTmp.trans.{ax}"

    def shift_text(self, base: str, offsets: tuple[isa.Expr, ...]) -> str:
        d = self.world_offsets([self.num(a) for a in offsets])
        return f"Offs({base}, {', '.join(d)})"

    def tool_shift(self, base: str, distance: isa.Expr) -> str:
        return f"RelTool({base}, 0, 0, {self.neg(distance)})"

    def compose_text(self, e: isa.Op) -> tuple[str, str]:
        base, kind = self.loc(e.args[0])
        r = e.args[1]
        if (kind == "pose" and isinstance(r, isa.Fn) and r.name == "TRANS"
                and all(isinstance(a, isa.Const) for a in r.args)
                and all(cval(a) == 0 for a in r.args[3:])):
            d = [fmt(cval(a)) for a in r.args[:3]]
            d += ["0"] * (3 - len(d))
            return f"RelTool({base}, {', '.join(d)})", "pose"
        raise self.fail(e, "a compound transformation other than A:TRANS(x, y, z) "
                        "has no translation (RelTool offsets without rotation)")

    # ------------------------------------------------------------------- motion
    def move(self, straight: bool, target: str, kind: str, zone: str = "fine") -> None:
        if kind == "joints":
            if straight:
                self.put(f"MoveL CalcRobT({target}, tArmkit \\WObj:=wArmkit), vTool, {zone}, "
                         "tArmkit \\WObj:=wArmkit;")
            else:
                self.put(f"MoveAbsJ {target}, vmax, {zone}, tArmkit;")
        else:
            self.put(f"Move{'L' if straight else 'J'} {target}, "
                     f"{'vTool' if straight else 'vmax'}, {zone}, tArmkit \\WObj:=wArmkit;")

    def via_move(self, target: str, kind: str) -> None:
        self.move(False, target, kind, "z10")

    def approach_target(self, t: str, k: str, i: isa.MoveTo) -> tuple[str, str]:
        assert i.approach is not None
        if k != "pose":
            t = f"CalcRobT({t}, tArmkit \\WObj:=wArmkit)"
        return self.tool_shift(t, i.approach), "pose"

    def joint_tmp_axis(self, j: int) -> str:
        return f"jTmp.robax.rax_{j}"

    def i_Drive(self, i: isa.Drive) -> None:
        if not isinstance(i.joint, isa.Const):
            raise self.fail(i, "DRIVE of a joint computed at run time has no translation")
        self.put(f"VelSet {self.num(i.speed)}, 5000;")
        self.joint_edit((int(cval(i.joint)),), (i.change,), True, i.text)
        self.put("VelSet speedPct, 5000;")

    def sleep_line(self, seconds: str) -> str:
        return f"WaitTime {seconds};"

    # --------------------------------------------------------------- settings
    def i_SetSpeed(self, i: isa.SetSpeed) -> None:
        if i.unit == "%":
            self.put(f"speedPct := {self.num(i.value)};")
            self.put("VelSet speedPct, 5000;")
            if self.uses_mmps:
                self.put("IF toolMms > 0 vTool.v_tcp := toolMms * 100 / speedPct;")
        else:
            v = self.num(i.value) if i.unit == "MMPS" else f"25.4 * {self.atom(i.value)}"
            self.put(f"toolMms := {v};")
            self.put("vTool.v_tcp := toolMms * 100 / speedPct;")

    def i_SetAccel(self, i: isa.SetAccel) -> None:
        a = self.num(i.accel)
        if i.decel is not None:
            a = f"Min({a}, {self.num(i.decel)})"
        self.put(f"AccSet {a}, 100;")

    def i_SetBase(self, i: isa.SetBase) -> None:
        W = self.job.work_frame(self.base_value(i))
        self.put(f"! {i.text.strip()}: the world frame in the robot's base frame")
        self.put(f"wArmkit.uframe := {self.pose_text(W)};")

    def set_tool(self, T_flange_tool: np.ndarray) -> str:
        return f"tArmkit.tframe := {self.pose_text(T_flange_tool)};"

    def pose_text(self, T: np.ndarray) -> str:
        qq = r2q(T[:3, :3])
        if qq[0] < 0:
            qq = -qq
        return (f"[[{','.join(fmt(v * 1e3) for v in T[:3, 3])}],"
                f"[{','.join(fmt(v, 15) for v in qq)}]]")

    # ---------------------------------------------------------- gripper, signals
    def set_output(self, port: int, on: bool) -> str:
        return f"SetDO do{port}, {1 if on else 0};"

    def i_WaitSignals(self, i: isa.WaitSignals) -> None:
        for e, st in i.items:
            port, on = self.const_signal(e, st)
            self.put(f"WaitDI di{port}, {1 if on else 0};")

    def i_WaitUntil(self, i: isa.WaitUntil) -> None:
        self.put(f"WaitUntil {self.truth(i.cond)};")

    # ---------------------------------------------------------------- values
    def i_SetReal(self, i: isa.SetReal) -> None:
        v = self.num(i.expr)
        self.put(self.assign(self.ident(i.name), f"Trunc({v})" if i.integer else v))

    def i_Type(self, i: isa.Type) -> None:
        parts = self.type_parts(i, "NumToStr({}, 3)")
        self.put(f"TPWrite {' + '.join(parts) or chr(34) * 2};")

    def i_Pause(self, i: isa.Pause) -> None:
        self.put("Stop;")

    def react_flag(self, port: int) -> str:
        return f"bReact{port}"

    def i_React(self, i: isa.React) -> None:
        port, on, _ = self.react_of(i)
        self.put(f"! {i.text.strip()}: a one-shot interrupt sets bReact{port}")
        self.put(f"IDelete irReact{port};")
        self.put(f"CONNECT irReact{port} WITH trReact{port};")
        self.put(f"ISignalDI \\Single, di{port}, {1 if on else 0}, irReact{port};")

    def i_Ignore(self, i: isa.Ignore) -> None:
        port, _, _ = self.react_of(i)
        self.put(f"IDelete irReact{port};")
        self.put(self.assign(self.react_flag(port), "FALSE"))

    # ------------------------------------------------------------ constructs
    def new_flag(self) -> str:
        self.n_flags += 1
        f = f"bLoop{self.n_flags}"
        self.flags.append(f)
        return f

    def w_for(self, n: Any) -> None:
        v = self.ident(n.var)
        self.put(f"FOR {v} FROM {self.num(n.start)} TO {self.num(n.stop)} "
                 f"STEP {self.num(n.step)} DO")
        self.indented(n.body)
        self.put("ENDFOR")

    def w_call_block(self, name: str, line: int) -> None:
        self.put(f"{self.ident(name, kind='proc')};")

    # ------------------------------------------------------------------ module
    def write(self) -> str:
        job = self.job
        self.uses_ptmp = False
        self.decl: list[str] = []
        self.flags: list[str] = []
        self.n_flags = 0
        procs: list[list[str]] = []
        for name, lines, is_main in self.routines():
            head = "main" if is_main else self.ident(name, kind="proc")
            procs.append([f"PROC {head}()", *lines, "ENDPROC"])
        top = [f"MODULE {self.ident(job.unit.main_name, 'm', kind='module')}",
               f"  ! Exported by armkit from {job.source_name} for {job.robot.name}.",
               ("  ! Checked by armkit's RAPID reader and simulator, not on an ABB "
                "controller: see docs/export.md"),
               "  ! before running it at full speed.",
               (f"  PERS tooldata tArmkit := [TRUE,{self.pose_text(job.tcp())},"
                "[1,[0,0,1],[1,0,0,0],0,0,0]];"),
               (f"  PERS wobjdata wArmkit := [FALSE,TRUE,\"\","
                f"{self.pose_text(job.work_frame())},[[0,0,0],[1,0,0,0]]];"),
               "  VAR speeddata vTool := [500,57.2957795131,5000,1000];",
               "  VAR num speedPct := 100;"]
        if self.uses_mmps:
            top.append("  VAR num toolMms := 0;")
        top.append("  VAR jointtarget jTmp;")
        if self.uses_ptmp:
            top.append("  VAR robtarget pTmp;")
        top += [f"  {d}" for d in self.decl]
        for n in sorted(self.real_vars):
            top.append(f"  VAR num {self.ident(n)} := 0;")
        for n, kind in sorted(self.loc_vars.items()):
            t = "jointtarget" if kind == "joints" else "robtarget"
            top.append(f"  VAR {t} {self.var_ident(n)};")
        for f in self.flags:
            top.append(f"  VAR bool {f} := TRUE;")
        for port in sorted(self.reacts):
            top.append(f"  VAR intnum irReact{port};")
            top.append(f"  VAR bool bReact{port} := FALSE;")
        out = top
        for p in procs:
            out.append("")
            out.append("  " + p[0])
            out += ["  " + s if s else "" for s in p[1:-1]]
            out.append("  " + p[-1])
        for port in sorted(self.reacts):
            out += ["", f"  TRAP trReact{port}", f"    bReact{port} := TRUE;", "  ENDTRAP"]
        out.append("ENDMODULE")
        return "\n".join(out) + "\n"


def write_rapid(job: Job) -> dict[str, str]:
    """{file name: text} of the RAPID module of ``job``."""
    w = RapidWriter(job)
    text = w.write()
    return {f"{w.ident(job.unit.main_name, 'm', kind='module')}.mod": text}

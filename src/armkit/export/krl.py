"""KUKA KRL from a checked program: ``NAME.src`` (the main ``DEF`` and one local ``DEF``
per program and BRANCH) and ``NAME.dat`` (the targets as ``POS`` / ``E6AXIS`` and the
variables).

Translation (``docs/export.md``): joint moves ``PTP``, straight moves ``LIN`` (a VIA
point ``PTP ... C_PTP``); APPRO and DEPART the geometric operator ``P:{X 0,Y 0,Z -d,A 0,B
0,C 0}``, SHIFT and MOVE X/Y/Z a frame on the left of ``:``; SPEED n ``$VEL_AXIS[i] = n``
and ``$VEL.CP`` (m/s); ACCEL ``$ACC_AXIS[i]``; SIGNAL ``$OUT[n] = TRUE``; WAIT ``WAIT FOR
$IN[n]``; DELAY ``WAIT SEC``; IF, WHILE, FOR (integer bounds), REPEAT ... UNTIL.
"""
from __future__ import annotations

from typing import Any

import numpy as np

from armkit.export.job import Job, cval, deg, fmt
from armkit.export.vendor import krl_status_turn
from armkit.export.writer import AxisPosition
from armkit.program import isa
from armkit.program import locations as L
from armkit.spatial import r2rpy

__all__ = ["KrlWriter", "write_krl"]

_RESERVED = {"DEF", "END", "IF", "THEN", "ELSE", "ENDIF", "WHILE", "ENDWHILE", "FOR", "TO",
             "STEP", "ENDFOR", "REPEAT", "UNTIL", "WAIT", "SEC", "PTP", "LIN", "CIRC",
             "DECL", "INT", "REAL", "BOOL", "FRAME", "POS", "E6POS", "E6AXIS", "AXIS",
             "TRUE", "FALSE", "AND", "OR", "NOT", "EXOR", "RETURN", "HALT", "DEFDAT",
             "ENDDAT", "GLOBAL", "SWITCH", "CASE", "LOOP", "EXIT", "GOTO", "CHAR"}
_NUM_FN = {"SIN": "SIN", "COS": "COS", "TAN": "TAN", "ATAN2": "ATAN2", "SQRT": "SQRT",
           "ABS": "ABS"}
_CMP = {"==": "==", "<>": "<>", "<": "<", ">": ">", "<=": "<=", ">=": ">="}


class KrlWriter(AxisPosition):
    language = "KRL"
    targets_in_world = True
    comment = ";"
    max_name = 24
    joint_prefix = "J_"
    cmp_ops = _CMP
    here_pose = "$POS_ACT"
    here_joints = "$AXIS_ACT"
    joint_tmp = "AX_TMP"
    pose_tmp = "P_TMP"
    config_note = "held by the S and T of the next targets"
    end_line = "RETURN"
    return_line = "RETURN"

    def reserved(self) -> set[str]:
        return _RESERVED

    # ---------------------------------------------------------------- expressions
    def num_fn(self, e: isa.Fn) -> str:
        if e.name in _NUM_FN:
            return f"{_NUM_FN[e.name]}({', '.join(self.num(a) for a in e.args)})"
        if e.name == "PI":
            return "3.14159265358979"
        raise self.fail(e, f"{e.name}() has no translation")

    def sig_test(self, e: isa.Expr, state: bool | None) -> str:
        port, on = self.const_signal(e, state)
        return f"$IN[{port}]" if on else f"NOT $IN[{port}]"

    # ---------------------------------------------------------------- targets
    def pos(self, T: np.ndarray, q: np.ndarray | None, what: Any) -> str:
        if q is None:
            raise self.fail(what, "no motion of the run reached this target, so its "
                            "configuration is unknown")
        c, b, a = (deg(x) for x in r2rpy(T[:3, :3]))
        s, t = krl_status_turn(self.robot, q, self.job.vendor)
        p = T[:3, 3] * 1e3
        return (f"{{X {fmt(p[0])},Y {fmt(p[1])},Z {fmt(p[2])},A {fmt(a)},B {fmt(b)},"
                f"C {fmt(c)},S {s},T {t}}}")

    def pose_literal(self, T: np.ndarray, what: Any) -> str:
        return self.pos(T, self.run_q(), what)

    def frame(self, T: np.ndarray) -> str:
        c, b, a = (deg(x) for x in r2rpy(T[:3, :3]))
        p = T[:3, 3] * 1e3
        return (f"{{X {fmt(p[0])},Y {fmt(p[1])},Z {fmt(p[2])},A {fmt(a)},B {fmt(b)},"
                f"C {fmt(c)}}}")

    def joints_text(self, q: np.ndarray) -> str:
        v = self.joint_value(q)
        vals = [deg(x) if t == "R" else x * 1e3 for x, t in zip(v, self.robot.joint_types)]
        return "{" + ",".join(f"A{k + 1} {fmt(x)}" for k, x in enumerate(vals)) + "}"

    def target_name(self, name: str, what: Any, q: np.ndarray | None = None) -> str:
        """The POS of cell location ``name`` with the configuration of joints ``q``
        (default: the run's first); one POS per configuration."""
        q = self.job.conf_q(name) if q is None else q
        text = self.pos(self.pose_value(name), q, what)
        return self.variant(name, text, lambda n: f"DECL POS {n}={text}")

    def decl_target(self, line: str) -> None:
        self.dat.append(line)

    def joint_decl(self, ident: str, text: str) -> str:
        return f"DECL E6AXIS {ident}={text}"

    def offset_frame(self, d: list[isa.Expr | float], world: bool) -> str:
        """A frame of offsets (mm; ``world``: along the world axes): an aggregate when
        constant, else a frame variable set just before (KRL aggregates hold constants
        only)."""
        texts = [self.num(x) if isinstance(x, isa.Expr) else fmt(x) for x in d]
        if world:
            texts = self.world_offsets(texts)          # $BASE is the world: unchanged
        try:
            v = [float(t) for t in texts]
        except ValueError:
            self.n_frames += 1
            f = f"F_OFS{self.n_frames}"
            self.frames.append(f)
            self.put(f"{f} = $NULLFRAME")
            for ax, t in zip("XYZ", texts):
                self.put(f"{f}.{ax} = {t}")
            return f
        return f"{{X {fmt(v[0])},Y {fmt(v[1])},Z {fmt(v[2])},A 0,B 0,C 0}}"

    def pose_tmp_axis(self, ax: str) -> str:
        return f"P_TMP.{ax.upper()}"

    def shift_text(self, base: str, offsets: tuple[isa.Expr, ...]) -> str:
        return f"{self.offset_frame(list(offsets), True)}:{base}"

    def tool_shift(self, base: str, distance: isa.Expr) -> str:
        return f"{base}:{self.offset_frame([0.0, 0.0, self.neg_expr(distance)], False)}"

    def compose_text(self, e: isa.Op) -> tuple[str, str]:
        base, kind = self.loc(e.args[0])
        r = e.args[1]
        if kind == "pose" and isinstance(r, isa.Fn) and r.name == "TRANS" and all(
                isinstance(a, isa.Const) for a in r.args):
            T = L.trans(*[cval(a) for a in r.args])  # type: ignore[union-attr]
            return f"{base}:{self.frame(T)}", "pose"
        if kind == "pose":
            rt, rk = self.loc(r)
            if rk == "pose":
                return f"{base}:{rt}", "pose"
        raise self.fail(e, "this compound transformation has no translation")

    # ------------------------------------------------------------------- motion
    def move(self, straight: bool, target: str, kind: str, via: bool = False) -> None:
        if straight and kind == "joints":
            raise self.fail(self.current.instr, "a straight move to a precision point has "
                            "no translation")
        self.put(f"{'LIN' if straight else 'PTP'} {target}{' C_PTP' if via else ''}")

    def via_move(self, target: str, kind: str) -> None:
        self.move(False, target, kind, via=True)

    def neg_expr(self, e: isa.Expr) -> isa.Expr:
        if isinstance(e, isa.Const) and isinstance(e.value, (int, float)):
            return isa.Const(e.line, e.col, -float(e.value))
        return isa.Op(e.line, e.col, "NEG", (e,))

    def joint_tmp_axis(self, j: int) -> str:
        return f"AX_TMP.A{j}"

    def sleep_line(self, seconds: str) -> str:
        return f"WAIT SEC {seconds}"

    # --------------------------------------------------------------- settings
    def vel_axis(self, value: str) -> None:
        for k in range(1, 7):
            self.put(f"$VEL_AXIS[{k}] = {value}")

    def i_SetSpeed(self, i: isa.SetSpeed) -> None:
        if i.unit == "%":
            self.put(f"SPEED_PCT = {self.num(i.value)}")
            self.vel_axis("SPEED_PCT")
            if self.uses_mmps:
                self.put("IF TOOL_MMS <= 0 THEN")
                self.put("  $VEL.CP = 0.5 * SPEED_PCT / 100")
                self.put("ENDIF")
            else:
                self.put("$VEL.CP = 0.5 * SPEED_PCT / 100")
        else:
            v = self.num(i.value) if i.unit == "MMPS" else f"25.4 * {self.atom(i.value)}"
            self.put(f"TOOL_MMS = {v}")
            self.put("$VEL.CP = TOOL_MMS / 1000")

    def i_SetAccel(self, i: isa.SetAccel) -> None:
        if i.decel is not None:
            raise self.fail(i, "ACCEL with a separate deceleration has no translation")
        for k in range(1, 7):
            self.put(f"$ACC_AXIS[{k}] = {self.num(i.accel)}")

    def i_SetBase(self, i: isa.SetBase) -> None:
        self.put(f"; {i.text.strip()}: the world frame in the robot's base frame")
        self.put(f"$BASE = {self.frame(self.job.work_frame(self.base_value(i)))}")

    def set_tool(self, T_flange_tool: np.ndarray) -> str:
        return f"$TOOL = {self.frame(T_flange_tool)}"

    # ---------------------------------------------------------- gripper, signals
    def set_output(self, port: int, on: bool) -> str:
        return f"$OUT[{port}] = {'TRUE' if on else 'FALSE'}"

    def i_WaitSignals(self, i: isa.WaitSignals) -> None:
        for e, st in i.items:
            self.put(f"WAIT FOR {self.sig_test(e, st)}")

    def i_WaitUntil(self, i: isa.WaitUntil) -> None:
        self.put(f"WAIT FOR {self.truth(i.cond)}")

    # ---------------------------------------------------------------- values
    def i_Type(self, i: isa.Type) -> None:
        self.put(f"; {i.text.strip()} (KRL has no plain print: left as a comment)")

    def i_Pause(self, i: isa.Pause) -> None:
        self.put("HALT")

    def end_program(self, i: isa.Instr) -> None:
        """STOP / HALT: RETURN ends the program from its main DEF; KRL has no statement
        that ends it from a subroutine."""
        assert self.routine is not None
        if self.routine.name != self.job.unit.main_name or self.in_block:
            raise self.fail(i, f"{i.text.strip().split()[0]} inside a subroutine has no "
                            "translation (KRL's RETURN ends only the routine)")
        self.put(self.end_line)

    def prio(self, port: int) -> int:
        """The interrupt's priority: one per watched input, from KRL's free ones (4 to
        39)."""
        k = sorted(self.reacts).index(port)
        if k > 35:
            raise self.fail(self.current.instr, "more than 36 REACT inputs")
        return 4 + k

    def react_flag(self, port: int) -> str:
        return f"REACT_{port}"

    def i_React(self, i: isa.React) -> None:
        port, _, _ = self.react_of(i)
        self.put(f"; {i.text.strip()}: a one-shot interrupt sets REACT_{port}")
        self.put(f"INTERRUPT ON {self.prio(port)}")

    def i_Ignore(self, i: isa.Ignore) -> None:
        port, _, _ = self.react_of(i)
        self.put(f"INTERRUPT OFF {self.prio(port)}")
        self.put(self.assign(self.react_flag(port), "FALSE"))

    # ------------------------------------------------------------ constructs
    def w_repeat(self, n: Any) -> None:
        self.put("REPEAT")
        self.indented(n.body)
        self.put(f"UNTIL {self.test_text(n.until)}")

    def w_for(self, n: Any) -> None:
        ints = all(isinstance(x, isa.Const) and isinstance(x.value, (int, float))
                   and float(x.value).is_integer() for x in (n.start, n.stop, n.step))
        v = self.ident(n.var)
        if ints:
            self.int_vars.add(n.var)
            step = int(cval(n.step))
            self.put(f"FOR {v} = {self.num(n.start)} TO {self.num(n.stop)}"
                     + (f" STEP {step}" if step != 1 else ""))
            self.indented(n.body)
            self.put("ENDFOR")
            return
        raise self.fail(self.current.instr if hasattr(self, "current") else n,
                        "FOR with bounds computed at run time has no KRL FOR")

    def w_call_block(self, name: str, line: int) -> None:
        self.put(f"{self.ident(name, kind='proc')}( )")

    def prologue(self) -> None:
        """The interrupts of the REACTs, the tool, the base and the speeds."""
        job = self.job
        for port, (_, on) in sorted(self.reacts.items()):
            self.put(f"INTERRUPT DECL {self.prio(port)} WHEN $IN[{port}] == "
                     f"{'TRUE' if on else 'FALSE'} DO ISR_REACT_{port}( )")
        self.put(f"$TOOL = {self.frame(job.tcp())}")
        self.put(f"$BASE = {self.frame(job.work_frame())}")
        self.put("SPEED_PCT = 100")
        self.vel_axis("100")
        for k in range(1, 7):
            self.put(f"$ACC_AXIS[{k}] = 100")
        self.put("$VEL.CP = 0.5")
        self.put("$APO.CPTP = 10")

    # ------------------------------------------------------------------ files
    def write(self) -> dict[str, str]:
        job = self.job
        self.uses_ptmp = False
        self.dat: list[str] = []
        self.frames: list[str] = []
        self.n_frames = 0
        self.int_vars: set[str] = set()
        defs: list[list[str]] = []
        name = self.ident(job.unit.main_name, kind="module")
        for rn, lines, is_main in self.routines():
            head = name if is_main else self.ident(rn, kind="proc")
            defs.append([f"DEF {head}( )", *lines, "END"])
        for port in sorted(self.reacts):
            defs.append([f"DEF ISR_REACT_{port}( )", f"  INTERRUPT OFF {self.prio(port)}",
                         f"  REACT_{port} = TRUE", "END"])
        src = ["&ACCESS RVP", "&REL 1",
               f"; Exported by armkit from {job.source_name} for {job.robot.name}.",
               "; Checked by armkit's KRL reader and simulator, not on a KUKA controller:",
               "; see docs/export.md before running it at full speed."]
        for d in defs:
            src.append("")
            src += d
        dat = [f"DEFDAT {name}", "DECL REAL SPEED_PCT=100.0", "DECL E6AXIS AX_TMP"]
        if self.uses_mmps:
            dat.append("DECL REAL TOOL_MMS=0.0")
        if self.uses_ptmp:
            dat.append("DECL POS P_TMP")
        for port in sorted(self.reacts):
            dat.append(f"DECL BOOL REACT_{port}=FALSE")
        dat += self.dat
        for f in self.frames:
            dat.append(f"DECL FRAME {f}")
        for n in sorted(self.real_vars):
            dat.append(f"DECL INT {self.ident(n)}=0" if n in self.int_vars
                       else f"DECL REAL {self.ident(n)}=0.0")
        for n, kind in sorted(self.loc_vars.items()):
            t = "E6AXIS" if kind == "joints" else "POS"
            dat.append(f"DECL {t} {self.var_ident(n)}")
        dat.append("ENDDAT")
        return {f"{name}.src": "\n".join(src) + "\n", f"{name}.dat": "\n".join(dat) + "\n"}


def write_krl(job: Job) -> dict[str, str]:
    """{file name: text} of the KRL ``.src`` and ``.dat`` of ``job``."""
    return KrlWriter(job).write()

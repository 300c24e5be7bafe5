"""Every instruction's meaning, in isolation, on the real simulated controller (PUMA 560)."""
from __future__ import annotations

import math

import numpy as np
import pytest

import armkit.val
from armkit.errors import RunFailedError
from armkit.models import get
from armkit.spatial import transl, zyz2tr
from armkit.val import Status
from armkit.val.session import Session

PUMA = get("puma560")
READY = PUMA.poses["ready"]
DEG = math.pi / 180
P_DEF = "SET P = TRANS(500, 100, 400, 0, 180, 0)\n"
T_P = zyz2tr(np.array([0, 180, 0]) * DEG, [0.5, 0.1, 0.4])


def run(src: str, **kw: object) -> armkit.val.RunResult:
    r = armkit.val.run(src, **kw)  # type: ignore[arg-type]
    return r


def ok(src: str, **kw: object) -> armkit.val.RunResult:
    r = run(src, **kw)
    assert r.ok, r.error
    return r


def mm(T: np.ndarray) -> list[float]:
    return (np.asarray(T)[:3, 3] * 1e3).round(6).tolist()


# ------------------------------------------------------------------------------ locations
def test_trans_is_zyz_in_mm_and_degrees() -> None:
    r = ok("SET A = TRANS(100, 200, 300, 10, 20, 30)")
    assert np.allclose(r.locations["A"], zyz2tr(np.array([10, 20, 30]) * DEG,
                                                [0.1, 0.2, 0.3]), atol=1e-12)


def test_define_point_is_trans_and_missing_args_are_zero() -> None:
    r = ok("DEFINE P1 = POINT(1, 2, 3, 40, 50, 60)\nSET P2 = TRANS(1, 2, 3, 40, 50, 60)\n"
           "SET P3 = TRANS(7)")
    assert np.allclose(r.locations["P1"], r.locations["P2"])
    assert np.allclose(r.locations["P3"], transl([0.007, 0, 0]))


def test_shift_adds_world_offsets_and_keeps_orientation() -> None:
    r = ok(P_DEF + "SET Q = SHIFT(P BY 60, -80, 10)")
    Q = r.locations["Q"]
    assert mm(Q) == [560.0, 20.0, 410.0]
    assert np.allclose(Q[:3, :3], T_P[:3, :3])


def test_compound_is_a_dot_b_left_to_right() -> None:
    r = ok("SET A = TRANS(100, 0, 0, 90, 0, 0)\nSET B = TRANS(10, 0, 0)\nSET C = TRANS(0, 0, 5)\n"
           "SET AB = A:B\nSET ABC = A:B:C")
    A, B, C = (r.locations[k] for k in "ABC")
    assert np.allclose(r.locations["AB"], A @ B)
    assert mm(r.locations["AB"]) == [100.0, 10.0, 0.0]     # b expressed in a's frame
    assert np.allclose(r.locations["ABC"], A @ B @ C)


def test_inverse_and_null() -> None:
    r = ok("SET A = TRANS(1, 2, 3, 40, 50, 60)\nSET I = A:INVERSE(A)\nSET N = NULL")
    assert np.allclose(r.locations["I"], np.eye(4), atol=1e-12)
    assert np.array_equal(r.locations["N"], np.eye(4))


def test_frame_origin_x_axis_and_plane() -> None:
    r = ok("DEFINE P1 = POINT(100, 100, 0)\nDEFINE P2 = POINT(100, 200, 0)\n"
           "DEFINE P3 = POINT(0, 150, 0)\nDEFINE FRAME1 = FRAME(P1, P2, P3)")
    F = r.locations["FRAME1"]
    assert mm(F) == [100.0, 100.0, 0.0]
    assert np.allclose(F[:3, 0], [0, 1, 0]) and np.allclose(F[:3, 1], [-1, 0, 0])
    assert np.allclose(F[:3, 2], [0, 0, 1])


def test_frame_of_collinear_points_is_a_run_time_fault() -> None:
    r = run("DEFINE P1 = POINT(0, 0, 0)\nDEFINE P2 = POINT(1, 0, 0)\n"
            "DEFINE P3 = POINT(2, 0, 0)\nSET F = FRAME(P1, P2, P3)")
    assert not r.ok and r.error is not None
    assert (r.error.line, r.error.column) == (4, 9)
    assert "lie on one line" in r.error.reason


def test_precision_points_and_here() -> None:
    r = ok("SET #A = #PPOINT(10, 80, -80, 0, 10, 0)\nMOVE #A\nHERE #B\nHERE C")
    assert np.allclose(r.locations["#A"], np.array([10, 80, -80, 0, 10, 0]) * DEG)
    assert np.allclose(r.locations["#B"], r.locations["#A"])
    assert np.allclose(r.q, r.locations["#A"])
    assert np.allclose(r.locations["C"], PUMA.fk(r.q))


def test_precision_point_converts_to_a_transformation() -> None:
    r = ok("SET #A = #PPOINT(10, 80, -80, 0, 10, 0)\nSET T = #A")
    assert np.allclose(r.locations["T"], PUMA.fk(np.array([10, 80, -80, 0, 10, 0]) * DEG))


def test_compound_with_a_precision_point_at_run_time() -> None:
    r = run("SET #A = #PPOINT(10, 80, -80, 0, 10, 0)\nSET B = #A\nSET L = PATH(#A)\n"
            "SET F = NULL:L")
    assert not r.ok and "precision points cannot be expressed in a frame" in r.error.reason


# --------------------------------------------------------------------------------- motion
def test_move_reaches_the_location() -> None:
    r = ok(P_DEF + "MOVE P")
    assert np.allclose(r.pose, T_P, atol=1e-9)
    assert r.time > 0 and r.trajectory.q.shape[1] == 6


def test_appro_stops_back_along_the_locations_tool_z() -> None:
    T = zyz2tr(np.array([30, 150, 20]) * DEG, [0.45, 0.15, 0.35])
    o, a, t = 30, 150, 20
    r = ok(f"SET P = TRANS(450, 150, 350, {o}, {a}, {t})\nAPPRO P, 50")
    assert np.allclose(r.pose, T @ transl([0, 0, -0.05]), atol=1e-9)
    assert np.allclose(r.pose[:3, 3], T[:3, 3] - 0.05 * T[:3, 2], atol=1e-9)


def test_appros_ends_at_the_same_pose_in_a_straight_line() -> None:
    r = ok(P_DEF + "MOVE P\nAPPROS P, 80")
    assert np.allclose(r.pose, T_P @ transl([0, 0, -0.08]), atol=1e-6)


def test_depart_goes_back_along_the_current_tool_z() -> None:
    r = ok(P_DEF + "MOVE P\nDEPART 30")
    assert mm(r.pose) == pytest.approx([500.0, 100.0, 430.0], abs=1e-6)
    r = ok(P_DEF + "MOVE P\nDEPARTS 30")
    assert mm(r.pose) == pytest.approx([500.0, 100.0, 430.0], abs=1e-4)


def test_moves_is_a_straight_line() -> None:
    r = ok(P_DEF + "MOVE P\nSET Q = SHIFT(P BY -100, 50, 0)\nT0 = TIMER()\nMOVES Q")
    assert mm(r.pose) == pytest.approx([400.0, 150.0, 400.0], abs=1e-4)
    tr = r.trajectory
    line = tr.q[tr.t >= r.variables["T0"] - 1e-12]
    assert len(line) > 10
    # every sample of the last motion lies on the segment from P to Q
    P = np.array([0.5, 0.1, 0.4])
    Q = np.array([0.4, 0.15, 0.4])
    pts = np.asarray(PUMA.fk(line))[:, :3, 3]
    d = np.cross(pts - P, Q - P)
    assert np.max(np.linalg.norm(d, axis=1) / np.linalg.norm(Q - P)) < 1e-4   # 0.1 mm


def test_draw_and_the_notes_move_z() -> None:
    r = ok(P_DEF + "MOVE P\nDRAW 10, -20, 30")
    assert mm(r.pose) == pytest.approx([510.0, 80.0, 430.0], abs=1e-4)
    r = ok(P_DEF + "MOVE P\nMOVE Z(-50)")
    assert mm(r.pose) == pytest.approx([500.0, 100.0, 350.0], abs=1e-4)
    assert np.allclose(r.pose[:3, :3], T_P[:3, :3], atol=1e-6)
    r = ok(P_DEF + "MOVE P\nDRAW 10")
    assert mm(r.pose) == pytest.approx([510.0, 100.0, 400.0], abs=1e-4)


def test_move_via_passes_the_via_point() -> None:
    r = ok(P_DEF + "SET V = SHIFT(P BY 0, 0, 100)\nMOVE V\nHERE #V\nREADY\nMOVE P VIA V")
    assert np.allclose(r.pose, T_P, atol=1e-9)
    qv = r.locations["#V"]
    tail = r.trajectory.q[-400:]
    assert np.min(np.linalg.norm(tail - qv, axis=1)) < 0.02


def test_move_path_visits_every_point() -> None:
    r = ok(P_DEF + "SET Q = SHIFT(P BY 0, 100, 0)\nSET R = SHIFT(P BY -100, 0, 0)\n"
           "DEFINE PATH1 = PATH(P, Q, R)\nMOVE PATH1")
    moves = [e for e in r.log if e.message.startswith("move done")]
    assert len(moves) == 3
    assert mm(r.pose) == pytest.approx([400.0, 100.0, 400.0], abs=1e-6)


def test_move_route_in_a_frame() -> None:
    r = ok("DEFINE FRAME1 = TRANS(400, 0, 300)\n"
           "DEFINE ROUTE = PATH(TRANS(0, 0, 0, 0, 180, 0), TRANS(100, 50, 0, 0, 180, 0))\n"
           "MOVE ROUTE: FRAME1\nHERE A\nMOVE FRAME1:ROUTE\nHERE B")
    assert mm(r.locations["A"]) == pytest.approx([500.0, 50.0, 300.0], abs=1e-6)
    assert np.allclose(r.locations["A"], r.locations["B"], atol=1e-9)


def test_dmove_and_drive_are_joint_increments_in_degrees() -> None:
    r = ok("DMOVE (J1, 10)")
    assert np.allclose(r.q, READY + np.array([10, 0, 0, 0, 0, 0]) * DEG)
    r = ok("DMOVE (J1, J2, J3) (5, -10, 15)")
    assert np.allclose(r.q, READY + np.array([5, -10, 15, 0, 0, 0]) * DEG)
    r100 = ok("DRIVE 2, -10, 100")
    r50 = ok("DRIVE 2, -10, 50")
    assert np.allclose(r50.q, READY + np.array([0, -10, 0, 0, 0, 0]) * DEG)
    assert r50.time > 1.3 * r100.time


def test_ready_align_delay() -> None:
    r = ok("DMOVE (J1, J2) (20, -20)\nREADY")
    assert np.allclose(r.q, READY)
    r = ok("SET A = TRANS(450, 100, 350, 0, 170, 0)\nMOVE A\nALIGN")
    assert np.allclose(r.pose[:3, 2], [0, 0, -1], atol=1e-9)
    assert mm(r.pose) == pytest.approx([450.0, 100.0, 350.0], abs=1e-6)
    r = ok("DELAY 1.5")
    assert r.time == pytest.approx(1.5)


# -------------------------------------------------------------------- speed, configuration
def test_speed_percent_scales_joint_motion_time() -> None:
    # J1 alone, trapezoid: t = d / (f vmax) + vmax / amax (both limits scaled by f), in ticks
    d, v, a = 60 * DEG, PUMA.qd_max[0], PUMA.qdd_max[0]
    t100 = ok("DMOVE (J1, 60)").time
    t50 = ok("SPEED 50\nDMOVE (J1, 60)").time
    assert t100 == pytest.approx(math.ceil((d / v + v / a) / 0.01 - 1e-9) * 0.01)
    assert t50 == pytest.approx(math.ceil((d / (0.5 * v) + v / a) / 0.01 - 1e-9) * 0.01)
    assert ok("SPEED 50 ALWAYS\nDMOVE (J1, 60)").time == pytest.approx(t50)
    assert ok("DMOVE (J1, 60)", speed=50).time == pytest.approx(t50)   # monitor speed


def test_speed_mmps_and_ips_set_the_tool_speed() -> None:
    src = P_DEF + "MOVE P\nSPEED {}\nT0 = TIMER()\nDRAW 0, 0, 100\nDT = TIMER() - T0"
    slow = ok(src.format("50 MMPS")).variables["DT"]
    fast = ok(src.format("200 MMPS")).variables["DT"]
    assert slow >= 2.0 - 1e-9 and fast < slow / 2
    ips = ok(src.format("2 IPS")).variables["DT"]                   # 50.8 mm/s
    assert ips == pytest.approx(slow * 50 / 50.8, rel=0.05)


def test_speed_over_100_percent_faults_at_the_motion() -> None:
    r = run("SPEED 150\nDMOVE (J1, 10)")
    assert not r.ok and r.error.kind == "speed" and r.error.line == 2


def test_accel_slows_joint_motion() -> None:
    assert ok("ACCEL 25\nDMOVE (J1, 60)").time > ok("DMOVE (J1, 60)").time


def test_configuration_words_choose_the_ik_branch() -> None:
    src = "SET P = TRANS(300, 400, 300, 0, 180, 0)\n{}\nMOVE P"
    assert "LEFTY" in ok(src.format("LEFTY")).config
    assert "RIGHTY" in ok(src.format("RIGHTY")).config
    r = ok(src.format("LEFTY\nRIGHTY"))            # a later word replaces its pair
    assert "RIGHTY" in r.config
    r = run(src.format("BELOW"))                   # no elbow-down solution within limits
    assert not r.ok and r.error.kind == "joint_limit" and "BELOW" in r.error.reason


def test_straight_line_cannot_change_configuration() -> None:
    r = run("SET P = TRANS(300, 400, 300, 0, 180, 0)\nMOVE P\nLEFTY\nDRAW 0, 0, 10")
    assert not r.ok and r.error.kind == "config" and r.error.line == 4


def test_tool_and_base() -> None:
    r = ok("TOOL TRANS(0, 0, 100)")
    assert np.allclose(r.pose, PUMA.fk(READY) @ transl([0, 0, 0.1]))
    r = ok("BASE 0, 0, 100")
    assert np.allclose(r.pose, transl([0, 0, 0.1]) @ PUMA.fk(READY))
    r = ok("BASE 0, 0, 0, 90")
    assert np.allclose(r.pose[:3, 3], [-PUMA.fk(READY)[1, 3], PUMA.fk(READY)[0, 3],
                                       PUMA.fk(READY)[2, 3]])
    r = ok("TOOL TRANS(0, 0, 100)\nTOOL")
    assert np.allclose(r.pose, PUMA.fk(READY))


# ---------------------------------------------------------------------------- end effector
def test_open_close_wait_for_the_next_motion_immediate_ones_do_not() -> None:
    r = ok("CLOSE")
    assert r.gripper.open
    r = ok("CLOSE\nDMOVE (J1, 1)")
    assert not r.gripper.open
    r = ok("CLOSEI")
    assert not r.gripper.open and r.time == pytest.approx(0.2)
    r = ok("CLOSEI\nOPEN")
    assert not r.gripper.open
    r = ok("CLOSEI\nOPENI")
    assert r.gripper.open


def test_close_to_a_gap_or_with_a_force() -> None:
    r = ok("CLOSEI 50 MM")
    assert r.gripper.gap_m == pytest.approx(0.05)
    r = ok("CLOSEI 5 LB")
    assert r.gripper.force_n == pytest.approx(5 * 4.4482216152605)


def test_grasp_branches_when_nothing_is_gripped() -> None:
    r = ok("GRASP 10, 20\nX = 1\nHALT\n20 X = 2")
    assert r.variables["X"] == 2


def test_center_relax_operate() -> None:
    r = ok("CENTER")
    assert not r.gripper.open and r.time == pytest.approx(0.4)
    r = ok("CLOSEI\nRELAX")
    assert r.gripper.relaxed and r.gripper.force_n == 0
    r = ok("OPERATE TOOL (SPEED 300 RPM)")
    assert r.gripper.tool_rpm == 300


# ---------------------------------------------------------------------------------- signals
def test_signal_forms() -> None:
    r = ok("SIGNAL 3, -4\nSIGNAL 8, ON\nSIGNAL 9, ON\nSIGNAL 9, OFF")
    assert r.outputs == {3: True, 4: False, 8: True, 9: False}


def test_signals_drive_the_cells_gripper() -> None:
    r = ok("SIGNAL 6")
    assert not r.gripper.open
    r = ok("SIGNAL 6\nSIGNAL 5")
    assert r.gripper.open


CELL = {"inputs": {12: [{"at": 2.0, "on": True}, {"at": 3.0, "on": False}]},
        "wait_timeout": 10}


def test_wait_forms() -> None:
    assert ok("WAIT 12", cell=CELL).time == pytest.approx(2.0)
    assert ok("WAIT 12, ON", cell=CELL).time == pytest.approx(2.0)
    assert ok("WAIT 12\nWAIT 12, OFF", cell=CELL).time == pytest.approx(3.0)
    assert ok("WAIT 12\nWAIT -12", cell=CELL).time == pytest.approx(3.0)
    assert ok("WAIT SIG(12)", cell=CELL).time == pytest.approx(2.0)
    assert ok("WAIT TIMER() >= 1.5", cell=CELL).time == pytest.approx(1.5, abs=0.011)


def test_wait_that_never_comes_times_out_in_simulated_time() -> None:
    r = run("DMOVE (J1, 10)\nWAIT 7", cell=CELL)
    assert not r.ok and r.error.kind == "timeout" and r.error.line == 2
    assert "input 7" in r.error.reason
    assert np.allclose(r.q[0], 10 * DEG)                   # the result up to the fault
    r = run("WAIT N > 1\n", cell=CELL) if False else run("N = 0\nWAIT N > 1", cell=CELL)
    assert not r.ok and r.error.kind == "timeout" and r.time == pytest.approx(10, abs=0.02)


def test_react_calls_its_program_between_instructions() -> None:
    src = (".PROGRAM M\nREACT 12, ALARM\nDELAY 5\nX = X + 10\n.END\n"
           ".PROGRAM ALARM\nX = 1\nTYPE 'alarm'\n.END")
    r = ok(src, cell=CELL)
    assert r.variables["X"] == 11
    assert r.typed[0][0] == pytest.approx(2.0) and r.typed[0][2] == "alarm"


def test_react_interrupts_a_wait_then_waits_again() -> None:
    src = (".PROGRAM M\nN = 0\nREACT 12, COUNT\nWAIT 13\n.END\n"
           ".PROGRAM COUNT\nN = N + 1\n.END")
    cell = {"inputs": {12: [{"at": 1.0, "on": True}], 13: [{"at": 4.0, "on": True}]}}
    r = ok(src, cell=cell)
    assert r.variables["N"] == 1 and r.time == pytest.approx(4.0)


def test_reacti_stops_the_motion_react_does_not() -> None:
    prog = (".PROGRAM M\n{} 12, STOPPER\nDMOVE (J1, 150)\nHERE #END\n.END\n"
            ".PROGRAM STOPPER\nHERE #STOP\n.END")
    cell = {"inputs": {12: [{"at": 0.5, "on": True}]}}
    full = ok(prog.format("REACT"), cell=cell)
    cut = ok(prog.format("REACTI"), cell=cell)
    assert np.isclose(full.q[0], 150 * DEG)
    assert cut.q[0] < 100 * DEG and np.allclose(cut.locations["#STOP"], cut.q)
    assert cut.time == pytest.approx(0.5, abs=0.011)


def test_ignore_cancels_a_react() -> None:
    src = ".PROGRAM M\nX = 0\nREACT 12, S\nIGNORE 12\nDELAY 3\n.END\n.PROGRAM S\nX = 1\n.END"
    assert ok(src, cell=CELL).variables["X"] == 0


def test_ifsig() -> None:
    src = "DELAY {}\nX = 0\nIFSIG 12, -13 THEN 10\nHALT\n10 X = 1"
    assert ok(src.format(2.5), cell=CELL).variables["X"] == 1
    assert ok(src.format(0.5), cell=CELL).variables["X"] == 0


# ------------------------------------------------------------------------- program control
def test_goto_if_then_label() -> None:
    r = ok("N = 0\n10 N = N + 1\nIF N < 5 THEN 10\nIF N == 5 GOTO DONE\nN = 100\nDONE: NOP")
    assert r.variables["N"] == 5


def test_block_if_else() -> None:
    src = "X = {}\nIF X > 1 THEN\n  Y = 1\nELSE\n  Y = 2\nEND"
    assert ok(src.format(3)).variables["Y"] == 1
    assert ok(src.format(0)).variables["Y"] == 2


def test_do_until_runs_at_least_once_and_while() -> None:
    r = ok("N = 10\nDO\n  N = N + 1\nUNTIL N > 3")
    assert r.variables["N"] == 11
    r = ok("N = 10\nWHILE N < 3 DO\n  N = N + 1\nEND")
    assert r.variables["N"] == 10
    r = ok("N = 0\nWHILE N < 3\n  N = N + 1\nEND")
    assert r.variables["N"] == 3


def test_for_loops_with_steps() -> None:
    r = ok("S = 0\nFOR I = 1 TO 10\n  S = S + I\nEND")
    assert r.variables["S"] == 55 and r.variables["I"] == 11
    r = ok("S = 0\nFOR I = 10 TO 1 STEP -3\n  S = S + I\nEND")
    assert r.variables["S"] == 10 + 7 + 4 + 1
    r = ok("S = 0\nFOR I = 1 TO 0\n  S = 1\nEND")
    assert r.variables["S"] == 0


def test_call_gosub_return() -> None:
    src = (".PROGRAM M\nN = 0\nCALL SUB\nGOSUB 50\nTYPE N\nHALT\n50 N = N * 10\nRETURN\n.END\n"
           ".PROGRAM SUB\nN = N + 2\nRETURN\nN = 99\n.END")
    r = ok(src)
    assert r.variables["N"] == 20 and r.typed[0][2] == "20"


def test_branch_runs_in_order_and_by_name() -> None:
    src = ("N = 0\nBRANCH ONE\n  N = N + 1\nEND BRANCH\nBRANCH TWO\n  N = N * 10\n"
           "END BRANCH\nCALL ONE\nCALL TWO\nCALL ONE")
    assert ok(src).variables["N"] == ((1 * 10) + 1) * 10 + 1


def test_seti_assignment_arithmetic_functions() -> None:
    r = ok("SETI A = 7.9\nSETI B = -7.9\nC = 2 ^ 10 MOD 1000\nD = SIN(30) + COS(60)\n"
           "E = SQRT(16) + ABS(-2) + INT(3.7)\nF = ATAN2(1, 1)\nG = MAX(1, 5, 3) - MIN(4, 2)\n"
           "H = (1 < 2) + (2 <> 2) + (3 >= 3) AND NOT 0\nSET P = TRANS(10, 20, 30)\n"
           "K = DX(P) + DY(P) + DZ(P)\nL = DISTANCE(P, NULL)")
    v = r.variables
    assert (v["A"], v["B"], v["C"]) == (7, -7, 24)
    assert v["D"] == pytest.approx(1.0) and v["E"] == 9 and v["F"] == pytest.approx(45)
    assert v["G"] == 3 and v["H"] == 1 and v["K"] == pytest.approx(60)
    assert v["L"] == pytest.approx(math.sqrt(100 + 400 + 900))


def test_type_joins_its_items() -> None:
    r = ok('N = 3\nTYPE "count ", N, " of ", 12.5')
    assert r.typed == [(0.0, 2, "count 3 of 12.5")]
    assert any("count 3 of 12.5" in e.message for e in r.log)


def test_pause_and_proceed() -> None:
    s = Session()
    s.load("X = 1\nPAUSE\nX = 2")
    r = s.execute()
    assert r.ok and r.status == Status.PAUSED and r.variables["X"] == 1
    r = s.proceed()
    assert r.status == Status.COMPLETED and r.variables["X"] == 2


def test_stop_ends_a_cycle_halt_ends_all() -> None:
    r = ok("N = N + 1\nSTOP\nN = 100", cycles=3) if False else None
    s = Session()
    s.reals["N"] = 0
    s.load("N = N + 1\nSTOP\nN = 100")
    assert s.execute(cycles=3).variables["N"] == 3
    s.load("N = N + 1\nHALT")
    assert s.execute(cycles=3).variables["N"] == 4
    del r


# ---------------------------------------------------------------------------------- faults
def test_fault_keeps_the_result_up_to_it() -> None:
    r = run("DMOVE (J1, 10)\nSET FAR = TRANS(3000, 0, 0)\nMOVE FAR\nDMOVE (J1, 10)")
    assert not r.ok and r.status == Status.FAULT
    assert (r.error.line, r.error.column) == (3, 1) and r.error.kind == "unreachable"
    assert np.allclose(r.q[0], 10 * DEG) and r.time > 0
    with pytest.raises(RunFailedError, match="line 3, col 1"):
        r.raise_if_failed()


def test_floor_collision_is_checked_before_moving() -> None:
    r = run("SET LOW = TRANS(500, 0, -50, 0, 180, 0)\nMOVE LOW")
    assert not r.ok and r.error.kind in ("floor", "unreachable")
    assert np.allclose(r.q, READY)


def test_runaway_loop_hits_the_instruction_budget() -> None:
    r = run("10 GOTO 10", max_instructions=5000)
    assert not r.ok and "instruction budget of 5000 exceeded" in r.error.reason
    assert r.instructions == 5000    # exactly the budget ran; the 5001st was refused


def test_runaway_delays_hit_the_time_budget() -> None:
    r = run("10 DELAY 1\nGOTO 10", max_time=5)
    assert not r.ok and r.error.kind == "time_budget" and r.error.line == 1


def test_run_time_arithmetic_errors() -> None:
    for src, msg, col in [("X = 0\nY = 1 / X", "division by zero", 5),
                          ("X = -1\nY = SQRT(X)", "SQRT of a negative number", 5),
                          ("X = 0\nY = 5 MOD X", "MOD by zero", 5),
                          ("X = 10\nY = X ^ 1000", "overflow", 5),
                          ("X = -8\nY = X ^ 0.5", "no real value", 5)]:
        r = run(src)
        assert not r.ok and msg in r.error.reason, (src, r.error)
        assert (r.error.line, r.error.column) == (2, col)


def test_undefined_at_run_time_is_a_fault_not_a_crash() -> None:
    # defined only on a branch that is not taken
    r = run("IF 0 THEN 10\nGOTO 20\n10 X = 1\n20 TYPE X")
    assert not r.ok and "variable X has no value yet" in r.error.reason
    assert (r.error.line, r.error.column) == (4, 9)


def test_absurd_targets_and_overflow_are_faults_with_positions() -> None:
    r = run("DRAW 1e300")
    assert not r.ok and r.error.kind == "unreachable" and "cannot be reached" in r.error.reason
    r = ok("X = 1e300\nSET P = TRANS(X, X, X)\nY = DISTANCE(P, NULL)")
    assert r.variables["Y"] == pytest.approx(math.sqrt(3) * 1e300)
    r = run("X = 1e300\nSET P = TRANS(X, X, X)\nY = DISTANCE(P, NULL) * 1e10")
    assert not r.ok and "not a finite number" in r.error.reason
    assert (r.error.line, r.error.column) == (3, 5)
    r = run("X = 1e200 * 1e200")
    assert not r.ok and "not a finite number" in r.error.reason


def test_session_programs_can_call_earlier_loaded_ones() -> None:
    s = Session()
    s.load(".PROGRAM TWICE\nN = N * 2\n.END")
    s.load("N = 3\nCALL TWICE\nCALL TWICE")
    assert s.execute().variables["N"] == 12
    assert s.execute("TWICE").variables["N"] == 24

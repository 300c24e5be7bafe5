"""The meaning of every AML statement, each on its own (PUMA 560, empty cell unless said)."""
from __future__ import annotations

import math

import numpy as np
import pytest

from armkit import aml
from armkit.models import get
from armkit.spatial import rpy2r
from armkit.program import isa
from armkit.program.machine import Machine

PUMA = get("puma560")
READY_DEG = np.degrees(PUMA.poses["ready"])


def run(src: str, **kw: object) -> aml.RunResult:
    r = aml.run(src, **kw)  # type: ignore[arg-type]
    assert r.ok, r.error
    return r


# ----------------------------------------------------------------------- values
def test_variables_and_aggregate_arithmetic() -> None:
    r = run("P: NEW <1, 2, 3> + <10, 20, 30>;\nQ: NEW P * 2;\nS: NEW P(2) + Q(3);\n"
            "N: NEW -(2 ** 3) / 4;\nP = P - <1, 1, 1>;")
    v = r.variables
    assert [v["P[1]"], v["P[2]"], v["P[3]"]] == [10.0, 21.0, 32.0]
    assert [v["Q[1]"], v["Q[2]"], v["Q[3]"]] == [22.0, 44.0, 66.0]
    assert v["S"] == 88.0 and v["N"] == -2.0


def test_nested_aggregates_and_indexing() -> None:
    r = run("D: NEW <<1, 2>, <3, <4, 5>>>;\nX: NEW D(2, 2, 1);\nY: NEW D(1);\n"
            "D = <<D(1, 2), D(1, 1)>, D(2)>;")          # a swap that reads what it writes
    v = r.variables
    assert v["X"] == 4.0 and (v["Y[1]"], v["Y[2]"]) == (1.0, 2.0)
    assert (v["D[1][1]"], v["D[1][2]"]) == (2.0, 1.0)


def test_numeric_functions_in_degrees() -> None:
    r = run("A: NEW SIN(30) + COS(60);\nB: NEW SQRT(16) + ABS(-2) + INT(2.7);\n"
            "C: NEW ATAN2(1, 1);\nD: NEW MAX(1, 5, 3) - MIN(4, 2);\nE: NEW PI;")
    v = r.variables
    assert v["A"] == pytest.approx(1.0) and v["B"] == 8.0 and v["C"] == pytest.approx(45.0)
    assert v["D"] == 3.0 and v["E"] == pytest.approx(math.pi)


def test_strings_compare_and_display() -> None:
    r = run("S: NEW 'NO HOLE';\nIF S EQ 'NO HOLE' THEN DISPLAY('yes ', 1, 2) ELSE "
            "DISPLAY('no');\nIF S NE 'PART' THEN DISPLAY(S, '!');")
    assert [t for _, _, t in r.typed] == ["yes 1 2", "NO HOLE !"]
    assert r.typed[0][1] == 2
    assert not any("S" == k.lstrip("%") for k in r.variables)   # strings are hidden


# ----------------------------------------------------------------------- frames
def test_frame_euler_rot_order_is_rz_ry_rx() -> None:
    r = run("F: NEW FRAME(<100, 200, 300>, EULER ROT(<10, 20, 30>));\n"
            "G: NEW FRAME<<100, 200, 300>> EULER ROT(<10, 20, 30>);\n"
            "H: NEW <<100, 200, 300>> EULER ROT(<10, 20, 30>);\n"
            "K: NEW FRAME(<<100, 200, 300>>, <10, 20, 30>);\n"
            "R: NEW EULER ROT(<0, 0, 90>);")
    F = r.locations["F"]
    assert np.allclose(F[:3, :3], rpy2r(np.radians([10, 20, 30])), atol=1e-12)
    assert np.allclose(F[:3, 3], [0.1, 0.2, 0.3])
    for k in "GHK":
        assert np.allclose(r.locations[k], F, atol=1e-12)
    R = r.locations["R"]
    assert np.allclose(R[:3, 0], [0, 1, 0], atol=1e-12) and np.allclose(R[:3, 3], 0)


def test_dot_composes_left_to_right_and_inverse() -> None:
    r = run("A: NEW FRAME(<100, 0, 0>, EULER ROT(<0, 0, 90>));\nB: NEW FRAME(<10, 0, 0>);\n"
            "C: NEW DOT(A, B);\nD: NEW DOT(A, <10, 0, 0>, B);\nE: NEW DOT(A, INVERSE(A));\n"
            "P: NEW XYZ(C);")
    L = r.locations
    assert np.allclose(L["C"], L["A"] @ L["B"])
    assert np.allclose(L["C"][:3, 3], [0.1, 0.01, 0.0])            # b in a's frame
    assert np.allclose(L["D"][:3, 3], [0.1, 0.02, 0.0])
    assert np.allclose(L["E"], np.eye(4), atol=1e-12)
    assert [round(r.variables[f"P[{i}]"], 9) for i in (1, 2, 3)] == [100.0, 10.0, 0.0]


def test_cell_location_is_a_frame() -> None:
    cell = {"locations": {"P": [600, 0, 300, 0, 180, 0]}}
    r = run("MOVE(P);\nQ: NEW DOT(P, <0, 0, -50>);\nMOVE(Q);", cell=cell)
    assert np.allclose(r.pose[:3, 3], [0.6, 0.0, 0.35], atol=1e-7)
    assert np.allclose(r.pose[:3, 2], [0, 0, -1], atol=1e-7)


# ----------------------------------------------------------------------- motion
def test_move_joints_absolute_others_stay() -> None:
    r = run("MOVE(<J1, J3>, <10, -20>);\nMOVE(2, 80);")
    want = READY_DEG.copy()
    want[[0, 2]] = [10, -20]
    want[1] = 80
    assert np.allclose(np.degrees(r.q), want, atol=1e-9)


def test_dmove_joint_increments() -> None:
    r = run("DMOVE(J1, 5);\nDMOVE(<J1, J2>, <5, -10>);\nDMOVE(<6>, <30>);")
    want = READY_DEG.copy()
    want[0] += 10
    want[1] -= 10
    want[5] += 30
    assert np.allclose(np.degrees(r.q), want, atol=1e-9)


def test_move_world_axes_is_a_straight_line_keeping_orientation() -> None:
    r = run("MOVE(FRAME(<600, 0, 300>, EULER ROT(<180, 0, 0>)));\n"
            "MOVE(<X, Y, Z>, <550, 100, 350>);\nP: NEW QPOSITION(<X, Y, Z>);")
    assert np.allclose(r.pose[:3, 3], [0.55, 0.1, 0.35], atol=1e-7)
    assert np.allclose(r.pose[:3, :3], rpy2r(np.radians([180, 0, 0])), atol=1e-7)
    assert [round(r.variables[f"P[{i}]"], 6) for i in (1, 2, 3)] == [550.0, 100.0, 350.0]
    # the samples of the second motion lie on the segment
    n0 = len(run("MOVE(FRAME(<600, 0, 300>, EULER ROT(<180, 0, 0>)));").trajectory)
    P = PUMA.fk(r.trajectory.q[n0:])[:, :3, 3]
    a, b = np.array([0.6, 0, 0.3]), np.array([0.55, 0.1, 0.35])
    d = np.linalg.norm(np.cross(P - a, b - a), axis=1) / np.linalg.norm(b - a)
    assert len(P) > 20 and d.max() < 2e-4


def test_dmove_z_and_single_axis_move() -> None:
    r = run("MOVE(FRAME(<600, 0, 300>, EULER ROT(<180, 0, 0>)));\nDMOVE(Z, -50);\n"
            "MOVE(X, 580);")
    assert np.allclose(r.pose[:3, 3], [0.58, 0.0, 0.25], atol=1e-7)


def test_gripper_opening_and_increment() -> None:
    r = run("MOVE(GRIPPER, 30);\nA: NEW QPOSITION(GRIPPER);\nDMOVE(GRIPPER, 10);\n"
            "B: NEW QPOSITION(JAW);")
    assert r.variables["A"] == pytest.approx(30.0) and r.variables["B"] == pytest.approx(40.0)
    assert r.gripper.gap_m == pytest.approx(0.04)
    # 80 -> 30 mm at a full stroke per 0.2 s: 12.5 ticks -> 13; 30 -> 40 mm: 2.5 -> 3
    assert r.time == pytest.approx(0.13 + 0.03, abs=1e-9)


def test_delay_and_speed() -> None:
    assert run("DELAY(0.5);").time == pytest.approx(0.5)
    fast = run("DMOVE(J1, 60);").time
    slow = run("SPEED(50);\nDMOVE(J1, 60);").time
    assert slow > 1.4 * fast


def test_qposition_of_joints() -> None:
    r = run("MOVE(J2, 70);\nA: NEW QPOSITION(J2);\nB: NEW QPOSITION(<J1, J2>);")
    assert r.variables["A"] == pytest.approx(70.0)
    assert r.variables["B[2]"] == pytest.approx(70.0)
    assert r.variables["B[1]"] == pytest.approx(READY_DEG[0])


# ------------------------------------------------------------------ program control
def test_if_else_while_repeat() -> None:
    r = run("N: NEW 0;\nWHILE N LT 5 DO N = N + 1;\nM: NEW 10;\n"
            "REPEAT M = M - 3; UNTIL M LE 0;\nIF N EQ 5 AND M EQ -2 THEN A: NEW 1 ELSE A = 2;\n"
            "IF N GT 5 OR NOT 1 THEN B: NEW 1 ELSE B = 2;\n"
            "C: NEW IF N GE 5 THEN 7 ELSE 8;")
    v = r.variables
    assert (v["N"], v["M"], v["A"], v["B"], v["C"]) == (5.0, -2.0, 1.0, 2.0, 7.0)


def test_subroutine_arguments_return_and_recursion() -> None:
    r = run("FACT: SUBR(N);\n  IF N LE 1 THEN RETURN(1);\n  RETURN(N * FACT(N - 1));\nEND;\n"
            "SWAP: SUBR(P);\n  RETURN(<P(2), P(1)>);\nEND;\n"
            "X: NEW FACT(5);\nY: NEW SWAP(<1, 2>);\nZ: NEW FACT(3) + FACT(4);")
    v = r.variables
    assert v["X"] == 120.0 and (v["Y[1]"], v["Y[2]"]) == (2.0, 1.0) and v["Z"] == 30.0
    assert not [k for k in v if "FACT" in k or "SWAP" in k]     # locals are gone


def test_locals_globals_and_plain_return() -> None:
    r = run("G: NEW 1;\nBUMP: SUBR(K);\n  L: NEW K * 2;\n  G = G + L;\n  RETURN;\n"
            "  G = 1000;\nEND;\nBUMP(3);\nBUMP(4);\nL: NEW 5;")
    assert r.variables["G"] == 15.0 and r.variables["L"] == 5.0


def test_subroutine_with_frames_and_monitors() -> None:
    r = run("UP: SUBR(F, D);\n  RETURN(DOT(FRAME(<0, 0, D>), F));\nEND;\n"
            "TRIPPED: SUBR(M);\n  RETURN(QMONITOR(M));\nEND;\n"
            "A: NEW UP(FRAME(<1, 2, 3>), 10);\nM: NEW MONITOR(<SLP>, 1, 0, 5);\n"
            "T: NEW TRIPPED(M);")
    assert np.allclose(r.locations["A"][:3, 3], [0.001, 0.002, 0.013])
    assert r.variables["T"] == 0.0


def test_apply_calls_a_subroutine_with_an_aggregate() -> None:
    r = run("ADD: SUBR(A, B);\n  RETURN(A + B);\nEND;\nX: NEW APPLY($ADD, <2, 3>);\n"
            "Y: NEW APPLY($MAX, <2, 9, 3>);")
    assert r.variables["X"] == 5.0 and r.variables["Y"] == 9.0


def test_return_at_top_level_ends_the_program() -> None:
    r = run("DMOVE(J1, 5);\nRETURN;\nDMOVE(J1, 5);")
    assert math.degrees(r.q[0]) == pytest.approx(READY_DEG[0] + 5)


# ------------------------------------------------------------------ one engine
def test_compiles_to_the_val_instruction_set_and_runs_on_its_machine() -> None:
    from armkit.controller import Controller

    src = "N: NEW 2;\nF: SUBR(A);\n  RETURN(A * 10);\nEND;\nDMOVE(J1, F(N));"
    unit = aml.check(src)
    assert isinstance(unit, isa.Unit) and set(unit.routines) == {"MAIN", "F"}
    assert all(isinstance(i, isa.Instr) for r in unit.routines.values() for i in r.code)
    ctl = Controller(PUMA)
    out = Machine(ctl, unit).run()
    assert out.status.value == "completed"
    assert math.degrees(ctl.q[0]) == pytest.approx(READY_DEG[0] + 20)
    assert np.allclose(ctl.q, aml.run(src).q)


def test_the_notes_statements_as_printed() -> None:
    """Lecture 7's table of AML statements, in armkit's spelling, does what it says."""
    r = run("BASE: NEW FRAME<<500, 0, 300>> EULER ROT(<180, 0, 0>);\n"
            "FEATURE: NEW DOT(BASE, <<0, 0, 20>> EULER ROT(<0, 0, 90>));\n"
            "MOVE(<J1, J2>, <10, 80>);\n"
            "MOVE(GRIPPER, 30);\n"
            "X: NEW 1; O: NEW 0; R: NEW 5;\n"
            "Fmons = MONITOR(<SLP, SRP>, X, O, R);\n"
            "MOVE(GRIPPER, 0, Fmons);\nT: NEW QMONITOR(Fmons);")
    B, F = r.locations["BASE"], r.locations["FEATURE"]
    assert np.allclose(B[:3, 3], [0.5, 0, 0.3]) and np.allclose(B[:3, 2], [0, 0, -1])
    Tf = np.eye(4)
    Tf[:3, :3] = rpy2r(np.radians([0, 0, 90]))
    Tf[2, 3] = 0.02
    assert np.allclose(F, B @ Tf, atol=1e-12)
    assert np.allclose(np.degrees(r.q[:2]), [10, 80])
    assert r.variables["T"] == 0.0 and r.gripper.gap_m == 0.0     # nothing to pinch

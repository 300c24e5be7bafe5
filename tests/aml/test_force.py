"""Force sensing: the spring model, monitors, guarded motions, the cell's force section."""
from __future__ import annotations

import numpy as np
import pytest
import yaml

from armkit import aml
from armkit.controller import Controller, load_cell
from armkit.controller.force import SENSORS, ForceSpec, Monitor, Sensors
from armkit.errors import CellError
from armkit.models import get

PUMA = get("puma560")
# a 30 mm box right at the ready pose's tool point (20, -150, 1535) mm, tool z up
BOX = {"parts": [{"name": "box", "at": [20, -150, 1535, 0, 0, 0], "size": [30, 30, 30]}]}
DOWN_AT_300 = "MOVE(FRAME(<600, 0, 300>, EULER ROT(<180, 0, 0>)));\n"


def block(top: float = 250.0, holes: list | None = None) -> dict:
    f = {"tip_stiffness": 10, "surfaces": [{"name": "b", "at": [600, 0, top],
                                             "size": [200, 200, top]}]}
    if holes:
        f["holes"] = holes
    return {"force": f}


def run(src: str, **kw: object) -> aml.RunResult:
    r = aml.run(src, **kw)  # type: ignore[arg-type]
    assert r.ok, r.error
    return r


# ------------------------------------------------------------------ pinch
def test_pinch_force_rises_when_the_fingers_meet_a_part() -> None:
    # default gripper: 80 mm, full stroke 0.2 s (4 mm a tick), 100 N; k_pinch 5 N/mm
    r = run("MOVE(GRIPPER, 0);\nG: NEW QPOSITION(GRIPPER);\nF: NEW QFORCE(<SLP, SRP>);",
            cell=BOX)
    assert r.gripper.holding == "box"
    assert r.variables["F[1]"] == r.variables["F[2]"] == pytest.approx(100.0)  # force limit
    assert r.variables["G"] == pytest.approx(30 - 100 / 5)                     # stalled
    assert r.time == pytest.approx(0.18)             # 80 -> 10 mm: 17.5 ticks -> 18


def test_no_part_no_pinch_force() -> None:
    r = run("MOVE(GRIPPER, 0);\nG: NEW QPOSITION(GRIPPER);\nF: NEW QFORCE(SLP);")
    assert r.variables == {"G": 0.0, "F": 0.0} and r.gripper.holding is None


def test_guarded_close_stops_at_the_sample_where_the_force_crosses() -> None:
    r = run("M: NEW MONITOR(<SLP, SRP>, 1, 0, 12);\nMOVE(GRIPPER, 0, M);\n"
            "T: NEW QMONITOR(M);\nG: NEW QPOSITION(GRIPPER);\nF: NEW QFORCE(SLP);", cell=BOX)
    v = r.variables
    # fingers at 80 - 4k mm: 28 mm gives 10 N (below 12), 24 mm gives 30 N: stop there
    assert v["T"] == 1.0 and v["G"] == pytest.approx(24.0) and v["F"] == pytest.approx(30.0)
    assert r.time == pytest.approx(0.14) and r.gripper.holding == "box"
    assert any("monitor tripped" in e.message and "SLP 30 N" in e.message for e in r.log)


def test_guarded_close_on_nothing_does_not_trip() -> None:
    r = run("M: NEW MONITOR(<SLP, SRP>, 1, 0, 12);\nMOVE(GRIPPER, 0, M);\n"
            "T: NEW QMONITOR(M);\nG: NEW QPOSITION(GRIPPER);")
    assert r.variables == {"T": 0.0, "G": 0.0}


def test_opening_releases_and_less_squeeze_keeps_the_part() -> None:
    r = run("MOVE(GRIPPER, 0);\nMOVE(GRIPPER, 25);\nF: NEW QFORCE(SLP);", cell=BOX)
    assert r.gripper.holding == "box" and r.variables["F"] == pytest.approx(25.0)
    r = run("MOVE(GRIPPER, 0);\nMOVE(GRIPPER, 40);\nF: NEW QFORCE(SLP);", cell=BOX)
    assert r.gripper.holding is None and r.variables["F"] == 0.0
    assert r.gripper.gap_m == pytest.approx(0.04) and not r.parts["box"].held


# ------------------------------------------------------------------ tip
def test_tip_force_is_a_spring_on_the_surface() -> None:
    r = run(DOWN_AT_300 + "A: NEW QFORCE(SLT);\nDMOVE(Z, -52);\nB: NEW QFORCE(<SLT, SRT>);",
            cell=block())
    v = r.variables
    assert v["A"] == 0.0
    assert v["B[1]"] == pytest.approx(10.0, abs=1e-4) and v["B[2]"] == pytest.approx(10.0, abs=1e-4)


def test_guarded_motion_stops_where_the_tip_force_crosses() -> None:
    cell = block()
    n0 = len(run(DOWN_AT_300, cell=cell).trajectory)
    r = run(DOWN_AT_300 + "M: NEW MONITOR(<SLT, SRT>, 1, 0, 5);\nDMOVE(Z, -100, M);\n"
            "T: NEW QMONITOR(M);\nZ: NEW QPOSITION(Z);", cell=cell)
    assert r.variables["T"] == 1.0
    ctl = Controller(PUMA, cell)
    s = Sensors(ctl)
    tip = s.tip_forces(PUMA.fk(r.trajectory.q[n0:])) / 2        # each finger's share
    assert tip[-1] > 5.0 and tip[-2] <= 5.0 and (tip[:-1] <= 5.0).all()
    assert 240.0 < r.variables["Z"] < 249.0                       # past 1 mm, one tick
    assert float(np.abs(r.trajectory.qd[-1]).max()) == 0.0        # stopped at rest
    assert any("stopped by a force monitor" in e.message for e in r.log)


def test_unguarded_motion_does_not_stop() -> None:
    r = run(DOWN_AT_300 + "DMOVE(Z, -55);\nZ: NEW QPOSITION(Z);", cell=block())
    assert r.variables["Z"] == pytest.approx(245.0)


def test_a_hole_lets_the_probe_down_to_its_bottom() -> None:
    cell = block(holes=[{"at": [600, 0, 250], "diameter": 22, "depth": 40}])
    r = run(DOWN_AT_300 + "DMOVE(Z, -89);\nA: NEW QFORCE(SLT);\nDMOVE(Z, -2);\n"
            "B: NEW QFORCE(SLT);", cell=cell)
    assert r.variables["A"] == 0.0                  # 1 mm above the bottom (z 210)
    assert r.variables["B"] == pytest.approx(5.0, abs=1e-4)   # 1 mm into the bottom


def test_a_carried_peg_is_the_probe() -> None:
    holed = load_cell(block(holes=[{"at": [600, 0, 250], "diameter": 22, "depth": 40}]))
    spec = ForceSpec(1e4, 5e3, holed.force.surfaces, holed.force.holes)
    cell = {"parts": [{"name": "peg", "at": [600, 0, 300, 0, 180, 0], "size": [20, 20, 60]}]}
    ctl = Controller(PUMA, cell)
    ctl.move(load_cell(cell).parts[0].pose)
    ctl.close_gripper(True)
    assert ctl.gripper.holding == "peg"
    s = Sensors(ctl)
    s.spec = spec
    T = ctl.pose.copy()
    poses = np.repeat(T[None], 3, axis=0)
    poses[0, 2, 3] = 0.279              # peg bottom at 249 mm, in the hole's mouth: free
    poses[1, 2, 3] = 0.239              # bottom at 209 mm: 1 mm into the hole's bottom
    poses[2, :2, 3] = [0.6, 0.005]      # 5 mm off the axis: 5 + 10 > 11: on the top face
    poses[2, 2, 3] = 0.279
    assert np.allclose(s.tip_forces(poses), [0.0, 10.0, 10.0])


# ------------------------------------------------------------------ monitors
def test_monitor_tripped_before_the_motion_skips_it() -> None:
    r = run("MOVE(GRIPPER, 0);\nM: NEW MONITOR(<SLP>, 1, 0, 50);\nDMOVE(J1, 30, M);\n"
            "T: NEW QMONITOR(M);", cell=BOX)
    assert r.variables["T"] == 1.0
    assert np.allclose(r.q, PUMA.poses["ready"])


def test_monitor_test_2_trips_inside_the_range_and_aggregates_of_monitors() -> None:
    r = run("M: NEW MONITOR(<SLT>, 2, 0, 0.5);\nN: NEW MONITOR(<SLP>, 1, 0, 5);\n"
            "DMOVE(J1, 30, <N, M>);\nA: NEW QMONITOR(M);\nB: NEW QMONITOR(N);\n"
            "C: NEW QMONITOR(<M, N>);")
    assert r.variables == {"A": 1.0, "B": 0.0, "C": 1.0}
    assert np.allclose(r.q, PUMA.poses["ready"])


def test_qmonitor_is_cleared_when_the_monitor_guards_a_new_motion() -> None:
    r = run(DOWN_AT_300 + "M: NEW MONITOR(<SLT>, 1, 0, 5);\nDMOVE(Z, -60, M);\n"
            "A: NEW QMONITOR(M);\nDMOVE(Z, 5, M);\nB: NEW QMONITOR(M);\n"
            "DMOVE(Z, 30);\nDMOVE(Z, 10, M);\nC: NEW QMONITOR(M);", cell=block())
    # still pressing after the trip: the next guarded motion trips at once; clear of the
    # surface, the monitor's trip is cleared and it does not trip
    assert (r.variables["A"], r.variables["B"], r.variables["C"]) == (1.0, 1.0, 0.0)


def test_monitor_first_trip_unit() -> None:
    m = Monitor((SENSORS["SLP"],), 1, -1.0, 5.0)
    assert m.first_trip({1: np.array([0.0, 5.0, 5.5])}) == 2
    assert m.first_trip({1: np.array([0.0, -2.0])}) == 1
    assert m.first_trip({1: np.array([0.0, 5.0])}) is None
    assert m.describe() == "MONITOR(<SLP>, 1, -1, 5)"


# ------------------------------------------------------------------ the cell section
def test_cell_force_section_round_trip() -> None:
    cell = load_cell("examples/cells/peg_in_hole.yaml")
    f = cell.force
    assert f.tip_stiffness == pytest.approx(1e4) and f.pinch_stiffness == pytest.approx(4e3)
    assert [s.name for s in f.surfaces] == ["table", "block"]
    assert f.holes[0].radius == pytest.approx(0.011) and f.holes[0].depth == pytest.approx(0.04)
    assert np.allclose(f.holes[0].center, [0.6, -0.15, 0.25])
    again = load_cell(yaml.safe_dump(cell.to_dict())).force
    assert again.to_dict(1e-3) == f.to_dict(1e-3)
    assert load_cell("examples/cells/peg_in_hole_no_hole.yaml").force.holes == ()
    assert load_cell({}).force is None


@pytest.mark.parametrize("force, text", [
    ([1, 2], "force: expected a mapping"),
    ({"stiff": 1}, "force.stiff: unknown key"),
    ({"tip_stiffness": -1}, "force.tip_stiffness: expected a number > 0"),
    ({"surfaces": [{"at": [0, 0, 0]}]}, "force.surfaces[0]: expected {name, at"),
    ({"surfaces": [{"at": [0, 0, 0], "size": [1, 0, 1]}]},
     "force.surfaces[0].size: expected three sizes > 0"),
    ({"holes": [{"at": "NOWHERE", "diameter": 5}]},
     "force.holes[0].at: expected [x, y, z] or a transformation location"),
    ({"holes": [{"at": [0, 0], "diameter": 5}]}, "force.holes[0].at: expected [x, y, z]"),
    ({"holes": [{"at": [0, 0, 0]}]}, "force.holes[0]: expected {name, at"),
    ({"holes": "x"}, "force.holes: expected a list of mappings"),
])
def test_cell_force_section_errors(force: object, text: str) -> None:
    with pytest.raises(CellError) as e:
        load_cell({"force": force})
    assert text in str(e.value)

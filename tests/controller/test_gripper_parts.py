"""The gripper (deferred and immediate actions, gap, force, GRASP, CENTER) and parts."""
from __future__ import annotations

import numpy as np
import pytest

from armkit.controller import Controller
from armkit.errors import ControllerFault, ParameterError

Q_PICK = np.array([0.3, 0.8, -2.6, 0.2, -0.6, 0.1])
Q_PLACE = np.array([-0.4, 0.7, -2.5, 0.0, -0.7, 0.0])


def _cell(puma, **part):
    T = puma.fk(Q_PICK)
    spec = {"name": "w", "at": "HERE-IT-IS", "size": [40, 40, 40], "grasp_tolerance": 10}
    spec.update(part)
    from armkit.spatial import r2zyz

    oat = np.degrees(r2zyz(T[:3, :3]))
    loc = [*(T[:3, 3] * 1e3), *oat]
    place = puma.fk(Q_PLACE)
    loc2 = [*(place[:3, 3] * 1e3), *np.degrees(r2zyz(place[:3, :3]))]
    return {"locations": {"HERE-IT-IS": loc, "THERE": loc2,
                          "#PICK": np.degrees(Q_PICK).tolist(),
                          "#PLACE": np.degrees(Q_PLACE).tolist()},
            "parts": [spec]}


def test_signal_5_6_drive_the_gripper_and_carry_the_part(puma):
    ctl = Controller(puma, _cell(puma))
    assert ctl.gripper.open and ctl.gripper.gap_m == pytest.approx(0.08)
    ctl.move(("joints", Q_PICK))
    ctl.signal(6, True)                       # the cell maps output 6 to "close"
    g = ctl.gripper
    assert not g.open and g.holding == "w" and g.gap_m == pytest.approx(0.04)
    assert g.force_n == pytest.approx(100.0)
    assert ctl.parts["w"].held and ctl.parts["w"].location is None
    ctl.move(("joints", Q_PLACE))
    assert np.allclose(ctl.parts["w"].pose, puma.fk(Q_PLACE), atol=1e-9)   # carried
    ctl.signal(5, True)
    p = ctl.parts["w"]
    assert not p.held and p.location == "THERE" and ctl.gripper.holding is None
    ctl.move(("joints", puma.poses["ready"]))
    assert np.allclose(ctl.parts["w"].pose, puma.fk(Q_PLACE), atol=1e-9)  # stays put


def test_deferred_close_happens_at_the_next_motion(puma):
    ctl = Controller(puma, _cell(puma))
    ctl.move(("joints", Q_PICK))
    ctl.close_gripper()                       # VAL CLOSE: at the next motion
    assert ctl.gripper.open and ctl.gripper.holding is None
    t = ctl.time
    ctl.move(("joints", Q_PLACE))
    assert ctl.gripper.holding == "w" and ctl.outputs == {5: False, 6: True}
    assert np.allclose(ctl.parts["w"].pose, puma.fk(Q_PLACE), atol=1e-9)
    ctl.open_gripper()
    assert ctl.gripper.holding == "w"
    ctl.move(("joints", puma.poses["ready"]))
    assert ctl.parts["w"].location == "THERE"
    # the gripper action did not add time: two plain joint moves
    ref = Controller(puma)
    ref.move(("joints", Q_PICK))
    ref.move(("joints", Q_PLACE))
    ref.move(("joints", puma.poses["ready"]))
    assert ctl.time == pytest.approx(ref.time) and t > 0


def test_immediate_actions_take_the_gripper_time(puma):
    ctl = Controller(puma, _cell(puma))
    ctl.move(("joints", Q_PICK))
    t = ctl.time
    ctl.close_gripper(True)
    assert ctl.time == pytest.approx(t + 0.2) and ctl.gripper.holding == "w"
    ctl.open_gripper(True)
    assert ctl.time == pytest.approx(t + 0.4) and ctl.parts["w"].location == "HERE-IT-IS"


def test_no_pick_when_out_of_tolerance_or_too_wide(puma):
    ctl = Controller(puma, _cell(puma))
    q = Q_PICK.copy()
    q[0] += 0.05                                     # ~ 3 cm away
    ctl.move(("joints", q))
    ctl.close_gripper(True)
    assert ctl.gripper.holding is None and ctl.gripper.gap_m == 0.0
    wide = Controller(puma, _cell(puma, size=[90, 90, 40]))   # wider than the 80 mm opening
    wide.move(("joints", Q_PICK))
    wide.close_gripper(True)
    assert wide.gripper.holding is None


def test_close_to_a_gap_and_force(puma):
    ctl = Controller(puma, _cell(puma))
    ctl.move(("joints", Q_PICK))
    ctl.close_gripper(True, gap=0.05)                # stops at 50 mm: no contact with 40 mm
    assert ctl.gripper.holding is None and ctl.gripper.gap_m == pytest.approx(0.05)
    assert ctl.gripper.force_n == 0.0
    ctl.open_gripper(True)
    ctl.close_gripper(True, gap=0.03, force=22.2)    # closes onto the 40 mm part
    assert ctl.gripper.holding == "w" and ctl.gripper.force_n == pytest.approx(22.2)
    with pytest.raises(ParameterError, match="gap"):
        ctl.close_gripper(True, gap=0.2)


def test_grasp_reports_whether_a_part_is_held(puma):
    ctl = Controller(puma, _cell(puma))
    assert ctl.grasp(0.01) is False                  # nothing at the ready pose
    ctl.open_gripper(True)
    ctl.move(("joints", Q_PICK))
    assert ctl.grasp(0.01) is True and ctl.gripper.holding == "w"


def test_center_reseats_the_part(puma):
    ctl = Controller(puma, _cell(puma))
    q = Q_PICK.copy()
    q[0] += 0.008                                    # a few mm off, within tolerance
    ctl.move(("joints", q))
    t = ctl.time
    ctl.center()
    assert ctl.time == pytest.approx(t + 0.4)
    assert np.allclose(ctl.parts["w"].pose, ctl.pose)


def test_part_arrives_later(puma):
    cell = _cell(puma, arrive={"at": 3.0, "input": 12})
    ctl = Controller(puma, cell)
    ctl.move(("joints", Q_PICK))
    assert not ctl.parts["w"].arrived and ctl.input(12) is False
    ctl.close_gripper(True)
    assert ctl.gripper.holding is None               # not there yet
    ctl.open_gripper(True)
    ctl.wait_input(12)
    assert ctl.time == pytest.approx(3.0) and ctl.parts["w"].arrived
    ctl.close_gripper(True)
    assert ctl.gripper.holding == "w" and ctl.input(12) is False   # sensor sees it gone


def test_feeder_sends_the_next_part_after_a_pick(puma):
    cell = _cell(puma)
    cell.pop("parts")
    cell["feeders"] = [{"name": "b", "at": "HERE-IT-IS", "count": 3, "first": 0.5,
                        "interval": 1.0, "sensor": 12}]
    ctl = Controller(puma, cell)
    ctl.move(("joints", Q_PICK))
    for k in range(3):
        ctl.wait_input(12)
        ctl.close_gripper(True)
        assert ctl.gripper.holding == f"b-{k + 1}"
        t_pick = ctl.time - 0.2
        ctl.move(("joints", Q_PLACE))
        ctl.open_gripper(True)
        ctl.move(("joints", Q_PICK))
        if k < 2:
            assert ctl.parts[f"b-{k + 2}"].arrived == (ctl.time >= t_pick + 1.0)
    assert all(p.location == "THERE" for p in ctl.parts.values())
    assert [p.arrived for p in ctl.parts.values()] == [True, True, True]


def test_relax_and_operate_tool(puma):
    ctl = Controller(puma, _cell(puma))
    ctl.signal(5, True)
    ctl.relax()
    assert ctl.outputs == {5: False, 6: False} and ctl.gripper.relaxed
    ctl.operate_tool(1200)
    assert ctl.gripper.tool_rpm == 1200


def test_tool_change_keeps_a_held_part_in_place(puma):
    from armkit.spatial import transl

    ctl = Controller(puma, _cell(puma))
    ctl.move(("joints", Q_PICK))
    ctl.close_gripper(True)
    before = ctl.parts["w"].pose
    ctl.set_tool(transl([0, 0, 0.05]))
    assert np.allclose(ctl.parts["w"].pose, before)


def test_snapshot(puma):
    ctl = Controller(puma, _cell(puma))
    snap = ctl.snapshot()
    assert np.allclose(snap["q"], puma.poses["ready"]) and snap["time"] == 0
    assert snap["parts"]["w"].location == "HERE-IT-IS"
    assert snap["gripper"].open


def test_a_carried_part_must_stay_above_the_floor(puma):
    cell = _cell(puma, size=[40, 40, 300])          # a tall part hanging 150 mm below
    T = puma.fk(Q_PICK)
    cell["floor_z"] = T[2, 3] * 1e3 - 200           # 200 mm under the grasp point
    ctl = Controller(puma, cell)
    ctl.move(("joints", Q_PICK))
    ctl.close_gripper(True)
    assert ctl.gripper.holding == "w"
    q_low = Q_PICK.copy()
    q_low[1] -= 0.12                                 # lower the shoulder: about 60 mm down
    z_low = puma.fk(q_low)[2, 3]
    assert T[2, 3] - z_low > 0.055
    with pytest.raises(ControllerFault) as err:
        ctl.move(("joints", q_low))
    assert err.value.kind == "floor" and "carried part w" in err.value.reason
    ctl.open_gripper(True)
    ctl.move(("joints", q_low))                      # without the part it fits

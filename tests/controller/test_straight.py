"""Straight-line motion: on the line, at the tool speed, faults; the example cells end to end."""
from __future__ import annotations

import numpy as np
import pytest

from armkit.controller import Controller
from armkit.errors import ControllerFault
from armkit.spatial import transl


def test_line_stays_on_the_line_at_the_tool_speed(puma, down):
    ctl = Controller(puma)
    ctl.move(down(600, -200, 400))
    t0, p0 = ctl.time, ctl.pose[:3, 3]
    ctl.set_tool_speed(0.2)
    T1 = down(600, 100, 400)
    ctl.move_straight(T1)
    assert np.allclose(ctl.pose, T1, atol=1e-9)
    s = ctl.samples
    q = s.q[s.t > t0 - 1e-9]
    p = puma.fk(q)[:, :3, 3]
    d = p1 = T1[:3, 3]
    # distance of every sample from the segment p0-p1
    u = (d - p0) / np.linalg.norm(d - p0)
    off = (p - p0) - np.outer((p - p0) @ u, u)
    assert np.abs(np.linalg.norm(off, axis=1)).max() < 1e-4
    assert np.allclose(puma.fk(q)[:, :3, :3], T1[:3, :3], atol=1e-6)   # orientation held
    v = np.linalg.norm(np.diff(p, axis=0), axis=1) / 0.01
    assert v.max() <= 0.2 * 1.02 and v.max() > 0.15                    # cruises at 200 mm/s
    assert ctl.time - t0 >= 0.3 / 0.2
    assert np.linalg.norm(p1 - p0) == pytest.approx(0.3)


def test_monitor_speed_scales_the_tool_speed(puma, down):
    times = []
    for monitor in (100, 50):
        ctl = Controller(puma, speed=monitor)
        ctl.move(down(600, -200, 400))
        t0 = ctl.time
        ctl.set_tool_speed(0.2)
        ctl.move_straight(down(600, 100, 400))
        times.append(ctl.time - t0)
    assert times[1] > 1.8 * times[0]


def test_unreachable_line_faults_and_nothing_moves(puma, down):
    ctl = Controller(puma)
    ctl.move(down(600, -200, 400))
    q, t, n = ctl.q, ctl.time, len(ctl.samples)
    with pytest.raises(ControllerFault) as err:
        ctl.move_straight(down(1500, -200, 400))
    assert err.value.kind in ("unreachable", "joint_limit", "singular")
    assert np.array_equal(ctl.q, q) and ctl.time == t and len(ctl.samples) == n


def test_line_with_a_pending_configuration_change_faults(puma, down):
    ctl = Controller(puma)
    ctl.move(down(600, -200, 400))
    ctl.request_config("FLIP")
    with pytest.raises(ControllerFault) as err:
        ctl.move_straight(down(600, -100, 400))
    assert err.value.kind == "config" and "MOVE" in err.value.reason


def test_line_into_the_floor_faults(puma, down):
    ctl = Controller(puma, {"floor_z": 300})
    ctl.move(down(600, -200, 400))
    with pytest.raises(ControllerFault) as err:
        ctl.move_straight(down(600, -200, 250))
    assert err.value.kind == "floor" and "tool point" in err.value.reason


def test_chute_to_box_cell_by_the_controller_api(puma, examples):
    ctl = Controller(puma, examples / "chute_to_box.yaml")
    L = ctl.locations
    ctl.move(L["PART"] @ transl([0, 0, -0.05]))         # APPRO PART, 50
    ctl.move_straight(L["PART"])                         # MOVES PART
    ctl.close_gripper(True)                              # CLOSEI
    assert ctl.gripper.holding == "widget" and ctl.input(12) is False
    ctl.move_straight(ctl.pose @ transl([0, 0, -0.15]))  # DEPARTS 150
    ctl.move_straight(L["BOX"] @ transl([0, 0, -0.2]))   # APPROS BOX, 200
    ctl.move(L["BOX"])                                   # MOVE BOX
    ctl.open_gripper(True)                               # OPENI
    ctl.move(ctl.pose @ transl([0, 0, -0.075]))          # DEPART 75
    part = ctl.parts["widget"]
    assert part.location == "BOX" and not part.held
    assert np.allclose(part.pose, L["BOX"], atol=1e-9)
    assert ctl.pose[2, 3] == pytest.approx(L["BOX"][2, 3] + 0.075)


def test_palletise_cell_by_the_controller_api(puma, examples):
    ctl = Controller(puma, examples / "palletise.yaml")
    L = ctl.locations
    up = transl([0, 0, -0.05])
    for row in range(4):
        for col in range(3):
            ctl.wait_input(12)
            ctl.move(L["CHUTE"] @ up)
            ctl.move_straight(L["CHUTE"])
            ctl.close_gripper(True)
            ctl.move_straight(ctl.pose @ up)
            spot = transl([0.06 * col, 0.08 * row, 0]) @ L["PALLET"]
            ctl.move(spot @ up)
            ctl.move_straight(spot)
            ctl.open_gripper(True)
            ctl.move_straight(ctl.pose @ up)
    ctl.signal(7, True)
    parts = ctl.parts
    assert len(parts) == 12 and not any(p.held for p in parts.values())
    xy = sorted((round(p.pose[0, 3], 6), round(p.pose[1, 3], 6)) for p in parts.values())
    expect = sorted((round(0.52 + 0.06 * c, 6), round(-0.12 + 0.08 * r, 6))
                    for r in range(4) for c in range(3))
    assert xy == expect
    assert ctl.outputs[7] is True
    assert np.all(np.abs(ctl.samples.qd) <= puma.qd_max * (1 + 1e-6))


def test_line_whose_end_needs_another_configuration_faults(puma):
    q0 = np.array([-2.057, 1.364, -1.41, -1.292, 0.395, 2.619])      # BELOW FLIP RIGHTY
    q1 = np.array([0.415, 0.352, 0.025, 0.456, 0.03, 1.88])          # reachable ABOVE
    ctl = Controller(puma, q0=q0)
    with pytest.raises(ControllerFault) as err:
        ctl.move_straight(puma.fk(q1))
    assert err.value.kind == "config" and "BELOW" in err.value.reason
    assert np.array_equal(ctl.q, q0)
    ctl.move(puma.fk(q1))                        # a joint move may change it
    assert np.allclose(ctl.pose, puma.fk(q1), atol=1e-9)

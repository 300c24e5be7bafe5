"""Outputs, scripted inputs, WAIT in simulated time (never a real hang), timeouts."""
from __future__ import annotations

import numpy as np
import pytest

from armkit.controller import Controller
from armkit.errors import ControllerFault, ParameterError


def test_outputs_are_recorded(puma):
    ctl = Controller(puma)
    assert ctl.outputs == {}
    ctl.signal(4, True)
    ctl.signal(2, False)
    assert ctl.outputs == {2: False, 4: True}
    with pytest.raises(ParameterError, match="signal number"):
        ctl.signal(0, True)


def test_scheduled_input_and_wait(puma):
    ctl = Controller(puma, {"inputs": {12: [{"at": 2.0, "on": True}, {"at": 2.5, "on": False}]}})
    assert ctl.input(12) is False
    assert ctl.wait_input(12) is True
    assert ctl.time == pytest.approx(2.0) and ctl.input(12) is True
    assert ctl.wait_input(12, True) is True and ctl.time == pytest.approx(2.0)  # already on
    assert ctl.wait_input(12, False) is True and ctl.time == pytest.approx(2.5)
    s = ctl.samples                       # the robot stood still, sampled every tick
    assert s.t[-1] == pytest.approx(2.5) and np.allclose(s.q, puma.poses["ready"])
    assert len(s) == 251


def test_wait_rounds_up_to_the_tick(puma):
    ctl = Controller(puma, {"inputs": {3: [{"at": 0.123, "on": True}]}})
    ctl.wait_input(3)
    assert ctl.time == pytest.approx(0.13)


def test_wait_timeout_is_simulated(puma):
    ctl = Controller(puma, {"wait_timeout": 5})
    with pytest.raises(ControllerFault) as err:
        ctl.wait_input(12)                # never scripted: always off
    assert err.value.kind == "timeout" and "5 s" in err.value.reason
    assert ctl.time == pytest.approx(5.0)
    with pytest.raises(ControllerFault) as err:
        ctl.wait_input(12, timeout=0.5)
    assert err.value.kind == "timeout" and ctl.time == pytest.approx(5.5)
    assert "fault (timeout)" in ctl.log[-1].message


def test_wait_against_the_time_budget(puma):
    ctl = Controller(puma, max_time=10.0)
    with pytest.raises(ControllerFault) as err:
        ctl.wait_input(1, timeout=float("inf"))
    assert err.value.kind == "time_budget" and ctl.time == pytest.approx(10.0)


def test_input_follows_an_output_after_a_delay(puma):
    ctl = Controller(puma, {"inputs": {13: {"follows": 5, "delay": 0.3},
                                       14: {"follows": 5, "invert": True}}})
    assert ctl.input(14) is True
    ctl.delay(1.0)
    ctl.signal(5, True)
    assert ctl.input(13) is False and ctl.input(14) is False
    ctl.wait_input(13)
    assert ctl.time == pytest.approx(1.3)
    ctl.signal(5, False)
    ctl.wait_input(13, False)
    assert ctl.time == pytest.approx(1.6)


def test_a_motion_advances_input_time(puma):
    ctl = Controller(puma, {"inputs": {12: [{"at": 0.2, "on": True}]}})
    ctl.move(("joints", [0.3, 1.2, -1.6, 0.0, 0.5, 0.0]))
    assert ctl.input(12) is True
    t = ctl.time
    ctl.wait_input(12)
    assert ctl.time == t


def test_delay_and_log(puma):
    ctl = Controller(puma)
    ctl.context(7, "DELAY 0.5")
    ctl.delay(0.5)
    assert ctl.time == pytest.approx(0.5)
    ev = ctl.log[-1]
    assert (ev.line, ev.instruction, ev.time) == (7, "DELAY 0.5", pytest.approx(0.5))
    with pytest.raises(ParameterError):
        ctl.delay(-1)

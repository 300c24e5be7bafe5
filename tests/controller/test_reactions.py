"""REACT / REACTI support: watched inputs, transitions, stopping a motion, callbacks."""
from __future__ import annotations

import numpy as np
import pytest

from armkit.controller import Controller

Q1 = np.array([0.3, 1.2, -1.6, 0.0, 0.5, 0.0])
Q2 = np.array([-0.5, 0.9, -2.2, 0.3, -0.4, 0.2])


def _ctl(puma, at=0.25, **kw):
    return Controller(puma, {"inputs": {16: [{"at": at, "on": True}]}}, **kw)


def test_react_lets_the_motion_finish(puma):
    ctl = _ctl(puma)
    ctl.watch(16)
    ctl.move(("joints", Q1))
    assert np.allclose(ctl.q, Q1)                    # completed
    r = ctl.pop_reaction()
    assert (r.port, r.on, r.immediate) == (16, True, False)
    assert r.time == pytest.approx(0.25)
    assert ctl.pop_reaction() is None
    ctl.move(("joints", Q2))                         # a watch fires once
    assert ctl.reactions == []


def test_reacti_halts_the_motion_at_that_tick(puma):
    ctl = _ctl(puma)
    ctl.watch(16, immediate=True)
    ctl.move(("joints", Q1))
    assert ctl.time == pytest.approx(0.25)
    assert not np.allclose(ctl.q, Q1)
    s = ctl.samples
    assert np.allclose(s.q[-1], ctl.q) and np.allclose(s.qd[-1], 0)
    assert np.allclose(ctl.pose, puma.fk(ctl.q))
    assert ctl.pop_reaction().immediate is True


def test_reacti_brakes_the_motion_from_that_tick(puma):
    ref = Controller(puma)
    ref.move(("joints", Q1))
    ctl = _ctl(puma, at=0.2, reacti_stop="brake")
    ctl.watch(16, immediate=True)
    ctl.move(("joints", Q1))
    assert ctl.time < ref.time                       # stopped short of Q1
    assert not np.allclose(ctl.q, Q1)
    s, r = ctl.samples, ref.samples
    k = int(round(0.2 / 0.01))
    assert np.allclose(s.q[:k + 1], r.q[:k + 1])      # the same motion up to the trigger
    assert np.allclose(s.qd[-1], 0)                   # then to rest
    acc = np.diff(s.qd, axis=0) / 0.01
    assert np.all(np.abs(acc) <= puma.qdd_max * (1 + 1e-6))
    moving = Q1 != s.q[0]
    frac = (s.q[k:, moving] - s.q[0, moving]) / (Q1 - s.q[0])[moving]   # on the path
    assert np.allclose(frac, frac[:, :1], atol=1e-9)
    assert np.allclose(ctl.pose, puma.fk(ctl.q))
    react = ctl.pop_reaction()
    assert react.immediate is True and react.time == pytest.approx(0.2)
    assert any("stopped by REACTI" in e.message for e in ctl.log)


def test_reacti_late_in_a_motion_lets_it_finish(puma):
    ref = Controller(puma)
    ref.move(("joints", Q1))
    ctl = _ctl(puma, at=ref.time - 0.02, reacti_stop="brake")
    ctl.watch(16, immediate=True)
    ctl.move(("joints", Q1))
    assert np.allclose(ctl.q, Q1) and ctl.time == pytest.approx(ref.time)
    assert ctl.pop_reaction() is not None


def test_react_cuts_a_delay_and_a_wait_short(puma):
    ctl = _ctl(puma, at=0.4)
    ctl.watch(16)
    ctl.delay(2.0)
    assert ctl.time == pytest.approx(0.4) and ctl.pop_reaction() is not None
    c2 = Controller(puma, {"inputs": {16: [{"at": 0.4, "on": True}],
                                      12: [{"at": 3.0, "on": True}]}})
    c2.watch(16)
    assert c2.wait_input(12) is False                # interrupted
    assert c2.time == pytest.approx(0.4)
    assert c2.wait_input(12) is True and c2.time == pytest.approx(3.0)


def test_watch_needs_a_transition(puma):
    ctl = Controller(puma, {"inputs": {16: [{"at": 0.0, "on": True}, {"at": 1.0, "on": False},
                                            {"at": 2.0, "on": True}]}})
    ctl.watch(16)                                    # already on: waits for off then on
    ctl.delay(1.5)
    assert ctl.reactions == []
    ctl.delay(1.0)
    assert ctl.pop_reaction().time == pytest.approx(2.0)


def test_watch_for_off_and_ignore(puma):
    ctl = Controller(puma, {"inputs": {16: [{"at": 0.0, "on": True}, {"at": 0.5, "on": False}],
                                       17: [{"at": 0.2, "on": True}]}})
    ctl.watch(16, on=False)
    ctl.watch(17)
    ctl.unwatch(17)
    ctl.delay(1.0)
    r = ctl.pop_reaction()
    assert (r.port, r.on, r.time) == (16, False, pytest.approx(0.5))
    assert ctl.pop_reaction() is None


def test_a_pulse_shorter_than_a_tick_is_seen(puma):
    ctl = Controller(puma, {"inputs": {16: [{"at": 0.101, "on": True},
                                            {"at": 0.104, "on": False}]}})
    ctl.watch(16)
    ctl.delay(0.5)
    assert ctl.pop_reaction().time == pytest.approx(0.11)


def test_output_driven_reaction_and_callback(puma):
    seen = []
    ctl = Controller(puma, {"inputs": {13: {"follows": 4}}})
    ctl.watch(13, seen.append)
    ctl.signal(4, True)                              # zero delay: at this instant
    assert len(seen) == 1 and seen[0].time == 0.0 and seen[0].port == 13


def test_callback_exception_propagates_after_the_motion(puma):
    class Jump(Exception):
        pass

    def cb(r):
        raise Jump(r.port)

    ctl = _ctl(puma)
    ctl.watch(16, cb)
    with pytest.raises(Jump):
        ctl.move(("joints", Q1))
    assert np.allclose(ctl.q, Q1)                    # the motion itself completed

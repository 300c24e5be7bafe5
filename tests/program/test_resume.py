"""The resumable machine and session (armkit.program): run until a time, step, pause,
take an input change at a given time; the pieces add up to one run."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from armkit.errors import ParameterError, ValError
from armkit.program import isa
from armkit.program.machine import Machine, Status
from armkit.program.session import Session as NeutralSession
from armkit.val.session import Session

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"
PROGRAMS = [(EXAMPLES / "val" / f"{n}.val", EXAMPLES / "cells" / f"{n}.yaml")
            for n in ("pick_and_place", "palletise", "chute_to_box")]
CELL = {"inputs": {12: [{"at": 2.0, "on": True}, {"at": 3.0, "on": False}]}}


def same(a, b) -> None:
    """Two RunResults are the same run."""
    assert (a.ok, a.status, a.instructions, a.time) == (b.ok, b.status, b.instructions, b.time)
    assert np.array_equal(a.q, b.q) and np.array_equal(a.pose, b.pose)
    assert a.log == b.log and a.typed == b.typed and a.variables == b.variables
    assert a.outputs == b.outputs and a.config == b.config
    assert np.array_equal(a.trajectory.q, b.trajectory.q)
    assert set(a.locations) == set(b.locations)
    assert (a.error is None) == (b.error is None)
    if a.error is not None:
        assert (str(a.error), a.error.kind) == (str(b.error), b.error.kind)


def session(src, cell=None) -> Session:
    s = Session(None, cell)
    s.load(src)
    return s


@pytest.mark.parametrize("program,cell", PROGRAMS, ids=lambda p: Path(p).stem)
def test_run_until_then_continue_is_one_run(program: Path, cell: Path) -> None:
    whole = session(program, cell).execute()
    assert whole.ok and whole.time > 2
    for cuts in ([whole.time / 2], [0.3, 1.0, 1.01, whole.time * 0.7, whole.time - 0.01]):
        s = session(program, cell)
        s.start()
        for t in cuts:
            r = s.run_until(t)
            if r.status != Status.PAUSED:       # t lies within the last instruction
                break
            assert r.time >= t - 1e-9 and s.last.paused_by == "until"
        same(s.proceed() if r.status == Status.PAUSED else r, whole)


@pytest.mark.parametrize("src", [
    "WAIT 12\nDELAY 1\nWAIT -12\nTYPE 'done'",
    "N = 0\nWAIT TIMER() >= 2.5\nTYPE 'late'",
    "REACT 12, HIT\nDELAY 5\nTYPE 'end'\n.END\n.PROGRAM HIT\nTYPE 'hit'",
    "WAIT 7",                                                     # times out: a fault
])
def test_cutting_waits_at_a_horizon_changes_nothing(src: str) -> None:
    if src.startswith("REACT"):
        src = ".PROGRAM M\n" + src + "\n.END"
    whole = session(src, CELL).execute()
    for t in (0.5, 1.995, 2.0, 2.5, 2.999, 3.5, 11.0):
        s = session(src, CELL)
        s.start()
        r = s.run_until(t)
        same(s.proceed() if r.status == Status.PAUSED else r, whole)


def test_step_runs_one_instruction() -> None:
    s = session("N = 1\nDMOVE (J1, 10)\nN = N + 1\nDELAY 1")
    s.start()
    counts, times = [], []
    while True:
        r = s.step()
        counts.append(r.instructions)
        times.append(r.time)
        if r.status != Status.PAUSED:
            break
        assert s.last.paused_by == "step"
    assert counts == [1, 2, 3, 4] and r.status == Status.COMPLETED
    assert r.variables["N"] == 2.0 and times[0] == 0.0 and times[1] > 0
    same(r, session("N = 1\nDMOVE (J1, 10)\nN = N + 1\nDELAY 1").execute())


def test_step_on_the_machine() -> None:
    from armkit.controller import Controller
    from armkit.models import get
    from armkit.val.checker import check_source

    m = Machine(Controller(get("puma560")), check_source("A = 1\nB = 2\nC = 3"))
    m.start()
    assert (m.step().instructions, sorted(m.reals)) == (1, ["A"])
    assert (m.step().instructions, sorted(m.reals)) == (2, ["A", "B"])
    out = m.resume()
    assert out.status == Status.COMPLETED and out.instructions == 3 and m.done


def test_pause_stops_at_the_next_instruction_boundary() -> None:
    s = session("DELAY 1\nDELAY 1\nDELAY 1")
    s.start()
    m = s.machine
    delay = m._dispatch[isa.Delay]

    def delay_then_pause(i: isa.Delay) -> None:      # as a callback during a run would
        delay(i)
        if m.ctl.time >= 2.0 - 1e-9:
            m.pause()

    m._dispatch[isa.Delay] = delay_then_pause
    r = s.proceed()
    assert r.status == Status.PAUSED and s.last.paused_by == "pause"
    assert (r.instructions, r.time) == (2, 2.0)
    r = s.proceed()
    assert r.status == Status.COMPLETED and r.time == 3.0


def test_pause_before_resume_stops_before_the_first_instruction() -> None:
    s = session("DELAY 1")
    s.start()
    s.pause()
    r = s.proceed()
    assert r.status == Status.PAUSED and r.instructions == 0 and r.time == 0.0
    assert s.proceed().time == 1.0


def test_an_input_change_at_a_time_makes_a_wait_proceed_then() -> None:
    s = session("WAIT 12\nTYPE 'in'\nWAIT -12\nTYPE 'out'")
    s.start()
    r = s.run_until(1.0)                 # nothing scripted: the WAIT stands at the horizon
    assert r.status == Status.PAUSED and r.time == 1.0 and r.instructions == 0
    s.set_input(12, True, at=2.5)
    s.set_input(12, False, at=4.0)
    r = s.proceed()
    assert r.ok and r.time == pytest.approx(4.0)
    assert [(round(t, 6), text) for t, _, text in r.typed] == [(2.5, "in"), (4.0, "out")]
    assert "input 12 on after 2.50 s of waiting" in [e.message for e in r.log]


def test_an_input_change_fires_a_react() -> None:
    src = ".PROGRAM M\nREACT 13, HIT\nWAIT 12\nTYPE 'on'\n.END\n.PROGRAM HIT\nTYPE 'hit'\n.END"
    s = session(src, CELL)
    s.start()
    assert s.run_until(1.0).time == 1.0
    s.set_input(13, True, at=1.5)
    r = s.proceed()
    assert r.ok and [(round(t, 6), text) for t, _, text in r.typed] == [(1.5, "hit"),
                                                                          (2.0, "on")]


def test_the_wait_timeout_counts_from_the_start_of_the_wait() -> None:
    s = session("WAIT 7", {"wait_timeout": 3.0})
    s.start()
    for t in (1.0, 2.0, 2.5):
        assert s.run_until(t).status == Status.PAUSED
    r = s.proceed()
    assert not r.ok and r.error.kind == "timeout" and r.time == pytest.approx(3.0)


def test_input_changes_cannot_lie_in_the_past() -> None:
    s = session("DELAY 2")
    s.execute()
    with pytest.raises(ParameterError, match="before the present"):
        s.set_input(12, True, at=1.0)


def test_run_until_and_step_need_a_started_program() -> None:
    s = session("DELAY 1")
    with pytest.raises(ValError, match="run_until: no program is paused"):
        s.run_until(1.0)
    s.execute()
    with pytest.raises(ValError, match="step: no program is paused"):
        s.step()


def test_the_neutral_session_runs_a_compiled_unit() -> None:
    from armkit.val.checker import check_source

    s = NeutralSession()
    r = s.run_unit(check_source("N = 4\nDMOVE (J1, N)"))
    assert r.ok and r.variables == {"N": 4.0}
    assert s.machine is not None and s.machine.done

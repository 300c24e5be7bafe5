"""Random command lines: the pendant answers each with its output or a bad-input error
(a ValueError subclass from armkit.errors), never any other exception, and the cell stays
readable."""
import math

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from armkit import store
from armkit.errors import ArmkitInputError
from armkit.pendant import COMMANDS, Pendant, execute

WORDS = [*COMMANDS, "replace", "speed", "dwell", "path", "recording", "tol", "mm", "deg", "m",
         "rad", "+", "-", "x", "rz", "world", "tool", "joint", "stop", "at"]
token = st.one_of(
    st.sampled_from(WORDS),
    st.sampled_from(["P1", "#P1", "P2", "R1", "TAUGHT", "#", "1P", "a b", "'", '"x y"']),
    st.integers(-400, 400).map(str),
    st.floats(allow_nan=True, allow_infinity=True).map(repr),
    st.text(alphabet="abcXYZ#.-_0123456789;%", max_size=6),
)
name = st.sampled_from(["P1", "#P1", "P2", "#P2", "R1", "R2"])
num = st.one_of(st.integers(-5, 5), st.floats(-3, 150, allow_nan=False)).map(str)
axis = st.sampled_from(["1", "2", "3", "4", "5", "6", "x", "y", "z", "rx", "ry", "rz"])
wellformed = st.one_of(
    st.tuples(st.just("jog"), axis, st.sampled_from("+-"), st.integers(1, 20).map(str)),
    st.tuples(st.just("mode"), st.sampled_from(["joint", "world", "tool"])),
    st.tuples(st.just("step"), num, st.sampled_from(["mm", "deg"])),
    st.tuples(st.sampled_from(["here", "touchup", "goto", "delete", "record", "playrec",
                               "program"]), name),
    st.tuples(st.just("here"), name, st.just("replace")),
    st.tuples(st.just("insert"), num, name),
    st.tuples(st.just("rename"), name, name),
    st.tuples(st.just("timing"), name, st.just("speed"), num, st.just("dwell"), num),
    st.tuples(st.sampled_from(["play", "wait", "speed"]), num),
    st.tuples(st.just("retime"), name, num),
    st.tuples(st.just("program"), name, st.just("recording"), name),
    st.tuples(st.sampled_from(["stop", "points", "show"])),
).map(" ".join)
line = st.one_of(wellformed, wellformed, st.lists(token, min_size=1, max_size=5).map(" ".join))


@settings(derandomize=True, max_examples=150, deadline=None,
          suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(st.lists(line, min_size=1, max_size=15))
def test_random_commands(tmp_path_factory, lines):
    path = tmp_path_factory.mktemp("f") / "c.db"
    ran: list[str] = []
    with store.open(path) as cell:
        p = Pendant("puma560", cell, q0=np.radians([20, 30, -150, 10, 60, 0]))
        for text in lines:
            try:
                out = execute(p, text)
            except ArmkitInputError:
                continue
            ran.append(text)
            assert isinstance(out, str)
            assert np.all(np.isfinite(p.q))
            assert p.robot.within_limits(p.q, tol=1e-9)
    with store.open(path) as cell:  # whatever happened, the cell is intact
        cell.locations()
        cell.paths()
        cell.recordings()
        assert math.isfinite(len(cell.programs()))

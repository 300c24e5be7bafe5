"""Cell description: reading, units, validation, export round trip, the example cells."""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
import yaml

from armkit.controller import load_cell
from armkit.errors import CellError

EXAMPLES = Path(__file__).resolve().parents[2] / "examples" / "cells"


def test_units_mm_deg_to_si():
    cell = load_cell({"units": {"length": "mm", "angle": "deg"},
                      "locations": {"pick-up": [500, 100, 200, 0, 180, 0],
                                    "#safe": [0, 90, -90, 0, 0, 0]},
                      "floor_z": 25, "gripper": {"max_gap": 60}})
    T = cell.location("PICK-UP").value
    assert np.allclose(T[:3, 3], [0.5, 0.1, 0.2])
    assert np.allclose(T[:3, 2], [0, 0, -1])            # a = 180 deg: tool z down
    assert cell.floor_z == pytest.approx(0.025)
    assert cell.gripper.max_gap == pytest.approx(0.06)
    q = cell.location("#SAFE").joints_for("RRRRRR")
    assert np.allclose(q, np.radians([0, 90, -90, 0, 0, 0]))


def test_metres_and_radians_and_prismatic_precision_point():
    cell = load_cell({"units": {"length": "m", "angle": "rad"},
                      "locations": {"A": [0.5, 0, 0.3, 0, math.pi, 0], "#P": [0.1, 0.2]}})
    assert np.allclose(cell.location("a").value[:3, 3], [0.5, 0, 0.3])
    assert np.allclose(cell.location("#P").joints_for("RP"), [0.1, 0.2])
    mm = load_cell({"locations": {"#P": [90, 150]}})
    assert np.allclose(mm.location("#P").joints_for("RP"), [math.pi / 2, 0.15])


def test_input_kinds():
    cell = load_cell({"locations": {"C": [500, 0, 300, 0, 180, 0]},
                      "inputs": {12: [{"at": 2.5, "on": False}, {"at": 2.0, "on": True}],
                                 13: {"follows": 5, "delay": 0.3},
                                 14: {"sensor": "c"},
                                 15: {"initial": True, "events": [{"at": 1, "on": False}]}}})
    assert cell.inputs[12].events == ((2.0, True), (2.5, False))      # sorted by time
    assert (cell.inputs[13].output, cell.inputs[13].delay) == (5, 0.3)
    assert cell.inputs[14].location == "C"
    assert cell.inputs[15].initial is True


def test_yaml_bare_on_key_is_accepted():
    # YAML 1.1 reads an unquoted `on:` key as the boolean True
    cell = load_cell("inputs:\n  12: [{at: 2.0, on: true}, {at: 3.0, on: false}]\n")
    assert cell.inputs[12].events == ((2.0, True), (3.0, False))


def test_part_arrive_input_makes_a_sensor():
    cell = load_cell({"locations": {"PICK-UP": [500, 100, 200, 0, 180, 0]},
                      "parts": [{"name": "w", "at": "PICK-UP", "size": [40, 40, 40],
                                 "grasp_tolerance": 10, "arrive": {"input": 12, "at": 2.0}}]})
    assert cell.inputs[12].kind == "sensor" and cell.inputs[12].location == "PICK-UP"
    assert cell.parts[0].arrive_at == 2.0
    assert cell.parts[0].grasp_tolerance == pytest.approx(0.01)


def test_feeder_chains_arrivals():
    cell = load_cell({"locations": {"C": [500, 0, 300, 0, 180, 0]},
                      "feeders": [{"name": "b", "at": "C", "count": 3, "first": 1.0,
                                   "interval": 2.0, "sensor": 12}]})
    names = [p.name for p in cell.parts]
    assert names == ["b-1", "b-2", "b-3"]
    assert cell.parts[0].arrive_at == 1.0 and cell.parts[0].arrive_after is None
    assert (cell.parts[2].arrive_after, cell.parts[2].arrive_delay) == ("b-2", 2.0)
    assert cell.inputs[12].kind == "sensor"


@pytest.mark.parametrize("raw, fragment", [
    ({"units": {"length": "furlong"}}, "units.length"),
    ({"locations": {"A": [1, 2]}}, "locations.A"),
    ({"locations": {"A": [1, 2, "x", 0, 0, 0]}}, "locations.A[2]"),
    ({"locations": {"A": [1, 2, 3], "a": [1, 2, 3]}}, "defined twice"),
    ({"inputs": {0: []}}, "inputs.0"),
    ({"inputs": {3: {"sensor": "NOWHERE"}}}, "inputs.3.sensor"),
    ({"inputs": {3: [{"at": -1, "on": True}]}}, "inputs.3[0].at"),
    ({"inputs": {3: [{"at": 1, "on": "yes"}]}}, "inputs.3[0].on"),
    ({"parts": [{"name": "p", "at": "MISSING"}]}, "parts[0].at"),
    ({"parts": [{"name": "p", "at": [0, 0, 0], "size": [1, 1]}]}, "parts[0].size"),
    ({"parts": [{"name": "p", "at": [0, 0, 0]}, {"name": "p", "at": [0, 0, 0]}]}, "unique"),
    ({"parts": [{"name": "p", "at": [0, 0, 0], "arrive": {"after": "q"}}]}, "no part named"),
    ({"gripper": {"max_gap": 0}}, "gripper.max_gap"),
    ({"wait_timeout": 0}, "wait_timeout"),
    ({"armkit_cell": 2}, "armkit_cell"),
    ({"colour": "red"}, "unknown key"),
])
def test_malformed_cells_name_the_key(raw, fragment):
    with pytest.raises(CellError, match=fragment.replace("[", r"\[").replace("]", r"\]")):
        load_cell(raw)


def test_cell_error_is_a_value_error_and_bad_files():
    assert issubclass(CellError, ValueError)
    with pytest.raises(CellError, match="cannot read"):
        load_cell("/nonexistent/cell.yaml")
    with pytest.raises(CellError, match="not valid YAML"):
        load_cell("a: [1, 2\nb: 3\n")
    with pytest.raises(CellError, match="a YAML path"):
        load_cell(42)


@pytest.mark.parametrize("name", ["pick_and_place", "chute_to_box", "palletise"])
def test_round_trip_through_yaml(name):
    cell = load_cell(EXAMPLES / f"{name}.yaml")
    again = load_cell(yaml.safe_dump(cell.to_dict(), sort_keys=False))
    assert sorted(again.locations) == sorted(cell.locations)
    for k, loc in cell.locations.items():
        assert np.allclose(again.locations[k].value, loc.value, atol=1e-9)
    assert again.inputs == cell.inputs
    assert [p.name for p in again.parts] == [p.name for p in cell.parts]
    for a, b in zip(again.parts, cell.parts):
        assert np.allclose(a.pose, b.pose) and a.arrive_after == b.arrive_after
        assert a.arrive_at == b.arrive_at and a.arrive_delay == b.arrive_delay
    assert again.gripper == cell.gripper and again.floor_z == cell.floor_z


def test_example_cells_agree_with_the_programs():
    pnp = load_cell(EXAMPLES / "pick_and_place.yaml")
    assert {"INTER", "PICK-UP", "PALLET"} <= set(pnp.locations)
    assert pnp.inputs[12].location == "PICK-UP"
    assert (pnp.gripper.open_signal, pnp.gripper.close_signal) == (5, 6)
    box = load_cell(EXAMPLES / "chute_to_box.yaml")
    assert {"PART", "BOX"} <= set(box.locations)
    pal = load_cell(EXAMPLES / "palletise.yaml")
    assert {"CHUTE", "PICK-UP", "PALLET"} <= set(pal.locations)
    assert len(pal.parts) == 12 and pal.inputs[12].kind == "sensor"


def test_the_example_in_docs_cell_md_loads():
    import re

    text = (EXAMPLES.parents[1] / "docs" / "cell.md").read_text(encoding="utf-8")
    block = re.search(r"```yaml\n(.*?)```", text, re.DOTALL).group(1)
    cell = load_cell(block)
    assert {"INTER", "PICK-UP", "PALLET", "HIGH", "#SAFE", "PARK"} <= set(cell.locations)
    assert cell.location("PARK").kind == "joints"
    assert cell.inputs[14].initial and cell.inputs[16].invert
    assert cell.inputs[17].kind == "sensor"
    assert len(cell.parts) == 4 + 12
    assert np.allclose(cell.tool[:3, 3], [0, 0, 0.12])


def test_a_file_without_a_yaml_suffix(tmp_path):
    f = tmp_path / "cell.txt"
    f.write_text("locations:\n  A: [500, 0, 300, 0, 180, 0]\n", encoding="utf-8")
    assert "A" in load_cell(str(f)).locations
    assert "A" in load_cell(f).locations
    assert load_cell("{locations: {B: [1, 2, 3]}" + " " * 5000 + "}").locations["B"]


from hypothesis import given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

_len = st.floats(-2000, 2000, allow_nan=False)
_ang = st.floats(-179, 179, allow_nan=False)
_name = st.from_regex(r"[A-Z][A-Z0-9\-]{0,8}", fullmatch=True)


@settings(derandomize=True, max_examples=40, deadline=None)
@given(st.dictionaries(_name, st.tuples(_len, _len, _len, _ang, st.floats(1, 179), _ang),
                       min_size=1, max_size=5),
       st.sampled_from([("mm", "deg"), ("m", "rad"), ("in", "deg"), ("cm", "rad")]))
def test_round_trip_random_locations(locs, units):
    lu, au = units
    raw = {"units": {"length": lu, "angle": au},
           "locations": {k: list(v) for k, v in locs.items()}}
    cell = load_cell(raw)
    again = load_cell(yaml.safe_dump(cell.to_dict()))
    assert again.units == units
    for k in locs:
        assert np.allclose(again.location(k).value, cell.location(k).value, atol=1e-9)


_junk = st.recursive(
    st.none() | st.booleans() | st.integers(-5, 20) | st.floats(allow_nan=True)
    | st.text(max_size=8),
    lambda inner: st.lists(inner, max_size=7) | st.dictionaries(
        st.sampled_from(["at", "on", "name", "size", "follows", "delay", "sensor", "events",
                         "joints", "trans", "arrive", "after", "input", "count", "x", 12, 3]),
        inner, max_size=4),
    max_leaves=20)


@settings(derandomize=True, max_examples=200, deadline=None)
@given(st.dictionaries(st.sampled_from(["units", "locations", "inputs", "gripper", "parts",
                                        "feeders", "floor_z", "wait_timeout", "tool", "base",
                                        "robot", "name"]), _junk, max_size=5))
def test_malformed_cells_raise_only_cell_error(raw):
    from armkit.errors import CellError

    try:
        load_cell(raw)
    except CellError:
        pass

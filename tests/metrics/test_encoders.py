"""Per-joint encoders, the resolution table and quantisation to counts."""
from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from armkit.errors import ParameterError, ShapeError
from armkit.metrics import Encoder, encoders_for, quantise, resolution_table
from armkit.metrics.encoders import count_values
from armkit.models import get


def test_table_of_the_cylindrical_robot_over_the_ranges():
    r = get("cylindrical3")  # theta1 in +-180 deg, d2 in [0, 1] m, d3 in [0.2, 0.8] m
    t = resolution_table(r, 10)
    assert t.steps.tolist() == pytest.approx([2 * math.pi / 1024, 1 / 1024, 0.6 / 1024],
                                             rel=1e-14)
    assert [row.kind for row in t.rows] == ["R", "P", "P"]
    assert [row.counts for row in t.rows] == pytest.approx([1024, 1024, 1024])
    assert not t.steps.flags.writeable


def test_turn_encoders_through_the_puma_gears():
    r = get("puma560")
    gears = [62.6111, 107.815, 53.7063, 76.0364, 71.923, 76.686]
    encs = [Encoder(12, over="turn", slots=2, gear_ratio=g) for g in gears]
    t = resolution_table(r, encs)
    expected = [2 * math.pi / (2 * g * 4096) for g in gears]
    assert t.steps.tolist() == pytest.approx(expected, rel=1e-14)
    text = t.format(deg=True)
    assert "12 bits/turn n=2 z=62.6111" in text and text.count("\n") == 6


def test_prismatic_turn_encoder_needs_a_lead():
    r = get("cartesian3")
    with pytest.raises(ParameterError, match="lead"):
        resolution_table(r, Encoder(10, over="turn"))
    t = resolution_table(r, Encoder(10, over="turn", slots=4, gear_ratio=2, lead=0.005))
    assert t.steps[0] == pytest.approx(0.005 / (4 * 2 * 1024), rel=1e-15)


def test_mixed_bits_per_joint_and_wrong_counts():
    r = get("scara")
    assert [e.bits for e in encoders_for(r, [12, 12, 10, 8])] == [12, 12, 10, 8]
    with pytest.raises(ShapeError, match="4 joints"):
        encoders_for(r, [12, 12])
    with pytest.raises(ParameterError):
        Encoder(8, over="sideways")
    with pytest.raises(ParameterError):
        Encoder(8, slots=4)  # slots belong to over="turn"
    with pytest.raises(ParameterError):
        Encoder(-2)


def test_quantise_examples():
    r = get("cartesian3")
    assert quantise(r, [0.1, 0.5, 0.9], 2).tolist() == [0.0, 0.5, 1.0]
    assert quantise(r, [0.13, 0.12, 0.38], 3).tolist() == [0.125, 0.125, 0.375]
    assert count_values(r, 2, 3).tolist() == [0.0, 0.25, 0.5, 0.75, 1.0]


@settings(derandomize=True, max_examples=60)
@given(name=st.sampled_from(["puma560", "cylindrical3", "scara", "planar2"]),
       bits=st.integers(2, 16), u=st.lists(st.floats(0.0, 1.0), min_size=7, max_size=7))
def test_quantise_is_within_half_a_count_on_the_grid_and_idempotent(name, bits, u):
    r = get(name)
    lo, hi = r.qlim[:, 0], r.qlim[:, 1]
    q = lo + (hi - lo) * np.array(u[:r.n])
    qc = quantise(r, q, bits)
    step = resolution_table(r, bits).steps
    assert np.all(np.abs(qc - q) <= step / 2 + 1e-12)
    k = (qc - lo) / step
    assert np.allclose(k, np.round(k), atol=1e-6)
    assert np.all((qc >= lo) & (qc <= hi))
    assert np.array_equal(quantise(r, qc, bits), qc)


def test_quantise_turn_encoder_stays_inside_the_limits():
    # planar2 joint 2 is limited to +-170 deg; a 3-bit full-turn grid (45 deg per count)
    # rounds 169.9 deg to 180 deg, one count beyond the limit
    r = get("planar2")
    q = np.radians([0.0, 169.9])
    qc = quantise(r, q, Encoder(3, over="turn"))
    assert qc[1] <= r.qlim[1, 1]
    assert qc[1] == pytest.approx(math.radians(135.0))
    batch = quantise(r, np.tile(q, (4, 1)), Encoder(3, over="turn"))
    assert batch.shape == (4, 2)

"""The notes' resolution and accuracy formulas (Lecture 6, section 3) on worked numbers."""
from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from armkit.errors import ParameterError
from armkit.metrics import (accuracy_bound, addressable_points, angular_resolution,
                            control_resolution, cylindrical_resolution, spatial_resolution)


def test_addressable_points_two_to_the_k():
    assert addressable_points(8) == 256
    assert addressable_points(12) == 4096
    assert addressable_points(0) == 1
    assert addressable_points(np.array([1, 10, 16])).tolist() == [2, 1024, 65536]


def test_control_resolution_of_a_prismatic_stroke():
    # R_t = S / 2^k: a 1 m stroke through 8 bits is 3.90625 mm per count
    assert control_resolution(1.0, 8) == pytest.approx(3.90625e-3, rel=0, abs=1e-18)
    # a 500 mm stroke through 12 bits, in mm
    assert control_resolution(500.0, 12) == pytest.approx(0.1220703125, rel=1e-15)
    assert control_resolution([1.0, 2.0], [1, 2]).tolist() == [0.5, 0.5]


def test_angular_resolution_slots_gear_and_partial_rotation():
    # A_c = 2 pi / (n 2^k)
    assert math.degrees(angular_resolution(12)) == pytest.approx(360 / 4096, rel=1e-14)
    assert angular_resolution(8, slots=4) == pytest.approx(2 * math.pi / (4 * 256), rel=1e-15)
    # through a z:1 reduction: 2 pi / (n z 2^k)
    assert angular_resolution(10, slots=2, gear_ratio=50) == pytest.approx(
        2 * math.pi / (2 * 50 * 1024), rel=1e-15)
    # a partial rotation phi: phi / 2^k (270 degrees through 10 bits: 0.263671875 deg)
    assert math.degrees(angular_resolution(10, range=math.radians(270))) == pytest.approx(
        0.263671875, rel=1e-13)


def test_spatial_resolution_and_accuracy_bound():
    # R_s = R_t + 6 sigma
    assert spatial_resolution(3.90625e-3, 0.5e-3) == pytest.approx(6.90625e-3, rel=1e-15)
    assert spatial_resolution(0.001, 0.0) == 0.001
    # control resolution / 2 <= error
    assert accuracy_bound(3.90625e-3) == pytest.approx(1.953125e-3, rel=1e-15)


def test_cylindrical_resolution_worked_numbers():
    # dr = 0.5 mm, dphi = 0.05 deg, dz = 1 mm at the outer reach R = 1 m
    dphi = math.radians(0.05)
    res = cylindrical_resolution(0.5e-3, dphi, 1e-3, 1.0)
    assert res.radial == 0.5e-3
    assert res.angular == pytest.approx(8.726646259971648e-4, rel=1e-14)
    assert res.horizontal == pytest.approx(math.sqrt(0.5e-3 ** 2 + (1.0 * dphi) ** 2), rel=1e-15)
    assert res.vertical == 1e-3
    assert res.total == pytest.approx(1.41829e-3, abs=1e-8)
    assert res.total == pytest.approx(math.hypot(res.horizontal, res.vertical), rel=1e-15)
    # the precision is best at the inner reach: r dphi < R dphi
    inner = cylindrical_resolution(0.5e-3, dphi, 1e-3, 0.2)
    assert inner.angular < res.angular and inner.total < res.total


@pytest.mark.parametrize("call", [
    lambda: control_resolution(1.0, -1),
    lambda: control_resolution(1.0, 1.5),
    lambda: control_resolution(1.0, True),
    lambda: control_resolution(-1.0, 8),
    lambda: control_resolution(float("nan"), 8),
    lambda: control_resolution("far", 8),
    lambda: angular_resolution(8, slots=0),
    lambda: angular_resolution(8, slots=2.5),
    lambda: angular_resolution(8, gear_ratio=0),
    lambda: angular_resolution(8, range=0.0),
    lambda: angular_resolution(8, range=1.0, slots=4),
    lambda: spatial_resolution(0.001, -1e-4),
    lambda: accuracy_bound(float("inf")),
    lambda: cylindrical_resolution(0.001, 0.001, 0.001, -1.0),
    lambda: addressable_points(65),
])
def test_bad_input_raises_value_error(call):
    with pytest.raises(ParameterError) as e:
        call()
    assert isinstance(e.value, ValueError)
    assert "expected" in str(e.value) or "either" in str(e.value)


@settings(derandomize=True, max_examples=50)
@given(stroke=st.floats(1e-3, 10.0), bits=st.integers(0, 24),
       slots=st.integers(1, 1000), z=st.floats(1.0, 500.0))
def test_resolution_times_counts_gives_back_the_range(stroke, bits, slots, z):
    assert control_resolution(stroke, bits) * 2 ** bits == pytest.approx(stroke, rel=1e-15)
    assert angular_resolution(bits, slots=slots, gear_ratio=z) * slots * z * 2 ** bits == \
        pytest.approx(2 * math.pi, rel=1e-14)
    # one more bit halves the step
    assert control_resolution(stroke, bits + 1) == pytest.approx(
        control_resolution(stroke, bits) / 2, rel=1e-15)

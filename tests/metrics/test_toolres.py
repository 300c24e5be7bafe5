"""Tool-point resolution across the envelope, against the notes' cylindrical formulas."""
from __future__ import annotations

import itertools
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from armkit.metrics import (cylindrical_resolution, quantisation_bound, resolution_at,
                            tool_resolution)
from armkit.metrics.toolres import count_vectors, diagonal
from armkit.models import get


@settings(derandomize=True, max_examples=40)
@given(q1=st.floats(-3.0, 3.0), q2=st.floats(0.0, 1.0), q3=st.floats(0.2, 0.8),
       bits=st.integers(6, 16))
def test_cylindrical_arm_matches_dT_at_its_radius(q1, q2, q3, bits):
    r = get("cylindrical3")
    dphi, dz, dr = 2 * math.pi / 2 ** bits, 1.0 / 2 ** bits, 0.6 / 2 ** bits
    expect = cylindrical_resolution(dr, dphi, dz, R=q3).total
    assert resolution_at(r, [q1, q2, q3], bits) == pytest.approx(expect, rel=1e-9)


def test_cylindrical_worst_at_outer_best_at_inner_reach():
    r = get("cylindrical3")
    res = tool_resolution(r, 10, samples=3000, seed=3)
    d = 2 * math.pi / 1024, 0.6 / 1024, 1 / 1024
    worst = cylindrical_resolution(d[1], d[0], d[2], R=0.8).total
    best = cylindrical_resolution(d[1], d[0], d[2], R=0.2).total
    assert res.worst == pytest.approx(worst, rel=1e-9)
    assert res.best == pytest.approx(best, rel=1e-9)
    assert res.q_worst[2] == 0.8 and res.q_best[2] == 0.2
    assert math.hypot(*res.p_worst[:2]) == pytest.approx(0.8)
    assert best < res.median < worst


def test_cartesian_arm_is_uniform():
    r = get("cartesian3")
    res = tool_resolution(r, 8, samples=500)
    assert res.worst == pytest.approx(math.sqrt(3) / 256, rel=1e-12)
    assert res.best == pytest.approx(res.worst, rel=1e-12)
    assert quantisation_bound(r, [0.2, 0.4, 0.6], 8) == pytest.approx(math.sqrt(3) / 512,
                                                                       rel=1e-12)


def test_puma_resolution_varies_over_the_envelope():
    r = get("puma560")
    res = tool_resolution(r, 12, samples=2000)
    assert 0 < res.best < res.median < res.worst
    plain = tool_resolution(r, 12, samples=2000, refine=0)
    assert res.worst >= plain.worst and res.best <= plain.best  # the local search helps
    assert plain.median == res.median
    assert r.within_limits(res.q_worst) and r.within_limits(res.q_best)
    assert resolution_at(r, res.q_worst, 12) == pytest.approx(res.worst, rel=1e-12)
    assert res.p_worst == pytest.approx(r.fk(res.q_worst)[:3, 3])
    # batched evaluation agrees with one-at-a-time
    Q = np.stack([res.q_worst, res.q_best])
    assert resolution_at(r, Q, 12) == pytest.approx([res.worst, res.best], rel=1e-12)


@settings(derandomize=True, max_examples=40)
@given(v=st.lists(st.floats(-1.0, 1.0), min_size=12, max_size=12), n=st.integers(1, 4))
def test_diagonal_is_the_longest_sign_combination(v, n):
    V = np.array(v).reshape(4, 3)[:n]
    brute = max(np.linalg.norm(np.array(s) @ V) for s in itertools.product((-1, 1), repeat=n))
    assert diagonal(V) == pytest.approx(brute, rel=1e-12, abs=1e-15)


def test_count_vectors_are_jacobian_columns_times_steps():
    r = get("planar2")
    q = np.array([0.3, 1.1])
    v = count_vectors(r, q, 9)
    J = r.jacobian(q)[:3]
    steps = np.radians([360.0, 340.0]) / 512
    assert v == pytest.approx((J * steps).T)

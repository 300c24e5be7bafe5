"""The joint-servo Monte Carlo: accuracy, repeatability, ISO 9283 AP/RP, spatial resolution."""
from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from armkit.errors import ParameterError, ShapeError
from armkit.metrics import (addressable_grid, control_resolution, repeatability,
                            spatial_resolution, spatial_resolution_check)
from armkit.metrics.servo import built_robot
from armkit.models import get


@settings(derandomize=True, max_examples=40)
@given(name=st.sampled_from(["puma560", "cylindrical3", "spherical3", "planar2", "scara"]),
       bits=st.integers(8, 16), u=st.lists(st.floats(0.0, 1.0), min_size=6, max_size=6))
def test_noise_free_quantised_robot(name, bits, u):
    r = get(name)
    q = r.qlim[:, 0] + (r.qlim[:, 1] - r.qlim[:, 0]) * np.array(u[:r.n])
    res = repeatability(r, q, bits=bits, sigma=0.0, trials=5)
    assert res.repeatability == 0.0 and res.RP == 0.0 and res.S_l == 0.0
    assert np.array_equal(res.mean, res.A)
    assert res.accuracy == pytest.approx(res.control_error, abs=1e-15)
    # within the tool displacement of half a count on every joint (first order in the step)
    assert res.accuracy <= res.bound * (1 + 1e-3) + 1e-15


def test_the_half_count_bound_is_tight():
    r = get("cylindrical3")
    rng = np.random.default_rng(4)
    ratios = []
    for _ in range(200):
        q = r.qlim[:, 0] + (r.qlim[:, 1] - r.qlim[:, 0]) * rng.random(3)
        res = repeatability(r, q, bits=10, sigma=0.0, trials=1)
        ratios.append(res.accuracy / res.bound)
    assert 0.9 < max(ratios) <= 1.0 + 1e-3


def test_cartesian_iso_rp_of_a_gaussian_cluster():
    # three orthogonal slides with the same sigma: the attained points are an isotropic
    # Gaussian; l = |P - mean| has mean 2 sigma sqrt(2/pi) and sd sigma sqrt(3 - 8/pi)
    r = get("cartesian3")
    s = 1e-4
    res = repeatability(r, [0.5, 0.5, 0.5], bits=8, sigma=s, trials=40_000, seed=11)
    assert res.l_mean / s == pytest.approx(2 * math.sqrt(2 / math.pi), rel=0.01)
    assert res.S_l / s == pytest.approx(math.sqrt(3 - 8 / math.pi), rel=0.02)
    assert res.RP / s == pytest.approx(2 * math.sqrt(2 / math.pi) + 3 * math.sqrt(3 - 8 / math.pi),
                                       rel=0.01)
    assert res.repeatability > res.RP  # the largest of 40000 distances beyond l + 3 S_l
    assert res.accuracy == pytest.approx(res.control_error, abs=4 * s / math.sqrt(40_000))
    assert res.AP == res.accuracy


def test_link_errors_move_the_mean_not_the_scatter():
    r = get("cartesian3")
    a = repeatability(r, [0.4, 0.3, 0.2], bits=10, sigma=1e-4, trials=2000, seed=3)
    b = repeatability(r, [0.4, 0.3, 0.2], bits=10, sigma=1e-4, trials=2000, seed=3,
                      link_sigma=1e-3)
    # the same joint errors; the slides' offsets shift every attained point alike
    shift = b.points - a.points
    assert np.abs(shift - shift[0]).max() < 1e-15
    assert np.linalg.norm(shift[0]) > 5e-4
    assert b.mean - a.mean == pytest.approx(shift[0], abs=1e-15)
    assert b.repeatability == pytest.approx(a.repeatability, rel=1e-9)
    assert b.RP == pytest.approx(a.RP, rel=1e-9)
    assert b.A == pytest.approx(a.A) and b.D == pytest.approx(a.D)
    rb = built_robot(r, 1e-3, np.random.default_rng(0))
    assert rb.links[0].a != 0.0 and rb.links[0].alpha == r.links[0].alpha
    assert built_robot(r, 0.0, np.random.default_rng(0)) is r


@pytest.mark.parametrize("sigma", [2e-4, 1e-3, 4e-3])
def test_spatial_resolution_formula_against_simulation(sigma):
    r = get("cartesian3")
    c = spatial_resolution_check(r, [0.5, 0.5, 0.5], joint=3, bits=8, sigma=[0, 0, sigma],
                                 trials=100_000, seed=1)
    rt = control_resolution(1.0, 8)
    assert c.control_resolution == pytest.approx(rt, rel=1e-9)
    assert c.sigma == pytest.approx(sigma, rel=1e-9)
    assert c.formula == pytest.approx(spatial_resolution(rt, sigma), rel=1e-9)
    assert c.simulated == pytest.approx(c.formula, rel=0.02)


def test_spatial_resolution_of_a_revolute_joint():
    r = get("planar2")
    c = spatial_resolution_check(r, [0.2, 0.5], joint=1, bits=10, sigma=[2e-4, 0],
                                 trials=100_000, seed=2)
    reach = np.linalg.norm(r.fk([0.2, 0.5])[:2, 3])  # sigma along the arc: reach * sigma_1
    assert c.sigma == pytest.approx(reach * 2e-4, rel=1e-3)
    assert c.simulated == pytest.approx(c.formula, rel=0.02)


def test_addressable_grid_and_the_half_grid_accuracy():
    r = get("cartesian3")
    g = addressable_grid(r, 3, joints=(2, 3), q=[0.25, 0.0, 0.0])
    assert g.points.shape == (81, 3)
    assert g.steps.tolist() == [0.125, 0.125]
    ys, xs = np.unique(g.points[:, 1]), np.unique(g.points[:, 0])
    assert np.allclose(np.diff(ys), 0.125) and np.allclose(np.diff(xs), 0.125)
    # Fig. 6.5: a target never lies further than half a grid cell from an addressable point
    rng = np.random.default_rng(0)
    targets = np.column_stack([rng.random(500), rng.random(500), np.full(500, 0.25)])
    d = np.linalg.norm(g.points[None] - targets[:, None], axis=2).min(axis=1)
    assert d.max() <= math.hypot(0.0625, 0.0625) + 1e-12
    assert d.max() > 0.8 * math.hypot(0.0625, 0.0625)


@pytest.mark.parametrize("call, err", [
    (lambda r: repeatability(r, [0.5, 0.5], bits=8, sigma=0, trials=3), ShapeError),
    (lambda r: repeatability(r, [0.5] * 3, bits=8, sigma=-1, trials=3), ParameterError),
    (lambda r: repeatability(r, [0.5] * 3, bits=8, sigma=[0, 0], trials=3), ShapeError),
    (lambda r: repeatability(r, [0.5] * 3, bits=8, sigma=0, trials=0), ParameterError),
    (lambda r: repeatability(r, np.zeros((2, 3)), bits=8, sigma=0, trials=3), ParameterError),
    (lambda r: repeatability(r, [0.5, 0.5, 1.5], bits=8, sigma=0, trials=3), ParameterError),
    (lambda r: repeatability(r, [0.5] * 3, bits=8, sigma=0, trials=3, link_sigma=-1),
     ParameterError),
    (lambda r: spatial_resolution_check(r, [0.5] * 3, joint=4, bits=8, sigma=0),
     ParameterError),
    (lambda r: addressable_grid(r, 12, joints=(1, 2)), ParameterError),
    (lambda r: addressable_grid(r, 2, joints=(1, 1)), ParameterError),
])
def test_bad_input(call, err):
    with pytest.raises(err):
        call(get("cartesian3"))

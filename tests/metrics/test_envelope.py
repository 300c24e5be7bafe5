"""The sampled work envelope: reach, stroke, voxel volume, the analytic shells, wrist centre."""
from __future__ import annotations

import math

import numpy as np
import pytest

from armkit.errors import ParameterError
from armkit.metrics import analytic_envelope, compare_envelope, workspace, wrist_point
from armkit.models import get

CYL_VOLUME = math.pi * (0.8 ** 2 - 0.2 ** 2) * 1.0  # r in [0.2, 0.8] m, z in [0.5, 1.5] m


def test_cylindrical_envelope_converges_to_its_analytic_shell():
    r = get("cylindrical3")
    env = analytic_envelope(r)
    assert env.kind == "cylinder shell"
    assert env.volume == pytest.approx(CYL_VOLUME, rel=1e-14)
    assert (env.reach_horizontal, env.reach_vertical) == pytest.approx((0.8, 1.5))
    assert (env.stroke_horizontal, env.stroke_vertical) == pytest.approx((0.6, 1.0))
    errors = []
    for samples, voxel in ((60_000, 0.1), (600_000, 0.05)):
        c = compare_envelope(r, samples=samples, voxel=voxel, seed=1)
        ws = c.sampled
        assert c.outside < 1e-12  # no sampled point outside the shell
        for name, (a, s, diff) in c.figures.items():
            assert s <= a + 1e-12, name  # sampled extremes approach from inside
            assert abs(diff) < 5e-3, name
        # occupied voxels over-, interior voxels under-estimate the shell
        assert ws.volume_inner < CYL_VOLUME < ws.volume
        errors.append((abs(ws.volume / CYL_VOLUME - 1),
                       abs(ws.volume_estimate / CYL_VOLUME - 1)))
    # halving the voxel about halves the surface excess of the occupied count (14.5 % -> 8.6 %)
    assert errors[1][0] < 0.65 * errors[0][0] and errors[1][0] < 0.1
    # and the midpoint of the bracket converges too (-8.6 % -> -3.5 %)
    assert errors[1][1] < 0.5 * errors[0][1] and errors[1][1] < 0.05


def test_cartesian_box_and_spherical_shell():
    box = compare_envelope(get("cartesian3"), samples=200_000, voxel=0.05)
    assert box.analytic.kind == "box" and box.analytic.volume == pytest.approx(1.0)
    assert box.outside < 1e-12
    assert box.sampled.extent == pytest.approx([1, 1, 1], abs=5e-3)
    assert box.sampled.volume_inner < 1.0 < box.sampled.volume
    sph = compare_envelope(get("spherical3"), samples=300_000, voxel=0.06)
    a = sph.analytic
    # rho in [0.3, 1.0] m about (0, 0, 0.5), polar angle up to 120 deg, full azimuth
    expect = 2 * math.pi * (1 - 0.3 ** 3) / 3 * (1 - math.cos(math.radians(120)))
    assert a.kind == "sphere shell" and a.volume == pytest.approx(expect, rel=1e-12)
    assert a.reach_vertical == pytest.approx(1.5) and a.reach_horizontal == pytest.approx(1.0)
    assert a.stroke_vertical == pytest.approx(1.0 + 0.5)  # from z = 0.5 - 1.0 cos 60 deg
    assert sph.outside < 1e-9
    assert sph.sampled.volume_inner < a.volume < sph.sampled.volume
    assert abs(sph.figures["reach_vertical"][2]) < 1e-3


def test_non_basic_arms_have_no_analytic_envelope():
    for name in ("puma560", "scara", "planar2", "elbow3"):
        with pytest.raises(ParameterError, match="no analytic envelope"):
            analytic_envelope(get(name))


def test_puma_reach_and_stroke():
    r = get("puma560")
    ws = workspace(r, samples=200_000, seed=2)
    # horizontal reach: a2 + d4 stretched out, seen from the base axis with the d3 offset
    reach = math.hypot(0.4318 + math.hypot(0.0203, 0.4318), 0.15005)
    assert ws.reach_horizontal <= reach + 1e-9
    assert ws.reach_horizontal > reach - 0.02
    assert ws.r_min >= 0.15005 - 1e-9  # the shoulder offset d3 keeps the tool off the axis
    assert ws.stroke_horizontal == pytest.approx(ws.reach_horizontal - ws.r_min)
    assert ws.stroke_vertical == pytest.approx(ws.reach_vertical - ws.z_min)
    # the q recorded for the reach reproduces it
    p = r.fk(ws.q_reach_horizontal)[:3, 3]
    assert math.hypot(p[0], p[1]) == pytest.approx(ws.reach_horizontal, rel=1e-12)
    assert r.fk(ws.q_reach_vertical)[2, 3] == pytest.approx(ws.reach_vertical, rel=1e-12)


def test_seeded_and_independent_of_chunking():
    r = get("scara")
    a = workspace(r, samples=30_000, seed=5, voxel=0.03)
    b = workspace(r, samples=30_000, seed=5, voxel=0.03, chunk=7_000)
    c = workspace(r, samples=30_000, seed=6, voxel=0.03)
    assert np.array_equal(a.points, b.points)
    assert a.summary() == b.summary()
    assert not np.array_equal(a.points, c.points)


def test_points_are_bounded_and_progress_reported():
    calls = []
    ws = workspace(get("planar2"), samples=50_000, keep=1000, chunk=20_000,
                   progress=lambda d, t: calls.append((d, t)))
    assert ws.points.shape == (1000, 3)
    assert calls == [(20_000, 50_000), (40_000, 50_000), (50_000, 50_000)]
    assert ws.samples == 50_000


def test_wrist_centre_of_the_puma():
    r = get("puma560")
    w, k = wrist_point(r)
    assert k == 3
    rng = np.random.default_rng(0)
    q = r.qlim[:, 0] + (r.qlim[:, 1] - r.qlim[:, 0]) * rng.random((20, 6))
    o4 = r.link_poses(q)[:, 4, :3, 3]  # frames 4 and 5 share the wrist centre
    assert w.fk(q[:, :3])[:, :3, 3] == pytest.approx(o4, abs=1e-12)
    ws = workspace(r, samples=50_000, point="wrist")
    assert ws.point == "wrist" and ws.reach_horizontal <= 0.8772
    with pytest.raises(ParameterError, match="no spherical wrist"):
        wrist_point(get("panda"))
    _, k3 = wrist_point(get("elbow3"))  # a 3-joint arm: the flange
    assert k3 == 3


@pytest.mark.parametrize("kw", [dict(samples=0), dict(samples=1.5), dict(samples=10, voxel=-1),
                                dict(samples=10, voxel=1e-6), dict(samples=10, point="elbow"),
                                dict(samples=10, keep=-1)])
def test_bad_input(kw):
    with pytest.raises(ParameterError):
        workspace(get("planar2"), **kw)


def test_figures_are_measured_in_the_base_frame():
    from armkit.spatial import rotz, transl

    r = get("cylindrical3")
    moved = r.replace(base=transl([1.0, -2.0, 0.5]) @ rotz(0.7, homogeneous=True))
    a = workspace(r, samples=20_000, voxel=0.05, seed=3)
    b = workspace(moved, samples=20_000, voxel=0.05, seed=3)
    for key in ("reach_horizontal", "reach_vertical", "stroke_horizontal", "stroke_vertical"):
        assert getattr(b, key) == pytest.approx(getattr(a, key), abs=1e-12)
    assert b.volume == pytest.approx(a.volume, rel=1e-3)  # the voxel grid moves with the base
    assert b.points == pytest.approx(a.points @ moved.base[:3, :3].T + moved.base[:3, 3])


@pytest.mark.parametrize("name", ["puma560", "stanford", "panda", "scara", "elbow3_offset"])
def test_every_point_within_the_reach_bound(name):
    from armkit.metrics.envelope import reach_bound

    r = get(name)
    ws = workspace(r, samples=20_000)
    d = np.linalg.norm(ws.points - r.base[:3, 3], axis=1)
    assert d.max() <= reach_bound(r) + 1e-12
    assert ws.volume_inner <= ws.volume_estimate <= ws.volume

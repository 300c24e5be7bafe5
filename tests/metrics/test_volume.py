"""The envelope volume corrected for the boundary layer (issue 14, item 6): within 2 % of
the analytic volume of the box, the cylinder shell and the sphere shell at the default
voxel, with an honest standard error. The analytic volumes are derived here from the zoo
robots' joint limits."""
from __future__ import annotations

import math

import numpy as np
import pytest

from armkit.metrics import analytic_envelope, workspace
from armkit.metrics.voxels import volume_from_counts
from armkit.models import get


def box_volume() -> float:
    r = get("cartesian3")                      # three orthogonal slides
    return float(np.prod(r.qlim[:, 1] - r.qlim[:, 0]))


def cylinder_volume() -> float:
    r = get("cylindrical3")                    # base rotation, vertical slide, radial slide
    (a0, a1), (z0, z1), (r0, r1) = r.qlim
    assert a1 - a0 == pytest.approx(2 * math.pi)
    return math.pi * (r1 ** 2 - r0 ** 2) * (z1 - z0)


def sphere_volume() -> float:
    r = get("spherical3")                      # base rotation, elevation, radial slide
    (a0, a1), (e0, e1), (p0, p1) = r.qlim
    assert a1 - a0 == pytest.approx(2 * math.pi) and e0 == -e1
    # the elevation joint at 0 points the slide along the base axis, so with the full base
    # rotation the slide sweeps polar angles 0..e1 about the elevation axis' meeting point
    T = r.fk([0.0, 0.0, p1])
    centre = r.fk([0.0, 0.0, p0])[:3, 3] - p0 * T[:3, 2]
    np.testing.assert_allclose((T[:3, 3] - centre) / p1, [0, 0, 1], atol=1e-12)
    return 2 * math.pi / 3 * (p1 ** 3 - p0 ** 3) * (1 - math.cos(e1))


CASES = {"cartesian3": box_volume, "cylindrical3": cylinder_volume,
         "spherical3": sphere_volume}


@pytest.mark.parametrize("name", sorted(CASES))
def test_volume_estimate_within_2_percent(name: str) -> None:
    V = CASES[name]()
    r = get(name)
    assert V == pytest.approx(analytic_envelope(r).volume, rel=1e-12)
    ws = workspace(r, samples=400_000)
    err = ws.volume_estimate / V - 1
    assert abs(err) < 0.02, err
    assert 0 < ws.volume_stderr < 0.01 * V
    assert abs(err) * V < 5 * ws.volume_stderr + 0.005 * V
    # the raw counts keep their meaning: the truth lies between the inner and occupied counts
    assert ws.volume_inner < V < ws.volume
    assert ws.summary()["volume_stderr"] == ws.volume_stderr


def test_cylinder_shell_of_the_issue() -> None:
    ws = workspace(get("cylindrical3"), samples=400_000)
    assert ws.volume == pytest.approx(2.1137, abs=1e-3)            # occupied voxels: +12 %
    assert ws.volume_estimate == pytest.approx(cylinder_volume(), rel=0.01)


def test_stderr_matches_the_scatter_over_seeds() -> None:
    r = get("cylindrical3")
    runs = [workspace(r, samples=100_000, seed=s, keep=0) for s in range(6)]
    est = np.array([w.volume_estimate for w in runs])
    se = np.mean([w.volume_stderr for w in runs])
    assert 0.3 < np.std(est, ddof=1) / se < 3.0


def test_volume_from_counts_small_cases() -> None:
    assert volume_from_counts(np.zeros((4, 4, 4), dtype=np.uint8), 0.1) == (0.0, 0.0)
    one = np.zeros((5, 5, 5), dtype=np.uint8)
    one[2, 2, 2] = 7                            # a lone voxel: nothing to fit, counts whole
    v, _ = volume_from_counts(one, 0.1)
    assert v == pytest.approx(1e-3)
    # a uniform slab half filling its top layer of voxels
    rng = np.random.default_rng(1)
    p = rng.uniform([0, 0, 0], [1, 1, 0.55], (11_000, 3))   # 20 per full voxel
    c = np.zeros((12, 12, 8), dtype=np.uint8)
    np.add.at(c, tuple(np.floor(p / 0.1).astype(int).T + 1), 1)
    v, se = volume_from_counts(c, 0.1)
    assert abs(v - 0.55) < 3 * se and se < 0.02       # occupied voxels: 0.6

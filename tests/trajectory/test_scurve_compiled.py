"""The compiled S-curve planner against the plain-Python reference path, in one process.

``scurve`` answers from ``_scurve_kernels`` when numba is on and falls back to
``scurve._reference`` (the numba-less path) for anything unusual; both must give the same
trajectory: the same arithmetic in the same order, so the same numbers (1e-12 allowed).
"""
from __future__ import annotations

import sys

import numpy as np
import pytest

from armkit import _accel
from armkit.errors import NonFiniteError, ParameterError
from armkit.trajectory import scurve

S = sys.modules["armkit.trajectory.scurve"]
CASES = 400 if _accel.ENABLED else 40      # the kernels run as plain Python without numba


def _same(fast, ref) -> None:
    assert fast.duration == pytest.approx(ref.duration, abs=1e-12, rel=0)
    assert fast.shape == ref.shape and fast.kind == ref.kind == "scurve"
    assert fast.breaks.shape == ref.breaks.shape
    assert fast.coefficients.shape == ref.coefficients.shape
    np.testing.assert_allclose(fast.breaks, ref.breaks, rtol=0, atol=1e-12)
    scale = 1.0 + np.abs(ref.coefficients).max()
    np.testing.assert_allclose(fast.coefficients, ref.coefficients, rtol=0, atol=1e-12 * scale)
    assert fast.duration == fast.breaks[-1]


def _random_case(rng: np.random.Generator, k: int):
    n = int(rng.integers(1, 8))
    q0 = rng.normal(size=n) * 2.0
    qf = q0 + rng.normal(size=n) * rng.choice([1e-3, 1.0, 10.0])
    if k % 5 == 0:
        qf[0] = q0[0]                       # a joint that does not move
    lim = [rng.uniform(0.1, 10.0, n) if rng.random() < 0.7 else float(rng.uniform(0.1, 10.0))
           for _ in range(3)]
    return q0, qf, lim


@pytest.mark.parametrize("sync", ["normalized", "time", "none"])
def test_compiled_matches_reference(sync: str) -> None:
    rng = np.random.default_rng(15)
    checked = 0
    for k in range(CASES):
        q0, qf, (v, a, j) = _random_case(rng, k)
        fast = S._compiled(q0, qf, v, a, j, sync)
        ref = S._reference(q0, qf, vmax=v, amax=a, jmax=j, sync=sync)
        if fast is None:                    # only "no motion" is left to the reference
            assert np.array_equal(q0, qf)
            continue
        _same(fast, ref)
        t = np.linspace(-0.1, ref.duration + 0.1, 37)
        for x, y in zip(fast(t), ref(t)):
            np.testing.assert_allclose(x, y, rtol=0, atol=1e-12 * (1.0 + np.abs(y).max()))
        checked += 1
    assert checked > CASES * 0.9


def test_bench_case_and_shapes() -> None:
    q0 = np.array([0.0, -0.5, 0.3, 1.0, -1.2, 0.4])
    qf = np.array([1.2, 0.7, -0.9, -0.5, 0.8, 2.0])
    vmax = np.array([2.0, 1.5, 2.5, 3.0, 3.0, 4.0])
    amax = np.array([4.0, 3.0, 5.0, 8.0, 8.0, 10.0])
    jmax = np.array([20.0, 15.0, 25.0, 40.0, 40.0, 50.0])
    for sync in ("normalized", "time", "none"):
        for lim in ((vmax, amax, jmax), (2.0, 4.0, 20)):
            fast = S._compiled(q0, qf, *lim, sync)
            assert fast is not None
            _same(fast, S._reference(q0, qf, vmax=lim[0], amax=lim[1], jmax=lim[2], sync=sync))
    # a scalar joint, a (2, 3) joint shape, lists
    _same(S._compiled(0.0, 10.0, 2.0, 1.0, 1.0, "time"),
          S._reference(0.0, 10.0, vmax=2.0, amax=1.0, jmax=1.0, sync="time"))
    _same(S._compiled(q0.reshape(2, 3), qf.reshape(2, 3), vmax.reshape(2, 3), 4.0, 20.0,
                      "none"),
          S._reference(q0.reshape(2, 3), qf.reshape(2, 3), vmax=vmax.reshape(2, 3),
                       amax=4.0, jmax=20.0, sync="none"))
    _same(S._compiled(q0.tolist(), qf.tolist(), 2.0, 4.0, 20.0, "time"),
          S._reference(q0.tolist(), qf.tolist(), vmax=2.0, amax=4.0, jmax=20.0, sync="time"))


def test_deferred_pieces_behave_like_built_ones() -> None:
    q0, qf = np.zeros(3), np.array([1.0, -2.0, 0.5])
    traj = scurve(q0, qf, vmax=[1.0, 2.0, 3.0], amax=2.0, jmax=np.array([5.0, 6.0, 7.0]),
                  sync="time")
    ref = S._reference(q0, qf, vmax=[1.0, 2.0, 3.0], amax=2.0, jmax=np.array([5.0, 6.0, 7.0]),
                       sync="time")
    fast = S._compiled(q0, qf, np.array([1.0, 2.0, 3.0]), 2.0, np.array([5.0, 6.0, 7.0]), "time")
    assert repr(fast) == repr(ref) == repr(traj)
    with pytest.raises(ValueError):
        fast._c[0, 0, 0] = 1.0              # read-only once built, like every Trajectory
    back = S._compiled(qf, q0, 1.0, 2.0, 5.0, "none")
    joined = fast.then(back)
    assert joined.duration == pytest.approx(ref.duration + back.duration)
    assert joined.segments == fast.segments + back.segments
    assert fast.peaks().velocity.tolist() == pytest.approx(ref.peaks().velocity.tolist())


def test_bad_input_is_reported_by_the_reference_path() -> None:
    with pytest.raises(NonFiniteError):
        scurve([0.0, np.nan], [1.0, 1.0], vmax=1.0, amax=1.0, jmax=1.0)
    with pytest.raises(ParameterError):
        scurve([0.0, 0.0], [1.0, 1.0], vmax=np.array([1.0, -1.0]), amax=1.0, jmax=1.0)
    with pytest.raises(ParameterError):
        scurve([0.0, 0.0], [1.0, 1.0], vmax=1.0, amax=float("inf"), jmax=1.0, sync="time")
    with pytest.raises(ParameterError):
        scurve([0.0, 0.0], [1.0, 1.0], vmax=1.0, amax=1.0, jmax=1.0, sync="fast")
    still = scurve([1.0, 2.0], [1.0, 2.0], vmax=1.0, amax=1.0, jmax=1.0)
    assert still.duration == 0.0

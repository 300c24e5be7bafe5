"""Simulation size (issue 14, item 2): a documented limit on the recorded samples, a
thinned record, progress reports; on the CLI one line instead of a MemoryError."""
from __future__ import annotations

import time

import numpy as np
import pytest

import armkit
from armkit.cli import main
from armkit.dynamics.simulate import MAX_SAMPLES
from armkit.errors import ParameterError
from armkit.models import get

PUMA = get("puma560")


@pytest.mark.parametrize("t_end, dt", [(1e9, 1e-3), (100.0, 1e-6), (1e300, 1.0)])
def test_too_many_samples_is_refused_at_once(t_end: float, dt: float) -> None:
    t0 = time.perf_counter()
    with pytest.raises(ParameterError, match="at most 1,000,000 recorded samples"):
        armkit.simulate(PUMA, PUMA.poses["ready"], np.zeros(6), t_end=t_end, dt=dt)
    assert time.perf_counter() - t0 < 1.0
    assert MAX_SAMPLES == 1_000_000


@pytest.mark.parametrize("how", ["compiled", "callable", "stiction", "adaptive"])
def test_record_every_keeps_the_same_samples(how: str) -> None:
    kw: dict = {"friction": how == "stiction"}
    if how == "callable":
        kw["torque"] = lambda t, q, qd: np.zeros(6)
    if how == "adaptive":
        kw["method"] = "adaptive"
    q0, v0 = PUMA.poses["nominal"], np.full(6, 0.3)
    full = armkit.simulate(PUMA, q0, v0, t_end=0.5, dt=1e-3, **kw)
    thin = armkit.simulate(PUMA, q0, v0, t_end=0.5, dt=1e-3, record_every=7, **kw)
    idx = np.r_[np.arange(0, 501, 7), 500]
    np.testing.assert_array_equal(thin.t, full.t[idx])
    np.testing.assert_allclose(thin.q, full.q[idx], rtol=0, atol=1e-12)
    np.testing.assert_allclose(thin.qd, full.qd[idx], rtol=0, atol=1e-12)
    assert thin.ok and thin.steps == full.steps


def test_record_every_makes_a_long_run_possible() -> None:
    r = get("planar2")
    run = armkit.simulate(r, [0.1, 0.0], [0, 0], t_end=500.0, dt=1e-3, record_every=1000)
    assert run.ok and run.t.shape == (501,) and run.steps == 500_000
    with pytest.raises(ParameterError, match="record_every"):
        armkit.simulate(r, [0.1, 0.0], [0, 0], t_end=1.0, dt=0.1, record_every=0)


@pytest.mark.parametrize("method, friction", [("rk4", False), ("rk4", True),
                                              ("adaptive", True)])
def test_progress_is_reported(method: str, friction: bool) -> None:
    seen: list[tuple[float, float]] = []
    armkit.simulate(PUMA, PUMA.poses["nominal"], np.full(6, 0.3), t_end=20.0, dt=1e-3,
                    method=method, friction=friction, record_every=100,
                    progress=lambda t, T: seen.append((t, T)))
    assert seen and all(T == 20.0 for _, T in seen)
    ts = [t for t, _ in seen]
    assert ts == sorted(ts) and 0 < ts[0] and ts[-1] == 20.0


def test_diverging_run_keeps_its_last_valid_state_when_thinned() -> None:
    r = get("planar2")
    run = armkit.simulate(r, [0, 0], [0, 0], t_end=1.0, dt=1e-2, record_every=10,
                          torque=lambda t, q, qd: np.array([1e300, 0.0]) * (1 + t * 1e10))
    assert not run.ok and np.isfinite(run.q).all() and run.t[-1] < 1.0


def test_cli_refuses_huge_runs_in_one_line(capsys) -> None:  # type: ignore[no-untyped-def]
    for argv in (["--t-end", "1e9"], ["--t-end", "100", "--dt", "1e-6"]):
        t0 = time.perf_counter()
        code = main(["simulate", "puma560", *argv])
        err = capsys.readouterr().err
        assert code == 2 and err.count("\n") == 1 and "at most 1,000,000" in err
        assert "--record-every" in err and time.perf_counter() - t0 < 2.0


def test_cli_long_run_shows_progress_on_stderr(capsys) -> None:  # type: ignore[no-untyped-def]
    code = main(["simulate", "planar2", "--t-end", "150", "--record-every", "100", "--json"])
    cap = capsys.readouterr()
    assert code == 0 and '"samples": 1501' in cap.out
    assert "simulate: t = " in cap.err and "of 150 s" in cap.err and "simulate: done" in cap.err
    code = main(["simulate", "planar2", "--t-end", "1"])
    assert code == 0 and capsys.readouterr().err == ""

"""Long fuzzing and soak runs (``make soak``; skipped by ``make test``).

Each is a bigger, seeded version of a property the regular suite checks on a few cases.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from armkit import models
from armkit.errors import ValError

pytestmark = pytest.mark.soak
ROOT = Path(__file__).resolve().parents[1]


def test_puma_closed_form_round_trip_100k():
    r = models.get("puma560")
    rng = np.random.default_rng(2026)
    Q = rng.uniform(r.qlim[:, 0], r.qlim[:, 1], (100_000, 6))
    T = r.fk(Q)
    found = np.zeros(len(Q), dtype=bool)
    for branch in r.ik_all(T):
        ok = np.asarray(branch.ok)
        q = np.asarray(branch.q)
        assert np.abs(r.fk(q[ok]) - T[ok]).max() < 1e-9     # every ok branch reproduces T
        d = np.abs(np.angle(np.exp(1j * (q - Q)))).max(axis=1)
        found |= ok & (d < 1e-6)
    assert found.mean() > 0.999          # the original q is among the solutions (off-singular)


def test_panda_numeric_ik_500_targets():
    r = models.get("panda")
    rng = np.random.default_rng(7)
    Q = rng.uniform(r.qlim[:, 0], r.qlim[:, 1], (500, 7))
    res = r.ik(r.fk(Q))
    ok = np.asarray(res.ok)
    assert ok.all()
    assert np.abs(r.fk(np.asarray(res.q)) - r.fk(Q)).max() < 1e-9
    assert np.all(r.within_limits(np.asarray(res.q)))


def test_scurve_limits_5000_moves():
    from armkit.trajectory import scurve

    rng = np.random.default_rng(11)
    for _ in range(5000):
        q0, qf = rng.uniform(-3, 3, 2)
        vmax, amax, jmax = rng.uniform(0.1, 5), rng.uniform(0.1, 10), rng.uniform(0.1, 50)
        tr = scurve(q0, qf, vmax=vmax, amax=amax, jmax=jmax)
        t = np.linspace(0, tr.duration, 400)
        q, qd, qdd = tr(t)
        assert abs(q[-1] - qf) < 1e-9 and abs(q[0] - q0) < 1e-12
        assert np.abs(qd).max() <= vmax * (1 + 1e-9)
        assert np.abs(qdd).max() <= amax * (1 + 1e-9)
        assert np.abs(tr.jerk(t)).max() <= jmax * (1 + 1e-9)


def test_val_mutated_programs_3000():
    from armkit import val

    sources = [(ROOT / "examples" / "val" / n).read_text().splitlines()
               for n in ("pick_and_place.val", "chute_to_box.val", "palletise.val")]
    cells = [str(ROOT / "examples" / "cells" / n)
             for n in ("pick_and_place.yaml", "chute_to_box.yaml", "palletise.yaml")]
    words = ["MOVE", "MOVES", "APPRO", "DEPART", "SPEED", "SIGNAL", "WAIT", "GOTO", "IF",
             "END", "FOR", "CALL", ",", "(", ")", "-", "9e99", "#X", "PART", "0", "LEFTY"]
    rng = np.random.default_rng(5)
    outcomes = {"ok": 0, "fault": 0, "error": 0}
    for k in range(3000):
        i = int(rng.integers(3))
        lines = list(sources[i])
        for _ in range(int(rng.integers(1, 4))):
            j = int(rng.integers(len(lines)))
            op = int(rng.integers(4))
            if op == 0:
                del lines[j]
            elif op == 1:
                lines.insert(j, lines[int(rng.integers(len(lines)))])
            elif op == 2:
                toks = lines[j].split()
                toks.insert(int(rng.integers(len(toks) + 1)), str(rng.choice(words)))
                lines[j] = " ".join(toks)
            else:
                lines[j] = lines[j][: int(rng.integers(len(lines[j]) + 1))]
        try:
            res = val.run("\n".join(lines), cell=cells[i], max_time=120.0)
        except ValError:
            outcomes["error"] += 1
            continue
        outcomes["ok" if res.ok else "fault"] += 1
        if not res.ok:
            assert isinstance(res.error, ValError) and res.error.line >= 0
    assert all(v > 0 for v in outcomes.values()), outcomes


def test_closed_form_ik_every_branch_at_singularities_260k(capsys):
    """Issue 14, item 4: 10,000 targets per robot and singular class (26 classes), each
    solved by ik (from ready and from a random q0) and ik_all; every ok verified."""
    import sys

    sys.path.insert(0, str(ROOT / "tests" / "kinematics" / "ik"))
    import ik_fuzz

    lines: list[str] = []
    counts = ik_fuzz.fuzz(10_000, 2026, report=lines.append)
    with capsys.disabled():
        print("\n" + "\n".join(lines))
    # known residual: with the boom within 1e-9 rad of vertical the wrist centre's
    # sqrt(r^2 - h^2) is below rounding, so theta2 is taken as 0; with the wrist also
    # within 1e-8 of theta5 = 0 the exact wrist for that arm may fall just outside the
    # theta4/theta6 limits (1 target in 10,000; the set within tol is a continuum in
    # theta2 there, which the closed form does not search)
    known = {("stanford", "wrist and boom vertical"): 1e-3}
    for key, c in counts.items():
        assert c["wrong"] == 0, (key, c)
        need = c["n"] * (1.0 - known.get(key, 0.0))
        assert min(c["ik"], c["ik_q0"], c["all"]) >= need, (key, c)


def test_puma_at_rest_stays_at_rest_for_10000_s():
    import armkit

    r = models.get("puma560")
    q0 = r.poses["ready"]
    for method in ("rk4", "adaptive"):
        run = armkit.simulate(r, q0, np.zeros(6), t_end=1e4, dt=2e-2, method=method,
                              record_every=5000)
        assert run.ok and run.t[-1] == 1e4
        assert np.abs(run.q - q0).max() < 1e-9 and np.abs(run.qd).max() < 1e-9

"""The hard cases of tests/data/ik_hard_cases.json (near-singular, on limits, tiny moves)."""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from armkit.kinematics.ik import IKStatus, ik, ik_all
from armkit.models import get

DATA = Path(__file__).resolve().parents[2] / "data" / "ik_hard_cases.json"
CASES = json.loads(DATA.read_text())["cases"]


@pytest.mark.parametrize("case", CASES, ids=[f"{c['robot']}-{c['kind']}-{i}"
                                             for i, c in enumerate(CASES)])
def test_hard_case(case):
    robot = get(case["robot"])
    T = np.array(case["T"])
    q = np.array(case["q"])
    if case["kind"] != "tiny_move":
        np.testing.assert_allclose(robot.fk(q), T, atol=1e-15)
    if case["q0"] is None:
        sols = ik_all(robot, T, q0=q)
        hits = [s for s in sols if s.q is not None and np.allclose(s.q, q, atol=1e-6)]
        assert hits, sols
        s = hits[0]
        assert s.ok, s
        assert s.residual[0] <= 1e-9 and s.residual[1] <= 1e-9
        assert robot.within_limits(s.q)
        if case["kind"] == "singular":
            assert s.status == IKStatus.SINGULAR
        # ik picks the same branch when started there
        r = ik(robot, T, q0=q)
        assert r.ok and np.allclose(r.q, s.q, atol=1e-9)
    else:
        r = ik(robot, T, q0=np.array(case["q0"]), method="numeric")
        assert r.ok, r
        assert robot.within_limits(r.q)
        np.testing.assert_allclose(robot.fk(r.q)[:3, 3], T[:3, 3], atol=1e-9)
        if case["kind"] == "tiny_move":
            assert np.max(np.abs(r.q - q)) < 1e-5    # a tiny move stays on the branch

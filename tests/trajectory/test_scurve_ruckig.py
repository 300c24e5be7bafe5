"""S-curve durations and samples against ruckig (tests/data/scurve_ruckig.json, made by
tests/data/make_reference.py with ruckig; see tests/data/README.md)."""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from armkit.trajectory import scurve, scurve_time

REF = Path(__file__).resolve().parents[1] / "data" / "scurve_ruckig.json"

pytestmark = pytest.mark.skipif(not REF.exists(),
                                reason="tests/data/scurve_ruckig.json has not been generated")


@pytest.fixture(scope="module")
def ref():
    return json.loads(REF.read_text())


def test_single_dof_durations_and_samples(ref):
    assert len(ref["single"]) >= 10
    kinds = {case["kind"].split()[0] for case in ref["single"]}
    assert {"random", "short", "amax"} <= kinds    # all three kinds of profile are covered
    for case in ref["single"]:
        traj = scurve(0.0, case["distance"], vmax=case["vmax"], amax=case["amax"],
                      jmax=case["jmax"])
        assert abs(traj.duration - case["duration"]) < 1e-6, case
        assert abs(scurve_time(0.0, case["distance"], vmax=case["vmax"], amax=case["amax"],
                               jmax=case["jmax"]) - case["duration"]) < 1e-6
        # sample at ruckig's times, scaled to our (equal within 1e-6) duration
        t = np.asarray(case["sample_t"]) * traj.duration / case["duration"]
        q, qd, qdd = traj(t)
        scale = max(1.0, abs(case["distance"]))
        np.testing.assert_allclose(q, case["sample_q"], atol=1e-6 * scale)
        np.testing.assert_allclose(qd, case["sample_qd"], atol=1e-6 * max(1.0, case["vmax"]))
        np.testing.assert_allclose(qdd, case["sample_qdd"],
                                   atol=1e-5 * max(1.0, case["amax"], case["jmax"]))


def test_multi_dof_duration(ref):
    for case in ref["multi"]:
        d = np.asarray(case["distance"])
        lims = {"vmax": case["vmax"], "amax": case["amax"], "jmax": case["jmax"]}
        times = scurve_time(np.zeros_like(d), d, **lims)
        np.testing.assert_allclose(times, case["independent_min_durations"], atol=1e-6)
        free = scurve(np.zeros_like(d), d, sync="none", **lims)
        assert abs(free.duration - case["duration"]) < 1e-6
        # ruckig's time synchronisation: all joints together, each its own profile
        timed = scurve(np.zeros_like(d), d, sync="time", **lims)
        assert abs(timed.duration - case["duration"]) < 1e-6
        q, qd, qdd = timed(np.linspace(0.0, timed.duration, 2001))
        np.testing.assert_allclose(q[-1], d, atol=1e-9)
        assert np.all(np.abs(qd) <= np.asarray(case["vmax"]) * (1 + 1e-9))
        assert np.all(np.abs(qdd) <= np.asarray(case["amax"]) * (1 + 1e-9))
        assert np.all(np.abs(timed.jerk(np.linspace(0, timed.duration, 2001)))
                      <= np.asarray(case["jmax"]) * (1 + 1e-9))
        # all joints together on a straight line can only take as long or longer
        assert scurve(np.zeros_like(d), d, **lims).duration >= case["duration"] - 1e-9

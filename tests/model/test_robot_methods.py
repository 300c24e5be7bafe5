"""Every Robot method that forwards to a layer function has that function's real
signature (so help(robot.ik) shows the options) and a docstring that names them."""
from __future__ import annotations

import importlib
import inspect

import pytest

from armkit import Robot
from armkit.model.robot import FORWARDED


def _layer(path: str):
    module, name = path.rsplit(".", 1)
    return getattr(importlib.import_module(module), name)


def _params(f, skip: int):
    return [(p.name, p.kind, p.default) for p in
            list(inspect.signature(f).parameters.values())[skip:]]


@pytest.mark.parametrize("method", sorted(FORWARDED))
def test_signature_matches_the_layer_function(method):
    mine = _params(getattr(Robot, method), 1)           # without self
    theirs = _params(_layer(FORWARDED[method]), 1)      # without robot
    assert mine == theirs


@pytest.mark.parametrize("method", sorted(FORWARDED))
def test_no_hidden_options(method):
    kinds = {p.kind for p in inspect.signature(getattr(Robot, method)).parameters.values()}
    if method != "ik":   # ik keeps **unknown only to refuse it with a ParameterError
        assert inspect.Parameter.VAR_KEYWORD not in kinds


def test_ik_names_the_real_options():
    params = inspect.signature(Robot.ik).parameters
    for name in ("q0", "config", "tol", "rot_tol", "limit_tol", "singular_tol", "method",
                 "weights", "position_only", "max_iter", "restarts", "seed", "lam", "mu",
                 "warm_start"):
        assert params[name].kind is inspect.Parameter.KEYWORD_ONLY, name
        assert name in Robot.ik.__doc__, name
    for name in ("gravity", "payload", "friction", "motor_inertia"):
        assert name in inspect.signature(Robot.inverse_dynamics).parameters
        assert name in Robot.inverse_dynamics.__doc__


def test_forwarded_results_are_the_layer_results():
    import numpy as np

    from armkit.dynamics import rne
    from armkit.kinematics.ik import ik
    from armkit.models import get

    r = get("panda")
    q = r.poses["ready"]
    T = r.fk(q + 0.05)
    a, b = r.ik(T, q0=q, restarts=3, seed=4), ik(r, T, q0=q, restarts=3, seed=4)
    assert a.ok and np.array_equal(a.q, b.q)
    z = np.zeros(r.n)
    assert np.array_equal(r.inverse_dynamics(q, z, z, payload=1.0, friction=False),
                          rne.inverse_dynamics(r, q, z, z, payload=1.0, friction=False))

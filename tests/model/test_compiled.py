"""The per-robot compiled record (armkit.model.compiled) and the Robot's pickling: the record
is made once with the robot, frozen, its derived slots filled once by their owners, and
never pickled (a Robot unpickles to an equal robot that rebuilds its own)."""
from __future__ import annotations

import pickle

import numpy as np
import pytest

from armkit import models
from armkit.errors import UnknownNameError
from armkit.model.compiled import SLOTS, CompiledModel


@pytest.mark.parametrize("name", models.names())
def test_every_zoo_robot_pickles_to_an_equal_robot(name):
    r = models.get(name)
    q = np.asarray(r.poses["ready"]) + 0.1
    q = np.clip(q, r.qlim[:, 0], r.qlim[:, 1])
    r.fk(q)
    r.ik(r.fk(q), q0=q)                        # fill some slots first: they are not pickled
    r2 = pickle.loads(pickle.dumps(r))
    assert r2 == r and r2 is not r
    assert r2.name == r.name and r2.description == r.description and r2.family == r.family
    assert r2.joint_types == r.joint_types and r2.poses.keys() == r.poses.keys()
    assert np.array_equal(r2.fk(q), r.fk(q))
    assert np.array_equal(r2.jacobian(q), r.jacobian(q))
    assert np.array_equal(r2.gravity_torque(q), r.gravity_torque(q))
    assert r2.compiled is not r.compiled
    assert all(getattr(r2.compiled.derived, k) is None for k in SLOTS if k != "dynamics")
    with pytest.raises(AttributeError):
        r2.name = "changed"


def test_the_record_is_made_once_with_the_robot_and_frozen():
    r = models.get("puma560")
    c = r.compiled
    assert isinstance(c, CompiledModel) and r.compiled is c
    assert c.n == r.n and np.array_equal(c.lo, r.qlim[:, 0]) and np.array_equal(c.hi,
                                                                                r.qlim[:, 1])
    assert c.joint_table.shape == (10, r.n) and c.base_tool.shape == (2, 4, 4)
    assert np.array_equal(c.mass, [lk.mass for lk in r.links])
    with pytest.raises(AttributeError, match="frozen"):
        c.a = np.zeros(6)
    with pytest.raises(ValueError):
        c.a[0] = 1.0                           # model arrays are read-only
    with pytest.raises(TypeError):
        pickle.dumps(c)


def test_a_slot_is_built_once_by_its_owner():
    r = models.get("planar2").replace(name="fresh")
    c = r.compiled
    calls = []

    def build(x):
        calls.append(x)
        return {"x": x}

    assert c.derived.collision is None
    first = c.slot("collision", build, 1)
    assert c.slot("collision", build, 2) is first and calls == [1]
    with pytest.raises(UnknownNameError, match="reserved"):
        c.slot("mine", build)


def test_the_layers_fill_their_slots():
    r = models.get("puma560").replace(name="fresh")
    q = r.poses["ready"]
    r.ik(r.fk(q))
    r.inverse_dynamics(q, q * 0, q * 0)
    d = r.compiled.derived
    assert d.closed_form is not None and d.dynamics is not None
    from armkit.kinematics.ik.closed import closed_form

    assert closed_form(r) is d.closed_form
    panda = models.get("panda").replace(name="fresh")
    panda.ik(panda.fk(panda.poses["ready"]))
    assert panda.compiled.derived.closed_form is not None   # the NoClosedFormError, kept


def test_replace_makes_a_new_record():
    from armkit.spatial import transl

    r = models.get("puma560")
    r2 = r.replace(tool=transl([0, 0, 0.1]))
    assert r2.compiled is not r.compiled
    assert not r2.compiled.tool_is_identity and r.compiled.tool_is_identity
    q = np.zeros(6)
    assert np.allclose(r2.fk(q), r.fk(q) @ transl([0, 0, 0.1]))

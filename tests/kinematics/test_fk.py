"""Forward kinematics: the notes' matrices, reference data, batch vs single, DH conventions."""
from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from armkit import Robot, models
from armkit.errors import NonFiniteError, ParameterError, ShapeError
from armkit.spatial import rotx, rotz, transl
from tests.conftest import load_data


def test_table_11_4_numeric_matrices():
    r = models.get("cylindrical3")
    th1, d2, d3 = 0.7, 0.3, 0.45
    d1 = r.links[0].d
    c1, s1 = math.cos(th1), math.sin(th1)
    A1 = np.array([[c1, -s1, 0, 0], [s1, c1, 0, 0], [0, 0, 1, d1], [0, 0, 0, 1]])
    A2 = np.array([[1, 0, 0, 0], [0, 0, 1, 0], [0, -1, 0, d2], [0, 0, 0, 1]])
    A3 = np.array([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, d3], [0, 0, 0, 1]])
    T = np.array([[c1, 0, -s1, -s1 * d3], [s1, 0, c1, c1 * d3], [0, -1, 0, d1 + d2],
                  [0, 0, 0, 1]])
    assert np.allclose(r.A(1, th1), A1, atol=1e-15)
    assert np.allclose(r.A(2, d2), A2, atol=1e-15)
    assert np.allclose(r.A(3, d3), A3, atol=1e-15)
    assert np.allclose(r.fk([th1, d2, d3]), T, atol=1e-15)


def test_two_link_planar_formulas_of_lecture_8():
    r = models.get("planar2")
    l1, l2 = r.links[0].a, r.links[1].a
    for t1, t2 in [(0.3, 0.9), (-2.0, 1.2), (3.0, -0.4)]:
        p = r.fk([t1, t2])[:3, 3]
        assert math.isclose(p[0], l1 * math.cos(t1) + l2 * math.cos(t1 + t2), abs_tol=1e-15)
        assert math.isclose(p[1], l1 * math.sin(t1) + l2 * math.sin(t1 + t2), abs_tol=1e-15)
        assert p[2] == 0.0


@pytest.mark.parametrize("name", ["puma560", "panda", "stanford"])
def test_fk_against_peer_reference(name):
    d = load_data(f"{name}_fk.json")
    r = models.get(name)
    q, T = np.array(d["q"]), np.array(d["T"])
    assert np.abs(r.fk(q) - T).max() < 1e-12
    for qi, Ti in zip(q[:10], T[:10]):
        assert np.abs(r.fk(qi) - Ti).max() < 1e-12
    no_tool = np.array(d["T_no_tool"])
    assert np.abs(r.link_poses(q)[:, -1] - no_tool).max() < 1e-12


@given(st.lists(st.floats(-3, 3), min_size=6, max_size=6))
def test_batch_equals_single(qs):
    r = models.get("puma560")
    q = np.array(qs)
    Q = np.stack([q, -q, q * 0.5])
    TB = r.fk(Q)
    for i in range(3):
        assert np.array_equal(TB[i], r.fk(Q[i]))


def test_link_poses_chain_and_shapes():
    r = models.get("puma560")
    q = np.array([0.1, 0.2, -0.3, 0.4, 0.5, -0.6])
    P = r.link_poses(q)
    assert P.shape == (7, 4, 4)
    M = np.eye(4)
    for i in range(6):
        M = M @ r.A(i + 1, q[i])
        assert np.allclose(P[i + 1], M, atol=1e-14)
    assert r.link_poses(np.stack([q, q])).shape == (2, 7, 4, 4)


def test_base_and_tool_applied():
    base = transl([1, 2, 3]) @ rotz(0.3, homogeneous=True)
    tool = transl([0, 0, 0.1])
    r0 = models.get("puma560")
    r = r0.replace(base=base, tool=tool)
    q = r0.pose("ready")
    assert np.allclose(r.fk(q), base @ r0.fk(q) @ tool, atol=1e-14)


def _modified_from_standard(rows):
    """The modified-DH description of a standard-DH chain (frames shifted by one)."""
    out, prev_a, prev_alpha = [], 0.0, 0.0
    for row in rows:
        out.append({**row, "a": prev_a, "alpha": prev_alpha})
        prev_a, prev_alpha = row["a"], row["alpha"]
    return out, transl([prev_a, 0, 0]) @ rotx(prev_alpha, homogeneous=True)


@given(st.lists(st.floats(-3, 3), min_size=6, max_size=6))
def test_standard_and_modified_dh_agree(qs):
    std = models.get("puma560")
    rows = [{"joint": lk.joint, "a": lk.a, "alpha": lk.alpha, "d": lk.d, "theta": lk.theta}
            for lk in std.links]
    mrows, tool = _modified_from_standard(rows)
    mod = Robot.from_dh(mrows, convention="modified", tool=tool)
    q = np.array(qs)
    assert np.allclose(mod.fk(q), std.fk(q), atol=1e-12)


def test_prismatic_joint_and_offset():
    r = Robot.from_dh([{"joint": "P", "a": 0, "alpha": 0, "theta": 0, "offset": 0.2,
                        "qlim": (0, 1)}])
    assert np.isclose(r.fk([0.3])[2, 3], 0.5)
    r = Robot.from_dh([{"joint": "R", "a": 1, "alpha": 0, "d": 0, "theta": 0,
                        "offset": math.pi / 2}])
    assert np.allclose(r.fk([0.0])[:3, 3], [0, 1, 0], atol=1e-15)


def test_fk_bad_input():
    r = models.get("puma560")
    with pytest.raises(ShapeError, match=r"expected shape \(6,\)"):
        r.fk([1, 2, 3])
    with pytest.raises(NonFiniteError):
        r.fk([0, 0, np.nan, 0, 0, 0])
    with pytest.raises(NonFiniteError):
        r.fk(np.array([[0.0] * 6, [np.inf] + [0.0] * 5]))
    with pytest.raises(ShapeError):
        r.fk("abc")
    with pytest.raises(ParameterError, match="from 1 to 6"):
        r.A(0, 0.0)
    with pytest.raises(ParameterError):
        r.A(7, 0.0)


def test_fk_accepts_lists_and_ints():
    r = models.get("planar2")
    assert np.allclose(r.fk([0, 0])[:3, 3], [2, 0, 0])
    assert r.fk([[0, 0], [1, 1]]).shape == (2, 4, 4)


@pytest.mark.parametrize("name", models.names())
def test_jacobian_compiled_and_numpy_paths_agree(name, monkeypatch):
    from armkit import _accel
    from armkit.kinematics.jacobian import jacobian

    if not _accel.ENABLED:
        pytest.skip("numba is disabled (ARMKIT_NO_NUMBA): only the numpy path exists")
    r = models.get(name)
    rng = np.random.default_rng(3)
    Q = rng.uniform(r.qlim[:, 0], r.qlim[:, 1], (5, r.n))
    for frame in ("base", "tool"):
        Jc = jacobian(r, Q, frame)
        monkeypatch.setattr(_accel, "ENABLED", False)
        Jn = jacobian(r, Q, frame)
        monkeypatch.setattr(_accel, "ENABLED", True)
        assert np.abs(Jc - Jn).max() < 1e-12
        assert np.abs(jacobian(r, Q[0], frame) - Jn[0]).max() < 1e-12


def test_jacobian_against_peer_reference():
    d = load_data("puma560_jacobian.json")
    r = models.get("puma560")
    assert np.abs(r.jacobian(np.array(d["q"])) - np.array(d["J"])).max() < 1e-12

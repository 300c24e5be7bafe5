"""Spatial maths: round trips (Hypothesis), singular cases, batch shapes."""
from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from armkit import spatial as S
from armkit.errors import NonFiniteError, ParameterError, ShapeError

ang = st.floats(-np.pi, np.pi, allow_nan=False)
# angles near 0 and near +-pi, where conversions are delicate
edge = st.sampled_from([0.0, 1e-12, -1e-12, np.pi, -np.pi, np.pi - 1e-9, -np.pi + 1e-9,
                        np.pi / 2, -np.pi / 2, np.pi / 2 - 1e-9])
angle = st.one_of(ang, edge)


def R_close(A, B, tol=1e-9):
    return np.abs(A - B).max() < tol


@given(angle, angle, angle)
def test_rpy_round_trip(r, p, y):
    R = S.rpy2r([r, p, y])
    assert S.is_rotation(R)
    assert R_close(S.rpy2r(S.r2rpy(R)), R)


@given(angle, angle, angle)
def test_zyz_round_trip(o, a, t):
    R = S.zyz2r([o, a, t])
    assert R_close(S.zyz2r(S.r2zyz(R)), R)
    oat = S.r2zyz(R)
    assert -1e-12 <= oat[1] <= np.pi + 1e-12


@given(angle, angle, angle)
def test_quaternion_round_trip(a, b, c):
    R = S.rpy2r([a, b, c])
    q = S.r2q(R)
    assert abs(np.linalg.norm(q) - 1) < 1e-12 and q[0] >= 0
    assert R_close(S.q2r(q), R)


@given(angle, st.tuples(st.floats(-1, 1), st.floats(-1, 1), st.floats(-1, 1)).filter(
    lambda v: np.linalg.norm(v) > 1e-3))
def test_angvec_round_trip(th, axis):
    R = S.angvec2r(th, axis)
    ang_, ax = S.r2angvec(R)
    assert R_close(S.angvec2r(ang_, ax), R)
    assert 0 <= ang_ <= np.pi + 1e-12


def test_rpy_matches_definition():
    r, p, y = 0.1, -0.4, 2.0
    assert R_close(S.rpy2r([r, p, y]), S.rotz(y) @ S.roty(p) @ S.rotx(r), 1e-15)


def test_zyz_matches_definition():
    o, a, t = 0.3, 1.1, -2.0
    assert R_close(S.zyz2r([o, a, t]), S.rotz(o) @ S.roty(a) @ S.rotz(t), 1e-15)


def test_gimbal_lock_rpy_conventions():
    for pitch in (np.pi / 2, -np.pi / 2):
        R = S.rpy2r([0.4, pitch, 0.9])
        rpy = S.r2rpy(R)
        assert rpy[0] == 0.0
        assert R_close(S.rpy2r(rpy), R)


def test_zyz_singular_a_zero_and_pi():
    for a in (0.0, np.pi):
        R = S.zyz2r([0.7, a, 0.2])
        oat = S.r2zyz(R)
        assert oat[2] == 0.0
        assert R_close(S.zyz2r(oat), R)


def test_batch_shapes_and_agreement():
    rng = np.random.default_rng(1)
    A = rng.uniform(-3, 3, (5, 7, 3))
    R = S.rpy2r(A)
    assert R.shape == (5, 7, 3, 3)
    assert R_close(R[2, 3], S.rpy2r(A[2, 3]), 1e-15)
    q = S.r2q(R)
    assert q.shape == (5, 7, 4)
    assert R_close(S.q2r(q), R)
    T = S.rt2tr(R, rng.normal(size=(5, 7, 3)))
    assert R_close(S.trinv(T) @ T, np.broadcast_to(np.eye(4), T.shape), 1e-12)
    assert S.rotz(np.zeros(4), homogeneous=True).shape == (4, 4, 4)


def test_trinv_is_rigid_inverse():
    T = S.transl([1, -2, 0.5]) @ S.rpy2tr([0.3, 0.2, -1.0])
    assert R_close(S.trinv(T), np.linalg.inv(T), 1e-14)


def test_quaternion_near_pi_rotation_is_stable():
    R = S.rotx(np.pi - 1e-10)
    assert R_close(S.q2r(S.r2q(R)), R, 1e-12)
    R = S.angvec2r(np.pi, [1, 1, 0])
    assert R_close(S.q2r(S.r2q(R)), R, 1e-12)


def test_slerp_midpoint_and_ends():
    q0, q1 = S.r2q(S.rotx(0.2)), S.r2q(S.rotx(1.4))
    out = S.slerp(q0, q1, [0.0, 0.5, 1.0])
    assert R_close(S.q2r(out[0]), S.rotx(0.2))
    assert R_close(S.q2r(out[1]), S.rotx(0.8))
    assert R_close(S.q2r(out[2]), S.rotx(1.4))
    # shorter arc is taken even when q1 is given with the opposite sign
    out2 = S.slerp(q0, -q1, 0.5)
    assert R_close(S.q2r(out2), S.rotx(0.8))


def test_notes_atan2_table():
    # the notes' Atan2(M, N), M on the x axis: each row of the case table
    assert np.isclose(S.notes_atan2(1.0, 1.0), np.arctan(1.0))
    assert np.isclose(S.notes_atan2(-1.0, 1.0), np.pi + np.arctan(-1.0))
    assert np.isclose(S.notes_atan2(-1.0, -1.0), -np.pi + np.arctan(1.0))
    assert np.isclose(S.notes_atan2(0.0, 2.0), np.pi / 2)
    assert np.isclose(S.notes_atan2(0.0, -2.0), -np.pi / 2)
    with pytest.raises(ParameterError, match="undefined"):
        S.notes_atan2(0.0, 0.0)


def test_pose_error():
    Ta = S.transl([0, 0, 0])
    Tb = S.transl([0, 0.3, 0.4]) @ S.rotz(0.25, homogeneous=True)
    dp, dr = S.pose_error(Ta, Tb)
    assert np.isclose(dp, 0.5) and np.isclose(dr, 0.25)
    dp, dr = S.pose_error(Ta, S.rotx(1e-11, homogeneous=True))
    assert abs(dr - 1e-11) < 1e-16


def test_bad_input_errors():
    with pytest.raises(ShapeError, match=r"shape \(\.\.\., 3\)"):
        S.rpy2r([1, 2])
    with pytest.raises(NonFiniteError):
        S.rotx(np.nan)
    with pytest.raises(ParameterError):
        S.q2r([0, 0, 0, 0])
    with pytest.raises(ParameterError):
        S.check_transform(np.ones((4, 4)))
    assert issubclass(ShapeError, ValueError)

"""The single-call hot paths that call compiled entries directly (armkit._accel.direct):
any array the direct entry must not see (strided, other dtype, other rank, read-only, a
list) gives the same numbers as a plain contiguous float64 q, or the same error."""
from __future__ import annotations

import numpy as np
import pytest

from armkit.errors import NonFiniteError, ShapeError
from armkit.models import get


@pytest.mark.parametrize("name", ["puma560", "panda"])
def test_odd_arrays_take_the_checking_path(name: str) -> None:
    r = get(name)
    n = r.n
    q = np.linspace(-0.7, 0.6, n)
    qd, qdd = q[::-1].copy(), 0.5 * q
    want = (r.jacobian(q), r.mass_matrix(q), r.gravity_torque(q),
            r.inverse_dynamics(q, qd, qdd))
    wide = np.zeros(2 * n)
    wide[::2] = q
    ro = q.copy()
    ro.setflags(write=False)
    tau = want[3]
    acc = r.forward_dynamics(q, qd, tau)
    for qq in (wide[::2], ro, q.tolist(), q.astype(np.longdouble)):
        got = (r.jacobian(qq), r.mass_matrix(qq), r.gravity_torque(qq),
               r.inverse_dynamics(qq, qd, qdd))
        for g, w in zip(got, want):
            np.testing.assert_allclose(g, w, rtol=0, atol=1e-12)
        np.testing.assert_allclose(r.forward_dynamics(qq, qd, tau), acc, rtol=0, atol=1e-9)
    ones = np.ones(n)
    for f in (r.jacobian, r.mass_matrix, r.gravity_torque):
        np.testing.assert_array_equal(f(np.ones(n, dtype=int)), f(ones))
    strided = (wide[::2], wide[::2].copy(), wide[::2])
    wide[::2] = qd
    np.testing.assert_array_equal(r.inverse_dynamics(q, wide[::2], qdd), want[3])
    assert strided  # the views stay alive while used


@pytest.mark.parametrize("bad, err", [(np.zeros(5), ShapeError), (np.zeros(7), ShapeError),
                                      (np.full(6, np.nan), NonFiniteError),
                                      (np.zeros((1, 1, 6)), ShapeError)])
def test_bad_q_keeps_its_error(bad: np.ndarray, err: type) -> None:
    r = get("puma560")
    z = np.zeros(6)
    for call in (r.jacobian, r.mass_matrix, r.gravity_torque,
                 lambda q: r.inverse_dynamics(q, z, z), lambda q: r.inverse_dynamics(z, q, z),
                 lambda q: r.forward_dynamics(q, z, z), lambda q: r.forward_dynamics(z, z, q)):
        with pytest.raises(err):
            call(bad)


@pytest.mark.parametrize("n, convention", [(16, "standard"), (17, "standard"),
                                           (31, "modified")])
def test_long_chains_use_the_heap_twins(n: int, convention: str) -> None:
    """One-state kernels keep their scratch on the stack up to 16 links; longer chains
    (status TOO_LONG) run the heap twins: the same numbers as the batch kernels."""
    from armkit.model.robot import Robot

    rows = [{"joint": "P" if i % 5 == 3 else "R", "a": 0.1 + 0.01 * i,
             "alpha": (-1) ** i * np.pi / 2 if i % 3 else 0.3, "d": 0.05 * (i % 4),
             "theta": 0.0, "mass": 1.0 + 0.1 * i, "com": (0.01, -0.02, 0.03 * (i % 2)),
             "inertia": ((0.02, 0.001, 0.0), (0.001, 0.03, -0.002), (0.0, -0.002, 0.04)), "Jm": 1e-4, "G": 10.0,
             "B": 1e-3, "Tc": (0.01, -0.01)} for i in range(n)]
    r = Robot.from_dh(rows, convention=convention, name=f"chain{n}")
    rng = np.random.default_rng(n)
    Q, QD, QDD = (rng.uniform(-1, 1, (3, n)) for _ in range(3))
    M, tau, g = r.mass_matrix(Q), r.inverse_dynamics(Q, QD, QDD), r.gravity_torque(Q)
    acc = r.forward_dynamics(Q, QD, tau)
    for k in range(3):
        np.testing.assert_array_equal(r.mass_matrix(Q[k]), M[k])
        np.testing.assert_array_equal(r.inverse_dynamics(Q[k], QD[k], QDD[k]), tau[k])
        np.testing.assert_array_equal(r.gravity_torque(Q[k]), g[k])
        np.testing.assert_array_equal(r.forward_dynamics(Q[k], QD[k], tau[k]), acc[k])
        np.testing.assert_array_equal(r.jacobian(Q[k]), r.jacobian(Q)[k])
    from armkit.dynamics import _kernels as K
    from armkit.dynamics.rne import _P

    P = _P(r, True, True, None, None)
    stack = (K.mass_one(Q[0], P, np.empty((n, n))), K.grav_one(Q[0], P, np.empty(n)))
    assert stack == (K.DONE if n * K.SC <= K.STACK else K.TOO_LONG,
                     K.DONE if n * K.NS <= K.STACK else K.TOO_LONG)
    with pytest.raises(NonFiniteError):
        r.mass_matrix(np.full(n, np.nan))
    with pytest.raises(ShapeError):
        r.gravity_torque(np.zeros(n + 1))


class _LooksLikeAnArray:
    """Not an ndarray, but with the attributes the hot paths test (dtype, ndim)."""

    def __init__(self, q: np.ndarray) -> None:
        self.q = q
        self.dtype = q.dtype
        self.ndim = q.ndim
        self.shape = q.shape

    def __array__(self, dtype: object = None, copy: object = None) -> np.ndarray:
        return self.q if dtype is None else self.q.astype(dtype)

    def __len__(self) -> int:
        return len(self.q)

    def __getitem__(self, k: int) -> float:
        return float(self.q[k])


@pytest.mark.parametrize("name", ["puma560", "panda"])
def test_array_likes_and_subclasses_reach_the_same_numbers(name: str) -> None:
    r = get(name)
    q = np.linspace(-0.7, 0.6, r.n)
    qd, qdd = q[::-1].copy(), 0.5 * q

    class Sub(np.ndarray):
        pass

    for qq in (_LooksLikeAnArray(q), q.view(Sub), np.ma.masked_array(q)):
        np.testing.assert_array_equal(r.jacobian(qq), r.jacobian(q))
        np.testing.assert_array_equal(r.mass_matrix(qq), r.mass_matrix(q))
        np.testing.assert_array_equal(r.gravity_torque(qq), r.gravity_torque(q))
        np.testing.assert_array_equal(r.inverse_dynamics(qq, qd, qdd),
                                      r.inverse_dynamics(q, qd, qdd))
        np.testing.assert_array_equal(r.inverse_dynamics(q, qq, qdd),
                                      r.inverse_dynamics(q, q, qdd))
        tau = r.inverse_dynamics(q, qd, qdd)
        np.testing.assert_array_equal(r.forward_dynamics(qq, qd, tau),
                                      r.forward_dynamics(q, qd, tau))
        np.testing.assert_array_equal(r.forward_dynamics(q, qd, qq),
                                      r.forward_dynamics(q, qd, q))
    assert type(r.mass_matrix(q.view(Sub))) is np.ndarray

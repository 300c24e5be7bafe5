"""The fast fk path: compiled kernels vs the numpy path, fused checks, layouts, batch sizes,
the path without numba (ARMKIT_NO_NUMBA=1) and the lazy numba import."""
from __future__ import annotations

import json
import os
import subprocess
import sys
import textwrap

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from tests.conftest import load_data

from armkit import _accel, models
from armkit.errors import NonFiniteError, ShapeError
from armkit.kinematics import _fk_kernels as K
from armkit.kinematics.fk import _fk_checked, fk
from armkit.spatial import rotx, rotz, transl

ZOO = models.names()
BASE = transl([0.3, -0.2, 0.5]) @ rotz(0.7, homogeneous=True) @ rotx(-0.4, homogeneous=True)
TOOL = transl([0.01, 0.02, 0.15]) @ rotx(1.1, homogeneous=True)
needs_numba = pytest.mark.skipif(not _accel.ENABLED, reason="numba kernels disabled")


def _random_q(robot, rng, N=None):
    lo, hi = np.nan_to_num(robot.qlim, posinf=3.0, neginf=-3.0).T
    shape = (robot.n,) if N is None else (N, robot.n)
    return lo + (hi - lo) * rng.random(shape)


def _variants(name):
    r = models.get(name)
    return [r, r.replace(base=BASE), r.replace(tool=TOOL), r.replace(base=BASE, tool=TOOL)]


@pytest.mark.parametrize("name", ZOO)
def test_kernel_agrees_with_numpy_path_for_every_zoo_robot(name):
    rng = np.random.default_rng(7)
    for r in _variants(name):
        Q = _random_q(r, rng, 40)
        ref = _fk_checked(r, Q)  # vectorised numpy: link_matrices chained with @
        assert np.abs(fk(r, Q) - ref).max() < 1e-14
        for q, T in zip(Q[:5], ref[:5]):
            assert np.abs(fk(r, q) - T).max() < 1e-14


@pytest.mark.parametrize("name", ["puma560", "panda", "stanford"])
def test_reference_data_single_and_batch(name):
    d = load_data(f"{name}_fk.json")
    r = models.get(name)
    Q, T = np.array(d["q"]), np.array(d["T"])
    scale = np.maximum(1.0, np.abs(T))
    assert (np.abs(r.fk(Q) - T) / scale).max() < 2e-15
    assert (np.abs(np.array([r.fk(q) for q in Q]) - T) / scale).max() < 2e-15
    big = np.tile(Q, (K.PARALLEL_MIN // len(Q) + 2, 1))  # the threaded kernel
    reps = (len(big) // len(Q), 1, 1)
    assert (np.abs(r.fk(big) - np.tile(T, reps)) / np.tile(scale, reps)).max() < 2e-15


@settings(derandomize=True, max_examples=40)
@given(st.lists(st.floats(-7.0, 7.0), min_size=7, max_size=7))
def test_kernel_entry_points_agree_with_numpy_path(qs):
    for r in (models.get("panda").replace(base=BASE), models.get("stanford").replace(tool=TOOL)):
        q = np.array(qs[: r.n])
        P = K.pack(r.compiled)
        out = np.empty((4, 4))
        assert K.fk_one(q, P, out) == K.OK
        assert np.abs(out - _fk_checked(r, q)).max() < 1e-14
        Q = np.stack([q, -q, 0.5 * q])
        outs = np.empty((3, 4, 4))
        assert K.fk_serial(Q, P, outs) == K.OK
        assert np.array_equal(outs[0], out)
        assert np.abs(outs - _fk_checked(r, Q)).max() < 1e-14


def test_last_row_exact_and_output_fresh():
    r = models.get("puma560")
    q = np.array([0.1, -0.5, 0.3, 1.0, -1.2, 2.0])
    T1, T2 = r.fk(q), r.fk(q)
    assert T1 is not T2 and not np.shares_memory(T1, T2)
    assert T1.dtype == np.float64 and T1.flags.c_contiguous and T1.flags.writeable
    assert T1[3].tolist() == [0.0, 0.0, 0.0, 1.0]
    T1[:] = 0.0
    assert np.array_equal(r.fk(q), T2)
    TB = r.fk(np.stack([q] * 3))
    assert TB[:, 3].tolist() == [[0.0, 0.0, 0.0, 1.0]] * 3


@pytest.mark.parametrize("N", [0, 1, 2, 17, K._B - 1, K._B, K._B + 1, K.PARALLEL_MIN - 1,
                               K.PARALLEL_MIN, K.PARALLEL_MIN + 3 * K.CHUNK + 5])
def test_batch_sizes_match_single_calls(N):
    r = models.get("panda")
    Q = _random_q(r, np.random.default_rng(N), N)
    TB = r.fk(Q)
    assert TB.shape == (N, 4, 4)
    idx = sorted({0, N // 2, N - 1}) if N else []
    for k in idx:
        assert np.array_equal(TB[k], r.fk(Q[k]))


def test_layouts_and_dtypes_give_the_same_result():
    r = models.get("puma560")
    rng = np.random.default_rng(3)
    Q = _random_q(r, rng, 6)
    ref = r.fk(Q)
    wide = np.zeros((6, 12))
    wide[:, ::2] = Q
    ro = Q.copy()
    ro.setflags(write=False)
    cases = [np.asfortranarray(Q), wide[:, ::2], ro, Q.astype(">f8"), Q.tolist(), Q.T.copy().T]
    for c in cases:
        assert np.array_equal(r.fk(c), ref)
    for k in range(6):
        assert np.array_equal(r.fk(wide[k, ::2]), ref[k])  # strided 1-D
        assert np.array_equal(r.fk(ro[k]), ref[k])  # read-only 1-D
        assert np.array_equal(r.fk(tuple(Q[k])), ref[k])
    ready = r.pose("ready")  # read-only array from the model
    assert not ready.flags.writeable
    assert np.array_equal(r.fk(ready), r.fk(ready.copy()))
    q32 = Q[0].astype(np.float32)
    assert np.array_equal(r.fk(q32), r.fk(q32.astype(np.float64)))
    assert np.array_equal(r.fk([0, 0, 0, 0, 0, 0]), r.fk(np.zeros(6)))


@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
def test_nonfinite_joint_values_raise(bad):
    r = models.get("stanford")  # revolute and prismatic joints
    for j in range(r.n):
        q = np.full(r.n, 0.2)
        q[j] = bad
        with pytest.raises(NonFiniteError, match="expected finite joint values"):
            r.fk(q)
    for N in (3, K.PARALLEL_MIN + 10):
        Q = np.full((N, r.n), 0.2)
        Q[N - 2, 2] = bad  # prismatic joint of one row
        with pytest.raises(NonFiniteError, match="expected finite joint values"):
            r.fk(Q)
    assert np.isfinite(r.fk(np.full(r.n, 0.2))).all()  # and the next call is fine


def test_shape_errors_keep_their_messages():
    r = models.get("puma560")
    msg = r"expected shape \(6,\) or \(N, 6\) for puma560"
    for q in ([1.0, 2.0, 3.0], np.zeros(7), np.zeros((2, 5)), np.zeros((2, 2, 6)), 0.5,
              np.zeros((0,))):
        with pytest.raises(ShapeError, match=msg):
            r.fk(q)
    with pytest.raises(ShapeError, match="expected 6 joint values for puma560, got 'abc'"):
        r.fk("abc")
    with pytest.raises(ShapeError, match="expected 6 joint values"):
        r.fk([[1, 2], [3]])
    assert r.fk(np.zeros((0, 6))).shape == (0, 4, 4)
    with pytest.raises(ShapeError):
        r.fk(np.zeros((0, 5)))


def test_packed_parameters_follow_the_robot():
    r = models.get("puma560")
    q = np.array([0.3, -0.2, 0.1, 0.4, 0.5, 0.6])
    r2 = r.replace(tool=TOOL)
    assert np.abs(r2.fk(q) - r.fk(q) @ TOOL).max() < 1e-14
    assert np.abs(r.replace(base=BASE).fk(q) - BASE @ r.fk(q)).max() < 1e-14
    P = K.pack(r.compiled)
    assert P.shape == (K._LINKS + K._STRIDE * r.n,) and P[K._N] == r.n


def _run(code, env_extra, *args):
    env = {k: v for k, v in os.environ.items() if k != "ARMKIT_NO_NUMBA"}
    env.update(env_extra)
    out = subprocess.run([sys.executable, "-c", textwrap.dedent(code), *args], env=env,
                         capture_output=True, text=True, timeout=120, check=False)
    assert out.returncode == 0, out.stderr
    return json.loads(out.stdout.strip().splitlines()[-1])


def test_without_numba_same_results_and_errors():
    """ARMKIT_NO_NUMBA=1: fk (numpy path) and the kernels run as plain Python agree with
    the compiled kernels (bit for bit for the kernels) and the reference data."""
    d = load_data("panda_fk.json")
    Q = np.array(d["q"])
    code = """
        import json, sys
        import numpy as np
        from armkit.models import get
        from armkit.errors import NonFiniteError
        r = get("panda")
        Q = np.array(json.loads(sys.argv[1]))
        TB, T1 = r.fk(Q), np.array([r.fk(q) for q in Q])
        from armkit.kinematics import _fk_kernels as K  # plain Python without numba
        P = K.pack(r.compiled)
        TK = np.empty((len(Q), 4, 4))
        status = [K.fk_serial(Q, P, TK), K.fk_one(np.full(7, np.nan), P, np.empty((4, 4))),
                  K.fk_one(np.zeros(6), P, np.empty((4, 4)))]
        try:
            r.fk(np.full(7, np.nan)); nan = "no error"
        except NonFiniteError as e:
            nan = str(e)
        print(json.dumps({"TB": TB.tolist(), "T1": T1.tolist(), "TK": TK.tolist(),
                          "status": status, "nan": nan, "numba": "numba" in sys.modules}))
    """
    got = _run(code, {"ARMKIT_NO_NUMBA": "1"}, json.dumps(Q.tolist()))
    assert got["numba"] is False
    assert got["nan"].startswith("q: expected finite joint values")
    assert got["status"] == [K.OK, K.NONFINITE, K.BAD_LENGTH]
    r = models.get("panda")
    assert np.array_equal(np.array(got["TK"]), r.fk(Q)) or not _accel.ENABLED
    for key in ("TB", "T1", "TK"):
        assert np.abs(np.array(got[key]) - r.fk(Q)).max() < 1e-14
        assert np.abs(np.array(got[key]) - np.array(d["T"])).max() < 1e-14


@needs_numba
def test_numba_is_imported_only_when_fk_first_runs():
    code = """
        import json, sys
        import numpy as np
        import armkit
        import armkit.kinematics.fk
        r = armkit.models.get("puma560")
        before = "numba" in sys.modules
        r.fk(np.zeros(6))
        small = "numba" in sys.modules
        from armkit.kinematics import _fk_kernels as K
        parallel_loaded_small = bool(K._PARALLEL)
        r.fk(np.zeros((10, 6)))
        parallel_loaded_10 = bool(K._PARALLEL)
        print(json.dumps([before, small, parallel_loaded_small, parallel_loaded_10]))
    """
    assert _run(code, {}) == [False, True, False, False]


def test_sincos_matches_libm():
    x = np.concatenate([np.linspace(-7.0, 7.0, 20001), np.arange(-64, 65) * np.pi / 4,
                        np.random.default_rng(5).uniform(-K.SINCOS_MAX, K.SINCOS_MAX, 5000),
                        [0.0, -0.0, 1e-300, 5e-324, np.pi, -np.pi / 2, 1e6, -3e7]])
    out = np.array([K._sincos(v) for v in x])  # compiled (inlined into a caller: py_func)
    sc = getattr(K._sincos, "py_func", K._sincos)
    out_py = np.array([sc(v) for v in x[::50]])
    assert np.abs(out[:, 0] - np.sin(x)).max() <= 1.2e-16
    assert np.abs(out[:, 1] - np.cos(x)).max() <= 1.2e-16
    assert np.array_equal(out_py, out[::50])
    with np.errstate(invalid="ignore"):  # the plain-Python kernels (no numba) use numpy
        assert np.isnan(K._sincos(np.nan)).all() and np.isnan(K._sincos(np.inf)).all()


@pytest.mark.parametrize("name", ["puma560", "stanford", "panda"])
def test_vector_blocks_and_row_fallback_agree(name):
    """Blocks of moderate joint values take the vectorised path, others (huge values, NaN)
    the row-by-row one: every row still equals the single call, bit for bit."""
    r = models.get(name)
    rng = np.random.default_rng(11)
    Q = rng.uniform(-4.0, 4.0, (5 * K._B + 3, r.n))
    Q[K._B + 5] *= 2e4  # beyond the block bound
    Q[3 * K._B + 1, 0] = 3e5  # beyond the polynomial range: libm
    TB = r.fk(Q)
    for k in range(len(Q)):
        assert np.array_equal(TB[k], r.fk(Q[k]))
    assert np.abs(TB - _fk_checked(r, Q)).max() < 1e-14 * max(1.0, np.abs(Q).max())
    Q[2 * K._B + 7, 1] = np.nan
    with pytest.raises(NonFiniteError):
        r.fk(Q)


@needs_numba
@pytest.mark.skipif(not hasattr(os, "fork"), reason="needs os.fork")
def test_child_forked_after_threaded_batches_still_computes():
    """GNU OpenMP kills a child forked after threads ran when it starts threads again;
    a forked child stays on one thread."""
    code = f"""
        import json, os
        import numpy as np
        from armkit.models import get
        r = get("puma560")
        Q = np.random.default_rng(0).random(({K.PARALLEL_MIN} + 100, 6))
        r.fk(Q)
        T0 = r.fk(Q)  # the threaded kernel
        pid = os.fork()
        if pid == 0:
            os._exit(0 if np.array_equal(r.fk(Q), T0) else 3)
        _, status = os.waitpid(pid, 0)
        print(json.dumps(os.waitstatus_to_exitcode(status)))
    """
    assert _run(code, {}) == 0

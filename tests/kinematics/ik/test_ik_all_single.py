"""ik_all for one pose (the per-call fast path) gives, record for record, what the batch
path gives for the same target: the same q bit for bit, status, residual, labels and
message (issue 15)."""
from __future__ import annotations

import numpy as np
import pytest

from armkit.kinematics.ik.result import IKResult
from armkit.models import get

ROBOTS = ("puma560", "stanford", "planar2", "elbow3", "elbow3_offset", "scara",
          "cylindrical3", "spherical3", "cartesian3")


def _targets(robot, n: int, seed: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    lo, hi = robot.qlim[:, 0], robot.qlim[:, 1]
    # a wider range than the limits: some branches (and targets) fall outside them
    Q = lo - 0.3 * (hi - lo) + 1.6 * (hi - lo) * rng.random((n, robot.n))
    T = robot.fk(Q).copy()
    T[::7, :3, 3] *= 3.0        # some targets out of reach
    return T


def _same(a: IKResult, b: IKResult) -> None:
    assert type(a) is IKResult and type(b) is IKResult
    assert list(vars(a)) == list(vars(b))
    for k, va in vars(a).items():
        vb = getattr(b, k)
        if k == "q":
            assert (va is None) == (vb is None)
            if va is not None:
                assert va.tobytes() == vb.tobytes() and va.shape == vb.shape
        elif k == "residual":
            assert np.array(va).tobytes() == np.array(vb).tobytes()
            assert type(va) is tuple and all(type(x) is float for x in va)
        else:
            assert va == vb and type(va) is type(vb), k


def _robot(name: str):
    if name == "puma560+base+tool":       # the kernels then work on base^-1 T tool^-1
        from armkit.spatial import rotx, rt2tr

        return get("puma560").replace(base=rt2tr(rotx(0.4), [0.1, -0.2, 0.3]),
                                      tool=rt2tr(np.eye(3), [0.0, 0.0, 0.05]))
    return get(name)


@pytest.mark.parametrize("name", ROBOTS + ("puma560+base+tool",))
@pytest.mark.parametrize("q0", [None, "zero"])
def test_single_call_matches_batch(name: str, q0: object) -> None:
    robot = _robot(name)
    q0v = None if q0 is None else np.zeros(robot.n)
    T = _targets(robot, 40, seed=len(name))
    batch = robot.ik_all(T, q0=q0v)
    for k in range(T.shape[0]):
        one = robot.ik_all(T[k], q0=q0v, unique=False)
        want = [br[k] for br in batch]
        if all(r.status.name == "OUT_OF_REACH" for r in want):
            assert one == []
            continue
        want = [r for r in want if not (r.status.name == "OUT_OF_REACH" and r.q is None)]
        assert len(one) == len(want)
        for a, b in zip(one, want):
            _same(a, b)
        # unique=True keeps a subsequence of those records, equal field for field
        kept = robot.ik_all(T[k], q0=q0v)
        labels = [r.config for r in one]
        assert [labels.index(r.config) for r in kept] == sorted(labels.index(r.config)
                                                                 for r in kept)
        for r in kept:
            _same(r, one[labels.index(r.config)])


def test_single_call_input_forms() -> None:
    """A list, a read-only array, a non-contiguous view and a (1, 4, 4) stack of one pose
    all give the same records as the plain float64 (4, 4) array."""
    puma = get("puma560")
    T = puma.fk(np.array([0.3, 0.5, -2.0, 0.1, -0.4, 0.2]))
    want = puma.ik_all(T)
    ro = T.copy()
    ro.setflags(write=False)
    fortran = np.asfortranarray(T)
    for form in (T.tolist(), ro, fortran, T.T.copy().T):
        got = puma.ik_all(form)
        assert len(got) == len(want)
        for a, b in zip(got, want):
            _same(a, b)

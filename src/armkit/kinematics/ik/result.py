"""Inverse-kinematics result records: :class:`IKStatus`, :class:`IKResult`, :class:`IKBatchResult`.

A result is *ok* when its joint vector lies within the joint limits and fk(q) reproduces the
target on the components named in ``task`` within the tolerances the call used (default
1e-9 m and 1e-9 rad). Anything else is a failure with a status saying why, never an ok
result with a wrong answer.

>>> r = IKResult(ok=False, q=None, status=IKStatus.OUT_OF_REACH, residual=(float("inf"), 0.0),
...              task=("x", "y"), message="target is 0.500 m beyond the reach of planar2")
>>> r.status.name, bool(r)
('OUT_OF_REACH', False)
>>> r.raise_if_failed()
Traceback (most recent call last):
...
armkit.errors.IKFailedError: OUT_OF_REACH: target is 0.500 m beyond the reach of planar2
"""
from __future__ import annotations

import enum
import functools
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field

import numpy as np

from armkit.errors import IKFailedError


class IKStatus(enum.IntEnum):
    """Why an IK result is what it is. ``SOLVED`` and ``SINGULAR`` may be ok.

    * ``SOLVED``: a solution within limits that reproduces the target.
    * ``SINGULAR``: as SOLVED, but at a singular configuration (a joint held at its q0
      value because infinitely many values work, a fully stretched arm, theta5 = 0 ...).
      It is still ok when within limits and the residual is within tolerance.
    * ``OUT_OF_REACH``: no joint vector reaches the target (the message says by how much).
    * ``JOINT_LIMITS``: a branch that reaches the target lies outside the joint limits.
    * ``NOT_CONVERGED``: the numeric solver (or a closed form check) did not reach the
      target within the tolerance and iteration caps.
    """

    SOLVED = 0
    SINGULAR = 1
    OUT_OF_REACH = 2
    JOINT_LIMITS = 3
    NOT_CONVERGED = 4


@dataclass(frozen=True, eq=False)
class IKResult:
    """One inverse-kinematics answer (frozen).

    Attributes
    ----------
    ok : bool
        Within joint limits and fk(q) matches T on ``task`` within the tolerance.
    q : ndarray, shape (n,), or None
        The joint vector (SI, radians). For JOINT_LIMITS and NOT_CONVERGED it is the
        out-of-limit branch / best attempt (not a solution); None when out of reach.
    status : IKStatus
    residual : tuple of float
        (position error m, rotation error rad) of fk(q) against T. The rotation error is
        0.0 when the task has no rotational component; inf when there is no q.
    task : tuple of str
        The components solved for, from ``("x", "y", "z", "rx", "ry", "rz")``.
    config : frozenset of str
        Configuration labels of q (LEFTY/RIGHTY, ABOVE/BELOW, FLIP/NOFLIP where they apply).
    iterations : int
        Numeric iterations used (0 for a closed form).
    message : str
        Empty when ok with status SOLVED; otherwise says what happened.
    solver : str
        ``"closed-form:<family>"`` or ``"numeric:lm"``.
    """

    ok: bool
    q: np.ndarray | None
    status: IKStatus
    residual: tuple[float, float]
    task: tuple[str, ...]
    config: frozenset[str] = frozenset()
    iterations: int = 0
    message: str = ""
    solver: str = ""

    def __bool__(self) -> bool:
        return bool(self.ok)

    @classmethod
    def _make(cls, ok: bool, q: np.ndarray | None, status: IKStatus,
              residual: tuple[float, float], task: tuple[str, ...], config: frozenset[str],
              iterations: int, message: str, solver: str) -> IKResult:
        """The same record as ``IKResult(...)``, built about 3x faster (the solvers make
        many): fills the instance dict directly instead of the frozen __init__."""
        obj = object.__new__(cls)
        obj.__dict__.update(ok=ok, q=q, status=status, residual=residual, task=task,
                            config=config, iterations=iterations, message=message,
                            solver=solver)
        return obj

    def raise_if_failed(self) -> np.ndarray:
        """Return q when ok, else raise :class:`armkit.errors.IKFailedError` (carrying self).

        >>> from armkit.models import get
        >>> import numpy as np
        >>> r = get("planar2")
        >>> r.ik(r.fk([0.3, 0.5])).raise_if_failed().round(6)
        array([0.3, 0.5])
        """
        if not self.ok:
            raise IKFailedError(f"{self.status.name}: {self.message}", self)
        assert self.q is not None
        return self.q

    def __repr__(self) -> str:
        q = None if self.q is None else np.round(self.q, 6).tolist()
        cfg = " ".join(sorted(self.config))
        return (f"IKResult(ok={self.ok}, status={self.status.name}, q={q}, "
                f"residual=({self.residual[0]:.3g}, {self.residual[1]:.3g}), "
                f"config={cfg!r}{', message=' + repr(self.message) if self.message else ''})")


@dataclass(frozen=True, eq=False)
class IKBatchResult:
    """IK answers for N targets as arrays (frozen); iterates as :class:`IKResult` s.

    Attributes
    ----------
    ok : ndarray of bool, shape (N,)
    q : ndarray, shape (N, n)
        NaN rows where a target has no q (out of reach).
    status : ndarray of int8, shape (N,)
        :class:`IKStatus` codes (compare with ``IKStatus.SOLVED`` etc.).
    residual : ndarray, shape (N, 2)
        Position (m) and rotation (rad) residuals.
    task : tuple of str
    config : tuple of frozenset, length N
    iterations : ndarray of int, shape (N,)
    solver : str
    messages : tuple of str, length N
        What happened to each target ("" when solved); made on first access from
        ``explain`` (a callable returning the messages), so a large batch does not pay
        for formatting messages nobody reads.
    """

    ok: np.ndarray
    q: np.ndarray
    status: np.ndarray
    residual: np.ndarray
    task: tuple[str, ...]
    config: tuple[frozenset[str], ...]
    iterations: np.ndarray
    solver: str = ""
    explain: Callable[[], tuple[str, ...]] | None = field(default=None, repr=False)

    @functools.cached_property
    def messages(self) -> tuple[str, ...]:
        """One message per target ("" when solved)."""
        if self.explain is None:
            return ("",) * len(self)
        return tuple(self.explain())

    def __len__(self) -> int:
        return int(self.ok.shape[0])

    def __getitem__(self, k: int) -> IKResult:
        if not isinstance(k, (int, np.integer)):
            from armkit.errors import ParameterError

            raise ParameterError(f"index an IK batch with an integer, got {k!r}")
        k = int(k)
        if k < 0:
            k += len(self)
        if not 0 <= k < len(self):
            raise IndexError(f"IK batch index {k} out of range for {len(self)} targets")
        qk = self.q[k]
        st = IKStatus(int(self.status[k]))
        return IKResult(ok=bool(self.ok[k]), q=None if np.isnan(qk).any() else qk.copy(),
                        status=st, residual=(float(self.residual[k, 0]),
                                             float(self.residual[k, 1])),
                        task=self.task, config=self.config[k],
                        iterations=int(self.iterations[k]), message=self.messages[k],
                        solver=self.solver)

    def __iter__(self) -> Iterator[IKResult]:
        for k in range(len(self)):
            yield self[k]

    @property
    def all_ok(self) -> bool:
        """True when every target was solved."""
        return bool(np.all(self.ok))

    def raise_if_failed(self) -> np.ndarray:
        """Return q (N, n) when every target is ok, else raise ``IKFailedError`` naming the
        first failure."""
        bad = np.flatnonzero(~self.ok)
        if bad.size:
            k = int(bad[0])
            st = IKStatus(int(self.status[k])).name
            raise IKFailedError(f"{bad.size} of {len(self)} targets failed; target {k}: "
                                f"{st}: {self.messages[k]}", self)
        return self.q

    def __repr__(self) -> str:
        return (f"IKBatchResult(N={len(self)}, ok={int(np.sum(self.ok))}/{len(self)}, "
                f"solver={self.solver!r})")


__all__ = ["IKBatchResult", "IKResult", "IKStatus"]

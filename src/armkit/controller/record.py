"""The controller's records: the event log entries and the sampled trajectory."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Event:
    """One entry of the controller's log.

    Attributes
    ----------
    time : float
        Simulated time (s).
    line : int
        Program line given by :meth:`Controller.context` (0 when none).
    instruction : str
    message : str
    """

    time: float
    line: int
    instruction: str
    message: str


@dataclass(frozen=True)
class SampleRecord:
    """The sampled trajectory of a run: one row per controller tick.

    Attributes
    ----------
    t : ndarray, shape (K,)
    q, qd : ndarray, shape (K, n)
    """

    t: np.ndarray
    q: np.ndarray
    qd: np.ndarray

    def __len__(self) -> int:
        return int(self.t.size)


class Recorder:
    """Samples kept as chunks (one per motion or standstill), joined when read.

    >>> rec = Recorder(np.zeros(2), 0.1)
    >>> rec.append(0, np.ones((3, 2)), np.zeros((3, 2)))
    >>> rec.hold(3, np.ones(2), 2)
    >>> r = rec.record(); r.t.round(2).tolist(), len(r)
    ([0.0, 0.1, 0.2, 0.3, 0.4, 0.5], 6)
    """

    def __init__(self, q0: np.ndarray, dt: float) -> None:
        self._dt = dt
        self._n = q0.size
        self._chunks: list[tuple[np.ndarray, np.ndarray, np.ndarray]] = [
            (np.zeros(1, dtype=np.int64), q0[None].copy(), np.zeros((1, q0.size)))]
        self._record: SampleRecord | None = None

    def append(self, tick: int, q: np.ndarray, qd: np.ndarray) -> None:
        """Samples (K, n) at ticks tick + 1 .. tick + K."""
        k = q.shape[0]
        if k:
            self._chunks.append((np.arange(tick + 1, tick + k + 1, dtype=np.int64), q, qd))
            self._record = None

    def hold(self, tick: int, q: np.ndarray, k: int) -> None:
        """Standing still at ``q`` for ticks tick + 1 .. tick + k (no copies made)."""
        if k > 0:
            self._chunks.append((np.arange(tick + 1, tick + k + 1, dtype=np.int64),
                                 np.broadcast_to(q.copy(), (k, self._n)),
                                 np.broadcast_to(np.zeros(self._n), (k, self._n))))
            self._record = None

    def record(self) -> SampleRecord:
        """All samples so far, from time 0."""
        if self._record is None:
            ticks = np.concatenate([c[0] for c in self._chunks])
            self._record = SampleRecord(ticks * self._dt,
                                        np.concatenate([c[1] for c in self._chunks]),
                                        np.concatenate([c[2] for c in self._chunks]))
        return self._record


__all__ = ["Event", "Recorder", "SampleRecord"]

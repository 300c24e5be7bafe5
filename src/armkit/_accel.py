"""The one shim between armkit and its compiled kernels (numba), private.

``njit`` compiles with numba (cached on disk) when numba is installed and the environment
variable ``ARMKIT_NO_NUMBA`` is not set; otherwise it returns the plain Python function, so
every kernel also runs (slowly) as pure Python/numpy. Batch kernels share their rows
among threads through :func:`run_rows`, the one threading strategy of the library.
"""
from __future__ import annotations

import os
from collections.abc import Callable
from typing import Any

ENABLED = False

if not os.environ.get("ARMKIT_NO_NUMBA"):
    try:
        import numba as _numba

        ENABLED = True
    except ImportError:  # pragma: no cover - exercised on machines without numba
        ENABLED = False


def njit(*args: Any, **kwargs: Any) -> Callable[..., Any]:
    """``numba.njit(cache=True, ...)`` when available, else the identity decorator."""
    if ENABLED:
        kwargs.setdefault("cache", True)
        kwargs.setdefault("nogil", True)
        return _numba.njit(*args, **kwargs)
    if args and callable(args[0]):
        return args[0]
    return lambda f: f


def direct(kernel: Any) -> Any:
    """The compiled entry of a kernel with one eager signature, called without numba's
    type dispatch (~0.2 us of a ~1 us single call); the kernel itself without numba.

    The entry converts its arguments without checking their types: an object that is not
    an ndarray (or a subclass) is refused with a TypeError, but an ndarray is taken as it
    is, so a caller passes only float64 arrays of the signature's number of dimensions
    (tests ``a.dtype is float64`` and ``a.ndim``; the kernel checks the lengths and the
    strides): another dtype of the same item size would be misread, another number of
    dimensions would overwrite memory. Any other kernel comes back unchanged. A kernel
    compiled without NRT (``njit(..., _nrt=False)``: it allocates nothing) takes each
    array as a bare pointer, ~0.03 us less per array than a counted record.
    """
    overloads = getattr(kernel, "overloads", None)
    if not overloads or len(overloads) != 1:
        return kernel
    entry = getattr(next(iter(overloads.values())), "entry_point", None)
    return entry if callable(entry) else kernel


# --- the one threading strategy of the batch kernels ------------------------------------
#
# A batch kernel is a compiled function ``kernel(*args, k0, k1)`` that computes rows
# k0..k1-1 of its outputs without holding the GIL (numba ``nogil``), so that threads of
# one process share the work. :func:`run_rows` cuts 0..N into chunks, largest first
# (guided: each about the remaining work over 2 x threads, never below ``chunk`` rows)
# and hands them out one at a time to whichever thread asks next: the calling thread and
# ``threads - 1`` helpers of one pool. A helper that waits for a core (another process
# holds it) takes no chunk until it runs, so the calling thread never waits for a thread
# that has not started; it waits only for a chunk a helper is still computing, and the
# last chunks are the smallest. Each row is computed exactly as on one thread, so the
# result does not depend on the number of threads.

import threading as _threading
import time

#: [executor, its helpers] of the process (reset in a forked child, which has no threads)
_POOL: list[Any] = [None, 0]
_CORES: list[int] = []
_LOCK = _threading.Lock()


def _reset_pool() -> None:
    _POOL[0], _POOL[1] = None, 0
    _CORES.clear()


if hasattr(os, "register_at_fork"):
    os.register_at_fork(after_in_child=_reset_pool)


def cores() -> int:
    """The processors this process may run on (``os.sched_getaffinity``), at least 1."""
    if not _CORES:
        try:
            _CORES.append(max(1, len(os.sched_getaffinity(0))))
        except (AttributeError, OSError):  # pragma: no cover - not Linux
            _CORES.append(max(1, os.cpu_count() or 1))
    return _CORES[0]


def max_threads() -> int:
    """The most threads a batch uses: ``ARMKIT_THREADS`` when set (at least 1; 1 turns
    threads off), else :func:`cores`."""
    env = os.environ.get("ARMKIT_THREADS")
    if env:
        try:
            return max(1, int(env))
        except ValueError:
            pass
    return cores()


def threads_for(N: int, min_rows: int, threads: int | None = None) -> int:
    """How many threads a batch of N rows uses: one below ``2 * min_rows`` rows (a
    kernel's ``min_rows`` is the batch below which a second thread was measured not to
    pay: waking it costs more than its share saves), else at most one thread per
    ``min_rows`` rows, :func:`max_threads` (or ``threads``) and the cores, and, unless
    ``threads`` or ``ARMKIT_THREADS`` sets the number, no more than the cores other
    processes leave idle (:func:`_idle_cores`); without compiled kernels, one."""
    if not ENABLED or N < 2 * min_rows:
        return 1
    auto = threads is None and not os.environ.get("ARMKIT_THREADS")
    t = max_threads() if threads is None else max(1, int(threads))
    t = max(1, min(t, cores(), N // min_rows))
    if t > 1 and auto:
        t = min(t, _idle_cores(t))
    return t


#: [time read, 1-minute load average] of the last reading (kept for a second)
_LOADAVG: list[float] = [-1e9, 1.0]


def _idle_cores(t: int) -> int:
    """Cores not taken by other work: the cores less the 1-minute load average
    (``os.getloadavg``, read at most once a second) beyond what ``t`` threads of this
    process could add themselves; at least 1. When other processes already keep the
    cores busy, a second thread of ours only shares a core with them (measured at a load
    average of 4 on 2 cores: two threads then ran up to 10 % slower than one)."""
    now = time.monotonic()
    if now - _LOADAVG[0] > 1.0:
        try:
            _LOADAVG[1] = os.getloadavg()[0]
        except (AttributeError, OSError):  # pragma: no cover - not Unix
            _LOADAVG[1] = 0.0
        _LOADAVG[0] = now
    other = max(0.0, _LOADAVG[1] - t)
    return max(1, int(cores() - other + 0.5))


def _pool(helpers: int) -> Any:
    if _POOL[0] is None or _POOL[1] < helpers:
        from concurrent.futures import ThreadPoolExecutor

        with _LOCK:
            if _POOL[0] is None or _POOL[1] < helpers:
                old = _POOL[0]
                _POOL[0] = ThreadPoolExecutor(max_workers=helpers,
                                              thread_name_prefix="armkit-batch")
                _POOL[1] = helpers
                if old is not None:
                    old.shutdown(wait=False)
    return _POOL[0]


def _cuts(N: int, threads: int, chunk: int) -> list[tuple[int, int]]:
    cuts = []
    k = 0
    while k < N:
        m = max(chunk, (N - k) // (2 * threads))
        cuts.append((k, min(N, k + m)))
        k += m
    return cuts


class _Share:
    """The chunks of one batch call and the count of those a helper is computing."""

    __slots__ = ("args", "busy", "done", "error", "it", "kernel", "lock", "status")

    def __init__(self, kernel: Any, args: tuple[Any, ...], cuts: list[tuple[int, int]]):
        self.kernel, self.args, self.it = kernel, args, iter(cuts)
        self.lock = _threading.Lock()
        self.done = _threading.Condition(self.lock)
        self.busy = 0
        self.status = 0
        self.error: BaseException | None = None

    def help(self) -> None:
        """A helper's loop: claim a chunk (under the lock, so the caller sees it busy),
        compute it, repeat until none is left."""
        while True:
            with self.lock:
                cut = next(self.it, None)
                if cut is None or self.error is not None:
                    return
                self.busy += 1
            try:
                s = self.kernel(*self.args, cut[0], cut[1])
            except BaseException as exc:  # noqa: BLE001 - re-raised by the caller
                s = 0
                self.error = exc
            with self.lock:
                if s:
                    self.status = max(self.status, int(s))
                self.busy -= 1
                self.done.notify_all()


def run_rows(kernel: Any, N: int, args: tuple[Any, ...], *, min_rows: int, chunk: int,
             threads: int | None = None) -> int:
    """``kernel(*args, k0, k1)`` over rows 0..N, on :func:`threads_for` threads.

    Returns the largest status a chunk returned (``None`` counts 0); an exception raised
    in any chunk is raised here (the one of the lowest rows when several raise is not
    promised: every chunk's error is the same kind of problem).
    """
    t = threads_for(N, min_rows, threads)
    if t == 1:
        s = kernel(*args, 0, N)
        return int(s) if s else 0
    share = _Share(kernel, args, _cuts(N, t, chunk))
    pool = _pool(t - 1)
    for _ in range(t - 1):
        pool.submit(share.help)
    it, lock = share.it, share.lock
    status = 0
    while share.error is None:
        with lock:
            cut = next(it, None)
        if cut is None:
            break
        try:
            s = kernel(*args, cut[0], cut[1])
        except BaseException as exc:  # noqa: BLE001 - raised below, helpers stopped first
            share.error = exc
            break
        if s:
            status = max(status, int(s))
    with lock:
        while share.busy:
            share.done.wait()
    if share.error is not None:
        raise share.error
    return max(status, share.status)

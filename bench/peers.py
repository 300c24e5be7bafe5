"""Shared helpers for the benchmarks in bench/ (not part of armkit, not tested).

Run benchmarks with the bench venv, which has the peers installed::

    .venv-bench/bin/python bench/bench_<name>.py [--quick]
    .venv-bench/bin/python bench/run_all.py [--quick]

A bench module does ``from peers import load_peers, timeit_us, print_table`` (bench/ is on
``sys.path`` when a script in it runs, and run_all.py puts it there too).
"""

from __future__ import annotations

import argparse
import gc
import importlib
import json
import math
import statistics
import sys
import time
from collections.abc import Callable, Sequence
from pathlib import Path
from types import ModuleType
from typing import Any

#: import name of each peer -> distribution name on PyPI
PEERS: dict[str, str] = {
    "roboticstoolbox": "roboticstoolbox-python",
    "pinocchio": "pin",
    "ikpy": "ikpy",
    "ruckig": "ruckig",
    "pytracik": "pytracik",
}

ROOT = Path(__file__).resolve().parent.parent
PEER_MODELS = ROOT / "tests" / "data" / "peer_models"


def load_peers(
    names: Sequence[str] | None = None, *, verbose: bool = False
) -> dict[str, ModuleType | None]:
    """Import the peers that are available.

    Parameters
    ----------
    names : sequence of str, optional
        Import names to try (default: every key of ``PEERS``).
    verbose : bool
        Print one line per peer that failed to import, with the reason.

    Returns
    -------
    dict
        import name -> module, or None when it is missing or fails to import (never raises).
    """
    out: dict[str, ModuleType | None] = {}
    for name in names if names is not None else PEERS:
        try:
            out[name] = importlib.import_module(name)
        except Exception as exc:  # noqa: BLE001 (a broken peer must not stop a benchmark run)
            out[name] = None
            if verbose:
                print(f"peer {name} unavailable: {type(exc).__name__}: {exc}", file=sys.stderr)
    return out


def peer_versions() -> dict[str, str]:
    """Installed version of each peer distribution ("missing" when not installed)."""
    import importlib.metadata as md

    out = {}
    for mod, dist in PEERS.items():
        try:
            out[mod] = md.version(dist)
        except md.PackageNotFoundError:
            out[mod] = "missing"
    return out


def load_peer_model(name: str) -> dict[str, Any]:
    """A robot parameter dump from tests/data/peer_models (``puma560``, ``panda``, ``stanford``)."""
    return json.loads((PEER_MODELS / f"{name}.json").read_text())


def timeit_us(
    fn: Callable[[], Any],
    *,
    repeat: int = 7,
    number: int | None = None,
    min_time: float = 0.02,
) -> float:
    """Median wall time of one call of ``fn()``, in microseconds.

    Parameters
    ----------
    fn : callable
        Called with no arguments (wrap with a lambda or functools.partial).
    repeat : int
        Number of timed batches; the result is the median over them.
    number : int, optional
        Calls per batch.  By default it is chosen so that one batch takes at least
        ``min_time`` seconds (doubling from 1).
    min_time : float
        Target duration of one batch in seconds when ``number`` is None.

    Returns
    -------
    float
        Median over the batches of (batch time / number), in microseconds.
    """
    if repeat < 1:
        raise ValueError(f"repeat must be >= 1, got {repeat}")
    fn()  # warm up (imports, caches, JIT)
    if number is None:
        number = 1
        while True:
            t0 = time.perf_counter_ns()
            for _ in range(number):
                fn()
            if time.perf_counter_ns() - t0 >= min_time * 1e9 or number >= 1 << 24:
                break
            number *= 2
    elif number < 1:
        raise ValueError(f"number must be >= 1, got {number}")
    gc_was_enabled = gc.isenabled()
    gc.disable()
    try:
        per_call = []
        for _ in range(repeat):
            t0 = time.perf_counter_ns()
            for _ in range(number):
                fn()
            per_call.append((time.perf_counter_ns() - t0) / number / 1e3)
    finally:
        if gc_was_enabled:
            gc.enable()
    return statistics.median(per_call)


def _cell(x: Any) -> str:
    if x is None:
        return "-"
    if isinstance(x, float):
        if math.isnan(x):
            return "nan"
        ax = abs(x)
        if ax == 0:
            return "0"
        if ax >= 1e5 or ax < 1e-3:
            return f"{x:.3g}"
        if ax >= 100:
            return f"{x:.0f}"
        if ax >= 10:
            return f"{x:.1f}"
        return f"{x:.3g}" if ax < 1 else f"{x:.2f}"
    return str(x).replace("|", "\\|")


def format_table(rows: Sequence[Sequence[Any]], headers: Sequence[str]) -> str:
    """A markdown table as a string (floats shortened, None shown as '-')."""
    cells = [[_cell(c) for c in row] for row in rows]
    head = [str(h) for h in headers]
    for row in cells:
        if len(row) != len(head):
            raise ValueError(f"row has {len(row)} cells, expected {len(head)}: {row}")
    width = [max([len(h)] + [len(r[i]) for r in cells]) for i, h in enumerate(head)]

    def line(vals: Sequence[str]) -> str:
        return "| " + " | ".join(v.ljust(w) for v, w in zip(vals, width)) + " |"

    out = [line(head), "| " + " | ".join("-" * w for w in width) + " |"]
    out += [line(r) for r in cells]
    return "\n".join(out)


def print_table(
    rows: Sequence[Sequence[Any]], headers: Sequence[str], *, title: str | None = None
) -> None:
    """Print a markdown table (with an optional ``### title`` line above it)."""
    if title:
        print(f"\n### {title}\n")
    print(format_table(rows, headers))
    sys.stdout.flush()


def ratio(t_peer: float | None, t_armkit: float | None) -> float | None:
    """t_peer / t_armkit (> 1 means armkit is faster); None if either is missing."""
    if t_peer is None or t_armkit is None or t_armkit <= 0:
        return None
    return t_peer / t_armkit


def bench_args(argv: Sequence[str] | None = None, description: str = "") -> argparse.Namespace:
    """Parse the common bench options (``--quick``) from argv (default sys.argv[1:])."""
    p = argparse.ArgumentParser(description=description)
    p.add_argument("--quick", action="store_true", help="fewer sizes and repeats")
    return p.parse_args(argv)


if __name__ == "__main__":
    vs = peer_versions()
    ok = load_peers(verbose=True)
    print_table(
        [(k, vs[k], "yes" if ok[k] is not None else "no") for k in PEERS],
        ["peer", "version", "imports"],
        title="peers",
    )
    print_table(
        [("sum(range(100))", timeit_us(lambda: sum(range(100))))],
        ["call", "us"],
        title="timer check",
    )

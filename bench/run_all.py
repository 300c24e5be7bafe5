"""Run every bench/bench_*.py in one process and print their tables.

    .venv-bench/bin/python bench/run_all.py [--quick] [-k SUBSTRING]

Each module's ``main`` is called with an argv list (``["--quick"]`` or ``[]``) when it takes
a parameter, else with no argument and ``sys.argv`` set accordingly.  A module that fails
to import or raises is reported (traceback) and the run goes on; the exit status is 1 if
any module failed.
"""

from __future__ import annotations

import argparse
import importlib.util
import inspect
import sys
import time
import traceback
from pathlib import Path

BENCH = Path(__file__).resolve().parent
if str(BENCH) not in sys.path:
    sys.path.insert(0, str(BENCH))

from peers import SUMMARY_HEADERS, format_table, load_peers, peer_versions, print_table, summary_rows


def _call_main(mod: object, argv: list[str]) -> None:
    main = getattr(mod, "main", None)
    if main is None or not callable(main):
        raise AttributeError(f"{getattr(mod, '__name__', mod)} has no main()")
    params = inspect.signature(main).parameters
    if params:
        main(argv)
        return
    saved = sys.argv
    sys.argv = [str(getattr(mod, "__file__", "bench")), *argv]
    try:
        main()
    finally:
        sys.argv = saved


def run(paths: list[Path], argv: list[str]) -> list[tuple[str, str, float]]:
    results = []
    for path in paths:
        name = path.stem
        print(f"\n## {name}\n", flush=True)
        t0 = time.perf_counter()
        status = "ok"
        try:
            spec = importlib.util.spec_from_file_location(f"bench_run_all_{name}", path)
            assert spec is not None and spec.loader is not None
            mod = importlib.util.module_from_spec(spec)
            sys.modules[spec.name] = mod
            try:  # Dask's workers cannot import this synthetic module: its functions go by value
                import cloudpickle
                cloudpickle.register_pickle_by_value(mod)
            except ImportError:
                pass
            spec.loader.exec_module(mod)
            _call_main(mod, argv)
        except SystemExit as exc:  # argparse or an explicit exit inside a bench
            if exc.code not in (0, None):
                status = f"exit {exc.code}"
                print(f"{name}: SystemExit({exc.code})", flush=True)
        except Exception as exc:  # noqa: BLE001 (report and go on to the next module)
            status = f"{type(exc).__name__}: {exc}"
            traceback.print_exc(file=sys.stdout)
            print(f"{name}: FAILED ({status})", flush=True)
        sys.stdout.flush()
        results.append((name, status, time.perf_counter() - t0))
    return results


ROOT = BENCH.parent
DOCS = ROOT / "docs" / "benchmarks.md"
INTRO = """# Benchmarks

This page is written by `make bench` (`bench/run_all.py --write-docs`): one run of every
benchmark, one table. armkit is measured beside the peer libraries **in one process, on the
same inputs**; each row gives the ratio peer time / armkit time first (above 1: armkit is
faster), the goal set for that ratio, and the 1-minute load average when the row's
measurement began (the machine is shared: quote the ratios, not the absolute times). The
peers live in a second virtual environment, `.venv-bench` (the `bench` extra:
roboticstoolbox-python, pinocchio, ikpy, ruckig, pytracik). Tests never assert a wall-clock
time; the benchmarks do the timing.

```sh
make bench                                        # every benchmark, full size, this page
.venv-bench/bin/python bench/run_all.py --quick   # the same, smaller, table printed only
.venv-bench/bin/python bench/bench_ik.py --quick  # one benchmark, its own tables
```

How the rows are measured:

* **single calls** (`bench_dynamics`, `bench_fk`): armkit through the `Robot` methods
  (`robot.jacobian(q)`, `robot.inverse_dynamics(q, qd, qdd)`, ...) on rigid-body models
  (motor inertia and friction off, as the peers have none); Pinocchio models built from the
  same DH tables (`tests/data/peer_models`): Jacobian = `computeFrameJacobian(model, data,
  q, tool, LOCAL_WORLD_ALIGNED)`, `rnea`, `crba` (its upper triangle; armkit returns the
  full matrix), `computeGeneralizedGravity`, `aba`. Medians of five rounds that alternate
  armkit and the peer; each round keeps the fastest of 15 short interleaved batches of each.
* **batches**: armkit's batch call against the peer's fastest batch (roboticstoolbox's C
  `ETS.eval`) or a Python loop of the peer's single call.
* **threads** (`bench_threads`): every batch kernel with one thread and with two
  (`ARMKIT_THREADS`), alone and beside a process that keeps one core busy; the ratio is
  t(1 thread) / t(2 threads), goal >= 1 / 1.1 (two threads never more than 10 % slower).
* **trajectories**: medians of five alternating rounds against `jtraj`, ruckig's
  `calculate` (same limits, durations equal to 1e-6 s) and `ctraj` + `ik_LM`.
* **CLI** (`bench_cli`): whole `armkit` processes, median wall time of five runs after a
  warm-up with the bytecode cache written; the ratio is 0.3 s / that time (goal >= 1:
  under 0.3 s). Its own table also gives a cold bytecode cache.
"""


def write_docs(path: Path, table: str, versions: dict[str, str], quick: bool) -> None:
    """Write path (docs/benchmarks.md): the fixed introduction, then this run's table."""
    import os
    import platform

    head = (f"One run of `bench/run_all.py{' --quick' if quick else ''}` on "
            f"{platform.machine()}, {os.cpu_count()} cores shared with other work, "
            f"{time.strftime('%Y-%m-%d')}; peers: "
            + ", ".join(f"{k} {v}" for k, v in versions.items()) + ".")
    path.write_text(f"{INTRO}\n## Every row, one run\n\n{head}\n\n{table}\n")
    print(f"wrote {path}")


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--quick", action="store_true", help="pass --quick to every benchmark")
    p.add_argument("-k", default="", help="run only modules whose name contains this")
    p.add_argument("--write-docs", metavar="PATH", nargs="?", const=str(DOCS), default=None,
                   help=f"write the summary table into PATH (default {DOCS.relative_to(ROOT)})")
    args = p.parse_args(argv)

    vs = peer_versions()
    ok = load_peers(verbose=True)
    print_table(
        [(k, vs[k], "yes" if ok[k] is not None else "no") for k in vs],
        ["peer", "version", "imports"],
        title="peers",
    )
    paths = sorted(q for q in BENCH.glob("bench_*.py") if args.k in q.stem)
    if not paths:
        print("no bench_*.py modules found")
        return 0
    results = run(paths, ["--quick"] if args.quick else [])
    print_table(
        [(n, s, t) for n, s, t in results], ["module", "status", "seconds"], title="modules"
    )
    table = format_table(summary_rows(), SUMMARY_HEADERS)
    print("\n### every row: peer time / armkit time (> 1: armkit faster), goal, load average "
          "at the row's start\n")
    print(table)
    if args.write_docs:
        write_docs(Path(args.write_docs), table, vs, args.quick)
    return 1 if any(s != "ok" for _, s, _ in results) else 0


if __name__ == "__main__":
    sys.exit(main())

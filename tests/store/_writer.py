"""Child process for the nothing-lost tests (run as a script, not collected by pytest).

usage: python _writer.py CELL MODE PREFIX COUNT

MODE commit: save COUNT locations PREFIX0.., one transaction each, print each index after its
             commit returns, then start one more transaction with many writes, print
             "IN_TXN" and sleep until killed.
MODE teach:  save COUNT locations and append each to path SHARED (a read-modify-write in one
             transaction), as two pendants teaching into one cell do.
MODE record: keep saving recordings of 2000 samples, printing each index after its commit.
"""
import sys
import time

import numpy as np

from armkit import store


def main() -> None:
    path, mode, prefix, count = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4])
    cell = store.open(path)
    q = np.radians([10.0, 20.0, -30.0, 5.0, 15.0, 25.0])
    if mode == "commit":
        for i in range(count):
            cell.save_location(f"#{prefix}{i}", joints=q, robot="puma560")
            print(i, flush=True)
        with cell.transaction():
            for i in range(count, count + 500):
                cell.save_location(f"#{prefix}{i}", joints=q, robot="puma560")
            cell.save_program("HALF", "MOVE #X\n")
            print("IN_TXN", flush=True)
            time.sleep(600)
    elif mode == "teach":
        for i in range(count):
            with cell.transaction():
                name = f"#{prefix}{i}"
                cell.save_location(name, joints=q * (1 + 0.001 * i), robot="puma560")
                if cell.paths():
                    pts = list(cell.path("SHARED").points)
                    cell.save_path("SHARED", [*pts, store.PathPoint(name)], replace=True)
                else:
                    cell.save_path("SHARED", [name])
        print("DONE", flush=True)
    elif mode == "record":
        t = np.arange(2000) * 0.004
        qs = np.tile(q, (2000, 1))
        i = 0
        while True:
            cell.save_recording(f"{prefix}{i}", t, qs + 1e-6 * i, robot="puma560")
            print(i, flush=True)
            i += 1


if __name__ == "__main__":
    main()

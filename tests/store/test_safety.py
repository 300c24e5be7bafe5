"""Nothing lost: a writer killed mid-transaction, two processes teaching at once, damaged
and foreign files refused and left untouched, schema migrations."""
import hashlib
import os
import signal
import sqlite3
import subprocess
import sys

import numpy as np
import pytest

from armkit import store
from armkit.errors import CellError
from armkit.store import _db

WRITER = os.path.join(os.path.dirname(__file__), "_writer.py")


def _spawn(*args):
    return subprocess.Popen([sys.executable, WRITER, *map(str, args)], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)


def _digest(path):
    return hashlib.sha256(open(path, "rb").read()).hexdigest()


def _check_ok(path):
    con = sqlite3.connect(path)
    try:
        assert con.execute("PRAGMA integrity_check").fetchall() == [("ok",)]
    finally:
        con.close()


def test_sigkill_inside_a_transaction(cell_path):
    store.open(cell_path).close()
    p = _spawn(cell_path, "commit", "K", 40)
    seen = []
    for line in p.stdout:
        line = line.strip()
        if line == "IN_TXN":
            break
        seen.append(int(line))
    p.send_signal(signal.SIGKILL)
    p.wait(timeout=10)
    assert seen == list(range(40))
    _check_ok(cell_path)
    with store.open(cell_path) as c:
        names = [x.name for x in c.locations()]
        assert names == [f"#K{i}" for i in range(40)]  # every commit, nothing of the last one
        assert c.programs() == []
        c.save_location("#AFTER", joints=np.zeros(6), robot="puma560")  # still writable
        assert c.has_location("#AFTER")


def test_sigkill_at_a_random_moment_keeps_every_commit(cell_path):
    store.open(cell_path).close()
    # no fixed sleeps (a busy machine makes any delay wrong): wait for the writer's own
    # report of its k-th commit, then kill it somewhere inside the next save
    for delay in (1, 4):
        p = _spawn(cell_path, "record", f"R{delay}_", 0)
        assert p.stdout is not None
        seen = []
        for line in p.stdout:
            seen.append(int(line))
            if len(seen) >= delay:
                break
        p.send_signal(signal.SIGKILL)
        out, _ = p.communicate(timeout=60)
        committed = seen + [int(x) for x in out.split()]
        assert committed, "the writer committed nothing before it was killed"
        _check_ok(cell_path)
        with store.open(cell_path) as c:
            names = {r.name for r in c.recordings()}
            for i in committed:
                rec = c.recording(f"R{delay}_{i}")
                assert rec.n_samples == 2000
                assert rec.q[0, 0] == pytest.approx(np.radians(10.0) + 1e-6 * i, abs=1e-15)
            # at most the one in flight may also have made it
            assert len([n for n in names if n.startswith(f"R{delay}_")]) - len(committed) <= 1


def test_two_processes_teaching_at_once(cell_path):
    with store.open(cell_path) as c:
        c.set_robot("puma560")
    n = 60
    a, b = _spawn(cell_path, "teach", "A", n), _spawn(cell_path, "teach", "B", n)
    for p in (a, b):
        out, err = p.communicate(timeout=120)
        assert p.returncode == 0, err
        assert out.strip() == "DONE"
    with store.open(cell_path) as c:
        names = {x.name for x in c.locations()}
        assert names == {f"#A{i}" for i in range(n)} | {f"#B{i}" for i in range(n)}
        pts = c.path("SHARED").locations
        assert sorted(pts) == sorted(names)  # no read-modify-write was lost
        assert [p for p in pts if p.startswith("#A")] == [f"#A{i}" for i in range(n)]


def test_other_files_refused_and_untouched(tmp_path):
    text = tmp_path / "cell.yaml"
    text.write_text("armkit_cell: 1\nlocations: {}\n")
    other = tmp_path / "other.db"
    con = sqlite3.connect(other)
    con.execute("CREATE TABLE t (x)")
    con.execute("INSERT INTO t VALUES (1)")
    con.commit()
    con.close()
    folder = tmp_path / "dir.db"
    folder.mkdir()
    for f, msg in ((text, "not an armkit cell \\(not a SQLite database"),
                   (other, "SQLite database but not an armkit cell"),
                   (folder, "not an armkit cell")):
        before = _digest(f) if f.is_file() else None
        with pytest.raises(CellError, match=msg):
            store.open(f)
        if before:
            assert _digest(f) == before
        assert not os.path.exists(f"{f}-wal") and not os.path.exists(f"{f}-journal")


def _filled(path):
    with store.open(path) as c:
        c.set_robot("puma560")
        with c.transaction():
            for i in range(400):
                c.save_location(f"P{i}", trans=[0.001 * i, 0.2, 0.3, 0.1, 0.2, 0.3])
        c.save_recording("R", np.arange(5000) * 0.01, np.zeros((5000, 6)))
    # leave a clean file: fold the WAL into the main file
    con = sqlite3.connect(path)
    con.execute("PRAGMA wal_checkpoint(TRUNCATE)")
    con.execute("PRAGMA journal_mode = DELETE")
    con.close()


@pytest.mark.parametrize("damage", ["pages", "header", "truncated", "btree"])
def test_damaged_file_refused_and_untouched(cell_path, damage):
    _filled(cell_path)
    size = os.path.getsize(cell_path)
    with open(cell_path, "r+b") as f:
        if damage == "pages":  # garbage over the middle of the file
            f.seek(size // 3)
            f.write(os.urandom(4096 * 3))
        elif damage == "header":
            f.write(b"garbage garbage!")
        elif damage == "truncated":
            f.truncate(size // 2)
        else:  # a page of the locations table zeroed: the b-tree no longer adds up
            f.seek(4096 * 3)
            f.write(b"\x00" * 4096)
    before = _digest(cell_path)
    with pytest.raises(CellError, match="damaged|not an armkit cell"), \
            store.open(cell_path) as c:
        c.locations()
        c.recording("R")
    assert _digest(cell_path) == before
    with pytest.raises(CellError):
        store.load_any(cell_path)


def test_newer_schema_refused(cell_path):
    store.open(cell_path).close()
    con = sqlite3.connect(cell_path)
    con.execute(f"PRAGMA user_version = {store.SCHEMA_VERSION + 1}")
    con.close()
    before = _digest(cell_path)
    with pytest.raises(CellError, match="newer armkit"):
        store.open(cell_path)
    assert _digest(cell_path) == before


def test_migration_from_schema_1_keeps_data(cell_path):
    con = sqlite3.connect(cell_path, isolation_level=None)
    con.execute("BEGIN")
    con.execute(f"PRAGMA application_id = {_db.APPLICATION_ID}")
    _db.MIGRATIONS[0](con)
    con.execute("PRAGMA user_version = 1")
    con.execute("INSERT INTO locations (name, kind, value) VALUES ('OLD', 'trans', "
                "'[1, 2, 3, 0, 0, 0]')")
    con.execute("COMMIT")
    con.close()
    with store.open(cell_path) as c:
        assert c.schema_version == store.SCHEMA_VERSION == 3
        assert c.location("OLD").trans[:3].tolist() == [0.001, 0.002, 0.003]
        hist = c._db.query("SELECT version, applied_at IS NOT NULL FROM schema_history")
        assert hist == [(1, 0), (2, 0), (3, 1)]
        c.save_recording("NEW", [0.0, 1.0], [[0.0], [1.0]])  # the v2 table is there
        assert c.recordings()[0].name == "NEW"


def test_failed_migration_changes_nothing(cell_path, monkeypatch):
    con = sqlite3.connect(cell_path, isolation_level=None)
    con.execute("BEGIN")
    con.execute(f"PRAGMA application_id = {_db.APPLICATION_ID}")
    _db.MIGRATIONS[0](con)
    con.execute("PRAGMA user_version = 1")
    con.execute("COMMIT")
    con.close()

    def broken(con):
        con.execute("CREATE TABLE recordings (x)")
        raise sqlite3.OperationalError("disk full (simulated)")

    monkeypatch.setattr(_db, "MIGRATIONS", [_db.MIGRATIONS[0], broken])
    with pytest.raises(CellError, match="disk full"):
        store.open(cell_path)
    con = sqlite3.connect(cell_path)
    assert con.execute("PRAGMA user_version").fetchone()[0] == 1
    assert con.execute("SELECT count(*) FROM sqlite_master WHERE name = 'recordings'"
                       ).fetchone()[0] == 0
    con.close()


def test_empty_file_becomes_a_cell(tmp_path):
    p = tmp_path / "new.db"
    p.write_bytes(b"")
    with store.open(p) as c:
        assert c.locations() == []
    assert store.is_cell_file(p)


def test_processes_creating_one_new_cell_at_once(tmp_path):
    path = os.fspath(tmp_path / "new.db")
    code = ("import sys, armkit.store as s; c = s.open(sys.argv[1]); "
            "[c.save_location(f'#{sys.argv[2]}{i}', joints=[0.1 * i]) for i in range(10)]")
    procs = [subprocess.Popen([sys.executable, "-c", code, path, f"W{k}"],
                              stderr=subprocess.PIPE, text=True) for k in range(4)]
    for p in procs:
        _, err = p.communicate(timeout=120)
        assert p.returncode == 0, err
    _check_ok(path)
    with store.open(path) as c:
        assert len(c.locations()) == 40
        assert c._db.query("PRAGMA journal_mode")[0][0] == "wal"

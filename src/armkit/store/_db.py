"""The SQLite file under a work cell: identification, schema and migrations, transactions.

A cell file is a SQLite database whose header carries armkit's ``application_id``
(``0x41524D4B``, "ARMK") and whose ``user_version`` is the schema version. A file that is
not SQLite, is SQLite but not an armkit cell, comes from a newer armkit, or is damaged is
refused with :class:`~armkit.errors.CellError` before anything is written to it.

Every change is one transaction: ``BEGIN IMMEDIATE`` takes the write lock at the start, so
two processes never interleave a read-modify-write; the journal is in WAL mode (readers do
not block the writer) and a busy timeout makes a second writer wait instead of failing.

>>> import os, tempfile
>>> path = os.path.join(tempfile.mkdtemp(), "c.db")
>>> db = Database(path)
>>> db.version == SCHEMA_VERSION
True
>>> db.close()
>>> identify(path)
'armkit'
"""
from __future__ import annotations

import contextlib
import os
import sqlite3
import struct
from collections.abc import Callable, Iterator
from typing import Any

from armkit.errors import CellError

APPLICATION_ID = 0x41524D4B  # "ARMK"
_MAGIC = b"SQLite format 3\x00"

#: the default time (s) a writer waits for another process's transaction to finish
BUSY_TIMEOUT = 30.0


def _script(con: sqlite3.Connection, sql: str) -> None:
    # one statement at a time: executescript() would commit the open transaction
    for stmt in sql.split(";"):
        if stmt.strip():
            con.execute(stmt)


def _v1(con: sqlite3.Connection) -> None:
    """Schema 1: the cell's settings, robots, locations, paths, frames, programs."""
    _script(con, """
        CREATE TABLE meta (key TEXT PRIMARY KEY, value TEXT NOT NULL);
        CREATE TABLE robots (name TEXT PRIMARY KEY COLLATE NOCASE, file TEXT NOT NULL,
                             saved_by TEXT, saved_at TEXT);
        CREATE TABLE locations (id INTEGER PRIMARY KEY,
                                name TEXT NOT NULL UNIQUE COLLATE NOCASE,
                                kind TEXT NOT NULL CHECK (kind IN ('trans', 'precision')),
                                value TEXT NOT NULL, joints TEXT, config TEXT, robot TEXT,
                                taught_by TEXT, taught_at TEXT);
        CREATE TABLE paths (name TEXT PRIMARY KEY COLLATE NOCASE, points TEXT NOT NULL,
                            saved_by TEXT, saved_at TEXT);
        CREATE TABLE frames (name TEXT PRIMARY KEY COLLATE NOCASE, value TEXT NOT NULL,
                             points TEXT NOT NULL, saved_by TEXT, saved_at TEXT);
        CREATE TABLE programs (name TEXT NOT NULL COLLATE NOCASE, version INTEGER NOT NULL,
                               source TEXT NOT NULL, saved_by TEXT, saved_at TEXT,
                               message TEXT NOT NULL DEFAULT '',
                               PRIMARY KEY (name, version));
    """)


def _v2(con: sqlite3.Connection) -> None:
    """Schema 2: recordings (timed joint samples as float64 blobs) and runs."""
    _script(con, """
        CREATE TABLE recordings (name TEXT PRIMARY KEY COLLATE NOCASE, robot TEXT, rate REAL,
                                 n_samples INTEGER NOT NULL, n_joints INTEGER NOT NULL,
                                 t BLOB NOT NULL, q BLOB NOT NULL,
                                 recorded_by TEXT, recorded_at TEXT);
        CREATE TABLE runs (id INTEGER PRIMARY KEY AUTOINCREMENT, program TEXT NOT NULL,
                           program_version INTEGER, robot TEXT, ok INTEGER NOT NULL,
                           error TEXT, result TEXT NOT NULL, log TEXT NOT NULL,
                           n_samples INTEGER NOT NULL, n_joints INTEGER NOT NULL,
                           t BLOB NOT NULL, q BLOB NOT NULL, source TEXT,
                           saved_by TEXT, saved_at TEXT);
        CREATE INDEX runs_program ON runs (program);
    """)


def _v3(con: sqlite3.Connection) -> None:
    """Schema 3: a table of the schema versions the file went through (and when); the
    versions before it are listed without a date."""
    _script(con, """
        CREATE TABLE schema_history (version INTEGER PRIMARY KEY, applied_at TEXT,
                                     armkit TEXT);
        INSERT INTO schema_history (version) VALUES (1), (2)
    """)


#: MIGRATIONS[k] takes a file from schema k to k + 1 (0 is an empty file). The version is
#: also in the header (``PRAGMA user_version``), which is what ``open`` reads first.
MIGRATIONS: list[Callable[[sqlite3.Connection], None]] = [_v1, _v2, _v3]
SCHEMA_VERSION = len(MIGRATIONS)


def identify(path: str | os.PathLike[str]) -> str:
    """What the file at ``path`` is, from its header alone (nothing is opened for writing).

    Returns ``"missing"``, ``"empty"`` (zero bytes), ``"armkit"`` (an armkit cell),
    ``"sqlite"`` (another SQLite database) or ``"other"``.

    >>> import tempfile
    >>> identify(tempfile.mkdtemp() + "/nothing.db")
    'missing'
    """
    try:
        with open(path, "rb") as f:
            head = f.read(100)
    except FileNotFoundError:
        return "missing"
    except IsADirectoryError:
        return "other"
    if not head:
        return "empty"
    if len(head) < 100 or not head.startswith(_MAGIC):
        return "other"
    (app_id,) = struct.unpack(">I", head[68:72])
    return "armkit" if app_id == APPLICATION_ID else "sqlite"


def _refuse(path: str, kind: str) -> CellError:
    if kind == "sqlite":
        return CellError(f"{path} is a SQLite database but not an armkit cell (its "
                         f"application_id is not armkit's); it was left untouched. Give a "
                         f"new file name, or run 'armkit cell init --cell NEW.db'")
    return CellError(f"{path} is not an armkit cell (not a SQLite database: a YAML cell "
                     f"description, or a damaged file?); it was left untouched")


class Database:
    """One connection to a cell file, with transactions that nest.

    Parameters
    ----------
    path : str or PathLike
    create : bool
        Create a new cell when the file is missing (or has zero bytes).
    check : bool
        Run SQLite's ``quick_check`` at open, so that a damaged file is refused at once.
    timeout : float
        Seconds a writer waits for another process's transaction (busy timeout).
    """

    def __init__(self, path: str | os.PathLike[str], *, create: bool = True,
                 check: bool = True, timeout: float = BUSY_TIMEOUT) -> None:
        self.path = os.fspath(path)
        kind = identify(self.path)
        if kind == "missing" and not create:
            raise CellError(f"no cell at {self.path}; create it with 'armkit cell init --cell "
                            f"{self.path}' (or open(..., create=True))")
        if kind not in ("missing", "empty", "armkit"):
            raise _refuse(self.path, kind)
        self._depth = 0
        self._reading = False
        self.tx = 0  # counts outermost transactions (a cache key for values read inside one)
        try:
            self.con = sqlite3.connect(self.path, timeout=timeout, isolation_level=None,
                                       check_same_thread=False)
        except sqlite3.Error as e:
            raise CellError(f"cannot open cell {self.path}: {e}") from None
        try:
            self._prepare(kind, check)
        except BaseException:
            self.con.close()
            raise

    # ------------------------------------------------------------------ opening
    def _prepare(self, kind: str, check: bool) -> None:
        con = self.con
        try:
            if kind == "armkit" and check:
                rows = con.execute("PRAGMA quick_check").fetchall()
                if rows != [("ok",)]:
                    lines = [ln for r in rows for ln in str(r[0]).splitlines()
                             if ln.strip() and not ln.startswith("***")]
                    detail = "; ".join(lines[:3]) + (f"; and {len(lines) - 3} more problems"
                                                     if len(lines) > 3 else "")
                    raise CellError(f"cell {self.path} is damaged ({detail}); it was left "
                                    f"untouched: restore it from a backup or an export")
            current = (kind == "armkit" and con.execute("PRAGMA user_version").fetchone()[0]
                       == SCHEMA_VERSION)
            with contextlib.nullcontext() if current else self.write():
                app_id = con.execute("PRAGMA application_id").fetchone()[0]
                version = con.execute("PRAGMA user_version").fetchone()[0]
                tables = con.execute("SELECT count(*) FROM sqlite_master").fetchone()[0]
                if app_id != APPLICATION_ID:
                    if tables or version:  # someone else's database appeared meanwhile
                        raise _refuse(self.path, "sqlite")
                    con.execute(f"PRAGMA application_id = {APPLICATION_ID}")
                if version > SCHEMA_VERSION:
                    raise CellError(f"cell {self.path} has schema version {version}, made by "
                                    f"a newer armkit; this one reads up to {SCHEMA_VERSION}")
                for k in range(version, SCHEMA_VERSION):
                    MIGRATIONS[k](con)
                    con.execute(f"PRAGMA user_version = {k + 1}")
                    if k + 1 >= 3:
                        import armkit

                        con.execute("INSERT OR REPLACE INTO schema_history (version, "
                                    "applied_at, armkit) VALUES (?, datetime('now'), ?)",
                                    (k + 1, armkit.__version__))
            if con.execute("PRAGMA journal_mode").fetchone()[0].lower() != "wal":
                con.execute("PRAGMA journal_mode = WAL")
            con.execute("PRAGMA synchronous = FULL")  # a commit survives a power cut too
            con.execute("PRAGMA foreign_keys = ON")
        except sqlite3.DatabaseError as e:
            raise CellError(f"cell {self.path} is damaged or unreadable ({e}); it was left "
                            f"untouched: restore it from a backup or an export") from None

    @property
    def version(self) -> int:
        """The file's schema version."""
        return int(self.query("PRAGMA user_version")[0][0])

    def close(self) -> None:
        """Close the connection (a transaction still open is rolled back)."""
        self.con.close()

    # ------------------------------------------------------------------ transactions
    @contextlib.contextmanager
    def write(self) -> Iterator[sqlite3.Connection]:
        """A write transaction (``BEGIN IMMEDIATE``); nested calls join the outer one.
        Any exception rolls the whole transaction back."""
        if self._depth:
            if self._reading:  # a deferred snapshot cannot safely become a write
                raise RuntimeError("Database.write() inside a read() snapshot")
            self._depth += 1
            try:
                yield self.con
            finally:
                self._depth -= 1
            return
        try:
            self.con.execute("BEGIN IMMEDIATE")
        except sqlite3.OperationalError as e:
            raise CellError(f"cell {self.path}: could not start a change ({e}); another "
                            f"process holds it longer than the busy timeout") from None
        self._depth = 1
        self.tx += 1
        try:
            yield self.con
        except BaseException:
            self._depth = 0
            with contextlib.suppress(sqlite3.Error):
                self.con.execute("ROLLBACK")
            raise
        self._depth = 0
        try:
            self.con.execute("COMMIT")
        except sqlite3.Error as e:
            with contextlib.suppress(sqlite3.Error):
                self.con.execute("ROLLBACK")
            raise CellError(f"cell {self.path}: the change could not be saved ({e})") from None

    @contextlib.contextmanager
    def read(self) -> Iterator[sqlite3.Connection]:
        """A consistent snapshot for several reads (joins an open transaction)."""
        if self._depth:
            yield self.con
            return
        self.con.execute("BEGIN")
        self._depth = 1
        self._reading = True
        self.tx += 1
        try:
            yield self.con
        finally:
            self._depth = 0
            self._reading = False
            with contextlib.suppress(sqlite3.Error):
                self.con.execute("COMMIT")

    def query(self, sql: str, params: Any = ()) -> list[Any]:
        """Run one SELECT and return all rows; a damaged page becomes a CellError."""
        try:
            return self.con.execute(sql, params).fetchall()
        except sqlite3.DatabaseError as e:
            raise CellError(f"cell {self.path} is damaged or unreadable ({e})") from None

    def execute(self, sql: str, params: Any = ()) -> sqlite3.Cursor:
        """Run one statement inside the current write transaction."""
        if not self._depth:
            raise RuntimeError("Database.execute outside a write() transaction")
        try:
            return self.con.execute(sql, params)
        except sqlite3.IntegrityError as e:
            raise CellError(f"cell {self.path}: {e}") from None
        except sqlite3.DatabaseError as e:
            raise CellError(f"cell {self.path} is damaged or unreadable ({e})") from None


__all__ = [
    "APPLICATION_ID",
    "BUSY_TIMEOUT",
    "MIGRATIONS",
    "SCHEMA_VERSION",
    "Database",
    "identify",
]

"""Programs (with versions), recordings and runs of a work cell (mixed into
:class:`CellStore`). Samples are float64 blobs (little-endian), SI units."""
from __future__ import annotations

import struct
from collections.abc import Mapping, Sequence
from typing import TYPE_CHECKING, Any

import numpy as np

from armkit.errors import NonFiniteError, ParameterError, ShapeError, UnknownNameError
from armkit.store._common import check_limits, check_name, dumps, loads, now, who
from armkit.store.records import Program, Recording, RecordingInfo, Run, RunInfo

if TYPE_CHECKING:  # pragma: no cover
    from armkit.store._db import Database

_F8 = np.dtype("<f8")


def _samples(t: Any, q: Any, what: str) -> tuple[np.ndarray, np.ndarray]:
    try:
        ta = np.ascontiguousarray(t, dtype=_F8)
        qa = np.ascontiguousarray(q, dtype=_F8)
    except (TypeError, ValueError):
        raise ShapeError(f"{what}: t and q must be numbers") from None
    if ta.ndim != 1:
        raise ShapeError(f"{what}: t must have shape (N,), got {ta.shape}")
    if qa.ndim != 2 or qa.shape[0] != ta.shape[0]:
        raise ShapeError(f"{what}: q must have shape (N, n) with N = {ta.shape[0]} samples, "
                         f"got {qa.shape}")
    if not (np.isfinite(ta).all() and np.isfinite(qa).all()):
        raise NonFiniteError(f"{what}: samples hold NaN or infinity")
    if ta.size > 1 and not (np.diff(ta) > 0).all():
        i = int(np.argmin(np.diff(ta) > 0))
        raise ParameterError(f"{what}: sample times must increase; t[{i + 1}] = "
                             f"{ta[i + 1]!r} after t[{i}] = {ta[i]!r}")
    return ta, qa


def _arrays(t: bytes, q: bytes, n: int, m: int) -> tuple[np.ndarray, np.ndarray]:
    # private copies, read-only: the records holding them are frozen
    ta = np.frombuffer(t, dtype=_F8).copy()
    qa = np.frombuffer(q, dtype=_F8).reshape(n, m).copy()
    ta.setflags(write=False)
    qa.setflags(write=False)
    return ta, qa


def _ends(first: bytes | None, last: bytes | None) -> float:
    if not first or not last or len(first) < 8 or len(last) < 8:
        return 0.0
    return struct.unpack("<d", last)[0] - struct.unpack("<d", first)[0]


class HistoryMixin:
    """Programs, recordings and runs."""

    _db: Database
    filename: str

    if TYPE_CHECKING:  # pragma: no cover
        @property
        def robot_name(self) -> str | None: ...
        def _robot_or_none(self, name: str | None) -> Any: ...
        def _unknown(self, what: str, name: str, table: str) -> str: ...

    # ------------------------------------------------------------------ programs
    def save_program(self, name: str, source: str, *, by: str | None = None,
                     message: str = "") -> int:
        """Store a new version of a program; returns its version number (1, 2, ...). The
        same source as the latest version stores nothing and returns that version.

        >>> import tempfile, os
        >>> from armkit.store import open as open_cell
        >>> cell = open_cell(os.path.join(tempfile.mkdtemp(), "c.db"))
        >>> cell.save_program("DEMO", "MOVE P1\\n"), cell.save_program("DEMO", "MOVE P2\\n")
        (1, 2)
        >>> cell.save_program("DEMO", "MOVE P2\\n"), cell.program("DEMO", 1).source
        (2, 'MOVE P1\\n')
        """
        check_name(name, "program")
        if not isinstance(source, str):
            raise ParameterError(f"program {name}: source must be text, got "
                                 f"{type(source).__name__}")
        with self._db.write():
            rows = self._db.query("SELECT version, source, name FROM programs WHERE name = ? "
                                  "ORDER BY version DESC LIMIT 1", (name,))
            if rows and rows[0][1] == source:
                return int(rows[0][0])
            version = int(rows[0][0]) + 1 if rows else 1
            name = rows[0][2] if rows else name  # the first spelling stays
            self._db.execute("INSERT INTO programs (name, version, source, saved_by, saved_at, "
                             "message) VALUES (?, ?, ?, ?, ?, ?)",
                             (name, version, source, who(by), now(), str(message)))
        return version

    def _program_rows(self, where: str, params: Sequence[Any]) -> list[Program]:
        return [Program(*r) for r in self._db.query(
            "SELECT name, version, source, saved_by, saved_at, message FROM programs " + where,
            params)]

    def program(self, name: str, version: int | None = None) -> Program:
        """A program (its latest version unless ``version`` is given)."""
        if version is None:
            got = self._program_rows("WHERE name = ? ORDER BY version DESC LIMIT 1", (name,))
        else:
            got = self._program_rows("WHERE name = ? AND version = ?", (name, int(version)))
        if not got:
            if version is not None and self._program_rows("WHERE name = ? LIMIT 1", (name,)):
                have = [p.version for p in self.program_versions(name)]
                raise UnknownNameError(f"program {name} has no version {version} (versions "
                                       f"{have})")
            raise UnknownNameError(self._unknown("program", name, "programs"))
        return got[0]

    def programs(self) -> list[Program]:
        """The latest version of every program, by name."""
        return self._program_rows(
            "AS p WHERE version = (SELECT max(version) FROM programs WHERE name = p.name) "
            "ORDER BY name", ())

    def program_versions(self, name: str) -> list[Program]:
        """Every version of a program, oldest first."""
        got = self._program_rows("WHERE name = ? ORDER BY version", (name,))
        if not got:
            raise UnknownNameError(self._unknown("program", name, "programs"))
        return got

    def delete_program(self, name: str) -> None:
        """Delete a program and all its versions."""
        with self._db.write():
            self.program(name)
            self._db.execute("DELETE FROM programs WHERE name = ?", (name,))

    # ------------------------------------------------------------------ recordings
    def save_recording(self, name: str, t: Any, q: Any, *, robot: str | None = None,
                       rate: float | None = None, by: str | None = None,
                       replace: bool = False) -> RecordingInfo:
        """Store a recorded path: sample times ``t`` (N,) in s, increasing, and joints
        ``q`` (N, n) in rad/m, checked against the robot's limits.

        >>> import tempfile, os
        >>> from armkit.store import open as open_cell
        >>> cell = open_cell(os.path.join(tempfile.mkdtemp(), "c.db"))
        >>> info = cell.save_recording("R1", [0.0, 0.1, 0.2], [[0.0], [0.1], [0.2]], rate=10)
        >>> info.n_samples, info.duration
        (3, 0.2)
        >>> cell.recording("R1").q[:, 0].tolist()
        [0.0, 0.1, 0.2]
        """
        check_name(name, "recording")
        ta, qa = _samples(t, q, f"recording {name}")
        rob = self._robot_or_none(robot)
        rname = robot if robot is not None else self.robot_name
        if rob is not None:
            if qa.shape[1] != rob.n:
                raise ShapeError(f"recording {name}: {rob.name} has {rob.n} joints, samples "
                                 f"have {qa.shape[1]}")
            bad = np.nonzero(((qa < rob.qlim[:, 0] - 1e-12) | (qa > rob.qlim[:, 1] + 1e-12))
                             .any(axis=1))[0]
            if bad.size:
                check_limits(rob, qa[bad[0]], f"recording {name}, sample {int(bad[0])}")
        if rate is not None and not float(rate) > 0:
            raise ParameterError(f"recording {name}: rate must be > 0 Hz, got {rate!r}")
        by, at = who(by), now()
        with self._db.write():
            rows = self._db.query("SELECT name FROM recordings WHERE name = ?", (name,))
            if rows and not replace:
                raise ParameterError(f"recording {rows[0][0]} already exists; choose another "
                                     f"name or replace it")
            self._db.execute("INSERT OR REPLACE INTO recordings (name, robot, rate, n_samples, "
                             "n_joints, t, q, recorded_by, recorded_at) VALUES "
                             "(?, ?, ?, ?, ?, ?, ?, ?, ?)",
                             (name, rname, None if rate is None else float(rate), ta.size,
                              qa.shape[1], ta.tobytes(), qa.tobytes(), by, at))
        dur = float(ta[-1] - ta[0]) if ta.size else 0.0
        return RecordingInfo(name, ta.size, qa.shape[1], dur, rname,
                             None if rate is None else float(rate), by, at)

    def recording(self, name: str) -> Recording:
        """A stored recording with its samples."""
        rows = self._db.query("SELECT name, n_samples, n_joints, robot, rate, recorded_by, "
                              "recorded_at, t, q FROM recordings WHERE name = ?", (name,))
        if not rows:
            raise UnknownNameError(self._unknown("recording", name, "recordings"))
        nm, n, m, robot, rate, by, at, tb, qb = rows[0]
        t, q = _arrays(tb, qb, n, m)
        dur = float(t[-1] - t[0]) if n else 0.0
        return Recording(nm, n, m, dur, robot, rate, by, at, t=t, q=q)

    def recordings(self) -> list[RecordingInfo]:
        """Every recording (without samples), by name."""
        return [RecordingInfo(nm, n, m, _ends(a, b), robot, rate, by, at)
                for nm, n, m, robot, rate, by, at, a, b in self._db.query(
                    "SELECT name, n_samples, n_joints, robot, rate, recorded_by, recorded_at, "
                    "substr(t, 1, 8), substr(t, -8, 8) FROM recordings ORDER BY name")]

    def rename_recording(self, old: str, new: str) -> None:
        """Rename a recording."""
        check_name(new, "recording")
        with self._db.write():
            self._need_recording(old)
            if new.lower() != old.lower() and self._db.query(
                    "SELECT 1 FROM recordings WHERE name = ?", (new,)):
                raise ParameterError(f"cannot rename recording {old} to {new}: {new} exists")
            self._db.execute("UPDATE recordings SET name = ? WHERE name = ?", (new, old))

    def _need_recording(self, name: str) -> None:
        """Raise UnknownNameError unless the recording exists."""
        if not self._db.query("SELECT 1 FROM recordings WHERE name = ?", (name,)):
            raise UnknownNameError(self._unknown("recording", name, "recordings"))

    def delete_recording(self, name: str) -> None:
        """Delete a recording."""
        with self._db.write():
            self._need_recording(name)
            self._db.execute("DELETE FROM recordings WHERE name = ?", (name,))

    # ------------------------------------------------------------------ runs
    def save_run(self, *, program: str, ok: bool, result: Mapping[str, Any] | None = None,
                 log: Sequence[Any] = (), t: Any = None, q: Any = None,
                 robot: str | None = None, program_version: int | None = None,
                 source: str | None = None, error: str | None = None,
                 by: str | None = None) -> int:
        """Store the result of a run (what ``armkit run --cell FILE`` saves); returns its id.

        ``result`` is a JSON-able summary (final joints, pose, time, gripper, outputs,
        parts, ...), ``log`` a list of JSON-able events, ``t`` (N,) and ``q`` (N, n) the
        sampled trajectory (SI).

        >>> import tempfile, os
        >>> from armkit.store import open as open_cell
        >>> cell = open_cell(os.path.join(tempfile.mkdtemp(), "c.db"))
        >>> rid = cell.save_run(program="DEMO", ok=True, result={"time": 1.5},
        ...                     t=[0.0, 1.5], q=[[0.0], [1.0]])
        >>> run = cell.run(rid)
        >>> run.ok, run.result["time"], run.q.shape
        (True, 1.5, (2, 1))
        """
        if not isinstance(program, str) or not program:
            raise ParameterError(f"save_run: program must be a name, got {program!r}")
        if t is None and q is None:
            ta, qa = np.zeros(0), np.zeros((0, 0))
        else:
            ta, qa = _samples(t, q, f"run of {program}")
        res, lg = dumps(dict(result or {})), dumps(list(log))
        with self._db.write():
            cur = self._db.execute(
                "INSERT INTO runs (program, program_version, robot, ok, error, result, log, "
                "n_samples, n_joints, t, q, source, saved_by, saved_at) VALUES "
                "(?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)",
                (program, program_version, robot, int(bool(ok)),
                 None if error is None else str(error), res, lg, ta.size,
                 qa.shape[1] if qa.ndim == 2 else 0, ta.tobytes(), qa.tobytes(), source,
                 who(by), now()))
            return int(cur.lastrowid or 0)

    def save_run_result(self, result: Any, *, program: str, source: str | None = None,
                        robot: str | None = None, by: str | None = None) -> int:
        """Store a VAL/AML run result (an ``armkit.val.RunResult``, read by its attributes:
        ok, error, q, pose, time, gripper, outputs, parts, typed, instructions, log,
        trajectory); returns the run id. When the cell holds program ``program`` with this
        exact ``source``, the run records that version.

        >>> import tempfile, os
        >>> from types import SimpleNamespace as NS
        >>> import numpy as np
        >>> from armkit.store import open as open_cell
        >>> cell = open_cell(os.path.join(tempfile.mkdtemp(), "c.db"))
        >>> v = cell.save_program("P", "MOVE A\\n")
        >>> res = NS(ok=True, error=None, q=np.zeros(2), pose=np.eye(4), time=1.0,
        ...          log=[NS(time=1.0, line=1, instruction="MOVE A", message="done")],
        ...          trajectory=NS(t=np.array([0.0, 1.0]), q=np.zeros((2, 2))))
        >>> run = cell.run(cell.save_run_result(res, program="P", source="MOVE A\\n"))
        >>> run.program_version, run.result["time"], run.log[0]["instruction"]
        (1, 1.0, 'MOVE A')
        """
        def plain(x: Any) -> Any:
            if x is None or isinstance(x, (bool, int, float, str)):
                return x
            if isinstance(x, np.ndarray):
                return x.tolist()
            if isinstance(x, (np.floating, np.integer, np.bool_)):
                return x.item()
            if isinstance(x, dict):
                return {str(k): plain(v) for k, v in x.items()}
            if isinstance(x, (list, tuple, set, frozenset)):
                return [plain(v) for v in x]
            if hasattr(x, "__dataclass_fields__"):
                return {k: plain(getattr(x, k)) for k in x.__dataclass_fields__}
            if hasattr(x, "value") and hasattr(x, "name"):  # an enum
                return plain(x.value)
            return str(x)

        summary = {k: plain(getattr(result, k)) for k in (
            "q", "pose", "time", "gripper", "outputs", "parts", "typed", "instructions",
            "config", "status") if hasattr(result, k)}
        log = [{"time": plain(getattr(e, "time", 0.0)), "line": plain(getattr(e, "line", 0)),
                "instruction": plain(getattr(e, "instruction", "")),
                "message": plain(getattr(e, "message", ""))} for e in getattr(result, "log", [])]
        tr = getattr(result, "trajectory", None)
        t = None if tr is None else np.asarray(tr.t, dtype=np.float64)
        q = None if tr is None else np.asarray(tr.q, dtype=np.float64)
        version = None
        if source is not None:
            for p in self._program_rows("WHERE name = ? AND source = ? ORDER BY version DESC "
                                        "LIMIT 1", (program, source)):
                version = p.version
        err = getattr(result, "error", None)
        return self.save_run(program=program, ok=bool(getattr(result, "ok", False)),
                             result=summary, log=log, t=t, q=q, robot=robot,
                             program_version=version, source=source,
                             error=None if err is None else str(err), by=by)

    def run(self, run_id: int) -> Run:
        """A saved run with its log and trajectory."""
        rows = self._db.query(
            "SELECT id, program, ok, program_version, robot, error, saved_by, saved_at, "
            "result, log, n_samples, n_joints, t, q, source FROM runs WHERE id = ?",
            (int(run_id),))
        if not rows:
            last = self._db.query("SELECT max(id) FROM runs")[0][0]
            raise UnknownNameError(f"no run {run_id} in {self.filename} (runs 1 to {last or 0})")
        (id_, prog, ok, ver, robot, err, by, at, res, lg, n, m, tb, qb, src) = rows[0]
        t, q = _arrays(tb, qb, n, m)
        return Run(id_, prog, bool(ok), ver, robot, err, by, at, result=loads(res),
                   log=tuple(loads(lg)), t=t, q=q, source=src)

    def runs(self, program: str | None = None) -> list[RunInfo]:
        """Every saved run (of ``program`` when given), oldest first."""
        sql = ("SELECT id, program, ok, program_version, robot, error, saved_by, saved_at "
               "FROM runs")
        rows = self._db.query(sql + (" WHERE program = ? COLLATE NOCASE" if program else "")
                              + " ORDER BY id", (program,) if program else ())
        return [RunInfo(r[0], r[1], bool(r[2]), *r[3:]) for r in rows]

    def delete_run(self, run_id: int) -> None:
        """Delete a saved run."""
        with self._db.write():
            self.run(run_id)
            self._db.execute("DELETE FROM runs WHERE id = ?", (int(run_id),))


__all__ = ["HistoryMixin"]

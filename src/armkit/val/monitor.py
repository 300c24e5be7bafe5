"""The VAL monitor: the interactive prompt (``armkit val``).

Commands (case-insensitive; see ``docs/val.md``):

=========================  =============================================================
``EXECUTE [prog][, n]``    run a loaded program n times (default: the main one, once)
``PROCEED``                continue a program stopped at PAUSE
``DO instruction``         run one instruction now (``DO MOVE #SAFE``)
``HERE name``              record the current location (``#name``: joint values)
``WHERE``                  print the tool pose (mm, degrees) and the joints
``POINT name [= loc]``     define a location (alone: the current one, as HERE)
``TEACH path``             append the current location to path ``path``
``LISTL [name]``           list locations      ``LISTP [prog]``  list programs
``SPEED n``                monitor speed, percent
``STORE file``             save the programs and locations (VAL text)
``LOAD file``              load programs (and the locations STORE saved)
``HELP``, ``QUIT``
=========================  =============================================================

With a work cell (``armkit val --cell FILE.db``, ``Monitor(cell=...)``): HERE, POINT and
TEACH also write to the cell (a location with the joints, configuration, who and when;
TEACH stores point ``path.k`` and the path); ``STORE [prog]`` saves the programs (a new
version when the text changed) and the changed locations into it; ``LOAD [prog][, v]``
loads its locations, paths and programs (version v); LISTL / LISTP list the cell's
locations and programs. ``STORE file.val`` / ``LOAD file.val`` still use files.

>>> m = Monitor()
>>> print(m.command("DO DMOVE (J1, 30)"))
done at 0.64 s
>>> m.command("HERE #A")
'#A recorded'
>>> print(m.command("LISTL #A"))
#A  #  J1 30.00  J2 90.00  J3 -90.00  J4 0.00  J5 0.00  J6 0.00
"""
from __future__ import annotations

import math
import os
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

from armkit.errors import ArmkitError, ValError
from armkit.program import locations as L
from armkit.program.machine import Status
from armkit.program.result import RunResult
from armkit.program.session import is_store_path
from armkit.val.monitor_cell import CellCommands
from armkit.val.session import Session, _has_directive

__all__ = ["Monitor", "store_text"]

#: where the monitor keeps its readline history, unless the environment variable
#: ``ARMKIT_VAL_HISTORY`` names another file (an empty value: keep no history file)
HISTORY_FILE = "~/.armkit_val_history"


def history_path() -> str | None:
    """The monitor's history file: ``$ARMKIT_VAL_HISTORY`` if set (empty: none), else
    :data:`HISTORY_FILE` in the home directory.

    >>> import os; os.environ["ARMKIT_VAL_HISTORY"] = ""; history_path() is None
    True
    >>> del os.environ["ARMKIT_VAL_HISTORY"]
    """
    env = os.environ.get("ARMKIT_VAL_HISTORY")
    if env is not None:
        return os.path.expanduser(env) if env else None
    return os.path.expanduser(HISTORY_FILE)


def _plain(rst: str) -> str:
    """reST help as terminal text: table borders dropped, ``literal`` marks removed, the
    table's second column kept aligned."""
    out = []
    for ln in rst.splitlines():
        if ln.strip() and set(ln.strip()) <= {"=", " "}:
            continue
        if ln.startswith("``") and "  " in ln:            # a table row: command, meaning
            cmd, _, what = ln.partition("  ")
            out.append(f"{cmd.replace('``', ''):<22} {what.strip().replace('``', '')}")
        else:
            out.append(ln.replace("``", ""))
    return "\n".join(out)


def _fmt(v: float) -> str:
    return f"{v:.6f}".rstrip("0").rstrip(".") if math.isfinite(v) else str(v)


def store_text(session: Session) -> str:
    """VAL text that LOAD reads back: every program, then a program LOCATIONS that
    redefines every location (mm, degrees).

    >>> s = Session()
    >>> s.locations["P"] = L.trans(500, 0, 300)
    >>> print(store_text(s).splitlines()[-2])
      SET P = TRANS(500, 0, 300, 0, 0, 0)
    """
    parts = [session.sources[n].rstrip("\n") for n in session.sources if n != "LOCATIONS"]
    body = []
    jt = session.robot.joint_types
    for name, v in sorted(session.locations.items()):
        if isinstance(v, L.PrecisionPoint):
            vals = ", ".join(_fmt(x) for x in L.joints_user(v.q, jt))
            body.append(f"  POINT {name} = #PPOINT({vals})")
        elif isinstance(v, L.Path):
            pts = []
            for p in v.points:
                if isinstance(p, L.PrecisionPoint):
                    continue
                pts.append("TRANS(" + ", ".join(_fmt(x) for x in L.decompose(np.asarray(p))) + ")")
            if pts:
                body.append(f"  SET {name} = PATH({', '.join(pts)})")
        else:
            body.append(f"  SET {name} = TRANS(" + ", ".join(
                _fmt(x + 0.0) for x in np.round(L.decompose(v), 9)) + ")")
    out = [p if _has_directive(p) else
           f".PROGRAM {n}\n{p}\n.END" for n, p in zip(
               [n for n in session.sources if n != "LOCATIONS"], parts)]
    out.append(".PROGRAM LOCATIONS\n" + "\n".join(body) + "\n.END")
    return "\n".join(out) + "\n"


def _is_file_arg(arg: str) -> bool:
    """STORE / LOAD with a cell: a file name (``x.val``, a path) rather than a program."""
    return any(c in arg for c in ("/", os.sep, ".", "~"))


class Monitor(CellCommands):
    """The monitor's commands over a :class:`Session`. :meth:`command` returns the text
    to print (and raises nothing for user mistakes: they come back as text).

    Parameters
    ----------
    session : Session, optional
        Default: a new session with ``robot``, ``cell`` and ``speed``.
    cell : path, mapping, Cell or work-cell store, optional
        A work-cell store (an armkit SQLite cell file, or an open
        ``armkit.store.CellStore``) makes HERE, POINT, TEACH, STORE, LOAD, LISTL and LISTP
        work against it; any other cell (a YAML description) only gives the session's
        locations and setup.
    by : str, optional
        Who is teaching (default ``$ARMKIT_USER``, else the login name).

    >>> import os, tempfile
    >>> import armkit.store as store
    >>> path = os.path.join(tempfile.mkdtemp(), "cell.db")
    >>> store.open(path).close()
    >>> with Monitor(cell=path, robot="planar2", by="ann") as m:
    ...     _ = m.command("DO DMOVE (J1, 30)")
    ...     print(m.command("HERE #A"))
    #A recorded in the cell
    >>> with store.open(path) as cell:
    ...     loc = cell.location("#A")
    >>> loc.taught_by, round(float(loc.joints[0]) * 180 / math.pi, 6)
    ('ann', 30.0)
    """

    def __init__(self, session: Session | None = None, *, cell: Any = None,
                 robot: Any = None, speed: float = 100.0, by: str | None = None) -> None:
        self.cell: Any = None
        self._own_cell = False
        if callable(getattr(cell, "save_location", None)):
            self.cell = cell
        elif is_store_path(cell):
            from armkit import store

            self.cell, self._own_cell = store.open(cell, create=False), True
        try:
            self.session = session or Session(
                robot, self.cell if self.cell is not None else cell, speed=speed)
        except BaseException:
            self.close()
            raise
        self.by = by
        self.done = False
        self._cell_robot_name: str | None = None

    def close(self) -> None:
        """Close the work cell the monitor opened (if any)."""
        if self._own_cell and self.cell is not None:
            self.cell.close()
            self.cell, self._own_cell = None, False

    def __enter__(self) -> Monitor:  # noqa: PYI034  (Python 3.10: no typing.Self)
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def command(self, line: str) -> str:
        text = line.split(";", 1)[0].strip()
        if not text:
            return ""
        word, _, rest = text.partition(" ")
        word, rest = word.upper(), rest.strip()
        handler: Callable[[str], str] | None = {
            "EXECUTE": self.c_execute, "EX": self.c_execute, "PROCEED": self.c_proceed,
            "PRO": self.c_proceed, "DO": self.c_do, "HERE": self.c_here,
            "WHERE": self.c_where, "W": self.c_where, "POINT": self.c_point,
            "TEACH": self.c_teach, "LISTL": self.c_listl, "LISTP": self.c_listp,
            "SPEED": self.c_speed, "STORE": self.c_store, "LOAD": self.c_load,
            "HELP": self.c_help, "QUIT": self.c_quit, "EXIT": self.c_quit,
        }.get(word)
        if handler is None:
            return (f"unknown monitor command {word}: type HELP for the commands "
                    f"(DO {text} runs an instruction)")
        try:
            return handler(rest)
        except ValError as e:
            return f"error: {e}"
        except ArmkitError as e:
            return f"error: {e}"
        except OSError as e:               # STORE / LOAD: a file that cannot be written/read
            return f"error: {e.strerror or e}: {e.filename or rest}"

    # ------------------------------------------------------------------------ commands
    def _report(self, r: RunResult) -> str:
        lines = [f"{t:8.2f} s  line {ln}: {msg}" for t, ln, msg in r.typed[self._typed_seen:]]
        self._typed_seen = len(r.typed)
        if r.status == Status.FAULT:
            lines.append(f"fault: {r.error}")
        elif r.status == Status.PAUSED:
            lines.append(f"paused at {r.time:.2f} s (PROCEED continues)")
        else:
            lines.append(f"done at {r.time:.2f} s")
        return "\n".join(lines)

    _typed_seen = 0

    def c_execute(self, rest: str) -> str:
        name, _, cyc = rest.partition(",")
        cycles = 1
        if cyc.strip():
            try:
                cycles = int(float(cyc))
            except ValueError:
                return f"error: EXECUTE prog, cycles: cycles must be a number, got {cyc!r}"
        self._typed_seen = 0
        return self._report(self.session.execute(name.strip() or None, cycles))

    def c_proceed(self, rest: str) -> str:
        return self._report(self.session.proceed())

    def c_do(self, rest: str) -> str:
        if not rest:
            return "error: DO needs an instruction"
        self._typed_seen = 0
        return self._report(self.session.do(rest))

    def c_here(self, rest: str) -> str:
        if not rest:
            return "error: HERE needs a location name"
        r = self.session.do(f"HERE {rest}")
        if not r.ok:
            return f"error: {r.error}"
        name = rest.strip().upper()
        if self.cell is None:
            return f"{name} recorded"
        ctl = self.session.ctl
        self._save(name, self.session.locations[name], joints=ctl.q, config=ctl.config)
        return f"{name} recorded in the cell"

    def c_where(self, rest: str) -> str:
        s = self.session
        js = L.joints_user(s.ctl.q, s.robot.joint_types)
        g = s.ctl.gripper
        return (L.describe(s.ctl.pose, s.robot.joint_types) + "\n" +
                "  ".join(f"J{i + 1} {x:.2f}" for i, x in enumerate(js)) +
                f"\nhand {'open' if g.open else 'closed'} {g.gap_m * 1e3:.1f} mm"
                + (f", holding {g.holding}" if g.holding else ""))

    def c_point(self, rest: str) -> str:
        if not rest:
            return "error: POINT needs a location name"
        r = self.session.do(f"POINT {rest}")
        if not r.ok:
            return f"error: {r.error}"
        name = rest.split("=")[0].strip().upper()
        value = self.session.locations[name]
        if self.cell is not None and not isinstance(value, L.Path):
            ctl, here = self.session.ctl, "=" not in rest      # alone: the current location
            self._save(name, value, joints=ctl.q if here else None,
                       config=ctl.config if here else None)
        return f"{name} = {L.describe(value, self.session.robot.joint_types)}"

    def c_teach(self, rest: str) -> str:
        name = rest.strip().upper()
        if not name or name.startswith("#"):
            return "error: TEACH needs a path name (without #)"
        s = self.session
        old = s.locations.get(name)
        pts = old.points if isinstance(old, L.Path) else ()
        pose = np.array(s.ctl.pose)
        if self.cell is not None:
            return self._teach_cell(name, pts, pose)
        s.locations[name] = L.Path((*pts, pose))
        return f"{name}: point {len(pts) + 1} taught"

    def c_listl(self, rest: str) -> str:
        if self.cell is not None:
            return self._listl_cell(rest.strip().upper())
        s = self.session
        names = [rest.strip().upper()] if rest.strip() else sorted(s.locations)
        out = []
        for n in names:
            if n not in s.locations:
                return f"error: no location {n}"
            out.append(f"{n}  {L.describe(s.locations[n], s.robot.joint_types)}")
        return "\n".join(out) if out else "no locations"

    def c_listp(self, rest: str) -> str:
        if self.cell is not None:
            return self._listp_cell(rest.strip().upper())
        s = self.session
        if rest.strip():
            name = rest.strip().upper()
            if name not in s.sources:
                return f"error: no program {name}; loaded: {', '.join(s.sources) or 'none'}"
            return s.sources[name].rstrip("\n")
        return "\n".join(s.sources) if s.sources else "no programs loaded"

    def c_speed(self, rest: str) -> str:
        try:
            v = float(rest)
        except ValueError:
            return f"error: SPEED needs a percentage, got {rest!r}"
        self.session.set_speed(v)
        return f"monitor speed {v:g}%"

    def c_store(self, rest: str) -> str:
        if self.cell is not None and not _is_file_arg(rest):
            return self._store_cell(rest.strip().upper())
        if not rest:
            return "error: STORE needs a file name"
        path = Path(rest).expanduser()
        if not path.suffix:
            path = path.with_suffix(".val")
        path.write_text(store_text(self.session), encoding="utf-8")
        return f"stored {len(self.session.sources)} programs and " \
               f"{len(self.session.locations)} locations in {path}"

    def c_load(self, rest: str) -> str:
        if self.cell is not None and not _is_file_arg(rest):
            return self._load_cell(rest)
        if not rest:
            return "error: LOAD needs a file name"
        path = Path(rest).expanduser()
        if not path.exists() and not path.suffix:
            path = path.with_suffix(".val")
        names = self.session.load(path)
        if "LOCATIONS" in names:
            r = self.session.execute("LOCATIONS")
            if not r.ok:
                return f"error: restoring locations: {r.error}"
            names.remove("LOCATIONS")
            self.session.sources.pop("LOCATIONS", None)
            self.session.load_unit(type(self.session.unit)(
                self.session.unit.routines, names[0] if names else "LOCATIONS"))
        return f"loaded {', '.join(names) or 'locations'}"

    def c_help(self, rest: str) -> str:
        """The commands as plain text (the module docstring's table without its reST).

        >>> print(Monitor().c_help("").splitlines()[0])
        EXECUTE [prog][, n]    run a loaded program n times (default: the main one, once)
        """
        doc = __doc__ or ""
        a = doc.index("=====")
        return _plain(doc[a:doc.index(">>>")].strip())

    def c_quit(self, rest: str) -> str:
        self.done = True
        return ""

    # ---------------------------------------------------------------------------- loop
    def loop(self, read: Callable[[str], str] | None = None,
             write: Callable[[str], Any] = print, *, history: bool = True) -> None:
        """Read commands until QUIT or end of input (readline history when available)."""
        read = read or input
        hist = history_path()
        rl: Any = None
        if history and hist is not None:
            try:
                import readline

                rl = readline
                if os.path.exists(hist):
                    rl.read_history_file(hist)
            except (ImportError, OSError):
                rl = None
        try:
            while not self.done:
                try:
                    line = read(".")
                except EOFError:
                    break
                except KeyboardInterrupt:
                    write("(interrupted; QUIT leaves)")
                    continue
                try:
                    out = self.command(line)
                except KeyboardInterrupt:
                    out = "interrupted"
                if out:
                    write(out)
        finally:
            if rl is not None:
                try:
                    rl.set_history_length(1000)
                    rl.write_history_file(hist)
                except OSError:
                    pass

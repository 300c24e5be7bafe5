"""The VAL monitor's commands against a work-cell store (``armkit val --cell FILE.db``).

:class:`CellCommands` is mixed into :class:`armkit.val.monitor.Monitor`: HERE, POINT and
TEACH write through to the cell, STORE / LOAD keep programs (with versions) and locations
there, LISTL / LISTP list it. Every change is one transaction of the store.
"""
from __future__ import annotations

from typing import Any

import numpy as np

from armkit.errors import UnknownNameError
from armkit.program import locations as L
from armkit.val.session import Session, _has_directive

__all__ = ["CellCommands"]


class CellCommands:
    """The work-cell half of the monitor (needs ``session``, ``cell`` and ``by``)."""

    session: Session
    cell: Any
    by: str | None
    _cell_robot_name: str | None = None

    def _teach_cell(self, name: str, pts: tuple[Any, ...], pose: np.ndarray) -> str:
        """TEACH into the cell: the point as location ``name.k``, then the path."""
        from armkit.store import PathPoint

        s, cell = self.session, self.cell
        with cell.transaction():
            try:
                stored = list(cell.path(name).points)
            except UnknownNameError:
                stored = []
            k = len(stored) + 1
            while cell.has_location(f"{name}.{k}"):
                k += 1
            point = f"{name}.{k}"
            self._save(point, pose, joints=s.ctl.q, config=s.ctl.config)
            cell.save_path(name, [*stored, PathPoint(point)], replace=True, by=self.by)
        s.locations[point] = pose.copy()
        s.locations[name] = L.Path((*pts, pose))
        return f"{name}: point {len(stored) + 1} taught ({point} in the cell)"

    def _robot_for_cell(self) -> str:
        """The session robot's name, known to the cell (stored in it if the cell cannot
        find it; made the cell's robot when it has none)."""
        if self._cell_robot_name is None:
            rob, cell = self.session.robot, self.cell
            try:
                cell.robot(rob.name)
            except UnknownNameError:
                cell.save_robot(rob, by=self.by)
            if cell.robot_name is None:
                cell.set_robot(rob.name)
            self._cell_robot_name = rob.name
        return self._cell_robot_name

    def _save(self, name: str, value: Any, *, joints: Any = None, config: Any = None) -> None:
        """Store a session location in the cell (overwriting one of the same name)."""
        kw: dict[str, Any] = {"robot": self._robot_for_cell(), "by": self.by, "replace": True}
        if isinstance(value, L.PrecisionPoint):
            self.cell.save_location(name, joints=value.q, **kw)
        else:
            self.cell.save_location(name, pose=np.asarray(value), joints=joints,
                                    config=config, **kw)

    def _value_text(self, loc: Any) -> str:
        jt = self.session.robot.joint_types
        if loc.kind == "precision":
            q = np.asarray(loc.joints)
            return L.describe(L.PrecisionPoint(q), jt if len(jt) == q.size else "R" * q.size)
        text = L.describe(np.asarray(loc.pose), jt)
        if loc.joints is not None:
            q = np.asarray(loc.joints)
            js = L.joints_user(q, jt if len(jt) == q.size else "R" * q.size)
            text += "  at " + "  ".join(f"J{i + 1} {x:.2f}" for i, x in enumerate(js))
        return text

    def _listl_cell(self, name: str) -> str:
        cell, s = self.cell, self.session
        locs = [cell.location(name)] if name and cell.has_location(name) else (
            [] if name else cell.locations())
        paths = {p.name.upper(): p for p in cell.paths()}
        if name and not locs and name not in paths:
            if name in s.locations:
                return (f"{name}  {L.describe(s.locations[name], s.robot.joint_types)}  "
                        f"(this session only; STORE keeps it in the cell)")
            return f"error: no location {name} in the cell or the session"
        out = []
        for loc in locs:
            cfg = f"  {' '.join(sorted(loc.config))}" if loc.config else ""
            out.append(f"{loc.name}  {self._value_text(loc)}{cfg}  "
                       f"(taught by {loc.taught_by} at {loc.taught_at})")
        for key, p in paths.items():
            if not name or key == name:
                out.append(f"{p.name}  PATH of {len(p.points)} points: "
                           + ", ".join(pp.location for pp in p.points))
        if not name:
            known = {loc.name.upper() for loc in locs} | set(paths)
            extra = sorted(k for k in s.locations if k not in known)
            if extra:
                out.append(f"this session only (STORE keeps them): {', '.join(extra)}")
        return "\n".join(out) if out else f"no locations in {cell.filename}"

    def _listp_cell(self, name: str) -> str:
        cell, s = self.cell, self.session
        if name:
            try:
                p = cell.program(name)
            except UnknownNameError:
                if name in s.sources:
                    return s.sources[name].rstrip("\n") + "\n(not stored in the cell)"
                raise
            versions = len(cell.program_versions(name))
            return (f"{p.name} v{p.version} of {versions}, saved by {p.saved_by} at "
                    f"{p.saved_at}\n" + p.source.rstrip("\n"))
        progs = cell.programs()
        out = [f"{p.name}  v{p.version}  saved by {p.saved_by} at {p.saved_at}"
               + ("  (loaded)" if p.name.upper() in s.sources else "") for p in progs]
        stored = {p.name.upper() for p in progs}
        out += [f"{n}  (loaded, not stored)" for n in s.sources
                if n not in stored and n != "LOCATIONS"]
        return "\n".join(out) if out else f"no programs in {cell.filename} or loaded"

    def _store_cell(self, name: str) -> str:
        s, cell = self.session, self.cell
        progs = [n for n in s.sources if n != "LOCATIONS"]
        if name:
            if name not in s.sources:
                return (f"error: no program {name} loaded (loaded: {', '.join(progs) or 'none'}"
                        f"); STORE file.val writes a file")
            progs = [name]
        done = []
        with cell.transaction():
            for n in progs:
                try:
                    old = cell.program(n).version
                except UnknownNameError:
                    old = 0
                v = cell.save_program(n, s.program_source(n), by=self.by)
                done.append(f"{n} v{v}" + (" (unchanged)" if v == old else ""))
            changed = self._store_locations()
        return (f"stored {', '.join(done) or 'no programs'} and {changed} changed "
                f"location(s) in {cell.filename}")

    def _store_locations(self) -> int:
        """Save the session's locations and paths that the cell lacks or holds otherwise."""
        s, cell = self.session, self.cell
        stored = {loc.name.upper(): loc for loc in cell.locations()}

        def same(loc: Any, v: Any) -> bool:
            if loc is None:
                return False
            if isinstance(v, L.PrecisionPoint):
                return loc.kind == "precision" and loc.joints.shape == v.q.shape and \
                    bool(np.allclose(loc.joints, v.q, rtol=0, atol=1e-9))
            return loc.kind == "trans" and bool(np.allclose(loc.pose, v, rtol=0, atol=1e-9))

        changed = 0
        for name, v in sorted(s.locations.items()):
            if isinstance(v, L.Path) or isinstance(v, L.PrecisionPoint) != name.startswith("#"):
                continue
            if not same(stored.get(name), v):
                self._save(name, v)
                changed += 1
        paths = {p.name.upper(): p for p in cell.paths()}
        stored = {loc.name.upper(): loc for loc in cell.locations()}
        for name, v in sorted(s.locations.items()):
            if not isinstance(v, L.Path) or name.startswith("#"):
                continue
            p = paths.get(name)
            if p is not None and len(p.points) == len(v.points) and all(
                    same(stored.get(pp.location.upper()), x) for pp, x in zip(p.points, v.points)):
                continue
            names = []
            for k, x in enumerate(v.points, start=1):
                pn = f"#{name}.{k}" if isinstance(x, L.PrecisionPoint) else f"{name}.{k}"
                self._save(pn, x)
                names.append(pn)
            cell.save_path(name, names, replace=True, by=self.by)
            changed += 1
        return changed

    def _load_cell(self, rest: str) -> str:
        s, cell = self.session, self.cell
        name, _, ver = rest.partition(",")
        name = name.strip().upper()
        version = None
        if ver.strip():
            try:
                version = int(ver)
            except ValueError:
                return f"error: LOAD prog, version: version must be a whole number, got {ver!r}"
        locs = cell.locations()
        for loc in locs:
            s.locations[loc.name.upper()] = (np.array(loc.pose) if loc.kind == "trans" else
                                            L.PrecisionPoint(np.array(loc.joints)))
        s.add_paths(cell.paths())
        progs = [cell.program(name, version)] if name else cell.programs()
        if not progs:
            return f"loaded {len(locs)} locations (no programs in {cell.filename})"
        text = "".join(p.source.rstrip("\n") + "\n" if _has_directive(p.source) else
                       f".PROGRAM {p.name}\n{p.source.rstrip()}\n.END\n" for p in progs)
        s.load(text)
        return (f"loaded {', '.join(f'{p.name} v{p.version}' for p in progs)} and "
                f"{len(locs)} locations from {cell.filename}")

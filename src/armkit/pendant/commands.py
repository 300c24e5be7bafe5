"""The pendant's command language: what ``armkit teach`` reads on standard input (and what
its keys send). One command a line, case-insensitive, ``;`` starts a comment; lengths in
mm and angles in degrees, as on a pendant. The full table is in ``docs/teach.md``.

>>> import os, tempfile
>>> import armkit.store as store
>>> from armkit.pendant.engine import Pendant
>>> p = Pendant("puma560", store.open(os.path.join(tempfile.mkdtemp(), "c.db")))
>>> execute(p, "step 10 deg")
'step 5 mm / 10 deg'
>>> execute(p, "jog 1 + 2")
'jog joint 1 +: ok (2.34 s)'
>>> execute(p, "here #A")
'#A taught (precision point)'
"""
from __future__ import annotations

import math
import shlex
from collections.abc import Callable
from typing import Any


from armkit.errors import ArmkitInputError, ParameterError
from armkit.pendant.engine import Pendant
from armkit.pendant.result import PendantResult
from armkit.units import joints_from_display

HELP = """\
mode joint|world|tool        jog one joint / along world axes / along tool axes
step N mm|deg [N mm|deg]     jog increments
speed P                      jog speed, percent of rated joint speed (slow: 10)
jog AXIS +|- [COUNT]         AXIS: joint 1..n (joint mode) or x y z rx ry rz
goto NAME                    move to a stored location
joints V1 .. Vn              move to joint values (deg, mm for prismatic)
here NAME [replace]          store the current location (#NAME: precision point)
touchup NAME                 move an existing point to the current location
insert N NAME                store here as NAME, insert before point N of the path
rename OLD NEW | delete NAME edit locations (delete also takes it off the path)
timing POINT [speed P] [dwell S]   timing of a path point (number or name)
path NAME                    teach into / play another path
record NAME [RATE]           start recording the joints (RATE Hz, default 50)
stop                         stop recording and save it
wait S                       stand still S seconds (kept in a recording)
retime REC FACTOR [NEW]      recording times x FACTOR (2 = twice as slow)
play [PATH] [P]              play a path's points at P percent (default 100)
playrec REC [P]              replay a recording at P percent of its pace
program NAME [path P | recording R] [tol DEG]   make a VAL program (saved in the cell)
show | points | help | quit"""


def _num(tok: str, what: str) -> float:
    try:
        x = float(tok.rstrip("%"))
    except ValueError:
        raise ParameterError(f"{what}: expected a number, got {tok!r}") from None
    if not math.isfinite(x):
        raise ParameterError(f"{what}: expected a finite number, got {tok!r}")
    return x


def _moved(r: PendantResult) -> str:
    if r.ok:
        return f"{r.message}: ok ({r.time:.2f} s)"
    return f"FAULT {r.status.name}: {r.message} (the arm did not move)"


def _need(args: list[str], k: int, usage: str) -> None:
    if len(args) < k:
        raise ParameterError(f"usage: {usage}")


def _step(p: Pendant, a: list[str]) -> str:
    _need(a, 2, "step N mm|deg [N mm|deg]")
    if len(a) % 2:
        raise ParameterError("usage: step N mm|deg [N mm|deg] (each size needs its unit)")
    for v, u in zip(a[::2], a[1::2]):
        x, unit = _num(v, "step"), u.lower()
        scale = {"mm": 1e-3, "m": 1.0, "deg": math.pi / 180, "rad": 1.0}.get(unit)
        if scale is None:
            raise ParameterError(f"step unit: expected mm, m, deg or rad, got {u!r}")
        if unit in ("mm", "m"):
            p.set_step(linear=x * scale)
        else:
            p.set_step(angular=x * scale)
    return f"step {p.linear_step * 1e3:g} mm / {math.degrees(p.angular_step):g} deg"


def _jog(p: Pendant, a: list[str]) -> str:
    _need(a, 2, "jog AXIS +|- [COUNT]")
    sign = {"+": 1.0, "-": -1.0}.get(a[1])
    if sign is None:
        raise ParameterError(f"jog: direction must be + or -, got {a[1]!r}")
    count = _num(a[2], "jog count") if len(a) > 2 else 1.0
    return _moved(p.jog(a[0], sign, steps=count))


def _joints(p: Pendant, a: list[str]) -> str:
    from armkit.store import Location

    if len(a) != p.robot.n:
        raise ParameterError(f"joints: {p.robot.name} has {p.robot.n} joints, got {len(a)} "
                             f"values")
    q = joints_from_display([_num(v, f"joint {i}") for i, v in enumerate(a, 1)],
                            p.robot.joint_types)
    return _moved(p.move_to(Location("joints", "precision", None, None, q)))


def _here(p: Pendant, a: list[str]) -> str:
    _need(a, 1, "here NAME [replace]")
    if len(a) > 2 or (len(a) == 2 and a[1].lower() != "replace"):
        raise ParameterError(f"usage: here NAME [replace], got {' '.join(a)!r}")
    loc = p.here(a[0], replace=len(a) == 2)
    return f"{loc.name} taught ({'precision point' if loc.kind == 'precision' else 'transformation'})"


def _pairs(a: list[str], k: int, usage: str) -> list[tuple[str, str]]:
    """The ``KEY VALUE`` pairs after a command's first word (at least ``k`` words)."""
    _need(a, k, usage)
    rest = a[1:]
    if len(rest) % 2:
        raise ParameterError(f"usage: {usage}")
    return list(zip(rest[::2], rest[1::2]))


def _timing(p: Pendant, a: list[str]) -> str:
    kw: dict[str, float] = {}
    for k, v in _pairs(a, 3, "timing POINT [speed P] [dwell S]"):
        if k.lower() not in ("speed", "dwell"):
            raise ParameterError(f"timing: expected 'speed P' or 'dwell S', got {k!r}")
        kw[k.lower()] = _num(v, k)
    p.set_timing(a[0], **kw)
    return "timing set"


def _record(p: Pendant, a: list[str]) -> str:
    _need(a, 1, "record NAME [RATE]")
    if a[0].lower() == "stop":
        return _stop(p, [])
    rate = _num(a[1], "record rate") if len(a) > 1 else 50.0
    p.record_start(a[0], rate=rate)
    return f"recording {a[0]} at {rate:g} Hz"


def _stop(p: Pendant, a: list[str]) -> str:
    info = p.record_stop()
    return f"saved recording {info.name}: {info.n_samples} samples, {info.duration:.2f} s"


def _play(p: Pendant, a: list[str]) -> str:
    path, speed = None, 100.0
    for tok in a:
        if tok.rstrip("%").replace(".", "", 1).isdigit():
            speed = _num(tok, "play speed")
        elif tok.lower() not in ("at", "speed"):
            path = tok
    return _moved(p.play(path, speed=speed))


def _playrec(p: Pendant, a: list[str]) -> str:
    _need(a, 1, "playrec REC [P]")
    speed = _num(a[-1], "play speed") if len(a) > 1 else 100.0
    return _moved(p.play_recording(a[0], speed=speed))


def _program(p: Pendant, a: list[str]) -> str:
    kw: dict[str, Any] = {}
    for k, v in _pairs(a, 1, "program NAME [path P | recording R] [tol DEG]"):
        key = k.lower()
        if key == "path":
            kw["path"] = v
        elif key == "recording":
            kw["recording"] = v
        elif key == "tol":
            kw["tol"] = math.radians(_num(v, "tol"))
        else:
            raise ParameterError(f"program: expected path, recording or tol, got {k!r}")
    text = p.to_program(a[0], **kw)
    version = p.cell.program(a[0]).version
    return f"program {a[0]} v{version}: {len(text.splitlines())} lines\n{text.rstrip()}"


def _retime(p: Pendant, a: list[str]) -> str:
    _need(a, 2, "retime REC FACTOR [NEW]")
    info = p.retime(a[0], _num(a[1], "retime factor"), new_name=a[2] if len(a) > 2 else None)
    return f"recording {info.name}: {info.duration:.2f} s"


def _simple(fn: Callable[[Pendant, list[str]], Any], k: int, usage: str
            ) -> Callable[[Pendant, list[str]], str]:
    def run(p: Pendant, a: list[str]) -> str:
        if len(a) != k:
            raise ParameterError(f"usage: {usage}")
        out = fn(p, a)
        return out if isinstance(out, str) else "ok"
    return run


def _points(p: Pendant) -> str:
    pts = p.points()
    if not pts:
        return f"path {p.path_name}: (empty)"
    out = [f"path {p.path_name}:"]
    for i, pp in enumerate(pts, 1):
        extra = (f"  speed {pp.speed:g}%" if pp.speed is not None else "") + (
            f"  dwell {pp.dwell:g} s" if pp.dwell else "")
        out.append(f"  {i:3d}  {pp.location}{extra}")
    return "\n".join(out)


def _mode(p: Pendant, a: list[str]) -> str:
    p.set_mode(a[0])
    return f"mode {p.mode}"


def _speed(p: Pendant, a: list[str]) -> str:
    p.set_speed(_num(a[0], "speed"))
    return f"jog speed {p.speed:g}%"


def _rename(p: Pendant, a: list[str]) -> str:
    p.rename(a[0], a[1])
    return f"renamed {a[0]} to {a[1]}"


def _delete(p: Pendant, a: list[str]) -> str:
    p.delete(a[0])
    return f"deleted {a[0]}"


def _path(p: Pendant, a: list[str]) -> str:
    p.use_path(a[0])
    return f"path {p.path_name}"


COMMANDS: dict[str, Callable[[Pendant, list[str]], str]] = {
    "mode": _simple(_mode, 1, "mode joint|world|tool"),
    "step": _step,
    "speed": _simple(_speed, 1, "speed P"),
    "jog": _jog,
    "goto": _simple(lambda p, a: _moved(p.move_to(a[0])), 1, "goto NAME"),
    "joints": _joints,
    "here": _here,
    "touchup": _simple(lambda p, a: f"{p.touchup(a[0]).name} moved here", 1, "touchup NAME"),
    "insert": _simple(lambda p, a: f"{p.insert(int(_num(a[0], 'insert')), a[1]).name} "
                                   f"inserted", 2, "insert N NAME"),
    "rename": _simple(_rename, 2, "rename OLD NEW"),
    "delete": _simple(_delete, 1, "delete NAME"),
    "timing": _timing,
    "path": _simple(_path, 1, "path NAME"),
    "record": _record,
    "stop": _simple(_stop, 0, "stop"),
    "wait": _simple(lambda p, a: _moved(p.wait(_num(a[0], "wait"))), 1, "wait S"),
    "retime": _retime,
    "play": _play,
    "playrec": _playrec,
    "program": _program,
    "show": _simple(lambda p, a: "\n".join(p.status_lines()), 0, "show"),
    "where": _simple(lambda p, a: "\n".join(p.status_lines()), 0, "where"),
    "points": _simple(lambda p, a: _points(p), 0, "points"),
    "help": _simple(lambda p, a: HELP, 0, "help"),
}


def execute(p: Pendant, line: str) -> str:
    """Run one command line on the pendant and return what it prints ("" for a blank or
    comment line). Bad input raises a ``ParameterError`` (or another
    :class:`~armkit.errors.ArmkitInputError`) and changes nothing; a motion that cannot be
    made prints ``FAULT ...`` and leaves the arm where it was."""
    text = line.split(";", 1)[0].strip()
    if not text:
        return ""
    try:
        toks = shlex.split(text, comments=False)
    except ValueError as e:
        raise ParameterError(f"cannot read {text!r}: {e}") from None
    cmd, args = toks[0].lower(), toks[1:]
    fn = COMMANDS.get(cmd)
    if fn is None:
        raise ParameterError(f"unknown command {toks[0]!r}; commands: "
                             f"{', '.join(sorted(COMMANDS))}, quit")
    return fn(p, args)


def run_script(p: Pendant, text: str, *, echo: Callable[[str], None] | None = None,
               keep_going: bool = False) -> list[str]:
    """Run the command lines of ``text`` in order (``quit`` ends early); returns the outputs.

    A bad line raises ``ParameterError("line N: ...")`` after the lines before it have
    taken effect (each command is its own transaction), unless ``keep_going``, which prints
    the error and goes on."""
    out: list[str] = []
    for k, line in enumerate(text.splitlines(), 1):
        if line.split(";", 1)[0].strip().lower() in ("quit", "exit", "q"):
            break
        try:
            res = execute(p, line)
        except ArmkitInputError as e:
            if not keep_going:
                raise ParameterError(f"line {k}: {e}") from None
            res = f"error: line {k}: {e}"
        if res:
            out.append(res)
            if echo is not None:
                echo(res)
    return out


__all__ = ["COMMANDS", "HELP", "execute", "run_script"]

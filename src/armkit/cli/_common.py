"""Helpers shared by the sub-commands: unit flags, number parsing, JSON output."""
from __future__ import annotations

import argparse
import json
import math
from typing import Any, Sequence

import numpy as np

from armkit.errors import ParameterError


def add_unit_flags(p: argparse.ArgumentParser, *, json_flag: bool = True) -> None:
    """Add ``--deg``, ``--mm`` and (optionally) ``--json``."""
    p.add_argument("--deg", action="store_true", help="angles in degrees (default radians)")
    p.add_argument("--mm", action="store_true", help="lengths in millimetres (default metres)")
    if json_flag:
        p.add_argument("--json", action="store_true", help="print JSON on standard output")


def robot_command(sub: Any, name: str, *, robot_help: str = "zoo name or robot file",
                  **kw: Any) -> argparse.ArgumentParser:
    """The parser of sub-command ``name`` (``kw`` as for ``add_parser``: help,
    description, ...) with the robot as its first argument."""
    p: argparse.ArgumentParser = sub.add_parser(name, **kw)
    p.add_argument("robot", help=robot_help)
    return p


def numbers(values: Sequence[str], what: str) -> np.ndarray:
    """Parse command-line numbers; a clear error names the bad one."""
    out = []
    for v in values:
        try:
            x = float(v)
        except ValueError:
            raise ParameterError(f"{what}: expected a number, got {v!r}") from None
        if not math.isfinite(x):
            raise ParameterError(f"{what}: expected a finite number, got {v!r}")
        out.append(x)
    return np.array(out)


def joints_in(robot: Any, values: Sequence[str], args: argparse.Namespace,
              flag: str | None = None) -> np.ndarray:
    """Joint values from the command line in SI: --deg converts revolute joints, --mm
    converts prismatic joints. ``flag`` (``"--q0"``) names the option they came from in
    an error.

    >>> from armkit.models import get
    >>> joints_in(get("puma560"), ["0", "0"], argparse.Namespace(deg=False, mm=False),
    ...           "--q0")
    Traceback (most recent call last):
    ...
    armkit.errors.ParameterError: --q0: puma560 has 6 joints; got 2 joint values
    """
    where = f"{flag}: " if flag else ""
    q = numbers(values, f"{where}joint values")
    if q.shape != (robot.n,):
        raise ParameterError(f"{where}{robot.name} has {robot.n} joints; got {q.size} joint "
                             "values")
    for i, lk in enumerate(robot.links):
        if lk.revolute and args.deg:
            q[i] = math.radians(q[i])
        elif not lk.revolute and args.mm:
            q[i] *= 1e-3
    return q


def joints_out(robot: Any, q: np.ndarray, args: argparse.Namespace) -> list[float]:
    """Joint values for display, in the units the flags ask for."""
    from armkit.units import joints_to_display

    return [float(x) for x in joints_to_display(q, robot.joint_types, **display_units(args))]


def display_units(args: argparse.Namespace) -> dict[str, str]:
    """The unit names the --deg / --mm flags ask for: ``{"angle": ..., "length": ...}``."""
    return {"angle": "deg" if getattr(args, "deg", False) else "rad",
            "length": "mm" if getattr(args, "mm", False) else "m"}


def limits_message(robot: Any, q: Any, args: argparse.Namespace) -> str | None:
    """Which joints of q leave the robot's limits, in the units the flags ask for (one
    unit system per output), or None when all are inside."""
    from armkit.units import joints_to_display

    u = display_units(args)
    qa = np.asarray(q, dtype=float)
    shown_q = joints_to_display(qa, robot.joint_types, **u)
    lim = joints_to_display(robot.qlim.T, robot.joint_types, **u)
    parts = []
    for j, lk in enumerate(robot.links):
        if not robot.qlim[j, 0] - 1e-9 <= qa[j] <= robot.qlim[j, 1] + 1e-9:
            unit = u["angle"] if lk.revolute else u["length"]
            parts.append(f"joint {j + 1} = {shown_q[j]:.4g} {unit} is outside its limits "
                         f"[{lim[0, j]:.4g}, {lim[1, j]:.4g}] {unit}")
    return "; ".join(parts) or None


def pose_out(T: np.ndarray, args: argparse.Namespace) -> dict[str, Any]:
    """A 4x4 pose as position (m or mm), RPY and ZYZ (rad or deg), and the matrix."""
    from armkit.spatial import r2rpy, r2zyz

    L = 1e3 if args.mm else 1.0
    A = 180.0 / math.pi if args.deg else 1.0
    M = np.array(T, dtype=float)
    M[:3, 3] *= L
    return {"position": (T[:3, 3] * L).tolist(), "rpy": (r2rpy(T[:3, :3]) * A).tolist(),
            "zyz": (r2zyz(T[:3, :3]) * A).tolist(), "matrix": M.tolist()}


def shown(values: Any, rel: float = 1e-12) -> np.ndarray:
    """Values for display: round-off (below ``rel`` times the largest magnitude, at least
    ``rel``) printed as 0, and no ``-0``. JSON output keeps the raw values.

    >>> shown([1.0, -2.7e-17, -0.0]).tolist()
    [1.0, 0.0, 0.0]
    """
    a = np.array(values, dtype=float)
    big = float(np.abs(a[np.isfinite(a)]).max(initial=0.0))
    a[np.abs(a) < rel * max(1.0, big)] = 0.0
    return a + 0.0                                   # -0.0 + 0.0 is +0.0


def help_text(doc: str | None) -> str:
    """A module docstring as ``--help`` text: reST inline-literal marks and roles dropped.

    >>> help_text("``armkit cell``: the store")
    'armkit cell: the store'
    >>> help_text("see :func:`armkit.model.urdf.robot_from_urdf`")
    'see armkit.model.urdf.robot_from_urdf'
    """
    import re

    text = re.sub(r":[a-z]+:`~?([^`]+)`", r"\1", doc or "")
    return text.replace("``", "")


def mm_text(metres: float) -> str:
    """A length in metres as millimetres with one decimal, never ``-0.0``.

    >>> mm_text(-1e-8), mm_text(0.01234), mm_text(-0.0021)
    ('0.0 mm', '12.3 mm', '-2.1 mm')
    """
    return f"{round(metres * 1e3, 1) + 0.0:.1f} mm"


def cell_hint(cell: Any, message: str) -> str:
    """A hint to add to an error about an undefined location when no ``--cell`` was given
    (a newcomer's most common cause), else ``""``.

    >>> cell_hint(None, "line 8, col 10: undefined location INTER")
    ' (no --cell given: the locations come from a work cell, e.g. --cell
    examples/cells/pick_and_place.yaml)'
    >>> cell_hint("cell.yaml", "line 8, col 10: undefined location INTER")
    ''
    """
    if cell is not None or "undefined location" not in message:
        return ""
    return (" (no --cell given: the locations come from a work cell, e.g. --cell "
            "examples/cells/pick_and_place.yaml)")


def units_hint(robot: Any, q: Any, args: argparse.Namespace) -> str:
    """A hint for joint values outside the limits that look like degrees or millimetres
    given without ``--deg`` / ``--mm``, else ``""``.

    >>> from armkit.models import get
    >>> ns = argparse.Namespace(deg=False, mm=False)
    >>> units_hint(get("puma560"), [0, 90, -90, 0, 0, 0], ns)
    ' (the values are read as radians: did you mean --deg?)'
    """
    qa = np.asarray(q, dtype=float)
    types = robot.joint_types
    deg = not args.deg and any(t == "R" and abs(x) > 2 * math.pi for t, x in zip(types, qa))
    mm = not args.mm and any(t == "P" and abs(x) > 10.0 for t, x in zip(types, qa))
    if not (deg or mm):
        return ""
    units = " and ".join(u for u, on in (("radians", deg), ("metres", mm)) if on)
    flags = " and ".join(f for f, on in (("--deg", deg), ("--mm", mm)) if on)
    return f" (the values are read as {units}: did you mean {flags}?)"


def _plain(o: Any) -> Any:
    """``o`` as plain JSON values: numpy arrays and scalars converted, NaN and infinities
    as ``null`` (strict JSON has no NaN or Infinity)."""
    if isinstance(o, dict):
        return {k: _plain(v) for k, v in o.items()}
    if isinstance(o, (list, tuple)):
        return [_plain(v) for v in o]
    if isinstance(o, np.ndarray):
        return _plain(o.tolist())
    if isinstance(o, (np.floating, np.integer, np.bool_)):
        o = o.item()
    if isinstance(o, float) and not math.isfinite(o):
        return None
    return o


def print_json(obj: Any) -> None:
    """Print ``obj`` as strict JSON: numpy arrays and scalars converted, NaN and infinities
    as ``null``.

    >>> print_json({"residual": np.array([0.5, np.inf])})
    {
      "residual": [
        0.5,
        null
      ]
    }
    """
    def default(o: Any) -> Any:
        if isinstance(o, (set, frozenset)):
            return sorted(_plain(v) for v in o)
        return str(o)

    print(json.dumps(_plain(obj), indent=2, default=default, allow_nan=False))


#: file formats each output flag writes, by extension (matplotlib's savefig for figures,
#: Pillow or ffmpeg for animations)
PLOT_FORMATS = (".png", ".pdf", ".svg", ".jpg", ".jpeg", ".eps", ".ps", ".tif", ".tiff")
ANIMATION_FORMATS = (".gif", ".mp4")


def output_file(path: str | None, flag: str = "--plot") -> str | None:
    """Check, before any work, that ``path`` can be written (its folder exists and is
    writable) in a format the flag writes (by extension: :data:`PLOT_FORMATS`, or
    :data:`ANIMATION_FORMATS` for ``--animate``; MP4 needs ffmpeg); a clear error otherwise.
    ``None`` passes through.

    >>> output_file("out.txt")
    Traceback (most recent call last):
    ...
    armkit.errors.ParameterError: --plot: cannot write 'out.txt': unknown format '.txt'; use .png, .pdf, .svg, .jpg, .jpeg, .eps, .ps, .tif or .tiff
    """
    import os

    if path is None:
        return None
    folder = os.path.dirname(os.path.abspath(path))
    if os.path.isdir(path):
        raise ParameterError(f"{flag}: expected a file name, got the folder {path!r}")
    formats = ANIMATION_FORMATS if flag == "--animate" else PLOT_FORMATS
    ext = os.path.splitext(path)[1].lower()
    if ext not in formats:
        known = ", ".join(formats[:-1]) + " or " + formats[-1]
        got = f"unknown format {ext!r}" if ext else "no file extension"
        more = (" (animations: armkit run --animate OUT.gif)"
                if flag != "--animate" and ext in ANIMATION_FORMATS else "")
        raise ParameterError(f"{flag}: cannot write {path!r}: {got}; use {known}{more}")
    if ext == ".mp4":
        import shutil

        if shutil.which("ffmpeg") is None:
            raise ParameterError(f"{flag}: cannot write {path!r}: MP4 needs ffmpeg on PATH "
                                 "(install it, or write a .gif)")
    if not os.path.isdir(folder):
        raise ParameterError(f"{flag}: cannot write {path!r}: folder {folder!r} does not exist")
    if not os.access(folder, os.W_OK):
        raise ParameterError(f"{flag}: cannot write {path!r}: folder {folder!r} is not "
                             "writable")
    return path


def get_robot(name: str) -> Any:
    """A zoo robot by name, or a robot file by path (``armkit.models.resolve``)."""
    from armkit.models import resolve

    return resolve(name)


def add_engine_flags(p: argparse.ArgumentParser) -> None:
    """Add ``--backend``, ``--scheduler``, ``--workers`` (where a study's chunks run,
    :mod:`armkit.chunked`) and ``-o OUT.npz``."""
    p.add_argument("--backend", choices=("local", "dask"), default="local",
                   help="where the chunks run: in this process (default) or on Dask")
    p.add_argument("--scheduler", metavar="tcp://HOST:PORT",
                   help="a running Dask scheduler (implies --backend dask)")
    p.add_argument("--workers", type=int, help="workers of the local Dask cluster "
                   "--backend dask starts (default: the CPU count)")
    p.add_argument("-o", "--output", metavar="OUT.npz",
                   help="write the arrays and their metadata (.npz, whole or not at all)")


def engine_options(args: argparse.Namespace) -> dict[str, Any]:
    """``backend``, ``scheduler``, ``n_workers`` from :func:`add_engine_flags`' flags."""
    if args.workers is not None and args.workers < 1:
        raise ParameterError(f"--workers: expected a number >= 1, got {args.workers}")
    backend = "dask" if args.scheduler else args.backend
    if args.workers is not None and (backend == "local" or args.scheduler):
        raise ParameterError("--workers: sizes the cluster --backend dask starts; it does "
                             "not apply to --backend local or --scheduler")
    return {"backend": backend, "scheduler": args.scheduler, "n_workers": args.workers}


def npz_output(path: str | None) -> str | None:
    """Check before any work that ``-o`` names a writable ``.npz`` file (None passes)."""
    import os

    if path is None:
        return None
    if not path.lower().endswith(".npz"):
        raise ParameterError(f"-o: expected a file name ending in .npz, got {path!r}")
    folder = os.path.dirname(os.path.abspath(path))
    if not os.path.isdir(folder) or not os.access(folder, os.W_OK):
        raise ParameterError(f"-o: cannot write {path!r}: folder {folder!r} does not exist or "
                             f"is not writable")
    return path

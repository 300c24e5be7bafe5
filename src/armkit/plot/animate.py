"""Animations: a joint trajectory, a Cartesian path or a whole VAL run, to GIF (Pillow) or
MP4 (when ffmpeg is on PATH), with the time and the current program line on every frame.

Frame counts are bounded: a run or trajectory of any length is drawn at most ``max_frames``
times, at evenly spaced instants, and the file plays in real time (each frame lasts
duration / (frames - 1), at least 20 ms). The robot is drawn once and its artists moved
(:class:`armkit.plot.robot.RobotDrawing`), so a frame costs one canvas draw.

The format follows the file name: ``.gif`` (Pillow) or ``.mp4`` (ffmpeg, raised as a
:class:`~armkit.errors.ParameterError` naming the fix when ffmpeg is missing).

Examples
--------
>>> import numpy as np, tempfile, os
>>> from armkit.models import get
>>> from armkit.trajectory import quintic
>>> r = get("puma560")
>>> traj = quintic(r.pose("ready"), r.pose("nominal"), 2.0)
>>> out = os.path.join(tempfile.mkdtemp(), "move.gif")
>>> a = animate_trajectory(r, traj, out, max_frames=8)
>>> a.frames, a.format, os.path.getsize(out) > 1000
(8, 'gif', True)
"""
from __future__ import annotations

import math
import os
import shutil
import subprocess
import textwrap
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, cast

import numpy as np

from armkit.errors import ParameterError

__all__ = [
    "Animation",
    "animate_cartesian",
    "animate_joints",
    "animate_run",
    "animate_trajectory",
    "ffmpeg_available",
    "frame_times",
]


@dataclass(frozen=True)
class Animation:
    """What an animation wrote.

    Attributes
    ----------
    path : str
    format : {"gif", "mp4"}
    frames : int
    frame_s : float
        Display time of one frame (s).
    duration : float
        Simulated time covered (s).
    size : tuple of int
        (width, height) in pixels.
    """

    path: str
    format: str
    frames: int
    frame_s: float
    duration: float
    size: tuple[int, int]


def ffmpeg_available() -> bool:
    """True when an ``ffmpeg`` executable is on PATH (needed for MP4)."""
    return shutil.which("ffmpeg") is not None


def frame_times(t0: float, t1: float, *, fps: float, max_frames: int) -> np.ndarray:
    """Evenly spaced frame instants from t0 to t1 (both included): ``fps`` per second of
    simulated time, at most ``max_frames`` (at least 2 unless t1 == t0).

    Examples
    --------
    >>> frame_times(0.0, 20.0, fps=15, max_frames=120).size
    120
    >>> frame_times(0.0, 1.0, fps=10, max_frames=120).tolist()[:3]
    [0.0, 0.1, 0.2]
    """
    if not (math.isfinite(fps) and fps > 0):
        raise ParameterError(f"fps must be a positive number, got {fps}")
    if int(max_frames) < 2:
        raise ParameterError(f"max_frames must be >= 2, got {max_frames}")
    span = float(t1) - float(t0)
    if not math.isfinite(span) or span < 0:
        raise ParameterError(f"frame times: expected t1 >= t0, got {t0}, {t1}")
    if span == 0.0:
        return np.array([float(t0)])
    k = int(min(int(max_frames), max(2, math.floor(span * fps + 1e-9) + 1)))
    return np.linspace(float(t0), float(t1), k)


# ----------------------------------------------------------------------------- writers
def _rgb(fig: Any) -> np.ndarray:
    fig.canvas.draw()
    return np.asarray(fig.canvas.buffer_rgba())[..., :3].copy()


def _write(frames: list[np.ndarray], path: str, frame_s: float, duration: float) -> Animation:
    ext = os.path.splitext(path)[1].lower()
    h, w = frames[0].shape[:2]
    if ext == ".gif":
        from PIL import Image

        ms = max(20, round(frame_s * 1000 / 10.0) * 10)
        imgs = [Image.fromarray(f).quantize(colors=128, method=Image.Quantize.FASTOCTREE)
                for f in frames]
        imgs[0].save(path, save_all=True, append_images=imgs[1:], duration=ms, loop=0,
                     disposal=1)
        return Animation(path, "gif", len(frames), ms / 1000.0, duration, (w, h))
    if ext == ".mp4":
        exe = shutil.which("ffmpeg")
        if exe is None:
            raise ParameterError(f"{path}: writing MP4 needs ffmpeg on PATH (not found); "
                                 "install ffmpeg or write a .gif")
        fps = 1.0 / max(frame_s, 1e-3)
        cmd = [exe, "-y", "-loglevel", "error", "-f", "rawvideo", "-pix_fmt", "rgb24",
               "-s", f"{w}x{h}", "-r", f"{fps:.6g}", "-i", "-",
               "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-pix_fmt", "yuv420p",
               "-vcodec", "libx264", path]
        proc = subprocess.run(cmd, input=b"".join(f.tobytes() for f in frames),
                              capture_output=True, check=False)
        if proc.returncode != 0:
            raise ParameterError(f"ffmpeg failed writing {path}: "
                                 f"{proc.stderr.decode(errors='replace').strip()[:300]}")
        return Animation(path, "mp4", len(frames), frame_s, duration, (w, h))
    raise ParameterError(f"{path}: expected a .gif or .mp4 file name, got {ext or 'none'}")


def _check_path(path: object) -> str:
    p = str(path)
    ext = os.path.splitext(p)[1].lower()
    if ext not in (".gif", ".mp4"):
        raise ParameterError(f"{p}: expected a .gif or .mp4 file name")
    if ext == ".mp4" and not ffmpeg_available():
        raise ParameterError(f"{p}: writing MP4 needs ffmpeg on PATH (not found); install "
                             "ffmpeg or write a .gif")
    return p


# ----------------------------------------------------------------------------- scene
class _Scene:
    """A figure with the robot, an optional tool trace and the caption texts."""

    def __init__(self, robot: Any, q0: np.ndarray, *, view: str, title: str | None,
                 gripper: Any, size: tuple[float, float], dpi: int, trace: bool,
                 path_xyz: np.ndarray | None, elev: float, azim: float) -> None:
        from armkit.plot import figure
        from armkit.plot.robot import draw_planar, draw_robot

        self.fig: Any = cast(Any, figure(figsize=size, dpi=dpi))
        self.view = view
        if view == "2d":
            ax = self.fig.add_subplot(1, 1, 1)
            self.drawing: Any = draw_planar(robot, q0, ax=ax)
        else:
            ax = self.fig.add_subplot(1, 1, 1, projection="3d")
            self.drawing = draw_robot(robot, q0, ax=ax, gripper=gripper)
            ax.view_init(elev=elev, azim=azim)
            from matplotlib.ticker import MaxNLocator

            # a small frame: at matplotlib's default density the x tick labels run together
            for axis in (ax.xaxis, ax.yaxis, ax.zaxis):
                axis.set_major_locator(MaxNLocator(5))
        self.ax = ax
        # the title on the first line, right-aligned: the left column holds the clock, the
        # program line and the state, which must never run into it
        self.fig.text(0.98, 0.97, title if title is not None else robot.name, fontsize=10,
                      ha="right", va="top")
        self.robot = robot
        if path_xyz is not None:
            self._line(path_xyz, "--", "0.55", 1.0, "planned tool path")
        self.trace = self._line(np.full((1, 3), np.nan), "-", "tab:orange", 1.4,
                                "tool trace") if trace else None
        self._tips: list[np.ndarray] = []
        self.clock = self.fig.text(0.02, 0.97, "", fontsize=9, family="monospace",
                                   va="top")
        self.caption = self.fig.text(0.02, 0.93, "", fontsize=9, family="monospace",
                                     va="top", color="tab:blue")
        self.state = self.fig.text(0.02, 0.89, "", fontsize=8, family="monospace", va="top",
                                   color="0.3")
        # characters of 9-point monospace that fit the figure's width (0.6 em a character)
        self._width = max(20, int(size[0] * 72 / (0.6 * 9)) - 3)
        self.extra: list[Any] = []

    def moving(self) -> list[Any]:
        """The artists that change from frame to frame."""
        extra = [self.trace] if self.trace is not None else []
        return [*self.drawing_artists(), *extra, *self.extra, self.clock, self.caption,
                self.state]

    def drawing_artists(self) -> list[Any]:
        d = self.drawing
        if hasattr(d, "artists"):
            return list(d.artists())
        return [d.links, d.joints, d.tip, *d.arcs, *d.arc_text]

    def _line(self, P: np.ndarray, style: str, color: str, lw: float, label: str) -> Any:
        if self.view == "2d":
            return self.ax.plot(P[:, 0], P[:, 1], style, color=color, lw=lw, label=label)[0]
        return self.ax.plot(P[:, 0], P[:, 1], P[:, 2], style, color=color, lw=lw,
                            label=label)[0]

    def show(self, t: float, q: np.ndarray, *, line: str = "", state: str = "",
             gripper: Any = "keep") -> None:
        if self.view == "2d":
            self.drawing.update(q)
        else:
            self.drawing.update(q, gripper=gripper)
        if self.trace is not None:
            self._tips.append(np.asarray(self.robot.fk(q))[:3, 3])
            P = np.array(self._tips)
            if self.view == "2d":
                self.trace.set_data(P[:, 0], P[:, 1])
            else:
                self.trace.set_data_3d(P[:, 0], P[:, 1], P[:, 2])
        self.clock.set_text(f"t = {t:7.2f} s")
        self.caption.set_text(_fit(line, self._width))
        self.state.set_text(state)


def _fit(text: str, width: int) -> str:
    """``text`` cut to ``width`` characters (an ellipsis marks the cut).

    >>> _fit("line 3: MOVE P", 40), _fit("x" * 50, 10)
    ('line 3: MOVE P', 'xxxxxxxxx…')
    """
    return text if len(text) <= width else text[: width - 1].rstrip() + "…"


def _label_groups(named: list[tuple[str, np.ndarray]], near: float
                  ) -> list[tuple[str, np.ndarray]]:
    """Locations closer than ``near`` (m) to a group's first one share one label
    (``"A / B"``), so labels never pile on each other.

    >>> I = np.eye(4); J = np.eye(4); J[0, 3] = 1.0
    >>> [k for k, _ in _label_groups([("A", I), ("B", I), ("C", J)], 0.05)]
    ['A / B', 'C']
    """
    groups: list[tuple[list[str], np.ndarray]] = []
    for k, M in named:
        for names, M0 in groups:
            if float(np.linalg.norm(M[:3, 3] - M0[:3, 3])) < near:
                names.append(k)
                break
        else:
            groups.append(([k], M))
    return [(" / ".join(names), M) for names, M in groups]


def _render(scene: _Scene, times: np.ndarray, step: Callable[[float], None], path: str,
            duration: float) -> Animation:
    """Draw the still background once, then per frame only the moving artists (blitting
    on the Agg canvas: a frame costs a few line draws, not the 3D axes and ticks)."""
    fig = scene.fig
    moving = scene.moving()
    for a in moving:
        a.set_animated(True)
    step(float(times[0]))
    fig.canvas.draw()
    canvas = fig.canvas
    blit = hasattr(canvas, "copy_from_bbox") and hasattr(canvas, "restore_region")
    bg = canvas.copy_from_bbox(fig.bbox) if blit else None
    frames = []
    for t in times:
        step(float(t))
        if blit:
            canvas.restore_region(bg)
            for a in moving:
                fig.draw_artist(a)
            frames.append(np.asarray(canvas.buffer_rgba())[..., :3].copy())
        else:  # pragma: no cover (non-Agg canvas)
            for a in moving:
                a.set_animated(False)
            frames.append(_rgb(fig))
    frame_s = duration / (len(times) - 1) if len(times) > 1 else 0.1
    try:
        return _write(frames, path, frame_s, duration)
    finally:
        import matplotlib.pyplot as plt

        plt.close(scene.fig)


def _view(robot: Any, view: str | None) -> str:
    if view is None:
        return "2d" if robot.family == "planar2" else "3d"
    if view not in ("2d", "3d"):
        raise ParameterError(f"view must be '2d' or '3d', got {view!r}")
    return view


# ----------------------------------------------------------------------------- public
def animate_joints(robot: Any, t: Any, q: Any, path: object, *, fps: float = 15.0,
                   max_frames: int = 120, title: str | None = None,
                   lines: Callable[[float], str] | None = None, gripper: Any = None,
                   view: str | None = None, trace: bool = True,
                   path_xyz: Any = None, size: tuple[float, float] = (5.6, 5.2),
                   dpi: int = 80, elev: float = 25.0, azim: float = -60.0) -> Animation:
    """Animate joint samples ``q`` (K, n) at times ``t`` (K,) (increasing, s).

    Parameters
    ----------
    robot : Robot
    t : array_like, shape (K,)
    q : array_like, shape (K, n)
        Joints (rad, m), linearly interpolated between samples at the frame times.
    path : str
        ``.gif`` or ``.mp4`` output.
    fps, max_frames : frame rate in simulated time, and the cap on frames.
    title : str, optional
    lines : callable, optional
        ``lines(t) -> str`` caption for the frame at time t (e.g. the program line).
    gripper : None, str, bool, float or GripperState
        A gripper drawn at the tool (3D view).
    view : {"2d", "3d"}, optional
        Default "2d" for the planar two-link arm, "3d" otherwise.
    trace : bool
        Draw the tool path so far.
    path_xyz : array_like, shape (M, 3), optional
        A planned tool path (m), drawn dashed.
    size, dpi, elev, azim : figure size (inches), resolution and 3D view angles.

    Returns
    -------
    Animation
    """
    from armkit.kinematics.check import check_q

    out = _check_path(path)
    tt = np.asarray(t, dtype=np.float64).reshape(-1)
    qq = check_q(robot, q, "q")
    if qq.ndim == 1:
        qq = qq[None, :]
    if tt.size == 0 or tt.size != qq.shape[0]:
        raise ParameterError(f"t and q: expected K times and (K, {robot.n}) joints, got "
                             f"{tt.size} and {qq.shape}")
    if not np.isfinite(tt).all() or np.any(np.diff(tt) < 0):
        raise ParameterError("t: expected finite, non-decreasing times (s)")
    times = frame_times(tt[0], tt[-1], fps=fps, max_frames=max_frames)
    P = None if path_xyz is None else np.asarray(path_xyz, dtype=np.float64).reshape(-1, 3)
    scene = _Scene(robot, qq[0], view=_view(robot, view), title=title, gripper=gripper,
                   size=size, dpi=dpi, trace=trace, path_xyz=P, elev=elev, azim=azim)

    def step(ti: float) -> None:
        qi = np.array([np.interp(ti, tt, qq[:, j]) for j in range(robot.n)])
        scene.show(ti - tt[0], qi, line=lines(ti) if lines is not None else "")

    return _render(scene, times, step, out, float(tt[-1] - tt[0]))


def animate_trajectory(robot: Any, traj: Any, path: object, *, fps: float = 15.0,
                       max_frames: int = 120, **kw: Any) -> Animation:
    """Animate a joint-space :class:`armkit.trajectory.Trajectory` (keywords of
    :func:`animate_joints`); the trajectory is evaluated exactly at the frame times."""
    times = frame_times(0.0, float(traj.duration), fps=fps, max_frames=max_frames)
    q = np.asarray(traj(times)[0], dtype=np.float64).reshape(times.size, -1)
    return animate_joints(robot, times, q, path, fps=fps, max_frames=max_frames, **kw)


def animate_cartesian(robot: Any, plan: Any, path: object, *, fps: float = 15.0,
                      max_frames: int = 120, **kw: Any) -> Animation:
    """Animate a Cartesian plan (:func:`armkit.trajectory.cartesian_line` /
    ``cartesian_arc``) with its target path drawn dashed; a failed plan is animated up to
    its failure, which the caption names.

    Examples
    --------
    >>> import os, tempfile
    >>> import numpy as np
    >>> from armkit.models import get
    >>> from armkit.trajectory import cartesian_line
    >>> r = get("planar2")
    >>> plan = cartesian_line(r, r.fk([0.3, 1.2]), r.fk([0.9, 0.6]), duration=1.0, dt=0.05,
    ...                       q0=[0.3, 1.2])
    >>> animate_cartesian(r, plan, os.path.join(tempfile.mkdtemp(), "line.gif"),
    ...                   max_frames=6).frames
    6
    """
    if plan.trajectory is None:
        raise ParameterError(f"the plan has no trajectory to animate ({plan.status.value}: "
                             f"{plan.failure})")
    traj = plan.trajectory
    times = frame_times(0.0, float(traj.duration), fps=fps, max_frames=max_frames)
    q = np.asarray(traj(times)[0], dtype=np.float64).reshape(times.size, -1)
    note = "" if plan.ok else f"stops: {plan.failure}"
    kw.setdefault("path_xyz", np.asarray(plan.poses)[:, :3, 3])
    return animate_joints(robot, times, q, path, fps=fps, max_frames=max_frames,
                          lines=lambda t: note, **kw)


def animate_run(result: Any, path: object, *, fps: float = 15.0, max_frames: int = 150,
                robot: Any = None, cell: Any = None, title: str | None = None,
                locations: bool = True, size: tuple[float, float] = (6.0, 5.6),
                dpi: int = 80, elev: float = 25.0, azim: float = -60.0,
                language: str = "VAL") -> Animation:
    """Animate a whole VAL (or AML) run (:func:`armkit.val.run` result): the arm, the gripper
    opening and closing, the parts (carried while held), the named locations, and on each
    frame the simulated time, the program line in progress and the gripper state. After a
    run-time fault the last frame names it.

    Parameters
    ----------
    result : RunResult
    path : str
        ``.gif`` or ``.mp4``.
    fps, max_frames : frame rate in simulated time, and the cap (a 20 s program at the
        defaults gets 150 frames).
    robot : Robot or str, optional
        The robot the program ran on (default PUMA 560, VAL's default).
    cell : Cell, path or mapping, optional
        The cell it ran in (the loaded :class:`armkit.cell.Cell`, or any source
        :func:`armkit.cell.load_cell` takes): gives the parts' sizes, shapes and arrival
        times, and the obstacles drawn.
    title : str, optional
        Default ``"<language> run on <robot>"``.
    locations : bool
        Mark the run's named transformations (names of nearby ones share a label).
    size, dpi, elev, azim : figure size (inches), resolution and view angles.
    language : str
        The program's language, for the default title (``"VAL"`` or ``"AML"``).

    Returns
    -------
    Animation

    Examples
    --------
    >>> import os, tempfile
    >>> import armkit.val
    >>> r = armkit.val.run("DMOVE (J1, 30)\\nCLOSEI\\nDMOVE (J2, -20)")
    >>> a = animate_run(r, os.path.join(tempfile.mkdtemp(), "run.gif"), max_frames=6)
    >>> a.frames, round(a.duration, 2) == round(r.time, 2)
    (6, True)
    """
    from armkit.plot._timeline import run_timeline

    out = _check_path(path)
    tl = run_timeline(result, robot=robot, cell=cell)
    arm = tl.robot
    t0 = float(tl.t[0])
    times = frame_times(t0, float(tl.t[-1]), fps=fps, max_frames=max_frames)
    full = np.asarray(arm.fk(tl.q[:: max(1, len(tl.q) // 400)]))[:, :3, 3]
    head = title if title is not None else f"{language} run on {arm.name}"
    scene = _Scene(arm, tl.q[0], view="3d", title=head, gripper=tl.gripper_open(t0),
                   size=size, dpi=dpi, trace=True, path_xyz=full, elev=elev, azim=azim)
    ax = scene.ax
    if locations:
        named = [(k, np.asarray(v)) for k, v in result.locations.items()
                 if np.shape(v) == (4, 4)][:30]
        for k, M in named:
            ax.plot([M[0, 3]], [M[1, 3]], [M[2, 3]], "^", color="tab:purple", ms=4)
        span = float(np.ptp(full, axis=0).max()) if full.size else 1.0
        for k, M in _label_groups(named, 0.06 * max(span, 0.1)):
            ax.text(M[0, 3], M[1, 3], M[2, 3], f" {k}", fontsize=6, color="tab:purple")
    from armkit.cell import Cell, Shape, load_cell
    from armkit.plot.solids import draw_obstacles, draw_part, shape_faces

    loaded = None if cell is None else cell if isinstance(cell, Cell) else load_cell(cell)
    shapes = {}
    if loaded is not None:
        draw_obstacles(ax, loaded, parts=False)
        shapes = {p.name: p.shape for p in loaded.parts if p.shape is not None}
    marks = {}
    solids = {}
    for p in tl.parts:
        (m,) = ax.plot([], [], [], "s", color="tab:orange", mec="k", ms=3)
        marks[p.name] = (m, ax.text(0, 0, 0, "", fontsize=7, color="tab:brown"))
        scene.extra += list(marks[p.name])
        shape = shapes.get(p.name) or Shape("box", np.asarray(p.size, dtype=float))
        poly = draw_part(ax, shape, np.eye(4))
        poly.set_visible(False)
        solids[p.name] = (shape, poly)
        scene.extra.append(poly)

    few = len(tl.parts) <= 3           # name every part; else only the one held
    fault = None if result.ok else result.error
    t_end = float(tl.t[-1])

    def step(ti: float) -> None:
        is_open = tl.gripper_open(ti)
        held = tl.holding(ti)
        state = "gripper " + ("open" if is_open else "closed") + \
            (f", holding {held}" if held else "")
        line = tl.line_text(ti)
        if fault is not None and ti >= t_end - 1e-9:       # the last frame names the fault
            line = f"line {fault.line}: FAULT" if fault.line else "FAULT"
            state = "\n".join(textwrap.wrap(fault.reason, 72)[:3])
        scene.show(ti - t0, tl.q_at(ti), line=line, state=state, gripper=is_open)
        for name, pose in tl.part_poses(ti).items():
            m, txt = marks[name]
            shape, poly = solids[name]
            if pose is None:
                m.set_data_3d([], [], [])
                txt.set_text("")
                poly.set_visible(False)
                continue
            poly.set_verts(shape_faces(shape, pose))
            poly.set_visible(True)
            x, y, z = pose[:3, 3]
            m.set_data_3d([x], [y], [z])
            txt.set_position_3d((x, y, z))
            txt.set_text(f"  {name}" if few or name == held else "")

    return _render(scene, times, step, out, float(tl.t[-1] - t0))

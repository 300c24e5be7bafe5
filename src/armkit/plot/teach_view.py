"""An interactive teach view: one slider per joint moves the drawn arm, and the tool pose is
printed live (matplotlib widgets; a desktop window, or a notebook with an interactive
backend such as ``%matplotlib widget``).

Sliders are in degrees for revolute joints and millimetres for prismatic ones (the units
people teach in), spanning the joint limits. The pose line gives the tool position in mm,
VAL's O, A, T (ZYZ, degrees; ``TRANS(x, y, z, o, a, t)``), roll, pitch, yaw (degrees) and the
configuration labels. The view also works headless: build it under Agg and move a slider
with ``set_joint`` or ``view.sliders[i].set_val(...)``.

Examples
--------
>>> from armkit.models import get
>>> v = TeachView(get("planar2"), [0.0, 0.0])
>>> v.set_joint(1, 90.0)
>>> v.text.get_text().splitlines()[0]
'x = 1000.0  y = 1000.0  z = 0.0 mm'
"""
from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any, cast

import numpy as np

from armkit.errors import ParameterError
from armkit.kinematics.ik.labels import ordered
from armkit.units import joint_factors, joints_to_display

__all__ = ["TeachView", "pose_text", "teach_view"]



def pose_text(robot: Any, q: Any) -> str:
    """The teach view's pose lines for joints q (rad, m).

    Examples
    --------
    >>> from armkit.models import get
    >>> print(pose_text(get("puma560"), get("puma560").pose("ready")))
    x = 20.3  y = -150.0  z = 1535.4 mm
    O, A, T = 0.0, 0.0, 0.0 deg (VAL)   roll, pitch, yaw = 0.0, 0.0, 0.0 deg
    q = 0.0, 90.0, -90.0, 0.0, 0.0, 0.0 (deg / mm)   RIGHTY ABOVE NOFLIP
    """
    from armkit.spatial import r2rpy, r2zyz

    T = np.asarray(robot.fk(q))
    p = T[:3, 3] * 1e3
    oat = np.degrees(r2zyz(T[:3, :3]))
    rpy = np.degrees(r2rpy(T[:3, :3]))
    qa = np.asarray(q, dtype=np.float64)
    shown = joints_to_display(qa, robot.joint_types)
    try:
        labels = robot.config_of(qa)
        cfg = " ".join(ordered(labels))
    except Exception:  # noqa: BLE001 (a robot without configuration names)
        cfg = ""

    def f(v: float) -> str:
        return f"{v + 0.0:.1f}"

    return (f"x = {f(p[0])}  y = {f(p[1])}  z = {f(p[2])} mm\n"
            f"O, A, T = {', '.join(map(f, oat))} deg (VAL)   "
            f"roll, pitch, yaw = {', '.join(map(f, rpy))} deg\n"
            f"q = {', '.join(map(f, shown))} (deg / mm)   {cfg}").rstrip()


class TeachView:
    """Sliders for each joint of ``robot`` and the arm they move (see the module docstring).

    Parameters
    ----------
    robot : Robot
    q : array_like, shape (n,), optional
        Start joints (rad, m); default the ``ready`` pose.
    frames : bool
        Draw the link frames (3D view).
    gripper : optional
        Gripper drawn at the tool (see :func:`armkit.plot.robot.gripper_gap`).
    view : {"2d", "3d"}, optional
        Default "2d" for the planar two-link arm, "3d" otherwise.
    on_change : callable, optional
        Called as ``on_change(q)`` (rad, m) after every move.

    Attributes
    ----------
    fig, ax, sliders, text, drawing
    q : ndarray, shape (n,)
        The joints shown (rad, m).
    """

    def __init__(self, robot: Any, q: Any = None, *, frames: bool = False,
                 gripper: Any = None, view: str | None = None,
                 on_change: Callable[[np.ndarray], Any] | None = None) -> None:
        from matplotlib.widgets import Slider

        from armkit.kinematics.check import check_q
        from armkit.plot import figure
        from armkit.plot.robot import draw_planar, draw_robot

        q0 = check_q(robot, robot.pose("ready") if q is None else q)
        if q0.ndim != 1:
            raise ParameterError(f"q: expected one joint vector ({robot.n},), got {q0.shape}")
        if view is None:
            view = "2d" if robot.family == "planar2" else "3d"
        if view not in ("2d", "3d"):
            raise ParameterError(f"view must be '2d' or '3d', got {view!r}")
        self.robot = robot
        self.q = q0.copy()
        self._on_change = on_change
        self._k = 1.0 / np.array(joint_factors(robot.joint_types))
        self.fig: Any = cast(Any, figure(figsize=(7.0, 6.0 + 0.3 * robot.n)))
        bottom = 0.06 + 0.045 * robot.n
        rect = (0.05, bottom, 0.9, 0.85 - bottom)
        if view == "2d":
            self.ax = self.fig.add_axes(rect)
            self.drawing: Any = draw_planar(robot, q0, ax=self.ax)
        else:
            self.ax = self.fig.add_axes(rect, projection="3d")
            self.drawing = draw_robot(robot, q0, ax=self.ax, frames=frames, gripper=gripper)
        self.fig.text(0.03, 0.99, f"{robot.name}: teach view", va="top", fontsize=10,
                      weight="bold")
        self.text = self.fig.text(0.03, 0.955, "", va="top", family="monospace", fontsize=8)
        self.sliders: list[Any] = []
        for i, j in enumerate(robot.joint_types):
            lo, hi = robot.qlim[i]
            lo = lo if math.isfinite(lo) else (-math.pi if j == "R" else -1.0)
            hi = hi if math.isfinite(hi) else (math.pi if j == "R" else 1.0)
            sax = self.fig.add_axes((0.18, 0.04 + (robot.n - 1 - i) * 0.045, 0.62, 0.03))
            unit = "deg" if j == "R" else "mm"
            s = Slider(sax, f"q{i + 1} ({unit})", lo * self._k[i], hi * self._k[i],
                       valinit=float(np.clip(q0[i], lo, hi)) * self._k[i])
            s.on_changed(self._moved)
            self.sliders.append(s)
        self._refresh()

    def _moved(self, _value: float) -> None:
        self.q = np.array([s.val for s in self.sliders]) / self._k
        self._refresh()
        if self._on_change is not None:
            self._on_change(self.q.copy())

    def _refresh(self) -> None:
        self.drawing.update(self.q)
        self.text.set_text(pose_text(self.robot, self.q))
        self.fig.canvas.draw_idle()

    def set_joint(self, i: int, value: float) -> None:
        """Move joint i (0-based) to ``value`` in the slider's unit (deg or mm)."""
        if not 0 <= int(i) < self.robot.n:
            raise ParameterError(f"joint index must be in 0..{self.robot.n - 1}, got {i}")
        self.sliders[int(i)].set_val(float(value))

    def set_q(self, q: Any) -> None:
        """Move every slider to joints q (rad, m)."""
        from armkit.kinematics.check import check_q

        qa = check_q(self.robot, q)
        for s, v, k in zip(self.sliders, qa, self._k):
            s.set_val(float(v) * k)

    def pose(self) -> np.ndarray:
        """The tool pose (4, 4) at the sliders' joints."""
        return np.asarray(self.robot.fk(self.q))


def teach_view(robot: Any, q: Any = None, *, show: bool = True, **kw: Any) -> TeachView:
    """Open a :class:`TeachView` (``show``: call ``plt.show()`` when the backend is
    interactive). ``robot`` may be a zoo name.

    Examples
    --------
    >>> v = teach_view("scara", show=False)
    >>> len(v.sliders)
    4
    """
    if isinstance(robot, str):
        from armkit.models import get

        robot = get(robot)
    v = TeachView(robot, q, **kw)
    if show:
        import matplotlib
        import matplotlib.pyplot as plt

        if matplotlib.get_backend().lower() not in ("agg", "pdf", "svg", "ps", "cairo"):
            plt.show()
    return v

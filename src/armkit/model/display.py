"""Text and HTML tables of a robot's DH parameters (private helpers of Robot)."""
from __future__ import annotations

import html
import math
from typing import TYPE_CHECKING

if TYPE_CHECKING:  # pragma: no cover
    from armkit.model.robot import Robot


def _g(x: float) -> str:
    """A number for the table: round-off below 1e-9 (a URDF's -2.8e-10 deg) shown as 0.

    >>> _g(-2.80553e-10), _g(-180.0), _g(0.089159)
    ('0', '-180', '0.089159')
    """
    return f"{round(x, 9) + 0.0:g}"


def _rows(robot: "Robot", deg: bool) -> list[list[str]]:
    k = 180.0 / math.pi if deg else 1.0
    out = []
    for i, lk in enumerate(robot.links, 1):
        var = "*"
        theta = f"q{i}{var}" if lk.revolute else _g(lk.theta * k)
        d = f"q{i}{var}" if not lk.revolute else _g(lk.d)
        lim_k = k if lk.revolute else 1.0
        lo, hi = lk.qlim
        qd = "-" if not math.isfinite(lk.qd_max) else _g(lk.qd_max * lim_k)
        out.append([str(i), lk.joint, _g(lk.a), _g(lk.alpha * k), d, theta,
                    _g(lk.offset * (k if lk.revolute else 1)),
                    f"[{_g(lo * lim_k)}, {_g(hi * lim_k)}]", qd])
    return out


def _joint_units(robot: "Robot", unit: str) -> tuple[str, str]:
    """The units of the joint columns (offset, qlim; qd_max): the joint angle's for
    revolute joints, metres for prismatic ones, both when the arm has both."""
    kinds = set(robot.joint_types)
    if kinds == {"R"}:
        return unit, f"{unit}/s"
    if kinds == {"P"}:
        return "m", "m/s"
    return f"{unit} | m", f"{unit}/s | m/s"


def robot_text(robot: "Robot", *, deg: bool = True) -> str:
    """A plain-text DH table with limits; the joint columns (offset, qlim, qd_max) are in
    the joint's own unit: the angle unit for a revolute joint, metres for a prismatic one.

    >>> from armkit.models import get
    >>> print(robot_text(get("scara")).splitlines()[2])
    link  joint  a (m)  alpha (deg)  d (m)  theta (deg)  offset (deg | m)  qlim (deg | m)  qd_max (deg/s | m/s)
    """
    unit = "deg" if deg else "rad"
    pos, vel = _joint_units(robot, unit)
    head = ["link", "joint", "a (m)", f"alpha ({unit})", "d (m)", f"theta ({unit})",
            f"offset ({pos})", f"qlim ({pos})", f"qd_max ({vel})"]
    rows = _rows(robot, deg)
    w = [max(len(r[c]) for r in rows + [head]) for c in range(len(head))]
    fmt = "  ".join(f"{{:>{x}}}" for x in w)
    title = f"{robot.name}: {robot.description}" if robot.description else robot.name
    lines = [title, f"{robot.convention} DH, {robot.n} joints ({robot.joint_types}); "
             f"* = joint variable", fmt.format(*head)]
    lines += [fmt.format(*r) for r in rows]
    return "\n".join(lines)


def robot_html(robot: "Robot") -> str:
    """An HTML DH table for Jupyter."""
    head = ["link", "joint", "a (m)", "alpha (deg)", "d (m)", "theta (deg)", "offset",
            "qlim", "qd_max"]
    body = "".join("<tr>" + "".join(f"<td>{html.escape(c)}</td>" for c in r) + "</tr>"
                   for r in _rows(robot, True))
    th = "".join(f"<th>{h}</th>" for h in head)
    return (f"<p><b>{html.escape(robot.name)}</b> {html.escape(robot.description)} "
            f"({robot.convention} DH)</p><table><tr>{th}</tr>{body}</table>")

"""Text and HTML tables of a robot's DH parameters (private helpers of Robot)."""
from __future__ import annotations

import html
import math
from typing import TYPE_CHECKING

if TYPE_CHECKING:  # pragma: no cover
    from armkit.model.robot import Robot


def _rows(robot: "Robot", deg: bool) -> list[list[str]]:
    k = 180.0 / math.pi if deg else 1.0
    out = []
    for i, lk in enumerate(robot.links, 1):
        var = "*"
        theta = f"q{i}{var}" if lk.revolute else f"{lk.theta * k:g}"
        d = f"q{i}{var}" if not lk.revolute else f"{lk.d:g}"
        lim_k = k if lk.revolute else 1.0
        lo, hi = lk.qlim
        qd = "-" if not math.isfinite(lk.qd_max) else f"{lk.qd_max * lim_k:g}"
        out.append([str(i), lk.joint, f"{lk.a:g}", f"{lk.alpha * k:g}", d, theta,
                    f"{lk.offset * (k if lk.revolute else 1):g}",
                    f"[{lo * lim_k:g}, {hi * lim_k:g}]", qd])
    return out


def robot_text(robot: "Robot", *, deg: bool = True) -> str:
    """A plain-text DH table with limits."""
    unit = "deg" if deg else "rad"
    head = ["link", "joint", "a (m)", f"alpha ({unit})", "d (m)", f"theta ({unit})",
            "offset", "qlim", "qd_max (/s)"]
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

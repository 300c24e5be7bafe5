"""How far a target lies beyond a robot's reach, for any serial chain (the numeric solver's
messages and the planners'; the closed forms know their exact reach).

Every tool point a chain can put lies within a ball: its centre is the shoulder (for a
first joint that is revolute in the standard convention, the point d1 up its axis, which
no joint moves) and its radius is the sum of the lengths the links and the tool add after
it (sqrt(a^2 + d^2) for each link, with a prismatic joint's largest extension); in
the modified convention the shoulder is Rx(alpha0) (a0, 0, d1). A target
farther from the centre than the radius is out of reach by at least the difference.

>>> from armkit.models import get
>>> from armkit.spatial import transl
>>> panda = get("panda")
>>> round(beyond_reach(panda, transl([3.0, 0.0, 0.333])), 3)
1.967
>>> beyond_reach(panda, panda.fk(panda.poses["ready"]))
0.0
"""
from __future__ import annotations

import math
from typing import TYPE_CHECKING, Any

import numpy as np

if TYPE_CHECKING:  # pragma: no cover
    from armkit.model.robot import Robot


def reach_ball(robot: Robot) -> tuple[np.ndarray, float]:
    """(centre (3,) in the world frame, radius m): every fk(q) position lies within it.

    The radius is inf when a prismatic joint has no finite limit."""
    links = robot.links
    centre = np.zeros(3)
    first = 0
    if links and links[0].revolute and robot.convention == "standard":
        centre[2] = links[0].d                   # Rz(theta1) Tz(d1): the shoulder is fixed
        radius = abs(links[0].a)
        first = 1
    elif links and links[0].revolute:            # Rx(alpha0) Tx(a0) Rz(theta1) Tz(d1)
        l0 = links[0]
        centre[:] = (l0.a, -math.sin(l0.alpha) * l0.d, math.cos(l0.alpha) * l0.d)
        radius = 0.0
        first = 1
    else:
        radius = 0.0
    for lk in links[first:]:
        if lk.revolute:
            d = abs(lk.d)
        else:
            lo, hi = lk.qlim
            d = max(abs(lo + lk.d + lk.offset), abs(hi + lk.d + lk.offset))
        radius += math.hypot(lk.a, d)
    radius += float(np.linalg.norm(robot.tool[:3, 3]))
    base = np.asarray(robot.base, dtype=np.float64)
    return base[:3, :3] @ centre + base[:3, 3], radius


def beyond_reach(robot: Robot, T: object) -> Any:
    """Metres by which the position of T lies outside :func:`reach_ball`: a lower bound on
    its distance from the reachable set, 0.0 when it is within the ball (it may still be
    unreachable). A float for T (4, 4) or a point (3,); an array (N,) for T (N, 4, 4)."""
    a = np.asarray(T, dtype=np.float64)
    centre, radius = reach_ball(robot)
    if a.ndim == 3:
        out = np.linalg.norm(a[:, :3, 3] - centre, axis=1) - radius
        return np.maximum(out, 0.0)
    p = a[:3, 3] if a.shape == (4, 4) else a.reshape(3)
    d = float(np.linalg.norm(p - centre)) - radius
    return max(0.0, d)


__all__ = ["beyond_reach", "reach_ball"]

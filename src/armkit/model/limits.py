"""Joint speed and acceleration limits for motion, with armkit's documented defaults.

A robot built with :meth:`Robot.from_dh` (or read from a URDF) without ``qd_max`` /
``qdd_max`` keeps them infinite: the model records what it was given. Anything that has to
*move* the arm in time (the simulated controller, the teach pendant's play-back) needs
finite limits, and takes them from :func:`motion_limits`: the robot's own where it has
them, else these conservative defaults, which a run states once in its log and
``armkit show`` lists:

================  ==============  ===================
joint             speed           acceleration
================  ==============  ===================
revolute ("R")    1 rad/s         2 rad/s^2
prismatic ("P")   0.25 m/s        1 m/s^2
================  ==============  ===================

>>> from armkit import Robot
>>> arm = Robot.from_dh([{"joint": "R", "a": 0.5, "alpha": 0, "d": 0, "theta": 0},
...                      {"joint": "P", "a": 0, "alpha": 0, "theta": 0, "qlim": (0, 0.3)}])
>>> lim = motion_limits(arm)
>>> lim.qd_max.tolist(), lim.qdd_max.tolist(), lim.defaulted
([1.0, 0.25], [2.0, 1.0], (1, 2))
>>> print(lim.note())
J1, J2 have no speed/acceleration limits: using armkit's defaults (revolute 1 rad/s, 2 rad/s^2; prismatic 0.25 m/s, 1 m/s^2)
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:  # pragma: no cover
    from armkit.model.robot import Robot

#: default joint speed when a robot gives none: revolute rad/s, prismatic m/s
DEFAULT_QD_MAX = {"R": 1.0, "P": 0.25}
#: default joint acceleration when a robot gives none: revolute rad/s^2, prismatic m/s^2
DEFAULT_QDD_MAX = {"R": 2.0, "P": 1.0}


@dataclass(frozen=True)
class MotionLimits:
    """The limits motion uses: ``qd_max``, ``qdd_max`` (n,), and ``defaulted``, the 1-based
    joints that took a default for either."""

    qd_max: np.ndarray
    qdd_max: np.ndarray
    defaulted: tuple[int, ...]
    #: the 1-based joints that took the default speed / the default acceleration
    speed_defaulted: tuple[int, ...] | None = None
    accel_defaulted: tuple[int, ...] | None = None

    def note(self) -> str:
        """One line for a run log or ``armkit show`` ("" when no joint took a default). It
        names what was missing: a robot read from a URDF has speed limits but no
        acceleration limits.

        >>> import numpy as np
        >>> print(MotionLimits(np.ones(2), np.ones(2), (1, 2), (), (1, 2)).note())
        J1, J2 have no acceleration limits: using armkit's defaults (revolute 2 rad/s^2; prismatic 1 m/s^2)
        """
        if not self.defaulted:
            return ""
        js = ", ".join(f"J{j}" for j in self.defaulted)
        r, p = DEFAULT_QD_MAX, DEFAULT_QDD_MAX
        speed = self.defaulted if self.speed_defaulted is None else self.speed_defaulted
        accel = self.defaulted if self.accel_defaulted is None else self.accel_defaulted
        if set(speed) == set(self.defaulted) and set(accel) == set(self.defaulted):
            return (f"{js} {'has' if len(self.defaulted) == 1 else 'have'} no "
                    f"speed/acceleration limits: using armkit's defaults (revolute "
                    f"{r['R']:g} rad/s, {p['R']:g} rad/s^2; prismatic {r['P']:g} m/s, "
                    f"{p['P']:g} m/s^2)")
        parts = []
        for what, joints, unit_r, unit_p, table in (
                ("speed", speed, "rad/s", "m/s", r), ("acceleration", accel, "rad/s^2",
                                                       "m/s^2", p)):
            if joints:
                names = ", ".join(f"J{j}" for j in joints)
                parts.append(f"{names} {'has' if len(joints) == 1 else 'have'} no {what} "
                             f"limits: using armkit's defaults (revolute {table['R']:g} "
                             f"{unit_r}; prismatic {table['P']:g} {unit_p})")
        return "; ".join(parts)


def motion_limits(robot: Robot) -> MotionLimits:
    """The robot's joint speed and acceleration limits, each infinite one replaced by the
    default for its joint type (:data:`DEFAULT_QD_MAX`, :data:`DEFAULT_QDD_MAX`)."""
    types = robot.joint_types
    qd = np.array(robot.qd_max, dtype=np.float64)
    qdd = np.array(robot.qdd_max, dtype=np.float64)
    bad_v, bad_a = ~np.isfinite(qd), ~np.isfinite(qdd)
    for j, t in enumerate(types):
        if bad_v[j]:
            qd[j] = DEFAULT_QD_MAX[t]
        if bad_a[j]:
            qdd[j] = DEFAULT_QDD_MAX[t]
    qd.setflags(write=False)
    qdd.setflags(write=False)
    return MotionLimits(qd, qdd, tuple(int(j) + 1 for j in np.flatnonzero(bad_v | bad_a)),
                        tuple(int(j) + 1 for j in np.flatnonzero(bad_v)),
                        tuple(int(j) + 1 for j in np.flatnonzero(bad_a)))


__all__ = ["DEFAULT_QDD_MAX", "DEFAULT_QD_MAX", "MotionLimits", "motion_limits"]

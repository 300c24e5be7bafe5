"""Trajectory planning: polynomials, parabolic blends, S-curves, via points, synchronised
joints (the notes' lecture "Path and trajectory planning").

Every builder returns a :class:`Trajectory`; values are unit-agnostic (degrees in, degrees
out), time is in seconds from 0, and times outside ``[0, duration]`` clamp to the end states.

>>> from armkit import trajectory as tr
>>> tr.cubic(30.0, 75.0, 5.0)(2.0)[0].round(2).item()
45.84
"""
from __future__ import annotations

from armkit.trajectory._core import Peaks, Samples, Trajectory, concatenate
from armkit.trajectory.cartesian import (
                                         CartesianPlan,
                                         PlanFailure,
                                         PlanStatus,
                                         cartesian_arc,
                                         cartesian_line,
)
from armkit.trajectory.lspb import lspb, trapezoid, trapezoid_time
from armkit.trajectory.polynomial import cubic, cubic_time, quintic
from armkit.trajectory.scurve import scurve, scurve_time
from armkit.trajectory.via import heuristic_velocities, via

__all__ = [
                                         "CartesianPlan",
                                         "Peaks",
                                         "PlanFailure",
                                         "PlanStatus",
                                         "Samples",
                                         "Trajectory",
                                         "cartesian_arc",
                                         "cartesian_line",
                                         "concatenate",
                                         "cubic",
                                         "cubic_time",
                                         "heuristic_velocities",
                                         "lspb",
                                         "quintic",
                                         "scurve",
                                         "scurve_time",
                                         "trapezoid",
                                         "trapezoid_time",
                                         "via",
]

"""Performance metrics (Lecture 6 of the notes): work envelope, resolution, accuracy and
repeatability.

* formulas (:mod:`~armkit.metrics.resolution`): :func:`addressable_points`,
  :func:`control_resolution`, :func:`angular_resolution`, :func:`spatial_resolution`,
  :func:`accuracy_bound`, :func:`cylindrical_resolution`;
* encoders per joint (:mod:`~armkit.metrics.encoders`): :class:`Encoder`,
  :func:`resolution_table`, :func:`quantise`;
* tool-point resolution over the envelope (:mod:`~armkit.metrics.toolres`):
  :func:`resolution_at`, :func:`quantisation_bound`, :func:`tool_resolution`;
* the work envelope (:mod:`~armkit.metrics.envelope`): :func:`workspace`, and the closed-form
  envelopes of the basic arms (:mod:`~armkit.metrics.analytic`): :func:`analytic_envelope`,
  :func:`compare_envelope`;
* simulation (:mod:`~armkit.metrics.servo`): :func:`repeatability`,
  :func:`spatial_resolution_check`, :func:`addressable_grid`.

Lengths in metres, angles in radians, volumes in cubic metres.

>>> from armkit import metrics
>>> metrics.control_resolution(0.8, 12) * 1e3      # mm per count
0.1953125
"""
from __future__ import annotations

from armkit.metrics.analytic import (AnalyticEnvelope, EnvelopeComparison, analytic_envelope,
                                     compare_envelope)
from armkit.metrics.encoders import (Encoder, JointResolution, ResolutionTable, encoders_for,
                                     quantise, resolution_table)
from armkit.metrics.envelope import WorkspaceResult, workspace, wrist_point
from armkit.metrics.resolution import (CylindricalResolution, accuracy_bound,
                                       addressable_points, angular_resolution,
                                       control_resolution, cylindrical_resolution,
                                       spatial_resolution)
from armkit.metrics.servo import (AddressableGrid, RepeatabilityResult, SpatialResolutionCheck,
                                  addressable_grid, repeatability, spatial_resolution_check)
from armkit.metrics.toolres import (ToolResolution, quantisation_bound, resolution_at,
                                    tool_resolution)

__all__ = [
    "addressable_points", "control_resolution", "angular_resolution", "spatial_resolution",
    "accuracy_bound", "cylindrical_resolution", "CylindricalResolution",
    "Encoder", "JointResolution", "ResolutionTable", "encoders_for", "resolution_table",
    "quantise", "resolution_at", "quantisation_bound", "tool_resolution", "ToolResolution",
    "workspace", "WorkspaceResult", "wrist_point", "analytic_envelope", "AnalyticEnvelope",
    "compare_envelope", "EnvelopeComparison", "repeatability", "RepeatabilityResult",
    "spatial_resolution_check", "SpatialResolutionCheck", "addressable_grid",
    "AddressableGrid",
]

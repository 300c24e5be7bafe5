"""Robot dynamics: Newton-Euler, mass matrix, forward dynamics, simulation, Lagrange.

* :mod:`armkit.dynamics.rne`: ``inverse_dynamics``, ``mass_matrix``, ``gravity_torque``,
  ``coriolis``, ``forward_dynamics`` (batched, compiled);
* :mod:`armkit.dynamics.simulate`: ``simulate`` (fixed-step RK4 or adaptive) and the
  controllers in :mod:`armkit.dynamics.control`; :mod:`armkit.dynamics.friction`: the
  simulation's stiction (``Stiction``);
* :mod:`armkit.dynamics.gearbox`: the notes' one-link arm driven through a gearbox;
* :mod:`armkit.dynamics.lagrange`: equations of motion derived symbolically (sympy).

>>> from armkit.dynamics import inverse_dynamics
>>> from armkit.models import get
>>> inverse_dynamics(get("planar2"), [0, 0], [0, 0], [0, 0]).round(3)
array([19.62 ,  4.905])
"""
from __future__ import annotations

from armkit.dynamics._params import Payload
from armkit.dynamics.friction import Stiction
from armkit.dynamics.rne import (
    coriolis,
    forward_dynamics,
    gravity_torque,
    inverse_dynamics,
    mass_matrix,
)

__all__ = [
    "Payload",
    "Stiction",
    "coriolis",
    "forward_dynamics",
    "gravity_torque",
    "inverse_dynamics",
    "mass_matrix",
]

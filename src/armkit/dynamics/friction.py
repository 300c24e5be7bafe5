"""Stiction for the simulation: Karnopp's friction model in the state update.

:func:`armkit.dynamics.inverse_dynamics` and :func:`~armkit.dynamics.forward_dynamics` use
the robot's friction as a function of velocity: viscous ``G^2 B qd`` plus Coulomb
``|G| Tc[0]`` for qd > 0, ``|G| Tc[1]`` for qd < 0 and nothing at qd = 0. Integrated as it
is, that term chatters around zero velocity: each step overshoots zero, the sign flips,
and an arm "at rest" creeps (the PUMA's asymmetric Tc makes it creep one way) and even
gains energy. :func:`armkit.simulate` therefore gives every joint with Coulomb friction a
*mode* (Karnopp 1985):

* **slipping** (+1 or -1): the kinetic Coulomb torque of that direction acts, as above;
* **held** (0): qdd = 0, and friction supplies whatever torque holds the joint, as long as
  that torque stays within the breakaway range ``[breakaway |G| Tc[1], breakaway |G| Tc[0]]``.

A joint becomes a candidate to be held when its speed is within ``band`` or its velocity
crosses zero during a step (an *event*: the RK4 step is cut at the crossing, the adaptive
integrator locates it on its dense output). The candidates are held together; any whose
holding torque lies outside its breakaway range is released (it slips towards that
torque) and the rest are solved again. A joint that is held gets the plastic impulse that
stops it (its speed is set to zero, the other joints keep their momentum), which can only
remove kinetic energy. So an arm at rest where friction can hold it stays exactly at rest,
friction never adds energy, and the adaptive integrator sees a smooth right-hand side
between events (no tiny steps at the switches).

>>> s = Stiction()
>>> s.band, s.breakaway
(0.0001, 1.0)
>>> Stiction(band=-1.0)
Traceback (most recent call last):
...
armkit.errors.ParameterError: stiction band: expected a finite speed >= 0 (rad/s or m/s), got -1.0
"""
from __future__ import annotations

import math
from dataclasses import dataclass

from armkit.errors import ParameterError

#: the most sub-steps one RK4 step may be cut into at velocity zero crossings
MAX_EVENTS_PER_STEP = 16


@dataclass(frozen=True)
class Stiction:
    """Karnopp stiction parameters for :func:`armkit.simulate` (see the module text).

    Attributes
    ----------
    band : float
        A joint whose speed is at most this (rad/s or m/s) counts as at rest and may be
        held; default 1e-4. Zero crossings of the velocity are found as events whatever
        the band, so it only needs to catch joints that come to rest without crossing.
    breakaway : float
        Static friction as a multiple of the kinetic Coulomb friction ``|G| Tc`` (>= 1;
        default 1.0, the same level): a held joint breaks away when the torque needed to
        hold it exceeds ``breakaway |G| Tc`` of that direction.
    """

    band: float = 1e-4
    breakaway: float = 1.0

    def __post_init__(self) -> None:
        try:
            band, ratio = float(self.band), float(self.breakaway)
        except (TypeError, ValueError):
            raise ParameterError(f"stiction: expected band (rad/s) and breakaway (a ratio), "
                                 f"got {self.band!r}, {self.breakaway!r}") from None
        if not (math.isfinite(band) and band >= 0):
            raise ParameterError(f"stiction band: expected a finite speed >= 0 (rad/s or "
                                 f"m/s), got {band}")
        if not (math.isfinite(ratio) and ratio >= 1.0):
            raise ParameterError(f"stiction breakaway: expected a finite ratio >= 1 (static "
                                 f"over kinetic Coulomb friction), got {ratio}")
        object.__setattr__(self, "band", band)
        object.__setattr__(self, "breakaway", ratio)


def as_stiction(x: object) -> Stiction | None:
    """True -> the default :class:`Stiction`; False or None -> None; a Stiction as is.

    >>> as_stiction(True)
    Stiction(band=0.0001, breakaway=1.0)
    >>> as_stiction(None) is None
    True
    """
    if x is None or x is False:
        return None
    if x is True:
        return Stiction()
    if isinstance(x, Stiction):
        return x
    raise ParameterError(f"stiction: expected True, False, None or a Stiction record, got "
                         f"{x!r}")


__all__ = ["MAX_EVENTS_PER_STEP", "Stiction", "as_stiction"]

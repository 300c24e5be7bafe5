"""The simulated gripper: two fingers that open to a gap, close with a force, hold a part."""
from __future__ import annotations

from dataclasses import dataclass

from armkit.cell import GripperSpec


@dataclass(frozen=True)
class GripperState:
    """What the gripper is doing.

    Attributes
    ----------
    open : bool
        True when the fingers are (being) opened.
    gap_m : float
        Distance between the fingers (m): the part's width while holding one.
    force_n : float
        Grip force (N); 0 when open or relaxed.
    holding : str or None
        Name of the part held.
    relaxed : bool
        Both valves off (``RELAX``).
    tool_rpm : float
        Speed of a powered tool (``OPERATE TOOL``), 0 when off.
    """

    open: bool
    gap_m: float
    force_n: float
    holding: str | None
    relaxed: bool = False
    tool_rpm: float = 0.0


@dataclass(frozen=True)
class GripperAction:
    """A gripper action waiting for the start of the next motion (VAL's OPEN / CLOSE)."""

    close: bool
    gap: float | None = None
    force: float | None = None


class Gripper:
    """Mutable finger state owned by one controller (not shared).

    >>> g = Gripper(GripperSpec())
    >>> g.state().open, round(g.state().gap_m, 3)
    (True, 0.08)
    """

    def __init__(self, spec: GripperSpec) -> None:
        self.spec = spec
        self.is_open = True
        self.gap = spec.max_gap
        self.force = 0.0
        self.holding: str | None = None
        self.relaxed = False
        self.tool_rpm = 0.0
        self.pending: GripperAction | None = None

    def state(self) -> GripperState:
        """The current :class:`GripperState`."""
        return GripperState(self.is_open, float(self.gap), float(self.force), self.holding,
                            self.relaxed, float(self.tool_rpm))

    def set_open(self) -> None:
        """Fingers fully open, no force, nothing held."""
        self.is_open, self.gap, self.force, self.holding = True, self.spec.max_gap, 0.0, None
        self.relaxed = False

    def set_closed(self, gap: float, force: float, holding: str | None) -> None:
        """Fingers closed to ``gap`` (m) with ``force`` (N), holding ``holding``."""
        self.is_open, self.gap, self.force, self.holding = False, gap, force, holding
        self.relaxed = False


__all__ = ["Gripper", "GripperAction", "GripperState"]

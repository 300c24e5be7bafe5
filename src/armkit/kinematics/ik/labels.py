"""Configuration labels (VAL's names) and their parsing.

Canonical labels, in three opposite pairs:

* ``LEFTY`` / ``RIGHTY``: the shoulder (PUMA, Stanford, elbow arms, spherical arm); for
  SCARA the elbow, as SCARA practice names it.
* ``ABOVE`` / ``BELOW``: the elbow above or below the line from the shoulder to the wrist
  centre (elbow up / elbow down).
* ``FLIP`` / ``NOFLIP``: the wrist (the sign of the middle ZYZ angle, as in
  roboticstoolbox-python's ``ikine_a``).

Aliases accepted on input: ``LEFT``, ``RIGHT``, ``UP``, ``DOWN``, ``ELBOW_UP``,
``ELBOW_DOWN``, ``ELBOW-UP``, ``ELBOW-DOWN``; case is ignored.

>>> sorted(parse_config("lefty, above noflip"))
['ABOVE', 'LEFTY', 'NOFLIP']
>>> sorted(parse_config(["RIGHTY", "down"]))
['BELOW', 'RIGHTY']
>>> parse_config(None)
frozenset()
"""
from __future__ import annotations

import re
from collections.abc import Iterable

from armkit.errors import ParameterError, UnknownNameError

#: every canonical label, shoulder, elbow, wrist: the order labels are written in
LABELS = ("LEFTY", "RIGHTY", "ABOVE", "BELOW", "FLIP", "NOFLIP")
#: the three opposite pairs (shoulder, elbow, wrist)
PAIRS = (("LEFTY", "RIGHTY"), ("ABOVE", "BELOW"), ("FLIP", "NOFLIP"))
#: label -> index of its pair in :data:`PAIRS` (0 shoulder, 1 elbow, 2 wrist)
GROUP = {label: i for i, pair in enumerate(PAIRS) for label in pair}
OPPOSITE = {"LEFTY": "RIGHTY", "RIGHTY": "LEFTY", "ABOVE": "BELOW", "BELOW": "ABOVE",
            "FLIP": "NOFLIP", "NOFLIP": "FLIP"}
ALIASES = {"LEFT": "LEFTY", "RIGHT": "RIGHTY", "UP": "ABOVE", "DOWN": "BELOW",
           "ELBOW_UP": "ABOVE", "ELBOW_DOWN": "BELOW", "ELBOW-UP": "ABOVE",
           "ELBOW-DOWN": "BELOW", "NO_FLIP": "NOFLIP", "NO-FLIP": "NOFLIP"}


def parse_config(config: object) -> frozenset[str]:
    """Labels from a string (separated by spaces, commas, ``+`` or ``|``) or a collection.

    Raises
    ------
    UnknownNameError
        For a label that is not known (the message lists the known ones).
    ParameterError
        For a pair of opposite labels (``LEFTY`` with ``RIGHTY``) or a wrong type.

    >>> parse_config("LEFTY RIGHTY")
    Traceback (most recent call last):
    ...
    armkit.errors.ParameterError: config names both LEFTY and RIGHTY; give at most one of each pair
    """
    if config is None:
        return frozenset()
    if isinstance(config, str):
        words: Iterable[object] = [w for w in re.split(r"[\s,+|]+", config.strip()) if w]
    elif isinstance(config, (list, tuple, set, frozenset)):
        words = config
    else:
        raise ParameterError(f"config: expected a string like 'LEFTY ABOVE NOFLIP' or a "
                             f"collection of labels, got {type(config).__name__}")
    out = set()
    for w in words:
        if not isinstance(w, str):
            raise ParameterError(f"config: labels must be strings, got {w!r}")
        u = w.strip().upper()
        u = ALIASES.get(u, u)
        if u not in LABELS:
            raise UnknownNameError(f"unknown configuration label {w!r}; known labels: "
                                   f"{', '.join(LABELS)} (aliases: "
                                   f"{', '.join(sorted(ALIASES))})")
        out.add(u)
    for a in ("LEFTY", "ABOVE", "FLIP"):
        if a in out and OPPOSITE[a] in out:
            raise ParameterError(f"config names both {a} and {OPPOSITE[a]}; give at most one "
                                 f"of each pair")
    return frozenset(out)


def ordered(labels: Iterable[str]) -> list[str]:
    """Labels in the order they are written: shoulder, elbow, wrist (:data:`LABELS`), then
    any other names sorted.

    >>> ordered({"NOFLIP", "ABOVE", "RIGHTY"})
    ['RIGHTY', 'ABOVE', 'NOFLIP']
    """
    return sorted(labels, key=lambda c: (LABELS.index(c) if c in LABELS else len(LABELS), c))


__all__ = ["GROUP", "LABELS", "OPPOSITE", "PAIRS", "ordered", "parse_config"]

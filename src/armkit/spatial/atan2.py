"""The two-argument arctangent, and how it reads against the notes.

armkit uses the standard ``atan2(y, x)`` (numpy's ``arctan2``), the angle of the point
(x, y) in (-pi, pi]. **The course notes write it the other way round**: their table defines
``Atan2(M, N)`` with M the x-axis argument and N the y-axis argument, so the notes'
``Atan2(x_c, y_c)`` is armkit's ``atan2(y_c, x_c)``. Every formula from the notes is
transcribed in armkit with the arguments swapped accordingly; the notes' table is
reproduced by :func:`notes_atan2` for teaching.

>>> import numpy as np
>>> float(notes_atan2(0.0, 1.0)) == np.pi / 2   # M = x = 0, N = y = 1
True
"""
from __future__ import annotations

import numpy as np

from armkit.errors import ParameterError
from armkit.spatial._check import as_angles


def notes_atan2(M: object, N: object) -> np.ndarray:
    """The notes' ``Atan2(M, N)``, M on the x axis, N on the y axis: ``arctan2(N, M)``.

    Follows the notes' case table: tan^-1(N/M) for M > 0; pi + tan^-1(N/M) for N >= 0,
    M < 0; -pi + tan^-1(N/M) for N < 0, M < 0; +-pi/2 for M = 0; undefined at M = N = 0
    (raises ``ParameterError``).

    >>> round(float(notes_atan2(-1.0, 0.0)), 6)       # N >= 0, M < 0 -> pi
    3.141593
    >>> notes_atan2([1.0, -1.0], [1.0, -1.0]).round(6)
    array([ 0.785398, -2.356194])
    """
    m = as_angles(M, "M")
    n = as_angles(N, "N")
    if np.any((m == 0) & (n == 0)):
        raise ParameterError("Atan2(M, N) is undefined at M = N = 0 (the point is the origin)")
    return np.asarray(np.arctan2(n, m))

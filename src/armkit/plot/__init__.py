"""Plotting (matplotlib, imported only when a function here is called; headless-safe).

Sub-modules own one kind of figure each: ``armkit.plot.trajectory`` (joint profiles and
end-effector paths), ``armkit.plot.robot`` (stick figures), ``armkit.plot.metrics``
(envelopes, repeatability), ...
"""
from __future__ import annotations


def figure(*args: object, **kwargs: object) -> object:
    """A new matplotlib figure, using the Agg backend when no display is available."""
    import os

    import matplotlib

    if not os.environ.get("DISPLAY") and matplotlib.get_backend().lower() not in ("agg",):
        try:
            matplotlib.use("Agg")
        except Exception:  # pragma: no cover
            pass
    import matplotlib.pyplot as plt

    return plt.figure(*args, **kwargs)  # type: ignore[arg-type]

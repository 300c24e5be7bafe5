"""``python -m armkit ...``: the same as the ``armkit`` console script (for a checkout or a
virtual environment whose ``bin`` is not on PATH)."""
from __future__ import annotations

from armkit.cli import console_main

if __name__ == "__main__":  # pragma: no cover - run by python -m armkit
    console_main()

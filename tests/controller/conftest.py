"""Fixtures for the controller tests."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from armkit.models import get

EXAMPLES = Path(__file__).resolve().parents[2] / "examples" / "cells"


@pytest.fixture(scope="session")
def puma():
    return get("puma560")


@pytest.fixture(scope="session")
def planar():
    return get("planar2")


def _down(x_mm: float, y_mm: float, z_mm: float) -> np.ndarray:
    """Tool-down pose (o, a, t = 0, 180, 0) at a position in mm."""
    from armkit.spatial import zyz2tr

    return zyz2tr(np.radians([0.0, 180.0, 0.0]), np.array([x_mm, y_mm, z_mm]) * 1e-3)


@pytest.fixture(scope="session")
def down():
    return _down


@pytest.fixture(scope="session")
def examples():
    return EXAMPLES

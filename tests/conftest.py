"""Shared test configuration: a deterministic Hypothesis profile, data paths."""
from __future__ import annotations

import json
import os
import tempfile
from pathlib import Path

import pytest
from hypothesis import settings

settings.register_profile("armkit", derandomize=True, deadline=None, max_examples=60)
settings.load_profile("armkit")

DATA = Path(__file__).parent / "data"

# the VAL monitor's readline history goes to a scratch file, never to the real home
# directory (inherited by the CLI subprocesses the tests start)
os.environ["ARMKIT_VAL_HISTORY"] = os.path.join(tempfile.mkdtemp(prefix="armkit-tests-"),
                                                "val_history")


def load_data(name: str) -> dict:
    """Read a JSON reference file from tests/data."""
    with open(DATA / name) as fh:
        return json.load(fh)


@pytest.fixture
def data():
    return load_data


def pytest_configure(config):
    config.addinivalue_line("markers", "soak: long fuzzing/soak runs (make soak)")
    config.addinivalue_line("markers", "slow: slower tests")


def pytest_collection_modifyitems(config, items):
    if os.environ.get("ARMKIT_SOAK"):
        return
    skip = pytest.mark.skip(reason="soak test: run with make soak")
    for item in items:
        if "soak" in item.keywords:
            item.add_marker(skip)

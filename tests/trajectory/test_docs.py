"""The examples in docs/trajectory.md run and print what the page says."""
from __future__ import annotations

import doctest
from pathlib import Path

import pytest

DOC = Path(__file__).resolve().parents[2] / "docs" / "trajectory.md"


@pytest.mark.skipif(not DOC.exists(), reason="docs/trajectory.md not present")
def test_docs_trajectory_examples():
    flags = doctest.NORMALIZE_WHITESPACE | doctest.ELLIPSIS
    failed, tried = doctest.testfile(str(DOC), module_relative=False, optionflags=flags)
    assert tried > 20 and failed == 0

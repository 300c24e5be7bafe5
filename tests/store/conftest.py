import os

import pytest

from armkit import store


@pytest.fixture
def cell_path(tmp_path):
    return os.fspath(tmp_path / "cell.db")


@pytest.fixture
def cell(cell_path):
    c = store.open(cell_path)
    c.set_robot("puma560")
    yield c
    c.close()

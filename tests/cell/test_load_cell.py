"""armkit.cell.load_cell: one loader for every cell source, giving the same SI record."""
from __future__ import annotations

import os
import pickle
from pathlib import Path

import numpy as np
import pytest

import armkit.val
from armkit import store
from armkit.cell import Cell, CellPath, is_store_path, load_cell, resolve_robot
from armkit.errors import CellError
from armkit.models import get

EX = Path(__file__).resolve().parents[2] / "examples" / "cells"
PAL = EX / "palletise.yaml"


def _same(a: Cell, b: Cell) -> None:
    assert a.to_dict() == b.to_dict()
    for k, loc in a.locations.items():
        np.testing.assert_allclose(loc.value, b.locations[k].value, atol=1e-12)


@pytest.fixture()
def sources(tmp_path):
    db = os.fspath(tmp_path / "c.db")
    with store.import_cell(PAL, db) as st:
        st.export(tmp_path / "out")
    return {"yaml path": PAL, "yaml str": os.fspath(PAL), "yaml text": PAL.read_text(),
            "store path": db, "folder": os.fspath(tmp_path / "out")}


def test_every_source_gives_the_same_cell(sources):
    want = load_cell(PAL)
    for src in sources.values():
        _same(load_cell(src), want)
    with store.open(sources["store path"], create=False) as st:
        got = load_cell(st)
        assert isinstance(st.to_cell(), Cell)
    _same(got, want)
    _same(load_cell(want.to_dict()), want)
    assert load_cell(want) is want


def test_a_store_gives_its_paths_and_robot(tmp_path):
    db = os.fspath(tmp_path / "c.db")
    with store.open(db) as st:
        st.set_robot("planar2")
        st.save_location("#A", joints=[0.1, 0.2])
        st.save_location("#B", joints=[0.3, 0.4])
        st.save_path("AB", ["#A", "#B"])
    assert is_store_path(db) and not is_store_path(os.fspath(PAL))
    cell = load_cell(db)
    assert cell.paths == (CellPath("AB", ("#A", "#B")),)
    assert cell.robot == "planar2" and resolve_robot(None, cell) == get("planar2")
    assert resolve_robot("scara", cell).name == "scara"
    r = armkit.val.run("MOVE AB", cell=cell)            # the session takes the loaded Cell
    assert r.ok, r.error
    np.testing.assert_allclose(r.q, [0.3, 0.4], atol=1e-9)


def test_room_for_obstacles_and_pickles():
    cell = load_cell(PAL)
    assert cell.obstacles == () and cell.paths == () and cell.robot_model is None
    again = pickle.loads(pickle.dumps(cell))
    _same(again, cell)


def test_bad_sources_name_the_cause(tmp_path):
    with pytest.raises(CellError, match="exported cell"):
        load_cell(os.fspath(tmp_path))                  # a folder without cell.yaml
    with pytest.raises(CellError, match="got int"):
        load_cell(42)
    with pytest.raises(CellError, match="cannot read cell file"):
        load_cell(tmp_path / "missing.yaml")

"""A cell is opened once per command: ``armkit run PROG --cell C --animate OUT`` calls the one
cell loader (:func:`armkit.cell.load_cell`) exactly once, builds one Cell record, and opens a
SQLite cell once; the session, the controller and the plots take the loaded Cell."""
from __future__ import annotations

import os
from pathlib import Path

import pytest

import armkit.cell
from armkit import store
from armkit.cell import Cell
from armkit.cli import main

EX = Path(__file__).resolve().parents[2] / "examples"
PROG = os.fspath(EX / "val" / "palletise.val")
CELL = os.fspath(EX / "cells" / "palletise.yaml")


@pytest.fixture()
def counts(monkeypatch):
    """Counters of the loader's calls, of Cell records built and of stores opened."""
    n = {"load_cell": 0, "Cell": 0, "store.open": 0}
    loader, init, opener = armkit.cell.load_cell, Cell.__init__, store.CellStore.__init__

    def counting_loader(source):
        n["load_cell"] += 1
        return loader(source)

    def counting_init(self, *a, **kw):
        n["Cell"] += 1
        init(self, *a, **kw)

    def counting_open(self, *a, **kw):
        n["store.open"] += 1
        opener(self, *a, **kw)

    monkeypatch.setattr(armkit.cell, "load_cell", counting_loader)
    monkeypatch.setattr(Cell, "__init__", counting_init)
    monkeypatch.setattr(store.CellStore, "__init__", counting_open)
    return n


def test_run_animate_opens_a_yaml_cell_once(tmp_path, counts, capsys):
    out = tmp_path / "out.gif"
    code = main(["run", PROG, "--cell", CELL, "--animate", os.fspath(out)])
    assert code == 0, capsys.readouterr().err
    assert out.is_file()
    assert counts == {"load_cell": 1, "Cell": 1, "store.open": 0}


def test_run_animate_opens_a_store_once(tmp_path, counts, capsys):
    db = os.fspath(tmp_path / "pal.db")
    store.import_cell(CELL, db).close()
    counts.update({"Cell": 0, "store.open": 0})
    out = tmp_path / "out.gif"
    code = main(["run", PROG, "--cell", db, "--animate", os.fspath(out), "--json"])
    cap = capsys.readouterr()
    assert code == 0, cap.err
    assert '"run_id": 1' in cap.out                    # the run was saved in the cell
    assert out.is_file()
    assert counts == {"load_cell": 1, "Cell": 1, "store.open": 1}

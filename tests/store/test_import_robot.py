"""Importing a cell never silently changes the cell's robot."""
from __future__ import annotations

import pytest

from armkit import store
from armkit.cli import main
from armkit.errors import CellError


def _desc(tmp_path, robot):
    p = tmp_path / f"{robot}.yaml"
    p.write_text(f"armkit_cell: 1\nrobot: {robot}\nlocations:\n  P: [500, 0, 300, 0, 180, 0]\n")
    return p


def test_an_import_naming_another_robot_is_refused(tmp_path):
    db = tmp_path / "c.db"
    with store.open(db) as c:
        c.set_robot("puma560")
    with pytest.raises(CellError, match="cell's robot is 'puma560'.*take-robot"):
        store.import_cell(_desc(tmp_path, "stanford"), db).close()
    with store.open(db) as c:
        assert c.robot_name == "puma560" and not c.has_location("P")   # nothing imported
    with store.import_cell(_desc(tmp_path, "stanford"), db, take_robot=True) as c:
        assert c.robot_name == "stanford" and c.has_location("P")


def test_the_same_robot_and_an_empty_cell_import_as_before(tmp_path):
    db = tmp_path / "c.db"
    with store.import_cell(_desc(tmp_path, "puma560"), db) as c:
        assert c.robot_name == "puma560"
    with store.import_cell(_desc(tmp_path, "puma560"), db, replace=True) as c:
        assert c.robot_name == "puma560"


def test_cli_flag(tmp_path, capsys):
    db = tmp_path / "c.db"
    with store.open(db) as c:
        c.set_robot("puma560")
    src = str(_desc(tmp_path, "stanford"))
    assert main(["cell", "import", src, "--cell", str(db)]) == 2
    assert "--take-robot" in capsys.readouterr().err
    assert main(["cell", "import", src, "--cell", str(db), "--take-robot"]) == 0


@pytest.mark.parametrize("bad", [None, 3, ["a.db"]])
def test_open_needs_a_path(bad):
    from armkit.errors import ParameterError

    with pytest.raises(ParameterError, match="path"):
        store.open(bad)

"""Cell files: every unknown key at every level is refused with its path and the nearest
valid name; a file that is not text, or not valid YAML, is one CellError line."""
from __future__ import annotations

from pathlib import Path

import pytest

from armkit.cell import load_cell
from armkit.cli import main
from armkit.errors import CellError

ROOT = Path(__file__).resolve().parents[2]
PNP = str(ROOT / "examples" / "val" / "pick_and_place.val")

CASES = [
    ({"locatoins": {}}, "locatoins: unknown key (did you mean 'locations'?)"),
    ({"units": {"lenght": "mm"}}, "units.lenght: unknown key (did you mean 'length'?)"),
    ({"gripper": {"close_signl": 6}},
     "gripper.close_signl: unknown key (did you mean 'close_signal'?)"),
    ({"locations": {"P": {"trans": [1, 2, 3], "config": "LEFTY"}}},
     "locations.P.config: unknown key"),
    ({"locations": {"P": [500, 0, 300]}, "parts": [{"name": "a", "at": "P", "sise": [1, 1, 1]}]},
     "parts[0].sise: unknown key (did you mean 'size'?)"),
    ({"locations": {"P": [500, 0, 300]},
      "parts": [{"name": "a", "at": "P", "arrive": {"att": 1}}]},
     "parts[0].arrive.att: unknown key (did you mean 'at'?)"),
    ({"locations": {"P": [500, 0, 300]}, "feeders": [{"at": "P", "cout": 3}]},
     "feeders[0].cout: unknown key (did you mean 'count'?)"),
    ({"inputs": {3: {"follows": 2, "dealy": 0.1}}},
     "inputs.3.dealy: unknown key (did you mean 'delay'?)"),
    ({"inputs": {3: {"events": [{"at": 1, "onn": True}]}}},
     "inputs.3.events[0].onn: unknown key (did you mean 'on'?)"),
    ({"inputs": {3: {"events": [], "inital": True}}},
     "inputs.3.inital: unknown key (did you mean 'initial'?)"),
    ({"force": {"holes": [{"at": [0, 0, 0], "diameter": 5, "dept": 3}]}},
     "force.holes[0].dept: unknown key (did you mean 'depth'?)"),
    ({"force": {"surfaces": [{"at": [0, 0, 0], "size": [1, 1, 1], "colour": "red"}]}},
     "force.surfaces[0].colour: unknown key"),
]


@pytest.mark.parametrize("raw,message", CASES, ids=[c[1].split(":")[0] for c in CASES])
def test_unknown_keys_are_refused_at_every_level(raw, message):
    with pytest.raises(CellError) as e:
        load_cell(raw)
    assert message in str(e.value)


def test_the_known_keys_still_load():
    load_cell({"inputs": {3: {"events": [{"at": 1, "on": True}], "initial": False},
                          4: {"follows": 2, "delay": 0.1, "invert": True}},
               "gripper": {"open_signal": 5, "close_signal": 6, "max_gap": 80}})


@pytest.mark.parametrize("argv", [["run", PNP, "--cell"], ["val", "--no-history", "--cell"]])
def test_a_binary_cell_file_is_one_error_line(argv, tmp_path, capsys):
    cell = tmp_path / "cell.yaml"
    cell.write_bytes(b"\x89PNG\r\n\x1a\n\x00\xff\xfe binary")
    assert main([*argv, str(cell)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "cell.yaml" in err and "Traceback" not in err


def test_a_yaml_syntax_error_names_file_line_and_column(tmp_path, capsys):
    cell = tmp_path / "bad.yaml"
    cell.write_text("locations:\n  P: [500, 0, 300\n  Q: [1, 2, 3]\n")
    with pytest.raises(CellError) as e:
        load_cell(str(cell))
    msg = str(e.value)
    assert "bad.yaml" in msg and "line 3, column" in msg and "\n" not in msg
    assert main(["run", PNP, "--cell", str(cell)]) == 2
    assert capsys.readouterr().err.count("\n") == 1

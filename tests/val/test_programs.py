"""The example programs against their cells: final part positions, signals, times."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import armkit.val
from armkit.spatial import zyz2tr

ROOT = Path(__file__).resolve().parents[2]
EX = ROOT / "examples"
DOWN = np.array([0.0, np.pi, 0.0])


def run_example(name: str, **kw: object) -> armkit.val.RunResult:
    return armkit.val.run(EX / "val" / f"{name}.val", cell=EX / "cells" / f"{name}.yaml",
                          **kw)  # type: ignore[arg-type]


def test_pick_and_place_puts_the_part_on_the_pallet() -> None:
    r = run_example("pick_and_place").raise_if_failed()
    w = r.parts["widget"]
    assert not w.held and w.location == "DROP"
    assert np.allclose(w.pose[:3, 3], [0.65, 0.1, 0.4], atol=1e-6)
    assert r.gripper.open and r.gripper.holding is None
    assert r.outputs[5] and r.outputs[6]            # SIGNAL 5 (open) and 6 (close) were used
    assert np.allclose(r.pose, zyz2tr(DOWN, [0.65, 0.1, 0.45]), atol=1e-9)  # back above
    # the WAIT 12 held the arm at INTER until the part arrived at t = 2 s
    picks = [e for e in r.log if e.message.startswith("picked widget")]
    assert len(picks) == 1 and picks[0].time >= 2.0
    assert picks[0].line == 12 and picks[0].instruction == "SIGNAL 6"


def test_pick_and_place_as_printed_leaves_the_part_at_the_chute() -> None:
    src = (EX / "val" / "pick_and_place.val").read_text()
    printed = "\n".join(ln for ln in src.splitlines() if ln.strip() != "MOVE PALLET")
    r = armkit.val.run(printed, cell=EX / "cells" / "pick_and_place.yaml").raise_if_failed()
    w = r.parts["widget"]
    assert not w.held and w.location != "DROP"
    assert np.allclose(w.pose[:3, 3], [0.25, -0.6, 0.45], atol=1e-6)   # 50 mm under INTER


def test_chute_to_box_drops_the_part_in_the_box() -> None:
    r = run_example("chute_to_box").raise_if_failed()
    w = r.parts["widget"]
    assert w.location == "BOX" and not w.held
    assert np.allclose(w.pose[:3, 3], [0.6, 0.25, 0.35], atol=1e-6)
    assert np.allclose(r.pose[:3, 3], [0.6, 0.25, 0.425], atol=1e-6)   # DEPART 75
    assert r.time > 1.0


def test_palletise_fills_the_pallet_row_by_row() -> None:
    r = run_example("palletise").raise_if_failed()
    assert r.outputs[7] is True and r.variables["COUNT"] == 12
    assert r.typed[-1][2] == "pallet full: 12 parts"
    corner = np.array([0.52, -0.12, 0.4])
    for k in range(12):
        row, col = divmod(k, 3)
        p = r.parts[f"box-{k + 1}"]
        assert not p.held
        assert np.allclose(p.pose[:3, 3], corner + [0.06 * col, 0.08 * row, 0], atol=1e-6), k
    # output 7 came on only at the end
    on7 = [e for e in r.log if e.message == "output 7 on"]
    assert len(on7) == 1 and on7[0].time == pytest.approx(r.time)


def test_palletise_without_enough_parts_times_out_with_the_result_so_far() -> None:
    cell = (EX / "cells" / "palletise.yaml").read_text().replace("count: 12", "count: 5")
    src = (EX / "val" / "palletise.val").read_text()
    r = armkit.val.run(src, cell=cell.replace("wait_timeout: 60", "wait_timeout: 5"))
    assert not r.ok and r.error.kind == "timeout"
    assert r.error.line == 14 and "input 12" in r.error.reason
    placed = [p for p in r.parts.values() if p.location is not None or not p.held]
    assert len(placed) == 5 and not r.outputs.get(7, False)


def test_a_second_program_in_the_file_can_be_chosen() -> None:
    src = ".PROGRAM A\nX = 1\n.END\n.PROGRAM B\nX = 2\n.END"
    assert armkit.val.run(src).variables["X"] == 1
    assert armkit.val.run(src, program="b").variables["X"] == 2


def test_cell_from_a_work_cell_store(tmp_path: Path) -> None:
    from armkit import store

    path = tmp_path / "cell.db"
    with store.open(path) as st:
        st.save_location("P1", trans=[0.5, 0.1, 0.4, 0.0, np.pi, 0.0])
        r = armkit.val.run("MOVE P1", cell=st).raise_if_failed()
    assert np.allclose(r.pose[:3, 3], [0.5, 0.1, 0.4], atol=1e-9)
    r = armkit.val.run("APPRO P1, 100", cell=str(path)).raise_if_failed()
    assert np.allclose(r.pose[:3, 3], [0.5, 0.1, 0.5], atol=1e-9)

"""Every figure script in examples/ runs and writes real pictures (size, not blank)."""
from __future__ import annotations

import runpy
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "plot"))
from _images import assert_picture

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"

SCRIPTS = {
    "fig_5_04_to_5_06_two_link_paths.py": ["fig_5_04_to_5_06_two_link_paths.png"],
    "fig_5_07_to_5_11_profiles.py": ["fig_5_07_example_5_1.png", "fig_5_08_example_5_2.png",
                                     "fig_5_09_example_5_3.png", "fig_5_10_lspb_scheme.png",
                                     "fig_5_11_example_5_4.png"],
    "fig_6_02_repeatability.py": ["fig_6_02_repeatability.png"],
    "fig_6_05_resolution_grid.py": ["fig_6_05_resolution_grid.png"],
    "fig_11_01_planar_two_solutions.py": ["fig_11_01_planar_two_solutions.png"],
    "fig_11_10_puma_four_solutions.py": ["fig_11_10_puma_four_solutions.png"],
    "fig_zoo_gallery.py": ["fig_zoo_gallery.png"],
    "fig_cylindrical_envelope.py": ["fig_6_04a_cylindrical_envelope.png",
                                    "fig_6_04b_cylindrical_sweep.png",
                                    "fig_6_04c_cylindrical_robot.png"],
}

#: the notes' numbers each script must print
PRINTS = {
    "fig_5_04_to_5_06_two_link_paths.py": ["alpha at 4.0 deg/s, beta at 10.0 deg/s"],
    "fig_5_07_to_5_11_profiles.py": ["theta(1..4) = [34.68, 45.84, 59.16, 70.32]",
                                     "[75.0, 0.0, 10.0, -2.222]", "peak acceleration 8.70",
                                     "t_b = 1 s"],
    "fig_6_05_resolution_grid.py": ["best accuracy R_t / 2 = 0.125 m"],
    "fig_11_01_planar_two_solutions.py": ["elbow up (ABOVE): q = [78.28", "elbow down (BELOW)",
                                          "(1.200, 0.900) m: 2 solutions",
                                          "(1.879, 0.686) m: 1 solution",
                                          "(-1.400, 1.700) m: 0 solutions"],
    "fig_cylindrical_envelope.py": ["(cylinder shell)", "outside the shell: 0"],
}


def test_every_figure_script_is_listed():
    found = {p.name for p in EXAMPLES.glob("fig_*.py")}
    assert found == set(SCRIPTS)


@pytest.mark.parametrize("script", sorted(SCRIPTS))
def test_script_writes_its_figures(script, tmp_path, capsys):
    import matplotlib.pyplot as plt

    main = runpy.run_path(str(EXAMPLES / script), run_name="armkit_example")["main"]
    assert main(["--out", str(tmp_path / "figs")]) == 0
    plt.close("all")
    printed = capsys.readouterr().out
    for name in SCRIPTS[script]:
        assert_picture(tmp_path / "figs" / name)
        assert f"wrote {tmp_path / 'figs' / name}" in printed
    assert sorted(p.name for p in (tmp_path / "figs").iterdir()) == sorted(SCRIPTS[script])
    for fragment in PRINTS.get(script, []):
        assert fragment in printed, fragment
    if script == "fig_11_10_puma_four_solutions.py":
        for arm in ("LEFTY ABOVE", "LEFTY BELOW", "RIGHTY ABOVE", "RIGHTY BELOW"):
            line = next(ln for ln in printed.splitlines() if ln.startswith(arm))
            assert "(SOLVED)" in line and float(line.rsplit("= ", 1)[1]) < 1e-9


def test_pick_and_place_animation_script(tmp_path, capsys):
    from PIL import Image

    main = runpy.run_path(str(EXAMPLES / "anim_pick_and_place.py"),
                          run_name="armkit_example")["main"]
    assert main(["--out", str(tmp_path), "--max-frames", "10"]) == 0
    out = capsys.readouterr().out
    assert "part widget: DROP" in out and "10 frames" in out
    gif = tmp_path / "pick_and_place.gif"
    with Image.open(gif) as im:
        assert im.n_frames == 10 and im.size[0] >= 300

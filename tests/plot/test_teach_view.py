"""The teach view, headless: sliders move the arm and the printed pose."""
from __future__ import annotations

import numpy as np
import pytest

from armkit.errors import ParameterError
from armkit.models import get
from armkit.plot.teach_view import TeachView, pose_text, teach_view


def test_moving_a_slider_moves_the_arm_and_the_pose_text():
    r = get("puma560")
    seen = []
    v = TeachView(r, on_change=seen.append)
    before = v.text.get_text()
    line_before = np.column_stack(v.drawing.links.get_data_3d()).copy()
    v.sliders[1].set_val(45.0)                     # degrees
    assert v.q[1] == pytest.approx(np.radians(45.0))
    after = v.text.get_text()
    assert after != before
    T = r.fk(v.q)
    x, y, z = T[:3, 3] * 1e3
    assert after.splitlines()[0] == f"x = {x:.1f}  y = {y:.1f}  z = {z:.1f} mm"
    assert not np.allclose(np.column_stack(v.drawing.links.get_data_3d()), line_before)
    np.testing.assert_allclose(seen[-1], v.q)
    np.testing.assert_allclose(v.pose(), T)


def test_prismatic_sliders_are_in_mm_and_span_the_limits():
    r = get("cylindrical3")
    v = TeachView(r)
    s = v.sliders[1]
    assert (s.valmin, s.valmax) == pytest.approx((r.qlim[1, 0] * 1e3, r.qlim[1, 1] * 1e3))
    v.set_joint(1, 700.0)
    assert v.q[1] == pytest.approx(0.7)
    assert "z = 1200.0 mm" in v.text.get_text()      # d1 + d2 = 0.5 + 0.7 m


def test_set_q_and_bad_index():
    v = teach_view("planar2", show=False)
    v.set_q([np.pi / 2, 0.0])
    assert v.text.get_text().startswith("x = 0.0  y = 2000.0")
    with pytest.raises(ParameterError):
        v.set_joint(5, 1.0)


def test_pose_text_names_the_configuration():
    r = get("puma560")
    assert pose_text(r, r.pose("ready")).splitlines()[2].endswith("RIGHTY ABOVE NOFLIP")

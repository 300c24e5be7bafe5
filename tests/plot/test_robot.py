"""Robot drawings: geometry of the stick figure, frames, gripper, planar arm, overlays."""
from __future__ import annotations

import numpy as np
import pytest
from _images import assert_picture

from armkit.errors import ParameterError, ShapeError
from armkit.metrics import workspace
from armkit.models import get
from armkit.plot.robot import (
    draw_planar,
    draw_robot,
    gripper_gap,
    overlay_workspace,
    plot_planar,
    plot_robot,
    robot_bounds,
    robot_scale,
)

Q_PUMA = np.radians([20.0, 45.0, -160.0, 10.0, 40.0, 30.0])


def _line(d):
    return np.column_stack(d.links.get_data_3d())


def test_stick_figure_passes_through_every_link_frame_and_ends_at_the_tool():
    r = get("puma560")
    d = draw_robot(r, Q_PUMA)
    P = _line(d)
    F = r.link_poses(Q_PUMA)
    assert P.shape == (2 * r.n + 2, 3)
    np.testing.assert_allclose(P[0::2][: r.n + 1], F[:, :3, 3], atol=1e-12)
    np.testing.assert_allclose(P[-1], r.fk(Q_PUMA)[:3, 3], atol=1e-12)


def test_standard_dh_knee_is_d_along_the_previous_z():
    r = get("puma560")
    P = _line(draw_robot(r, Q_PUMA))
    F = r.link_poses(Q_PUMA)
    for i, lk in enumerate(r.links, 1):
        d = lk.d if lk.joint == "R" else Q_PUMA[i - 1] + lk.offset
        np.testing.assert_allclose(P[2 * i - 1], F[i - 1, :3, 3] + d * F[i - 1, :3, 2],
                                   atol=1e-12)
    # PUMA's first knee is the top of the pedestal, d1 above the base
    assert P[1][2] == pytest.approx(r.links[0].d)


def test_modified_dh_knee_is_a_along_the_previous_x():
    r = get("panda")
    q = r.pose("ready")
    P = _line(draw_robot(r, q))
    F = r.link_poses(q)
    for i, lk in enumerate(r.links, 1):
        np.testing.assert_allclose(P[2 * i - 1], F[i - 1, :3, 3] + lk.a * F[i - 1, :3, 0],
                                   atol=1e-12)


def test_update_moves_every_artist_to_the_new_configuration():
    r = get("puma560")
    d = draw_robot(r, r.pose("ready"), frames=True, labels=True)
    before = _line(d).copy()
    d.update(Q_PUMA)
    after = _line(d)
    assert not np.allclose(before, after)
    F = r.link_poses(Q_PUMA)
    x3 = np.column_stack(d.frame_lines[3][0].get_data_3d())
    np.testing.assert_allclose(x3[0], F[3, :3, 3], atol=1e-12)
    np.testing.assert_allclose((x3[1] - x3[0]) / np.linalg.norm(x3[1] - x3[0]), F[3, :3, 0],
                               atol=1e-12)
    with pytest.raises(ShapeError):
        d.update([0.0, 1.0])


def test_frame_labels_use_the_notes_dh_names():
    d = draw_robot(get("cylindrical3"), [0.2, 0.5, 0.4], frames=True, labels=True)
    texts = [[t.get_text() for t in group] for group in d.frame_labels]
    assert texts[0] == ["$x_{0}$", "$y_{0}$", "$z_{0}$"]
    assert texts[3] == ["$x_{3}$", "$y_{3}$", "$z_{3}$"]
    assert len(d.axes_lines) == 3


def test_joint_axes_are_along_z_of_the_previous_frame():
    r = get("puma560")
    d = draw_robot(r, Q_PUMA)
    F = r.link_poses(Q_PUMA)
    for i, line in enumerate(d.axes_lines):
        e = np.column_stack(line.get_data_3d())
        u = (e[1] - e[0]) / np.linalg.norm(e[1] - e[0])
        np.testing.assert_allclose(u, F[i, :3, 2], atol=1e-12)
        np.testing.assert_allclose(e.mean(axis=0), F[i, :3, 3], atol=1e-12)


def test_gripper_fingers_close_on_the_tool_point():
    r = get("puma560")
    T = r.fk(Q_PUMA)
    gaps = {}
    for state in ("open", "closed"):
        d = draw_robot(r, Q_PUMA, gripper=state)
        G = np.column_stack(d.gripper_line.get_data_3d())
        tips = G[[4, 7]]                       # the two finger tips
        np.testing.assert_allclose(tips.mean(axis=0), T[:3, 3], atol=1e-12)
        gaps[state] = np.linalg.norm(tips[0] - tips[1])
        # the fingers spread along the tool y axis
        u = (tips[0] - tips[1]) / gaps[state]
        assert abs(u @ T[:3, 1]) == pytest.approx(1.0)
    assert gaps["open"] > 3 * gaps["closed"] > 0
    assert gripper_gap(0.05, 0.1) == 0.05
    with pytest.raises(ParameterError):
        gripper_gap("ajar", 0.1)
    with pytest.raises(ParameterError):
        gripper_gap(-1.0, 0.1)


def test_bounds_and_scale_cover_the_reach():
    r = get("planar2")
    b = robot_bounds(r)
    assert b[0, 0] < -1.9 and b[1, 0] > 1.9 and b[1, 1] > 1.9
    assert robot_scale(r) == pytest.approx(0.5 * np.ptp(b, axis=0).max())


def test_planar_drawing_points_and_angle_arcs():
    r = get("planar2")
    d = draw_planar(r, [0.0, np.pi / 2], angles=True)
    np.testing.assert_allclose(d.points(d.q), [[0, 0], [1, 0], [1, 1], [1, 1]], atol=1e-12)
    x, y = d.links.get_data()
    np.testing.assert_allclose(np.column_stack([x, y])[-1], [1.0, 1.0], atol=1e-12)
    assert [t.get_text() for t in d.arc_text] == [r"$\theta_1$", r"$\theta_2$"]
    d.update([np.pi / 2, 0.0])
    np.testing.assert_allclose(np.column_stack(d.links.get_data())[-1], [0.0, 2.0],
                               atol=1e-12)


def test_planar_drawing_refuses_a_spatial_arm():
    with pytest.raises(ParameterError, match="not a planar arm"):
        draw_planar(get("puma560"), Q_PUMA)


def test_workspace_overlay_2d_and_3d():
    r = get("planar2")
    ws = workspace(r, samples=3000)
    d = draw_planar(r, [0.2, 0.4])
    sc = overlay_workspace(d.ax, ws, max_points=700)
    assert sc.get_offsets().shape == (700, 2)
    d3 = draw_robot(get("cylindrical3"), [0.0, 0.5, 0.5])
    ws3 = workspace(get("cylindrical3"), samples=2000)
    sc3 = overlay_workspace(d3.ax, ws3.points[:100])
    assert len(sc3.get_offsets()) == 100
    with pytest.raises(ParameterError):
        overlay_workspace(d.ax, np.zeros((4, 2)))


def test_saved_figures_are_real_pictures(tmp_path):
    r = get("puma560")
    plot_robot(r, Q_PUMA, frames=True, labels=True, gripper="open", path=tmp_path / "p.png")
    plot_planar(get("planar2"), [0.4, 0.9], angles=True, path=tmp_path / "a.png")
    assert_picture(tmp_path / "p.png")
    assert_picture(tmp_path / "a.png")


@pytest.mark.parametrize("name", ["planar2", "cartesian3", "cylindrical3", "spherical3",
                                  "scara", "elbow3", "elbow3_offset", "stanford", "panda"])
def test_every_zoo_robot_draws(name):
    r = get(name)
    d = draw_robot(r, r.pose("ready"), frames=True, gripper=True)
    assert np.isfinite(_line(d)).all()
    assert len(d.frame_lines) == r.n + 1


@pytest.mark.parametrize("name", ["cartesian3", "cylindrical3", "spherical3"])
def test_envelope_wireframe_lies_on_the_closed_form_envelope(name):
    from armkit.metrics import analytic_envelope
    from armkit.plot.robot import overlay_envelope

    r = get(name)
    env = analytic_envelope(r)
    d = draw_robot(r, r.pose("ready"))
    lines = overlay_envelope(d.ax, env, base=r.base)
    P = np.vstack([np.column_stack(ln.get_data_3d()) for ln in lines])
    assert len(lines) >= 12
    assert env.distance_outside(P).max() < 1e-9          # on or inside ...
    # ... and on the boundary: a 1 mm step along some axis leaves the envelope
    steps = 1e-3 * np.vstack([np.eye(3), -np.eye(3)])
    out = np.stack([env.distance_outside(P + s) for s in steps])
    assert (out.max(axis=0) > 1e-4).all()


def test_envelope_overlay_needs_a_3d_axes():
    from armkit.metrics import analytic_envelope
    from armkit.plot.robot import overlay_envelope

    d = draw_planar(get("planar2"), [0.1, 0.2])
    with pytest.raises(ParameterError, match="3D"):
        overlay_envelope(d.ax, analytic_envelope(get("cylindrical3")))

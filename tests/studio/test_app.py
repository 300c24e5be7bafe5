"""The viser app without a browser: the scene's nodes, the command line's refusals."""
from __future__ import annotations

import dataclasses
import socket

import numpy as np
import pytest

pytest.importorskip("viser")

from armkit.cli import main
from armkit.studio.app import StudioApp, port_in_use
from armkit.studio.session import StudioSession


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def test_scene_nodes_move_and_obstacles_and_surfaces_are_drawn():
    s = StudioSession(cell="examples/cells/peg_in_hole.yaml")
    T = np.eye(4)
    T[:3, 3] = [0.5, 0.5, 0.25]
    s.cell = dataclasses.replace(s.cell, obstacles=(
        {"name": "post", "shape": "cylinder", "radius": 0.05, "length": 0.5, "pose": T},
        {"name": "crate", "shape": "box", "size": [0.2, 0.2, 0.2], "pose": np.eye(4)},
        {"name": "ball", "shape": {"kind": "sphere", "radius": 0.1}, "pose": T}))
    app = StudioApp(s, port=_free_port())
    try:
        assert set(app.obstacle_nodes) == {"post", "crate", "ball"}
        np.testing.assert_allclose(app.obstacle_nodes["post"].position, [0.5, 0.5, 0.25])
        n0 = app.updates
        assert s.set_joint(1, 20.0).ok
        assert app.updates > n0
        st = s.scene_state()
        np.testing.assert_allclose(app.tool.position, st.tool[:3, 3], atol=1e-12)
        np.testing.assert_allclose(app.frames[-1].position, st.frames[-1][:3, 3], atol=1e-12)
        assert "peg" in app.part_nodes
    finally:
        app.close()
        s.close()


def test_the_tool_handle_follows_the_tool_and_the_checkbox_hides_it():
    s = StudioSession(cell="examples/cells/pick_and_place.yaml")
    app = StudioApp(s, port=_free_port())
    try:
        assert app.handle.visible and app.show_handle.value
        assert s.set_joint(1, 20.0).ok
        np.testing.assert_allclose(app.handle.position, s.tool_pose()[:3, 3], atol=1e-12)
        app.show_handle.value = False
        app.update_scene()
        assert not app.handle.visible
        assert s.set_joint(1, 25.0).ok            # hidden, it is not moved either
        assert not app.handle.visible
        app.show_handle.value = True
        app.update_scene()                         # shown again, at the tool
        assert app.handle.visible
        np.testing.assert_allclose(app.handle.position, s.tool_pose()[:3, 3], atol=1e-12)
    finally:
        app.close()
        s.close()


def test_cli_refuses_a_port_in_use_and_a_bad_cell(capsys):
    with socket.socket() as held:
        held.bind(("127.0.0.1", 0))
        held.listen(1)
        port = held.getsockname()[1]
        assert port_in_use("127.0.0.1", port)
        assert main(["studio", "--port", str(port)]) == 2
        err = capsys.readouterr().err.strip().splitlines()
        assert len(err) == 1 and "in use" in err[0]
    assert main(["studio", "--cell", "no/such/cell.yaml", "--port", str(_free_port())]) == 2
    assert len(capsys.readouterr().err.strip().splitlines()) == 1
    assert main(["studio", "--cell", "examples/cells/pick_and_place.yaml", "--program",
                 "examples/val/palletise.val", "--port", str(_free_port())]) == 2
    err = capsys.readouterr().err
    assert "line 15, col 13" in err


def test_armkit_studio_prints_the_url_and_ends_on_ctrl_c(tmp_path):
    import os
    import signal
    import subprocess
    import sys

    port = _free_port()
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(
        [os.path.abspath("src"), os.environ.get("PYTHONPATH", "")]))
    code = "import sys; from armkit.cli import main; sys.exit(main(sys.argv[1:]))"
    p = subprocess.Popen([sys.executable, "-c", code, "studio", "--cell",
                          "examples/cells/pick_and_place.yaml", "--port", str(port),
                          "--host", "0.0.0.0"],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
    try:
        line = p.stdout.readline()                 # waits for the server to say where it is
        assert f"http://127.0.0.1:{port}/" in line
        assert port_in_use("127.0.0.1", port)
        p.send_signal(signal.SIGINT)
        _, err = p.communicate(timeout=60)
        assert p.returncode == 0
        assert "warning: listening on 0.0.0.0" in err
    finally:
        if p.poll() is None:
            p.kill()


def test_a_urdf_robot_is_drawn_from_its_meshes():
    pytest.importorskip("trimesh")
    s = StudioSession("ur5")
    app = StudioApp(s, port=_free_port())
    try:
        assert s.robot.urdf is not None
        assert app.urdf_nodes == len([x for x in s.robot.urdf.shapes
                                      if x.role == "collision"])
        assert s.set_joint(2, -60.0).ok
        np.testing.assert_allclose(app.frames[-1].position, s.scene_state().frames[-1][:3, 3],
                                   atol=1e-12)
    finally:
        app.close()
        s.close()

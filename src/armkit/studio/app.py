"""The studio's web page, on viser (optional extra ``web``; imported only here).

:class:`StudioApp` puts a :class:`armkit.studio.session.StudioSession` on a viser server:
the scene (created once, then moved by poses: the link frames carry the arm's capsules,
the tool frame the fingers, the parts move by their poses) and the panels (pendant,
teach, program, run). Every request from the page goes to the session, which answers
with a :class:`~armkit.studio.session.Reply`; the page shows the message. A tab that does
not hold control watches; its requests are refused.

Offline by construction: viser's wheel ships the built client; the share button (an
outside service) is hidden; no mesh is sent Draco-compressed (only plain vertex arrays).
"""
from __future__ import annotations

import contextlib
import html
import io
import math
import socket
import threading
import time
from typing import Any

import numpy as np

from armkit.errors import ParameterError
from armkit.spatial import r2q
from armkit.studio.live import RATES, RunState
from armkit.studio.scene import cell_items, link_segments, prismatic_length
from armkit.studio.session import StudioSession

__all__ = ["PortInUseError", "StudioApp", "capsule_mesh", "port_in_use"]


class PortInUseError(ParameterError):
    """The port asked for is taken (viser would silently serve on the next one)."""

ARM_COLOR = (235, 140, 40)
LINK_COLORS = [(235, 140, 40), (220, 120, 40), (200, 110, 50), (180, 110, 60),
               (160, 110, 80), (140, 110, 100), (120, 110, 120)]
PART_COLOR = (60, 150, 230)
OBSTACLE_COLOR = (200, 60, 60)
FINGER_COLOR = (90, 90, 90)
JOINT_COLORS = ("#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b",
                "#e377c2")
#: every shape: no shadows, and one shading (viser draws a box flat-shaded by default: a
#: second variant of the standard material, whose shader program compiles for a further
#: 0.3-0.7 s under software rendering before the page draws; a box's faces have their own
#: normals anyway, so it looks the same smooth-shaded)
NO_SHADOW = {"cast_shadow": False, "receive_shadow": False, "flat_shading": False}


def port_in_use(host: str, port: int) -> bool:
    """True when something already listens on ``host:port`` (viser would silently take
    the next port; the studio says so instead).

    >>> s = socket.socket(); s.bind(("127.0.0.1", 0)); s.listen(1)
    >>> port_in_use("127.0.0.1", s.getsockname()[1])
    True
    >>> s.close()
    """
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        try:
            s.bind((host, int(port)))
        except OSError:
            return True
    return False


def capsule_mesh(p0: np.ndarray, p1: np.ndarray, radius: float, *, segments: int = 16,
                 rings: int = 4, flat: bool = False) -> tuple[np.ndarray, np.ndarray]:
    """Vertices (V, 3) and faces (F, 3) of a capsule from ``p0`` to ``p1`` (m); with
    ``flat`` a cylinder (flat ends at ``p0`` and ``p1``).

    >>> v, f = capsule_mesh(np.zeros(3), np.array([0, 0, 1.0]), 0.1)
    >>> round(float(v[:, 2].max()), 6), round(float(v[:, 2].min()), 6), f.shape[1]
    (1.1, -0.1, 3)
    >>> v, f = capsule_mesh(np.zeros(3), np.array([0, 0, 1.0]), 0.1, flat=True)
    >>> round(float(v[:, 2].max()), 6), round(float(v[:, 2].min()), 6)
    (1.0, 0.0)
    """
    p0 = np.asarray(p0, dtype=float)
    p1 = np.asarray(p1, dtype=float)
    L = float(np.linalg.norm(p1 - p0))
    # rings of (z, r): the bottom cap, the cylinder, the top cap
    prof: list[tuple[float, float]] = []
    if flat:
        rings = 0
        prof.append((0.0, 0.0))
    for k in range(rings, 0, -1):
        a = math.pi / 2 * k / rings
        prof.append((-radius * math.sin(a), radius * math.cos(a)))
    prof.append((0.0, radius))
    prof.append((L, radius))
    for k in range(1, rings + 1):
        a = math.pi / 2 * k / rings
        prof.append((L + radius * math.sin(a), radius * math.cos(a)))
    if flat:
        prof.append((L, 0.0))
    ang = np.linspace(0, 2 * math.pi, segments, endpoint=False)
    verts: list[Any] = []
    for z, r in prof:
        if r < 1e-12:
            verts.append([[0.0, 0.0, z]] * segments)
        else:
            verts.append(np.column_stack([r * np.cos(ang), r * np.sin(ang), np.full(segments, z)]))
    v = np.concatenate([np.asarray(x, dtype=float) for x in verts])
    faces = []
    nr = len(prof)
    for i in range(nr - 1):
        for j in range(segments):
            a, b = i * segments + j, i * segments + (j + 1) % segments
            c, d = a + segments, b + segments
            faces.append((a, b, d))
            faces.append((a, d, c))
    f = np.asarray(faces, dtype=np.uint32)
    # rotate z onto p1 - p0
    if L > 1e-12:
        z = (p1 - p0) / L
        x = np.cross([0.0, 1.0, 0.0], z) if abs(z[1]) < 0.9 else np.cross([1.0, 0.0, 0.0], z)
        x /= np.linalg.norm(x)
        y = np.cross(z, x)
        R = np.column_stack([x, y, z])
        v = v @ R.T
    return (v + p0).astype(np.float32), f


def _wxyz(T: np.ndarray) -> np.ndarray:
    return np.asarray(r2q(T[:3, :3]), dtype=float)


class StudioApp:
    """A studio session served on viser.

    Parameters
    ----------
    session : StudioSession
    host, port : str, int
        Where to listen (127.0.0.1 unless told otherwise).
    """

    def __init__(self, session: StudioSession, *, host: str = "127.0.0.1",
                 port: int = 8080) -> None:
        import viser

        self.session = session
        self.host, self.port = host, int(port)
        with contextlib.redirect_stdout(io.StringIO()):    # viser's own banner
            self.server: Any = viser.ViserServer(host=host, port=self.port, verbose=False)
        if int(self.server.get_port()) != self.port:       # viser moved to another port
            self.server.stop()
            raise PortInUseError(f"port {self.port} on {host} is in use (another studio?); "
                                 "choose another with --port")
        self.server.gui.configure_theme(show_share_button=False, control_width="large",
                                        dark_mode=False, show_logo=False)
        # the panel docked at the right edge, beside the scene rather than floating over
        # it: the scene is not hidden behind it, and under software rendering every frame
        # costs less (the slider's update reached the page's document in 105 ms instead of
        # 160 ms, alternating the two in one page on this machine)
        self.server.gui.main_panel.dock_right()
        self.updates = 0               # scene updates sent
        self.update_work: list[float] = []
        self._sync = threading.local()
        self._lock = threading.RLock()
        self._last_gap = -1.0
        self._client_ui: dict[int, Any] = {}
        self._sent: dict[int, np.ndarray] = {}
        self.urdf_nodes = 0            # URDF meshes and primitives drawn
        self._build_scene()
        self._build_gui()
        session.listeners.append(self._on_change)
        self.server.on_client_connect(self._connect)
        self.server.on_client_disconnect(self._disconnect)
        self.refresh_all()

    # ------------------------------------------------------------------ lifecycle
    @property
    def url(self) -> str:
        """Where the page is."""
        host = "127.0.0.1" if self.host in ("0.0.0.0", "") else self.host
        return f"http://{host}:{self.port}/"

    def close(self) -> None:
        """Stop the server (and the session's run)."""
        try:
            self.session.listeners.remove(self._on_change)
        except ValueError:
            pass
        with contextlib.redirect_stdout(io.StringIO()):
            self.server.stop()

    def _connect(self, client: Any) -> None:
        cid = int(client.client_id)
        self.session.connect(cid)
        with client.gui.add_folder("Control", order=-100):
            md = client.gui.add_markdown("")
            btn = client.gui.add_button("Take control")

        @btn.on_click
        def _(event: Any) -> None:
            self.session.take_control(cid)

        self._client_ui[cid] = (client, md, btn)
        self._control_labels()

    def _disconnect(self, client: Any) -> None:
        cid = int(client.client_id)
        self._client_ui.pop(cid, None)
        self.session.disconnect(cid)

    def _control_labels(self) -> None:
        holder = self.session.holder
        n = len(self.session.clients)
        for cid, (_c, md, btn) in list(self._client_ui.items()):
            if cid == holder:
                md.content = f"**This tab has control** ({n} tab{'s' if n != 1 else ''} open)"
                btn.visible = False
            else:
                md.content = "**Watching**: another tab has control"
                btn.visible = True

    # ------------------------------------------------------------------ scene
    def _build_scene(self) -> None:
        sc: Any = self.server.scene
        s = self.session
        robot = s.robot
        sc.set_up_direction("+z")
        # plain lights, no shadows, no environment map: under software rendering (headless
        # chromium, a machine without a GPU) the shadow maps and the environment's
        # prefiltering cost tens of seconds before the page answers
        sc.configure_environment_map(None)
        sc.configure_default_lights(True, cast_shadow=False)
        sc.add_light_ambient("/ambient", intensity=0.8)
        cam = self.server.initial_camera
        cam.position = (2.2, -2.2, 1.6)
        cam.look_at = (0.3, -0.1, 0.5)
        items = cell_items(s.cell, robot.joint_types)
        z = items["floor_z"]
        self.floor = sc.add_grid("/floor", width=3.0, height=3.0, cell_size=0.1,
                                 section_size=0.5, plane="xy",
                                 position=(0.0, 0.0, 0.0 if z is None else float(z)),
                                 plane_color=(235, 235, 235), plane_opacity=0.5)
        self.frames = []
        self.labels = []
        self.prismatic = []
        for i in range(robot.n + 1):
            f = sc.add_frame(f"/arm/f{i}", show_axes=False, axes_length=0.12,
                             axes_radius=0.005)
            self.frames.append(f)
            self.labels.append(sc.add_label(f"/arm/f{i}/label", f"{{{i}}}", visible=False))
        drawn = self._urdf_shapes(sc, robot)
        for k, seg in enumerate([] if drawn else link_segments(robot)):
            color = LINK_COLORS[min(seg.frame, len(LINK_COLORS) - 1)]
            name = f"/arm/f{seg.frame}/seg{k}"
            if seg.joint:
                v, fc = capsule_mesh(seg.start, seg.end, seg.radius * 0.8)
                h = sc.add_mesh_simple(name, v, fc, color=color, scale=(1.0, 1.0, 1.0), **NO_SHADOW)
                self.prismatic.append((h, seg.joint))
            else:
                v, fc = capsule_mesh(seg.start, seg.end, seg.radius)
                sc.add_mesh_simple(name, v, fc, color=color, **NO_SHADOW)
        self.tool = sc.add_frame("/tool", axes_length=0.08, axes_radius=0.004)
        self.fingers = [sc.add_box(f"/tool/finger{k}", color=FINGER_COLOR,
                                   dimensions=(0.015, 0.01, 0.05), **NO_SHADOW) for k in (0, 1)]
        self.handle = sc.add_transform_controls("/handle", scale=0.18, depth_test=False)

        @self.handle.on_update
        def _(event: Any) -> None:
            cid = getattr(event, "client_id", None)
            if cid is None:
                return
            T = np.eye(4)
            from armkit.spatial import q2r

            T[:3, :3] = q2r(np.asarray(self.handle.wxyz, dtype=float))
            T[:3, 3] = np.asarray(self.handle.position, dtype=float)
            self._say(self.session.drag_handle(T, client=int(cid)))

        force = getattr(s.cell, "force", None)
        for srf in getattr(force, "surfaces", ()) or ():
            c = np.asarray(srf.center, dtype=float)       # the centre of the top face
            size = np.asarray(srf.size, dtype=float)
            sc.add_box(f"/cell/surfaces/{srf.name}", color=(170, 160, 140),
                       dimensions=tuple(float(x) for x in size),
                       position=(c[0], c[1], c[2] - size[2] / 2), **NO_SHADOW)
        for hole in getattr(force, "holes", ()) or ():
            c = np.asarray(hole.center, dtype=float)
            v, fc = capsule_mesh(c - [0, 0, hole.depth], c + [0, 0, 0.001], hole.radius,
                                 flat=True)
            sc.add_mesh_simple(f"/cell/holes/{hole.name}", v, fc, color=(40, 40, 40),
                               opacity=0.7, **NO_SHADOW)
        self.loc_nodes: dict[str, Any] = {}
        self.part_nodes: dict[str, Any] = {}
        self.obstacle_nodes: dict[str, Any] = {}
        self._cell_nodes()

    def _urdf_shapes(self, sc: Any, robot: Any) -> bool:
        """A robot from a URDF: its meshes and primitives (the collision set, light enough
        for software rendering; the visual set when there is no collision set), each a
        child of the DH frame it moves with; else its fitted capsules. False for a robot
        without URDF geometry (then the DH capsules draw it)."""
        model = getattr(robot, "urdf", None)
        if model is None:
            return False
        shapes = [s for s in model.shapes if s.role == "collision"] or \
            [s for s in model.shapes if s.role == "visual"]
        count = 0
        for k, shp in enumerate(shapes):
            name = f"/arm/f{shp.index}/urdf{k}"
            T = shp.matrix()
            kw = {"position": T[:3, 3], "wxyz": _wxyz(T), **NO_SHADOW}
            color = LINK_COLORS[min(shp.index, len(LINK_COLORS) - 1)]
            try:
                if shp.kind == "mesh" and shp.file:
                    import trimesh

                    m: Any = trimesh.load(shp.file, force="mesh")
                    v = np.asarray(m.vertices, dtype=float) * np.asarray(shp.scale)
                    sc.add_mesh_simple(name, v.astype(np.float32),
                                       np.asarray(m.faces, dtype=np.uint32), color=color, **kw)
                elif shp.kind == "box":
                    sc.add_box(name, color=color, dimensions=tuple(shp.size), **kw)
                elif shp.kind == "sphere":
                    sc.add_icosphere(name, radius=float(shp.size[0]), color=color, **kw)
                elif shp.kind == "cylinder":
                    r, L = float(shp.size[0]), float(shp.size[1])
                    v, fc = capsule_mesh(np.array([0, 0, -L / 2]), np.array([0, 0, L / 2]), r,
                                         flat=True)
                    sc.add_mesh_simple(name, v, fc, color=color, **kw)
                else:
                    continue
                count += 1
            except Exception:  # noqa: BLE001, S112 - an unreadable mesh: capsules instead
                continue
        self.urdf_nodes = count
        if count:
            return True
        for k, cap in enumerate(model.capsules):
            v, fc = capsule_mesh(np.asarray(cap.p0), np.asarray(cap.p1), float(cap.radius))
            sc.add_mesh_simple(f"/arm/f{cap.index}/capsule{k}", v, fc,
                               color=LINK_COLORS[min(cap.index, len(LINK_COLORS) - 1)],
                               **NO_SHADOW)
        return bool(model.capsules)

    def _cell_nodes(self) -> None:
        sc: Any = self.server.scene
        s = self.session
        items = cell_items(s.cell, s.robot.joint_types)
        for name in list(self.loc_nodes):
            if name not in items["locations"]:
                self.loc_nodes.pop(name).remove()
        for name, T in items["locations"].items():
            h = self.loc_nodes.get(name)
            if h is None:
                h = sc.add_frame(f"/cell/loc/{name}", axes_length=0.05, axes_radius=0.003)
                sc.add_label(f"/cell/loc/{name}/label", name)
                self.loc_nodes[name] = h
            h.position = T[:3, 3]
            h.wxyz = _wxyz(T)
        for p in s.cell.parts:
            if p.name not in self.part_nodes:
                self.part_nodes[p.name] = sc.add_box(
                    f"/cell/parts/{p.name}", color=PART_COLOR,
                    dimensions=tuple(float(x) for x in p.size), **NO_SHADOW)
        for o in items["obstacles"]:
            if o.name in self.obstacle_nodes:
                continue
            name = f"/cell/obstacles/{o.name}"
            kw = {"position": o.pose[:3, 3], "wxyz": _wxyz(o.pose)}
            if o.kind == "box":
                h = sc.add_box(name, color=OBSTACLE_COLOR, dimensions=tuple(o.size), opacity=0.6,
                               **kw, **NO_SHADOW)
            elif o.kind == "sphere":
                h = sc.add_icosphere(name, radius=o.radius, color=OBSTACLE_COLOR, opacity=0.6,
                                     **kw, **NO_SHADOW)
            elif o.kind in ("cylinder", "capsule"):
                L = o.length
                v, fc = capsule_mesh(np.array([0, 0, -L / 2]), np.array([0, 0, L / 2]),
                                     o.radius, flat=o.kind == "cylinder")
                h = sc.add_mesh_simple(name, v, fc, color=OBSTACLE_COLOR, opacity=0.6, **kw,
                                       **NO_SHADOW)
            elif o.kind == "mesh" and (o.mesh is not None or o.file):
                try:
                    if o.mesh is not None:
                        verts, faces = o.mesh
                    else:
                        import trimesh

                        m: Any = trimesh.load(o.file, force="mesh")
                        verts, faces = m.vertices, m.faces
                    h = sc.add_mesh_simple(name, np.asarray(verts, dtype=np.float32),
                                           np.asarray(faces, dtype=np.uint32),
                                           color=OBSTACLE_COLOR, opacity=0.6, **kw,
                                           **NO_SHADOW)
                except Exception:  # noqa: BLE001 - any unreadable mesh: show where it is
                    h = sc.add_frame(name, axes_length=0.1, **kw)
            else:
                h = sc.add_frame(name, axes_length=0.1, **kw)
            self.obstacle_nodes[o.name] = h

    def _pose(self, h: Any, T: np.ndarray) -> None:
        """Move node ``h`` to pose ``T``, sending nothing when it has not moved."""
        key = id(h)
        last = self._sent.get(key)
        if last is not None and np.array_equal(last, T):
            return
        self._sent[key] = T.copy()
        h.position = T[:3, 3]
        h.wxyz = _wxyz(T)

    def _handle_wanted(self) -> bool:
        """True when the page's "Tool handle" checkbox asks for the tool handle."""
        box = getattr(self, "show_handle", None)
        return True if box is None else bool(box.value)

    def update_scene(self) -> None:
        """Move the scene's nodes to the session's state (poses only; nothing re-added,
        and only the nodes that moved)."""
        t0 = time.perf_counter()
        st = self.session.scene_state()
        with self._lock, self.server.atomic():
            for f, T in zip(self.frames, st.frames):
                self._pose(f, T)
            for h, j in self.prismatic:
                h.scale = (1.0, 1.0, max(prismatic_length(self.session.robot, st.q, j), 1e-4))
            self._pose(self.tool, st.tool)
            if abs(st.gap - self._last_gap) > 1e-6:
                self._last_gap = st.gap
                for k, f in enumerate(self.fingers):
                    f.position = (0.0, (1 if k else -1) * (st.gap / 2 + 0.005), 0.0)
            # no handle while a program runs, nor when the page's checkbox hides it
            shown = not self.session.running and self._handle_wanted()
            if self.handle.visible != shown:
                self.handle.visible = shown
            if shown:
                self._pose(self.handle, st.tool)
            for name, (T, held, arrived) in st.parts.items():
                h = self.part_nodes.get(name)
                if h is None:
                    continue
                self._pose(h, T)
                if h.visible != bool(arrived):
                    h.visible = bool(arrived)
        self.updates += 1
        self.update_work.append(time.perf_counter() - t0)

    # ------------------------------------------------------------------ panels
    def _build_gui(self) -> None:
        gui: Any = self.server.gui
        s = self.session
        robot = s.robot
        self.status = gui.add_markdown("ready", order=-50)
        self.banner = gui.add_html("", order=-40, visible=False)
        tabs = gui.add_tab_group()
        # ---------------------------------------------------------------- pendant
        with tabs.add_tab("Pendant"):
            self.readout_md = gui.add_html("")
            self.sliders = []
            for i, link in enumerate(robot.links, 1):
                lo, hi = robot.qlim[i - 1]
                if link.revolute:
                    lo_d, hi_d, step, unit = math.degrees(lo), math.degrees(hi), 0.5, "deg"
                else:
                    lo_d, hi_d, step, unit = lo * 1e3, hi * 1e3, 1.0, "mm"
                sl = gui.add_slider(f"J{i} ({unit})", min=round(lo_d, 3), max=round(hi_d, 3),
                                    step=step, initial_value=0.0)
                self.sliders.append(sl)

                def make(j: int, handle: Any) -> None:
                    @handle.on_update
                    def _(event: Any) -> None:
                        if event.client_id is None:
                            return
                        self._say(s.set_joint(j, float(handle.value),
                                              client=int(event.client_id)))

                make(i, sl)
            self.branch_dd = gui.add_dropdown("Branch", ["(none)"])

            @self.branch_dd.on_update
            def _(event: Any) -> None:
                if event.client_id is None:
                    return
                try:
                    k = int(str(self.branch_dd.value).split(":")[0]) - 1
                except ValueError:
                    return
                self._say(s.switch_branch(k, client=int(event.client_id)))

            self.jog_mode = gui.add_dropdown("Jog", ["world", "tool", "joint"],
                                             initial_value="world")
            self.step_mm = gui.add_number("Step (mm)", 5.0, min=0.1, max=100.0, step=0.1)
            self.step_deg = gui.add_number("Step (deg)", 2.0, min=0.1, max=45.0, step=0.1)
            self.jog_speed = gui.add_slider("Jog speed (%)", min=1, max=100, step=1,
                                            initial_value=10)
            self.jog_plus = gui.add_button_group("Jog +", ["X", "Y", "Z", "RX", "RY", "RZ"])
            self.jog_minus = gui.add_button_group("Jog -", ["X", "Y", "Z", "RX", "RY", "RZ"])
            for grp, sign in ((self.jog_plus, +1), (self.jog_minus, -1)):
                def mk(g: Any, sg: int) -> None:
                    @g.on_click
                    def _(event: Any) -> None:
                        mode = str(self.jog_mode.value)
                        axis: Any = str(g.value).lower()
                        if mode == "joint":
                            axis = ["x", "y", "z", "rx", "ry", "rz"].index(axis) + 1
                            if axis > robot.n:
                                return
                        s.set_step(linear_mm=float(self.step_mm.value),
                                   angular_deg=float(self.step_deg.value))
                        s.set_jog_speed(float(self.jog_speed.value))
                        self._say(s.jog(axis, sg, mode=mode, client=_cid(event)))

                mk(grp, sign)
            self.show_frames = gui.add_checkbox("Show DH link frames", False)
            # the handle is the dearest thing in the scene to draw under software rendering
            # (hidden, the slider's update reached the page's document 30-40 ms sooner)
            self.show_handle = gui.add_checkbox("Tool handle (drag to jog)", True)

            @self.show_handle.on_update
            def _(event: Any) -> None:
                self._on_change("state")

            @self.show_frames.on_update
            def _(event: Any) -> None:
                on = bool(self.show_frames.value)
                for f, lab in zip(self.frames, self.labels):
                    f.show_axes = on
                    lab.visible = on
        # ---------------------------------------------------------------- teach
        with tabs.add_tab("Teach"):
            self.teach_name = gui.add_text("Name", "P1")
            b_here = gui.add_button("HERE")
            b_touch = gui.add_button("Touch up")
            b_go = gui.add_button("Go to")
            b_del = gui.add_button("Delete")
            self.points_md = gui.add_markdown("")
            self.rec_name = gui.add_text("Recording", "REC1")
            b_rec = gui.add_button("Record")
            b_recstop = gui.add_button("Stop recording")
            self.play_speed = gui.add_slider("Play speed (%)", min=1, max=100, step=1,
                                             initial_value=50)
            b_play = gui.add_button("Play taught path")
            b_playrec = gui.add_button("Play recording")
            self.prog_name = gui.add_text("Program name", "TAUGHT")
            b_prog = gui.add_button("To VAL program")
            actions = [
                (b_here, lambda c: s.here(self.teach_name.value, client=c)),
                (b_touch, lambda c: s.touchup(self.teach_name.value, client=c)),
                (b_go, lambda c: s.goto(self.teach_name.value, client=c)),
                (b_del, lambda c: s.delete(self.teach_name.value, client=c)),
                (b_rec, lambda c: s.record_start(self.rec_name.value, client=c)),
                (b_recstop, lambda c: s.record_stop(client=c)),
                (b_play, lambda c: s.play(speed=float(self.play_speed.value), client=c)),
                (b_playrec, lambda c: s.play_recording(self.rec_name.value,
                                                       speed=float(self.play_speed.value),
                                                       client=c)),
                (b_prog, lambda c: s.to_program(self.prog_name.value, client=c)),
            ]
            for b, fn in actions:
                self._button(b, fn)
        # ---------------------------------------------------------------- program
        with tabs.add_tab("Program"):
            self.language = gui.add_dropdown("Language", ["VAL", "AML"],
                                             initial_value=s.language)
            self.editor = gui.add_text("Source", s.program_text or "", multiline=True)

            @self.language.on_update
            def _(event: Any) -> None:
                if event.client_id is None:
                    return
                self._say(s.set_program(self.editor.value, language=str(self.language.value),
                                        client=int(event.client_id)))

            @self.editor.on_update
            def _(event: Any) -> None:
                if event.client_id is None:
                    return
                s.set_program(self.editor.value, client=int(event.client_id))

            self.prog_buttons = gui.add_button_group(
                "Program", ["Check", "Run", "Pause", "Step", "Stop"])
            self.rate_dd = gui.add_dropdown("Speed", [f"x{r:g}" for r in RATES],
                                            initial_value=f"x{s.rate:g}")
            self.unpaced = gui.add_checkbox("Unpaced (as fast as it goes)", not s.paced)
            self.manual = gui.add_checkbox("Inputs from this panel only", s.manual_inputs)
            self.check_md = gui.add_markdown("")
            self.run_md = gui.add_markdown("")
            self.listing_md = gui.add_html("")
            self.store_prog = gui.add_text("Store name", s.program_name)
            self.store_buttons = gui.add_button_group("Cell", ["Load", "Save"])

            @self.rate_dd.on_update
            def _(event: Any) -> None:
                if event.client_id is None:
                    return
                self._say(s.set_rate(float(str(self.rate_dd.value)[1:]),
                                     client=int(event.client_id)))

            def check(c: int | None) -> Any:
                rep = s.check()
                self.check_md.content = ("**Check: no errors**" if rep.ok else
                                         "**Check:** " + html.escape(rep.message))
                from armkit.studio.session import Reply, ReplyStatus

                return Reply(rep.ok, ReplyStatus.OK if rep.ok else ReplyStatus.INVALID,
                             rep.message)

            def run(c: int | None) -> Any:
                s.paced = not bool(self.unpaced.value)
                return s.run(rate=float(str(self.rate_dd.value)[1:]),
                             paced=not bool(self.unpaced.value),
                             manual_inputs=bool(self.manual.value), client=c)

            prog_actions = {"Check": check, "Run": run,
                            "Pause": lambda c: s.pause(client=c),
                            "Step": lambda c: s.step(client=c),
                            "Stop": lambda c: s.stop(client=c),
                            "Load": lambda c: s.load_program(self.store_prog.value, client=c),
                            "Save": lambda c: s.save_program(self.store_prog.value, client=c)}
            for grp in (self.prog_buttons, self.store_buttons):
                def mkg(g: Any) -> None:
                    @g.on_click
                    def _(event: Any) -> None:
                        self._say(prog_actions[str(g.value)](_cid(event)))

                mkg(grp)
            with gui.add_folder("I/O"):
                self.inputs: dict[int, Any] = {}
                self.io_folder_ports: list[int] = []
                self.outputs_md = gui.add_markdown("")
                self._io_container = gui.add_folder("Inputs")
            self._sync_inputs()
        # ---------------------------------------------------------------- run
        with tabs.add_tab("Run"):
            self.run_md2 = gui.add_markdown("")
            self.timeline = gui.add_slider("Timeline (s)", min=0.0, max=1.0, step=0.01,
                                           initial_value=0.0, disabled=True)

            @self.timeline.on_update
            def _(event: Any) -> None:
                if event.client_id is None:
                    return
                self.session.scrub(float(self.timeline.value))

            n = robot.n
            series = ({"label": "t (s)"},) + tuple(
                {"label": f"J{i}", "stroke": JOINT_COLORS[(i - 1) % len(JOINT_COLORS)]}
                for i in range(1, n + 1))
            zero = (np.zeros(2),) * (n + 1)
            scales = {"x": {"time": False}}
            self.plot_q = gui.add_uplot(zero, series, title="joint positions (deg / mm)",
                                        aspect=1.6, scales=scales)
            self.plot_qd = gui.add_uplot(zero, series, title="joint velocities (/s)",
                                         aspect=1.6, scales=scales)
            self.log_md = gui.add_markdown("")

    def _button(self, b: Any, fn: Any) -> None:
        @b.on_click
        def _(event: Any) -> None:
            self._say(fn(_cid(event)))

    def _sync_inputs(self) -> None:
        ports = self.session.input_ports()
        for p in ports:
            if p in self.inputs:
                continue
            with self._io_container:
                cb = self.server.gui.add_checkbox(f"Input {p}", False)

            def mk(port: int, h: Any) -> None:
                @h.on_update
                def _(event: Any) -> None:
                    if event.client_id is None:
                        return
                    self._say(self.session.set_input(port, bool(h.value),
                                                     client=int(event.client_id)))

            mk(p, cb)
            self.inputs[p] = cb

    # ------------------------------------------------------------------ updates
    def _say(self, reply: Any) -> None:
        if reply is None:
            return
        mark = "" if reply.ok else "**" + reply.status.value + ":** "
        self.status.content = mark + html.escape(reply.message or "")

    def _on_change(self, what: str) -> None:
        # one batch of messages per change (each message sent alone wakes viser's event
        # loop through a socket: about half a millisecond apiece on a busy machine)
        with self.server.atomic():
            self._change(what)
        # and out now: viser otherwise holds a window of messages up to 1/60 s after the
        # last one it sent (measured: ~10 ms of the slider's round trip)
        self.server.flush()

    def _change(self, what: str) -> None:
        try:
            if what in ("frame", "state"):
                self.update_scene()
                self._readout()
                if what == "frame":
                    self._run_panel(light=True)
            elif what == "run":
                self._run_panel()
                self.update_scene()
                self._readout()
            elif what == "store":
                self._cell_nodes()
                self._points()
                self._readout()
            elif what == "program":
                if self.editor.value != self.session.program_text:
                    self.editor.value = self.session.program_text
                if self.language.value != self.session.language:
                    self.language.value = self.session.language
                self._sync_inputs()
                self._listing(0)
            elif what == "control":
                self._control_labels()
        except Exception as e:  # noqa: BLE001 - a page bug must not stop the session
            self.status.content = f"**studio error:** {html.escape(repr(e))}"

    def refresh_all(self) -> None:
        """Bring every panel and the scene up to date."""
        self.update_scene()
        self._readout()
        self._points()
        self._run_panel()

    def _readout(self) -> None:
        s = self.session
        ro = s.readout()
        lines = ro.lines()
        _set(self.readout_md, "<div style='font-family:monospace;font-size:0.85em'>"
             + "<br>".join(html.escape(" ".join(x.split())) for x in lines[1:])
             + f"<br><span style='color:#999'>update {self.updates}</span></div>")
        if not s.running and s.scrub_time is None:
            for sl, v in zip(self.sliders, ro.joints):
                val = float(np.clip(round(float(v), 3), sl.min, sl.max))
                if abs(float(sl.value) - val) > 1e-9:
                    sl.value = val
            bs = s.branches()
            opts = [b.label for b in bs] or ["(no closed form)"]
            cur = next((b.label for b in bs if b.current), opts[0])
            if tuple(self.branch_dd.options) != tuple(opts):
                self.branch_dd.options = opts
            if self.branch_dd.value != cur:
                self.branch_dd.value = cur

    def _points(self) -> None:
        s = self.session
        names = s.locations()
        _set(self.points_md, ("**Taught:** " + ", ".join(names)) if names else
             "**Taught:** (none yet)")

    def _run_panel(self, *, light: bool = False) -> None:
        s = self.session
        v = s.run_view(log=not light)
        wait = "" if v.waiting is None else (f", waiting for input {v.waiting}" if v.waiting
                                              else ", waiting")
        _set(self.run_md, f"**{v.state.value}** at {v.time:.2f} s, line {v.line}{wait} "
                          f"(x{v.rate:g}{'' if v.paced else ', unpaced'})")
        _set(self.run_md2, self.run_md.content)
        outs = ", ".join(f"{p}:{'on' if on else 'off'}" for p, on in v.outputs.items()) or "none"
        _set(self.outputs_md, f"Outputs: {outs}  \nGripper: {v.gripper}")
        for p, on in v.inputs.items():
            h = self.inputs.get(p)
            if h is not None and bool(h.value) != on:
                h.value = on
        self._listing(v.line)
        if v.fault is not None:
            ln, col, msg = v.fault
            _set(self.banner,
                 '<div style="background:#c62828;color:white;padding:6px;border-radius:4px">'
                 f'<b>FAULT at line {ln}</b>, col {col}: {html.escape(msg)}</div>')
            self.banner.visible = True
        elif v.state in (RunState.RUNNING, RunState.PAUSED):
            self.banner.visible = False
        if light:
            return
        if v.state in (RunState.COMPLETED, RunState.FAULT, RunState.STOPPED):
            _set(self.status, f"run {v.state.value} at {v.time:.2f} s")
        _set(self.log_md, "```\n" + "\n".join(v.log[-40:]) + "\n```" if v.log else "")
        tl = s.timeline()
        if tl is not None and v.state not in (RunState.RUNNING, RunState.PAUSED):
            self.timeline.max = max(tl.duration, 0.01)
            self.timeline.disabled = False
            ser = s.series()
            t = ser["t"]
            if t.size >= 2:
                stride = max(1, t.size // 1000)
                self.plot_q.data = (t[::stride],) + tuple(ser["q"][::stride, j]
                                                          for j in range(s.robot.n))
                self.plot_qd.data = (t[::stride],) + tuple(ser["qd"][::stride, j]
                                                           for j in range(s.robot.n))

    def _listing(self, line: int) -> None:
        lines = (self.session.program_text or "").splitlines()
        if not lines:
            _set(self.listing_md, "")
            return
        lo = max(0, line - 4) if line else 0
        hi = min(len(lines), lo + 8)
        out = []
        for k in range(lo, hi):
            txt = html.escape(lines[k]) or " "
            out.append(f"<b style='color:#c62828'>&#9654; {k + 1:3d} {txt}</b>" if k + 1 == line
                       else f"&nbsp;&nbsp;{k + 1:3d} {txt}")
        _set(self.listing_md, "<pre style='margin:0'>" + "\n".join(out) + "</pre>")


def _set(handle: Any, value: str) -> None:
    """Set a text element's content only when it changes (each set is a message)."""
    if handle.content != value:
        handle.content = value


def _cid(event: Any) -> int | None:
    c = getattr(event, "client_id", None)
    return None if c is None else int(c)


def serve(app: StudioApp) -> None:  # pragma: no cover - waits for Ctrl-C
    """Serve until Ctrl-C (the caller closes the app)."""
    try:
        while True:
            time.sleep(3600)
    except KeyboardInterrupt:
        pass

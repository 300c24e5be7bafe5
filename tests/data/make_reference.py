"""Generate the peer reference data in tests/data/ (run with the bench venv).

    cd /work/main && .venv-bench/bin/python tests/data/make_reference.py

This script is the only place that imports the peers (roboticstoolbox-python,
pinocchio, ruckig).  armkit's tests read the JSON files it writes and never
import a peer.  Everything is seeded, so a rerun with the same peer versions
reproduces the files bit for bit (apart from the ``generated`` date).

The rigid-body dynamics of rtb are cross-checked against pinocchio, with the
pinocchio model built from the *dumped* parameter files (so the check also
proves the parameter files are complete), and rtb's C ``rne`` is checked
against its own pure-Python ``rne_python``.  The measured disagreements are
stored in each file under ``crosscheck`` and listed in tests/data/README.md.
"""

from __future__ import annotations

import datetime
import importlib.metadata as md
import itertools
import json
import math
import sys
from pathlib import Path
from typing import Any

import numpy as np

HERE = Path(__file__).resolve().parent
MODELS = HERE / "peer_models"
SCRIPT = "tests/data/make_reference.py"
GRAVITY = np.array([0.0, 0.0, -9.81])


# --------------------------------------------------------------------------- #
# JSON output: full float precision (repr round-trips), numeric rows on one line
# --------------------------------------------------------------------------- #


def plain(x: Any) -> Any:
    """Convert numpy containers/scalars to JSON-able Python objects (NaN -> None)."""
    if isinstance(x, dict):
        return {str(k): plain(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [plain(v) for v in x]
    if isinstance(x, np.ndarray):
        return plain(x.tolist())
    if isinstance(x, (np.bool_, bool)):
        return bool(x)
    if isinstance(x, (np.integer, int)):
        return int(x)
    if isinstance(x, (np.floating, float)):
        v = float(x)
        return None if not math.isfinite(v) else (0.0 if v == 0.0 else v)
    return x


def _fmt(x: Any, ind: int) -> str:
    pad = " " * ind
    if isinstance(x, dict):
        if not x:
            return "{}"
        items = [f"{pad} {json.dumps(k)}: {_fmt(v, ind + 1)}" for k, v in x.items()]
        return "{\n" + ",\n".join(items) + "\n" + pad + "}"
    if isinstance(x, list):
        if all(not isinstance(v, (list, dict)) for v in x):
            return "[" + ", ".join(json.dumps(v) for v in x) + "]"
        items = [pad + " " + _fmt(v, ind + 1) for v in x]
        return "[\n" + ",\n".join(items) + "\n" + pad + "]"
    return json.dumps(x)


def write_json(path: Path, obj: dict[str, Any]) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    text = _fmt(plain(obj), 0) + "\n"
    json.loads(text)  # must parse
    path.write_text(text)
    print(f"wrote {path.relative_to(HERE.parent.parent)} ({len(text) // 1024} KiB)")


def version(dist: str) -> str:
    try:
        return md.version(dist)
    except md.PackageNotFoundError:
        return "not installed"


def meta(description: str, seed: int | None, **extra: Any) -> dict[str, Any]:
    m = {
        "description": description,
        "generator": SCRIPT,
        "generated": datetime.date.today().isoformat(),
        "python": sys.version.split()[0],
        "numpy": np.__version__,
        "roboticstoolbox-python": version("roboticstoolbox-python"),
        "spatialmath-python": version("spatialmath-python"),
        "pin": version("pin"),
        "ruckig": version("ruckig"),
        "seed": seed,
        "units": "SI: m, rad, s, kg, N, N m",
    }
    m.update(extra)
    return m


# --------------------------------------------------------------------------- #
# Robot models as plain data
# --------------------------------------------------------------------------- #


def dump_model(robot: Any, constructor: str, notes: list[str]) -> dict[str, Any]:
    links = []
    for L in robot.links:
        links.append(
            {
                "joint": "P" if L.isprismatic else "R",
                "a": float(L.a),
                "alpha": float(L.alpha),
                "d": float(L.d),
                "theta": float(L.theta),
                "offset": float(L.offset),
                "qlim": [float(v) for v in L.qlim],
                "m": float(L.m),
                "r": np.asarray(L.r, float).reshape(3),
                "I": np.asarray(L.I, float).reshape(3, 3),
                "Jm": float(L.Jm),
                "G": float(L.G),
                "B": float(L.B),
                "Tc": np.asarray(L.Tc, float).reshape(2),
            }
        )
    return {
        "meta": meta(f"{robot.name} parameters from {constructor}", None, constructor=constructor),
        "name": robot.name,
        "manufacturer": robot.manufacturer,
        "convention": "modified" if robot.mdh else "standard",
        "n": robot.n,
        "gravity": np.asarray(robot.gravity, float),
        "base": robot.base.A,
        "tool": robot.tool.A,
        "poses": {k: np.asarray(v, float) for k, v in robot.configs.items()},
        "links": links,
        "notes": notes,
    }


COMMON_NOTES = [
    (
        "Per link, keys are rtb's names: a, alpha, d, theta (constant part), offset, qlim [lo, hi],"
        " m (mass), r (centre of mass in the link frame), I (3x3 inertia about the centre of mass,"
        " link-frame axes), Jm (motor inertia), G (gear ratio, may be negative), B (viscous friction,"
        " motor side), Tc ([Tc+, Tc-] Coulomb friction, motor side: Tc[0] applies when qd > 0,"
        " Tc[1] when qd < 0).  armkit's Robot.from_dh names: m->mass, r->com, I->inertia."
    ),
    "Revolute joint: theta = q + offset; prismatic joint: d = q + offset.",
    (
        "rtb's joint torque: tau = rigid-body RNE + G^2 Jm qdd + G^2 B qd + |G| Tc(sign qd)"
        " (Coulomb term 0 when qd == 0)."
    ),
    (
        "fkine: T = base . A1 ... An . tool.  gravity is the gravitational acceleration in the"
        " world frame."
    ),
]


def models() -> dict[str, Any]:
    import roboticstoolbox as rtb

    out = {}
    puma = rtb.models.DH.Puma560()
    out["puma560"] = (
        puma,
        dump_model(
            puma,
            "roboticstoolbox.models.DH.Puma560()",
            COMMON_NOTES
            + [
                "Standard DH: A_i = Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i).",
                "Includes the pedestal: d1 = 26.45 in = 0.67183 m (the MATLAB toolbox had d1 = 0).",
                (
                    "Link 1 has m = 0 and I = diag(0, 0.35, 0) (only the term about the joint-1 axis,"
                    " which is link 1's y axis since alpha1 = 90 deg); it is not a physical inertia."
                ),
                "Poses: qr = ready (arm vertical), qz = zero, qn = nominal, qs = stretched.",
            ],
        ),
    )
    panda = rtb.models.DH.Panda()
    out["panda"] = (
        panda,
        dump_model(
            panda,
            "roboticstoolbox.models.DH.Panda()",
            COMMON_NOTES
            + [
                (
                    "MODIFIED DH (Craig): A_i = Rx(alpha_{i-1}) Tx(a_{i-1}) Rz(theta_i) Tz(d_i); the"
                    " a and alpha stored in link i are a_{i-1} and alpha_{i-1}."
                ),
                (
                    "d7 = 0.107 m is the flange.  tool = Tz(0.103) Rz(-pi/4) (rtb: transl(0, 0, 0.103)"
                    " @ trotz(-pi/4)), the gripper centre; rtb's fkine and jacob0 include it."
                ),
                "No motor model: Jm = 0, G = 1, B = 0, Tc = 0 on every link.",
            ],
        ),
    )
    if hasattr(rtb.models.DH, "Stanford"):
        st = rtb.models.DH.Stanford()
        out["stanford"] = (
            st,
            dump_model(
                st,
                "roboticstoolbox.models.DH.Stanford()",
                COMMON_NOTES
                + [
                    "Standard DH.  Joint 3 is prismatic with constant theta = -pi/2 and a = 0.0203.",
                    "G = 1, B = 0, Tc = 0; Jm is set (motor inertia referred to the joint).",
                ],
            ),
        )
    return out


# --------------------------------------------------------------------------- #
# pinocchio model built from the dumped parameters (independent cross-check)
# --------------------------------------------------------------------------- #


def _se3(T: np.ndarray) -> Any:
    import pinocchio as pin

    return pin.SE3(np.asarray(T[:3, :3]), np.asarray(T[:3, 3]))


def _rz(t: float) -> np.ndarray:
    c, s = math.cos(t), math.sin(t)
    return np.array([[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]])


def _rx(t: float) -> np.ndarray:
    c, s = math.cos(t), math.sin(t)
    return np.array([[1, 0, 0, 0], [0, c, -s, 0], [0, s, c, 0], [0, 0, 0, 1.0]])


def _tr(x: float, y: float, z: float) -> np.ndarray:
    T = np.eye(4)
    T[:3, 3] = (x, y, z)
    return T


def pin_from_dump(dump: dict[str, Any], *, armature: bool = False) -> tuple[Any, Any, int]:
    """pin.Model from a parameter dump; returns (model, data, tool frame id).

    Each DH link is split into pre @ motion @ post, motion = Rz(q) or Tz(q):
      standard R: pre = I,                       post = Rz(off) Tz(d) Tx(a) Rx(alpha)
      standard P: pre = Rz(theta),               post = Tz(off) Tx(a) Rx(alpha)
      modified R: pre = Rx(alpha) Tx(a),         post = Rz(off) Tz(d)
      modified P: pre = Rx(alpha) Tx(a) Rz(theta), post = Tz(off)
    Joint i sits at post_{i-1} @ pre_i in joint i-1's frame (post_0 = base); link i's
    inertia, given in frame {i}, is moved into joint i's frame by post_i.
    """
    import pinocchio as pin

    model = pin.Model()
    model.gravity = pin.Motion(np.r_[dump["gravity"], 0, 0, 0])
    mdh = dump["convention"] == "modified"
    parent = 0
    prev_post = np.asarray(dump["base"], float)
    for i, L in enumerate(dump["links"]):
        a, al, d, th, off = L["a"], L["alpha"], L["d"], L["theta"], L["offset"]
        rev = L["joint"] == "R"
        if mdh:
            pre = _rx(al) @ _tr(a, 0, 0) @ (np.eye(4) if rev else _rz(th))
            post = _rz(off) @ _tr(0, 0, d) if rev else _tr(0, 0, off)
        else:
            pre = np.eye(4) if rev else _rz(th)
            post = (_rz(off) @ _tr(0, 0, d) if rev else _tr(0, 0, off)) @ _tr(a, 0, 0) @ _rx(al)
        jm = pin.JointModelRZ() if rev else pin.JointModelPZ()
        jid = model.addJoint(parent, jm, _se3(prev_post @ pre), f"j{i + 1}")
        inertia = pin.Inertia(L["m"], np.asarray(L["r"], float), np.asarray(L["I"], float))
        model.appendBodyToJoint(jid, _se3(post).act(inertia), pin.SE3.Identity())
        parent, prev_post = jid, post
    tool = prev_post @ np.asarray(dump["tool"], float)
    fid = model.addFrame(pin.Frame("tool", parent, _se3(tool), pin.FrameType.OP_FRAME))
    if armature:
        model.armature = np.array([L["G"] ** 2 * L["Jm"] for L in dump["links"]])
    return model, model.createData(), fid


def pin_fk_jac(model: Any, data: Any, fid: int, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    import pinocchio as pin

    pin.forwardKinematics(model, data, q)
    pin.updateFramePlacements(model, data)
    T = data.oMf[fid].homogeneous.copy()
    J = pin.computeFrameJacobian(model, data, q, fid, pin.LOCAL_WORLD_ALIGNED).copy()
    return T, J


def pin_dyn(model: Any, data: Any, q: np.ndarray, qd: np.ndarray, qdd: np.ndarray) -> dict:
    import pinocchio as pin

    n = model.nv
    tau = pin.rnea(model, data, q, qd, qdd).copy()
    M = pin.crba(model, data, q).copy()
    M = np.triu(M) + np.triu(M, 1).T
    g = pin.computeGeneralizedGravity(model, data, q).copy()
    c = pin.rnea(model, data, q, qd, np.zeros(n)).copy() - g
    return {"tau": tau, "M": M, "g": g, "c": c}


def rtb_friction(dump: dict[str, Any], qd: np.ndarray, qdd: np.ndarray) -> np.ndarray:
    """Motor inertia + friction as rtb documents it, from the dumped parameters."""
    out = np.zeros(len(dump["links"]))
    for j, L in enumerate(dump["links"]):
        G = L["G"]
        tc = L["Tc"][0] if qd[j] > 0 else (L["Tc"][1] if qd[j] < 0 else 0.0)
        out[j] = G**2 * L["Jm"] * qdd[j] + G**2 * L["B"] * qd[j] + abs(G) * tc
    return out


# --------------------------------------------------------------------------- #
# reference sets
# --------------------------------------------------------------------------- #


def random_q(rng: np.random.Generator, qlim: np.ndarray, count: int) -> np.ndarray:
    lo, hi = qlim
    return lo + (hi - lo) * rng.random((count, len(lo)))


def fk_set(robot: Any, dump: dict, seed: int, count: int, extra_notes: list[str]) -> dict:
    rng = np.random.default_rng(seed)
    Q = random_q(rng, robot.qlim, count)
    T = np.array([robot.fkine(q).A for q in Q])
    robot_nt = robot.copy()
    robot_nt.tool = np.eye(4)
    T_nt = np.array([robot_nt.fkine(q).A for q in Q])
    model, data, fid = pin_from_dump(dump)
    Tp = np.array([pin_fk_jac(model, data, fid, q)[0] for q in Q])
    return {
        "meta": meta(
            f"{robot.name}: forward kinematics T = fkine(q) from rtb",
            seed,
            sampling="q uniform in qlim (rng = numpy.random.default_rng(seed))",
        ),
        "convention": dump["convention"],
        "base": dump["base"],
        "tool": dump["tool"],
        "notes": [
            "T = base . A1 ... An . tool, exactly rtb's robot.fkine(q).A.",
            "T_no_tool = the same without the tool transform (base . A1 ... An).",
        ]
        + extra_notes,
        "q": Q,
        "T": T,
        "T_no_tool": T_nt,
        "crosscheck": {
            "pinocchio_max_abs_diff_T": float(np.max(np.abs(T - Tp))),
            "method": "pin.Model built programmatically from the peer_models JSON",
        },
    }


def jacobian_set(robot: Any, dump: dict, Q: np.ndarray, seed: int) -> dict:
    J = np.array([robot.jacob0(q) for q in Q])
    model, data, fid = pin_from_dump(dump)
    Jp = np.array([pin_fk_jac(model, data, fid, q)[1] for q in Q])
    # central finite differences of rtb's fkine for the linear rows
    h = 1e-6
    fd_err = 0.0
    for q, Jk in zip(Q, J):
        for i in range(robot.n):
            e = np.zeros(robot.n)
            e[i] = h
            dp = (robot.fkine(q + e).t - robot.fkine(q - e).t) / (2 * h)
            fd_err = max(fd_err, float(np.max(np.abs(dp - Jk[:3, i]))))
    return {
        "meta": meta(f"{robot.name}: geometric Jacobian jacob0(q) from rtb", seed),
        "notes": [
            (
                "J has shape (6, n), rows (vx, vy, vz, wx, wy, wz) in the base/world frame, for the"
                " origin of the end-effector frame (tool transform included; identity for PUMA)."
            ),
            "q are the same configurations as in puma560_fk.json.",
        ],
        "q": Q,
        "J": J,
        "crosscheck": {
            "pinocchio_max_abs_diff_J": float(np.max(np.abs(J - Jp))),
            "pinocchio_frame": "LOCAL_WORLD_ALIGNED",
            "finite_difference_max_abs_diff_linear_rows": fd_err,
        },
    }


def rigid_copy(robot: Any) -> Any:
    """rtb robot without friction and without motor inertia."""
    r = robot.nofriction(coulomb=True, viscous=True)
    for L in r.links:
        L.Jm = 0.0
    r.dynchanged()
    return r


def dynamics_set(robot: Any, dump: dict, seed: int, count: int) -> dict:
    rng = np.random.default_rng(seed)
    n = robot.n
    Q = random_q(rng, robot.qlim, count)
    QD = rng.uniform(-2.0, 2.0, (count, n))
    QDD = rng.uniform(-5.0, 5.0, (count, n))
    rigid = rigid_copy(robot)
    assert all(L.Jm == 0 and L.B == 0 and not np.any(L.Tc) for L in rigid.links)
    z = np.zeros(n)

    def rtb_sets(r: Any) -> dict:
        tau = np.array([r.rne(q, qd, qdd, gravity=GRAVITY) for q, qd, qdd in zip(Q, QD, QDD)])
        tau_py = np.array(
            [r.rne_python(q, qd, qdd, gravity=GRAVITY) for q, qd, qdd in zip(Q, QD, QDD)]
        )
        M = np.array([r.inertia(q) for q in Q])
        g = np.array([r.gravload(q, gravity=GRAVITY) for q in Q])
        c = np.array([r.rne(q, qd, z, gravity=[0, 0, 0]) for q, qd in zip(Q, QD)])
        return {"tau": tau, "tau_python": tau_py, "M": M, "g": g, "c": c}

    R = rtb_sets(rigid)
    F = rtb_sets(robot)

    # pinocchio: rigid body, and rigid body + armature + rtb's friction formula
    model, data, _ = pin_from_dump(dump)
    P = [pin_dyn(model, data, q, qd, qdd) for q, qd, qdd in zip(Q, QD, QDD)]
    Pt = np.array([p["tau"] for p in P])
    PM = np.array([p["M"] for p in P])
    Pg = np.array([p["g"] for p in P])
    Pc = np.array([p["c"] for p in P])
    fr = np.array([rtb_friction(dump, qd, qdd) for qd, qdd in zip(QD, QDD)])
    arm = np.diag([L["G"] ** 2 * L["Jm"] for L in dump["links"]])
    fr_c = np.array([rtb_friction(dump, qd, z) for qd in QD])

    def mx(a: np.ndarray, b: np.ndarray) -> float:
        return float(np.max(np.abs(a - b)))

    def rel(a: np.ndarray, b: np.ndarray) -> float:
        return float(np.max(np.abs(a - b)) / np.max(np.abs(b)))

    cross = {
        "rigid_rtb_rne_C_vs_rne_python_max_abs": mx(R["tau"], R["tau_python"]),
        "rigid_rtb_vs_pinocchio_max_abs_tau": mx(R["tau"], Pt),
        "rigid_rtb_vs_pinocchio_max_abs_M": mx(R["M"], PM),
        "rigid_rtb_vs_pinocchio_max_abs_g": mx(R["g"], Pg),
        "rigid_rtb_vs_pinocchio_max_abs_c": mx(R["c"], Pc),
        "rigid_rtb_vs_pinocchio_max_rel_tau": rel(R["tau"], Pt),
        "full_rtb_rne_C_vs_rne_python_max_abs": mx(F["tau"], F["tau_python"]),
        "full_rtb_vs_pinocchio_plus_formula_max_abs_tau": mx(F["tau"], Pt + fr),
        "full_rtb_vs_pinocchio_plus_armature_max_abs_M": mx(F["M"], PM + arm),
        "full_rtb_vs_pinocchio_max_abs_g": mx(F["g"], Pg),
        "full_rtb_vs_pinocchio_plus_formula_max_abs_c": mx(F["c"], Pc + fr_c),
        "method": "pin.Model built programmatically from the peer_models JSON (pin.rnea,"
        " pin.crba symmetrised, pin.computeGeneralizedGravity); 'formula' = G^2 Jm qdd +"
        " G^2 B qd + |G| Tc(sign qd) from the same JSON",
    }
    return {
        "meta": meta(
            f"{robot.name}: inverse dynamics, mass matrix, gravity torque from rtb",
            seed,
            sampling="q uniform in qlim, qd uniform in [-2, 2] rad/s, qdd uniform in"
            " [-5, 5] rad/s^2 (numpy.random.default_rng(seed), drawn in that order)",
        ),
        "gravity": GRAVITY,
        "notes": [
            (
                "rigid: rtb robot.nofriction(coulomb=True, viscous=True) with every link.Jm = 0:"
                " pure rigid-body Newton-Euler.  tau = rne(q, qd, qdd, gravity), M = inertia(q),"
                " g = gravload(q, gravity) = rne(q, 0, 0) (torque that holds the arm still),"
                " c = rne(q, qd, 0, gravity=0) = C(q, qd) qd."
            ),
            (
                "with_motor_and_friction: rtb's robot as shipped: tau = rigid + G^2 Jm qdd + G^2 B qd"
                " + |G| Tc(sign qd); M includes G^2 Jm on the diagonal; g equals the rigid g;"
                " c = rne(q, qd, 0, gravity=0) includes viscous and Coulomb friction."
            ),
            "tau = M qdd + c + g holds in each set (up to rounding).",
        ],
        "q": Q,
        "qd": QD,
        "qdd": QDD,
        "rigid": {"tau": R["tau"], "M": R["M"], "g": R["g"], "c": R["c"]},
        "with_motor_and_friction": {"tau": F["tau"], "M": F["M"], "g": F["g"], "c": F["c"]},
        "crosscheck": cross,
    }


def within_qlim_mod_2pi(q: np.ndarray, qlim: np.ndarray) -> bool:
    """True if every joint has some q + 2 pi k inside [lo, hi] (revolute joints)."""
    for qi, lo, hi in zip(q, qlim[0], qlim[1]):
        k = math.ceil((lo - qi) / (2 * math.pi))
        if qi + 2 * math.pi * k > hi:
            return False
    return True


CONFIGS = ["".join(c) for c in itertools.product("lr", "ud", "nf")]


def ikine_set(robot: Any, seed: int, count: int) -> dict:
    rng = np.random.default_rng(seed)
    Q = random_q(rng, robot.qlim, count)
    cases = []

    def wrapdiff(a: np.ndarray, b: np.ndarray) -> float:
        return float(np.max(np.abs(np.angle(np.exp(1j * (a - b))))))

    poses = [(q, robot.fkine(q).A) for q in Q]
    # two unreachable poses: beyond the reach, and inside the shoulder-offset cylinder
    far = np.eye(4)
    far[:3, 3] = (2.0, 0.0, 0.6718)
    inner = np.eye(4)
    inner[:3, 3] = (0.05, 0.0, 1.0)
    poses += [(None, far), (None, inner)]
    for q, T in poses:
        sols = {}
        matches = []
        for cfg in CONFIGS:
            s = robot.ikine_a(T, cfg)
            qs = np.asarray(s.q, float) if s.q is not None else np.full(robot.n, np.nan)
            fk_err = None
            in_lim = None
            if np.all(np.isfinite(qs)):
                fk_err = float(np.max(np.abs(robot.fkine(qs).A - T)))
                in_lim = within_qlim_mod_2pi(qs, robot.qlim)
                if q is not None and wrapdiff(qs, q) < 1e-6:
                    matches.append(cfg)
            sols[cfg] = {
                "q": qs,
                "success": bool(s.success),
                "residual": float(s.residual),
                "reason": s.reason or "",
                "fk_max_abs_err": fk_err,
                "within_qlim_mod_2pi": in_lim,
            }
        cases.append(
            {
                "q_true": q if q is not None else None,
                "T": T,
                "reachable": q is not None,
                "configs_matching_q_true": matches,
                "solutions": sols,
            }
        )
    return {
        "meta": meta(f"{robot.name}: analytic IK ikine_a(T, config) from rtb", seed),
        "config_letters": {
            "l": "left-handed (lefty)",
            "r": "right-handed (righty)",
            "u": "elbow up (above)",
            "d": "elbow down (below)",
            "n": "wrist not flipped (noflip): rtb takes R.eul()",
            "f": "wrist flipped (flip): rtb takes R.eul(flip=True)",
        },
        "configs": CONFIGS,
        "notes": [
            (
                "T = fkine(q_true) with q_true uniform in qlim; the last two cases are unreachable"
                " (q_true null): one beyond the reach, one inside the shoulder-offset cylinder."
            ),
            (
                "solutions[cfg].q is rtb's answer (null entries = NaN = no solution); rtb ignores"
                " joint limits; angles are wrapped by rtb (first three to [-pi, pi), wrist from"
                " ZYZ Euler angles), so compare modulo 2 pi."
            ),
            (
                "configs_matching_q_true: the config strings whose solution equals q_true modulo"
                " 2 pi (within 1e-6 rad): rtb's label of the configuration q_true is in."
            ),
            "fk_max_abs_err = max |fkine(q_sol) - T| over the 16 entries.",
            (
                "within_qlim_mod_2pi: every joint of the solution, shifted by some multiple of"
                " 2 pi, lies inside qlim (null when there is no solution)."
            ),
        ],
        "cases": cases,
    }


def scurve_set(seed: int) -> dict:
    from ruckig import InputParameter, Result, Ruckig, Trajectory

    rng = np.random.default_rng(seed)

    def solve(dist: np.ndarray, v: np.ndarray, a: np.ndarray, j: np.ndarray) -> Trajectory:
        n = len(dist)
        inp = InputParameter(n)
        inp.current_position = [0.0] * n
        inp.current_velocity = [0.0] * n
        inp.current_acceleration = [0.0] * n
        inp.target_position = list(map(float, dist))
        inp.target_velocity = [0.0] * n
        inp.target_acceleration = [0.0] * n
        inp.max_velocity = list(map(float, v))
        inp.max_acceleration = list(map(float, a))
        inp.max_jerk = list(map(float, j))
        tr = Trajectory(n)
        res = Ruckig(n).calculate(inp, tr)
        assert res in (Result.Working, Result.Finished), res
        return tr

    single = []
    kinds = ["random"] * 24 + ["short (vmax not reached)"] * 3 + ["amax not reached"] * 3
    for kind in kinds:
        v = rng.uniform(0.2, 3.0)
        a = rng.uniform(0.5, 10.0)
        jk = rng.uniform(2.0, 100.0)
        dist = rng.uniform(0.05, 5.0) * rng.choice([-1.0, 1.0])
        if kind.startswith("short"):
            dist = math.copysign(0.2 * v * v / a, dist)
        elif kind.startswith("amax"):
            jk = 0.5 * a * a / v  # a^2/j = 2 v > v: the jerk phases alone would exceed vmax
            # long enough to cruise at vmax (pure-jerk ramp to vmax covers v sqrt(v/j))
            dist = math.copysign(3.0 * v * math.sqrt(v / jk), dist)
        tr = solve(np.array([dist]), np.array([v]), np.array([a]), np.array([jk]))
        T = tr.duration
        ts = np.linspace(0.0, T, 11)
        samples = [tr.at_time(float(t)) for t in ts]
        single.append(
            {
                "kind": kind,
                "distance": dist,
                "vmax": v,
                "amax": a,
                "jmax": jk,
                "duration": T,
                "profile": str(tr.profiles[0][0]).split()[0],
                "sample_t": ts,
                "sample_q": [s[0][0] for s in samples],
                "sample_qd": [s[1][0] for s in samples],
                "sample_qdd": [s[2][0] for s in samples],
            }
        )
    multi = []
    for _ in range(5):
        n = 6
        v = rng.uniform(0.5, 3.0, n)
        a = rng.uniform(1.0, 10.0, n)
        jk = rng.uniform(5.0, 100.0, n)
        dist = rng.uniform(-3.0, 3.0, n)
        tr = solve(dist, v, a, jk)
        indep = [
            solve(dist[i : i + 1], v[i : i + 1], a[i : i + 1], jk[i : i + 1]).duration
            for i in range(n)
        ]
        multi.append(
            {
                "distance": dist,
                "vmax": v,
                "amax": a,
                "jmax": jk,
                "duration": tr.duration,
                "independent_min_durations": np.asarray(tr.independent_min_durations, float),
                "independent_1dof_durations": np.asarray(indep, float),
            }
        )
    return {
        "meta": meta(
            "ruckig minimum-time rest-to-rest jerk-limited (S-curve) moves",
            seed,
            ruckig_call="Ruckig(n).calculate(InputParameter(n), Trajectory(n)); position"
            " interface, Synchronization.Time (default), continuous duration; start at 0 with"
            " zero velocity/acceleration, target velocity/acceleration 0",
        ),
        "notes": [
            (
                "single: 1-DOF moves from 0 to distance with |qd| <= vmax, |qdd| <= amax,"
                " |jerk| <= jmax; duration is ruckig's minimum time; sample_* are ruckig's"
                " trajectory.at_time at 11 evenly spaced times from 0 to duration (a time-optimal"
                " rest-to-rest profile is unique, so the samples are comparable)."
            ),
            (
                "kind 'short': distance = 0.2 vmax^2/amax, vmax is not reached; kind 'amax not"
                " reached': jmax = amax^2/(2 vmax) and distance = 3 vmax sqrt(vmax/jmax), amax is"
                " not reached but vmax is (a cruise phase exists)."
            ),
            (
                "multi: 6-DOF time-synchronised moves; duration = ruckig's synchronised duration"
                " (for rest-to-rest this equals max of the independent minimum durations);"
                " per-DOF profiles of the non-limiting DOFs are not unique and are not stored."
            ),
            "profile: ruckig's profile label for the 1-DOF move (informational).",
        ],
        "single": single,
        "multi": multi,
    }


def main() -> None:
    ms = models()
    for key, (_, dump) in ms.items():
        write_json(MODELS / f"{key}.json", dump)

    puma, puma_dump = ms["puma560"]
    panda, panda_dump = ms["panda"]

    pfk = fk_set(
        puma, puma_dump, 560, 50, ["PUMA 560: base and tool are identity, so T == T_no_tool."]
    )
    write_json(HERE / "puma560_fk.json", pfk)
    write_json(
        HERE / "panda_fk.json",
        fk_set(
            panda,
            panda_dump,
            7,
            50,
            [
                (
                    "Panda (modified DH): T includes tool = Tz(0.103) Rz(-pi/4) as rtb applies it;"
                    " T_no_tool ends at frame 7 (the flange, d7 = 0.107)."
                )
            ],
        ),
    )
    if "stanford" in ms:
        st, st_dump = ms["stanford"]
        write_json(
            HERE / "stanford_fk.json",
            fk_set(st, st_dump, 1969, 50, ["Stanford arm: joint 3 prismatic."]),
        )

    write_json(
        HERE / "puma560_jacobian.json", jacobian_set(puma, puma_dump, np.asarray(pfk["q"]), 560)
    )
    write_json(HERE / "puma560_dynamics.json", dynamics_set(puma, puma_dump, 5600, 50))
    write_json(HERE / "panda_dynamics.json", dynamics_set(panda, panda_dump, 77, 30))
    write_json(HERE / "puma560_ikine_a.json", ikine_set(puma, 56, 20))
    write_json(HERE / "scurve_ruckig.json", scurve_set(2024))


if __name__ == "__main__":
    main()

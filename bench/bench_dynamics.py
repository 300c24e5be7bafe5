"""Dynamics and differential motion: armkit beside pinocchio and roboticstoolbox-python.

    .venv-bench/bin/python bench/bench_dynamics.py [--quick]

PUMA 560 rigid body (motor inertia and friction removed from all three models). Single calls
(median us per call), batched calls (per-state us, armkit's batch kernels against the peers'
single calls in a Python loop) and one second of simulated motion at dt = 1 ms with RK4
(pinocchio: its ABA in a Python RK4 loop). Ratios are peer time / armkit time (> 1: armkit
faster).
"""
from __future__ import annotations

import dataclasses
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
# the armkit of this checkout (the bench venv's own armkit may be another tree's)
sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "src"))

from peers import (
    alternate_us,
    bench_args,
    load_peer_model,
    load_peers,
    print_table,
    ratio,
    record,
    timeit_us,
    urdf_from_dump,
)


def rigid_armkit(name: str = "puma560"):  # type: ignore[no-untyped-def]
    from armkit.models import get

    r = get(name)
    links = [dataclasses.replace(lk, Jm=0.0, B=0.0, Tc=(0.0, 0.0)) for lk in r.links]
    return r.replace(links=links, name=f"{name}-rigid")


def pin_model(name: str = "puma560"):  # type: ignore[no-untyped-def]
    import pinocchio as pin

    model = pin.buildModelFromXML(urdf_from_dump(load_peer_model(name)))
    model.gravity = pin.Motion(np.array([0, 0, -9.81, 0, 0, 0]))
    return model, model.createData()


def rtb_model():  # type: ignore[no-untyped-def]
    import roboticstoolbox as rtb

    r = rtb.models.DH.Puma560().nofriction(coulomb=True, viscous=True)
    for lk in r.links:
        lk.Jm = 0.0
    return r


def _batched(r, pin, m, d, N, rng, T):  # type: ignore[no-untyped-def]
    """Rows of the batched table for N states."""
    rows = []
    Q, QD, QDD = (rng.uniform(-1, 1, (N, 6)) for _ in range(3))
    TAU = r.inverse_dynamics(Q, QD, QDD)
    out, outM = np.empty((N, 6)), np.empty((N, 6, 6))
    rnea, crba, aba = (pin.rnea, pin.crba, pin.aba) if pin else (None, None, None)

    def pin_rnea_loop() -> None:
        for k in range(N):
            out[k] = rnea(m, d, Q[k], QD[k], QDD[k])

    def pin_crba_loop() -> None:
        for k in range(N):
            outM[k] = crba(m, d, Q[k])

    def pin_aba_loop() -> None:
        for k in range(N):
            out[k] = aba(m, d, Q[k], QD[k], TAU[k])

    batch = [
        ("RNEA", lambda: r.inverse_dynamics(Q, QD, QDD), pin_rnea_loop),
        ("mass matrix", lambda: r.mass_matrix(Q), pin_crba_loop),
        ("forward dynamics", lambda: r.forward_dynamics(Q, QD, TAU), pin_aba_loop),
    ]
    from armkit.dynamics import _kernels as K

    threshold = K.PARALLEL_MIN
    for name, fa, fp in batch:
        ta = T(fa) / N
        K.PARALLEL_MIN = 1 << 62      # every batch on the calling thread
        try:
            t1 = T(fa) / N
        finally:
            K.PARALLEL_MIN = threshold
        tp = T(fp) / N if pin else None
        rows.append((f"{name}, N = {N}", ta, t1, tp, ratio(tp, ta), ratio(tp, t1)))
    return rows


def single_rows(name: str, pin, rounds: int = 5) -> list[tuple]:  # type: ignore[no-untyped-def]
    """One state, robot.method against Pinocchio built from the same DH table (rigid
    body), medians of ``rounds`` alternating rounds; each row recorded for the summary."""
    r = rigid_armkit(name)
    m, d = pin_model(name)
    rng = np.random.default_rng(0)
    n = r.n
    q, qd, qdd = (rng.uniform(-1, 1, n) for _ in range(3))
    tau = r.inverse_dynamics(q, qd, qdd)
    tool = m.getFrameId("tool")
    world = pin.ReferenceFrame.LOCAL_WORLD_ALIGNED
    # the same numbers first
    assert np.allclose(pin.rnea(m, d, q, qd, qdd), tau, atol=1e-10)
    assert np.allclose(np.triu(pin.crba(m, d, q)), np.triu(r.mass_matrix(q)), atol=1e-10)
    assert np.allclose(pin.aba(m, d, q, qd, tau), qdd, atol=1e-8)
    assert np.allclose(pin.computeGeneralizedGravity(m, d, q), r.gravity_torque(q),
                       atol=1e-10)
    assert np.allclose(pin.computeFrameJacobian(m, d, q, tool, world), r.jacobian(q),
                       atol=1e-10)
    pin.forwardKinematics(m, d, q)
    pin.updateFramePlacement(m, d, tool)
    assert np.allclose(d.oMf[tool].homogeneous, r.fk(q), atol=1e-10)
    fk, ufp = pin.forwardKinematics, pin.updateFramePlacement

    def pin_fk():  # type: ignore[no-untyped-def]
        fk(m, d, q)
        return ufp(m, d, tool).homogeneous

    calls = [
        ("robot.fk", lambda: r.fk(q), "pin forwardKinematics + frame pose", pin_fk),
        ("robot.jacobian", lambda: r.jacobian(q),
         "pin computeFrameJacobian LOCAL_WORLD_ALIGNED",
         lambda: pin.computeFrameJacobian(m, d, q, tool, world)),
        ("robot.inverse_dynamics", lambda: r.inverse_dynamics(q, qd, qdd), "pin rnea",
         lambda: pin.rnea(m, d, q, qd, qdd)),
        # pin's crba fills the upper triangle (the symmetrising copy, in C++, is a few ns;
        # in numpy it would cost more than the call): timed bare, checked symmetrised above
        ("robot.mass_matrix", lambda: r.mass_matrix(q), "pin crba",
         lambda: pin.crba(m, d, q)),
        ("robot.gravity_torque", lambda: r.gravity_torque(q),
         "pin computeGeneralizedGravity", lambda: pin.computeGeneralizedGravity(m, d, q)),
        ("robot.forward_dynamics", lambda: r.forward_dynamics(q, qd, tau), "pin aba",
         lambda: pin.aba(m, d, q, qd, tau)),
    ]
    rows = []
    label = {"puma560": "PUMA 560", "panda": "Panda"}.get(name, name)
    for call, fa, peer, fp in calls:
        from peers import loadavg

        la = loadavg()
        ta, tp = alternate_us(fa, fp, rounds=rounds)
        rows.append((f"{la:.2f}", ta / tp, label, call, ta, peer, tp))
        record(f"{label} {call}, one state", ta, peer, tp, 1.0, group="dynamics", load=la)
    return rows


def main(argv: list[str] | None = None) -> None:
    args = bench_args(argv, __doc__.splitlines()[0])
    peers = load_peers(["pinocchio", "roboticstoolbox"], verbose=True)
    pin, rtbm = peers["pinocchio"], peers["roboticstoolbox"]
    from armkit.dynamics import rne
    from armkit.kinematics.jacobian import jacobian

    r = rigid_armkit()
    rng = np.random.default_rng(0)
    q, qd, qdd = (rng.uniform(-1, 1, 6) for _ in range(3))
    tau = r.inverse_dynamics(q, qd, qdd)
    rep = 3 if args.quick else 7
    T = lambda f: timeit_us(f, repeat=rep)

    # correctness first: the three agree
    if pin is not None:
        m, d = pin_model()
        assert np.allclose(pin.rnea(m, d, q, qd, qdd), tau, atol=1e-10)
        assert np.allclose(np.triu(pin.crba(m, d, q)), np.triu(r.mass_matrix(q)), atol=1e-10)
        assert np.allclose(pin.aba(m, d, q, qd, tau), qdd, atol=1e-8)
        # the tool point's Jacobian in world-aligned axes: armkit's base-frame Jacobian
        tool = m.getFrameId("tool")
        world = pin.ReferenceFrame.LOCAL_WORLD_ALIGNED
        assert np.allclose(pin.computeFrameJacobian(m, d, q, tool, world), r.jacobian(q),
                           atol=1e-10)
    if rtbm is not None:
        rr = rtb_model()
        assert np.allclose(rr.rne(q, qd, qdd), tau, atol=1e-10)

    if pin is not None:
        rows = single_rows("puma560", pin) + single_rows("panda", pin)
        print_table(rows, ["load avg", "armkit / pin", "robot", "call", "armkit us", "pin",
                           "pin us"],
                    title="single calls through the Robot methods against Pinocchio from the "
                          "same DH table (rigid body; medians of five alternating rounds; "
                          "goal armkit / pin <= 1.0)")
    rows = []
    calls = [
        ("inverse dynamics (RNEA)", lambda: rne.inverse_dynamics(r, q, qd, qdd),
         lambda: r.inverse_dynamics(q, qd, qdd),
         (lambda: pin.rnea(m, d, q, qd, qdd)) if pin else None,
         (lambda: rr.rne(q, qd, qdd)) if rtbm else None),
        ("mass matrix (CRBA)", lambda: rne.mass_matrix(r, q), lambda: r.mass_matrix(q),
         (lambda: pin.crba(m, d, q)) if pin else None,
         (lambda: rr.inertia(q)) if rtbm else None),
        ("forward dynamics (ABA)", lambda: rne.forward_dynamics(r, q, qd, tau),
         lambda: r.forward_dynamics(q, qd, tau),
         (lambda: pin.aba(m, d, q, qd, tau)) if pin else None,
         (lambda: rr.accel(q, qd, tau)) if rtbm else None),
        ("gravity torque", lambda: rne.gravity_torque(r, q), lambda: r.gravity_torque(q),
         (lambda: pin.computeGeneralizedGravity(m, d, q)) if pin else None,
         (lambda: rr.gravload(q)) if rtbm else None),
        ("Jacobian (base frame)", lambda: jacobian(r, q), lambda: r.jacobian(q),
         (lambda: pin.computeFrameJacobian(m, d, q, tool, world)) if pin else None,
         (lambda: rr.jacob0(q)) if rtbm else None),
    ]
    for name, fa, fm, fp, fr in calls:
        ta, tm = T(fa), T(fm)
        tp = T(fp) if fp else None
        tr = T(fr) if fr else None
        rows.append((name, ta, tm, tp, tr, ratio(tp, ta), ratio(tp, tm), ratio(tr, tm)))
    print_table(rows, ["single call (us)", "armkit fn", "robot.method", "pin", "rtb",
                       "pin/fn", "pin/method", "rtb/method"],
                title="PUMA 560 rigid body, one state (target: pin/x >= 0.5, rtb/x > 1)")

    rows = []
    for N in ((1000,) if args.quick else (1000, 10000)):
        rows += _batched(r, pin, m if pin else None, d if pin else None, N, rng, T)
    import os

    cores = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count()
    print_table(rows, ["batched (us per state)", f"armkit (automatic, up to {cores} threads)",
                       "armkit (1 thread)", "pin loop", "pin/armkit", "pin/armkit 1 thread"],
                title="batched calls (target: pin/armkit >= 10)")

    # one second at dt = 1 ms, RK4, free motion from the 'nominal' pose
    q0 = np.array(r.poses["nominal"])
    v0 = np.zeros(6)
    import armkit

    def ak_free() -> None:
        armkit.simulate(r, q0, v0, t_end=1.0, dt=1e-3)

    zero = np.zeros(6)

    def ak_callable() -> None:
        armkit.simulate(r, q0, v0, t_end=1.0, dt=1e-3, torque=lambda t, x, v: zero)

    def pin_rk4() -> None:
        h = 1e-3
        x, v = q0.copy(), v0.copy()
        for _ in range(1000):
            a1 = pin.aba(m, d, x, v, zero)
            x2, v2 = x + 0.5 * h * v, v + 0.5 * h * a1
            a2 = pin.aba(m, d, x2, v2, zero)
            x3, v3 = x + 0.5 * h * v2, v + 0.5 * h * a2
            a3 = pin.aba(m, d, x3, v3, zero)
            x4, v4 = x + h * v3, v + h * a3
            a4 = pin.aba(m, d, x4, v4, zero)
            x = x + h / 6 * (v + 2 * v2 + 2 * v3 + v4)
            v = v + h / 6 * (a1 + 2 * a2 + 2 * a3 + a4)

    ak_free()
    ak_callable()
    r_sim = min(T(ak_free), T(ak_free)) / 1e6
    r_call = T(ak_callable) / 1e6
    p_sim = T(pin_rk4) / 1e6 if pin else None
    # the two integrations agree
    if pin is not None:
        run = armkit.simulate(r, q0, v0, t_end=1.0, dt=1e-3)
        h = 1e-3
        x, v = q0.copy(), v0.copy()
        for _ in range(1000):
            a1 = pin.aba(m, d, x, v, zero)
            x2, v2 = x + 0.5 * h * v, v + 0.5 * h * a1
            a2 = pin.aba(m, d, x2, v2, zero)
            x3, v3 = x + 0.5 * h * v2, v + 0.5 * h * a2
            a3 = pin.aba(m, d, x3, v3, zero)
            x4, v4 = x + h * v3, v + h * a3
            a4 = pin.aba(m, d, x4, v4, zero)
            x = x + h / 6 * (v + 2 * v2 + 2 * v3 + v4)
            v = v + h / 6 * (a1 + 2 * a2 + 2 * a3 + a4)
        assert np.allclose(run.q[-1], x, atol=1e-8), (run.q[-1], x)
    print_table([("armkit.simulate, free motion (compiled loop)", r_sim, p_sim,
                  ratio(p_sim, r_sim)),
                 ("armkit.simulate, torque callable (Python loop)", r_call, p_sim,
                  ratio(p_sim, r_call))],
                ["1 s at dt = 1 ms, RK4 (s)", "armkit", "pin RK4 loop", "pin/armkit"],
                title="simulation (target: pin/armkit >= 0.5)")

    # friction with stiction (the full PUMA 560 model): the adaptive integrator through the
    # stick/slip events against the same run without friction
    from armkit.models import get

    full = get("puma560")
    qn = np.array(full.poses["nominal"])
    vn = np.array([0.5, -0.3, 0.4, 1.0, -1.0, 1.0])
    rows = []
    for label, kw in (("adaptive, no friction", {"friction": False}),
                      ("adaptive, friction with stiction", {}),
                      ("RK4 dt = 1 ms, friction with stiction", {"method": "rk4"})):
        kw = {"method": "adaptive", **kw}
        run = armkit.simulate(full, qn, vn, t_end=1.0, dt=1e-3, **kw)
        t_run = T(lambda kw=kw: armkit.simulate(full, qn, vn, t_end=1.0, dt=1e-3, **kw)) / 1e6
        rows.append((label, t_run, run.steps, run.nfev))
    print_table(rows, ["1 s of PUMA 560 from 'nominal' in motion", "time (s)", "steps",
                       "fd evaluations"], title="simulation with friction")
    _ = time


if __name__ == "__main__":
    main()

"""``armkit jacobian | dynamics | simulate`` and the dynamics figures."""
from __future__ import annotations

import json

import numpy as np
import pytest

from armkit.cli import main
from armkit.models import get


def run(capsys, *argv: str) -> tuple[int, str]:  # type: ignore[no-untyped-def]
    code = main(list(argv))
    return code, capsys.readouterr().out


def test_jacobian_json(capsys) -> None:  # type: ignore[no-untyped-def]
    code, out = run(capsys, "jacobian", "planar2", "0", "0", "--task", "vx vy", "--json")
    d = json.loads(out)
    assert code == 0 and d["singular"] and d["rank"] == 1
    assert d["lost_directions"][0]["name"].startswith("radial")
    np.testing.assert_allclose(d["J"], get("planar2").jacobian([0, 0]))
    code, _ = run(capsys, "jacobian", "planar2", "0", "0", "--task", "vx vy", "--strict")
    assert code == 1


def test_jacobian_text_degrees(capsys) -> None:  # type: ignore[no-untyped-def]
    code, out = run(capsys, "jacobian", "planar2", "0", "90", "--deg", "--task", "vx vy")
    assert code == 0 and "manipulability (Yoshikawa): 1" in out and "regular" in out


def test_dynamics_json_matches_api(capsys) -> None:  # type: ignore[no-untyped-def]
    r = get("puma560")
    q, qd = [0.1, 0.5, -0.4, 0.2, 0.3, 0.1], [0.5] * 6
    code, out = run(capsys, "dynamics", "puma560", *map(str, q), "--qd", *map(str, qd),
                    "--json")
    d = json.loads(out)
    assert code == 0
    np.testing.assert_allclose(d["tau"], r.inverse_dynamics(q, qd, np.zeros(6)), rtol=1e-12)
    np.testing.assert_allclose(d["M"], r.mass_matrix(q), rtol=1e-12)
    np.testing.assert_allclose(d["gravity_torque"], r.gravity_torque(q), rtol=1e-12)
    code, out = run(capsys, "dynamics", "puma560", *map(str, q), "--payload", "2")
    assert code == 0 and "2 kg payload" in out


def test_dynamics_bad_input(capsys) -> None:  # type: ignore[no-untyped-def]
    assert main(["dynamics", "puma560", "0", "0"]) == 2
    assert main(["dynamics", "planar2", "0", "0", "--qd", "1"]) == 2
    capsys.readouterr()


def test_simulate_hold_and_plot(capsys, tmp_path) -> None:  # type: ignore[no-untyped-def]
    png = tmp_path / "run.png"
    code, out = run(capsys, "simulate", "puma560", "--hold", "--t-end", "0.2", "--plot",
                    str(png), "--json")
    d = json.loads(out)
    assert code == 0 and d["ok"] and png.stat().st_size > 1000
    np.testing.assert_allclose(d["q_final"], get("puma560").poses["ready"], atol=1e-9)


def test_simulate_target_pd(capsys) -> None:  # type: ignore[no-untyped-def]
    code, out = run(capsys, "simulate", "planar2", "--q0", "0", "0", "--target", "30", "-30",
                    "--deg", "--t-end", "4", "--dt", "0.002", "--json")
    d = json.loads(out)
    assert code == 0
    np.testing.assert_allclose(d["q_final"], [30, -30], atol=0.05)


def test_simulate_bad_input(capsys) -> None:  # type: ignore[no-untyped-def]
    assert main(["simulate", "planar2", "--hold", "--target", "0", "0"]) == 2
    assert main(["simulate", "planar2", "--t-end", "-1"]) == 2
    capsys.readouterr()


def test_geared_link_plot(tmp_path) -> None:  # type: ignore[no-untyped-def]
    from armkit.dynamics.gearbox import GearedLink
    from armkit.plot.dynamics import geared_link, simulation

    fig = geared_link(GearedLink(), 1.0, t_end=1.0, path=str(tmp_path / "g.png"))
    assert (tmp_path / "g.png").stat().st_size > 1000
    assert "sin theta" in fig._suptitle.get_text()
    run_ = GearedLink().simulate(0.3, t_end=0.5, dt=0.01)
    fig = simulation(run_, joints=[0], torque=False, deg=True)
    assert [ax.get_ylabel() for ax in fig.axes] == ["q (deg)", "qd (deg/s)"]
    with pytest.raises(ValueError):
        simulation(run_, joints=[3])

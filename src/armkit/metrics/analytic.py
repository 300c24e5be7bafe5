"""Closed-form work envelopes of the basic arms, to compare with the sampled ones.

* cartesian (PPP): a box (a parallelepiped when the axes are not orthogonal);
* cylindrical (RPP: a base rotation, a vertical and a radial slide): a cylindrical shell
  sector, r_lo <= r <= r_hi, z_lo <= z <= z_hi;
* spherical (RRP: a base rotation, an elevation joint whose axis meets the base axis, a
  radial slide through that point): a spherical shell sector about that point.

The shape and its dimensions are read off the robot's own kinematics (fk at a few
configurations), never from its name, and then checked against fk at random
configurations; a robot that is not such an arm raises :class:`~armkit.errors.ParameterError`.

>>> from armkit.models import get
>>> env = analytic_envelope(get("cylindrical3"))
>>> env.kind, round(env.volume, 6), env.reach_horizontal, env.stroke_vertical
('cylinder shell', 1.884956, 0.8, 1.0)
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import TYPE_CHECKING, Any, Mapping

import numpy as np

from armkit.errors import ParameterError
from armkit.metrics.envelope import WorkspaceResult, joint_box, workspace

if TYPE_CHECKING:  # pragma: no cover
    from armkit.model.robot import Robot

#: geometric tolerance (m, rad) of the shape detection and of the fk check
TOL = 1e-9


@dataclass(frozen=True)
class AnalyticEnvelope:
    """A closed-form work envelope (base frame; m, m^3, rad).

    Attributes
    ----------
    kind : {"box", "cylinder shell", "sphere shell"}
    volume : float
    reach_horizontal, reach_vertical, stroke_horizontal, stroke_vertical : float
        As defined in :mod:`armkit.metrics.envelope`.
    params : mapping
        The dimensions: ``r_lo``, ``r_hi``, ``z_lo``, ``z_hi``, ``azimuth`` for the cylinder;
        ``centre_z``, ``rho_lo``, ``rho_hi``, ``polar`` (intervals of the angle from the base
        z axis), ``azimuth`` for the sphere; ``p0``, ``U`` for the box (p = p0 + U t,
        0 <= t <= 1).
    """

    kind: str
    volume: float
    reach_horizontal: float
    reach_vertical: float
    stroke_horizontal: float
    stroke_vertical: float
    params: Mapping[str, Any] = field(default_factory=dict)

    def distance_outside(self, points: object) -> np.ndarray:
        """How far (m) each base-frame point (N, 3) lies outside the envelope (0 inside).

        Exact for the shells' radial and axial directions and for an orthogonal box; the
        angular limits of a partial sector are not measured.
        """
        p = np.asarray(points, dtype=np.float64).reshape(-1, 3)
        P = self.params
        if self.kind == "box":
            t = np.linalg.solve(P["U"], (p - P["p0"]).T).T
            return np.linalg.norm((t - np.clip(t, 0.0, 1.0)) @ P["U"].T, axis=1)
        if self.kind == "cylinder shell":
            r = np.hypot(p[:, 0], p[:, 1])
            dr = np.maximum(0.0, np.maximum(P["r_lo"] - r, r - P["r_hi"]))
            dz = np.maximum(0.0, np.maximum(P["z_lo"] - p[:, 2], p[:, 2] - P["z_hi"]))
            return np.hypot(dr, dz)
        v = p - np.array([0.0, 0.0, P["centre_z"]])
        rho = np.linalg.norm(v, axis=1)
        theta = np.arctan2(np.hypot(v[:, 0], v[:, 1]), v[:, 2])
        drho = np.maximum(0.0, np.maximum(P["rho_lo"] - rho, rho - P["rho_hi"]))
        dth = np.full(len(p), np.inf)
        for a, b in P["polar"]:
            dth = np.minimum(dth, np.maximum(0.0, np.maximum(a - theta, theta - b)))
        return np.hypot(drho, rho * np.sin(np.minimum(dth, math.pi / 2)))


def _interval_sin_integral(a: float, b: float) -> float:
    return math.cos(a) - math.cos(b)


def _intersect(i: tuple[float, float], j: tuple[float, float]) -> tuple[float, float] | None:
    a, b = max(i[0], j[0]), min(i[1], j[1])
    return (a, b) if b > a else None


def _fold(lo: float, hi: float) -> tuple[tuple[float, float] | None, tuple[float, float] | None]:
    """Signed elevation interval [lo, hi] within [-pi, pi] -> polar intervals for beta >= 0
    and for beta <= 0 (the far side of the base axis)."""
    pos = _intersect((lo, hi), (0.0, math.pi))
    neg_raw = _intersect((lo, hi), (-math.pi, 0.0))
    neg = (0.0 - neg_raw[1], 0.0 - neg_raw[0]) if neg_raw else None
    return pos, neg


def _fk_points(robot: "Robot", q: np.ndarray) -> np.ndarray:
    p = robot.fk(np.atleast_2d(q))[:, :3, 3]
    return (p - robot.base[:3, 3]) @ robot.base[:3, :3]


def _axis1_is_base_z(robot: "Robot") -> None:
    from armkit.kinematics.jacobian import joint_axes

    z, o, _ = joint_axes(robot, robot.pose("ready"))
    zb, ob = robot.base[:3, :3].T @ z[0], robot.base[:3, :3].T @ (o[0] - robot.base[:3, 3])
    if abs(abs(zb[2]) - 1.0) > TOL or math.hypot(ob[0], ob[1]) > TOL:
        raise ParameterError(f"{robot.name}: joint 1 does not turn about the base z axis, so "
                             f"its envelope is not a basic cylinder or sphere shell")


def _box(robot: "Robot", lo: np.ndarray, span: np.ndarray) -> AnalyticEnvelope:
    p0 = _fk_points(robot, lo)[0]
    U = np.stack([_fk_points(robot, lo + span * np.eye(3)[i])[0] - p0 for i in range(3)], 1)
    corners = np.array([p0 + U @ np.array(c) for c in np.ndindex(2, 2, 2)])
    r = np.hypot(corners[:, 0], corners[:, 1])
    r_min = _polygon_distance_to_origin(corners[:, :2])
    env = AnalyticEnvelope(
        "box", float(abs(np.linalg.det(U))), float(r.max()), float(corners[:, 2].max()),
        float(r.max() - r_min), float(np.ptp(corners[:, 2])),
        MappingProxyType({"p0": p0, "U": U}))
    t = np.random.default_rng(7).random((64, 3))
    got = _fk_points(robot, lo + span * t)
    if np.abs(got - (p0 + t @ U.T)).max() > TOL * 10:
        raise ParameterError(f"{robot.name}: PPP arm whose tool point is not affine in q; no "
                             f"box envelope")
    return env


def _polygon_distance_to_origin(xy: np.ndarray) -> float:
    """Distance from (0, 0) to the convex hull of 2-D points (0 when inside)."""
    pts = sorted(set(map(tuple, np.round(xy, 15))))
    if len(pts) == 1:
        return math.hypot(*pts[0])

    def cross(o: Any, a: Any, b: Any) -> float:
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    lower: list[Any] = []
    upper: list[Any] = []
    for pnt in pts:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], pnt) <= 0:
            lower.pop()
        lower.append(pnt)
    for pnt in reversed(pts):
        while len(upper) >= 2 and cross(upper[-2], upper[-1], pnt) <= 0:
            upper.pop()
        upper.append(pnt)
    hull = lower[:-1] + upper[:-1]
    if len(hull) >= 3 and all(cross(hull[i], hull[(i + 1) % len(hull)], (0.0, 0.0)) >= 0
                              for i in range(len(hull))):
        return 0.0
    best = math.inf
    for i in range(len(hull)):
        a, b = np.array(hull[i]), np.array(hull[(i + 1) % len(hull)])
        ab = b - a
        t = 0.0 if not ab.any() else float(np.clip(-a @ ab / (ab @ ab), 0.0, 1.0))
        best = min(best, float(np.linalg.norm(a + t * ab)))
    return best


def _cylinder(robot: "Robot", lo: np.ndarray, span: np.ndarray) -> AnalyticEnvelope:
    _axis1_is_base_z(robot)
    q = lo.copy()
    q[0] = 0.0
    p0 = _fk_points(robot, q)[0]
    u2 = _fk_points(robot, q + [0, span[1], 0])[0] - p0
    u3 = _fk_points(robot, q + [0, 0, span[2]])[0] - p0
    if math.hypot(u2[0], u2[1]) > TOL or abs(u3[2]) > TOL or \
            abs(p0[0] * u3[1] - p0[1] * u3[0]) > TOL:
        raise ParameterError(f"{robot.name}: RPP arm without a vertical and a radial slide; "
                             f"no cylinder-shell envelope")
    n3 = float(np.linalg.norm(u3))
    rho = [float(p0[:2] @ u3[:2]) / max(n3, 1e-300), 0.0]
    rho[1] = rho[0] + n3
    r_lo = 0.0 if rho[0] * rho[1] < 0 else min(abs(rho[0]), abs(rho[1]))
    r_hi = max(abs(rho[0]), abs(rho[1]))
    z_lo, z_hi = sorted((float(p0[2]), float(p0[2] + u2[2])))
    az = min(2 * math.pi, float(span[0]))
    env = AnalyticEnvelope(
        "cylinder shell", az / 2 * (r_hi ** 2 - r_lo ** 2) * (z_hi - z_lo), r_hi, z_hi,
        r_hi - r_lo, z_hi - z_lo,
        MappingProxyType({"r_lo": r_lo, "r_hi": r_hi, "z_lo": z_lo, "z_hi": z_hi,
                          "azimuth": az}))
    t = np.random.default_rng(7).random((64, 3))
    got = _fk_points(robot, lo + span * t)
    r_pred = np.abs(rho[0] + t[:, 2] * n3)
    z_pred = p0[2] + t[:, 1] * u2[2]
    if np.abs(np.hypot(got[:, 0], got[:, 1]) - r_pred).max() > 10 * TOL or \
            np.abs(got[:, 2] - z_pred).max() > 10 * TOL:
        raise ParameterError(f"{robot.name}: fk does not match a cylinder-shell envelope")
    return env


def _sphere(robot: "Robot", lo: np.ndarray, span: np.ndarray) -> AnalyticEnvelope:
    from armkit.kinematics.jacobian import joint_axes

    _axis1_is_base_z(robot)
    q = lo.copy()
    q[0] = 0.0
    q[1] = 0.0
    Rb, tb = robot.base[:3, :3], robot.base[:3, 3]
    z, o, _ = joint_axes(robot, q)
    a2, o2 = Rb.T @ z[1], Rb.T @ (o[1] - tb)
    if abs(a2[2]) > TOL or abs(o2[0] * a2[1] - o2[1] * a2[0]) > TOL:
        raise ParameterError(f"{robot.name}: RRP arm whose joint-2 axis does not cross the "
                             f"base axis at right angles; no sphere-shell envelope")
    c = np.array([0.0, 0.0, float(o2[2])])
    h = np.cross([0.0, 0.0, 1.0], a2)

    def radial(q2: float, q3: float) -> tuple[float, float]:
        v = _fk_points(robot, np.array([0.0, q2, q3]))[0] - c
        return float(np.linalg.norm(v)), math.atan2(float(v @ h), float(v[2]))

    rho_lo, beta0 = radial(0.0, lo[2])
    rho_hi, _ = radial(0.0, lo[2] + span[2])
    d = min(1e-3, span[1] / 2) if span[1] > 0 else 1e-3
    s = 1.0 if math.remainder(radial(d, lo[2])[1] - beta0, 2 * math.pi) > 0 else -1.0
    b_lo, b_hi = sorted((beta0 + s * lo[1], beta0 + s * (lo[1] + span[1])))
    shift = 2 * math.pi * math.floor((b_lo + math.pi) / (2 * math.pi))
    b_lo, b_hi = float(b_lo - shift), float(b_hi - shift)
    if b_hi > math.pi + TOL:
        raise ParameterError(f"{robot.name}: the elevation range [{b_lo:.3f}, {b_hi:.3f}] rad "
                             f"crosses the downward axis; not supported")
    pos, neg = _fold(b_lo, min(b_hi, math.pi))
    polar = [i for i in (pos, neg) if i is not None]
    az = min(2 * math.pi, float(span[0]))
    sin_int = sum(_interval_sin_integral(*i) for i in polar)
    both = _intersect(pos, neg) if pos and neg else None
    over = _interval_sin_integral(*both) if both else 0.0
    rho3 = (rho_hi ** 3 - rho_lo ** 3) / 3.0
    volume = rho3 * (az * sin_int - (2 * az - min(2 * math.pi, 2 * az)) * over)
    th_lo = min(i[0] for i in polar)
    th_hi = max(i[1] for i in polar)
    s_max = 1.0 if any(i[0] <= math.pi / 2 <= i[1] for i in polar) else \
        max(math.sin(x) for i in polar for x in i)
    s_min = min(math.sin(x) for i in polar for x in i)
    ch, cl = math.cos(th_lo), math.cos(th_hi)
    z_hi = float(c[2] + (rho_hi * ch if ch >= 0 else rho_lo * ch))
    z_lo = float(c[2] + (rho_hi * cl if cl <= 0 else rho_lo * cl))
    env = AnalyticEnvelope(
        "sphere shell", volume, rho_hi * s_max, z_hi, rho_hi * s_max - rho_lo * s_min,
        z_hi - z_lo,
        MappingProxyType({"centre_z": float(c[2]), "rho_lo": rho_lo, "rho_hi": rho_hi,
                          "polar": tuple(polar), "azimuth": az}))
    t = np.random.default_rng(7).random((64, 3))
    got = _fk_points(robot, lo + span * t) - c
    rho_pred = rho_lo + t[:, 2] * (rho_hi - rho_lo)
    if np.abs(np.linalg.norm(got, axis=1) - rho_pred).max() > 10 * TOL or \
            float(env.distance_outside(got + c).max()) > 10 * TOL:
        raise ParameterError(f"{robot.name}: fk does not match a sphere-shell envelope")
    return env


def analytic_envelope(robot: "Robot") -> AnalyticEnvelope:
    """The closed-form envelope of a cartesian, cylindrical or spherical arm.

    >>> from armkit.models import get
    >>> env = analytic_envelope(get("spherical3"))
    >>> env.kind, round(env.volume, 4), env.params["polar"]
    ('sphere shell', 3.0568, ((0.0, 2.0943951023931953), (0.0, 2.0943951023931953)))
    >>> analytic_envelope(get("puma560"))
    Traceback (most recent call last):
    ...
    armkit.errors.ParameterError: puma560 (RRRRRR) is not a basic PPP, RPP or RRP arm; ...
    """
    lo, span = joint_box(robot)
    kinds = {"PPP": _box, "RPP": _cylinder, "RRP": _sphere}
    if robot.joint_types not in kinds:
        raise ParameterError(f"{robot.name} ({robot.joint_types}) is not a basic PPP, RPP or "
                             f"RRP arm; no analytic envelope")
    return kinds[robot.joint_types](robot, lo, span)


@dataclass(frozen=True)
class EnvelopeComparison:
    """A sampled envelope against the closed form.

    Attributes
    ----------
    analytic : AnalyticEnvelope
    sampled : WorkspaceResult
    volume_error, volume_inner_error : float
        sampled.volume / analytic.volume - 1 (and the same for ``volume_inner``).
    volume_estimate_error : float
        sampled.volume_estimate / analytic.volume - 1 (the boundary-corrected volume).
    figures : mapping of name -> (analytic, sampled, sampled - analytic)
        For the reaches and strokes (m).
    outside : float
        The largest distance (m) of a kept sampled point outside the analytic envelope.
    """

    analytic: AnalyticEnvelope
    sampled: WorkspaceResult
    volume_error: float
    volume_inner_error: float
    figures: Mapping[str, tuple[float, float, float]]
    outside: float
    volume_estimate_error: float = math.nan


def compare_envelope(robot: "Robot", *, samples: int, seed: int = 0,
                     voxel: float | None = None) -> EnvelopeComparison:
    """Sample the envelope of a basic arm and compare it with :func:`analytic_envelope`.

    >>> from armkit.models import get
    >>> c = compare_envelope(get("cartesian3"), samples=100_000, voxel=0.05)
    >>> c.analytic.volume, c.outside < 1e-12, abs(c.figures["stroke_vertical"][2]) < 1e-3
    (1.0, True, True)
    """
    env = analytic_envelope(robot)
    ws = workspace(robot, samples=samples, seed=seed, voxel=voxel)
    names = ("reach_horizontal", "reach_vertical", "stroke_horizontal", "stroke_vertical")
    figs = {k: (getattr(env, k), getattr(ws, k), getattr(ws, k) - getattr(env, k))
            for k in names}
    pb = (ws.points - robot.base[:3, 3]) @ robot.base[:3, :3]
    out = float(env.distance_outside(pb).max()) if len(pb) else 0.0
    vol = env.volume if env.volume > 0 else math.nan
    return EnvelopeComparison(env, ws, ws.volume / vol - 1.0, ws.volume_inner / vol - 1.0,
                              MappingProxyType(figs), out, ws.volume_estimate / vol - 1.0)


__all__ = ["AnalyticEnvelope", "analytic_envelope", "EnvelopeComparison", "compare_envelope"]

"""The notes' one-link arm driven by a motor through a gearbox ("Robot Dynamics", 1DOF).

The motor shaft turns ``theta_m = r theta_l``. With K = 1/2 Jm theta_m'^2 + 1/2 Jl theta_l'^2
and P = (M g L / 2)(1 - cos theta_l) the Lagrangian gives::

    J theta'' + B theta' + (M g L / 2) sin theta = u,
    J = r^2 Jm + Jl,   B = r^2 Bm + Bl,   u = r tau_m.

**Damping through the gear.** The notes write ``B = r Bm + Bl``. A motor-side viscous torque
Bm theta_m' = r Bm theta' becomes r (r Bm theta') = r^2 Bm theta' on the link side (it
passes through the gear twice, like the inertia), so armkit uses ``B = r^2 Bm + Bl``.

The link hangs straight down at theta = 0 (P is lowest there). :meth:`GearedLink.to_robot`
builds the same arm as a one-link ``Robot.from_dh`` (a uniform or given link inertia, motor
data Jm, G = r, B = Bm + Bl / r^2 on the motor side, gravity along +x of the base), and the
two give the same motion.

>>> link = GearedLink(Jm=1e-4, Jl=0.1, Bm=1e-3, Bl=0.01, r=20.0, M=1.2, L=0.5)
>>> round(link.J, 6), round(link.B, 6)
(0.14, 0.41)
>>> round(float(link.acceleration(0.0, 0.0, 0.01)), 6)     # u = r tau_m = 0.2 N m
1.428571
"""
from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from armkit.errors import ParameterError

if TYPE_CHECKING:  # pragma: no cover
    from armkit.dynamics.simulate import SimResult
    from armkit.model.robot import Robot


@dataclass(frozen=True)
class GearedLink:
    """One link of mass M and length L driven through a gear of ratio r (SI units).

    Parameters
    ----------
    Jm : float
        Motor (and shaft) inertia, kg m^2.
    Jl : float or None
        Link inertia about the joint axis, kg m^2; None means a uniform rod, M L^2 / 3.
    Bm, Bl : float
        Viscous damping of the motor (motor side) and of the link (link side), N m s/rad.
    r : float
        Gear ratio theta_m / theta_l.
    M, L : float
        Link mass (kg) and length (m); the centre of mass is at L / 2.
    g : float
        Gravity, m/s^2.
    """

    Jm: float = 2e-4
    Jl: float | None = None
    Bm: float = 1e-3
    Bl: float = 0.0
    r: float = 50.0
    M: float = 1.0
    L: float = 0.5
    g: float = 9.81

    def __post_init__(self) -> None:
        for k in ("Jm", "Bm", "Bl", "r", "M", "L", "g"):
            v = getattr(self, k)
            if not isinstance(v, (int, float)) or not math.isfinite(v):
                raise ParameterError(f"GearedLink.{k}: expected a finite number, got {v!r}")
            object.__setattr__(self, k, float(v))
        if self.Jm < 0 or self.Bm < 0 or self.Bl < 0 or self.M < 0 or self.L <= 0:
            raise ParameterError(f"GearedLink: expected Jm, Bm, Bl, M >= 0 and L > 0, got "
                                 f"{self}")
        if self.r == 0:
            raise ParameterError("GearedLink.r: the gear ratio must be non-zero")
        jl = self.M * self.L ** 2 / 3.0 if self.Jl is None else float(self.Jl)
        if not math.isfinite(jl) or jl < self.M * self.L ** 2 / 4.0 - 1e-15:
            raise ParameterError(f"GearedLink.Jl: the link inertia about the joint must be at "
                                 f"least M L^2 / 4 = {self.M * self.L ** 2 / 4:.6g} kg m^2 "
                                 f"(a point mass at L / 2), got {jl}")
        object.__setattr__(self, "Jl", jl)

    @property
    def J(self) -> float:
        """Total inertia seen by the link, r^2 Jm + Jl (kg m^2)."""
        return self.r ** 2 * self.Jm + float(self.Jl)  # type: ignore[arg-type]

    @property
    def B(self) -> float:
        """Total damping seen by the link, r^2 Bm + Bl (N m s/rad); the notes print r Bm."""
        return self.r ** 2 * self.Bm + self.Bl

    def link_torque(self, tau_m: Any) -> Any:
        """u = r tau_m: the motor torque as seen by the link (N m)."""
        return self.r * np.asarray(tau_m, dtype=np.float64)

    def acceleration(self, theta: Any, thetad: Any, tau_m: Any = 0.0) -> np.ndarray:
        """theta'' = (u - B theta' - (M g L / 2) sin theta) / J, u = r tau_m (rad/s^2)."""
        th = np.asarray(theta, dtype=np.float64)
        u = self.link_torque(tau_m)
        return (u - self.B * np.asarray(thetad, dtype=np.float64)
                - 0.5 * self.M * self.g * self.L * np.sin(th)) / self.J

    def motor_torque(self, theta: Any, thetad: Any, thetadd: Any) -> np.ndarray:
        """The motor torque tau_m = u / r that gives theta'' (inverse dynamics), N m."""
        u = (self.J * np.asarray(thetadd, dtype=np.float64)
             + self.B * np.asarray(thetad, dtype=np.float64)
             + 0.5 * self.M * self.g * self.L * np.sin(np.asarray(theta, dtype=np.float64)))
        return u / self.r

    def to_robot(self, name: str = "geared_link") -> Robot:
        """The same arm as a one-link Robot (standard DH, gravity along +x of the base).

        >>> rob = GearedLink(r=10.0).to_robot()
        >>> rob.n, rob.links[0].G
        (1, 10.0)
        """
        from armkit.model.robot import Robot

        izz = float(self.Jl) - self.M * self.L ** 2 / 4.0  # type: ignore[arg-type]
        row = {"joint": "R", "a": self.L, "alpha": 0.0, "d": 0.0, "theta": 0.0,
               "qlim": (-2 * math.pi, 2 * math.pi), "mass": self.M,
               "com": (-self.L / 2.0, 0.0, 0.0),
               "inertia": np.diag([0.0, max(izz, 0.0), max(izz, 0.0)]),
               "Jm": self.Jm, "G": self.r, "B": self.Bm + self.Bl / self.r ** 2}
        return Robot.from_dh([row], name=name, gravity=(self.g, 0.0, 0.0),
                             description="the notes' one-link arm driven through a gearbox")

    def simulate(self, theta0: float, thetad0: float = 0.0, *, t_end: float, dt: float,
                 tau_m: float | Callable[[float, float, float], float] = 0.0) -> SimResult:
        """Integrate the notes' equation (RK4 on the scalar ODE), motor torque ``tau_m``
        constant or ``(t, theta, theta') -> tau_m``. Returns a SimResult with n = 1 whose
        ``tau`` column is the link-side torque u = r tau_m.

        >>> run = GearedLink().simulate(0.5, t_end=1.0, dt=0.01)
        >>> run.q.shape, bool(abs(run.q[-1, 0]) < 0.5)
        ((101, 1), True)
        """
        from armkit.dynamics.simulate import SimResult, SimStatus, _grid, integrate_rk4

        t = _grid(t_end, dt)
        fn = tau_m if callable(tau_m) else (lambda tt, th, thd: tau_m)

        def f(tt: float, y: np.ndarray) -> np.ndarray:
            return np.array([y[1], float(self.acceleration(y[0], y[1], fn(tt, y[0], y[1])))])

        Y = integrate_rk4(f, np.array([float(theta0), float(thetad0)]), t)
        u = np.array([[float(self.link_torque(fn(tt, y[0], y[1])))] for tt, y in zip(t, Y)])
        ok = bool(np.isfinite(Y).all())
        return SimResult(t, Y[:, :1].copy(), Y[:, 1:].copy(), u,
                         SimStatus.COMPLETED if ok else SimStatus.DIVERGED,
                         "" if ok else "the state stopped being finite", "rk4")

"""The frozen robot model: a DH table plus base, tool, gravity, limits and named poses.

A :class:`Robot` is built once and never changed; no joint state is ever stored on it
(q, qd and tau are always arguments). Methods that compute things forward to the layer
modules (``armkit.kinematics``, ``armkit.dynamics``); the maths lives there, once.

>>> import numpy as np
>>> from armkit import Robot
>>> arm = Robot.from_dh([{"joint": "R", "a": 1.0, "alpha": 0, "d": 0, "theta": 0},
...                      {"joint": "R", "a": 1.0, "alpha": 0, "d": 0, "theta": 0}],
...                     name="two-link")
>>> arm.fk([0.0, np.pi / 2])[:3, 3].round(12) + 0.0
array([1., 1., 0.])
"""
from __future__ import annotations

import math
from types import MappingProxyType
from typing import TYPE_CHECKING, Any, Iterable, Mapping

import numpy as np

from armkit.errors import ParameterError, ShapeError, UnknownNameError
from armkit.model.link import Link

if TYPE_CHECKING:  # pragma: no cover
    from armkit.kinematics.ik.result import IKResult


#: armkit.kinematics.fk.fk, bound by Robot.fk on first use (kinematics is the layer above)
_FK: list[Any] = [None]
_JAC: list[Any] = [None]
_BOUND: dict[str, Any] = {}


def _fn(module: str, name: str) -> Any:
    """The layer function ``module.name``, imported once (an import inside a method costs
    ~0.6 us per call, more than some of the calls it forwards to)."""
    key = module + "." + name
    f = _BOUND.get(key)
    if f is None:
        import importlib

        f = _BOUND[key] = getattr(importlib.import_module(module), name)
    return f


def _matrix(x: object, name: str) -> np.ndarray:
    from armkit.spatial import check_transform

    if x is None:
        m = np.eye(4)
    else:
        m = check_transform(x, name).copy()
        if m.shape != (4, 4):
            raise ShapeError(f"{name}: expected one 4x4 transform, got shape {m.shape}")
    m.setflags(write=False)
    return m


class Robot:
    """A serial manipulator described by a DH table (frozen).

    Build one with :meth:`from_dh`, :func:`armkit.load_robot` or ``armkit.models.get``.

    Attributes
    ----------
    n : int
        Number of joints.
    name, description : str
    convention : {"standard", "modified"}
    links : tuple of Link
    base, tool : ndarray, shape (4, 4)
    gravity : ndarray, shape (3,)
    qlim : ndarray, shape (n, 2)
    qd_max, qdd_max : ndarray, shape (n,)
    poses : mapping of name -> ndarray (n,); always has ``"ready"``
    family : str or None
        The closed-form kinematic family (``"planar2"``, ``"puma"``, ...), or None.
    """

    __slots__ = ("links", "convention", "name", "description", "base", "tool", "gravity",
                 "poses", "family", "n", "qlim", "qd_max", "qdd_max", "_p", "__weakref__")
    links: tuple[Link, ...]
    convention: str
    name: str
    description: str
    base: np.ndarray
    tool: np.ndarray
    gravity: np.ndarray
    poses: Mapping[str, np.ndarray]
    family: str | None
    n: int
    qlim: np.ndarray
    qd_max: np.ndarray
    qdd_max: np.ndarray
    _p: Any

    def __init__(self, links: Iterable[Link], *, convention: str = "standard", name: str = "",
                 description: str = "", base: object = None, tool: object = None,
                 gravity: object = (0.0, 0.0, -9.81),
                 poses: Mapping[str, object] | None = None, family: str | None = None) -> None:
        links = tuple(links)
        if not links:
            raise ParameterError("a robot needs at least one link, got an empty DH table")
        if not all(isinstance(lk, Link) for lk in links):
            raise ParameterError("links must be armkit.model.Link rows (use Robot.from_dh "
                                 "for mappings)")
        if convention not in ("standard", "modified"):
            raise ParameterError(f"convention must be 'standard' or 'modified', got "
                                 f"{convention!r}")
        g = np.asarray(gravity, dtype=np.float64)
        if g.shape != (3,) or not np.isfinite(g).all():
            raise ShapeError(f"gravity: expected 3 finite numbers, got {gravity!r}")
        g.setflags(write=False)
        n = len(links)
        qlim = np.array([lk.qlim for lk in links], dtype=np.float64)
        qlim.setflags(write=False)
        qd = np.array([lk.qd_max for lk in links])
        qdd = np.array([lk.qdd_max for lk in links])
        qd.setflags(write=False)
        qdd.setflags(write=False)
        named: dict[str, np.ndarray] = {}
        for k, v in (poses or {}).items():
            a = np.asarray(v, dtype=np.float64)
            if a.shape != (n,) or not np.isfinite(a).all():
                raise ShapeError(f"pose {k!r}: expected {n} finite joint values, got {v!r}")
            a.setflags(write=False)
            named[str(k)] = a
        if "ready" not in named:
            mid = np.where(np.isfinite(qlim).all(axis=1), qlim.mean(axis=1), 0.0)
            ready = np.clip(np.zeros(n), qlim[:, 0], qlim[:, 1]) if np.all(
                (qlim[:, 0] <= 0) & (qlim[:, 1] >= 0)) else mid
            ready.setflags(write=False)
            named["ready"] = ready
        sset = object.__setattr__
        sset(self, "links", links)
        sset(self, "convention", convention)
        sset(self, "name", str(name))
        sset(self, "description", str(description))
        sset(self, "base", _matrix(base, "base"))
        sset(self, "tool", _matrix(tool, "tool"))
        sset(self, "gravity", g)
        sset(self, "poses", MappingProxyType(named))
        sset(self, "family", family)
        sset(self, "n", n)
        sset(self, "qlim", qlim)
        sset(self, "qd_max", qd)
        sset(self, "qdd_max", qdd)
        from armkit.model.params import KinematicParams

        sset(self, "_p", KinematicParams.of(self))

    # ------------------------------------------------------------------ construction
    @classmethod
    def from_dh(cls, rows: Iterable[Mapping[str, Any]], *, convention: str = "standard",
                name: str = "", base: object = None, tool: object = None,
                gravity: object = (0.0, 0.0, -9.81), poses: Mapping[str, object] | None = None,
                description: str = "", family: str | None = None) -> "Robot":
        """Build a robot from DH rows (mappings; see :class:`armkit.model.link.Link`).

        Parameters
        ----------
        rows : iterable of mapping
            Each with ``joint`` ("R" or "P"), ``a``, ``alpha``, ``d``, ``theta`` and optional
            ``offset``, ``qlim``, ``qd_max``, ``qdd_max``, ``mass``, ``com``, ``inertia``,
            ``Jm``, ``G``, ``B``, ``Tc``, ``radius``. SI units, radians.
        convention : {"standard", "modified"}

        >>> r = Robot.from_dh([{"joint": "P", "a": 0, "alpha": 0, "theta": 0,
        ...                     "qlim": (0, 0.5)}], name="slide")
        >>> r.n, r.qlim.tolist()
        (1, [[0.0, 0.5]])
        """
        if isinstance(rows, Mapping):
            raise ParameterError("rows: expected a sequence of DH rows (mappings), got a "
                                 "single mapping")
        links = [Link.from_mapping(r, i + 1) for i, r in enumerate(rows)]
        return cls(links, convention=convention, name=name, base=base, tool=tool,
                   gravity=gravity, poses=poses, description=description, family=family)

    def replace(self, **changes: Any) -> "Robot":
        """A copy with some fields changed (``links``, ``tool``, ``base``, ``name``, ...).

        >>> from armkit.models import get
        >>> get("planar2").replace(name="mine").name
        'mine'
        """
        kw: dict[str, Any] = dict(links=self.links, convention=self.convention, name=self.name,
                                  description=self.description, base=self.base, tool=self.tool,
                                  gravity=self.gravity, poses=dict(self.poses),
                                  family=self.family)
        unknown = set(changes) - set(kw)
        if unknown:
            raise ParameterError(f"replace: unknown field(s) {sorted(unknown)}")
        kw.update(changes)
        return Robot(kw.pop("links"), **kw)

    def __setattr__(self, key: str, value: object) -> None:
        raise AttributeError(f"Robot is frozen: cannot set {key!r} (use robot.replace(...))")

    def __delattr__(self, key: str) -> None:
        raise AttributeError(f"Robot is frozen: cannot delete {key!r}")

    def __repr__(self) -> str:
        joints = "".join(lk.joint for lk in self.links)
        return f"Robot(name={self.name!r}, n={self.n}, joints={joints!r}, " \
               f"convention={self.convention!r})"

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, Robot):
            return NotImplemented
        return (self.links == other.links and self.convention == other.convention
                and self.name == other.name and np.array_equal(self.base, other.base)
                and np.array_equal(self.tool, other.tool)
                and np.array_equal(self.gravity, other.gravity)
                and self.poses.keys() == other.poses.keys()
                and all(np.array_equal(self.poses[k], other.poses[k]) for k in self.poses))

    def __hash__(self) -> int:
        return hash((self.name, self.links, self.convention))

    # ------------------------------------------------------------------ joint space
    @property
    def joint_types(self) -> str:
        """The joint letters, e.g. ``"RRPRRR"``."""
        return "".join(lk.joint for lk in self.links)

    def within_limits(self, q: object, *, tol: float = 0.0) -> Any:
        """True where q (n,) or (N, n) lies within ``qlim`` (widened by ``tol``).

        >>> from armkit.models import get
        >>> r = get("planar2")
        >>> bool(r.within_limits([0, 0])), bool(r.within_limits([0, 10]))
        (True, False)
        """
        a = self._check_q(q)
        ok = np.all((a >= self.qlim[:, 0] - tol) & (a <= self.qlim[:, 1] + tol), axis=-1)
        return bool(ok) if a.ndim == 1 else ok

    def pose(self, name: str) -> np.ndarray:
        """The named joint vector ``name`` (an error lists the known names).

        >>> from armkit.models import get
        >>> get("planar2").pose("ready").shape
        (2,)
        """
        try:
            return self.poses[name]
        except KeyError:
            raise UnknownNameError(f"unknown pose {name!r} for {self.name}; known poses: "
                                   f"{sorted(self.poses)}") from None

    def _check_q(self, q: object, name: str = "q") -> np.ndarray:
        return _fn("armkit.kinematics.check", "check_q")(self, q, name)

    # ------------------------------------------------------------------ kinematics
    def A(self, i: int, qi: float) -> np.ndarray:
        """Link i's A matrix (i from 1 to n, as in the notes) at joint value ``qi``.

        >>> from armkit.models import get
        >>> get("planar2").A(1, 0.0)[:3, 3]
        array([1., 0., 0.])
        """
        return _fn("armkit.kinematics.fk", "link_transform")(self, i, qi)

    def fk(self, q: object) -> np.ndarray:
        """Forward kinematics T = base . A1 ... An . tool.

        Parameters
        ----------
        q : array_like, shape (n,) or (N, n)

        Returns
        -------
        ndarray, shape (4, 4) or (N, 4, 4)
        """
        f = _FK[0]
        if f is None:  # bind once: a function-level import costs ~0.6 us per call
            from armkit.kinematics.fk import fk as f

            _FK[0] = f
        return f(self, q)

    def link_poses(self, q: object) -> np.ndarray:
        """Base frame then each link frame: shape (n + 1, 4, 4) (or (N, n + 1, 4, 4)); no tool.

        >>> from armkit.models import get
        >>> get("planar2").link_poses([0, 0])[-1][:3, 3]
        array([2., 0., 0.])
        """
        return _fn("armkit.kinematics.fk", "link_poses")(self, q)

    def fk_symbolic(self, *, numeric: bool = False) -> Any:
        """Symbolic A matrices and T in the notes' shorthand (needs sympy).

        ``numeric=True`` substitutes the link lengths; by default non-zero constant lengths
        appear as symbols ``a_i``, ``d_i`` as in the notes.
        """
        return _fn("armkit.kinematics.symbolic", "fk_symbolic")(self, numeric=numeric)

    def jacobian(self, q: object, frame: str = "base") -> np.ndarray:
        """Geometric Jacobian (6, n) of the tool point, rows (vx, vy, vz, wx, wy, wz);
        (N, 6, n) for q of shape (N, n). ``frame`` is "base" or "tool"."""
        f = _JAC[0]
        if f is None:  # bind once, as for fk
            from armkit.kinematics.jacobian import jacobian as f

            _JAC[0] = f
        return f(self, q, frame)

    def ik(self, T: object, *, q0: object = None, config: object = None, **kw: Any) -> "IKResult":
        """Inverse kinematics (closed form where the robot has one, numeric otherwise)."""
        return _fn("armkit.kinematics.ik", "ik")(self, T, q0=q0, config=config, **kw)

    def ik_all(self, T: object, **kw: Any) -> list["IKResult"]:
        """Every closed-form branch for pose T, each verified by fk."""
        return _fn("armkit.kinematics.ik", "ik_all")(self, T, **kw)

    def config_of(self, q: object) -> Any:
        """The configuration labels (LEFTY/RIGHTY, ABOVE/BELOW, FLIP/NOFLIP, ...) of q."""
        return _fn("armkit.kinematics.ik", "config_of")(self, q)

    # ------------------------------------------------------------------ dynamics
    def inverse_dynamics(self, q: object, qd: object, qdd: object, *,
                         gravity: object = None, **kw: Any) -> np.ndarray:
        """Joint torques/forces (n,) (Newton-Euler), with motor inertia and friction."""
        f = _fn("armkit.dynamics.rne", "inverse_dynamics")
        return f(self, q, qd, qdd, gravity=gravity, **kw)

    def mass_matrix(self, q: object, **kw: Any) -> np.ndarray:
        """Joint-space mass matrix (n, n)."""
        return _fn("armkit.dynamics.rne", "mass_matrix")(self, q, **kw)

    def gravity_torque(self, q: object, **kw: Any) -> np.ndarray:
        """Torque that holds the arm still, ``inverse_dynamics(q, 0, 0)``."""
        return _fn("armkit.dynamics.rne", "gravity_torque")(self, q, **kw)

    def coriolis(self, q: object, qd: object, **kw: Any) -> np.ndarray:
        """Coriolis/centrifugal matrix C (n, n) with C @ qd the velocity torques."""
        return _fn("armkit.dynamics.rne", "coriolis")(self, q, qd, **kw)

    def forward_dynamics(self, q: object, qd: object, tau: object, **kw: Any) -> np.ndarray:
        """Joint accelerations (n,) from torques."""
        return _fn("armkit.dynamics.rne", "forward_dynamics")(self, q, qd, tau, **kw)

    # ------------------------------------------------------------------ files & display
    def save(self, path: str) -> None:
        """Write the robot to a YAML or TOML robot file (by extension)."""
        from armkit.model.files import save_robot

        save_robot(self, path)

    def dh_table(self) -> list[dict[str, Any]]:
        """The DH table as a list of mappings (SI, radians), as ``from_dh`` takes it.

        >>> from armkit.models import get
        >>> get("planar2").dh_table()[0]["a"]
        1.0
        """
        return [lk.to_mapping() for lk in self.links]

    def _repr_html_(self) -> str:
        return _fn("armkit.model.display", "robot_html")(self)

    def describe(self, *, deg: bool = True) -> str:
        """A text table of the DH parameters and limits (degrees by default).

        >>> from armkit.models import get
        >>> print(get("planar2").describe().splitlines()[0])
        planar2: two-link planar arm (a1 = a2 = 1 m) in the vertical x-y plane, gravity along -y
        """
        return _fn("armkit.model.display", "robot_text")(self, deg=deg)


def _finite_or_none(x: float) -> float | None:
    return x if math.isfinite(x) else None

"""Equations of motion derived symbolically from K and P (Lagrange), with sympy.

``d/dt dL/dq'_i - dL/dq_i = tau_i`` with L = K - P, exactly as the notes' "Robot Dynamics"
section does it, for

* the notes' examples: :func:`particle_1dof` (m y'' = f - m g) and :func:`geared_link_1dof`
  (J theta'' + B theta' + (M g L / 2) sin theta = u, J = r^2 Jm + Jl, B = r^2 Bm + Bl);
* any robot of up to three joints: :func:`lagrange` (K = sum 1/2 m v_c^2 + 1/2 w^T I w
  + 1/2 G^2 Jm q'^2, P = -sum m g . c), printed in the notes' shorthand (c1, s12, ...).

sympy is imported only inside these functions.

>>> eom = geared_link_1dof()
>>> print(eom.equation)
J*theta_l'' + B*theta_l' + L*M*g*sin(theta_l)/2 = u
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np

from armkit.errors import ParameterError

if TYPE_CHECKING:  # pragma: no cover
    from armkit.model.robot import Robot


@dataclass(frozen=True)
class Lagrange1DOF:
    """A one-coordinate derivation: K, P, L and the equation of motion (sympy)."""

    K: Any
    P: Any
    L: Any
    lhs: Any
    rhs: Any
    steps: tuple[str, ...]
    derived: Any = None
    order: tuple[Any, ...] = ()

    @property
    def equation(self) -> Any:
        """The equation of motion, printed as ``lhs = rhs`` in the notes' term order."""
        return _Printed(self.lhs, self.rhs, self.order)

    def latex(self) -> str:
        """LaTeX of the equation of motion, lhs = rhs."""
        import sympy as sp

        return sp.latex(self.lhs) + " = " + sp.latex(self.rhs)

    def _repr_latex_(self) -> str:
        return "$" + self.latex() + "$"

    def __str__(self) -> str:
        return "\n".join(self.steps + (f"=> {self.equation}",))


class _Printed:
    def __init__(self, lhs: Any, rhs: Any, order: tuple[Any, ...] = ()) -> None:
        self.lhs, self.rhs, self.order = lhs, rhs, order

    def __str__(self) -> str:
        left = " + ".join(str(t) for t in self.order) if self.order else str(self.lhs)
        return f"{left} = {self.rhs}"

    __repr__ = __str__


def _euler_lagrange(L: Any, q: Any, qd: Any, qdd: Any) -> Any:
    """d/dt dL/dqd - dL/dq for one coordinate (q, qd, qdd as independent symbols)."""
    import sympy as sp

    p = sp.diff(L, qd)
    return sp.diff(p, q) * qd + sp.diff(p, qd) * qdd - sp.diff(L, q)


def particle_1dof() -> Lagrange1DOF:
    """The notes' particle: K = 1/2 m y'^2, P = m g y  =>  m y'' = f - m g.

    >>> print(particle_1dof().equation)
    m*y'' = f - g*m
    """
    import sympy as sp

    m, g, f = sp.symbols("m g f", positive=True)
    y, yd, ydd = sp.symbols("y y' y''", real=True)
    K = m * yd ** 2 / 2
    P = m * g * y
    L = K - P
    el = sp.expand(_euler_lagrange(L, y, yd, ydd))   # = f
    # the notes' form: keep the inertia term on the left, move the gravity term right
    lhs = el.coeff(ydd) * ydd
    rhs = f - (el - lhs)
    return Lagrange1DOF(K, P, L, lhs, sp.expand(rhs), (
        f"K = {K}", f"P = {P}", f"L = K - P = {L}",
        f"d/dt dL/dy' - dL/dy = {el} = f"), el)


def geared_link_1dof() -> Lagrange1DOF:
    """The notes' single link and motor coupled by a gear (theta_m = r theta_l).

    K = 1/2 Jm theta_m'^2 + 1/2 Jl theta_l'^2 = 1/2 (r^2 Jm + Jl) theta_l'^2,
    P = (M g L / 2)(1 - cos theta_l); with J = r^2 Jm + Jl the Lagrangian gives
    J theta_l'' + (M g L / 2) sin theta_l = tau_l; adding the damping B theta_l'
    (B = r^2 Bm + Bl; the notes print r Bm) and the input u = r tau_m gives the printed
    equation.

    >>> eom = geared_link_1dof()
    >>> print(eom.steps[1])
    K = J_l*theta_l'**2/2 + J_m*r**2*theta_l'**2/2
    """
    import sympy as sp

    Jm, Jl, r, M, g, Lsym = sp.symbols("J_m J_l r M g L", positive=True)
    J, B, u = sp.symbols("J B u", positive=True)
    th, thd, thdd = sp.symbols("theta_l theta_l' theta_l''", real=True)
    thm_d = r * thd                                    # theta_m' = r theta_l'
    K = sp.Rational(1, 2) * Jm * thm_d ** 2 + sp.Rational(1, 2) * Jl * thd ** 2
    P = M * g * Lsym / 2 * (1 - sp.cos(th))
    L = K - P
    el = sp.expand(_euler_lagrange(L, th, thd, thdd))  # (r^2 Jm + Jl) th'' + MgL/2 sin
    el_J = sp.collect(el, thdd).subs(r ** 2 * Jm + Jl, J)
    terms = (J * thdd, B * thd, M * g * Lsym / 2 * sp.sin(th))
    lhs = sum(terms)
    return Lagrange1DOF(K, P, L, lhs, u, (
        "theta_m = r theta_l", f"K = {sp.expand(K)}", f"P = {P}", "L = K - P",
        f"d/dt dL/dtheta_l' - dL/dtheta_l = {el_J} = tau_l   (J = r**2*J_m + J_l)",
        ("non-conservative terms: damping B theta_l' with B = r**2*B_m + B_l "
         "(the notes print r*B_m + B_l), input u = r*tau_m")), el, terms)


# ------------------------------------------------------------------------- robots
@dataclass(frozen=True)
class LagrangeEOM:
    """tau = M(q) q'' + C(q, q') q' + G(q) (+ B q') derived from K and P.

    Attributes
    ----------
    q, qd, qdd : tuples of sympy symbols (``theta_i``/``d_i``, ``qd_i``, ``qdd_i``)
    K, P : sympy expressions
    tau : sympy Matrix (n, 1)
        The Euler-Lagrange equations d/dt dL/dqd_i - dL/dq_i (+ B_i qd_i).
    M, C, G, B : sympy matrices
        M = d^2 K / dqd dqd^T, C from the Christoffel symbols of M, G = dP/dq, and the
        viscous friction torques B (n, 1); tau = M qdd + C qd + G + B exactly.
    values : dict
        The robot's numbers for every parameter symbol.
    """

    robot_name: str
    q: tuple[Any, ...]
    qd: tuple[Any, ...]
    qdd: tuple[Any, ...]
    K: Any
    P: Any
    tau: Any
    M: Any
    C: Any
    G: Any
    B: Any
    values: dict[Any, float] = field(default_factory=dict)
    _rev: tuple[Any, ...] = ()

    def evaluate(self, q: object, qd: object, qdd: object) -> np.ndarray:
        """tau (n,) at numbers q, qd, qdd with the robot's parameter values."""
        import sympy as sp

        subs = dict(self.values)
        for syms, vals in ((self.q, q), (self.qd, qd), (self.qdd, qdd)):
            subs.update({s: float(v) for s, v in zip(syms, np.asarray(vals, dtype=float))})
        return np.array(sp.N(self.tau.subs(subs)), dtype=np.float64).reshape(-1)

    def shorthand(self, expr: Any) -> Any:
        """expr with cos/sin of joint angles written c1, s12, ... and dots as primes."""
        import sympy as sp

        from armkit.kinematics.symbolic import shorthand

        e = shorthand(expr, list(self._rev), {})
        names = {}
        for q, v, a in zip(self.q, self.qd, self.qdd):
            names[v] = sp.Symbol(f"{q}'")
            names[a] = sp.Symbol(f"{q}''")
        return e.subs(names)

    def latex(self) -> str:
        """LaTeX of tau = M(q) qdd + C(q, qd) qd + G(q) (+ friction), in the notes' shorthand."""
        import sympy as sp

        return r"\tau = " + sp.latex(self.shorthand(self.tau))

    def _repr_latex_(self) -> str:
        return "$" + self.latex() + "$"

    def __str__(self) -> str:
        lines = [f"{self.robot_name}: Lagrange equations of motion, L = K - P",
                 f"  P = {self.shorthand(self.P)}"]
        n = len(self.q)
        for i in range(n):
            terms = [f"({self.shorthand(self.M[i, j])})*{self.q[j]}''" for j in range(n)
                     if self.M[i, j] != 0]
            cq = sum(self.C[i, j] * self.qd[j] for j in range(n))
            for part in (cq, self.G[i], self.B[i]):
                if part != 0:
                    terms.append(f"({self.shorthand(part)})")
            lines.append(f"  tau{i + 1} = " + " + ".join(terms))
        lines.append("  M(q) =")
        for i in range(len(self.q)):
            lines.append("    [" + ",  ".join(str(self.shorthand(self.M[i, j]))
                                               for j in range(len(self.q))) + "]")
        lines.append(f"  G(q) = {[self.shorthand(x) for x in self.G]}")
        return "\n".join(lines)


def _sym_or_num(name: str, value: float, numeric: bool, values: dict[Any, float]) -> Any:
    import sympy as sp

    from armkit.kinematics.symbolic import exact_length

    if value == 0:
        return sp.Integer(0)
    if numeric:
        return exact_length(value)
    s = sp.Symbol(name, real=True)
    values[s] = float(value)
    return s


def lagrange(robot: Robot, *, numeric: bool = False, simplify: bool = True) -> LagrangeEOM:
    """Derive tau = d/dt dL/dq' - dL/dq for a robot of at most three joints.

    The algebra runs on polynomials in c_i = cos(theta_i), s_i = sin(theta_i) reduced with
    s_i^2 = 1 - c_i^2 (fast and exact); the results are turned back into cos/sin and, with
    ``simplify``, trigsimp'd into the notes' shorthand (c12 = cos(theta1 + theta2), ...).

    Parameters
    ----------
    robot : Robot
    numeric : bool
        Put in the robot's numbers; by default masses ``m_i``, centres of mass ``r_i_x``...
        (link frame), inertias ``I_i_xx``..., lengths ``a_i``/``d_i`` and gravity ``g`` are
        symbols (only the non-zero ones), with their numbers in ``.values``.
    simplify : bool
        trigsimp M, C and G (the slow part for three joints).

    >>> from armkit.models import get
    >>> eom = lagrange(get("planar2"), numeric=True)
    >>> print(eom.shorthand(eom.M[0, 1]))      # the zoo's inertia 1/12 is a float
    0.5*c2 + 0.333333333333333
    """
    import sympy as sp

    from armkit.kinematics.symbolic import fk_symbolic

    n = robot.n
    if n > 3:
        raise ParameterError(f"lagrange: symbolic derivation is offered for robots of up to "
                             f"3 joints; {robot.name} has {n} (use the Newton-Euler functions)")
    fks = fk_symbolic(robot, numeric=numeric)
    q = fks.q
    qd = sp.symbols(f"qd1:{n + 1}", real=True)
    qdd = sp.symbols(f"qdd1:{n + 1}", real=True)
    # polynomial stand-ins for the revolute joints' cos and sin
    cs: dict[int, tuple[Any, Any]] = {}
    to_poly: dict[Any, Any] = {}
    for i, (qi, lk) in enumerate(zip(q, robot.links)):
        if lk.revolute:
            c, s_ = sp.Symbol(f"_c{i + 1}", real=True), sp.Symbol(f"_s{i + 1}", real=True)
            cs[i] = (c, s_)
            to_poly[sp.cos(qi)] = c
            to_poly[sp.sin(qi)] = s_
    sins = {v[1]: v[0] for v in cs.values()}

    def red(e: Any) -> Any:
        e = sp.expand(e)
        e = e.replace(lambda t: t.is_Pow and t.base in sins and t.exp >= 2,
                      lambda t: t.base ** (t.exp % 2) * (1 - sins[t.base] ** 2) ** (t.exp // 2))
        return sp.expand(e)

    def D(e: Any, i: int) -> Any:
        """d e / d q_i for e polynomial in (c, s) and the prismatic q."""
        if i in cs:
            c, s_ = cs[i]
            return -s_ * sp.diff(e, c) + c * sp.diff(e, s_)
        return sp.diff(e, q[i])

    def poly(M: Any) -> Any:
        return M.applyfunc(lambda e: sp.expand(sp.expand_trig(e)).xreplace(to_poly))

    values: dict[Any, float] = {}
    for i, lk in enumerate(robot.links, 1):
        for nm, v in ((f"a{i}", lk.a), (f"d{i}", lk.d)):
            sym = sp.Symbol(nm, real=True)
            if not numeric and v != 0 and sym not in q:
                values[sym] = float(v)
    gvec = robot.base[:3, :3].T @ robot.gravity
    gnorm = float(np.linalg.norm(gvec))
    gs = _sym_or_num("g", gnorm, numeric, values)
    gdir = [sp.nsimplify(x / gnorm, rational=True) for x in gvec] if gnorm else [0, 0, 0]
    T = sp.eye(4)
    K = sp.Integer(0)
    P = sp.Integer(0)
    w = sp.zeros(3, 1)
    for i, (lk, A) in enumerate(zip(robot.links, fks.A_trig), 1):
        Tprev = T
        T = (T * poly(A)).applyfunc(sp.expand)
        if lk.revolute:
            z = (T if robot.convention == "modified" else Tprev)[:3, 2]
            w = w + z * qd[i - 1]
        m = _sym_or_num(f"m{i}", lk.mass, numeric, values)
        r = sp.Matrix([_sym_or_num(f"r{i}_{ax}", c, numeric, values)
                       for ax, c in zip("xyz", lk.com)])
        Iv = np.asarray(lk.inertia)
        In = sp.zeros(3, 3)
        for (a, b), nm in (((0, 0), "xx"), ((1, 1), "yy"), ((2, 2), "zz"), ((0, 1), "xy"),
                           ((0, 2), "xz"), ((1, 2), "yz")):
            In[a, b] = In[b, a] = _sym_or_num(f"I{i}_{nm}", float(Iv[a, b]), numeric, values)
        R = T[:3, :3]
        c = R * r + T[:3, 3]
        v = sp.Matrix([sum(D(c[k], j) * qd[j] for j in range(n)) for k in range(3)])
        wl = R.T * w                                      # angular velocity in link axes
        K += m * (v.T * v)[0] / 2 + (wl.T * In * wl)[0] / 2
        jm = lk.G ** 2 * lk.Jm
        K += _sym_or_num(f"Jm{i}G{i}^2", jm, numeric, values) * qd[i - 1] ** 2 / 2
        P += -m * gs * sum(gdir[k] * c[k] for k in range(3))
    K, P = red(K), red(P)
    L = K - P
    tau: list[Any] = []
    Bq: list[Any] = []
    for i in range(n):
        p = sp.diff(L, qd[i])
        e = sum(D(p, j) * qd[j] + sp.diff(p, qd[j]) * qdd[j] for j in range(n)) - D(L, i)
        bv = robot.links[i].G ** 2 * robot.links[i].B
        Bq.append(_sym_or_num(f"B{i + 1}G{i + 1}^2", bv, numeric, values) * qd[i])
        tau.append(red(e + Bq[i]))
    M = sp.Matrix(n, n, lambda i, j: red(sp.diff(K, qd[i], qd[j])))
    G = sp.Matrix([red(D(P, i)) for i in range(n)])
    C = sp.zeros(n, n)
    for k in range(n):
        for j in range(n):
            C[k, j] = red(sum(sp.Rational(1, 2) * (D(M[k, j], i) + D(M[k, i], j)
                                                   - D(M[i, j], k)) * qd[i] for i in range(n)))
    # the derivation equals M q'' + C q' + G + B q' exactly (as reduced polynomials)
    for i in range(n):
        rest = red(tau[i] - sum(M[i, j] * qdd[j] + C[i, j] * qd[j] for j in range(n))
                   - G[i] - Bq[i])
        if rest != 0:  # pragma: no cover - a failure here is a bug in this module
            raise AssertionError(f"Lagrange: tau{i + 1} differs from M q'' + C q' + G: {rest}")
    back = {c: sp.cos(qq) for (c, _), qq in ((cs[i], q[i]) for i in cs)}
    back.update({s_: sp.sin(q[i]) for i, (_, s_) in cs.items()})

    def trig(e: Any) -> Any:
        e = e.xreplace(back)
        return sp.trigsimp(e) if simplify else e

    rev = tuple(s_ for s_, lk in zip(q, robot.links) if lk.revolute)
    return LagrangeEOM(robot.name, tuple(q), tuple(qd), tuple(qdd), trig(K), trig(P),
                       sp.Matrix([e.xreplace(back) for e in tau]), M.applyfunc(trig),
                       C.applyfunc(trig), G.applyfunc(trig), sp.Matrix(Bq), values, rev)

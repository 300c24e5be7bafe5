"""Symbolic forward kinematics (sympy, imported only when called), in the notes' shorthand.

The joint variables are ``theta_i`` (revolute) and ``d_i`` (prismatic). By default the
non-zero constant lengths appear as symbols ``a_i`` and ``d_i`` as in the notes' tables;
``numeric=True`` puts in the robot's numbers. Twist angles alpha are exact (a multiple of
pi/180 becomes an exact sympy angle). Printing uses the notes' shorthand:
``c1 = cos(theta1)``, ``s12 = sin(theta1 + theta2)``, and so on.

For the cylindrical robot of Table 11.4 this prints A1, A2, A3 and T exactly as the notes
do. (The notes head the product ``T_2^0 = A1 A2 A3``; a product of three A matrices is
T_3^0, the pose of frame 3 in frame 0.)

>>> from armkit.models import get
>>> fks = get("cylindrical3").fk_symbolic()
>>> print(fks.T)
Matrix([[c1, 0, -s1, -d3*s1], [s1, 0, c1, c1*d3], [0, -1, 0, d1 + d2], [0, 0, 0, 1]])
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

if TYPE_CHECKING:  # pragma: no cover
    from armkit.model.robot import Robot


def _exact_angle(x: float) -> Any:
    import sympy as sp

    deg = x * 180.0 / np.pi
    if abs(deg - round(deg)) < 1e-9:
        return sp.pi * sp.Rational(int(round(deg)), 180)
    return sp.Float(x)


def exact_length(x: float) -> Any:
    """x as an exact sympy rational when it has at most six decimals, else a sympy Float.

    >>> exact_length(0.4318), exact_length(0.0)
    (2159/5000, 0)
    """
    import sympy as sp

    return sp.nsimplify(x, rational=True) if abs(x * 1e6 - round(x * 1e6)) < 1e-6 else sp.Float(x)


@dataclass(frozen=True)
class SymbolicFK:
    """Symbolic forward kinematics of a robot.

    Attributes
    ----------
    A : list of sympy.Matrix
        The A matrices in shorthand (c1, s1, ...).
    T : sympy.Matrix
        T = base . A1 ... An . tool, simplified, in shorthand.
    A_trig, T_trig : the same with explicit cos/sin of the joint symbols.
    q : tuple of sympy.Symbol
        The joint variables (theta_i or d_i).
    shorthand : dict
        Shorthand symbol -> the expression it stands for (c12 -> cos(theta1 + theta2)).
    """

    A: list[Any]
    T: Any
    A_trig: list[Any]
    T_trig: Any
    q: tuple[Any, ...]
    shorthand: dict[Any, Any]

    def latex(self) -> str:
        """LaTeX of every A_i and of T (shorthand), one equation per line."""
        import sympy as sp

        lines = [f"A_{{{i}}} = {sp.latex(m)}" for i, m in enumerate(self.A, 1)]
        lines.append(f"T_{{{len(self.A)}}}^{{0}} = {sp.latex(self.T)}")
        return "\n".join(lines)

    def _repr_latex_(self) -> str:
        return "$$" + self.latex().replace("\n", r" \\ ") + "$$"

    def evaluate(self, q: object, params: dict[str, float] | None = None) -> np.ndarray:
        """T as a float array at joint values q (n,); ``params`` gives the length symbols
        (``{"d1": 0.5}``) when they were kept symbolic."""
        import sympy as sp

        subs = {s: float(v) for s, v in zip(self.q, np.asarray(q, dtype=float))}
        for name, v in (params or {}).items():
            subs[sp.Symbol(name, real=True)] = float(v)
        return np.array(self.T_trig.subs(subs).evalf(), dtype=np.float64)

    def __str__(self) -> str:
        parts = [_table(f"A{i}", m) for i, m in enumerate(self.A, 1)]
        parts.append(_table(f"T_{len(self.A)}^0 = A1 ... A{len(self.A)}", self.T))
        return "\n\n".join(parts)


def _table(label: str, M: Any) -> str:
    """A matrix as aligned text rows under a label."""
    cells = [[str(M[i, j]).replace("*", " ") for j in range(M.shape[1])]
             for i in range(M.shape[0])]
    w = [max(len(r[j]) for r in cells) for j in range(M.shape[1])]
    rows = ["  [ " + "  ".join(c.rjust(w[j]) for j, c in enumerate(r)) + " ]" for r in cells]
    return label + " =\n" + "\n".join(rows)


def shorthand(expr: Any, jsyms: list[Any], table: dict[Any, Any]) -> Any:
    """Replace cos/sin of sums of the joint symbols ``jsyms`` by c1, s12, ... (the
    notes' shorthand); each new symbol and the function it stands for go into ``table``.

    >>> import sympy as sp
    >>> t1, t2 = sp.symbols("theta1 theta2", real=True)
    >>> table = {}
    >>> shorthand(sp.cos(t1 + t2) + sp.sin(t1), [t1, t2], table)
    c12 + s1
    """
    import sympy as sp

    index = {s: i for i, s in enumerate(jsyms, 1)}

    def name_of(arg: Any) -> str | None:
        terms = sp.Add.make_args(sp.expand(arg))
        idx = []
        for t in terms:
            if t in index:
                idx.append(index[t])
            else:
                return None
        return "".join(str(i) for i in sorted(idx))

    def rep(f: Any) -> Any:
        tag = name_of(f.args[0])
        if tag is None:
            return f
        sym = sp.Symbol(("c" if f.func is sp.cos else "s") + tag, real=True)
        table[sym] = f
        return sym

    return expr.replace(lambda e: e.func in (sp.cos, sp.sin), rep)


def fk_symbolic(robot: "Robot", *, numeric: bool = False) -> SymbolicFK:
    """Symbolic A matrices and T for ``robot`` (see module docstring)."""
    import sympy as sp

    qs, rev_syms, A_list = [], [], []
    for i, lk in enumerate(robot.links, 1):
        a = exact_length(lk.a) if numeric or lk.a == 0 else sp.Symbol(f"a{i}", real=True)
        alpha = _exact_angle(lk.alpha)
        if lk.revolute:
            qi = sp.Symbol(f"theta{i}", real=True)
            rev_syms.append(qi)
            theta = qi + _exact_angle(lk.theta + lk.offset)
            d = exact_length(lk.d) if numeric or lk.d == 0 else sp.Symbol(f"d{i}", real=True)
        else:
            qi = sp.Symbol(f"d{i}", real=True)
            theta = _exact_angle(lk.theta)
            d = qi + exact_length(lk.offset)
        qs.append(qi)
        ct, st = sp.cos(theta), sp.sin(theta)
        ca, sa = sp.cos(alpha), sp.sin(alpha)
        if robot.convention == "modified":
            A = sp.Matrix([[ct, -st, 0, a], [st * ca, ct * ca, -sa, -sa * d],
                           [st * sa, ct * sa, ca, ca * d], [0, 0, 0, 1]])
        else:
            A = sp.Matrix([[ct, -st * ca, st * sa, a * ct], [st, ct * ca, -ct * sa, a * st],
                           [0, sa, ca, d], [0, 0, 0, 1]])
        A_list.append(A)

    def mat(M: np.ndarray) -> Any:
        return sp.Matrix(4, 4, [exact_length(float(v)) for v in M.ravel()])

    T = mat(robot.base) if not np.array_equal(robot.base, np.eye(4)) else sp.eye(4)
    for A in A_list:
        T = T * A
    if not np.array_equal(robot.tool, np.eye(4)):
        T = T * mat(robot.tool)
    T = T.applyfunc(lambda e: sp.trigsimp(sp.expand(e)))
    A_list = [A.applyfunc(sp.simplify) for A in A_list]
    table: dict[Any, Any] = {}
    A_short = [A.applyfunc(lambda e: shorthand(e, rev_syms, table)) for A in A_list]
    T_short = T.applyfunc(lambda e: sp.factor_terms(shorthand(e, rev_syms, table)))
    return SymbolicFK(A=A_short, T=T_short, A_trig=A_list, T_trig=T, q=tuple(qs),
                      shorthand=table)

"""The Jacobian derived symbolically from the symbolic forward kinematics (sympy).

Lecture 8 leaves the two-link planar Jacobian as homework: differentiating
x_e = l1 c1 + l2 c12 and y_e = l1 s1 + l2 s12 gives

    J = [[-l1 s1 - l2 s12, -l2 s12],
         [ l1 c1 + l2 c12,  l2 c12]]

:func:`jacobian_symbolic` does this for any robot: the linear rows are the partial
derivatives of the tool position of ``fk_symbolic`` (the notes' total-derivative
argument), the angular rows the joint axes (z of frame i-1 for standard DH, of frame i for
modified DH; zero for prismatic joints). Printed in the notes' shorthand.

>>> from armkit.models import get
>>> print(jacobian_symbolic(get("planar2"), task="vx vy", lengths="l"))
J =
  [ -l1 s1 - l2 s12  -l2 s12 ]
  [  l1 c1 + l2 c12   l2 c12 ]
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from armkit.kinematics.differential import ROWS, task_rows

if TYPE_CHECKING:  # pragma: no cover
    from armkit.model.robot import Robot


@dataclass(frozen=True)
class SymbolicJacobian:
    """J in shorthand (``.J``) and with explicit cos/sin (``.J_trig``), rows named."""

    J: Any
    J_trig: Any
    q: tuple[Any, ...]
    rows: tuple[str, ...]
    shorthand: dict[Any, Any]

    def evaluate(self, q: object, params: dict[str, float] | None = None) -> np.ndarray:
        """J as floats at joint values q; ``params`` gives the length symbols' numbers."""
        import sympy as sp

        subs = {s: float(v) for s, v in zip(self.q, np.asarray(q, dtype=float))}
        for name, v in (params or {}).items():
            subs[sp.Symbol(name, real=True)] = float(v)
        return np.array(self.J_trig.subs(subs).evalf(), dtype=np.float64)

    def latex(self) -> str:
        """LaTeX of J (shorthand)."""
        import sympy as sp

        return "J = " + sp.latex(self.J)

    def _repr_latex_(self) -> str:
        return "$" + self.latex() + "$"

    def __str__(self) -> str:
        from armkit.kinematics.symbolic import _table

        return _table("J", self.J.applyfunc(_notes_order))


def _notes_order(expr: Any) -> Any:
    """expr with each product printed lengths first, then c1, s12, ... (``l1*c1``)."""
    import re

    import sympy as sp

    def key(f: Any) -> tuple[int, str]:
        return (1 if re.fullmatch(r"[cs]\d+", str(f)) else 0, str(f))

    terms = []
    for t in sp.Add.make_args(expr):
        coeff, factors = t.as_coeff_mul()
        body = "*".join(str(f) for f in sorted(factors, key=key))
        if coeff == 1:
            terms.append(body or "1")
        elif coeff == -1:
            terms.append("-" + (body or "1"))
        else:
            terms.append(f"{coeff}*{body}" if body else str(coeff))
    text = " + ".join(terms).replace("+ -", "- ")
    return sp.Symbol(text)


def jacobian_symbolic(robot: Robot, *, task: object = "all", numeric: bool = False,
                      lengths: str = "a") -> SymbolicJacobian:
    """Symbolic geometric Jacobian of the tool point (rows as ``task``, default all six).

    Parameters
    ----------
    robot : Robot
    task : rows to keep ("vx vy" gives the notes' 2 x 2 planar Jacobian)
    numeric : bool
        Put in the robot's lengths (else symbols ``a_i``, ``d_i``).
    lengths : {"a", "l"}
        ``"l"`` renames the link lengths a_i to l_i as Lecture 8 writes them.
    """
    import sympy as sp

    from armkit.kinematics.symbolic import shorthand, fk_symbolic

    fks = fk_symbolic(robot, numeric=numeric)
    q = fks.q
    T = sp.eye(4)
    zs = []
    for A, lk in zip(fks.A_trig, robot.links):
        Tn = T * A
        zs.append(((Tn if robot.convention == "modified" else T)[:3, 2], lk.revolute))
        T = Tn
    if not np.array_equal(robot.base, np.eye(4)) or not np.array_equal(robot.tool, np.eye(4)):
        T = fks.T_trig
        # the base rotates the axes as well
        Rb = sp.Matrix(3, 3, [sp.nsimplify(float(v), rational=True)
                              for v in robot.base[:3, :3].ravel()])
        zs = [(Rb * z, rev) for z, rev in zs]
    p = T[:3, 3]
    lin = p.jacobian(sp.Matrix(q))
    ang = sp.Matrix.hstack(*[z if rev else sp.zeros(3, 1) for z, rev in zs])
    J = sp.Matrix.vstack(lin, ang).applyfunc(lambda e: sp.trigsimp(sp.expand(e)))
    idx = list(task_rows(task))
    J = J.extract(idx, list(range(robot.n)))
    if lengths == "l":
        ren = {sp.Symbol(f"a{i}", real=True): sp.Symbol(f"l{i}", real=True)
               for i in range(1, robot.n + 1)}
        J = J.xreplace(ren)
    rev = [s for s, lk in zip(q, robot.links) if lk.revolute]
    table: dict[Any, Any] = {}
    Js = J.applyfunc(lambda e: shorthand(e, rev, table))
    return SymbolicJacobian(Js, J, tuple(q), tuple(ROWS[i] for i in idx), table)

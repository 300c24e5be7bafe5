"""The instruction set is language-neutral: code built without VAL's syntax runs the same."""
from __future__ import annotations

import numpy as np

from armkit.controller import Controller
from armkit.models import get
from armkit.program import isa
from armkit.program.checker import check_unit
from armkit.program.machine import Machine, Status


def test_hand_built_unit_runs_on_the_machine() -> None:
    c = lambda v: isa.Const(0, 0, v)
    code = (
        isa.SetLoc(1, 1, "p = trans(...)", "P", isa.Fn(1, 5, "TRANS", (
            c(500.0), c(100.0), c(400.0), c(0.0), c(180.0), c(0.0)))),
        isa.SetReal(2, 1, "n = 0", "N", c(0.0)),
        isa.MoveTo(3, 1, "approach p 50", isa.Loc(3, 9, "P"), False, c(50.0)),
        isa.SetReal(4, 1, "n += 1", "N", isa.Op(4, 1, "+", (isa.Real(4, 1, "N"), c(1.0)))),
        isa.JumpIf(5, 1, "until n == 3", isa.Op(5, 7, "<", (isa.Real(5, 7, "N"), c(3.0))), 3),
        isa.MoveTo(6, 1, "line to p", isa.Loc(6, 9, "P"), True),
    )
    unit = isa.Unit({"AML": isa.Routine("AML", code)}, "AML")
    check_unit(unit, robot=get("puma560"))
    ctl = Controller(get("puma560"))
    m = Machine(ctl, unit)
    out = m.run()
    assert out.status == Status.COMPLETED and out.instructions == 10
    assert m.reals["N"] == 3
    assert np.allclose(ctl.pose[:3, 3], [0.5, 0.1, 0.4], atol=1e-9)
    assert [e.line for e in ctl.log if e.message.startswith("line done")] == [6]

"""Write tests/data/ik_hard_cases.json: IK targets that are hard on purpose.

Made with armkit's own fk (no peer involved), so the file records *joint vectors* whose
poses a correct IK must recover. Run: ``.venv/bin/python tests/data/make_ik_hard_cases.py``.
Kinds: ``near_singular`` (a hair away from a singularity), ``singular`` (on it),
``on_limit`` (joints exactly on a limit), ``tiny_move`` (a target 1e-7 m / 1e-7 rad
from a start, solved numerically from that start).
"""
from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np

from armkit.models import get

B = math.atan2(0.4318, 0.0203)  # PUMA forearm angle: theta3 = -B puts it in line
D = math.radians


def main() -> None:
    cases = []

    def add(robot, kind, q, note, q0=None, move=None):
        r = get(robot)
        q = np.asarray(q, dtype=float)
        T = r.fk(q)
        if move is not None:  # small rigid move of the target
            from armkit.spatial import rotz

            T = T.copy()
            T[:3, 3] += move
            T[:3, :3] = rotz(1e-7) @ T[:3, :3]
        cases.append({"robot": robot, "kind": kind, "note": note, "q": q.tolist(),
                      "q0": None if q0 is None else np.asarray(q0, float).tolist(),
                      "T": T.tolist()})

    add("puma560", "near_singular", [0.3, 0.5, -1.2, 0.4, 1e-7, 0.2], "theta5 = 1e-7")
    add("puma560", "near_singular", [0.3, 0.5, -1.2, 0.4, -3e-9, 0.2], "theta5 = -3e-9")
    add("puma560", "singular", [0.3, 0.5, -1.2, 0.4, 0.0, 0.2], "theta5 = 0 exactly")
    add("puma560", "near_singular", [0.1, 0.2, -B + 1e-6, 0.3, -0.4, 0.5],
        "forearm 1e-6 rad from in line with the upper arm")
    add("puma560", "on_limit", [D(160), D(-45), D(45), D(170), D(-100), D(266)],
        "joints 1-6 on a limit")
    add("puma560", "on_limit", [D(-160), D(225), D(-225), D(-110), D(100), D(-266)],
        "joints 1-6 on the other limit")
    add("planar2", "near_singular", [0.4, 1e-8], "theta2 = 1e-8: almost stretched")
    add("planar2", "on_limit", [-math.pi, D(170)], "theta1 = -180, theta2 = 170 deg")
    add("elbow3", "near_singular", [0.2, 1.2, -2.4], "wrist centre near z0")
    add("elbow3_offset", "near_singular", [0.5, 0.9, -1.7], "an ordinary pose")
    add("elbow3_offset", "on_limit", [math.pi, -math.pi, math.pi / 2], "on limits")
    add("scara", "on_limit", [D(150), D(-145), 0.3, D(360)], "every joint on a limit")
    add("scara", "near_singular", [0.2, 1e-9, 0.1, 0.3], "theta2 = 1e-9: stretched")
    add("stanford", "on_limit", [D(170), D(-170), 1.27, D(-170), D(90), D(170)],
        "every joint on a limit")
    add("stanford", "near_singular", [0.4, 0.3, 0.6, 0.2, 2e-8, 0.1], "theta5 = 2e-8")
    add("cylindrical3", "on_limit", [-math.pi, 0.0, 0.2], "theta1 = -180, d2 = 0, d3 = 0.2")
    add("spherical3", "on_limit", [0.3, D(120), 1.0], "theta2 and d3 on their limits")
    add("cartesian3", "on_limit", [0.0, 1.0, 0.0], "slides on their limits")
    q = [0.1, -0.4, 0.2, -2.1, 0.1, 1.9, 0.6]
    add("panda", "tiny_move", q, "target moved by 1e-7 m and 1e-7 rad from fk(q0)", q0=q,
        move=np.array([1e-7, -1e-7, 5e-8]))
    qn = [0.0, -0.3, 0.0, -2.2, 0.0, 2.0, 0.785]
    add("panda", "on_limit", [D(166.0030619833), -0.3, 0.0, D(-3.99924541), 0.0, 2.0, 0.785],
        "joints 1 and 4 on a limit", q0=qn)
    add("puma560", "tiny_move", [0.3, 0.5, -1.2, 0.4, -0.6, 0.2],
        "target moved by 1e-7 from fk(q0)", q0=[0.3, 0.5, -1.2, 0.4, -0.6, 0.2],
        move=np.array([1e-7, 0.0, -1e-7]))
    out = {"meta": {"generator": "tests/data/make_ik_hard_cases.py", "made_with": "armkit fk",
                    "units": "SI: m, rad"},
           "notes": [("q: the joint vector whose pose T is (for tiny_move T is moved "
                      "slightly, and q0 is the start)"),
                     ("closed-form robots: ik_all(T, q0=q) must contain q and mark it ok; "
                      "the Panda: ik(T, q0=q0) must be ok")],
           "cases": cases}
    path = Path(__file__).with_name("ik_hard_cases.json")
    path.write_text(json.dumps(out, indent=1) + "\n")
    print(f"wrote {len(cases)} cases to {path}")


if __name__ == "__main__":
    main()

"""Compiled closed-form IK of the Universal Robots geometry (private): 8 branches.

The arm (standard DH, canonical table of :mod:`armkit.kinematics.ik.detect`, the last
row's a6 and alpha6 already in the tool): alpha1 = +-90 deg, axes 2, 3 and 4 parallel
(alpha2, alpha3 in {0, 180} deg, eps2 = cos alpha2, eps3 = cos alpha3), alpha4 and alpha5
= +-90 deg, a4 = a5 = 0; a1 and every d free. The solution follows the published
analytic one (K. P. Hawkins, "Analytic Inverse Kinematics for the Universal Robots UR-5/
UR-10 Arms", Georgia Tech, 2013), written for any signs of the twists and lengths:

1. the flange point o5 = p - d6 z6; the axis z1 = n1 = s_alpha1 (sin t1, -cos t1, 0) of
   joints 2-4 is horizontal and every frame origin from o1 to o5 lies at
   D = d2 + eps2 d3 + eps2 eps3 d4 along it, so sin t1 x5 - cos t1 y5 = delta with
   delta = s_alpha1 D: t1 = atan2(y5, x5) + atan2(delta, X), X = +-sqrt(r^2 - delta^2)
   (two shoulders; none when r < |delta|);
2. n1 seen from the tool frame is k (cos t6 sin t5, -sin t6 sin t5, -s_alpha5 cos t5),
   k = s_alpha4 eps2 eps3: cos t5 from its z component (two wrists, +-sin t5), t6 from
   the other two (at sin t5 = 0, where t6 and t2, t3, t4 turn about parallel axes, held
   at q0's value, or moved to the nearest value with which the elbow still reaches:
   :func:`reachable_t6`);
3. the joint-4 origin o4 = o5 - d5 z4 and the direction of x4, in frame 1, give a planar
   two-link problem for t2, t3 (two elbows), and t4 = eps2 eps3 (psi - t2 - eps2 t3).

Branch b = 4 shoulder + 2 elbow + wrist (shoulder 0 RIGHTY, 1 LEFTY; elbow 0 ABOVE,
1 BELOW; wrist 0 NOFLIP, 1 FLIP), the order of the PUMA's branches; the labels are those
of :mod:`armkit.kinematics.ik.configs`:

* RIGHTY when X delta >= 0 (X the reach of o5 along x1 from axis 1): seen from above,
  looking from axis 1 towards the flange, the plane of links 2-4 lies to the right;
* ABOVE when the elbow (o2) is above the line from the shoulder o1 to o4:
  fwd a2 a3 sin(eps2 t3) < 0 with fwd the sign of s_alpha1 times the reach of o4 along x1;
* NOFLIP when s_alpha4 s_alpha5 sin t5 >= 0 (t5 <= 0 for the published UR tables, whose
  wrist has the PUMA 560's twists alpha4 = 90, alpha5 = -90 deg).

g = (d1, a1, s_alpha1, a2, a3, eps2, eps3, D, d5, d6, s_alpha4, s_alpha5).
"""
from __future__ import annotations

import math

from armkit._accel import njit
from armkit.kinematics.ik._closed_kernels import hold_tol, offset_reach, reach_check, wrist_centre

TWO_PI = 2.0 * math.pi


@njit
def _wrap(x):  # type: ignore
    """x in [-pi, pi)."""
    return x - TWO_PI * math.floor((x + math.pi) / TWO_PI)


@njit
def reachable_t6(t6h, px, py, pz, c1, s1, sa1, y6x, y6y, y6z, zn, e, A2,  # type: ignore
                 A3, tol):
    """theta6 at a wrist singularity (z6 = +-z1): q0's value ``t6h`` when the two-link arm
    then reaches the joint-4 origin, else the nearest value that does.

    There theta2, theta3, theta4 and theta6 turn about parallel axes: a planar 4R arm,
    with a one-parameter self-motion, but not every theta6 is on it: the joint-4 origin
    o4 = o5 - e y5(theta6) (e = d5 s_alpha5) runs round a circle of radius |d5| about o5,
    and only where its distance rho from the shoulder lies between |a2| - |a3| and
    |a2| + |a3| does the elbow reach it (within tol: then theta6 is kept; a moved
    theta6 puts rho tol / 4 inside the boundary, or on it where the circle only touches
    the boundary). p = o5 - o1 (base axes),
    zn = z6 . z1 (+-1)."""
    u5 = c1 * px + s1 * py        # o5 - o1 in frame 1's plane (x1, y1 = s_alpha1 z0)
    w5 = sa1 * pz
    cr = math.hypot(u5, w5)
    B = 2.0 * abs(e) * cr
    if B < 1e-12:
        return t6h
    Yu, Yw = c1 * y6x + s1 * y6y, sa1 * y6z
    sz = 1.0 if zn >= 0.0 else -1.0
    # the offset -e y5 points at angle angY - sz t6 (+ pi when e > 0)
    base = math.atan2(Yw, Yu) + (math.pi if e > 0.0 else 0.0)
    ac = math.atan2(w5, u5)
    A = cr * cr + e * e
    dh = _wrap(base - sz * t6h - ac)
    rho2 = A + B * math.cos(dh)
    inner = max(0.0, abs(A2 - A3) - tol)
    if inner * inner <= rho2 <= (A2 + A3 + tol) ** 2:
        return t6h
    inner = abs(A2 - A3) + 0.25 * tol
    m1 = max(-1.0, (inner * inner - A) / B)
    m2 = min(1.0, ((A2 + A3 - 0.25 * tol) ** 2 - A) / B)
    if m1 > m2:
        # the circle only touches the reach (within tol): its point nearest the reach
        if abs(cr - abs(e)) <= A2 + A3 + tol and abs(cr - abs(e)) > A2 + A3 - 0.25 * tol:
            ad = math.pi           # the circle's point nearest the shoulder
        elif abs(A2 - A3) - tol <= cr + abs(e) < abs(A2 - A3) + 0.25 * tol:
            ad = 0.0               # the circle's point farthest from it
        else:
            return t6h             # no theta6 reaches: the branch is out of reach
    else:
        lo = math.acos(m2)         # |angle(offset) - angle(o5 - o1)| in [lo, hi]
        hi = math.acos(m1)
        ad = min(max(abs(dh), lo), hi)
    d = ad if dh >= 0.0 else -ad
    t6 = sz * (base - ac - d)
    return t6h + _wrap(t6 - t6h)


@njit
def ur(Tb, g, hold, tol, sing, cand, code, why, amount):  # type: ignore
    """UR arm: 8 branches (see the module text); cand gets the DH angles."""
    d1, a1, sa1, a2, a3 = g[0], g[1], g[2], g[3], g[4]
    e2, e3, D, d5, d6, sa4, sa5 = g[5], g[6], g[7], g[8], g[9], g[10], g[11]
    delta = sa1 * D
    hand = 1.0 if delta >= 0.0 else -1.0
    k = sa4 * e2 * e3
    kap = sa4 * sa5
    A2, A3 = abs(a2), abs(a3)
    sg2 = 1.0 if a2 >= 0.0 else -1.0
    sga = 1.0 if a2 * a3 >= 0.0 else -1.0
    heps = hold_tol(tol, sing)
    for kk in range(Tb.shape[0]):
        x6x, x6y, x6z = Tb[kk, 0, 0], Tb[kk, 1, 0], Tb[kk, 2, 0]
        y6x, y6y, y6z = Tb[kk, 0, 1], Tb[kk, 1, 1], Tb[kk, 2, 1]
        z6x, z6y, z6z = Tb[kk, 0, 2], Tb[kk, 1, 2], Tb[kk, 2, 2]
        ox, oy, oz = wrist_centre(Tb, kk, d6)
        r = math.hypot(ox, oy)
        ext = offset_reach(r, delta, tol, kk, 8, code, why, amount)
        if ext < 0.0:
            continue
        phi = math.atan2(oy, ox)
        fail_w = 0
        fail_a = math.inf
        anyok = False
        for sh in range(2):
            X = -hand * ext if sh == 1 else hand * ext
            if r <= heps and abs(delta) < sing:
                t1 = hold[0] + (math.pi if sh == 1 else 0.0)
            else:
                t1 = phi + math.atan2(delta, X)
            c1, s1 = math.cos(t1), math.sin(t1)
            sing_sh = ext < sing
            # n1 = z1 in the base frame, and in the tool frame (v)
            nx, ny = sa1 * s1, -sa1 * c1
            vx = x6x * nx + x6y * ny
            vy = y6x * nx + y6y * ny
            vz = z6x * nx + z6y * ny
            c5 = -k * sa5 * vz
            c5 = min(1.0, max(-1.0, c5))
            S5 = math.hypot(vx, vy)
            for wr in range(2):
                s5 = kap * S5 if wr == 0 else -kap * S5
                t5 = math.atan2(s5, c5)
                if S5 <= heps:
                    t6 = reachable_t6(hold[5], ox - a1 * c1, oy - a1 * s1, oz - d1, c1, s1,
                                      sa1, y6x, y6y, y6z, vz, d5 * sa5, A2, A3, tol)
                else:
                    sg = 1.0 if k * s5 > 0.0 else -1.0
                    t6 = math.atan2(-vy * sg, vx * sg)
                    if S5 < 1e-4:
                        # theta6 from components of size sin(theta5) carries their
                        # rounding / sin(theta5); where that leaves the elbow short, the
                        # nearest theta6 that reaches costs only |change| sin(theta5) of
                        # rotation: taken when that is within tol / 4 (fk still checks)
                        t6r = reachable_t6(t6, ox - a1 * c1, oy - a1 * s1, oz - d1, c1, s1,
                                           sa1, y6x, y6y, y6z, vz, d5 * sa5, A2, A3, tol)
                        if abs(t6r - t6) * S5 <= 0.25 * tol:
                            t6 = t6r
                sing_wr = S5 < sing
                c6, s6 = math.cos(t6), math.sin(t6)
                # frame 5 axes in the base frame
                x5x, x5y, x5z = c6 * x6x - s6 * y6x, c6 * x6y - s6 * y6y, c6 * x6z - s6 * y6z
                y5x, y5y, y5z = s6 * x6x + c6 * y6x, s6 * x6y + c6 * y6y, s6 * x6z + c6 * y6z
                # z4 = s_alpha5 y5; o4 = o5 - d5 z4; x4 = c5 x5 + s_alpha5 s5 z5
                px = ox - d5 * sa5 * y5x - a1 * c1
                py_ = oy - d5 * sa5 * y5y - a1 * s1
                pz = oz - d5 * sa5 * y5z - d1
                x4x = c5 * x5x + sa5 * s5 * z6x
                x4y = c5 * x5y + sa5 * s5 * z6y
                x4z = c5 * x5z + sa5 * s5 * z6z
                # frame 1: x1 = (c1, s1, 0), y1 = (0, 0, s_alpha1)
                u = c1 * px + s1 * py_
                w = sa1 * pz
                psi = math.atan2(sa1 * x4z, c1 * x4x + s1 * x4y)
                rho = math.hypot(u, w)
                ww, am, Dc, S, E = reach_check(rho, A2, A3, tol)
                b0 = 4 * sh + wr
                if ww != 0:
                    code[kk, b0] = 2
                    code[kk, b0 + 2] = 2
                    if am < fail_a:
                        fail_a = am
                        fail_w = ww
                    continue
                anyok = True
                fwd = 1.0 if sa1 * u >= 0.0 else -1.0
                for el in range(2):
                    b = b0 + 2 * el
                    sph = (-fwd * sga if el == 0 else fwd * sga) * S
                    cph = sga * Dc
                    p3 = math.atan2(sph, cph)
                    if rho <= heps:
                        t2 = hold[1]
                    else:
                        t2 = math.atan2(w, u) - math.atan2(a3 * sph, sg2 * E)
                    cand[kk, b, 0] = t1
                    cand[kk, b, 1] = t2
                    cand[kk, b, 2] = e2 * p3
                    cand[kk, b, 3] = e2 * e3 * (psi - t2 - p3)
                    cand[kk, b, 4] = t5
                    cand[kk, b, 5] = t6
                    c = 0
                    if sing_sh or sing_wr or abs(S) < sing or rho < sing:
                        c = 1
                    code[kk, b] = c
        if not anyok:
            why[kk] = fail_w
            amount[kk] = fail_a

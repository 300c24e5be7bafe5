"""Compiled closed-form IK kernels (private): the notes' geometric solutions, every branch.

Every kernel takes the *bare-chain* targets ``Tb`` (N, 4, 4) (base and tool removed), the
solver's geometry ``g`` (a float array, see :mod:`armkit.kinematics.ik.closed`) and ``hold``
(n,), the DH joint values to hold where a joint is undetermined (a singular target), and
fills

* ``cand`` (N, B, n): DH joint values (theta for R, d for P), *before* the table's
  constant theta/d/offset are subtracted;
* ``code`` (N, B): 0 a solution, 1 a solution at a singular configuration, 2 none;
* ``why`` (N,) and ``amount`` (N,): 0 reachable; 1 beyond the reach by ``amount`` m;
  2 inside the inner boundary by ``amount`` m; 3 off the arm's plane by ``amount`` m;
  4 a tool orientation the arm cannot take, off by ``amount`` rad.

Angles: numpy's ``atan2(y, x)``; the notes' ``Atan2(x, y)`` is written with the arguments
the other way round (see :mod:`armkit.spatial.atan2`).

Where Lecture 11's printed formulas slip, these kernels follow the derivations (each slip
is tested in ``tests/kinematics/ik/test_notes.py`` and listed in ``docs/ik.md``):

* the planar theta1 uses atan2(y, x), not tan^-1(y / x) (wrong by pi when x < 0);
* the shoulder offset is d = d2 + d3 ("d2 = d, and d3 = d" reads "or");
* theta1 = phi - alpha with alpha = Atan2(+-sqrt(r^2 - d^2), -d) (notes' order) for an
  offset along +z1; the printed right-arm formula's minus sign contradicts its own
  derivation theta1 = alpha + beta;
* r is sqrt(x^2 + y^2) in theta1 but sqrt(x^2 + y^2 - d^2) in D and theta2, and theta2 on
  the theta1 = pi + phi branches needs -r;
* the PUMA's forearm is sqrt(a3^2 + d4^2) at atan2(d4, a3) to x3, not a3.
"""
from __future__ import annotations

import math

import numpy as np

from armkit._accel import njit
from armkit.kinematics._fk_kernels import _chain

TWO_PI = 2.0 * math.pi


@njit
def two_link(x, y, a2, D, S, E, sign):  # type: ignore
    """Planar two-link arm (Fig. 11.2): theta2 = atan2(sign sqrt(1 - D^2), D) and
    theta1 = atan2(y, x) - atan2(a2 s2, a1 + a2 c2) (atan2, where the notes print
    tan^-1(y / x)). D, S = sqrt(1 - D^2) and E = a1 + a2 D come from :func:`reach_check`,
    which computes them without cancellation. sign = -1 is the notes' elbow up, +1 elbow
    down. Returns (theta1, theta2, s2)."""
    s2 = sign * S
    t2 = math.atan2(s2, D)
    t1 = math.atan2(y, x) - math.atan2(a2 * s2, E)
    return t1, t2, s2


@njit
def reach_check(rho, a1, a2, tol):  # type: ignore
    """(why, amount, D, S, E) for a two-link reach rho: the law of cosines
    D = cos(theta2) = (rho^2 - a1^2 - a2^2) / (2 a1 a2), clipped within tol of the reach,
    with S = sin(theta2) >= 0 and E = a1 + a2 D.

    Near full stretch or full fold, 1 - D^2 computed from D loses half the digits (an
    elbow angle wrong by 1e-8 rad at D = -1 + 1e-16); here it is the product of the
    factors (hi - rho)(hi + rho) and (rho - lo)(rho + lo), which keeps the distance of the
    target from the reach boundary exact, and E is taken from the smaller factor so the
    folded arm with equal links (E -> 0) keeps its digits too."""
    hi = a1 + a2
    lo = abs(a1 - a2)
    if rho > hi + tol:
        return 1, rho - hi, 1.0, 0.0, hi
    if rho < lo - tol:
        return 2, lo - rho, -1.0, 0.0, a1 - a2
    den = 2.0 * a1 * a2
    u = max(0.0, hi - rho) * (hi + rho) / den      # 1 - D
    v = max(0.0, rho - lo) * (rho + lo) / den      # 1 + D
    if u <= v:
        D = 1.0 - u
        E = hi - a2 * u
    else:
        D = v - 1.0
        E = (a1 - a2) + a2 * v
    return 0, 0.0, D, math.sqrt(u * v), E


@njit
def hold_tol(tol, sing):  # type: ignore
    """Below this distance (m) or sine a free joint is held at its q0 value: holding it
    moves the tool by at most twice the distance, which stays within tol / 2. Between it
    and ``sing`` the target is singular (status SINGULAR) but every joint is computed."""
    return min(sing, 0.25 * tol)


@njit(inline="always")
def wrist_centre(Tb, k, d6):  # type: ignore
    """The wrist centre (x, y, z) of target k: its tool point moved back d6 along its z
    axis."""
    return (Tb[k, 0, 3] - d6 * Tb[k, 0, 2], Tb[k, 1, 3] - d6 * Tb[k, 1, 2],
            Tb[k, 2, 3] - d6 * Tb[k, 2, 2])


@njit(inline="always")
def offset_reach(r, h, tol, k, nb, code, why, amount):  # type: ignore
    """The reach sqrt(r^2 - h^2) (0 on the cylinder) past a lateral shoulder offset h of a
    wrist centre at distance r from the z axis; why[k] and amount[k] written. A wrist
    centre inside the offset's cylinder (r < |h| - tol) is out of reach (why 2, the nb
    branches of target k code 2): -1."""
    why[k] = 0
    amount[k] = 0.0
    if r < abs(h) - tol:
        why[k] = 2
        amount[k] = abs(h) - r
        for b in range(nb):
            code[k, b] = 2
        return -1.0
    e2 = r * r - h * h
    return math.sqrt(e2) if e2 > 0.0 else 0.0


@njit(inline="always")
def _planar_reach(Tb, k, a1, a2, tol, why, amount):  # type: ignore
    """The position (x, y, z) of target k, its distance rho from the z axis and its
    two-link reach (w, D, S, E) as :func:`reach_check` gives them; why[k] and amount[k]
    written."""
    x, y, z = Tb[k, 0, 3], Tb[k, 1, 3], Tb[k, 2, 3]
    rho = math.hypot(x, y)
    w, am, D, S, E = reach_check(rho, a1, a2, tol)
    why[k] = w
    amount[k] = am
    return x, y, z, rho, w, D, S, E


@njit(inline="always")
def _planar_branch(x, y, rho, a2, D, S, E, sign, sing, heps, hold1):  # type: ignore
    """(theta1, theta2, code) of one two-link branch (elbow ``sign`` as for
    :func:`two_link`): code 1 where the branch is singular, theta1 held at ``hold1``
    where it is free."""
    t1, t2, s2 = two_link(x, y, a2, D, S, E, sign)
    c = 0
    if rho < sing:  # folded onto the base (a1 = a2): theta1 is free there
        c = 1
        if rho <= heps:
            t1 = hold1
    if abs(s2) < sing:  # fully stretched or fully folded: one solution
        c = 1
    return t1, t2, c


@njit
def planar2(Tb, g, hold, tol, sing, cand, code, why, amount):  # type: ignore
    """Two-link planar arm: branch 0 elbow up (ABOVE, theta2 < 0), 1 elbow down (BELOW).
    g = (a1, a2, z_plane)."""
    a1, a2, zp = g[0], g[1], g[2]
    heps = hold_tol(tol, sing)
    for k in range(Tb.shape[0]):
        x, y, z, rho, w, D, S, E = _planar_reach(Tb, k, a1, a2, tol, why, amount)
        if w == 0 and abs(z - zp) > tol:
            why[k] = 3
            amount[k] = abs(z - zp)
        for b in range(2):
            if w != 0:
                code[k, b] = 2
                continue
            t1, t2, c = _planar_branch(x, y, rho, a2, D, S, E, -1.0 if b == 0 else 1.0,
                                       sing, heps, hold[0])
            cand[k, b, 0] = t1
            cand[k, b, 1] = t2
            code[k, b] = c


@njit
def elbow_position(x, y, z, g, hold1, hold2, tol, sing, out, codes):  # type: ignore
    """Shoulder, upper arm and forearm of an elbow arm for the wrist centre (x, y, z).

    g = (d1, a2, L, beta, delta, s_alpha1, a1, eps2): L and beta give the forearm (L = a3,
    beta = 0 for the notes' elbow arm; L = sqrt(a3^2 + d4^2), beta = atan2(d4, a3) for the
    PUMA); delta = s_alpha1 (d2 + eps2 d3) is the shoulder offset along z1 with
    sin(theta1 - phi) = delta / r; a1 the shoulder offset along x1 (KUKA KR, ABB IRB:
    the two-link problem starts at a1 from the waist axis, so each shoulder has its own
    reach); eps2 = cos(alpha2) = +-1 (axis 3 along or against axis 2).
    Branches: 0 RIGHTY ABOVE, 1 RIGHTY BELOW, 2 LEFTY ABOVE, 3 LEFTY BELOW.
    out (4, 3) gets the DH angles; codes (4,); returns (why, amount), non-zero only when
    no branch exists. hold1, hold2: the DH angles theta1, theta2 take where they are free
    (wrist centre on z0; wrist centre at the shoulder, possible when a2 = L).
    """
    d1, a2, L, beta, delta, sa = g[0], g[1], g[2], g[3], g[4], g[5]
    a1, e2 = g[6], g[7]
    r = math.hypot(x, y)
    s = z - d1
    hand = 1.0 if delta >= 0.0 else -1.0  # RIGHTY reaches along +x1 when the offset is +z1
    if r < abs(delta) - tol:
        for b in range(4):
            codes[b] = 2
        return 2, abs(delta) - r
    heps = hold_tol(tol, sing)
    gap = r - abs(delta)   # the target's distance from the shoulder-singular cylinder
    # sqrt(r^2 - d^2): the reach in the arm plane. A gap at the rounding level of r is taken
    # as none: the square root would turn it (1e-17 m) into an in-plane reach of 1e-9 m and
    # give a folded arm a theta2 driven by rounding noise, differently in compiled and plain
    # Python code (one rounds the gap to +1e-17, the other to -3e-17)
    ext = math.sqrt(gap * (r + abs(delta))) if gap > 8.0 * 2.220446049250313e-16 * r else 0.0
    phi = math.atan2(y, x)
    singular_shoulder = ext < sing
    fail_w = 0
    fail_a = math.inf
    anyok = False
    for sh in range(2):
        lefty = sh == 1
        X = -hand * ext if lefty else hand * ext
        Xp = X - a1                # along x1 from the shoulder
        rho = math.hypot(Xp, s)
        w, am, D, S, E = reach_check(rho, a2, L, tol)
        if w != 0:
            codes[2 * sh] = 2
            codes[2 * sh + 1] = 2
            if am < fail_a:
                fail_a = am
                fail_w = w
            continue
        anyok = True
        if r <= heps and abs(delta) < sing:
            # wrist centre on z0 (Fig. 11.5): infinitely many theta1; hold it
            t1 = hold1 + (math.pi if lefty else 0.0)
        else:
            # the notes' theta1 = phi - alpha, alpha = Atan2(+-sqrt(r^2 - d^2), -d) in the
            # notes' argument order (x first): atan2(-delta, X) here
            t1 = phi - math.atan2(-delta, X)
        # ABOVE means the elbow is above the shoulder-wrist line; in frame 1 coordinates
        # (Xp along x1, Y = s_alpha1 s along y1) that is theta3' < 0 when Xp * s_alpha1 > 0
        fwd = 1.0 if Xp * sa >= 0.0 else -1.0
        Y = sa * s
        for el in range(2):
            b = 2 * sh + el
            up_sign = -1.0 if el == 0 else 1.0
            t2, t3p, s3 = two_link(Xp, Y, L, D, S, E, up_sign * fwd)
            if rho <= heps:  # folded onto the shoulder: theta2 is free; hold it
                t2 = hold2
            out[b, 0] = t1
            out[b, 1] = t2
            out[b, 2] = e2 * t3p - beta
            c = 0
            if singular_shoulder or abs(s3) < sing or rho < sing or r < sing:
                c = 1
            codes[b] = c
    if not anyok:
        return fail_w, fail_a
    return 0, 0.0


@njit
def elbow3(Tb, g, hold, tol, sing, cand, code, why, amount):  # type: ignore
    """Elbow arm without or with a shoulder offset: 4 branches (see elbow_position)."""
    out = np.empty((4, 3))
    codes = np.empty(4, dtype=np.int8)
    for k in range(Tb.shape[0]):
        w, am = elbow_position(Tb[k, 0, 3], Tb[k, 1, 3], Tb[k, 2, 3], g, hold[0], hold[1], tol,
                               sing, out, codes)
        why[k] = w
        amount[k] = am
        for b in range(4):
            code[k, b] = codes[b]
            for j in range(3):
                cand[k, b, j] = out[b, j]


@njit
def _adist(x, y):  # type: ignore
    """|x - y| as angles (modulo 2 pi)."""
    return abs(x - y - TWO_PI * round((x - y) / TWO_PI))


@njit
def free_wrist_angle(pref4, pref6, S, wl):  # type: ignore
    """theta4 for a wrist at theta5 = 0, where only theta4 + theta6 = S is fixed.

    ``pref4`` (q0's theta4) itself when theta4 = pref4 and theta6 = S - pref4 lie within
    the limits wl = (lo4, hi4, lo6, hi6) modulo 2 pi (DH values), or when no theta4 does;
    otherwise theta4 moved just enough to bring both within them, to whichever side puts
    (theta4, theta6) nearer (pref4, pref6)."""
    best = pref4
    bestc = math.inf
    k0 = math.floor((pref4 - wl[0]) / TWO_PI)
    m0 = math.floor((pref4 - (S - wl[3])) / TWO_PI)
    for k in range(k0 - 2, k0 + 3):
        lo4 = wl[0] + TWO_PI * k
        hi4 = wl[1] + TWO_PI * k
        for m in range(m0 - 2, m0 + 3):
            lo = max(lo4, S - wl[3] + TWO_PI * m)
            hi = min(hi4, S - wl[2] + TWO_PI * m)
            if lo <= hi:
                if lo <= pref4 <= hi:
                    return pref4
                x = min(max(pref4, lo), hi)
                cost = _adist(x, pref4) ** 2 + _adist(S - x, pref6) ** 2
                if cost < bestc:
                    bestc = cost
                    best = x
    return best


@njit
def spherical_wrist(M, sigma, hold4, hold6, sing, heps, flip, wl, out):  # type: ignore
    """Wrist angles for R_3^6 = M = Rz(t4) Ry(sigma t5) Rz(t6) (ZYZ, spherical wrist).

    t4 = atan2(M12, M02) (NOFLIP: the middle ZYZ angle >= 0) or that + pi (FLIP), as
    roboticstoolbox-python's ``eul()`` / ``eul(flip=True)``; then, with N = Rz(-t4) M,
    the middle angle atan2(N02, N22) and t6 = atan2(N10, N11). Taking t5 and t6 from t4
    this way makes Rz Ry Rz reproduce M to rounding even when sin t5 is tiny. At the
    singularity (sin t5 < sing) the result is marked singular; where sin t5 <= heps, t4 is
    free (only t4 + t6 is fixed) and is held at hold4 (+ pi for FLIP), moved just enough
    to keep t4 and t6 within their limits wl = (lo4, hi4, lo6, hi6) when the held value
    would put one outside (:func:`free_wrist_angle`; hold6 breaks the tie). Returns 1 when singular, else 0."""
    sb = math.hypot(M[0, 2], M[1, 2])
    c = 1 if sb < sing else 0
    if sb <= heps:
        S = math.atan2(M[1, 0] - M[0, 1], M[0, 0] + M[1, 1])   # t4 + t6
        f = math.pi if flip else 0.0
        a = free_wrist_angle(hold4 + f, hold6 + f, S, wl)
    else:
        a = math.atan2(M[1, 2], M[0, 2])
        if flip:
            a = a + math.pi
    ca, sa = math.cos(a), math.sin(a)
    b = math.atan2(ca * M[0, 2] + sa * M[1, 2], M[2, 2])
    cc = math.atan2(-sa * M[0, 0] + ca * M[1, 0], -sa * M[0, 1] + ca * M[1, 1])
    out[0] = a
    out[1] = sigma * b
    out[2] = cc
    return c


@njit
def _wrist_branches(Tb, k, q3, P3, sigma, hold4, hold6, sing, heps, wl, cand,  # type: ignore
                    code, b0, b1):
    """Fill branches b0 (NOFLIP) and b1 (FLIP) of target k from the arm's joint values q3:
    R_3^6 = R_0^3^T R with R_0^3 from armkit's fk chain (P3: the first three links packed)."""
    _, R = _chain(q3, 0, P3)
    M = np.empty((3, 3))
    for i in range(3):
        for j in range(3):
            M[i, j] = R[i] * Tb[k, 0, j] + R[4 + i] * Tb[k, 1, j] + R[8 + i] * Tb[k, 2, j]
    w = np.empty(3)
    for f in range(2):
        b = b0 if f == 0 else b1
        cs = spherical_wrist(M, sigma, hold4, hold6, sing, heps, f == 1, wl, w)
        cand[k, b, 3] = w[0]
        cand[k, b, 4] = w[1]
        cand[k, b, 5] = w[2]
        if cs:
            code[k, b] = 1


@njit
def puma(Tb, g, hold, tol, sing, cand, code, why, amount):  # type: ignore
    """PUMA 560 (and PUMA-like arms with shoulder offsets: KUKA KR, ABB IRB): 4 arm
    solutions x NOFLIP/FLIP = 8 branches, branch = 2 * arm + flip, arm as in
    elbow_position. g = (elbow g (8), d6, sigma, the wrist limits (lo4, hi4, lo6, hi6) as
    DH values, the DH constants of joints 1-3 (3), then the first three links packed for
    the fk chain)."""
    ge = g[0:8]
    d6, sigma = g[8], g[9]
    wl = g[10:14]
    c3 = g[14:17]
    P3 = g[17:]
    heps = hold_tol(tol, sing)
    out = np.empty((4, 3))
    codes = np.empty(4, dtype=np.int8)
    q3 = np.empty(3)
    for k in range(Tb.shape[0]):
        x, y, z = wrist_centre(Tb, k, d6)
        w, am = elbow_position(x, y, z, ge, hold[0], hold[1], tol, sing, out, codes)
        why[k] = w
        amount[k] = am
        for arm in range(4):
            for f in range(2):
                b = 2 * arm + f
                code[k, b] = codes[arm]
                for j in range(3):
                    cand[k, b, j] = out[arm, j]
            if codes[arm] == 2:
                continue
            for j in range(3):
                q3[j] = out[arm, j] - c3[j]   # joint values for the fk chain
            _wrist_branches(Tb, k, q3, P3, sigma, hold[3], hold[5], sing, heps, wl, cand,
                            code, 2 * arm, 2 * arm + 1)


@njit
def stanford(Tb, g, hold, tol, sing, cand, code, why, amount):  # type: ignore
    """Stanford arm: RIGHTY/LEFTY x NOFLIP/FLIP = 4 branches, branch = 2 * arm + flip.

    Wrist centre: x = c1 rho - s1 h, y = s1 rho + c1 h, z = d1 + d3 c2, rho = d3 s2, with
    the lateral offset h = d2 + a3 sin(theta3) (Corke's a3 = 0.0203 m on the prismatic
    joint, theta3 = -90 deg). g = (d1, h, d6, sigma, the wrist limits (lo4, hi4, lo6, hi6)
    as DH values, the DH constants of joints 1-3 (3), then the first three links packed
    for the fk chain)."""
    d1, h, d6, sigma = g[0], g[1], g[2], g[3]
    wl = g[4:8]
    c3 = g[8:11]
    P3 = g[11:]
    q3 = np.empty(3)
    for k in range(Tb.shape[0]):
        x, y, z = wrist_centre(Tb, k, d6)
        r = math.hypot(x, y)
        ext = offset_reach(r, h, tol, k, 4, code, why, amount)
        if ext < 0.0:
            continue
        s = z - d1
        heps = hold_tol(tol, sing)
        for arm in range(2):
            # RIGHTY: the offset h lies to the right of the reach, i.e. rho h < 0
            rho = -ext if (arm == 0) == (h >= 0.0) else ext
            c = 0
            if r <= heps and abs(h) < sing:
                t1 = hold[0] + (0.0 if arm == 0 else math.pi)
            else:
                t1 = math.atan2(y, x) - math.atan2(h, rho)
            if r < sing and abs(h) < sing:
                c = 1
            dd = math.hypot(rho, s)
            if dd <= heps:
                t2 = hold[1]
            else:
                t2 = math.atan2(rho, s)
            if dd < sing:
                c = 1
            if ext < sing:
                c = 1
            for f in range(2):
                b = 2 * arm + f
                cand[k, b, 0] = t1
                cand[k, b, 1] = t2
                cand[k, b, 2] = dd
                code[k, b] = c
            q3[0] = t1 - c3[0]
            q3[1] = t2 - c3[1]
            q3[2] = dd - c3[2]
            _wrist_branches(Tb, k, q3, P3, sigma, hold[3], hold[5], sing, heps, wl, cand,
                            code, 2 * arm, 2 * arm + 1)


@njit
def scara(Tb, g, hold, tol, sing, cand, code, why, amount):  # type: ignore
    """SCARA RRPR: branch 0 RIGHTY (theta2 > 0), 1 LEFTY (theta2 < 0).
    g = (a1, a2, z0) with z0 = d1 + d2 - d4 the tool height at d3 = 0."""
    a1, a2, z0 = g[0], g[1], g[2]
    heps = hold_tol(tol, sing)
    for k in range(Tb.shape[0]):
        x, y, z, rho, w, D, S, E = _planar_reach(Tb, k, a1, a2, tol, why, amount)
        tilt = math.acos(min(1.0, max(-1.0, -Tb[k, 2, 2])))  # tool z must point down
        if w == 0 and tilt > tol:
            why[k] = 4
            amount[k] = tilt
        psi = math.atan2(Tb[k, 1, 0], Tb[k, 0, 0])
        for b in range(2):
            if w != 0:
                code[k, b] = 2
                continue
            t1, t2, c = _planar_branch(x, y, rho, a2, D, S, E, 1.0 if b == 0 else -1.0,
                                       sing, heps, hold[0])
            cand[k, b, 0] = t1
            cand[k, b, 1] = t2
            cand[k, b, 2] = z0 - z
            cand[k, b, 3] = t1 + t2 - psi
            code[k, b] = c


@njit
def cylindrical3(Tb, g, hold, tol, sing, cand, code, why, amount):  # type: ignore
    """Table 11.4's cylindrical arm: x = s1 s_a2 d3, y = -c1 s_a2 d3, z = d1 + d2 (notes:
    x = -s1 d3, y = c1 d3 for alpha2 = -90 deg). One branch (d3 >= 0).
    g = (d1, s_alpha2, theta2_const)."""
    d1, sa2, th2 = g[0], g[1], g[2]
    for k in range(Tb.shape[0]):
        x, y, z = Tb[k, 0, 3], Tb[k, 1, 3], Tb[k, 2, 3]
        why[k] = 0
        amount[k] = 0.0
        r = math.hypot(x, y)
        c = 1 if r < sing else 0
        if r <= hold_tol(tol, sing):
            t = hold[0]
        else:
            t = math.atan2(sa2 * x, -sa2 * y) - th2
        cand[k, 0, 0] = t
        cand[k, 0, 1] = z - d1
        cand[k, 0, 2] = r
        code[k, 0] = c


@njit
def spherical3(Tb, g, hold, tol, sing, cand, code, why, amount):  # type: ignore
    """Spherical (polar) RRP arm: p = (0, 0, d1) + d3 (sg c1 s2, sg s1 s2, c2).
    Branch 0 RIGHTY (reaching forward, sg s2 > 0), 1 LEFTY (theta1 + pi, -theta2).
    g = (d1, sg)."""
    d1, sg = g[0], g[1]
    for k in range(Tb.shape[0]):
        x, y, z = Tb[k, 0, 3], Tb[k, 1, 3], Tb[k, 2, 3] - d1
        why[k] = 0
        amount[k] = 0.0
        r = math.hypot(x, y)
        dd = math.sqrt(r * r + z * z)
        c = 1 if r < sing or dd < sing else 0
        heps = hold_tol(tol, sing)
        if r <= heps:
            t1 = hold[0]
        else:
            t1 = math.atan2(y, x)
        if dd <= heps:
            t2 = hold[1]
        else:
            t2 = sg * math.atan2(r, z)
        for b in range(2):
            cand[k, b, 0] = t1 + (math.pi if b == 1 else 0.0)
            cand[k, b, 1] = t2 if b == 0 else -t2
            cand[k, b, 2] = dd
            code[k, b] = c


@njit
def linear3(Tb, g, hold, tol, sing, cand, code, why, amount):  # type: ignore
    """Cartesian (PPP) arm: p = p0 + M q, so q = M^-1 (p - p0); one branch.
    g = (p0 (3), Minv (9, row-major)); works on the full target (cand holds q itself)."""
    for k in range(Tb.shape[0]):
        why[k] = 0
        amount[k] = 0.0
        dx = Tb[k, 0, 3] - g[0]
        dy = Tb[k, 1, 3] - g[1]
        dz = Tb[k, 2, 3] - g[2]
        for i in range(3):
            cand[k, 0, i] = g[3 + 3 * i] * dx + g[4 + 3 * i] * dy + g[5 + 3 * i] * dz
        code[k, 0] = 0

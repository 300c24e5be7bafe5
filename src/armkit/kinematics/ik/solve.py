"""``ik`` and ``ik_all``: closed form where the robot has one, numeric otherwise.

>>> import numpy as np
>>> from armkit.models import get
>>> puma = get("puma560")
>>> T = puma.fk([0.3, 0.5, -2.0, 0.1, -0.4, 0.2])
>>> sols = ik_all(puma, T)
>>> len(sols), sum(s.ok for s in sols)        # 8 branches, 2 of them within the limits
(8, 2)
>>> r = ik(puma, T, config="RIGHTY ABOVE NOFLIP")
>>> r.status.name, r.q.round(6).tolist()
('SOLVED', [0.3, 0.5, -2.0, 0.1, -0.4, 0.2])
"""
from __future__ import annotations

import math
from typing import TYPE_CHECKING, Any

import numpy as np

from armkit import _accel
from armkit.errors import ParameterError, ShapeError
from armkit.kinematics.check import check_q
from armkit.kinematics.ik import _driver as D
from armkit.kinematics.ik import _verify as V
from armkit.kinematics.ik import numeric as NUM
from armkit.kinematics.ik.closed import ClosedForm, closed_form, closed_form_or_none
from armkit.kinematics.ik.labels import parse_config
from armkit.kinematics.ik.result import IKBatchResult, IKResult, IKStatus
from armkit.spatial import real_array

if TYPE_CHECKING:  # pragma: no cover
    from armkit.model.robot import Robot

_F64 = np.dtype(np.float64)
_STATUS = tuple(IKStatus)
_NUMERIC_KW = ("weights", "position_only", "max_iter", "restarts", "seed", "lam", "mu",
               "warm_start")

#: the default of every IK tolerance (``tol`` m, ``rot_tol`` rad, ``limit_tol``,
#: ``singular_tol``): the one value ``ik``, ``ik_all`` and :mod:`.branch` use
DEFAULT_TOL = 1e-9


# ----------------------------------------------------------------------------- inputs
def targets(T: object, check: bool = True) -> tuple[np.ndarray, bool]:
    """T as a C-contiguous float64 (N, 4, 4) and whether it was a single (4, 4) pose;
    raises ShapeError / NonFiniteError / ParameterError for anything else (with
    ``check=False`` only for a wrong shape: the caller checks the values, see
    :func:`bad_transform`)."""
    if (not check and type(T) is np.ndarray and T.shape == (4, 4) and T.dtype == _F64
            and T.flags.c_contiguous):
        return T.reshape(1, 4, 4), True     # the common case, as below
    if type(T) is not np.ndarray or T.dtype != _F64:
        try:
            T = real_array(T, "T")
        except ShapeError:
            raise ShapeError(f"T: expected a 4x4 pose or an (N, 4, 4) array, got {T!r}") \
                from None
    if T.shape == (4, 4):
        A, single = T.reshape(1, 4, 4), True
    elif T.ndim == 3 and T.shape[1:] == (4, 4):
        A, single = T, False
    else:
        raise ShapeError(f"T: expected a 4x4 pose or an (N, 4, 4) array, got shape {T.shape}")
    A = np.ascontiguousarray(A)
    if check:
        bad = V.first_bad_transform(A, 1e-6)
        if bad >= 0:
            bad_transform(A, bad, single)
    return A, single


def bad_transform(A: np.ndarray, bad: int, single: bool) -> None:
    """Raise the error for A[bad], which is not a finite rigid transform."""
    from armkit.spatial import check_transform

    check_transform(A[bad], "T" if single else f"T[{bad}]")
    raise ParameterError(f"T{'' if single else f'[{bad}]'}: expected a rigid transform "
                         f"(a rotation with determinant +1), got a reflection")


def _tols(tol: object, rot_tol: object, limit_tol: object,
          singular_tol: object) -> tuple[float, float, float, float]:
    """The four tolerances as floats >= 0 (fast path for plain floats)."""
    if (type(tol) is float and type(rot_tol) is float and type(limit_tol) is float
            and type(singular_tol) is float and 0.0 <= tol < math.inf
            and 0.0 <= rot_tol < math.inf and 0.0 <= limit_tol < math.inf
            and 0.0 <= singular_tol < math.inf):
        return tol, rot_tol, limit_tol, singular_tol
    return (_tol("tol", tol), _tol("rot_tol", rot_tol), _tol("limit_tol", limit_tol),
            _tol("singular_tol", singular_tol))


def _tol(name: str, v: object) -> float:
    if isinstance(v, bool) or not isinstance(v, (int, float, np.floating)) or \
            not math.isfinite(float(v)) or float(v) < 0:  # type: ignore[arg-type]
        raise ParameterError(f"{name}: expected a finite number >= 0, got {v!r}")
    return float(v)  # type: ignore[arg-type]


def _q0(robot: Robot, q0: object) -> np.ndarray:
    if q0 is None:
        return np.asarray(robot.poses["ready"], dtype=np.float64)
    a = check_q(robot, q0, "q0")
    if a.ndim != 1:
        raise ShapeError(f"q0: expected one start of shape ({robot.n},), got shape {a.shape}")
    return a


# ----------------------------------------------------------------------------- closed form
def _run_closed(robot: Robot, cf: ClosedForm, A: np.ndarray, qref: np.ndarray, tol: float,
                rot_tol: float, limit_tol: float, singular_tol: float,
                dup_tol: float = -1.0) -> tuple[Any, ...]:
    """(q, rp, rr, st, why, amount, bad, keep) for targets A (N, 4, 4): one compiled call."""
    ar = cf.arrays
    if cf.bare and (ar["use_base"] or ar["use_tool"]):
        Tb = V.bare(A, ar["binv"], ar["tinv"], ar["use_base"], ar["use_tool"])
    else:
        Tb = A
    args = (ar["fid"], cf.geom, qref, tol, singular_tol, len(cf.labels), ar["R4"],
            limit_tol, ar["PF"], cf.rotmode, rot_tol, dup_tol)
    N = A.shape[0]
    if _accel.threads_for(N, _IK_PARALLEL_MIN) == 1:
        out = D.solve(args[0], Tb, *args[1:9], A, *args[9:])
    else:
        out = _solve_threaded(Tb, A, args)
    if out[8] >= 0:
        bad_transform(A, out[8], A.shape[0] == 1)
    return out[:8]


#: below 2 x this many targets a batch ik_all runs on one thread; chunks of _IK_CHUNK
_IK_PARALLEL_MIN = 1024
_IK_CHUNK = 256


def _solve_threaded(Tb: np.ndarray, A: np.ndarray, args: tuple[Any, ...]) -> tuple[Any, ...]:
    """The compiled batch solve over chunks of targets shared among threads
    (:func:`armkit._accel.run_rows`); the same rows as one call, put back in order."""
    parts: dict[int, tuple[Any, ...]] = {}

    def chunk(k0: int, k1: int) -> None:
        parts[k0] = D.solve(args[0], Tb[k0:k1], *args[1:9], A[k0:k1], *args[9:])

    _accel.run_rows(chunk, A.shape[0], (), min_rows=_IK_PARALLEL_MIN, chunk=_IK_CHUNK)
    done = [parts[k] for k in sorted(parts)]
    starts = sorted(parts)
    for k0, p in zip(starts, done):
        if p[8] >= 0:    # the first chunk with a bad transform: report its first one
            return (*p[:8], k0 + int(p[8]))
    return (*(np.concatenate([p[i] for p in done]) for i in range(8)), -1)


def _fmt(x: float) -> str:
    return f"{x:.3f}" if abs(x) >= 1e-3 else f"{x:.3g}"


def _limits_text(robot: Robot, mask: int) -> str:
    """"joint 3 is outside its limits [lo, hi] rad; ..." for the joints in the bit mask
    (kept by mask in the robot's compiled record, slot ``ik_messages``)."""
    texts = robot.compiled.derived.ik_messages
    if texts is None:
        texts = robot.compiled.slot("ik_messages", dict)
    txt = texts.get(mask)
    if txt is None:
        parts = []
        for j, lk in enumerate(robot.links):
            if mask >> j & 1:
                lo, hi = robot.qlim[j]
                parts.append(f"joint {j + 1} is outside its limits [{lo:.4g}, {hi:.4g}] "
                             f"{'rad' if lk.revolute else 'm'}")
        txt = texts[mask] = "; ".join(parts) or "a joint is outside its limits"
    return txt


def _message(robot: Robot, status: int, why: int, amount: float, q: np.ndarray | None,
             rp: float, rr: float, tol: float, rot_tol: float, extra: str = "",
             bad: int = -1) -> str:
    name = robot.name or "the robot"
    if status == V.SOLVED:
        return ""
    if status == V.SINGULAR:
        return (f"solved at a singular configuration of {name}: a joint is held at its q0 "
                f"value or branches coincide{extra}")
    if status == V.OUT_OF_REACH:
        if why == 1:
            return f"target is {_fmt(amount)} m beyond the reach of {name}"
        if why == 2:
            return (f"target is {_fmt(amount)} m inside the inner boundary of {name}'s "
                    f"workspace (closer to the shoulder than the arm can fold, or to the waist "
                    f"axis than the shoulder offset)")
        if why == 3:
            return f"target is {_fmt(amount)} m off the plane of {name}"
        if why == 4:
            return (f"target orientation is {_fmt(amount)} rad from any {name} can take "
                    f"(its tool axis must stay vertical)")
        if why == 5:    # the numeric solver's bound (armkit.kinematics.ik.reach)
            return (f"target is at least {_fmt(amount)} m beyond the reach of {name} "
                    f"(farther from its shoulder than its links reach)")
        return f"target is out of reach of {name}"
    if status == V.JOINT_LIMITS and q is not None:
        if bad < 0:
            lo, hi = robot.qlim[:, 0], robot.qlim[:, 1]
            bad = int(sum(1 << j for j in np.flatnonzero((q < lo) | (q > hi))))
        return _limits_text(robot, bad) + extra
    far = "" if why != 1 else (f": the target is at least {_fmt(amount)} m beyond the reach "
                               f"of {name} (farther from its shoulder than its links reach)")
    return (f"no solution reproduced T within tolerance (best residual {rp:.3g} m, {rr:.3g} "
            f"rad; tol {tol:g} m, {rot_tol:g} rad){extra}{far}")


def _result(robot: Robot, cf: ClosedForm, b: int, qk: np.ndarray, rp: float, rr: float,
            st: int, why: int, amount: float, tol: float, rot_tol: float,
            bad: int) -> IKResult:
    qv = None if st == 2 and qk[0] != qk[0] else qk
    msg = "" if st == 0 else _message(robot, st, why, amount, qv, rp, rr, tol, rot_tol,
                                      bad=bad)
    return IKResult._make(st <= 1, qv, _STATUS[st], (rp, rr), cf.task, cf.labels[b], 0, msg,
                          cf.solver)


def ik_all(robot: Robot, T: object, *, q0: object = None, tol: float = DEFAULT_TOL,
           rot_tol: float = DEFAULT_TOL, limit_tol: float = DEFAULT_TOL,
           singular_tol: float = DEFAULT_TOL, unique: bool = True) -> Any:
    """Every closed-form branch for T, each verified by fk.

    Parameters
    ----------
    T : array_like, shape (4, 4) or (N, 4, 4)
    q0 : array_like, shape (n,), optional
        Reference for wrapping angles into the limits (the equivalent angle nearest q0) and
        the value held by a joint that is free at a singular target. Default: ``ready``.
    tol, rot_tol : float
        Position (m) and rotation (rad) tolerance for ``ok``.
    limit_tol : float
        A joint this close outside a limit is put on the limit.
    singular_tol : float
        Below this (sine of a joint angle, or distance in m) a configuration is singular.
    unique : bool
        For one pose, drop branches whose q equals an earlier one (a fully stretched
        planar arm has exactly one solution).

    Returns
    -------
    list of IKResult
        For one pose: one per branch, out-of-limit branches included with status
        JOINT_LIMITS; empty when T is out of reach. For (N, 4, 4): one IKBatchResult per
        branch (length N each).

    Raises
    ------
    NoClosedFormError
        When the robot has no closed form.
    """
    cf = closed_form(robot)
    if type(T) is np.ndarray and T.shape == (4, 4) and T.dtype == _F64 and \
            T.flags.c_contiguous:
        A, single = T, True                # one pose as it is (the common call)
    else:
        A, single = targets(T, check=False)    # values checked in the compiled solve
    tol, rot_tol, limit_tol, singular_tol = _tols(tol, rot_tol, limit_tol, singular_tol)
    qref = _one(robot, cf)[-1] if q0 is None else _q0(robot, q0)
    B = len(cf.labels)
    if single:
        return _all_one(robot, cf, A.reshape(4, 4) if A.ndim == 3 else A, qref, tol, rot_tol,
                        limit_tol, singular_tol, 1e-9 if unique else -1.0)
    q, rp, rr, st, why, amount, bad, _keep = _run_closed(robot, cf, A, qref, tol, rot_tol,
                                                        limit_tol, singular_tol)
    return [_batch(robot, cf.task, cf.solver, q[:, b], rp[:, b], rr[:, b],
                   st[:, b], why, amount, [cf.labels[b]] * A.shape[0],
                   np.zeros(A.shape[0], dtype=np.int64), tol, rot_tol, bad[:, b])
            for b in range(B)]


_NEW = object.__new__
#: status code as the float solve_one packs it -> IKStatus
_FSTATUS = {float(s): s for s in IKStatus}


def _one(robot: Robot, cf: ClosedForm) -> tuple[Any, ...]:
    """The per-robot constants of the single-pose ``ik_all`` path, made once and kept in
    the closed form's ``arrays`` (the robot's compiled record, slot ``closed_form``): the
    compiled solve's arguments, each branch's record (as the dict of a SOLVED branch),
    the joint-limit messages (slot ``ik_messages``) and the ``ready`` pose."""
    ar = cf.arrays
    one = ar.get("one")
    if one is None:
        texts = robot.compiled.derived.ik_messages
        if texts is None:
            texts = robot.compiled.slot("ik_messages", dict)
        need_bare = bool(cf.bare and (ar["use_base"] or ar["use_tool"]))
        # each branch's record as IKResult._make fills it, for a SOLVED branch (same order)
        records = tuple({"ok": True, "q": None, "status": IKStatus.SOLVED, "residual": None,
                         "task": cf.task, "config": lab, "iterations": 0, "message": "",
                         "solver": cf.solver} for lab in cf.labels)
        one = ar["one"] = (ar["fid"], cf.geom, len(cf.labels), ar["R4"], ar["PF"],
                           cf.rotmode, need_bare, ar["binv"], ar["tinv"], ar["use_base"],
                           ar["use_tool"], robot.n, records, texts,
                           np.asarray(robot.poses["ready"], dtype=np.float64))
    return one  # type: ignore[no-any-return]


def _all_one(robot: Robot, cf: ClosedForm, T: np.ndarray, qref: np.ndarray, tol: float,
             rot_tol: float, limit_tol: float, singular_tol: float,
             dup_tol: float) -> list[IKResult]:
    """ik_all for one pose T (4, 4), C-contiguous float64: the compiled solve, then one
    record per kept branch (built directly: the same records as ``IKResult(...)``, see
    :meth:`IKResult._make`)."""
    (fid, geom, B, R4, PF, rotmode, need_bare, binv, tinv, use_base, use_tool, n, labels,
     texts, _ready) = _one(robot, cf)
    Tb = V.bare(T.reshape(1, 4, 4), binv, tinv, use_base, use_tool)[0] if need_bare else T
    F, w0, a0, badT = D.solve_one(fid, Tb, geom, qref, tol, singular_tol, B, R4, limit_tol,
                                  PF, T, rotmode, rot_tol, dup_tol)
    if badT >= 0:
        bad_transform(T.reshape(1, 4, 4), badT, True)
    new, stat, cls = _NEW, _FSTATUS, IKResult
    out = []
    # F's columns after q: rp, rr, status, limit mask, keep
    for qb, (rp, rr, s, mask, keep), rec in zip(F[:, :n], F[:, n:].tolist(), labels):
        if not keep:
            continue
        o = new(cls)
        d = o.__dict__      # filled in place (frozen to users; same record as IKResult())
        d.update(rec)       # the branch's SOLVED record; q, residual (and the rest) set here
        d["q"] = qb
        d["residual"] = (rp, rr)
        if s != 0.0:
            if s == 3.0:    # JOINT_LIMITS: the message kept by joint bit mask
                msg = texts.get(mask)
                if msg is None:
                    msg = _limits_text(robot, int(mask))
            else:
                si = int(s)
                msg = _message(robot, si, w0, a0, qb, rp, rr, tol, rot_tol)
                if si == V.OUT_OF_REACH and qb[0] != qb[0]:
                    d["q"] = None
            d["ok"] = s <= 1.0
            d["status"] = stat[s]
            d["message"] = msg
        out.append(o)
    return out


def _batch(robot: Robot, task: tuple[str, ...], solver: str, q: np.ndarray, rp: np.ndarray,
           rr: np.ndarray, st: np.ndarray, why: np.ndarray, amount: np.ndarray,
           config: list[frozenset[str]], iters: np.ndarray, tol: float,
           rot_tol: float, bad: np.ndarray | None = None) -> IKBatchResult:
    st = np.asarray(st, dtype=np.int8)
    badl = [-1] * st.shape[0] if bad is None else bad.tolist()

    def explain() -> tuple[str, ...]:
        return tuple("" if s == 0 else _message(robot, s, w, a, qk, p, r, tol, rot_tol,
                                                bad=m)
                     for s, w, a, qk, p, r, m in zip(st.tolist(), why.tolist(),
                                                     amount.tolist(), q, rp.tolist(),
                                                     rr.tolist(), badl))

    return IKBatchResult(ok=st <= 1, q=q, status=st, residual=np.stack([rp, rr], axis=1),
                         task=task, config=tuple(config), iterations=iters, solver=solver,
                         explain=explain)


def _match(cf: ClosedForm, wanted: frozenset[str]) -> np.ndarray:
    """Which branches of cf carry every label in ``wanted`` (kept in ``cf.matches``)."""
    m = cf.matches.get(wanted)
    if m is None:
        m = np.array([wanted <= lab for lab in cf.labels])
        if not m.any():
            known = sorted(set().union(*cf.labels))
            raise ParameterError(f"config {' '.join(sorted(wanted))} names no configuration of "
                                 f"this arm ({cf.family}); its labels are: "
                                 f"{', '.join(known) if known else 'none'}")
        if len(cf.matches) > 4096:
            cf.matches.clear()
        cf.matches[wanted] = m
    return m


def ik(robot: Robot, T: object, *, q0: object = None, config: object = None,
       tol: float = DEFAULT_TOL, rot_tol: float = DEFAULT_TOL, limit_tol: float = DEFAULT_TOL,
       singular_tol: float = DEFAULT_TOL, method: str | None = None, weights: object = None,
       position_only: bool = False,
       max_iter: int = NUM.DEFAULTS["max_iter"],  # type: ignore[assignment]
       restarts: int = NUM.DEFAULTS["restarts"],  # type: ignore[assignment]
       seed: int = NUM.DEFAULTS["seed"],  # type: ignore[assignment]
       lam: float = NUM.DEFAULTS["lam"], mu: float = NUM.DEFAULTS["mu"],
       warm_start: bool = False, **unknown: Any) -> Any:
    """Inverse kinematics: the closed form where the robot has one, numeric otherwise.

    Parameters and returns as for :meth:`armkit.model.robot.Robot.ik`, with the robot first.

    >>> import math
    >>> from armkit.models import get
    >>> r = get("puma560")
    >>> stretched = r.fk([0, 0, -math.atan2(0.4318, 0.0203), 0, 0, 0])   # forearm in line
    >>> ik(r, stretched).status.name
    'SINGULAR'
    >>> far = stretched.copy(); far[0, 3] += 0.132
    >>> ik(r, far).message
    'target is 0.132 m beyond the reach of puma560'
    """
    if unknown:
        raise ParameterError(f"ik: unknown option(s) {sorted(unknown)}; known: tol, rot_tol, "
                             f"limit_tol, singular_tol, method, {', '.join(_NUMERIC_KW)}")
    if method not in (None, "closed", "numeric"):
        raise ParameterError(f"method must be None, 'closed' or 'numeric', got {method!r}")
    wanted = parse_config(config)
    A, single = targets(T, check=False)
    tol, rot_tol, limit_tol, singular_tol = _tols(tol, rot_tol, limit_tol, singular_tol)
    qs = _q0(robot, q0)
    cf: ClosedForm | None = None
    if method != "numeric" and weights is None and not position_only:
        cf = closed_form(robot) if method == "closed" else closed_form_or_none(robot)
    if cf is None:
        if wanted:
            raise ParameterError(f"config {' '.join(sorted(wanted))}: the numeric solver "
                                 f"does not choose configurations; give q0 instead")
        bad = V.first_bad_transform(A, 1e-6)
        if bad >= 0:
            bad_transform(A, bad, single)
        return _ik_numeric(robot, A, single, qs, tol, rot_tol, weights, position_only,
                           dict(max_iter=max_iter, restarts=restarts, seed=seed, lam=lam,
                                mu=mu), warm_start)
    q, rp, rr, st, why, amount, bad, _ = _run_closed(robot, cf, A, qs, tol, rot_tol, limit_tol,
                                                     singular_tol)
    pick = V.pick(q, st, qs, _match(cf, wanted))
    N = A.shape[0]
    if single:
        b = int(pick[0])
        return _result(robot, cf, b, q[0, b], float(rp[0, b]), float(rr[0, b]), int(st[0, b]),
                       int(why[0]), float(amount[0]), tol, rot_tol, int(bad[0, b]))
    idx = np.arange(N)
    qb, rpb, rrb, stb = q[idx, pick], rp[idx, pick], rr[idx, pick], st[idx, pick]
    return _batch(robot, cf.task, cf.solver, qb, rpb, rrb, stb, why, amount,
                  [cf.labels[b] for b in pick.tolist()], np.zeros(N, dtype=np.int64), tol,
                  rot_tol, bad[idx, pick])


def _ik_numeric(robot: Robot, A: np.ndarray, single: bool, q0: np.ndarray, tol: float,
                rot_tol: float, weights: object, position_only: object, opts: dict[str, Any],
                warm_start: object) -> Any:
    N = A.shape[0]
    w = NUM.weights_of(weights, bool(position_only))
    task = NUM.task_of(w)
    far_all, skip = NUM.refused(robot, A, w, tol)     # provably out of reach: not tried
    if single:
        if skip[0]:
            NUM.check_caps(*(opts[k] for k in ("max_iter", "restarts", "seed", "lam", "mu")))
            far = float(far_all[0])
            return IKResult(False, None, IKStatus.OUT_OF_REACH,
                            (math.inf, math.inf if w[3:].any() else 0.0), task, frozenset(),
                            0, _message(robot, V.OUT_OF_REACH, 5, far, None, math.inf, 0.0,
                                        tol, rot_tol), "numeric:lm")
        qk, okk, itk, attk, epk, erk = NUM.solve_one(robot, A[0], q0, w, tol, rot_tol, **opts)
        st1 = V.SOLVED if okk else V.NOT_CONVERGED
        far = 0.0 if okk else float(far_all[0])
        msg = "" if okk else _message(robot, V.NOT_CONVERGED, 1 if far > 0 else 0, far, qk, epk,
                                      erk, tol, rot_tol,
                                      f" after {attk} attempts and {itk} iterations"
                                      + ("" if far > 0 else " (the target may be out of reach)"))
        return IKResult(bool(okk), qk, _STATUS[st1], (epk, erk), task, frozenset(), itk, msg,
                        "numeric:lm")
    q, ok, it, _att, ep, er = NUM.solve_numeric(robot, A, np.ascontiguousarray(
        np.broadcast_to(q0, (N, robot.n))), weights=w, tol=tol, rot_tol=rot_tol,
        warm_start=warm_start, skip=skip, **opts)  # type: ignore[arg-type]
    st = np.where(ok, V.SOLVED, np.where(skip, V.OUT_OF_REACH, V.NOT_CONVERGED)).astype(np.int8)
    farb = np.where(ok, 0.0, far_all)
    why = np.where(skip, 5, farb > 0).astype(np.int8)
    if skip.any() and not w[3:].any():
        er = np.where(skip, 0.0, er)       # no rotation in the task: no rotation error
    return _batch(robot, task, "numeric:lm", q, ep, er, st, why, farb,
                  [frozenset()] * N, it, tol, rot_tol)


__all__ = ["DEFAULT_TOL", "ik", "ik_all", "targets"]

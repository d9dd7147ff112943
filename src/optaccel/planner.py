# planner.py - the minimum-acceleration T profile of Zhao, Zhong & Zheng, corrected
"""The paper's planner: the T profile of smallest constant acceleration.

Given a move from ``theta0`` (velocity ``v0``) to ``thetaf`` (velocity ``vf``)
that must take exactly ``tf`` seconds, :func:`plan` returns, among the
profiles made of a constant acceleration ``a`` on ``[0, t1]``, a cruise on
``[t1, t2]`` and a constant ``-a`` on ``[t2, tf]`` (Sec. 2 of the paper), the
one with the smallest ``|a|`` that keeps ``|velocity| <= vmax`` and
``|acceleration| <= amax``.  :func:`plan_batch` does the same for numpy
arrays; :func:`feasible_durations` and :func:`min_time` tell which ``tf``
admit a profile.

Symbols, as in the paper (SI units, or any consistent set): ``theta0,
thetaf`` start and end position; ``tf`` duration [s]; ``v0, vf`` start and
end velocity; ``vmax, amax`` velocity and acceleration limits; ``t1, t2``
end of the acceleration phase and start of the deceleration phase; ``a``
the signed acceleration of the first phase; ``vc`` the velocity on
``[t1, t2]``.

The closed form (derived in :mod:`optaccel.derivation`; ``w = D/tf - (v0 +
vf)/2`` with ``D = thetaf - theta0``, ``dv = vf - v0``):

* the sign of ``a`` is the sign of ``w`` (the sign of ``dv`` if ``w = 0``):
  only that family of profiles can satisfy the boundary conditions;
* with no cruise (``t1 = t2``, eqs. 9-13 of the paper)
  ``a*tf = s*(2|w| + hypot(2w, dv))`` -- the stable root of eq. 10;
* if the velocity at the switch ``vc = (v0 + vf)/2 + a*tf/2`` exceeds
  ``vmax`` in magnitude, the cruise is at ``s*vmax`` and (eq. 15)
  ``a = ((vc - v0)**2 + (vc - vf)**2) / (2*(vc*tf - D))``.

This module holds the scalar path (:func:`plan`, fast per call, pure
Python) and the vectorised path (:func:`plan_batch`, numpy, for volume).
They implement the same closed form twice on purpose -- per-call latency
and throughput need different code -- and the test suite checks that they
agree row by row.  It does not hold the comparators (see
:mod:`optaccel.comparators`) or the printed procedure (:mod:`optaccel.paper`).
"""

from __future__ import annotations

import math
import sys
from dataclasses import dataclass

import numpy as np

from optaccel.profiles import TProfile

__all__ = [
    "InfeasibleError",
    "BatchPlan",
    "plan",
    "plan_batch",
    "feasible_durations",
    "min_time",
]

#: Relative slack on the acceleration limit, for rounding only: a profile
#: whose ``|a|`` exceeds ``amax`` by less than this fraction is accepted, so
#: that ``plan(..., tf=min_time(...))`` succeeds.
LIMIT_RTOL = 1e-12

_CASE_NAMES = ("triangle", "trapezoid", "infeasible", "invalid")
_FLOAT_MIN = sys.float_info.min


class InfeasibleError(ValueError):
    """No T profile of the paper's shape meets the limits in time ``tf``.

    Attributes
    ----------
    limit : str
        ``"velocity"`` or ``"acceleration"``: the limit that cannot be met.
    min_time : float
        The shortest ``tf`` [s] for which the same move is feasible
        (closed form, see :func:`feasible_durations`).
    next_time : float
        The shortest feasible ``tf >= `` the requested one [s]; larger than
        ``min_time`` only when ``tf`` falls in a blocked interval.
    """

    def __init__(self, message, *, limit, min_time, next_time):
        super().__init__(message)
        self.limit = limit
        self.min_time = min_time
        self.next_time = next_time


def _check_move(theta0, thetaf, tf, vmax, amax, v0, vf, _inf=math.inf, _min=sys.float_info.min):
    """Validate a move; return it as floats or raise ValueError naming the argument."""
    try:
        move = (float(theta0), float(thetaf), float(tf), float(vmax), float(amax), float(v0), float(vf))
    except (TypeError, ValueError):
        move = None
    if move is not None:
        theta0, thetaf, tf, vmax, amax, v0, vf = move
        # NaN fails every comparison, so this one test admits only valid moves
        if (-_inf < theta0 < _inf and -_inf < thetaf < _inf and _min <= tf < _inf
                and _min <= vmax < _inf and _min <= amax < _inf and abs(v0) <= vmax and abs(vf) <= vmax
                and -_inf < thetaf - theta0 < _inf):
            return move
    _explain_invalid(dict(theta0=theta0, thetaf=thetaf, tf=tf, vmax=vmax, amax=amax, v0=v0, vf=vf))


def _explain_invalid(values):
    """Raise the ValueError that names the first invalid argument."""
    for name, value in values.items():
        try:
            number = float(value)
        except (TypeError, ValueError):
            raise ValueError(f"{name} must be a real number, got {value!r}") from None
        if not math.isfinite(number):
            raise ValueError(f"{name} must be finite, got {value!r}")
        values[name] = number
    for name in ("tf", "vmax", "amax"):
        if values[name] <= 0.0:
            raise ValueError(f"{name} must be > 0, got {values[name]!r}")
        if values[name] < sys.float_info.min:
            raise ValueError(f"{name} = {values[name]!r} is below the smallest normal double "
                             f"({sys.float_info.min:.3g}); express the move in other units")
    for name in ("v0", "vf"):
        if abs(values[name]) > values["vmax"]:
            raise ValueError(f"|{name}| = {abs(values[name])!r} exceeds vmax = {values['vmax']!r}")
    raise ValueError("thetaf - theta0 overflows double precision; express the move in other units")


def _solve(distance, tf, v0, vf, vmax):
    """Minimum-|a| profile for one move (floats, validated).

    Returns ``(a, t1, t2, vc)``, or ``None`` when the velocity limit makes
    the move impossible (mean velocity ``|D|/tf >= vmax``).
    """
    mean_velocity = distance / tf
    w = mean_velocity - 0.5 * (v0 + vf)
    dv = vf - v0
    # The family of profiles that can meet the boundary conditions has the
    # sign of w; work in mirrored coordinates where it is positive.
    sign = 1.0 if (w > 0.0 or (w == 0.0 and dv >= 0.0)) else -1.0
    w_m, dv_m = abs(w), sign * dv
    v0_m, vf_m, mean_m = sign * v0, sign * vf, sign * mean_velocity
    a_tf = 2.0 * w_m + math.hypot(2.0 * w_m, dv_m)  # a*tf of the triangle, eq. 10
    vc_m = 0.5 * (v0_m + vf_m) + 0.5 * a_tf
    if vc_m <= vmax:
        if a_tf == 0.0:  # constant velocity: v0 = vf = D/tf
            return 0.0, 0.5 * tf, 0.5 * tf, sign * vc_m
        t1 = min(tf, 0.5 * tf * (1.0 + dv_m / a_tf))  # eq. 13, stable form
        return sign * a_tf / tf, t1, t1, sign * vc_m
    if mean_m >= vmax:
        return None
    # Cruise at the velocity limit: eq. 15 with vc = vmax (mirrored), written
    # with ratios so that no square over- or underflows at extreme scales:
    # a = (rise^2 + fall^2) / (2 tf margin), t1 = rise / a, tf - t2 = fall / a.
    rise, fall, margin = vmax - v0_m, vmax - vf_m, vmax - mean_m
    scale = max(rise, fall)
    r, f = rise / scale, fall / scale
    ramp_time = 2.0 * tf * (margin / scale) / (r * r + f * f)
    t1 = ramp_time * r
    return sign * (scale / ramp_time), t1, max(t1, tf - ramp_time * f), sign * vmax


_RANGE_MESSAGE = ("the move's acceleration lies outside double precision (below {:.3g}); "
                  "express the move in other units")


def _classify(distance, tf, vmax, amax, v0, vf):
    """Solve one validated move: ``(code, solution)`` with the codes of :class:`BatchPlan`.

    Code 0 triangle, 1 trapezoid, 2 infeasible (``solution`` is what
    :func:`_solve` returned), 3 not representable: the acceleration
    underflows to a subnormal or to zero although the move is not at
    constant velocity (then position and time would lose their precision).
    """
    solution = _solve(distance, tf, v0, vf, vmax)
    if solution is None or abs(solution[0]) > amax * (1.0 + LIMIT_RTOL):
        return 2, solution
    a = abs(solution[0])
    if a < _FLOAT_MIN and (a > 0.0 or distance / tf != 0.5 * (v0 + vf) or v0 != vf):
        return 3, solution
    return (0 if solution[1] == solution[2] else 1), solution


def plan(theta0, thetaf, tf, *, vmax, amax, v0=0.0, vf=0.0):
    """Minimum-acceleration T profile of duration ``tf``.

    Parameters
    ----------
    theta0, thetaf : float
        Start and end position (joint units, e.g. rad or m).
    tf : float
        Duration of the move [s], > 0.
    vmax, amax : float
        Velocity and acceleration limits (> 0), units per s and per s**2.
    v0, vf : float, optional
        Start and end velocity, ``|v0|, |vf| <= vmax``.  Default 0.

    Returns
    -------
    TProfile
        ``case`` is ``"triangle"`` when ``t1 == t2`` (no cruise), else
        ``"trapezoid"`` (cruise at ``+vmax`` or ``-vmax``).

    Raises
    ------
    InfeasibleError
        No profile of this shape meets the limits in ``tf``; the message
        names the limit and the shortest feasible time.
    ValueError
        Invalid input (non-finite, ``tf, vmax, amax <= 0``,
        ``|v0|`` or ``|vf| > vmax``), naming the argument.
    """
    theta0, thetaf, tf, vmax, amax, v0, vf = _check_move(theta0, thetaf, tf, vmax, amax, v0, vf)
    code, solution = _classify(thetaf - theta0, tf, vmax, amax, v0, vf)
    if code == 2:
        raise _infeasible(theta0, thetaf, tf, vmax, amax, v0, vf, solution)
    if code == 3:
        raise ValueError(_RANGE_MESSAGE.format(_FLOAT_MIN))
    a, t1, t2, vc = solution
    return TProfile._trusted(theta0, thetaf, tf, v0, vf, t1, t2, a, vc, _CASE_NAMES[code])


def _infeasible(theta0, thetaf, tf, vmax, amax, v0, vf, solution):
    intervals = _feasible_intervals(thetaf - theta0, v0, vf, vmax, amax)
    if not intervals:
        return ValueError(_RANGE_MESSAGE.format(_FLOAT_MIN))
    shortest = intervals[0][0]
    following = next((lo if lo > tf else tf) for lo, hi in intervals if hi >= tf)
    if solution is None:
        limit = "velocity"
        why = (f"the mean velocity |thetaf - theta0|/tf = {abs(thetaf - theta0) / tf:.6g} "
               f"reaches vmax = {vmax:.6g} (velocity limit)")
    else:
        limit = "acceleration"
        why = (f"it needs |a| = {abs(solution[0]):.10g} > amax = {amax:.10g} (acceleration limit"
               + (", cruising at vmax)" if solution[1] != solution[2] else ")"))
    where = f"the shortest feasible tf is {shortest:.9g} s"
    if following > shortest:
        where += f"; tf = {tf:.10g} s lies in a blocked interval, feasible again from {following:.9g} s"
    return InfeasibleError(f"move infeasible in tf = {tf:.10g} s: {why}; {where}",
                           limit=limit, min_time=shortest, next_time=following)


def _is_feasible(distance, tf, v0, vf, vmax, amax):
    # within the limits; an acceleration that underflows (code 3) is well within them
    return _classify(distance, tf, vmax, amax, v0, vf)[0] != 2


def _feasible_intervals(distance, v0, vf, vmax, amax):
    """Closed intervals of feasible ``tf``; the last one is unbounded.

    Feasibility changes only where ``|a(tf)| = amax`` or where the mean
    velocity reaches ``vmax``; ``|a(tf)|`` is continuous, so the candidate
    points below, each from a closed form, bracket every change.  Where
    rounding makes a candidate itself fail by an ulp, the interval's end is
    moved by bisection to the nearest float that :func:`plan` accepts, so
    that planning at a reported end always succeeds.
    """
    # In units of vmax and of the time vmax/amax, so that no square over- or
    # underflows at extreme scales.
    time_unit = vmax / amax
    u0, uf, d = v0 / vmax, vf / vmax, (distance / vmax) / time_unit
    candidates = {abs(distance) / vmax}
    ubar = 0.5 * (u0 + uf)
    if ubar != 0.0:
        candidates.add(distance / (0.5 * (v0 + vf)))  # w = 0: the family switches sign
    for sign in (1.0, -1.0):
        # triangle with |a| = amax: amax*tf = -2*s*vbar +- sqrt(2(v0^2+vf^2) + 4*amax*s*D)
        radicand = 2.0 * (u0 * u0 + uf * uf) + 4.0 * sign * d
        if radicand >= 0.0:
            root = math.sqrt(radicand)
            candidates.add(time_unit * (-2.0 * sign * ubar + root))
            candidates.add(time_unit * (-2.0 * sign * ubar - root))
        # cruise at s*vmax with |a| = amax (eq. 15 solved for tf)
        rise, fall = 1.0 - sign * u0, 1.0 - sign * uf
        candidates.add(sign * distance / vmax + time_unit * 0.5 * (rise * rise + fall * fall))
    points = [0.0] + sorted(t for t in candidates if t > 0.0 and math.isfinite(t)) + [math.inf]

    def feasible(t):
        return _is_feasible(distance, t, v0, vf, vmax, amax)

    intervals = []

    def add(lo, hi):
        if intervals and intervals[-1][1] >= lo:
            intervals[-1] = (intervals[-1][0], max(hi, intervals[-1][1]))
        else:
            intervals.append((lo, hi))

    for lo, hi in zip(points[:-1], points[1:]):
        if lo > 0.0 and feasible(lo):
            add(lo, lo)
        middle = 0.5 * (lo + hi) if hi < math.inf else 2.0 * lo + 1.0
        if feasible(middle):
            # lo = 0 only for the null move (D = 0, v0 = vf = 0): every tf > 0 works
            left = lo if lo == 0.0 or feasible(lo) else _bisect(feasible, lo, middle)
            right = hi if hi == math.inf or feasible(hi) else _bisect(feasible, hi, middle)
            add(left, right)
    return intervals


def _bisect(feasible, outside, inside):
    """The feasible float nearest to ``outside``, between an infeasible and a feasible time."""
    for _ in range(200):
        middle = 0.5 * (outside + inside)
        if middle in (outside, inside):
            break
        if feasible(middle):
            inside = middle
        else:
            outside = middle
    return inside


def feasible_durations(theta0, thetaf, *, vmax, amax, v0=0.0, vf=0.0):
    """Durations ``tf`` for which :func:`plan` finds a profile.

    Returns
    -------
    list of (float, float)
        Disjoint closed intervals ``[lo, hi]`` in s, ascending; the last
        has ``hi = inf``.  With non-zero boundary velocities there can be
        more than one (a blocked interval between them).
    """
    theta0, thetaf, _, vmax, amax, v0, vf = _check_move(theta0, thetaf, 1.0, vmax, amax, v0, vf)
    intervals = _feasible_intervals(thetaf - theta0, v0, vf, vmax, amax)
    if not intervals:
        raise ValueError(_RANGE_MESSAGE.format(_FLOAT_MIN))
    return intervals


def min_time(theta0, thetaf, *, vmax, amax, v0=0.0, vf=0.0):
    """Shortest duration [s] for which the move is feasible.

    It equals the time-optimal duration of the double integrator under the
    same limits, whose optimal profile (bang, coast at the limit, bang)
    belongs to the paper's family.  It is 0 for the null move
    (``theta0 == thetaf``, ``v0 == vf == 0``), where every ``tf > 0`` works.
    """
    return feasible_durations(theta0, thetaf, vmax=vmax, amax=amax, v0=v0, vf=vf)[0][0]


@dataclass(frozen=True)
class BatchPlan:
    """Profiles planned by :func:`plan_batch`, one row per move.

    Arrays share the broadcast shape of the inputs.  Rows where
    ``feasible`` is False hold NaN in ``t1, t2, a, vc`` and ``case`` says
    ``"infeasible"`` (limits) or ``"invalid"`` (bad input).
    """

    t1: np.ndarray
    t2: np.ndarray
    a: np.ndarray
    vc: np.ndarray
    case: np.ndarray
    feasible: np.ndarray


_CHUNK = 1 << 13  # rows per numpy pass: keeps the temporaries in cache


def plan_batch(theta0, thetaf, tf, *, vmax, amax, v0=0.0, vf=0.0):
    """Vectorised :func:`plan` over numpy arrays, with broadcasting.

    Never raises for infeasible or invalid rows: they are flagged in
    ``feasible`` and ``case``.  Returns a :class:`BatchPlan` whose ``case``
    is an object array of the strings ``"triangle"``, ``"trapezoid"``,
    ``"infeasible"`` and ``"invalid"``.

    The rows are solved in cache-sized chunks with branch-free arithmetic;
    the few rows whose fast formulas overflow or divide zero by zero
    (extreme scales, a constant-velocity move) are solved again by the
    scalar path, so every row gets the answer :func:`plan` gives.
    """
    arrays = np.broadcast_arrays(*(np.asarray(x, dtype=float)
                                   for x in (theta0, thetaf, tf, vmax, amax, v0, vf)))
    shape = arrays[0].shape
    flat = [np.ascontiguousarray(x).reshape(-1) for x in arrays]
    n = flat[0].size
    t1, t2, a, vc = (np.empty(n) for _ in range(4))
    code = np.empty(n, dtype=np.int8)
    with np.errstate(all="ignore"):
        for start in range(0, n, _CHUNK):
            part = slice(start, min(n, start + _CHUNK))
            _solve_chunk(*(x[part] for x in flat), t1[part], t2[part], a[part], vc[part], code[part])
    for i in np.flatnonzero(code == _RETRY):
        theta0_i, thetaf_i, tf_i, vmax_i, amax_i, v0_i, vf_i = (float(x[i]) for x in flat)
        code[i], solution = _classify(thetaf_i - theta0_i, tf_i, vmax_i, amax_i, v0_i, vf_i)
        if code[i] <= 1:
            a[i], t1[i], t2[i], vc[i] = solution
        else:
            t1[i] = t2[i] = a[i] = vc[i] = np.nan
    case = _CASE_OBJECTS[code].reshape(shape)
    return BatchPlan(t1.reshape(shape), t2.reshape(shape), a.reshape(shape), vc.reshape(shape),
                     case, (code <= 1).reshape(shape))


_CASE_OBJECTS = np.array(_CASE_NAMES, dtype=object)
_RETRY = 4  # chunk code: solve this row with the scalar path
_TINY = float(np.finfo(float).smallest_subnormal)


def _solve_chunk(theta0, thetaf, tf, vmax, amax, v0, vf, t1, t2, a, vc, code):
    """:func:`_solve` plus the limit checks on 1-D arrays; fills the outputs in place."""
    valid = (np.isfinite(thetaf - theta0) & np.isfinite(tf) & (tf >= _FLOAT_MIN)
             & np.isfinite(vmax) & (vmax >= _FLOAT_MIN) & np.isfinite(amax) & (amax >= _FLOAT_MIN)
             & (np.abs(v0) <= vmax) & (np.abs(vf) <= vmax))
    mean_velocity = (thetaf - theta0) / tf
    w = mean_velocity - 0.5 * (v0 + vf)
    dv = vf - v0
    sign = np.copysign(1.0, w)
    zero = w == 0
    if zero.any():  # w = +-0: the sign of dv decides, as in _solve
        sign[zero] = np.where(dv[zero] >= 0, 1.0, -1.0)
    two_w = 2.0 * sign * w
    dv_m = sign * dv
    v0_m, vf_m, mean_m = sign * v0, sign * vf, sign * mean_velocity
    a_tf = two_w + np.sqrt(two_w * two_w + dv_m * dv_m)  # eq. 10, as in _solve
    vc_m = 0.5 * (v0_m + vf_m) + 0.5 * a_tf
    triangle = vc_m <= vmax
    on_tri = triangle.astype(float)
    on_trap = 1.0 - on_tri
    rise, fall = vmax - v0_m, vmax - vf_m
    scale = np.maximum(rise, fall)
    r, f = rise / scale, fall / scale
    ramp_time = (2.0 * tf) * ((vmax - mean_m) / scale) / (r * r + f * f)  # eq. 15, as in _solve
    t1_trap = ramp_time * r
    # branch-free selects: x*1 + y*0 is exactly x when y is finite
    # a_tf = 0 only for a move at constant velocity (then dv = 0): t1 = tf/2
    ratio = dv_m / np.maximum(a_tf, _TINY)
    np.add((0.5 * tf) * (1.0 + ratio) * on_tri, t1_trap * on_trap, out=t1)
    np.maximum(t1, (tf - ramp_time * f) * on_trap + t1 * on_tri, out=t2)
    a_m = (a_tf / tf) * on_tri + (scale / ramp_time) * on_trap
    np.multiply(sign, a_m, out=a)
    np.multiply(sign, np.minimum(vc_m, vmax), out=vc)
    feasible = valid & (triangle | (mean_m < vmax)) & (a_m <= amax * (1.0 + LIMIT_RTOL))
    # the squares above lose precision beyond these magnitudes: the scalar
    # path (math.hypot) takes those rows, any row that came out non-finite, and
    # any feasible row whose acceleration underflows (_classify marks it invalid)
    big = np.maximum(two_w, np.abs(dv_m))
    tiny = feasible & (a_m < _FLOAT_MIN) & ((a_m > 0) | (two_w != 0) | (dv_m != 0))
    retry = valid & (~np.isfinite(t1 + t2 + a_m) | (big > 1e150) | ((big < 1e-150) & (big > 0))
                     | tiny)
    nan_if_infeasible = 0.0 / feasible
    for x in (t1, t2, a, vc):
        x += nan_if_infeasible
    # 0 triangle, 1 trapezoid, 2 infeasible, 3 invalid, 4 retry; in int8 arithmetic
    f8, v8 = feasible.view(np.int8), valid.view(np.int8)
    np.copyto(code, 2 - f8 - (f8 & triangle.view(np.int8)) + (1 - v8))
    code[retry] = _RETRY

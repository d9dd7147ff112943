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
    "BATCH_CASES",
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
_FLOAT_MIN = sys.float_info.min  # 2**-1022, the smallest normal double
#: Upper end of the range of a time or a velocity (2**1000).  The formulas
#: add or double velocities (``v0 + vf``, ``vf - v0``, ``vmax - v0``,
#: ``2*w``), add times (the shortest time is at most ``|D|/vmax +
#: 4*vmax/amax``) and multiply ``amax`` by ``1 + LIMIT_RTOL``: below this
#: bound none of them can overflow.
_SCALE_MAX = 2.0 ** 1000
_INVERSE_MIN = 2.0 ** 1022  # 1/_FLOAT_MIN, exactly
_INF = math.inf
_UNITS = "express the move in other units"
_NAMES = ("theta0", "thetaf", "tf", "vmax", "amax", "v0", "vf")


class InfeasibleError(ValueError):
    """No T profile of the paper's shape meets the limits in time ``tf``.

    Parameters
    ----------
    message : str
        The one-line explanation (``str(error)``).
    limit, min_time, next_time
        Stored as the attributes below (keyword only).

    Attributes
    ----------
    limit : str
        The limit that cannot be met: ``"velocity"`` (the mean velocity
        ``|thetaf - theta0|/tf`` reaches ``vmax``) or ``"acceleration"``
        (the smallest ``|a|`` exceeds ``amax``), from :func:`plan`; or
        ``"jerk"``, from the S curve of :mod:`optaccel.comparators`, where
        the jerk limit together with the other two makes ``tf`` too short.
    min_time : float
        The shortest ``tf`` [s] for which the same move is feasible
        (closed form, see :func:`feasible_durations`).
    next_time : float
        The shortest feasible ``tf`` [s] that is at least the requested
        one; larger than ``min_time`` only when ``tf`` falls in a blocked
        interval.
    """

    def __init__(self, message, *, limit, min_time, next_time):
        super().__init__(message)
        self.limit = limit
        self.min_time = min_time
        self.next_time = next_time


def _valid_moves(theta0, thetaf, tf, vmax, amax, v0, vf):
    """The rule of a valid move, for floats (-> bool) or arrays (-> bool array).

    Written with operators only, so that the scalar and the vectorised
    callers share it.  NaN fails every comparison, so NaN anywhere makes
    the move invalid.  Beyond finiteness and the signs, it keeps every
    time scale of the move -- ``tf``, the ramp time ``vmax/amax`` and the
    cruise time ``|thetaf - theta0|/vmax`` (this one may be as small as
    it likes) -- and every velocity between the smallest normal double and
    :data:`_SCALE_MAX`: there no intermediate of :func:`_solve` or
    :func:`_feasible_intervals` overflows, the shortest time (at most
    ``|D|/vmax + 4*vmax/amax``) is finite, and the quotient that they
    divide by (``vmax/amax``) does not underflow to zero.
    """
    distance = abs(thetaf - theta0)  # finite only if theta0 and thetaf are
    # the time scales as products, which cannot divide by zero (for floats
    # or arrays) and, the limits being >= 2**-1022, are never subnormal
    # (slow): vmax/amax in [2**-1022, 2**1000], |D|/vmax <= 2**1000; a
    # product that overflows to inf means the bound holds
    return ((distance < _INF) & (tf >= _FLOAT_MIN) & (tf <= _SCALE_MAX)
            & (vmax >= _FLOAT_MIN) & (vmax <= _SCALE_MAX)
            & (amax >= _FLOAT_MIN) & (amax <= _SCALE_MAX)
            & (abs(v0) <= vmax) & (abs(vf) <= vmax)
            & (amax <= _INVERSE_MIN * vmax) & (vmax <= _SCALE_MAX * amax)
            & (distance <= _SCALE_MAX * vmax))


def _explain_invalid(values):
    """Raise the ValueError naming the first reason why :func:`_valid_moves` fails.

    ``values`` maps each argument name to its float value; the checks run in
    the order of the rule, so the message names the first bad argument.
    """
    for name, value in values.items():
        if not math.isfinite(value):
            raise ValueError(f"{name} must be finite, got {value!r}")
    for name in ("tf", "vmax", "amax"):
        value = values[name]
        if value <= 0.0:
            raise ValueError(f"{name} must be > 0, got {value!r}")
        if value < _FLOAT_MIN:
            raise ValueError(f"{name} = {value!r} is below the smallest normal double "
                             f"({_FLOAT_MIN:.3g}); {_UNITS}")
        if value > _SCALE_MAX:
            raise ValueError(f"{name} = {value!r} exceeds {_SCALE_MAX:.3g}: a sum of such "
                             f"numbers overflows double precision; {_UNITS}")
    for name in ("v0", "vf"):
        if abs(values[name]) > values["vmax"]:
            raise ValueError(f"|{name}| = {abs(values[name])!r} exceeds vmax = {values['vmax']!r}")
    distance = values["thetaf"] - values["theta0"]
    if not math.isfinite(distance):
        raise ValueError(f"thetaf - theta0 overflows double precision; {_UNITS}")
    vmax, amax = values["vmax"], values["amax"]
    if not (amax <= _INVERSE_MIN * vmax and vmax <= _SCALE_MAX * amax):
        raise ValueError(f"the ramp time vmax/amax = {vmax / amax!r} s lies outside "
                         f"[{_FLOAT_MIN:.3g}, {_SCALE_MAX:.3g}] s; {_UNITS}")
    if not abs(distance) <= _SCALE_MAX * vmax:
        raise ValueError(f"the cruise time |thetaf - theta0|/vmax = {abs(distance) / vmax!r} s "
                         f"exceeds {_SCALE_MAX:.3g} s; {_UNITS}")
    raise AssertionError(f"_explain_invalid found no fault in {values}")  # pragma: no cover


_NOT_REAL = (str, bytes, bytearray, bool, np.bool_, complex, np.complexfloating, np.ndarray)


def _describe(value):
    """A one-line, short account of a value for an error message."""
    if isinstance(value, np.ndarray):
        return f"{type(value).__name__} of shape {value.shape} and dtype {value.dtype}"
    text = " ".join(repr(value).split())
    return text if len(text) <= 60 else f"{text[:57]}..."


def _real(name, value):
    """``value`` as a float, or a ValueError naming ``name``.

    Accepts int, float, numpy real scalars and 0-d real arrays, and objects
    with ``__float__``; refuses str, bytes, bool, complex, masked and
    non-scalar arrays (``float()`` would accept some of them silently).
    """
    if isinstance(value, _NOT_REAL):
        if not (isinstance(value, np.ndarray) and value.ndim == 0 and value.dtype.kind in "fiu"
                and not isinstance(value, np.ma.MaskedArray)):
            raise ValueError(f"{name} must be a real number, got {_describe(value)}")
    try:
        return float(value)
    except OverflowError:
        raise ValueError(f"{name} = {_describe(value)} is beyond double precision; {_UNITS}") from None
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a real number, got {_describe(value)}") from None


def _check_move(theta0, thetaf, tf, vmax, amax, v0, vf):
    """Validate a move; return it as floats or raise ValueError naming the argument."""
    if (type(theta0) is float and type(thetaf) is float and type(tf) is float
            and type(vmax) is float and type(amax) is float and type(v0) is float
            and type(vf) is float):  # the fast path: float() would change nothing
        move = (theta0, thetaf, tf, vmax, amax, v0, vf)
    else:
        move = tuple(_real(name, value) for name, value in
                     zip(_NAMES, (theta0, thetaf, tf, vmax, amax, v0, vf), strict=True))
    if _valid_moves(*move):
        return move
    _explain_invalid(dict(zip(_NAMES, move, strict=True)))


def _real_array(name, value):
    """``value`` as a numpy array of a real dtype (not yet float), or a ValueError."""
    if isinstance(value, np.ma.MaskedArray):
        raise ValueError(f"{name} must not be a masked array: plan_batch would plan its masked rows")
    if isinstance(value, (str, bytes, bytearray, bool, np.bool_, complex, np.complexfloating)):
        raise ValueError(f"{name} must be real numbers, got {_describe(value)}")
    array = np.asarray(value)
    kind = array.dtype.kind
    if kind in "fiu":
        return array
    if kind == "O":  # e.g. Fraction, Decimal or very large ints: one at a time
        flat = [_real_or_inf(name, x) for x in array.reshape(-1)]
        return np.array(flat, dtype=float).reshape(array.shape)
    raise ValueError(f"{name} must be real numbers, got an array of dtype {array.dtype}")


def _real_or_inf(name, value):
    try:
        return _real(name, value)
    except ValueError:
        if isinstance(value, int) and not isinstance(value, bool):
            return _INF if value > 0 else -_INF  # beyond double precision: an invalid row
        raise


def _broadcast_moves(theta0, thetaf, tf, vmax, amax, v0, vf):
    """The batch preamble: the seven inputs checked, and their broadcast shape.

    Returns ``(arrays, shape)``: each input as a numpy array of a real dtype,
    not broadcast and not copied (a scalar stays a 0-d array), so that a
    caller can broadcast chunk by chunk with :func:`_chunk_of`.
    """
    arrays = tuple(_real_array(name, value) for name, value in
                   zip(_NAMES, (theta0, thetaf, tf, vmax, amax, v0, vf), strict=True))
    return arrays, np.broadcast_shapes(*(x.shape for x in arrays))


def _chunk_of(array, shape, part):
    """Rows ``part`` (a slice of the flattened broadcast shape) of ``array``, as floats.

    A scalar is broadcast to the chunk only, a full-size contiguous array is
    sliced without a copy, and any other array copies only the chunk.
    """
    count = part.stop - part.start
    if array.size == 1:
        return np.full(count, float(array.reshape(-1)[0]))
    if array.shape == shape and array.flags.c_contiguous:
        return np.asarray(array.reshape(-1)[part], dtype=float)
    return np.asarray(np.broadcast_to(array, shape).flat[part], dtype=float)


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
    # ramp_time >= tf * 2**-55 underflows to 0 only for tf near 2**-1022,
    # where |a| >= vmax * 2**1022 >= amax: an infinite a reports that
    a = scale / ramp_time if ramp_time > 0.0 else _INF
    return sign * a, t1, max(t1, tf - ramp_time * f), sign * vmax


_RANGE_MESSAGE = ("the move's acceleration lies outside double precision (below {:.3g}); "
                  "express the move in other units")
_NOT_FINITE_MESSAGE = "the profile is not finite in double precision; express the move in other units"


def _classify(distance, tf, vmax, amax, v0, vf):
    """Solve one validated move: ``(code, solution)`` with the codes of :class:`BatchPlan`.

    Code 0 triangle, 1 trapezoid, 2 infeasible (``solution`` is what
    :func:`_solve` returned), 3 not representable: the acceleration
    underflows to a subnormal or to zero although the move is not at
    constant velocity (then position and time would lose their precision),
    or a field of the profile is not finite (the final check: no profile
    with a NaN or an infinity leaves the planner).
    """
    solution = _solve(distance, tf, v0, vf, vmax)
    if solution is None or abs(solution[0]) > amax * (1.0 + LIMIT_RTOL):
        return 2, solution
    a, t1, t2, vc = solution
    if not math.isfinite(a + t1 + t2 + vc):  # each is below 2**1000: the sum cannot overflow
        return 3, solution
    a = abs(a)
    if a < _FLOAT_MIN and (a > 0.0 or distance / tf != 0.5 * (v0 + vf) or v0 != vf):
        return 3, solution
    return (0 if t1 == t2 else 1), solution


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
        Invalid input, naming the argument: not a real number (str, bytes,
        bool, complex and arrays are refused), not finite, ``tf, vmax,
        amax <= 0``, ``|v0|`` or ``|vf| > vmax``; or a move beyond double
        precision ("express the move in other units"): a time scale
        (``tf``, ``vmax/amax``, ``|thetaf - theta0|/vmax``) or a velocity
        outside ``[2**-1022, 2**1000]``, or an acceleration that underflows.
    """
    theta0, thetaf, tf, vmax, amax, v0, vf = _check_move(theta0, thetaf, tf, vmax, amax, v0, vf)
    code, solution = _classify(thetaf - theta0, tf, vmax, amax, v0, vf)
    if code == 2:
        raise _infeasible(theta0, thetaf, tf, vmax, amax, v0, vf, solution)
    if code == 3:
        raise ValueError(_range_message(solution))
    a, t1, t2, vc = solution
    return TProfile._trusted(theta0, thetaf, tf, v0, vf, t1, t2, a, vc, _CASE_NAMES[code])


def _range_message(solution):
    a, t1, t2, vc = solution
    finite = math.isfinite(a + t1 + t2 + vc)
    return _RANGE_MESSAGE.format(_FLOAT_MIN) if finite else _NOT_FINITE_MESSAGE


def _distinct(x, y, digits, y_digits=None):
    """``x`` and ``y`` with ``digits`` (``y_digits``) significant digits, in full if that misleads.

    The short forms are kept when they compare as ``x`` and ``y`` do;
    otherwise (``2 > 2``) both are printed with every digit (``repr``).
    """
    left, right = f"{x:.{digits}g}", f"{y:.{y_digits or digits}g}"
    shown = (float(left) > float(right)) - (float(left) < float(right))
    return (left, right) if shown == (x > y) - (x < y) else (repr(x), repr(y))


def _infeasible(theta0, thetaf, tf, vmax, amax, v0, vf, solution):
    intervals = _feasible_intervals(thetaf - theta0, v0, vf, vmax, amax)
    if not intervals:  # pragma: no cover - _valid_moves keeps every interval representable
        return ValueError(_RANGE_MESSAGE.format(_FLOAT_MIN))
    shortest = intervals[0][0]
    following = next((lo if lo > tf else tf) for lo, hi in intervals if hi >= tf)
    if solution is None:
        limit = "velocity"
        mean, limit_text = _distinct(abs(thetaf - theta0) / tf, vmax, 6)
        why = (f"the mean velocity |thetaf - theta0|/tf = {mean} "
               f"reaches vmax = {limit_text} (velocity limit)")
    else:
        limit = "acceleration"
        needed, limit_text = _distinct(abs(solution[0]), amax, 10)
        why = (f"it needs |a| = {needed} > amax = {limit_text} (acceleration limit"
               + (", cruising at vmax)" if solution[1] != solution[2] else ")"))
    asked, first = _distinct(tf, shortest, 10, 9)
    where = f"the shortest feasible tf is {first} s"
    if following > shortest:
        asked_again, again = _distinct(tf, following, 10, 9)
        asked = max(asked, asked_again, key=len)  # the form that misleads about neither
        where += f"; tf = {asked} s lies in a blocked interval, feasible again from {again} s"
    return InfeasibleError(f"move infeasible in tf = {asked} s: {why}; {where}",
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
    mean_boundary = 0.5 * (v0 + vf)  # may underflow to 0 where ubar does not
    if ubar != 0.0 and mean_boundary != 0.0:
        candidates.add(distance / mean_boundary)  # w = 0: the family switches sign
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
    # a candidate that overflows (a huge d) or is NaN marks no change that
    # matters: the triangle it stands for would pass vmax far
    points = [0.0] + sorted(t for t in candidates if t > 0.0 and math.isfinite(t)) + [math.inf]

    def feasible(t):
        # a subnormal tf is invalid: every reported end is a tf that plan accepts
        return t >= _FLOAT_MIN and _is_feasible(distance, t, v0, vf, vmax, amax)

    intervals = []

    def add(lo, hi):
        if intervals and intervals[-1][1] >= lo:
            intervals[-1] = (intervals[-1][0], max(hi, intervals[-1][1]))
        else:
            intervals.append((lo, hi))

    for lo, hi in zip(points[:-1], points[1:], strict=True):
        if lo > 0.0 and feasible(lo):
            add(lo, lo)
        middle = 0.5 * (lo + hi) if hi < math.inf else 2.0 * lo + 1.0
        if middle < _FLOAT_MIN < hi:  # probe a valid tf
            middle = _FLOAT_MIN
        if feasible(middle):
            # lo = 0 only for the null move (D = 0, v0 = vf = 0): every tf > 0 works
            left = lo if lo == 0.0 or feasible(lo) else _bisect(feasible, lo, middle)
            right = hi if hi == math.inf or feasible(hi) else _bisect(feasible, hi, middle)
            add(left, right)
    return intervals


def _bisect(feasible, outside, inside):
    """The feasible float nearest to ``outside``, between an infeasible and a feasible time.

    Halving converges to adjacent floats within about 2150 steps from any
    two doubles (2098 binades and 52 bits); the bracket can span hundreds
    of binades when a boundary velocity is tiny, so 200 steps were not enough.
    """
    for _ in range(2200):
        middle = 0.5 * outside + 0.5 * inside  # = 0.5*(outside + inside), which could overflow
        if middle in (outside, inside):
            break
        if feasible(middle):
            inside = middle
        else:
            outside = middle
    return inside


def feasible_durations(theta0, thetaf, *, vmax, amax, v0=0.0, vf=0.0):
    """Durations ``tf`` for which :func:`plan` finds a profile.

    Parameters
    ----------
    theta0, thetaf : float
        Start and end position (joint units, e.g. rad or m).
    vmax, amax : float
        Velocity and acceleration limits (> 0), units per s and per s**2.
    v0, vf : float, optional
        Start and end velocity, ``|v0|, |vf| <= vmax``.  Default 0.

    Returns
    -------
    list of (float, float)
        Disjoint closed intervals ``[lo, hi]`` in s, ascending; the last
        has ``hi = inf``.  With non-zero boundary velocities there can be
        more than one (a blocked interval between them).

    Raises
    ------
    ValueError
        Invalid input, as for :func:`plan` (``tf`` aside).
    """
    theta0, thetaf, _, vmax, amax, v0, vf = _check_move(theta0, thetaf, 1.0, vmax, amax, v0, vf)
    intervals = _feasible_intervals(thetaf - theta0, v0, vf, vmax, amax)
    if not intervals:  # pragma: no cover - _valid_moves keeps every interval representable
        raise ValueError(_RANGE_MESSAGE.format(_FLOAT_MIN))
    return intervals


def min_time(theta0, thetaf, *, vmax, amax, v0=0.0, vf=0.0):
    """Shortest duration [s] for which the move is feasible.

    It equals the time-optimal duration of the double integrator under the
    same limits, whose optimal profile (bang, coast at the limit, bang)
    belongs to the paper's family.  It is 0 for the null move
    (``theta0 == thetaf``, ``v0 == vf == 0``), where every ``tf > 0`` works.

    Parameters
    ----------
    theta0, thetaf : float
        Start and end position (joint units, e.g. rad or m).
    vmax, amax : float
        Velocity and acceleration limits (> 0), units per s and per s**2.
    v0, vf : float, optional
        Start and end velocity, ``|v0|, |vf| <= vmax``.  Default 0.

    Returns
    -------
    float
        The first interval's start of :func:`feasible_durations`.
    """
    return feasible_durations(theta0, thetaf, vmax=vmax, amax=amax, v0=v0, vf=vf)[0][0]


@dataclass(frozen=True)
class BatchPlan:
    """Profiles planned by :func:`plan_batch`, one row per move.

    Arrays share the broadcast shape of the inputs.  Rows where
    ``feasible`` is False hold NaN in ``t1, t2, a, vc``.

    Attributes
    ----------
    t1, t2, a, vc : ndarray of float
        As for :class:`optaccel.profiles.TProfile`; finite on every
        feasible row.
    case : ndarray of str (object)
        The status of each row, one of the strings of :data:`BATCH_CASES`:
        ``"triangle"`` or ``"trapezoid"`` (as ``TProfile.case``),
        ``"infeasible"`` (:func:`plan` raises :class:`InfeasibleError`) or
        ``"invalid"`` (:func:`plan` raises another ``ValueError``).  Every
        batch result of optaccel reports its rows this way: one status
        string per row from a documented tuple.
    feasible : ndarray of bool
        True where there is a profile (``case`` is a triangle or trapezoid).
    """

    t1: np.ndarray
    t2: np.ndarray
    a: np.ndarray
    vc: np.ndarray
    case: np.ndarray
    feasible: np.ndarray


#: The values of :attr:`BatchPlan.case`.
BATCH_CASES = _CASE_NAMES

_CHUNK = 1 << 13  # rows per numpy pass: keeps the temporaries in cache


def plan_batch(theta0, thetaf, tf, *, vmax, amax, v0=0.0, vf=0.0):
    """Vectorised :func:`plan` over numpy arrays, with broadcasting.

    Never raises for infeasible or invalid rows: they are flagged in
    ``feasible`` and ``case`` (see :class:`BatchPlan`), each row with the
    verdict :func:`plan` gives it.

    Parameters
    ----------
    theta0, thetaf : array_like of float
        Start and end positions (joint units, e.g. rad or m).
    tf : array_like of float
        Durations of the moves [s].
    vmax, amax : array_like of float
        Velocity and acceleration limits, units per s and per s**2.
    v0, vf : array_like of float, optional
        Start and end velocities.  Default 0.

    Returns
    -------
    BatchPlan
        Arrays of the broadcast shape of the inputs.

    Raises
    ------
    ValueError
        An input that is not real numbers (str, bytes, bool or complex
        values, a masked array), naming it; or shapes that do not broadcast.

    Notes
    -----
    The rows are solved in cache-sized chunks with branch-free arithmetic;
    the few rows whose fast formulas overflow or divide zero by zero
    (extreme scales, a constant-velocity move) are solved again by the
    scalar path, so every row gets the answer :func:`plan` gives.

    Memory: the inputs are broadcast one chunk at a time, so a scalar or a
    partly broadcast input costs nothing per row.  The result takes 41
    bytes per row (four float arrays, the ``case`` pointers, ``feasible``);
    the peak beyond the inputs, measured with ``tracemalloc`` over 10**6
    rows, is 42 to 43 bytes per row (the result and a status byte), where
    it was 82 to 98 when the inputs were broadcast and copied in full.
    """
    arrays, shape = _broadcast_moves(theta0, thetaf, tf, vmax, amax, v0, vf)
    n = math.prod(shape)
    t1, t2, a, vc = (np.empty(n) for _ in range(4))
    code = np.empty(n, dtype=np.int8)
    with np.errstate(all="ignore"):
        for start in range(0, n, _CHUNK):
            part = slice(start, min(n, start + _CHUNK))
            _solve_chunk(*(_chunk_of(x, shape, part) for x in arrays),
                         t1[part], t2[part], a[part], vc[part], code[part])
    for i in np.flatnonzero(code == _RETRY):
        row = slice(int(i), int(i) + 1)
        theta0_i, thetaf_i, tf_i, vmax_i, amax_i, v0_i, vf_i = (
            float(_chunk_of(x, shape, row)[0]) for x in arrays)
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
    valid = _valid_moves(theta0, thetaf, tf, vmax, amax, v0, vf)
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
    # path (math.hypot) takes those rows, any row that came out non-finite
    # (the scalar path's final check refuses it), and any feasible row whose
    # acceleration underflows (_classify marks it invalid)
    big = np.maximum(two_w, np.abs(dv_m))
    tiny = feasible & (a_m < _FLOAT_MIN) & ((a_m > 0) | (two_w != 0) | (dv_m != 0))
    retry = valid & (~np.isfinite(t1 + t2 + a + vc) | (big > 1e150) | ((big < 1e-150) & (big > 0))
                     | tiny)
    nan_if_infeasible = 0.0 / feasible
    for x in (t1, t2, a, vc):
        x += nan_if_infeasible
    # 0 triangle, 1 trapezoid, 2 infeasible, 3 invalid, 4 retry; in int8 arithmetic
    f8, v8 = feasible.view(np.int8), valid.view(np.int8)
    np.copyto(code, 2 - f8 - (f8 & triangle.view(np.int8)) + (1 - v8))
    code[retry] = _RETRY

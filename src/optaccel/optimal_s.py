# optimal_s.py - the fixed-time jerk-limited S curve of smallest peak acceleration
"""The jerk-limited counterpart of the paper's idea, and its LP check.

:func:`plan_s` returns, among the profiles with ``|jerk| <= jmax``,
``|acceleration| <= amax`` and ``|velocity| <= vmax``, zero acceleration at
both ends, that reach ``thetaf`` with velocity ``vf`` at exactly ``tf``,
the one with the smallest peak ``|acceleration|``.  Ruckig's
``minimum_duration`` (:func:`optaccel.comparators.s_curve`) solves a
different problem: it keeps ``amax`` and lowers the velocity.

**Rest to rest** (``v0 = vf = 0``), closed form.  A profile whose peak is
``a`` is feasible in ``tf`` exactly when the time-optimal profile under the
limits ``(vmax, a, jmax)`` takes at most ``tf`` (a rest-to-rest profile can
always be slowed down), so the optimum is the time-optimal double S of the
limit ``a`` whose duration is ``tf``: acceleration ``+a`` reached and left
at full jerk, cruise, the mirror image.  In the notation of Biagiotti &
Melchiorri (2008, Sec. 3.4) -- ``h = |thetaf - theta0|``, ``T = tf``,
``Ta = alpha T`` the acceleration time, ``Tj = beta Ta`` each jerk phase --
their fixed-duration double S has peak velocity ``h / ((1 - alpha) T)``,
peak acceleration ``h / (alpha (1 - alpha) (1 - beta) T**2)`` and jerk
``h / (alpha**2 beta (1 - alpha) (1 - beta) T**3)``.  The smallest peak
acceleration takes the largest ``alpha`` the velocity limit allows and,
for it, the smallest ``beta`` that the jerk limit allows:

* ``alpha = min(1/2, 1 - h / (vmax T))`` -- no cruise (``alpha = 1/2``)
  unless the peak velocity ``2h/T`` would exceed ``vmax``, else a cruise
  at ``vmax``;
* ``beta (1 - beta) = kappa = h / (alpha**2 (1 - alpha) jmax T**3)``, the
  root ``beta = 2 kappa / (1 + sqrt(1 - 4 kappa)) <= 1/2`` (the other root
  has ``Tj > Ta/2``, no profile);
* infeasible when ``alpha <= 0`` (velocity limit: the mean velocity
  reaches ``vmax``), ``kappa > 1/4`` (jerk limit: even ``beta = 1/2``, an
  acceleration triangle, is too slow) or the peak exceeds ``amax``
  (acceleration limit).

**Boundary velocities**: no closed form; a bisection on the acceleration
limit ``a`` with Ruckig deciding whether a profile of duration exactly
``tf`` exists under ``(vmax, a, jmax)``.  The set of such profiles grows
with ``a``, so the answer is monotone; the bracket starts at the paper's
minimum (no jerk limit, :func:`optaccel.plan`) and at ``jmax tf / 2``,
which no acceleration with zero boundary values can exceed, is narrowed
upward from the paper's minimum (where the optimum usually lies close)
and then bisected to the relative width :data:`PEAK_RTOL`.  The profile is
Ruckig's of duration ``tf`` at the upper end.  Ruckig's tolerances are
absolute, so it plans in units of ``tf`` and ``vmax tf``.

:func:`lp_min_peak_acceleration_jerk` is an independent check (a linear
program over piecewise-constant jerk); it lives here, beside the function
it checks, because :mod:`optaccel.optimality` holds the T planner's
second-order program.  This module holds no Ruckig set-up of its own (see
:mod:`optaccel.comparators`) and no simulation.
"""

from __future__ import annotations

import math

import numpy as np
from ruckig import RuckigError
from scipy.sparse import coo_matrix

from optaccel.comparators import _check_jerk, s_curve, time_optimal_s_curve
from optaccel.planner import LIMIT_RTOL, InfeasibleError, _check_move, _solve
from optaccel.profiles import SProfile

__all__ = ["PEAK_RTOL", "plan_s", "lp_min_peak_acceleration_jerk"]

#: Relative width at which the bisection of the boundary-velocity case stops:
#: the returned peak exceeds the minimum, as Ruckig decides feasibility, by at
#: most this fraction.  (Where the duration depends on the limit only to second
#: order -- an acceleration triangle at the shortest time -- Ruckig's duration
#: tolerance of 1e-12 moves the decided minimum by up to about 2e-6.)
PEAK_RTOL = 1e-9


def plan_s(theta0, thetaf, tf, *, vmax, amax, jmax, v0=0.0, vf=0.0):
    """Jerk-limited profile of duration ``tf``, least peak ``|a|``.

    Parameters
    ----------
    theta0, thetaf : float
        Start and end position (joint units, e.g. rad or m).
    tf : float
        Duration of the move [s], > 0.
    vmax, amax : float
        Velocity and acceleration limits (> 0), units per s and per s**2.
    jmax : float
        Jerk limit, > 0 and finite, units per s**3.
    v0, vf : float, optional
        Start and end velocity, ``|v0|, |vf| <= vmax``.  Default 0.  The
        boundary accelerations are zero.

    Returns
    -------
    SProfile
        Seven constant-jerk phases (some may be empty).  Rest to rest:
        jerk ``+-jmax`` in the four jerk phases, closed form; otherwise
        within :data:`PEAK_RTOL` of the smallest peak.

    Raises
    ------
    InfeasibleError
        No such profile meets the limits in ``tf``.  ``limit`` is
        ``"velocity"`` when no profile within ``vmax`` exists at all,
        ``"jerk"`` when none within ``vmax`` and ``jmax`` exists at any
        acceleration, else ``"acceleration"``; ``min_time`` and
        ``next_time`` are Ruckig's time-optimal duration and the shortest
        feasible duration from ``tf`` on, under all three limits.
    ValueError
        Invalid input, naming the argument (as for :func:`optaccel.plan`).
    """
    theta0, thetaf, tf, vmax, amax, v0, vf = _check_move(theta0, thetaf, tf, vmax, amax, v0, vf)
    jmax = _check_jerk(jmax)
    if not math.isfinite(jmax):
        raise ValueError(f"jmax must be finite, got {jmax!r} (optaccel.plan has no jerk limit)")
    move = (theta0, thetaf, tf, vmax, amax, jmax, v0, vf)
    if v0 == 0.0 and vf == 0.0:
        return _rest_to_rest(*move)
    return _search(*move)


def _rest_to_rest(theta0, thetaf, tf, vmax, amax, jmax, v0, vf):
    """The closed form of the module docstring (validated floats, ``v0 = vf = 0``)."""
    distance = thetaf - theta0
    height = abs(distance)
    if height == 0.0:
        return _phases(theta0, thetaf, tf, vmax, amax, jmax, v0, vf, 0.0, 0.0, 0.0, tf)
    mean = height / tf
    alpha = min(0.5, 1.0 - mean / vmax)
    if not alpha > 0.0:
        raise _infeasible(theta0, thetaf, tf, vmax, amax, jmax, v0, vf, "velocity", (
            f"the mean velocity |thetaf - theta0|/tf = {mean:.6g} reaches vmax = {vmax:.6g} "
            "(velocity limit)"))
    accel_time = alpha * tf
    # kappa = beta (1 - beta) = h / (alpha^2 (1 - alpha) jmax T^3), as vpeak / (jmax Ta^2)
    peak_velocity = height / (tf - accel_time)
    kappa = (peak_velocity / accel_time) / (jmax * accel_time)
    if kappa > 0.25 * (1.0 + LIMIT_RTOL):
        raise _infeasible(theta0, thetaf, tf, vmax, amax, jmax, v0, vf, "jerk", (
            f"even an acceleration triangle at jmax = {jmax:.6g} is too slow (jerk limit"
            + (", cruising at vmax)" if alpha < 0.5 else ")")))
    beta = 2.0 * kappa / (1.0 + math.sqrt(max(0.0, 1.0 - 4.0 * kappa)))
    peak = peak_velocity / (accel_time * (1.0 - beta))
    if peak > amax * (1.0 + LIMIT_RTOL):
        raise _infeasible(theta0, thetaf, tf, vmax, amax, jmax, v0, vf, "acceleration", (
            f"it needs a peak |a| = {peak:.10g} > amax = {amax:.10g} (acceleration limit)"))
    jerk_time = beta * accel_time
    plateau = max(0.0, accel_time - 2.0 * jerk_time)
    return _phases(theta0, thetaf, tf, vmax, amax, jmax, v0, vf,
                   jerk_time, plateau, math.copysign(peak, distance),
                   max(0.0, tf - 2.0 * accel_time))


def _phases(theta0, thetaf, tf, vmax, amax, jmax, v0, vf, jerk_time, plateau, peak, cruise):
    """The symmetric seven-phase SProfile: ramp to ``peak``, cruise, the mirror image."""
    jerk = peak / jerk_time if jerk_time > 0.0 else 0.0  # = +-jmax, to rounding
    durations = (jerk_time, plateau, jerk_time, cruise, jerk_time, plateau, jerk_time)
    jerks = (jerk, 0.0, -jerk, 0.0, -jerk, 0.0, jerk)
    accelerations = (0.0, peak, peak, 0.0, 0.0, -peak, -peak, 0.0)
    positions, velocities = [theta0], [v0]
    for dt, j, a in zip(durations, jerks, accelerations[:-1], strict=True):
        p, v = positions[-1], velocities[-1]
        positions.append(p + dt * (v + dt * (0.5 * a + j * dt / 6.0)))
        velocities.append(v + dt * (a + 0.5 * j * dt))
    return SProfile(theta0, thetaf, tf, v0, vf, vmax, amax, jmax,
                    phase_durations=durations, phase_jerks=jerks, phase_positions=tuple(positions),
                    phase_velocities=tuple(velocities), phase_accelerations=accelerations)


def _search(theta0, thetaf, tf, vmax, amax, jmax, v0, vf):
    """Bisection on the acceleration limit with Ruckig (boundary velocities)."""
    solution = _solve(thetaf - theta0, tf, v0, vf, vmax)
    if solution is None:
        raise _infeasible(theta0, thetaf, tf, vmax, amax, jmax, v0, vf, "velocity", (
            f"the mean velocity |thetaf - theta0|/tf = {abs(thetaf - theta0) / tf:.6g} reaches "
            f"vmax = {vmax:.6g} (velocity limit)"))
    lower = abs(solution[0])  # the paper's minimum, without a jerk limit
    if lower == 0.0:  # constant velocity v0 = vf = D/tf
        return _phases(theta0, thetaf, tf, vmax, amax, jmax, v0, vf, 0.0, 0.0, 0.0, tf)

    def attempt(limit):  # Ruckig's profile of duration tf under the limit, in scaled units, or None
        try:
            return _ruckig(theta0, thetaf, tf, vmax, limit, jmax, v0, vf, scaled=True)
        except InfeasibleError:
            return None

    # |a(t)| <= jmax min(t, tf - t) <= jmax tf / 2: a larger limit never binds
    unbounded = 0.5 * jmax * tf
    upper = min(amax, unbounded)
    best = attempt(upper)
    if best is None:
        if upper < unbounded and attempt(unbounded) is not None:
            limit, why = "acceleration", f"it needs a peak |a| > amax = {amax:.10g} (acceleration limit)"
        else:
            limit, why = "jerk", f"no profile within jmax = {jmax:.6g} and vmax reaches thetaf in tf (jerk limit)"
        raise _infeasible(theta0, thetaf, tf, vmax, amax, jmax, v0, vf, limit, why)
    lower = min(lower, upper)
    # the minimum is usually just above the paper's: bracket it from below first
    step = 1e-3
    while lower * (1.0 + step) < upper:
        profile = attempt(lower * (1.0 + step))
        if profile is not None:
            upper, best = lower * (1.0 + step), profile
            break
        lower *= 1.0 + step
        step *= 8.0
    while upper > lower * (1.0 + PEAK_RTOL):
        middle = math.sqrt(lower * upper)  # geometric: the bracket may span decades
        if not lower < middle < upper:
            break
        profile = attempt(middle)
        if profile is None:
            lower = middle
        else:
            upper, best = middle, profile
    return _unscale(best, theta0, thetaf, tf, vmax, amax, jmax, v0, vf)


def _infeasible(theta0, thetaf, tf, vmax, amax, jmax, v0, vf, limit, why):
    """The InfeasibleError of plan_s, with Ruckig's shortest and next feasible durations."""
    shortest = _ruckig(theta0, thetaf, None, vmax, amax, jmax, v0, vf, time_unit=tf).tf
    following = max(tf, shortest)
    try:
        _ruckig(theta0, thetaf, tf, vmax, amax, jmax, v0, vf)
    except InfeasibleError as exc:
        following = exc.next_time
    where = f"the shortest feasible tf is {shortest:.9g} s"
    if following > shortest * (1.0 + LIMIT_RTOL):
        where += f"; tf = {tf:.10g} s lies in a blocked interval, feasible again from {following:.9g} s"
    return InfeasibleError(f"move infeasible in tf = {tf:.10g} s: {why}; {where}",
                           limit=limit, min_time=shortest, next_time=following)


def _ruckig(theta0, thetaf, tf, vmax, amax, jmax, v0, vf, *, time_unit=None, scaled=False):
    """Ruckig's profile of duration ``tf`` (its fastest for ``tf=None``), planned in scaled units.

    Ruckig's tolerances are absolute, so the move is planned in units of
    ``time_unit`` (default ``tf``) and of ``vmax`` times it, where it is of
    order one, and the profile scaled back.  Ruckig throws for about 3 in
    10 000 of these calls (its step 1 finds no profile where one exists);
    the call is then repeated with ``amax`` lowered by 1e-9, whose profile
    still meets the original limit.  Raises InfeasibleError (durations in
    s) as :func:`optaccel.comparators.s_curve` does.  With ``scaled=True``
    the profile stays in the scaled units (see :func:`_unscale`).
    """
    unit = tf if time_unit is None else time_unit
    length = vmax * unit
    move = dict(vmax=1.0, amax=amax * unit / vmax, jmax=jmax * unit * (unit / vmax), v0=v0 / vmax, vf=vf / vmax)
    distance = (thetaf - theta0) / length

    def call(scale):
        limits = move | dict(amax=move["amax"] * scale)
        if tf is None:
            return time_optimal_s_curve(0.0, distance, **limits)
        return s_curve(0.0, distance, 1.0, **limits)

    try:
        try:
            profile = call(1.0)
        except InfeasibleError:
            raise
        except (RuckigError, ValueError):
            profile = call(1.0 - 1e-9)
    except InfeasibleError as exc:
        raise InfeasibleError(str(exc), limit=exc.limit, min_time=exc.min_time * unit,
                              next_time=exc.next_time * unit) from None
    return profile if scaled else _unscale(profile, theta0, thetaf, unit, vmax, amax, jmax, v0, vf)


def _unscale(scaled, theta0, thetaf, unit, vmax, amax, jmax, v0, vf):
    """A profile planned in units of ``unit`` s and ``vmax * unit``, in the move's own units."""
    length, rate = vmax * unit, vmax / unit
    return SProfile(theta0, thetaf, scaled.tf * unit, v0, vf, vmax, amax, jmax,
                    phase_durations=tuple(t * unit for t in scaled.phase_durations),
                    phase_jerks=tuple(j * (rate / unit) for j in scaled.phase_jerks),
                    phase_positions=tuple(theta0 + p * length for p in scaled.phase_positions),
                    phase_velocities=tuple(v * vmax for v in scaled.phase_velocities),
                    phase_accelerations=tuple(a * rate for a in scaled.phase_accelerations))


def lp_min_peak_acceleration_jerk(theta0, thetaf, tf, *, vmax, amax, jmax, v0=0.0, vf=0.0,
                                  intervals=200):
    """Smallest peak ``|acceleration|`` of a piecewise-constant-jerk profile.

    A linear program (scipy's HiGHS) over the jerks ``j_i`` of ``N`` equal
    intervals of length ``h = tf / N``.  Acceleration, velocity and
    position are integrated exactly (cubic position), so every solution
    is a profile that starts and ends with zero acceleration and meets
    the boundary states; the acceleration, piecewise linear, is bounded
    at the grid points, which is exact, and the velocity by
    ``vmax - jmax h**2 / 8`` there, which bounds it by ``vmax`` in between
    (it departs from the chord by at most ``|j| h**2 / 8``).  The feasible
    set is thus a subset of all profiles when ``|v0|, |vf| <= vmax - jmax
    h**2 / 8``: the minimum is never below the true one, and it
    approaches it as ``N`` grows.

    Parameters
    ----------
    theta0, thetaf, tf, vmax, amax, v0, vf : float
        The move, as for :func:`plan_s`.
    jmax : float
        Jerk limit, > 0 and finite.
    intervals : int
        Number ``N`` of equal intervals of constant jerk, >= 4.

    Returns
    -------
    float
        The minimum peak ``|acceleration|``; ``inf`` when the program has
        no feasible point.
    """
    theta0, thetaf, tf, vmax, amax, v0, vf = _check_move(theta0, thetaf, tf, vmax, amax, v0, vf)
    jmax = _check_jerk(jmax)
    if not math.isfinite(jmax):
        raise ValueError(f"jmax must be finite, got {jmax!r}")
    if int(intervals) != intervals or intervals < 4:
        raise ValueError(f"intervals must be an integer >= 4, got {intervals!r}")
    n = int(intervals)
    h = tf / n
    # variables: jerks j_0..j_{N-1}, then the states a_k, v_k, p_k - theta0 at the
    # grid points k = 1..N, then the peak A; the dynamics are sparse equalities
    jerk, acc, vel, pos, peak = 0, n, 2 * n, 3 * n, 4 * n
    rows, cols, vals = [], [], []
    k = np.arange(n)
    previous = k[1:]  # the state before step k >= 1 is a variable (index k - 1)

    def add(row_offset, column_offset, index, value, where=k):
        rows.append(row_offset + where)
        cols.append(column_offset + index)
        vals.append(np.broadcast_to(value, where.shape))

    # a_{k+1} = a_k + h j_k;  v_{k+1} = v_k + h a_k + h^2/2 j_k;
    # p_{k+1} = p_k + h v_k + h^2/2 a_k + h^3/6 j_k  (exact for constant jerk)
    for block, state in enumerate((acc, vel, pos)):
        add(block * n, state, k, 1.0)
        add(block * n, state, previous - 1, -1.0, previous)
        add(block * n, jerk, k, -h ** (block + 1) / math.factorial(block + 1))
    add(n, acc, previous - 1, -h, previous)
    add(2 * n, vel, previous - 1, -h, previous)
    add(2 * n, acc, previous - 1, -0.5 * h * h, previous)
    a_eq = coo_matrix((np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))),
                      shape=(3 * n, 4 * n + 1)).tocsr()
    b_eq = np.zeros(3 * n)
    b_eq[n], b_eq[2 * n] = v0, h * v0  # the first step from a_0 = 0, v_0 = v0, p_0 - theta0 = 0
    # |a_k| <= A at k = 1..N-1 (acceleration is piecewise linear: exact)
    inner = np.arange(n - 1)
    ones = np.ones(n - 1)
    a_ub = coo_matrix((np.concatenate([ones, -ones, -ones, -ones]),
                       (np.concatenate([inner, inner, n - 1 + inner, n - 1 + inner]),
                        np.concatenate([acc + inner, np.full(n - 1, peak), acc + inner, np.full(n - 1, peak)]))),
                      shape=(2 * (n - 1), 4 * n + 1)).tocsr()
    speed = vmax - jmax * h * h / 8.0
    if speed <= 0.0:
        return math.inf
    bounds = np.empty((4 * n + 1, 2))
    bounds[jerk:acc] = (-jmax, jmax)
    bounds[acc:vel] = (-np.inf, np.inf)
    bounds[vel:pos] = (-speed, speed)
    bounds[pos:peak] = (-np.inf, np.inf)
    bounds[peak] = (0.0, amax)
    bounds[vel - 1] = (0.0, 0.0)  # a_N
    bounds[pos - 1] = (vf, vf)  # v_N
    bounds[peak - 1] = (thetaf - theta0, thetaf - theta0)  # p_N
    cost = np.zeros(4 * n + 1)
    cost[peak] = 1.0
    from scipy.optimize import linprog  # imported on first use (scipy.optimize: 0.9 s)

    result = linprog(cost, A_ub=a_ub, b_ub=np.zeros(2 * (n - 1)), A_eq=a_eq, b_eq=b_eq,
                     bounds=bounds, method="highs")
    if result.status == 2:
        return math.inf
    if result.status != 0:
        raise RuntimeError(f"linear program failed: {result.message}")
    return float(result.fun)

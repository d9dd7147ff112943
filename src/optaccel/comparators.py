# comparators.py - the paper's two reference curves of the same time and distance
"""The curves the paper compares its planner with (Figs. 8, 10-12).

* :func:`traditional_t` -- the traditional T curve: ramp at the full
  ``amax``, cruise at the reduced velocity that ends the move exactly at
  ``tf``, ramp at ``amax``.  This is what a controller's absolute move with
  a fixed acceleration does when the move must take ``tf``.  Closed form,
  boundary velocities allowed.
* :func:`s_curve` -- the jerk-limited S curve of the same ``tf``, from
  Ruckig (Berscheid & Kroeger, RSS 2021) with ``minimum_duration = tf``.

Both return objects of the common :class:`optaccel.profiles.Profile`
interface.  This module does not hold the optimal planner
(:mod:`optaccel.planner`).
"""

from __future__ import annotations

import math

from optaccel.planner import LIMIT_RTOL, InfeasibleError, _check_move, plan
from optaccel.profiles import RampProfile, SProfile

__all__ = ["traditional_t", "s_curve", "time_optimal_s_curve"]


def traditional_t(theta0, thetaf, tf, *, vmax, amax, v0=0.0, vf=0.0):
    """Traditional T curve: full ``amax`` ramps, cruise slowed to end at ``tf``.

    Parameters are those of :func:`optaccel.plan`.  Each ramp runs at
    ``|a| = amax`` from the boundary velocity to the cruise velocity ``vc``
    (the two ramps may have the same sign when ``vc`` lies between ``v0``
    and ``vf``).  The distance covered,
    ``D(vc) = vc*tf - (vc - v0)|vc - v0|/(2 amax) - (vc - vf)|vc - vf|/(2 amax)``,
    grows with ``vc`` wherever the cruise has non-negative length
    (``dD/dvc`` is the cruise duration), so exactly one ``vc`` covers the
    move; it is found on the quadratic or linear piece that contains it.

    Returns
    -------
    RampProfile

    Raises
    ------
    InfeasibleError
        When no T profile meets the limits in ``tf`` (as for :func:`plan`).
    """
    plan(theta0, thetaf, tf, vmax=vmax, amax=amax, v0=v0, vf=vf)  # raises if infeasible
    theta0, thetaf, tf, vmax, amax, v0, vf = _check_move(theta0, thetaf, tf, vmax, amax, v0, vf)
    distance = thetaf - theta0
    low, high = min(v0, vf), max(v0, vf)

    def covered(vc):
        return vc * tf - ((vc - v0) * abs(vc - v0) + (vc - vf) * abs(vc - vf)) / (2.0 * amax)

    if distance >= covered(high):
        vc = _upper_piece(distance, tf, amax, v0, vf)
    elif distance <= covered(low):
        vc = -_upper_piece(-distance, tf, amax, -v0, -vf)
    else:  # between v0 and vf: both ramps have the sign of vf - v0
        spread = high - low
        vc = (distance - spread * (v0 + vf) / (2.0 * amax)) / (tf - spread / amax)
    vc = min(max(vc, -vmax), vmax)  # rounding only: the exact vc is within the limit
    t1 = abs(vc - v0) / amax
    t2 = max(t1, tf - abs(vf - vc) / amax)
    return RampProfile(theta0, thetaf, tf, v0, vf, t1, t2,
                       a_first=math.copysign(amax, vc - v0) if vc != v0 else 0.0,
                       a_last=math.copysign(amax, vf - vc) if vf != vc else 0.0,
                       vc=vc, case="triangle" if t1 == t2 else "trapezoid")


def _upper_piece(distance, tf, amax, v0, vf):
    """The cruise velocity ``vc >= max(v0, vf)`` of the traditional T curve.

    Root of ``vc**2 - (amax*tf + v0 + vf)*vc + (v0**2 + vf**2)/2 + amax*D = 0``
    below the vertex (the side where the cruise is non-negative), in the
    form that does not cancel.
    """
    b = amax * tf + v0 + vf
    c = 0.5 * (v0 * v0 + vf * vf) + amax * distance
    root = math.sqrt(max(0.0, b * b - 4.0 * c))
    return 2.0 * c / (b + root) if b > 0.0 else 0.5 * (b - root)


def s_curve(theta0, thetaf, tf, *, vmax, amax, jmax, v0=0.0, vf=0.0):
    """Jerk-limited S curve of duration ``tf`` (Ruckig, ``minimum_duration = tf``).

    Parameters
    ----------
    theta0, thetaf, tf, vmax, amax, v0, vf
        As for :func:`optaccel.plan`; the boundary accelerations are zero.
    jmax : float
        Jerk limit, > 0 (``inf`` gives Ruckig's second-order profile).

    Returns
    -------
    SProfile

    Raises
    ------
    InfeasibleError
        When even the time-optimal jerk-limited profile is longer than
        ``tf``; ``min_time`` is that profile's duration.
    """
    theta0, thetaf, tf, vmax, amax, v0, vf = _check_move(theta0, thetaf, tf, vmax, amax, v0, vf)
    return _ruckig_profile(theta0, thetaf, tf, vmax, amax, _check_jerk(jmax), v0, vf)


def time_optimal_s_curve(theta0, thetaf, *, vmax, amax, jmax, v0=0.0, vf=0.0):
    """The fastest jerk-limited profile of the move (Ruckig, no duration asked).

    Parameters as for :func:`s_curve`, without ``tf``.  Returns an
    :class:`SProfile` whose ``tf`` is the shortest feasible duration.
    """
    theta0, thetaf, _, vmax, amax, v0, vf = _check_move(theta0, thetaf, 1.0, vmax, amax, v0, vf)
    return _ruckig_profile(theta0, thetaf, None, vmax, amax, _check_jerk(jmax), v0, vf)


def _check_jerk(jmax):
    try:
        jmax = float(jmax)
    except (TypeError, ValueError):
        raise ValueError(f"jmax must be a real number, got {jmax!r}") from None
    if not jmax > 0.0:
        raise ValueError(f"jmax must be > 0, got {jmax!r}")
    return jmax


def _ruckig_profile(theta0, thetaf, tf, vmax, amax, jmax, v0, vf):
    """Ruckig's profile of duration ``tf``, or its time-optimal one for ``tf=None``."""
    from ruckig import InputParameter, Result, Ruckig, Trajectory

    inp = InputParameter(1)
    inp.current_position, inp.current_velocity, inp.current_acceleration = [theta0], [v0], [0.0]
    inp.target_position, inp.target_velocity, inp.target_acceleration = [thetaf], [vf], [0.0]
    inp.max_velocity, inp.max_acceleration, inp.max_jerk = [vmax], [amax], [jmax]
    generator, trajectory = Ruckig(1), Trajectory(1)
    fastest = generator.calculate(inp, trajectory)
    if fastest != Result.Working:
        raise ValueError(f"Ruckig could not plan the move: {fastest}")
    shortest = trajectory.duration
    if tf is None:
        tf = shortest
    elif shortest > tf * (1.0 + LIMIT_RTOL):
        raise InfeasibleError(
            f"S curve infeasible in tf = {tf:.6g} s: the jerk-limited move needs at least "
            f"{shortest:.9g} s (velocity, acceleration and jerk limits)",
            limit="jerk", min_time=shortest, next_time=shortest)
    else:
        inp.minimum_duration = tf
        result = generator.calculate(inp, trajectory)
        if result != Result.Working or abs(trajectory.duration - tf) > 1e-9 * tf:
            raise InfeasibleError(
                f"S curve infeasible in tf = {tf:.6g} s: Ruckig found no profile of that "
                f"duration (blocked interval); duration {trajectory.duration:.9g} s",
                limit="jerk", min_time=shortest, next_time=trajectory.duration)
    profile = trajectory.profiles[0][0]
    return SProfile(theta0, thetaf, tf, v0, vf, vmax, amax, jmax,
                    phase_durations=tuple(profile.t), phase_jerks=tuple(profile.j),
                    phase_positions=tuple(profile.p), phase_velocities=tuple(profile.v),
                    phase_accelerations=tuple(profile.a))

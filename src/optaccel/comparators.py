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
interface, and both validate a move with the planner's rule (the same
``ValueError`` for the same input as :func:`optaccel.plan`).  This module
does not hold the optimal planner (:mod:`optaccel.planner`).
"""

from __future__ import annotations

import math

from optaccel.planner import LIMIT_RTOL, InfeasibleError, _check_move, _distinct, _real, plan
from optaccel.profiles import RampProfile, SProfile

_UNITS = "express the move in other units"

__all__ = ["traditional_t", "s_curve", "time_optimal_s_curve"]


def traditional_t(theta0, thetaf, tf, *, vmax, amax, v0=0.0, vf=0.0):
    """Traditional T curve: full ``amax`` ramps, cruise slowed to fit ``tf``.

    Each ramp runs at ``|a| = amax`` from the boundary velocity to the
    cruise velocity ``vc`` (the two ramps may have the same sign when
    ``vc`` lies between ``v0`` and ``vf``).  The distance covered,
    ``D(vc) = vc*tf - (vc - v0)|vc - v0|/(2 amax) - (vc - vf)|vc - vf|/(2 amax)``,
    grows with ``vc`` wherever the cruise has non-negative length
    (``dD/dvc`` is the cruise duration), so exactly one ``vc`` covers the
    move; it is found on the quadratic or linear piece that contains it,
    in units of ``vmax`` and ``tf`` so that no square over- or underflows.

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
    RampProfile

    Raises
    ------
    InfeasibleError
        When no T profile meets the limits in ``tf`` (as for :func:`plan`).
    ValueError
        Invalid input, as for :func:`optaccel.plan`.
    """
    theta0, thetaf, tf, vmax, amax, v0, vf = _check_move(theta0, thetaf, tf, vmax, amax, v0, vf)
    plan(theta0, thetaf, tf, vmax=vmax, amax=amax, v0=v0, vf=vf)  # raises if infeasible
    # units: vmax for velocities, tf for times; the acceleration limit is then
    # ramps = amax*tf/vmax, which may be huge (negligible ramps) but not NaN
    d = ((thetaf - theta0) / vmax) / tf
    u0, uf = v0 / vmax, vf / vmax
    ramps = (amax / vmax) * tf
    low, high = min(u0, uf), max(u0, uf)

    def covered(uc):
        return uc - ((uc - u0) * abs(uc - u0) + (uc - uf) * abs(uc - uf)) / (2.0 * ramps)

    if d >= covered(high):
        uc = _upper_piece(d, ramps, u0, uf)
    elif d <= covered(low):
        uc = -_upper_piece(-d, ramps, -u0, -uf)
    else:  # between v0 and vf: both ramps have the sign of vf - v0
        spread = high - low
        uc = (d - spread * (u0 + uf) / (2.0 * ramps)) / (1.0 - spread / ramps)
    uc = min(max(uc, -1.0), 1.0)  # rounding only: the exact vc is within the limit
    vc = uc * vmax
    t1 = abs(vc - v0) / amax
    t2 = max(t1, tf - abs(vf - vc) / amax)
    if not math.isfinite(vc + t1 + t2):  # the final check; _check_move bounds each term
        raise ValueError(f"the traditional T curve is not finite in double precision; {_UNITS}")
    return RampProfile(theta0, thetaf, tf, v0, vf, t1, t2,
                       a_first=math.copysign(amax, vc - v0) if vc != v0 else 0.0,
                       a_last=math.copysign(amax, vf - vc) if vf != vc else 0.0,
                       vc=vc, case="triangle" if t1 == t2 else "trapezoid")


def _upper_piece(d, ramps, u0, uf):
    """The cruise velocity ``uc >= max(u0, uf)`` of the traditional T curve, in units of vmax.

    Root of ``uc**2 - (ramps + u0 + uf)*uc + (u0**2 + uf**2)/2 + ramps*d = 0``
    (the distance equation times ``ramps = amax*tf/vmax``) below the vertex
    (the side where the cruise is non-negative), in the form that does not
    cancel; ``b*sqrt(1 - 4c/b**2)`` keeps ``b**2`` from overflowing.
    """
    b = ramps + u0 + uf
    c = 0.5 * (u0 * u0 + uf * uf) + ramps * d
    if b > 0.0:
        root = b * math.sqrt(max(0.0, 1.0 - 4.0 * (c / b) / b))
        return 2.0 * c / (b + root)
    return 0.5 * (b - math.sqrt(max(0.0, b * b - 4.0 * c)))


def s_curve(theta0, thetaf, tf, *, vmax, amax, jmax, v0=0.0, vf=0.0):
    """Jerk-limited S curve of duration ``tf`` (Ruckig, minimum_duration).

    Parameters
    ----------
    theta0, thetaf : float
        Start and end position (joint units, e.g. rad or m).
    tf : float
        Duration of the move [s], > 0.
    vmax, amax : float
        Velocity and acceleration limits (> 0), units per s and per s**2.
    jmax : float
        Jerk limit, > 0, units per s**3 (``inf`` gives Ruckig's
        second-order profile).
    v0, vf : float, optional
        Start and end velocity, ``|v0|, |vf| <= vmax``.  Default 0.  The
        boundary accelerations are zero.

    Returns
    -------
    SProfile

    Raises
    ------
    InfeasibleError
        When even the time-optimal jerk-limited profile is longer than
        ``tf`` (``limit="jerk"``; ``min_time`` is that profile's duration).
    ValueError
        Invalid input, as for :func:`optaccel.plan`, or a move that Ruckig
        cannot compute (one line, Ruckig's reason).
    """
    theta0, thetaf, tf, vmax, amax, v0, vf = _check_move(theta0, thetaf, tf, vmax, amax, v0, vf)
    return _ruckig_profile(theta0, thetaf, tf, vmax, amax, _check_jerk(jmax), v0, vf)


def time_optimal_s_curve(theta0, thetaf, *, vmax, amax, jmax, v0=0.0, vf=0.0):
    """The fastest jerk-limited profile of the move (Ruckig, no ``tf``).

    Parameters
    ----------
    theta0, thetaf : float
        Start and end position (joint units, e.g. rad or m).
    vmax, amax, jmax : float
        Velocity, acceleration and jerk limits (> 0), units per s, s**2
        and s**3.
    v0, vf : float, optional
        Start and end velocity, ``|v0|, |vf| <= vmax``.  Default 0.

    Returns
    -------
    SProfile
        Its ``tf`` is the shortest feasible duration.

    Raises
    ------
    ValueError
        As for :func:`s_curve`.
    """
    theta0, thetaf, _, vmax, amax, v0, vf = _check_move(theta0, thetaf, 1.0, vmax, amax, v0, vf)
    return _ruckig_profile(theta0, thetaf, None, vmax, amax, _check_jerk(jmax), v0, vf)


def _check_jerk(jmax):
    jmax = _real("jmax", jmax)  # the planner's strict numeric types
    if not jmax > 0.0:
        raise ValueError(f"jmax must be > 0, got {jmax!r}")
    return jmax


def _calculate(generator, inp, trajectory):
    """Ruckig's ``calculate``, its every failure a one-line ValueError."""
    from ruckig import Result, RuckigError

    try:
        result = generator.calculate(inp, trajectory)
    except RuckigError as exc:  # a multi-line dump of the input: keep the reason only
        reason = next((line.strip() for line in str(exc).splitlines() if line.strip()), "")
        raise ValueError(f"Ruckig could not plan the move ({reason.removesuffix(' input:')}); "
                         f"{_UNITS}") from None
    except ValueError as exc:  # a result code the binding does not know, e.g. -101
        raise ValueError(f"Ruckig could not plan the move ({exc}); {_UNITS}") from None
    if result != Result.Working or not math.isfinite(trajectory.duration):
        raise ValueError(f"Ruckig could not plan the move: {result}")
    return result


def _ruckig_profile(theta0, thetaf, tf, vmax, amax, jmax, v0, vf):
    """Ruckig's profile of duration ``tf``, or its time-optimal one for ``tf=None``."""
    from ruckig import InputParameter, Ruckig, Trajectory

    inp = InputParameter(1)
    inp.current_position, inp.current_velocity, inp.current_acceleration = [theta0], [v0], [0.0]
    inp.target_position, inp.target_velocity, inp.target_acceleration = [thetaf], [vf], [0.0]
    inp.max_velocity, inp.max_acceleration, inp.max_jerk = [vmax], [amax], [jmax]
    generator, trajectory = Ruckig(1), Trajectory(1)
    _calculate(generator, inp, trajectory)
    shortest = trajectory.duration
    if tf is None:
        tf = shortest
    elif shortest > tf * (1.0 + LIMIT_RTOL):
        asked, needed = _distinct(tf, shortest, 10)
        raise InfeasibleError(
            f"S curve infeasible in tf = {asked} s: the jerk-limited move needs at least "
            f"{needed} s (velocity, acceleration and jerk limits)",
            limit="jerk", min_time=shortest, next_time=shortest)
    else:
        inp.minimum_duration = tf
        try:
            _calculate(generator, inp, trajectory)
            missed = abs(trajectory.duration - tf) > 1e-9 * tf
        except ValueError:
            missed = True
        if missed:
            asked, found = _distinct(tf, trajectory.duration, 10)
            raise InfeasibleError(
                f"S curve infeasible in tf = {asked} s: Ruckig found no profile of that "
                f"duration (blocked interval); duration {found} s",
                limit="jerk", min_time=shortest, next_time=trajectory.duration)
    profile = trajectory.profiles[0][0]
    if not all(math.isfinite(x) for x in (*profile.t, *profile.p, *profile.v, *profile.a)):
        raise ValueError(f"Ruckig's S curve is not finite in double precision; {_UNITS}")
    return SProfile(theta0, thetaf, tf, v0, vf, vmax, amax, jmax,
                    phase_durations=tuple(profile.t), phase_jerks=tuple(profile.j),
                    phase_positions=tuple(profile.p), phase_velocities=tuple(profile.v),
                    phase_accelerations=tuple(profile.a))

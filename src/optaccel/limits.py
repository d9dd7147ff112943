# limits.py - the joints' planning limits, and each profile planned under them
"""The joints' planning limits, and each profile planned under them.

* :class:`AxisLimits`, :func:`axis_limits` -- the limits of each joint.
* :func:`comparator_limits` -- the comparators' limits at a ratio to the
  optimal T's ``|a|`` (a protocol choice).
* :func:`plan_profile` -- one joint's move under one profile kind
  (:data:`optaccel.experiments.KINDS`, :data:`optaccel.experiments.BEYOND_KINDS`).

**Limits** of each joint (:func:`axis_limits`), which the paper does not
give: ``vmax`` is the motor's rated speed at the joint; ``amax`` the
acceleration at which the rated torque drives the inertia at the nominal
pose (the drives' inertia setting, :func:`optaccel.servo.drive_tunings`),
so an axis on the traditional T curve needs about its rated torque plus
gravity and friction; the S curve's jerk limit reaches ``amax`` in
:data:`JERK_TIME_S`.

**Protocol choices** are keyword arguments of
:func:`optaccel.experiments.single_axis` and
:func:`optaccel.experiments.gate_move` whose defaults are the book's
protocol: ``jerk_time_s`` (:data:`JERK_TIME_S`), ``comparator_accel``
(None: both comparators at the axis's ``amax``; a number: at that many
times the optimal T's ``|a|`` of each joint's move, clipped to ``amax``,
:func:`comparator_limits` -- the "accel ratio" of :mod:`optaccel.protocol`)
and, for the gate move, ``duration_rule``
(:data:`optaccel.experiments.DURATION_RULES`,
:func:`optaccel.experiments.segment_durations`).
:func:`optaccel.sensitivity.parameter_sensitivity` varies them.

This module plans and checks; it does not simulate (:mod:`optaccel.simulation`)
nor define the experiments (:mod:`optaccel.experiments`), which plan
through it.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

from optaccel.comparators import s_curve, traditional_t
from optaccel.optimal_s import plan_s
from optaccel.planner import _real, plan
from optaccel.servo import drive_tunings

__all__ = [
    "JERK_TIME_S",
    "AxisLimits",
    "axis_limits",
    "comparator_limits",
    "plan_profile",
]

#: Time the S curve's jerk limit takes to reach ``amax`` [s]; a common jerk-time setting.
JERK_TIME_S = 0.1

#: The comparators: the kinds that ``comparator_accel`` plans at a reduced limit.
_COMPARATORS = ("traditional_t", "s_curve")

#: The kinds :func:`plan_profile` plans: ``optaccel.experiments.KINDS + BEYOND_KINDS``, in that order
#: (kept here because this module does not import the experiments; a test keeps the two equal).
_PROFILE_KINDS = ("traditional_t", "s_curve", "optimal_t", "optimal_s")


@dataclass(frozen=True)
class AxisLimits:
    """Planning limits of one joint, in joint units (rad or m, per s).

    Attributes
    ----------
    name : str
        Axis name.
    vmax, amax, jmax : float
        Velocity, acceleration and jerk limits.
    """

    name: str
    vmax: float
    amax: float
    jmax: float


def axis_limits(params, *, jerk_time_s=JERK_TIME_S):
    """The joints' planning limits from the motors and drives.

    Parameters
    ----------
    params : RobotParameters
    jerk_time_s : float
        Time the jerk limit takes to reach ``amax`` [s], > 0.

    Returns
    -------
    tuple of AxisLimits
        In the order of :data:`optaccel.parameters.AXES`: ``vmax = rated
        speed / N``, ``amax = rated torque / (J_nominal N)``, ``jmax = amax /
        jerk_time_s`` (``N`` the transmission ratio, ``J_nominal`` the
        drive's inertia setting).
    """
    jerk_time_s = _check_jerk_time(jerk_time_s)
    limits = []
    for axis, tuning in zip(params.axes, drive_tunings(params), strict=True):
        ratio = axis.transmission.ratio
        amax = axis.motor.rated_torque_nm / (tuning.inertia_kgm2 * ratio)
        limits.append(AxisLimits(axis.name, vmax=axis.motor.rated_speed_rad_s / ratio, amax=amax,
                                 jmax=amax / jerk_time_s))
    return tuple(limits)


def _check_jerk_time(jerk_time_s):
    """``jerk_time_s`` as a float, or a ValueError."""
    value = _real("jerk_time_s", jerk_time_s)
    if not 0.0 < value < math.inf:
        raise ValueError(f"jerk_time_s must be finite and > 0, got {jerk_time_s!r}")
    return value


def _check_accel_ratio(accel_ratio):
    """``comparator_accel`` as None or a float >= 1, or a ValueError."""
    if accel_ratio is None:
        return None
    value = _real("comparator_accel", accel_ratio)
    if not 1.0 <= value < math.inf:
        raise ValueError(f"comparator_accel must be None or a finite ratio >= 1, got {accel_ratio!r}")
    return value


def comparator_limits(limits, optimal_acceleration, accel_ratio, *, jerk_time_s=JERK_TIME_S):
    """The comparators' limits at a ratio to the optimal T's ``|a|``.

    Parameters
    ----------
    limits : AxisLimits
        The joint's limits.
    optimal_acceleration : float
        ``|a|`` of the optimal T curve of the move (:func:`optaccel.plan`).
    accel_ratio : float or None
        The comparators' acceleration limit over ``optimal_acceleration``,
        ``>= 1`` (below 1 the traditional T cannot make the move's time);
        the "accel ratio" of :mod:`optaccel.protocol`.  None: ``limits``
        unchanged (the comparators at ``amax``).
    jerk_time_s : float
        The S curve's jerk time at that limit [s].

    Returns
    -------
    AxisLimits
        ``limits`` with ``amax = min(accel_ratio * optimal_acceleration,
        limits.amax)`` and ``jmax = amax / jerk_time_s``; at a ratio of 1
        the limit is raised by 1e-9 relative (the traditional T is then
        the optimal T, on its feasibility boundary).  Unchanged when
        ``optimal_acceleration`` is 0 (every limit gives the same move).
    """
    accel_ratio, jerk_time_s = _check_accel_ratio(accel_ratio), _check_jerk_time(jerk_time_s)
    if accel_ratio is None or optimal_acceleration == 0.0:
        return limits
    nudge = 1.0 + 1e-9 if accel_ratio == 1.0 else 1.0
    accel = min(optimal_acceleration * accel_ratio * nudge, limits.amax)
    return dataclasses.replace(limits, amax=accel, jmax=accel / jerk_time_s)


def plan_profile(kind, theta0, thetaf, tf, limits, *, v0=0.0, vf=0.0, comparator_accel=None,
                 jerk_time_s=JERK_TIME_S):
    """One joint's move under the profile ``kind``.

    Parameters
    ----------
    kind : str
        One of :data:`optaccel.experiments.KINDS` or
        :data:`optaccel.experiments.BEYOND_KINDS`.
    theta0, thetaf, tf, v0, vf : float
        The move, as for :func:`optaccel.planner.plan`.
    limits : AxisLimits
        The joint's limits.
    comparator_accel : float, optional
        None: the comparators (traditional T, S curve) at ``limits``; a
        number: at that ratio to the optimal T's ``|a|`` of this move
        (:func:`comparator_limits`).
    jerk_time_s : float
        The S curve's jerk time at a reduced limit [s] (only with
        ``comparator_accel``).

    Returns
    -------
    Profile
        :func:`optaccel.planner.plan`, :func:`optaccel.comparators.traditional_t`,
        :func:`optaccel.comparators.s_curve` or :func:`optaccel.plan_s`
        (both S curves with the jerk limit ``limits.jmax``).
    """
    if comparator_accel is not None and kind in _COMPARATORS:
        optimal = abs(plan(theta0, thetaf, tf, vmax=limits.vmax, amax=limits.amax, v0=v0, vf=vf).a)
        limits = comparator_limits(limits, optimal, comparator_accel, jerk_time_s=jerk_time_s)
    bounds = dict(vmax=limits.vmax, amax=limits.amax, v0=v0, vf=vf)
    if kind == "optimal_t":
        return plan(theta0, thetaf, tf, **bounds)
    if kind == "traditional_t":
        return traditional_t(theta0, thetaf, tf, **bounds)
    if kind == "s_curve":
        return s_curve(theta0, thetaf, tf, jmax=limits.jmax, **bounds)
    if kind == "optimal_s":
        return plan_s(theta0, thetaf, tf, jmax=limits.jmax, **bounds)
    raise ValueError(f"kind must be one of {_PROFILE_KINDS}, got {kind!r}")

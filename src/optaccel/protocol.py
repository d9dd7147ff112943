# protocol.py - the paper's torque claim over its protocol space, and the protocol as an assumption
"""Where does "the optimal T curve loads the drives least" hold?

The paper compares three profiles of the same move and duration at one
protocol point: both comparators run at the axis's acceleration limit.
This module varies the protocol itself:

* :func:`protocol_study` -- single-axis moves of every moving axis over
  distances, durations (``tf`` over the move's shortest time) and the
  comparators' acceleration limit (from the smallest that still makes
  ``tf`` up to ``amax``), each simulated on the drives; every case says
  whether the optimal T has the lowest peak torque.
* :func:`monitor_peak` -- the peak as the paper's measuring chain would
  report it: the drive's displayed torque (a first-order display filter)
  polled over RS-485 every few tens of milliseconds.
* :func:`explain_failures` -- each failing case rerun with one cause
  removed (the drive's inertia setting at the pose's inertia, no torque
  feed-forward), and the velocity loop's share of the torque isolated.
* :func:`protocol_table` -- every protocol choice of the experiments, from
  the code's constants, for the assumptions page.

**What is a theorem and what is simulated.**  For a pure inertia load
(constant ``J``, no gravity, friction or velocity terms) the torque is
``J * acceleration``, so the profile with the smallest peak acceleration
has the smallest peak torque of *every* profile of that duration -- the
linear program of :mod:`optaccel.optimality` shows that no profile of the
same duration has a lower peak acceleration than :func:`optaccel.plan`.
The simulation decides only the second-order effects: gravity, friction,
pose-dependent inertia, the fixed inertia setting of the feed-forward and
the loops' transients.

Nothing here draws (:mod:`optaccel.figures` does).
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import numpy as np
from scipy.signal import lfilter

from optaccel.buildcache import shared
from optaccel.comparators import time_optimal_s_curve
from optaccel.dynamics import reflected_inertia
from optaccel.experiments import (
    BEYOND_KINDS,
    DURATION_RULES,
    FIG8_DURATION_S,
    FIG8_END_POSE,
    FIG8_START_POSE,
    GATE_DURATION_S,
    KINDS,
    SETTLE_S,
    SUBSTEPS,
    TIE_PCT,
    segment_durations,
    via_velocities,
)
from optaccel.kinematics import inverse_kinematics
from optaccel.limits import JERK_TIME_S, axis_limits, comparator_limits, plan_profile
from optaccel.optimality import lp_min_peak_acceleration
from optaccel.parameters import AXES, load_parameters
from optaccel.planner import InfeasibleError, min_time, plan
from optaccel.sensitivity import COMPARATOR_ACCEL_RATIOS, FACTORS
from optaccel.servo import drive_tunings, plant_inertia
from optaccel.simulation import _simulate_jobs
from optaccel.torque_bound import min_peak_torque_path
from optaccel.torque_limit import BOUND_GRID_POINTS

__all__ = [
    "PROTOCOL_AXES",
    "DISTANCE_FRACTIONS",
    "DURATION_RATIOS",
    "ACCEL_STEPS",
    "MONITOR_FILTER_S",
    "MONITOR_POLL_S",
    "ProtocolCase",
    "ProtocolStudy",
    "FailureCause",
    "protocol_study",
    "monitor_peak",
    "explain_failures",
    "failure_causes",
    "protocol_table",
    "TheoremRow",
    "theorem_check",
    "describe_thresholds",
    "describe_causes",
    "describe_monitor",
    "summary",
]

#: The axes that move in the paper's experiments (the gripper only turns the tool).
PROTOCOL_AXES = ("waist", "vertical", "horizontal")

#: Move distances as fractions of each axis's stroke, centred on the stroke.
DISTANCE_FRACTIONS = (0.05, 0.25, 0.6)

#: ``tf`` over the move's shortest feasible time; denser near 1, where the claim is at risk.
DURATION_RATIOS = (1.02, 1.05, 1.1, 1.15, 1.2, 1.25, 1.3, 1.5, 1.75, 2.0, 3.0, 4.0)

#: Comparator acceleration limits per move, log-spaced from the smallest that makes tf to amax.
ACCEL_STEPS = 9

#: Time constant of the drive's torque display, an assumption (a common monitor filter) [s].
MONITOR_FILTER_S = 0.010

#: Polling period of the torque monitor over RS-485, an assumption (Sec. 3's P0-01 readout) [s].
MONITOR_POLL_S = 0.050

#: Poll phases averaged by :func:`monitor_peak`.
_PHASES = 10

#: Simulation points per controller period of the study, as in the sensitivity studies (0.5 ms).
_STUDY_SUBSTEPS = 2


@dataclass(frozen=True)
class ProtocolCase:
    """One move and one comparator acceleration limit, simulated.

    Attributes
    ----------
    axis : str
        The axis that moves (the others hold Fig. 8's start pose).
    distance_fraction : float
        Distance over the axis's stroke.
    duration_ratio : float
        ``tf`` over the move's shortest feasible time.
    accel_ratio : float
        The comparators' acceleration limit over the optimal T's ``|a|``.
    tf : float
        Duration [s].
    optimal_acceleration : float
        The optimal T's ``|a|`` [rad/s^2 or m/s^2].
    peak_torque_pct : dict of str to float
        Simulated peak ``|torque|`` by kind (``traditional_t``,
        ``s_curve``, ``optimal_t``, and beyond the paper ``optimal_s``,
        :func:`optaccel.plan_s` with the axis's jerk limit) [% of rated];
        NaN where the kind cannot make ``tf`` at this limit.  Also
        ``"bound"``: the lowest peak any motion of the move and duration
        can have (:func:`optaccel.torque_bound.min_peak_torque_path`,
        rigid body under ideal tracking, so not a bound on the *simulated*
        peaks, which add the drive's transients; NaN where it has none).
        Only the paper's comparators decide :attr:`holds`.
    monitor_peak_torque_pct : dict of str to float
        The same peaks of the simulated kinds as the drive's monitor
        would report them (:func:`monitor_peak`) [% of rated].
    at_amax : bool
        True when the comparators run at the axis's ``amax``: the paper's
        protocol.
    """

    axis: str
    distance_fraction: float
    duration_ratio: float
    accel_ratio: float
    tf: float
    optimal_acceleration: float
    peak_torque_pct: dict
    monitor_peak_torque_pct: dict
    at_amax: bool

    @property
    def margin_pct(self):
        """Lowest comparator peak minus the optimal T's [points], or NaN."""
        return _margin(self.peak_torque_pct)

    @property
    def holds(self):
        """True if the optimal T's peak is the lowest; None if not comparable.

        Ties within :data:`optaccel.experiments.TIE_PCT` count as lowest."""
        margin = self.margin_pct
        return None if math.isnan(margin) else bool(margin >= -TIE_PCT)

    @property
    def monitor_holds(self):
        """:attr:`holds` for the monitor's peaks."""
        margin = _margin(self.monitor_peak_torque_pct)
        return None if math.isnan(margin) else bool(margin >= -TIE_PCT)


#: The profiles the paper compares the optimal T with: they alone decide whether the claim holds.
_COMPARED = ("traditional_t", "s_curve")


def _margin(peaks):
    optimal = peaks.get("optimal_t", math.nan)
    others = [peaks[k] for k in _COMPARED if math.isfinite(peaks.get(k, math.nan))]
    return min(others) - optimal if others and math.isfinite(optimal) else math.nan


@dataclass(frozen=True)
class ProtocolStudy:
    """The cases of :func:`protocol_study`.

    Attributes
    ----------
    cases : tuple of ProtocolCase
    s_curve_min_accel_ratio : dict
        For each ``(axis, distance_fraction, duration_ratio)``, the smallest
        acceleration ratio at which the S curve (same jerk time) makes
        ``tf``; ``inf`` if not even at ``amax``.  The traditional T's is 1:
        at the optimal ``|a|`` it is the optimal T.
    """

    cases: tuple
    s_curve_min_accel_ratio: dict

    def select(self, **criteria):
        """The cases whose attributes equal the given values.

        Parameters
        ----------
        **criteria
            Attribute names of :class:`ProtocolCase` and their values, e.g.
            ``axis="waist", duration_ratio=1.1``.

        Returns
        -------
        tuple of ProtocolCase
        """
        return tuple(c for c in self.cases if all(getattr(c, k) == v for k, v in criteria.items()))

    @property
    def failures(self):
        """The cases where a comparator has a lower peak than the optimal T."""
        return tuple(c for c in self.cases if c.holds is False)

    @property
    def compared(self):
        """The cases where at least one comparator exists."""
        return tuple(c for c in self.cases if c.holds is not None)

    @property
    def timing_resolution_pct(self):
        """Peak difference of two profiles microseconds apart [points].

        At an acceleration ratio of 1 the traditional T is the optimal T
        up to a cruise of microseconds; their simulated peaks still differ,
        because where an acceleration jump falls within a controller period
        changes the drive's response.  Margins smaller than this are within
        the simulation's resolution.
        """
        return max((abs(c.peak_torque_pct["traditional_t"] - c.peak_torque_pct["optimal_t"])
                    for c in self.cases if c.accel_ratio == 1.0), default=0.0)

    @property
    def clear_failures(self):
        """The failures whose margin exceeds :attr:`timing_resolution_pct`."""
        return tuple(c for c in self.failures if c.margin_pct < -self.timing_resolution_pct)

    @property
    def at_smallest_limit(self):
        """Per move, the case at the smallest limit at which every kind exists.

        One case per ``(axis, distance_fraction, duration_ratio)``: the
        comparators at the least acceleration with which both still make
        ``tf`` (the grid's nearest above the S curve's minimum).
        """
        groups = {}
        for case in self.compared:
            if all(math.isfinite(case.peak_torque_pct[k]) for k in KINDS):
                groups.setdefault((case.axis, case.distance_fraction, case.duration_ratio), []).append(case)
        return tuple(min(cases, key=lambda c: c.accel_ratio) for cases in groups.values())

    def duration_threshold(self, axis=None, *, at_amax=False):
        """Largest duration ratio of the grid at which the claim fails.

        Parameters
        ----------
        axis : str, optional
            Restrict to one axis; default all.
        at_amax : bool
            Only the cases of the paper's protocol (comparators at ``amax``).

        Returns
        -------
        float
            The largest ``duration_ratio`` of a failing case (the claim
            holds in every grid case above it); 0 when no case fails.
        """
        ratios = [c.duration_ratio for c in self.failures
                  if (axis is None or c.axis == axis) and (c.at_amax or not at_amax)]
        return max(ratios, default=0.0)


def _stroke_move(params, axis, fraction):
    """Start joints (Fig. 8's start pose) and end value of a move centred on the stroke."""
    k = AXES.index(axis)
    stroke = params.axis(axis)
    middle, span = 0.5 * (stroke.stroke_min + stroke.stroke_max), stroke.stroke_max - stroke.stroke_min
    start = inverse_kinematics(params, FIG8_START_POSE)
    start[k] = middle - 0.5 * fraction * span
    return start, middle + 0.5 * fraction * span


def _s_curve_min_ratio(theta0, thetaf, tf, vmax, amax, optimal):
    """Smallest acceleration limit (over ``optimal``) at which the S curve makes ``tf``.

    The S curve keeps the jerk time: ``jmax = limit / JERK_TIME_S``; its
    shortest duration does not increase as the limit grows, so bisection
    on the limit brackets it (relative tolerance 1e-6).
    """
    def fastest(limit):
        return time_optimal_s_curve(theta0, thetaf, vmax=vmax, amax=limit, jmax=limit / JERK_TIME_S).duration

    if fastest(amax) > tf:
        return math.inf
    low, high = optimal, amax
    if fastest(low) <= tf:
        return 1.0
    while high - low > 1e-6 * high:
        middle = 0.5 * (low + high)
        low, high = (low, middle) if fastest(middle) <= tf else (middle, high)
    return high / optimal


def _accel_ratios(s_min, top):
    """The comparator limits of one move, as ratios to the optimal ``|a|``."""
    # from where both comparators make tf; where the S curve cannot even at amax, from 1 (the traditional T alone)
    low = max(1.0, s_min) if s_min <= top else 1.0
    grid = low * (top / low) ** (np.arange(ACCEL_STEPS) / (ACCEL_STEPS - 1))
    return tuple(sorted({1.0, *(float(r) for r in grid)}))


def _profiles(kind, start, end, tf, limits, column, column_limits):
    """Four joint profiles: ``kind`` on ``column`` within ``column_limits``, the others at rest.

    ``column_limits``: the comparators' (:func:`optaccel.limits.comparator_limits`)
    or, for the optimal T, the axis's.
    """
    return tuple(plan_profile(kind, start[k], end[k], tf, column_limits) if k == column
                 else plan(start[k], start[k], tf, vmax=limits[k].vmax, amax=limits[k].amax) for k in range(4))


#: Moves of the study simulated together with their histories (bounds the memory to a few hundred MB).
_CHUNK_GROUPS = 8


def _simulate_groups(params, axis_by_group, labelled_by_group, *, substeps, inertia_setting=1.0):
    """Peak and monitor peak of each group's axis for each label, in batches."""
    out = []
    for first in range(0, len(labelled_by_group), _CHUNK_GROUPS):
        chunk = range(first, min(first + _CHUNK_GROUPS, len(labelled_by_group)))
        jobs = [(params, labelled_by_group[g], (axis_by_group[g],), inertia_setting) for g in chunk]
        for g, moves in zip(chunk, _simulate_jobs(jobs, settle_s=SETTLE_S, substeps=substeps), strict=True):
            peaks = {}
            for label, move in moves.items():
                response = move.responses[axis_by_group[g]]
                peaks[label] = (response.peak_torque_pct, monitor_peak(response.time_s, response.torque_pct))
            out.append(peaks)
    return out


def _simulate_profiles(params, axis, profiles_by_label, *, substeps, inertia_setting=1.0):
    """Peak and monitor peak of ``axis``'s torque for each label's joint profiles."""
    return _simulate_groups(params, [axis], [profiles_by_label], substeps=substeps,
                            inertia_setting=inertia_setting)[0]


@shared("protocol_study")
def protocol_study(params=None, *, axes=PROTOCOL_AXES, distance_fractions=DISTANCE_FRACTIONS,
                   duration_ratios=DURATION_RATIOS, substeps=_STUDY_SUBSTEPS):
    """The torque claim over axes, distances, durations and comparators.

    Parameters
    ----------
    params : RobotParameters, optional
        Default :func:`optaccel.parameters.load_parameters`.
    axes : sequence of str
        Each moves alone, centred on its stroke; the other joints hold
        Fig. 8's start pose.
    distance_fractions : sequence of float
        Distances as fractions of the stroke, in ``(0, 1]``.
    duration_ratios : sequence of float
        ``tf`` over the move's shortest feasible time, each ``>= 1``.
    substeps : int
        Simulation points per controller period.

    Returns
    -------
    ProtocolStudy
        For every move, one case per comparator acceleration limit: 1 (the
        traditional T is then the optimal T; the S curve usually cannot
        make ``tf``), and :data:`ACCEL_STEPS` limits log-spaced from the
        smallest at which both comparators make ``tf`` up to ``amax``.
    """
    params = load_parameters() if params is None else params
    for name, values, low, high in (("distance_fractions", distance_fractions, 0.0, 1.0),
                                    ("duration_ratios", duration_ratios, 1.0, math.inf)):
        if not values or any(not (low <= float(v) <= high) or (name == "distance_fractions" and v == 0)
                             for v in values):
            raise ValueError(f"{name} must be non-empty values in ({low:g}, {high:g}], got {values!r}")
    limits = axis_limits(params)
    cases, s_min, groups = [], {}, []
    for axis in axes:
        column = AXES.index(axis)
        lim = limits[column]
        for fraction in distance_fractions:
            start, end_value = _stroke_move(params, axis, fraction)
            end = start.copy()
            end[column] = end_value
            shortest = min_time(start[column], end_value, vmax=lim.vmax, amax=lim.amax)
            for ratio in duration_ratios:
                tf = ratio * shortest
                optimal = abs(plan(start[column], end_value, tf, vmax=lim.vmax, amax=lim.amax).a)
                top = lim.amax / optimal
                smin = _s_curve_min_ratio(start[column], end_value, tf, lim.vmax, lim.amax, optimal)
                s_min[(axis, fraction, ratio)] = smin
                accels = _accel_ratios(smin, top)
                labelled = {"optimal_t": _profiles("optimal_t", start, end, tf, limits, column, lim)}
                try:
                    labelled["optimal_s"] = _profiles("optimal_s", start, end, tf, limits, column, lim)
                except InfeasibleError:
                    pass                      # the jerk limit does not make tf
                for r in accels:
                    comparator = comparator_limits(lim, optimal, r)
                    for kind in _COMPARED:
                        try:
                            labelled[(kind, r)] = _profiles(kind, start, end, tf, limits, column, comparator)
                        except InfeasibleError:
                            pass
                bound = _bound_pct(params, axis, start, end, tf)
                groups.append((axis, float(fraction), float(ratio), float(tf), float(optimal), accels, bound,
                               labelled))
    peaks_by_group = _simulate_groups(params, [g[0] for g in groups], [g[-1] for g in groups], substeps=substeps)
    for (axis, fraction, ratio, tf, optimal, accels, bound, _), peaks in zip(groups, peaks_by_group, strict=True):
        for r in accels:
            peak = {k: peaks.get((k, r), (math.nan, math.nan))[0] for k in _COMPARED}
            shown = {k: peaks.get((k, r), (math.nan, math.nan))[1] for k in _COMPARED}
            for k in ("optimal_t",) + BEYOND_KINDS:
                peak[k], shown[k] = peaks.get(k, (math.nan, math.nan))
            cases.append(ProtocolCase(
                axis=axis, distance_fraction=fraction, duration_ratio=ratio, accel_ratio=float(r), tf=tf,
                optimal_acceleration=optimal,
                peak_torque_pct={k: peak[k] for k in KINDS + BEYOND_KINDS} | {"bound": bound},
                monitor_peak_torque_pct={k: shown[k] for k in KINDS + BEYOND_KINDS}, at_amax=r == accels[-1]))
    return ProtocolStudy(cases=tuple(cases), s_curve_min_accel_ratio=s_min)


def _bound_pct(params, axis, start, end, tf):
    """The lowest peak torque of any motion of the move in ``tf`` [% of rated]; NaN where none."""
    try:
        return 100.0 * min_peak_torque_path(params, start, end, tf, axes=(axis,),
                                            grid_points=BOUND_GRID_POINTS).peak
    except ValueError:
        return math.nan


def monitor_peak(time_s, torque_pct, *, filter_s=MONITOR_FILTER_S, poll_s=MONITOR_POLL_S):
    """The peak a polled, filtered torque monitor would report.

    Parameters
    ----------
    time_s : array_like, shape (n,)
        Uniformly spaced times [s].
    torque_pct : array_like, shape (n,)
        Instantaneous torque [% of rated].
    filter_s : float
        Time constant of the display's first-order filter [s]; 0 for none.
    poll_s : float
        Polling period [s]; 0 to read every sample.

    Returns
    -------
    float
        Largest polled ``|filtered torque|``, averaged over ten evenly spaced
        poll phases (the monitor's phase relative to the move is unknown)
        [% of rated].
    """
    time_s = np.asarray(time_s, dtype=float)
    torque = np.asarray(torque_pct, dtype=float)
    if time_s.ndim != 1 or time_s.shape != torque.shape or time_s.size < 2:
        raise ValueError(f"time_s and torque_pct must be 1-D of the same length >= 2, got "
                         f"{time_s.shape} and {torque.shape}")
    if not (math.isfinite(filter_s) and filter_s >= 0 and math.isfinite(poll_s) and poll_s >= 0):
        raise ValueError(f"filter_s and poll_s must be finite and >= 0, got {filter_s!r}, {poll_s!r}")
    step = float(time_s[1] - time_s[0])
    if filter_s > 0:
        # first-order lag, exact for an input held over each sample; the display has shown the
        # initial (static) torque for long before the move starts
        decay = math.exp(-step / filter_s)
        shown = lfilter([1.0 - decay], [1.0, -decay], torque, zi=[decay * torque[0]])[0]
    else:
        shown = torque
    every = max(1, round(poll_s / step)) if poll_s > 0 else 1
    phases = np.unique(np.linspace(0, every, _PHASES, endpoint=False).astype(int))
    return float(np.mean([np.max(np.abs(shown[p::every])) for p in phases]))


@dataclass(frozen=True)
class FailureCause:
    """A failing case rerun with one suspected cause removed.

    Attributes
    ----------
    case : ProtocolCase
        The failing case.
    margin_pct : dict of str to float
        Lowest comparator peak minus the optimal T's [points], by variant:
        ``"as simulated"``, ``"inertia setting at the pose"`` (the drive's
        feed-forward inertia set to the move's plant inertia),
        ``"no torque feed-forward"``, and ``"velocity-loop share"`` (the
        peak of the torque minus its feed-forward part, which isolates
        what the velocity loop corrects).  Positive: the ordering holds.
    inertia_ratio : float
        The move's plant inertia over the drive's setting.
    """

    case: ProtocolCase
    margin_pct: dict
    inertia_ratio: float

    @property
    def restored_by(self):
        """The variants under which the optimal T has the lowest peak."""
        return tuple(k for k, v in self.margin_pct.items() if k != "as simulated" and v >= -TIE_PCT)


def _without_torque_feedforward(params, axis):
    k = AXES.index(axis)
    servo = dataclasses.replace(params.axes[k].servo, torque_feedforward=0.0)
    axes = list(params.axes)
    axes[k] = dataclasses.replace(params.axes[k], servo=servo)
    return dataclasses.replace(params, axes=tuple(axes))


def explain_failures(study, params=None, *, limit=None, substeps=_STUDY_SUBSTEPS):
    """Rerun failing cases with each suspected cause removed.

    Parameters
    ----------
    study : ProtocolStudy
        From :func:`protocol_study` with the same ``params``.
    params : RobotParameters, optional
        Default :func:`optaccel.parameters.load_parameters`.
    limit : int, optional
        Explain at most this many failures (the first ones); default all.
    substeps : int
        Simulation points per controller period.

    Returns
    -------
    tuple of FailureCause
    """
    params = load_parameters() if params is None else params
    limits = axis_limits(params)
    failures = study.failures if limit is None else study.failures[:limit]
    setting = [t.inertia_kgm2 for t in drive_tunings(params)]
    labelled, ratios = [], []
    for case in failures:
        column = AXES.index(case.axis)
        start, end_value = _stroke_move(params, case.axis, case.distance_fraction)
        end = start.copy()
        end[column] = end_value
        comparator = comparator_limits(limits[column], case.optimal_acceleration, case.accel_ratio)
        profiles = {"optimal_t": _profiles("optimal_t", start, end, case.tf, limits, column, limits[column])}
        for kind in _COMPARED:
            if math.isfinite(case.peak_torque_pct[kind]):
                profiles[kind] = _profiles(kind, start, end, case.tf, limits, column, comparator)
        labelled.append(profiles)
        # the move's plant inertia (acceleration-weighted, as in the simulation) over the drive's setting
        time = np.linspace(0.0, case.tf, 801)
        q = np.stack([p.sample(time)[0] for p in profiles["optimal_t"]], axis=-1)
        qdd = np.stack([p.sample(time)[2] for p in profiles["optimal_t"]], axis=-1)
        pose = float(plant_inertia(reflected_inertia(params, q)[:, [column]], qdd[:, [column]])[0])
        ratios.append(pose / setting[column])
    without = {axis: _without_torque_feedforward(params, axis) for axis in {c.axis for c in failures}}
    options = dict(settle_s=SETTLE_S, substeps=substeps, histories=False)
    at_pose = _simulate_jobs([(params, labelled[i], (c.axis,), ratios[i]) for i, c in enumerate(failures)],
                             **options)
    no_feedforward = _simulate_jobs([(without[c.axis], labelled[i], (c.axis,), 1.0)
                                     for i, c in enumerate(failures)], **options)
    feedback = _feedback_peaks(params, [c.axis for c in failures], labelled, substeps)
    out = []
    for i, case in enumerate(failures):
        margins = {"as simulated": case.margin_pct,
                   "inertia setting at the pose": _margin({k: v[case.axis] for k, v in at_pose[i].items()}),
                   "no torque feed-forward": _margin({k: v[case.axis] for k, v in no_feedforward[i].items()}),
                   "velocity-loop share": _margin(feedback[i])}
        out.append(FailureCause(case=case, margin_pct=margins, inertia_ratio=ratios[i]))
    return tuple(out)


@shared("failure_causes")
def failure_causes(params=None):
    """The failing cases of :func:`protocol_study` explained.

    :func:`explain_failures` of every failing case.

    Parameters
    ----------
    params : RobotParameters, optional
        Default :func:`optaccel.parameters.load_parameters`; both studies
        use it.

    Returns
    -------
    tuple of FailureCause
        As :func:`explain_failures`; with the default model, computed once
        per book build for the pages that show it
        (:mod:`optaccel.buildcache`).
    """
    if params is None:
        return explain_failures(protocol_study())
    return explain_failures(protocol_study(params), params)


def _feedback_peaks(params, axes, labelled, substeps):
    """Peak of the torque minus its feed-forward part (through the current loop), by label, per move."""
    tunings = drive_tunings(params)
    out = []
    for first in range(0, len(labelled), _CHUNK_GROUPS):
        chunk = range(first, min(first + _CHUNK_GROUPS, len(labelled)))
        jobs = [(params, labelled[g], (axes[g],), 1.0) for g in chunk]
        for g, moves in zip(chunk, _simulate_jobs(jobs, settle_s=SETTLE_S, substeps=substeps), strict=True):
            column = AXES.index(axes[g])
            tuning, ratio = tunings[column], params.axes[column].transmission.ratio
            peaks = {}
            for label, move in moves.items():
                response = move.responses[axes[g]]
                step = float(response.time_s[1] - response.time_s[0])
                profile = move.joint_profiles[column]
                acceleration = profile.sample(np.minimum(response.time_s, profile.duration))[2]
                acceleration = np.where(response.time_s > profile.duration, 0.0, acceleration) * ratio
                feedforward = tuning.torque_feedforward * tuning.inertia_kgm2 * acceleration
                decay = math.exp(-step * tuning.current_bandwidth_rad_s)
                lagged = lfilter([0.0, 1.0 - decay], [1.0, -decay], feedforward)  # the current loop's lag
                peaks[label] = float(np.max(np.abs(response.motor_torque_nm - lagged))) / tuning.rated_torque_nm * 100
            out.append(peaks)
    return out


def protocol_table(params=None):
    """Every protocol choice of the experiments, from the code's constants.

    Parameters
    ----------
    params : RobotParameters, optional
        Default :func:`optaccel.parameters.load_parameters`.

    Returns
    -------
    tuple of (str, str, str)
        ``(choice, value, source or reason)`` rows for the assumptions page.
    """
    params = load_parameters() if params is None else params
    limits = axis_limits(params)
    joints = inverse_kinematics(params, np.array(params.required_points))
    durations = segment_durations(joints, limits, GATE_DURATION_S)
    spare = [d / max(min_time(a, b, vmax=lim.vmax, amax=lim.amax)
                     for a, b, lim in zip(start, end, limits, strict=True))
             for d, start, end in zip(durations, joints[:-1], joints[1:], strict=True)]
    via = via_velocities(joints, durations)
    fig8 = inverse_kinematics(params, FIG8_START_POSE), inverse_kinematics(params, FIG8_END_POSE)
    h = AXES.index("horizontal")
    fig8_shortest = min_time(fig8[0][h], fig8[1][h], vmax=limits[h].vmax, amax=limits[h].amax)
    fig8_a = abs(plan(fig8[0][h], fig8[1][h], FIG8_DURATION_S, vmax=limits[h].vmax, amax=limits[h].amax).a)
    rows = [
        ("vmax of each joint", "rated speed / transmission ratio: "
         + ", ".join(f"{lim.name} {lim.vmax:.4g}" for lim in limits),
         "assumed: the paper gives no joint limits; the rated speed is the drive's continuous limit"),
        ("amax of each joint", "rated torque / (inertia setting x ratio): "
         + ", ".join(f"{lim.name} {lim.amax:.4g}" for lim in limits),
         "assumed: the acceleration at which rated torque drives the nominal inertia"),
        ("S curve's jerk time", f"{JERK_TIME_S:g} s (jmax = amax / {JERK_TIME_S:g} s)",
         "assumed: a common jerk-time setting; the paper gives none"),
        ("traditional T", "full ramps at amax, cruise reduced to make tf",
         "the paper's 'traditional T curve' read as the controller's T curve at its acceleration setting"),
        ("S curve", "Ruckig with minimum_duration = tf at amax and jmax (it lowers the cruise velocity)",
         "assumed: the controller's S curve of the same duration"),
        ("Fig. 8's move", f"tool radius {FIG8_START_POSE[0]:g} -> {FIG8_END_POSE[0]:g} m at z = "
         f"{FIG8_START_POSE[2]:g} m in {FIG8_DURATION_S:g} s: tf = {FIG8_DURATION_S / fig8_shortest:.2f} x "
         f"the shortest; the comparators at amax = {limits[h].amax / fig8_a:.1f} x the optimal |a|",
         "assumed: the paper states a distance and time, not the start point"),
        ("gate move's durations", f"{GATE_DURATION_S:g} s in all, rule \"{DURATION_RULES[0]}\": segments in "
         "proportion to their shortest times: " + ", ".join(f"{d:.3f} s" for d in durations),
         "assumed: equally demanding segments"),
        ("spare time per gate segment", ", ".join(f"{s:.2f} x" for s in spare) + " the shortest",
         "computed from the rule above"),
        ("via velocities", "largest |via velocity|: " + f"{float(np.max(np.abs(via))):.3g}",
         "mean of adjacent segment velocities where they agree in sign, else zero"),
        ("settling time", f"{SETTLE_S:g} s simulated after each move", "assumed: covers the loops' settling"),
        ("sampling", f"controller period {params.controller_period_s * 1e3:g} ms, {SUBSTEPS} points per "
         f"period in the figures, {_STUDY_SUBSTEPS} in the studies", "the paper's 1 ms period"),
        ("torque monitor", f"first-order display filter {MONITOR_FILTER_S * 1e3:g} ms, polled every "
         f"{MONITOR_POLL_S * 1e3:g} ms", "assumed: P0-01 read over RS-485"),
        ("protocol variants", "jerk time x " + ", x ".join(f"{f:g}" for f in FACTORS)
         + "; comparators at " + ", ".join(f"{r:g}" for r in COMPARATOR_ACCEL_RATIOS)
         + " x the optimal |a| (clipped to amax); gate durations " + ", ".join(DURATION_RULES[1:]),
         "the sensitivity chapter reruns Figs. 8 and 10-12 under each (parameter_sensitivity)"),
    ]
    return tuple(rows)


@dataclass(frozen=True)
class TheoremRow:
    """The planner's peak acceleration beside the LP's lowest, for one move.

    Attributes
    ----------
    axis : str
    distance_fraction, duration_ratio : float
        The move, as in :class:`ProtocolCase`.
    plan_acceleration : float
        ``|a|`` of :func:`optaccel.plan`.
    lp_acceleration : float
        Lowest peak ``|acceleration|`` of any piecewise-constant profile of
        the same duration (:func:`optaccel.optimality.lp_min_peak_acceleration`).
    """

    axis: str
    distance_fraction: float
    duration_ratio: float
    plan_acceleration: float
    lp_acceleration: float


def theorem_check(params=None, *, axes=PROTOCOL_AXES, distance_fraction=0.25, duration_ratios=(1.05, 2.0, 4.0),
                  intervals=200):
    """The pure-inertia theorem on the study's moves, checked by the LP.

    Parameters
    ----------
    params : RobotParameters, optional
        Default :func:`optaccel.parameters.load_parameters`.
    axes : sequence of str
        Axes moved, as in :func:`protocol_study`.
    distance_fraction : float
        Distance over the stroke.
    duration_ratios : sequence of float
        ``tf`` over the shortest time.
    intervals : int
        The LP's number of constant-acceleration intervals.

    Returns
    -------
    tuple of TheoremRow
    """
    params = load_parameters() if params is None else params
    limits = axis_limits(params)
    rows = []
    for axis in axes:
        lim = limits[AXES.index(axis)]
        start, end_value = _stroke_move(params, axis, distance_fraction)
        begin = start[AXES.index(axis)]
        shortest = min_time(begin, end_value, vmax=lim.vmax, amax=lim.amax)
        for ratio in duration_ratios:
            tf = ratio * shortest
            rows.append(TheoremRow(axis=axis, distance_fraction=float(distance_fraction),
                                   duration_ratio=float(ratio),
                                   plan_acceleration=abs(plan(begin, end_value, tf, vmax=lim.vmax,
                                                              amax=lim.amax).a),
                                   lp_acceleration=lp_min_peak_acceleration(begin, end_value, tf, vmax=lim.vmax,
                                                                            intervals=intervals)))
    return tuple(rows)


def _cases_by_axis(study):
    return {axis: [c for c in study.compared if c.axis == axis]
            for axis in dict.fromkeys(c.axis for c in study.cases)}


def describe_thresholds(study):
    """Sentences on where the claim fails, computed from the study.

    Parameters
    ----------
    study : ProtocolStudy

    Returns
    -------
    str
    """
    lines = []
    ratios = sorted({c.duration_ratio for c in study.cases})
    for axis, cases in _cases_by_axis(study).items():
        failing = [c for c in cases if c.holds is False]
        if not failing:
            lines.append(f"{axis}: the optimal T has the lowest peak in all {len(cases)} compared cases.")
            continue
        threshold = study.duration_threshold(axis)
        above = [r for r in ratios if r > threshold]
        paper = [c for c in failing if c.at_amax]
        text = (f"{axis}: fails in {len(failing)} of {len(cases)} cases, at duration ratios up to "
                f"{threshold:g}")
        text += (f"; holds in every case from {above[0]:g} x the shortest time on (grid points only)"
                 if above else "; fails up to the longest duration of the grid")
        text += (f"; with the comparators at amax (the paper's protocol) it fails in {len(paper)} cases, "
                 f"up to {study.duration_threshold(axis, at_amax=True):g} x." if paper else
                 "; with the comparators at amax (the paper's protocol) it holds in every case.")
        lines.append(text)
    return "\n".join(lines)


def describe_causes(causes):
    """A table of which change restores the ordering in the failing cases.

    Parameters
    ----------
    causes : sequence of FailureCause
        From :func:`explain_failures`.

    Returns
    -------
    str
        One line per failing case (margins in points of rated torque) and
        a count per change.
    """
    if not causes:
        return "No case fails: nothing to explain."
    names = list(causes[0].margin_pct)
    header = f"{'axis':11s}{'dist':>6s}{'tf/t_min':>9s}{'limit/|a|':>10s}" + "".join(f"{n[:22]:>24s}" for n in names)
    lines = [header]
    for cause in causes:
        case = cause.case
        lines.append(f"{case.axis:11s}{case.distance_fraction:6.2f}{case.duration_ratio:9.2f}{case.accel_ratio:10.2f}"
                     + "".join(f"{cause.margin_pct[n]:24.2f}" for n in names))
    for name in names[1:]:
        restored = sum(name in cause.restored_by for cause in causes)
        lines.append(f"{name}: restores the ordering in {restored} of {len(causes)} failing cases")
    ratios = [cause.inertia_ratio for cause in causes]
    lines.append(f"the moves' plant inertia over the drive's setting: {min(ratios):.2f} to {max(ratios):.2f}")
    return "\n".join(lines)


def describe_monitor(study):
    """How the monitor's peaks compare with the instantaneous ones.

    Parameters
    ----------
    study : ProtocolStudy

    Returns
    -------
    str
    """
    compared = [c for c in study.compared if c.monitor_holds is not None]
    agree = sum(c.holds == c.monitor_holds for c in compared)
    hides = sum(c.holds is False and c.monitor_holds for c in compared)
    invents = sum(c.holds and c.monitor_holds is False for c in compared)
    ratio = [c.monitor_peak_torque_pct[k] / c.peak_torque_pct[k] for c in compared for k in KINDS
             if math.isfinite(c.peak_torque_pct[k]) and c.peak_torque_pct[k] > 0]
    return (f"monitor peak / instantaneous peak: {min(ratio):.2f} to {max(ratio):.2f} over all profiles and cases\n"
            f"the ordering agrees in {agree} of {len(compared)} cases; the monitor shows the optimal T lowest "
            f"where it is not in {hides}, and not lowest where it is in {invents}")


def summary(study, causes=()):
    """The chapter's conclusions, as sentences computed from the study.

    Parameters
    ----------
    study : ProtocolStudy
    causes : sequence of FailureCause, optional
        From :func:`explain_failures`, for the sentence on the causes.

    Returns
    -------
    str
    """
    compared = study.compared
    groups = {}
    for case in compared:
        groups.setdefault((case.axis, case.distance_fraction, case.duration_ratio), []).append(case)
    paper = [c for c in compared if c.at_amax]
    lowest = study.at_smallest_limit
    gaps = [c.margin_pct for c in paper]
    growing = sum(all(b.margin_pct >= a.margin_pct - 1e-6 for a, b in zip(cases, cases[1:], strict=False))
                  for cases in groups.values())
    resolution = study.timing_resolution_pct
    clear = study.clear_failures
    lines = [
        f"Profiles that differ by microseconds differ by up to {resolution:.2f} points of simulated peak torque "
        f"(where a jump falls within a 1 ms controller period); {len(clear)} of the {len(study.failures)} "
        f"failing cases fail by more than that, {sum(c.at_amax for c in clear)} of them at the paper's protocol.",
        f"At the paper's protocol (comparators at amax) the optimal T has the lowest peak in "
        f"{sum(bool(c.holds) for c in paper)} of {len(paper)} moves, by {min(gaps):.1f} to {max(gaps):.1f} points "
        f"of rated torque.",
        f"With the comparators at the smallest limit at which both make tf, it has the lowest peak in "
        f"{sum(bool(c.holds) for c in lowest)} of {len(lowest)} moves, by "
        f"{min(c.margin_pct for c in lowest):.1f} to {max(c.margin_pct for c in lowest):.1f} points.",
        f"Over all {len(compared)} compared cases it has the lowest peak in "
        f"{len(compared) - len(study.failures)}; in {growing} of {len(groups)} moves the margin does not "
        f"shrink as the comparators' limit grows.",
    ]
    moves = [c for c in paper if "optimal_s" in c.peak_torque_pct]
    jerk = [c for c in moves if math.isfinite(c.peak_torque_pct["optimal_s"])]
    if jerk:
        lower = sum(c.peak_torque_pct["optimal_s"] < c.peak_torque_pct["optimal_t"] - TIE_PCT for c in jerk)
        lines.append(f"Beyond the paper, the minimum-acceleration S curve (the S curve's jerk limit) makes tf in "
                     f"{len(jerk)} of {len(moves)} moves and has a lower simulated peak than the optimal T in "
                     f"{lower} of them.")
    bounded = [c for c in paper if math.isfinite(c.peak_torque_pct.get("bound", math.nan))]
    if bounded:
        above = [c.peak_torque_pct["optimal_t"] - c.peak_torque_pct["bound"] for c in bounded]
        lines.append(f"The lowest peak any motion of the move can have (rigid body, ideal tracking) lies "
                     f"{min(above):.1f} to {max(above):.1f} points below the optimal T's simulated peak in the "
                     f"{len(bounded)} moves; the drive's transients make part of that gap, so it bounds the "
                     f"profiles, not the simulation.")
    if causes:
        restored = {name: sum(name in c.restored_by for c in causes) for name in causes[0].margin_pct
                    if name != "as simulated"}
        best = max(restored, key=restored.get)
        lines.append(f"Of the {len(causes)} failing cases, '{best}' restores the ordering in {restored[best]}.")
    return "\n".join(lines)

# experiments.py - the paper's experiments of Sec. 3 (Figs. 8-12) on the simulated robot
"""The experiments of Sec. 3, run on the robot model and its simulated drives.

* :func:`single_axis` -- Fig. 8: the horizontal axis alone, one absolute
  move of the same distance and time under the traditional T, the S and
  the optimal T curve.
* :func:`gate_move` -- Figs. 9-12: the gate-shaped pick-and-place move
  through the four points of Sec. 3.3 in 8 s, all axes together.
* :data:`BEYOND_KINDS`, :func:`optaccel.tradeoffs.beyond_peaks` -- beyond the paper: profiles
  simulated beside the paper's three (``kinds=`` of :func:`single_axis` and
  :func:`gate_move`), the jerk-limited minimum-acceleration S curve
  (:func:`optaccel.plan_s`) with the S curve's jerk limit.

What each profile costs besides its torque peak is in
:mod:`optaccel.tradeoffs`, how the conclusion depends on the model and the
move in :mod:`optaccel.sensitivity` (their names stay importable here).

The joints' limits, the protocol choices (``jerk_time_s``,
``comparator_accel``) and the planning of one joint's move under each
profile are in :mod:`optaccel.limits` (their names stay importable here).

**Simulation** (:mod:`optaccel.servo`): the plan of every joint is sampled
every :data:`SUBSTEPS`-th of the controller period, the load torques come
from :func:`optaccel.dynamics.load_torque` along the plan of all four
joints (so the axes couple), and the drives run on for :data:`SETTLE_S`
after the move; peaks are taken over that whole time.  All profiles and
axes of an experiment -- and, for the sensitivity studies, many
experiments -- run as one batch of :func:`optaccel.servo.simulate_batch`,
each keeping its own time base.

**The gate move's continuous curve** is read as segment-wise planning in
joint space: the four points are the segment ends, each segment gets one
duration shared by every joint and by all three profiles, and each joint
is planned per segment by the profile under test with via velocities from
the usual rule (the mean of the two adjacent segments' mean velocities
where they have the same sign, else zero).  The durations are the
segments' shortest feasible times (:func:`optaccel.planner.min_time` of
their slowest joint) scaled together to the 8 s total, so that every
segment is equally demanding (``duration_rule="shortest-time"``; the
alternatives of :data:`DURATION_RULES` split the time otherwise).  Why this reading: the paper's planner is a
per-axis, per-move profile with boundary velocities, which this applies
unchanged; one profile on a path parameter along the straight lines
through the points would need infinite joint accelerations at the corners
(or corner blending, which misses the via points).  For the gate move the
rule gives zero via velocities everywhere -- each joint rests during a
neighbouring segment (the sliders while the waist turns, the waist while
the sliders lift and lower) -- so the tool stops on each via point.  This
is ``gate_move(reading="segments")``, the default, and what the book's
Figs. 9-12 show.

``gate_move(reading="curve")`` reads the command as **one continuous
curve** instead: the C^2 cubic spline through the four poses in Cartesian
space (centripetal knots, :func:`optaccel.path.spline_path`), the three
profiles applied to its arc length with the whole duration, the path
speed and acceleration limits those that keep every joint within its
``vmax`` and ``amax`` along the curve (:func:`optaccel.path.path_limits`),
the same drives and dynamics.  The tool passes the via points without
stopping.

Every result is a frozen dataclass; nothing here draws
(:mod:`optaccel.figures` does).
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import numpy as np

from optaccel.kinematics import check_strokes, forward_kinematics, inverse_kinematics
from optaccel.limits import JERK_TIME_S, AxisLimits, _check_accel_ratio, axis_limits, plan_profile
from optaccel.parameters import AXES, load_parameters
from optaccel.path import PathJointProfile, passing_times, path_limits, spline_path, tool_speed
from optaccel.planner import InfeasibleError, min_time
from optaccel.profiles import SegmentedProfile
from optaccel.simulation import _simulate

__all__ = [
    "KINDS",
    "BEYOND_KINDS",
    "FIGURE_AXES",
    "SETTLE_S",
    "SUBSTEPS",
    "FIG8_START_POSE",
    "FIG8_END_POSE",
    "FIG8_DURATION_S",
    "GATE_DURATION_S",
    "TIE_PCT",
    "READINGS",
    "CURVE_KNOTS",
    "DURATION_RULES",
    "SegmentedProfile",
    "SingleAxisExperiment",
    "GateExperiment",
    "via_velocities",
    "segment_durations",
    "single_axis",
    "gate_move",
]

#: The three velocity profiles, as keys of :data:`optaccel.figures.STYLE`.
KINDS = ("traditional_t", "s_curve", "optimal_t")

#: Profiles beyond the paper, simulated on request beside :data:`KINDS`: the
#: jerk-limited minimum-acceleration S curve (:func:`optaccel.plan_s`).
BEYOND_KINDS = ("optimal_s",)

#: Axis shown in each figure of the paper.
FIGURE_AXES = {"fig8": "horizontal", "fig10": "waist", "fig11": "horizontal", "fig12": "vertical"}

#: Simulated time after a move, for the command's half-period lag and the loops' settling [s].
SETTLE_S = 0.2

#: Simulation points per controller period (the figures' time resolution, 0.25 ms at 1 ms).
SUBSTEPS = 4

#: Fig. 8's move takes the tool's radius from 1.4 m to 2.1 m at the gate's via height, in 2.5 s.
FIG8_START_POSE = (1.4, 0.0, 0.24, 0.0)
FIG8_END_POSE = (2.1, 0.0, 0.24, 0.0)
FIG8_DURATION_S = 2.5

#: Total duration of the gate move (Sec. 3.3) [s].
GATE_DURATION_S = 8.0

#: A peak counts as the lowest when within this many percentage points of the lowest (rounding).
TIE_PCT = 1e-6

#: Readings of the gate move's continuous-curve command (:func:`gate_move`).
READINGS = ("segments", "curve")

#: Knot spacing of the curve reading (chord-length spacing leaves the vertical stroke on the gate).
CURVE_KNOTS = "centripetal"

#: Rules of :func:`segment_durations`; the first, the default, makes every segment equally demanding.
DURATION_RULES = ("shortest-time", "equal-spare", "equal")


def _check_kinds(kinds):
    """The profile kinds to simulate, as a tuple; ValueError naming a bad one."""
    kinds = tuple(kinds)
    for kind in kinds:
        if kind not in KINDS + BEYOND_KINDS:
            raise ValueError(f"kinds must hold only {KINDS + BEYOND_KINDS}, got {kind!r}")
    if not kinds or len(set(kinds)) != len(kinds):
        raise ValueError(f"kinds must be non-empty and without repeats, got {kinds!r}")
    return kinds


@dataclass(frozen=True)
class SingleAxisExperiment:
    """Fig. 8: one axis moved alone under the three profiles.

    Attributes
    ----------
    axis : str
        The moving axis.
    theta0, thetaf, tf : float
        The joint's move [m or rad, s].
    limits : AxisLimits
    moves : dict of str to MoveResult
        By kind; only ``axis`` is simulated, the others hold still.
    """

    axis: str
    theta0: float
    thetaf: float
    tf: float
    limits: AxisLimits
    moves: dict

    def peak_torque_pct(self):
        """Largest ``|torque %|`` of the axis, by kind."""
        return {kind: move.peak_torque_pct(self.axis) for kind, move in self.moves.items()}


def single_axis(params=None, *, axis="horizontal", start_pose=FIG8_START_POSE, end_pose=FIG8_END_POSE,
                tf=FIG8_DURATION_S, settle_s=SETTLE_S, substeps=SUBSTEPS, inertia_setting=1.0, kinds=KINDS,
                jerk_time_s=JERK_TIME_S, comparator_accel=None):
    """Fig. 8: move one axis alone, same distance and time for each profile.

    Parameters
    ----------
    params : RobotParameters, optional
        Default :func:`optaccel.parameters.load_parameters`.
    axis : str
        The axis that moves: its joint goes from the start to the end
        pose's value; every other joint holds the start pose's.
    start_pose, end_pose : sequence of 4 float
        Tool poses ``(x [m], y [m], z [m], c [rad])``.
    tf : float
        Duration of the move [s].
    settle_s : float
        Time simulated after the move [s].
    substeps : int
        Simulation points per controller period.
    inertia_setting : float
        The drives' inertia setting relative to the identified one
        (:func:`optaccel.servo.drive_tunings`).
    kinds : sequence of str
        The profiles to simulate, from :data:`KINDS` and
        :data:`BEYOND_KINDS`; default the paper's three.
    jerk_time_s : float
        The S curves' jerk time (:func:`optaccel.limits.axis_limits`) [s].
    comparator_accel : float, optional
        The comparators' acceleration limit as a ratio to the optimal T's
        ``|a|``, clipped to ``amax``
        (:func:`optaccel.limits.comparator_limits`); default None, the
        axis's ``amax`` (the paper's protocol).

    Returns
    -------
    SingleAxisExperiment

    Raises
    ------
    InfeasibleError
        When a profile cannot make the move in ``tf``.
    """
    params = load_parameters() if params is None else params
    kinds = _check_kinds(kinds)
    start, end_value, limits = _single_axis_move(params, axis, start_pose, end_pose, jerk_time_s=jerk_time_s)
    return _axis_move(params, axis, start, end_value, tf, limits, settle_s=settle_s, substeps=substeps,
                      inertia_setting=inertia_setting, kinds=kinds, jerk_time_s=jerk_time_s,
                      comparator_accel=_check_accel_ratio(comparator_accel))


def _single_axis_move(params, axis, start_pose, end_pose, *, jerk_time_s=JERK_TIME_S):
    """Start joints, end value and limits of :func:`single_axis`'s move."""
    if axis not in AXES:
        raise ValueError(f"axis must be one of {AXES}, got {axis!r}")
    start = inverse_kinematics(params, start_pose)
    end_value = inverse_kinematics(params, end_pose)[AXES.index(axis)]
    return start, end_value, axis_limits(params, jerk_time_s=jerk_time_s)[AXES.index(axis)]


def _axis_move(params, axis, start, end_value, tf, limits, *, settle_s, substeps, skip_infeasible=False,
               inertia_setting=1.0, kinds=KINDS, jerk_time_s=JERK_TIME_S, comparator_accel=None):
    """One joint from ``start`` to ``end_value`` in ``tf``, the others held; see :func:`single_axis`."""
    profiles = _axis_profiles(params, axis, start, end_value, tf, limits, skip_infeasible=skip_infeasible,
                              kinds=kinds, jerk_time_s=jerk_time_s, comparator_accel=comparator_accel)
    moves = (_simulate(params, profiles, (axis,), settle_s=settle_s, substeps=substeps,
                       inertia_setting=inertia_setting) if profiles else {})
    return SingleAxisExperiment(axis=axis, theta0=float(start[AXES.index(axis)]), thetaf=float(end_value),
                                tf=float(tf), limits=limits, moves=moves)


def _axis_profiles(params, axis, start, end_value, tf, limits, *, skip_infeasible=False, kinds=KINDS,
                   jerk_time_s=JERK_TIME_S, comparator_accel=None):
    """The joint profiles of :func:`_axis_move`, by kind (infeasible kinds left out if skipped)."""
    protocol = dict(jerk_time_s=jerk_time_s, comparator_accel=comparator_accel)
    column = AXES.index(axis)
    end = np.array(start, dtype=float)
    end[column] = end_value
    check_strokes(params, end)
    joint_limits = list(axis_limits(params, jerk_time_s=jerk_time_s))
    joint_limits[column] = limits
    profiles = {}
    for kind in kinds:
        try:
            profiles[kind] = tuple(plan_profile(kind, start[k], end[k], tf, joint_limits[k], **protocol)
                                   for k in range(4))
        except InfeasibleError:
            if not skip_infeasible:
                raise
    return profiles


def via_velocities(joint_points, durations):
    """Joint velocities at the via points: the usual heuristic.

    Parameters
    ----------
    joint_points : array_like, shape (p, 4)
        Joint positions of the path's points.
    durations : array_like, shape (p - 1,)
        Segment durations [s].

    Returns
    -------
    ndarray, shape (p, 4)
        Zero at the first and last point; at a via point the mean of the two
        adjacent segments' mean velocities when they have the same sign, else
        zero (the joint reverses or rests).
    """
    points = np.asarray(joint_points, dtype=float)
    slopes = np.diff(points, axis=0) / np.asarray(durations, dtype=float)[:, None]
    velocities = np.zeros_like(points)
    same = np.sign(slopes[:-1]) * np.sign(slopes[1:]) > 0
    velocities[1:-1] = np.where(same, 0.5 * (slopes[:-1] + slopes[1:]), 0.0)
    return velocities


def segment_durations(joint_points, limits, total_s, *, rule="shortest-time"):
    """Segment durations that sum to ``total_s``, by a rule.

    Parameters
    ----------
    joint_points : array_like, shape (p, 4)
        Joint positions of the path's points.
    limits : sequence of AxisLimits
        Per joint.
    total_s : float
        Sum of the durations [s].
    rule : {"shortest-time", "equal-spare", "equal"}
        With ``m_i`` the largest :func:`optaccel.planner.min_time` of the
        joints in segment ``i`` (rest to rest) and ``n`` the number of
        segments: ``total_s * m_i / sum(m)`` (every segment equally
        demanding, the default); ``m_i + (total_s - sum(m)) / n`` (an
        equal share of the spare time each); ``total_s / n``.

    Returns
    -------
    ndarray, shape (p - 1,)

    Raises
    ------
    ValueError
        When ``total_s`` is shorter than the sum of the shortest times, or
        the rule gives a segment less than its shortest time.
    """
    if rule not in DURATION_RULES:
        raise ValueError(f"rule must be one of {DURATION_RULES}, got {rule!r}")
    points = np.asarray(joint_points, dtype=float)
    shortest = np.array([max(min_time(a, b, vmax=lim.vmax, amax=lim.amax)
                             for a, b, lim in zip(start, end, limits, strict=True))
                         for start, end in itertools.pairwise(points)])
    if total_s < shortest.sum():
        raise ValueError(f"the path needs at least {shortest.sum():.6g} s, got total_s = {total_s!r}")
    if rule == "shortest-time":
        return total_s * shortest / shortest.sum()
    if rule == "equal-spare":
        return shortest + (total_s - shortest.sum()) / shortest.size
    durations = np.full(shortest.size, total_s / shortest.size)
    if np.any(durations < shortest):
        raise ValueError(f"equal durations of {durations[0]:.6g} s are shorter than the longest segment's "
                         f"shortest time {shortest.max():.6g} s")
    return durations


@dataclass(frozen=True)
class GateExperiment:
    """Figs. 9-12: the gate-shaped move, all axes, three profiles.

    Attributes
    ----------
    points : ndarray, shape (p, 4)
        Tool poses of the path ``(x, y, z [m], c [rad])``.
    joint_points : ndarray, shape (p, 4)
        Their joint positions.
    durations_s : ndarray, shape (p - 1,) or (1,)
        Segment durations, the same for all profiles [s]; under the curve
        reading one entry, the whole move.
    via_velocities : ndarray, shape (p, 4)
        Joint velocities at the points (:func:`via_velocities`); NaN under
        the curve reading, where each kind passes the points at its own
        speed (``via_speed_mm_s``).
    moves : dict of str to MoveResult
        By kind; all four axes simulated.
    commanded_path_m, actual_path_m : dict of str to ndarray, shape (n, 3)
        Tool centre point ``(x, y, z)`` of the planned and the simulated
        joints, by kind [m].
    via_point_error_mm : dict of str to ndarray, shape (p,)
        By kind, the distance from each point to the nearest sample of the
        simulated path [mm].
    reading : str
        One of :data:`READINGS`.
    via_times_s : dict of str to ndarray, shape (p,)
        By kind, when the plan passes each point [s].
    via_speed_mm_s : dict of str to ndarray, shape (p,)
        By kind, the planned tool speed at each point [mm/s]: zero at the
        via points of the segment reading (zero via velocities), the path
        profile's speed under the curve reading.
    path : SplinePath or None
        The curve (:func:`optaccel.path.spline_path`); None for segments.
    path_limits : PathLimits or None
        Its speed and acceleration limits; None for segments.
    path_profiles : dict of str to Profile
        By kind, the arc length [m] against time; empty for segments.
    """

    points: np.ndarray
    joint_points: np.ndarray
    durations_s: np.ndarray
    via_velocities: np.ndarray
    moves: dict
    commanded_path_m: dict
    actual_path_m: dict
    via_point_error_mm: dict
    reading: str
    via_times_s: dict
    via_speed_mm_s: dict
    path: object
    path_limits: object
    path_profiles: dict

    @property
    def duration_s(self):
        """Duration of the move [s] (without the settling after it)."""
        return float(np.sum(self.durations_s))

    @property
    def max_via_point_error_mm(self):
        """Largest ``via_point_error_mm`` over points and kinds [mm]."""
        return float(max(np.max(e) for e in self.via_point_error_mm.values()))

    def peak_torque_pct(self, axis):
        """Largest ``|torque %|`` of ``axis``, by kind.

        Parameters
        ----------
        axis : str
            An axis name (:data:`optaccel.parameters.AXES`).
        """
        return {kind: move.peak_torque_pct(axis) for kind, move in self.moves.items()}


def gate_move(params=None, *, points=None, total_s=GATE_DURATION_S, settle_s=SETTLE_S,
              substeps=SUBSTEPS, inertia_setting=1.0, kinds=KINDS, reading="segments",
              jerk_time_s=JERK_TIME_S, comparator_accel=None, duration_rule="shortest-time"):
    """Figs. 9-12: the gate move through the points in ``total_s``.

    Parameters
    ----------
    params : RobotParameters, optional
        Default :func:`optaccel.parameters.load_parameters`.
    points : array_like, shape (p, 4), optional
        Tool poses ``(x, y, z [m], c [rad])``; default
        ``params.required_points``, the gate move of Sec. 3.3.
    total_s : float
        Duration of the whole move [s].
    settle_s : float
        Time simulated after the move [s].
    substeps : int
        Simulation points per controller period.
    inertia_setting : float
        The drives' inertia setting relative to the identified one
        (:func:`optaccel.servo.drive_tunings`).
    kinds : sequence of str
        The profiles to simulate, from :data:`KINDS` and
        :data:`BEYOND_KINDS`; default the paper's three.
    reading : {"segments", "curve"}
        How the continuous-curve command is read (module docstring):
        rest-to-rest segments in joint space, or one C^2 spline through
        the points in Cartesian space with each profile on its arc length.
    jerk_time_s : float
        The S curves' jerk time (:func:`optaccel.limits.axis_limits`;
        under the curve reading, of the path's limits) [s].
    comparator_accel : float, optional
        The comparators' acceleration limit as a ratio to the optimal T's
        ``|a|`` of each joint's segment (of the path under the curve
        reading), clipped to ``amax``
        (:func:`optaccel.limits.comparator_limits`); default None, ``amax``
        (the paper's protocol).
    duration_rule : str
        How the segment reading splits ``total_s`` between the segments:
        ``rule`` of :func:`segment_durations`, one of :data:`DURATION_RULES`.

    Returns
    -------
    GateExperiment
    """
    params = load_parameters() if params is None else params
    plan_ = _gate_plan(params, points, total_s, kinds, reading, jerk_time_s=jerk_time_s,
                       comparator_accel=comparator_accel, duration_rule=duration_rule)
    moves = _simulate(params, plan_.profiles, AXES, settle_s=settle_s, substeps=substeps,
                      inertia_setting=inertia_setting)
    return _gate_experiment(params, plan_, moves)


@dataclass(frozen=True)
class _GatePlan:
    """The gate move planned, not yet simulated (:func:`gate_move`'s parts of a GateExperiment)."""

    points: np.ndarray
    joint_points: np.ndarray
    durations_s: np.ndarray
    via_velocities: np.ndarray
    profiles: dict
    reading: str
    via_times_s: dict
    via_speed_mm_s: dict
    path: object
    path_limits: object
    path_profiles: dict


def _gate_plan(params, points, total_s, kinds, reading, *, jerk_time_s=JERK_TIME_S, comparator_accel=None,
               duration_rule="shortest-time"):
    """Plan every kind of the gate move (:func:`gate_move`'s arguments)."""
    if reading not in READINGS:
        raise ValueError(f"reading must be one of {READINGS}, got {reading!r}")
    protocol = dict(jerk_time_s=jerk_time_s, comparator_accel=_check_accel_ratio(comparator_accel))
    kinds = _check_kinds(kinds)
    points = np.array(params.required_points if points is None else points, dtype=float)
    if points.ndim != 2 or points.shape[1] != 4 or len(points) < 2:
        raise ValueError(f"points must have shape (p, 4) with p >= 2, got {points.shape}")
    joints = _gate_joints(params, points)
    limits = axis_limits(params, jerk_time_s=jerk_time_s)
    if reading == "curve":
        return _gate_curve(params, points, joints, limits, total_s, kinds, protocol)
    durations, velocities, segments = _segment_moves(joints, limits, total_s, rule=duration_rule)
    profiles = {kind: tuple(SegmentedProfile(tuple(plan_profile(kind, limits=limits[k], **segment[k], **protocol)
                                                   for segment in segments))
                            for k in range(4))
                for kind in kinds}
    times = np.concatenate(([0.0], np.cumsum(durations)))
    speed = tool_speed(params, joints, velocities) * 1e3
    return _GatePlan(points, joints, durations, velocities, profiles, "segments",
                     {kind: times for kind in kinds}, {kind: speed for kind in kinds}, None, None, {})


def _gate_joints(params, points):
    """Joint positions of the gate move's tool poses ``points``, shape (p, 4)."""
    joints = inverse_kinematics(params, points)
    # the waist takes the short way between points (atan2 wraps at pi)
    joints[:, 0] = np.unwrap(joints[:, 0])
    joints[:, 3] = points[:, 3] - joints[:, 0]
    return joints


def _segment_moves(joints, limits, total_s, *, rule="shortest-time"):
    """Durations, via velocities and the joint moves of the segment reading.

    The moves are one list per segment of one dict per joint, the keyword
    arguments ``theta0, thetaf, tf, v0, vf`` of
    :func:`optaccel.limits.plan_profile`; ``rule`` as for
    :func:`segment_durations`.
    """
    durations = segment_durations(joints, limits, total_s, rule=rule)
    velocities = via_velocities(joints, durations)
    segments = [[dict(theta0=joints[i, k], thetaf=joints[i + 1, k], tf=durations[i], v0=velocities[i, k],
                      vf=velocities[i + 1, k]) for k in range(joints.shape[1])]
                for i in range(len(durations))]
    return durations, velocities, segments


def _gate_curve(params, points, joints, limits, total_s, kinds, protocol):
    """The curve reading of :func:`gate_move`: one spline, each profile on its arc length."""
    path = spline_path(points, knots=CURVE_KNOTS)
    bounds = path_limits(params, path, limits)
    along = AxisLimits("path", vmax=bounds.vmax, amax=bounds.amax, jmax=bounds.amax / protocol["jerk_time_s"])
    path_profiles = {kind: plan_profile(kind, 0.0, path.length_m, total_s, along, **protocol) for kind in kinds}
    profiles = {kind: tuple(PathJointProfile(params, path, profile, k) for k in range(4))
                for kind, profile in path_profiles.items()}
    times = {kind: passing_times(profile, path.point_arc_length_m) for kind, profile in path_profiles.items()}
    speed = {kind: np.abs(path_profiles[kind].sample(times[kind])[1]) * 1e3 for kind in kinds}
    return _GatePlan(points, joints, np.array([float(total_s)]), np.full_like(joints, np.nan),
                     profiles, "curve", times, speed, path, bounds, path_profiles)


def _gate_experiment(params, plan_, moves):
    """Collect the :class:`GateExperiment` of a planned gate move and its simulated moves."""
    commanded, actual, errors = {}, {}, {}
    for kind, move in moves.items():
        commanded[kind] = forward_kinematics(params, move.planned_joints)[:, :3]
        actual[kind] = forward_kinematics(params, move.actual_joints)[:, :3]
        distance = np.linalg.norm(actual[kind][None, :, :] - plan_.points[:, None, :3], axis=-1)
        errors[kind] = distance.min(axis=1) * 1e3
    return GateExperiment(points=plan_.points, joint_points=plan_.joint_points, durations_s=plan_.durations_s,
                          via_velocities=plan_.via_velocities, moves=moves, commanded_path_m=commanded,
                          actual_path_m=actual, via_point_error_mm=errors, reading=plan_.reading,
                          via_times_s=plan_.via_times_s, via_speed_mm_s=plan_.via_speed_mm_s, path=plan_.path,
                          path_limits=plan_.path_limits, path_profiles=plan_.path_profiles)


#: Names that moved to other modules, where they are documented; the old names keep working.
_MOVED = {name: "sensitivity" for name in ("SensitivityCase", "SensitivityStudy", "INERTIA_SETTING",
                                            "parameter_sensitivity", "move_sensitivity")}
_MOVED.update({name: "tradeoffs" for name in ("ProfileMetrics", "metrics", "beyond_peaks")})
_MOVED["reading_cases"] = "sensitivity"
_MOVED["MoveResult"] = "simulation"
_MOVED["comparator_limits"] = "limits"  # the others of optaccel.limits are imported above


def __getattr__(name):
    # imported on first use: optaccel.sensitivity and optaccel.tradeoffs import this module
    if name in _MOVED:
        import importlib

        return getattr(importlib.import_module(f"optaccel.{_MOVED[name]}"), name)
    raise AttributeError(f"module 'optaccel.experiments' has no attribute {name!r}")

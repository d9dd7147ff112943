# synchronization.py - several axes planned to one duration: time and phase synchronisation
"""Multi-axis planning with the paper's planner: all axes end together.

A controller moves an axis group by giving every axis the same duration;
the paper's planner, which plans a move of *given* duration, is a natural
synchronisation rule.  :func:`plan_axes` offers two:

* ``strategy="time"`` -- every axis gets its own minimum-acceleration
  profile of the common duration (:func:`optaccel.planner.plan`);
* ``strategy="phase"`` -- all axes share one normalised profile ``s(t)``
  from 0 to 1, axis ``k`` moves ``theta0[k] + D[k] * s(t)`` (``D = thetaf
  - theta0``), so the joint path is a straight line.  ``s`` is the
  minimum-acceleration profile of the normalised move whose limits are
  the tightest of the axes', ``min_k vmax[k] / |D[k]|`` and ``min_k
  amax[k] / |D[k]|``: the smallest shared acceleration that keeps every
  axis within its limits.  Boundary velocities must be collinear with
  the displacement (``v0 = s0 * D`` for one ``s0``, likewise ``vf``; the
  axis with the largest ``|D|`` sets ``s0``), else a ``ValueError`` says
  which axis breaks it.

Rest to rest, in the paper's Case A (every axis's triangle stays below its
``vmax``), the two coincide: each minimum-acceleration profile is the
triangle ``a = 4 D / tf**2`` switching at ``tf / 2``, one shape scaled by
``D``.  Where an axis's triangle would pass ``vmax`` it cruises at the limit
and its shape differs from the others' (:func:`shape_deviation`).

:func:`compare_synchronisation` plans a joint move of the robot by both
rules and by Ruckig's own synchronisation (second order: ``max_jerk =
inf``, ``minimum_duration = tf``), and returns each axis's peak
acceleration and peak motor torque at the same duration.

This module holds no single-axis planning (:mod:`optaccel.planner`) and
draws nothing.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from optaccel.planner import InfeasibleError, _check_move, feasible_durations, plan
from optaccel.profiles import TProfile

__all__ = [
    "STRATEGIES",
    "COMPARED",
    "plan_axes",
    "common_duration",
    "shape_deviation",
    "case_a_duration",
    "SynchronisationComparison",
    "compare_synchronisation",
    "random_joint_moves",
    "SynchronisationStudy",
    "synchronisation_study",
]

#: The synchronisation rules of :func:`plan_axes`.
STRATEGIES = ("time", "phase")

#: The rules :func:`compare_synchronisation` compares, in its row order.
COMPARED = ("time", "phase", "ruckig_time", "ruckig_phase")

#: Relative tolerance of the collinearity of boundary velocities under ``"phase"``.
COLLINEAR_RTOL = 1e-9


def _axis_values(name, values, count=None):
    """A per-axis sequence as a list of its entries, or ValueError naming it."""
    if isinstance(values, (str, bytes)) or not hasattr(values, "__len__"):
        raise ValueError(f"{name} must be a sequence with one entry per axis, got {values!r}")
    values = list(values)
    if count is not None and len(values) != count:
        raise ValueError(f"{name} must have one entry per axis ({count}), got {len(values)}")
    if not values:
        raise ValueError(f"{name} must have at least one entry")
    return values


def _check_axes(theta0, thetaf, tf, vmax, amax, v0, vf):
    """Validate the group with the planner's own check; rows of floats per axis."""
    if tf is not None:
        tf = _check_move(0.0, 0.0, tf, 1.0, 1.0, 0.0, 0.0)[2]  # the group's duration: no axis to name
    theta0 = _axis_values("theta0", theta0)
    count = len(theta0)
    thetaf = _axis_values("thetaf", thetaf, count)
    vmax = _axis_values("vmax", vmax, count)
    amax = _axis_values("amax", amax, count)
    v0 = [0.0] * count if v0 is None else _axis_values("v0", v0, count)
    vf = [0.0] * count if vf is None else _axis_values("vf", vf, count)
    rows = []
    for k in range(count):
        try:
            rows.append(_check_move(theta0[k], thetaf[k], 1.0 if tf is None else tf, vmax[k], amax[k],
                                    v0[k], vf[k]))
        except ValueError as error:
            raise ValueError(f"axis {k}: {error}") from None
    return rows


def _first_common(interval_lists, start):
    """Smallest time ``>= start`` inside one interval of every list."""
    time = start
    while True:
        later = time
        for intervals in interval_lists:
            later = max(later, next(lo if lo > later else later for lo, hi in intervals if hi >= later))
        if later == time:
            return time
        time = later


def _normalised_move(rows):
    """The phase-synchronised problem: (limits, boundary velocities) of ``s`` from 0 to 1."""
    moving = [k for k, row in enumerate(rows) if row[1] - row[0] != 0.0]
    if not moving:
        return None
    distances = np.array([rows[k][1] - rows[k][0] for k in moving])
    boundary = []
    for column, name in ((5, "v0"), (6, "vf")):
        velocities = np.array([row[column] for row in rows])
        largest = int(np.argmax(np.abs(distances)))  # the axis of largest move sets the ratio
        ratio = float(velocities[moving[largest]] / distances[largest])
        for k, row in enumerate(rows):
            expected = ratio * (row[1] - row[0])
            if abs(row[column] - expected) > COLLINEAR_RTOL * row[3]:
                raise ValueError(f"strategy 'phase' needs {name} collinear with thetaf - theta0; axis {k} "
                                 f"has {name} = {row[column]!r}, the straight path needs {expected!r}")
        boundary.append(ratio)
    speed = [rows[k][3] / abs(rows[k][1] - rows[k][0]) for k in moving]
    accel = [rows[k][4] / abs(rows[k][1] - rows[k][0]) for k in moving]
    s0, sf = (min(max(b, -min(speed)), min(speed)) for b in boundary)  # rounding only
    return dict(vmax=min(speed), amax=min(accel), v0=s0, vf=sf), (moving[int(np.argmin(speed))],
                                                                   moving[int(np.argmin(accel))])


def common_duration(theta0, thetaf, *, vmax, amax, v0=None, vf=None, strategy="time"):
    """Shortest duration [s] in which every axis can make its move.

    Parameters
    ----------
    theta0, thetaf : sequence of float
        Start and end position of each axis.
    vmax, amax : sequence of float
        Each axis's velocity and acceleration limit, > 0.
    v0, vf : sequence of float, optional
        Each axis's start and end velocity; default all zero.
    strategy : {"time", "phase"}
        The synchronisation rule (module docstring).

    Returns
    -------
    float
        Under ``"time"`` the smallest ``tf`` feasible for every axis: the
        largest :func:`optaccel.planner.min_time` unless it falls in a
        blocked interval of another axis.  Under ``"phase"`` the shortest
        duration of the normalised profile, never less.  0 when no axis
        moves.
    """
    rows = _check_axes(theta0, thetaf, None, vmax, amax, v0, vf)
    return _common_duration(rows, _check_strategy(strategy))


def _check_strategy(strategy):
    if strategy not in STRATEGIES:
        raise ValueError(f"strategy must be one of {STRATEGIES}, got {strategy!r}")
    return strategy


def _common_duration(rows, strategy):
    if strategy == "phase":
        normalised = _normalised_move(rows)
        if normalised is None:
            return 0.0
        return feasible_durations(0.0, 1.0, **normalised[0])[0][0]
    lists = [feasible_durations(t0, t1, vmax=vm, amax=am, v0=a, vf=b) for t0, t1, _, vm, am, a, b in rows]
    return _first_common(lists, 0.0)


def plan_axes(theta0, thetaf, *, vmax, amax, tf=None, v0=None, vf=None, strategy="time"):
    """Profiles of several axes that start and end together.

    Parameters
    ----------
    theta0, thetaf : sequence of float
        Start and end position of each axis (its own units).
    vmax, amax : sequence of float
        Each axis's velocity and acceleration limit, > 0.
    tf : float, optional
        The common duration [s]; default :func:`common_duration`.
    v0, vf : sequence of float, optional
        Each axis's start and end velocity; default all zero.  Under
        ``"phase"`` they must be collinear with ``thetaf - theta0``.
    strategy : {"time", "phase"}
        ``"time"``: each axis's own minimum-acceleration profile of
        duration ``tf``.  ``"phase"``: one normalised minimum-acceleration
        profile scaled by each axis's displacement (straight joint path).

    Returns
    -------
    tuple of TProfile
        One per axis, each of duration ``tf``.  Under ``"phase"`` every
        profile has the shared ``t1, t2`` and ``a = D[k] * a_s`` (``a_s``
        the normalised profile's acceleration); an axis that does not move
        rests (``a = 0``).

    Raises
    ------
    InfeasibleError
        ``tf`` is too short for an axis; the message names the axis and
        the limit, ``min_time`` is :func:`common_duration` and
        ``next_time`` the shortest common duration ``>= tf``.
    ValueError
        Invalid input, naming the argument and the axis; boundary
        velocities not collinear under ``"phase"``; no axis moves and no
        ``tf`` is given.
    """
    strategy = _check_strategy(strategy)
    rows = _check_axes(theta0, thetaf, tf, vmax, amax, v0, vf)
    if tf is None:
        tf = _common_duration(rows, strategy)
        if tf == 0.0:
            raise ValueError("no axis moves: give tf")
    else:
        tf = rows[0][2]
    if strategy == "time":
        return tuple(_plan_axis(k, rows, tf) for k in range(len(rows)))
    return _plan_phase(rows, tf)


def _plan_axis(k, rows, tf):
    theta0, thetaf, _, vmax, amax, v0, vf = rows[k]
    try:
        return plan(theta0, thetaf, tf, vmax=vmax, amax=amax, v0=v0, vf=vf)
    except InfeasibleError as error:
        lists = [feasible_durations(t0, t1, vmax=vm, amax=am, v0=a, vf=b) for t0, t1, _, vm, am, a, b in rows]
        shortest, following = _first_common(lists, 0.0), _first_common(lists, tf)
        raise InfeasibleError(f"axis {k} ({error.limit} limit): {error}; every axis is feasible from "
                              f"{shortest:.9g} s", limit=error.limit, min_time=shortest,
                              next_time=following) from None


def _plan_phase(rows, tf):
    normalised = _normalised_move(rows)
    if normalised is None:
        return tuple(plan(t0, t1, tf, vmax=vm, amax=am) for t0, t1, _, vm, am, _, _ in rows)
    limits, (speed_axis, accel_axis) = normalised
    try:
        shape = plan(0.0, 1.0, tf, **limits)
    except InfeasibleError as error:
        if error.limit == "velocity":
            who = f"axis {speed_axis} limits the shared profile (velocity limit)"
        else:
            who = f"axis {accel_axis} limits the shared profile (acceleration limit)"
            if plan(0.0, 1.0, tf, **(limits | dict(amax=1e300))).case == "trapezoid":
                who += f", cruising at axis {speed_axis}'s velocity limit"
        intervals = feasible_durations(0.0, 1.0, **limits)
        following = next(lo if lo > tf else tf for lo, hi in intervals if hi >= tf)
        raise InfeasibleError(
            f"strategy 'phase' infeasible in tf = {tf:.10g} s: {who}; the shortest phase-synchronised "
            f"tf is {intervals[0][0]:.9g} s",
            limit=error.limit, min_time=intervals[0][0], next_time=following) from None
    profiles = []
    for theta0, thetaf, _, _, _, _, _ in rows:
        distance = thetaf - theta0
        profiles.append(TProfile(theta0, thetaf, tf, distance * shape.v0, distance * shape.vf, shape.t1,
                                 shape.t2, distance * shape.a, distance * shape.vc, shape.case))
    return tuple(profiles)


def shape_deviation(profiles, theta0, thetaf, *, samples=801):
    """Largest difference between the axes' normalised positions.

    Parameters
    ----------
    profiles : sequence of Profile
        One per axis, of one duration.
    theta0, thetaf : sequence of float
        Each axis's start and end position.
    samples : int
        Sample times over the duration.

    Returns
    -------
    float
        ``max |(theta_k(t) - theta0_k) / D_k - (theta_j(t) - theta0_j) / D_j|``
        over the moving axes and the samples: 0 when the joint path is a
        straight line traversed by one shared profile (phase
        synchronisation).  0 also with fewer than two moving axes.
    """
    duration = max(p.duration for p in profiles)
    t = np.linspace(0.0, duration, int(samples))
    shapes = [(p.sample(np.minimum(t, p.duration))[0] - a) / (b - a)
              for p, a, b in zip(profiles, theta0, thetaf, strict=True) if b != a]
    if len(shapes) < 2:
        return 0.0
    shapes = np.array(shapes)
    return float(np.max(shapes.max(axis=0) - shapes.min(axis=0)))


def case_a_duration(theta0, thetaf, *, vmax):
    """Shortest tf from which every rest-to-rest axis is a triangle.

    Parameters
    ----------
    theta0, thetaf : sequence of float
        Start and end position of each axis.
    vmax : sequence of float
        Each axis's velocity limit, > 0.

    Returns
    -------
    float
        ``max_k 2 |D_k| / vmax_k`` [s]: from this duration on (and where
        the accelerations are feasible) each axis's minimum-acceleration
        profile is the triangle ``a = 4 D / tf**2`` peaking at ``2 D / tf
        <= vmax`` -- the paper's Case A -- so time synchronisation gives
        every axis the same normalised shape; below it the axis that sets
        it cruises at ``vmax`` and its shape differs.
    """
    rows = _check_axes(theta0, thetaf, None, vmax, [1.0] * len(vmax), None, None)
    return max(2.0 * abs(row[1] - row[0]) / row[3] for row in rows)


@dataclass(frozen=True)
class SynchronisationComparison:
    """One joint move of the robot under several synchronisation rules.

    Attributes
    ----------
    strategies : tuple of str
        Row labels, :data:`COMPARED`.
    theta0, thetaf : ndarray, shape (4,)
        Start and end joints [rad, m, m, rad].
    tf : float
        The common duration [s].
    peak_velocity : ndarray, shape (4, 4)
        Largest ``|joint velocity|`` [rad/s or m/s]; a row per rule of
        ``strategies``, a column per axis (the same for the arrays below).
    peak_acceleration : ndarray, shape (4, 4)
        Largest ``|joint acceleration|`` [rad/s^2 or m/s^2].
    peak_torque_pct : ndarray, shape (4, 4)
        Largest ``|motor torque|`` of the planned motion, % of rated:
        :func:`optaccel.torque_limit.rigid_peak_torque_pct` (rigid-body
        inverse dynamics with friction, no drive simulation; inside the
        move, refined near each axis's peaks).
    shape_deviation : ndarray, shape (4,)
        :func:`shape_deviation` of each rule's profiles: 0 for a straight
        joint path.
    """

    strategies: tuple
    theta0: np.ndarray
    thetaf: np.ndarray
    tf: float
    peak_velocity: np.ndarray
    peak_acceleration: np.ndarray
    peak_torque_pct: np.ndarray
    shape_deviation: np.ndarray

    def row(self, strategy):
        """Index of ``strategy`` in the arrays' first axis.

        Parameters
        ----------
        strategy : str
            One of :data:`COMPARED`.
        """
        return self.strategies.index(strategy)


def _ruckig_profiles(theta0, thetaf, tf, vmax, amax, synchronization):
    """Ruckig's second-order profiles of duration ``tf``, as :class:`_RuckigAxis` objects."""
    from ruckig import InputParameter, Result, Ruckig, Synchronization, Trajectory

    count = len(theta0)
    inp = InputParameter(count)
    inp.current_position, inp.target_position = list(theta0), list(thetaf)
    inp.current_velocity = inp.current_acceleration = [0.0] * count
    inp.target_velocity = inp.target_acceleration = [0.0] * count
    inp.max_velocity, inp.max_acceleration, inp.max_jerk = list(vmax), list(amax), [math.inf] * count
    inp.synchronization = getattr(Synchronization, synchronization)
    inp.minimum_duration = tf
    trajectory = Trajectory(count)
    result = Ruckig(count).calculate(inp, trajectory)
    if result != Result.Working or abs(trajectory.duration - tf) > 1e-9 * tf:
        raise ValueError(f"Ruckig ({synchronization}) found no profile of duration {tf!r} s: {result}, "
                         f"duration {trajectory.duration!r} s")
    return tuple(_RuckigAxis(trajectory, k) for k in range(count))


class _RuckigAxis:
    """One axis of a Ruckig trajectory with the sampling part of the Profile interface."""

    def __init__(self, trajectory, k):
        self._trajectory, self._k = trajectory, k
        self.duration = trajectory.duration
        profile = trajectory.profiles[0][k]
        # a and v hold the state at each phase's start (one entry more than t);
        # with infinite jerk the velocity is extreme at a phase boundary
        self.peak_velocity = max(abs(v) for v in profile.v)
        self.peak_acceleration = max((abs(a) for a, t in zip(profile.a, profile.t, strict=False) if t > 0.0),
                                     default=0.0)

    def sample(self, t):
        states = [self._trajectory.at_time(float(x)) for x in np.ravel(t)]
        return tuple(np.array([s[i][self._k] for s in states]).reshape(np.shape(t)) for i in range(3))


def compare_synchronisation(theta0, thetaf, tf=None, *, params=None, limits=None, samples=801):
    """Peak acceleration and torque per axis under each synchronisation rule.

    Parameters
    ----------
    theta0, thetaf : array_like, shape (4,)
        Start and end joints of the robot [rad, m, m, rad], rest to rest.
    tf : float, optional
        The common duration [s]; default the phase rule's
        :func:`common_duration` (the longest of the rules' shortest).
    params : RobotParameters, optional
        Default :func:`optaccel.parameters.load_parameters`.
    limits : sequence of AxisLimits, optional
        Default :func:`optaccel.limits.axis_limits` of ``params``.
    samples : int
        Sets the torque's time step, ``tf / (samples - 1)``
        (:func:`optaccel.torque_limit.rigid_peak_torque_pct`).

    Returns
    -------
    SynchronisationComparison
        Rows :data:`COMPARED`: :func:`plan_axes` ``"time"`` and
        ``"phase"``, and Ruckig's ``Synchronization.Time`` and ``.Phase``
        (full acceleration, velocity reduced to end at ``tf``).
    """
    from optaccel.limits import axis_limits
    from optaccel.parameters import AXES, load_parameters
    from optaccel.torque_limit import rigid_peak_torque_pct

    params = load_parameters() if params is None else params
    limits = axis_limits(params) if limits is None else limits
    vmax, amax = [lim.vmax for lim in limits], [lim.amax for lim in limits]
    theta0 = np.asarray(theta0, dtype=float)
    thetaf = np.asarray(thetaf, dtype=float)
    if theta0.shape != (4,) or thetaf.shape != (4,):
        raise ValueError(f"theta0 and thetaf must have shape (4,), got {theta0.shape} and {thetaf.shape}")
    bounds = dict(vmax=vmax, amax=amax)
    if tf is None:
        tf = common_duration(theta0, thetaf, **bounds, strategy="phase")
    plans = {strategy: plan_axes(theta0, thetaf, tf=tf, **bounds, strategy=strategy) for strategy in STRATEGIES}
    for name in ("Time", "Phase"):
        plans[f"ruckig_{name.lower()}"] = _ruckig_profiles(theta0, thetaf, tf, vmax, amax, name)
    step = tf / (int(samples) - 1)
    speed, accel, torque, deviation = [], [], [], []
    for strategy in COMPARED:
        profiles = plans[strategy]
        speed.append([p.peak_velocity for p in profiles])
        accel.append([p.peak_acceleration for p in profiles])
        torque.append([rigid_peak_torque_pct(profiles, axis, params, step_s=step) for axis in AXES])
        deviation.append(shape_deviation(profiles, theta0, thetaf, samples=samples))
    return SynchronisationComparison(strategies=COMPARED, theta0=theta0, thetaf=thetaf, tf=float(tf),
                                     peak_velocity=np.array(speed), peak_acceleration=np.array(accel),
                                     peak_torque_pct=np.array(torque),
                                     shape_deviation=np.array(deviation))


def random_joint_moves(params, rng, count):
    """Seeded random rest-to-rest joint moves within the strokes.

    Parameters
    ----------
    params : RobotParameters
    rng : numpy.random.Generator
        Seeded source of randomness.
    count : int
        Number of moves.

    Returns
    -------
    theta0, thetaf : ndarray, shape (count, 4)
        Start and end joints, each uniform over the strokes (the rotary
        joints' limited to ``[-pi, pi]``).
    """
    low = np.array([max(axis.stroke_min, -math.pi) for axis in params.axes])
    high = np.array([min(axis.stroke_max, math.pi) for axis in params.axes])
    return rng.uniform(low, high, (count, 4)), rng.uniform(low, high, (count, 4))


@dataclass(frozen=True)
class SynchronisationStudy:
    """Many joint moves compared under each synchronisation rule.

    Attributes
    ----------
    comparisons : tuple of SynchronisationComparison
    """

    comparisons: tuple

    @property
    def strategies(self):
        """Row labels, :data:`COMPARED`."""
        return COMPARED

    def _stack(self, name):
        return np.array([getattr(c, name) for c in self.comparisons])

    def lowest_fraction(self, quantity="peak_torque_pct"):
        """Share of the moves where each rule has an axis's lowest peak.

        Parameters
        ----------
        quantity : {"peak_torque_pct", "peak_acceleration", "peak_velocity"}
            Which peak.

        Returns
        -------
        ndarray, shape (4, 4)
            Ties count for every rule within ``1e-9`` relative (plus
            :data:`optaccel.experiments.TIE_PCT` for torque).
        """
        from optaccel.experiments import TIE_PCT

        values = self._stack(quantity)
        lowest = values.min(axis=1, keepdims=True)
        slack = 1e-9 * np.abs(lowest) + (TIE_PCT if quantity == "peak_torque_pct" else 0.0)
        return np.mean(values <= lowest + slack, axis=0)

    def ratio_quantile(self, quantity="peak_torque_pct", q=0.5):
        """Quantile over the moves of each rule's peak over time's.

        Parameters
        ----------
        quantity : {"peak_torque_pct", "peak_acceleration", "peak_velocity"}
            Which peak.
        q : float
            The quantile, 0 the smallest ratio, 0.5 the median, 1 the largest.

        Returns
        -------
        ndarray, shape (4, 4)
        """
        values = self._stack(quantity)
        return np.quantile(values / values[:, :1, :], q, axis=0)

    def straight_fraction(self, tolerance=1e-9):
        """Share of the moves each rule makes on a straight joint path.

        Parameters
        ----------
        tolerance : float
            Largest :func:`shape_deviation` that counts as straight.

        Returns
        -------
        ndarray, shape (4,)
        """
        return np.mean(self._stack("shape_deviation") <= tolerance, axis=0)


def synchronisation_study(count, *, seed=0, params=None, slack=(1.0, 2.0), samples=401):
    """Seeded random robot moves under each synchronisation rule.

    Parameters
    ----------
    count : int
        Number of moves (:func:`random_joint_moves`).
    seed : int
        Seed of :func:`numpy.random.default_rng`.
    params : RobotParameters, optional
        Default :func:`optaccel.parameters.load_parameters`.
    slack : (float, float)
        Each move's duration is the phase rule's :func:`common_duration`
        times a factor uniform on this range.
    samples : int
        Sample times per move for the torque.

    Returns
    -------
    SynchronisationStudy
    """
    from optaccel.limits import axis_limits
    from optaccel.parameters import load_parameters

    params = load_parameters() if params is None else params
    limits = axis_limits(params)
    bounds = dict(vmax=[lim.vmax for lim in limits], amax=[lim.amax for lim in limits])
    rng = np.random.default_rng(seed)
    starts, ends = random_joint_moves(params, rng, count)
    factors = rng.uniform(*slack, count)
    return SynchronisationStudy(tuple(
        compare_synchronisation(a, b, factor * common_duration(a, b, **bounds, strategy="phase"),
                                params=params, limits=limits, samples=samples)
        for a, b, factor in zip(starts, ends, factors, strict=True)))

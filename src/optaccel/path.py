# path.py - a continuous tool curve through type-value points, and the joints that follow it
"""The gate move read as one continuous curve: a C^2 spline in Cartesian space.

The paper's controller command (``MC_ContinuousCurve``) takes four
*type-value points* -- points a fitted curve passes through.  This module
fits that curve and moves the robot along it:

* :func:`spline_path` -- a C^2 cubic spline through the tool poses ``(x, y,
  z, c)``, natural end conditions, knots spaced by the chords between the
  points raised to an exponent (:data:`KNOTS`: chord length 1, centripetal
  1/2, uniform 0).  The curve is parametrised by its **arc length**, so a
  velocity profile on the path parameter is the tool's speed along the
  curve [m/s];
* :func:`path_limits` -- the largest path speed and acceleration for which
  every joint stays within its ``vmax`` and ``amax`` everywhere along the
  curve, from the curve's derivatives (the rule is in its docstring);
* :class:`PathJointProfile` -- one joint of the robot moved along the
  curve by a path profile, with the :class:`optaccel.profiles.Profile`
  interface, so the experiments simulate it as any joint profile;
* :func:`tool_speed` and :func:`passing_times` -- the tool's speed from
  joint states, and when a path profile reaches given arc lengths.

Why Cartesian: the command's points are tool poses, and a type-value-point
curve is a curve of the tool; a joint-space spline would depend on how
radians and metres are weighed against each other.  The knot spacing is
an argument because the textbook chord-length spacing overshoots: between
the gate's via points, which are far apart and level, its curve rises
high above them (for the packaged robot beyond the vertical slider's
stroke); centripetal spacing is the usual remedy.

This module holds no velocity profile (:mod:`optaccel.planner`,
:mod:`optaccel.comparators`) and no simulation (:mod:`optaccel.experiments`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from optaccel.kinematics import check_strokes, joint_trajectory, pantograph_gains

__all__ = [
    "KNOTS",
    "SplinePath",
    "PathLimits",
    "PathJointProfile",
    "spline_path",
    "path_limits",
    "tool_speed",
    "passing_times",
]

#: Knot spacing of :func:`spline_path`: exponent of the chord length.
KNOTS = {"chord": 1.0, "centripetal": 0.5, "uniform": 0.0}

#: Cells of the arc-length table per knot interval (4-point Gauss-Legendre in each).
TABLE_CELLS = 512

#: Samples along the curve on which :func:`path_limits` takes its maxima.
LIMIT_SAMPLES = 8001

#: Samples over the duration on which :class:`PathJointProfile` takes its peaks.
PEAK_SAMPLES = 4001

_GAUSS_NODES, _GAUSS_WEIGHTS = np.polynomial.legendre.leggauss(4)


@dataclass(frozen=True, eq=False)
class SplinePath:
    """A C^2 cubic spline through tool poses, by arc length.

    Built by :func:`spline_path`.

    Attributes
    ----------
    points : ndarray, shape (p, 4)
        The type-value points ``(x, y, z [m], c [rad])``.
    knots : str
        The knot spacing, a key of :data:`KNOTS`.
    point_arc_length_m : ndarray, shape (p,)
        Arc length of the curve at each point [m]; the last is its length.
    """

    points: np.ndarray
    knots: str
    point_arc_length_m: np.ndarray
    _spline: object
    _table_u: np.ndarray
    _table_s: np.ndarray

    @property
    def length_m(self):
        """Arc length of the whole curve [m]."""
        return float(self.point_arc_length_m[-1])

    def _speed(self, u):
        return np.linalg.norm(self._spline(u, 1)[..., :3], axis=-1)

    def _parameter(self, s):
        """Spline parameter at arc lengths ``s``: table, then Newton on the exact length."""
        s = np.clip(np.asarray(s, dtype=float), 0.0, self.length_m)
        cell = np.clip(np.searchsorted(self._table_s, s, side="right") - 1, 0, self._table_s.size - 2)
        u0, s0 = self._table_u[cell], self._table_s[cell]
        width = self._table_u[cell + 1] - u0
        u = u0 + width * (s - s0) / (self._table_s[cell + 1] - s0)
        for _ in range(3):
            half = 0.5 * (u - u0)
            nodes = (u0 + half)[..., None] + half[..., None] * _GAUSS_NODES
            covered = s0 + half * (self._speed(nodes) @ _GAUSS_WEIGHTS)
            u = np.clip(u - (covered - s) / self._speed(u), u0, u0 + width)
        return u

    def pose(self, s):
        """Tool pose, and its first two derivatives by arc length.

        Parameters
        ----------
        s : array_like
            Arc lengths in ``[0, length_m]`` [m].

        Returns
        -------
        pose, pose_s, pose_ss : ndarray, shape (..., 4)
            ``(x, y, z, c)``, ``d/ds`` (a unit vector in ``x, y, z``) and
            ``d^2/ds^2`` [1/m for the position part].
        """
        u = self._parameter(s)
        first, second = self._spline(u, 1), self._spline(u, 2)
        speed = np.linalg.norm(first[..., :3], axis=-1)[..., None]
        pose_s = first / speed
        # d/ds = (1/|P'|) d/du, so P_ss = (P'' - P_s (P_s . P''_xyz)) / |P'|^2
        along = np.sum(pose_s[..., :3] * second[..., :3], axis=-1)[..., None]
        return self._spline(u), pose_s, (second - pose_s * along) / speed ** 2

    def joints(self, params, s, speed=1.0, acceleration=0.0):
        """Joint positions, velocities and accelerations along the curve.

        Parameters
        ----------
        params : RobotParameters
        s : array_like
            Arc lengths [m].
        speed, acceleration : array_like
            Path speed ``ds/dt`` [m/s] and acceleration [m/s^2], broadcast
            with ``s``; with the defaults the result is ``q, dq/ds,
            d^2q/ds^2``.

        Returns
        -------
        q, qd, qdd : ndarray, shape (..., 4)
            As for :func:`optaccel.kinematics.joint_trajectory`.
        """
        pose, pose_s, pose_ss = self.pose(s)
        speed = np.asarray(speed, dtype=float)[..., None]
        acceleration = np.asarray(acceleration, dtype=float)[..., None]
        return joint_trajectory(params, pose, pose_s * speed, pose_ss * speed ** 2 + pose_s * acceleration)


def spline_path(points, *, knots="centripetal"):
    """The C^2 cubic spline through tool poses, natural end conditions.

    Parameters
    ----------
    points : array_like, shape (p, 4)
        Tool poses ``(x, y, z [m], c [rad])``, p >= 2, consecutive
        positions distinct.
    knots : str
        Knot spacing, a key of :data:`KNOTS`: the spline parameter grows
        by ``chord ** exponent`` from point to point.

    Returns
    -------
    SplinePath
    """
    from scipy.interpolate import CubicSpline

    points = np.array(points, dtype=float)
    if points.ndim != 2 or points.shape[1] != 4 or len(points) < 2 or not np.all(np.isfinite(points)):
        raise ValueError(f"points must be finite with shape (p, 4), p >= 2, got shape {points.shape}")
    if knots not in KNOTS:
        raise ValueError(f"knots must be one of {tuple(KNOTS)}, got {knots!r}")
    chords = np.linalg.norm(np.diff(points[:, :3], axis=0), axis=1)
    if not np.all(chords > 0.0):
        raise ValueError(f"points must have distinct consecutive positions; chord {int(np.argmin(chords))} is 0")
    parameter = np.concatenate(([0.0], np.cumsum(chords ** KNOTS[knots])))
    spline = CubicSpline(parameter, points, axis=0, bc_type="natural")
    # cumulative arc length on a fine table, 4-point Gauss-Legendre per cell
    cells = np.concatenate([np.linspace(a, b, TABLE_CELLS + 1)[:-1] for a, b in zip(parameter[:-1], parameter[1:],
                                                                                   strict=True)]
                           + [parameter[-1:]])
    half = 0.5 * np.diff(cells)
    nodes = (cells[:-1] + half)[:, None] + half[:, None] * _GAUSS_NODES
    speed = np.linalg.norm(spline(nodes, 1)[..., :3], axis=-1)
    if not np.all(speed > 0.0):
        raise ValueError("the spline through the points has a cusp (zero speed); move the points")
    table_s = np.concatenate(([0.0], np.cumsum(half * (speed @ _GAUSS_WEIGHTS))))
    at_points = table_s[::TABLE_CELLS]
    return SplinePath(points=points, knots=knots, point_arc_length_m=at_points, _spline=spline,
                      _table_u=cells, _table_s=table_s)


@dataclass(frozen=True)
class PathLimits:
    """Path speed and acceleration that keep every joint in its limits.

    Attributes
    ----------
    vmax : float
        Largest path (tool) speed [m/s].
    amax : float
        Largest path acceleration [m/s^2].
    velocity_axis, acceleration_axis : str
        The joints that set them.
    centripetal_bound : bool
        Whether ``vmax`` was lowered from the joints' velocity limits so
        that the curvature term takes at most half a joint's ``amax``.
    """

    vmax: float
    amax: float
    velocity_axis: str
    acceleration_axis: str
    centripetal_bound: bool


def path_limits(params, path, limits, *, samples=LIMIT_SAMPLES):
    """Largest path speed and acceleration within every joint's limits.

    Along the curve ``qd = q_s ds/dt`` and ``qdd = q_ss (ds/dt)^2 + q_s
    d^2s/dt^2`` (``q_s, q_ss`` the joints' derivatives by arc length).  So

    * ``vmax = min_k vmax_k / max_s |q_k,s|``, lowered if needed to
      ``sqrt(min_k amax_k / (2 max_s |q_k,ss|))`` so that the curvature term
      takes at most half of a joint's acceleration limit;
    * ``amax = min_k min_s (amax_k - |q_k,ss| vmax**2) / |q_k,s|``,

    and any path motion with ``|ds/dt| <= vmax`` and ``|d^2s/dt^2| <= amax``
    keeps ``|qd_k| <= vmax_k`` and ``|qdd_k| <= amax_k`` everywhere.  The
    maxima are taken on ``samples`` arc lengths, the points included.

    Parameters
    ----------
    params : RobotParameters
    path : SplinePath
    limits : sequence of AxisLimits
        Per joint, order of :data:`optaccel.parameters.AXES`.
    samples : int
        Arc lengths sampled.

    Returns
    -------
    PathLimits

    Raises
    ------
    ValueError
        When the curve leaves a joint's stroke, or crosses the waist's
        stroke end at ``+-pi``.
    """
    s = np.union1d(np.linspace(0.0, path.length_m, int(samples)), path.point_arc_length_m)
    q, q_s, q_ss = path.joints(params, s)
    check_strokes(params, q)
    if np.any(np.abs(np.diff(q[:, 0])) > math.pi):
        raise ValueError("the curve crosses the waist's stroke end at +-pi (the negative x half-plane)")
    vmax = np.array([lim.vmax for lim in limits])
    amax = np.array([lim.amax for lim in limits])
    slope, bend = np.max(np.abs(q_s), axis=0), np.max(np.abs(q_ss), axis=0)
    with np.errstate(divide="ignore"):
        speed_by_axis = vmax / slope
        bend_by_axis = np.sqrt(0.5 * amax / bend)
        speed = float(min(speed_by_axis.min(), bend_by_axis.min()))
        accel_by_axis = np.min(np.where(np.abs(q_s) > 0.0, (amax - np.abs(q_ss) * speed ** 2)
                                        / np.abs(q_s), np.inf), axis=0)
    names = [lim.name for lim in limits]
    centripetal = bool(bend_by_axis.min() < speed_by_axis.min())
    velocity_axis = names[int(np.argmin(bend_by_axis if centripetal else speed_by_axis))]
    return PathLimits(vmax=speed, amax=float(accel_by_axis.min()), velocity_axis=velocity_axis,
                      acceleration_axis=names[int(np.argmin(accel_by_axis))], centripetal_bound=centripetal)


@dataclass(frozen=True, eq=False)
class PathJointProfile:
    """One joint of the robot moved along a curve by a path profile.

    Offers the :class:`optaccel.profiles.Profile` interface; the peaks are
    taken on ``PEAK_SAMPLES`` (4001) times, except that ``peak_jerk`` is
    infinite when the path profile's acceleration jumps (a T profile) and
    the joint moves.

    Attributes
    ----------
    params : RobotParameters
    path : SplinePath
    profile : Profile
        The path's arc length [m] against time, from 0 to ``path.length_m``.
    axis : int
        Joint index, order of :data:`optaccel.parameters.AXES`.
    """

    params: object
    path: SplinePath
    profile: object
    axis: int

    @property
    def duration(self):
        """Duration [s], the path profile's."""
        return self.profile.duration

    def sample(self, t):
        """Joint position, velocity and acceleration at times ``t``.

        Parameters
        ----------
        t : array_like
            Times in ``[0, duration]`` [s].

        Returns
        -------
        position, velocity, acceleration : ndarray
            Each of the shape of ``t``.
        """
        s, speed, acceleration = self.profile.sample(t)
        q, qd, qdd = self.path.joints(self.params, s, speed, acceleration)
        return q[..., self.axis], qd[..., self.axis], qdd[..., self.axis]

    def _grid(self):
        t = np.linspace(0.0, self.duration, PEAK_SAMPLES)
        return t, self.sample(t)

    @property
    def peak_velocity(self):
        """Largest ``|velocity|`` on the sample grid."""
        return float(np.max(np.abs(self._grid()[1][1])))

    @property
    def peak_acceleration(self):
        """Largest ``|acceleration|`` on the sample grid."""
        return float(np.max(np.abs(self._grid()[1][2])))

    @property
    def peak_jerk(self):
        """Largest ``|jerk|``: infinite under a T path profile.

        Under an S curve on the path, the largest finite difference of the
        acceleration on the sample grid.
        """
        t, (position, _, acceleration) = self._grid()
        if np.ptp(position) == 0.0:
            return 0.0
        if math.isinf(self.profile.peak_jerk):
            return math.inf
        return float(np.max(np.abs(np.diff(acceleration)) / np.diff(t)))


def tool_speed(params, q, qd):
    """Speed of the tool centre point from joint positions and velocities.

    Parameters
    ----------
    params : RobotParameters
    q, qd : array_like, shape (..., 4)
        Joint positions and velocities.

    Returns
    -------
    ndarray, shape (...)
        ``sqrt(r_dot**2 + (r theta_dot)**2 + z_dot**2)`` [m/s] with the
        tool's radius ``r`` and height ``z`` from the pantograph gains.
    """
    q, qd = np.broadcast_arrays(np.asarray(q, dtype=float), np.asarray(qd, dtype=float))
    radial_gain, vertical_gain = pantograph_gains(params)
    radius = radial_gain * q[..., 2]
    return np.sqrt((radial_gain * qd[..., 2]) ** 2 + (radius * qd[..., 0]) ** 2 + (vertical_gain * qd[..., 1]) ** 2)


def passing_times(profile, positions):
    """Times at which a non-decreasing profile reaches ``positions``.

    Parameters
    ----------
    profile : Profile
        Position non-decreasing in time (a forward rest-to-rest move).
    positions : array_like
        Positions between the profile's start and end.

    Returns
    -------
    ndarray
        The first time each position is reached [s], by bisection to the
        resolution of double precision; exactly 0 and the duration at the
        profile's start and end position (within ``1e-12`` of the
        distance, the rounding of a sampled end position).
    """
    positions = np.asarray(positions, dtype=float)
    start, end = profile.sample(np.array([0.0, profile.duration]))[0]
    slack = 1e-12 * abs(end - start)
    start, end = start + slack, end - slack
    low, high = np.zeros_like(positions), np.full_like(positions, profile.duration)
    for _ in range(80):
        middle = 0.5 * (low + high)
        before = profile.sample(middle)[0] < positions
        low, high = np.where(before, middle, low), np.where(before, high, middle)
    return np.where(positions <= start, 0.0, np.where(positions >= end, profile.duration, high))

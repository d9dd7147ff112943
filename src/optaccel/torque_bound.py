# torque_bound.py - the lowest peak torque any motion of a given duration can have
"""The minimum achievable peak torque of a move of fixed duration.

* :func:`min_peak_torque` -- one joint whose torque is ``inertia(q) q'' +
  load(q, q')``: the smallest ``max |torque|`` over all motions from
  ``(theta0, v0)`` to ``(thetaf, vf)`` in exactly ``tf`` within ``|q'| <=
  vmax``, and a motion that attains it.
* :func:`min_peak_torque_path` -- the robot's joints along one straight
  joint-space path with a shared path parameter (the segments of the gate
  move): the smallest ``max_k |torque_k| / rated_k`` over the chosen axes,
  with the rigid-body model of :mod:`optaccel.dynamics` (transmission
  efficiency, friction, rotor inertia, velocity terms).

**Method.**  Time scaling along the path parameter ``s`` in ``[0, 1]``
(for one joint ``q = theta0 + s (thetaf - theta0)``): with ``b = s'^2``,
``s'' = db/ds / 2`` and every torque is a function of ``(s, b, s'')``
monotone in ``s''``, so at each state the admissible accelerations under
a torque bound ``T`` form an interval.  On :data:`GRID_POINTS` intervals
of ``s`` the motion has one constant acceleration per interval, admissible
at both of the interval's ends.  For a given ``T`` the fastest such motion
is the lower envelope of the maximum-acceleration curve from the start
and the maximum-deceleration curve from the end (velocity caps included);
its duration (exact for piecewise-constant acceleration) decreases with
``T``, and the bound is the ``T`` at which it equals ``tf`` (Brent's
method on ``log T``, relative tolerance :data:`TORQUE_RTOL`).  That
fastest motion, which then lasts exactly ``tf``, attains it.

When even the slowest admissible motion (brake from the start, accelerate
into the end) arrives before ``tf``, the joint would do better to pass
``thetaf`` and come back; such moves, and moves whose ``v0`` or ``vf``
points away from ``thetaf``, are refused with :class:`ValueError`: only
motions along the path in one direction are searched.  Where the fastest
motion at the bound is shorter than ``tf`` (the bound is a holding torque
that no speed lowers), the returned motion blends it with the slowest one
(``b = w b_fast + (1 - w) b_slow``; admissible when the torque is linear
in ``(s'', b)``) to last exactly ``tf``.

**Accuracy.**  ``peak`` is the peak torque of the returned motion at the
grid nodes, so it is achievable; it exceeds the infimum over all motions
by a discretisation error of first order in ``1 / GRID_POINTS``: a few
tenths of a percent at the default grid on the tests' and the robot's
moves (0.2 % for Fig. 8's at 400 intervals, 0.3 % at 200; the tests show
the convergence).  Where the switch from accelerating to
braking falls inside an interval the error is about ``1e-5`` relative
even for a constant inertia and load.  Between nodes the motion's torque
stays within the grid's resolution of ``peak``.

This module plans no paper profile (:mod:`optaccel.planner`,
:mod:`optaccel.comparators`) and runs no experiment
(:mod:`optaccel.experiments` evaluates the bound for Figs. 8 and 10-12).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from optaccel.profiles import _sample_times

__all__ = [
    "GRID_POINTS",
    "TORQUE_RTOL",
    "TorqueBound",
    "PiecewiseAccelerationProfile",
    "min_peak_torque",
    "min_peak_torque_path",
]

#: Grid intervals along the path of the time-scaling integration.
GRID_POINTS = 400

#: Relative tolerance of the root search on the torque bound.
TORQUE_RTOL = 1e-9

# fixed-point iterations for the rate at an interval's end
_END_ITERATIONS = 1

# an infeasible torque bound counts as this log-duration ratio in the root search
_TOO_SLOW = 50.0


@dataclass(frozen=True, eq=False)
class PiecewiseAccelerationProfile:
    """A motion of piecewise-constant acceleration (the bound's motion).

    Offers the :class:`optaccel.profiles.Profile` interface.

    Attributes
    ----------
    theta0, thetaf, tf, v0, vf : float
        Boundary positions, duration [s] and boundary velocities.
    phase_durations : ndarray, shape (p,)
        Duration of each piece [s]; they sum to ``tf``.
    phase_positions, phase_velocities : ndarray, shape (pieces + 1,)
        Position and velocity at the start of each piece (and the end).
    phase_accelerations : ndarray, shape (p,)
        Acceleration of each piece.
    """

    theta0: float
    thetaf: float
    tf: float
    v0: float
    vf: float
    phase_durations: np.ndarray
    phase_positions: np.ndarray
    phase_velocities: np.ndarray
    phase_accelerations: np.ndarray

    @property
    def duration(self):
        """Duration of the move [s] (``tf``)."""
        return self.tf

    @property
    def peak_velocity(self):
        """Largest ``|velocity|`` (reached at a piece boundary)."""
        return float(np.max(np.abs(self.phase_velocities)))

    @property
    def peak_acceleration(self):
        """Largest ``|acceleration|`` over the move."""
        return float(np.max(np.abs(self.phase_accelerations)))

    @property
    def peak_jerk(self):
        """Infinite where the acceleration jumps, else zero."""
        a = self.phase_accelerations
        return math.inf if np.any(a[1:] != a[:-1]) else 0.0

    def sample(self, t):
        """Position, velocity and acceleration at times ``t`` [s].

        Parameters
        ----------
        t : array_like
            Times in ``[0, tf]``; others raise :class:`ValueError`.

        Returns
        -------
        position, velocity, acceleration : ndarray
            Each of the shape of ``t``.
        """
        t = _sample_times(t, self.tf)
        starts = np.concatenate(([0.0], np.cumsum(self.phase_durations)[:-1]))
        index = np.clip(np.searchsorted(starts, t, side="right") - 1, 0, len(starts) - 1)
        tau = t - starts[index]
        acceleration = self.phase_accelerations[index]
        # interpolate so that a piece's end velocity (zero at rest) comes out exactly
        fraction = np.clip(tau / np.maximum(self.phase_durations[index], 1e-300), 0.0, 1.0)
        velocity = (1.0 - fraction) * self.phase_velocities[index] + fraction * self.phase_velocities[index + 1]
        position = self.phase_positions[index] + tau * (self.phase_velocities[index] + 0.5 * acceleration * tau)
        return position, velocity, acceleration


@dataclass(frozen=True)
class TorqueBound:
    """The lowest achievable peak torque and a motion that attains it.

    Attributes
    ----------
    peak : float
        The bound: [N m] (or the unit of ``inertia * acceleration``) for
        :func:`min_peak_torque`; a fraction of the rated torque for
        :func:`min_peak_torque_path`.
    profile : PiecewiseAccelerationProfile
        The motion: of the joint for :func:`min_peak_torque`, of the path
        parameter ``s`` in ``[0, 1]`` for :func:`min_peak_torque_path`.
    """

    peak: float
    profile: PiecewiseAccelerationProfile


def min_peak_torque(theta0, thetaf, tf, *, inertia, load=0.0, vmax=math.inf, v0=0.0, vf=0.0,
                    grid_points=GRID_POINTS):
    """Lowest peak ``|inertia(q) q'' + load(q, q')|`` of a move in ``tf``.

    Parameters
    ----------
    theta0, thetaf : float
        Start and end position (``thetaf != theta0``).
    tf : float
        Duration of the move [s], exactly.
    inertia : float or callable
        ``inertia(q) > 0`` (a number or a function of the position).
    load : float or callable
        ``load(q, qd)``: the torque at zero acceleration (gravity,
        friction, velocity terms), a number or a function of position and
        velocity (called with floats).
    vmax : float
        Velocity limit ``|q'| <= vmax`` (> 0; default none).
    v0, vf : float
        Start and end velocity; zero or pointing toward ``thetaf``.
    grid_points : int
        Grid intervals of the integration (module docstring).

    Returns
    -------
    TorqueBound
        ``peak`` in the unit of the torque; ``profile`` of the joint.

    Raises
    ------
    ValueError
        On invalid input, when ``tf`` is too short for ``vmax``, or when
        the best motion would reverse (module docstring).
    """
    for name, value in (("theta0", theta0), ("thetaf", thetaf), ("tf", tf), ("v0", v0), ("vf", vf)):
        if not math.isfinite(value):
            raise ValueError(f"{name} must be finite, got {value!r}")
    if not tf > 0.0:
        raise ValueError(f"tf must be > 0, got {tf!r}")
    if not vmax > 0.0:
        raise ValueError(f"vmax must be > 0, got {vmax!r}")
    height = thetaf - theta0
    if height == 0.0:
        raise ValueError("thetaf must differ from theta0 (a move of zero length has no time scaling)")
    for name, value in (("v0", v0), ("vf", vf)):
        if value * height < 0.0:
            raise ValueError(f"{name} = {value!r} points away from thetaf: the joint would have to "
                             "reverse, which min_peak_torque does not handle")
        if abs(value) > vmax:
            raise ValueError(f"|{name}| must be <= vmax = {vmax!r}, got {value!r}")
    grid_points = _check_grid(grid_points)
    s = np.linspace(0.0, 1.0, 2 * grid_points + 1)
    q = theta0 + s * height
    inertia_of = inertia if callable(inertia) else (lambda _q, value=float(inertia): value)
    load_of = load if callable(load) else (lambda _q, _qd, value=float(load): value)
    slope = [float(inertia_of(float(x))) * height for x in q]
    if not all(math.isfinite(x) and x * height > 0.0 for x in slope):
        raise ValueError("inertia must be finite and > 0 along the move")
    positions = [float(x) for x in q]

    def bounds(j, b, torque):
        constant = float(load_of(positions[j], height * math.sqrt(b)))
        low, high = (-torque - constant) / slope[j], (torque - constant) / slope[j]
        return (low, high) if slope[j] > 0.0 else (high, low)

    cap = (vmax / abs(height)) ** 2
    caps = lambda torque: [cap] * len(positions)  # noqa: E731
    estimate = max(abs(float(load_of(positions[j], 0.0))) + abs(slope[j]) * 4.0 / tf ** 2
                   for j in (0, grid_points, 2 * grid_points))
    peak, path = _solve(bounds, caps, grid_points, tf, v0 / height, vf / height, estimate,
                        shortest=1.0 / math.sqrt(cap))
    return TorqueBound(peak=peak, profile=_profile(path, tf, theta0, height))


def min_peak_torque_path(params, joints_start, joints_end, tf, *, axes=None, grid_points=GRID_POINTS,
                         inertia_at=None):
    """Lowest peak rated-torque fraction of the robot along a joint line.

    The joints move on the straight line ``q(s) = joints_start + s
    (joints_end - joints_start)``, rest to rest in exactly ``tf``, with one
    path parameter ``s(t)``; the torques are those of
    :func:`optaccel.dynamics.inverse_dynamics` under ideal tracking.

    Parameters
    ----------
    params : RobotParameters
        The robot (:func:`optaccel.parameters.load_parameters`).
    joints_start, joints_end : array_like, shape (4,)
        Joint positions at the ends [rad, m, m, rad].
    tf : float
        Duration [s].
    axes : sequence of str, optional
        Axes whose torque is bounded (default all four); the others may
        take any torque.  At least one of them must move.
    grid_points : int
        Grid intervals of the integration (module docstring).
    inertia_at : float, optional
        A path point in ``[0, 1]``: take the mass matrix there all along
        the path (to measure what its pose dependence contributes);
        default the true, pose-dependent one.

    Returns
    -------
    TorqueBound
        ``peak``: the smallest ``max_k |torque_k| / rated_torque_k`` over
        ``axes`` (a fraction); ``profile``: ``s(t)`` from 0 to 1.

    Raises
    ------
    ValueError
        On invalid input, or when no axis of ``axes`` moves (its torque
        then depends on the velocity only, and the bound would need
        infinite accelerations).
    """
    from optaccel.parameters import AXES

    start = np.asarray(joints_start, dtype=float)
    end = np.asarray(joints_end, dtype=float)
    if start.shape != (4,) or end.shape != (4,) or not (np.all(np.isfinite(start)) and np.all(np.isfinite(end))):
        raise ValueError("joints_start and joints_end must be 4 finite joint positions")
    if not (math.isfinite(tf) and tf > 0.0):
        raise ValueError(f"tf must be finite and > 0, got {tf!r}")
    axes = AXES if axes is None else tuple(axes)
    unknown = [a for a in axes if a not in AXES]
    if unknown or not axes:
        raise ValueError(f"axes must be a non-empty subset of {AXES}, got {axes!r}")
    grid_points = _check_grid(grid_points)
    if inertia_at is not None and not 0.0 <= inertia_at <= 1.0:
        raise ValueError(f"inertia_at must lie in [0, 1], got {inertia_at!r}")
    model = _PathModel(params, start, end, grid_points, [AXES.index(a) for a in axes], inertia_at)
    if not model.moving:
        raise ValueError(f"no axis of {axes!r} moves along the path")
    peak, path = _solve(model.bounds, model.caps, grid_points, tf, 0.0, 0.0, model.estimate(tf),
                        shortest=0.0)
    return TorqueBound(peak=peak, profile=_profile(path, tf, 0.0, 1.0))


def _check_grid(grid_points):
    if isinstance(grid_points, bool) or not isinstance(grid_points, (int, np.integer)) or grid_points < 4:
        raise ValueError(f"grid_points must be an integer >= 4, got {grid_points!r}")
    return int(grid_points)


class _PathModel:
    """Rated-torque fractions along a straight joint line, as affine pieces in ``(s'', b, sqrt b)``.

    Motor torque (:func:`optaccel.dynamics.inverse_dynamics`) along ``q = q0
    + s dq``: the joint force is ``F = m s'' + c b + g`` exactly (``c``
    holds the velocity terms, quadratic in ``q'``); the motor adds ``F e /
    N`` with ``e = 1/eta`` while it drives (``F q' >= 0``), else ``eta``,
    plus rotor and transmission inertia, viscous and Coulomb friction.  For
    ``q'_k > 0`` the torque is the larger of its two efficiency branches,
    for ``q'_k < 0`` the smaller, for a still joint the driving branch.
    """

    def __init__(self, params, start, end, grid_points, columns, inertia_at=None):
        from optaccel.dynamics import joint_forces, transmission_ratios

        s = np.linspace(0.0, 1.0, 2 * grid_points + 1)[:, None]
        delta = end - start
        q = start + s * delta
        zero = np.zeros_like(q)
        gravity = joint_forces(params, q, zero, zero)
        if inertia_at is None:
            inertial = joint_forces(params, q, zero, zero + delta) - gravity
        else:
            pose = start + inertia_at * delta
            still = np.zeros(4)
            inertial = zero + (joint_forces(params, pose, still, delta) - joint_forces(params, pose, still, still))
        velocity = joint_forces(params, q, zero + delta, zero) - gravity
        ratios = transmission_ratios(params)
        self.axes = []
        self.caps_of = []
        self.moving = False
        for k in columns:
            axis = params.axes[k]
            rated = axis.motor.rated_torque_nm
            eta = axis.transmission.efficiency
            direction = float(np.sign(delta[k]))
            motor_inertia = (axis.motor.rotor_inertia_kgm2 + axis.transmission.inertia_kgm2) * ratios[k] * delta[k]
            viscous = axis.friction.viscous_nm_s_per_rad * ratios[k] * delta[k] / rated
            coulomb = axis.friction.coulomb_nm * direction / rated
            factors = (1.0 / eta,) if direction == 0.0 else (1.0 / eta, eta)
            branches = []
            for e in factors:
                slope = (e * inertial[:, k] / ratios[k] + motor_inertia) / rated
                branches.append((slope, e * gravity[:, k] / ratios[k] / rated + coulomb,
                                 e * velocity[:, k] / ratios[k] / rated))
            slopes = np.array([b[0] for b in branches])
            if np.all(np.abs(slopes) <= 1e-12 * max(1e-300, np.max(np.abs(inertial[:, k])) / ratios[k] / rated)):
                # a joint that does not move: its torque depends on the velocity only (a velocity cap)
                self.caps_of.append((branches[0][1], branches[0][2]))
                continue
            signs = np.sign(slopes)
            if not np.all(signs == signs[0, 0]):
                raise ValueError(f"the {axis.name} torque is not monotone in the acceleration on this path")
            self.moving = True
            # with an increasing torque, {larger branch <= T} is the tightest upper end and
            # {larger branch >= -T} the loosest lower end: both the smaller end; the smaller
            # branch (a joint moving backward) takes the larger, and a decreasing torque mirrors
            increasing = bool(signs[0, 0] > 0.0)
            pick = min if (direction >= 0.0) == increasing else max
            self.axes.append((pick, increasing, viscous,
                              [(p.tolist(), a.tolist(), c.tolist()) for p, a, c in branches]))

    def bounds(self, j, b, torque):
        root = math.sqrt(b)
        low, high = -math.inf, math.inf
        for pick, increasing, viscous, branches in self.axes:
            p, a, c = branches[0]
            constant = a[j] + c[j] * b + viscous * root
            up, down = (torque - constant) / p[j], (-torque - constant) / p[j]
            if len(branches) == 2:
                p, a, c = branches[1]
                constant = a[j] + c[j] * b + viscous * root
                up = pick(up, (torque - constant) / p[j])
                down = pick(down, (-torque - constant) / p[j])
            if increasing:
                high, low = min(high, up), max(low, down)
            else:
                low, high = max(low, up), min(high, down)
        return low, high

    def caps(self, torque):
        cap = np.full(len(self.axes[0][3][0][0]) if self.axes else 1, math.inf)
        for constant, quadratic in self.caps_of:
            constant, quadratic = np.asarray(constant), np.asarray(quadratic)
            with np.errstate(divide="ignore", invalid="ignore"):
                limit = np.where(quadratic > 0.0, (torque - constant) / quadratic,
                                 np.where(quadratic < 0.0, (-torque - constant) / quadratic, math.inf))
            limit = np.where(np.abs(constant) > torque, -1.0, limit)
            cap = np.minimum(cap, limit)
        return cap.tolist()

    def estimate(self, tf):
        # the torque of s'' = 4 / tf^2 at rest at the ends and the middle: a scale for the search
        middle = len(self.axes[0][3][0][0]) // 2
        values = [1e-6]
        for _, _, _, branches in self.axes:
            for p, a, _ in branches:
                values += [abs(a[j]) + abs(p[j]) * 4.0 / tf ** 2 for j in (0, middle, -1)]
        return max(values)


def _solve(bounds, caps, grid_points, tf, start_rate, end_rate, estimate, *, shortest):
    """The bound and its path ``b`` on the node grid (module docstring)."""
    b0, bf = start_rate ** 2, end_rate ** 2
    if not tf > shortest * (1.0 + 1e-12):
        raise ValueError(f"tf = {tf!r} s is too short for vmax: the move needs more than {shortest!r} s")

    known = {}

    def fastest(torque):
        if torque not in known:
            curve = _fastest(bounds, caps(torque), grid_points, torque, b0, bf)
            known[torque] = curve, (_duration(curve, grid_points) if curve is not None else math.inf)
        return known[torque]

    def log_ratio(torque):
        duration = fastest(torque)[1]
        return _TOO_SLOW if not math.isfinite(duration) else math.log(duration / tf)

    torque = _root(log_ratio, estimate)
    upper, duration = fastest(torque)
    lower = _slowest(bounds, grid_points, torque, b0, bf, upper)
    slow = _duration(lower, grid_points)
    if slow < tf * (1.0 - 1e-9):
        raise ValueError("even the slowest motion at the bound arrives before tf: a motion that "
                         "passes thetaf and returns may need less torque, which is not handled")
    if duration >= tf * (1.0 - 1e-9):
        return torque, upper
    # the bound holds at a lower speed too: blend toward the slowest motion to last tf
    blend = lambda w: _duration(w * upper + (1.0 - w) * lower, grid_points) - tf  # noqa: E731
    from scipy.optimize import brentq  # imported on first use (scipy.optimize: 0.9 s)

    weight = brentq(blend, 1e-12, 1.0, rtol=1e-14)
    return torque, weight * upper + (1.0 - weight) * lower


def _step(bounds, j_from, j_to, b, step, torque, side):
    """Acceleration over one interval from node ``j_from`` at ``b`` toward node ``j_to``.

    ``side`` 1 takes the largest, 0 the smallest acceleration admissible at
    both ends of the interval (the end's rate follows from the
    acceleration: a short fixed-point iteration).  ``step`` is signed.
    """
    first = bounds(j_from, b, torque)
    if first[0] > first[1]:
        return None
    a = first[side]
    for _ in range(_END_ITERATIONS):
        end = bounds(j_to, max(b + 2.0 * step * a, 0.0), torque)
        a = min(first[1], end[1]) if side else max(first[0], end[0])
    return a


def _root(log_ratio, estimate):
    """The torque bound where ``log_ratio`` (log of duration over ``tf``, decreasing) reaches zero.

    A bracket from ``estimate`` by steps that assume a duration going as
    ``T**-0.5`` (overshooting a little, doubling when that fails), then
    Brent's method to :data:`TORQUE_RTOL`; returns the feasible end
    (``log_ratio <= 0``).
    """
    from scipy.optimize import brentq  # imported on first use (scipy.optimize: 0.9 s)

    x = math.log(estimate)
    y = log_ratio(estimate)
    step = 1.0
    for _ in range(200):
        guess = x + (2.2 * y if y != _TOO_SLOW else 0.0)
        guess = guess + math.copysign(step, y) if abs(guess - x) < 1e-3 or y == _TOO_SLOW else guess
        other = log_ratio(math.exp(guess))
        if (other <= 0.0) != (y <= 0.0):
            break
        x, y, step = guess, other, 2.0 * step
    else:
        raise ValueError("no torque bound makes the move last tf (is tf too short?)")
    low, high = sorted((x, guess))
    root = brentq(lambda z: log_ratio(math.exp(z)), low, high, xtol=0.5 * TORQUE_RTOL, rtol=1e-15, maxiter=500)
    torque = math.exp(root)
    while log_ratio(torque) > 0.0:
        torque *= 1.0 + TORQUE_RTOL
    return torque


def _fastest(bounds, cap, grid_points, torque, b0, bf):
    """Lower envelope of max acceleration forward and max deceleration backward, or None."""
    step = 1.0 / grid_points
    n = grid_points
    if b0 > cap[0] or bf > cap[2 * n]:
        return None
    reach = [0.0] * (n + 1)
    reach[n] = bf
    for i in range(n - 1, -1, -1):
        a = _step(bounds, 2 * i + 2, 2 * i, reach[i + 1], -step, torque, 0)
        if a is None:
            return None
        reach[i] = min(reach[i + 1] - 2.0 * step * a, cap[2 * i])
        if reach[i] < 0.0:
            return None
    curve = np.empty(n + 1)
    curve[0] = b = b0
    if b0 > reach[0]:
        return None
    for i in range(n):
        a = _step(bounds, 2 * i, 2 * i + 2, b, step, torque, 1)
        if a is None:
            return None
        following = b + 2.0 * step * a
        if following <= 0.0 and i < n - 1:
            return None
        b = min(following, reach[i + 1])
        curve[i + 1] = b
    if curve[n] < bf * (1.0 - 1e-12):
        return None
    curve[n] = bf
    return curve


def _slowest(bounds, grid_points, torque, b0, bf, upper):
    """Upper envelope of max deceleration forward and max acceleration backward, under ``upper``."""
    if b0 == 0.0 and bf == 0.0:
        return np.zeros(grid_points + 1)
    step = 1.0 / grid_points
    n = grid_points
    floor = [0.0] * (n + 1)
    floor[n] = bf
    for i in range(n - 1, -1, -1):
        a = _step(bounds, 2 * i + 2, 2 * i, floor[i + 1], -step, torque, 1)
        floor[i] = max(floor[i + 1] - 2.0 * step * a, 0.0) if a is not None else 0.0
    curve = np.empty(n + 1)
    curve[0] = b = b0
    for i in range(n):
        a = _step(bounds, 2 * i, 2 * i + 2, b, step, torque, 0)
        b = max(b + 2.0 * step * a if a is not None else 0.0, floor[i + 1], 0.0)
        b = min(b, upper[i + 1])
        curve[i + 1] = b
    return curve


def _duration(curve, grid_points):
    """``sum 2 ds / (sqrt b_i + sqrt b_i+1)``: exact for constant acceleration per interval."""
    root = np.sqrt(np.maximum(curve, 0.0))
    pair = root[:-1] + root[1:]
    if np.any(pair <= 0.0):
        return math.inf
    return float(np.sum(2.0 / grid_points / pair))


def _profile(curve, tf, theta0, height):
    """The joint motion ``theta0 + height s(t)`` of the node values ``b``, scaled to last exactly ``tf``."""
    n = len(curve) - 1
    rate = np.sqrt(np.maximum(curve, 0.0))
    durations = 2.0 / n / (rate[:-1] + rate[1:])
    accelerations = (curve[1:] - curve[:-1]) * (n / 2.0)
    scale = float(np.sum(durations)) / tf
    durations = durations * (tf / np.sum(durations))
    positions = theta0 + height * np.linspace(0.0, 1.0, n + 1)
    positions[-1] = theta0 + height
    velocities = height * rate * scale
    return PiecewiseAccelerationProfile(
        theta0=float(theta0), thetaf=float(theta0 + height), tf=float(tf), v0=float(velocities[0]),
        vf=float(velocities[-1]), phase_durations=durations, phase_positions=positions,
        phase_velocities=velocities, phase_accelerations=height * accelerations * scale ** 2)

# torque_limit.py - how far each profile of Figs. 8 and 10-12 is from the lowest possible peak torque
"""Beyond the paper: each profile's peak torque beside the lowest achievable.

* :func:`torque_gap` -- for a figure's experiment and axis: the lowest
  peak torque any motion of the same move and duration can have
  (:mod:`optaccel.torque_bound`, through the same transmission and friction
  model, i.e. under ideal tracking), beside each profile's rigid-body peak
  and its simulated peak.
* :func:`rigid_peak_torque_pct`, :func:`min_peak_torque_pct` -- the two
  halves of that comparison.
* :func:`model_variant`, :func:`velocity_torque_share` -- the robot without
  gravity or friction, and the share of a peak due to velocity terms: the
  attribution of the gap on the chapter "How far from the lowest possible
  peak?".

The experiments themselves are those of :mod:`optaccel.experiments`;
nothing here draws.
"""

from __future__ import annotations

import dataclasses
import functools
import math
from dataclasses import dataclass

import numpy as np

from optaccel.dynamics import inverse_dynamics, joint_forces
from optaccel.experiments import SingleAxisExperiment
from optaccel.parameters import AXES, load_parameters
from optaccel.simulation import _sample_then_rest
from optaccel.torque_bound import min_peak_torque_path

__all__ = [
    "BOUND_GRID_POINTS",
    "RIGID_STEP_S",
    "TorqueGap",
    "rigid_peak_torque_pct",
    "min_peak_torque_pct",
    "torque_gap",
    "model_variant",
    "velocity_torque_share",
]



#: Grid intervals of the lowest-peak time scaling (:mod:`optaccel.torque_bound`) in the experiments;
#: the bound comes out about 0.3 % above the continuous infimum (0.2 % at 400, at twice the cost).
BOUND_GRID_POINTS = 200

#: Time step of the rigid-body torque samples of a move [s] (then refined near the peaks).
RIGID_STEP_S = 1e-3


@dataclass(frozen=True)
class TorqueGap:
    """Beyond the paper: each profile's peak beside the lowest possible.

    Attributes
    ----------
    axis : str
        The figure's axis.
    min_peak_torque_pct : float
        :func:`min_peak_torque_pct`: the lowest peak any motion of the same
        move and duration can have on the axis [% of rated].
    rigid_peak_torque_pct : dict of str to float
        By kind, :func:`rigid_peak_torque_pct`: the peak under ideal tracking.
    simulated_peak_torque_pct : dict of str to float
        By kind, the simulated drive's peak (the figure's), for the kinds
        the experiment simulated.
    """

    axis: str
    min_peak_torque_pct: float
    rigid_peak_torque_pct: dict
    simulated_peak_torque_pct: dict

    def rigid_ratio(self):
        """Rigid-body peak over the bound, by kind."""
        return {kind: peak / self.min_peak_torque_pct for kind, peak in self.rigid_peak_torque_pct.items()}

    def simulated_ratio(self):
        """Simulated peak over the bound, by kind."""
        return {kind: peak / self.min_peak_torque_pct
                for kind, peak in self.simulated_peak_torque_pct.items()}


def _rigid_samples(joint_profiles, t):
    """Joint states at times ``t`` (the joints that end early rest at their end)."""
    return (np.stack(x, axis=-1) for x in zip(*(_sample_then_rest(p, t) for p in joint_profiles), strict=True))


def _move_times(joint_profiles, step_s):
    """Midpoints of equal steps over the move (open interval).

    At the very end of a move the velocity is zero while the braking
    acceleration is not; there the model's efficiency switches to
    "driving" (see :mod:`optaccel.dynamics`) for one instant that no drive
    sees, so the end points are left out.
    """
    duration = max(p.duration for p in joint_profiles)
    count = max(2, math.ceil(duration / step_s))
    return (np.arange(count) + 0.5) * (duration / count), duration


def rigid_peak_torque_pct(joint_profiles, axis, params=None, *, step_s=RIGID_STEP_S):
    """Peak rigid-body torque of one axis under ideal tracking [% of rated].

    Parameters
    ----------
    joint_profiles : sequence of 4 Profile
        One per joint (order of :data:`optaccel.parameters.AXES`); any
        profile kind, for instance ``move.joint_profiles`` of a
        :class:`optaccel.simulation.MoveResult`, or the optimal S curve's.
    axis : str
        The axis whose torque is taken.
    params : RobotParameters, optional
        Default :func:`optaccel.parameters.load_parameters`.
    step_s : float
        Time step of the samples [s] (refined near the peaks).

    Returns
    -------
    float
        ``max |inverse_dynamics| / rated torque * 100`` over the move
        (:func:`optaccel.dynamics.inverse_dynamics`, through the same
        transmission and friction model as the simulation).
    """
    params = load_parameters() if params is None else params
    return _rigid_peaks_pct(tuple(joint_profiles), params, float(step_s))[AXES.index(axis)]


@functools.lru_cache(maxsize=32)
def _rigid_peaks_pct(joint_profiles, params, step_s):
    """Peak rigid-body torque % of every axis (cached: the gate's three figures share one move).

    Sampled every ``step_s``, then resampled finely within a step of each
    axis's largest samples, so that a peak reached for an instant (the S
    curve's) is not missed by up to a step's worth of slope.
    """
    t, duration = _move_times(joint_profiles, step_s)
    torque = np.abs(inverse_dynamics(params, *_rigid_samples(joint_profiles, t)))
    step = t[1] - t[0]
    best = np.argsort(torque, axis=0)[-_REFINED_PEAKS:].ravel()
    fine = (t[best][:, None] + np.linspace(-step, step, _REFINED_SAMPLES)).ravel()
    fine = np.clip(fine, 1e-9 * duration, duration * (1.0 - 1e-9))
    fine_torque = np.abs(inverse_dynamics(params, *_rigid_samples(joint_profiles, fine)))
    peak = np.maximum(torque.max(axis=0), fine_torque.max(axis=0))
    rated = np.array([axis.motor.rated_torque_nm for axis in params.axes])
    return tuple(float(x) for x in peak / rated * 100.0)


# largest coarse samples per axis resampled, and the fine samples across each one's two steps
_REFINED_PEAKS = 6
_REFINED_SAMPLES = 129


def _figure_axis(experiment, axis):
    if axis is None:
        if not isinstance(experiment, SingleAxisExperiment):
            raise ValueError("axis is required for a gate experiment")
        return experiment.axis
    if axis not in AXES:
        raise ValueError(f"axis must be one of {AXES}, got {axis!r}")
    return axis


def _segments(experiment):
    """``(start joints, end joints, duration)`` of each rest-to-rest segment of the experiment."""
    if isinstance(experiment, SingleAxisExperiment):
        profiles = next(iter(experiment.moves.values())).joint_profiles
        start = np.array([p.sample(0.0)[0] for p in profiles])
        end = np.array([p.sample(p.duration)[0] for p in profiles])
        return [(start, end, experiment.tf)]
    if np.any(experiment.via_velocities != 0.0):
        raise ValueError("the bound needs a gate move that stops on every via point")
    points = experiment.joint_points
    return [(points[i], points[i + 1], float(d)) for i, d in enumerate(experiment.durations_s)]


def min_peak_torque_pct(experiment, axis=None, params=None, *, grid_points=BOUND_GRID_POINTS,
                        frozen_inertia=False):
    """Lowest possible peak torque of an axis for the move [% of rated].

    Parameters
    ----------
    experiment : SingleAxisExperiment or GateExperiment
    axis : str, optional
        The axis; default the single-axis experiment's (required for a
        gate experiment).
    params : RobotParameters, optional
        The robot model; default :func:`optaccel.parameters.load_parameters`.
    grid_points : int
        Grid intervals of the time scaling.
    frozen_inertia : bool
        Take each segment's mass matrix at its middle all along it (to
        measure what the pose dependence contributes).

    Returns
    -------
    float
        Fig. 8: :func:`optaccel.torque_bound.min_peak_torque_path` of the
        move on the axis, the other joints held.  Gate move: the largest
        over its segments, each rest to rest in its own duration along the
        straight joint line between its points; in a segment where the axis
        does not move, a lower bound from its holding torque and the
        velocity terms it feels (exact for the sliders while the waist
        turns).  Rigid-body torque under ideal tracking, through the same
        transmission and friction model as the simulation.
    """

    params = load_parameters() if params is None else params
    axis = _figure_axis(experiment, axis)
    column = AXES.index(axis)
    rated = params.axes[column].motor.rated_torque_nm
    peaks = []
    for start, end, duration in _segments(experiment):
        if start[column] != end[column]:
            peaks.append(_segment_bound(tuple(start), tuple(end), duration, axis, params, grid_points,
                                        0.5 if frozen_inertia else None))
        else:
            peaks.append(_still_axis_bound(params, start, end, duration, column) / rated)
    return max(peaks) * 100.0


def _still_axis_bound(params, start, end, duration, column):
    """A lower bound on the peak torque of a joint that holds still while others move [N m].

    Its torque is ``alpha(s) + beta(s) b`` along the path (holding plus
    velocity terms, ``b = s'^2``).  At the ends the path is at rest, so
    ``|alpha|`` there counts; and a motion lasting ``duration`` has a point
    where ``b >= 1 / duration^2`` (else ``integral ds / sqrt(b)`` would
    exceed it), so where ``alpha`` and ``beta`` never have opposite signs
    the peak is at least ``min_s |alpha| + |beta| / duration^2`` -- exact
    (an infimum) when they are constant, as for the sliders while the waist
    turns.
    """
    s = np.linspace(0.0, 1.0, 201)[:, None]
    delta = end - start
    q = start + s * delta
    zero = np.zeros_like(q)
    alpha = inverse_dynamics(params, q, zero, zero)[:, column]
    beta = inverse_dynamics(params, q, zero + delta, zero)[:, column] - alpha
    bound = max(abs(alpha[0]), abs(alpha[-1]))
    if np.all(alpha * beta >= 0.0):
        bound = max(bound, float(np.min(np.abs(alpha) + np.abs(beta) / duration ** 2)))
    return float(bound)


@functools.lru_cache(maxsize=64)
def _segment_bound(start, end, duration, axis, params, grid_points, inertia_at):
    """One segment's bound (cached: a figure and its JSON summary ask for the same)."""
    return min_peak_torque_path(params, np.array(start), np.array(end), duration, axes=(axis,),
                                grid_points=grid_points, inertia_at=inertia_at).peak


def torque_gap(experiment, axis=None, params=None, *, profiles=None, grid_points=BOUND_GRID_POINTS):
    """Each profile's rigid and simulated peak beside the lowest possible.

    Parameters
    ----------
    experiment : SingleAxisExperiment or GateExperiment
    axis : str, optional
        The figure's axis; default the single-axis experiment's (required
        for a gate experiment).
    params : RobotParameters, optional
        The robot model of the bound and the rigid peaks; default
        :func:`optaccel.parameters.load_parameters`.  The simulated peaks
        are the experiment's own.
    profiles : dict of str to sequence of Profile, optional
        Joint profiles by kind whose rigid peaks to take (for instance the
        experiment's kinds plus ``"optimal_s"``); default those of the
        experiment's moves.
    grid_points : int
        Grid intervals of the bound's time scaling.

    Returns
    -------
    TorqueGap
    """
    params = load_parameters() if params is None else params
    axis = _figure_axis(experiment, axis)
    if profiles is None:
        profiles = {kind: move.joint_profiles for kind, move in experiment.moves.items()}
    return TorqueGap(
        axis=axis,
        min_peak_torque_pct=min_peak_torque_pct(experiment, axis, params, grid_points=grid_points),
        rigid_peak_torque_pct={kind: rigid_peak_torque_pct(joints, axis, params)
                               for kind, joints in profiles.items()},
        simulated_peak_torque_pct={kind: move.peak_torque_pct(axis) for kind, move in experiment.moves.items()})


def model_variant(params=None, *, gravity=True, friction=True):
    """The robot model without gravity or friction, to attribute a gap.

    Parameters
    ----------
    params : RobotParameters, optional
        Default :func:`optaccel.parameters.load_parameters`.
    gravity : bool
        Keep gravity (else ``g = 0``).
    friction : bool
        Keep friction and transmission losses (else no viscous or Coulomb
        friction and efficiency 1).

    Returns
    -------
    RobotParameters
        A copy; for the rigid-body computations only (not validated as a
        parameter file is).
    """
    params = load_parameters() if params is None else params
    if not gravity:
        params = dataclasses.replace(params, gravity_m_s2=0.0)
    if not friction:
        axes = tuple(dataclasses.replace(
            axis, friction=dataclasses.replace(axis.friction, viscous_nm_s_per_rad=0.0, coulomb_nm=0.0),
            transmission=dataclasses.replace(axis.transmission, efficiency=1.0)) for axis in params.axes)
        params = dataclasses.replace(params, axes=axes)
    return params


def velocity_torque_share(joint_profiles, axis, params=None, *, step_s=RIGID_STEP_S):
    """Largest velocity-dependent torque of an axis, relative to its peak.

    Parameters
    ----------
    joint_profiles : sequence of 4 Profile
        One per joint, as for :func:`rigid_peak_torque_pct`.
    axis : str
        The axis.
    params : RobotParameters, optional
        Default :func:`optaccel.parameters.load_parameters`.
    step_s : float
        Time step of the samples [s].

    Returns
    -------
    float
        ``max |c(q, qd) e / N + viscous N qd|`` over the move divided by
        the axis's peak rigid-body torque: the centrifugal and Coriolis
        forces through the transmission (efficiency factor ``e`` of the
        full torque's direction) and viscous friction.
    """
    params = load_parameters() if params is None else params
    column = AXES.index(axis)
    q, qd, qdd = _rigid_samples(joint_profiles, _move_times(joint_profiles, step_s)[0])
    force = joint_forces(params, q, qd, qdd)[:, column]
    velocity_force = force - joint_forces(params, q, np.zeros_like(qd), qdd)[:, column]
    spec = params.axes[column]
    ratio, eta = spec.transmission.ratio, spec.transmission.efficiency
    factor = np.where(force * qd[:, column] >= 0.0, 1.0 / eta, eta)
    velocity = velocity_force * factor / ratio + spec.friction.viscous_nm_s_per_rad * ratio * qd[:, column]
    peak = np.max(np.abs(inverse_dynamics(params, q, qd, qdd)[:, column]))
    return float(np.max(np.abs(velocity)) / peak)

# profiles.py - velocity-profile result objects with a common interface
"""Velocity profiles as immutable objects: T, ramp, S and segmented profiles.

Every profile offers the same interface, :class:`Profile`: ``duration``
[s], ``sample(t) -> (position, velocity, acceleration)`` vectorised over
numpy arrays, and the peaks ``peak_velocity``, ``peak_acceleration`` and
``peak_jerk`` (infinite for a T profile, whose acceleration jumps), so that
experiments and figures treat the optimal T, the traditional T, the S
curve and a move through via points (:class:`SegmentedProfile`) alike.

One sampling contract holds for all of them: ``sample`` accepts times in
``[0, duration]`` (with a slack of :data:`optaccel.profiles.TIME_RTOL` times the duration,
clipped) and raises ``ValueError`` for any other time, NaN included.  A
caller that wants a profile to hold its end state afterwards clips the
times itself.  The three-phase integration (``_three_phase_state``)
is written once here and serves the samples of the T and ramp profiles
and the end-state checks of :mod:`optaccel.paper` and of the tests.

This module holds no planning: :mod:`optaccel.planner` and
:mod:`optaccel.comparators` build these objects.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Protocol, runtime_checkable

import numpy as np

__all__ = ["TIME_RTOL", "Profile", "TProfile", "RampProfile", "SProfile", "SegmentedProfile"]

#: Sample times may exceed ``[0, duration]`` by this fraction of the
#: duration (accumulated rounding of a time grid); they are clipped.
TIME_RTOL = 1e-9


@runtime_checkable
class Profile(Protocol):
    """What experiments and figures need from a velocity profile."""

    @property
    def duration(self) -> float:
        """Duration of the move [s]."""

    @property
    def peak_velocity(self) -> float:
        """Largest ``|velocity|`` over the move."""

    @property
    def peak_acceleration(self) -> float:
        """Largest ``|acceleration|`` over the move."""

    @property
    def peak_jerk(self) -> float:
        """Largest ``|jerk|`` (infinite where the acceleration jumps)."""

    def sample(self, t):
        """Position, velocity and acceleration at times ``t`` [s].

        Parameters
        ----------
        t : array_like
            Times in ``[0, duration]`` [s].

        Returns
        -------
        tuple of ndarray
            Position, velocity and acceleration, each shaped like ``t``.
        """


def _sample_times(t, duration):
    """Validated sample times as a float array, clipped to ``[0, duration]``."""
    times = np.asarray(t, dtype=float)
    slack = TIME_RTOL * duration
    if times.size and not (np.all(np.isfinite(times)) and times.min() >= -slack
                           and times.max() <= duration + slack):
        raise ValueError(f"sample times must lie in [0, {duration!r}] s")
    return np.clip(times, 0.0, duration)


def _segment_index(starts, t):
    """Index of the segment (or phase) that contains each time: the last start <= t."""
    return np.clip(np.searchsorted(starts, t, side="right") - 1, 0, len(starts) - 1)


def _three_phase_state(t, theta0, v0, t1, t2, a_first, vc, a_last):
    """State of ramp, cruise, ramp at times ``t``: acceleration a_first on [0, t1), 0, a_last on [t2, tf].

    The forward integration of the three phases, for any broadcastable
    arrays; ``t`` is not checked (see :func:`_sample_times`).  At a switching
    time the phase that starts there applies.
    """
    theta1 = theta0 + v0 * t1 + 0.5 * a_first * t1 * t1
    theta2 = theta1 + vc * (t2 - t1)
    phase1, phase3 = t < t1, t >= t2
    tau1, tau2, tau3 = t, t - t1, t - t2
    # np.where evaluates every phase's formula at every time; at extreme
    # scales one that is not selected may overflow
    with np.errstate(over="ignore", invalid="ignore"):
        position = np.where(phase1, theta0 + v0 * tau1 + 0.5 * a_first * tau1 * tau1,
                            np.where(phase3, theta2 + vc * tau3 + 0.5 * a_last * tau3 * tau3,
                                     theta1 + vc * tau2))
        velocity = np.where(phase1, v0 + a_first * tau1, np.where(phase3, vc + a_last * tau3, vc))
    acceleration = np.where(phase1, a_first, np.where(phase3, a_last, 0.0)) + 0.0 * t
    return position, velocity, acceleration


def _end_state(theta0, v0, tf, t1, t2, a):
    """End position and velocity of the paper's profile, and its ``vc = v0 + a*t1``.

    The three phases (``a``, cruise, ``-a``) integrated forward from the
    start state, independently of how ``t1, t2, a`` were found; arrays of
    moves broadcast.  Where ``t2`` is NaN the result is meaningless.
    """
    vc = v0 + a * t1
    position, velocity, _ = _three_phase_state(tf, theta0, v0, t1, t2, a, vc, -a)
    return position, velocity, vc


class _ThreePhases:
    """What the two ramp-cruise-ramp profiles share (fields tf, v0, vc, vf)."""

    __slots__ = ()

    @property
    def duration(self):
        """Duration of the move [s] (``tf``)."""
        return self.tf

    @property
    def peak_velocity(self):
        """Largest ``|velocity|`` over the move."""
        return max(abs(self.v0), abs(self.vc), abs(self.vf))

    @property
    def peak_jerk(self):
        """Infinite where the acceleration jumps, zero for a constant velocity."""
        return math.inf if self.peak_acceleration > 0.0 else 0.0

    def _sample(self, t, a_first, a_last):
        return _three_phase_state(_sample_times(t, self.tf), self.theta0, self.v0, self.t1,
                                  self.t2, a_first, self.vc, a_last)


@dataclass(frozen=True)
class RampProfile(_ThreePhases):
    """Ramp, cruise, ramp with independent ramp accelerations.

    The traditional T curve with boundary velocities: acceleration
    ``a_first`` on ``[0, t1)``, zero on ``[t1, t2)``, ``a_last`` on
    ``[t2, tf]``, each ramp at the full limit (or empty).  The two ramps may
    have the same sign (slow down, cruise, slow down again), which the
    paper's symmetric :class:`TProfile` cannot express.

    Attributes
    ----------
    theta0, thetaf, tf, v0, vf, t1, t2, vc, case
        As for :class:`TProfile`.
    a_first, a_last : float
        Signed accelerations of the first and last phase.
    """

    theta0: float
    thetaf: float
    tf: float
    v0: float
    vf: float
    t1: float
    t2: float
    a_first: float
    a_last: float
    vc: float
    case: str

    @property
    def peak_acceleration(self):
        """Largest ``|acceleration|`` over the move."""
        return max(abs(self.a_first) if self.t1 > 0 else 0.0,
                   abs(self.a_last) if self.t2 < self.tf else 0.0)

    def sample(self, t):
        """Position, velocity and acceleration at times ``t`` in ``[0, tf]`` [s].

        Parameters
        ----------
        t : array_like
            Times in ``[0, tf]``; others raise ``ValueError``.

        Returns
        -------
        position, velocity, acceleration : ndarray
            Each of the shape of ``t``.
        """
        return self._sample(t, self.a_first, self.a_last)


@dataclass(frozen=True)
class TProfile(_ThreePhases):
    """A T (trapezoidal or triangular) velocity profile of three phases.

    Acceleration ``a`` on ``[0, t1)``, zero on ``[t1, t2)``, ``-a`` on
    ``[t2, tf]`` (Sec. 2 of the paper; ``a`` is signed).

    Attributes
    ----------
    theta0, thetaf : float
        Start and end position.
    tf : float
        Duration [s].
    v0, vf : float
        Start and end velocity.
    t1, t2 : float
        End of the first phase and start of the last [s], ``0 <= t1 <= t2 <= tf``.
    a : float
        Signed acceleration of the first phase.
    vc : float
        Velocity on ``[t1, t2]`` (the peak or trough of the velocity).
    case : str
        ``"triangle"`` when ``t1 == t2``, else ``"trapezoid"``.
    """

    theta0: float
    thetaf: float
    tf: float
    v0: float
    vf: float
    t1: float
    t2: float
    a: float
    vc: float
    case: str

    @classmethod
    def _trusted(cls, theta0, thetaf, tf, v0, vf, t1, t2, a, vc, case):
        # The planner's hot path: fields already checked; skipping the frozen
        # __init__ halves the cost of plan().
        self = object.__new__(cls)
        object.__setattr__(self, "__dict__", {
            "theta0": theta0, "thetaf": thetaf, "tf": tf, "v0": v0, "vf": vf,
            "t1": t1, "t2": t2, "a": a, "vc": vc, "case": case})
        return self

    @property
    def peak_acceleration(self):
        """Largest ``|acceleration|`` over the move (``|a|``)."""
        return abs(self.a)

    def sample(self, t):
        """Position, velocity and acceleration at times ``t`` [s].

        Parameters
        ----------
        t : array_like
            Times in ``[0, tf]``; others raise ``ValueError``.

        Returns
        -------
        position, velocity, acceleration : ndarray
            Each of the shape of ``t``.  At a switching time the phase that
            starts there applies.
        """
        return self._sample(t, self.a, -self.a)


@dataclass(frozen=True)
class SProfile:
    """A jerk-limited (S) profile: up to seven phases of constant jerk.

    Attributes
    ----------
    theta0, thetaf, tf, v0, vf : float
        Boundary positions, duration [s] and boundary velocities.
    vmax, amax, jmax : float
        The limits it was planned with.
    phase_durations : tuple of float
        Duration of each constant-jerk phase [s]; they sum to ``tf``.
    phase_jerks : tuple of float
        Jerk in each phase.
    phase_positions, phase_velocities, phase_accelerations : tuple of float
        State at the start of each phase (one more entry: the end state).
    """

    theta0: float
    thetaf: float
    tf: float
    v0: float
    vf: float
    vmax: float
    amax: float
    jmax: float
    phase_durations: tuple
    phase_jerks: tuple
    phase_positions: tuple
    phase_velocities: tuple
    phase_accelerations: tuple

    @property
    def duration(self):
        """Duration of the move [s]."""
        return self.tf

    def _phase_extremes(self):
        # velocity peaks where the acceleration crosses zero inside a phase
        peaks = [abs(v) for v in self.phase_velocities]
        # the states are at the phases' starts (and the end): one more than the phases, the last unused
        for dt, j, v, acc in zip(self.phase_durations, self.phase_jerks,
                                 self.phase_velocities, self.phase_accelerations, strict=False):
            if j != 0.0 and 0.0 < -acc / j < dt:
                peaks.append(abs(v - 0.5 * acc * acc / j))
        return peaks

    @property
    def peak_velocity(self):
        """Largest ``|velocity|`` over the move."""
        return max(self._phase_extremes())

    @property
    def peak_acceleration(self):
        """Largest ``|acceleration|`` over the move."""
        return max(abs(x) for x in self.phase_accelerations)

    @property
    def peak_jerk(self):
        """Largest ``|jerk|`` over the move."""
        return max((abs(j) for j, dt in zip(self.phase_jerks, self.phase_durations, strict=True) if dt > 0),
                   default=0.0)

    def sample(self, t):
        """Position, velocity and acceleration at times ``t`` in ``[0, tf]`` [s].

        Parameters
        ----------
        t : array_like
            Times in ``[0, tf]``; others raise ``ValueError``.

        Returns
        -------
        position, velocity, acceleration : ndarray
            Each of the shape of ``t``.
        """
        t = _sample_times(t, self.tf)
        starts = np.concatenate(([0.0], np.cumsum(self.phase_durations)[:-1]))
        index = _segment_index(starts, t)
        tau = t - starts[index]
        jerk = np.asarray(self.phase_jerks)[index]
        a0 = np.asarray(self.phase_accelerations)[index]
        v0 = np.asarray(self.phase_velocities)[index]
        p0 = np.asarray(self.phase_positions)[index]
        acceleration = a0 + jerk * tau
        velocity = v0 + tau * (a0 + 0.5 * jerk * tau)
        position = p0 + tau * (v0 + tau * (0.5 * a0 + jerk * tau / 6.0))
        return position, velocity, acceleration


@dataclass(frozen=True)
class SegmentedProfile:
    """Profiles one after the other, a joint's move through via points.

    Offers the :class:`Profile` interface; its ``duration`` is the sum of
    the segments' durations.

    Attributes
    ----------
    segments : tuple of Profile
        Each segment's profile, in its own time from 0.
    """

    segments: tuple

    def __post_init__(self):
        if not self.segments:
            raise ValueError("segments must hold at least one profile")

    @property
    def starts(self):
        """Start time of each segment [s]."""
        return np.concatenate(([0.0], np.cumsum([s.duration for s in self.segments])[:-1]))

    @property
    def duration(self):
        """Total duration [s]."""
        return float(sum(s.duration for s in self.segments))

    @property
    def peak_velocity(self):
        """Largest ``|velocity|`` of any segment."""
        return max(s.peak_velocity for s in self.segments)

    @property
    def peak_acceleration(self):
        """Largest ``|acceleration|`` of any segment."""
        return max(s.peak_acceleration for s in self.segments)

    @property
    def peak_jerk(self):
        """Largest ``|jerk|`` of any segment (inf where an acceleration jumps)."""
        return max(s.peak_jerk for s in self.segments)

    def sample(self, t):
        """Position, velocity and acceleration at times ``t`` [s].

        Parameters
        ----------
        t : array_like
            Times in ``[0, duration]``; others raise ``ValueError``.

        Returns
        -------
        position, velocity, acceleration : ndarray
            Each of the shape of ``t``; at a segment boundary the segment
            that starts there applies.
        """
        t = _sample_times(t, self.duration)
        starts = self.starts
        index = _segment_index(starts, t)
        out = [np.empty_like(t) for _ in range(3)]
        for k, segment in enumerate(self.segments):
            mask = index == k
            if mask.any():
                local = np.clip(t[mask] - starts[k], 0.0, segment.duration)
                for array, values in zip(out, segment.sample(local), strict=True):
                    array[mask] = values
        return tuple(out)

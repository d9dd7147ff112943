# benchmark.py - the planner's speed beside Ruckig's, measured in one run
"""Speed of the planners beside Ruckig, and of the batch servo simulation.

**Planners.**  Speed of :func:`optaccel.plan` and :func:`optaccel.plan_batch` beside Ruckig.

All three solve the same fixed-duration moves (seeded
:func:`optaccel.sampling.random_moves`, feasible ones): ``plan`` and Ruckig
(second order, ``minimum_duration = tf``) one Python call per move,
``plan_batch`` all segments in one call.  Each figure is the best of
several repeats, and the result is reported as ratios to Ruckig, since
absolute times depend on the machine.  ``make bench`` prints it; timing is
never asserted in the test suite.

**Simulation.**  :func:`run_simulation_benchmark` times
:func:`optaccel.servo.simulate_batch` on N single-axis moves of the Fig. 8
kind and :func:`optaccel.servo.simulate_axes` on some of the same moves,
one by one, and reports the rates, their ratio and the largest torque
difference, plus how time and traced memory grow with N.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass

import numpy as np

from optaccel.planner import plan, plan_batch
from optaccel.sampling import random_moves

__all__ = ["BenchmarkResult", "SimulationBenchmark", "run_benchmark", "fig8_kind_moves",
           "run_simulation_benchmark"]

_KEYS = ("theta0", "thetaf", "tf", "vmax", "amax", "v0", "vf")


@dataclass(frozen=True)
class BenchmarkResult:
    """Measured times.

    Attributes
    ----------
    plan_us, ruckig_us : float
        Time per call [µs] of ``plan`` and of Ruckig's ``calculate`` (with
        its input set for the move).
    batch_ns : float
        Time per segment [ns] of ``plan_batch``.
    moves, segments, ruckig_failures : int
        Per-call moves timed, batch segments, and moves on which Ruckig
        raised (dropped from both per-call timings).
    """

    plan_us: float
    ruckig_us: float
    batch_ns: float
    moves: int
    segments: int
    ruckig_failures: int

    @property
    def plan_vs_ruckig(self):
        """``plan``'s time per call over Ruckig's (target: at most 5)."""
        return self.plan_us / self.ruckig_us

    @property
    def batch_speedup(self):
        """Ruckig's time per move over ``plan_batch``'s per segment (goal >= 10)."""
        return self.ruckig_us * 1e3 / self.batch_ns

    def table(self):
        """The result as a small text table."""
        return "\n".join([
            f"{'':26s}{'time':>13s}{'ratio':>10s}",
            f"{'Ruckig (per call)':26s}{self.ruckig_us:10.3f} us{1.0:9.2f}x",
            f"{'optaccel.plan (per call)':26s}{self.plan_us:10.3f} us{self.plan_vs_ruckig:9.2f}x"
            "  time vs Ruckig (target <= 5x)",
            f"{'optaccel.plan_batch':26s}{self.batch_ns:10.1f} ns{self.batch_speedup:9.1f}x"
            "  rate vs Ruckig (target >= 10x)",
            f"({self.moves} moves per call, {self.segments} batch segments; Ruckig raised on "
            f"{self.ruckig_failures} of the moves, which are left out of both per-call timings)",
        ])


def _best_of(repeats, function):
    best = math.inf
    for _ in range(repeats):
        start = time.perf_counter()
        function()
        best = min(best, time.perf_counter() - start)
    return best


def run_benchmark(per_call_moves=20_000, batch_segments=1_000_000, repeats=5, seed=1):
    """Time the planners and Ruckig on the same moves.

    Parameters
    ----------
    per_call_moves : int
        Moves timed one call each (``plan`` and Ruckig).
    batch_segments : int
        Segments of the ``plan_batch`` call.
    repeats : int
        Each timing is the best of this many runs.
    seed : int
        Seed of :func:`optaccel.sampling.random_moves`.

    Returns
    -------
    BenchmarkResult
    """
    from ruckig import InputParameter, Ruckig, RuckigError, Trajectory

    batch = random_moves(np.random.default_rng(seed), batch_segments)
    feasible = plan_batch(**batch).feasible
    moves = [tuple(float(batch[k][i]) for k in _KEYS)
             for i in np.flatnonzero(feasible)[:per_call_moves]]
    inp, generator, trajectory = InputParameter(1), Ruckig(1), Trajectory(1)
    inp.current_acceleration, inp.target_acceleration, inp.max_jerk = [0.0], [0.0], [math.inf]

    def ruckig_call(theta0, thetaf, tf, vmax, amax, v0, vf):
        inp.current_position, inp.current_velocity = [theta0], [v0]
        inp.target_position, inp.target_velocity = [thetaf], [vf]
        inp.max_velocity, inp.max_acceleration = [vmax], [amax]
        inp.minimum_duration = tf
        generator.calculate(inp, trajectory)

    kept = []
    for move in moves:
        try:
            ruckig_call(*move)
            kept.append(move)
        except RuckigError:
            pass

    def run_plan():
        for theta0, thetaf, tf, vmax, amax, v0, vf in kept:
            plan(theta0, thetaf, tf, vmax=vmax, amax=amax, v0=v0, vf=vf)

    def run_ruckig():
        for move in kept:
            ruckig_call(*move)

    return BenchmarkResult(
        plan_us=_best_of(repeats, run_plan) / len(kept) * 1e6,
        ruckig_us=_best_of(repeats, run_ruckig) / len(kept) * 1e6,
        batch_ns=_best_of(repeats, lambda: plan_batch(**batch)) / batch_segments * 1e9,
        moves=len(kept), segments=batch_segments, ruckig_failures=len(moves) - len(kept))


@dataclass(frozen=True)
class SimulationBenchmark:
    """Measured speed of the batch servo simulation beside the per-move path.

    Attributes
    ----------
    moves : int
        Single-axis moves simulated by the batch path.
    batch_s : float
        Wall time of :func:`optaccel.servo.simulate_batch` on all of them [s].
    per_move_moves : int
        Moves of the same set simulated one by one by :func:`optaccel.servo.simulate_axes`.
    per_move_s : float
        Their wall time [s].
    max_difference_pct : float
        Largest torque difference between the two paths on those moves [% of rated].
    scaling : tuple of tuple
        ``(N, seconds, peak MB)`` of the batch path without histories, in chunks of
        ``moves`` (the working memory stays that of one chunk).
    """

    moves: int
    batch_s: float
    per_move_moves: int
    per_move_s: float
    max_difference_pct: float
    scaling: tuple = ()

    @property
    def batch_rate(self):
        """Batch moves per second."""
        return self.moves / self.batch_s

    @property
    def per_move_rate(self):
        """Per-move path moves per second."""
        return self.per_move_moves / self.per_move_s

    @property
    def speedup(self):
        """Batch rate over per-move rate (the goal is at least 100)."""
        return self.batch_rate / self.per_move_rate

    def line(self):
        """The result as one line of text."""
        text = (f"simulation: {self.moves} moves in {self.batch_s:.2f} s, {self.batch_rate:.0f} moves/s; "
                f"per-move path {self.per_move_rate:.1f} moves/s; speed-up {self.speedup:.0f}x; "
                f"max difference {self.max_difference_pct:.1e} % of rated")
        for count, seconds, megabytes in self.scaling:
            text += (f"\n  N = {count:6d}: {seconds:7.2f} s, {count / seconds:6.0f} moves/s, "
                     f"peak memory {megabytes:6.0f} MB")
        return text


def fig8_kind_moves(count, seed=2):
    """Inputs of ``count`` seeded single-axis moves of the Fig. 8 kind.

    Parameters
    ----------
    count : int
        Number of moves.
    seed : int
        Seed of the random distances and profiles.

    Returns
    -------
    tuple
        ``(tuning, position, acceleration, load, plant inertia)``: the
        horizontal drive and arrays of shape (count, n, 1) and (count, 1),
        each move the horizontal axis from Fig. 8's start over a random
        distance in 2.5 s under a random profile, at the figures'
        resolution (:data:`optaccel.experiments.SUBSTEPS`).
    """
    from optaccel import experiments, simulation
    from optaccel.parameters import load_parameters

    params = load_parameters()
    axis = "horizontal"
    start, _, limits = experiments._single_axis_move(params, axis, experiments.FIG8_START_POSE,
                                                     experiments.FIG8_END_POSE)
    stroke = params.axis(axis)
    rng = np.random.default_rng(seed)
    jobs = []
    for _ in range(count):
        end = rng.uniform(start[2] + 0.2 * (stroke.stroke_max - start[2]), stroke.stroke_max)
        kind = experiments.KINDS[rng.integers(3)]
        profiles = experiments._axis_profiles(params, axis, start, end, experiments.FIG8_DURATION_S, limits)
        jobs.append((params, {kind: profiles[kind]}, (axis,), 1.0))
    planned = [simulation._planned_job(*job, settle_s=experiments.SETTLE_S, substeps=experiments.SUBSTEPS)
               for job in jobs]
    arrays = [np.stack([p[name][0] for p in planned]) for name in ("position", "acceleration", "load")]
    inertia = np.stack([p["inertia"][0] for p in planned])
    return (planned[0]["tunings"][0], *arrays, inertia)


def run_simulation_benchmark(moves=1000, per_move_moves=20, sizes=(100, 1000, 10_000)):
    """Time the batch and the per-move servo simulation on the same moves.

    Parameters
    ----------
    moves : int
        Moves of the Fig. 8 kind (:func:`fig8_kind_moves`) for the batch path.
    per_move_moves : int
        The first of them also simulated one by one.
    sizes : sequence of int
        Batch sizes of the scaling measurement (cycling through the moves).

    Returns
    -------
    SimulationBenchmark
    """
    import tracemalloc

    from optaccel.parameters import load_parameters
    from optaccel.servo import simulate_axes, simulate_batch

    period = load_parameters().controller_period_s
    tuning, position, acceleration, load, inertia = fig8_kind_moves(moves)
    options = dict(period_s=period, substeps=4)
    start = time.perf_counter()
    batch = simulate_batch([tuning], position, acceleration, load, plant_inertia_kgm2=inertia, **options)
    batch_s = time.perf_counter() - start
    start = time.perf_counter()
    singles = [simulate_axes([tuning], position[i], acceleration[i], load[i], plant_inertia_kgm2=inertia[i],
                             **options)[0] for i in range(per_move_moves)]
    per_move_s = time.perf_counter() - start
    difference = max(float(np.max(np.abs(batch.torque_pct[i, :, 0] - single.torque_pct)))
                     for i, single in enumerate(singles))
    del batch
    scaling = []
    for size in sizes:
        tracemalloc.start()
        start = time.perf_counter()
        for first in range(0, size, moves):
            rows = np.arange(first, min(first + moves, size)) % moves
            simulate_batch([tuning], position[rows], acceleration[rows], load[rows],
                           plant_inertia_kgm2=inertia[rows], histories=False, **options)
        seconds = time.perf_counter() - start
        peak = tracemalloc.get_traced_memory()[1] / 1e6
        tracemalloc.stop()
        scaling.append((size, seconds, peak))
    return SimulationBenchmark(moves=moves, batch_s=batch_s, per_move_moves=per_move_moves,
                               per_move_s=per_move_s, max_difference_pct=difference, scaling=tuple(scaling))

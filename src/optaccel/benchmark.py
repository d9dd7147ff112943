# benchmark.py - the planner's speed beside Ruckig's, measured in one run
"""Speed of :func:`optaccel.plan` and :func:`optaccel.plan_batch` beside Ruckig.

All three solve the same fixed-duration moves (seeded
:func:`optaccel.sampling.random_moves`, feasible ones): ``plan`` and Ruckig
(second order, ``minimum_duration = tf``) one Python call per move,
``plan_batch`` all segments in one call.  Each figure is the best of
several repeats, and the result is reported as ratios to Ruckig, since
absolute times depend on the machine.  ``make bench`` prints it; timing is
never asserted in the test suite.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass

import numpy as np

from optaccel.planner import plan, plan_batch
from optaccel.sampling import random_moves

__all__ = ["BenchmarkResult", "run_benchmark"]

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
        """Ruckig's time per move over ``plan_batch``'s per segment.

        The target is at least 10.
        """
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
        Moves timed one Python call each, for ``plan`` and Ruckig.
    batch_segments : int
        Moves drawn, and planned in one ``plan_batch`` call.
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

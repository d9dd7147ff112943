# bench_planner.py - `make bench`: optaccel's planners against Ruckig, in one run
"""Speed of ``plan`` and ``plan_batch`` beside Ruckig on the same moves.

All three solve the same fixed-duration moves (seeded random, feasible,
boundary velocities included): ``plan`` and Ruckig one call per move from
Python, ``plan_batch`` the whole set in one call.  Each figure is the best
of several repeats; the ratios are what the README and the book report.
"""

import math
import sys
import time
from pathlib import Path

import numpy as np
from ruckig import InputParameter, Ruckig, RuckigError, Trajectory

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))
from conftest import random_moves  # noqa: E402  (the test suite's move generator)

import optaccel  # noqa: E402

KEYS = ("theta0", "thetaf", "tf", "vmax", "amax", "v0", "vf")


def best_of(repeats, function):
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        function()
        times.append(time.perf_counter() - start)
    return min(times)


def main(per_call_moves=20_000, batch_segments=1_000_000, repeats=5):
    rng = np.random.default_rng(1)
    batch = random_moves(rng, batch_segments)
    feasible = optaccel.plan_batch(**batch).feasible
    moves = [tuple(float(batch[k][i]) for k in KEYS)
             for i in np.flatnonzero(feasible)[:per_call_moves]]

    def run_plan():
        plan = optaccel.plan
        for theta0, thetaf, tf, vmax, amax, v0, vf in moves:
            plan(theta0, thetaf, tf, vmax=vmax, amax=amax, v0=v0, vf=vf)

    inp, otg, trajectory = InputParameter(1), Ruckig(1), Trajectory(1)
    inp.current_acceleration, inp.target_acceleration, inp.max_jerk = [0.0], [0.0], [math.inf]

    def ruckig_call(theta0, thetaf, tf, vmax, amax, v0, vf):
        inp.current_position, inp.current_velocity = [theta0], [v0]
        inp.target_position, inp.target_velocity = [thetaf], [vf]
        inp.max_velocity, inp.max_acceleration = [vmax], [amax]
        inp.minimum_duration = tf
        otg.calculate(inp, trajectory)

    ruckig_moves = []
    for move in moves:
        try:
            ruckig_call(*move)
            ruckig_moves.append(move)
        except RuckigError:  # no profile found for this duration
            pass
    failed = len(moves) - len(ruckig_moves)
    moves = ruckig_moves

    def run_ruckig():
        for move in moves:
            ruckig_call(*move)

    plan_us = best_of(repeats, run_plan) / len(moves) * 1e6
    ruckig_us = best_of(repeats, run_ruckig) / len(moves) * 1e6
    batch_ns = best_of(repeats, lambda: optaccel.plan_batch(**batch)) / batch_segments * 1e9
    print(f"moves: {len(moves)} per-call (feasible, seeded; {failed} more on which Ruckig raised "
          f"were dropped), {batch_segments} batch segments")
    print(f"{'':28s}{'time':>14s}{'vs Ruckig':>12s}")
    print(f"{'Ruckig 0.19 (per call)':28s}{ruckig_us:11.3f} us{1.0:11.2f}x")
    print(f"{'optaccel.plan (per call)':28s}{plan_us:11.3f} us{plan_us / ruckig_us:11.2f}x"
          "   (target <= 5x Ruckig's time)")
    print(f"{'optaccel.plan_batch':28s}{batch_ns:11.1f} ns{ruckig_us * 1e3 / batch_ns:11.1f}x"
          "   (target >= 10x Ruckig's rate, per segment)")


if __name__ == "__main__":
    main()

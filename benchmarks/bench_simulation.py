# bench_simulation.py - `make bench`: the batch servo simulation beside the per-move path, in one run
"""Print :func:`optaccel.benchmark.run_simulation_benchmark` as one line (and the scaling)."""

from optaccel.benchmark import run_simulation_benchmark

if __name__ == "__main__":
    print(run_simulation_benchmark().line())

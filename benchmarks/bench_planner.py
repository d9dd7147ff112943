# bench_planner.py - `make bench`: optaccel's planners beside Ruckig, in one run
"""Print :func:`optaccel.benchmark.run_benchmark` as a table of ratios."""

from optaccel.benchmark import run_benchmark

if __name__ == "__main__":
    print(run_benchmark().table())

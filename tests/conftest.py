# conftest.py - shared fixtures: seeded random moves, case-count option, hypothesis profile
"""Shared test fixtures.

``--cases N`` scales the random-volume tests (default 200 000 moves for
the batch invariants); every random generator is seeded, so a failure
reproduces exactly and prints its input.
"""

import numpy as np
import pytest
from hypothesis import settings

settings.register_profile("optaccel", derandomize=True, max_examples=300, deadline=None,
                          print_blob=True)
settings.load_profile("optaccel")


def pytest_addoption(parser):
    parser.addoption("--cases", type=int, default=200_000,
                     help="number of random moves for the volume tests")


@pytest.fixture
def cases(request):
    return request.config.getoption("--cases")


def random_moves(rng, n):
    """Random moves covering every shape of the planner.

    Positions, velocities and limits over several decades; start and end
    velocities drawn uniformly in [-vmax, vmax], with a quarter of the rows
    at rest, equal (v0 == vf), or at a limit; durations spread around the
    shortest feasible one so that triangles, trapezoids at +vmax and -vmax,
    and infeasible moves all occur.
    """
    vmax = 10.0 ** rng.uniform(-1, 1, n)
    amax = 10.0 ** rng.uniform(-1, 2, n)
    theta0 = rng.uniform(-10, 10, n)
    distance = rng.choice([-1.0, 1.0], n) * 10.0 ** rng.uniform(-3, 1.5, n)
    distance[rng.random(n) < 0.05] = 0.0
    v0 = rng.uniform(-1, 1, n) * vmax
    vf = rng.uniform(-1, 1, n) * vmax
    kind = rng.integers(0, 8, n)
    v0[kind == 0] = 0.0
    vf[kind == 0] = 0.0
    vf[kind == 1] = v0[kind == 1]
    v0[kind == 2] = vmax[kind == 2] * rng.choice([-1.0, 1.0], (kind == 2).sum())
    # durations: around the time to cover the distance at the limits
    reference = np.abs(distance) / vmax + vmax / amax + np.abs(v0 - vf) / amax
    tf = reference * 10.0 ** rng.uniform(-0.7, 1.0, n)
    return dict(theta0=theta0, thetaf=theta0 + distance, tf=tf, vmax=vmax, amax=amax, v0=v0, vf=vf)


@pytest.fixture
def moves():
    return random_moves


def row(move, i):
    """The i-th move of a dict of arrays, as floats (for printing and for plan)."""
    return {k: float(np.asarray(v).reshape(-1)[i]) for k, v in move.items()}


@pytest.fixture
def row_of():
    return row

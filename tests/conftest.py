# conftest.py - shared fixtures: seeded random moves, case-count option, hypothesis profile
"""Shared test fixtures.

``--cases N`` scales the random-volume tests (default 200 000 moves for
the batch invariants); every random generator is seeded, so a failure
reproduces exactly and prints its input.
"""

import math

import numpy as np
import pytest
from hypothesis import settings

from optaccel.parameters import load_parameters
from optaccel.sampling import random_moves  # noqa: F401  (re-exported for the tests)

settings.register_profile("optaccel", derandomize=True, max_examples=300, deadline=None,
                          print_blob=True)
settings.load_profile("optaccel")


def pytest_addoption(parser):
    parser.addoption("--cases", type=int, default=200_000,
                     help="number of random moves for the volume tests")


@pytest.fixture
def cases(request):
    return request.config.getoption("--cases")


@pytest.fixture(scope="session")
def params():
    """The packaged robot parameters (frozen, so one instance serves every test)."""
    return load_parameters()


@pytest.fixture
def moves():
    return random_moves


def row(move, i):
    """The i-th move of a dict of arrays, as floats (for printing and for plan)."""
    return {k: float(np.asarray(v).reshape(-1)[i]) for k, v in move.items()}


@pytest.fixture
def row_of():
    return row


def random_joint_states(params, rng, n):
    """Joint positions over the strokes, with the velocities and accelerations of a fast move."""
    low = np.array([max(a.stroke_min, -math.pi) for a in params.axes])
    high = np.array([min(a.stroke_max, math.pi) for a in params.axes])
    q = rng.uniform(low, high, (n, 4))
    qd = rng.normal(0.0, 1.0, (n, 4)) * [1.0, 0.1, 0.1, 2.0]
    qdd = rng.normal(0.0, 1.0, (n, 4)) * [2.0, 0.5, 0.5, 5.0]
    return q, qd, qdd

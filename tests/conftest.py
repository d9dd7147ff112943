# conftest.py - shared fixtures: seeded random moves, case-count option, hypothesis profile, headless figures
"""Shared test fixtures and helpers.

``--cases N`` scales the random-volume tests (default 200 000 moves for
the batch invariants); every random generator is seeded, so a failure
reproduces exactly and prints its input.  Matplotlib draws headless (the
Agg backend, set here once for every test module), and the autouse
fixture :func:`mplcleanup` closes every figure a test leaves open.  The
helpers in ``__all__`` are imported by the test modules
(``from conftest import row``).
"""

import math

import matplotlib
import numpy as np
import pytest
from hypothesis import settings

from optaccel.parameters import load_parameters
from optaccel.sampling import random_moves

__all__ = ["random_moves", "row", "random_joint_states"]

matplotlib.use("Agg")

settings.register_profile("optaccel", derandomize=True, max_examples=300, deadline=None,
                          print_blob=True)
settings.load_profile("optaccel")


def pytest_addoption(parser):
    parser.addoption("--cases", type=int, default=200_000,
                     help="number of random moves for the volume tests")


@pytest.fixture
def cases(request):
    return request.config.getoption("--cases")


@pytest.fixture(autouse=True)
def mplcleanup():
    """Close every matplotlib figure a test leaves open (as python-control's ``mplcleanup``)."""
    yield
    import matplotlib.pyplot as plt

    plt.close("all")


@pytest.fixture(scope="session")
def params():
    """The packaged robot parameters (frozen, so one instance serves every test)."""
    return load_parameters()


def row(move, i):
    """The i-th move of a dict of arrays, as floats (for printing and for plan)."""
    return {k: float(np.asarray(v).reshape(-1)[i]) for k, v in move.items()}


def random_joint_states(params, rng, n):
    """Joint positions over the strokes, with the velocities and accelerations of a fast move."""
    low = np.array([max(a.stroke_min, -math.pi) for a in params.axes])
    high = np.array([min(a.stroke_max, math.pi) for a in params.axes])
    q = rng.uniform(low, high, (n, 4))
    qd = rng.normal(0.0, 1.0, (n, 4)) * [1.0, 0.1, 0.1, 2.0]
    qdd = rng.normal(0.0, 1.0, (n, 4)) * [2.0, 0.5, 0.5, 5.0]
    return q, qd, qdd

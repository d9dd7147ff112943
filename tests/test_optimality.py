# test_optimality.py - the planner's |a| against a linear program over all profiles
"""Optimality: no profile with a smaller peak acceleration exists.

The linear program (:mod:`optaccel.optimality`) minimises the peak
|acceleration| over every piecewise-constant acceleration on N equal
intervals with the same boundary states and velocity limit; its minimum is
never below the true one and exceeds it by the discretisation error.  Hence:
``|a_plan| <= LP <= |a_plan| * (1 + tol(N))`` where ``plan`` succeeds, and
``LP > amax`` where it reports the acceleration limit.
"""

import numpy as np
import pytest
from conftest import random_moves, row

from optaccel import InfeasibleError, plan
from optaccel.optimality import lp_min_peak_acceleration

# Measured discretisation error at N = 300 over these 60 cases: at most 3e-5
# relative (median 6e-6); the bound leaves a margin of 30.  The solver's own
# tolerance bounds the other side.
DISCRETISATION_RTOL = 1e-3
SOLVER_RTOL = 1e-6


def lp_cases():
    move = random_moves(np.random.default_rng(2026), 60)
    return [row(move, i) for i in range(60)]


@pytest.mark.parametrize("move", lp_cases())
def test_plan_matches_linear_program(move):
    """Check |a| of plan against the LP minimum over all piecewise-constant profiles."""
    lp = lp_min_peak_acceleration(**{k: v for k, v in move.items() if k != "amax"})
    try:
        p = plan(**move)
    except InfeasibleError as exc:
        if exc.limit == "velocity":
            # even unbounded acceleration cannot beat the mean velocity
            assert lp == np.inf or lp > move["amax"], (move, lp)
        else:
            assert lp > move["amax"] * (1 - SOLVER_RTOL), (move, lp)
        return
    assert abs(p.a) * (1 - SOLVER_RTOL) <= lp <= abs(p.a) * (1 + DISCRETISATION_RTOL) + 1e-9, (move, p, lp)


def test_linear_program_reference():
    """Check the LP itself on the rest-to-rest triangle, a = 4 D / tf^2."""
    lp = lp_min_peak_acceleration(theta0=0.0, thetaf=1.0, tf=2.0, vmax=10.0, v0=0.0, vf=0.0)
    assert lp == pytest.approx(1.0, rel=1e-3)

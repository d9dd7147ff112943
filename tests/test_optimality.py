# test_optimality.py - the planner's |a| against a linear program over all profiles
"""Optimality: no profile with a smaller peak acceleration exists.

The linear program (scipy's HiGHS) minimises the peak |acceleration| over
every piecewise-constant acceleration on N equal intervals that meets the
same boundary states and the velocity limit.  Its feasible set is a subset
of all profiles, so its minimum is never below the true one; with N
intervals it is above by at most the discretisation error.  Hence:
``|a_plan| <= LP <= |a_plan| * (1 + tol(N))`` where ``plan`` succeeds, and
``LP > amax`` where it reports the acceleration limit.
"""

import numpy as np
import pytest
from scipy.optimize import linprog

from conftest import random_moves, row
from optaccel import InfeasibleError, plan

INTERVALS = 300
# Measured discretisation error at N = 300 over these 60 cases: at most 3e-5
# relative (median 6e-6); the bound leaves a margin of 30.  The solver's own
# tolerance bounds the other side.
DISCRETISATION_RTOL = 1e-3
SOLVER_RTOL = 1e-6


def lp_min_peak_acceleration(theta0, thetaf, tf, vmax, v0, vf, intervals=INTERVALS, **_):
    """Smallest peak |acceleration| over piecewise-constant profiles; inf if none exists."""
    h = tf / intervals
    k = np.arange(intervals)
    n = intervals + 1  # variables: u_0..u_{N-1}, then the peak A
    cost = np.zeros(n)
    cost[-1] = 1.0
    # the velocity after each interval: v0 + h * cumsum(u), within [-vmax, vmax]
    lower = np.tril(np.ones((intervals, intervals))) * h
    a_ub = np.block([[lower, np.zeros((intervals, 1))], [-lower, np.zeros((intervals, 1))],
                     [np.eye(intervals), -np.ones((intervals, 1))],
                     [-np.eye(intervals), -np.ones((intervals, 1))]])
    b_ub = np.concatenate([np.full(intervals, vmax - v0), np.full(intervals, vmax + v0),
                           np.zeros(2 * intervals)])
    # end velocity and end position
    a_eq = np.vstack([np.append(np.full(intervals, h), 0.0),
                      np.append(h * h * (intervals - k - 0.5), 0.0)])
    b_eq = np.array([vf - v0, thetaf - theta0 - v0 * tf])
    result = linprog(cost, A_ub=a_ub, b_ub=b_ub, A_eq=a_eq, b_eq=b_eq,
                     bounds=[(None, None)] * intervals + [(0, None)], method="highs")
    if result.status == 2:
        return np.inf
    assert result.status == 0, result.message
    return result.fun


def lp_cases():
    move = random_moves(np.random.default_rng(2026), 60)
    return [row(move, i) for i in range(60)]


@pytest.mark.parametrize("move", lp_cases())
def test_plan_matches_linear_program(move):
    """Check |a| of plan against the LP minimum over all piecewise-constant profiles."""
    lp = lp_min_peak_acceleration(**move)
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

# optimality.py - the minimum peak acceleration over all profiles, by linear programming
"""An independent check of the planner's optimality: a linear program.

:func:`lp_min_peak_acceleration` minimises the peak ``|acceleration|`` over
every piecewise-constant acceleration on ``N`` equal intervals that meets
the move's boundary states and the velocity limit (scipy's HiGHS).  Its
feasible set is a subset of all profiles, so its minimum is never below the
true one, and it converges to it as ``N`` grows.  It knows nothing of the
paper's three-phase shape: if it finds a smaller peak than
:func:`optaccel.plan`, the planner is not optimal.

This module holds no closed form; see :mod:`optaccel.planner`.
"""

from __future__ import annotations

import math

import numpy as np
from scipy.optimize import linprog

from optaccel.planner import _check_move

__all__ = ["lp_min_peak_acceleration"]


def lp_min_peak_acceleration(theta0, thetaf, tf, *, vmax, v0=0.0, vf=0.0, intervals=300):
    """Smallest peak ``|acceleration|`` of a piecewise-constant profile.

    Parameters
    ----------
    theta0, thetaf, tf, vmax, v0, vf : float
        The move, as for :func:`optaccel.plan` (no acceleration limit).
    intervals : int
        Number ``N`` of equal intervals of constant acceleration.

    Returns
    -------
    float
        The minimum peak ``|acceleration|``; ``inf`` when no such profile
        meets the velocity limit.
    """
    theta0, thetaf, tf, vmax, _, v0, vf = _check_move(theta0, thetaf, tf, vmax, 1.0, v0, vf)
    if int(intervals) != intervals or intervals < 2:
        raise ValueError(f"intervals must be an integer >= 2, got {intervals!r}")
    n = int(intervals)
    h = tf / n
    k = np.arange(n)
    cost = np.zeros(n + 1)  # variables: u_0 .. u_{N-1}, then the peak A
    cost[-1] = 1.0
    # the velocity after each interval, v0 + h * cumsum(u), stays in [-vmax, vmax];
    # velocity is piecewise linear, so the grid points suffice
    lower = np.tril(np.ones((n, n))) * h
    zeros, ones = np.zeros((n, 1)), np.ones((n, 1))
    a_ub = np.block([[lower, zeros], [-lower, zeros], [np.eye(n), -ones], [-np.eye(n), -ones]])
    b_ub = np.concatenate([np.full(n, vmax - v0), np.full(n, vmax + v0), np.zeros(2 * n)])
    # end velocity and end position (exact for piecewise-constant acceleration)
    a_eq = np.vstack([np.append(np.full(n, h), 0.0), np.append(h * h * (n - k - 0.5), 0.0)])
    b_eq = np.array([vf - v0, thetaf - theta0 - v0 * tf])
    result = linprog(cost, A_ub=a_ub, b_ub=b_ub, A_eq=a_eq, b_eq=b_eq,
                     bounds=[(None, None)] * n + [(0, None)], method="highs")
    if result.status == 2:
        return math.inf
    if result.status != 0:
        raise RuntimeError(f"linear program failed: {result.message}")
    return float(result.fun)

# sampling.py - seeded random moves that cover every shape of the planner
"""Seeded random moves for tests, benchmarks and studies.

:func:`random_moves` draws moves over several decades of positions,
velocities and limits, with boundary velocities of every kind and
durations spread around the shortest feasible one, so that triangles,
trapezoids cruising at ``+vmax`` and ``-vmax``, decelerate-first shapes and
infeasible moves all occur.  The test suite and ``make bench`` use it; the
printed-procedure study has its own joint-like distribution
(:func:`optaccel.paper.study_moves`).
"""

from __future__ import annotations

import numpy as np

__all__ = ["random_moves"]


def random_moves(rng, n):
    """Random moves covering every shape of the planner.

    Parameters
    ----------
    rng : numpy.random.Generator
        Seeded source of randomness.
    n : int
        Number of moves.

    Returns
    -------
    dict
        Arrays ``theta0, thetaf, tf, vmax, amax, v0, vf`` of shape ``(n,)``,
        the keyword arguments of :func:`optaccel.plan_batch`.

    Notes
    -----
    ``vmax`` log-uniform on [0.1, 10], ``amax`` log-uniform on [0.1, 100],
    ``theta0`` uniform on [-10, 10]; the displacement of either sign, its
    magnitude log-uniform on [1e-3, 10**1.5], and exactly zero in 5 % of
    the rows.  ``v0`` and ``vf`` uniform on [-vmax, vmax], except that one
    row in eight is at rest, one in eight has ``vf == v0`` and one in eight
    starts at ``v0 = +-vmax``.  ``tf = T * 10**U`` with ``U`` uniform on
    [-0.7, 1] around the time scale ``T = |D|/vmax + vmax/amax + |vf -
    v0|/amax``: about 60 % of the moves are feasible.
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

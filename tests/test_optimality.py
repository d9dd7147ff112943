# test_optimality.py - the planner's |a| against a linear program over all profiles
"""Optimality: no profile with a smaller peak acceleration exists.

The linear program (:mod:`optaccel.optimality`) minimises the peak
|acceleration| over every piecewise-constant acceleration on N equal
intervals with the same boundary states and velocity limit; its minimum is
never below the true one and exceeds it by the discretisation error.  Hence:
``|a_plan| <= LP <= |a_plan| * (1 + tol(N))`` where ``plan`` succeeds, and
``LP > amax`` where it reports the acceleration limit.  The stratified check
(:func:`optaccel.optimality.lp_check`) does the first on every shape of move,
and the strata it declares impossible are never drawn.
"""

import itertools

import numpy as np
import pytest
from conftest import random_moves, row

from optaccel import InfeasibleError, plan, plan_batch
from optaccel.optimality import (
    _DIRECTION_SIGN,
    _DISPLACEMENT_SIGN,
    BELOW_RTOL,
    CHECK_INTERVALS,
    DIRECTIONS,
    DISPLACEMENTS,
    IMPOSSIBLE_STRATA,
    MOVES_PER_STRATUM,
    SHAPES,
    _excess,
    lp_check,
    lp_min_peak_acceleration,
)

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


# The stratified check (optaccel.optimality.lp_check), as the book and the report run it.
# Measured with its defaults (N = 100, 30 moves in each of 8 strata): the LP is at most 3.9e-2
# above the planner, on a trapezoid whose ramps last 2.3 intervals; triangles at most 1e-4.
# The bound leaves a margin of 2.5.
STRATUM_DISCRETISATION_RTOL = 0.1


@pytest.fixture(scope="module")
def check():
    return lp_check()


def test_strata_filled_to_quota(check):
    """Check every possible stratum has its quota and every impossible one is empty, with a reason."""
    keys = [(s.shape, s.direction, s.displacement) for s in check.strata]
    assert keys == list(itertools.product(SHAPES, DIRECTIONS, DISPLACEMENTS))
    assert check.moves_per_stratum == MOVES_PER_STRATUM and check.intervals == CHECK_INTERVALS
    for stratum in check.strata:
        key = (stratum.shape, stratum.direction, stratum.displacement)
        if key in IMPOSSIBLE_STRATA:
            assert not stratum.possible and stratum.reason == IMPOSSIBLE_STRATA[key], stratum
            assert stratum.found == stratum.compared == 0, (key, stratum.moves)
        else:
            assert stratum.possible and stratum.compared == MOVES_PER_STRATUM <= stratum.found, (key, stratum.found)
    assert len(check.possible) == 8 and len(check.impossible) == 4
    assert check.complete and check.drawn >= 20_000
    # both boundary kinds occur where rest-to-rest is possible (D and a of the same sign)
    for stratum in check.possible:
        rest_possible = _DISPLACEMENT_SIGN[stratum.displacement] == _DIRECTION_SIGN[stratum.direction]
        assert (stratum.rest_to_rest > 0) == rest_possible, (stratum.shape, stratum.direction,
                                                            stratum.displacement, stratum.rest_to_rest)
        assert stratum.rest_to_rest < stratum.compared, stratum


@pytest.mark.parametrize("key", [k for k in itertools.product(SHAPES, DIRECTIONS, DISPLACEMENTS)
                                 if k not in IMPOSSIBLE_STRATA])
def test_linear_program_never_below_on_stratum(check, key):
    """Check the LP is never below the planner's |a| on a stratum, and above it by discretisation only."""
    (stratum,) = [s for s in check.strata if (s.shape, s.direction, s.displacement) == key]
    for move, excess in zip(stratum.moves, stratum.excess, strict=True):
        p = plan(**move)
        assert p.case == key[0] and np.sign(p.a) == _DIRECTION_SIGN[key[1]], (key, move, p)
        assert np.sign(move["thetaf"] - move["theta0"]) == _DISPLACEMENT_SIGN[key[2]], (key, move)
        assert -BELOW_RTOL <= excess <= STRATUM_DISCRETISATION_RTOL, (key, move, excess)
    assert stratum.below == 0, (key, stratum.excess)


def _trapezoid_signs(move):
    """Sign of a and of D on the trapezoids that plan_batch finds among the moves."""
    batch = plan_batch(**move)
    rows = np.flatnonzero(batch.case == "trapezoid")
    return rows, np.sign(batch.a[rows]), np.sign(move["thetaf"] - move["theta0"])[rows]


def test_impossible_strata_never_drawn():
    """Check no trapezoid among 20 000 random moves has D = 0 or D of the sign opposite its a."""
    move = random_moves(np.random.default_rng(2027), 20_000)
    rows, a_sign, d_sign = _trapezoid_signs(move)
    assert rows.size > 2000, rows.size  # enough trapezoids to be evidence
    bad = np.flatnonzero(a_sign != d_sign)
    assert bad.size == 0, [row(move, rows[i]) for i in bad[:3]]


def test_impossible_strata_at_the_argument_edge():
    """Check the same where the argument is tight: v0 and vf at +-vmax, where a ramp's mean is 0."""
    rng = np.random.default_rng(2028)
    n = 20_000
    vmax = 10.0 ** rng.uniform(-1, 1, n)
    tf = 10.0 ** rng.uniform(-1, 1, n)
    move = dict(theta0=np.zeros(n), thetaf=rng.uniform(-2, 2, n) * vmax * tf, tf=tf, vmax=vmax,
                amax=np.full(n, 1e6), v0=rng.choice([-1.0, 1.0], n) * vmax,
                vf=rng.choice([-1.0, 1.0], n) * vmax)
    rows, a_sign, d_sign = _trapezoid_signs(move)
    assert rows.size > 2000, rows.size
    bad = np.flatnonzero(a_sign != d_sign)
    assert bad.size == 0, [row(move, rows[i]) for i in bad[:3]]


def test_short_move_in_scaled_units():
    """Check the LP of an 8 ms move is not below the planner at N = 300.

    Given in the move's own units, HiGHS's absolute tolerances put it 2e-5 below (measured):
    why lp_min_peak_acceleration solves in units of tf and vmax.
    """
    move = dict(theta0=-5.664115083551895, thetaf=-5.664115083551895, tf=0.007815508389311419,
                vmax=0.21592963626332015, amax=77.03694757418938, v0=-0.13084239707099637,
                vf=-0.10262748030128964)
    excess = _excess(move, 300)
    assert -BELOW_RTOL <= excess <= 1e-4, (move, excess)


@pytest.mark.parametrize("kwargs", [dict(moves_per_stratum=0), dict(moves_per_stratum=2.5), dict(draws=0)])
def test_lp_check_rejects_bad_counts(kwargs):
    """Check lp_check refuses a quota or a batch that is not a positive integer."""
    with pytest.raises(ValueError, match="integer >= 1"):
        lp_check(**kwargs)

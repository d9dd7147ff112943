# optimality.py - the minimum peak acceleration over all profiles, by linear programming
"""An independent check of the planner's optimality: a linear program.

:func:`lp_min_peak_acceleration` minimises the peak ``|acceleration|`` over
every piecewise-constant acceleration on ``N`` equal intervals that meets
the move's boundary states and the velocity limit (scipy's HiGHS).  Its
feasible set is a subset of all profiles, so its minimum is never below the
true one, and it converges to it as ``N`` grows.  It knows nothing of the
paper's three-phase shape: if it finds a smaller peak than
:func:`optaccel.plan`, the planner is not optimal.

:func:`lp_check` runs that comparison stratified by the shape of the
planner's profile (:class:`LPCheck`, one :class:`LPStratum` per shape,
direction and sign of the displacement), with the strata that no move can
reach named and explained (:data:`IMPOSSIBLE_STRATA`).

This module holds no closed form; see :mod:`optaccel.planner`.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass

import numpy as np

from optaccel.buildcache import shared
from optaccel.planner import _check_move, plan, plan_batch
from optaccel.sampling import random_moves

__all__ = [
    "BELOW_RTOL",
    "SHAPES",
    "DIRECTIONS",
    "DISPLACEMENTS",
    "IMPOSSIBLE_STRATA",
    "MOVES_PER_STRATUM",
    "CHECK_SEED",
    "CHECK_INTERVALS",
    "LPStratum",
    "LPCheck",
    "lp_min_peak_acceleration",
    "lp_check",
]

#: The linear program's minimum counts as below the planner's ``|a|`` when it
#: is below ``|a| * (1 - BELOW_RTOL)``: HiGHS meets its constraints to about
#: 1e-7, and in the units :func:`lp_check` solves in, that is relative.
BELOW_RTOL = 1e-6

#: The planner's shapes (:attr:`optaccel.planner.BatchPlan.case` of a feasible move).
SHAPES = ("triangle", "trapezoid")

#: The sign of the first phase's acceleration ``a``: positive, negative.
DIRECTIONS = ("accelerate-first", "decelerate-first")

#: The sign of the displacement ``D = thetaf - theta0``.
DISPLACEMENTS = ("positive", "zero", "negative")

# A ramp between v0 (or vf) and +vmax has the mean velocity (v0 + vmax)/2 >= 0, so
# D >= vmax (t2 - t1) >= 0; D = 0 would need v0 = vf = -vmax and no cruise, a move whose
# least-|a| profile is the triangle through v = 0, not a trapezoid.  Mirrored for -vmax.
_CRUISE_UP = ("it cruises at +vmax and, as |v0|, |vf| <= vmax, neither ramp has a negative mean "
              "velocity: D > 0")
_CRUISE_DOWN = ("it cruises at -vmax and, as |v0|, |vf| <= vmax, neither ramp has a positive mean "
                "velocity: D < 0")

#: The strata ``(shape, direction, displacement)`` no valid move reaches, and why.
IMPOSSIBLE_STRATA = {
    ("trapezoid", "accelerate-first", "zero"): _CRUISE_UP,
    ("trapezoid", "accelerate-first", "negative"): _CRUISE_UP,
    ("trapezoid", "decelerate-first", "positive"): _CRUISE_DOWN,
    ("trapezoid", "decelerate-first", "zero"): _CRUISE_DOWN,
}

#: Moves compared in each possible stratum by :func:`lp_check` by default.
MOVES_PER_STRATUM = 30

#: Default seed of the random moves of :func:`lp_check`.
CHECK_SEED = 7

#: Default ``N`` of :func:`lp_check`.  One linear program takes about 25 ms
#: at ``N = 100`` and 220 ms at ``N = 300`` (HiGHS, one core), so the 240
#: programs of the default check take about 6.5 s at 100 and would take
#: about a minute at 300.
CHECK_INTERVALS = 100

_DIRECTION_SIGN = {"accelerate-first": 1.0, "decelerate-first": -1.0}
_DISPLACEMENT_SIGN = {"positive": 1.0, "zero": 0.0, "negative": -1.0}
# lp_check draws at most this many batches of `draws` random moves
_MAX_BATCHES = 20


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

    Notes
    -----
    The program is solved in units where ``tf = 1`` and ``vmax = 1`` (time
    ``tf``, position ``vmax * tf``) and its minimum scaled back by ``vmax /
    tf``: HiGHS's tolerances are absolute, and in a move's own units a
    short move (``tf = 8 ms``) would put the minimum 2e-5 below the true one.
    """
    from scipy.optimize import linprog  # imported on first use (scipy.optimize: 0.9 s)
    theta0, thetaf, tf, vmax, _, v0, vf = _check_move(theta0, thetaf, tf, vmax, 1.0, v0, vf)
    if int(intervals) != intervals or intervals < 2:
        raise ValueError(f"intervals must be an integer >= 2, got {intervals!r}")
    scale = vmax / tf
    distance, v0, vf = (thetaf - theta0) / (vmax * tf), v0 / vmax, vf / vmax
    theta0, thetaf, tf, vmax = 0.0, distance, 1.0, 1.0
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
    return float(result.fun) * scale


@dataclass(frozen=True)
class LPStratum:
    """The linear program against the planner on the moves of one shape.

    Attributes
    ----------
    shape : str
        One of :data:`SHAPES`: the planner's profile.
    direction : str
        One of :data:`DIRECTIONS`: the sign of its first phase's ``a``.
    displacement : str
        One of :data:`DISPLACEMENTS`: the sign of ``thetaf - theta0``.
    reason : str
        Why no move has this shape (:data:`IMPOSSIBLE_STRATA`); empty for
        a stratum that moves can reach.
    found : int
        Moves of this stratum among all the random moves drawn.
    moves : tuple of dict
        The moves compared (keyword arguments of :func:`optaccel.plan`).
    excess : tuple of float
        Per move, the linear program's minimum over the planner's ``|a|``,
        minus 1.
    """

    shape: str
    direction: str
    displacement: str
    reason: str
    found: int
    moves: tuple
    excess: tuple

    @property
    def possible(self):
        """Whether a valid move can have this shape (no :attr:`reason`)."""
        return not self.reason

    @property
    def compared(self):
        """Number of moves compared."""
        return len(self.moves)

    @property
    def below(self):
        """Moves where the program is below ``|a|`` beyond :data:`BELOW_RTOL`."""
        return sum(e < -BELOW_RTOL for e in self.excess)

    @property
    def largest_excess(self):
        """Largest :attr:`excess` (NaN when nothing was compared)."""
        return max(self.excess, default=math.nan)

    @property
    def smallest_excess(self):
        """Smallest :attr:`excess` (NaN when nothing was compared)."""
        return min(self.excess, default=math.nan)

    @property
    def rest_to_rest(self):
        """Compared moves that start and end at rest (``v0 = vf = 0``)."""
        return sum(m["v0"] == 0.0 and m["vf"] == 0.0 for m in self.moves)

    @property
    def at_velocity_limit(self):
        """Compared moves that start or end at ``|v| = vmax``."""
        return sum(max(abs(m["v0"]), abs(m["vf"])) == m["vmax"] for m in self.moves)


@dataclass(frozen=True)
class LPCheck:
    """The result of :func:`lp_check`: one stratum per shape of move.

    Attributes
    ----------
    strata : tuple of LPStratum
        Every ``(shape, direction, displacement)`` of :data:`SHAPES`,
        :data:`DIRECTIONS` and :data:`DISPLACEMENTS`, in that order,
        possible or not.
    moves_per_stratum : int
        The quota of moves compared in each stratum.
    intervals : int
        ``N`` of :func:`lp_min_peak_acceleration`.
    drawn : int
        Random moves drawn to fill the strata.
    seed : int
        Seed of the random moves.
    """

    strata: tuple
    moves_per_stratum: int
    intervals: int
    drawn: int
    seed: int

    @property
    def possible(self):
        """The strata that moves can reach."""
        return tuple(s for s in self.strata if s.possible)

    @property
    def impossible(self):
        """The strata that no move can reach (:data:`IMPOSSIBLE_STRATA`)."""
        return tuple(s for s in self.strata if not s.possible)

    @property
    def compared(self):
        """Moves compared, over all strata."""
        return sum(s.compared for s in self.strata)

    @property
    def below(self):
        """Moves where the program is below the planner, over all strata."""
        return sum(s.below for s in self.strata)

    @property
    def largest_excess(self):
        """Largest excess over all strata (NaN when nothing was compared)."""
        return max((s.largest_excess for s in self.strata if s.compared), default=math.nan)

    @property
    def complete(self):
        """Whether each possible stratum is full and each impossible one empty."""
        return (all(s.compared == self.moves_per_stratum for s in self.possible)
                and not any(s.found for s in self.impossible))

    @property
    def holds(self):
        """Whether the check is :attr:`complete` and no move is below."""
        return self.complete and self.below == 0


@shared("lp_check")
def lp_check(moves_per_stratum=MOVES_PER_STRATUM, *, seed=CHECK_SEED, intervals=CHECK_INTERVALS,
             draws=20_000):
    """The planner's ``|a|`` against the linear program, by shape of move.

    Parameters
    ----------
    moves_per_stratum : int
        Moves compared in each stratum that moves can reach.
    seed : int
        Seed of the random moves (:func:`optaccel.sampling.random_moves`).
    intervals : int
        ``N`` of :func:`lp_min_peak_acceleration`.
    draws : int
        Random moves per batch: batches are drawn and sorted into strata
        by :func:`optaccel.plan_batch` until every possible stratum has
        its quota (at least one batch, at most 20).

    Returns
    -------
    LPCheck
        One :class:`LPStratum` per ``(shape, direction, displacement)``.

    Notes
    -----
    A move is compared when the planner finds a profile (within
    ``amax``) with ``a != 0``: a move at constant velocity needs no
    acceleration, nor does the program.  The strata take the first moves
    of each shape in the order drawn, so their boundary velocities are
    those of :func:`optaccel.sampling.random_moves` (some at rest, some
    at ``+-vmax``).  Moves drawn into an impossible stratum would be
    compared too, and make the check incomplete.

    Each program is solved in units of ``tf`` and ``vmax``
    (:func:`lp_min_peak_acceleration`): in a move's own units HiGHS's
    absolute tolerances put a short move (``tf = 8 ms``) 2e-5 below the
    planner at ``N = 300`` -- constraints met only to the solver's
    tolerance, not a better profile.
    """
    for name, value in (("moves_per_stratum", moves_per_stratum), ("draws", draws)):
        if int(value) != value or value < 1:
            raise ValueError(f"{name} must be an integer >= 1, got {value!r}")
    quota, draws = int(moves_per_stratum), int(draws)
    keys = tuple(itertools.product(SHAPES, DIRECTIONS, DISPLACEMENTS))
    chosen = {key: [] for key in keys}
    found = dict.fromkeys(keys, 0)
    rng = np.random.default_rng(seed)
    drawn = 0
    while drawn == 0 or (drawn < _MAX_BATCHES * draws and any(
            len(chosen[key]) < quota for key in keys if key not in IMPOSSIBLE_STRATA)):
        moves = random_moves(rng, draws)
        batch = plan_batch(**moves)
        drawn += draws
        compared = batch.feasible & (batch.a != 0)
        direction = np.sign(np.where(compared, batch.a, 0.0))
        displacement = np.sign(moves["thetaf"] - moves["theta0"])
        for key in keys:
            shape, first, sign = key
            rows = np.flatnonzero(compared & (batch.case == shape) & (direction == _DIRECTION_SIGN[first])
                                  & (displacement == _DISPLACEMENT_SIGN[sign]))
            found[key] += rows.size
            chosen[key] += [{name: float(values[i]) for name, values in moves.items()}
                            for i in rows[:quota - len(chosen[key])]]
    strata = tuple(
        LPStratum(*key, IMPOSSIBLE_STRATA.get(key, ""), found[key], tuple(chosen[key]),
                  tuple(_excess(move, intervals) for move in chosen[key]))
        for key in keys)
    return LPCheck(strata, quota, int(intervals), drawn, seed)


def _excess(move, intervals):
    """The program's minimum over the planner's ``|a|``, minus 1."""
    lp = lp_min_peak_acceleration(move["theta0"], move["thetaf"], move["tf"], vmax=move["vmax"],
                                  v0=move["v0"], vf=move["vf"], intervals=intervals)
    return lp / abs(plan(**move).a) - 1.0

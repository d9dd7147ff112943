# paper.py - the planning procedure exactly as printed in the paper
"""The paper's procedure of Sec. 2, transcribed without corrections.

:func:`plan_as_printed` follows the text step by step so that the book can
set it beside the corrected :func:`optaccel.plan`:

1. branch rule: Case A when ``v0 + amax*tf/2 <= vmax``, else Case B;
2. Case A, ``vf == v0``: eq. 11, ``t1 = t2 = tf/2``,
   ``a = 4/tf**2 * (thetaf - theta0 - v0*tf)``;
3. Case A, ``vf != v0``: eqs. 12-13 with the denominator as printed,
   ``t1 = (-k1 +- sqrt(k1**2 - 4*(vf - v0)*k2)) / (2*c)``; only roots with
   ``0 <= t1 <= tf`` count (the smaller ``|a|`` if both do), then
   ``a = (vf - v0)/(2*t1 - tf)``;
4. Case B: eq. 15 with ``vc = vmax``, valid if ``0 <= t1 <= t2 < tf``;
5. in both cases the result is rejected if ``|a| > amax`` (the text says
   "a exceeds amax"; we read it as the magnitude).

Nothing else is checked -- in particular not the velocity of a Case-A
profile, nor its boundary conditions: that is the point of the comparison.

:func:`plan_as_printed_batch` is the same procedure on numpy arrays, and
:func:`compare_with_corrected` runs it beside :func:`optaccel.plan_batch`
over 10**6 seeded random moves (:func:`study_moves`), counting each kind of
failure with its cause, in all and by setting (:data:`STUDY_SETTINGS`; the
paper's own is rest to rest with positive displacement) -- the study behind
the book's table.  :func:`book_moves_as_printed` applies the same rules to
the joint moves of the book's experiments (Fig. 8, the gate move).
This module holds no corrected code; see :mod:`optaccel.planner`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from optaccel.planner import (
    _broadcast_moves,
    _check_move,
    _chunk_of,
    _distinct,
    _valid_moves,
    plan_batch,
)
from optaccel.profiles import TProfile, _end_state

__all__ = ["PrintedResult", "plan_as_printed", "PrintedBatch", "plan_as_printed_batch",
           "PRINTED_REASONS", "STUDY_GROUPS", "STUDY_RTOL", "study_moves", "FailureKind",
           "STUDY_SETTINGS", "SettingCount", "PrintedStudy", "compare_with_corrected", "BookMove",
           "book_moves_as_printed"]


@dataclass(frozen=True)
class PrintedResult:
    """Outcome of the printed procedure.

    Attributes
    ----------
    branch : str
        ``"A"`` or ``"B"``, by the paper's rule ``v0 + amax*tf/2 <= vmax``.
    equation : str
        The equation that produced the numbers: ``"11"``, ``"13"`` or ``"15"``.
    profile : TProfile or None
        The profile, or None where the procedure yields no valid one.
    reason : str or None
        Why there is no profile (None when there is one).
    """

    branch: str
    equation: str
    profile: TProfile | None
    reason: str | None


def plan_as_printed(theta0, thetaf, tf, *, vmax, amax, v0=0.0, vf=0.0):
    """Run the paper's Sec. 2 procedure as printed; see the module docstring.

    Parameters
    ----------
    theta0, thetaf : float
        Start and end position (joint units, e.g. rad or m).
    tf : float
        Duration of the move [s], > 0.
    vmax, amax : float
        Velocity and acceleration limits (> 0), units per s and per s**2.
    v0, vf : float, optional
        Start and end velocity, ``|v0|, |vf| <= vmax``.  Default 0.

    Returns
    -------
    PrintedResult
        Never raises for a move the procedure cannot plan (``reason`` says
        why), only for invalid input (``ValueError``, as :func:`optaccel.plan`:
        the same rule decides what a valid move is).
    """
    move = _check_move(theta0, thetaf, tf, vmax, amax, v0, vf)
    # numpy scalars: IEEE arithmetic (an overflow gives inf, 1/0 gives inf)
    # as in plan_as_printed_batch, where Python floats would raise
    theta0, thetaf, tf, vmax, amax, v0, vf = (np.float64(x) for x in move)
    with np.errstate(all="ignore"):
        if v0 + 0.5 * amax * tf <= vmax:
            return _case_a(theta0, thetaf, tf, amax, v0, vf)
        return _case_b(theta0, thetaf, tf, vmax, amax, v0, vf)


def _result(branch, equation, theta0, thetaf, tf, v0, vf, t1, t2, a, amax):
    if not (math.isfinite(a) and math.isfinite(t1) and math.isfinite(t2)):
        return PrintedResult(branch, equation, None, f"eq. {equation} gives a non-finite value")
    if abs(a) > amax:
        needed, limit = _distinct(float(abs(a)), float(amax), 6)
        return PrintedResult(branch, equation, None, f"|a| = {needed} exceeds amax = {limit}")
    profile = TProfile(*(float(x) for x in (theta0, thetaf, tf, v0, vf, t1, t2, a, v0 + a * t1)),
                       "triangle" if t1 == t2 else "trapezoid")
    return PrintedResult(branch, equation, profile, None)


def _case_a(theta0, thetaf, tf, amax, v0, vf):
    if vf == v0:  # eq. 11
        a = 4.0 / tf ** 2 * (thetaf - theta0 - v0 * tf)
        return _result("A", "11", theta0, thetaf, tf, v0, vf, 0.5 * tf, 0.5 * tf, a, amax)
    c = theta0 - thetaf + v0 * tf  # eq. 9
    k1 = -2.0 * (vf * tf - v0 * tf + c)  # eq. 12
    k2 = 0.5 * (vf - v0) * tf ** 2 + c * tf
    discriminant = k1 ** 2 - 4.0 * (vf - v0) * k2
    if discriminant < 0.0:
        return PrintedResult("A", "13", None, "eq. 13 has no real root (negative discriminant)")
    if c == 0.0:
        return PrintedResult("A", "13", None, "eq. 13 divides by c = theta0 - thetaf + v0*tf = 0")
    candidates = []
    for root in ((-k1 + math.sqrt(discriminant)) / (2.0 * c),
                 (-k1 - math.sqrt(discriminant)) / (2.0 * c)):  # eq. 13, denominator as printed
        if 0.0 <= root <= tf and 2.0 * root != tf:
            candidates.append((abs((vf - v0) / (2.0 * root - tf)), root))
    if not candidates:
        return PrintedResult("A", "13", None, "eq. 13 has no root with 0 <= t1 <= tf")
    _, t1 = min(candidates)
    a = (vf - v0) / (2.0 * t1 - tf)
    return _result("A", "13", theta0, thetaf, tf, v0, vf, t1, t1, a, amax)


def _case_b(theta0, thetaf, tf, vmax, amax, v0, vf):
    vc = vmax  # the text puts the cruise at the velocity limit
    num = theta0 - thetaf + vc * tf
    squares = (vc - v0) ** 2 + (vf - vc) ** 2
    if num == 0.0 or squares == 0.0:
        return PrintedResult("B", "15", None, "eq. 15 divides by zero")
    t1 = 2.0 * num * (vc - v0) / squares  # eq. 15
    t2 = tf + 2.0 * num * (vf - vc) / squares
    a = squares / (2.0 * num)
    if not 0.0 <= t1 <= t2 < tf:
        return PrintedResult("B", "15", None,
                             f"eq. 15 gives t1 = {t1:.6g}, t2 = {t2:.6g}, outside 0 <= t1 <= t2 < tf")
    return _result("B", "15", theta0, thetaf, tf, v0, vf, t1, t2, a, amax)


#: The values of :attr:`PrintedBatch.reason`: ``"profile"`` where the printed
#: procedure gives one, else why it gives none.
PRINTED_REASONS = (
    "profile",
    "an equation gives a non-finite value",
    "|a| exceeds amax",
    "eq. 13 has no real root (negative discriminant)",
    "eq. 13 divides by c = 0",
    "eq. 13 has no root with 0 <= t1 <= tf",
    "eq. 15 divides by zero",
    "eq. 15 gives t1, t2 outside 0 <= t1 <= t2 < tf",
    "invalid input",
)


@dataclass(frozen=True)
class PrintedBatch:
    """The printed procedure's outcome for arrays of moves.

    Attributes
    ----------
    case_a : ndarray of bool
        The paper's branch rule ``v0 + amax*tf/2 <= vmax`` (else Case B).
    equation : ndarray of int
        The equation that produced the numbers: 11, 13 or 15 (0 for an
        invalid row).
    reason : ndarray of str (object)
        One of the strings of :data:`PRINTED_REASONS` per row:
        ``"profile"`` where there is a profile, ``"invalid input"`` where
        :func:`plan_as_printed` raises ``ValueError``.  The convention of
        :attr:`optaccel.planner.BatchPlan.case`: one status string per row
        from a documented tuple.
    t1, t2, a, vc : ndarray of float
        The profile; NaN where there is none.
    """

    case_a: np.ndarray
    equation: np.ndarray
    reason: np.ndarray
    t1: np.ndarray
    t2: np.ndarray
    a: np.ndarray
    vc: np.ndarray

    @property
    def has_profile(self):
        """Boolean array, True where the procedure returns a profile."""
        return self.reason == PRINTED_REASONS[0]


def plan_as_printed_batch(theta0, thetaf, tf, *, vmax, amax, v0=0.0, vf=0.0):
    """Vectorised :func:`plan_as_printed`, with broadcasting.

    The same arithmetic in the same order as the scalar procedure, so that
    both give the same branch, equation, verdict and numbers row by row.
    Never raises for a row: invalid rows (those for which
    :func:`plan_as_printed` raises) get reason ``"invalid input"``.

    Parameters
    ----------
    theta0, thetaf : array_like of float
        Start and end positions (joint units, e.g. rad or m).
    tf : array_like of float
        Durations of the moves [s].
    vmax, amax : array_like of float
        Velocity and acceleration limits, units per s and per s**2.
    v0, vf : array_like of float, optional
        Start and end velocities.  Default 0.

    Returns
    -------
    PrintedBatch
        Arrays of the broadcast shape of the inputs.

    Raises
    ------
    ValueError
        An input that is not real numbers, as for :func:`optaccel.plan_batch`.
    """
    case_a, equation, reason, t1, t2, a, vc = _printed_batch(theta0, thetaf, tf, vmax, amax, v0, vf)
    reason = _REASON_OBJECTS[reason.reshape(-1)].reshape(reason.shape)  # 0-d stays an array
    return PrintedBatch(case_a, equation, reason, t1, t2, a, vc)


_REASON_OBJECTS = np.array(PRINTED_REASONS, dtype=object)
_INVALID = PRINTED_REASONS.index("invalid input")


def _printed_batch(theta0, thetaf, tf, vmax, amax, v0, vf):
    """:func:`plan_as_printed_batch` with the reasons as indices into :data:`PRINTED_REASONS`."""
    arrays, shape = _broadcast_moves(theta0, thetaf, tf, vmax, amax, v0, vf)
    everything = slice(0, math.prod(shape))
    theta0, thetaf, tf, vmax, amax, v0, vf = (_chunk_of(x, shape, everything).reshape(shape)
                                              for x in arrays)
    with np.errstate(all="ignore"):
        valid = _valid_moves(theta0, thetaf, tf, vmax, amax, v0, vf)
        case_a = v0 + 0.5 * amax * tf <= vmax
        equal = vf == v0
        # Case A, eq. 11
        a11 = 4.0 / tf ** 2 * (thetaf - theta0 - v0 * tf)
        # Case A, eqs. 12-13 with the printed denominator 2c
        c = theta0 - thetaf + v0 * tf
        k1 = -2.0 * (vf * tf - v0 * tf + c)
        k2 = 0.5 * (vf - v0) * tf ** 2 + c * tf
        discriminant = k1 ** 2 - 4.0 * (vf - v0) * k2
        root = np.sqrt(discriminant)
        roots = ((-k1 + root) / (2.0 * c), (-k1 - root) / (2.0 * c))
        usable = [(0.0 <= r) & (r <= tf) & (2.0 * r != tf) for r in roots]
        size = [np.abs((vf - v0) / (2.0 * r - tf)) for r in roots]
        # min over (|a|, root) pairs, as the scalar procedure
        first = usable[0] & ~(usable[1] & ((size[1] < size[0])
                                           | ((size[1] == size[0]) & (roots[1] < roots[0]))))
        t1_13 = np.where(first, roots[0], roots[1])
        a13 = (vf - v0) / (2.0 * t1_13 - tf)
        reason13 = np.select([discriminant < 0.0, c == 0.0, ~(usable[0] | usable[1])], [3, 4, 5], 0)
        # Case B, eq. 15 with vc = vmax
        num = theta0 - thetaf + vmax * tf
        squares = (vmax - v0) ** 2 + (vf - vmax) ** 2
        t1_15 = 2.0 * num * (vmax - v0) / squares
        t2_15 = tf + 2.0 * num * (vf - vmax) / squares
        a15 = squares / (2.0 * num)
        reason15 = np.select([(num == 0.0) | (squares == 0.0),
                              ~((0.0 <= t1_15) & (t1_15 <= t2_15) & (t2_15 < tf))], [6, 7], 0)

        equation = np.where(case_a, np.where(equal, 11, 13), 15)
        t1 = np.select([equation == 11, equation == 13], [0.5 * tf, t1_13], t1_15)
        t2 = np.select([equation == 11, equation == 13], [0.5 * tf, t1_13], t2_15)
        a = np.select([equation == 11, equation == 13], [a11, a13], a15)
        reason = np.select([equation == 11, equation == 13], [0, reason13], reason15)
        # the checks of the scalar _result, in its order
        finite = np.isfinite(a) & np.isfinite(t1) & np.isfinite(t2)
        reason = np.where(reason == 0, np.where(~finite, 1, np.where(np.abs(a) > amax, 2, 0)), reason)
        reason = np.where(valid, reason, _INVALID)
        equation = np.where(valid, equation, 0)
        none = reason != 0
        t1, t2, a = (np.where(none, np.nan, x) for x in (t1, t2, a))
        vc = v0 + a * t1
    return case_a & valid, equation, reason, t1, t2, a, vc


#: Groups of :func:`study_moves` by boundary velocities.
STUDY_GROUPS = ("rest to rest", "equal boundary velocities", "different boundary velocities")

#: Settings of a move by its boundary conditions (:attr:`PrintedStudy.by_setting`,
#: :attr:`BookMove.setting`): from rest to rest by the sign of the displacement
#: -- a positive one is the paper's own setting -- else the last two groups of
#: :data:`STUDY_GROUPS` (``v0 = vf`` not both zero, and ``v0 != vf``).
STUDY_SETTINGS = ("rest to rest, positive displacement", "rest to rest, negative displacement",
                  "rest to rest, no displacement", "equal boundary velocities",
                  "different boundary velocities")

#: Relative tolerance of the study's checks (limits and end state).
STUDY_RTOL = 1e-9


def study_moves(rng, n):
    """Random moves of a robot joint for the printed-procedure study.

    Parameters
    ----------
    rng : numpy.random.Generator
        The source of randomness (seed it for a reproducible sample).
    n : int
        Number of moves.

    Returns
    -------
    moves : dict of str to ndarray
        ``theta0, thetaf, tf, vmax, amax, v0, vf``, each of shape ``(n,)``.
    group : ndarray of int
        Index into :data:`STUDY_GROUPS` for each move.

    Notes
    -----
    The distribution, in SI units of a rotary joint (rad, s):

    * ``vmax`` log-uniform on [0.5, 5] rad/s, ``amax`` log-uniform on
      [1, 50] rad/s**2;
    * ``theta0`` uniform on [-pi, pi]; the displacement ``thetaf - theta0``
      of either sign with equal probability, its magnitude log-uniform on
      [0.01, 5] rad;
    * boundary velocities: a third of the moves from rest to rest, a third
      with ``v0 = vf`` uniform on [-vmax, vmax], a third with ``v0`` and
      ``vf`` independent and uniform on [-vmax, vmax];
    * ``tf = T * 10**U`` with ``U`` uniform on [-0.5, 0.7] and ``T =
      |D|/vmax + vmax/amax + |vf - v0|/amax`` a time scale of the move, so
      that about 60 % of the moves are feasible and the triangle, the
      cruise at either limit and the infeasible move all occur.

    The units matter: the printed eq. 13 is not dimensionally consistent,
    so its errors depend on them.
    """
    vmax = 10.0 ** rng.uniform(math.log10(0.5), math.log10(5.0), n)
    amax = 10.0 ** rng.uniform(0.0, math.log10(50.0), n)
    theta0 = rng.uniform(-math.pi, math.pi, n)
    distance = rng.choice([-1.0, 1.0], n) * 10.0 ** rng.uniform(-2.0, math.log10(5.0), n)
    group = rng.integers(0, len(STUDY_GROUPS), n)
    v0 = rng.uniform(-1.0, 1.0, n) * vmax
    vf = rng.uniform(-1.0, 1.0, n) * vmax
    v0[group == 0] = 0.0
    vf[group == 0] = 0.0
    vf[group == 1] = v0[group == 1]
    scale = np.abs(distance) / vmax + vmax / amax + np.abs(vf - v0) / amax
    tf = scale * 10.0 ** rng.uniform(-0.5, 0.7, n)
    moves = dict(theta0=theta0, thetaf=theta0 + distance, tf=tf, vmax=vmax, amax=amax, v0=v0, vf=vf)
    return moves, group


@dataclass(frozen=True)
class FailureKind:
    """One kind of failure of the printed procedure.

    Attributes
    ----------
    label : str
        ``"a"`` to ``"e"``.
    name : str
        Short name of the kind.
    cause : str
        Why the printed procedure fails in this way.
    count : int
        Moves that fail in this way (a move may fail in several ways).
    eligible : int
        Moves where this failure can occur (see :func:`compare_with_corrected`).
    fraction, fraction_of_eligible : float
        ``count / n`` and ``count / eligible`` (0 if none is eligible).
    breakdown : tuple of (str, int)
        The failures split by the step of the procedure that makes them;
        the counts add up to ``count``.
    by_group : tuple of (str, int)
        The failures in each group of :data:`STUDY_GROUPS`.
    """

    label: str
    name: str
    cause: str
    count: int
    eligible: int
    fraction: float
    fraction_of_eligible: float
    breakdown: tuple
    by_group: tuple


@dataclass(frozen=True)
class SettingCount:
    """The study's counts for the moves of one setting.

    Attributes
    ----------
    setting : str
        One of :data:`STUDY_SETTINGS`.
    moves : int
        Moves in this setting.
    feasible : int
        Of them, the moves that :func:`optaccel.plan` solves.
    printed_profiles : int
        The moves where the printed procedure returns a profile.
    printed_correct : int
        The moves where that profile is correct (as
        :attr:`PrintedStudy.printed_correct`).
    failures : tuple of (str, int)
        Moves failing in each kind (a) to (e), by :attr:`FailureKind.name`.
    breakdown : tuple of (str, tuple of (str, int))
        By kind name, the steps of :attr:`FailureKind.breakdown` that make
        its failures in this setting (those with none left out).
    """

    setting: str
    moves: int
    feasible: int
    printed_profiles: int
    printed_correct: int
    failures: tuple
    breakdown: tuple

    @property
    def exact(self):
        """True when the printed procedure is correct on every feasible move."""
        return self.printed_correct == self.feasible


@dataclass(frozen=True)
class PrintedStudy:
    """Result of :func:`compare_with_corrected`.

    Attributes
    ----------
    n, seed : int
        Number of moves and the seed of their generator.
    distribution : str
        Where the moves come from (:func:`study_moves`).
    group_sizes : tuple of (str, int)
        Moves in each group of :data:`STUDY_GROUPS`.
    feasible : int
        Moves that :func:`optaccel.plan` solves.
    printed_profiles : int
        Moves where the printed procedure returns a profile.
    printed_correct : int
        Moves where it returns a profile that meets the limits and the
        boundary conditions with the smallest ``|a|``.
    any_failure : int
        Moves with at least one failure.
    kinds : tuple of FailureKind
        The kinds (a) to (e).
    by_setting : tuple of SettingCount
        The same counts for the moves of each setting of
        :data:`STUDY_SETTINGS`, in its order; they add up to the totals.
    """

    n: int
    seed: int
    distribution: str
    group_sizes: tuple
    feasible: int
    printed_profiles: int
    printed_correct: int
    any_failure: int
    kinds: tuple
    by_setting: tuple

    @property
    def fractions(self):
        """Kind name to the fraction of all moves failing that way."""
        return {kind.name: kind.fraction for kind in self.kinds}


_CAUSES = {
    "other branch": (
        "The printed rule v0 + amax*tf/2 <= vmax bounds the peak of the steepest triangle, "
        "not of the one the move needs, vc = (v0 + vf)/2 + a*tf/2, and ignores the direction "
        "of the move: it sends triangles well inside vmax to Case B, and a few profiles whose "
        "velocity passes a limit to Case A."),
    "limit broken": (
        "Case A never checks the velocity at the switch: a decelerate-first triangle of eq. 11 "
        "(v0 = vf < 0) can pass -vmax, and the profiles of eq. 13 with the printed denominator "
        "can pass either limit."),
    "boundary broken": (
        "Eq. 13 divides by 2c instead of 2(vf - v0): its t1 is not a root of eq. 10, so the "
        "profile misses the end position and velocity (only when v0 != vf; eqs. 11 and 15 "
        "are exact)."),
    "feasible missed": (
        "Case B always cruises at +vmax, so eq. 15 puts t1, t2 outside 0 <= t1 <= t2 < tf for "
        "every decelerate-first move (w < 0, which needs a < 0); it does the same for a "
        "triangle sent to Case B by the branch rule (a cruise faster than the triangle's peak "
        "has negative length); and the wrong roots of eq. 13 fall outside [0, tf] or need "
        "|a| > amax."),
    "larger acceleration": (
        "Only the wrong roots of eq. 13 (printed denominator) need more acceleration than "
        "the optimum, and those profiles miss the boundary conditions as well: no printed "
        "profile that is correct uses more than the minimum."),
}

_STUDY_CHUNK = 1 << 16  # rows per pass: bounds the memory of the temporaries


def compare_with_corrected(n=1_000_000, seed=31415):
    """The printed procedure against ``plan`` over random moves.

    Draws ``n`` moves from :func:`study_moves` with
    ``numpy.random.default_rng(seed)`` and runs both
    :func:`plan_as_printed_batch` and :func:`optaccel.plan_batch` on them.
    The kinds of failure, each a count of moves:

    (a) other branch -- among the moves ``plan`` solves, the paper's rule
        picks Case A where ``plan`` cruises, or Case B where it does not;
    (b) limit broken -- among the printed profiles, ``|vc| > vmax`` or
        ``|a| > amax``;
    (c) boundary broken -- among the printed profiles, the end position or
        velocity found by integrating the three phases forward misses
        ``thetaf`` (relative to ``|theta0| + |thetaf| + vmax*tf``) or ``vf``
        (relative to ``vmax``);
    (d) feasible missed -- among the moves ``plan`` solves, the printed
        procedure returns no profile;
    (e) larger acceleration -- among the moves where both return a
        profile, the printed ``|a|`` exceeds that of ``plan``.

    Every relative tolerance is :data:`STUDY_RTOL`.

    Parameters
    ----------
    n : int, optional
        Number of moves, >= 1.  Default 10**6.
    seed : int, optional
        Seed of the generator of the moves.

    Returns
    -------
    PrintedStudy
    """
    n = int(n)
    if n < 1:
        raise ValueError(f"n must be >= 1, got {n!r}")
    moves, group = study_moves(np.random.default_rng(seed), n)
    setting = _setting_index(moves["theta0"], moves["thetaf"], moves["v0"], moves["vf"])
    names = tuple(_CAUSES)
    # counts by setting: the moves, feasible, printed profiles, correct ones, feasible with a profile
    totals = np.zeros((5, len(STUDY_SETTINGS)), dtype=np.int64)
    by_setting = np.zeros((len(names), len(STUDY_SETTINGS)), dtype=np.int64)
    by_group = np.zeros((len(names), len(STUDY_GROUPS)), dtype=np.int64)
    steps = {name: {} for name in names}
    any_failure = 0
    for start in range(0, n, _STUDY_CHUNK):
        part = slice(start, min(n, start + _STUDY_CHUNK))
        move = {k: v[part] for k, v in moves.items()}
        ok, shown, fails, where = _classify(move, _printed_batch(**move), plan_batch(**move))
        failed = np.logical_or.reduce([fails[name] for name in names])
        any_failure += int(failed.sum())
        for row, mask in enumerate((np.ones_like(ok), ok, shown, ok & shown & ~failed, ok & shown)):
            totals[row] += np.bincount(setting[part][mask], minlength=len(STUDY_SETTINGS))
        for i, name in enumerate(names):
            mask = fails[name]
            by_setting[i] += np.bincount(setting[part][mask], minlength=len(STUDY_SETTINGS))
            by_group[i] += np.bincount(group[part][mask], minlength=len(STUDY_GROUPS))
            for label, step in where[name]:
                steps[name][label] = steps[name].get(label, 0) + np.bincount(
                    setting[part][mask & step], minlength=len(STUDY_SETTINGS))
    _, feasible, printed_profiles, correct, both = (int(x) for x in totals.sum(axis=1))
    # where each kind can occur
    eligible = {"other branch": feasible, "limit broken": printed_profiles, "boundary broken": printed_profiles,
                "feasible missed": feasible, "larger acceleration": both}
    kinds = []
    for i, (label, name) in enumerate(zip("abcde", names, strict=True)):
        count = int(by_setting[i].sum())
        breakdown = tuple((step, int(c.sum())) for step, c in steps[name].items()
                          if c.sum() or name != "feasible missed")
        kinds.append(FailureKind(label, name, _CAUSES[name], count, eligible[name], count / n,
                                 count / eligible[name] if eligible[name] else 0.0, breakdown,
                                 tuple(zip(STUDY_GROUPS, (int(c) for c in by_group[i]), strict=True))))
    settings = tuple(
        SettingCount(name, *(int(x) for x in totals[:4, j]),
                     tuple(zip(names, (int(c) for c in by_setting[:, j]), strict=True)),
                     tuple((kind, tuple((step, int(c[j])) for step, c in steps[kind].items() if c[j]))
                           for kind in names))
        for j, name in enumerate(STUDY_SETTINGS))
    group_sizes = tuple(zip(STUDY_GROUPS, (int(c) for c in np.bincount(group, minlength=len(STUDY_GROUPS))),
                            strict=True))
    return PrintedStudy(n, seed, "optaccel.paper.study_moves", group_sizes, feasible, printed_profiles, correct,
                        any_failure, tuple(kinds), settings)


def _setting_index(theta0, thetaf, v0, vf):
    """Index into :data:`STUDY_SETTINGS` of each move (arrays broadcast)."""
    distance = np.subtract(thetaf, theta0)
    rest = (np.asarray(v0) == 0) & (np.asarray(vf) == 0)
    return np.select([rest & (distance > 0), rest & (distance < 0), rest, np.asarray(v0) == vf],
                     [0, 1, 2, 3], 4)


def _classify(move, printed, corrected):
    """The failure kinds of :func:`compare_with_corrected`, move by move.

    ``move`` holds the arrays of the moves, ``printed`` is what
    :func:`_printed_batch` returns for them and ``corrected`` their
    :class:`optaccel.planner.BatchPlan`.  Returns the masks ``feasible``
    (``plan`` solves) and ``shown`` (a printed profile), the failure masks
    by kind name, and by kind name the steps of the procedure behind them
    as ``(label, mask)`` pairs (each failing move in exactly one step).
    """
    case_a, equation, reason, t1, t2, a, vc = printed
    feasible, shown = corrected.feasible, reason == 0
    triangle = feasible & (corrected.case == "triangle")
    with np.errstate(invalid="ignore"):
        theta_end, v_end, _ = _end_state(move["theta0"], move["v0"], move["tf"], t1, t2, a)
        scale = np.abs(move["theta0"]) + np.abs(move["thetaf"]) + move["vmax"] * move["tf"]
        fails = {
            "other branch": feasible & (case_a != triangle),
            "limit broken": shown & ((np.abs(vc) > move["vmax"] * (1 + STUDY_RTOL))
                                     | (np.abs(a) > move["amax"] * (1 + STUDY_RTOL))),
            "boundary broken": shown & ((np.abs(theta_end - move["thetaf"]) > STUDY_RTOL * scale)
                                        | (np.abs(v_end - move["vf"]) > STUDY_RTOL * move["vmax"])),
            "feasible missed": feasible & ~shown,
            "larger acceleration": feasible & shown & (np.abs(a) > np.abs(corrected.a) * (1 + STUDY_RTOL)),
        }
        decelerate, accelerate = corrected.a < 0, corrected.a > 0
    by_equation = [(f"eq. {e}", equation == e) for e in (11, 13, 15)]
    eq15 = equation == 15
    steps = {
        "other branch": [("Case B chosen, the triangle is within vmax", ~case_a),
                         ("Case A chosen, the triangle passes vmax", case_a)],
        "limit broken": by_equation,
        "boundary broken": by_equation,
        "feasible missed": [
            ("eq. 15, decelerate-first move", eq15 & decelerate),
            ("eq. 15, move without acceleration (a = 0)", eq15 & ~decelerate & ~accelerate),
            ("eq. 15, accelerate-first triangle", eq15 & accelerate & triangle),
            ("eq. 15, accelerate-first cruise", eq15 & accelerate & ~triangle),
        ] + [(_reason_label(e, r), (equation == e) & (reason == r))
             for e in (11, 13) for r in range(1, len(PRINTED_REASONS))],
        "larger acceleration": by_equation,
    }
    return feasible, shown, fails, steps


def _reason_label(equation, reason):
    text = PRINTED_REASONS[reason]
    return text if text.startswith(f"eq. {equation}") else f"eq. {equation}: {text}"



@dataclass(frozen=True)
class BookMove:
    """The printed procedure on one joint move of the book's experiments.

    Attributes
    ----------
    label : str
        ``"Fig. 8 horizontal"`` or ``"gate segment <i> <axis>"`` (``i``
        from 1).
    theta0, thetaf, tf, vmax, amax, v0, vf : float
        The move, as the experiment plans it (rad or m, s).
    setting : str
        One of :data:`STUDY_SETTINGS`.
    corrected_case : str
        :attr:`optaccel.planner.BatchPlan.case` of the move.
    corrected_a : float
        ``|a|`` of :func:`optaccel.plan`; NaN where it has no profile.
    printed : PrintedResult
        :func:`plan_as_printed` on the move.
    failures : tuple of (str, str)
        The failure kinds of :func:`compare_with_corrected` the move shows,
        each as ``"(label) name"`` and the step of the procedure behind it
        (a label of :attr:`FailureKind.breakdown`).
    correct : bool
        Whether the printed procedure gets the move right, as counted in
        :attr:`PrintedStudy.printed_correct`.
    why : str
        One line: the setting, then ``printed = corrected`` or the failures.
    """

    label: str
    theta0: float
    thetaf: float
    tf: float
    vmax: float
    amax: float
    v0: float
    vf: float
    setting: str
    corrected_case: str
    corrected_a: float
    printed: PrintedResult
    failures: tuple
    correct: bool
    why: str

    @property
    def rule_ratio(self):
        """``(v0 + amax*tf/2) / vmax``: the paper's rule picks Case A when <= 1."""
        return (self.v0 + 0.5 * self.amax * self.tf) / self.vmax

    @property
    def move(self):
        """The move as keyword arguments of :func:`plan_as_printed`."""
        return dict(theta0=self.theta0, thetaf=self.thetaf, tf=self.tf, vmax=self.vmax, amax=self.amax,
                    v0=self.v0, vf=self.vf)


def book_moves_as_printed(params=None):
    """The printed procedure on the joint moves of Fig. 8 and the gate move.

    The moves are those :func:`optaccel.experiments.single_axis` (Fig. 8,
    the moving axis) and :func:`optaccel.experiments.gate_move` (every axis
    of every segment, with its via velocities) plan with
    :func:`optaccel.plan`; each is classified by the rules of
    :func:`compare_with_corrected`.

    Parameters
    ----------
    params : RobotParameters, optional
        Default :func:`optaccel.parameters.load_parameters`.

    Returns
    -------
    tuple of BookMove
        Fig. 8's move, then the gate move's by segment and axis
        (:data:`optaccel.parameters.AXES`).
    """
    # imported here: the experiments pull in the simulation, which plain planning does not need
    from optaccel import experiments
    from optaccel.limits import axis_limits
    from optaccel.parameters import AXES, load_parameters

    params = load_parameters() if params is None else params
    axis = experiments.FIGURE_AXES["fig8"]
    start, end_value, limits = experiments._single_axis_move(params, axis, experiments.FIG8_START_POSE,
                                                             experiments.FIG8_END_POSE)
    labels = [f"Fig. 8 {axis}"]
    moves = [dict(theta0=start[AXES.index(axis)], thetaf=end_value, tf=experiments.FIG8_DURATION_S,
                  vmax=limits.vmax, amax=limits.amax, v0=0.0, vf=0.0)]
    limits = axis_limits(params)
    joints = experiments._gate_joints(params, np.array(params.required_points, dtype=float))
    _, _, segments = experiments._segment_moves(joints, limits, experiments.GATE_DURATION_S)
    for i, segment in enumerate(segments, start=1):
        for axis, move, limit in zip(AXES, segment, limits, strict=True):
            labels.append(f"gate segment {i} {axis}")
            moves.append(dict(move, vmax=limit.vmax, amax=limit.amax))
    return _book_rows(labels, moves)


def _book_rows(labels, moves):
    """The :class:`BookMove` of each move (dicts of ``theta0 ... vf``), labelled."""
    moves = [{key: float(move[key]) for key in ("theta0", "thetaf", "tf", "vmax", "amax", "v0", "vf")}
             for move in moves]
    arrays = {key: np.array([move[key] for move in moves]) for key in moves[0]}
    corrected = plan_batch(**arrays)
    feasible, shown, fails, steps = _classify(arrays, _printed_batch(**arrays), corrected)
    setting = _setting_index(arrays["theta0"], arrays["thetaf"], arrays["v0"], arrays["vf"])
    rows = []
    for j, (label, move) in enumerate(zip(labels, moves, strict=True)):
        found = tuple((f"({kind}) {name}", next(step for step, where in steps[name] if where[j]))
                      for kind, name in zip("abcde", _CAUSES, strict=True) if fails[name][j])
        correct = bool(feasible[j] and shown[j]) and not found
        rows.append(BookMove(label, **move, setting=STUDY_SETTINGS[setting[j]],
                             corrected_case=str(corrected.case[j]), corrected_a=float(abs(corrected.a[j])),
                             printed=plan_as_printed(**move), failures=found, correct=correct,
                             why=_why(STUDY_SETTINGS[setting[j]], correct, shown[j], found)))
    return tuple(rows)


def _why(setting, correct, shown, found):
    """The one-line reason of :attr:`BookMove.why`."""
    if correct:
        return f"{setting}: printed = corrected"
    if found:
        return f"{setting}: " + "; ".join(f"{kind}: {step}" for kind, step in found)
    if shown:
        return f"{setting}: plan finds no profile, the printed one passes every check"
    return f"{setting}: no profile exists, and the printed procedure returns none"

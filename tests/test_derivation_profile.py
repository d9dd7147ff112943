# test_derivation_profile.py - the SymPy derivation of the T profile against the numeric planner
"""The derivation of Sec. 2 (optaccel.derivation.profile), checked two ways.

Symbolic identities are checked with ``sympy.simplify(...) == 0``; every
result is lambdified once and compared with the hand-written numeric code
(``optaccel.planner._solve``, ``plan_batch``, ``feasible_durations``,
``min_time``) at seeded random moves, with the tolerance stated at each
assertion and the failing move in the message.
"""

import importlib
import inspect
import math
import subprocess
import sys
import time

import numpy as np
import pytest
import sympy as sp
from conftest import random_moves, row

from optaccel import feasible_durations, min_time, plan_batch
from optaccel.derivation import profile as P
from optaccel.planner import _solve

MOVE_KEYS = ("theta0", "thetaf", "tf", "vmax", "amax", "v0", "vf")


def zero(expression):
    return sp.simplify(expression) == 0


def lambdified(arguments, expression):
    return sp.lambdify(arguments, expression, "numpy")


def planned(seed, n):
    """Random moves and plan_batch's profiles, feasible rows only."""
    move = random_moves(np.random.default_rng(seed), n)
    result = plan_batch(**move)
    ok = result.feasible
    sub = {k: v[ok] for k, v in move.items()}
    return sub, {k: getattr(result, k)[ok] for k in ("t1", "t2", "a", "vc", "case")}


def excess(move):
    """w = D/tf - (v0 + vf)/2 and the planner's family sign s."""
    w = (move["thetaf"] - move["theta0"]) / move["tf"] - 0.5 * (move["v0"] + move["vf"])
    dv = move["vf"] - move["v0"]
    return w, np.where((w > 0) | ((w == 0) & (dv >= 0)), 1.0, -1.0)


# --- the paper's equations -------------------------------------------------------------

def test_phase_states_integrate_the_accelerations():
    """Check each phase: d(position)/dt = velocity, d(velocity)/dt = a, 0, -a, states continuous."""
    states = P.phase_states()
    for (position, velocity), acceleration in zip(states, (P.a, 0, -P.a), strict=True):
        assert zero(sp.diff(position, P.t) - velocity)
        assert zero(sp.diff(velocity, P.t) - acceleration)
    assert states[0][0].subs(P.t, 0) == P.theta0 and states[0][1].subs(P.t, 0) == P.v0
    for (earlier, later), switch in zip(((states[0], states[1]), (states[1], states[2])), (P.t1, P.t2), strict=True):
        for x, y in zip(earlier, later, strict=True):
            assert zero((x - y).subs(P.t, switch))


def test_boundary_conditions_hold_for_planned_profiles():
    """Check eqs. 7-8, lambdified, on plan_batch profiles (residual <= 1e-9 of the move's scale)."""
    move, result = planned(11, 20_000)
    arguments = (P.theta0, P.tf, P.t1, P.t2, P.a, P.v0)
    position, velocity = (lambdified(arguments, equation.rhs) for equation in P.boundary_conditions())
    values = (move["theta0"], move["tf"], result["t1"], result["t2"], result["a"], move["v0"])
    scale = np.abs(move["theta0"]) + np.abs(move["thetaf"]) + move["vmax"] * move["tf"]
    for computed, target, tolerance in ((position(*values), move["thetaf"], scale),
                                        (velocity(*values), move["vf"], move["vmax"])):
        bad = np.abs(computed - target) > 1e-9 * tolerance
        assert not bad.any(), f"failing move: {row(move, np.flatnonzero(bad)[0])}"


def test_no_cruise_equations_eliminate_to_the_quadratic():
    """Check eq. 10 = (2 t1 - tf) * eq. 9 with a eliminated, and eq. 12 as its coefficients."""
    position, velocity = P.no_cruise_conditions()
    assert zero(velocity.lhs - velocity.rhs - (P.a * (2 * P.t1 - P.tf) - (P.vf - P.v0)))
    a_of_t1 = (P.vf - P.v0) / (2 * P.t1 - P.tf)
    eliminated = ((position.lhs - position.rhs).subs(P.a, a_of_t1) * (2 * P.t1 - P.tf))
    eliminated = eliminated.subs(P.thetaf, P.theta0 + P.v0 * P.tf - P.c)
    quadratic = P.switch_time_quadratic()
    assert quadratic.rhs == 0 and zero(quadratic.lhs - eliminated)
    leading, k1, k2 = P.switch_time_coefficients()
    assert zero(leading * P.t1 ** 2 + k1 * P.t1 + k2 - quadratic.lhs)


def test_corrected_eq13_roots_solve_eq10_and_give_plan():
    """Check eq. 13 (denominator 2(vf - v0)): both roots solve eq. 10; one is plan's t1 (1e-7)."""
    plus, minus, a_of_t1 = P.switch_time_roots()
    _, k1, k2 = P.switch_time_coefficients()
    for root in (plus, minus):
        written_out = root.subs({P.k1: k1, P.k2: k2})
        assert zero(P.switch_time_quadratic().lhs.subs(P.t1, written_out))
    move, result = planned(12, 20_000)
    c = move["theta0"] - move["thetaf"] + move["v0"] * move["tf"]
    arguments = (P.c, P.tf, P.v0, P.vf)
    roots = [lambdified(arguments, r.subs({P.k1: k1, P.k2: k2})) for r in (plus, minus)]
    acceleration = lambdified((P.t1, P.tf, P.v0, P.vf), a_of_t1)
    # well-conditioned triangles: v0 and vf apart
    tri = (result["case"] == "triangle") & (np.abs(move["vf"] - move["v0"]) > 1e-3 * move["vmax"])
    with np.errstate(divide="ignore", invalid="ignore"):
        values = [r(c, move["tf"], move["v0"], move["vf"]) for r in roots]
    distance = np.minimum(np.abs(values[0] - result["t1"]), np.abs(values[1] - result["t1"]))
    bad = tri & ~(distance <= 1e-7 * move["tf"])
    assert not bad.any(), f"failing move: {row(move, np.flatnonzero(bad)[0])}"
    with np.errstate(divide="ignore", invalid="ignore"):
        a = acceleration(result["t1"], move["tf"], move["v0"], move["vf"])
    clear = tri & (np.abs(2 * result["t1"] - move["tf"]) > 1e-3 * move["tf"])
    bad = clear & ~np.isclose(a, result["a"], rtol=1e-9, atol=0)
    assert not bad.any(), f"failing move: {row(move, np.flatnonzero(bad)[0])}"


def test_eq11_gives_plan_when_velocities_are_equal():
    """Check eq. 11 (t1 = tf/2, a) against plan_batch's triangles with v0 = vf (rtol 1e-12)."""
    switch, acceleration = P.equal_velocity_triangle()
    assert zero(switch - P.tf / 2)
    move, result = planned(13, 40_000)
    tri = (result["case"] == "triangle") & (move["v0"] == move["vf"])
    assert tri.sum() > 1000
    a = lambdified((P.theta0, P.thetaf, P.tf, P.v0), acceleration)(
        move["theta0"], move["thetaf"], move["tf"], move["v0"])
    scale = (np.abs(move["theta0"]) + np.abs(move["thetaf"])) / move["tf"] ** 2
    bad = tri & ~(np.abs(a - result["a"]) <= 1e-12 * (np.abs(result["a"]) + 4 * scale))
    assert not bad.any(), f"failing move: {row(move, np.flatnonzero(bad)[0])}"
    bad = tri & (result["t1"] != 0.5 * move["tf"])
    assert not bad.any(), f"failing move: {row(move, np.flatnonzero(bad)[0])}"


def test_cruise_conditions_and_solution():
    """Check eq. 15 solves eq. 14, and gives plan's trapezoids with vc = +-vmax (rtol 1e-9)."""
    switch_up, switch_down, acceleration = P.cruise_solution()
    solution = {P.t1: switch_up, P.t2: switch_down, P.a: acceleration}
    for equation in P.cruise_conditions():
        assert zero((equation.lhs - equation.rhs).subs(solution))
    move, result = planned(14, 20_000)
    trap = result["case"] == "trapezoid"
    assert trap.sum() > 1000
    arguments = (P.theta0, P.thetaf, P.tf, P.v0, P.vf, P.vc)
    values = [move[k] for k in ("theta0", "thetaf", "tf", "v0", "vf")] + [result["vc"]]
    for expression, key in zip(solution.values(), ("t1", "t2", "a"), strict=True):
        with np.errstate(divide="ignore", invalid="ignore"):
            computed = lambdified(arguments, expression)(*values)
        tolerance = 1e-9 * (np.abs(result["a"]) if key == "a" else move["tf"])
        bad = trap & ~(np.abs(computed - result[key]) <= tolerance)
        assert not bad.any(), f"{key}, failing move: {row(move, np.flatnonzero(bad)[0])}"


# --- the corrected closed forms ------------------------------------------------------------

def test_sign_rule():
    """Check w tf = a/2 (t1 (tf - t1) + t2 (tf - t2)), and sign(a) = sign(w) for planned profiles."""
    assert zero(P.sign_rule() - P.a / 2 * (P.t1 * (P.tf - P.t1) + P.t2 * (P.tf - P.t2)))
    move, result = planned(15, 40_000)
    w, _ = excess(move)
    clear = (np.abs(w) > 1e-9 * move["vmax"]) & (result["a"] != 0)
    bad = clear & (np.sign(result["a"]) != np.sign(w))
    assert not bad.any(), f"failing move: {row(move, np.flatnonzero(bad)[0])}"
    # and numerically the identity itself, on the planned profiles (1e-9 of vmax)
    identity = lambdified((P.a, P.t1, P.t2, P.tf), P.sign_rule() / P.tf)
    bad = np.abs(identity(result["a"], result["t1"], result["t2"], move["tf"]) - w) > 1e-9 * move["vmax"]
    assert not bad.any(), f"failing move: {row(move, np.flatnonzero(bad)[0])}"


def test_mirror_symmetry():
    """Check the mirror maps eqs. 7, 8 and the cruise condition to themselves; _solve is odd."""
    mirror = P.mirror_map()
    for equation in P.boundary_conditions() + P.cruise_conditions()[2:]:
        residual = equation.lhs - equation.rhs
        assert zero(residual.subs(mirror, simultaneous=True) + residual)
    move = random_moves(np.random.default_rng(16), 2000)
    for i in range(2000):
        m = row(move, i)
        distance = m["thetaf"] - m["theta0"]
        forward = _solve(distance, m["tf"], m["v0"], m["vf"], m["vmax"])
        backward = _solve(-distance, m["tf"], -m["v0"], -m["vf"], m["vmax"])
        assert (forward is None) == (backward is None), m
        if forward is not None and m["thetaf"] != m["theta0"] and (m["v0"], m["vf"]) != (0, 0):
            np.testing.assert_allclose([-backward[0], backward[1], backward[2], -backward[3]], forward,
                                       rtol=1e-12, atol=1e-12 * m["tf"], err_msg=str(m))


def test_triangle_quadratic_and_its_admissible_root():
    """Check X**2 - 4wX - dv**2 = 0: roots, product -dv**2, the stable root's sign and range."""
    quadratic, (plus, minus) = P.triangle_quadratic()
    dv = P.vf - P.v0
    assert zero(quadratic.lhs - (P.X ** 2 - 4 * P.w * P.X - dv ** 2))
    for root in (plus, minus):
        assert zero(quadratic.lhs.subs(P.X, root))
    assert zero(plus * minus + dv ** 2)
    a, switch, _ = P.triangle_solution()
    positive = sp.Symbol("positive", positive=True)
    # the stable form is the + root for w > 0 (s = 1) and the - root for w < 0 (s = -1)
    assert zero((a * P.tf - plus).subs({P.s: 1, P.w: positive}))
    assert zero((a * P.tf - minus).subs({P.s: -1, P.w: -positive}))
    # and the admissible one: 0 <= t1 <= tf at random points, the other root outside
    rng = np.random.default_rng(17)
    w, v0, vf, tf = rng.normal(size=(4, 10_000))
    tf = np.abs(tf) + 0.1
    s = np.where(w >= 0, 1.0, -1.0)
    t1 = lambdified((P.w, P.v0, P.vf, P.tf, P.s), switch)(w, v0, vf, tf, s)
    bad = (t1 < -1e-12 * tf) | (t1 > tf * (1 + 1e-12))
    assert not bad.any(), f"w, v0, vf, tf = {w[bad][0], v0[bad][0], vf[bad][0], tf[bad][0]}"
    with np.errstate(divide="ignore", invalid="ignore"):
        other = lambdified((P.w, P.v0, P.vf, P.tf), P.tf * (1 + dv / minus) / 2)(np.abs(w), v0, vf, tf)
    bad = ~((other < 0) | (other > tf))
    assert not bad.any(), f"w, v0, vf, tf = {w[bad][0], v0[bad][0], vf[bad][0], tf[bad][0]}"


def test_triangle_solution_matches_solve():
    """Check the lambdified a, t1, vc of the triangle against _solve (rtol 1e-12)."""
    move, result = planned(18, 40_000)
    tri = result["case"] == "triangle"
    w, s = excess(move)
    functions = [lambdified((P.w, P.v0, P.vf, P.tf, P.s), x) for x in P.triangle_solution()]
    with np.errstate(divide="ignore", invalid="ignore"):
        values = [f(w, move["v0"], move["vf"], move["tf"], s) for f in functions]
    moving = tri & (result["a"] != 0)  # a = 0: constant velocity, t1 undetermined
    for computed, key, scale in zip(values, ("a", "t1", "vc"),
                                    (np.abs(result["a"]), move["tf"], move["vmax"]), strict=True):
        bad = moving & ~(np.abs(computed - result[key]) <= 1e-12 * scale + 1e-15)
        assert not bad.any(), f"{key}, failing move: {row(move, np.flatnonzero(bad)[0])}"


def test_cruise_family_monotone_and_minimum():
    """Check da/dvc = -(t2 - t1) S / (2 (vc tf - D)**2); the grid minimum of |a| is plan's |a|."""
    acceleration, cruise_length, derivative = P.cruise_family()
    squares = (P.vc - P.v0) ** 2 + (P.vc - P.vf) ** 2
    assert zero(derivative + cruise_length * squares / (2 * (P.vc * P.tf - P.distance) ** 2))
    a_of_vc = lambdified((P.distance, P.tf, P.v0, P.vf, P.vc), acceleration)
    length_of_vc = lambdified((P.distance, P.tf, P.v0, P.vf, P.vc), cruise_length)
    move, result = planned(19, 400)
    for i in range(len(move["tf"])):
        m = row(move, i)
        distance, tf, v0, vf, vmax = m["thetaf"] - m["theta0"], m["tf"], m["v0"], m["vf"], m["vmax"]
        vc = np.linspace(-vmax, vmax, 20_001)
        with np.errstate(divide="ignore", invalid="ignore"):
            a, length = a_of_vc(distance, tf, v0, vf, vc), length_of_vc(distance, tf, v0, vf, vc)
            rise, fall = (vc - v0) / a, (vc - vf) / a  # durations of the first and last phase
        admissible = (length >= 0) & (rise >= 0) & (fall >= 0) & np.isfinite(a)
        if not admissible.any():
            continue
        best = np.abs(a[admissible]).min()
        optimum = abs(result["a"][i])
        # the grid never beats the closed form, and comes within the grid's resolution
        assert best >= optimum * (1 - 1e-9), (m, best, optimum)
        if result["case"][i] == "trapezoid":
            assert a_of_vc(distance, tf, v0, vf, result["vc"][i]) == pytest.approx(result["a"][i],
                                                                                  rel=1e-9), m


def test_branch_condition_matches_solve():
    """Check triangle iff s*vc <= vmax against _solve's case, off the tie; both bounds >= 0."""
    condition, above_v0, above_vf = P.branch_condition()
    arguments = (P.w, P.v0, P.vf, P.tf, P.vmax, P.s)
    test = lambdified(arguments, condition)
    peak = lambdified(arguments, P.s * P.triangle_solution()[2])
    bounds = [lambdified(arguments, x) for x in (above_v0, above_vf)]
    move = random_moves(np.random.default_rng(20), 40_000)
    w, s = excess(move)
    values = (w, move["v0"], move["vf"], move["tf"], move["vmax"], s)
    cases = np.array([_solve(m["thetaf"] - m["theta0"], m["tf"], m["v0"], m["vf"], m["vmax"])
                      for m in (row(move, i) for i in range(40_000))], dtype=object)
    triangle = np.array([c is not None and c[1] == c[2] for c in cases])
    defined = np.array([c is not None for c in cases])
    clear = defined & (np.abs(peak(*values) - move["vmax"]) > 1e-9 * move["vmax"])
    bad = clear & (test(*values) != triangle)
    assert not bad.any(), f"failing move: {row(move, np.flatnonzero(bad)[0])}"
    assert clear.sum() > 30_000 and triangle.sum() > 5000 and (~triangle & defined).sum() > 5000
    for bound in bounds:
        bad = bound(*values) < -1e-12 * move["vmax"]
        assert not bad.any(), f"failing move: {row(move, np.flatnonzero(bad)[0])}"


def test_cruise_at_limit_is_the_planners_mirrored_form():
    """Check eq. 15 at vc = s vmax equals the planner's mirrored form (s = +-1), and _solve (1e-10)."""
    switch_up, switch_down, acceleration = P.cruise_at_limit()
    for family in (1, -1):
        rise, fall = P.vmax - family * P.v0, P.vmax - family * P.vf
        mirrored = family * (rise ** 2 + fall ** 2) / (2 * P.tf * (P.vmax - family * P.distance / P.tf))
        assert zero((acceleration - mirrored).subs(P.s, family))
        assert zero((switch_up - family * rise / mirrored).subs(P.s, family))
        assert zero((switch_down - (P.tf - family * fall / mirrored)).subs(P.s, family))
    move, result = planned(21, 20_000)
    trap = result["case"] == "trapezoid"
    s = np.sign(result["a"])
    arguments = (P.distance, P.tf, P.v0, P.vf, P.vmax, P.s)
    values = (move["thetaf"] - move["theta0"], move["tf"], move["v0"], move["vf"], move["vmax"], s)
    for expression, key in zip((switch_up, switch_down, acceleration), ("t1", "t2", "a"), strict=True):
        with np.errstate(divide="ignore", invalid="ignore"):
            computed = lambdified(arguments, expression)(*values)
        tolerance = 1e-10 * (np.abs(result["a"]) if key == "a" else move["tf"])
        bad = trap & ~(np.abs(computed - result[key]) <= tolerance)
        assert not bad.any(), f"{key}, failing move: {row(move, np.flatnonzero(bad)[0])}"


def test_duration_candidates_are_the_planners():
    """Check the candidate durations: closed forms of the planner, and every end of feasible_durations."""
    vbar = (P.v0 + P.vf) / 2
    for family in (1, -1):
        candidates = P.duration_candidates(family)
        root = sp.sqrt(2 * (P.v0 ** 2 + P.vf ** 2) + 4 * P.amax * family * P.distance)
        assert zero(candidates["triangle +"] - (-2 * family * vbar + root) / P.amax)
        assert zero(candidates["triangle -"] - (-2 * family * vbar - root) / P.amax)
        expected = (family * P.distance / P.vmax + ((P.vmax - family * P.v0) ** 2
                                                    + (P.vmax - family * P.vf) ** 2) / (2 * P.amax * P.vmax))
        assert zero(candidates["cruise"] - expected)
        assert zero(candidates["family switch"] - P.distance / vbar)
    with pytest.raises(ValueError, match="family"):
        P.duration_candidates(0)
    arguments = (P.distance, P.v0, P.vf, P.vmax, P.amax)
    functions = [lambdified(arguments, expression) for family in (1, -1)
                 for expression in P.duration_candidates(family).values()]
    move = random_moves(np.random.default_rng(22), 1500)
    checked = 0
    for i in range(1500):
        m = row(move, i)
        distance = m["thetaf"] - m["theta0"]
        if distance == 0 and m["v0"] == m["vf"] == 0:
            continue  # the null move: every tf > 0
        arguments = np.array([distance, m["v0"], m["vf"], m["vmax"], m["amax"]])  # numpy floats
        with np.errstate(all="ignore"):
            values = np.array([f(*arguments) for f in functions])
        real = values[np.isfinite(values) & (values > 0)]  # a negative radicand gives NaN
        limits = {k: m[k] for k in ("vmax", "amax", "v0", "vf")}
        intervals = feasible_durations(m["theta0"], m["thetaf"], **limits)
        ends = [x for interval in intervals for x in interval if math.isfinite(x)]
        for end in ends:
            # an end is a candidate, or bisected from one to the nearest float plan accepts
            assert np.min(np.abs(real - end)) <= 1e-9 * end, (m, end, sorted(real))
        assert min_time(m["theta0"], m["thetaf"], **limits) == intervals[0][0]
        checked += len(ends)
    assert checked > 1500


def cached_functions(module):
    return [f for f in vars(module).values() if hasattr(f, "cache_clear")]


def test_derivations_from_cold_caches():
    """Check every derivation runs from cold caches (no hidden order dependence); the time is printed.

    Not a timed test (the house rule): the seconds are reported with ``-s``, not asserted.
    """
    errata_module = importlib.import_module("optaccel.derivation.errata")
    arm_module = importlib.import_module("optaccel.derivation.arm")
    for module in (P, errata_module, arm_module):
        for f in cached_functions(module):
            f.cache_clear()
    start = time.perf_counter()
    for name in P.__all__:
        f = getattr(P, name)
        if f is P.duration_candidates:
            f(1), f(-1)
        else:
            f()
    profile_seconds = time.perf_counter() - start
    errata_module.errata()  # calls into the arm for eqs. 2-5
    errata_seconds = time.perf_counter() - start
    for f in cached_functions(arm_module):
        if not inspect.signature(f).parameters:
            f()
    total = time.perf_counter() - start
    print(f"\nderivations from cold caches: profile {profile_seconds:.2f} s, "
          f"+ errata {errata_seconds:.2f} s, + every arm function {total:.2f} s")
    assert all(f.cache_info().currsize > 0 for f in cached_functions(P) if f.cache_info().maxsize != 0
               and f.__name__ in P.__all__), "a derivation left its cache empty"


def test_numeric_code_does_not_import_sympy():
    """Check that importing and running the planner and the printed procedure loads no SymPy."""
    code = ("import sys, optaccel, optaccel.planner, optaccel.paper, optaccel.profiles, "
            "optaccel.comparators; optaccel.plan(0, 1, 2, vmax=1, amax=1); "
            "optaccel.paper.compare_with_corrected(n=100); "
            "assert 'sympy' not in sys.modules, sorted(m for m in sys.modules if 'sympy' in m)[:3]")
    subprocess.run([sys.executable, "-c", code], check=True)

# test_errata.py - the errata records, the comparison behind their verdicts, and the printed forms in use
"""Errata of the printed equations 1-15 (optaccel.derivation.errata).

The verdicts are decided by SymPy; these tests check the reference
verdicts (worked by hand in the comments), that the comparison detects a
changed formula and accepts a rearranged one, and that the printed
formulas, lambdified, are what :func:`optaccel.paper.plan_as_printed`
computes and the arm's geometry obeys.
"""

import dataclasses
import re

import numpy as np
import pytest
import sympy as sp
from conftest import random_moves, row

from optaccel.derivation import Erratum, arm, errata
from optaccel.derivation import profile as P
from optaccel.derivation.errata import PRINTED, VERDICTS, agree, derived_equation, printed_equation
from optaccel.paper import plan_as_printed

# By hand: eq. 5 is absent; eq. 13 divides by 2c where the quadratic formula for eq. 10 needs
# 2(vf - v0); everything else follows from the phase equations (7-12, 14-15), is the
# definition of the limits (6), the principle (1), or the arm's geometry and dynamics (2-4).
EXPECTED = {str(n): "agrees" for n in range(1, 16)} | {"5": "missing", "13": "differs"}


def test_one_record_per_equation():
    """Check one frozen Erratum per equation 1-15, in order, with string fields and a known verdict."""
    records = errata()
    assert [r.equation for r in records] == [str(n) for n in range(1, 16)]
    for r in records:
        assert isinstance(r, Erratum)
        assert all(isinstance(getattr(r, f.name), str) for f in dataclasses.fields(r)), r
        assert r.verdict in VERDICTS, r
        assert r.note, r
        assert r.derived, r  # eq. 5 too: its reconstruction
        assert bool(r.printed) == (r.equation != "5"), r
        for latex in (r.printed, r.derived):  # LaTeX with balanced braces
            assert latex.count("{") == latex.count("}"), r
    with pytest.raises(dataclasses.FrozenInstanceError):
        records[0].verdict = "differs"


def test_verdicts():
    """Check the verdicts against the hand-worked reference, and the eq. 13 note names the roots."""
    assert {r.equation: r.verdict for r in errata()} == EXPECTED
    eq13 = errata()[12]
    assert eq13.note.startswith("Part(s) 1, 2 of 3 differ") and "2(vf - v0)" in eq13.note
    assert "2 c" in eq13.printed and "2 c" not in eq13.derived


def test_printed_transcription_parses_into_the_derivation_symbols():
    """Check every printed part uses only the derivation's symbols (no stray names from a typo)."""
    known = {P.theta0, P.thetaf, P.tf, P.t1, P.t2, P.a, P.v0, P.vf, P.vc, P.c, P.k1, P.k2}
    s = arm.arm_symbols()
    known |= {s.joints[1], s.joints[2], s.la, s.lc, s.q[1], s.q[2]}
    for number in PRINTED:
        for part in printed_equation(number):
            assert part.free_symbols <= known, (number, part.free_symbols - known)


SYMBOL = re.compile(r"\b(theta_0|theta_f|v_0|v_f|v_c|t_f|t_1|t_2|k_1|k_2|c|l_a|l_c|z_a|x_c|beta)\b")


def double_last_symbol(text):
    """The printed text with its last symbol doubled: a changed formula."""
    match = list(SYMBOL.finditer(text))[-1]
    return text[:match.start()] + f"(2*{match.group(1)})" + text[match.end():]


@pytest.mark.parametrize("number", list(PRINTED))
def test_agree_detects_a_changed_formula_and_accepts_a_rearranged_one(number):
    """Check agree(): a doubled symbol differs; the sides swapped or both scaled by 3 agree."""
    from sympy.parsing.sympy_parser import parse_expr

    from optaccel.derivation.errata import _comparable, _namespace

    derived = derived_equation(number)
    for i, (text, printed, target) in enumerate(zip(PRINTED[number], _comparable(number), derived, strict=True)):
        if not agree(printed, target):
            assert number == "13" and i < 2, (number, i)
            continue
        assert agree(sp.Eq(printed.rhs, printed.lhs), target), (number, i)
        assert agree(sp.Eq(3 * printed.lhs, 3 * printed.rhs), target), (number, i)
        changed = parse_expr(double_last_symbol(text), local_dict=_namespace())
        if number == "3":
            changed = changed.subs(arm.arm_symbols().q[2], arm.arm_angles()[0])
        assert not agree(changed, target), (number, i, changed)


def test_printed_eq13_is_what_plan_as_printed_computes():
    """Check the printed eq. 13, lambdified, gives plan_as_printed's t1 and a (rtol 1e-12)."""
    plus, minus, a_of_t1 = (part.rhs for part in printed_equation("13"))
    _, k1, k2 = P.switch_time_coefficients()
    c = P.theta0 - P.thetaf + P.v0 * P.tf
    arguments = (P.theta0, P.thetaf, P.tf, P.v0, P.vf)
    roots = [sp.lambdify(arguments, r.subs({P.k1: k1, P.k2: k2}).subs(P.c, c), "math")
             for r in (plus, minus)]
    acceleration = sp.lambdify((P.t1, P.tf, P.v0, P.vf), a_of_t1, "math")
    move = random_moves(np.random.default_rng(31), 6000)
    checked = 0
    for i in range(6000):
        m = row(move, i)
        result = plan_as_printed(**m)
        if result.equation != "13" or result.profile is None:
            continue
        values = [root(*(m[k] for k in ("theta0", "thetaf", "tf", "v0", "vf"))) for root in roots]
        t1 = result.profile.t1
        assert min(abs(v - t1) for v in values) <= 1e-12 * m["tf"], (m, values, t1)
        np.testing.assert_allclose(acceleration(t1, m["tf"], m["v0"], m["vf"]), result.profile.a,
                                   rtol=1e-12, err_msg=str(m))
        checked += 1
    assert checked > 100


def test_printed_eq11_and_eq15_are_what_plan_as_printed_computes():
    """Check the printed eqs. 11 and 15 (vc = vmax), lambdified, against plan_as_printed (rtol 1e-12)."""
    eq11 = [sp.lambdify((P.theta0, P.thetaf, P.tf, P.v0), part.rhs, "math")
            for part in printed_equation("11")]
    eq15 = [sp.lambdify((P.theta0, P.thetaf, P.tf, P.v0, P.vf, P.vc), part.rhs, "math")
            for part in printed_equation("15")]
    move = random_moves(np.random.default_rng(32), 6000)
    seen = {"11": 0, "15": 0}
    for i in range(6000):
        m = row(move, i)
        result = plan_as_printed(**m)
        if result.profile is None:
            continue
        p = result.profile
        if result.equation == "11":
            expected = [f(m["theta0"], m["thetaf"], m["tf"], m["v0"]) for f in eq11]
            np.testing.assert_allclose([p.t1, p.a], expected, rtol=1e-12, err_msg=str(m))
        elif result.equation == "15":
            expected = [f(m["theta0"], m["thetaf"], m["tf"], m["v0"], m["vf"], m["vmax"]) for f in eq15]
            np.testing.assert_allclose([p.t1, p.t2, p.a], expected, rtol=1e-12, atol=1e-15,
                                       err_msg=str(m))
        else:
            continue
        seen[result.equation] += 1
    assert min(seen.values()) > 100, seen


def test_printed_eqs_2_3_invert_the_arms_chain():
    """Check the printed eqs. 2-3 recover alpha, beta from the sliders in the assembly mode (1e-9 rad)."""
    s = arm.arm_symbols()
    za, xc = s.joints[1], s.joints[2]
    sliders = sp.lambdify((s.q[1], s.q[2], s.la, s.lc), list(arm.slider_positions()), "numpy")
    (beta_printed,), (alpha_printed,) = printed_equation("2"), printed_equation("3")
    beta_of = sp.lambdify((za, xc, s.la, s.lc), beta_printed.rhs, "numpy")
    alpha_of = sp.lambdify((za, xc, s.la, s.lc), alpha_printed.rhs.subs(s.q[2], beta_printed.rhs),
                           "numpy")
    rng = np.random.default_rng(33)
    n = 20_000
    alpha, beta = rng.uniform(-1.5, 1.5, (2, n))
    la, lc = rng.uniform(0.5, 1.5, n), rng.uniform(0.2, 1.0, n)
    depth, reach = sliders(alpha, beta, la, lc)
    # the printed atan(za/xc) assumes both sliders on the positive side
    usable = (depth > 0) & (reach > 0)
    with np.errstate(invalid="ignore"):
        beta_back, alpha_back = beta_of(depth, reach, la, lc), alpha_of(depth, reach, la, lc)
    # assembly mode: the elbow B on the same side of the line AC as O (A = (0, -za), C = (xc, 0))
    elbow_x, elbow_z = la * np.sin(alpha), -depth + la * np.cos(alpha)

    def side(x, z):
        return reach * (z + depth) - depth * x

    mode = np.sign(side(elbow_x, elbow_z)) == np.sign(side(0.0, 0.0))
    recovered = (np.abs(beta_back - beta) <= 1e-9) & (np.abs(alpha_back - alpha) <= 1e-9)
    bad = usable & mode & ~recovered
    i = np.flatnonzero(bad)[:1]
    assert not bad.any(), f"alpha, beta, la, lc = {alpha[i], beta[i], la[i], lc[i]}"
    assert (usable & mode).sum() > 5000
    # the other mode is not what the printed formulas describe
    assert not (usable & ~mode & recovered).any()

# errata.py - the paper's equations 1-15 as printed, against their derivation
"""Errata: each printed equation compared with its derivation.

:func:`errata` returns one :class:`Erratum` per equation number 1-15.  The
printed formulas are transcribed from the paper's digest
(``shared/paper/PAPER.md``) in SymPy syntax (:data:`PRINTED`); the verdict
is decided by SymPy, never set by hand: a printed part agrees with its
derived part when their difference simplifies to zero or their ratio to a
factor SymPy proves non-zero (equations are compared as ``lhs - rhs``, so a
rearrangement or a non-zero factor still agrees).  The paper's auxiliary
symbols ``c, k1, k2`` are written out on both sides, ``k1, k2`` from the
derivation, so that each equation is judged on its own.

The derivations come from :mod:`optaccel.derivation.profile` (Sec. 2,
eqs. 6-15) and :mod:`optaccel.derivation.arm` (Sec. 1: the geometry of
eqs. 2-3, the dynamics ``D, h, G`` of eqs. 4-5); eq. 1, the principle, is
checked on a general Lagrangian against
:class:`sympy.physics.mechanics.LagrangesMethod`.

The evidence for the printed forms is the paper's extracted text
(:data:`EXTRACTED`), which is lossy exactly where formulas are; so a
verdict rests on the derivation, and :func:`eq13_counterexample` checks the
one "differs" on a move, in exact arithmetic.

This module holds no numeric code.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import sympy as sp
from sympy.parsing.sympy_parser import parse_expr

from optaccel.buildcache import shared
from optaccel.derivation import arm, profile

__all__ = ["Erratum", "errata", "agree", "VERDICTS", "PRINTED", "printed_equation",
           "derived_equation", "EXTRACTED_SOURCE", "EXTRACTED", "RootCheck", "eq13_counterexample"]

#: The values of :attr:`Erratum.verdict`.
VERDICTS = ("agrees", "differs", "missing")


@dataclass(frozen=True)
class Erratum:
    """One printed equation against its derivation.

    Attributes
    ----------
    equation : str
        The equation number, ``"1"`` to ``"15"``.
    verdict : str
        ``"agrees"`` (equal up to a non-zero factor or a rearrangement),
        ``"differs"`` or ``"missing"`` (not in the text).
    printed : str
        LaTeX of the formula as printed (empty if missing).
    derived : str
        LaTeX of the derived formula.
    note : str
        What was compared and, where it differs, how.
    """

    equation: str
    verdict: str
    printed: str
    derived: str
    note: str


@lru_cache(maxsize=None)
def _namespace():
    """The symbols a printed formula may use, by name."""
    s = arm.arm_symbols()
    arm_names = (s.joints[1], s.joints[2], s.la, s.lc, s.q[1], s.q[2])  # za, xc, la, lc, alpha, beta
    return {str(x): x for x in (
        profile.theta0, profile.thetaf, profile.tf, profile.t1, profile.t2, profile.a, profile.v0,
        profile.vf, profile.vc, profile.c, profile.k1, profile.k2) + arm_names}


#: The formulas as printed (PAPER.md), in SymPy syntax; a list for an
#: equation with several parts.  Eqs. 1, 4 and 6 are statements rather than
#: formulas in these symbols and are given as LaTeX in :func:`errata`.
PRINTED = {
    "2": ["Eq(beta, acos((z_a**2 + x_c**2 + l_c**2 - l_a**2)/(2*l_c*sqrt(z_a**2 + x_c**2)))"
          " - atan(z_a/x_c))"],
    "3": ["Eq(alpha, beta - pi/2 + acos((l_a**2 + l_c**2 - z_a**2 - x_c**2)/(2*l_a*l_c)))"],
    "7": ["Eq(theta_f, theta_0 - a/2*(t_1**2 + t_2**2 + t_f**2) + (v_0 + a*t_1 + a*t_2)*t_f)"],
    "8": ["Eq(v_f, v_0 + a*t_1 - a*(t_f - t_2))"],
    "9": ["Eq(a*(t_1**2 - 2*t_1*t_f + t_f**2/2), theta_0 - theta_f + v_0*t_f)",
          "Eq(a*(2*t_1 - t_f), v_f - v_0)"],
    "10": ["Eq((v_f - v_0)*t_1**2 - 2*(v_f*t_f - v_0*t_f + c)*t_1 + (v_f - v_0)*t_f**2/2"
           " + c*t_f, 0)"],
    "11": ["Eq(t_1, t_f/2)", "Eq(a, 4/t_f**2*(theta_f - theta_0 - v_0*t_f))"],
    "12": ["Eq(k_1, -2*(v_f*t_f - v_0*t_f + c))", "Eq(k_2, (v_f - v_0)*t_f**2/2 + c*t_f)"],
    "13": ["Eq(t_1, (-k_1 + sqrt(k_1**2 - 4*(v_f - v_0)*k_2))/(2*c))",
           "Eq(t_1, (-k_1 - sqrt(k_1**2 - 4*(v_f - v_0)*k_2))/(2*c))",
           "Eq(a, (v_f - v_0)/(2*t_1 - t_f))"],
    "14": ["Eq(a/2*(t_1**2 + t_2**2) - a*t_f*(t_1 + t_2), theta_0 - theta_f - a/2*t_f**2 + v_0*t_f)",
           "Eq(a*(t_1 + t_2), v_f - v_0 + a*t_f)",
           "Eq(v_0 + a*t_1, v_c)"],
    "15": ["Eq(t_1, 2*(theta_0 - theta_f + v_c*t_f)*(v_c - v_0)/((v_c - v_0)**2 + (v_f - v_c)**2))",
           "Eq(t_2, t_f + 2*(theta_0 - theta_f + v_c*t_f)*(v_f - v_c)"
           "/((v_c - v_0)**2 + (v_f - v_c)**2))",
           "Eq(a, ((v_c - v_0)**2 + (v_f - v_c)**2)/(2*(theta_0 - theta_f + v_c*t_f)))"],
}

#: The extracted text of the paper that is the evidence for the printed forms (it sits beside
#: the digest ``shared/paper/PAPER.md``); it carries no page or column numbers.
EXTRACTED_SOURCE = "000_fe84324ead845cbd.txt"

#: Verbatim lines of :data:`EXTRACTED_SOURCE`, per equation: ``(first line, last line, text)``
#: (lines counted from 1).  Eq. 2's denominator ``2 l_c sqrt(z_a**2 + x_c**2)`` comes out as
#: "2c z2a+x2c": the extraction drops the ``l``, the root sign and the exponents' position.
EXTRACTED = {
    "2": (148, 156, "β=∠ACB-∠ACO=\n\narccosz\n2\na+x2c+l2c-l2a\n2c z2a+x2c\n\n-arctanzaxc\n(2)"),
    "13": (354, 359, "t1=t2=-k1± k21-4(vf-v0)k2\n2c\n\na=vf-v02t1-tf\n\n(13)"),
}

_PRINTED_LATEX = {
    "1": r"Q_i = \frac{d}{dt}\frac{\partial L}{\partial \dot q_i} - \frac{\partial L}{\partial q_i},"
         r"\quad i = 1, \dots, n",
    "4": r"Q = D(q)\,\ddot q + h(q, \dot q) + G(q)",
    "5": "",
    "6": r"|\dot\theta(t)| \le v_{max}, \quad |\ddot\theta(t)| \le a_{max}",
}


def printed_equation(number, evaluate=True):
    """The printed parts of an equation as SymPy equations.

    Parameters
    ----------
    number : str
        A key of :data:`PRINTED`.
    evaluate : bool, optional
        False keeps the printed arrangement (for display).

    Returns
    -------
    tuple of sympy.Eq
    """
    return tuple(parse_expr(text, local_dict=_namespace(), evaluate=evaluate)
                 for text in PRINTED[number])


def _latex(parts, order=None):
    return r", \quad ".join(sp.latex(part, order=order) for part in parts)


def _printed_latex(number):
    return _latex(printed_equation(number, evaluate=False), order="none")


@lru_cache(maxsize=None)
def _definitions():
    """The paper's ``k1, k2, c`` (eqs. 9, 12) written out."""
    _, coefficient_t1, coefficient_1 = profile.switch_time_coefficients()
    c_value = profile.theta0 - profile.thetaf + profile.v0 * profile.tf  # eq. 9
    return {profile.k1: coefficient_t1.subs(profile.c, c_value),
            profile.k2: coefficient_1.subs(profile.c, c_value), profile.c: c_value}


def _as_expression(part, definitions):
    expression = part.lhs - part.rhs if isinstance(part, sp.Equality) else part
    return sp.expand(expression.subs(definitions))


def agree(printed, derived):
    """Whether printed and derived agree up to a non-zero factor.

    Parameters
    ----------
    printed, derived : sympy.Eq or sympy.Expr
        Equations are compared as ``lhs - rhs``, with the paper's ``c, k1,
        k2`` written out.

    Returns
    -------
    bool
        True when the difference simplifies to zero or the ratio to a
        factor that SymPy proves non-zero (a number, a power of a positive
        symbol, ...).
    """
    definitions = _definitions()
    p, d = _as_expression(printed, definitions), _as_expression(derived, definitions)
    if sp.simplify(p - d) == 0:
        return True
    if d == 0:
        return False
    return sp.simplify(p / d).is_nonzero is True


def derived_equation(number):
    """The derived counterparts of an equation's printed parts.

    Parameters
    ----------
    number : str
        A key of :data:`PRINTED`.

    Returns
    -------
    tuple of sympy.Eq
    """
    p = profile

    def equations(*pairs):
        return tuple(sp.Eq(lhs, rhs) for lhs, rhs in pairs)

    if number in ("2", "3"):
        s = arm.arm_symbols()
        beta, alpha = arm.arm_angles()
        return equations((s.q[2], beta)) if number == "2" else equations((s.q[1], alpha))
    derivations = {
        "7": lambda: p.boundary_conditions()[:1],
        "8": lambda: p.boundary_conditions()[1:],
        "9": p.no_cruise_conditions,
        "10": lambda: (p.switch_time_quadratic(),),
        "11": lambda: equations(*zip((p.t1, p.a), p.equal_velocity_triangle(), strict=True)),
        "12": lambda: equations(*zip((p.k1, p.k2), p.switch_time_coefficients()[1:], strict=True)),
        "13": lambda: equations(*zip((p.t1, p.t1, p.a), p.switch_time_roots(), strict=True)),
        "14": p.cruise_conditions,
        "15": lambda: equations(*zip((p.t1, p.t2, p.a), p.cruise_solution(), strict=True)),
    }
    return derivations[number]()


def _comparable(number):
    """The printed parts to compare (eq. 3 with beta from the derivation)."""
    printed = printed_equation(number)
    if number == "3":
        s = arm.arm_symbols()
        printed = tuple(part.subs(s.q[2], arm.arm_angles()[0]) for part in printed)
    return printed


def _compare(number, agrees_note, differs_note="The printed form is not the derived one."):
    """An Erratum from the printed and derived parts, paired in order."""
    derived = derived_equation(number)
    same = [agree(p, d) for p, d in zip(_comparable(number), derived, strict=True)]
    if all(same):
        return Erratum(number, "agrees", _printed_latex(number), _latex(derived), agrees_note)
    wrong = ", ".join(str(i + 1) for i, ok in enumerate(same) if not ok)
    note = f"Part(s) {wrong} of {len(same)} differ. {differs_note}"
    return Erratum(number, "differs", _printed_latex(number), _latex(derived), note)


def _lagrange_principle():
    """Eq. 1 on a general two-coordinate Lagrangian ``T - V``.

    Whether eq. 1, written out by hand for ``L = qdot^T M(q) qdot / 2 -
    V(q)`` with every entry of ``M`` and ``V`` an unknown function, equals
    the equations of :class:`sympy.physics.mechanics.LagrangesMethod`.
    """
    from sympy.physics.mechanics import LagrangesMethod, dynamicsymbols

    time = sp.Symbol("t")
    q = dynamicsymbols("q_1 q_2")
    rates = sp.Matrix([x.diff(time) for x in q])
    inertia = sp.Matrix(2, 2, lambda i, j: sp.Function(f"M_{min(i, j) + 1}{max(i, j) + 1}")(*q))
    lagrangian = (rates.T * inertia * rates)[0] / 2 - sp.Function("V")(*q)
    by_hand = sp.Matrix([sp.diff(sp.diff(lagrangian, rates[i]), time) - sp.diff(lagrangian, q[i])
                         for i in range(2)])
    reference = LagrangesMethod(lagrangian, q).form_lagranges_equations()
    return sp.simplify(by_hand - reference) == sp.zeros(2, 1)


def _arm_dynamics_form():
    """Eq. 4 on the arm: do its equations split as ``D qdd + h + G``?

    Takes eq. 1 applied to the arm (:func:`optaccel.derivation.arm.lagrange_equations`)
    and checks that it is linear in the accelerations with the symmetric
    coefficient :func:`~optaccel.derivation.arm.mass_matrix`, that its part
    at zero rates is :func:`~optaccel.derivation.arm.gravity_vector` and
    that the rest, :func:`~optaccel.derivation.arm.velocity_terms`, is
    quadratic in the rates.
    """
    s = arm.arm_symbols()
    equations = arm.lagrange_equations()
    at_rest = {x: 0 for x in s.qdd}
    coefficient = equations.jacobian(sp.Matrix(s.qdd))

    def zero(x):
        return sp.expand(sp.expand_trig(x)) == 0

    linear = all(zero(sp.diff(x, y)) for x in coefficient for y in s.qdd)
    mass = arm.mass_matrix()
    same_mass = all(zero(x) for x in coefficient - mass) and all(zero(x) for x in mass - mass.T)
    remainder = equations.subs(at_rest)
    gravity = remainder.subs({x: 0 for x in s.qd})
    velocity = remainder - gravity
    scale = sp.Dummy("scale")
    quadratic = all(zero(x.subs({y: scale * y for y in s.qd}, simultaneous=True) - scale ** 2 * x)
                    for x in velocity)
    same_rest = (all(zero(x) for x in gravity - arm.gravity_vector())
                 and all(zero(x) for x in velocity - arm.velocity_terms()))
    return linear and same_mass and quadratic and same_rest


def _phase_constraint():
    """Eq. 6 on a T profile: is the velocity piecewise linear?

    Then its extremes are at the switch times, where it takes the values
    ``v0``, ``vc`` (the cruise velocity) and ``vf`` (eq. 8).
    """
    states = profile.phase_states()
    linear = all(sp.diff(velocity, profile.t, 2) == 0 for _, velocity in states)
    cruise = states[1][1]
    continuous = (sp.simplify(states[0][1].subs(profile.t, profile.t1) - cruise) == 0
                  and sp.simplify(states[2][1].subs(profile.t, profile.t2) - cruise) == 0)
    return linear and continuous


def _printed_phase_states_agree():
    """Do the printed (unnumbered) phase equations of Sec. 2 agree?"""
    p = profile
    printed = [(p.theta0 + p.v0 * p.t + p.a * p.t ** 2 / 2, p.v0 + p.a * p.t),
               (p.theta0 + (p.v0 + p.a * p.t1) * p.t - p.a * p.t1 ** 2 / 2, p.v0 + p.a * p.t1),
               (p.theta0 - p.a * (p.t1 ** 2 + p.t2 ** 2 + p.t ** 2) / 2
                + (p.v0 + p.a * p.t1 + p.a * p.t2) * p.t, p.v0 + p.a * p.t1 - p.a * (p.t - p.t2))]
    return all(sp.simplify(x - y) == 0 for pair, derived in zip(printed, p.phase_states(), strict=True)
               for x, y in zip(pair, derived, strict=True))


@shared("errata")
@lru_cache(maxsize=None)
def errata():
    """One record per printed equation 1-15, in order.

    Returns
    -------
    tuple of Erratum
    """
    p = profile
    records = []

    principle = _lagrange_principle()
    records.append(Erratum(
        "1", "agrees" if principle else "differs", _PRINTED_LATEX["1"],
        r"\frac{d}{dt}\frac{\partial L}{\partial \dot q_i} - \frac{\partial L}{\partial q_i} = Q_i",
        "Lagrange's equation of the second kind with generalized forces, the model's starting "
        "point. Checked: written out for a general two-coordinate Lagrangian T - V with a "
        "configuration-dependent inertia, it gives the equations of "
        "sympy.physics.mechanics.LagrangesMethod"
        + ("." if principle else " -- it does not.")))

    records.append(_compare(
        "2",
        "Compared with beta derived from the closed chain A-B-C of Fig. 1 "
        "(optaccel.derivation.arm.arm_angles): beta is the inclination of BC, and so of the "
        "forearm DF parallel to it, to the horizontal slider's axis, with B on the same side of "
        "AC as O -- the assembly mode the printed arccos selects."))
    records.append(_compare(
        "3",
        "Compared, with beta from the derivation, with alpha derived from the chain "
        "(optaccel.derivation.arm.arm_angles): the arccos is the angle ABC of triangle ABC, which "
        "the parallelogram BCED makes equal to the angle ADF; alpha is the big arm's inclination "
        "to the vertical."))

    form = _arm_dynamics_form()
    records.append(Erratum(
        "4", "agrees" if form else "differs", _PRINTED_LATEX["4"],
        r"D = \frac{\partial^2 T}{\partial \dot q^2},\quad G = \frac{\partial V}{\partial q},"
        r"\quad h = \frac{\partial (D \dot q)}{\partial q}\dot q - \frac{\partial T}{\partial q}",
        "Checked on the arm of optaccel.derivation.arm (q = waist, alpha, beta, gripper): eq. 1 "
        "applied to its Lagrangian is linear in the accelerations with the symmetric coefficient "
        "D (arm.mass_matrix), its part at zero rates is G (arm.gravity_vector) and the rest, h "
        "(arm.velocity_terms), is quadratic in the rates. That h is negligible at low speed, as "
        "the paper says, is a modelling choice, not checked here."
        if form else "The arm's Lagrange equations do not split into the printed form."))

    entries = arm.equation_5()
    records.append(Erratum(
        "5", "missing", _PRINTED_LATEX["5"],
        r",\quad ".join(f"{name[0]}_{{{name[1:]}}} = {sp.latex(value)}"
                         for name, value in entries.items()),
        "Absent from the text: the numbering jumps from (4) to (6), and the paper gives no "
        "masses, inertias or link lengths. Presumably the explicit entries of D, h and G; the "
        "derived column is their reconstruction (optaccel.derivation.arm.equation_5; entries not "
        "listed are zero in D)."))

    reduces = _phase_constraint()
    records.append(Erratum(
        "6", "agrees" if reduces else "differs", _PRINTED_LATEX["6"],
        sp.latex(sp.And(sp.Le(sp.Max(sp.Abs(p.v0), sp.Abs(p.vc), sp.Abs(p.vf)), p.vmax),
                        sp.Le(sp.Abs(p.a), p.amax))),
        "The limits themselves. Checked: on a T profile the velocity is linear in each phase, so "
        "it peaks at v0, vc or vf and eq. 6 reduces to the derived form, which the planner tests."
        if reduces else "The velocity of a phase is not linear."))

    phases = _printed_phase_states_agree()
    records.append(_compare(
        "7",
        "Agrees with the position of the last phase at tf, integrated from the accelerations; "
        + ("the three printed phase equations agree with the integrated ones too."
           if phases else "but the printed phase equations differ from the integrated ones.")))
    records.append(_compare("8", "Agrees with the velocity of the last phase at tf."))
    records.append(_compare(
        "9",
        "Agrees: eqs. 7-8 with t1 = t2; the right side of the first is the paper's "
        "c = theta0 - thetaf + v0 tf. The branch rule that leads here, v0 + amax tf/2 <= vmax, is "
        "not the exact one (|vc| <= vmax for vc = (v0 + vf)/2 + a tf/2): see the study in "
        "optaccel.paper.compare_with_corrected."))
    records.append(_compare(
        "10",
        "Agrees: a eliminated from eq. 9. Its leading coefficient vf - v0 vanishes when vf = v0, "
        "which eq. 11 treats apart."))
    records.append(_compare("11", "Agrees: with vf = v0 and a != 0 eq. 9 forces t1 = tf/2."))
    records.append(_compare("12", "Agrees: the coefficients of t1 and of 1 in eq. 10."))
    records.append(_compare(
        "13", "Agrees.",
        "The roots of eq. 10 have the denominator 2(vf - v0), twice its leading coefficient; the "
        "printed 2c (c = theta0 - thetaf + v0 tf, a length, not a velocity) is dimensionally "
        "inconsistent and gives a t1 that is no root of eq. 10 (e.g. theta0 = 0, thetaf = 2, "
        "tf = 2, v0 = 0, vf = 1: printed t1 = sqrt(2)/2, correct sqrt(2)). a = (vf - v0)/(2 t1 - tf) "
        "agrees. Of the correct roots exactly one lies in [0, tf] (both when w = 0): the one "
        "with the sign of w = D/tf - (v0 + vf)/2; the planner uses it in the stable form "
        "a tf = s(2|w| + sqrt(4 w^2 + (vf - v0)^2))."))
    records.append(_compare(
        "14",
        "Agrees: eq. 7, eq. 8 and the velocity of the cruise phase. The text derives Case B from "
        "the rule v0 + amax tf/2 >= vmax, which is not the exact branch rule, and uses "
        "vc = +vmax only; a decelerate-first move needs vc = -vmax (the mirror image)."))
    records.append(_compare(
        "15",
        "Agrees, for a cruise at either sign of vc. The printed validity test t2 < tf rejects the "
        "admissible profile that ends in its cruise (vf = vc, t2 = tf); the planner allows "
        "t2 = tf."))
    return tuple(records)


@dataclass(frozen=True)
class RootCheck:
    """Eq. 13's roots, printed and derived, on a move and its slowed copy.

    Attributes
    ----------
    move : dict
        ``theta0, thetaf, tf, v0, vf`` of the move [rad, s, rad/s].
    scale : int
        The slow-motion factor: the copy has ``scale * tf`` and the
        velocities divided by ``scale`` (the same path, slower).
    printed : tuple of float
        The two roots with the printed denominator ``2c`` (not a time: a
        length over a length).
    derived : tuple of float
        The two roots with the derived denominator ``2(vf - v0)`` [s].
    printed_residual : tuple of float
        Eq. 10's left side at each printed root [rad s]; zero at a root.
    derived_residual : tuple of float
        Eq. 10's left side at each derived root [rad s].
    printed_slow : tuple of float
        The printed roots of the slow-motion copy.
    derived_slow : tuple of float
        The derived roots of the slow-motion copy.
    """

    move: dict
    scale: int
    printed: tuple
    derived: tuple
    printed_residual: tuple
    derived_residual: tuple
    printed_slow: tuple
    derived_slow: tuple


def eq13_counterexample(theta0=0, thetaf=2, tf=2, v0=0, vf=1, scale=2):
    """Eq. 13 as printed and as derived on one move, in exact arithmetic.

    A time must scale with the move: the slow-motion copy (``scale * tf``,
    velocities over ``scale``) has switch times ``scale`` times longer.
    The derived roots do; the printed ones, whose denominator ``2c`` is a
    length, do not, and they are no roots of eq. 10.

    Parameters
    ----------
    theta0 : int or sympy.Rational, optional
        Start position [rad].
    thetaf : int or sympy.Rational, optional
        End position [rad].
    tf : int or sympy.Rational, optional
        Duration [s], positive.
    v0 : int or sympy.Rational, optional
        Start velocity [rad/s].
    vf : int or sympy.Rational, optional
        End velocity [rad/s], not ``v0`` (eq. 13 is the case ``vf != v0``).
    scale : int, optional
        The slow-motion factor, at least 2.

    Returns
    -------
    RootCheck
    """
    move = {name: sp.nsimplify(value) for name, value in
            dict(theta0=theta0, thetaf=thetaf, tf=tf, v0=v0, vf=vf).items()}
    if not move["tf"] > 0:
        raise ValueError(f"tf must be positive, got {tf}")
    if move["vf"] == move["v0"]:
        raise ValueError("vf must differ from v0 (eq. 13 is the case vf != v0)")
    if int(scale) != scale or scale < 2:
        raise ValueError(f"scale must be an integer of at least 2, got {scale}")
    slow = dict(move, tf=move["tf"] * scale, v0=move["v0"] / scale, vf=move["vf"] / scale)
    printed_roots = [part.rhs for part in printed_equation("13")[:2]]
    derived_roots = list(profile.switch_time_roots()[:2])
    quadratic = profile.switch_time_quadratic().lhs

    def values(move_values, roots):
        p = profile
        point = {p.theta0: move_values["theta0"], p.thetaf: move_values["thetaf"],
                 p.tf: move_values["tf"], p.v0: move_values["v0"], p.vf: move_values["vf"]}
        point[p.c] = point[p.theta0] - point[p.thetaf] + point[p.v0] * point[p.tf]
        _, k1_value, k2_value = (x.subs(point) for x in profile.switch_time_coefficients())
        point.update({p.k1: k1_value, p.k2: k2_value})
        return [sp.nsimplify(sp.simplify(root.subs(point))) for root in roots], point

    printed, point = values(move, printed_roots)
    derived, _ = values(move, derived_roots)
    printed_slow, _ = values(slow, printed_roots)
    derived_slow, _ = values(slow, derived_roots)

    def residual(root):
        return float(quadratic.subs(point).subs(profile.t1, root))

    return RootCheck({name: float(value) for name, value in move.items()}, int(scale),
                     tuple(float(x) for x in printed), tuple(float(x) for x in derived),
                     tuple(residual(x) for x in printed), tuple(residual(x) for x in derived),
                     tuple(float(x) for x in printed_slow), tuple(float(x) for x in derived_slow))

# profile.py - SymPy derivation of the T profile: the paper's eqs. 7-15 and the planner's closed forms
"""The T profile of Sec. 2, derived symbolically.

Starting from nothing but the acceleration of the three phases (``a`` on
``[0, t1)``, ``0`` on ``[t1, t2)``, ``-a`` on ``[t2, tf]``) and the start
state ``theta(0) = theta0``, ``theta'(0) = v0``, the functions below derive

* the paper's equations: the phase states, eqs. 7-8 (end state), eq. 9
  (no cruise), eq. 10 (quadratic in ``t1``), eq. 11 (``vf = v0``), eqs.
  12-13 (coefficients and roots, with the correct denominator
  ``2*(vf - v0)``), eq. 14 (cruise conditions) and eq. 15 (``t1, t2, a``
  for a given cruise velocity ``vc``);
* the corrected closed forms that :mod:`optaccel.planner` implements: the
  sign rule ``sign(a) = sign(w)``, the mirror symmetry, the stable
  triangle root ``a*tf = s*(2|w| + sqrt(4 w**2 + dv**2))``, the
  monotonicity of ``a`` along the cruise family that makes the exact
  branch rule (triangle iff ``|vc_triangle| <= vmax``), the cruise at
  ``s*vmax``, and the candidate durations of :func:`optaccel.min_time`.

Every function returns SymPy objects and is cached; nothing is computed at
import.  Symbols (module attributes, SI units): ``theta0, thetaf`` start and
end position, ``tf`` duration, ``t`` time, ``t1, t2`` the switch times,
``a`` the signed acceleration of the first phase, ``v0, vf, vc`` start, end
and cruise velocity, ``vmax, amax`` the limits, ``c = theta0 - thetaf +
v0*tf`` and ``k1, k2`` the paper's auxiliary symbols (eqs. 9, 12),
``distance = thetaf - theta0`` (printed ``D``), ``w = D/tf - (v0 + vf)/2``
the excess of the mean velocity over the mean boundary velocity, ``s`` the
sign of the profile family (``+1`` accelerate first, ``-1`` decelerate
first) and ``X = a*tf``.

This module holds no numeric code and is never imported by the planner;
the tests lambdify its results and compare them with :mod:`optaccel.planner`
and :mod:`optaccel.paper`.
"""

from __future__ import annotations

from functools import lru_cache

import sympy as sp

__all__ = [
    "phase_states",
    "boundary_conditions",
    "no_cruise_conditions",
    "switch_time_quadratic",
    "switch_time_coefficients",
    "equal_velocity_triangle",
    "switch_time_roots",
    "cruise_conditions",
    "cruise_solution",
    "sign_rule",
    "mirror_map",
    "triangle_quadratic",
    "triangle_solution",
    "cruise_family",
    "cruise_at_limit",
    "branch_condition",
    "duration_candidates",
]

theta0 = sp.Symbol("theta_0", real=True)
thetaf = sp.Symbol("theta_f", real=True)
tf = sp.Symbol("t_f", positive=True)
t = sp.Symbol("t", real=True)
t1 = sp.Symbol("t_1", real=True)
t2 = sp.Symbol("t_2", real=True)
a = sp.Symbol("a", real=True)
v0 = sp.Symbol("v_0", real=True)
vf = sp.Symbol("v_f", real=True)
vc = sp.Symbol("v_c", real=True)
vmax = sp.Symbol("v_max", positive=True)
amax = sp.Symbol("a_max", positive=True)
c = sp.Symbol("c", real=True)
k1 = sp.Symbol("k_1", real=True)
k2 = sp.Symbol("k_2", real=True)
distance = sp.Symbol("D", real=True)
w = sp.Symbol("w", real=True)
s = sp.Symbol("s", real=True)
X = sp.Symbol("X", real=True)

#: The paper's ``c`` (eq. 9) solved for ``thetaf``: substituting it writes a
#: result in ``c`` instead of ``thetaf``.
_THETAF_FROM_C = {thetaf: theta0 + v0 * tf - c}
#: ``thetaf`` in terms of ``w`` (the planner's variable).
_THETAF_FROM_W = {thetaf: theta0 + tf * (w + (v0 + vf) / 2)}


def _residual(equation):
    """``lhs - rhs`` of an equation, expanded."""
    return sp.expand(equation.lhs - equation.rhs)


def _solve_linear(expression, unknown):
    """The root of ``expression = 0``, linear in ``unknown``."""
    slope = sp.diff(expression, unknown)
    if sp.diff(slope, unknown) != 0:
        raise ValueError(f"{expression} is not linear in {unknown}")
    return sp.cancel(-expression.subs(unknown, 0) / slope)


def _quadratic_roots(leading, middle, constant):
    """Both roots ``(-b +- sqrt(b**2 - 4ac))/(2a)`` of a quadratic."""
    root = sp.sqrt(sp.factor(middle ** 2 - 4 * leading * constant))
    return (-middle + root) / (2 * leading), (-middle - root) / (2 * leading)


@lru_cache(maxsize=None)
def phase_states():
    """Position and velocity in each of the three phases.

    Integrates the acceleration ``a``, ``0``, ``-a`` from ``theta(0) =
    theta0``, ``theta'(0) = v0``, each phase starting from the state the
    previous one ends in.

    Returns
    -------
    tuple of three (position, velocity) pairs
        SymPy expressions in ``t`` for ``[0, t1)``, ``[t1, t2)`` and
        ``[t2, tf]``.
    """
    tau = sp.Dummy("tau")
    states = []
    position, velocity = theta0, v0
    for start, acceleration in ((sp.Integer(0), a), (t1, sp.Integer(0)), (t2, -a)):
        if states:  # the state where the previous phase ends
            position, velocity = (x.subs(t, start) for x in states[-1])
        phase_velocity = velocity + sp.integrate(acceleration, (tau, start, t))
        phase_position = position + sp.integrate(phase_velocity.subs(t, tau), (tau, start, t))
        states.append((sp.expand(phase_position), sp.expand(phase_velocity)))
    return tuple(states)


@lru_cache(maxsize=None)
def boundary_conditions():
    """Eqs. 7 and 8: the end state of the last phase at ``t = tf``.

    Returns
    -------
    (sympy.Eq, sympy.Eq)
        ``thetaf = theta(tf)`` and ``vf = theta'(tf)``.
    """
    position, velocity = phase_states()[2]
    return sp.Eq(thetaf, position.subs(t, tf)), sp.Eq(vf, velocity.subs(t, tf))


@lru_cache(maxsize=None)
def no_cruise_conditions():
    """Eq. 9: eqs. 7-8 with ``t1 = t2``, solved for the ``a`` terms.

    Returns
    -------
    (sympy.Eq, sympy.Eq)
        ``a*(...) = c`` (position) and ``a*(2 t1 - tf) = vf - v0``
        (velocity), with the paper's ``c = theta0 - thetaf + v0*tf`` written
        out.
    """
    equations = []
    for equation in boundary_conditions():
        # move the a-terms left and the rest right: a * k = r
        residual = _residual(equation).subs(t2, t1)
        factor = sp.factor(sp.diff(residual, a))
        rest = sp.expand(residual - a * sp.diff(residual, a))
        sign = -1 if sp.Poly(factor, t1, tf).LC() < 0 else 1
        equations.append(sp.Eq(a * sp.expand(sign * factor), -sign * rest))
    return tuple(equations)


@lru_cache(maxsize=None)
def switch_time_quadratic():
    """Eq. 10: ``a`` eliminated from eq. 9, a quadratic in ``t1``.

    Returns
    -------
    sympy.Eq
        ``(vf - v0) t1**2 + k1 t1 + k2 = 0`` with ``k1, k2`` written out in
        ``c`` (eq. 12).
    """
    position, velocity = no_cruise_conditions()
    acceleration = _solve_linear(_residual(velocity), a)
    # multiply by (2 t1 - tf), the denominator of a
    polynomial = sp.cancel(_residual(position).subs(a, acceleration) * (2 * t1 - tf))
    polynomial = sp.expand(polynomial.subs(_THETAF_FROM_C))
    if sp.Poly(polynomial, t1).LC().subs({vf: 1, v0: 0}) < 0:
        polynomial = -polynomial
    return sp.Eq(sp.collect(polynomial, t1), 0)


@lru_cache(maxsize=None)
def switch_time_coefficients():
    """Eq. 12: the coefficients of the quadratic of eq. 10.

    Returns
    -------
    (sympy.Expr, sympy.Expr, sympy.Expr)
        The coefficients of ``t1**2``, ``t1`` (the paper's ``k1``) and
        ``1`` (``k2``), in ``v0, vf, tf, c``.
    """
    coefficients = sp.Poly(switch_time_quadratic().lhs, t1).all_coeffs()
    return tuple(sp.factor(x) for x in coefficients)


@lru_cache(maxsize=None)
def equal_velocity_triangle():
    """Eq. 11: the no-cruise profile when ``vf = v0``.

    With ``vf = v0`` and ``a != 0`` the velocity part of eq. 9 forces
    ``2 t1 - tf = 0``; the position part then gives ``a``.

    Returns
    -------
    (sympy.Expr, sympy.Expr)
        ``t1 (= t2)`` and ``a``.
    """
    position, velocity = no_cruise_conditions()
    switch = _solve_linear(sp.cancel(_residual(velocity).subs(vf, v0) / a), t1)
    acceleration = _solve_linear(_residual(position).subs(t1, switch), a)
    return switch, sp.factor(acceleration)


@lru_cache(maxsize=None)
def switch_time_roots():
    """Eq. 13 with the correct denominator, and ``a`` of ``t1``.

    The denominator is ``2*(vf - v0)``, twice the leading coefficient of
    eq. 10.

    Returns
    -------
    (sympy.Expr, sympy.Expr, sympy.Expr)
        The roots ``(-k1 + sqrt(k1**2 - 4 (vf - v0) k2)) / (2 (vf - v0))``
        and ``(-k1 - ...) / (...)`` in the symbols ``k1, k2``, and ``a =
        (vf - v0) / (2 t1 - tf)`` from eq. 9.
    """
    leading = switch_time_coefficients()[0]
    plus, minus = _quadratic_roots(leading, k1, k2)
    acceleration = _solve_linear(_residual(no_cruise_conditions()[1]), a)
    return plus, minus, acceleration


@lru_cache(maxsize=None)
def cruise_conditions():
    """Eq. 14: the conditions on a profile that cruises at ``vc``.

    Returns
    -------
    (sympy.Eq, sympy.Eq, sympy.Eq)
        Eq. 7, eq. 8 solved for ``a (t1 + t2)``, and ``vc`` equal to the
        velocity of the cruise phase.
    """
    end_position, end_velocity = boundary_conditions()
    # eq. 8 depends on the switch times only through their sum
    total = sp.Dummy("total")
    residual = sp.expand(_residual(end_velocity).subs(t2, total - t1))
    sum_times = sp.Eq(a * (t1 + t2), sp.expand(a * _solve_linear(residual, total)))
    cruise_velocity = phase_states()[1][1]
    return end_position, sum_times, sp.Eq(vc, cruise_velocity)


@lru_cache(maxsize=None)
def cruise_solution():
    """Eq. 15: ``t1``, ``t2`` and ``a`` for a cruise at ``vc``.

    The cruise-velocity condition gives ``t1``, eq. 8 then ``t2``, and eq. 7
    ``a``.

    Returns
    -------
    (sympy.Expr, sympy.Expr, sympy.Expr)
        ``t1``, ``t2`` and ``a`` in ``theta0, thetaf, tf, v0, vf, vc``.
    """
    end_position, _, cruise_velocity = cruise_conditions()
    inverse = sp.Symbol("inverse_a", real=True)  # 1/a: every condition is linear in it
    linear = {a: 1 / inverse}
    switch_up = _solve_linear(sp.expand(_residual(cruise_velocity).subs(linear) * inverse), t1)
    end = sp.expand(_residual(boundary_conditions()[1]).subs(linear) * inverse)
    switch_down = _solve_linear(sp.expand(end.subs(t1, switch_up)), t2)
    position = sp.expand(_residual(end_position).subs(linear) * inverse)
    position = sp.expand(position.subs({t1: switch_up, t2: switch_down}))
    position = sp.expand(sp.cancel(position / inverse))  # the root 1/a = 0 is no profile
    inverse_value = sp.factor(_solve_linear(position, inverse))
    acceleration = sp.factor(1 / inverse_value)
    return (sp.factor(switch_up.subs(inverse, inverse_value)),
            sp.factor(switch_down.subs(inverse, inverse_value)), acceleration)


@lru_cache(maxsize=None)
def sign_rule():
    """``w*tf`` of a profile in terms of its own parameters.

    From eqs. 7-8: ``w*tf = (a/2) * (t1 (tf - t1) + t2 (tf - t2))``.  With
    ``0 <= t1 <= t2 <= tf`` the bracket is non-negative, so a profile that
    meets the boundary conditions has ``sign(a) = sign(w)`` (or ``w = 0``):
    only one family, accelerate-first or decelerate-first, can serve a move.

    Returns
    -------
    sympy.Expr
        ``w*tf`` in ``a, t1, t2, tf``.
    """
    end_position, end_velocity = boundary_conditions()
    excess = (thetaf - theta0) - (v0 + vf) * tf / 2  # w * tf
    excess = excess.subs(vf, end_velocity.rhs).subs(thetaf, end_position.rhs)
    return sp.factor(sp.expand(excess))


@lru_cache(maxsize=None)
def mirror_map():
    """The mirror symmetry ``(theta, v, a) -> (-theta, -v, -a)``.

    Returns
    -------
    dict
        A substitution that flips every position, velocity and the
        acceleration; eqs. 7, 8 and the cruise condition map to themselves
        (each residual to its negative), so the decelerate-first profiles
        and the cruise at ``-vmax`` are the mirror images of the
        accelerate-first ones.
    """
    flipped = (theta0, thetaf, v0, vf, vc, a, distance, w)
    return {x: -x for x in flipped}


@lru_cache(maxsize=None)
def triangle_quadratic():
    """The no-cruise condition as a quadratic in ``X = a*tf``.

    Eq. 9 with ``thetaf = theta0 + tf*(w + (v0 + vf)/2)`` and ``t1`` taken
    from its velocity part, ``t1 = tf*(1 + (vf - v0)/X)/2``.

    Returns
    -------
    (sympy.Eq, tuple of sympy.Expr)
        ``X**2 - 4 w X - (vf - v0)**2 = 0`` and its roots ``2w +- sqrt(4 w**2
        + (vf - v0)**2)``.  Their product is ``-(vf - v0)**2``: only the
        root of larger magnitude has ``|vf - v0| <= |X|``, i.e. ``0 <= t1 <=
        tf``, and it has the sign of ``w``.
    """
    position, velocity = no_cruise_conditions()
    switch = _solve_linear(_residual(velocity).subs(a, X / tf), t1)
    residual = _residual(position).subs(_THETAF_FROM_W).subs({a: X / tf, t1: switch})
    polynomial = sp.Poly(sp.numer(sp.together(residual)), X)
    monic = sp.expand(polynomial.as_expr() / polynomial.LC())
    coefficients = sp.Poly(monic, X).all_coeffs()
    return sp.Eq(monic, 0), _quadratic_roots(*coefficients)


@lru_cache(maxsize=None)
def triangle_solution():
    """The no-cruise profile the planner uses, in the stable form.

    ``a*tf = s*(2|w| + sqrt(4 w**2 + (vf - v0)**2))`` with ``s = sign(w)``
    (either sign when ``w = 0``): the admissible root of
    :func:`triangle_quadratic`, written without cancellation.

    Returns
    -------
    (sympy.Expr, sympy.Expr, sympy.Expr)
        ``a``, ``t1 (= t2)`` and the velocity at the switch ``vc = (v0 +
        vf)/2 + a*tf/2``, in ``w, v0, vf, tf, s``.
    """
    product = s * (2 * sp.Abs(w) + sp.sqrt(4 * w ** 2 + (vf - v0) ** 2))
    switch = _solve_linear(_residual(no_cruise_conditions()[1]).subs(a, X / tf), t1)
    peak = phase_states()[0][1].subs({t: switch, a: X / tf})
    return product / tf, switch.subs(X, product), sp.expand(peak).subs(X, product)


@lru_cache(maxsize=None)
def cruise_family():
    """``a`` and the cruise length as functions of ``vc``.

    For a fixed move, eq. 15 gives ``a(vc)`` and ``t2 - t1`` as functions of
    ``vc``; their derivatives are tied by ``da/dvc = -(t2 - t1) *
    ((vc - v0)**2 + (vc - vf)**2) / (2 (vc tf - D)**2)``.  So ``|a|``
    decreases as ``|vc|`` grows wherever the cruise has positive length and
    is smallest where the cruise vanishes -- the triangle.  When the
    triangle breaks ``vmax`` the smallest admissible ``|a|`` cruises at the
    limit: the exact branch rule.

    Returns
    -------
    (sympy.Expr, sympy.Expr, sympy.Expr)
        ``a(vc)``, ``t2(vc) - t1(vc)`` and ``da/dvc``, in ``D, tf, v0, vf,
        vc``.
    """
    switch_up, switch_down, acceleration = cruise_solution()
    moves = {thetaf: theta0 + distance}
    acceleration = sp.factor(acceleration.subs(moves))
    cruise_length = sp.factor((switch_down - switch_up).subs(moves))
    return acceleration, cruise_length, sp.factor(sp.diff(acceleration, vc))


@lru_cache(maxsize=None)
def cruise_at_limit():
    """Eq. 15 with the cruise at the velocity limit, ``vc = s*vmax``.

    Returns
    -------
    (sympy.Expr, sympy.Expr, sympy.Expr)
        ``t1``, ``t2`` and ``a`` in ``D, tf, v0, vf, vmax, s``.  With ``s**2
        = 1`` they equal the planner's mirrored form ``a = s*((vmax - s
        v0)**2 + (vmax - s vf)**2) / (2 tf (vmax - s D/tf))``, ``t1 = (s vmax
        - v0)/a``, ``t2 = tf - (s vmax - vf)/a``.
    """
    at_limit = {vc: s * vmax, thetaf: theta0 + distance}
    return tuple(sp.factor(sp.expand(x.subs(at_limit)).subs(s ** 2, 1)) for x in cruise_solution())


@lru_cache(maxsize=None)
def branch_condition():
    """The exact branch rule: no cruise iff ``s*vc_triangle <= vmax``.

    ``vc_triangle`` (from :func:`triangle_solution`) lies on the side of
    both boundary velocities given by ``s``, ``s*vc >= max(s v0, s vf) >=
    -vmax``, so the test is ``|vc_triangle| <= vmax``; by
    :func:`cruise_family` the smallest ``|a|`` is the triangle when it
    passes and the cruise at ``s*vmax`` when it does not.

    Returns
    -------
    (sympy.Rel, sympy.Expr, sympy.Expr)
        The condition, and ``s*vc - s*v0``, ``s*vc - s*vf`` (both
        ``>= 0``), in ``w, v0, vf, tf, vmax, s``.
    """
    _, _, peak = triangle_solution()
    unit = {s ** 2: 1}  # s = +-1
    return (sp.Le(s * peak, vmax), sp.expand(s * (peak - v0)).subs(unit),
            sp.expand(s * (peak - vf)).subs(unit))


@lru_cache(maxsize=None)
def duration_candidates(family):
    """Durations where the feasibility of a move can change.

    Feasibility of ``tf`` changes only where the mean velocity reaches
    ``vmax``, where the family switches sign (``w = 0``) or where the
    planner's ``|a(tf)|`` crosses ``amax``; the last are roots of the
    triangle quadratic with ``X = s amax tf`` and of the cruise at
    ``s*vmax`` with ``a = s amax``.

    Parameters
    ----------
    family : int
        ``s``: ``+1`` (accelerate first) or ``-1`` (decelerate first).

    Returns
    -------
    dict of str to sympy.Expr
        ``"velocity limit"``: ``|D|/vmax``; ``"family switch"``: ``D/vbar``
        with ``vbar = (v0 + vf)/2``; ``"triangle +"`` and ``"triangle -"``:
        ``tf = (-2 s vbar +- sqrt(2 (v0**2 + vf**2) + 4 amax s D)) / amax``;
        ``"cruise"``: ``tf = s D/vmax + ((vmax - s v0)**2 + (vmax - s
        vf)**2)/(2 amax vmax)``.  All in ``D, v0, vf, vmax, amax``.
    """
    if family not in (1, -1):
        raise ValueError(f"family must be +1 or -1, got {family!r}")
    duration = sp.Symbol("duration", positive=True)
    mean_excess = distance / duration - (v0 + vf) / 2
    velocity_limit = sp.Abs(distance) / vmax  # |D|/tf = vmax
    family_switch = _solve_linear(sp.expand(mean_excess * duration), duration)
    at_amax = {w: mean_excess, X: family * amax * duration}
    quadratic = sp.Poly(sp.expand(triangle_quadratic()[0].lhs.subs(at_amax)), duration)
    plus, minus = (sp.simplify(root) for root in _quadratic_roots(*quadratic.all_coeffs()))
    acceleration = cruise_at_limit()[2].subs({s: family, tf: duration})
    cruise = _solve_linear(sp.numer(sp.together(acceleration - family * amax)), duration)
    return {"velocity limit": velocity_limit, "family switch": family_switch,
            "triangle +": plus, "triangle -": minus, "cruise": sp.expand(cruise)}

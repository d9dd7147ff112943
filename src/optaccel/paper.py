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
This module holds no corrected code; see :mod:`optaccel.planner`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from optaccel.planner import _check_move
from optaccel.profiles import TProfile

__all__ = ["PrintedResult", "plan_as_printed"]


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

    Parameters are those of :func:`optaccel.plan`.  Returns a
    :class:`PrintedResult`; never raises for a move the procedure cannot
    plan (``reason`` says why), only for invalid input (``ValueError``).
    """
    theta0, thetaf, tf, vmax, amax, v0, vf = _check_move(theta0, thetaf, tf, vmax, amax, v0, vf)
    if v0 + 0.5 * amax * tf <= vmax:
        return _case_a(theta0, thetaf, tf, amax, v0, vf)
    return _case_b(theta0, thetaf, tf, vmax, amax, v0, vf)


def _result(branch, equation, theta0, thetaf, tf, v0, vf, t1, t2, a, amax):
    if not (math.isfinite(a) and math.isfinite(t1) and math.isfinite(t2)):
        return PrintedResult(branch, equation, None, f"eq. {equation} gives a non-finite value")
    if abs(a) > amax:
        return PrintedResult(branch, equation, None,
                             f"|a| = {abs(a):.6g} exceeds amax = {amax:.6g}")
    profile = TProfile(theta0, thetaf, tf, v0, vf, t1, t2, a, v0 + a * t1,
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

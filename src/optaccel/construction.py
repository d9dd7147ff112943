# construction.py - the paper's velocity-plane construction of Figs. 2-6
"""The velocity-plane construction of the paper's Figs. 2-6, as numbers.

In the (t, v) plane the move starts at ``B1 = (0, v0)`` and ends at
``B3 = (tf, vf)``.  The line from B1 with slope ``+amax`` and the line into
B3 with slope ``-amax`` meet at ``B2``; every velocity curve with
``|acceleration| <= amax`` that starts in the positive direction lies in the
triangle B1 B2 B3.  The velocity limit ``L1: v = vmax`` cuts the triangle at
``M1`` and ``M2`` when ``B2`` lies above it, leaving the quadrilateral
B1 M1 M2 B3 (Fig. 2).  The optimal profile cruising at the limit runs
through ``D1 = (t1, vmax)`` and ``D2 = (t2, vmax)`` (Fig. 6).

This module only computes points; :mod:`optaccel.figures` draws them.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from optaccel.planner import _check_move, _solve, plan
from optaccel.profiles import TProfile

__all__ = ["CASE_A_MOVE", "CASE_B_MOVE", "VelocityConstruction", "velocity_construction"]

#: Illustrative move of Figs. 3-4 (the paper's figures are schematic and carry
#: no numbers; rad, s, rad/s, rad/s^2), in Case A (``v0 + amax*tf/2 <= vmax``)
#: where the no-cruise profile stays under the limit.
CASE_A_MOVE = dict(theta0=0.0, thetaf=0.9, tf=2.0, vmax=1.2, amax=0.9, v0=0.1, vf=0.3)
#: Illustrative move of Figs. 2, 5 and 6, in Case B, where the limit cuts the
#: ``amax`` triangle and the no-cruise profile would exceed it.
CASE_B_MOVE = dict(theta0=0.0, thetaf=1.2, tf=2.0, vmax=0.75, amax=1.5, v0=0.1, vf=0.2)


@dataclass(frozen=True)
class VelocityConstruction:
    """Named points of the construction, each a ``(t [s], v)`` pair or None.

    Attributes
    ----------
    B1, B2, B3 : tuple of float
        Start, apex of the ``amax`` triangle, end.
    M1, M2 : tuple of float or None
        Where ``v = vmax`` cuts B1 B2 and B2 B3 (None when B2 is below it).
    D1, D2 : tuple of float or None
        Ends of the optimal profile's cruise at ``+vmax`` (None when it
        does not cruise at ``+vmax``).
    optimal : TProfile
        The planner's profile (:func:`optaccel.plan`).
    unconstrained : TProfile
        The no-cruise profile of smallest ``|a|`` ignoring ``vmax`` (the
        Case-A solution of eqs. 9-13), which Case B rejects when its
        velocity exceeds the limit.
    vmax, amax : float
        The limits.
    paper_case : str
        ``"A"`` when the paper's rule ``v0 + amax*tf/2 <= vmax`` holds, else ``"B"``.
    """

    B1: tuple
    B2: tuple
    B3: tuple
    M1: tuple | None
    M2: tuple | None
    D1: tuple | None
    D2: tuple | None
    optimal: TProfile
    unconstrained: TProfile
    vmax: float
    amax: float
    paper_case: str


def velocity_construction(theta0, thetaf, tf, *, vmax, amax, v0=0.0, vf=0.0):
    """The points of Figs. 2-6 for one move.

    D1 and D2 come from the planner's optimal profile, so the move must be
    feasible (``InfeasibleError`` otherwise).

    Parameters
    ----------
    theta0, thetaf, tf, vmax, amax, v0, vf : float
        The move, as for :func:`optaccel.plan`.

    Returns
    -------
    VelocityConstruction
    """
    theta0, thetaf, tf, vmax, amax, v0, vf = _check_move(theta0, thetaf, tf, vmax, amax, v0, vf)
    apex_t = 0.5 * (vf - v0 + amax * tf) / amax
    apex = (apex_t, v0 + amax * apex_t)
    if apex[1] > vmax:
        m1 = ((vmax - v0) / amax, vmax)
        m2 = (tf - (vmax - vf) / amax, vmax)
    else:
        m1 = m2 = None
    profile = plan(theta0, thetaf, tf, vmax=vmax, amax=amax, v0=v0, vf=vf)
    if profile.case == "trapezoid" and profile.vc == vmax:
        d1, d2 = (profile.t1, vmax), (profile.t2, vmax)
    else:
        d1 = d2 = None
    a, t1, t2, vc = _solve(thetaf - theta0, tf, v0, vf, math.inf)
    unconstrained = TProfile(theta0, thetaf, tf, v0, vf, t1, t2, a, vc, "triangle")
    return VelocityConstruction(B1=(0.0, v0), B2=apex, B3=(tf, vf), M1=m1, M2=m2, D1=d1, D2=d2,
                                optimal=profile, unconstrained=unconstrained, vmax=vmax, amax=amax,
                                paper_case="A" if v0 + 0.5 * amax * tf <= vmax else "B")

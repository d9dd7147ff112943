# derivation - SymPy derivations of the paper's equations, checked against the numeric code
"""Symbolic derivations (SymPy) of the equations of Zhao, Zhong & Zheng.

Each submodule derives one part of the paper from first principles and
returns SymPy expressions from cached functions (nothing heavy runs at
import):

* :mod:`optaccel.derivation.profile` -- the T profile of Sec. 2: eqs. 7-15
  and the corrected closed forms used by :mod:`optaccel.planner`;
* :mod:`optaccel.derivation.arm` -- the arm of Sec. 1 (Fig. 1, eqs. 1-5);
* :mod:`optaccel.derivation.errata` -- :func:`errata`, one record per
  printed equation 1-15, printed form against derived form.

The numeric code never imports this package: SymPy is needed only to
derive and to check, not to plan.  The names below are re-exported from
the submodules, where they are documented.
"""

from optaccel.derivation.errata import Erratum, errata
from optaccel.derivation.profile import (
    boundary_conditions,
    branch_condition,
    cruise_at_limit,
    cruise_conditions,
    cruise_family,
    cruise_solution,
    duration_candidates,
    equal_velocity_triangle,
    mirror_map,
    no_cruise_conditions,
    phase_states,
    sign_rule,
    switch_time_coefficients,
    switch_time_quadratic,
    switch_time_roots,
    triangle_quadratic,
    triangle_solution,
)

__all__ = [
    "Erratum",
    "errata",
    "boundary_conditions",
    "branch_condition",
    "cruise_at_limit",
    "cruise_conditions",
    "cruise_family",
    "cruise_solution",
    "duration_candidates",
    "equal_velocity_triangle",
    "mirror_map",
    "no_cruise_conditions",
    "phase_states",
    "sign_rule",
    "switch_time_coefficients",
    "switch_time_quadratic",
    "switch_time_roots",
    "triangle_quadratic",
    "triangle_solution",
]

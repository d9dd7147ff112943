# optaccel - companion of Zhao, Zhong & Zheng, "robot trajectory planning with optimal acceleration"
"""optaccel: the minimum-acceleration T profile and its reproduction.

Public API:

* :func:`plan`, :func:`plan_batch`, :func:`feasible_durations`,
  :func:`min_time`, :class:`InfeasibleError` -- the corrected planner
  (:mod:`optaccel.planner`);
* :func:`traditional_t`, :func:`s_curve`, :func:`time_optimal_s_curve` -- the
  paper's comparators and Ruckig's fastest S curve
  (:mod:`optaccel.comparators`);
* :func:`plan_s` -- beyond the paper: the jerk-limited S curve of duration
  ``tf`` with the smallest peak acceleration (:mod:`optaccel.optimal_s`);
* :class:`TProfile`, :class:`RampProfile`, :class:`SProfile`, :class:`Profile` -- result objects
  (:mod:`optaccel.profiles`);
* :func:`plan_axes` -- several axes to one duration, time or phase
  synchronised (:mod:`optaccel.synchronization`);
* :func:`min_peak_torque`, :func:`min_peak_torque_path`, :class:`TorqueBound` -- beyond the
  paper: the lowest peak torque of a move of given duration (:mod:`optaccel.torque_bound`);
* :mod:`optaccel.paper` -- the procedure exactly as printed.

Modules by role (one concept each; the developer page of the book says
how to work on them):

* profiles and planner -- :mod:`~optaccel.profiles` (the result objects),
  :mod:`~optaccel.planner` (the corrected minimum-acceleration planner),
  :mod:`~optaccel.comparators` (the traditional T and the S curve);
* the paper -- :mod:`~optaccel.paper` (the procedure as printed, and the
  printed-vs-corrected study), :mod:`~optaccel.construction` (the velocity
  plane of Figs. 2-6), :mod:`~optaccel.optimality` (a linear program as an
  independent check), :mod:`~optaccel.derivation` (SymPy derivations and
  the errata);
* the robot -- :mod:`~optaccel.parameters` (the parameter file),
  :mod:`~optaccel.kinematics`, :mod:`~optaccel.dynamics`,
  :mod:`~optaccel.servo` (the drives, python-control);
* studies -- :mod:`~optaccel.limits` (the joints' planning limits, and
  each profile planned under them), :mod:`~optaccel.experiments` (Figs. 8-12),
  :mod:`~optaccel.sensitivity`, :mod:`~optaccel.tradeoffs` (costs beyond
  the torque peak), :mod:`~optaccel.report` (the reproduction report),
  :mod:`~optaccel.sampling` (seeded random moves),
  :mod:`~optaccel.benchmark`;
* output -- :mod:`~optaccel.figures` (one function per paper figure),
  :mod:`~optaccel.tables` (HTML tables), :mod:`~optaccel.cli` (the
  ``optaccel`` command), :mod:`~optaccel.buildcache` (a study computed
  once per book build for the pages that show it).
"""

from optaccel import paper as paper  # re-exported: optaccel.paper.plan_as_printed, as documented
from optaccel.comparators import s_curve, time_optimal_s_curve, traditional_t
from optaccel.optimal_s import plan_s
from optaccel.planner import BatchPlan, InfeasibleError, feasible_durations, min_time, plan, plan_batch
from optaccel.profiles import Profile, RampProfile, SProfile, TProfile
from optaccel.synchronization import plan_axes
from optaccel.torque_bound import TorqueBound, min_peak_torque, min_peak_torque_path

__version__ = "0.1.0"

__all__ = [
    "plan",
    "plan_batch",
    "feasible_durations",
    "min_time",
    "InfeasibleError",
    "BatchPlan",
    "traditional_t",
    "s_curve",
    "time_optimal_s_curve",
    "plan_s",
    "Profile",
    "TProfile",
    "RampProfile",
    "SProfile",
    "plan_axes",
    "min_peak_torque",
    "min_peak_torque_path",
    "TorqueBound",
]

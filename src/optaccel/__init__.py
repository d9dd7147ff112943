# optaccel - companion of Zhao, Zhong & Zheng, "robot trajectory planning with optimal acceleration"
"""optaccel: the minimum-acceleration T profile and its reproduction.

Public API:

* :func:`plan`, :func:`plan_batch`, :func:`feasible_durations`,
  :func:`min_time`, :class:`InfeasibleError` -- the corrected planner
  (:mod:`optaccel.planner`);
* :func:`traditional_t`, :func:`s_curve`, :func:`time_optimal_s_curve` -- the
  paper's comparators and Ruckig's fastest S curve
  (:mod:`optaccel.comparators`);
* :class:`TProfile`, :class:`RampProfile`, :class:`SProfile`, :class:`Profile` -- result objects
  (:mod:`optaccel.profiles`);
* :func:`plan_axes` -- several axes to one duration, time or phase
  synchronised (:mod:`optaccel.synchronization`);
* :mod:`optaccel.paper` -- the procedure exactly as printed.
"""

from optaccel import paper  # noqa: F401  (optaccel.paper.plan_as_printed, as documented)
from optaccel.comparators import s_curve, time_optimal_s_curve, traditional_t
from optaccel.planner import BatchPlan, InfeasibleError, feasible_durations, min_time, plan, plan_batch
from optaccel.profiles import Profile, RampProfile, SProfile, TProfile
from optaccel.synchronization import plan_axes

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
    "Profile",
    "TProfile",
    "RampProfile",
    "SProfile",
    "plan_axes",
]

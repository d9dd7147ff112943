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
* :func:`min_peak_torque`, :func:`min_peak_torque_path`, :class:`TorqueBound` -- beyond the
  paper: the lowest peak torque of a move of given duration (:mod:`optaccel.torque_bound`);
* :mod:`optaccel.paper` -- the procedure exactly as printed.
"""

from optaccel import paper  # noqa: F401  (optaccel.paper.plan_as_printed, as documented)
from optaccel.comparators import s_curve, time_optimal_s_curve, traditional_t
from optaccel.planner import BatchPlan, InfeasibleError, feasible_durations, min_time, plan, plan_batch
from optaccel.profiles import Profile, RampProfile, SProfile, TProfile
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
    "Profile",
    "TProfile",
    "RampProfile",
    "SProfile",
    "min_peak_torque",
    "min_peak_torque_path",
    "TorqueBound",
]

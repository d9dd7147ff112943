# sensitivity.py - does the paper's conclusion survive other parameters and other moves?
"""Sensitivity studies of the paper's torque claim.

* :func:`parameter_sensitivity` -- Figs. 8 and 10-12 with each assumed
  parameter of the robot model (and the drives' inertia setting) scaled
  by +-50 %, and with the experiments' protocol choices varied: the S
  curve's jerk time, the comparators' acceleration limit, the gate
  move's duration rule.
* :func:`move_sensitivity` -- single-axis moves of other distances,
  durations and velocity limits.
* :func:`linearisation_error` -- the drives' linear model (averaged
  inertia, load evaluated on the plan) against a nonlinear plant over
  the range of :func:`move_sensitivity`.

Each case records the peak torque of every profile and whether the
optimal T curve has the lowest (:attr:`SensitivityCase.holds`).  The
experiments themselves are those of :mod:`optaccel.experiments`; nothing
here draws.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import numpy as np

from optaccel.experiments import (
    DURATION_RULES,
    FIG8_DURATION_S,
    FIG8_END_POSE,
    FIG8_START_POSE,
    FIGURE_AXES,
    GATE_DURATION_S,
    KINDS,
    SETTLE_S,
    TIE_PCT,
    _axis_profiles,
    _gate_plan,
    _single_axis_move,
)
from optaccel.kinematics import inverse_kinematics
from optaccel.limits import JERK_TIME_S, axis_limits
from optaccel.parameters import AXES, assumed_parameters, load_parameters
from optaccel.planner import InfeasibleError, min_time
from optaccel.simulation import _sample_then_rest, _simulate_jobs

__all__ = [
    "FACTORS",
    "INERTIA_SETTING",
    "JERK_TIME",
    "COMPARATOR_ACCEL",
    "DURATION_RULE",
    "PROTOCOL_PATHS",
    "COMPARATOR_ACCEL_RATIOS",
    "SensitivityCase",
    "SensitivityStudy",
    "parameter_sensitivity",
    "baseline_cases",
    "describe_protocol",
    "move_sensitivity",
    "LinearisationCheck",
    "linearisation_error",
    "reading_cases",
]


@dataclass(frozen=True)
class SensitivityCase:
    """One variant of the model or the move; does the claim hold?

    Attributes
    ----------
    label : str
        What was varied, e.g. ``"bodies.payload_mass x 1.5"``.
    figure : str
        ``"fig8"``, ``"fig10"``, ``"fig11"`` or ``"fig12"``.
    axis : str
        The figure's axis.
    peak_torque_pct : dict of str to float
        By kind; NaN where the profile does not exist (infeasible).
    note : str
        Why the variant could not run, or ``""``.
    """

    label: str
    figure: str
    axis: str
    peak_torque_pct: dict
    note: str = ""

    @property
    def margin_pct(self):
        """Lowest other peak minus the optimal T's [points]; NaN if none."""
        optimal = self.peak_torque_pct.get("optimal_t", math.nan)
        others = [v for k, v in self.peak_torque_pct.items() if k != "optimal_t" and math.isfinite(v)]
        return min(others) - optimal if others and math.isfinite(optimal) else math.nan

    @property
    def holds(self):
        """True if the optimal T has the lowest peak, None if not comparable.

        Ties within :data:`optaccel.experiments.TIE_PCT` count as lowest.
        """
        margin = self.margin_pct
        return None if math.isnan(margin) else bool(margin >= -TIE_PCT)


@dataclass(frozen=True)
class SensitivityStudy:
    """Cases of a sensitivity study.

    Attributes
    ----------
    cases : tuple of SensitivityCase
    """

    cases: tuple

    @property
    def failures(self):
        """The cases where another profile has a lower peak than the optimal T."""
        return tuple(c for c in self.cases if c.holds is False)

    @property
    def skipped(self):
        """The cases not compared (invalid variant or infeasible profile)."""
        return tuple(c for c in self.cases if c.holds is None)


def _figure_jobs(params, inertia_setting=1.0, jerk_time_s=JERK_TIME_S, comparator_accel=None,
                 duration_rule=None):
    """Fig. 8's and the gate move's (Figs. 10-12) simulation jobs, for one batch.

    A ``duration_rule`` (of the gate move alone) gives the gate's job only.
    """
    protocol = dict(jerk_time_s=jerk_time_s, comparator_accel=comparator_accel)
    jobs = []
    if duration_rule is None:
        axis = FIGURE_AXES["fig8"]
        start, end_value, limits = _single_axis_move(params, axis, FIG8_START_POSE, FIG8_END_POSE,
                                                     jerk_time_s=jerk_time_s)
        jobs.append((params, _axis_profiles(params, axis, start, end_value, FIG8_DURATION_S, limits, **protocol),
                     (axis,), inertia_setting))
    gate = _gate_plan(params, None, GATE_DURATION_S, KINDS, "segments",
                      duration_rule=duration_rule or DURATION_RULES[0], **protocol)
    return (*jobs, (params, gate.profiles, AXES, inertia_setting))


def _skipped_cases(label, note, figures=tuple(FIGURE_AXES)):
    nan = {kind: math.nan for kind in KINDS}
    return [SensitivityCase(label, figure, FIGURE_AXES[figure], dict(nan), note) for figure in figures]


#: Scale factors of :func:`parameter_sensitivity` (+-50 %).
FACTORS = (0.5, 1.5)

#: Pseudo-path of :func:`parameter_sensitivity`: the drives' inertia setting (not in the file).
INERTIA_SETTING = "servo.inertia_setting"

#: Pseudo-path of :func:`parameter_sensitivity`: the S curves' jerk time, scaled by ``factors``.
JERK_TIME = "protocol.jerk_time_s"

#: Pseudo-path of :func:`parameter_sensitivity`: the comparators' acceleration limit, at
#: :data:`COMPARATOR_ACCEL_RATIOS`.
COMPARATOR_ACCEL = "protocol.comparator_accel"

#: Pseudo-path of :func:`parameter_sensitivity`: the gate move's duration rule, each alternative of
#: :data:`optaccel.experiments.DURATION_RULES`.
DURATION_RULE = "protocol.duration_rule"

#: The protocol choices :func:`parameter_sensitivity` varies by default.
PROTOCOL_PATHS = (JERK_TIME, COMPARATOR_ACCEL, DURATION_RULE)

#: The comparators' acceleration limits of the :data:`COMPARATOR_ACCEL` variants, over the optimal
#: T's ``|a|`` of each move (clipped to ``amax``); the S curve makes every move's time at each.
COMPARATOR_ACCEL_RATIOS = (1.25, 2.0, 4.0)

#: Link lengths scaled together in :func:`parameter_sensitivity`, keeping ``la ld = lb lc``.
_LINKED_LENGTHS = {"geometry.la": ("geometry.la", "geometry.lb"),
                   "geometry.lc": ("geometry.lc", "geometry.ld")}


def _variants(path, factors):
    """``(label, scale of the parameter file, keyword arguments of _figure_jobs)`` of one path."""
    if path == COMPARATOR_ACCEL:
        return [(f"{path} = {r:g} x optimal |a|", None, dict(comparator_accel=r)) for r in COMPARATOR_ACCEL_RATIOS]
    if path == DURATION_RULE:
        return [(f"{path} = {rule}", None, dict(duration_rule=rule)) for rule in DURATION_RULES[1:]]
    if path == JERK_TIME:
        return [(f"{path} x {f:g}", None, dict(jerk_time_s=JERK_TIME_S * f)) for f in factors]
    if path == INERTIA_SETTING:
        return [(f"{path} x {f:g}", None, dict(inertia_setting=f)) for f in factors]
    return [(f"{path} x {f:g}", {p: f for p in _LINKED_LENGTHS.get(path, (path,))}, {}) for f in factors]


def parameter_sensitivity(paths=None, factors=FACTORS, *, settle_s=SETTLE_S, substeps=2,
                          progress=None):
    """Figs. 8 and 10-12 with each assumption or protocol choice varied.

    Parameters
    ----------
    paths : sequence of str, optional
        Dotted parameter paths; default every one of
        :func:`optaccel.parameters.assumed_parameters`,
        :data:`INERTIA_SETTING` (the drives' inertia setting, an assumption
        of :mod:`optaccel.servo`) and the protocol choices
        :data:`PROTOCOL_PATHS`.  ``geometry.la`` scales ``lb`` with it
        and ``geometry.lc`` scales ``ld`` (the pantograph condition);
        ``geometry.lb`` and ``geometry.ld`` are then not varied alone.
    factors : sequence of float
        Scale factors, each applied alone, of the parameters, the inertia
        setting and :data:`JERK_TIME` (the jerk time of
        :data:`optaccel.limits.JERK_TIME_S`).  The other protocol
        choices have their own levels: :data:`COMPARATOR_ACCEL` the
        comparators at each of :data:`COMPARATOR_ACCEL_RATIOS` times the
        optimal T's ``|a|`` (instead of ``amax``), :data:`DURATION_RULE`
        each alternative rule of :data:`optaccel.experiments.DURATION_RULES`.
    settle_s, substeps : float, int
        As for :func:`optaccel.experiments.gate_move` (two points per period suffice for peaks).
    progress : callable, optional
        Called with no argument after each variant (a progress bar's update).

    Returns
    -------
    SensitivityStudy
        Four cases per variant (three, Figs. 10-12, for a duration rule:
        Fig. 8 has none), labelled with what was varied, e.g.
        ``"bodies.payload_mass x 1.5"``, ``"protocol.jerk_time_s x 0.5"``,
        ``"protocol.comparator_accel = 2 x optimal |a|"``,
        ``"protocol.duration_rule = equal-spare"``; a variant the parameter
        loader rejects (e.g. a point out of reach) or a profile that
        becomes infeasible is kept, with NaN peaks and the reason in
        ``note``.
    """
    if paths is None:
        paths = [p for p in assumed_parameters() if p not in ("geometry.lb", "geometry.ld")]
        paths += [INERTIA_SETTING, *PROTOCOL_PATHS]
    return _run_variants([v for path in paths for v in _variants(path, factors)], settle_s, substeps, progress)


def baseline_cases(*, settle_s=SETTLE_S, substeps=2):
    """Figs. 8 and 10-12 at the book's parameters and protocol.

    Parameters
    ----------
    settle_s, substeps : float, int
        As for :func:`parameter_sensitivity`, to compare with its cases.

    Returns
    -------
    SensitivityStudy
        Four cases labelled ``"book protocol"``.
    """
    return _run_variants([("book protocol", None, {})], settle_s, substeps, None)


def describe_protocol(study, baseline):
    """The protocol variants beside the book's protocol, as text.

    Parameters
    ----------
    study : SensitivityStudy
        From :func:`parameter_sensitivity`; its cases of
        :data:`PROTOCOL_PATHS` are described.
    baseline : SensitivityStudy
        From :func:`baseline_cases`, with the same ``settle_s`` and
        ``substeps``.

    Returns
    -------
    str
        A table, one line per case: the peaks by kind [% of rated], the
        optimal T's lead over the next profile (``margin_pct``) and its
        change from the book's protocol [points]; then one line per
        protocol choice: in how many cases the optimal T has the lowest
        peak, and the range of the lead and of its change.
    """
    base = {case.figure: case for case in baseline.cases}
    lines = [f"{'variant':46s}{'figure':>7s}" + "".join(f"{kind:>14s}" for kind in KINDS)
             + f"{'lead':>8s}{'change':>8s}"]

    def row(case):
        change = case.margin_pct - base[case.figure].margin_pct
        return (f"{case.label:46s}{case.figure:>7s}" + "".join(f"{case.peak_torque_pct[k]:14.2f}" for k in KINDS)
                + f"{case.margin_pct:8.2f}{change:+8.2f}")

    lines += [row(case) for case in baseline.cases]
    groups = {path: [c for c in study.cases if c.label.startswith(path)] for path in PROTOCOL_PATHS}
    groups = {path: cases for path, cases in groups.items() if cases}
    lines += [row(case) for cases in groups.values() for case in cases]
    for path, cases in groups.items():
        compared = [c for c in cases if c.holds is not None]
        if not compared:
            lines.append(f"{path}: no case compared")
            continue
        leads = [c.margin_pct for c in compared]
        changes = [c.margin_pct - base[c.figure].margin_pct for c in compared]
        worst = compared[int(np.argmin(changes))]
        lines.append(f"{path}: the optimal T has the lowest peak in {sum(c.holds for c in compared)} of "
                     f"{len(compared)} cases; lead {min(leads):.2f} to {max(leads):.2f} points, "
                     f"{min(changes):+.2f} to {max(changes):+.2f} from the book's protocol "
                     f"(largest drop: {worst.label}, {worst.figure})")
    return "\n".join(lines)


def _run_variants(variants, settle_s, substeps, progress):
    """The :class:`SensitivityStudy` of ``(label, scale, options)`` variants (see :func:`_variants`)."""
    runs = []                             # (label, figures, their jobs or None, the reason)
    for label, scale, options in variants:
        figures = tuple(FIGURE_AXES)[1:] if "duration_rule" in options else tuple(FIGURE_AXES)
        try:
            runs.append((label, figures, _figure_jobs(load_parameters(scale=scale), **options), None))
        except (ValueError, InfeasibleError) as error:
            runs.append((label, figures, None, str(error)))
        if progress is not None:
            progress()
    # every variant's Fig. 8 and gate move in one batch (jobs of one width share a batch)
    peaks = iter(_simulate_jobs([job for _, _, jobs, _ in runs if jobs is not None for job in jobs],
                                settle_s=settle_s, substeps=substeps, histories=False))
    cases = []
    for label, figures, jobs, reason in runs:
        if jobs is None:
            cases.extend(_skipped_cases(label, reason, figures))
            continue
        by_job = [next(peaks) for _ in jobs]     # Fig. 8's (unless a duration rule), then the gate's
        for figure in figures:
            source = by_job[0] if figure == "fig8" else by_job[-1]
            axis = FIGURE_AXES[figure]
            peak = {kind: by_axis[axis] for kind, by_axis in source.items()}
            cases.append(SensitivityCase(label, figure, axis, peak))
    return SensitivityStudy(tuple(cases))


def move_sensitivity(params=None, *, axes=("horizontal", "waist", "vertical"),
                     distance_fractions=(0.05, 0.25, 0.6), duration_ratios=(1.05, 1.3, 2.0, 4.0),
                     vmax_fractions=(0.3, 1.0), settle_s=SETTLE_S, substeps=2):
    """Single-axis moves of other distances, durations and velocity limits.

    Parameters
    ----------
    params : RobotParameters, optional
        Default :func:`optaccel.parameters.load_parameters`.
    axes : sequence of str
        Each moves alone, centred on its stroke, the other joints at Fig.
        8's start pose.
    distance_fractions : sequence of float
        Distance as a fraction of the axis's stroke.
    duration_ratios : sequence of float
        ``tf`` over the move's shortest feasible time (:func:`optaccel.planner.min_time`).
    vmax_fractions : sequence of float
        Velocity limit as a fraction of :func:`optaccel.limits.axis_limits`' ``vmax``.
    settle_s, substeps : float, int
        As for :func:`optaccel.experiments.single_axis`.

    Returns
    -------
    SensitivityStudy
        One case per combination (``figure`` is ``"fig8"``, ``axis`` the
        axis moved); a kind infeasible in ``tf`` (the S curve, whose jerk
        limit needs more time than the T curves) has a NaN peak and is
        named in ``note``.
    """
    params = load_parameters() if params is None else params
    start = inverse_kinematics(params, FIG8_START_POSE)
    base_limits = axis_limits(params)
    labels, jobs = [], []
    for axis in axes:
        k = AXES.index(axis)
        stroke = params.axis(axis)
        middle, span = 0.5 * (stroke.stroke_min + stroke.stroke_max), stroke.stroke_max - stroke.stroke_min
        for fraction in distance_fractions:
            begin, end = middle - 0.5 * fraction * span, middle + 0.5 * fraction * span
            q0 = start.copy()
            q0[k] = begin
            for vmax_fraction in vmax_fractions:
                limits = dataclasses.replace(base_limits[k], vmax=base_limits[k].vmax * vmax_fraction)
                shortest = min_time(begin, end, vmax=limits.vmax, amax=limits.amax)
                for ratio in duration_ratios:
                    labels.append((f"{axis}: distance {fraction:g} x stroke, tf {ratio:g} x shortest, "
                                   f"vmax {vmax_fraction:g} x rated", axis))
                    jobs.append((params, _axis_profiles(params, axis, q0, end, ratio * shortest, limits,
                                                        skip_infeasible=True), (axis,), 1.0))
    # all moves in few batches (a move without any feasible profile has nothing to simulate)
    simulated = iter(_simulate_jobs([job for job in jobs if job[1]], settle_s=settle_s, substeps=substeps,
                                    histories=False))
    cases = []
    for (label, axis), job in zip(labels, jobs, strict=True):
        peaks = next(simulated) if job[1] else {}
        missing = [kind for kind in KINDS if kind not in peaks]
        note = f"infeasible in tf: {', '.join(missing)}" if missing else ""
        cases.append(SensitivityCase(label, "fig8", axis,
                                     {kind: math.nan for kind in KINDS} | {k: v[axis] for k, v in peaks.items()},
                                     note))
    return SensitivityStudy(tuple(cases))


@dataclass(frozen=True)
class LinearisationCheck:
    """The drives' linear model beside a nonlinear plant on one move.

    Attributes
    ----------
    label : str
        The move, as in :func:`move_sensitivity`.
    axis : str
        The axis moved.
    kind : str
        The profile.
    max_difference_pct : float
        Largest ``|torque %|`` difference over the simulation [% of rated].
    peak_difference_pct : float
        Difference of the two peaks ``|torque %|`` [percentage points].
    """

    label: str
    axis: str
    kind: str
    max_difference_pct: float
    peak_difference_pct: float


def linearisation_error(params=None, *, axes=("horizontal", "waist", "vertical"),
                        moves=((0.05, 1.05), (0.6, 1.05), (0.6, 4.0)), kinds=("traditional_t",),
                        settle_s=SETTLE_S, substeps=2):
    """The linear drive model against a nonlinear plant (``nlsys``).

    The nonlinear plant has the inertia and the holding (gravity) torque
    of the *actual* joint position (the other joints held at Fig. 8's
    start), viscous friction and a Coulomb friction smoothed over 1 rad/s
    of motor speed; the linear model (:func:`optaccel.servo.simulate_batch`)
    gets the same load evaluated along the plan and the acceleration-
    weighted inertia -- the linearisation of :mod:`optaccel.servo`, on
    moves of the range of :func:`move_sensitivity`.

    Parameters
    ----------
    params : RobotParameters, optional
        Default :func:`optaccel.parameters.load_parameters`.
    axes : sequence of str
        Axes moved, each alone, centred on its stroke.
    moves : sequence of (float, float)
        ``(distance as a fraction of the stroke, tf over the shortest
        time)`` pairs.
    kinds : sequence of str
        Profiles (of :data:`optaccel.experiments.KINDS`); the traditional
        T curve's acceleration jumps are the hardest case.
    settle_s, substeps : float, int
        As for :func:`move_sensitivity`; the nonlinear integration's
        largest step is one simulation step.

    Returns
    -------
    tuple of LinearisationCheck
        One per axis, move and kind (kinds infeasible in ``tf`` left out).
    """
    import control as ct

    from optaccel.dynamics import gravity_torque, reflected_inertia, transmission_ratios
    from optaccel.limits import plan_profile
    from optaccel.servo import drive_tunings, plant_inertia, reference_commands, simulate_batch

    params = load_parameters() if params is None else params
    start = inverse_kinematics(params, FIG8_START_POSE)
    period = params.controller_period_s
    step = period / substeps
    tunings, ratios, limits = drive_tunings(params), transmission_ratios(params), axis_limits(params)
    checks = []
    for axis in axes:
        k = AXES.index(axis)
        tuning, ratio, friction_data = tunings[k], ratios[k], params.axis(axis).friction
        stroke = params.axis(axis)
        middle, span = 0.5 * (stroke.stroke_min + stroke.stroke_max), stroke.stroke_max - stroke.stroke_min
        table = np.linspace(stroke.stroke_min, stroke.stroke_max, 4001)
        poses = np.tile(start, (table.size, 1))
        poses[:, k] = table
        inertia_table = reflected_inertia(params, poses)[:, k]
        holding_table = gravity_torque(params, poses)[:, k]

        def inertia(q, inertia_table=inertia_table, table=table):
            return np.interp(q, table, inertia_table)

        def holding(q, holding_table=holding_table, table=table):
            return np.interp(q, table, holding_table)

        def friction(speed, friction_data=friction_data):
            return friction_data.viscous_nm_s_per_rad * speed + friction_data.coulomb_nm * np.tanh(speed)

        for fraction, duration_ratio in moves:
            begin, end = middle - 0.5 * fraction * span, middle + 0.5 * fraction * span
            tf = duration_ratio * min_time(begin, end, vmax=limits[k].vmax, amax=limits[k].amax)
            periods = math.ceil((tf + settle_s) / period - 1e-9)
            t = np.arange(periods * substeps + 1) * step
            label = f"{axis}: distance {fraction:g} x stroke, tf {duration_ratio:g} x shortest"
            for kind in kinds:
                try:
                    profile = plan_profile(kind, begin, end, tf, limits[k])
                except InfeasibleError:
                    continue
                position, velocity, acceleration = _sample_then_rest(profile, t)
                load = ((inertia(position) - tuning.rotor_inertia_kgm2) * acceleration * ratio
                        + holding(position) + friction(velocity * ratio))
                linear = simulate_batch([tuning], (position * ratio)[None, :, None],
                                        (acceleration * ratio)[None, :, None], load[None, :, None],
                                        period_s=period, substeps=substeps,
                                        plant_inertia_kgm2=[[plant_inertia(inertia(position), acceleration)]])
                nonlinear = _nonlinear_torque_pct(tuning, ratio, inertia, holding, friction,
                                                  reference_commands(position[::substeps] * ratio, period),
                                                  t, position[0], period, ct)
                linear_pct = linear.torque_pct[0, :, 0]
                checks.append(LinearisationCheck(
                    label, axis, kind, float(np.max(np.abs(linear_pct - nonlinear))),
                    float(abs(np.max(np.abs(linear_pct)) - np.max(np.abs(nonlinear))))))
    return tuple(checks)


def _nonlinear_torque_pct(tuning, ratio, inertia, holding, friction, command, t, q0, period, ct):
    """Torque % of the cascade around a plant with the actual state's inertia and gravity."""
    def update(time, x, u, _params):
        command_speed, following_error, integral, torque, speed, motor_position = x
        acceleration_command = command[min(int(time / period * (1 + 1e-12)), command.size - 1)]
        speed_error = (tuning.position_gain_per_s * following_error
                       + tuning.velocity_feedforward * command_speed - speed)
        reference = (tuning.velocity_gain_nm_s * (speed_error + integral / tuning.velocity_integral_time_s)
                     + tuning.torque_feedforward * tuning.inertia_kgm2 * acceleration_command)
        q = motor_position / ratio
        return [acceleration_command, command_speed - speed, speed_error,
                tuning.current_bandwidth_rad_s * (reference - torque),
                (torque - holding(q) - friction(speed)) / inertia(q), speed]

    plant = ct.nlsys(update, lambda time, x, u, _params: x[3], inputs=0, outputs=1, states=6,
                     name=f"nonlinear_{tuning.name}")
    hold = holding(q0)
    initial = [0.0, 0.0, hold * tuning.velocity_integral_time_s / tuning.velocity_gain_nm_s, hold, 0.0,
               q0 * ratio]
    response = ct.input_output_response(plant, t, 0.0, initial, solve_ivp_kwargs=dict(
        max_step=t[1] - t[0], rtol=1e-7, atol=1e-9))
    return np.ravel(response.outputs) / tuning.rated_torque_nm * 100.0


def reading_cases(gates):
    """The axis-group claim (Figs. 10-12) under each gate-move reading.

    Parameters
    ----------
    gates : sequence of GateExperiment
        For example ``[gate_move(), gate_move(reading="curve")]``.

    Returns
    -------
    tuple of optaccel.sensitivity.SensitivityCase
        One per experiment and figure (``fig10`` waist, ``fig11``
        horizontal, ``fig12`` vertical), labelled ``"reading=<reading>"``:
        the three peaks [% of rated], and ``holds`` -- whether the optimal
        T's is the lowest (ties within :data:`optaccel.experiments.TIE_PCT`).
    """
    return tuple(SensitivityCase(label=f"reading={gate.reading}", figure=figure, axis=axis,
                                 peak_torque_pct=gate.peak_torque_pct(axis))
                 for gate in gates for figure, axis in FIGURE_AXES.items() if figure != "fig8")

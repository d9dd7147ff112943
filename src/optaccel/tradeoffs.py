# tradeoffs.py - what each profile costs besides its torque peak: RMS torque, energy, tracking, jerk
"""Beyond the paper: the costs of each profile, from a simulated experiment.

The paper compares the profiles by their torque peak alone.
:func:`metrics` reads what else a simulated experiment
(:func:`optaccel.experiments.single_axis`, :func:`optaccel.experiments.gate_move`)
says of each profile and axis: the RMS torque (motor heating), the
positive work of the motor, the tracking error, the profile's jerk and the
torque rate the mechanism feels.  The chapter "The trade-off" of the book
tabulates them.

This module simulates nothing itself (:mod:`optaccel.experiments` does)
and draws nothing.
"""

from __future__ import annotations

from dataclasses import dataclass

from optaccel.experiments import BEYOND_KINDS, FIGURE_AXES, gate_move, single_axis
from optaccel.parameters import AXES, load_parameters

__all__ = ["ProfileMetrics", "metrics", "beyond_peaks"]


@dataclass(frozen=True)
class ProfileMetrics:
    """Beyond the paper: what each profile costs one axis.

    Attributes
    ----------
    kind, axis : str
    peak_torque_pct, rms_torque_pct : float
        Largest ``|torque %|`` and its RMS over the simulation [%].
    energy_j : float
        Positive mechanical work of the motor [J].
    peak_tracking_error : float
        Largest ``|planned - actual|`` joint position [m or rad].
    peak_jerk : float
        The profile's largest ``|jerk|`` [m/s^3 or rad/s^3]; infinite for a
        T curve, whose acceleration jumps.
    peak_torque_rate_pct_s : float
        Largest ``|d torque % / dt|`` of the drive [%/s]: the jerk the
        mechanism actually feels, finite through the loops' bandwidth.
    """

    kind: str
    axis: str
    peak_torque_pct: float
    rms_torque_pct: float
    energy_j: float
    peak_tracking_error: float
    peak_jerk: float
    peak_torque_rate_pct_s: float


def metrics(experiment, params=None):
    """RMS torque, energy, tracking error and jerk, by kind and axis.

    Parameters
    ----------
    experiment : SingleAxisExperiment or GateExperiment
        A result of :func:`optaccel.experiments.single_axis` or
        :func:`optaccel.experiments.gate_move`.
    params : RobotParameters, optional
        The parameters the experiment ran with (for the transmission
        ratios); default :func:`optaccel.parameters.load_parameters`.

    Returns
    -------
    tuple of ProfileMetrics
        Kinds in the order the experiment simulated them (that of
        :data:`optaccel.experiments.KINDS` by default), axes in the order
        simulated.
    """
    params = load_parameters() if params is None else params
    rows = []
    for kind, move in experiment.moves.items():
        for name, response in move.responses.items():
            ratio = params.axis(name).transmission.ratio
            rows.append(ProfileMetrics(
                kind=kind, axis=name, peak_torque_pct=response.peak_torque_pct,
                rms_torque_pct=response.rms_torque_pct, energy_j=response.energy_j,
                peak_tracking_error=response.peak_tracking_error_rad / ratio,
                peak_jerk=move.joint_profiles[AXES.index(name)].peak_jerk,
                peak_torque_rate_pct_s=response.peak_torque_rate_pct_s))
    return tuple(rows)


def beyond_peaks(params=None, *, single=None, gate=None):
    """Simulated peak torque of the beyond-the-paper profiles, per figure.

    Parameters
    ----------
    params : RobotParameters, optional
        Default :func:`optaccel.parameters.load_parameters`.
    single : SingleAxisExperiment, optional
        Fig. 8's experiment holding the :data:`optaccel.experiments.BEYOND_KINDS`; default
        :func:`optaccel.experiments.single_axis` ``(params, kinds=BEYOND_KINDS)``.
    gate : GateExperiment, optional
        The gate move holding the :data:`optaccel.experiments.BEYOND_KINDS`; default
        :func:`optaccel.experiments.gate_move` ``(params, kinds=BEYOND_KINDS)``.

    Returns
    -------
    dict of str to dict of str to float
        For ``"fig8"``, ``"fig10"``, ``"fig11"`` and ``"fig12"``: the largest
        ``|torque %|`` of the figure's axis (:data:`optaccel.experiments.FIGURE_AXES`) by kind of
        :data:`optaccel.experiments.BEYOND_KINDS`, as simulated beside the paper's profiles.
    """
    params = load_parameters() if params is None else params
    single = single_axis(params, kinds=BEYOND_KINDS) if single is None else single
    gate = gate_move(params, kinds=BEYOND_KINDS) if gate is None else gate
    peaks = {}
    for name, axis in FIGURE_AXES.items():
        experiment = single if name == "fig8" else gate
        peaks[name] = {kind: experiment.moves[kind].peak_torque_pct(axis) for kind in BEYOND_KINDS}
    return peaks

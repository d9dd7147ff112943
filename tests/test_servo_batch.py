# test_servo_batch.py - the batch servo simulation against the per-move path, move by move
""":func:`optaccel.servo.simulate_batch` against :func:`optaccel.servo.simulate_axes`.

The per-move path (python-control's interconnected cascade, discretised
by ``control.sample_system`` and simulated by ``forced_response``) is the
reference; the batch path writes the cascade's matrices out, discretises
them itself and runs the recursion for all moves at once.  They must
agree on seeded random single-axis moves of every axis (short and long
strokes, near the shortest time and with much spare time, all three
profiles, different durations padded in one batch) and on the figures'
own moves.

Tolerances: torque within 1e-3 % of rated (the issue asks 0.1 %; the two
paths differ by rounding only, about 1e-9 %), tracking error within
1e-8 rad at the motor (motor angles reach 1e3 rad; rounding of the
integrated position is about 1e-12 rad).
"""

import math

import numpy as np
import pytest

from optaccel import experiments, simulation
from optaccel.experiments import KINDS
from optaccel.kinematics import inverse_kinematics
from optaccel.parameters import AXES
from optaccel.planner import min_time
from optaccel.servo import (
    BatchResponse,
    DriveTuning,
    _cascade_matrices,
    closed_loop,
    drive_tunings,
    simulate_axes,
    simulate_batch,
)

TORQUE_TOLERANCE_PCT = 1e-3
TRACKING_TOLERANCE_RAD = 1e-8


def test_cascade_matrices_are_python_controls(params):
    """Check the written-out cascade against closed_loop's A and B, all axes, random settings."""
    rng = np.random.default_rng(3)
    tunings, inertias = [], []
    for tuning in drive_tunings(params):
        for _ in range(5):
            varied = DriveTuning(**{**tuning.__dict__,
                                    "position_gain_per_s": tuning.position_gain_per_s * rng.uniform(0.5, 2),
                                    "velocity_feedforward": rng.uniform(0, 1),
                                    "torque_feedforward": rng.uniform(0, 1),
                                    "velocity_integral_time_s": tuning.velocity_integral_time_s
                                    * rng.uniform(0.5, 2)})
            tunings.append(varied)
            inertias.append(tuning.inertia_kgm2 * rng.uniform(0.3, 3))
    a, b = _cascade_matrices(tunings, np.array(inertias))
    for k, (tuning, inertia) in enumerate(zip(tunings, inertias, strict=True)):
        system = closed_loop(tuning, inertia)
        scale = np.max(np.abs(system.A))
        np.testing.assert_allclose(a[k], system.A, atol=1e-12 * scale, rtol=0, err_msg=str(tuning))
        np.testing.assert_allclose(b[k], system.B, atol=1e-12 * np.max(np.abs(system.B)), rtol=0,
                                   err_msg=str(tuning))


def random_jobs(params, rng, count):
    """Seeded single-axis moves: every axis, strokes 2-90 %, tf 1.02-4 x the shortest."""
    base = inverse_kinematics(params, experiments.FIG8_START_POSE)
    limits = experiments.axis_limits(params)
    jobs, described = [], []
    ratios = (1.02, 1.05, 1.3, 2.0, 4.0)
    for index in range(count):
        axis = AXES[index % 4]
        k = AXES.index(axis)
        stroke = params.axis(axis)
        span = stroke.stroke_max - stroke.stroke_min
        fraction = rng.uniform(0.02, 0.9) if index % 3 else rng.uniform(0.02, 0.1)
        low = stroke.stroke_min + rng.uniform(0, 1 - fraction) * span
        begin, end = (low, low + fraction * span) if rng.random() < 0.5 else (low + fraction * span, low)
        axis_limits = experiments.AxisLimits(axis, vmax=limits[k].vmax * rng.uniform(0.3, 1.0),
                                             amax=limits[k].amax, jmax=limits[k].jmax)
        ratio = ratios[index % len(ratios)]
        tf = ratio * min_time(begin, end, vmax=axis_limits.vmax, amax=axis_limits.amax)
        start = base.copy()
        start[k] = begin
        profiles = experiments._axis_profiles(params, axis, start, end, tf, axis_limits,
                                              skip_infeasible=True)
        jobs.append((params, profiles, (axis,), 1.0))
        described.append(f"{axis} from {begin:.6g} to {end:.6g} in {tf:.6g} s ({ratio} x shortest)")
    return jobs, described


def per_move(planned, substeps):
    """The reference: simulate_axes on one job, its kinds side by side as in the old _simulate."""
    width = len(planned["columns"])
    stacked = [np.concatenate(planned[name], axis=1) for name in ("position", "acceleration", "load")]
    return simulate_axes(planned["tunings"] * len(planned["kinds"]), *stacked, period_s=planned["period"],
                         substeps=substeps, plant_inertia_kgm2=np.concatenate(planned["inertia"])), width


def batch(planned_jobs, substeps, histories=True):
    """The batch path on all jobs at once, padded to the longest with rest."""
    rows = [(p, k) for p in planned_jobs for k in range(len(p["kinds"]))]
    samples = max(p["samples"] for p in planned_jobs)

    def padded(name):
        return np.stack([np.concatenate([p[name][k], np.repeat(p[name][k][-1:], samples - p["samples"], 0)])
                         for p, k in rows])

    return simulate_batch([p["tunings"] for p, _ in rows], padded("position"), padded("acceleration"),
                          padded("load"), period_s=planned_jobs[0]["period"], substeps=substeps,
                          plant_inertia_kgm2=np.stack([p["inertia"][k] for p, k in rows]),
                          lengths=[p["samples"] for p, _ in rows], histories=histories)


def check_agreement(planned_jobs, labels, substeps):
    response = batch(planned_jobs, substeps)
    peaks_only = batch(planned_jobs, substeps, histories=False)
    np.testing.assert_array_equal(peaks_only.peak_torque_pct, response.peak_torque_pct)
    row, compared = 0, 0
    for planned, label in zip(planned_jobs, labels, strict=True):
        reference, width = per_move(planned, substeps)
        for k, kind in enumerate(planned["kinds"]):
            for axis in range(width):
                expected, actual = reference[k * width + axis], response.response(row, axis)
                message = f"{label}, {kind}, {expected.name}"
                assert actual.name == expected.name, message
                assert actual.time_s.shape == expected.time_s.shape, message
                np.testing.assert_allclose(actual.time_s, expected.time_s, rtol=1e-15, atol=0, err_msg=message)
                np.testing.assert_allclose(actual.torque_pct, expected.torque_pct, rtol=0,
                                           atol=TORQUE_TOLERANCE_PCT, err_msg=message)
                np.testing.assert_allclose(actual.tracking_error_rad, expected.tracking_error_rad, rtol=0,
                                           atol=TRACKING_TOLERANCE_RAD, err_msg=message)
                assert response.peak_torque_pct[row, axis] == pytest.approx(expected.peak_torque_pct,
                                                                            abs=TORQUE_TOLERANCE_PCT), message
                compared += 1
            row += 1
    return compared


def test_batch_agrees_with_the_per_move_path_on_random_moves(params):
    """Check 200+ seeded single-axis moves, padded to the longest in one batch, move by move."""
    jobs, labels = random_jobs(params, np.random.default_rng(10), 84)
    planned = [simulation._planned_job(*job, settle_s=experiments.SETTLE_S, substeps=2) for job in jobs]
    lengths = {p["samples"] for p in planned}
    assert len(lengths) > 50  # the batch really mixes durations
    kinds = [kind for p in planned for kind in p["kinds"]]
    assert min(kinds.count(kind) for kind in KINDS) >= 40, kinds
    assert check_agreement(planned, labels, substeps=2) >= 200


def test_batch_agrees_with_the_per_move_path_on_the_figures_moves(params):
    """Check Fig. 8's and the gate move's (Figs. 9-12) moves at the figures' resolution."""
    substeps = experiments.SUBSTEPS
    fig8 = experiments.single_axis(params)
    gate = experiments.gate_move(params)
    jobs = [(params, {kind: move.joint_profiles for kind, move in result.moves.items()}, axes, 1.0)
            for result, axes in ((fig8, (fig8.axis,)), (gate, AXES))]
    for job, label in zip(jobs, ("fig8", "gate move"), strict=True):
        planned = simulation._planned_job(*job, settle_s=experiments.SETTLE_S, substeps=substeps)
        check_agreement([planned], [label], substeps=substeps)


def test_padding_with_rest_does_not_change_a_move():
    """Check that a move simulated alone and padded in a longer batch gives the same samples."""
    tuning = DriveTuning(name="test", rated_torque_nm=6.0, inertia_kgm2=2.76e-3, rotor_inertia_kgm2=1.26e-3,
                         position_gain_per_s=40.0, velocity_gain_nm_s=1.04, velocity_integral_time_s=0.01,
                         current_bandwidth_rad_s=2 * math.pi * 1000.0)
    rng = np.random.default_rng(5)
    long, short = 4 * 300 + 1, 4 * 120 + 1
    arrays = [np.cumsum(rng.normal(size=(2, long, 1)), axis=1) for _ in range(3)]
    alone = simulate_batch([tuning], *(x[:1, :short] for x in arrays), period_s=1e-3, substeps=4)
    mixed = simulate_batch([tuning], *arrays, period_s=1e-3, substeps=4, lengths=[short, long])
    assert isinstance(mixed, BatchResponse)
    np.testing.assert_array_equal(mixed.response(0, 0).torque_pct, alone.response(0, 0).torque_pct)
    assert np.all(np.isnan(mixed.torque_pct[0, short:, 0]))
    assert mixed.peak_torque_pct[0, 0] == alone.peak_torque_pct[0, 0]


def test_invalid_batch_input_is_rejected():
    """Check the validation at the boundary: shapes, lengths, tunings, inertia."""
    tuning = drive_tunings(experiments.load_parameters())[0]
    good = np.zeros((2, 4 * 10 + 1, 1))
    with pytest.raises(ValueError, match="shape"):
        simulate_batch([tuning], good[:, :-1], good[:, :-1], good[:, :-1], period_s=1e-3, substeps=4)
    with pytest.raises(ValueError, match="lengths"):
        simulate_batch([tuning], good, good, good, period_s=1e-3, substeps=4, lengths=[41, 40])
    with pytest.raises(ValueError, match="tunings"):
        simulate_batch([tuning, tuning], good, good, good, period_s=1e-3, substeps=4)
    with pytest.raises(ValueError, match="plant_inertia_kgm2"):
        simulate_batch([tuning], good, good, good, period_s=1e-3, substeps=4, plant_inertia_kgm2=[[1.0], [-1.0]])
    with pytest.raises(ValueError, match="finite"):
        simulate_batch([tuning], good, good, good + np.nan, period_s=1e-3, substeps=4)
    with pytest.raises(ValueError, match="histories"):
        simulate_batch([tuning], good, good, good, period_s=1e-3, substeps=4, histories=False).response(0, 0)


def test_linearisation_over_the_studies_range(params):
    """Bound the linear model's error against the nonlinear plant over the move study's range.

    Subsample of :func:`optaccel.sensitivity.move_sensitivity`'s range:
    the three axes, strokes 5 % and 60 %, 1.05 x and 4 x the shortest time
    (4 x on the short stroke only: the nonlinear integration of a long
    slow move takes minutes), the traditional T curve (its acceleration
    jumps are the hardest case).  Measured: at most 3.95 % of rated
    anywhere and 0.71 percentage points on the peak, both on the vertical
    axis over 60 % of its stroke in 1.05 x its shortest time (its gravity
    load changes along the stroke).
    Tolerance: 4.5 % anywhere, 1.0 percentage point on the peak.
    """
    from optaccel.sensitivity import linearisation_error

    checks = linearisation_error(params, moves=((0.05, 1.05), (0.6, 1.05), (0.05, 4.0)))
    assert len(checks) == 9
    worst = max(checks, key=lambda c: c.max_difference_pct)
    assert worst.max_difference_pct < 4.5, worst
    assert worst.axis == "vertical", worst  # 34_sensitivity.ipynb runs this axis as the worst case
    assert max(c.peak_difference_pct for c in checks) < 1.0, checks
    assert worst.max_difference_pct > 0.1, worst  # the two models do differ: the check can fail

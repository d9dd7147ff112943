# test_experiments.py - Figs. 8-12 on the simulated robot: same moves, boundary states, finite peaks
"""The experiments of :mod:`optaccel.experiments` and their figures.

The three profiles of an experiment must make the same move in the same
time (boundary states, duration, distance), the gate move's commanded path
must pass through its points, the peaks must be finite, and the figures
must build headless.  The paper's claim itself (the optimal T curve has
the lowest torque peak) is checked at the default parameters and on a
sample of the sensitivity study.
"""

import itertools
import math

import matplotlib.figure
import numpy as np
import pytest

from optaccel import experiments, figures, min_time, plan, sensitivity, tradeoffs
from optaccel.experiments import KINDS
from optaccel.kinematics import forward_kinematics
from optaccel.parameters import AXES, load_parameters


@pytest.fixture(scope="module")
def fig8_result(params):
    return experiments.single_axis(params)


@pytest.fixture(scope="module")
def gate(params):
    return experiments.gate_move(params)


def test_limits_follow_the_motors(params):
    """Check vmax = rated speed / ratio and amax = rated torque / (J_setting ratio) per axis."""
    from optaccel.servo import drive_tunings

    for limits, axis, tuning in zip(experiments.axis_limits(params), params.axes, drive_tunings(params), strict=True):
        ratio = axis.transmission.ratio
        assert limits.vmax == pytest.approx(axis.motor.rated_speed_rad_s / ratio, rel=1e-12)
        assert limits.amax * tuning.inertia_kgm2 * ratio == pytest.approx(axis.motor.rated_torque_nm,
                                                                            rel=1e-12)
        assert limits.jmax == pytest.approx(limits.amax / experiments.JERK_TIME_S, rel=1e-12)


def check_same_move(profiles, start, end, duration, velocities=None):
    """Every kind's joint profiles: same duration, boundary positions and velocities."""
    for kind, joints in profiles.items():
        for k, profile in enumerate(joints):
            assert profile.duration == pytest.approx(duration, rel=1e-12), (kind, k)
            position, velocity, _ = profile.sample(np.array([0.0, profile.duration]))
            scale = max(1.0, abs(start[k]), abs(end[k]))
            assert position[0] == pytest.approx(start[k], abs=1e-12 * scale), (kind, k)
            assert position[1] == pytest.approx(end[k], abs=1e-9 * scale), (kind, k)
            assert np.allclose(velocity, 0.0, atol=1e-12), (kind, k)


def test_fig8_profiles_make_the_same_move(fig8_result):
    """Check that the three curves of Fig. 8 share start, end, duration and rest at both ends."""
    k = AXES.index("horizontal")
    moves = fig8_result.moves
    assert set(moves) == set(KINDS)
    start = moves["optimal_t"].planned_joints[0]
    end = start.copy()
    end[k] = fig8_result.thetaf
    check_same_move({kind: m.joint_profiles for kind, m in moves.items()}, start, end, fig8_result.tf)
    assert fig8_result.thetaf - fig8_result.theta0 == pytest.approx(0.14, rel=1e-12)  # 0.7 m at the tool
    for move in moves.values():
        assert set(move.responses) == {"horizontal"}
        np.testing.assert_array_equal(move.time_s, moves["optimal_t"].time_s)
        # the other joints hold still
        others = [j for j in range(4) if j != k]
        held = move.planned_joints[:, others]
        np.testing.assert_allclose(held, np.broadcast_to(start[others], held.shape), atol=0.0)


def test_fig8_optimal_profile_is_the_planner(fig8_result):
    """Check that Fig. 8's optimal curve is optaccel.plan's minimum-acceleration profile."""
    k = AXES.index("horizontal")
    profile = fig8_result.moves["optimal_t"].joint_profiles[k]
    limits = fig8_result.limits
    expected = plan(fig8_result.theta0, fig8_result.thetaf, fig8_result.tf, vmax=limits.vmax,
                    amax=limits.amax)
    assert profile == expected
    traditional = fig8_result.moves["traditional_t"].joint_profiles[k]
    assert traditional.peak_acceleration == pytest.approx(limits.amax, rel=1e-12)


def test_fig8_peaks_finite_and_the_optimal_lowest(fig8_result):
    """Check finite peaks and the paper's claim at the default parameters."""
    peaks = fig8_result.peak_torque_pct()
    assert set(peaks) == set(KINDS)
    assert all(math.isfinite(v) and 0.0 < v < 300.0 for v in peaks.values()), peaks
    assert peaks["optimal_t"] < min(peaks["traditional_t"], peaks["s_curve"]), peaks


def test_gate_move_timing_and_via_points(params, gate):
    """Check the gate move: 8 s in all, shared segment durations, zero via velocities, path through the points."""
    assert gate.duration_s == pytest.approx(8.0, rel=1e-12)
    np.testing.assert_allclose(gate.points, np.array(params.required_points), atol=0.0)
    np.testing.assert_allclose(gate.via_velocities, 0.0, atol=0.0)
    limits = experiments.axis_limits(params)
    shortest = [max(min_time(a, b, vmax=lim.vmax, amax=lim.amax)
                    for a, b, lim in zip(p, q, limits, strict=True))
                for p, q in itertools.pairwise(gate.joint_points)]
    np.testing.assert_allclose(gate.durations_s / np.sum(gate.durations_s), shortest / np.sum(shortest),
                               rtol=1e-12)
    starts = np.concatenate([[0.0], np.cumsum(gate.durations_s)])
    for kind, move in gate.moves.items():
        assert set(move.responses) == set(AXES)
        for k, profile in enumerate(move.joint_profiles):
            assert profile.duration == pytest.approx(8.0, rel=1e-12)
            np.testing.assert_allclose(profile.starts, starts[:-1], rtol=1e-12)
            position, velocity, _ = profile.sample(starts)
            np.testing.assert_allclose(position, gate.joint_points[:, k], atol=1e-9, err_msg=f"{kind} {k}")
            np.testing.assert_allclose(velocity, 0.0, atol=1e-12, err_msg=f"{kind} {k}")
        # the commanded tool path passes through every point
        index = [int(np.argmin(np.abs(move.time_s - s))) for s in starts]
        commanded = forward_kinematics(params, np.stack([p.sample(starts)[0] for p in move.joint_profiles],
                                                        axis=-1))[:, :3]
        np.testing.assert_allclose(commanded, gate.points[:, :3], atol=1e-9, err_msg=kind)
        assert gate.commanded_path_m[kind].shape == (move.time_s.size, 3)
        assert index[-1] < move.time_s.size


def test_gate_peaks_finite_and_via_error_small(gate):
    """Check finite peaks on every axis, the claim at the defaults, and the via-point error."""
    for figure in ("fig10", "fig11", "fig12"):
        peaks = gate.peak_torque_pct(experiments.FIGURE_AXES[figure])
        assert all(math.isfinite(v) and 0.0 < v < 300.0 for v in peaks.values()), (figure, peaks)
        assert peaks["optimal_t"] < min(peaks["traditional_t"], peaks["s_curve"]), (figure, peaks)
    for errors in gate.via_point_error_mm.values():
        assert errors.shape == (4,)
        assert np.all(np.isfinite(errors)) and np.all(errors >= 0.0)
    # the tool stops on each point, so the simulated path passes within a few micrometres
    assert 0.0 < gate.max_via_point_error_mm < 0.05


def test_segmented_profile_is_continuous(gate):
    """Check that a joint's segmented profile is continuous in position and velocity across segments."""
    profile = gate.moves["s_curve"].joint_profiles[AXES.index("vertical")]
    for start in profile.starts[1:]:
        before = profile.sample(np.array([start - 1e-9]))
        after = profile.sample(np.array([start + 1e-9]))
        assert before[0][0] == pytest.approx(after[0][0], abs=1e-9)
        assert before[1][0] == pytest.approx(after[1][0], abs=1e-6)
    assert profile.peak_jerk == pytest.approx(experiments.axis_limits(load_parameters())[1].jmax, rel=1e-9)
    assert math.isinf(gate.moves["optimal_t"].joint_profiles[1].peak_jerk)


def test_via_velocity_rule():
    """Check the via-velocity heuristic: mean slope on a monotone joint, zero at a reversal or rest."""
    points = np.array([[0.0, 0.0, 0.0, 0.0], [1.0, 1.0, 0.0, 0.0], [3.0, 0.0, 0.0, 1.0]])
    velocities = experiments.via_velocities(points, [1.0, 2.0])
    np.testing.assert_allclose(velocities[1], [1.0, 0.0, 0.0, 0.0])
    np.testing.assert_allclose(velocities[[0, 2]], 0.0)


def test_gate_move_with_via_velocities(params):
    """Check a path whose via velocities are not zero: continuous velocity through the via point."""
    points = np.array([[2.1, 0.0, -0.24, 0.0], [2.0, 0.0, 0.0, 0.0], [1.9, 0.0, 0.24, 0.0]])
    result = experiments.gate_move(params, points=points, total_s=3.0, substeps=1)
    assert np.any(result.via_velocities[1] != 0.0)
    for kind, move in result.moves.items():
        for k, profile in enumerate(move.joint_profiles):
            cut = profile.starts[1]
            _, velocity, _ = profile.sample(np.array([cut - 1e-9, cut + 1e-9]))
            assert velocity[0] == pytest.approx(result.via_velocities[1, k], abs=1e-6), (kind, k)
            assert velocity[1] == pytest.approx(result.via_velocities[1, k], abs=1e-6), (kind, k)


def test_segment_durations_reject_a_short_total(params):
    """Check that a total time below the shortest feasible one is refused with its value."""
    joints = np.array([[0.0, 0.2, 0.3, 0.0], [1.5, 0.2, 0.3, -1.5]])
    with pytest.raises(ValueError, match="at least"):
        experiments.segment_durations(joints, experiments.axis_limits(params), 0.1)


def test_moved_names_still_importable_from_experiments():
    """Check the names that moved to sensitivity and tradeoffs are the same objects under experiments."""
    from optaccel.experiments import ProfileMetrics, metrics, move_sensitivity

    assert metrics is tradeoffs.metrics and ProfileMetrics is tradeoffs.ProfileMetrics
    assert move_sensitivity is sensitivity.move_sensitivity
    with pytest.raises(AttributeError, match="no attribute 'nothing'"):
        experiments.nothing  # noqa: B018


def test_metrics_beyond_the_paper(fig8_result, params):
    """Check RMS <= peak, energy >= 0, T curves' infinite jerk, the S curve's finite one."""
    rows = tradeoffs.metrics(fig8_result, params)
    assert [(r.kind, r.axis) for r in rows] == [(kind, "horizontal") for kind in KINDS]
    limits = fig8_result.limits
    for row in rows:
        assert 0.0 < row.rms_torque_pct <= row.peak_torque_pct
        assert row.energy_j > 0.0
        assert 0.0 < row.peak_tracking_error < 1e-3  # m: below a millimetre
        assert row.peak_torque_rate_pct_s > 0.0
        if row.kind == "s_curve":
            assert row.peak_jerk == pytest.approx(limits.jmax, rel=1e-9)
        else:
            assert math.isinf(row.peak_jerk)
    # the drive's torque slews far faster on a T curve than on the S curve
    by_kind = {r.kind: r for r in rows}
    assert by_kind["traditional_t"].peak_torque_rate_pct_s > 5 * by_kind["s_curve"].peak_torque_rate_pct_s


def test_parameter_sensitivity_sample(params):
    """Check the study's structure on two parameters, including a variant the loader refuses."""
    study = sensitivity.parameter_sensitivity(
        ["bodies.payload_mass", "axes.horizontal.efficiency"], factors=(0.5, 1.5))
    labels = sorted({c.label for c in study.cases})
    assert labels == ["axes.horizontal.efficiency x 0.5", "axes.horizontal.efficiency x 1.5",
                      "bodies.payload_mass x 0.5", "bodies.payload_mass x 1.5"]
    assert len(study.cases) == 16
    refused = [c for c in study.cases if c.label == "axes.horizontal.efficiency x 1.5"]
    assert all(c.holds is None and "efficiency" in c.note for c in refused)
    assert list(study.skipped) == refused
    for case in study.cases:
        if case.label != "axes.horizontal.efficiency x 1.5":
            assert all(math.isfinite(v) for v in case.peak_torque_pct.values()), case
            assert case.holds is not None


def test_move_sensitivity_sample(params):
    """Check a small grid of moves: near the shortest time the S curve is infeasible and named."""
    study = sensitivity.move_sensitivity(params, axes=("horizontal",), distance_fractions=(0.2,),
                                         duration_ratios=(1.01, 2.0), vmax_fractions=(1.0,))
    assert len(study.cases) == 2
    tight, slack = study.cases
    assert math.isnan(tight.peak_torque_pct["s_curve"]) and "s_curve" in tight.note
    # at 1.01 x the shortest time the optimal and the traditional T curve nearly coincide
    assert tight.peak_torque_pct["optimal_t"] == pytest.approx(tight.peak_torque_pct["traditional_t"],
                                                               rel=0.2)
    assert slack.holds is True and slack.note == ""


@pytest.mark.parametrize("name", ["fig8", "fig9", "fig10", "fig11", "fig12"])
def test_figures_build_headless(name, fig8_result, gate):
    """Check that each figure function returns a Figure with units on its axes."""
    fig = getattr(figures, name)(fig8_result if name == "fig8" else gate)
    assert isinstance(fig, matplotlib.figure.Figure)
    ax = fig.axes[0]
    labels = [ax.get_xlabel(), ax.get_ylabel()] + ([ax.get_zlabel()] if name == "fig9" else [])
    assert all("[" in label and "]" in label for label in labels), labels
    lines = {line.get_color(): line for line in ax.get_lines()}
    assert figures.STYLE["optimal_t"]["color"] in lines  # the optimal curve in red

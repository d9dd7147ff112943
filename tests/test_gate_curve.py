# test_gate_curve.py - the gate move as one continuous curve: the spline, its limits, the experiment
"""The curve reading: the spline through the points, its joint limits, 8 s, via points passed moving."""

import numpy as np
import pytest

from optaccel import experiments, plan
from optaccel.experiments import KINDS, axis_limits, gate_move, reading_cases
from optaccel.path import passing_times, path_limits, spline_path, tool_speed


@pytest.fixture(scope="module")
def curve(params):
    return gate_move(params, reading="curve")


def test_spline_passes_the_points_by_arc_length(params):
    """Check the spline: through every point, unit tangent, arc length against a fine polyline."""
    points = np.array(params.required_points)
    for knots in ("chord", "centripetal", "uniform"):
        path = spline_path(points, knots=knots)
        pose, pose_s, _ = path.pose(path.point_arc_length_m)
        np.testing.assert_allclose(pose, points, atol=1e-12, err_msg=knots)
        s = np.linspace(0.0, path.length_m, 20001)
        _, pose_s, pose_ss = path.pose(s)
        np.testing.assert_allclose(np.linalg.norm(pose_s[:, :3], axis=1), 1.0, rtol=1e-12, err_msg=knots)
        fine, coarse = (np.sum(np.linalg.norm(np.diff(path.pose(x)[0][:, :3], axis=0), axis=1))
                        for x in (s, s[::2]))
        # a polyline's error falls as h^2: Richardson extrapolation of the two
        assert (4 * fine - coarse) / 3 == pytest.approx(path.length_m, rel=1e-11), knots
        # the second derivative is the first's by central differences
        h = 1e-5
        central = (path.pose(s[1:-1] + h)[1] - path.pose(s[1:-1] - h)[1]) / (2 * h)
        np.testing.assert_allclose(central, pose_ss[1:-1], atol=1e-5, err_msg=knots)


def test_chord_length_leaves_the_vertical_stroke(params):
    """Check why the curve reading uses centripetal knots: chord-length spacing overshoots the stroke."""
    points = np.array(params.required_points)
    with pytest.raises(ValueError, match="vertical = 0.36.* outside its stroke"):
        path_limits(params, spline_path(points, knots="chord"), axis_limits(params))
    path = spline_path(points, knots="centripetal")
    height = path.pose(np.linspace(0.0, path.length_m, 4001))[0][:, 2]
    assert 0.24 < height.max() < 0.5  # rises above the via height between the via points, within the stroke


def test_path_limits_keep_every_joint_within_its_limits(params):
    """Check the limit rule: joint speed and acceleration at the bounds stay within vmax and amax."""
    path = spline_path(params.required_points)
    limits = axis_limits(params)
    bounds = path_limits(params, path, limits)
    s = np.linspace(0.0, path.length_m, 30001)
    vmax = np.array([lim.vmax for lim in limits])
    amax = np.array([lim.amax for lim in limits])
    _, q_s, _q_ss = path.joints(params, s)
    speed = np.max(np.abs(q_s), axis=0) * bounds.vmax
    assert np.all(speed <= vmax * (1 + 1e-6)), speed / vmax
    assert np.max(speed / vmax) == pytest.approx(1.0, rel=1e-6)  # the bound is tight for one joint
    for sign in (1.0, -1.0):
        _, _, qdd = path.joints(params, s, bounds.vmax, sign * bounds.amax)
        assert np.all(np.abs(qdd) <= amax * (1 + 1e-6)), np.max(np.abs(qdd), axis=0) / amax


def test_curve_takes_the_whole_duration(curve):
    """Check that every profile of the curve reading takes 8 s and covers the curve."""
    assert curve.reading == "curve" and curve.duration_s == 8.0
    np.testing.assert_array_equal(curve.durations_s, [8.0])
    for kind in KINDS:
        profile = curve.path_profiles[kind]
        assert profile.duration == 8.0, kind
        start, end = profile.sample(np.array([0.0, 8.0]))[0]
        assert start == 0.0 and end == pytest.approx(curve.path.length_m, rel=1e-12), kind
        assert {p.duration for p in curve.moves[kind].joint_profiles} == {8.0}, kind
    assert curve.path_profiles["optimal_t"] == plan(0.0, curve.path.length_m, 8.0, vmax=curve.path_limits.vmax,
                                                    amax=curve.path_limits.amax)


def test_curve_passes_the_points_moving(params, curve):
    """Check the via points: passed within 1 mm (planned and simulated), at a non-zero tool speed."""
    points = curve.points[:, :3]
    for kind in KINDS:
        move = curve.moves[kind]
        commanded = curve.commanded_path_m[kind]
        gap = np.min(np.linalg.norm(commanded[None] - points[:, None], axis=-1), axis=1) * 1e3
        assert np.all(gap < 1.0), (kind, gap)
        assert np.all(curve.via_point_error_mm[kind] < 1.0), (kind, curve.via_point_error_mm[kind])
        speed = curve.via_speed_mm_s[kind]
        assert speed[0] < 1e-9 and speed[-1] < 1e-9, (kind, speed)  # at rest, to rounding
        assert np.all(speed[1:-1] > 100.0), (kind, speed)
        # independent: the tool speed of the planned joints at the passing times
        times = curve.via_times_s[kind]
        q, qd = (np.array([[p.sample(t)[i] for p in move.joint_profiles] for t in times]) for i in (0, 1))
        np.testing.assert_allclose(tool_speed(params, q, qd) * 1e3, speed, rtol=1e-9, atol=1e-9, err_msg=kind)
        np.testing.assert_allclose(q, curve.joint_points, atol=1e-9, err_msg=kind)
        assert np.all(np.diff(times) > 0.0) and times[0] == 0.0 and times[-1] == 8.0, (kind, times)


def test_curve_joint_profiles_are_consistent(params, curve):
    """Check each joint profile on the curve: velocity and acceleration are its derivatives; within limits."""
    limits = axis_limits(params)
    t = np.linspace(0.0, 8.0, 16001)
    dt = t[1] - t[0]
    for kind in KINDS:
        for k, profile in enumerate(curve.moves[kind].joint_profiles):
            q, qd, qdd = profile.sample(t)
            np.testing.assert_allclose(np.gradient(q, dt)[1:-1], qd[1:-1], atol=2e-4 * max(1.0, np.abs(qd).max()),
                                       err_msg=f"{kind} {k}")
            assert np.max(np.abs(qd)) <= limits[k].vmax * (1 + 1e-6), (kind, k)
            assert np.max(np.abs(qdd)) <= limits[k].amax * (1 + 1e-6), (kind, k)
            assert profile.peak_velocity == pytest.approx(np.max(np.abs(qd)), rel=1e-3), (kind, k)


def test_passing_times_reference():
    """Check passing_times on a triangle: 0.5 t^2 reaches 0.125 at t = 0.5, the end at tf."""
    profile = plan(0.0, 1.0, 2.0, vmax=10.0, amax=10.0)
    np.testing.assert_allclose(passing_times(profile, [0.0, 0.125, 0.5, 0.875, 1.0]),
                               [0.0, 0.5, 1.0, 1.5, 2.0], rtol=1e-14)


def test_segments_reading_via_speed_and_times(params):
    """Check the new fields of the segment reading: zero via speed, the points at the segment ends."""
    gate = gate_move(params, substeps=1, settle_s=0.0)
    assert gate.reading == "segments" and gate.path is None and gate.path_profiles == {}
    starts = np.concatenate([[0.0], np.cumsum(gate.durations_s)])
    for kind in KINDS:
        np.testing.assert_array_equal(gate.via_times_s[kind], starts)
        np.testing.assert_array_equal(gate.via_speed_mm_s[kind], 0.0)


def test_conclusion_under_both_readings(params, curve):
    """Check the axis-group claim's facts: the optimal T has the lowest peak on Figs. 10-12's axes, both readings."""
    segments = gate_move(params)
    cases = reading_cases([segments, curve])
    assert [(c.label, c.figure) for c in cases] == [(f"reading={r}", f) for r in ("segments", "curve")
                                                    for f in ("fig10", "fig11", "fig12")]
    for case in cases:
        assert case.holds, (case.label, case.axis, case.peak_torque_pct)
    assert cases[3].peak_torque_pct == curve.peak_torque_pct("waist")


def test_reading_validation(params):
    """Check that an unknown reading is refused by name."""
    with pytest.raises(ValueError, match="reading must be one of"):
        experiments.gate_move(params, reading="spline")
    with pytest.raises(ValueError, match="knots must be one of"):
        spline_path(params.required_points, knots="euclid")
    with pytest.raises(ValueError, match="distinct consecutive positions"):
        spline_path([[2, 0, 0, 0], [2, 0, 0, 1]])


def test_reading_figures_build_headless(params, curve):
    """Check that the two figures of the readings build: one 3-D axes, a 3 x 2 grid of torques."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from optaccel import figures

    segments = gate_move(params, substeps=1, settle_s=0.0)
    try:
        paths = figures.gate_paths([segments, curve])
        assert len(paths.axes) == 1 and len(paths.axes[0].lines) == 2
        torques = figures.gate_reading_torques([segments, curve])
        assert len(torques.axes) == 6 and all(len(ax.lines) == 4 for ax in torques.axes)  # 3 kinds + zero line
    finally:
        plt.close("all")

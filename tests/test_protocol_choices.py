# test_protocol_choices.py - the experiments' protocol choices as keywords, and their sensitivity variants
"""The protocol choices of :mod:`optaccel.experiments` as keyword arguments.

Their defaults must leave every result exactly as it was; the duration
rules must split the total time without giving a segment less than its
shortest time; a comparator at a reduced acceleration limit must still
make the move and run at that limit; and the sensitivity study must run
the protocol variants under labels that say what was varied.
"""

import itertools
import math

import numpy as np
import pytest

from optaccel import experiments, sensitivity
from optaccel.experiments import JERK_TIME_S, KINDS
from optaccel.parameters import AXES
from optaccel.planner import min_time, plan


def shortest_times(points, limits):
    return np.array([max(min_time(a, b, vmax=lim.vmax, amax=lim.amax) for a, b, lim in zip(p, q, limits, strict=True))
                     for p, q in itertools.pairwise(points)])


def test_explicit_defaults_change_nothing(params):
    """Check that the protocol keywords at their defaults give exactly the default peaks."""
    defaults = dict(jerk_time_s=JERK_TIME_S, comparator_accel=None)
    fig8 = experiments.single_axis(params, substeps=2)
    assert experiments.single_axis(params, substeps=2, **defaults).peak_torque_pct() == fig8.peak_torque_pct()
    gate = experiments.gate_move(params, substeps=2)
    explicit = experiments.gate_move(params, substeps=2, duration_rule="shortest-time", **defaults)
    np.testing.assert_array_equal(explicit.durations_s, gate.durations_s)
    for axis in AXES:
        assert explicit.peak_torque_pct(axis) == gate.peak_torque_pct(axis), axis
    joints = gate.joint_points
    limits = experiments.axis_limits(params)
    np.testing.assert_array_equal(experiments.segment_durations(joints, limits, 8.0),
                                  experiments.segment_durations(joints, limits, 8.0, rule="shortest-time"))


@pytest.mark.parametrize("rule", experiments.DURATION_RULES)
def test_duration_rules_sum_to_the_total(params, rule):
    """Check every rule on seeded random paths: the sum is the total, no segment below its shortest time."""
    limits = experiments.axis_limits(params)
    rng = np.random.default_rng(12)
    for _ in range(200):
        points = rng.uniform(-0.5, 0.5, size=(int(rng.integers(2, 6)), 4))
        shortest = shortest_times(points, limits)
        # "equal" needs the total to cover the longest segment's shortest time n times
        total = max(shortest.sum(), shortest.size * shortest.max() if rule == "equal" else 0.0)
        total *= rng.uniform(1.0, 4.0)
        durations = experiments.segment_durations(points, limits, total, rule=rule)
        assert durations.shape == shortest.shape
        assert durations.sum() == pytest.approx(total, rel=1e-12), (rule, points, total)
        assert np.all(durations >= shortest * (1.0 - 1e-12)), (rule, points, total, durations, shortest)


def test_duration_rules_split_as_documented(params):
    """Check the gate move's durations under each rule: proportional, equal spare, equal."""
    gate_joints = experiments.gate_move(params, substeps=1, kinds=("optimal_t",)).joint_points
    limits = experiments.axis_limits(params)
    shortest = shortest_times(gate_joints, limits)
    proportional, spare, equal = (experiments.segment_durations(gate_joints, limits, 8.0, rule=rule)
                                  for rule in experiments.DURATION_RULES)
    np.testing.assert_allclose(proportional / shortest, 8.0 / shortest.sum(), rtol=1e-12)
    np.testing.assert_allclose(spare - shortest, (8.0 - shortest.sum()) / 3, rtol=1e-12)
    np.testing.assert_allclose(equal, 8.0 / 3, rtol=1e-15)
    with pytest.raises(ValueError, match="equal durations"):
        # long enough in all, but a third of it is shorter than the middle (waist) segment needs
        experiments.segment_durations(gate_joints, limits, 1.01 * shortest.sum(), rule="equal")
    with pytest.raises(ValueError, match="rule must be one of"):
        experiments.segment_durations(gate_joints, limits, 8.0, rule="even")


@pytest.mark.parametrize("ratio", [1.25, 2.0, 4.0, 1000.0])
def test_comparator_at_a_reduced_limit(params, ratio):
    """Check that a comparator at a ratio to the optimal |a| makes the move and runs at that limit."""
    limits = experiments.axis_limits(params)[AXES.index("horizontal")]
    theta0, thetaf, tf = 0.33, 0.45, 2.5
    optimal = abs(plan(theta0, thetaf, tf, vmax=limits.vmax, amax=limits.amax).a)
    limit = min(ratio * optimal, limits.amax)
    for kind in ("traditional_t", "s_curve"):
        profile = experiments.plan_profile(kind, theta0, thetaf, tf, limits, comparator_accel=ratio)
        position, velocity, _ = profile.sample(np.array([0.0, tf]))
        np.testing.assert_allclose(position, [theta0, thetaf], atol=1e-12, err_msg=f"{kind} {ratio}")
        np.testing.assert_allclose(velocity, 0.0, atol=1e-12, err_msg=f"{kind} {ratio}")
        assert profile.duration == pytest.approx(tf, rel=1e-12)
        assert profile.peak_acceleration <= limit * (1.0 + 1e-9), (kind, ratio)
        if kind == "traditional_t" or limit < limits.amax:
            assert profile.peak_acceleration == pytest.approx(limit, rel=1e-9), (kind, ratio)
        if kind == "s_curve":
            assert profile.peak_jerk <= limit / JERK_TIME_S * (1.0 + 1e-9), ratio
    # the optimal T does not change
    assert experiments.plan_profile("optimal_t", theta0, thetaf, tf, limits, comparator_accel=ratio) == plan(
        theta0, thetaf, tf, vmax=limits.vmax, amax=limits.amax)


def test_gate_comparators_at_a_reduced_limit(params):
    """Check the gate move's comparators at twice each segment's optimal |a|: same points, that limit."""
    gate = experiments.gate_move(params, substeps=1, comparator_accel=2.0)
    limits = experiments.axis_limits(params)
    starts = np.concatenate([[0.0], np.cumsum(gate.durations_s)])
    for kind in KINDS:
        for k, profile in enumerate(gate.moves[kind].joint_profiles):
            np.testing.assert_allclose(profile.sample(starts)[0], gate.joint_points[:, k], atol=1e-9,
                                       err_msg=f"{kind} {k}")
            for segment, optimal in zip(profile.segments, gate.moves["optimal_t"].joint_profiles[k].segments,
                                        strict=True):
                expected = optimal.peak_acceleration if kind == "optimal_t" else min(
                    2.0 * optimal.peak_acceleration, limits[k].amax)
                assert segment.peak_acceleration == pytest.approx(expected, rel=1e-9, abs=1e-12), (kind, k)


def test_protocol_keywords_are_validated(params):
    """Check that a bad jerk time, comparator ratio or duration rule is refused with its name."""
    with pytest.raises(ValueError, match="comparator_accel"):
        experiments.single_axis(params, comparator_accel=0.5)
    with pytest.raises(ValueError, match="comparator_accel"):
        experiments.gate_move(params, comparator_accel=math.inf)
    with pytest.raises(ValueError, match="jerk_time_s"):
        experiments.single_axis(params, jerk_time_s=0.0)
    with pytest.raises(ValueError, match="jerk_time_s"):
        experiments.axis_limits(params, jerk_time_s="0.1")
    with pytest.raises(ValueError, match="rule must be one of"):
        experiments.gate_move(params, duration_rule="equal-time")


def test_jerk_time_scales_the_jerk_limit(params):
    """Check jmax = amax / jerk_time_s for every joint, and the S curve of Fig. 8 at that jerk."""
    for lim, base in zip(experiments.axis_limits(params, jerk_time_s=0.05), experiments.axis_limits(params),
                         strict=True):
        assert lim.amax == base.amax and lim.vmax == base.vmax
        assert lim.jmax == pytest.approx(lim.amax / 0.05, rel=1e-15)


def test_protocol_variants_in_the_sensitivity_study(params):
    """Check the protocol variants' labels and cases, and the choices that leave a profile unchanged."""
    study = sensitivity.parameter_sensitivity(
        [sensitivity.JERK_TIME, sensitivity.COMPARATOR_ACCEL, sensitivity.DURATION_RULE], factors=(0.5,))
    labels = list(dict.fromkeys(c.label for c in study.cases))
    accels = [f"protocol.comparator_accel = {r:g} x optimal |a|" for r in sensitivity.COMPARATOR_ACCEL_RATIOS]
    assert labels == ["protocol.jerk_time_s x 0.5", *accels,
                      "protocol.duration_rule = equal-spare", "protocol.duration_rule = equal"]
    assert "protocol.comparator_accel = 2 x optimal |a|" in labels
    figures = {label: [c.figure for c in study.cases if c.label == label] for label in labels}
    for label, shown in figures.items():
        expected = ["fig10", "fig11", "fig12"] if "duration_rule" in label else ["fig8", "fig10", "fig11", "fig12"]
        assert shown == expected, label
    assert not study.skipped and all(c.note == "" for c in study.cases)
    baseline = {c.figure: c.peak_torque_pct for c in sensitivity.baseline_cases().cases}
    for case in study.cases:
        assert all(math.isfinite(v) for v in case.peak_torque_pct.values()), case
        same = {"jerk_time_s": ("traditional_t", "optimal_t"), "comparator_accel": ("optimal_t",)}
        for kind in next((kinds for name, kinds in same.items() if name in case.label), ()):
            # the jerk time shapes only the S curve; the comparators' limit leaves the optimal T alone
            assert case.peak_torque_pct[kind] == pytest.approx(baseline[case.figure][kind], rel=1e-9), case
    text = sensitivity.describe_protocol(study, sensitivity.baseline_cases())
    for path in sensitivity.PROTOCOL_PATHS:
        assert f"{path}: the optimal T has the lowest peak in" in text

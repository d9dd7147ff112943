# test_synchronization.py - plan_axes: reference values, seeded random groups, the comparison with Ruckig
"""Time and phase synchronisation: reference values, invariants on seeded random groups, agreement."""

import numpy as np
import pytest

from optaccel import InfeasibleError, min_time, plan, plan_axes
from optaccel.experiments import axis_limits, gate_move
from optaccel.sampling import random_moves
from optaccel.synchronization import (
    case_a_duration,
    common_duration,
    compare_synchronisation,
    shape_deviation,
    synchronisation_study,
)

THREE = dict(theta0=[0.0, 0.0, 0.0], thetaf=[1.0, 0.5, -0.2], vmax=[1.0, 1.0, 1.0], amax=[2.0, 2.0, 2.0])


def test_reference_group():
    """Check a worked example: tf = min_time of the slowest axis; the others get 4 D / tf^2."""
    profiles = plan_axes(**THREE)
    assert [p.tf for p in profiles] == [1.5, 1.5, 1.5]
    assert profiles[0].a == pytest.approx(2.0, rel=1e-15) and profiles[0].vc == pytest.approx(1.0, rel=1e-15)
    np.testing.assert_allclose([p.a for p in profiles[1:]], [4 * 0.5 / 1.5 ** 2, -4 * 0.2 / 1.5 ** 2], rtol=1e-15)
    phase = plan_axes(**THREE, tf=3.0, strategy="phase")
    np.testing.assert_allclose([p.a for p in phase], [4.0 / 9.0, 2.0 / 9.0, -0.8 / 9.0], rtol=1e-15)
    assert {(p.t1, p.t2) for p in phase} == {(1.5, 1.5)}


def test_phase_reference_slower_than_time():
    """Check phase synchronisation's shortest tf: limits from different axes combine (closed form)."""
    bounds = dict(theta0=[0.0, 0.0], thetaf=[1.0, 0.5], vmax=[1.0, 0.3], amax=[2.0, 2.0])
    assert common_duration(**bounds) == pytest.approx(max(min_time(0, 1, vmax=1, amax=2),
                                                           min_time(0, 0.5, vmax=0.3, amax=2)), rel=1e-15)
    # normalised limits: speed 0.6 (axis 1), acceleration 2 (axis 0): 1/0.6 + 0.6/2
    assert common_duration(**bounds, strategy="phase") == pytest.approx(1.0 / 0.6 + 0.3, rel=1e-12)


def random_groups(seed, groups, axes):
    rng = np.random.default_rng(seed)
    move = random_moves(rng, groups * axes)
    return [{k: v[g * axes:(g + 1) * axes] for k, v in move.items()} for g in range(groups)], rng


@pytest.mark.parametrize("axes", [1, 2, 4, 6])
def test_time_strategy_is_each_axis_plan(axes):
    """Check 'time' on 1000 seeded random groups: one duration, each profile the axis's own plan."""
    groups, rng = random_groups(axes, 1000, axes)
    for group in groups:
        bounds = {k: group[k] for k in ("theta0", "thetaf", "vmax", "amax", "v0", "vf")}
        shortest = common_duration(**bounds)
        if shortest == 0.0:
            continue
        for tf in (None, shortest * 10.0 ** rng.uniform(0.0, 1.0)):
            try:
                profiles = plan_axes(**bounds, tf=tf)
            except InfeasibleError as error:  # tf fell in a blocked interval of one axis
                assert tf is not None and error.next_time > tf, (bounds, tf)
                profiles = plan_axes(**bounds, tf=error.next_time)
            duration = profiles[0].tf
            assert duration >= shortest and {p.tf for p in profiles} == {duration}, (bounds, tf)
            for k, profile in enumerate(profiles):
                assert profile == plan(bounds["theta0"][k], bounds["thetaf"][k], duration, vmax=bounds["vmax"][k],
                                       amax=bounds["amax"][k], v0=bounds["v0"][k], vf=bounds["vf"][k]), (bounds, k)
        with pytest.raises(InfeasibleError):
            plan_axes(**bounds, tf=shortest * (1.0 - 1e-9))


def test_infeasible_names_the_axis():
    """Check that a short tf raises InfeasibleError naming an infeasible axis, its limit and the common times."""
    groups, _ = random_groups(7, 400, 3)
    raised = 0
    for group in groups:
        bounds = {k: group[k] for k in ("theta0", "thetaf", "vmax", "amax", "v0", "vf")}
        shortest = common_duration(**bounds)
        if shortest == 0.0:
            continue
        tf = 0.5 * shortest
        with pytest.raises(InfeasibleError) as caught:
            plan_axes(**bounds, tf=tf)
        error = caught.value
        k = int(str(error).split()[1])
        with pytest.raises(InfeasibleError) as alone:
            plan(bounds["theta0"][k], bounds["thetaf"][k], tf, vmax=bounds["vmax"][k], amax=bounds["amax"][k],
                 v0=bounds["v0"][k], vf=bounds["vf"][k])
        assert error.limit == alone.value.limit and f"({error.limit} limit)" in str(error), (bounds, str(error))
        assert error.min_time == shortest, bounds
        plan_axes(**bounds, tf=error.next_time)
        raised += 1
    assert raised > 300


@pytest.mark.parametrize("axes", [2, 4])
def test_phase_shares_one_shape(axes):
    """Check 'phase' on 800 seeded random rest-to-rest groups: one shape, within limits, minimal."""
    groups, rng = random_groups(10 + axes, 800, axes)
    for group in groups:
        bounds = dict(theta0=group["theta0"], thetaf=group["thetaf"], vmax=group["vmax"], amax=group["amax"])
        distance = bounds["thetaf"] - bounds["theta0"]
        if np.all(distance == 0.0):
            continue
        tf = common_duration(**bounds, strategy="phase") * 10.0 ** rng.uniform(0.0, 1.0)
        profiles = plan_axes(**bounds, tf=tf, strategy="phase")
        assert {(p.tf, p.t1, p.t2) for p in profiles} == {(tf, profiles[0].t1, profiles[0].t2)}, bounds
        moving = distance != 0.0
        # (theta - theta0) / D cancels digits when |theta| >> |D|
        rounding = 1e-14 * (1.0 + np.abs(bounds["thetaf"]).max() / np.abs(distance[moving]).min())
        assert shape_deviation(profiles, bounds["theta0"], bounds["thetaf"], samples=101) < rounding, bounds
        ratio = np.array([p.a for p in profiles])[moving] / distance[moving]
        assert np.allclose(ratio, ratio[0], rtol=1e-12, atol=0.0), bounds  # (messages formatted on failure only)
        end = np.array([p.sample(tf)[0] for p in profiles])
        assert np.allclose(end, bounds["thetaf"], rtol=1e-12, atol=1e-12 * np.abs(distance).max()), bounds
        assert np.all(np.abs([p.a for p in profiles]) <= bounds["amax"] * (1 + 1e-9)), bounds
        assert np.all([p.peak_velocity for p in profiles] <= bounds["vmax"] * (1 + 1e-9)), bounds
        # independent: rest to rest, the shared |a|/|D| is the largest of the axes' own minimum |a|/|D|
        own = [abs(plan(a, b, tf, vmax=v, amax=1e300).a) / abs(b - a)  # velocity limit only
               for a, b, v in zip(bounds["theta0"][moving], bounds["thetaf"][moving], bounds["vmax"][moving],
                                  strict=True)]
        assert abs(ratio[0]) == pytest.approx(max(own), rel=1e-9), bounds


def test_case_a_time_is_phase_and_where_it_stops():
    """Check that in Case A 'time' is 'phase', and that an axis at vmax gives it its own shape."""
    bounds = dict(theta0=[0.0, 0.0, 0.0], thetaf=[1.0, 0.5, -0.2], vmax=[1.0, 1.0, 1.0], amax=[2.0, 2.0, 2.0])
    for tf, same in ((2.0, True), (1.8, False)):  # axis 0's triangle peaks at 2 D / tf = 1 at tf = 2
        time = plan_axes(**bounds, tf=tf)
        phase = plan_axes(**bounds, tf=tf, strategy="phase")
        deviation = shape_deviation(time, bounds["theta0"], bounds["thetaf"])
        assert (deviation < 1e-12) is same, (tf, deviation)
        assert ([p.case for p in time] == ["triangle"] * 3) is same, tf
        if same:
            np.testing.assert_allclose([p.a for p in time], [p.a for p in phase], rtol=1e-15)
        else:
            assert deviation > 1e-3 and time[0].case == "trapezoid", (tf, deviation)
            assert all(abs(p.a) > abs(q.a) for p, q in zip(phase[1:], time[1:], strict=True)), tf


def test_phase_boundary_velocities():
    """Check that collinear boundary velocities are kept under 'phase' and other ones refused, naming the axis."""
    bounds = dict(theta0=[0.0, 1.0], thetaf=[1.0, 0.0], vmax=[1.0, 1.0], amax=[2.0, 2.0])
    profiles = plan_axes(**bounds, v0=[0.2, -0.2], vf=[0.1, -0.1], tf=2.0, strategy="phase")
    assert [p.v0 for p in profiles] == pytest.approx([0.2, -0.2], rel=1e-15)
    assert [p.sample(2.0)[1] for p in profiles] == pytest.approx([0.1, -0.1], rel=1e-12)
    with pytest.raises(ValueError, match="v0 collinear with thetaf - theta0; axis 1"):
        plan_axes(**bounds, v0=[0.2, 0.2], tf=2.0, strategy="phase")
    with pytest.raises(ValueError, match="vf collinear"):
        plan_axes(theta0=[0.0, 0.0], thetaf=[1.0, 0.0], vf=[0.0, 0.1], vmax=[1, 1], amax=[1, 1], tf=3.0,
                  strategy="phase")


@pytest.mark.parametrize("change, message", [
    (dict(thetaf=[1.0, 0.5]), r"thetaf must have one entry per axis \(3\), got 2"),
    (dict(vmax=[1.0, -1.0, 1.0]), "axis 1: vmax must be > 0"),
    (dict(amax=2.0), "amax must be a sequence"),
    (dict(tf=0.0), "^tf must be > 0"),
    (dict(v0=[0.0, 2.0, 0.0]), r"axis 1: \|v0\| = 2.0 exceeds vmax"),
    (dict(strategy="sync"), "strategy must be one of"),
    (dict(thetaf=[0.0, 0.0, 0.0]), "no axis moves: give tf"),
])
def test_validation(change, message):
    """Check the one-line errors that name the argument (and the axis)."""
    with pytest.raises(ValueError, match=message):
        plan_axes(**(THREE | change))


def test_phase_infeasible_names_the_limiting_axis():
    """Check that 'phase' names the axes whose ratios limit the shared profile."""
    bounds = dict(theta0=[0.0, 0.0], thetaf=[1.0, 0.5], vmax=[1.0, 0.3], amax=[2.0, 2.0])
    plan_axes(**bounds, tf=1.9)  # time synchronisation works ...
    with pytest.raises(InfeasibleError, match="axis 0 limits the shared profile .acceleration limit., "
                                              "cruising at axis 1's velocity limit") as caught:
        plan_axes(**bounds, tf=1.9, strategy="phase")  # ... phase does not
    assert caught.value.min_time == pytest.approx(1.0 / 0.6 + 0.3, rel=1e-12)
    with pytest.raises(InfeasibleError, match=r"axis 1 limits the shared profile \(velocity limit\);"):
        plan_axes(**bounds, tf=1.6, strategy="phase")  # mean speed 0.5/1.6 > 0.3


@pytest.fixture(scope="module")
def gate_segment(params):
    gate = gate_move(params, substeps=1, settle_s=0.0)
    return gate.joint_points[0], gate.joint_points[1], float(gate.durations_s[0])


def test_comparison_on_a_gate_segment(params, gate_segment):
    """Check the comparison: time has the least acceleration, Ruckig full acceleration, all end together."""
    theta0, thetaf, tf = gate_segment
    comparison = compare_synchronisation(theta0, thetaf, tf, params=params)
    limits = axis_limits(params)
    moving = thetaf != theta0
    time, phase = comparison.row("time"), comparison.row("phase")
    accel = comparison.peak_acceleration
    assert np.all(accel[time] <= accel * (1 + 1e-12)), accel
    for row in (comparison.row("ruckig_time"), comparison.row("ruckig_phase")):
        np.testing.assert_allclose(accel[row][moving], np.array([lim.amax for lim in limits])[moving], rtol=1e-9)
    np.testing.assert_allclose(accel[phase], accel[time], rtol=1e-12)  # Case A: both triangles
    assert comparison.shape_deviation[time] < 1e-12 and comparison.shape_deviation[phase] < 1e-12
    assert np.all(comparison.peak_torque_pct[time][moving] < comparison.peak_torque_pct[2][moving])


def test_comparison_default_duration(params, gate_segment):
    """Check that the default duration is the phase rule's shortest, where some axis is at a limit."""
    theta0, thetaf, _ = gate_segment
    limits = axis_limits(params)
    comparison = compare_synchronisation(theta0, thetaf, params=params, samples=101)
    bounds = dict(vmax=[lim.vmax for lim in limits], amax=[lim.amax for lim in limits])
    assert comparison.tf == common_duration(theta0, thetaf, **bounds, strategy="phase")
    with pytest.raises(InfeasibleError):
        plan_axes(theta0, thetaf, **bounds, tf=comparison.tf * (1 - 1e-9), strategy="phase")


def test_study_time_has_the_least_acceleration(params):
    """Check on 30 seeded random robot moves: time synchronisation has every axis's least peak acceleration."""
    study = synchronisation_study(30, seed=5, params=params, samples=51)
    np.testing.assert_array_equal(study.lowest_fraction("peak_acceleration")[0], 1.0)
    assert np.all(study.ratio_quantile("peak_acceleration", 0.0) >= 1.0 - 1e-12)
    limits = axis_limits(params)
    for comparison in study.comparisons:
        assert np.all(comparison.peak_velocity <= np.array([lim.vmax for lim in limits]) * (1 + 1e-9)), comparison
        time = plan_axes(comparison.theta0, comparison.thetaf, tf=comparison.tf, vmax=[lim.vmax for lim in limits],
                         amax=[lim.amax for lim in limits])
        np.testing.assert_array_equal(comparison.peak_velocity[0], [p.peak_velocity for p in time])
    # Case A moves (every axis a triangle) are the ones time synchronisation makes straight
    straight = [c.shape_deviation[0] < 1e-9 for c in study.comparisons]
    case_a = [c.tf >= case_a_duration(c.theta0, c.thetaf, vmax=[lim.vmax for lim in limits]) for c in study.comparisons]
    assert straight == case_a


def test_peak_torque_does_not_depend_on_rounding_at_switches_and_ends():
    """Check a move's peak torques agree for tf one float apart (sampled inside the move, refined).

    Sampled at t = tf exactly, the end velocity is zero up to rounding and its Coulomb friction
    sign(qd) came and went by chance (a 5.6-point jump on the vertical axis of this move).
    """
    theta0 = np.array([2.54283068, 0.35692085, 0.23527116, -0.89075952])
    thetaf = np.array([-0.49641746, 0.1532379, 0.36949987, 2.98974072])
    tf = 4.298614575932126
    peaks = [compare_synchronisation(theta0, thetaf, duration, samples=201).peak_torque_pct
             for duration in (np.nextafter(tf, 0.0), tf, np.nextafter(tf, np.inf))]
    for other in peaks[1:]:
        np.testing.assert_allclose(other, peaks[0], rtol=0, atol=1e-6, err_msg=f"{theta0} -> {thetaf} in {tf} s")

"""Tests of the protocol study: the monitor model, the study's grid and statuses, the causes."""

import math

import numpy as np
import pytest

from optaccel import protocol
from optaccel.experiments import KINDS, TIE_PCT, axis_limits
from optaccel.parameters import AXES


def test_monitor_constant_torque_is_reported_exactly():
    """Check that a constant torque reads the same through any filter and poll."""
    time = np.arange(0, 1.0, 0.0005)
    torque = np.full_like(time, 42.0)
    assert protocol.monitor_peak(time, torque) == pytest.approx(42.0, abs=1e-9)
    assert protocol.monitor_peak(time, torque, filter_s=0.0, poll_s=0.0) == pytest.approx(42.0, abs=1e-12)


def test_monitor_without_filter_or_poll_is_the_instantaneous_peak():
    """Check that with no filter and no polling the monitor shows the true peak."""
    rng = np.random.default_rng(5)
    time = np.arange(0, 2.0, 0.0005)
    torque = rng.normal(0.0, 30.0, time.size)
    assert protocol.monitor_peak(time, torque, filter_s=0.0, poll_s=0.0) == np.max(np.abs(torque))


def test_monitor_filter_matches_first_order_step_response():
    """Check the display filter against 1 - exp(-t / tau) for a short pulse."""
    step = 1e-4
    time = np.arange(0, 0.5, step)
    width, tau = 0.02, 0.01
    torque = np.where((time >= 0.1) & (time < 0.1 + width), 100.0, 0.0)
    shown = protocol.monitor_peak(time, torque, filter_s=tau, poll_s=0.0)
    expected = 100.0 * (1.0 - math.exp(-width / tau))
    assert shown == pytest.approx(expected, rel=5e-3), (shown, expected)


def test_monitor_never_exceeds_the_true_peak():
    """Check on seeded random traces that filtering and polling only lower the peak."""
    rng = np.random.default_rng(11)
    time = np.arange(0, 1.0, 0.00025)
    for trial in range(50):
        torque = np.cumsum(rng.normal(0.0, 1.0, time.size))
        filter_s, poll_s = rng.uniform(0, 0.03), rng.uniform(0, 0.1)
        shown = protocol.monitor_peak(time, torque, filter_s=filter_s, poll_s=poll_s)
        assert shown <= np.max(np.abs(torque)) + 1e-9, (trial, filter_s, poll_s)


@pytest.mark.parametrize("bad", [dict(filter_s=-1.0), dict(poll_s=math.nan)])
def test_monitor_rejects_bad_settings(bad):
    """Check that negative or non-finite monitor settings are refused."""
    with pytest.raises(ValueError, match="filter_s and poll_s"):
        protocol.monitor_peak([0.0, 0.1], [1.0, 2.0], **bad)


@pytest.fixture(scope="module")
def small_study(params):
    return protocol.protocol_study(params, axes=("waist",), distance_fractions=(0.25,),
                                   duration_ratios=(1.1, 2.0))


def test_study_grid_and_statuses(small_study, params):
    """Check the grid of a small study and that each status follows from its peaks."""
    study = small_study
    lim = axis_limits(params)[AXES.index("waist")]
    for ratio in (1.1, 2.0):
        cases = study.select(duration_ratio=ratio)
        accel = [c.accel_ratio for c in cases]
        assert accel[0] == 1.0 and accel == sorted(accel), accel
        assert len(accel) in (protocol.ACCEL_STEPS, protocol.ACCEL_STEPS + 1), accel
        top = lim.amax / cases[0].optimal_acceleration
        assert accel[-1] == pytest.approx(top, rel=1e-12), (accel, top)
        smin = study.s_curve_min_accel_ratio[("waist", 0.25, ratio)]
        for case in cases:
            assert set(case.peak_torque_pct) == set(KINDS) | {"optimal_s", "bound"}
            assert set(case.monitor_peak_torque_pct) == set(KINDS) | {"optimal_s"}
            # the S curve exists exactly where its limit reaches its minimum
            assert math.isfinite(case.peak_torque_pct["s_curve"]) == (case.accel_ratio >= smin * (1 - 1e-9)), case
            # only the paper's comparators decide the claim
            others = [case.peak_torque_pct[k] for k in ("traditional_t", "s_curve")
                      if math.isfinite(case.peak_torque_pct[k])]
            assert case.holds == (min(others) - case.peak_torque_pct["optimal_t"] >= -TIE_PCT), case
        # the beyond-the-paper peaks do not depend on the comparators' limit
        for key in ("optimal_s", "bound"):
            values = {c.peak_torque_pct[key] for c in cases}
            assert len(values) == 1 or all(math.isnan(v) for v in values), (key, values)
        # at ratio 1 the traditional T is the optimal T: same torque to simulation rounding
        first = cases[0]
        assert first.peak_torque_pct["traditional_t"] == pytest.approx(first.peak_torque_pct["optimal_t"],
                                                                       abs=1e-6), first
        # a larger comparator acceleration never lowers the traditional T's peak here
        peaks = [c.peak_torque_pct["traditional_t"] for c in cases]
        assert all(b >= a - 1e-6 for a, b in zip(peaks, peaks[1:], strict=False)), peaks


def test_bound_is_below_every_profile_on_the_rigid_model(small_study, params):
    """Check the study's bound against each profile's rigid-body peak (the bound's own model), 1e-3 rel."""
    from optaccel.torque_limit import rigid_peak_torque_pct

    lim = axis_limits(params)
    column = AXES.index("waist")
    for case in small_study.cases:
        if case.accel_ratio != 1.0:
            continue
        start, end_value = protocol._stroke_move(params, "waist", case.distance_fraction)
        end = start.copy()
        end[column] = end_value
        bound = case.peak_torque_pct["bound"]
        assert 0.0 < bound, case
        for kind in ("optimal_t", "optimal_s"):
            if not math.isfinite(case.peak_torque_pct[kind]):
                continue
            profiles = protocol._profiles(kind, start, end, case.tf, lim, column, lim[column])
            rigid = rigid_peak_torque_pct(profiles, "waist", params)
            assert bound <= rigid * (1 + 1e-3), (kind, case.duration_ratio, bound, rigid)


def test_study_failures_and_threshold(small_study):
    """Check that failures, compared cases and the duration threshold agree with the cases."""
    study = small_study
    assert [id(c) for c in study.failures] == [id(c) for c in study.cases if c.holds is False]
    assert study.duration_threshold() == max((c.duration_ratio for c in study.failures), default=0.0)
    assert study.duration_threshold("vertical") == 0.0


def test_explain_failures_restores_with_pose_inertia(small_study, params):
    """Check that the inertia setting at the pose restores the ordering in the waist's failures."""
    causes = protocol.explain_failures(small_study, params, limit=2)
    assert causes, "the small waist study has failing cases"
    for cause in causes:
        assert cause.margin_pct["as simulated"] == pytest.approx(cause.case.margin_pct, abs=1e-9)
        assert 0.3 < cause.inertia_ratio < 1.0, cause.inertia_ratio
        assert "inertia setting at the pose" in cause.restored_by, cause.margin_pct


def test_study_rejects_bad_grids(params):
    """Check that empty or out-of-range grids are refused with the argument named."""
    with pytest.raises(ValueError, match="duration_ratios"):
        protocol.protocol_study(params, duration_ratios=(0.9,))
    with pytest.raises(ValueError, match="distance_fractions"):
        protocol.protocol_study(params, distance_fractions=())


def test_protocol_table_from_constants(params):
    """Check that the protocol table states the code's constants and the gate's computed spare time."""
    rows = {name: value for name, value, _ in protocol.protocol_table(params)}
    assert "0.1 s" in rows["S curve's jerk time"]
    assert "2.85 x" in rows["spare time per gate segment"]
    assert rows["via velocities"].endswith(" 0")
    assert "12.9 x the optimal |a|" in rows["Fig. 8's move"]
    assert '"shortest-time"' in rows["gate move's durations"]
    assert rows["protocol variants"] == ("jerk time x 0.5, x 1.5; comparators at 1.25, 2, 4 x the optimal |a| "
                                         "(clipped to amax); gate durations equal-spare, equal")

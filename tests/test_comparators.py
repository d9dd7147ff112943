# test_comparators.py - traditional T and S curves, cross-checked against Ruckig
"""The comparators of the same time and distance, against Ruckig.

Ruckig (second order: ``max_jerk = inf``, ``minimum_duration = tf``) is an
independent implementation of the traditional T curve: where it keeps the
acceleration limit, its profile and ours must agree to 1e-6 relative.
"""

import math

import numpy as np
import pytest
from conftest import random_moves, row
from ruckig import InputParameter, Result, Ruckig, Trajectory

import optaccel
from optaccel import InfeasibleError, Profile, feasible_durations, min_time, plan, s_curve, traditional_t


def ruckig_trajectory(move, jerk=math.inf, duration=None):
    inp = InputParameter(1)
    inp.current_position, inp.current_velocity = [move["theta0"]], [move["v0"]]
    inp.current_acceleration = [0.0]
    inp.target_position, inp.target_velocity = [move["thetaf"]], [move["vf"]]
    inp.target_acceleration = [0.0]
    inp.max_velocity, inp.max_acceleration, inp.max_jerk = [move["vmax"]], [move["amax"]], [jerk]
    if duration is not None:
        inp.minimum_duration = duration
    trajectory = Trajectory(1)
    assert Ruckig(1).calculate(inp, trajectory) == Result.Working, move
    return trajectory


def check_profile(profile, move, rtol=1e-9):
    """Boundary states and limits of any Profile, from its samples."""
    t = np.linspace(0.0, move["tf"], 401)
    pos, vel, acc = profile.sample(t)
    scale = abs(move["theta0"]) + abs(move["thetaf"]) + move["vmax"] * move["tf"]
    assert abs(pos[0] - move["theta0"]) <= rtol * scale and abs(pos[-1] - move["thetaf"]) <= rtol * scale, move
    assert abs(vel[0] - move["v0"]) <= rtol * move["vmax"] and abs(vel[-1] - move["vf"]) <= rtol * move["vmax"], move
    assert np.all(np.abs(vel) <= move["vmax"] * (1 + rtol)), move
    assert np.all(np.abs(acc) <= move["amax"] * (1 + rtol)), move
    assert profile.peak_velocity <= move["vmax"] * (1 + rtol)
    assert np.max(np.abs(vel)) <= profile.peak_velocity * (1 + rtol) + 1e-300
    assert profile.duration == move["tf"]


def comparator_cases(n, seed):
    move = random_moves(np.random.default_rng(seed), n)
    return [row(move, i) for i in range(n)]


def test_traditional_t_reference():
    """Check the rest-to-rest traditional T: vc = (a tf - sqrt(a^2 tf^2 - 4 a D))/2."""
    p = traditional_t(0.0, 1.0, 2.0, vmax=2.0, amax=4.0)
    vc = (8.0 - math.sqrt(64.0 - 16.0)) / 2.0
    np.testing.assert_allclose([p.vc, p.t1, p.t2, p.a_first, p.a_last],
                               [vc, vc / 4.0, 2.0 - vc / 4.0, 4.0, -4.0], rtol=1e-14)
    assert p.peak_acceleration == 4.0 and isinstance(p, Profile)


def test_traditional_t_equals_optimal_at_the_limit():
    """Check that when the optimal |a| is amax, the traditional T is the same profile."""
    move = dict(theta0=0.0, thetaf=1.0, tf=1.0, vmax=3.0, amax=4.0)  # triangle, a = 4 D / tf^2 = 4
    p, q = plan(**move), traditional_t(**move)
    np.testing.assert_allclose([q.t1, q.t2, q.vc, q.a_first], [p.t1, p.t2, p.vc, p.a], rtol=1e-12)


@pytest.mark.parametrize("move", comparator_cases(300, 11))
def test_traditional_t_against_ruckig(move):
    """Check the traditional T against Ruckig: duration, boundary, peak and samples to 1e-6."""
    try:
        ours = traditional_t(**move)
    except InfeasibleError:
        with pytest.raises(InfeasibleError):
            plan(**move)
        return
    check_profile(ours, move)
    assert ours.peak_acceleration == pytest.approx(move["amax"], rel=1e-12) or ours.vc == move["v0"] == move["vf"]
    theirs = ruckig_trajectory(move, duration=move["tf"])
    assert theirs.duration == pytest.approx(move["tf"], rel=1e-9)
    t = np.linspace(0.0, move["tf"], 201)
    theirs_samples = np.array([theirs.at_time(x) for x in t])[:, :, 0]
    peak = np.max(np.abs(theirs_samples[:, 2]))
    if peak < move["amax"] * (1 - 1e-9) and ours.a_first == ours.a_last != 0.0:
        # vc between v0 and vf: Ruckig may prefer one reduced ramp and a cruise at
        # vf; both are valid, ours keeps amax as the traditional curve does.
        return
    scale = abs(move["theta0"]) + abs(move["thetaf"]) + move["vmax"] * move["tf"]
    pos, vel, _acc = ours.sample(t)
    np.testing.assert_allclose(theirs_samples[:, 0], pos, rtol=0, atol=1e-6 * scale, err_msg=str(move))
    np.testing.assert_allclose(theirs_samples[:, 1], vel, rtol=0, atol=1e-6 * move["vmax"], err_msg=str(move))
    assert peak == pytest.approx(ours.peak_acceleration, rel=1e-6), move


@pytest.mark.parametrize("move", comparator_cases(300, 12))
def test_min_time_is_ruckig_time_optimal(move):
    """Check min_time against Ruckig's time-optimal second-order duration."""
    if move["theta0"] == move["thetaf"] and move["v0"] == move["vf"]:
        pytest.skip("already at the target state: Ruckig's duration is 0")
    args = {k: v for k, v in move.items() if k != "tf"}
    shortest = min_time(**args)
    assert shortest == pytest.approx(ruckig_trajectory(move).duration, rel=1e-9), move
    plan(tf=shortest, **args)  # feasible at the reported time
    with pytest.raises(InfeasibleError):
        plan(tf=shortest * (1 - 1e-6), **args)


@pytest.mark.parametrize("move", comparator_cases(40, 13))
def test_feasible_durations_against_a_dense_scan(move):
    """Check the feasible intervals against plan() on a dense grid of durations."""
    args = {k: v for k, v in move.items() if k != "tf"}
    intervals = feasible_durations(**args)
    first = intervals[0][0] if intervals[0][0] > 0 else 1.0  # 0: the null move
    grid = np.geomspace(first / 3, max(intervals[-1][0], first) * 3, 2000)
    for t in grid:
        inside = any(lo <= t <= hi for lo, hi in intervals)
        near = any(abs(t - e) <= 1e-9 * t for lo, hi in intervals for e in (lo, hi))
        try:
            plan(tf=t, **args)
            feasible = True
        except InfeasibleError:
            feasible = False
        assert feasible == inside or near, (move, t, intervals)


def test_s_curve_reference_and_interface():
    """Check the S curve's duration, boundary states, limits and peaks."""
    move = dict(theta0=0.0, thetaf=1.0, tf=2.0, vmax=2.0, amax=4.0, v0=0.0, vf=0.0)
    s = s_curve(jmax=50.0, **move)
    check_profile(s, move)
    assert isinstance(s, Profile) and s.peak_jerk == 50.0
    assert sum(s.phase_durations) == pytest.approx(2.0, rel=1e-12)
    # the S curve of the same time needs more acceleration than the optimal T
    assert s.peak_acceleration > plan(**move).peak_acceleration


@pytest.mark.parametrize("move", comparator_cases(200, 14))
def test_s_curve_random(move):
    """Check random S curves: duration tf, boundary states, limits, Ruckig's own samples."""
    jmax = 10 * move["amax"] ** 2 / move["vmax"]
    try:
        s = s_curve(jmax=jmax, **move)
    except InfeasibleError as exc:
        assert exc.min_time > move["tf"] or exc.next_time > move["tf"], move
        return
    check_profile(s, move, rtol=1e-8)
    theirs = ruckig_trajectory(move, jerk=jmax, duration=move["tf"])
    t = np.linspace(0.0, move["tf"], 101)
    ref = np.array([theirs.at_time(x) for x in t])[:, :, 0]
    pos, vel, _acc = s.sample(t)
    scale = abs(move["theta0"]) + abs(move["thetaf"]) + move["vmax"] * move["tf"]
    np.testing.assert_allclose(pos, ref[:, 0], rtol=0, atol=1e-9 * scale, err_msg=str(move))
    np.testing.assert_allclose(vel, ref[:, 1], rtol=0, atol=1e-9 * move["vmax"], err_msg=str(move))


def test_s_curve_invalid_and_infeasible():
    """Check the S curve's errors: a bad jerk limit, a duration that is too short."""
    with pytest.raises(ValueError, match="jmax"):
        s_curve(0.0, 1.0, 2.0, vmax=2.0, amax=4.0, jmax=-1.0)
    with pytest.raises(InfeasibleError, match="at least") as info:
        s_curve(0.0, 1.0, 1.0, vmax=2.0, amax=4.0, jmax=1.0)
    assert info.value.min_time > 1.0


def test_time_optimal_s_curve():
    """Check the fastest S curve: its duration is Ruckig's, and nothing shorter is feasible."""
    move = dict(theta0=0.0, thetaf=1.0, vmax=2.0, amax=4.0, v0=0.0, vf=0.0)
    fastest = optaccel.time_optimal_s_curve(jmax=50.0, **move)
    check_profile(fastest, move | {"tf": fastest.tf})
    assert fastest.tf == pytest.approx(ruckig_trajectory(move | {"tf": 0}, jerk=50.0).duration, rel=1e-12)
    with pytest.raises(InfeasibleError):
        s_curve(tf=fastest.tf * (1 - 1e-6), jmax=50.0, **move)
    # the jerk limit costs time over the second-order optimum
    assert fastest.tf > min_time(**move)

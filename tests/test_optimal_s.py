# test_optimal_s.py - the jerk-limited minimum-acceleration S curve against hand values, Ruckig and an LP
"""plan_s: reference values, the LP oracle, Ruckig's boundary and seeded invariants.

Three independent routes to the same minimum: the closed form (rest to
rest), a bisection with Ruckig on the acceleration limit (the route of the
boundary-velocity case, run here on rest-to-rest moves too) and
:func:`optaccel.optimal_s.lp_min_peak_acceleration_jerk`, a linear program
over piecewise-constant jerk whose minimum is never below the true one.
"""

import math

import numpy as np
import pytest
from conftest import random_moves, row

from optaccel import InfeasibleError, plan, plan_s, s_curve, time_optimal_s_curve
from optaccel.optimal_s import PEAK_RTOL, _search, lp_min_peak_acceleration_jerk

#: Hand-worked rest-to-rest cases, one per shape: (move, peak, phase durations, cruise velocity).
SQRT5, SQRT161 = math.sqrt(5.0), math.sqrt(161.0)
BETA_A = (1.0 - 2.0 / SQRT5) / 2.0  # beta (1 - beta) = 8 h / (jmax T^3) = 1/20
TA_B = 0.75  # alpha = 1 - h / (vmax T) = 3/8; kappa = vmax / (jmax Ta^2) = 16/225
TJ_B = TA_B * (1.0 - SQRT161 / 15.0) / 2.0
REFERENCE = {
    "plateau, no cruise": (dict(theta0=0.0, thetaf=1.0, tf=2.0, vmax=10.0, amax=10.0, jmax=20.0),
                           10.0 - 4.0 * SQRT5, (BETA_A, 1.0 - 2.0 * BETA_A, BETA_A, 0.0) * 2, 1.0),
    "plateau, cruise": (dict(theta0=0.0, thetaf=1.0, tf=2.0, vmax=0.8, amax=10.0, jmax=20.0),
                        32.0 / (15.0 + SQRT161), (TJ_B, TA_B - 2.0 * TJ_B, TJ_B, 0.5) * 2, 0.8),
    # T = (32 h / jmax)^(1/3) = 2: four jerk phases of T/4, peak jmax T / 4
    "triangle, no cruise": (dict(theta0=0.0, thetaf=1.0, tf=2.0, vmax=10.0, amax=10.0, jmax=4.0),
                            2.0, (0.5, 0.0, 0.5, 0.0) * 2, 1.0),
    # kappa = 1/4 with a cruise: Ta = 2 sqrt(vmax/jmax) = 1, T = h/vmax + Ta = 3, peak sqrt(vmax jmax)
    "triangle, cruise": (dict(theta0=0.0, thetaf=-2.0, tf=3.0, vmax=1.0, amax=10.0, jmax=4.0),
                         2.0, (0.5, 0.0, 0.5, 1.0) * 2, -1.0),
    "null move": (dict(theta0=0.5, thetaf=0.5, tf=1.0, vmax=1.0, amax=1.0, jmax=1.0),
                  0.0, (0.0, 0.0, 0.0, 1.0) * 2, 0.0),
}


def end_state(profile):
    """Position, velocity and acceleration after integrating the phases' jerks from the start."""
    p, v, a = profile.theta0, profile.v0, 0.0
    for dt, j in zip(profile.phase_durations, profile.phase_jerks, strict=True):
        p += dt * (v + dt * (a / 2.0 + j * dt / 6.0))
        v += dt * (a + j * dt / 2.0)
        a += j * dt
    return p, v, a


@pytest.mark.parametrize("shape", REFERENCE)
def test_reference_values(shape):
    """Check each rest-to-rest shape against its value worked by hand."""
    move, peak, durations, cruise = REFERENCE[shape]
    profile = plan_s(**move)
    np.testing.assert_allclose(profile.phase_durations, durations[:7], rtol=1e-13, atol=1e-15, err_msg=shape)
    assert profile.peak_acceleration == pytest.approx(peak, rel=1e-13, abs=1e-300), shape
    assert profile.sample(move["tf"] / 2.0)[1] == pytest.approx(cruise, rel=1e-13), shape
    jerks = np.abs([j for j, dt in zip(profile.phase_jerks, profile.phase_durations, strict=True) if dt > 0])
    np.testing.assert_allclose(jerks[jerks > 0], move["jmax"], rtol=1e-13, err_msg=shape)
    np.testing.assert_allclose(end_state(profile), (move["thetaf"], 0.0, 0.0), atol=1e-14, err_msg=shape)


def test_lower_than_ruckig_minimum_duration():
    """Check that Ruckig's S curve of the same duration uses more acceleration than plan_s."""
    move = REFERENCE["plateau, no cruise"][0]
    ours, ruckig = plan_s(**move), s_curve(**move)
    assert ruckig.peak_acceleration > 3.0 * ours.peak_acceleration, (ruckig.peak_acceleration, ours)


@pytest.mark.parametrize("move, limit", [
    (dict(theta0=0.0, thetaf=1.0, tf=1.0, vmax=1.0, amax=10.0, jmax=20.0), "velocity"),
    (dict(theta0=0.0, thetaf=1.0, tf=1.9, vmax=10.0, amax=10.0, jmax=4.0), "jerk"),
    (dict(theta0=0.0, thetaf=1.0, tf=2.9, vmax=1.0, amax=10.0, jmax=1.0), "jerk"),
    (dict(theta0=0.0, thetaf=1.0, tf=2.0, vmax=10.0, amax=1.0, jmax=20.0), "acceleration"),
    (dict(theta0=0.0, thetaf=2.5, tf=1.0, vmax=2.0, amax=10.0, jmax=20.0, v0=1.5, vf=1.9), "velocity"),
    (dict(theta0=0.0, thetaf=1.0, tf=1.0, vmax=2.0, amax=10.0, jmax=20.0, v0=1.5, vf=1.9), "jerk"),
    (dict(theta0=0.0, thetaf=1.0, tf=0.5, vmax=10.0, amax=10.0, jmax=5.0, v0=1.0, vf=-1.0), "jerk"),
    (dict(theta0=0.0, thetaf=1.0, tf=1.0, vmax=10.0, amax=1.0, jmax=100.0, v0=0.0, vf=1.0), "acceleration"),
])
def test_infeasible(move, limit):
    """Check the limit named, and that min_time and next_time are Ruckig's and are feasible."""
    with pytest.raises(InfeasibleError) as info:
        plan_s(**move)
    error = info.value
    assert error.limit == limit, (move, str(error))
    shortest = time_optimal_s_curve(**{k: v for k, v in move.items() if k != "tf"}).tf
    assert error.min_time == pytest.approx(shortest, rel=1e-12), move
    assert error.next_time >= move["tf"] and error.next_time >= error.min_time, move
    for tf in (error.min_time, error.next_time):
        assert plan_s(**(move | dict(tf=tf))).duration == tf, move


@pytest.mark.parametrize("bad", [dict(tf=0.0), dict(tf=math.nan), dict(vmax=-1.0), dict(amax="x"),
                                 dict(v0=3.0), dict(theta0=math.inf), dict(tf=1e-320)])
def test_validation_as_plan(bad):
    """Check that invalid moves give plan's one-line ValueError, word for word."""
    move = dict(theta0=0.0, thetaf=1.0, tf=2.0, vmax=2.0, amax=4.0) | bad
    with pytest.raises(ValueError) as theirs:
        plan(**move)
    with pytest.raises(ValueError, match=None) as ours:
        plan_s(**move, jmax=10.0)
    assert str(ours.value) == str(theirs.value) and not isinstance(ours.value, InfeasibleError)


@pytest.mark.parametrize("jmax, message", [(0.0, "jmax must be > 0"), (math.inf, "jmax must be finite"),
                                           ("fast", "jmax must be a real number")])
def test_validation_of_jmax(jmax, message):
    """Check the jerk limit's one-line errors."""
    with pytest.raises(ValueError, match=message):
        plan_s(0.0, 1.0, 2.0, vmax=2.0, amax=4.0, jmax=jmax)


def jerk_moves(seed, n):
    """random_moves with a jerk limit that reaches amax in 0.01 s to 1 s."""
    rng = np.random.default_rng(seed)
    move = random_moves(rng, n)
    move["jmax"] = move["amax"] / 10.0 ** rng.uniform(-2.0, 0.0, n)
    return move


def test_closed_form_against_bisection():
    """Check the closed form against the Ruckig bisection on 1000 seeded rest-to-rest moves."""
    move = jerk_moves(3, 1000)
    move["v0"][:] = move["vf"][:] = 0.0
    compared = 0
    for i in range(1000):
        m = row(move, i)
        try:
            ours = plan_s(**m)
        except InfeasibleError as exc:
            with pytest.raises(InfeasibleError):
                _search(*(m[k] for k in ("theta0", "thetaf", "tf", "vmax", "amax", "jmax", "v0", "vf")))
            assert exc.limit in ("velocity", "jerk", "acceleration"), m
            continue
        search = _search(*(m[k] for k in ("theta0", "thetaf", "tf", "vmax", "amax", "jmax", "v0", "vf")))
        # the bisection's width, plus Ruckig's duration tolerance where the
        # duration depends on the limit to second order (acceleration triangle)
        assert search.peak_acceleration == pytest.approx(ours.peak_acceleration, rel=2e-6, abs=1e-300), m
        if ours.phase_durations[1] > 1e-3 * ours.tf:  # a plateau: first-order dependence
            assert search.peak_acceleration == pytest.approx(ours.peak_acceleration, rel=3 * PEAK_RTOL), m
        compared += 1
    assert compared > 500


@pytest.mark.parametrize("length, time", [(1e-80, 1e-30), (1e60, 1e40), (1e-3, 1e3)])
def test_scale_invariance(length, time):
    """Check that 40 seeded moves in other units give the same profile, scaled (Ruckig's tolerances are absolute)."""
    move = jerk_moves(5, 40)
    units = dict(theta0=length, thetaf=length, tf=time, vmax=length / time, amax=length / time ** 2,
                 jmax=length / time ** 3, v0=length / time, vf=length / time)
    for i in range(40):
        m = row(move, i)
        try:
            reference = plan_s(**m)
        except InfeasibleError as exc:
            with pytest.raises(InfeasibleError) as scaled:
                plan_s(**{k: v * units[k] for k, v in m.items()})
            assert scaled.value.limit == exc.limit and scaled.value.min_time == pytest.approx(
                exc.min_time * time, rel=1e-9), (m, str(scaled.value))
            continue
        scaled = plan_s(**{k: v * units[k] for k, v in m.items()})
        assert scaled.peak_acceleration == pytest.approx(reference.peak_acceleration * length / time ** 2,
                                                         rel=2e-6, abs=1e-300), m
        np.testing.assert_allclose(np.array(scaled.phase_durations) / time, reference.phase_durations,
                                   rtol=1e-5, atol=1e-9 * m["tf"], err_msg=str(m))


#: Moves where the LP's grid resolves the jerk phases (jerk time 5-25 % of tf) and the
#: boundary velocities leave room for its velocity margin.
LP_MOVES = [
    dict(theta0=0.0, thetaf=1.0, tf=2.0, vmax=10.0, amax=10.0, jmax=20.0),
    dict(theta0=0.0, thetaf=1.0, tf=2.0, vmax=0.8, amax=10.0, jmax=20.0),
    dict(theta0=0.3, thetaf=-0.4, tf=1.5, vmax=1.0, amax=5.0, jmax=15.0),
    dict(theta0=0.0, thetaf=1.0, tf=2.0, vmax=1.0, amax=10.0, jmax=10.0, v0=0.4, vf=-0.2),
    dict(theta0=0.0, thetaf=0.5, tf=1.0, vmax=1.0, amax=10.0, jmax=30.0, v0=0.6, vf=0.6),
    dict(theta0=1.0, thetaf=0.2, tf=2.5, vmax=0.6, amax=10.0, jmax=8.0, v0=0.3, vf=-0.5),
]


@pytest.mark.parametrize("move", LP_MOVES)
def test_against_linear_program(move):
    """Check plan_s against the LP: never below it, and the gap shrinks as the grid refines.

    Grids of 50, 100, 200 and 400 intervals are nested, so the LP's minimum
    cannot rise with N; it must stay above plan_s's peak (up to the
    solver's 1e-7) and come within 1e-3 of it at N = 400, a quarter or
    less of its gap at N = 50 (measured: 6e-5 to 2.4e-4 at N = 400, 2e-3 to
    1.5e-2 at N = 50).
    """
    peak = plan_s(**move).peak_acceleration
    lp = np.array([lp_min_peak_acceleration_jerk(**move, intervals=n) for n in (50, 100, 200, 400)])
    gap = lp / peak - 1.0
    assert np.all(gap >= -1e-7), (move, peak, gap)
    assert np.all(np.diff(lp) <= 1e-9 * peak), (move, peak, gap)
    assert gap[-1] <= 1e-3 and gap[-1] <= gap[0] / 4.0, (move, peak, gap)


def test_linear_program_reference():
    """Check the LP on a move whose grid holds the optimum exactly: a triangle of N/4 jerk intervals."""
    move = REFERENCE["triangle, no cruise"][0]
    assert lp_min_peak_acceleration_jerk(**move, intervals=40) == pytest.approx(2.0, rel=1e-7)
    assert lp_min_peak_acceleration_jerk(**(move | dict(tf=1.9)), intervals=40) == math.inf


def test_invariants_at_volume(cases):
    """Check 10 000 seeded moves: boundary states, limits, duration, optimality bounds.

    Every feasible profile must end at thetaf, vf and zero acceleration
    (its jerk integrated from the start, and sampled), keep every limit,
    last tf, have a peak no smaller than the paper's minimum without a
    jerk limit, and be on Ruckig's boundary: no profile of duration tf
    exists under the acceleration limit peak * (1 - 1e-6).  Every
    infeasible move must name a limit and a next feasible time from tf on.
    """
    n = max(10_000, cases // 20)
    move = jerk_moves(17, n)
    feasible = 0
    for i in range(n):
        m = row(move, i)
        try:
            profile = plan_s(**m)
        except InfeasibleError as exc:
            assert exc.limit in ("velocity", "jerk", "acceleration") and exc.next_time >= m["tf"], m
            if i % 20 == 0:
                assert plan_s(**(m | dict(tf=exc.next_time))).duration == exc.next_time, m
            continue
        feasible += 1
        tf, rtol = m["tf"], 1e-9
        scale = abs(m["theta0"]) + abs(m["thetaf"]) + m["vmax"] * tf
        assert profile.duration == tf and abs(sum(profile.phase_durations) - tf) <= rtol * tf, m
        tolerance = np.array([rtol * scale, rtol * m["vmax"], rtol * m["amax"]])
        # Ruckig's phases may end up to 1e-9 tf away from tf: sampled at tf, the
        # end state is off by at most the rates times that gap
        offset = abs(sum(profile.phase_durations) - tf) * np.array([m["vmax"], m["amax"], m["jmax"]])
        sampled = profile.sample([0.0, tf])
        for state, expected, slack in ((end_state(profile), (m["thetaf"], m["vf"], 0.0), 0.0),
                                       ([x[-1] for x in sampled], (m["thetaf"], m["vf"], 0.0), offset),
                                       ([x[0] for x in sampled], (m["theta0"], m["v0"], 0.0), 0.0)):
            error = np.abs(np.subtract(state, expected))
            assert np.all(error <= tolerance + slack), (m, state, expected)
        velocity = profile.sample(np.linspace(0.0, tf, 101))[1]
        assert np.max(np.abs(velocity)) <= m["vmax"] * (1 + rtol) and profile.peak_velocity <= m["vmax"] * (1 + rtol), m
        assert profile.peak_acceleration <= m["amax"] * (1 + rtol) and profile.peak_jerk <= m["jmax"] * (1 + rtol), m
        paper = plan(**{k: v for k, v in m.items() if k != "jmax"})  # feasible: a jerk limit only removes profiles
        assert profile.peak_acceleration >= abs(paper.a) * (1 - 1e-12), m
        if profile.peak_acceleration > 0.0:
            with pytest.raises(InfeasibleError):
                s_curve(**(m | dict(amax=profile.peak_acceleration * (1 - 1e-6))))
        if m["v0"] == m["vf"] == 0.0 and profile.peak_acceleration > 0.0:
            shortest = time_optimal_s_curve(**{k: v for k, v in m.items() if k != "tf"}
                                            | dict(amax=profile.peak_acceleration)).tf
            assert shortest == pytest.approx(tf, rel=1e-9), m
    assert feasible > n // 3


# The optimal S curve in the experiments, beside the paper's profiles (Figs. 8, 10-12)

#: Simulated peak torque % of the optimal S on each figure's axis, as first computed
#: (the paper's profiles reproduce 110.5 / 80.3 / 16.0, 99.7 / 94.7 / 13.8,
#: 119.1 / 56.8 / 16.2 and 151.9 / 103.5 / 51.5).
BEYOND_PEAKS = {"fig8": 16.130, "fig10": 13.883, "fig11": 16.272, "fig12": 51.636}


@pytest.fixture(scope="module")
def beyond(params):
    from optaccel import experiments

    return (experiments.single_axis(params, kinds=experiments.BEYOND_KINDS),
            experiments.gate_move(params, kinds=experiments.BEYOND_KINDS))


def test_plan_profile_optimal_s(params):
    """Check that the experiments' optimal S is plan_s with the S curve's jerk limit."""
    from optaccel import experiments

    limits = experiments.axis_limits(params)[1]
    assert experiments.plan_profile("optimal_s", 0.1, 0.3, 2.5, limits) == plan_s(
        0.1, 0.3, 2.5, vmax=limits.vmax, amax=limits.amax, jmax=limits.amax / experiments.JERK_TIME_S)
    with pytest.raises(ValueError, match="optimal_s"):
        experiments.plan_profile("optimal", 0.1, 0.3, 2.5, limits)
    for kinds in (("optimal",), (), ("optimal_s", "optimal_s")):
        with pytest.raises(ValueError, match="kinds"):
            experiments.single_axis(params, kinds=kinds)


def test_beyond_peaks(params, beyond):
    """Check the optimal S's simulated peaks per figure, its jerk bound and its boundary states."""
    from optaccel import experiments

    single, gate = beyond
    peaks = experiments.beyond_peaks(params, single=single, gate=gate)
    assert set(peaks) == set(BEYOND_PEAKS)
    for name, value in BEYOND_PEAKS.items():
        assert peaks[name]["optimal_s"] == pytest.approx(value, abs=1e-3), (name, peaks)
    for experiment in (single, gate):
        assert set(experiment.moves) == {"optimal_s"}
        for m in experiments.metrics(experiment, params):
            limits = experiments.axis_limits(params)[experiments.AXES.index(m.axis)]
            assert m.kind == "optimal_s" and m.peak_jerk == pytest.approx(limits.jmax, rel=1e-12), m
            assert all(math.isfinite(x) for x in (m.rms_torque_pct, m.energy_j, m.peak_tracking_error)), m
    starts = np.concatenate([[0.0], np.cumsum(gate.durations_s)])
    for k, profile in enumerate(gate.moves["optimal_s"].joint_profiles):
        position, velocity, acceleration = profile.sample(starts)
        np.testing.assert_allclose(position, gate.joint_points[:, k], atol=1e-9, err_msg=str(k))
        np.testing.assert_allclose(velocity, 0.0, atol=1e-12, err_msg=str(k))
        np.testing.assert_allclose(acceleration, 0.0, atol=1e-9, err_msg=str(k))


def test_optimal_s_figure(params):
    """Check the figure builds headless: three panels, a curve per kind, the switch inset."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from optaccel import experiments, figures

    experiment = experiments.single_axis(params, kinds=("optimal_t", "optimal_s"))
    fig = figures.optimal_s_comparison(experiment)
    try:
        panels = fig.axes
        assert len(panels) == 3 and len(panels[1].child_axes) == 1, panels  # and the inset
        labels = [line.get_label() for line in panels[0].get_lines()]
        assert labels == [figures.STYLE[kind]["label"] for kind in ("optimal_t", "optimal_s")], labels
        ramp = experiment.moves["optimal_s"].joint_profiles[experiments.AXES.index("horizontal")].phase_durations[0]
        title = panels[1].child_axes[0].get_title()
        assert f"{1e3 * ramp:.1f} ms" in title, title
    finally:
        plt.close(fig)

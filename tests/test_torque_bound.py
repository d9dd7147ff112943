# test_torque_bound.py - the minimum achievable peak torque: closed forms, convergence, seeded bounds
"""The lowest peak torque of :mod:`optaccel.torque_bound`.

Reference values: constant inertia and load give the asymmetric triangle
(accelerating at ``a1``, braking at ``a2 = a1 + 2k/J``, ``1/a1 + 1/a2 =
tf^2 / (2h)``); pure inertia gives the paper's triangle, or eq. 15 when
``vmax`` binds.  Independent implementations: the returned motion's
torque, evaluated by sampling, and the rigid-body model of
:func:`optaccel.dynamics.inverse_dynamics` along the path.  Seeded moves:
the bound lies under the peak of every paper profile of the same move.
"""

import math

import numpy as np
import pytest
from scipy.optimize import brentq

from optaccel import min_peak_torque, min_peak_torque_path, plan, s_curve, traditional_t
from optaccel.dynamics import inverse_dynamics
from optaccel.parameters import AXES
from optaccel.profiles import Profile
from optaccel.torque_bound import _PathModel

#: Relative distance of the bound (grid of GRID_POINTS) from the continuous infimum, measured below.
GRID_RTOL = 5e-3


def torque_of(profile, inertia, load, samples=20_001):
    """Peak |inertia(q) q'' + load(q, q')| of a profile, sampled on the open interval."""
    t = (np.arange(samples) + 0.5) * (profile.duration / samples)
    q, qd, qdd = profile.sample(t)
    return float(np.max(np.abs(inertia(q) * qdd + load(q, qd))))


def asymmetric_triangle(inertia, load, height, tf):
    """The closed form of the issue: constant inertia J and load k."""
    shift = 2.0 * load / inertia
    lowest = max(0.0, -shift) * (1.0 + 1e-12) + 1e-12
    a1 = brentq(lambda a: 1.0 / a + 1.0 / (a + shift) - tf ** 2 / (2.0 * height), lowest, 1e12)
    return inertia * a1 + load


@pytest.mark.parametrize("inertia, load, height, tf", [
    (2.0, 3.0, 1.0, 1.0), (0.5, -0.2, 0.3, 2.0), (1.0, 0.0, 2.0, 1.5), (4.0, 10.0, 0.1, 0.4)])
def test_constant_inertia_and_load_give_the_asymmetric_triangle(inertia, load, height, tf):
    """Check peak = J a1 + k of the closed form, and the motion's phases a1 then -a2."""
    bound = min_peak_torque(0.0, height, tf, inertia=inertia, load=load)
    expected = asymmetric_triangle(inertia, load, height, tf)
    assert bound.peak == pytest.approx(expected, rel=1e-4), (inertia, load, height, tf)
    a1 = (expected - load) / inertia
    a2 = a1 + 2.0 * load / inertia
    accelerations = bound.profile.phase_accelerations
    assert accelerations[0] == pytest.approx(a1, rel=1e-4)
    assert accelerations[-1] == pytest.approx(-a2, rel=1e-4)


def test_pure_inertia_is_the_paper_triangle_or_eq15():
    """Check pure inertia: 4 J h / tf^2 (the triangle); with vmax binding, J a of eq. 15 (plan)."""
    bound = min_peak_torque(0.2, 1.4, 2.0, inertia=3.0)
    # the switch from accelerating to braking falls inside one grid interval: 1e-4
    assert bound.peak == pytest.approx(3.0 * 4.0 * 1.2 / 2.0 ** 2, rel=1e-4)
    vmax = 0.8
    profile = plan(0.2, 1.4, 2.0, vmax=vmax, amax=100.0)
    assert profile.case == "trapezoid"
    bound = min_peak_torque(0.2, 1.4, 2.0, inertia=3.0, vmax=vmax)
    assert bound.peak == pytest.approx(3.0 * profile.a, rel=1e-4)
    assert bound.profile.peak_velocity <= vmax * (1.0 + 1e-9)


def test_boundary_velocities_pure_inertia_match_plan():
    """Check non-zero v0, vf toward the goal: the bound is J times plan's minimum acceleration."""
    profile = plan(0.0, 2.0, 1.5, vmax=100.0, amax=100.0, v0=0.5, vf=1.0)
    bound = min_peak_torque(0.0, 2.0, 1.5, inertia=2.0, v0=0.5, vf=1.0)
    assert bound.peak == pytest.approx(2.0 * abs(profile.a), rel=1e-4)
    position, velocity, _ = bound.profile.sample(np.array([0.0, 1.5]))
    np.testing.assert_allclose(position, [0.0, 2.0], atol=1e-12)
    np.testing.assert_allclose(velocity, [0.5, 1.0], rtol=1e-6)


def test_grid_convergence():
    """Check the bound converges (first order, from above) as the grid refines."""
    inertia = lambda q: 1.0 + q  # noqa: E731
    load = lambda q, qd: 2.0 * q + 0.5 * qd ** 2 + 0.3 * qd  # noqa: E731
    peaks = [min_peak_torque(0.0, 1.0, 1.0, inertia=inertia, load=load, grid_points=n).peak
             for n in (100, 200, 400, 800, 1600)]
    steps = np.abs(np.diff(peaks))
    assert np.all(np.diff(peaks) < 0.0), peaks
    assert np.all(steps[1:] < 0.7 * steps[:-1]), peaks
    # the default grid (400) is within GRID_RTOL of the Richardson limit 2 p_1600 - p_800
    limit = 2.0 * peaks[-1] - peaks[-2]
    assert peaks[2] == pytest.approx(limit, rel=GRID_RTOL), peaks


def test_profile_attains_the_bound_and_meets_the_move():
    """Check the returned motion: Profile interface, boundary states, tf, its own peak = peak."""
    inertia = lambda q: 1.0 + 0.5 * np.sin(q)  # noqa: E731
    load = lambda q, qd: 3.0 * np.cos(q) + 0.4 * qd + 0.2 * np.sign(qd)  # noqa: E731
    bound = min_peak_torque(0.3, 1.8, 1.2, inertia=inertia, load=load, v0=0.2, vf=0.1)
    profile = bound.profile
    assert isinstance(profile, Profile)
    assert profile.duration == 1.2
    position, velocity, _ = profile.sample(np.array([0.0, 1.2]))
    np.testing.assert_allclose(position, [0.3, 1.8], atol=1e-12)
    np.testing.assert_allclose(velocity, [0.2, 0.1], rtol=1e-6)
    assert torque_of(profile, inertia, load) == pytest.approx(bound.peak, rel=2e-3)
    with pytest.raises(ValueError, match="sample times"):
        profile.sample(1.3)
    with pytest.raises(ValueError, match="sample times"):
        profile.sample(-0.1)


def test_bound_is_below_every_paper_profile_on_seeded_moves():
    """Check bound <= peak of plan, traditional_t, s_curve of the same move; the motion meets the move."""
    rng = np.random.default_rng(11)
    for index in range(16):
        height = rng.uniform(0.2, 2.0) * rng.choice([-1.0, 1.0])
        tf = rng.uniform(0.5, 3.0)
        mean = height / tf
        v0, vf = (0.0, 0.0) if index % 2 == 0 else tuple(rng.uniform(0.0, 0.5, 2) * mean)
        j0, j1 = rng.uniform(0.5, 2.0, 2)
        gravity, viscous, coulomb = rng.uniform(-2.0, 2.0), rng.uniform(0.0, 1.0), rng.uniform(0.0, 0.5)
        inertia = lambda q, j0=j0, j1=j1: j0 + j1 * np.sin(q) ** 2  # noqa: E731
        load = (lambda q, qd, g=gravity, c=viscous, k=coulomb:  # noqa: E731
                g * np.cos(q) + c * qd + k * np.sign(qd))
        vmax = 3.0 * abs(mean)
        amax = 20.0 * abs(height) / tf ** 2
        move = dict(vmax=vmax, amax=amax, v0=v0, vf=vf)
        case = dict(height=height, tf=tf, v0=v0, vf=vf, j0=j0, j1=j1, gravity=gravity, viscous=viscous,
                    coulomb=coulomb)
        bound = min_peak_torque(0.0, height, tf, inertia=inertia, load=load, vmax=vmax, v0=v0, vf=vf)
        for profile in (plan(0.0, height, tf, **move), traditional_t(0.0, height, tf, **move),
                        s_curve(0.0, height, tf, jmax=10.0 * amax / tf, **move)):
            assert bound.peak <= torque_of(profile, inertia, load) * (1.0 + 1e-9), (case, profile)
        motion = bound.profile
        assert torque_of(motion, inertia, load) == pytest.approx(bound.peak, rel=2e-3), case
        assert motion.peak_velocity <= vmax * (1.0 + 1e-9), case
        assert motion.duration == tf, case
        position, velocity, _ = motion.sample(np.array([0.0, tf]))
        np.testing.assert_allclose(position, [0.0, height], atol=1e-12, err_msg=str(case))
        np.testing.assert_allclose(velocity, [v0, vf], atol=1e-9 * abs(mean), rtol=1e-6, err_msg=str(case))


def test_lift_and_descent_under_gravity_have_the_same_bound():
    """Check J = 1, k = 5, h = 1, tf = 1: peak 2 + sqrt(29) up and down (time reversal)."""
    expected = 2.0 + math.sqrt(29.0)
    up = min_peak_torque(0.0, 1.0, 1.0, inertia=1.0, load=5.0)
    down = min_peak_torque(1.0, 0.0, 1.0, inertia=1.0, load=5.0)
    assert up.peak == pytest.approx(expected, rel=1e-4)
    assert down.peak == pytest.approx(expected, rel=1e-4)
    assert asymmetric_triangle(1.0, 5.0, 1.0, 1.0) == pytest.approx(expected, rel=1e-12)
    # lifting accelerates gently and brakes hard; lowering the reverse
    assert up.profile.phase_accelerations[0] < -up.profile.phase_accelerations[-1]
    assert -down.profile.phase_accelerations[0] > down.profile.phase_accelerations[-1]


@pytest.mark.parametrize("kwargs, message", [
    (dict(v0=-0.5), "reverse"),
    (dict(vf=-0.1), "reverse"),
    (dict(vmax=0.5), "too short"),
    (dict(v0=2.0, vmax=1.5), "vmax"),
    (dict(inertia=-1.0), "inertia"),
    (dict(tf=0.0), "tf"),
    (dict(grid_points=2), "grid_points"),
])
def test_refusals(kwargs, message):
    """Check one-line ValueErrors: reversals, vmax too low, bad inertia, tf, grid."""
    arguments = dict(theta0=0.0, thetaf=1.0, tf=1.0, inertia=1.0) | kwargs
    with pytest.raises(ValueError, match=message):
        min_peak_torque(arguments.pop("theta0"), arguments.pop("thetaf"), arguments.pop("tf"), **arguments)


def test_arriving_early_at_the_slowest_is_refused():
    """Check a fast start into a short move (braking is what costs torque) is refused."""
    with pytest.raises(ValueError, match="passes thetaf"):
        min_peak_torque(0.0, 0.1, 5.0, inertia=1.0, v0=2.0, vf=0.0)


def test_path_model_matches_inverse_dynamics(params):
    """Check the path model's affine pieces reproduce inverse_dynamics at random states."""
    rng = np.random.default_rng(3)
    start = np.array([0.1, 0.2, 0.3, -0.2])
    end = np.array([1.2, 0.29, 0.41, 0.5])
    grid = 50
    model = _PathModel(params, start, end, grid, range(4))
    rated = np.array([a.motor.rated_torque_nm for a in params.axes])
    for _ in range(200):
        j = int(rng.integers(0, 2 * grid + 1))
        b = rng.uniform(1e-4, 4.0)
        a = rng.normal(0.0, 5.0)
        s = j / (2 * grid)
        delta = end - start
        tau = inverse_dynamics(params, start + s * delta, delta * math.sqrt(b), delta * a) / rated
        low, high = model.bounds(j, b, float(np.max(np.abs(tau))))
        # the largest |torque| equals the bound T: a must be admissible, and on the boundary
        assert low - 1e-9 * (1 + abs(a)) <= a <= high + 1e-9 * (1 + abs(a)), (j, b, a, low, high)
        assert min(a - low, high - a) <= 1e-9 * (1 + abs(a)), (j, b, a, low, high)


def test_path_bound_single_joint_attained(params):
    """Check the path bound: below the optimal T of the same joint move, and attained by its motion."""
    start = np.array([0.0, 0.293, 0.28, 0.0])
    end = np.array([0.0, 0.293, 0.42, 0.0])
    bound = min_peak_torque_path(params, start, end, 2.5, axes=("horizontal",))
    column = AXES.index("horizontal")
    rated = params.axes[column].motor.rated_torque_nm
    t = (np.arange(20_000) + 0.5) * (2.5 / 20_000)
    s, sd, sdd = bound.profile.sample(t)
    delta = end - start
    tau = inverse_dynamics(params, start + s[:, None] * delta, sd[:, None] * delta, sdd[:, None] * delta)
    assert np.max(np.abs(tau[:, column])) / rated == pytest.approx(bound.peak, rel=2e-3)
    optimal = plan(0.28, 0.42, 2.5, vmax=10.0, amax=10.0)
    q, qd, qdd = optimal.sample(t)
    joints = np.broadcast_to(start, (len(t), 4)).copy()
    zeros = np.zeros_like(joints)
    joints[:, column], velocity, acceleration = q, zeros.copy(), zeros.copy()
    velocity[:, column], acceleration[:, column] = qd, qdd
    peak_t = np.max(np.abs(inverse_dynamics(params, joints, velocity, acceleration)[:, column])) / rated
    assert bound.peak < peak_t


def test_path_bound_all_axes_and_refusal(params):
    """Check the all-axes bound is at least each single axis's, and a still axis set is refused."""
    start = np.array([0.0, 0.173, 0.42, 0.0])
    end = np.array([0.0, 0.293, 0.38, 0.0])
    both = min_peak_torque_path(params, start, end, 1.94, axes=("vertical", "horizontal"), grid_points=100)
    for axis in ("vertical", "horizontal"):
        one = min_peak_torque_path(params, start, end, 1.94, axes=(axis,), grid_points=100)
        assert both.peak >= one.peak * (1.0 - 1e-9), axis
    with pytest.raises(ValueError, match="moves"):
        min_peak_torque_path(params, start, end, 1.94, axes=("waist",))
    with pytest.raises(ValueError, match="axes"):
        min_peak_torque_path(params, start, end, 1.94, axes=("elbow",))


@pytest.fixture(scope="module")
def single(params):
    from optaccel import experiments

    return experiments.single_axis(params)


def test_torque_gap_of_fig8(single, params):
    """Check Fig. 8: bound <= every rigid and simulated peak; ratios; rigid peak vs dense sampling."""
    from optaccel import experiments, torque_limit

    gap = torque_limit.torque_gap(single, params=params)
    assert gap.axis == "horizontal"
    assert set(gap.rigid_peak_torque_pct) == set(experiments.KINDS)
    for kind in experiments.KINDS:
        assert gap.min_peak_torque_pct <= gap.rigid_peak_torque_pct[kind], kind
        assert gap.min_peak_torque_pct <= gap.simulated_peak_torque_pct[kind], kind
        assert gap.rigid_ratio()[kind] == pytest.approx(
            gap.rigid_peak_torque_pct[kind] / gap.min_peak_torque_pct, rel=1e-15)
        # the drives track closely: simulated and rigid peaks within 10 %
        assert gap.simulated_peak_torque_pct[kind] == pytest.approx(gap.rigid_peak_torque_pct[kind], rel=0.1)
    # an independent sampling: 100 000 points of the open interval, no refinement
    column = AXES.index("horizontal")
    for kind, move in single.moves.items():
        t = (np.arange(100_000) + 0.5) * (single.tf / 100_000)
        q, qd, qdd = (np.stack(x, axis=-1) for x in zip(*(p.sample(t) for p in move.joint_profiles), strict=True))
        dense = np.max(np.abs(inverse_dynamics(params, q, qd, qdd)[:, column]))
        dense = dense / params.axes[column].motor.rated_torque_nm * 100.0
        assert gap.rigid_peak_torque_pct[kind] == pytest.approx(dense, rel=2e-4), kind
    # the profiles to evaluate are an input: an extra kind is taken as given
    extra = torque_limit.torque_gap(single, params=params,
                                   profiles={"optimal_t": single.moves["optimal_t"].joint_profiles})
    assert extra.rigid_peak_torque_pct == {"optimal_t": gap.rigid_peak_torque_pct["optimal_t"]}


def test_model_variant_and_velocity_share(single, params):
    """Check the variants take out gravity / friction, and velocity shares lie in [0, 1]."""
    from optaccel import torque_limit
    from optaccel.dynamics import gravity_torque

    q = np.array([0.3, 0.25, 0.35, 0.1])
    assert np.all(gravity_torque(torque_limit.model_variant(params, gravity=False), q) == 0.0)
    assert np.any(gravity_torque(params, q) != 0.0)
    bare = torque_limit.model_variant(params, friction=False)
    assert all(a.transmission.efficiency == 1.0 and a.friction.coulomb_nm == 0.0
               and a.friction.viscous_nm_s_per_rad == 0.0 for a in bare.axes)
    assert params.axes[0].transmission.efficiency < 1.0  # the original is untouched
    for kind, move in single.moves.items():
        share = torque_limit.velocity_torque_share(move.joint_profiles, "horizontal", params)
        assert 0.0 <= share <= 1.0, kind
    with pytest.raises(ValueError, match="axis is required"):
        torque_limit.min_peak_torque_pct(object())
    with pytest.raises(ValueError, match="axis must be one of"):
        torque_limit.min_peak_torque_pct(single, "elbow")


def test_figure_marks_the_bound(single, params):
    """Check Fig. 8 carries the grey dashed lines at +-bound, and not with bound=False."""
    import matplotlib
    import matplotlib.pyplot as plt

    from optaccel import figures, torque_limit

    bound = torque_limit.min_peak_torque_pct(single)
    fig = figures.fig8(single)
    dashed = [line for line in fig.axes[0].get_lines() if line.get_linestyle() == "--"
              and matplotlib.colors.same_color(line.get_color(), "0.45")]
    assert sorted(line.get_ydata()[0] for line in dashed) == pytest.approx([-bound, bound], rel=1e-12)
    assert any("lowest possible peak" in (line.get_label() or "") for line in dashed)
    plt.close(fig)
    fig = figures.fig8(single, bound=False)
    assert not any("lowest possible peak" in (line.get_label() or "") for line in fig.axes[0].get_lines())
    plt.close(fig)


def test_reproduce_summary_has_the_bound_and_the_rigid_peaks(single, params):
    """Check the JSON summary of Figs. 8 and 10-12: new keys equal torque_gap, bound <= every peak."""
    from optaccel import experiments, torque_limit
    from optaccel.cli import _figure_summary

    gate = experiments.gate_move(params)
    beyond_single = experiments.single_axis(params, kinds=experiments.BEYOND_KINDS)
    beyond_gate = experiments.gate_move(params, kinds=experiments.BEYOND_KINDS)
    for name, experiment, beyond in (("fig8", single, beyond_single), ("fig10", gate, beyond_gate),
                                     ("fig11", gate, beyond_gate), ("fig12", gate, beyond_gate)):
        summary = _figure_summary(name, experiment, beyond)
        axis = experiments.FIGURE_AXES[name]
        gap = torque_limit.torque_gap(experiment, axis)
        assert summary["min_peak_torque_pct"] == gap.min_peak_torque_pct, name
        assert {k: summary["rigid_peak_torque_pct"][k] for k in experiments.KINDS} == gap.rigid_peak_torque_pct, name
        assert list(summary["rigid_peak_torque_pct"]) == [*experiments.KINDS, "optimal_s"], name
        assert summary["beyond_peak_torque_pct"] == {"optimal_s": beyond.moves["optimal_s"].peak_torque_pct(axis)}
        assert gap.min_peak_torque_pct <= summary["rigid_peak_torque_pct"]["optimal_s"], name
        for kind in experiments.KINDS:
            assert gap.min_peak_torque_pct <= summary["rigid_peak_torque_pct"][kind], (name, kind)
            assert gap.min_peak_torque_pct <= summary["peak_torque_pct"][kind], (name, kind)

# test_planner.py - reference values, invalid input and numerical stability of optaccel.plan
"""Reference values from the paper's own closed forms, invalid input, stability."""

import math

import numpy as np
import pytest

import optaccel
from optaccel import InfeasibleError, plan

SQRT2 = math.sqrt(2.0)

# (move, expected t1, t2, a, vc, case); each worked by hand from the equation named.
REFERENCE = [
    # eq. 11: v0 = vf = 0, a = 4/tf^2 (thetaf - theta0)
    (dict(theta0=0, thetaf=1, tf=2, vmax=2, amax=4), 1.0, 1.0, 1.0, 1.0, "triangle"),
    # eq. 11 with v0 = vf = 0.5: a = 4/4 (2 - 0.5*2) = 1, vc = 1.5
    (dict(theta0=0, thetaf=2, tf=2, vmax=2, amax=4, v0=0.5, vf=0.5), 1.0, 1.0, 1.0, 1.5, "triangle"),
    # eq. 10/13 (corrected denominator): t1^2 - 2 = 0, t1 = sqrt 2, a = 1/(2 sqrt2 - 2)
    (dict(theta0=0, thetaf=2, tf=2, vmax=2, amax=4, v0=0, vf=1),
     SQRT2, SQRT2, (1 + SQRT2) / 2, 1 + 1 / SQRT2, "triangle"),
    # eq. 15 with vc = vmax = 1.5: a = 4.5/(2*0.5), t1 = 1/3, t2 = 2/3
    (dict(theta0=0, thetaf=1, tf=1, vmax=1.5, amax=10), 1 / 3, 2 / 3, 4.5, 1.5, "trapezoid"),
    # the same move backwards: cruise at -vmax
    (dict(theta0=0, thetaf=-1, tf=1, vmax=1.5, amax=10), 1 / 3, 2 / 3, -4.5, -1.5, "trapezoid"),
    # decelerate first: eq. 11 gives a = 4 (1 - 2) = -4, vc = 0
    (dict(theta0=0, thetaf=1, tf=1, vmax=2, amax=10, v0=2, vf=2), 0.5, 0.5, -4.0, 0.0, "triangle"),
    # zero displacement, v0 = vf = vmax: reverse to exactly -vmax (eq. 11: a = -2)
    (dict(theta0=3, thetaf=3, tf=2, vmax=1, amax=5, v0=1, vf=1), 1.0, 1.0, -2.0, -1.0, "triangle"),
    # constant velocity: a = 0
    (dict(theta0=0, thetaf=2, tf=2, vmax=1, amax=1, v0=1, vf=1), 1.0, 1.0, 0.0, 1.0, "triangle"),
    # v0 != vf with w = 0: one ramp over the whole move, t1 = t2 = tf
    (dict(theta0=0, thetaf=1, tf=2, vmax=2, amax=4, v0=0, vf=1), 2.0, 2.0, 0.5, 1.0, "triangle"),
    # cruise at +vmax with unequal boundary velocities (eq. 15):
    # a = ((1-0.5)^2 + (1-0)^2) / (2 (1*2 - 1.5)) = 1.25, t1 = 0.4, t2 = 2 - 0.8
    (dict(theta0=0, thetaf=1.5, tf=2, vmax=1, amax=5, v0=0.5, vf=0), 0.4, 1.2, 1.25, 1.0, "trapezoid"),
]


@pytest.mark.parametrize("move, t1, t2, a, vc, case", REFERENCE)
def test_reference_values(move, t1, t2, a, vc, case):
    """Check t1, t2, a, vc and the case against hand-worked closed forms."""
    p = plan(**move)
    np.testing.assert_allclose([p.t1, p.t2, p.a, p.vc], [t1, t2, a, vc], rtol=1e-12, atol=1e-12,
                               err_msg=str(move))
    assert p.case == case, move


def test_profile_fields_and_sampling():
    """Check the TProfile fields and that sample() hits the boundary states."""
    p = plan(0.25, 1.25, 1.0, vmax=1.5, amax=10.0)
    assert (p.theta0, p.thetaf, p.tf, p.v0, p.vf) == (0.25, 1.25, 1.0, 0.0, 0.0)
    pos, vel, acc = p.sample([0.0, 0.5, 1.0])
    np.testing.assert_allclose(pos, [0.25, 0.75, 1.25], atol=1e-14)
    np.testing.assert_allclose(vel, [0.0, 1.5, 0.0], atol=1e-14)
    np.testing.assert_allclose(acc, [4.5, 0.0, -4.5])
    assert p.duration == 1.0 and p.peak_velocity == 1.5 and p.peak_acceleration == 4.5
    assert p.peak_jerk == math.inf
    with pytest.raises(AttributeError):
        p.a = 1.0  # frozen
    assert p == optaccel.TProfile(**{k: getattr(p, k) for k in p.__dataclass_fields__})
    with pytest.raises(ValueError, match="sample times"):
        p.sample([1.5])
    scalar = p.sample(0.5)
    assert all(np.shape(x) == () for x in scalar)


@pytest.mark.parametrize("bad, name", [
    (dict(theta0=math.nan), "theta0"), (dict(thetaf=math.inf), "thetaf"),
    (dict(tf=0.0), "tf"), (dict(tf=-1.0), "tf"), (dict(tf=math.nan), "tf"),
    (dict(vmax=0.0), "vmax"), (dict(vmax=-2.0), "vmax"), (dict(amax=0.0), "amax"),
    (dict(amax=-math.inf), "amax"), (dict(v0=2.5), "v0"), (dict(vf=-2.5), "vf"),
    (dict(v0=math.nan), "v0"), (dict(theta0="one"), "theta0"), (dict(amax=None), "amax"),
])
def test_invalid_input_names_the_argument(bad, name):
    """Check that invalid input raises ValueError (not InfeasibleError) naming the argument."""
    move = dict(theta0=0.0, thetaf=1.0, tf=2.0, vmax=2.0, amax=4.0) | bad
    with pytest.raises(ValueError, match=name) as info:
        plan(**move)
    assert not isinstance(info.value, InfeasibleError)


def test_infeasible_acceleration():
    """Check the message, the limit and min_time when the acceleration limit is too low."""
    with pytest.raises(InfeasibleError, match="acceleration limit") as info:
        plan(0.0, 1.0, 0.5, vmax=10.0, amax=4.0)
    # triangle at amax: 1 = amax * (T/2)^2  ->  T = 2 / sqrt(amax) = 1
    assert info.value.limit == "acceleration"
    assert info.value.min_time == pytest.approx(1.0, rel=1e-12)
    assert "1 s" in str(info.value) and "\n" not in str(info.value)
    assert isinstance(info.value, ValueError)


def test_infeasible_velocity():
    """Check that a mean velocity above vmax is reported as the velocity limit."""
    with pytest.raises(InfeasibleError, match="velocity limit") as info:
        plan(0.0, 10.0, 1.0, vmax=5.0, amax=1000.0)
    # cruise at 5 with ramps at 1000: T = D/vmax + vmax/amax = 2.005
    assert info.value.limit == "velocity"
    assert info.value.min_time == pytest.approx(2.005, rel=1e-12)


def test_blocked_interval():
    """Check that a tf between two feasible intervals reports both the shortest and the next time."""
    move = dict(theta0=0.0, thetaf=0.01, vmax=1.0, amax=1.0, v0=1.0, vf=1.0)
    intervals = optaccel.feasible_durations(**move)
    assert len(intervals) == 2 and intervals[-1][1] == math.inf
    assert intervals[0][0] == pytest.approx(0.01, rel=1e-12)
    with pytest.raises(InfeasibleError, match="blocked interval") as info:
        plan(tf=1.0, **move)
    assert info.value.min_time == intervals[0][0]
    assert info.value.next_time == intervals[1][0]
    plan(tf=info.value.next_time, **move)
    plan(tf=info.value.min_time, **move)


@pytest.mark.parametrize("eps", [0.0, 1e-300, 1e-16, 1e-13, 1e-10, 1e-7, 1e-4])
def test_stable_as_vf_approaches_v0(eps):
    """Check that t1 -> tf/2 and a -> eq. 11 continuously as vf -> v0 (eq. 13's 0/0)."""
    base = dict(theta0=0.0, thetaf=1.0, tf=2.0, vmax=2.0, amax=10.0, v0=0.3)
    limit = plan(vf=0.3, **base)
    p = plan(vf=0.3 + eps, **base)
    assert abs(p.a - limit.a) <= 2.0 * eps + 1e-15, (eps, p)
    assert abs(p.t1 - limit.t1) <= 10.0 * eps + 1e-15, (eps, p)


@pytest.mark.parametrize("length_scale", [1e-150, 1e-30, 1e-6, 1.0, 1e6, 1e30, 1e150])
@pytest.mark.parametrize("time_scale", [1e-6, 1.0, 1e6])
def test_scale_invariance(length_scale, time_scale):
    """Check that scaling lengths by L and times by T scales t by T and a by L/T^2 exactly."""
    base = [dict(theta0=0.2, thetaf=1.0, tf=1.0, vmax=1.5, amax=10.0, v0=0.3, vf=-0.4),
            dict(theta0=0.0, thetaf=1.0, tf=2.0, vmax=2.0, amax=4.0, v0=0.0, vf=1.0)]
    for move in base:
        ref = plan(**move)
        scaled = {k: v * length_scale / time_scale if k in ("vmax", "v0", "vf") else v for k, v in move.items()}
        scaled.update(theta0=move["theta0"] * length_scale, thetaf=move["thetaf"] * length_scale,
                      tf=move["tf"] * time_scale, amax=move["amax"] * length_scale / time_scale ** 2)
        p = plan(**scaled)
        np.testing.assert_allclose([p.t1 / time_scale, p.t2 / time_scale,
                                    p.a * time_scale ** 2 / length_scale,
                                    p.vc * time_scale / length_scale],
                                   [ref.t1, ref.t2, ref.a, ref.vc], rtol=1e-12, err_msg=str(scaled))
        assert p.case == ref.case


@pytest.mark.parametrize("move, needle", [
    (dict(theta0=0.0, thetaf=1.0, tf=10.0, vmax=1.0, amax=1e-320), "amax"),
    (dict(theta0=0.0, thetaf=1.0, tf=10.0, vmax=1e-310, amax=1.0), "vmax"),
    (dict(theta0=-1e308, thetaf=1e308, tf=4.0, vmax=1e308, amax=1e308), "overflows"),
    (dict(theta0=0.0, thetaf=1.0, tf=1e200, vmax=1.0, amax=1.0), "double precision"),
    (dict(theta0=0.0, thetaf=1.0, tf=1e160, vmax=1.0, amax=1.0), "double precision"),
])
def test_moves_beyond_double_precision_are_rejected(move, needle):
    """Check that a move whose numbers leave double precision is refused, never answered wrongly."""
    with pytest.raises(ValueError, match=needle) as info:
        plan(**move)
    assert not isinstance(info.value, InfeasibleError) and "\n" not in str(info.value)
    assert optaccel.plan_batch(**move).case[()] == "invalid"
    if move["tf"] == 10.0 or move["theta0"] != 0.0:
        with pytest.raises(ValueError):
            optaccel.min_time(**{k: v for k, v in move.items() if k != "tf"})


def test_infeasible_message_keeps_enough_digits():
    """Check that a duration just below min_time is not rounded onto it in the message."""
    with pytest.raises(InfeasibleError) as info:
        plan(0.0, 1.0, 1.6499999, vmax=0.8, amax=2.0)
    assert "tf = 1.6499999 s" in str(info.value) and "> amax = 2 " in str(info.value)

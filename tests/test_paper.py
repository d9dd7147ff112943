# test_paper.py - the printed procedure (optaccel.paper) on hand-worked cases
"""The printed procedure reproduces the paper where it is right and fails where it is not."""

import math

import numpy as np
import pytest

from optaccel import plan
from optaccel.paper import plan_as_printed
from optaccel.profiles import _end_state as integrate_end_state


def end_error(profile):
    theta_end, v_end, _ = integrate_end_state(profile.theta0, profile.v0, profile.tf,
                                              profile.t1, profile.t2, profile.a)
    return abs(theta_end - profile.thetaf), abs(v_end - profile.vf)


def test_eq11_agrees_with_plan():
    """Check Case A with v0 = vf (eq. 11): the printed and the corrected results agree."""
    move = dict(theta0=0.0, thetaf=1.0, tf=2.0, vmax=2.0, amax=1.0)  # rule: 0 + 1 <= 2
    printed = plan_as_printed(**move)
    assert (printed.branch, printed.equation, printed.reason) == ("A", "11", None)
    p = plan(**move)
    np.testing.assert_allclose([printed.profile.t1, printed.profile.a], [p.t1, p.a], rtol=1e-15)


def test_eq13_printed_denominator_gives_a_wrong_profile():
    """Check eq. 13 as printed (denominator 2c): t1 = sqrt(2)/2 instead of sqrt(2), ends elsewhere."""
    move = dict(theta0=0.0, thetaf=2.0, tf=2.0, vmax=3.0, amax=2.0, v0=0.0, vf=1.0)  # 0 + 2 <= 3: A
    printed = plan_as_printed(**move)
    assert (printed.branch, printed.equation) == ("A", "13")
    # c = -2, k1 = 0, k2 = -2: t1 = +-sqrt(8) / (2c) -> only sqrt(2)/2 lies in [0, tf]
    assert printed.profile.t1 == pytest.approx(math.sqrt(2) / 2, rel=1e-15)
    assert printed.profile.a == pytest.approx(1 / (math.sqrt(2) - 2), rel=1e-15)
    position_error, _ = end_error(printed.profile)
    assert position_error > 0.5  # misses thetaf = 2 by far
    assert plan(**move).t1 == pytest.approx(math.sqrt(2), rel=1e-15)


def test_eq15_agrees_with_plan_in_case_b():
    """Check Case B (eq. 15, vc = vmax) on a move that does cruise at +vmax."""
    move = dict(theta0=0.0, thetaf=1.0, tf=1.0, vmax=1.5, amax=10.0)
    printed = plan_as_printed(**move)
    assert (printed.branch, printed.equation, printed.reason) == ("B", "15", None)
    p = plan(**move)
    np.testing.assert_allclose([printed.profile.t1, printed.profile.t2, printed.profile.a],
                               [p.t1, p.t2, p.a], rtol=1e-14)


def test_branch_rule_misses_a_feasible_triangle():
    """Check that the rule v0 + amax tf / 2 <= vmax sends a feasible triangle to Case B, where eq. 15 fails."""
    move = dict(theta0=0.0, thetaf=1.0, tf=2.0, vmax=2.0, amax=4.0)  # rule: 4 > 2 -> Case B
    printed = plan_as_printed(**move)
    assert printed.branch == "B" and printed.profile is None
    assert "t1 = 1.5, t2 = 0.5" in printed.reason
    assert plan(**move).case == "triangle"


def test_case_b_ignores_the_direction():
    """Check that eq. 15 with vc = +vmax cannot plan a move in the negative direction."""
    move = dict(theta0=0.0, thetaf=-1.0, tf=1.0, vmax=1.5, amax=10.0)
    printed = plan_as_printed(**move)
    assert printed.branch == "B" and printed.profile is None
    assert plan(**move).vc == -1.5


def test_invalid_input_is_rejected():
    """Check that the printed procedure validates its input like plan()."""
    with pytest.raises(ValueError, match="tf"):
        plan_as_printed(0.0, 1.0, 0.0, vmax=1.0, amax=1.0)

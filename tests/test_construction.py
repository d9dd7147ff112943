# test_construction.py - the velocity-plane points of Figs. 2-6
"""The construction's points against hand computation and the planner."""

import numpy as np
import pytest

from optaccel import InfeasibleError, plan
from optaccel.construction import CASE_A_MOVE, CASE_B_MOVE, velocity_construction


def test_case_b_points_by_hand():
    """Check B2, M1, M2, D1, D2 of the Case-B move against hand-worked values."""
    c = velocity_construction(**CASE_B_MOVE)  # v0 0.1, vf 0.2, tf 2, amax 1.5, vmax 0.75
    apex_t = (0.2 - 0.1 + 1.5 * 2.0) / (2 * 1.5)
    np.testing.assert_allclose(c.B2, (apex_t, 0.1 + 1.5 * apex_t), rtol=1e-15)
    np.testing.assert_allclose(c.M1, ((0.75 - 0.1) / 1.5, 0.75), rtol=1e-15)
    np.testing.assert_allclose(c.M2, (2.0 - (0.75 - 0.2) / 1.5, 0.75), rtol=1e-15)
    p = plan(**CASE_B_MOVE)
    assert c.D1 == (p.t1, 0.75) and c.D2 == (p.t2, 0.75) and c.paper_case == "B"
    # the no-cruise profile breaks the limit, the optimum cruises at it
    assert c.unconstrained.vc > 0.75 and c.optimal.vc == 0.75
    assert c.unconstrained.t1 == c.unconstrained.t2


def test_case_a_has_no_cut():
    """Check that in Case A the limit does not cut the triangle and there is no cruise."""
    c = velocity_construction(**CASE_A_MOVE)
    assert c.M1 is None and c.M2 is None and c.D1 is None and c.paper_case == "A"
    assert c.optimal == c.unconstrained


def test_optimal_lies_in_the_quadrilateral():
    """Check that the optimal velocity curve stays inside B1 M1 M2 B3 (below both ramps and L1)."""
    c = velocity_construction(**CASE_B_MOVE)
    t = np.linspace(0.0, c.B3[0], 1001)
    v = c.optimal.sample(t)[1]
    upper = np.minimum.reduce([c.B1[1] + c.amax * t, c.B3[1] + c.amax * (c.B3[0] - t),
                               np.full_like(t, c.vmax)])
    assert np.all(v <= upper + 1e-12)


def test_infeasible_move_raises():
    """Check that the construction refuses a move the planner cannot plan."""
    with pytest.raises(InfeasibleError):
        velocity_construction(**(CASE_B_MOVE | {"tf": 0.5}))

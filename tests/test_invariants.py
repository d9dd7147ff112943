# test_invariants.py - seeded random moves at volume and hypothesis properties of the planner
"""Invariants of every planned profile, on seeded random moves at volume.

Each profile is checked by forward integration of its three phases, an
implementation independent of the planner's closed form: boundary states to
1e-9 relative, limits to 1e-9 relative, phase order, no NaN.  ``plan`` and
``plan_batch`` must agree row by row.
"""

import math

import numpy as np
import pytest
from conftest import random_moves, row
from hypothesis import given
from hypothesis import strategies as st

from optaccel import InfeasibleError, plan, plan_batch
from optaccel.profiles import _end_state as integrate_end_state  # forward integration, not the closed form

RTOL = 1e-9


def violations(move, t1, t2, a, vc):
    """Boolean mask of rows that break a boundary state, a limit or the phase order."""
    theta_end, v_end, vc_integrated = integrate_end_state(move["theta0"], move["v0"], move["tf"], t1, t2, a)
    position_scale = np.abs(move["theta0"]) + np.abs(move["thetaf"]) + move["vmax"] * move["tf"]
    bad = ~np.isfinite(t1 + t2 + a + vc)
    bad |= np.abs(theta_end - move["thetaf"]) > RTOL * position_scale
    bad |= np.abs(v_end - move["vf"]) > RTOL * move["vmax"]
    bad |= np.abs(vc_integrated - vc) > RTOL * move["vmax"]
    bad |= np.abs(vc) > move["vmax"] * (1 + RTOL)
    bad |= np.abs(a) > move["amax"] * (1 + RTOL)
    bad |= (t1 < 0) | (t2 < t1) | (t2 > move["tf"])
    return bad


def test_batch_invariants_at_volume(cases):
    """Check boundary states, limits and shapes over --cases seeded random moves."""
    move = random_moves(np.random.default_rng(20261212), cases)
    result = plan_batch(**move)
    ok = result.feasible
    sub = {k: v[ok] for k, v in move.items()}
    bad = violations(sub, result.t1[ok], result.t2[ok], result.a[ok], result.vc[ok])
    assert not bad.any(), f"failing move: {row(sub, np.flatnonzero(bad)[0])}"
    assert np.isnan(result.a[~ok]).all() and (result.case[~ok] == "infeasible").all()
    # coverage: every shape occurs in the sample
    vmax, a, vc = move["vmax"][ok], result.a[ok], result.vc[ok]
    trapezoid = result.case[ok] == "trapezoid"
    shapes = {"triangle": (~trapezoid).sum(), "cruise +vmax": (trapezoid & (vc == vmax)).sum(),
              "cruise -vmax": (trapezoid & (vc == -vmax)).sum(), "accelerate first": (a > 0).sum(),
              "decelerate first": (a < 0).sum(), "infeasible": (~ok).sum(),
              "v0 != vf, both non-zero": ((move["v0"] != move["vf"]) & (move["v0"] != 0)
                                          & (move["vf"] != 0))[ok].sum()}
    assert min(shapes.values()) >= cases // 100, shapes


def triangle_by_eq10(move):
    """The no-cruise profile from the paper's eq. 10 (denominator corrected) or eq. 11."""
    theta0, thetaf, tf, v0, vf = (move[k] for k in ("theta0", "thetaf", "tf", "v0", "vf"))
    c = theta0 - thetaf + v0 * tf  # eq. 9
    dv = vf - v0
    k1 = -2.0 * (dv * tf + c)  # eq. 12
    k2 = 0.5 * dv * tf ** 2 + c * tf
    with np.errstate(all="ignore"):
        root = np.sqrt(np.maximum(k1 ** 2 - 4.0 * dv * k2, 0.0))
        roots = np.stack([(-k1 + root) / (2.0 * dv), (-k1 - root) / (2.0 * dv)])
        valid = (roots >= -1e-12 * tf) & (roots <= tf * (1 + 1e-12))
        t1 = np.where(valid[0], roots[0], roots[1])
        a = np.where(dv == 0, 4.0 / tf ** 2 * (thetaf - theta0 - v0 * tf), dv / (2.0 * t1 - tf))
        t1 = np.where(dv == 0, 0.5 * tf, t1)
    return t1, a, v0 + a * t1


def test_branch_and_values_match_the_paper_equations(cases):
    """Check the exact branch rule and the values against eqs. 10-11 and 15, independently."""
    move = random_moves(np.random.default_rng(99), cases)
    result = plan_batch(**move)
    ok = result.feasible
    sub = {k: v[ok] for k, v in move.items()}
    t1, t2, a, vc = (getattr(result, k)[ok] for k in ("t1", "t2", "a", "vc"))
    trapezoid = result.case[ok] == "trapezoid"
    _tri_t1, tri_a, tri_vc = triangle_by_eq10(sub)
    vmax = sub["vmax"]
    # well-conditioned rows: the quadratic's roots apart, away from the branch tie
    clear = (np.abs(np.abs(tri_vc) - vmax) > 1e-6 * vmax) & (
        (sub["vf"] == sub["v0"]) | (np.abs(sub["vf"] - sub["v0"]) > 1e-3 * vmax))
    wrong_branch = clear & (trapezoid != (np.abs(tri_vc) > vmax))
    assert not wrong_branch.any(), f"failing move: {row(sub, np.flatnonzero(wrong_branch)[0])}"
    tri = clear & ~trapezoid
    bad = tri & ~np.isclose(a, tri_a, rtol=1e-7, atol=0)
    assert not bad.any(), f"failing move: {row(sub, np.flatnonzero(bad)[0])}"
    # trapezoids: eq. 15 with vc = +-vmax, as printed
    vcs = np.where(a > 0, vmax, -vmax)
    num = sub["theta0"] - sub["thetaf"] + vcs * sub["tf"]
    squares = (vcs - sub["v0"]) ** 2 + (sub["vf"] - vcs) ** 2
    eq15 = np.stack([2 * num * (vcs - sub["v0"]) / squares,
                     sub["tf"] + 2 * num * (sub["vf"] - vcs) / squares])
    ours = np.stack([t1, t2])
    bad = trapezoid & ~(np.isclose(a, squares / (2 * num), rtol=1e-9, atol=0)
                        & np.all(np.abs(ours - eq15) <= 1e-9 * sub["tf"], axis=0)
                        & (vc == vcs))
    assert not bad.any(), f"failing move: {row(sub, np.flatnonzero(bad)[0])}"


def test_plan_and_plan_batch_agree(cases):
    """Check that plan and plan_batch give the same profile or the same verdict, row by row."""
    n = max(2000, cases // 20)
    move = random_moves(np.random.default_rng(7), n)
    result = plan_batch(**move)
    for i in range(n):
        args = row(move, i)
        try:
            p = plan(**args)
        except InfeasibleError:
            assert not result.feasible[i], args
            continue
        assert result.feasible[i], args
        np.testing.assert_allclose([p.t1, p.t2, p.a, p.vc],
                                   [result.t1[i], result.t2[i], result.a[i], result.vc[i]],
                                   rtol=1e-12, atol=1e-12 * args["tf"], err_msg=str(args))
        assert p.case == result.case[i], args


def test_plan_batch_broadcasts_and_flags_invalid_rows():
    """Check broadcasting, the output shape, and invalid rows flagged without an exception."""
    tf = np.array([[0.1], [1.0], [2.0]])
    thetaf = np.array([0.5, 1.0, -1.0, 0.0])
    result = plan_batch(0.0, thetaf, tf, vmax=1.5, amax=10.0)
    assert result.a.shape == result.case.shape == result.feasible.shape == (3, 4)
    p = plan(0.0, -1.0, 2.0, vmax=1.5, amax=10.0)
    assert result.a[2, 2] == pytest.approx(p.a, rel=1e-14) and result.case[2, 2] == p.case
    assert not result.feasible[0, 1]
    bad = plan_batch([0.0, 0.0, math.nan, 0.0], 1.0, [1.0, -1.0, 1.0, 1.0], vmax=1.5, amax=10.0,
                     v0=[0.0, 0.0, 0.0, 2.0])
    assert list(bad.case) == ["trapezoid", "invalid", "invalid", "invalid"]
    assert list(bad.feasible) == [True, False, False, False]


finite = dict(allow_nan=False, allow_infinity=False)


@st.composite
def moves(draw):
    vmax = draw(st.floats(1e-3, 1e3, **finite))
    amax = draw(st.floats(1e-3, 1e3, **finite))
    v0 = draw(st.one_of(st.just(0.0), st.just(vmax), st.just(-vmax), st.floats(-vmax, vmax)))
    vf = draw(st.one_of(st.just(0.0), st.just(v0), st.just(-vmax), st.floats(-vmax, vmax)))
    theta0 = draw(st.floats(-1e3, 1e3, **finite))
    distance = draw(st.one_of(st.just(0.0), st.floats(-1e3, 1e3, **finite)))
    tf = draw(st.floats(1e-3, 1e3, **finite))
    return dict(theta0=theta0, thetaf=theta0 + distance, tf=tf, vmax=vmax, amax=amax, v0=v0, vf=vf)


@given(moves())
def test_property_plan(move):
    """Check the invariants and min_time consistency for hypothesis-generated moves."""
    try:
        p = plan(**move)
    except InfeasibleError as exc:
        assert exc.min_time > 0 and exc.next_time >= move["tf"] and math.isfinite(exc.next_time)
        for t in (exc.min_time, exc.next_time):
            plan(**(move | {"tf": t}))
        return
    arrays = {k: np.array([v]) for k, v in move.items()}
    assert not violations(arrays, np.array([p.t1]), np.array([p.t2]), np.array([p.a]),
                          np.array([p.vc])).any(), (move, p)
    _pos, vel, acc = p.sample(np.linspace(0.0, p.tf, 101))
    assert np.all(np.abs(vel) <= move["vmax"] * (1 + RTOL)), move
    assert np.all(np.abs(acc) <= move["amax"] * (1 + RTOL)), move


def extreme_moves(rng, n):
    """Moves whose length scale spans 1e-150..1e150 and time scale 1e-50..1e50."""
    length = 10.0 ** rng.uniform(-150, 150, n)
    time = 10.0 ** rng.uniform(-50, 50, n)
    vmax = length / time * 10.0 ** rng.uniform(-2, 2, n)
    amax = length / time ** 2 * 10.0 ** rng.uniform(-2, 2, n)
    return dict(theta0=rng.uniform(-1, 1, n) * length, thetaf=rng.uniform(-1, 1, n) * length,
                tf=time * 10.0 ** rng.uniform(-1, 1, n), vmax=vmax, amax=amax,
                v0=rng.uniform(-1, 1, n) * vmax, vf=rng.uniform(-1, 1, n) * vmax)


def test_extreme_scales():
    """Check invariants, min_time and plan/plan_batch agreement across 300 decades of scale."""
    move = extreme_moves(np.random.default_rng(31), 20_000)
    result = plan_batch(**move)
    ok = result.feasible
    sub = {k: v[ok] for k, v in move.items()}
    assert ok.sum() > 1000
    bad = violations(sub, result.t1[ok], result.t2[ok], result.a[ok], result.vc[ok])
    assert not bad.any(), f"failing move: {row(sub, np.flatnonzero(bad)[0])}"
    for i in range(0, 20_000, 10):
        args = row(move, i)
        try:
            p = plan(**args)
        except InfeasibleError as exc:
            assert not result.feasible[i], args
            assert 0 < exc.min_time < math.inf, args
            plan(**(args | {"tf": exc.next_time}))
            continue
        assert result.feasible[i], args
        np.testing.assert_allclose([p.t1, p.t2, p.a, p.vc],
                                   [result.t1[i], result.t2[i], result.a[i], result.vc[i]],
                                   rtol=1e-11, atol=0, err_msg=str(args))


def test_batch_sends_few_rows_to_the_scalar_path(monkeypatch):
    """Check that plan_batch solves ordinary rows vectorised: at most 0.1 % go to the scalar path.

    A structural guard of plan_batch's speed, not a timing: a change that
    routes a whole class of ordinary rows to the per-row fallback fails here.
    """
    import optaccel.planner as planner

    calls = []
    original = planner._classify
    monkeypatch.setattr(planner, "_classify", lambda *args: calls.append(args) or original(*args))
    move = random_moves(np.random.default_rng(5), 100_000)
    plan_batch(**move)
    assert len(calls) <= 100, f"{len(calls)} rows took the scalar path, e.g. {calls[:3]}"

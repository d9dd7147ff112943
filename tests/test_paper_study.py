# test_paper_study.py - the vectorised printed procedure and the printed-vs-corrected study
"""The printed procedure at volume (optaccel.paper).

``plan_as_printed_batch`` must give what the scalar ``plan_as_printed``
gives, row by row; ``compare_with_corrected`` must count what an
independent scalar recount counts, and its documented causes must hold.
The 10**6-move study of the book runs here too, timed.
"""

import math
import time

import numpy as np
import pytest
from conftest import random_moves, row

from optaccel import InfeasibleError, experiments, plan, plan_batch
from optaccel.paper import (
    PRINTED_REASONS,
    STUDY_GROUPS,
    STUDY_RTOL,
    STUDY_SETTINGS,
    _book_rows,
    book_moves_as_printed,
    compare_with_corrected,
    plan_as_printed,
    plan_as_printed_batch,
    study_moves,
)
from optaccel.parameters import AXES
from optaccel.profiles import _end_state as integrate_end_state

# substrings of the scalar procedure's reasons, by PrintedBatch.reason
REASON_TEXT = dict(zip(PRINTED_REASONS[1:8], (
    "non-finite", "exceeds amax", "negative discriminant", "divides by c", "no root with",
    "eq. 15 divides by zero", "outside 0 <= t1 <= t2 < tf"), strict=True))


def assert_batch_matches_scalar(move, n):
    batch = plan_as_printed_batch(**move)
    for i in range(n):
        m = row(move, i)
        scalar = plan_as_printed(**m)
        assert scalar.branch == ("A" if batch.case_a[i] else "B"), m
        assert scalar.equation == str(batch.equation[i]), m
        if scalar.profile is None:
            reason = batch.reason[i]
            assert reason in REASON_TEXT and REASON_TEXT[reason] in scalar.reason, (m, scalar.reason, reason)
            assert np.isnan([batch.t1[i], batch.t2[i], batch.a[i], batch.vc[i]]).all(), m
        else:
            assert batch.reason[i] == "profile", (m, batch.reason[i])
            p = scalar.profile
            np.testing.assert_allclose([batch.t1[i], batch.t2[i], batch.a[i], batch.vc[i]],
                                       [p.t1, p.t2, p.a, p.vc], rtol=1e-12, atol=0, err_msg=str(m))


@pytest.mark.parametrize("source", ["random_moves", "study_moves"])
def test_batch_matches_scalar_row_by_row(source):
    """Check branch, equation, verdict (reason) and t1, t2, a, vc row by row (rtol 1e-12)."""
    rng = np.random.default_rng(41)
    move = random_moves(rng, 20_000) if source == "random_moves" else study_moves(rng, 20_000)[0]
    assert_batch_matches_scalar(move, 20_000)


def test_batch_reference_values_and_invalid_rows():
    """Check the hand-worked cases of test_paper through the batch path, broadcasting, invalid rows."""
    batch = plan_as_printed_batch(0.0, [1.0, 2.0, 1.0, 1.0, math.nan], [2.0, 2.0, 1.0, 2.0, 1.0],
                                  vmax=[2.0, 3.0, 1.5, 2.0, 1.0], amax=[1.0, 2.0, 10.0, 4.0, 1.0],
                                  vf=[0.0, 1.0, 0.0, 0.0, 0.0])
    assert list(batch.equation) == [11, 13, 15, 15, 0]
    assert list(batch.case_a) == [True, True, False, False, False]
    # eq. 11: a = 4/tf^2 D = 1; eq. 13 printed: t1 = sqrt(2)/2; eq. 15: t1 = 1/3, a = 4.5
    np.testing.assert_allclose(batch.a[:3], [1.0, 1 / (math.sqrt(2) - 2), 4.5], rtol=1e-15)
    np.testing.assert_allclose(batch.t1[:3], [1.0, math.sqrt(2) / 2, 1 / 3], rtol=1e-15)
    assert batch.reason[3].startswith("eq. 15 gives")  # a triangle sent to Case B
    assert batch.reason[4] == "invalid input"
    assert set(batch.reason) <= set(PRINTED_REASONS) and batch.reason.dtype == object
    assert list(batch.has_profile) == [True, True, True, False, False]
    assert plan_as_printed_batch(0.0, np.ones((3, 1)), np.ones(4), vmax=2.0, amax=1.0).a.shape == (3, 4)


KIND_NAMES = ("other branch", "limit broken", "boundary broken", "feasible missed", "larger acceleration")


def setting_of(m):
    """The setting of one move, written out afresh (STUDY_SETTINGS)."""
    if m["v0"] == 0.0 and m["vf"] == 0.0:
        distance = m["thetaf"] - m["theta0"]
        return STUDY_SETTINGS[0] if distance > 0 else STUDY_SETTINGS[1] if distance < 0 else STUDY_SETTINGS[2]
    return STUDY_SETTINGS[3] if m["v0"] == m["vf"] else STUDY_SETTINGS[4]


def recount(n, seed):
    """The counts of compare_with_corrected, one move at a time with the scalar code, by setting."""
    move, _ = study_moves(np.random.default_rng(seed), n)
    counts = {setting: dict.fromkeys(("moves", "feasible", "printed_profiles", "printed_correct") + KIND_NAMES, 0)
              for setting in STUDY_SETTINGS}
    larger_but_correct = 0
    for i in range(n):
        m = row(move, i)
        count = counts[setting_of(m)]
        printed = plan_as_printed(**m)
        try:
            p = plan(**m)
        except InfeasibleError:
            p = None
        q = printed.profile
        failed = {}
        if p is not None:
            failed["other branch"] = (printed.branch == "A") != (p.case == "triangle")
            failed["feasible missed"] = q is None
        if q is not None:
            limit = abs(q.vc) > m["vmax"] * (1 + STUDY_RTOL) or abs(q.a) > m["amax"] * (1 + STUDY_RTOL)
            theta_end, v_end, _ = integrate_end_state(m["theta0"], m["v0"], m["tf"], q.t1, q.t2, q.a)
            scale = abs(m["theta0"]) + abs(m["thetaf"]) + m["vmax"] * m["tf"]
            failed["limit broken"] = limit
            failed["boundary broken"] = (abs(theta_end - m["thetaf"]) > STUDY_RTOL * scale
                                         or abs(v_end - m["vf"]) > STUDY_RTOL * m["vmax"])
            if p is not None:
                failed["larger acceleration"] = abs(q.a) > abs(p.a) * (1 + STUDY_RTOL)
                larger_but_correct += failed["larger acceleration"] and not (limit or failed["boundary broken"])
        for name, fails in failed.items():
            count[name] += fails
        count["moves"] += 1
        count["feasible"] += p is not None
        count["printed_profiles"] += q is not None
        count["printed_correct"] += p is not None and q is not None and not any(failed.values())
    return counts, larger_but_correct


def test_study_counts_what_a_scalar_recount_counts():
    """Check every count of compare_with_corrected, also by setting, against the scalar recount (20 000)."""
    n, seed = 20_000, 5
    study = compare_with_corrected(n=n, seed=seed)
    counts, larger_but_correct = recount(n, seed)
    assert {kind.name: kind.count for kind in study.kinds} == {
        name: sum(count[name] for count in counts.values()) for name in KIND_NAMES}
    for setting in study.by_setting:
        found = dict(moves=setting.moves, feasible=setting.feasible, printed_profiles=setting.printed_profiles,
                     printed_correct=setting.printed_correct, **dict(setting.failures))
        assert found == counts[setting.setting], setting.setting
    # the sample holds the paper's setting in numbers, and the printed procedure is wrong on some of it
    paper_setting = counts[STUDY_SETTINGS[0]]
    assert paper_setting["feasible"] > 1000, paper_setting
    # the cause of (e): no correct printed profile uses more than the minimum
    assert larger_but_correct == 0


def check_consistency(study):
    """The invariants of a PrintedStudy and the documented causes of its failure kinds."""
    kinds = {kind.name: kind for kind in study.kinds}
    assert [kind.label for kind in study.kinds] == list("abcde")
    assert sum(size for _, size in study.group_sizes) == study.n
    assert [name for name, _ in study.group_sizes] == list(STUDY_GROUPS)
    for kind in study.kinds:
        assert sum(c for _, c in kind.breakdown) == kind.count, kind
        assert sum(c for _, c in kind.by_group) == kind.count, kind
        assert 0 <= kind.count <= kind.eligible <= study.n, kind
        assert kind.fraction == kind.count / study.n and kind.cause, kind
    assert kinds["other branch"].eligible == kinds["feasible missed"].eligible == study.feasible
    assert kinds["limit broken"].eligible == kinds["boundary broken"].eligible == study.printed_profiles
    assert max(kind.count for kind in study.kinds) <= study.any_failure <= study.n
    assert study.printed_correct <= study.feasible - kinds["feasible missed"].count
    breakdown = {name: dict(kinds[name].breakdown) for name in kinds}
    by_group = {name: dict(kinds[name].by_group) for name in kinds}
    # (b) only in Case A: eq. 15 has vc = vmax and checks |a|; none from rest to rest
    assert breakdown["limit broken"]["eq. 15"] == 0 and by_group["limit broken"]["rest to rest"] == 0
    # (c), (e) only from eq. 13 with its printed denominator, so only when v0 != vf
    for name in ("boundary broken", "larger acceleration"):
        assert breakdown[name]["eq. 11"] == breakdown[name]["eq. 15"] == 0, name
        assert by_group[name]["different boundary velocities"] == kinds[name].count, name
    assert kinds["larger acceleration"].count <= kinds["boundary broken"].count
    # (d) Case B misses only because t1, t2 come out of order, never by a cruise move plan makes
    assert "eq. 15, accelerate-first cruise" not in breakdown["feasible missed"]
    check_settings(study, kinds)
    return kinds


def check_settings(study, kinds):
    """The counts by setting add up to the study's totals, groups and kinds."""
    settings = {counted.setting: counted for counted in study.by_setting}
    assert list(settings) == list(STUDY_SETTINGS)
    for total, field in ((study.n, "moves"), (study.feasible, "feasible"),
                         (study.printed_profiles, "printed_profiles"), (study.printed_correct, "printed_correct")):
        assert sum(getattr(counted, field) for counted in study.by_setting) == total, field
    groups = dict(study.group_sizes)
    assert sum(settings[name].moves for name in STUDY_SETTINGS[:3]) == groups["rest to rest"]
    for name in STUDY_SETTINGS[3:]:
        assert settings[name].moves == groups[name], name
    for name, kind in kinds.items():
        assert sum(dict(counted.failures)[name] for counted in study.by_setting) == kind.count, name
        rest = sum(dict(settings[s].failures)[name] for s in STUDY_SETTINGS[:3])
        assert rest == dict(kind.by_group)["rest to rest"], name
    for counted in study.by_setting:
        assert 0 <= counted.printed_correct <= min(counted.feasible, counted.printed_profiles) <= counted.moves, counted
        assert counted.exact == (counted.printed_correct == counted.feasible), counted
        failures = dict(counted.failures)
        for name, steps in counted.breakdown:
            assert sum(c for _, c in steps) == failures[name] and all(c > 0 for _, c in steps), (counted.setting, name)
            assert {step for step, _ in steps} <= {step for step, _ in kinds[name].breakdown}, (counted.setting, name)
    # from rest to rest every printed profile is correct: eq. 11 and 15 are exact there
    for name in STUDY_SETTINGS[:3]:
        assert settings[name].printed_correct == settings[name].printed_profiles, name


def test_study_of_a_million_moves():
    """Run the book's study (10**6 moves, default seed); print its table and time (no timing assert)."""
    start = time.perf_counter()
    study = compare_with_corrected()
    seconds = time.perf_counter() - start
    assert study.n == 1_000_000
    kinds = check_consistency(study)
    # every kind occurs at this volume
    assert min(kind.count for kind in kinds.values()) > 1000, study.fractions
    print(f"\nprinted procedure vs plan over {study.n} moves ({study.distribution}, seed {study.seed}) "
          f"in {seconds:.2f} s: feasible {study.feasible}, printed profiles {study.printed_profiles}, "
          f"correct {study.printed_correct}, any failure {study.any_failure}")
    for kind in study.kinds:
        print(f"({kind.label}) {kind.name:20s} {kind.count:7d} {kind.fraction:.4f} of all, "
              f"{kind.fraction_of_eligible:.4f} of {kind.eligible}  {dict(kind.breakdown)}")


def test_study_is_reproducible_and_validates_n():
    """Check the same seed gives the same result and another seed another; n >= 1."""
    first, again, other = (compare_with_corrected(n=5000, seed=s) for s in (9, 9, 10))
    assert first == again and first != other
    check_consistency(first)
    with pytest.raises(ValueError, match="n must be"):
        compare_with_corrected(n=0)


def test_study_moves_follow_the_stated_distribution():
    """Check the ranges and proportions that study_moves documents (10**5 moves)."""
    move, group = study_moves(np.random.default_rng(3), 100_000)
    assert move["vmax"].min() >= 0.5 and move["vmax"].max() <= 5.0
    assert move["amax"].min() >= 1.0 and move["amax"].max() <= 50.0
    distance = np.abs(move["thetaf"] - move["theta0"])
    assert distance.min() >= 0.01 * (1 - 1e-12) and distance.max() <= 5.0 * (1 + 1e-12)
    assert np.all(np.abs(move["theta0"]) <= math.pi)
    assert np.all(np.abs(move["v0"]) <= move["vmax"]) and np.all(np.abs(move["vf"]) <= move["vmax"])
    rest, equal = group == 0, group == 1
    assert np.all(move["v0"][rest] == 0) and np.all(move["vf"][rest] == 0)
    assert np.all(move["v0"][equal] == move["vf"][equal])
    np.testing.assert_allclose(np.bincount(group) / 100_000, [1 / 3] * 3, atol=0.01)
    feasible = plan_batch(**move).feasible.mean()
    assert 0.5 < feasible < 0.7, feasible  # "about 60 %"


@pytest.fixture(scope="module")
def book_moves(params):
    return book_moves_as_printed(params)


def test_book_moves_are_the_experiments_moves(params, book_moves):
    """Check one row per Fig. 8 and gate segment move, with the experiments' inputs and profiles."""
    single = experiments.single_axis(params, kinds=("optimal_t",), substeps=1)
    gate = experiments.gate_move(params, kinds=("optimal_t",), substeps=1)
    segments = len(gate.durations_s)
    assert [m.label for m in book_moves] == ["Fig. 8 horizontal"] + [
        f"gate segment {i + 1} {axis}" for i in range(segments) for axis in AXES]
    column = AXES.index(experiments.FIGURE_AXES["fig8"])
    planned = [single.moves["optimal_t"].joint_profiles[column]] + [
        gate.moves["optimal_t"].joint_profiles[k].segments[i] for i in range(segments) for k in range(4)]
    limits = [single.limits] + [experiments.axis_limits(params)[k] for _ in range(segments) for k in range(4)]
    for move, profile, limit in zip(book_moves, planned, limits, strict=True):
        # the row's move is the one the experiment planned, and plan gives the experiment's profile
        np.testing.assert_allclose([move.theta0, move.thetaf, move.tf, move.v0, move.vf, move.vmax, move.amax],
                                   [profile.theta0, profile.thetaf, profile.tf, profile.v0, profile.vf,
                                    limit.vmax, limit.amax], rtol=1e-15, atol=0, err_msg=move.label)
        corrected = plan(**move.move)
        assert corrected == profile, move.label
        assert move.corrected_case == corrected.case and move.corrected_a == abs(corrected.a), move.label


def test_book_moves_agree_with_direct_calls(book_moves):
    """Check each row's printed result, setting and verdict against plan_as_printed and the study's rules."""
    for move in book_moves:
        m = move.move
        assert move.printed == plan_as_printed(**m), move.label
        assert (move.rule_ratio <= 1) == (move.printed.branch == "A"), move.label
        assert move.setting == setting_of(m), move.label
        assert move.why.startswith(move.setting + ": "), move.label
        q, p = move.printed.profile, plan(**m)
        names = {name.split(") ")[1] for name, _ in move.failures}
        assert ("other branch" in names) == ((move.printed.branch == "A") != (p.case == "triangle")), move.label
        assert ("feasible missed" in names) == (q is None), move.label
        assert move.correct == (not names), move.label
        for name, step in move.failures:
            assert f"{name}: {step}" in move.why, move.label


def test_book_moves_reference_values(book_moves):
    """Check Fig. 8's row by hand: a triangle of a = 4 D / tf**2 that the branch rule sends to Case B."""
    fig8 = book_moves[0]
    distance = fig8.thetaf - fig8.theta0
    assert fig8.setting == STUDY_SETTINGS[0] and distance > 0
    assert fig8.corrected_case == "triangle"
    assert fig8.corrected_a == pytest.approx(4 * distance / fig8.tf ** 2, rel=1e-12)
    # the rule: v0 + amax tf / 2 > vmax, so Case B, where eq. 15 with vc = vmax puts t2 = D/vmax < t1
    assert 0.5 * fig8.amax * fig8.tf > fig8.vmax
    assert (fig8.printed.branch, fig8.printed.equation, fig8.printed.profile) == ("B", "15", None)
    t1 = fig8.tf - distance / fig8.vmax
    assert f"t1 = {t1:.6g}, t2 = {distance / fig8.vmax:.6g}" in fig8.printed.reason
    assert fig8.failures == (("(a) other branch", "Case B chosen, the triangle is within vmax"),
                             ("(d) feasible missed", "eq. 15, accelerate-first triangle"))
    assert not fig8.correct


def test_book_rows_of_a_correct_and_a_wrong_move():
    """Check the rows' verdicts on moves the printed procedure gets right and wrong (eqs. 11 and 13)."""
    right, wrong, none = _book_rows(["right", "wrong", "none"], [
        dict(theta0=0.0, thetaf=1.0, tf=2.0, vmax=2.0, amax=1.0, v0=0.0, vf=0.0),   # eq. 11, a = 1
        dict(theta0=0.0, thetaf=2.0, tf=2.0, vmax=3.0, amax=2.0, v0=0.0, vf=1.0),   # eq. 13, printed root
        dict(theta0=0.0, thetaf=9.0, tf=1.0, vmax=1.0, amax=1.0, v0=0.0, vf=0.0)])  # no profile exists
    assert right.correct and right.why == "rest to rest, positive displacement: printed = corrected"
    assert (right.printed.equation, right.printed.profile.a, right.corrected_a) == ("11", 1.0, 1.0)
    assert not wrong.correct and wrong.printed.equation == "13" and wrong.printed.profile is not None
    assert ("(c) boundary broken", "eq. 13") in wrong.failures, wrong.failures
    assert wrong.why.startswith("different boundary velocities: ")
    assert none.corrected_case == "infeasible" and math.isnan(none.corrected_a) and not none.correct
    assert none.why == "rest to rest, positive displacement: no profile exists, and the printed procedure returns none"

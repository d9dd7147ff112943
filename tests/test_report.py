# test_report.py - the reproduction report: statuses computed from the checks, numbers from the studies
"""The reproduction report of :mod:`optaccel.report`.

Each claim's builder is a function of its check's numbers, so the rule
from numbers to status is tested on made-up evidence (every status a claim
can take), and the full report is run once against reference values: the
statuses and numbers the book shows today.
"""

import itertools
from types import SimpleNamespace

import pytest

from optaccel import experiments, optimality, paper, protocol, report
from optaccel.experiments import TIE_PCT

PEAKS = {"traditional_t": 110.5, "s_curve": 80.3, "optimal_t": 16.0}


def _lp_check(excess=(1.1e-5, 2e-7), short=0, found_impossible=0):
    """A made-up stratified check: every possible stratum has ``excess``, the first ``short`` has one move less."""
    quota = len(excess)
    strata = []
    for key in itertools.product(optimality.SHAPES, optimality.DIRECTIONS, optimality.DISPLACEMENTS):
        reason = optimality.IMPOSSIBLE_STRATA.get(key, "")
        values = () if reason else tuple(excess)
        if not reason and short:
            values, short = values[1:], short - 1
        move = dict(theta0=0.0, thetaf=1.0, tf=2.0, vmax=1.0, amax=1.0, v0=0.0, vf=0.0)
        strata.append(optimality.LPStratum(*key, reason, found_impossible if reason else 1000,
                                           (move,) * len(values), values))
    return optimality.LPCheck(tuple(strata), quota, 100, 20_000, 7)


@pytest.mark.parametrize("check, status, counts", [
    (_lp_check(), "reproduced (linear program)", "on 8 strata × 2 random moves"),
    (_lp_check(excess=(1.1e-5, -0.5)), "not reproduced", "on 8 strata × 2 random moves"),
    # within the solver's tolerance
    (_lp_check(excess=(1.1e-5, -0.9e-6)), "reproduced (linear program)", "on 8 strata × 2 random moves"),
    # a stratum short of its quota
    (_lp_check(short=1), "not reproduced", "on 8 strata of 1/2/2/2/2/2/2/2 random moves (quota 2)"),
    # an "impossible" stratum was reached
    (_lp_check(found_impossible=1), "not reproduced", "on 8 strata × 2 random moves"),
    # nothing compared is no evidence
    (_lp_check(excess=()), "not reproduced", "on 8 strata × 0 random moves"),
])
def test_least_acceleration_status(check, status, counts):
    """Check claim 1: reproduced only when every possible stratum is full and the LP is never below."""
    claim = report.least_acceleration_claim(check)
    assert claim.status == status, check
    assert counts in claim.result, claim.result
    assert f": {check.below} below by more than 1e-6;" in claim.result, claim.result
    found = sum(s.found for s in check.impossible)
    assert f"impossible: {found} of the 20000 random moves" in claim.result, claim.result


def setting_counts(correct_own, feasible_own, correct_other, feasible_other):
    """Made-up counts by setting: the paper's own setting, and v0 != vf; the others empty."""
    rows = []
    for name in paper.STUDY_SETTINGS:
        correct, feasible = ((correct_own, feasible_own) if name == paper.STUDY_SETTINGS[0] else
                             (correct_other, feasible_other) if name == paper.STUDY_SETTINGS[4] else (0, 0))
        missed = feasible - correct
        rows.append(paper.SettingCount(
            name, 2 * feasible, feasible, correct, correct,
            (("other branch", missed), ("feasible missed", missed)),
            (("other branch", (("Case B chosen, the triangle is within vmax", missed),) if missed else ()),
             ("feasible missed", (("eq. 15, accelerate-first triangle", missed),) if missed else ()))))
    return SimpleNamespace(n=1_000_000, printed_correct=correct_own + correct_other,
                           feasible=feasible_own + feasible_other, by_setting=tuple(rows))


def book_move(setting, correct):
    """A made-up row of optaccel.paper.book_moves_as_printed: only what the claim reads."""
    return SimpleNamespace(setting=setting, corrected_case="triangle", correct=correct)


@pytest.mark.parametrize("counts, book, optimal, status, note", [
    ((300, 300, 400, 400), [True, True], True, "reproduced (computation)", "Correct on every move"),
    ((300, 300, 400, 400), [True, False], True, "corrected", "Exact in the paper's own setting, wrong only"),
    ((300, 300, 100, 400), None, True, "corrected", "Exact in the paper's own setting, wrong only"),
    ((300, 300, 100, 400), [False, True], True, "corrected", "Wrong in the paper's own setting too: 0 of the "
                                                             "book's 1 moves in it correct."),
    ((100, 300, 100, 400), None, True, "corrected",
     "Wrong in the paper's own setting too: other branch 200 (Case B chosen, the triangle is within vmax); "
     "feasible missed 200 (eq. 15, accelerate-first triangle)."),
    ((100, 300, 100, 400), None, False, "not reproduced", "Wrong in the paper's own setting too"),
])
def test_printed_procedure_status(counts, book, optimal, status, note):
    """Check claim 2: corrected when the printed procedure fails anywhere; the note on the paper's setting."""
    study = setting_counts(*counts)
    book_moves = None if book is None else [book_move(paper.STUDY_SETTINGS[0], book[0]),
                                            book_move(paper.STUDY_SETTINGS[2], book[1])]
    claim = report.printed_procedure_claim(study, optimal, book_moves)
    assert claim.status == status, (counts, book, optimal)
    assert claim.note.startswith(note), claim.note
    correct, feasible = study.printed_correct, study.feasible
    assert f"{correct} of the {feasible} that have one ({correct / feasible:.1%}): {counts[0]} of {counts[1]} " \
           f"from rest to rest with positive displacement (the paper's setting)" in claim.result
    assert f"{counts[2]} of {counts[3]} with non-zero boundary velocities" in claim.result
    assert ("on the book's own moves" in claim.result) == (book is not None)
    if book is not None:
        assert f"on the book's own moves (Fig. 8, the gate segments) {sum(book)} of 2." in claim.result


@pytest.mark.parametrize("verdicts, status", [
    (("agrees", "agrees"), "reproduced (derivation)"),
    (("agrees", "differs"), "not reproduced"),
    (("differs", "agrees"), "not reproduced"),
])
def test_arm_geometry_status(verdicts, status):
    """Check claim 3: reproduced when SymPy finds both printed arm angles equal to the derived ones."""
    assert report.arm_geometry_claim(*verdicts).status == status, verdicts


@pytest.mark.parametrize("verdict, share, status", [
    ("agrees", report.NEGLIGIBLE_PCT, "reproduced (derivation)"),
    ("agrees", 5.6, "partly"),
    ("differs", 0.5, "not reproduced"),
])
def test_dynamics_status(verdict, share, status):
    """Check claim 4: partly when eq. 4 holds but the velocity terms are not negligible."""
    claim = report.dynamics_claim(verdict, share, "horizontal")
    assert claim.status == status, (verdict, share)
    assert f"reach {share:.1f} % of rated torque on the horizontal axis" in claim.result


@pytest.mark.parametrize("optimal, status", [
    (16.0, "reproduced (simulation)"),
    (80.3 + 0.5 * TIE_PCT, "reproduced (simulation)"),  # a tie within rounding counts as the lowest
    (80.4, "not reproduced"),
])
def test_single_axis_status(optimal, status):
    """Check claim 5: reproduced when the optimal T has the lowest simulated peak."""
    claim = report.single_axis_claim({**PEAKS, "optimal_t": optimal})
    assert claim.status == status, optimal


@pytest.mark.parametrize("optimal_peaks, curve_peaks, status", [
    ((13.8, 16.2, 51.5), None, "reproduced (simulation)"),
    ((13.8, 16.2, 51.5), (10.6, 19.0, 47.8), "reproduced (simulation)"),
    ((13.8, 16.2, 51.5), (10.6, 200.0, 47.8), "partly"),
    ((13.8, 16.2, 200.0), None, "partly"),
    ((100.0, 120.0, 200.0), None, "not reproduced"),
])
def test_axis_group_status(optimal_peaks, curve_peaks, status):
    """Check claim 6: reproduced on every axis under every reading, partly on some, not on none."""
    def group(values):
        return {axis: {**PEAKS, "optimal_t": value}
                for axis, value in zip(("waist", "horizontal", "vertical"), values, strict=True)}

    claim = report.axis_group_claim(group(optimal_peaks), 0.01,
                                    None if curve_peaks is None else group(curve_peaks))
    assert claim.status == status, (optimal_peaks, curve_peaks)
    assert claim.result.endswith("Via points met to 0.010 mm.")
    assert ("curve reading:" in claim.result) == (curve_peaks is not None), claim.result


def _study(margins, at_amax):
    """A protocol study whose cases have the given margins (optimal T at 10 %)."""
    cases = tuple(protocol.ProtocolCase(
        axis="waist", distance_fraction=0.25, duration_ratio=1.0 + i, accel_ratio=2.0, tf=1.0,
        optimal_acceleration=1.0, peak_torque_pct={"traditional_t": 10.0 + m, "s_curve": 10.0 + m,
                                                   "optimal_t": 10.0},
        monitor_peak_torque_pct={"traditional_t": 10.0, "s_curve": 10.0, "optimal_t": 10.0}, at_amax=amax)
        for i, (m, amax) in enumerate(zip(margins, at_amax, strict=True)))
    return protocol.ProtocolStudy(cases=cases, s_curve_min_accel_ratio={})


@pytest.mark.parametrize("margins, at_amax, status", [
    ((5.0, 1.0, 3.0), (True, False, True), "reproduced (simulation)"),
    ((5.0, -1.0, 3.0), (True, False, True), "partly"),
    ((-5.0, -1.0), (True, False), "not reproduced"),
])
def test_conclusion_status(margins, at_amax, status):
    """Check claim 7: the share of the protocol study's cases where the optimal T has the lowest peak."""
    study = _study(margins, at_amax)
    claim = report.conclusion_claim(study)
    assert claim.status == status, margins
    held = sum(m >= 0 for m, a in zip(margins, at_amax, strict=True) if a)
    assert f"Holds in {held} of {sum(at_amax)} single-axis moves" in claim.result, claim.result
    assert f"in {sum(m >= 0 for m in margins)} of {len(margins)} cases" in claim.result, claim.result


@pytest.fixture(scope="module")
def claims(params):
    return report.claims(params)


def test_report_today(claims):
    """Check the full report against the statuses the book shows (reference values)."""
    assert [claim.status for claim in claims] == [
        "reproduced (linear program)", "corrected", "reproduced (derivation)", "partly",
        "reproduced (simulation)", "reproduced (simulation)", "partly"]
    for claim in claims:
        assert claim.status in report.STATUSES, claim
        assert claim.row == (claim.claim, claim.evidence, claim.result, claim.status, claim.note)
        assert len(claim.row) == len(report.HEADER)
    assert f"on 8 strata × {report.LP_MOVES} random moves" in claims[0].result, claims[0].result
    assert ": 0 below by more than 1e-6;" in claims[0].result and "impossible: 0 of the" in claims[0].result
    assert "velocity terms reach 5.6 %" in claims[3].result
    study = protocol.protocol_study()
    assert claims[6].status == ("reproduced (simulation)" if not study.failures else "partly")
    paper_cases = [c for c in study.compared if c.at_amax]
    assert f"Holds in {sum(bool(c.holds) for c in paper_cases)} of {len(paper_cases)}" in claims[6].result


def test_report_numbers_come_from_the_studies(claims, params):
    """Check the printed-procedure and Fig. 8 numbers against the studies run independently."""
    study = paper.compare_with_corrected()
    assert f"On {study.n} random moves it returns a correct profile for {study.printed_correct} of the " \
           f"{study.feasible}" in claims[1].result
    own = study.by_setting[0]
    assert f"{own.printed_correct} of {own.feasible} from rest to rest with positive displacement" in claims[1].result
    book = paper.book_moves_as_printed(params)
    assert f"on the book's own moves (Fig. 8, the gate segments) {sum(m.correct for m in book)} of {len(book)}." \
        in claims[1].result
    peaks = experiments.single_axis(params).peak_torque_pct()
    assert claims[4].result == "Simulated peaks: " + ", ".join(f"{k} {v:.1f} %" for k, v in peaks.items()) + "."


def test_conclusion_note_is_computed_from_the_study_and_the_causes():
    """Check claim 7's note: the smallest-limit sentence and the causes' counts come from the evidence."""
    study = _study((5.0, -1.0, 3.0), (True, False, True))
    failing = [case for case in study.cases if case.holds is False]
    causes = tuple(protocol.FailureCause(case=case, margin_pct={"as simulated": case.margin_pct,
                                                                "inertia setting at the pose": 2.0,
                                                                "no torque feed-forward": -3.0},
                                         inertia_ratio=0.6) for case in failing)
    note = report.conclusion_claim(study, causes).note
    # every case is its own move here, all at the same limit: each is the move's smallest-limit case
    assert "lowest peak in 2 of 3 moves, by -1.0 to 5.0 points" in note, note
    assert ("Of the 1 failing cases, removing one cause restores the ordering in: "
            "'inertia setting at the pose' 1, 'no torque feed-forward' 0.") in note, note
    assert "removing one cause" not in report.conclusion_claim(study).note

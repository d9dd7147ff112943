# report.py - the reproduction report: each claim of the paper, checked
"""The reproduction report: the paper's claims against what the companion finds.

:func:`claims` runs the checks behind the book's reproduction report and
returns one :class:`Claim` per claim of the paper: the claim, the paper's
evidence for it, the companion's result (the numbers computed here), a
status and a note.  The status is computed from the check, never chosen by
hand; its values are :data:`STATUSES`.  Each claim has its own builder,
a function of the check's numbers only, so the rule that turns numbers into
a status can be tested without running the studies.

This module computes and words the report; it renders nothing
(:func:`optaccel.tables.html_table` does) and holds no algorithm of its own:
the checks are those of :mod:`optaccel.optimality`, :mod:`optaccel.paper`,
:mod:`optaccel.derivation.errata`, :mod:`optaccel.dynamics`,
:mod:`optaccel.experiments` and :mod:`optaccel.sensitivity`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from optaccel import experiments, optimality, paper, protocol, sensitivity
from optaccel.derivation.errata import errata
from optaccel.dynamics import joint_forces, transmission_ratios
from optaccel.parameters import AXES, load_parameters

__all__ = [
    "STATUSES",
    "HEADER",
    "LP_MOVES",
    "LP_SEED",
    "NEGLIGIBLE_PCT",
    "Claim",
    "claims",
]

#: The values of :attr:`Claim.status`, and what each means.
STATUSES = {
    "reproduced (linear program)": "an independent optimisation finds no better solution",
    "reproduced (derivation)": "SymPy derives the printed result",
    "reproduced (computation)": "the printed procedure is correct on every random move",
    "reproduced (simulation)": "the same conclusion on the simulated robot (an assumed model)",
    "corrected": "the printed procedure fails, the corrected one passes the check",
    "partly": "holds in part: the check fails for some cases or for a stated part",
    "not reproduced": "the check fails",
}

#: Column titles of the report's table, in the order of :class:`Claim`'s fields.
HEADER = ("claim", "the paper's evidence", "our result", "status", "why")

#: Moves per stratum of the linear-program check, and their seed (the defaults
#: of :func:`optaccel.optimality.lp_check`, so that report and book agree).
LP_MOVES = optimality.MOVES_PER_STRATUM
LP_SEED = optimality.CHECK_SEED

#: Velocity terms below this share of rated torque count as negligible [%].
NEGLIGIBLE_PCT = 1.0


@dataclass(frozen=True)
class Claim:
    """One claim of the paper and what the companion finds.

    Attributes
    ----------
    claim : str
        What the paper claims, with its section or figure.
    evidence : str
        The paper's evidence for it.
    result : str
        The companion's result, with the numbers of its check.
    status : str
        One of :data:`STATUSES`, computed from the check.
    note : str
        Why the status is what it is, or what qualifies it.
    """

    claim: str
    evidence: str
    result: str
    status: str
    note: str

    @property
    def row(self):
        """The claim as a row of the report's table (:data:`HEADER`)."""
        return (self.claim, self.evidence, self.result, self.status, self.note)


def claims(params=None):
    """Run every check of the reproduction report.

    Parameters
    ----------
    params : RobotParameters, optional
        The robot model of the simulated claims; default
        :func:`optaccel.parameters.load_parameters`.

    Returns
    -------
    tuple of Claim
        In the order of the paper: optimality, the printed procedure, the
        arm's geometry, the dynamics, Fig. 8, Figs. 9-12, the conclusion.
    """
    # with the default model, the studies are called with their defaults: within a book build
    # the chapters that show them and this report then share one computation (optaccel.buildcache)
    default_model = params is None
    params = load_parameters() if params is None else params
    least = least_acceleration_claim(optimality.lp_check())
    verdicts = {record.equation: record.verdict for record in errata()}
    gate = experiments.gate_move(params)
    share = _velocity_term_share(params, gate)
    worst = int(np.argmax(share))
    single = experiments.single_axis(params)
    group = {axis: gate.peak_torque_pct(axis) for axis in ("waist", "horizontal", "vertical")}
    curve = experiments.gate_move(params, reading="curve")
    curve_group = {axis: curve.peak_torque_pct(axis) for axis in ("waist", "horizontal", "vertical")}
    study = protocol.protocol_study() if default_model else protocol.protocol_study(params)
    causes = protocol.failure_causes() if default_model else protocol.explain_failures(study, params)
    return (
        least,
        printed_procedure_claim(paper.compare_with_corrected(), least.status != "not reproduced",
                                paper.book_moves_as_printed(params)),
        arm_geometry_claim(verdicts["2"], verdicts["3"]),
        dynamics_claim(verdicts["4"], float(share[worst]), AXES[worst]),
        single_axis_claim(single.peak_torque_pct()),
        axis_group_claim(group, gate.max_via_point_error_mm, curve_group),
        conclusion_claim(study, causes),
    )


def least_acceleration_claim(check):
    """Claim 1 (Sec. 2) from the linear-program check.

    Parameters
    ----------
    check : optaccel.optimality.LPCheck
        :func:`optaccel.optimality.lp_check`: the planner's ``|a|`` against
        the linear program, stratified by shape of move.

    Returns
    -------
    Claim
        ``"reproduced (linear program)"`` when every possible stratum has
        its full quota, no impossible stratum a move, and no move is below
        (:attr:`optaccel.optimality.LPCheck.holds`).
    """
    possible, quota = check.possible, check.moves_per_stratum
    counts = (f"{len(possible)} strata × {quota} random moves"
              if all(s.compared == quota for s in possible)
              else f"{len(possible)} strata of " + "/".join(str(s.compared) for s in possible)
              + f" random moves (quota {quota})")
    found = sum(s.found for s in check.impossible)
    tolerance = f"{optimality.BELOW_RTOL:.0e}".replace("e-0", "e-")  # 1e-6
    return Claim(
        "The T profile of least constant acceleration meets the move's distance, time and limits, "
        "and no profile needs less (Sec. 2).",
        "Argument and eqs. 9-15; no numerical check.",
        f"A linear program over all piecewise-constant profiles (N = {check.intervals}) against the "
        f"planner's |a| on {counts} (triangle or trapezoid, accelerating or decelerating first, D > 0, "
        f"= 0 or < 0): {check.below} below by more than {tolerance}; at most "
        f"{check.largest_excess:.1e} above (discretisation). The {len(check.impossible)} other strata (a "
        f"trapezoid with D = 0 or of the sign opposite its cruise) are impossible: {found} of the "
        f"{check.drawn} random moves drawn fall in them.",
        "reproduced (linear program)" if check.holds and check.compared else "not reproduced",
        "Holds for every shape once the corrected planner is used.")


def printed_procedure_claim(study, corrected_is_optimal, book_moves=None):
    """Claim 2 (Sec. 2): the procedure as printed.

    Parameters
    ----------
    study : PrintedStudy
        :func:`optaccel.paper.compare_with_corrected`.
    corrected_is_optimal : bool
        Whether the corrected planner passed the check of claim 1.
    book_moves : sequence of BookMove, optional
        :func:`optaccel.paper.book_moves_as_printed`; left out of the
        result (and of the status) when None.

    Returns
    -------
    Claim
        ``"reproduced (computation)"`` when the printed procedure is
        correct on every move that has a profile, random or the book's;
        ``"corrected"`` when it is not but the corrected planner is
        optimal; else ``"not reproduced"``.  The note says whether it is
        exact in the paper's own setting (rest to rest, positive
        displacement, :data:`optaccel.paper.STUDY_SETTINGS`) and, if not,
        which failures it has there.
    """
    book_moves = () if book_moves is None else tuple(book_moves)
    planned = [move for move in book_moves if move.corrected_case in ("triangle", "trapezoid")]
    book_correct = sum(move.correct for move in planned)
    if study.printed_correct == study.feasible and book_correct == len(planned):
        status = "reproduced (computation)"
    else:
        status = "corrected" if corrected_is_optimal else "not reproduced"
    setting = {row.setting: row for row in study.by_setting}
    own, negative, still = (setting[name] for name in paper.STUDY_SETTINGS[:3])
    moving = [setting[name] for name in paper.STUDY_SETTINGS[3:]]
    result = (f"On {study.n} random moves it returns a correct profile for {study.printed_correct} of the "
              f"{study.feasible} that have one ({study.printed_correct / study.feasible:.1%}): "
              f"{own.printed_correct} of {own.feasible} from rest to rest with positive displacement "
              f"(the paper's setting), {negative.printed_correct} of {negative.feasible} with negative "
              + (f"and {still.printed_correct} of {still.feasible} with no " if still.feasible else "")
              + f"displacement, {sum(r.printed_correct for r in moving)} of {sum(r.feasible for r in moving)} "
              "with non-zero boundary velocities")
    if book_moves:
        result += f"; on the book's own moves (Fig. 8, the gate segments) {book_correct} of {len(planned)}"
    causes = ("Eq. 13's denominator is misprinted, the branch rule is not the exact condition, and Case B "
              "only cruises at +vmax; see the errata and chapter 5.")
    own_book = [move for move in planned if move.setting == own.setting]
    own_book_correct = sum(move.correct for move in own_book)
    if status == "reproduced (computation)":
        note = "Correct on every move that has a profile."
    elif own.exact and own_book_correct == len(own_book):
        note = f"Exact in the paper's own setting, wrong only outside it. {causes}"
    else:
        steps = "; ".join(f"{kind} {count} ({step})" for kind, found in own.breakdown for step, count in found)
        book = f"{own_book_correct} of the book's {len(own_book)} moves in it correct" if own_book else ""
        note = f"Wrong in the paper's own setting too: {'; '.join(x for x in (steps, book) if x)}. {causes}"
    return Claim(
        "The procedure of Sec. 2 (branch rule, eqs. 11, 13, 15) computes that profile.",
        "The derivation as printed.",
        result + ".",
        status,
        note)


def arm_geometry_claim(verdict_2, verdict_3):
    """Claim 3 (Sec. 1): the arm angles of eqs. 2-3.

    Parameters
    ----------
    verdict_2, verdict_3 : str
        :attr:`optaccel.derivation.errata.Erratum.verdict` of eqs. 2 and 3.

    Returns
    -------
    Claim
        ``"reproduced (derivation)"`` when both agree.
    """
    return Claim(
        "Eqs. 2-3 give the arm angles from the two slider positions.", "Fig. 1 and the formulas.",
        f"Derived from the link definitions; SymPy finds the printed forms identical: eq. 2 {verdict_2}, "
        f"eq. 3 {verdict_3}.",
        "reproduced (derivation)" if verdict_2 == verdict_3 == "agrees" else "not reproduced",
        "In the configuration the formulas imply (stated in optaccel.derivation.arm).")


def dynamics_claim(verdict_4, share_pct, axis):
    """Claim 4 (Sec. 1): eq. 4, with the velocity terms neglected.

    Parameters
    ----------
    verdict_4 : str
        :attr:`optaccel.derivation.errata.Erratum.verdict` of eq. 4.
    share_pct : float
        Largest velocity-term torque of the gate move, % of rated torque.
    axis : str
        The axis where it occurs.

    Returns
    -------
    Claim
        ``"reproduced (derivation)"`` when eq. 4 agrees and ``share_pct``
        is at most :data:`NEGLIGIBLE_PCT`; ``"partly"`` when only eq. 4
        agrees.
    """
    if verdict_4 != "agrees":
        status = "not reproduced"
    else:
        status = "reproduced (derivation)" if share_pct <= NEGLIGIBLE_PCT else "partly"
    return Claim(
        "Lagrange's equations give Q = D(q) q'' + h(q, q') + G(q) (eq. 4), h negligible at low speed.",
        "Eqs. 1 and 4; eq. 5 missing; no numbers.",
        f"Eq. 4 derived with every entry (eq. 5 reconstructed) and checked numerically; in the gate move the "
        f"velocity terms reach {share_pct:.1f} % of rated torque on the {axis} axis "
        "(before transmission losses).",
        status,
        "The form holds; whether h is negligible depends on the speed -- the waist's turn pulls the "
        "horizontal slider outwards.")


def single_axis_claim(peaks):
    """Claim 5 (Fig. 8): the single axis's torque peaks.

    Parameters
    ----------
    peaks : dict of str to float
        Peak torque [% of rated] by kind (:data:`optaccel.experiments.KINDS`).

    Returns
    -------
    Claim
        ``"reproduced (simulation)"`` when the optimal T has the lowest
        peak (:attr:`optaccel.sensitivity.SensitivityCase.holds`).
    """
    holds = _lowest(peaks)
    return Claim(
        "Single axis (Fig. 8): the optimal T curve has the lowest torque peak.",
        "Measured P0-01 torque curves; no numbers.",
        "Simulated peaks: " + ", ".join(f"{k} {v:.1f} %" for k, v in peaks.items()) + ".",
        "reproduced (simulation)" if holds else "not reproduced",
        "Same ordering, by simulation on an assumed model, not by measurement.")


def axis_group_claim(group, via_error_mm, curve_group=None):
    """Claim 6 (Figs. 9-12): the torque peaks of the gate move.

    Parameters
    ----------
    group : dict of str to dict of str to float
        By axis, the peak torque [% of rated] by kind, under the segment
        reading of the continuous-curve command (the book's Figs. 9-12).
    via_error_mm : float
        Largest distance of the simulated path from a via point [mm].
    curve_group : dict of str to dict of str to float, optional
        The same under the curve reading (one spline through the points).

    Returns
    -------
    Claim
        ``"reproduced (simulation)"`` when the optimal T has the lowest
        peak on every axis under every reading given, ``"partly"`` when on
        some.
    """
    readings = {"segments": group} | ({} if curve_group is None else {"curve": curve_group})
    holds = [_lowest(peaks) for peaks in readings.values() for peaks in peaks.values()]
    result = " ".join(
        f"{name} reading: " + "; ".join(f"{axis} " + " / ".join(f"{v:.1f}" for v in p.values()) + " %"
                                        for axis, p in peaks.items()) + "."
        for name, peaks in readings.items())
    return Claim(
        "Axis group (Figs. 9-12): lowest torque peaks on the waist, horizontal and vertical axes.",
        "Measured P0-01 torque curves of the 8 s gate move; no numbers.",
        result + f" (traditional T / S curve / optimal T.) Via points met to {via_error_mm:.3f} mm.",
        _share_status(sum(holds), len(holds)),
        "Same ordering, simulated, under both readings of the continuous-curve command: rest-to-rest "
        "segments in joint space (the book's figures; the tool stops at the via points) and one spline "
        "through the points (the tool passes them); see the chapter on the axis group.")


def conclusion_claim(study, causes=()):
    """Claim 7 (conclusion): the optimal T makes the best use of the drives.

    Parameters
    ----------
    study : optaccel.protocol.ProtocolStudy
        The protocol study: every moving axis, distances, durations and
        the comparators' acceleration limit.
    causes : sequence of optaccel.protocol.FailureCause, optional
        :func:`optaccel.protocol.explain_failures` of the study's failing
        cases, for the note's sentence on what restores the ordering.

    Returns
    -------
    Claim
        ``"reproduced (simulation)"`` when it holds in every case,
        ``"partly"`` when in some.
    """
    compared = study.compared
    paper_cases = [c for c in compared if c.at_amax]
    held_paper = sum(bool(c.holds) for c in paper_cases)
    thresholds = "; ".join(f"{axis} up to {study.duration_threshold(axis, at_amax=True):g} x"
                           for axis in protocol.PROTOCOL_AXES if study.duration_threshold(axis, at_amax=True))
    return Claim(
        "The optimal T curve makes the best use of the drives (conclusion).",
        "The two experiments above.",
        f"Holds in {held_paper} of {len(paper_cases)} single-axis moves at the paper's protocol (comparators at "
        f"amax)" + (f", failing with almost no spare time ({thresholds} the shortest time)" if thresholds else "")
        + f"; in {len(compared) - len(study.failures)} of {len(compared)} cases over the comparators' "
        f"acceleration (protocol chapter); {len(study.clear_failures)} fail by more than the simulation's "
        f"timing resolution ({study.timing_resolution_pct:.1f} points).",
        _share_status(len(compared) - len(study.failures), len(compared)),
        _conclusion_note(study, causes))


def _conclusion_note(study, causes):
    """Claim 7's note: the gap's dependence on the protocol, and the checked causes, from the evidence."""
    lowest = study.at_smallest_limit
    note = ("The size of the gap is set by the comparators' acceleration and the spare time (protocol chapter)"
            + (f": with the comparators at their smallest feasible acceleration the optimal T has the lowest "
               f"peak in {sum(bool(c.holds) for c in lowest)} of {len(lowest)} moves, by "
               f"{min(c.margin_pct for c in lowest):.1f} to {max(c.margin_pct for c in lowest):.1f} points"
               if lowest else "") + ". ")
    if causes:
        names = [name for name in causes[0].margin_pct if name != "as simulated"]
        restored = ", ".join(f"'{name}' {sum(name in c.restored_by for c in causes)}" for name in names)
        note += (f"Of the {len(causes)} failing cases, removing one cause restores the ordering in: "
                 f"{restored}. ")
    return note + "The optimal curve also costs more energy and tracks worse (chapter 'The trade-off')."


def _share_status(held, compared):
    """The status of a simulated claim that holds in ``held`` of ``compared`` cases."""
    if compared and held == compared:
        return "reproduced (simulation)"
    return "partly" if held else "not reproduced"


def _lowest(peaks):
    """Whether the optimal T has the lowest peak, by the sensitivity studies' rule."""
    return sensitivity.SensitivityCase("report", "", "", dict(peaks)).holds is True


def _velocity_term_share(params, gate):
    """Largest motor torque of the velocity terms ``h`` in the gate move, % of rated, per axis."""
    move = gate.moves["optimal_t"]
    t = np.linspace(0.0, gate.duration_s, 2001)
    q, qd, qdd = (np.stack([profile.sample(t)[k] for profile in move.joint_profiles], axis=-1)
                  for k in range(3))
    velocity_terms = joint_forces(params, q, qd, qdd) - joint_forces(params, q, np.zeros_like(qd), qdd)
    rated = np.array([params.axis(name).motor.rated_torque_nm for name in AXES])
    return np.max(np.abs(velocity_terms / transmission_ratios(params)), axis=0) / rated * 100

# test_robustness.py - the planner at the edges: extreme magnitudes, strict types, sampling, memory
"""Robustness of every entry point at the edges of its input.

The contract: a move gets a profile, an ``InfeasibleError`` or another
``ValueError`` that names the argument (or says "express the move in other
units"), never a NaN, an infinity or another exception type; ``plan`` and
``plan_batch`` (and ``plan_as_printed`` and its batch) give every row the
same verdict.  A seeded fuzz over the whole double range checks it at
volume; the cases of issue 9 are pinned one by one.
"""

import decimal
import fractions
import math
import tracemalloc

import numpy as np
import pytest
from conftest import row

import optaccel
from optaccel import InfeasibleError, SProfile, plan, plan_batch
from optaccel.comparators import s_curve, time_optimal_s_curve, traditional_t
from optaccel.paper import plan_as_printed, plan_as_printed_batch
from optaccel.planner import BATCH_CASES, _valid_moves, feasible_durations, min_time
from optaccel.profiles import SegmentedProfile

BASE = dict(theta0=0.0, thetaf=1.0, tf=2.0, vmax=2.0, amax=4.0)


def verdict(**move):
    """The case plan gives, "infeasible" or "invalid" (another ValueError); any other exception escapes."""
    try:
        p = plan(**move)
    except InfeasibleError as exc:
        assert "\n" not in str(exc) and math.isfinite(exc.min_time), (move, str(exc))
        assert exc.limit in ("velocity", "acceleration") and exc.next_time >= exc.min_time, move
        # bang to +-vmax, cruise, bang: never longer than |D|/vmax + 8 vmax/amax
        bound = abs(move["thetaf"] - move["theta0"]) / move["vmax"] + 8 * move["vmax"] / move["amax"]
        assert exc.min_time <= bound * (1 + 1e-9), (move, exc.min_time, bound)
        return "infeasible"
    except ValueError as exc:
        assert "\n" not in str(exc), (move, str(exc))
        return "invalid"
    assert np.isfinite([p.t1, p.t2, p.a, p.vc]).all(), (move, p)
    return p.case


# -- the cases of issue 9, section 1 -------------------------------------------------------

@pytest.mark.parametrize("move, needle", [
    # v0 + vf overflowed: t1 = t2 = a = nan as a "trapezoid"
    (dict(theta0=0.0, thetaf=0.0, tf=1.0, vmax=1e308, amax=1.0, v0=1e308, vf=1e308), "vmax"),
    # vmax/amax underflowed to 0: ZeroDivisionError in plan, min_time, feasible_durations
    (dict(theta0=0.0, thetaf=1.0, tf=1.0, vmax=1e-300, amax=1e30), "vmax/amax"),
    # StopIteration from an empty list of feasible intervals
    (dict(theta0=0.0, thetaf=-1e70, tf=1e121, vmax=1e143, amax=1e-187, v0=-1e143, vf=-1e143),
     "vmax/amax"),
    # OverflowError converting the int
    (dict(theta0=0, thetaf=10 ** 400, tf=1, vmax=1, amax=1), "thetaf"),
    (dict(theta0=0.0, thetaf=1.0, tf=1e-310, vmax=1.0, amax=1.0), "tf"),
    (dict(theta0=-1e308, thetaf=1e308, tf=1.0, vmax=1.0, amax=1.0), "thetaf - theta0"),
    (dict(theta0=0.0, thetaf=1e308, tf=1.0, vmax=1e-10, amax=1e-10), "cruise time"),
])
def test_issue_cases_raise_a_value_error_naming_the_cause(move, needle):
    """Check each reported case: a one-line ValueError naming the cause, in every entry point."""
    for call in (lambda: plan(**move), lambda: plan_as_printed(**move),
                 lambda: traditional_t(**move), lambda: s_curve(jmax=1.0, **move)):
        with pytest.raises(ValueError, match=needle) as info:
            call()
        assert not isinstance(info.value, InfeasibleError) and "\n" not in str(info.value), move
    without_tf = {k: v for k, v in move.items() if k != "tf"}
    for call in (min_time, feasible_durations):
        if needle != "tf":
            with pytest.raises(ValueError, match=needle):
                call(**without_tf)
    batch_move = {k: (float("inf") if isinstance(v, int) and abs(v) > 1e308 else v) for k, v in move.items()}
    assert plan_batch(**batch_move).case[()] == "invalid", move
    assert plan_batch(**{k: np.array([v], dtype=object) for k, v in move.items()}).case[0] == "invalid"
    assert plan_as_printed_batch(**batch_move).reason[()] == "invalid input", move


def test_shortest_time_across_hundreds_of_binades():
    """Check min_time when a tiny v0 puts the sign switch of w at 1e292 s (bisection used to stop at 6e231)."""
    move = dict(theta0=0.0, thetaf=-62.0, vmax=0.125, amax=5.0, v0=-5.939044274099515e-291, vf=0.0)
    # cruise at -vmax with full ramps: |D|/vmax + vmax/amax
    assert min_time(**move) == pytest.approx(496.025, rel=1e-12)
    plan(tf=min_time(**move), **move)


def test_printed_batch_and_plan_share_the_rule():
    """Check issue 8's example: tf = 1e-310 is invalid for plan_as_printed and its batch alike."""
    move = dict(theta0=0.0, thetaf=1.0, tf=1e-310, vmax=1.0, amax=1.0)
    with pytest.raises(ValueError, match="tf"):
        plan_as_printed(**move)
    assert plan_as_printed_batch(**move).reason[()] == "invalid input"
    assert plan_batch(**move).case[()] == "invalid"


def test_barely_infeasible_message_does_not_contradict_itself():
    """Check that |a| just above amax is printed with the digits that show it (issue 9)."""
    move = dict(theta0=0.0, thetaf=1.0, vmax=10.0, amax=2.0)
    shortest = min_time(**move)
    with pytest.raises(InfeasibleError) as info:
        plan(tf=shortest * (1 - 1e-11), **move)
    text = str(info.value)
    needed = float(text.split("|a| = ")[1].split(" ")[0])
    limit = float(text.split("amax = ")[1].split(" ")[0])
    assert needed > limit == 2.0, text
    asked = float(text.split("tf = ")[1].split(" ")[0])
    first = float(text.split("shortest feasible tf is ")[1].split(" ")[0])
    assert asked < first, text


# -- strict numeric types (issue 9, section 2) -------------------------------------------------

SCALAR_CALLS = {
    "plan": lambda **m: plan(**m),
    "min_time": lambda tf, **m: min_time(**m),
    "feasible_durations": lambda tf, **m: feasible_durations(**m),
    "traditional_t": lambda **m: traditional_t(**m),
    "s_curve": lambda **m: s_curve(jmax=50.0, **m),
    "time_optimal_s_curve": lambda tf, **m: time_optimal_s_curve(jmax=50.0, **m),
    "plan_as_printed": lambda **m: plan_as_printed(**m),
}

NOT_REAL = ["1_0", "2", b"2", True, np.bool_(True), 1 + 0j, np.complex64(2), np.array([2.0]),
            np.ma.masked_array(2.0), None, [2.0]]


@pytest.mark.parametrize("name, argument", [
    (name, argument) for name in SCALAR_CALLS for argument in ("thetaf", "vmax", "tf")
    if argument != "tf" or name not in ("min_time", "feasible_durations", "time_optimal_s_curve")])
@pytest.mark.parametrize("bad", NOT_REAL, ids=repr)
def test_scalar_entry_points_refuse_what_is_not_a_real_number(name, argument, bad):
    """Check str, bytes, bool, complex, arrays and None: a ValueError naming the argument."""
    with pytest.raises(ValueError, match=argument) as info:
        SCALAR_CALLS[name](**(BASE | {argument: bad}))
    assert "must be a real number" in str(info.value) and "\n" not in str(info.value)


class Meters:
    """A quantity that converts to float, as a units library's might."""

    def __float__(self):
        return 2.0


@pytest.mark.parametrize("name", list(SCALAR_CALLS))
@pytest.mark.parametrize("good", [2, 2.0, np.float32(2.0), np.int64(2), np.uint8(2), np.array(2.0),
                                  fractions.Fraction(2), decimal.Decimal("2"), Meters()], ids=repr)
def test_scalar_entry_points_accept_real_numbers(name, good):
    """Check int, float, numpy real scalars, a 0-d array and __float__ objects: as the float 2.0."""
    reference = SCALAR_CALLS[name](**(BASE | {"vmax": 2.0}))
    assert SCALAR_CALLS[name](**(BASE | {"vmax": good})) == reference


BATCH_CALLS = {"plan_batch": plan_batch, "plan_as_printed_batch": plan_as_printed_batch}


@pytest.mark.parametrize("name", list(BATCH_CALLS))
@pytest.mark.parametrize("bad", ["2", b"2", True, 1 + 0j, np.array(["1", "2"]), np.array([1 + 1j, 2.0]),
                                 np.array([True, False]), np.ma.masked_array([1.0, 2.0], [0, 1]),
                                 np.array([1.0, "x"], dtype=object), np.array(["2020-01-01"], "M8[D]")],
                         ids=repr)
def test_batch_entry_points_refuse_what_is_not_real_numbers(name, bad):
    """Check that complex parts are not dropped and masked rows not planned: a ValueError naming the argument."""
    with pytest.raises(ValueError, match="amax"):
        BATCH_CALLS[name](**(BASE | {"amax": bad}))


def test_batch_accepts_real_arrays_of_any_real_dtype():
    """Check int, unsigned, float32 and object arrays of Fractions and huge ints, row by row."""
    reference = plan_batch(**(BASE | {"amax": np.array([4.0, 8.0])}))
    for amax in (np.array([4, 8]), np.array([4, 8], dtype=np.uint16), np.array([4, 8], dtype=np.float32),
                 np.array([fractions.Fraction(4), fractions.Fraction(8)], dtype=object), [4, 8]):
        result = plan_batch(**(BASE | {"amax": amax}))
        np.testing.assert_array_equal(result.a, reference.a, err_msg=repr(amax))
    huge = plan_batch(**(BASE | {"thetaf": np.array([1, 10 ** 400, -10 ** 400], dtype=object)}))
    assert list(huge.case) == [reference.case[0], "invalid", "invalid"]


# -- the sampling contract -----------------------------------------------------------------

def every_kind_of_profile():
    move = dict(theta0=0.0, thetaf=1.0, tf=2.0, vmax=2.0, amax=4.0)
    optimal = plan(**move)
    return [optimal, traditional_t(**move), s_curve(jmax=50.0, **move),
            SegmentedProfile((optimal, plan(1.0, 0.0, 1.0, vmax=2.0, amax=4.0)))]


@pytest.mark.parametrize("profile", every_kind_of_profile(), ids=lambda p: type(p).__name__)
def test_every_profile_samples_only_inside_its_duration(profile):
    """Check one contract for all: t outside [0, duration] (or NaN) raises, the rounding slack is clipped."""
    duration = profile.duration
    for t in (-1e-3 * duration, duration * (1 + 1e-6), math.nan, [0.0, 99.0]):
        with pytest.raises(ValueError, match="sample times"):
            profile.sample(t)
    inside = profile.sample([0.0, duration * (1 + 1e-12)])
    end = profile.sample(duration)
    for x, y in zip(inside, end, strict=True):
        assert x[-1] == y, profile
    assert profile.peak_velocity > 0 and profile.peak_acceleration > 0 and profile.peak_jerk > 0


def test_segmented_profile_keeps_its_old_import():
    """Check that optaccel.experiments.SegmentedProfile is the class of optaccel.profiles."""
    from optaccel import experiments

    assert experiments.SegmentedProfile is SegmentedProfile
    with pytest.raises(ValueError, match="segments"):
        SegmentedProfile(())


def test_ruckig_failures_are_one_line_value_errors():
    """Check that a move Ruckig cannot compute gives a one-line ValueError, not a RuckigError dump."""
    move = dict(theta0=4.665924828853348e+79, thetaf=3.5948566991329116e+79, vmax=1.7120384011535594e+40,
                amax=3.2107923774207325, v0=1.1339759896067443e+38, vf=0.0)
    for call in (lambda: time_optimal_s_curve(jmax=1.0, **move), lambda: s_curve(tf=4.14e41, jmax=1.0, **move)):
        with pytest.raises(ValueError, match="Ruckig could not plan the move") as info:
            call()
        assert "\n" not in str(info.value) and type(info.value) is ValueError
    with pytest.raises(ValueError, match="jmax must be a real number"):
        s_curve(jmax="50", **BASE)


# -- memory (issue 9, section 6) ----------------------------------------------------------------

def test_plan_batch_does_not_copy_broadcast_inputs():
    """Check the peak memory of plan_batch beyond its inputs: at most 48 bytes per row (the result is 41)."""
    n = 200_000
    thetaf = np.linspace(0.1, 1.0, n)
    for move in (dict(theta0=0.0, thetaf=thetaf, tf=1.5, vmax=2.0, amax=4.0, v0=0.0, vf=0.0),
                 dict(theta0=0.0, thetaf=thetaf[:400], tf=np.linspace(1, 2, 500)[:, None], vmax=2.0, amax=4.0)):
        tracemalloc.start()
        try:
            plan_batch(**move)
            peak = tracemalloc.get_traced_memory()[1]
        finally:
            tracemalloc.stop()
        assert peak / n <= 48, f"{peak / n:.1f} bytes per row for shapes {[np.shape(v) for v in move.values()]}"


# -- the whole double range, at volume ---------------------------------------------------------------

def full_range_moves(rng, n):
    """Moves over the whole double range: half with independent magnitudes, half with related ones.

    Magnitudes are ``10**U`` with exponents from -320 to 308 (subnormals
    included); boundary velocities are 0, +vmax, -vmax or uniform in
    ``[-vmax, vmax]``, a quarter each; one move in twenty is null.
    """
    half = n // 2
    exponent = rng.uniform(-320, 308, (5, half))
    independent = 10.0 ** exponent
    length, time = 10.0 ** rng.uniform(-320, 308, n - half), 10.0 ** rng.uniform(-320, 308, n - half)
    with np.errstate(all="ignore"):
        scale = lambda: 10.0 ** rng.uniform(-3, 3, n - half)  # noqa: E731
        related = np.stack([length, length, time * scale(), length / time * scale(),
                            length / time / time * scale()])
    theta0, thetaf, tf, vmax, amax = np.concatenate([independent, related], axis=1)
    theta0 = theta0 * rng.choice([-1.0, 0.0, 1.0], n, p=[0.45, 0.1, 0.45])
    thetaf = np.where(rng.random(n) < 0.05, theta0, thetaf * rng.choice([-1.0, 1.0], n))

    def boundary():
        kind = rng.integers(0, 4, n)
        return np.select([kind == 0, kind == 1, kind == 2], [0.0, vmax, -vmax], rng.uniform(-1, 1, n) * vmax)

    return dict(theta0=theta0, thetaf=thetaf, tf=tf, vmax=vmax, amax=amax, v0=boundary(), vf=boundary())


def test_full_range_fuzz_plan_and_plan_batch_agree():
    """Check 100 000 moves over the double range: only ValueErrors, finite profiles, one verdict per row."""
    n = 100_000
    move = full_range_moves(np.random.default_rng(2026), n)
    batch = plan_batch(**move)
    assert set(batch.case.ravel()) <= set(BATCH_CASES)
    ok = batch.feasible
    assert np.isfinite(np.stack([batch.t1[ok], batch.t2[ok], batch.a[ok], batch.vc[ok]])).all()
    assert np.isnan(batch.a[~ok]).all()
    counts = {case: int((batch.case == case).sum()) for case in BATCH_CASES}
    assert min(counts.values()) >= 100, counts  # every verdict occurs
    for i in range(n):
        args = row(move, i)
        assert verdict(**args) == batch.case[i], args


def test_full_range_fuzz_values_and_printed_procedure():
    """Check the profiles of plan and plan_batch agree (rtol 1e-11), and the printed procedure's validity."""
    move = full_range_moves(np.random.default_rng(7), 20_000)
    batch = plan_batch(**move)
    printed = plan_as_printed_batch(**move)
    # the same rule of a valid move; plan also refuses a profile whose acceleration underflows
    with np.errstate(all="ignore"):
        refused = ~_valid_moves(*(move[k] for k in ("theta0", "thetaf", "tf", "vmax", "amax", "v0", "vf")))
    np.testing.assert_array_equal(printed.reason == "invalid input", refused)
    assert np.all(batch.case[refused] == "invalid")
    for i in np.flatnonzero(batch.feasible):
        args = row(move, i)
        p = plan(**args)
        np.testing.assert_allclose([p.t1, p.t2, p.a, p.vc],
                                   [batch.t1[i], batch.t2[i], batch.a[i], batch.vc[i]],
                                   rtol=1e-11, atol=0, err_msg=str(args))
    for i in range(0, 20_000, 10):
        args = row(move, i)
        try:
            result = plan_as_printed(**args)
        except ValueError:
            assert printed.reason[i] == "invalid input", args
            continue
        assert printed.reason[i] != "invalid input", args
        if result.profile is not None:
            assert np.isfinite([result.profile.t1, result.profile.t2, result.profile.a]).all(), args


def test_public_names():
    """Check the names this module relies on stay exported."""
    assert optaccel.SProfile is SProfile and BATCH_CASES == ("triangle", "trapezoid", "infeasible", "invalid")

# test_errata_evidence.py - the evidence behind the errata's one "differs" (eq. 13)
"""Tests of the extracted-text quotes and of eq. 13's counterexample."""

from pathlib import Path

import numpy as np
import pytest

from optaccel.derivation.errata import EXTRACTED, EXTRACTED_SOURCE, eq13_counterexample

#: Where the paper's extracted text lives on the project's machines (not in the repository).
SOURCE = Path("/work/shared/paper") / EXTRACTED_SOURCE


@pytest.mark.skipif(not SOURCE.exists(), reason=f"the paper's extracted text {SOURCE} is not here")
@pytest.mark.parametrize("equation", sorted(EXTRACTED))
def test_quotes_are_verbatim_lines_of_the_extracted_text(equation):
    """Check each quote is exactly the lines it names, and ends with the equation's number."""
    first, last, text = EXTRACTED[equation]
    lines = SOURCE.read_text().split("\n")
    assert "\n".join(lines[first - 1:last]) == text, (equation, lines[first - 1:last])
    assert text.endswith(f"({equation})"), (equation, text)


def test_the_printed_roots_are_no_roots_and_do_not_scale():
    """Check the reference move: derived t1 = +-sqrt(2) roots of eq. 10, printed +-sqrt(2)/2 not."""
    check = eq13_counterexample()
    np.testing.assert_allclose(sorted(check.derived), [-np.sqrt(2), np.sqrt(2)], rtol=1e-15)
    np.testing.assert_allclose(sorted(check.printed), [-np.sqrt(2) / 2, np.sqrt(2) / 2], rtol=1e-15)
    np.testing.assert_allclose(check.derived_residual, 0.0, atol=1e-15)
    np.testing.assert_allclose(check.printed_residual, -1.5, rtol=1e-15)
    np.testing.assert_allclose(check.derived_slow, np.multiply(check.derived, 2), rtol=1e-15)
    np.testing.assert_allclose(check.printed_slow, check.printed, rtol=1e-15)


@pytest.mark.parametrize("seed", range(6))
def test_derived_roots_scale_with_time_and_solve_eq_10(seed):
    """Check on random rational moves: derived roots scale by the factor, printed ones fail eq. 10."""
    rng = np.random.default_rng(seed)
    theta0, thetaf, v0, vf = (int(x) for x in rng.integers(-5, 6, size=4))
    vf = vf if vf != v0 else v0 + 1
    tf, scale = int(rng.integers(1, 5)), int(rng.integers(2, 5))
    check = eq13_counterexample(theta0, thetaf, tf, v0, vf, scale)
    move = (theta0, thetaf, tf, v0, vf, scale)
    np.testing.assert_allclose(check.derived_residual, 0.0, atol=1e-9, err_msg=str(move))
    np.testing.assert_allclose(check.derived_slow, np.multiply(check.derived, scale), rtol=1e-12,
                               err_msg=str(move))
    assert not np.allclose(check.printed_slow, np.multiply(check.printed, scale), rtol=1e-6), move


@pytest.mark.parametrize("arguments, word", [((0, 1, 0, 0, 1), "tf"), ((0, 1, 1, 1, 1), "vf"),
                                             ((0, 1, 1, 0, 1, 1), "scale")])
def test_bad_moves_are_refused(arguments, word):
    """Check a non-positive tf, vf = v0 and a scale below 2 raise a ValueError naming the argument."""
    with pytest.raises(ValueError, match=word):
        eq13_counterexample(*arguments)

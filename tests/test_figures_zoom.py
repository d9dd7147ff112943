# test_figures_zoom.py - the helpers behind the zoom panels of Figs. 8, 10-12 and Fig. 9's spread
"""Tests of the pulse windows and the path spread that the torque and path figures show."""

from types import SimpleNamespace

import numpy as np
import pytest

from optaccel import figures


def moves_with_pulses(first_s, last_s, width_s=0.06):
    time = np.linspace(0.0, 3.0, 3001)
    torque = np.where((time >= first_s) & (time < first_s + width_s), 100.0, 5.0)
    torque = np.where((time > last_s - width_s) & (time <= last_s), -90.0, torque)
    response = SimpleNamespace(time_s=time, torque_pct=torque)
    return {"traditional_t": SimpleNamespace(responses={"waist": response})}


@pytest.mark.parametrize("first_s, last_s", [(0.0, 2.5), (0.7, 1.9), (1.2, 2.95)])
def test_pulse_windows_hold_the_first_and_the_last_pulse(first_s, last_s):
    """Check each zoom window contains its whole pulse, with the margin before and after."""
    windows = figures._pulse_windows(moves_with_pulses(first_s, last_s), "waist")
    start, end = windows["first"]
    assert start < first_s and end > first_s + 0.06, (first_s, windows)
    start, end = windows["last"]
    assert start < last_s - 0.06 and end > last_s, (last_s, windows)


@pytest.mark.parametrize("offset_mm", [0.0, 0.4, 1.3, 7.0])
def test_path_spread_is_the_largest_distance_between_curves(offset_mm):
    """Check shifted copies of a path, sampled at other times, give the shift as the spread."""
    s = np.linspace(0.0, 1.0, 40001)
    base = np.stack([2.0 * np.cos(s), 2.0 * np.sin(s), 0.2 * s], axis=-1)
    later = np.stack([2.0 * np.cos(s ** 2), 2.0 * np.sin(s ** 2), 0.2 * s ** 2], axis=-1)  # same curve
    shifted = base + np.array([0.0, 0.0, offset_mm * 1e-3])
    experiment = SimpleNamespace(actual_path_m={"a": base, "b": later, "c": shifted})
    np.testing.assert_allclose(figures._path_spread_mm(experiment), offset_mm, atol=0.1,
                               err_msg=f"offset {offset_mm} mm")

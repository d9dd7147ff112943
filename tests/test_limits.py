# test_limits.py - the planning limits moved out of the experiments: one object under both names
"""The module :mod:`optaccel.limits` and the old names under :mod:`optaccel.experiments`."""

import re
import subprocess
import sys

import pytest

from optaccel import experiments, limits
from optaccel.experiments import BEYOND_KINDS, KINDS
from optaccel.parameters import load_parameters

MOVED = ("JERK_TIME_S", "AxisLimits", "axis_limits", "comparator_limits", "plan_profile")


@pytest.mark.parametrize("name", MOVED)
def test_moved_name_is_the_same_object_in_both_modules(name):
    """Check each moved name is importable from both modules and is one object."""
    namespace = {}
    exec(f"from optaccel.experiments import {name} as old\nfrom optaccel.limits import {name} as new", namespace)
    assert namespace["old"] is namespace["new"], name
    assert getattr(experiments, name) is getattr(limits, name), name


@pytest.mark.parametrize("name", MOVED)
def test_moved_name_is_documented_once(name):
    """Check each moved name is public in optaccel.limits only (the API page documents it once)."""
    assert name in limits.__all__, name
    assert name not in experiments.__all__, name


def test_plan_profile_knows_exactly_the_experiments_kinds():
    """Check plan_profile plans every kind of the experiments and names exactly those when refusing one."""
    params = load_parameters()
    lim = limits.axis_limits(params)[1]
    for kind in KINDS + BEYOND_KINDS:
        profile = limits.plan_profile(kind, 0.1, 0.3, 2.5, lim)
        assert profile.duration == pytest.approx(2.5, rel=1e-12), kind
    with pytest.raises(ValueError, match=re.escape(f"one of {KINDS + BEYOND_KINDS}, got 'optimal'")):
        limits.plan_profile("optimal", 0.1, 0.3, 2.5, lim)


def test_limits_does_not_import_the_experiments():
    """Check optaccel.limits imports without optaccel.experiments (no import cycle)."""
    code = "import sys, optaccel.limits; print('optaccel.experiments' in sys.modules)"
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert result.stdout.strip() == "False", result.stdout + result.stderr

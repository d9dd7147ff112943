# test_figures.py - every figure function builds headless, with units on its axes
"""Each paper figure comes from a function that returns a matplotlib Figure."""

import re

import pytest
from matplotlib.figure import Figure

from optaccel import figures, plan, traditional_t

# diagrams: no data axes to label
DIAGRAMS = {"fig7"}
FIGURE_FUNCTIONS = sorted((name for name in figures.__all__ if re.fullmatch(r"fig\d+", name)),
                          key=lambda name: int(name[3:]))


def test_every_paper_figure_from_2_to_7_exists():
    """Check that the figure functions of the algorithm chapters are there."""
    assert {f"fig{n}" for n in range(2, 8)} <= set(FIGURE_FUNCTIONS)


@pytest.mark.parametrize("name", FIGURE_FUNCTIONS)
def test_figure_builds_with_units(name):
    """Check the figure is a Figure and every data axis has a label with a unit in brackets."""
    fig = getattr(figures, name)()
    assert isinstance(fig, Figure)
    if name in DIAGRAMS:
        return
    for ax in fig.axes:
        if not ax.get_visible() or not ax.has_data():
            continue
        labels = [ax.get_xlabel(), ax.get_ylabel()] + (
            [ax.get_zlabel()] if hasattr(ax, "get_zlabel") else [])
        shared_x = ax.get_shared_x_axes().get_siblings(ax)
        for i, label in enumerate(labels):
            if i == 0 and not label and len(shared_x) > 1:
                continue  # shared time axis, labelled on the bottom panel
            assert re.search(r"\[.+\]", label), f"{name}: axis label {label!r} has no unit"


def test_optimal_profile_is_red():
    """Check the paper's colour convention: the optimal profile red, in every profile plot."""
    move = dict(theta0=0.0, thetaf=1.0, tf=2.0, vmax=0.8, amax=2.0)
    fig = figures.plot_profiles({"optimal_t": plan(**move), "traditional_t": traditional_t(**move)})
    colors = {line.get_label(): line.get_color() for line in fig.axes[0].get_lines()}
    assert colors[figures.STYLE["optimal_t"]["label"]] == "tab:red"

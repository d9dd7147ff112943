# figures.py - matplotlib figures of optaccel's results, one function per figure
"""Figures, each a function returning a :class:`matplotlib.figure.Figure`.

Computation lives in the other modules; this one only draws what they
return, so that tests can build every figure headless.  One style
throughout: the optimal T profile in red, as in the paper.
"""

from __future__ import annotations

import numpy as np

__all__ = ["STYLE", "plot_profiles"]

#: Colour and line style per profile kind; the optimal profile is red as in the paper.
STYLE = {
    "optimal_t": dict(color="tab:red", linestyle="-", label="optimal-acceleration T"),
    "traditional_t": dict(color="tab:blue", linestyle="--", label="traditional T"),
    "s_curve": dict(color="tab:green", linestyle="-.", label="S curve"),
}


def plot_profiles(profiles, *, samples=801, units=("rad", "s")):
    """Position, velocity and acceleration of several profiles against time.

    Parameters
    ----------
    profiles : dict of str to Profile
        Keyed by kind (a key of :data:`STYLE`, or any label).
    samples : int
        Sample points per profile.
    units : (str, str)
        Position and time units for the axis labels.

    Returns
    -------
    matplotlib.figure.Figure
    """
    import matplotlib.pyplot as plt

    length, time = units
    fig, axes = plt.subplots(3, 1, figsize=(7.0, 6.5), sharex=True, layout="constrained")
    for key, profile in profiles.items():
        style = STYLE.get(key, dict(label=key))
        t = np.linspace(0.0, profile.duration, samples)
        for ax, values in zip(axes, profile.sample(t)):
            ax.plot(t, values, **style)
    axes[0].set_ylabel(f"position [{length}]")
    axes[1].set_ylabel(f"velocity [{length}/{time}]")
    axes[2].set_ylabel(f"acceleration [{length}/{time}²]")
    axes[2].set_xlabel(f"time [{time}]")
    axes[0].legend(loc="best", fontsize="small")
    for ax in axes:
        ax.grid(True, alpha=0.3)
    return fig

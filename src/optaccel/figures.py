# figures.py - matplotlib figures of optaccel's results, one function per figure
"""Figures, each a function returning a :class:`matplotlib.figure.Figure`.

Computation lives in the other modules; this one only draws what they
return, so that tests can build every figure headless.  One style
throughout: the optimal T profile in red, as in the paper.
"""

from __future__ import annotations

import numpy as np

__all__ = ["STYLE", "FIG1_POSES", "plot_profiles", "fig1", "fig2", "fig3", "fig4", "fig5", "fig6", "fig7",
           "fig8", "fig9", "fig10", "fig11", "fig12"]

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
    profiles : dict
        Profiles (:class:`optaccel.profiles.Profile`) keyed by kind: a key
        of :data:`STYLE`, or any label.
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


def _velocity_plane(ax, construction, *, triangle=True, limit=True, quadrilateral=False,
                    cruise_points=True):
    """Draw the amax triangle B1 B2 B3, the limit L1 and the named points."""
    c = construction
    if triangle:
        xs, ys = zip(c.B1, c.B2, c.B3)
        ax.plot(xs, ys, color="0.45", linestyle=":", linewidth=1.2, label="|a| = amax bounds")
    if limit:
        ax.axhline(c.vmax, color="0.2", linewidth=1.0, linestyle="--")
        ax.annotate("L1: v = vmax", (c.B1[0], c.vmax), textcoords="offset points", xytext=(4, 4),
                    ha="left", fontsize="small")
    if quadrilateral and c.M1 is not None:
        xs, ys = zip(c.B1, c.M1, c.M2, c.B3)
        ax.fill(xs, ys, color="tab:orange", alpha=0.15, label="quadrilateral B1 M1 M2 B3")
    points = {"B1": c.B1, "B2": c.B2, "B3": c.B3, "M1": c.M1, "M2": c.M2, "D1": c.D1, "D2": c.D2}
    offsets = {"B1": (-14, -12), "B2": (4, 4), "B3": (4, -12), "M1": (-18, 4), "M2": (4, 4),
               "D1": (-10, -14), "D2": (2, -14)}
    for name, point in points.items():
        if point is None or (not triangle and name in ("B2", "M1", "M2")) or (
                not cruise_points and name in ("D1", "D2")):
            continue
        ax.plot(*point, "o", color="black", markersize=3.5)
        ax.annotate(name, point, textcoords="offset points", xytext=offsets[name], fontsize="small")
    ax.set_xlabel("time t [s]")
    ax.set_ylabel("velocity [rad/s]")
    ax.grid(True, alpha=0.3)


def _velocity_curve(ax, profile, key="optimal_t", samples=801, **overrides):
    t = np.linspace(0.0, profile.duration, samples)
    ax.plot(t, profile.sample(t)[1], **(STYLE[key] | overrides))


def _new_axes(size=(7.0, 3.6)):
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=size, layout="constrained")
    return fig, ax


#: Tool poses drawn in Fig. 1, as (x, y, z [m], c [rad]), are the pick point and
#: the first via point of the paper's gate move (Fig. 9), low and high.
FIG1_POSES = ((2.1, 0.0, -0.24, 0.0), (1.9, 0.0, 0.24, 0.0))


def fig1(params=None, poses=FIG1_POSES):
    """Fig. 1: the arm's kinematic sketch, reconstructed, at two poses.

    Parameters
    ----------
    params : RobotParameters, optional
        Default :func:`optaccel.parameters.load_parameters`.
    poses : sequence of tuple
        Tool poses ``(x, y, z [m], c [rad])`` on the plane of the arm.
    """
    import matplotlib.pyplot as plt

    from optaccel.kinematics import arm_angles, arm_points, inverse_kinematics
    from optaccel.parameters import load_parameters

    params = params or load_parameters()
    fig, ax = plt.subplots(figsize=(7.0, 4.6), layout="constrained")
    links = [("A", "D", 3.0), ("B", "C", 2.0), ("C", "E", 2.0), ("D", "F", 3.0)]
    for index, pose in enumerate(poses):
        q = inverse_kinematics(params, np.asarray(pose, dtype=float))
        alpha, beta = arm_angles(params, q[1], q[2])
        p = {name: np.asarray(xy) for name, xy in arm_points(params, alpha, beta).items()}
        shade = dict(color="tab:red" if index == len(poses) - 1 else "0.6",
                     alpha=1.0 if index == len(poses) - 1 else 0.7)
        for k, (start, end, width) in enumerate(links):
            label = (f"tool at x = {pose[0]:.2f} m, z = {pose[2]:+.2f} m" if k == 0 else None)
            ax.plot(*zip(p[start], p[end]), linewidth=width, solid_capstyle="round", label=label,
                    **shade)
        for name, xy in p.items():
            ax.plot(*xy, "o", markersize=4, color="black" if index == len(poses) - 1 else "0.5")
            if index == len(poses) - 1:
                ax.annotate(name, xy, textcoords="offset points", xytext=(5, 4), fontsize="small")
        if index == len(poses) - 1:
            ax.annotate(f"α = {np.degrees(alpha):.1f}°, β = {np.degrees(beta):.1f}°",
                        p["F"], textcoords="offset points", xytext=(-120, -22), fontsize="small")
    # the two slider guides: vertical through O (pin A), horizontal through O (pin C)
    ax.axvline(0.0, color="0.3", linewidth=0.8, linestyle="--")
    ax.axhline(0.0, color="0.3", linewidth=0.8, linestyle="--")
    ax.text(-0.03, 0.35, "vertical slider, pin A (za)", fontsize="x-small", rotation=90,
            ha="right", va="bottom")
    ax.text(ax.get_xlim()[1] - 0.05, -0.06, "horizontal slider, pin C (xc)", fontsize="x-small",
            ha="right", va="top")
    ax.legend(loc="lower right", fontsize="small")
    ax.set_aspect("equal")
    ax.set_xlabel("x, radial [m]")
    ax.set_ylabel("z [m]")
    ax.grid(True, alpha=0.3)
    return fig


def fig2(move=None):
    """Fig. 2: the velocity constraints -- triangle B1 B2 B3 cut by L1 at M1, M2.

    Parameters
    ----------
    move : dict, optional
        Keyword arguments of :func:`optaccel.plan`; default
        :data:`optaccel.construction.CASE_B_MOVE`.
    """
    from optaccel.construction import CASE_B_MOVE, velocity_construction

    construction = velocity_construction(**(move or CASE_B_MOVE))
    fig, ax = _new_axes()
    _velocity_plane(ax, construction, quadrilateral=True, cruise_points=False)
    ax.legend(loc="lower center", fontsize="small")
    ax.set_title("admissible velocity curves lie in B1 M1 M2 B3", fontsize="medium")
    return fig


def fig3(move=None):
    """Fig. 3: Case A -- the no-cruise optimal profile stays below the limit."""
    from optaccel.construction import CASE_A_MOVE, velocity_construction

    construction = velocity_construction(**(move or CASE_A_MOVE))
    fig, ax = _new_axes()
    _velocity_plane(ax, construction)
    _velocity_curve(ax, construction.optimal)
    ax.legend(loc="lower center", fontsize="small")
    ax.set_title("Case A: only the acceleration limit binds", fontsize="medium")
    return fig


def fig4(move=None):
    """Fig. 4: the optimal-acceleration segment of Case A (t1 = t2), with its acceleration."""
    import matplotlib.pyplot as plt

    from optaccel.construction import CASE_A_MOVE, velocity_construction

    construction = velocity_construction(**(move or CASE_A_MOVE))
    profile = construction.optimal
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(7.0, 4.6), sharex=True, layout="constrained")
    _velocity_curve(top, profile)
    t = np.linspace(0.0, profile.tf, 801)
    bottom.plot(t, profile.sample(t)[2], **STYLE["optimal_t"])
    for ax in (top, bottom):
        ax.axvline(profile.t1, color="0.4", linewidth=0.8, linestyle=":")
        ax.grid(True, alpha=0.3)
    top.annotate("t1 = t2", (profile.t1, profile.vc), textcoords="offset points", xytext=(6, -4),
                 fontsize="small")
    top.set_ylabel("velocity [rad/s]")
    bottom.set_ylabel("acceleration [rad/s²]")
    bottom.set_xlabel("time t [s]")
    top.legend(loc="lower center", fontsize="small")
    return fig


def fig5(move=None):
    """Fig. 5: Case B -- the no-cruise profile of eqs. 9-13 would exceed vmax."""
    from optaccel.construction import CASE_B_MOVE, velocity_construction

    construction = velocity_construction(**(move or CASE_B_MOVE))
    fig, ax = _new_axes()
    _velocity_plane(ax, construction, cruise_points=False)
    _velocity_curve(ax, construction.unconstrained, color="0.35", linestyle="--",
                    label="no-cruise profile (violates vmax)")
    ax.legend(loc="lower center", fontsize="small")
    ax.set_title("Case B: the velocity limit binds", fontsize="medium")
    return fig


def fig6(move=None):
    """Fig. 6: the optimal curve B1 D1 D2 B3, cruising at the velocity limit."""
    from optaccel.construction import CASE_B_MOVE, velocity_construction

    construction = velocity_construction(**(move or CASE_B_MOVE))
    fig, ax = _new_axes()
    _velocity_plane(ax, construction, triangle=False)
    _velocity_curve(ax, construction.unconstrained, color="0.5", linestyle="--",
                    label="no-cruise profile", alpha=0.6)
    _velocity_curve(ax, construction.optimal)
    ax.legend(loc="lower center", fontsize="small")
    ax.set_title("optimal profile B1 D1 D2 B3", fontsize="medium")
    return fig


def fig7():
    """Fig. 7: the overall control scheme of the palletizing cell, as a block diagram."""
    import matplotlib.pyplot as plt
    from matplotlib.patches import FancyBboxPatch

    fig, ax = plt.subplots(figsize=(7.0, 4.4), layout="constrained")
    ax.set_xlim(0, 10)
    ax.set_ylim(0, 6.4)
    ax.axis("off")

    def box(x, y, w, h, text, face="white", weight="normal"):
        ax.add_patch(FancyBboxPatch((x, y), w, h, boxstyle="round,pad=0.05", facecolor=face,
                                    edgecolor="0.2", linewidth=1.0))
        ax.text(x + w / 2, y + h / 2, text, ha="center", va="center", fontsize=7.5, weight=weight,
                wrap=True)
        return (x, y, w, h)

    def arrow(start, end, text=None, both=False):
        ax.annotate("", end, start, arrowprops=dict(arrowstyle="<->" if both else "->",
                                                    color="0.25", linewidth=0.9))
        if text:
            ax.text((start[0] + end[0]) / 2 + 0.08, (start[1] + end[1]) / 2, text, fontsize=6.5,
                    color="0.25", va="center")

    box(3.2, 4.9, 3.6, 1.1, "MAC1600 four-axis motion controller\nPLCopen blocks, interpolation,\n"
        "ladder logic (PLC_Config)", face="#fde2e2", weight="bold")
    tasks = ["conveyor-belt\ndrive control", "protection and\nmonitoring", "homing\nmotion control",
             "servo control\nof the robot"]
    for i, text in enumerate(tasks):
        x = 0.3 + i * 2.45
        box(x, 3.2, 2.0, 0.9, text, face="#eef3fb")
        arrow((5.0, 4.9), (x + 1.0, 4.1))
    axes = ["waist", "vertical", "horizontal", "gripper"]
    for i, name in enumerate(axes):
        x = 0.3 + i * 2.45
        box(x, 1.6, 2.0, 0.8, f"servo amplifier\n({name})")
        box(x, 0.2, 2.0, 0.8, f"servo motor\n({name})", face="#f2f2f2")
        arrow((7.65, 3.2), (x + 1.0, 2.4), "pulses" if i == 3 else None)
        arrow((x + 1.0, 1.6), (x + 1.0, 1.0))
    ax.text(8.9, 5.45, "Ethernet 10/100M\n2 x RS-485\n(P0-01 torque %\nread back)", fontsize=6.5,
            ha="center", va="center", color="0.25")
    return fig


def _torque_figure(moves, axis, title, bound_pct=None):
    """Torque % of one axis against time, one curve per profile kind, and the bound's level."""
    fig, ax = _new_axes()
    for kind, move in moves.items():
        response = move.responses[axis]
        peak = response.peak_torque_pct
        ax.plot(response.time_s, response.torque_pct,
                **(STYLE[kind] | dict(label=f"{STYLE[kind]['label']} (peak {peak:.1f} %)")))
    ax.axhline(0.0, color="0.6", linewidth=0.8)
    if bound_pct is not None:
        # the lowest peak any motion of the move and duration can have (optaccel.torque_bound)
        for level in (bound_pct, -bound_pct):
            ax.axhline(level, color="0.45", linewidth=0.8, linestyle="--",
                       label=f"lowest possible peak ({bound_pct:.1f} %)" if level > 0 else None)
    ax.set_xlabel("time [s]")
    ax.set_ylabel("torque [% of rated]")
    ax.set_title(title, fontsize="medium")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best", fontsize="small")
    return fig


def fig8(experiment=None, *, bound=True):
    """Fig. 8: torque % of the horizontal axis moved alone, three profiles.

    Parameters
    ----------
    experiment : optaccel.experiments.SingleAxisExperiment, optional
        Default :func:`optaccel.experiments.single_axis` ``()``.
    bound : bool
        Mark the lowest possible peak (:func:`optaccel.experiments.min_peak_torque_pct`),
        a thin grey dashed line at plus and minus its level.
    """
    from optaccel.experiments import min_peak_torque_pct, single_axis

    experiment = single_axis() if experiment is None else experiment
    unit = "mm" if experiment.axis in ("vertical", "horizontal") else "deg"
    scale = 1e3 if unit == "mm" else 180.0 / np.pi
    distance = (experiment.thetaf - experiment.theta0) * scale
    return _torque_figure(experiment.moves, experiment.axis,
                          f"{experiment.axis} axis alone: {distance:.0f} {unit} in {experiment.tf:g} s",
                          min_peak_torque_pct(experiment) if bound else None)


def fig9(experiment=None):
    """Fig. 9: the tool's path in 3-D during the gate move, with its four points.

    Parameters
    ----------
    experiment : optaccel.experiments.GateExperiment, optional
        Default :func:`optaccel.experiments.gate_move` ``()``.
    """
    import matplotlib.pyplot as plt

    from optaccel.experiments import gate_move

    experiment = gate_move() if experiment is None else experiment
    fig = plt.figure(figsize=(7.0, 5.6), layout="constrained")
    ax = fig.add_subplot(projection="3d")
    for kind, path in experiment.actual_path_m.items():
        x, y, z = (path * 1e3).T
        ax.plot(x, y, z, **STYLE[kind])
    x, y, z = (experiment.points[:, :3] * 1e3).T
    ax.scatter(x, y, z, color="black", s=14, depthshade=False, label="pick, via and place points")
    for name, point in zip(("pick", "via 1", "via 2", "place"), experiment.points[:, :3] * 1e3):
        ax.text(*point, f" {name}", fontsize="small")
    ax.set_box_aspect((1.0, 1.0, 0.45))
    ax.view_init(elev=22.0, azim=-135.0)
    ax.set_xlabel("x [mm]")
    ax.set_ylabel("y [mm]")
    ax.set_zlabel("z [mm]")
    ax.set_title(f"gate move in {experiment.duration_s:g} s; largest via-point error "
                 f"{experiment.max_via_point_error_mm:.3g} mm", fontsize="medium")
    ax.legend(loc="upper left", fontsize="small")
    return fig


def _gate_torque(experiment, axis, bound):
    from optaccel.experiments import gate_move, min_peak_torque_pct

    experiment = gate_move() if experiment is None else experiment
    return _torque_figure(experiment.moves, axis,
                          f"{axis} axis during the gate move ({experiment.duration_s:g} s)",
                          min_peak_torque_pct(experiment, axis) if bound else None)


def fig10(experiment=None, *, bound=True):
    """Fig. 10: torque % of the waist axis during the gate move, three profiles.

    Parameters
    ----------
    experiment : optaccel.experiments.GateExperiment, optional
        Default :func:`optaccel.experiments.gate_move` ``()``.
    bound : bool
        Mark the lowest possible peak (:func:`optaccel.experiments.min_peak_torque_pct`).
    """
    return _gate_torque(experiment, "waist", bound)


def fig11(experiment=None, *, bound=True):
    """Fig. 11: torque % of the horizontal axis during the gate move, three profiles.

    Parameters
    ----------
    experiment : optaccel.experiments.GateExperiment, optional
        Default :func:`optaccel.experiments.gate_move` ``()``.
    bound : bool
        Mark the lowest possible peak (:func:`optaccel.experiments.min_peak_torque_pct`).
    """
    return _gate_torque(experiment, "horizontal", bound)


def fig12(experiment=None, *, bound=True):
    """Fig. 12: torque % of the vertical axis during the gate move, three profiles.

    Parameters
    ----------
    experiment : optaccel.experiments.GateExperiment, optional
        Default :func:`optaccel.experiments.gate_move` ``()``.
    bound : bool
        Mark the lowest possible peak (:func:`optaccel.experiments.min_peak_torque_pct`).
    """
    return _gate_torque(experiment, "vertical", bound)

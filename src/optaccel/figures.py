# figures.py - matplotlib figures of optaccel's results, one function per figure
"""Figures, each a function returning a :class:`matplotlib.figure.Figure`.

Computation lives in the other modules; this one only draws what they
return, so that tests can build every figure headless.  One style
throughout: the optimal T profile in red, as in the paper.
"""

from __future__ import annotations

import numpy as np

__all__ = ["STYLE", "FIG1_POSES", "plot_profiles", "fig1", "fig2", "fig3", "fig4", "fig5", "fig6", "fig7",
           "fig8", "fig9", "fig10", "fig11", "fig12", "protocol_acceleration", "protocol_duration",
           "protocol_map", "gate_paths", "gate_reading_torques"]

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
        for ax, values in zip(axes, profile.sample(t), strict=True):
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
        xs, ys = zip(c.B1, c.B2, c.B3, strict=True)
        ax.plot(xs, ys, color="0.45", linestyle=":", linewidth=1.2, label="|a| = amax bounds")
    if limit:
        ax.axhline(c.vmax, color="0.2", linewidth=1.0, linestyle="--")
        ax.annotate("L1: v = vmax", (c.B1[0], c.vmax), textcoords="offset points", xytext=(4, 4),
                    ha="left", fontsize="small")
    if quadrilateral and c.M1 is not None:
        xs, ys = zip(c.B1, c.M1, c.M2, c.B3, strict=True)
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
    # label offsets (points): O sits just above A and left of C at the pick pose, B near O
    offsets = {"O": (-14, 4), "A": (-14, -4), "B": (6, -10), "C": (5, 4), "D": (-14, 4),
               "E": (5, 4), "F": (5, 4)}
    for index, pose in enumerate(poses):
        last = index == len(poses) - 1
        q = inverse_kinematics(params, np.asarray(pose, dtype=float))
        alpha, beta = arm_angles(params, q[1], q[2])
        p = {name: np.asarray(xy) for name, xy in arm_points(params, alpha, beta).items()}
        shade = dict(color="tab:red" if last else "0.6", alpha=1.0 if last else 0.7)
        for k, (start, end, width) in enumerate(links):
            label = (f"tool pose x = {pose[0]:.2f} m, z = {pose[2]:+.2f} m (base frame)" if k == 0 else None)
            ax.plot(*zip(p[start], p[end], strict=True), linewidth=width, solid_capstyle="round", label=label,
                    **shade)
        for name, xy in p.items():
            ax.plot(*xy, "o", markersize=4, color="black" if last else "0.5")
            if last:
                ax.annotate(name, xy, textcoords="offset points", xytext=offsets[name], fontsize="small")
        if index == 0:  # the pick pose: its angles are the larger, the arcs readable
            _angle_arcs(ax, p, alpha, beta)
    # the two slider guides: vertical through O (pin A), horizontal through O (pin C)
    ax.axvline(0.0, color="0.3", linewidth=0.8, linestyle="--")
    ax.axhline(0.0, color="0.3", linewidth=0.8, linestyle="--")
    ax.text(-0.03, 0.35, "vertical slider: pin A at (0, -za)", fontsize="x-small", rotation=90,
            ha="right", va="bottom")
    ax.text(ax.get_xlim()[1] - 0.05, -0.06, "horizontal slider: pin C at (xc, 0)", fontsize="x-small",
            ha="right", va="top")
    ax.legend(loc="lower right", fontsize="small")
    ax.set_aspect("equal")
    ax.set_xlabel("x, arm frame, radial from O [m]")
    ax.set_ylabel("z, arm frame, up from O [m]")
    ax.grid(True, alpha=0.3)
    return fig


def _angle_arcs(ax, p, alpha, beta):
    """Mark alpha (big arm from the vertical, at A) and beta (forearm below the horizontal, at D)."""
    from matplotlib.patches import Arc

    arm_deg, forearm_deg = 90.0 - np.degrees(alpha), -np.degrees(beta)
    for centre, start, end, name, radius in ((p["A"], arm_deg, 90.0, "α", 0.5),
                                             (p["D"], forearm_deg, 0.0, "β", 0.6)):
        ax.add_patch(Arc(centre, 2 * radius, 2 * radius, theta1=start, theta2=end, color="black",
                         linewidth=0.9))
        reference = np.radians(90.0 if name == "α" else 0.0)
        ax.plot(*zip(centre, centre + 1.2 * radius * np.array([np.cos(reference), np.sin(reference)]),
                     strict=True), color="black", linewidth=0.6, linestyle=":")
        middle = np.radians((start + end) / 2)
        tip = centre + radius * np.array([np.cos(middle), np.sin(middle)])
        ax.annotate(f"{name} = {abs(end - start):.1f}°", tip, textcoords="offset points", xytext=(4, 0),
                    fontsize="small", va="center")


def fig2(move=None):
    """Fig. 2: the velocity constraints.

    The triangle B1 B2 B3 cut by L1 at M1, M2.

    Parameters
    ----------
    move : dict, optional
        Keyword arguments of :func:`optaccel.plan`; default
        :data:`optaccel.construction.CASE_B_MOVE`.
    """
    from optaccel.construction import CASE_B_MOVE, velocity_construction

    construction = velocity_construction(**(move or CASE_B_MOVE))
    fig, ax = _new_axes((7.0, 4.2))
    _admissible_region(ax, construction)
    _velocity_plane(ax, construction, quadrilateral=True, cruise_points=False)
    fig.legend(loc="outside lower center", ncols=3, fontsize="small")
    ax.set_title("accelerate-first curves lie in B1 M1 M2 B3; the whole region also holds "
                 "decelerate-first ones", fontsize="small")
    return fig


def _admissible_region(ax, construction, samples=801):
    """Shade every (t, v) a curve with |a| <= amax, |v| <= vmax from B1 to B3 can pass."""
    c = construction
    (t0, v0), (tf, vf) = c.B1, c.B3
    amax = (c.B2[1] - v0) / (c.B2[0] - t0)  # the slope of B1 B2
    t = np.linspace(t0, tf, samples)
    upper = np.minimum.reduce([v0 + amax * (t - t0), vf + amax * (tf - t), np.full_like(t, c.vmax)])
    lower = np.maximum.reduce([v0 - amax * (t - t0), vf - amax * (tf - t), np.full_like(t, -c.vmax)])
    ax.fill_between(t, lower, upper, color="tab:blue", alpha=0.10, linewidth=0,
                    label="admissible region (clipped at ±vmax)")
    ax.plot(t, lower, color="0.45", linestyle=":", linewidth=1.2)
    ax.axhline(-c.vmax, color="0.2", linewidth=1.0, linestyle="--")
    ax.annotate("v = -vmax", (t0, -c.vmax), textcoords="offset points", xytext=(4, 4), ha="left",
                fontsize="small")


def fig3(move=None):
    """Fig. 3: Case A -- the no-cruise optimal profile stays below the limit.

    Parameters
    ----------
    move : dict, optional
        Keyword arguments of :func:`optaccel.plan`; default
        :data:`optaccel.construction.CASE_A_MOVE`.
    """
    from optaccel.construction import CASE_A_MOVE, velocity_construction

    construction = velocity_construction(**(move or CASE_A_MOVE))
    fig, ax = _new_axes()
    _velocity_plane(ax, construction)
    _velocity_curve(ax, construction.optimal)
    ax.legend(loc="lower center", fontsize="small")
    ax.set_title("Case A: only the acceleration limit binds", fontsize="medium")
    return fig


def fig4(move=None):
    """Fig. 4: the optimal-acceleration segment of Case A (t1 = t2).

    With its acceleration below.

    Parameters
    ----------
    move : dict, optional
        Keyword arguments of :func:`optaccel.plan`; default
        :data:`optaccel.construction.CASE_A_MOVE`.
    """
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
    """Fig. 5: Case B -- the no-cruise profile would exceed vmax.

    The profile of eqs. 9-13.

    Parameters
    ----------
    move : dict, optional
        Keyword arguments of :func:`optaccel.plan`; default
        :data:`optaccel.construction.CASE_B_MOVE`.
    """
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
    """Fig. 6: the optimal curve B1 D1 D2 B3, cruising at the velocity limit.

    Parameters
    ----------
    move : dict, optional
        Keyword arguments of :func:`optaccel.plan`; default
        :data:`optaccel.construction.CASE_B_MOVE`.
    """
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
    """Fig. 7: the control scheme of the palletizing cell, a block diagram."""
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
    """Torque % of one axis against time, one curve per profile kind, and the bound's level.

    Below the whole move, two panels zoom in on the first and the last acceleration pulse
    (the traditional T and S pulses are 50-100 ms wide, too narrow to read on the full axis).
    """
    import matplotlib.pyplot as plt

    fig, axes = plt.subplot_mosaic([["main", "main"], ["first", "last"]], figsize=(7.0, 5.6),
                                   height_ratios=(1.6, 1.0), layout="constrained")
    windows = _pulse_windows(moves, axis)
    for name, ax in axes.items():
        for kind, move in moves.items():
            response = move.responses[axis]
            peak = response.peak_torque_pct
            label = f"{STYLE[kind]['label']} (peak {peak:.1f} %)" if name == "main" else None
            ax.plot(response.time_s, response.torque_pct, **(STYLE[kind] | dict(label=label)))
        ax.axhline(0.0, color="0.6", linewidth=0.8)
        if bound_pct is not None:
            # the lowest peak any motion of the move and duration can have (optaccel.torque_bound)
            for level in (bound_pct, -bound_pct):
                ax.axhline(level, color="0.45", linewidth=0.8, linestyle="--",
                           label=f"lowest possible peak ({bound_pct:.1f} %)"
                           if level > 0 and name == "main" else None)
        ax.grid(True, alpha=0.3)
        if name != "main":
            ax.set_xlim(*windows[name])
            ax.set_title(f"zoom: {name} pulse, {1e3 * (windows[name][1] - windows[name][0]):.0f} ms",
                         fontsize="small")
            ax.set_xlabel("time [s]")
    for name in ("first", "last"):
        axes["main"].axvspan(*windows[name], color="0.85", zorder=0)
    axes["main"].set_ylabel("torque [% of rated]")
    axes["main"].set_xlabel("time [s]")
    for name in ("first", "last"):
        axes[name].set_ylabel("torque [%]")
    axes["main"].set_title(title, fontsize="medium")
    axes["main"].legend(loc="best", fontsize="small")
    return fig


def _pulse_windows(moves, axis, threshold=0.3, before_s=0.05, length_s=0.25):
    """Time windows around the first and the last torque pulse of the steepest profile."""
    kind = "traditional_t" if "traditional_t" in moves else next(iter(moves))
    response = moves[kind].responses[axis]
    torque = np.abs(np.asarray(response.torque_pct))
    above = np.flatnonzero(torque >= threshold * torque.max())
    time = np.asarray(response.time_s)
    first, last = time[above[0]], time[above[-1]]
    return {"first": (first - before_s, first - before_s + length_s),
            "last": (last + before_s - length_s, last + before_s)}


def fig8(experiment=None, *, bound=True):
    """Fig. 8: torque % of the horizontal axis moved alone, three profiles.

    Parameters
    ----------
    experiment : optaccel.experiments.SingleAxisExperiment, optional
        Default :func:`optaccel.experiments.single_axis` ``()``.
    bound : bool
        Mark the lowest possible peak (:func:`optaccel.torque_limit.min_peak_torque_pct`),
        a thin grey dashed line at plus and minus its level.
    """
    from optaccel.experiments import single_axis
    from optaccel.torque_limit import min_peak_torque_pct

    experiment = single_axis() if experiment is None else experiment
    unit = "mm" if experiment.axis in ("vertical", "horizontal") else "deg"
    scale = 1e3 if unit == "mm" else 180.0 / np.pi
    distance = (experiment.thetaf - experiment.theta0) * scale
    return _torque_figure(experiment.moves, experiment.axis,
                          f"{experiment.axis} axis alone: {distance:.0f} {unit} in {experiment.tf:g} s",
                          min_peak_torque_pct(experiment) if bound else None)


def fig9(experiment=None):
    """Fig. 9: the tool's path in 3-D during the gate move, with its points.

    Parameters
    ----------
    experiment : optaccel.experiments.GateExperiment, optional
        Default :func:`optaccel.experiments.gate_move` ``()``.
    """
    import matplotlib.pyplot as plt

    from optaccel.experiments import gate_move

    experiment = gate_move() if experiment is None else experiment
    fig = plt.figure(figsize=(7.0, 4.4), layout="constrained")
    ax = fig.add_subplot(projection="3d")
    for kind, path in experiment.actual_path_m.items():
        x, y, z = (path * 1e3).T
        ax.plot(x, y, z, **STYLE[kind])
    x, y, z = (experiment.points[:, :3] * 1e3).T
    ax.scatter(x, y, z, color="black", s=14, depthshade=False, label="pick, via and place points")
    points = experiment.points[:, :3] * 1e3
    names = ["pick", *(f"via {i}" for i in range(1, len(points) - 1)), "place"]
    for name, point in zip(names, points, strict=True):
        ax.text(*point, f" {name}", fontsize="small")
    ax.set_box_aspect((1.0, 1.0, 0.45), zoom=1.05)
    ax.view_init(elev=22.0, azim=-135.0)
    ax.set_xlabel("x [mm]")
    ax.set_ylabel("y [mm]")
    ax.set_zlabel("z [mm]")
    ax.set_title(f"gate move in {experiment.duration_s:g} s; the paths lie within "
                 f"{_path_spread_mm(experiment):.1f} mm of one another; largest via-point error "
                 f"{experiment.max_via_point_error_mm:.3g} mm", fontsize="small")
    ax.legend(loc="upper left", fontsize="small")
    return fig


def _path_spread_mm(experiment):
    """The largest distance between the gate move's simulated paths [mm].

    The paths are compared as curves, not at equal times (the profiles
    pass the points at different times): the largest Hausdorff distance
    between two of them.

    Parameters
    ----------
    experiment : optaccel.experiments.GateExperiment
        Its ``actual_path_m``, one path per profile kind.

    Returns
    -------
    float
    """
    from scipy.spatial import cKDTree

    paths = list(experiment.actual_path_m.values())
    spread = 0.0
    for i, first in enumerate(paths):
        for second in paths[i + 1:]:
            # every point of each path to its nearest point of the other (both ways: Hausdorff)
            spread = max(spread, cKDTree(second).query(first)[0].max(), cKDTree(first).query(second)[0].max())
    return 1e3 * spread


def _gate_torque(experiment, axis, bound):
    from optaccel.experiments import gate_move
    from optaccel.torque_limit import min_peak_torque_pct

    experiment = gate_move() if experiment is None else experiment
    return _torque_figure(experiment.moves, axis,
                          f"{axis} axis during the gate move ({experiment.duration_s:g} s)",
                          min_peak_torque_pct(experiment, axis) if bound else None)


def fig10(experiment=None, *, bound=True):
    """Fig. 10: torque % of the waist axis in the gate move, three profiles.

    Parameters
    ----------
    experiment : optaccel.experiments.GateExperiment, optional
        Default :func:`optaccel.experiments.gate_move` ``()``.
    bound : bool
        Mark the lowest possible peak (:func:`optaccel.torque_limit.min_peak_torque_pct`).
    """
    return _gate_torque(experiment, "waist", bound)


def fig11(experiment=None, *, bound=True):
    """Fig. 11: torque % of the horizontal axis in the gate move.

    The three profiles.

    Parameters
    ----------
    experiment : optaccel.experiments.GateExperiment, optional
        Default :func:`optaccel.experiments.gate_move` ``()``.
    bound : bool
        Mark the lowest possible peak (:func:`optaccel.torque_limit.min_peak_torque_pct`).
    """
    return _gate_torque(experiment, "horizontal", bound)


def fig12(experiment=None, *, bound=True):
    """Fig. 12: torque % of the vertical axis in the gate move.

    The three profiles.

    Parameters
    ----------
    experiment : optaccel.experiments.GateExperiment, optional
        Default :func:`optaccel.experiments.gate_move` ``()``.
    bound : bool
        Mark the lowest possible peak (:func:`optaccel.torque_limit.min_peak_torque_pct`).
    """
    return _gate_torque(experiment, "vertical", bound)


# Beyond the paper: the jerk-limited minimum-acceleration S curve (optaccel.plan_s),
# kept together at the end of the module.
STYLE["optimal_s"] = dict(color="tab:purple", linestyle=":", linewidth=2.0, label="minimum-acceleration S")
__all__ += ["optimal_s_comparison"]


def optimal_s_comparison(experiment=None):
    """Velocity, acceleration and torque % of one axis, with the optimal S.

    Parameters
    ----------
    experiment : optaccel.experiments.SingleAxisExperiment, optional
        Default :func:`optaccel.experiments.single_axis` of the S curve,
        the optimal T and the optimal S (Fig. 8's move).  An inset zooms
        on the optimal T's switch, where the optimal S ramps at its jerk
        limit, when the experiment holds both.

    Returns
    -------
    matplotlib.figure.Figure
    """
    import matplotlib.pyplot as plt

    from optaccel.experiments import single_axis
    from optaccel.parameters import AXES

    if experiment is None:
        experiment = single_axis(kinds=("s_curve", "optimal_t", "optimal_s"))
    column = AXES.index(experiment.axis)
    unit = "m" if experiment.axis in ("vertical", "horizontal") else "rad"
    fig, axes = plt.subplots(3, 1, figsize=(7.0, 7.0), sharex=True, layout="constrained")
    for kind, move in experiment.moves.items():
        profile = move.joint_profiles[column]
        t = np.linspace(0.0, profile.duration, 4001)
        _, velocity, acceleration = profile.sample(t)
        axes[0].plot(t, velocity, **STYLE[kind])
        axes[1].plot(t, acceleration, **STYLE[kind])
        response = move.responses[experiment.axis]
        axes[2].plot(response.time_s, response.torque_pct,
                     **(STYLE[kind] | dict(label=f"{STYLE[kind]['label']} (peak {response.peak_torque_pct:.1f} %)")))
    if {"optimal_t", "optimal_s"} <= set(experiment.moves):
        switch = experiment.moves["optimal_t"].joint_profiles[column].t1
        ramp = experiment.moves["optimal_s"].joint_profiles[column].phase_durations[0]
        peak = experiment.moves["optimal_t"].joint_profiles[column].peak_acceleration
        inset = axes[1].inset_axes([0.3, 0.6, 0.36, 0.36])
        for kind in ("optimal_t", "optimal_s"):
            profile = experiment.moves[kind].joint_profiles[column]
            t = np.linspace(max(0.0, switch - 4.0 * ramp), min(profile.duration, switch + 4.0 * ramp), 801)
            inset.plot(t, profile.sample(t)[2], **STYLE[kind])
        inset.set_ylim(-1.3 * peak, 1.3 * peak)
        inset.set_title(f"at the switch, {1e3 * ramp:.1f} ms ramps", fontsize="x-small")
        inset.tick_params(labelsize="x-small")
        inset.grid(True, alpha=0.3)
    axes[0].set_ylabel(f"velocity [{unit}/s]")
    axes[1].set_ylabel(f"acceleration [{unit}/s²]")
    axes[2].set_ylabel("torque [% of rated]")
    axes[2].set_xlabel("time [s]")
    axes[0].set_title(f"{experiment.axis} axis alone, {experiment.tf:g} s", fontsize="medium")
    axes[0].legend(loc="upper right", fontsize="small")
    axes[2].legend(loc="upper right", fontsize="small")
    for ax in axes:
        ax.grid(True, alpha=0.3)
    return fig


def _protocol_style(kind):
    return STYLE[kind] | dict(marker="o", markersize=3)


def _protocol_bound(ax, xs, bound):
    """The lowest possible peak (rigid body, ideal tracking) as a grey line, if the study has it."""
    if np.isfinite(bound).any():
        ax.plot(xs, bound, color="0.35", linestyle="--", linewidth=1.2,
                label="lowest possible (rigid body)")


def protocol_acceleration(study, *, distance_fraction=0.6, duration_ratio=2.0):
    """Peak torque against the comparators' acceleration limit, per axis.

    Parameters
    ----------
    study : optaccel.protocol.ProtocolStudy
    distance_fraction, duration_ratio : float
        The move of each axis shown (values of the study's grid).

    Returns
    -------
    matplotlib.figure.Figure
    """
    import matplotlib.pyplot as plt

    axes_names = sorted({c.axis for c in study.cases}, key=["waist", "vertical", "horizontal"].index)
    fig, axes = plt.subplots(1, len(axes_names), figsize=(3.3 * len(axes_names), 3.4), squeeze=False,
                             layout="constrained")
    for ax, axis in zip(axes[0], axes_names, strict=True):
        cases = study.select(axis=axis, distance_fraction=distance_fraction, duration_ratio=duration_ratio)
        ratios = [c.accel_ratio for c in cases]
        for kind in ("traditional_t", "s_curve", "optimal_t", "optimal_s"):
            ax.plot(ratios, [c.peak_torque_pct.get(kind, np.nan) for c in cases], **_protocol_style(kind))
        _protocol_bound(ax, ratios, [c.peak_torque_pct.get("bound", np.nan) for c in cases])
        ax.set_xscale("log")
        ax.set_xlabel("comparators' acceleration / optimal |a|")
        ax.set_title(f"{axis}: {distance_fraction:g} of stroke, tf {duration_ratio:g} x shortest",
                     fontsize="small")
        ax.grid(True, which="both", alpha=0.3)
    axes[0][0].set_ylabel("peak torque [% of rated]")
    axes[0][0].legend(loc="best", fontsize="x-small")
    return fig


def protocol_duration(study, *, distance_fraction=0.25, accel="smallest"):
    """Peak torque against tf over the shortest time, threshold marked.

    Parameters
    ----------
    study : optaccel.protocol.ProtocolStudy
    distance_fraction : float
        The distance shown (a value of the study's grid).
    accel : {"smallest", "amax"}
        The comparators at the smallest acceleration at which both make
        ``tf``, or at ``amax`` (the paper's protocol).

    Returns
    -------
    matplotlib.figure.Figure
    """
    import matplotlib.pyplot as plt

    if accel not in ("smallest", "amax"):
        raise ValueError(f"accel must be 'smallest' or 'amax', got {accel!r}")
    axes_names = sorted({c.axis for c in study.cases}, key=["waist", "vertical", "horizontal"].index)
    fig, axes = plt.subplots(1, len(axes_names), figsize=(3.3 * len(axes_names), 3.4), squeeze=False,
                             layout="constrained")
    for ax, axis in zip(axes[0], axes_names, strict=True):
        ratios = sorted({c.duration_ratio for c in study.select(axis=axis, distance_fraction=distance_fraction)})
        chosen = []
        for ratio in ratios:
            cases = study.select(axis=axis, distance_fraction=distance_fraction, duration_ratio=ratio)
            paper = ("traditional_t", "s_curve", "optimal_t")
            both = [c for c in cases if all(np.isfinite([c.peak_torque_pct[k] for k in paper]))]
            chosen.append((both[0] if accel == "smallest" else both[-1]) if both else cases[-1])
        for kind in ("traditional_t", "s_curve", "optimal_t", "optimal_s"):
            ax.plot(ratios, [c.peak_torque_pct.get(kind, np.nan) for c in chosen], **_protocol_style(kind))
        _protocol_bound(ax, ratios, [c.peak_torque_pct.get("bound", np.nan) for c in chosen])
        threshold = study.duration_threshold(axis)
        if threshold > 0:
            ax.axvline(threshold, color="0.4", linestyle=":", linewidth=1.0)
            ax.annotate(f"fails up to {threshold:g} x", (threshold, 0.95), xycoords=("data", "axes fraction"),
                        fontsize="x-small", ha="left", va="top", xytext=(3, 0), textcoords="offset points")
        ax.set_xscale("log")
        ax.set_xlabel("tf / shortest feasible time")
        ax.set_title(f"{axis}: {distance_fraction:g} of stroke", fontsize="small")
        ax.grid(True, which="both", alpha=0.3)
    axes[0][0].set_ylabel("peak torque [% of rated]")
    axes[0][0].legend(loc="best", fontsize="x-small")
    return fig


def protocol_map(study):
    """Where the claim holds, per axis, distance and duration.

    Parameters
    ----------
    study : optaccel.protocol.ProtocolStudy

    Returns
    -------
    matplotlib.figure.Figure
    """
    import matplotlib.pyplot as plt

    axes_names = sorted({c.axis for c in study.cases}, key=["waist", "vertical", "horizontal"].index)
    fractions = sorted({c.distance_fraction for c in study.cases})
    ratios = sorted({c.duration_ratio for c in study.cases})
    fig, axes = plt.subplots(1, len(axes_names), figsize=(3.3 * len(axes_names), 2.8), squeeze=False,
                             layout="constrained")
    for ax, axis in zip(axes[0], axes_names, strict=True):
        share = np.full((len(fractions), len(ratios)), np.nan)
        for i, fraction in enumerate(fractions):
            for j, ratio in enumerate(ratios):
                compared = [c for c in study.select(axis=axis, distance_fraction=fraction, duration_ratio=ratio)
                            if c.holds is not None]
                if compared:
                    share[i, j] = np.mean([c.holds for c in compared])
        image = ax.imshow(share, vmin=0.0, vmax=1.0, cmap="RdYlGn", aspect="auto", origin="lower")
        ax.set_xticks(range(len(ratios)), [f"{r:g}" for r in ratios], rotation=90, fontsize="x-small")
        ax.set_yticks(range(len(fractions)), [f"{f:g}" for f in fractions], fontsize="x-small")
        ax.set_xlabel("tf / shortest")
        ax.set_title(axis, fontsize="small")
    axes[0][0].set_ylabel("distance / stroke")
    fig.colorbar(image, ax=axes[0].tolist(), label="share of comparator limits where it holds")
    return fig


def gate_paths(experiments):
    """The tool's planned path in 3-D under each reading of the gate move.

    Parameters
    ----------
    experiments : sequence of optaccel.experiments.GateExperiment
        For example the segment and the curve reading.
    """
    import matplotlib.pyplot as plt

    fig = plt.figure(figsize=(7.0, 5.6), layout="constrained")
    ax = fig.add_subplot(projection="3d")
    for experiment, line in zip(experiments, ("-", "--", ":", "-."), strict=False):
        x, y, z = (experiment.commanded_path_m["optimal_t"] * 1e3).T
        ax.plot(x, y, z, linestyle=line, label=f"{experiment.reading} (optimal T)")
    x, y, z = (experiments[0].points[:, :3] * 1e3).T
    ax.scatter(x, y, z, color="black", s=14, depthshade=False, label="pick, via and place points")
    ax.set_box_aspect((1.0, 1.0, 0.45))
    ax.view_init(elev=22.0, azim=-135.0)
    ax.set_xlabel("x [mm]")
    ax.set_ylabel("y [mm]")
    ax.set_zlabel("z [mm]")
    ax.set_title("gate move: the tool's planned path under each reading", fontsize="medium")
    ax.legend(loc="upper left", fontsize="small")
    return fig


def gate_reading_torques(experiments):
    """Torque % of the axes of Figs. 10-12, one column per reading.

    Parameters
    ----------
    experiments : sequence of optaccel.experiments.GateExperiment
        For example the segment and the curve reading.
    """
    import matplotlib.pyplot as plt

    from optaccel.experiments import FIGURE_AXES

    axes_shown = [(figure, axis) for figure, axis in FIGURE_AXES.items() if figure != "fig8"]
    fig, grid = plt.subplots(len(axes_shown), len(experiments), figsize=(7.0, 7.5), sharex=True, sharey="row",
                             squeeze=False, layout="constrained")
    for column, experiment in enumerate(experiments):
        for row, (figure, axis) in enumerate(axes_shown):
            ax = grid[row, column]
            for kind, move in experiment.moves.items():
                response = move.responses[axis]
                ax.plot(response.time_s, response.torque_pct, linewidth=1.0, **STYLE[kind])
            ax.axhline(0.0, color="0.6", linewidth=0.8)
            ax.grid(True, alpha=0.3)
            ax.set_title(f"{axis} ({figure}), {experiment.reading}", fontsize="small")
            if column == 0:
                ax.set_ylabel("torque [% of rated]")
        grid[-1, column].set_xlabel("time [s]")
    grid[0, 0].legend(loc="best", fontsize="x-small")
    return fig

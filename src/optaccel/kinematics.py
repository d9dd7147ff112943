# kinematics.py - poses, joint positions and the arm's angles of the pantograph palletizer (numeric)
"""Kinematics of the palletizer: tool pose <-> joints <-> arm angles (numpy).

Conventions (used by every module of optaccel):

* **Joint vector** ``q``, an array whose last axis has length 4, in the
  order of :data:`optaccel.parameters.AXES`: waist angle ``theta`` [rad],
  vertical slider ``za`` [m], horizontal slider ``xc`` [m], gripper angle
  ``psi`` [rad] (relative to the arm's plane).  Joint velocities and
  accelerations use the same layout and units per second (squared).
* **Pose** ``(x, y, z, c)``: tool centre point in the base frame [m] and
  the tool's rotation about the vertical, ``c = theta + psi`` [rad] (the
  box keeps its heading in the base frame while the waist turns, as the
  gripper coordinate of a palletizer's controller does).  The base frame's
  z axis is the waist axis, pointing up; ``theta = 0`` along x.
* **Arm frame** (Fig. 1), in the arm's vertical plane: origin O where the
  two slider axes meet (on the waist axis, ``frame_height_m`` above the
  base frame's origin), x radial and forward, z up.  The horizontal slider
  carries pin C = ``(xc, 0)``; the vertical slider carries pin A at depth
  ``za`` below O, A = ``(0, -za)`` -- the paper's ``(0, za)`` with za
  counted downwards, which is how eqs. 2-3 hold with ``za, xc > 0``
  (see :mod:`optaccel.derivation.arm`).
* **Arm angles**: ``alpha``, the big arm ABD's tilt forward from the
  vertical (A -> D along ``(sin alpha, cos alpha)``); ``beta``, the
  forearm DEF's and link BC's dip below the horizontal (B -> C along
  ``(cos beta, -sin beta)``).

Because ``la * ld == lb * lc`` (checked on loading), the end point F is
the pantograph image of the pins, ``F = (1 + r) C - r A`` with ``r = lb /
la``: its radius is ``(1 + r) xc`` and its height above O is ``r za``;
the tool centre point hangs ``tool_length_m`` below F.

This module holds geometry only; masses and forces are in
:mod:`optaccel.dynamics`.
"""

from __future__ import annotations

import numpy as np

__all__ = [
    "pantograph_gains",
    "inverse_kinematics",
    "forward_kinematics",
    "joint_trajectory",
    "check_strokes",
    "elbow_angle",
    "arm_angles",
    "slider_positions",
    "arm_angle_jacobian",
    "arm_points",
]


def pantograph_gains(params):
    """Gains from the sliders to the end point F.

    Parameters
    ----------
    params : RobotParameters

    Returns
    -------
    radial_gain, vertical_gain : float
        ``1 + lb/la`` (F's radius per metre of ``xc``) and ``lb/la`` (F's
        height per metre of ``za``).
    """
    ratio = params.geometry.pantograph_ratio
    return 1.0 + ratio, ratio


def inverse_kinematics(params, pose, *, check=True):
    """Joint positions that put the tool at ``pose``.

    Parameters
    ----------
    params : RobotParameters
    pose : array_like, shape (..., 4)
        ``(x [m], y [m], z [m], c [rad])`` in the base frame.
    check : bool
        Raise if a joint leaves its stroke (see :func:`check_strokes`).

    Returns
    -------
    q : ndarray, shape (..., 4)
        ``(theta [rad], za [m], xc [m], psi [rad])``; ``theta`` in
        ``(-pi, pi]`` (``atan2``), ``psi = c - theta``.
    """
    pose = _last_axis_4(pose, "pose")
    x, y, z, c = np.moveaxis(pose, -1, 0)
    radial_gain, vertical_gain = pantograph_gains(params)
    theta = np.arctan2(y, x)
    height = z - params.geometry.frame_height_m + params.geometry.tool_length_m
    q = np.stack([theta, height / vertical_gain, np.hypot(x, y) / radial_gain, c - theta], axis=-1)
    if check:
        check_strokes(params, q)
    return q


def forward_kinematics(params, q):
    """Tool pose of joint positions ``q``.

    Parameters
    ----------
    params : RobotParameters
    q : array_like, shape (..., 4)
        Joint positions (module docstring).

    Returns
    -------
    pose : ndarray, shape (..., 4)
        ``(x [m], y [m], z [m], c [rad])``.
    """
    q = _last_axis_4(q, "q")
    theta, za, xc, psi = np.moveaxis(q, -1, 0)
    radial_gain, vertical_gain = pantograph_gains(params)
    radius = radial_gain * xc
    z = params.geometry.frame_height_m + vertical_gain * za - params.geometry.tool_length_m
    return np.stack([radius * np.cos(theta), radius * np.sin(theta), z, theta + psi], axis=-1)


def joint_trajectory(params, pose, pose_velocity, pose_acceleration, *, check=True):
    """Joint positions, velocities and accelerations of a tool trajectory.

    Parameters
    ----------
    params : RobotParameters
    pose, pose_velocity, pose_acceleration : array_like, shape (..., 4)
        Tool pose (as for :func:`inverse_kinematics`) and its first and
        second time derivatives [m/s, rad/s; m/s^2, rad/s^2].
    check : bool
        As for :func:`inverse_kinematics`.

    Returns
    -------
    q, qd, qdd : ndarray, shape (..., 4)
        Joint positions, velocities and accelerations.  Singular on the
        waist axis (``x = y = 0``), which the strokes exclude.
    """
    q = inverse_kinematics(params, pose, check=check)
    pose = _last_axis_4(pose, "pose")
    rate = _last_axis_4(pose_velocity, "pose_velocity")
    accel = _last_axis_4(pose_acceleration, "pose_acceleration")
    x, y = pose[..., 0], pose[..., 1]
    xd, yd, zd, cd = np.moveaxis(rate, -1, 0)
    xdd, ydd, zdd, cdd = np.moveaxis(accel, -1, 0)
    radius = np.hypot(x, y)
    radius_d = (x * xd + y * yd) / radius
    theta_d = (x * yd - y * xd) / radius ** 2
    # differentiate radius * radius_d = x xd + y yd and radius^2 theta_d = x yd - y xd once more
    radius_dd = (xd * xd + yd * yd + x * xdd + y * ydd - radius_d ** 2) / radius
    theta_dd = (x * ydd - y * xdd - 2.0 * radius * radius_d * theta_d) / radius ** 2
    radial_gain, vertical_gain = pantograph_gains(params)
    qd = np.stack([theta_d, zd / vertical_gain, radius_d / radial_gain, cd - theta_d], axis=-1)
    qdd = np.stack([theta_dd, zdd / vertical_gain, radius_dd / radial_gain, cdd - theta_dd], axis=-1)
    return q, qd, qdd


def check_strokes(params, q):
    """Raise ValueError if a joint position lies outside its stroke.

    Parameters
    ----------
    params : RobotParameters
    q : array_like, shape (..., 4)
        Joint positions.

    Raises
    ------
    ValueError
        Naming the first offending sample (its index and value) and axis.
    """
    q = _last_axis_4(q, "q")
    flat = q.reshape(-1, 4)
    for k, axis in enumerate(params.axes):
        outside = ~((flat[:, k] >= axis.stroke_min) & (flat[:, k] <= axis.stroke_max))
        if outside.any():
            i = int(np.argmax(outside))
            unit = "m" if axis.is_linear else "rad"
            where = (f"sample {tuple(int(j) for j in np.unravel_index(i, q.shape[:-1]))}"
                     if q.ndim > 1 else "joint position")
            shown = "[" + ", ".join(f"{x:.6g}" for x in flat[i]) + "]"
            raise ValueError(f"{where} {shown}: {axis.name} = {flat[i, k]:.6g} "
                             f"{unit} outside its stroke [{axis.stroke_min:.6g}, "
                             f"{axis.stroke_max:.6g}] {unit}")


def elbow_angle(params, za, xc):
    """Angle ABC of the arm's triangle (law of cosines on AB, BC, AC) [rad].

    Parameters
    ----------
    params : RobotParameters
    za, xc : array_like
        Vertical and horizontal slider positions [m] (broadcast).

    Returns
    -------
    ndarray
        ``arccos((la^2 + lc^2 - za^2 - xc^2) / (2 la lc))``, NaN where the
        triangle cannot close.
    """
    g = params.geometry
    za, xc = np.asarray(za, dtype=float), np.asarray(xc, dtype=float)
    cosine = (g.la ** 2 + g.lc ** 2 - za ** 2 - xc ** 2) / (2.0 * g.la * g.lc)
    with np.errstate(invalid="ignore"):
        return np.arccos(np.where(np.abs(cosine) <= 1.0, cosine, np.nan))


def arm_angles(params, za, xc):
    """Arm angles from the slider positions (eqs. 2 and 3).

    Parameters
    ----------
    params : RobotParameters
    za, xc : array_like
        Vertical and horizontal slider positions [m] (broadcast), ``xc > 0``.

    Returns
    -------
    alpha, beta : ndarray
        Big-arm and forearm angles [rad] (module docstring).
    """
    g = params.geometry
    za, xc = np.asarray(za, dtype=float), np.asarray(xc, dtype=float)
    distance = np.hypot(za, xc)
    # eq. 2: beta = angle ACB - angle ACO
    cosine_acb = (distance ** 2 + g.lc ** 2 - g.la ** 2) / (2.0 * g.lc * distance)
    beta = np.arccos(np.clip(cosine_acb, -1.0, 1.0)) - np.arctan(za / xc)
    # eq. 3: alpha = beta - pi/2 + angle ABC
    alpha = beta - 0.5 * np.pi + elbow_angle(params, za, xc)
    return alpha, beta


def slider_positions(params, alpha, beta):
    """Slider positions of the arm angles (the inverse of eqs. 2-3).

    Parameters
    ----------
    params : RobotParameters
    alpha, beta : array_like
        Arm angles [rad] (broadcast).

    Returns
    -------
    za, xc : ndarray
        ``za = la cos(alpha) - lc sin(beta)``, ``xc = la sin(alpha) + lc cos(beta)`` [m].
    """
    g = params.geometry
    alpha, beta = np.asarray(alpha, dtype=float), np.asarray(beta, dtype=float)
    return g.la * np.cos(alpha) - g.lc * np.sin(beta), g.la * np.sin(alpha) + g.lc * np.cos(beta)


def arm_angle_jacobian(params, alpha, beta):
    """Jacobian of eqs. 2-3, ``d(alpha, beta) / d(za, xc)``.

    Parameters
    ----------
    params : RobotParameters
    alpha, beta : array_like
        Arm angles [rad] (broadcast).

    Returns
    -------
    ndarray, shape (..., 2, 2)
        Rows ``alpha, beta``; columns ``za, xc`` [rad/m]: the inverse of
        ``d(za, xc)/d(alpha, beta)`` of :func:`slider_positions`, whose
        determinant ``la lc cos(alpha - beta)`` vanishes only where the
        triangle ABC is flat.
    """
    g = params.geometry
    alpha, beta = np.broadcast_arrays(np.asarray(alpha, dtype=float), np.asarray(beta, dtype=float))
    determinant = g.la * g.lc * np.cos(alpha - beta)
    rows = [[-g.lc * np.sin(beta), g.lc * np.cos(beta)],
            [-g.la * np.cos(alpha), -g.la * np.sin(alpha)]]
    return np.stack([np.stack(row, axis=-1) for row in rows], axis=-2) / determinant[..., None, None]


def arm_points(params, alpha, beta):
    """Points O, A, B, C, D, E, F of Fig. 1 in the arm frame.

    Parameters
    ----------
    params : RobotParameters
    alpha, beta : array_like
        Arm angles [rad] (broadcast).

    Returns
    -------
    dict of str to ndarray, shape (..., 2)
        ``(x, z)`` of each point [m] (module docstring).
    """
    g = params.geometry
    alpha, beta = np.broadcast_arrays(np.asarray(alpha, dtype=float), np.asarray(beta, dtype=float))
    arm = np.stack([np.sin(alpha), np.cos(alpha)], axis=-1)       # A -> D
    forearm = np.stack([np.cos(beta), -np.sin(beta)], axis=-1)    # B -> C, D -> F
    za, _ = slider_positions(params, alpha, beta)
    a = np.stack([np.zeros_like(za), -za], axis=-1)
    b = a + g.la * arm
    c = b + g.lc * forearm
    d = a + (g.la + g.lb) * arm
    return {"O": np.zeros_like(a), "A": a, "B": b, "C": c, "D": d,
            "E": c + g.lb * arm, "F": d + (g.lc + g.ld) * forearm}


def _last_axis_4(values, name):
    """``values`` as a float array whose last axis has length 4."""
    array = np.asarray(values, dtype=float)
    if array.ndim == 0 or array.shape[-1] != 4:
        raise ValueError(f"{name} must have shape (..., 4), got {array.shape}")
    return array

# dynamics.py - inverse dynamics of the palletizer at the joints and at the motor shafts (numeric)
"""Rigid-body dynamics of the palletizer and its drives (numpy).

The model (bodies and symbols as in :mod:`optaccel.parameters`):

* the arm of Fig. 1 in its vertical plane -- big arm ABD, links BC and CE,
  forearm DEF (slender links, centres of mass on their axes), the two
  slider carriages at A and C, and the wrist, gripper and payload as one
  point mass at F -- turning with the waist about the vertical axis;
* the gripper and payload turn about F's vertical axis with the angle
  ``theta + psi``;
* in joint space ``q = (theta, za, xc, psi)`` the generalized forces are
  ``Q = M(q) qdd + c(q, qd) + g(q)`` (eq. 4 of the paper, mapped from the
  arm angles to the sliders by the Jacobian of eqs. 2-3): torques [N m]
  on the rotary joints, forces [N] on the sliders.  The centrifugal and
  Coriolis terms ``c`` are kept, small as they are;
* each motor drives its joint through a reducer (and a ball screw) of
  ratio ``N`` (motor rad per joint rad or m) and efficiency ``eta``.
  The motor torque is ``J_rotor N qdd + J_transmission N qdd + viscous N
  qd + coulomb sign(qd) + Q / N * e`` with ``e = 1/eta`` while the motor
  drives the load (``Q qd >= 0``, also at rest) and ``e = eta`` while the
  load drives the motor.

The computation is independent of the symbolic derivation
(:mod:`optaccel.derivation.arm`, which uses Lagrange's equations): here
every body's position is ``x = p sin(alpha) + r cos(beta)``, ``z = s
cos(alpha) + t sin(beta)`` in the arm frame, its exact acceleration is
formed from that, and d'Alembert's principle gives the forces.  The test
suite checks that the two agree.

All functions take arrays whose last axis has length 4 (axis order of
:data:`optaccel.parameters.AXES`; leading axes broadcast, typically a time
axis of length n) and return arrays of the same leading shape.  This
module does not plan or simulate drives (:mod:`optaccel.servo`).
"""

from __future__ import annotations

import numpy as np

from optaccel.kinematics import arm_angle_jacobian, arm_angles

__all__ = [
    "joint_forces",
    "mass_matrix",
    "gravity_forces",
    "arm_vertical_inertia",
    "transmission_ratios",
    "joint_to_motor",
    "motor_to_joint",
    "load_torque",
    "inverse_dynamics",
    "gravity_torque",
    "reflected_inertia",
    "forward_dynamics",
]


def joint_forces(params, q, qd, qdd):
    """Generalized forces the mechanism needs at the joints (eq. 4).

    Parameters
    ----------
    params : RobotParameters
    q, qd, qdd : array_like, shape (..., 4)
        Joint positions, velocities and accelerations.

    Returns
    -------
    ndarray, shape (..., 4)
        ``M(q) qdd + c(q, qd) + g(q)``: waist torque [N m], vertical and
        horizontal slider forces [N], gripper torque [N m]; no friction, no
        transmission.
    """
    q, qd, qdd = np.broadcast_arrays(*(_joints(v) for v in (q, qd, qdd)))
    arm = _Arm(params, q, qd)
    theta_d = qd[..., 0]
    theta_dd, psi_dd = qdd[..., 0], qdd[..., 3]
    # arm-angle accelerations from the slider accelerations: s = S(alpha, beta) gives
    # sdd = S qdd_arm + (dS/dt) qd_arm, so qdd_arm = K (sdd - (dS/dt) qd_arm)
    slider_dd = qdd[..., 1:3] - arm.slider_bias_acceleration
    alpha_dd, beta_dd = np.moveaxis(np.einsum("...ij,...j->...i", arm.jacobian, slider_dd), -1, 0)
    # d'Alembert on the point masses, in cylindrical coordinates of the turning arm plane
    radius = arm.radius
    radius_dd = (arm.radius_a * alpha_dd[..., None] + arm.radius_b * beta_dd[..., None]
                 + arm.radius_bias)
    height_dd = (arm.height_a * alpha_dd[..., None] + arm.height_b * beta_dd[..., None]
                 + arm.height_bias)
    mass = arm.mass
    radial_force = mass * (radius_dd - radius * theta_d[..., None] ** 2)
    vertical_force = mass * (height_dd + params.gravity_m_s2)
    q_alpha = np.sum(arm.radius_a * radial_force + arm.height_a * vertical_force, axis=-1)
    q_beta = np.sum(arm.radius_b * radial_force + arm.height_b * vertical_force, axis=-1)
    # links turning in the plane, and their inertia about the vertical growing with the tilt
    q_alpha = q_alpha + arm.planar_alpha * alpha_dd - 0.5 * arm.vertical_alpha_da * theta_d ** 2
    q_beta = q_beta + arm.planar_beta * beta_dd - 0.5 * arm.vertical_beta_db * theta_d ** 2
    end = params.bodies.end_inertia_kgm2
    vertical_rate = (np.sum(2.0 * mass * radius * arm.radius_rate, axis=-1)
                     + arm.vertical_alpha_da * arm.alpha_d + arm.vertical_beta_db * arm.beta_d)
    waist = (arm.vertical_inertia + end) * theta_dd + vertical_rate * theta_d + end * psi_dd
    gripper = end * (theta_dd + psi_dd)
    sliders = np.einsum("...ji,...j->...i", arm.jacobian, np.stack([q_alpha, q_beta], axis=-1))
    return np.concatenate([waist[..., None], sliders, gripper[..., None]], axis=-1)


def mass_matrix(params, q):
    """Joint-space inertia matrix ``M(q)``.

    Parameters
    ----------
    params : RobotParameters
    q : array_like, shape (..., 4)
        Joint positions.

    Returns
    -------
    ndarray, shape (..., 4, 4)
        Symmetric positive definite: kg m^2 in the waist and gripper rows
        and columns, kg in the slider block; the waist and the sliders do not
        couple in ``M`` (only through the velocity terms ``c``).
    """
    q = _joints(q)
    arm = _Arm(params, q, np.zeros_like(q))
    # arm-angle inertia, sum of m J^T J plus the links' planar inertia
    mass = arm.mass
    d_aa = np.sum(mass * (arm.radius_a ** 2 + arm.height_a ** 2), axis=-1) + arm.planar_alpha
    d_ab = np.sum(mass * (arm.radius_a * arm.radius_b + arm.height_a * arm.height_b), axis=-1)
    d_bb = np.sum(mass * (arm.radius_b ** 2 + arm.height_b ** 2), axis=-1) + arm.planar_beta
    d_arm = np.stack([np.stack([d_aa, d_ab], axis=-1), np.stack([d_ab, d_bb], axis=-1)], axis=-2)
    sliders = np.einsum("...ki,...kl,...lj->...ij", arm.jacobian, d_arm, arm.jacobian)
    end = params.bodies.end_inertia_kgm2
    matrix = np.zeros(q.shape + (4,))
    matrix[..., 0, 0] = arm.vertical_inertia + end
    matrix[..., 0, 3] = matrix[..., 3, 0] = end
    matrix[..., 3, 3] = end
    matrix[..., 1:3, 1:3] = sliders
    return matrix


def gravity_forces(params, q):
    """Joint forces that hold the robot still against gravity, ``g(q)``.

    Parameters
    ----------
    params : RobotParameters
    q : array_like, shape (..., 4)

    Returns
    -------
    ndarray, shape (..., 4)
        [N m, N, N, N m]; zero on the waist and the gripper.
    """
    q = _joints(q)
    zero = np.zeros_like(q)
    return joint_forces(params, q, zero, zero)


def arm_vertical_inertia(params, q):
    """Inertia of the turning parts about the waist axis [kg m^2].

    Parameters
    ----------
    params : RobotParameters
    q : array_like, shape (..., 4)

    Returns
    -------
    ndarray, shape (...)
        Turntable, carriages, links (point masses and their tilted
        inertia) and the masses at F; without the gripper and payload's
        own inertia about F's axis (``M[0, 0]`` minus that).
    """
    q = _joints(q)
    return _Arm(params, q, np.zeros_like(q)).vertical_inertia


def transmission_ratios(params):
    """Motor angle per joint unit of each axis.

    Parameters
    ----------
    params : RobotParameters

    Returns
    -------
    ndarray, shape (4,)
        [rad/rad, rad/m, rad/m, rad/rad].
    """
    return np.array([axis.transmission.ratio for axis in params.axes])


def joint_to_motor(params, q):
    """Motor angles of joint positions (zero at joint zero).

    Parameters
    ----------
    params : RobotParameters
    q : array_like, shape (..., 4)
        Joint positions [rad, m, m, rad]; also joint velocities or
        accelerations, which map the same way.

    Returns
    -------
    ndarray, shape (..., 4)
        Motor angles [rad].
    """
    return _joints(q) * transmission_ratios(params)


def motor_to_joint(params, motor_angles):
    """Joint positions of motor angles; inverse of :func:`joint_to_motor`.

    Parameters
    ----------
    params : RobotParameters
    motor_angles : array_like, shape (..., 4)
        Motor angles [rad] (or their rates).

    Returns
    -------
    ndarray, shape (..., 4)
        Joint positions [rad, m, m, rad].
    """
    return _joints(motor_angles) / transmission_ratios(params)


def load_torque(params, q, qd, qdd):
    """Torque the mechanism asks of each motor shaft, rotor excluded.

    Parameters
    ----------
    params : RobotParameters
    q, qd, qdd : array_like, shape (..., 4)
        Joint positions, velocities and accelerations.

    Returns
    -------
    ndarray, shape (..., 4)
        [N m] per motor: the joint force through the transmission (with
        its efficiency, module docstring), the transmission's inertia,
        and friction; what :func:`inverse_dynamics` adds is the rotor's
        inertia times the motor acceleration.
    """
    q, qd, qdd = np.broadcast_arrays(*(_joints(v) for v in (q, qd, qdd)))
    ratios = transmission_ratios(params)
    force = joint_forces(params, q, qd, qdd)
    efficiency = np.array([axis.transmission.efficiency for axis in params.axes])
    factor = np.where(force * qd >= 0.0, 1.0 / efficiency, efficiency)
    inertia = np.array([axis.transmission.inertia_kgm2 for axis in params.axes])
    viscous = np.array([axis.friction.viscous_nm_s_per_rad for axis in params.axes])
    coulomb = np.array([axis.friction.coulomb_nm for axis in params.axes])
    return (force / ratios * factor + inertia * ratios * qdd + viscous * ratios * qd
            + coulomb * np.sign(qd))


def inverse_dynamics(params, q, qd, qdd):
    """Motor torque of each axis along a joint trajectory.

    Parameters
    ----------
    params : RobotParameters
    q, qd, qdd : array_like, shape (..., 4)
        Joint positions, velocities and accelerations.

    Returns
    -------
    ndarray, shape (..., 4)
        Electromagnetic torque of each motor [N m]: :func:`load_torque`
        plus the rotor's inertia times the motor acceleration.  Divide by
        ``axis.motor.rated_torque_nm`` for the drive monitor's percentage.
    """
    q, qd, qdd = np.broadcast_arrays(*(_joints(v) for v in (q, qd, qdd)))
    rotor = np.array([axis.motor.rotor_inertia_kgm2 for axis in params.axes])
    return load_torque(params, q, qd, qdd) + rotor * transmission_ratios(params) * qdd


def gravity_torque(params, q):
    """Motor torques that hold the robot at rest at ``q``.

    Parameters
    ----------
    params : RobotParameters
    q : array_like, shape (..., 4)

    Returns
    -------
    ndarray, shape (..., 4)
        ``g(q) / (N eta)`` [N m] (holding counts as driving).
    """
    efficiency = np.array([axis.transmission.efficiency for axis in params.axes])
    return gravity_forces(params, q) / (transmission_ratios(params) * efficiency)


def reflected_inertia(params, q, *, include_rotor=True):
    """Inertia each motor sees, configuration dependent [kg m^2].

    Parameters
    ----------
    params : RobotParameters
    q : array_like, shape (..., 4)
        Joint positions.
    include_rotor : bool
        Add the rotor's own inertia.

    Returns
    -------
    ndarray, shape (..., 4)
        ``M_ii(q) / (N_i^2 eta_i) + J_transmission`` (+ ``J_rotor``): the
        diagonal of the mass matrix at the motor while the motor drives;
        the off-diagonal coupling (vertical with horizontal slider, waist
        with gripper) is left to :func:`inverse_dynamics`.
    """
    ratios = transmission_ratios(params)
    efficiency = np.array([axis.transmission.efficiency for axis in params.axes])
    diagonal = np.diagonal(mass_matrix(params, q), axis1=-2, axis2=-1)
    inertia = diagonal / (ratios ** 2 * efficiency)
    inertia = inertia + np.array([axis.transmission.inertia_kgm2 for axis in params.axes])
    if include_rotor:
        inertia = inertia + np.array([axis.motor.rotor_inertia_kgm2 for axis in params.axes])
    return inertia


def forward_dynamics(params, q, qd, motor_torque, *, iterations=8):
    """Joint accelerations produced by given motor torques.

    Parameters
    ----------
    params : RobotParameters
    q, qd : array_like, shape (..., 4)
        Joint positions and velocities.
    motor_torque : array_like, shape (..., 4)
        Electromagnetic motor torques [N m].
    iterations : int
        Bound on the fixed-point iteration over the efficiency's direction
        (which depends on the joint force, hence on the acceleration).

    Returns
    -------
    qdd : ndarray, shape (..., 4)
        Joint accelerations; :func:`inverse_dynamics` of them gives back
        ``motor_torque`` whenever the power directions are consistent.
    """
    q, qd, torque = np.broadcast_arrays(*(_joints(v) for v in (q, qd, motor_torque)))
    ratios = transmission_ratios(params)
    efficiency = np.array([axis.transmission.efficiency for axis in params.axes])
    motor_side = np.array([axis.motor.rotor_inertia_kgm2 + axis.transmission.inertia_kgm2
                           for axis in params.axes]) * ratios
    viscous = np.array([axis.friction.viscous_nm_s_per_rad for axis in params.axes])
    coulomb = np.array([axis.friction.coulomb_nm for axis in params.axes])
    matrix = mass_matrix(params, q)
    bias = joint_forces(params, q, qd, np.zeros_like(q))
    available = torque - viscous * ratios * qd - coulomb * np.sign(qd)
    factor = np.where(bias * qd >= 0.0, 1.0 / efficiency, efficiency)
    for _ in range(iterations):
        # torque = motor_side qdd + factor / N (M qdd + bias), one row per motor
        system = matrix * (factor / ratios)[..., :, None] + np.eye(4) * motor_side[..., None, :]
        qdd = np.linalg.solve(system, (available - factor / ratios * bias)[..., None])[..., 0]
        force = np.einsum("...ij,...j->...i", matrix, qdd) + bias
        new_factor = np.where(force * qd >= 0.0, 1.0 / efficiency, efficiency)
        if np.array_equal(new_factor, factor):
            break
        factor = new_factor
    return qdd


def _joints(values):
    """``values`` as a float array with last axis 4."""
    array = np.asarray(values, dtype=float)
    if array.ndim == 0 or array.shape[-1] != 4:
        raise ValueError(f"joint arrays must have shape (..., 4), got {array.shape}")
    return array


class _Arm:
    """Kinematic data of every body of the arm at one state (arrays over the leading axes).

    Body ``k`` sits at radius ``x = p_k sin(alpha) + r_k cos(beta)`` and
    height ``z = s_k cos(alpha) + t_k sin(beta)`` in the arm frame; the
    columns of the coefficient table are the bodies: carriage at A,
    carriage at C, big arm, link BC, link CE, forearm, end mass at F.
    """

    def __init__(self, params, q, qd):
        g, b = params.geometry, params.bodies
        la, lb, lc, ld = g.la, g.lb, g.lc, g.ld
        s1, s2 = b.big_arm.com_distance_m, b.link_bc.com_distance_m
        s3, s4 = b.link_ce.com_distance_m, b.forearm.com_distance_m
        p = np.array([0.0, la, s1, la, la + s3, la + lb, la + lb])
        r = np.array([0.0, lc, 0.0, s2, lc, s4, lc + ld])
        s = np.array([-la, 0.0, s1 - la, 0.0, s3, lb, lb])
        t = np.array([lc, 0.0, lc, lc - s2, 0.0, lc - s4, -ld])
        self.mass = np.array([b.vertical_carriage_mass_kg, b.horizontal_carriage_mass_kg,
                              b.big_arm.mass_kg, b.link_bc.mass_kg, b.link_ce.mass_kg,
                              b.forearm.mass_kg, b.end_mass_kg])
        za, xc = q[..., 1], q[..., 2]
        alpha, beta = arm_angles(params, za, xc)
        self.jacobian = arm_angle_jacobian(params, alpha, beta)
        alpha_d, beta_d = np.moveaxis(np.einsum("...ij,...j->...i", self.jacobian, qd[..., 1:3]), -1, 0)
        self.alpha_d, self.beta_d = alpha_d, beta_d
        sa, ca, sb, cb = (f(x)[..., None] for f, x in
                          ((np.sin, alpha), (np.cos, alpha), (np.sin, beta), (np.cos, beta)))
        ad, bd = alpha_d[..., None], beta_d[..., None]
        self.radius = p * sa + r * cb
        self.height = s * ca + t * sb
        self.radius_a, self.radius_b = p * ca, -r * sb       # d radius / d(alpha, beta)
        self.height_a, self.height_b = -s * sa, t * cb       # d height / d(alpha, beta)
        self.radius_rate = self.radius_a * ad + self.radius_b * bd
        self.radius_bias = -p * sa * ad ** 2 - r * cb * bd ** 2
        self.height_bias = -s * ca * ad ** 2 - t * sb * bd ** 2
        self.slider_bias_acceleration = np.stack(
            [-la * np.cos(alpha) * alpha_d ** 2 + lc * np.sin(beta) * beta_d ** 2,
             -la * np.sin(alpha) * alpha_d ** 2 - lc * np.cos(beta) * beta_d ** 2], axis=-1)
        # planar inertia of the links turning with alpha (ABD, CE) and with beta (BC, DEF)
        alpha_links, beta_links = (b.big_arm, b.link_ce), (b.link_bc, b.forearm)
        self.planar_alpha = sum(link.inertia_kgm2 for link in alpha_links)
        self.planar_beta = sum(link.inertia_kgm2 for link in beta_links)
        # about the vertical, a link tilted by gamma from it has axial cos^2 + normal sin^2;
        # gamma = alpha for ABD and CE, pi/2 + beta for BC and DEF
        spread_alpha = sum(link.inertia_kgm2 - link.axial_inertia_kgm2 for link in alpha_links)
        spread_beta = sum(link.inertia_kgm2 - link.axial_inertia_kgm2 for link in beta_links)
        tilted = (sum(link.axial_inertia_kgm2 for link in alpha_links) + spread_alpha * np.sin(alpha) ** 2
                  + sum(link.axial_inertia_kgm2 for link in beta_links) + spread_beta * np.cos(beta) ** 2)
        self.vertical_alpha_da = spread_alpha * np.sin(2.0 * alpha)
        self.vertical_beta_db = -spread_beta * np.sin(2.0 * beta)
        self.vertical_inertia = (b.turntable_inertia_kgm2 + tilted
                                 + np.sum(self.mass * self.radius ** 2, axis=-1))

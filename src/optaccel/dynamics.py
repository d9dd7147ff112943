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

from typing import NamedTuple

import numpy as np

from optaccel.kinematics import arm_angles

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
    alpha_dd, beta_dd = arm.to_arm(qdd[..., 1] - arm.za_bias, qdd[..., 2] - arm.xc_bias)
    # d'Alembert on the point masses, in cylindrical coordinates of the turning arm plane:
    # body k's radial acceleration less the centripetal part is p_k R_p + r_k R_r, its
    # vertical acceleration plus gravity s_k H_s + t_k H_t + g; the generalized forces of
    # all bodies together are then sums over the bodies' moments (m p^2, m p r, ...)
    sa, ca, sb, cb = arm.sa, arm.ca, arm.sb, arm.cb
    ad2, bd2, td2 = arm.alpha_d ** 2, arm.beta_d ** 2, theta_d ** 2
    radial_p = ca * alpha_dd - sa * (ad2 + td2)
    radial_r = -sb * beta_dd - cb * (bd2 + td2)
    height_s = -sa * alpha_dd - ca * ad2
    height_t = cb * beta_dd - sb * bd2
    m, gravity = arm.moments, params.gravity_m_s2
    q_alpha = (ca * (m.pp * radial_p + m.pr * radial_r)
               - sa * (m.ss * height_s + m.st * height_t + m.s * gravity))
    q_beta = (-sb * (m.pr * radial_p + m.rr * radial_r)
              + cb * (m.st * height_s + m.tt * height_t + m.t * gravity))
    # links turning in the plane, and their inertia about the vertical growing with the tilt
    q_alpha = q_alpha + arm.planar_alpha * alpha_dd - 0.5 * arm.vertical_alpha_da * td2
    q_beta = q_beta + arm.planar_beta * beta_dd - 0.5 * arm.vertical_beta_db * td2
    end = params.bodies.end_inertia_kgm2
    # d/dt of sum m radius^2, with radius = p sa + r cb
    radius_rate = 2.0 * (arm.alpha_d * ca * (m.pp * sa + m.pr * cb)
                         - arm.beta_d * sb * (m.pr * sa + m.rr * cb))
    vertical_rate = (radius_rate + arm.vertical_alpha_da * arm.alpha_d
                     + arm.vertical_beta_db * arm.beta_d)
    waist = (arm.vertical_inertia + end) * theta_dd + vertical_rate * theta_d + end * psi_dd
    gripper = end * (theta_dd + psi_dd)
    # slider forces: K^T (Q_alpha, Q_beta)
    za_force = arm.k_aa * q_alpha + arm.k_ba * q_beta
    xc_force = arm.k_ax * q_alpha + arm.k_bx * q_beta
    return np.stack([waist, za_force, xc_force, gripper], axis=-1)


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
    # arm-angle inertia, sum of m J^T J plus the links' planar inertia (J = d(radius, height)
    # / d(alpha, beta) = [[p ca, -r sb], [-s sa, t cb]] for each body)
    m, sa, ca, sb, cb = arm.moments, arm.sa, arm.ca, arm.sb, arm.cb
    d_aa = m.pp * ca ** 2 + m.ss * sa ** 2 + arm.planar_alpha
    d_ab = -m.pr * ca * sb - m.st * sa * cb
    d_bb = m.rr * sb ** 2 + m.tt * cb ** 2 + arm.planar_beta
    # in the sliders: K^T D K, K = d(alpha, beta) / d(za, xc)
    k_aa, k_ax, k_ba, k_bx = arm.k_aa, arm.k_ax, arm.k_ba, arm.k_bx
    zz = k_aa * (d_aa * k_aa + d_ab * k_ba) + k_ba * (d_ab * k_aa + d_bb * k_ba)
    zx = k_aa * (d_aa * k_ax + d_ab * k_bx) + k_ba * (d_ab * k_ax + d_bb * k_bx)
    xx = k_ax * (d_aa * k_ax + d_ab * k_bx) + k_bx * (d_ab * k_ax + d_bb * k_bx)
    end = params.bodies.end_inertia_kgm2
    matrix = np.zeros(q.shape + (4,))
    matrix[..., 0, 0] = arm.vertical_inertia + end
    matrix[..., 0, 3] = matrix[..., 3, 0] = end
    matrix[..., 3, 3] = end
    matrix[..., 1, 1] = zz
    matrix[..., 1, 2] = matrix[..., 2, 1] = zx
    matrix[..., 2, 2] = xx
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


class _Moments(NamedTuple):
    """Sums over the bodies of ``m`` times products of their coefficients (class ``_Arm``)."""

    pp: float
    pr: float
    rr: float
    ss: float
    st: float
    tt: float
    s: float
    t: float


class _Arm:
    """Kinematic data of the arm at one state (arrays over the leading axes).

    Body ``k`` sits at radius ``x = p_k sin(alpha) + r_k cos(beta)`` and
    height ``z = s_k cos(alpha) + t_k sin(beta)`` in the arm frame; the
    columns of the coefficient table are the bodies: carriage at A,
    carriage at C, big arm, link BC, link CE, forearm, end mass at F.
    Every force of the point masses is a sum over the bodies of ``m_k``
    times a product of two coefficients, so the table enters only through
    its moments (``_Moments``) and the state through the arm angles' sines
    and cosines.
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
        mass = np.array([b.vertical_carriage_mass_kg, b.horizontal_carriage_mass_kg,
                         b.big_arm.mass_kg, b.link_bc.mass_kg, b.link_ce.mass_kg,
                         b.forearm.mass_kg, b.end_mass_kg])
        self.moments = m = _Moments(*(float(np.dot(mass, x * y)) for x, y in
                                      ((p, p), (p, r), (r, r), (s, s), (s, t), (t, t))),
                                    float(np.dot(mass, s)), float(np.dot(mass, t)))
        za, xc = q[..., 1], q[..., 2]
        shape = za.shape
        if za.size > 1 and all(np.all(x == x.flat[0]) for x in (za, xc, qd[..., 1], qd[..., 2])):
            # the arm's state is the same at every sample (the waist or the gripper moving
            # alone): the arm's data of one sample, broadcast (read-only) to all
            one = _Arm(params, q.reshape(-1, 4)[:1], qd.reshape(-1, 4)[:1])
            for name, value in vars(one).items():
                setattr(self, name, np.broadcast_to(value.reshape(()), shape)
                        if isinstance(value, np.ndarray) else value)
            return
        alpha, beta = arm_angles(params, za, xc)
        sa, ca, sb, cb = np.sin(alpha), np.cos(alpha), np.sin(beta), np.cos(beta)
        self.sa, self.ca, self.sb, self.cb = sa, ca, sb, cb
        # K = d(alpha, beta) / d(za, xc) (kinematics.arm_angle_jacobian), entry by entry
        determinant = la * lc * (ca * cb + sa * sb)
        self.k_aa, self.k_ax = -lc * sb / determinant, lc * cb / determinant
        self.k_ba, self.k_bx = -la * ca / determinant, -la * sa / determinant
        self.alpha_d, self.beta_d = self.to_arm(qd[..., 1], qd[..., 2])
        ad2, bd2 = self.alpha_d ** 2, self.beta_d ** 2
        # (dS/dt) qd_arm of the sliders za = la ca - lc sb, xc = la sa + lc cb
        self.za_bias = -la * ca * ad2 + lc * sb * bd2
        self.xc_bias = -la * sa * ad2 - lc * cb * bd2
        # planar inertia of the links turning with alpha (ABD, CE) and with beta (BC, DEF)
        alpha_links, beta_links = (b.big_arm, b.link_ce), (b.link_bc, b.forearm)
        self.planar_alpha = sum(link.inertia_kgm2 for link in alpha_links)
        self.planar_beta = sum(link.inertia_kgm2 for link in beta_links)
        # about the vertical, a link tilted by gamma from it has axial cos^2 + normal sin^2;
        # gamma = alpha for ABD and CE, pi/2 + beta for BC and DEF
        spread_alpha = sum(link.inertia_kgm2 - link.axial_inertia_kgm2 for link in alpha_links)
        spread_beta = sum(link.inertia_kgm2 - link.axial_inertia_kgm2 for link in beta_links)
        axial = sum(link.axial_inertia_kgm2 for link in alpha_links + beta_links)
        tilted = axial + spread_alpha * sa ** 2 + spread_beta * cb ** 2
        self.vertical_alpha_da = 2.0 * spread_alpha * sa * ca
        self.vertical_beta_db = -2.0 * spread_beta * sb * cb
        # sum m radius^2 with radius = p sa + r cb
        self.vertical_inertia = (b.turntable_inertia_kgm2 + tilted
                                 + m.pp * sa ** 2 + 2.0 * m.pr * sa * cb + m.rr * cb ** 2)

    def to_arm(self, za, xc):
        """Arm-angle rates ``K (za, xc)`` of slider rates."""
        return self.k_aa * za + self.k_ax * xc, self.k_ba * za + self.k_bx * xc

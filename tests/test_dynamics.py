# test_dynamics.py - inverse dynamics of the palletizer at the joints and at the motors
"""Hand-worked reference values, invariants at seeded random states, the gate move's torque budget."""

import math

import numpy as np
import pytest
from conftest import random_joint_states

import optaccel
from optaccel import dynamics, kinematics
from optaccel.parameters import load_parameters

N_RANDOM = 2_000


@pytest.fixture(scope="module")
def payload_only():
    """Every body but the payload made negligible (1e-12 of its value): a point mass at F."""
    paths = [f"bodies.{link}.{field}" for link in ("big_arm", "link_bc", "link_ce", "forearm")
             for field in ("mass", "inertia", "axial_inertia")]
    paths += [f"bodies.{name}" for name in ("vertical_carriage_mass", "horizontal_carriage_mass",
                                            "turntable_inertia", "wrist_mass", "gripper_mass",
                                            "gripper_inertia")]
    return load_parameters(scale={path: 1e-12 for path in paths}, plausible=False)  # idealised: not plausible


def potential_energy(params, q):
    """Potential energy from Fig. 1's points, independent of dynamics.py [J]."""
    alpha, beta = kinematics.arm_angles(params, q[..., 1], q[..., 2])
    p = kinematics.arm_points(params, alpha, beta)
    b = params.bodies

    def along(start, end, link):
        direction = (p[end] - p[start]) / np.linalg.norm(p[end] - p[start], axis=-1)[..., None]
        return (p[start] + link.com_distance_m * direction)[..., 1]

    heights = (b.big_arm.mass_kg * along("A", "D", b.big_arm)
               + b.link_bc.mass_kg * along("B", "C", b.link_bc)
               + b.link_ce.mass_kg * along("C", "E", b.link_ce)
               + b.forearm.mass_kg * along("D", "F", b.forearm)
               + b.vertical_carriage_mass_kg * p["A"][..., 1] + b.horizontal_carriage_mass_kg * p["C"][..., 1]
               + b.end_mass_kg * p["F"][..., 1])
    return params.gravity_m_s2 * heights


def test_point_payload_reference_values(payload_only):
    """Check gravity, inertia and centrifugal/Coriolis forces of a point mass at F by hand.

    F = ((1 + r) xc, r za) with r = 4: the vertical slider holds m g r, the
    sliders' masses are m r^2 and m (1 + r)^2, the waist's inertia is m rho^2
    + J_payload, turning at omega needs -m (1 + r)^2 xc omega^2 on the
    horizontal slider, and the radius growing at (1 + r) xd needs the
    Coriolis torque 2 m rho (1 + r) xd omega on the waist.
    """
    params = payload_only
    m, r, g = params.bodies.payload_mass_kg, params.geometry.pantograph_ratio, params.gravity_m_s2
    j = params.bodies.payload_inertia_kgm2
    q = np.array([0.3, 0.25, 0.40, -0.2])
    rho = (1 + r) * q[2]
    tol = dict(rtol=1e-9, atol=1e-6)
    np.testing.assert_allclose(dynamics.gravity_forces(params, q), [0.0, m * g * r, 0.0, 0.0], **tol)
    np.testing.assert_allclose(dynamics.mass_matrix(params, q),
                               [[m * rho ** 2 + j, 0, 0, j], [0, m * r ** 2, 0, 0],
                                [0, 0, m * (1 + r) ** 2, 0], [j, 0, 0, j]], **tol)
    omega, xd = 0.7, 0.05
    zero = np.zeros(4)
    velocity_only = (dynamics.joint_forces(params, q, [omega, 0.0, xd, 0.0], zero)
                     - dynamics.gravity_forces(params, q))
    np.testing.assert_allclose(velocity_only, [2 * m * rho * (1 + r) * xd * omega, 0.0,
                                               -m * (1 + r) ** 2 * q[2] * omega ** 2, 0.0], **tol)


def test_mass_matrix_symmetric_positive_definite(params):
    """Check that M(q) is symmetric positive definite at seeded random poses."""
    rng = np.random.default_rng(101)
    q, _, _ = random_joint_states(params, rng, N_RANDOM)
    matrix = dynamics.mass_matrix(params, q)
    np.testing.assert_allclose(matrix, np.swapaxes(matrix, -1, -2), rtol=1e-13, atol=1e-9)
    eigenvalues = np.linalg.eigvalsh(matrix)
    worst = int(np.argmin(eigenvalues[:, 0]))
    assert eigenvalues[worst, 0] > 0.1, (
        f"smallest eigenvalue {eigenvalues[worst, 0]} at q = {q[worst].tolist()}")


def test_forces_are_linear_in_acceleration(params):
    """Check Q(q, qd, qdd) - Q(q, qd, 0) == M(q) qdd."""
    rng = np.random.default_rng(102)
    q, qd, qdd = random_joint_states(params, rng, N_RANDOM)
    difference = dynamics.joint_forces(params, q, qd, qdd) - dynamics.joint_forces(params, q, qd, 0 * qdd)
    np.testing.assert_allclose(difference, np.einsum("nij,nj->ni", dynamics.mass_matrix(params, q), qdd),
                               rtol=1e-10, atol=1e-8)


def test_gravity_is_the_gradient_of_the_potential(params):
    """Check g(q) against central differences of a potential built from Fig. 1's points."""
    rng = np.random.default_rng(103)
    q, _, _ = random_joint_states(params, rng, 200)
    h = 1e-6
    gradient = np.zeros_like(q)
    for k in range(4):
        step = np.zeros(4)
        step[k] = h
        gradient[:, k] = (potential_energy(params, q + step) - potential_energy(params, q - step)) / (2 * h)
    np.testing.assert_allclose(dynamics.gravity_forces(params, q), gradient, rtol=1e-6, atol=1e-4)


def test_power_balance_along_a_trajectory(params):
    """Check d/dt (T + V) == qd . Q along a smooth joint trajectory (Coriolis terms consistent with M)."""
    t = np.linspace(0.0, 2.0, 4001)
    q = np.stack([1.2 * np.sin(1.3 * t), 0.2 + 0.1 * np.sin(2.1 * t), 0.35 + 0.1 * np.cos(1.7 * t),
                  np.sin(3 * t)], -1)
    qd = np.stack([1.56 * np.cos(1.3 * t), 0.21 * np.cos(2.1 * t), -0.17 * np.sin(1.7 * t),
                   3 * np.cos(3 * t)], -1)
    qdd = np.stack([-2.028 * np.sin(1.3 * t), -0.441 * np.sin(2.1 * t), -0.289 * np.cos(1.7 * t),
                    -9 * np.sin(3 * t)], -1)
    kinetic = 0.5 * np.einsum("ni,nij,nj->n", qd, dynamics.mass_matrix(params, q), qd)
    energy = kinetic + potential_energy(params, q)
    power = np.einsum("ni,ni->n", qd, dynamics.joint_forces(params, q, qd, qdd))
    rate = np.gradient(energy, t, edge_order=2)
    np.testing.assert_allclose(rate[2:-2], power[2:-2], rtol=0, atol=1e-5 * np.abs(power).max())


def test_torque_at_rest_is_gravity_torque(params):
    """Check inverse_dynamics(q, 0, 0) == g(q) / (N eta), zero on waist and gripper."""
    rng = np.random.default_rng(104)
    q, _, _ = random_joint_states(params, rng, N_RANDOM)
    zero = np.zeros_like(q)
    at_rest = dynamics.inverse_dynamics(params, q, zero, zero)
    ratios = dynamics.transmission_ratios(params)
    efficiency = np.array([a.transmission.efficiency for a in params.axes])
    np.testing.assert_allclose(at_rest, dynamics.gravity_torque(params, q), rtol=1e-14, atol=1e-14)
    np.testing.assert_allclose(at_rest, dynamics.gravity_forces(params, q) / (ratios * efficiency),
                               rtol=1e-14, atol=1e-14)
    np.testing.assert_allclose(at_rest[:, [0, 3]], 0.0, atol=1e-12)
    assert np.all(at_rest[:, 1] > 0.0)  # the arm's weight lifts pin A: the vertical slider holds it down


def test_transmission_ratios_and_round_trip(params):
    """Check the ratios (reducer; reducer x 2 pi / lead) and joint <-> motor round trips."""
    t = {a.name: a.transmission for a in params.axes}
    expected = [t["waist"].reducer_ratio,
                t["vertical"].reducer_ratio * 2 * math.pi / t["vertical"].screw_lead_m,
                t["horizontal"].reducer_ratio * 2 * math.pi / t["horizontal"].screw_lead_m,
                t["gripper"].reducer_ratio]
    np.testing.assert_allclose(dynamics.transmission_ratios(params), expected, rtol=1e-15)
    assert expected[1] == pytest.approx(2 * 2 * math.pi / 0.010, rel=1e-12)
    rng = np.random.default_rng(105)
    q, _, _ = random_joint_states(params, rng, 100)
    np.testing.assert_allclose(dynamics.motor_to_joint(params, dynamics.joint_to_motor(params, q)), q,
                               rtol=1e-15, atol=1e-15)


def test_reflected_inertia_is_the_response_to_unit_motor_acceleration(params):
    """Check reflected_inertia against the torque a unit motor acceleration takes from rest."""
    rng = np.random.default_rng(106)
    q, _, _ = random_joint_states(params, rng, 50)
    inertia = dynamics.reflected_inertia(params, q)
    ratios = dynamics.transmission_ratios(params)
    zero = np.zeros_like(q)
    for k in range(4):
        qdd = zero.copy()
        qdd[:, k] = 1.0 / ratios[k]
        torque = dynamics.inverse_dynamics(params, q, zero, qdd) - dynamics.gravity_torque(params, q)
        np.testing.assert_allclose(torque[:, k], inertia[:, k], rtol=1e-12, err_msg=params.axes[k].name)
    rotor = np.array([a.motor.rotor_inertia_kgm2 for a in params.axes])
    np.testing.assert_allclose(dynamics.reflected_inertia(params, q, include_rotor=False), inertia - rotor,
                               rtol=1e-14)
    loadless = dynamics.load_torque(params, q, zero, qdd) - dynamics.inverse_dynamics(params, q, zero, qdd)
    np.testing.assert_allclose(loadless[:, 3], -rotor[3] * ratios[3] * qdd[:, 3], rtol=1e-14)


def test_efficiency_follows_the_power_direction(params):
    """Check that lowering the tool at constant speed takes g eta / N plus friction, raising g / (N eta)."""
    q = np.array([0.0, 0.25, 0.40, 0.0])
    vertical = params.axis("vertical")
    eta, n = vertical.transmission.efficiency, vertical.transmission.ratio
    friction = vertical.friction
    holding = dynamics.gravity_forces(params, q)[1]
    for speed, factor in ((-0.05, eta), (0.05, 1 / eta)):  # za falls: the tool goes down
        qd = np.array([0.0, speed, 0.0, 0.0])
        torque = dynamics.inverse_dynamics(params, q, qd, np.zeros(4))[1]
        # at constant slider speed the arm angles accelerate slightly: the centrifugal part stays in
        velocity_part = dynamics.joint_forces(params, q, qd, np.zeros(4))[1] - holding
        expected = ((holding + velocity_part) / n * factor + friction.viscous_nm_s_per_rad * n * speed
                    + friction.coulomb_nm * math.copysign(1.0, speed))
        assert abs(velocity_part) < 1e-3 * holding
        np.testing.assert_allclose(torque, expected, rtol=1e-13)


def test_forward_dynamics_inverts_inverse_dynamics(params):
    """Check forward_dynamics(q, qd, inverse_dynamics(q, qd, qdd)) == qdd at random states."""
    rng = np.random.default_rng(107)
    q, qd, qdd = random_joint_states(params, rng, N_RANDOM)
    torque = dynamics.inverse_dynamics(params, q, qd, qdd)
    back = dynamics.forward_dynamics(params, q, qd, torque)
    np.testing.assert_allclose(back, qdd, rtol=1e-9, atol=1e-9)


def test_shape_errors(params):
    """Check that arrays without a last axis of 4 are rejected."""
    with pytest.raises(ValueError, match=r"shape \(\.\.\., 4\)"):
        dynamics.inverse_dynamics(params, np.zeros(3), np.zeros(3), np.zeros(3))


def gate_move(params, durations, samples=801):
    """Joint trajectory of the gate move, rest to rest on each of its three segments (optimal T)."""
    joints = kinematics.inverse_kinematics(params, np.array(params.required_points))
    positions, velocities, accelerations = [], [], []
    for segment, tf in enumerate(durations):
        t = np.linspace(0.0, tf, samples)
        per_axis = [optaccel.plan(joints[segment, k], joints[segment + 1, k], tf, vmax=1e3,
                                  amax=1e3).sample(t) for k in range(4)]
        positions.append(np.stack([p for p, _, _ in per_axis], -1))
        velocities.append(np.stack([v for _, v, _ in per_axis], -1))
        accelerations.append(np.stack([a for _, _, a in per_axis], -1))
    return tuple(np.concatenate(x) for x in (positions, velocities, accelerations))


@pytest.mark.parametrize("durations", [(2.0, 4.0, 2.0), (1.5, 5.0, 1.5), (2.5, 3.0, 2.5)])
def test_gate_move_within_three_times_rated_torque(params, durations):
    """Check the brief's budget: an 8 s gate move needs < 3x rated torque and <= rated speed per axis."""
    q, qd, qdd = gate_move(params, durations)
    torque = dynamics.inverse_dynamics(params, q, qd, qdd)
    rated = np.array([a.motor.rated_torque_nm for a in params.axes])
    speed = np.abs(dynamics.joint_to_motor(params, qd)).max(axis=0)
    rated_speed = np.array([a.motor.rated_speed_rad_s for a in params.axes])
    peak = np.abs(torque).max(axis=0) / rated
    assert np.all(peak < 3.0), f"peak torque / rated {peak.tolist()} for segments {durations}"
    assert np.all(speed <= rated_speed), f"peak speed / rated {(speed / rated_speed).tolist()}"
    # the waist's centrifugal pull on the horizontal slider is not negligible at the motor
    coupling = (dynamics.joint_forces(params, q, qd, qdd) - dynamics.joint_forces(params, q, 0 * qd, qdd))
    assert np.abs(coupling[:, 2]).max() > 100.0  # N

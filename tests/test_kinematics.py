# test_kinematics.py - poses, joints and arm angles of the pantograph palletizer
"""Round trips, the gate points, Fig. 1's link lengths and derivatives against finite differences."""

import math

import numpy as np
import pytest

from optaccel import kinematics

N_RANDOM = 20_000


def random_joints(params, rng, n):
    """Joint positions uniform over the strokes (waist and gripper within +-pi)."""
    low = np.array([max(a.stroke_min, -math.pi) for a in params.axes])
    high = np.array([min(a.stroke_max, math.pi) for a in params.axes])
    return rng.uniform(low, high, (n, 4))


def test_gate_points_reference_joints(params):
    """Check the gate points' joints, worked by hand from the pantograph ratio 4 (gains 5 and 4)."""
    poses = np.array(params.required_points)
    q = kinematics.inverse_kinematics(params, poses)
    # za = (z + 0.482 + 0.45) / 4, xc = radius / 5, psi = c - theta
    expected = [[0.0, 0.173, 0.42, 0.0], [0.0, 0.293, 0.38, 0.0],
                [math.pi / 2, 0.293, 0.38, -math.pi / 2], [math.pi / 2, 0.173, 0.42, -math.pi / 2]]
    np.testing.assert_allclose(q, expected, rtol=0, atol=1e-15)
    assert kinematics.pantograph_gains(params) == pytest.approx((5.0, 4.0), rel=1e-15)


def test_inverse_then_forward_round_trip(params):
    """Check FK(IK(pose)) == pose at seeded random reachable poses."""
    rng = np.random.default_rng(20240601)
    q = random_joints(params, rng, N_RANDOM)
    poses = kinematics.forward_kinematics(params, q)
    back = kinematics.forward_kinematics(params, kinematics.inverse_kinematics(params, poses))
    for i in np.flatnonzero(np.abs(back - poses).max(axis=1) > 1e-12)[:1]:
        pytest.fail(f"round trip failed at pose {poses[i].tolist()}")
    np.testing.assert_allclose(back, poses, rtol=0, atol=1e-12)
    # and the joints themselves (theta within (-pi, pi])
    np.testing.assert_allclose(kinematics.inverse_kinematics(params, poses), q, rtol=0, atol=1e-12)


def test_forward_kinematics_through_fig_1(params):
    """Check that F from the chain A-B-D-F of Fig. 1 (eqs. 2-3) is the pantograph image of the pins."""
    rng = np.random.default_rng(7)
    q = random_joints(params, rng, N_RANDOM)
    alpha, beta = kinematics.arm_angles(params, q[:, 1], q[:, 2])
    points = kinematics.arm_points(params, alpha, beta)
    radial_gain, vertical_gain = kinematics.pantograph_gains(params)
    np.testing.assert_allclose(points["F"], np.stack([radial_gain * q[:, 2], vertical_gain * q[:, 1]], -1),
                               rtol=0, atol=1e-12)
    pose = kinematics.forward_kinematics(params, q)
    g = params.geometry
    np.testing.assert_allclose(np.hypot(pose[:, 0], pose[:, 1]), points["F"][:, 0], rtol=0, atol=1e-12)
    np.testing.assert_allclose(pose[:, 2], g.frame_height_m + points["F"][:, 1] - g.tool_length_m,
                               rtol=0, atol=1e-12)


def test_fig_1_link_lengths_and_pins(params):
    """Check the links' lengths, the pins on their slider axes and the parallelogram BCED."""
    rng = np.random.default_rng(11)
    q = random_joints(params, rng, N_RANDOM)
    alpha, beta = kinematics.arm_angles(params, q[:, 1], q[:, 2])
    p = kinematics.arm_points(params, alpha, beta)
    g = params.geometry

    def length(a, b):
        return np.hypot(*(p[a] - p[b]).T)

    for (a, b), expected in {("A", "B"): g.la, ("B", "C"): g.lc, ("C", "E"): g.lb, ("D", "E"): g.lc,
                             ("A", "D"): g.la + g.lb, ("D", "F"): g.lc + g.ld, ("B", "D"): g.lb,
                             ("E", "F"): g.ld}.items():
        np.testing.assert_allclose(length(a, b), expected, rtol=1e-12, err_msg=a + b)
    np.testing.assert_allclose(p["A"], np.stack([0 * q[:, 1], -q[:, 1]], -1), atol=1e-12)
    np.testing.assert_allclose(p["C"], np.stack([q[:, 2], 0 * q[:, 2]], -1), atol=1e-12)
    np.testing.assert_allclose(p["E"] - p["D"], p["C"] - p["B"], atol=1e-12)
    # the configuration of eqs. 2-3: B on O's side of the line AC
    def side(point):
        (ux, uz), (vx, vz) = (p["C"] - p["A"]).T, (point - p["A"]).T
        return np.sign(ux * vz - uz * vx)

    assert np.all(side(p["B"]) == side(p["O"]))


def test_arm_angles_invert_slider_positions(params):
    """Check eqs. 2-3 against their inverse at random arm angles of the configuration."""
    rng = np.random.default_rng(3)
    alpha = rng.uniform(-0.3, 0.8, N_RANDOM)
    beta = rng.uniform(-0.5, 0.8, N_RANDOM)
    za, xc = kinematics.slider_positions(params, alpha, beta)
    keep = (xc > 0.05) & (np.abs(alpha - beta) < 1.3)
    back = kinematics.arm_angles(params, za[keep], xc[keep])
    np.testing.assert_allclose(back, [alpha[keep], beta[keep]], rtol=0, atol=1e-9)


def test_arm_angle_jacobian_against_finite_differences(params):
    """Check d(alpha, beta)/d(za, xc) against central differences of eqs. 2-3."""
    rng = np.random.default_rng(5)
    q = random_joints(params, rng, 500)
    za, xc = q[:, 1], q[:, 2]
    alpha, beta = kinematics.arm_angles(params, za, xc)
    jacobian = kinematics.arm_angle_jacobian(params, alpha, beta)
    h = 1e-6
    for column, (dz, dx) in enumerate([(h, 0.0), (0.0, h)]):
        plus = np.array(kinematics.arm_angles(params, za + dz, xc + dx))
        minus = np.array(kinematics.arm_angles(params, za - dz, xc - dx))
        np.testing.assert_allclose(jacobian[:, :, column], ((plus - minus) / (2 * h)).T, rtol=1e-6, atol=1e-6)


def test_joint_trajectory_against_finite_differences(params):
    """Check joint velocities and accelerations of a smooth tool path against differences of IK."""
    t = np.linspace(0.0, 2.0, 2001)
    step = t[1] - t[0]
    # a curved path through the workspace: radius, heading, height and tool angle all moving
    radius = 1.6 + 0.4 * np.sin(t)
    heading = 0.3 + 0.6 * t ** 2  # stays inside (-pi, pi], atan2's range
    pose = np.stack([radius * np.cos(heading), radius * np.sin(heading), 0.2 * np.cos(3 * t), 0.5 * t], -1)
    velocity = np.gradient(pose, step, axis=0, edge_order=2)
    acceleration = np.gradient(velocity, step, axis=0, edge_order=2)
    q, qd, qdd = kinematics.joint_trajectory(params, pose, velocity, acceleration)
    inner = slice(5, -5)
    np.testing.assert_allclose(qd[inner], np.gradient(q, step, axis=0)[inner], rtol=0, atol=1e-5)
    np.testing.assert_allclose(qdd[inner], np.gradient(qd, step, axis=0)[inner], rtol=0, atol=1e-4)


def test_out_of_stroke_is_named(params):
    """Check that an unreachable pose raises ValueError naming the axis and the sample."""
    poses = np.array([params.required_points[0], (3.0, 0.0, 0.0, 0.0)])
    with pytest.raises(ValueError, match=r"sample \(1,\).*horizontal = 0\.6 m outside its stroke"):
        kinematics.inverse_kinematics(params, poses)
    q = kinematics.inverse_kinematics(params, poses, check=False)
    assert q[1, 2] == pytest.approx(0.6, rel=1e-15)
    with pytest.raises(ValueError, match=r"shape \(\.\.\., 4\)"):
        kinematics.inverse_kinematics(params, [1.0, 2.0, 3.0])


def test_elbow_angle_nan_outside_the_triangle(params):
    """Check the law of cosines and NaN where the triangle ABC cannot close."""
    g = params.geometry
    assert math.isnan(kinematics.elbow_angle(params, 0.0, g.la + g.lc + 0.01))
    np.testing.assert_allclose(kinematics.elbow_angle(params, 0.0, math.hypot(g.la, g.lc)), math.pi / 2,
                               rtol=1e-14)

# test_servo.py - the servo drive cascade: steady states, hand computations, two integrators agreeing
"""The drive simulation of :mod:`optaccel.servo`.

Three kinds of check: steady states the cascade must reach (zero error
with the PI loop, torque equal to the load), torque percentages against a
hand computation from the robot's inertia, gravity and friction, and the
python-control simulation against independent integrations -- scipy's
``solve_ivp`` of the same cascade, and a ``control.nlsys`` whose plant
inertia and gravity follow the actual configuration (which bounds the
error of evaluating the load along the plan).
"""

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from optaccel import experiments, sensitivity, simulation, traditional_t
from optaccel.dynamics import gravity_torque, reflected_inertia, transmission_ratios
from optaccel.kinematics import inverse_kinematics
from optaccel.parameters import AXES, load_parameters
from optaccel.servo import (
    STATES,
    DriveTuning,
    closed_loop,
    drive_tunings,
    plant_inertia,
    reference_commands,
    rest_state,
    simulate_axes,
)

PERIOD = 1e-3
SUBSTEPS = 4
#: A drive of the horizontal axis's size (rotor 12.6 kg cm^2, 1.5 kg cm^2 of load).
DRIVE = DriveTuning(name="test", rated_torque_nm=6.0, inertia_kgm2=2.76e-3, rotor_inertia_kgm2=1.26e-3,
                    position_gain_per_s=40.0, velocity_gain_nm_s=1.04, velocity_integral_time_s=0.01,
                    current_bandwidth_rad_s=2 * math.pi * 1000.0)


def grid(duration_s):
    return np.arange(round(duration_s / PERIOD) * SUBSTEPS + 1) * (PERIOD / SUBSTEPS)


def simulate(tuning, position, acceleration, load, plant=None):
    (response,) = simulate_axes([tuning], position[:, None], acceleration[:, None], load[:, None],
                                period_s=PERIOD, substeps=SUBSTEPS,
                                plant_inertia_kgm2=None if plant is None else [plant])
    return response


def test_every_drive_is_stable(params):
    """Check that each axis's closed loop is stable but for the command's own integrator."""
    for tuning in drive_tunings(params):
        eigenvalues = np.linalg.eigvals(closed_loop(tuning).A)
        free = np.sort(np.abs(eigenvalues))[0]
        assert free < 1e-9, (tuning.name, eigenvalues)  # the command speed integrates its input
        others = eigenvalues[np.abs(eigenvalues) > 1e-9]
        assert np.all(others.real < 0.0), (tuning.name, eigenvalues)


def test_rest_holds_a_constant_load():
    """Check that at rest the drive holds a constant load without error or motion."""
    t = grid(0.2)
    response = simulate(DRIVE, np.full(t.size, 3.0), np.zeros(t.size), np.full(t.size, 1.5))
    np.testing.assert_allclose(response.motor_torque_nm, 1.5, atol=1e-9)
    np.testing.assert_allclose(response.following_error_rad, 0.0, atol=1e-12)
    np.testing.assert_allclose(response.motor_position_rad, 3.0, atol=1e-12)
    state = rest_state(closed_loop(DRIVE), 1.5)
    assert state[STATES.index("motor_torque")] == pytest.approx(1.5, rel=1e-12)


@pytest.mark.parametrize("velocity_feedforward", [1.0, 0.0])
def test_ramp_steady_state(velocity_feedforward):
    """Check the steady state on a ramp: torque = load, error 0 with feed-forward, else v / Kp."""
    tuning = DriveTuning(**{**DRIVE.__dict__, "velocity_feedforward": velocity_feedforward})
    t = grid(1.0)
    speed = 50.0  # rad/s at the motor, after a smooth start
    ramp_time = 0.1
    velocity = speed * np.clip(t / ramp_time, 0.0, 1.0)
    position = np.where(t < ramp_time, 0.5 * speed * t ** 2 / ramp_time, speed * (t - 0.5 * ramp_time))
    acceleration = np.where(t < ramp_time, speed / ramp_time, 0.0)
    load = 0.4 + 2e-3 * velocity  # Coulomb and viscous friction
    response = simulate(tuning, position, acceleration, load)
    late = t > 0.8
    np.testing.assert_allclose(response.motor_torque_nm[late], 0.4 + 2e-3 * speed, rtol=1e-6)
    np.testing.assert_allclose(response.motor_speed_rad_s[late], speed, rtol=1e-8)
    expected_error = (1.0 - velocity_feedforward) * speed / tuning.position_gain_per_s
    np.testing.assert_allclose(response.following_error_rad[late], expected_error, atol=1e-8)


def test_position_step_settles_without_error():
    """Check that a commanded position step settles at the target with the load's torque."""
    t = grid(0.5)
    target = np.where(t >= 0.01, 0.5, 0.0)  # rad: one jump of the controller's samples
    response = simulate(DRIVE, target, np.zeros(t.size), np.full(t.size, 0.8))
    late = t > 0.4
    np.testing.assert_allclose(response.motor_position_rad[late], 0.5, atol=1e-7)
    np.testing.assert_allclose(response.following_error_rad[late], 0.0, atol=1e-7)
    np.testing.assert_allclose(response.motor_torque_nm[late], 0.8, atol=1e-6)
    assert response.peak_torque_pct > 100.0  # the jump itself takes a large torque


def test_load_step_is_rejected_by_the_integral():
    """Check that the PI velocity loop brings the following error back to zero after a load step."""
    t = grid(0.6)
    load = np.where(t >= 0.1, 2.0, 0.5)
    response = simulate(DRIVE, np.zeros(t.size), np.zeros(t.size), load)
    after = t > 0.5
    assert np.max(np.abs(response.following_error_rad[(t > 0.1) & (t < 0.2)])) > 1e-5  # it did deviate
    np.testing.assert_allclose(response.following_error_rad[after], 0.0, atol=1e-8)
    np.testing.assert_allclose(response.motor_torque_nm[after], 2.0, rtol=1e-6)


def test_torque_percentage_is_torque_over_rated():
    """Check torque_pct = motor torque / rated torque * 100 sample by sample."""
    t = grid(0.3)
    position = 20.0 * np.sin(5.0 * t) ** 2
    acceleration = 20.0 * 50.0 * np.cos(10.0 * t)
    response = simulate(DRIVE, position, acceleration, 0.3 + 1e-3 * acceleration)
    np.testing.assert_allclose(response.torque_pct, response.motor_torque_nm / 6.0 * 100.0, rtol=1e-14)
    assert response.peak_torque_pct == pytest.approx(np.max(np.abs(response.torque_pct)), rel=1e-14)
    assert response.rms_torque_pct <= response.peak_torque_pct


def test_constant_acceleration_torque_matches_a_hand_computation(params):
    """Check the torque % in the middle of an acceleration phase against J a + gravity + friction.

    The hand computation uses the reflected inertia and the holding torque
    at the configuration of that instant, the friction coefficients of the
    file and the rated torque of Table 1 -- not the load-torque pipeline of
    the experiments.
    """
    result = experiments.single_axis(params)
    k = AXES.index("horizontal")
    axis = params.axis("horizontal")
    ratio = axis.transmission.ratio
    for kind in ("optimal_t", "traditional_t"):
        move = result.moves[kind]
        profile = move.joint_profiles[k]
        instant = 0.5 * profile.t1
        i = int(np.argmin(np.abs(move.time_s - instant)))
        q = move.planned_joints[i]
        _, velocity, acceleration = profile.sample(move.time_s[i])
        assert acceleration > 0.0  # driving: the efficiency divides, as in reflected_inertia
        hand = (reflected_inertia(params, q)[k] * acceleration * ratio + gravity_torque(params, q)[k]
                + axis.friction.viscous_nm_s_per_rad * velocity * ratio + axis.friction.coulomb_nm)
        hand_pct = hand / axis.motor.rated_torque_nm * 100.0
        simulated = move.responses["horizontal"].torque_pct[i]
        # the command's half-period lag and the Coriolis terms of the slider's own motion differ
        assert simulated == pytest.approx(hand_pct, abs=0.15), (kind, simulated, hand_pct)


def test_reference_commands_interpolate_the_samples():
    """Check that the smoothed command passes the midpoints of the samples at the period ends."""
    rng = np.random.default_rng(4)
    samples = np.concatenate([[0.0], np.cumsum(rng.uniform(-1, 1, 50))])
    acceleration = reference_commands(samples, PERIOD)
    speed_at_ends = np.cumsum(acceleration) * PERIOD
    np.testing.assert_allclose(speed_at_ends, np.diff(samples) / PERIOD, rtol=1e-9, atol=1e-6)
    speed_at_starts = np.concatenate([[0.0], speed_at_ends[:-1]])
    position_at_ends = np.cumsum(0.5 * (speed_at_starts + speed_at_ends) * PERIOD)
    np.testing.assert_allclose(position_at_ends, 0.5 * (samples[:-1] + samples[1:]), atol=1e-9)


def cascade_rhs(tuning, plant):
    """The cascade written out by hand, for scipy: state as in :data:`STATES`."""
    def rhs(t, x, command_acceleration, disturbance):
        command_speed, following_error, integral, torque, speed = x
        speed_error = (tuning.position_gain_per_s * following_error
                       + tuning.velocity_feedforward * command_speed - speed)
        reference = (tuning.velocity_gain_nm_s * (speed_error + integral / tuning.velocity_integral_time_s)
                     + tuning.torque_feedforward * tuning.inertia_kgm2 * command_acceleration)
        return [command_acceleration, command_speed - speed, speed_error,
                tuning.current_bandwidth_rad_s * (reference - torque),
                (torque - disturbance) / plant]
    return rhs


def test_python_control_agrees_with_solve_ivp(params):
    """Check the ZOH-exact python-control simulation against solve_ivp, substep by substep.

    Tolerance: 1e-7 of the rated torque, 1e-9 rad, 1e-6 rad/s (solve_ivp at rtol 1e-10).
    """
    tuning = drive_tunings(params)[AXES.index("vertical")]
    t = grid(0.12)
    profile = traditional_t(0.0, 6.0, 0.1, vmax=200.0, amax=4000.0)
    position, velocity, acceleration = simulation._sample_then_rest(profile, t)
    plant = 1.2 * tuning.inertia_kgm2  # the feed-forward's inertia setting is 20 % off
    load = 2.9 + 0.3 * np.sign(velocity) + (plant - tuning.rotor_inertia_kgm2) * 1.1 * acceleration
    response = simulate(tuning, position, acceleration, load, plant)
    step = PERIOD / SUBSTEPS
    command = reference_commands(position[::SUBSTEPS], PERIOD)
    disturbance = load - (plant - tuning.rotor_inertia_kgm2) * acceleration
    rhs = cascade_rhs(tuning, plant)
    state = np.array([0.0, 0.0, disturbance[0] * tuning.velocity_integral_time_s / tuning.velocity_gain_nm_s,
                      disturbance[0], 0.0])
    states = [state]
    for j in range(t.size - 1):
        args = (command[min(j // SUBSTEPS, command.size - 1)], disturbance[j])
        solution = solve_ivp(rhs, (0.0, step), state, args=args, method="RK45", rtol=1e-10,
                             atol=[1e-9, 1e-13, 1e-13, 1e-9, 1e-9])
        state = solution.y[:, -1]
        states.append(state)
    states = np.array(states)
    np.testing.assert_allclose(response.motor_torque_nm, states[:, 3], atol=1e-7 * tuning.rated_torque_nm,
                               err_msg="motor torque")
    np.testing.assert_allclose(response.following_error_rad, states[:, 1], atol=1e-9,
                               err_msg="following error")
    np.testing.assert_allclose(response.motor_speed_rad_s, states[:, 4], atol=1e-6, err_msg="speed")


@pytest.mark.parametrize("axis", ["horizontal", "waist"])
def test_disturbance_model_agrees_with_a_nonlinear_plant(params, axis):
    """Bound the error of evaluating the load on the plan: a ``control.nlsys`` on the actual state.

    The nonlinear plant has the inertia ``reflected_inertia(q)`` and the
    holding torque ``gravity_torque(q)`` of the *actual* joint position (the
    other joints held), viscous friction and a Coulomb friction smoothed
    over 1 rad/s; the linear model gets the same load along the plan and
    the acceleration-weighted inertia.  The traditional T curve's
    acceleration jumps are the hardest case; at Fig. 8's start pose the
    waist's inertia is 40 % below the drive's setting, so its torque
    feed-forward is far off.
    Tolerance: 1.5 % of rated torque anywhere, 0.5 percentage points on
    the peak.
    """
    import control as ct

    k = AXES.index(axis)
    tuning, axis_params = drive_tunings(params)[k], params.axis(axis)
    ratio = transmission_ratios(params)[k]
    limits = experiments.axis_limits(params)[k]
    start = inverse_kinematics(params, experiments.FIG8_START_POSE)
    distance = 0.06 if axis == "horizontal" else 0.25
    profile = traditional_t(start[k], start[k] + distance, 0.6, vmax=limits.vmax, amax=limits.amax)
    t = grid(0.7)
    position, velocity, acceleration = simulation._sample_then_rest(profile, t)
    table = np.linspace(start[k] - 0.1 * distance, start[k] + 1.1 * distance, 2001)
    poses = np.tile(start, (table.size, 1))
    poses[:, k] = table
    inertia_table, holding_table = reflected_inertia(params, poses)[:, k], gravity_torque(params, poses)[:, k]
    viscous, coulomb = axis_params.friction.viscous_nm_s_per_rad, axis_params.friction.coulomb_nm

    def friction(motor_speed):
        return viscous * motor_speed + coulomb * np.tanh(motor_speed / 1.0)

    def inertia(q):
        return np.interp(q, table, inertia_table)

    def holding(q):
        return np.interp(q, table, holding_table)

    load = ((inertia(position) - tuning.rotor_inertia_kgm2) * acceleration * ratio + holding(position)
            + friction(velocity * ratio))
    linear = simulate(tuning, position * ratio, acceleration * ratio, load,
                      plant_inertia(inertia(position), acceleration))
    command = reference_commands(position[::SUBSTEPS] * ratio, PERIOD)
    # the coupled nonlinear plant is the one the sensitivity page checks the studies' range with
    nonlinear_pct = sensitivity._nonlinear_torque_pct(tuning, ratio, inertia, holding, friction, command, t,
                                                      position[0], PERIOD, ct)
    assert linear.peak_torque_pct > 70.0  # the acceleration jumps are tested at full amax
    np.testing.assert_allclose(linear.torque_pct, nonlinear_pct, atol=1.5, err_msg=axis)
    assert linear.peak_torque_pct == pytest.approx(np.max(np.abs(nonlinear_pct)), abs=0.5)


def test_invalid_input_is_rejected():
    """Check the validation at the boundary: tunings and array shapes."""
    with pytest.raises(ValueError, match="velocity_gain_nm_s"):
        DriveTuning(**{**DRIVE.__dict__, "velocity_gain_nm_s": -1.0})
    with pytest.raises(ValueError, match="torque_feedforward"):
        DriveTuning(**{**DRIVE.__dict__, "torque_feedforward": 1.5})
    with pytest.raises(ValueError, match="inertia_setting"):
        drive_tunings(load_parameters(), inertia_setting=0.0)
    t = grid(0.01)
    good = np.zeros((t.size, 1))
    with pytest.raises(ValueError, match="shape"):
        simulate_axes([DRIVE], good[:-1], good[:-1], good[:-1], period_s=PERIOD, substeps=SUBSTEPS)
    with pytest.raises(ValueError, match="shape"):
        simulate_axes([DRIVE, DRIVE], good, good, good, period_s=PERIOD, substeps=SUBSTEPS)
    with pytest.raises(ValueError, match="finite"):
        simulate_axes([DRIVE], good, good, good + np.nan, period_s=PERIOD, substeps=SUBSTEPS)
    with pytest.raises(ValueError, match="substeps"):
        simulate_axes([DRIVE], good, good, good, period_s=PERIOD, substeps=0)

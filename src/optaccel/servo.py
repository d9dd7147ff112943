# servo.py - servo drive axes: position, velocity and torque loops around each motor and its load
"""Servo drive simulation with python-control: the torque a drive reports.

Each axis is the cascade of a commercial servo amplifier driven by pulses,
as the paper's MAC1600 controller drives its amplifiers:

* **command** -- the controller samples the planned motor position every
  controller period ``T`` (1 ms) and sends each period's increment as a
  pulse train of constant frequency (a zero-order hold of the speed); the
  drive smooths the pulse frequency with a moving average over one period
  (position-command smoothing, as set for pulse input), so its speed
  command is linear within a period, its acceleration command is held, and
  the position command lags the plan by ``T / 2``;
* **position loop**, P: ``speed command = position_gain * following error +
  velocity_feedforward * command speed``;
* **velocity loop**, PI: ``torque reference = velocity_gain * (speed error +
  integral / velocity_integral_time) + torque_feedforward * inertia *
  command acceleration``;
* **torque (current) loop**: a PI current controller whose zero cancels the
  winding's electrical pole closes to a first-order lag of bandwidth
  ``current_bandwidth``; its output is what the drive's torque monitor (the
  paper's P0-01) shows, as a percentage of rated torque;
* **motor and reflected load**: ``plant inertia * d(speed)/dt = motor
  torque - disturbance``.

**Load: a computed disturbance, not a nonlinear system.**  The loop's plant
is the motor with a constant inertia ``J_plant``: the configuration-
dependent inertia the motor sees (rotor included) averaged over the move,
weighted by the planned acceleration (what multiplies the acceleration
where it matters; :func:`plant_inertia`).  Everything else the mechanism
asks of the motor -- the inertia's variation, gravity, friction,
efficiency, the coupling with the other axes -- enters as the disturbance
``load_torque(q, qd, qdd) - (J_plant - rotor inertia) * qdd_motor``
(:func:`optaccel.dynamics.load_torque`) evaluated along the *planned*
trajectory.  Why: with feed-forward the motion follows the plan closely
(within 0.1 mm on the sliders and 2 arcmin on the waist in the
experiments), so evaluating the load on the plan instead of on the actual
motion changes the torque only by ``(J(q) - J_plant) * (actual - planned
acceleration)``, a product of two small terms.  ``tests/test_servo.py``
bounds it against a ``control.nlsys`` whose plant inertia and gravity
follow the actual configuration: within 1.5 % of rated torque at the
traditional T curve's acceleration jumps; over the sensitivity studies'
range (strokes of 5 to 60 %, 1.05 to 4 times the shortest time)
:func:`optaccel.sensitivity.linearisation_error` finds at most 3.9 % of
rated and 0.7 percentage points on the peak (the vertical axis over a
long stroke with little spare time; ``tests/test_servo_batch.py``).  In
exchange every axis is a
linear time-invariant system that python-control discretises exactly for
held inputs (``control.sample_system``, ZOH) and simulates, all
axes and profiles of an experiment at once, in a fraction of a second; an
``nlsys`` of the four coupled axes makes ``solve_ivp`` step through 8000
input discontinuities at the current loop's time constant, with an
inverse-dynamics call per step -- minutes per experiment, too slow for the
sensitivity study.  The drives are linear: no torque limit.

**Drive settings.**  Gains come from the parameter file
(``axes.<name>.position_gain`` ...,
:class:`optaccel.parameters.ServoGains`).  The torque feed-forward uses the
drive's inertia setting, ``DriveTuning.inertia_kgm2``: the reflected
inertia at the nominal pose
(:func:`nominal_joint_position`), what a drive's inertia identification
finds there -- a fixed setting, so where the arm's inertia differs the
feed-forward is off and the feedback makes up the difference, as on the
real robot.

**Two paths, one model.**  :func:`simulate_axes` is the per-move path:
python-control builds each axis's cascade (:func:`closed_loop`),
discretises it and simulates it -- about 70 ms per move of Fig. 8's
length, mostly Python per time step and per system.  The batch path
:func:`simulate_batch` runs N moves of k axes at once (the sensitivity
studies, thousands of moves): the same cascade with its matrices written
out (``_cascade_matrices``, checked against :func:`closed_loop`), the
same exact discretisation for held inputs (``expm`` of the augmented
matrix, vectorised over the moves), and the recursion ``x[j+1] = Ad x[j]
+ Bd u[j]`` of every move and axis in one step: one block-diagonal sparse
matrix-vector product per time step, over time blocks of
:data:`BATCH_BLOCK_STEPS` steps whose buffer is reused (fresh memory is
slow to touch on this machine; the histories are optional, so a batch's
memory does not grow with N beyond its inputs).  Moves of different
durations are padded with rest and keep their own length; the per-move
path stays the reference (``tests/test_servo_batch.py``: equal to about
1e-9 % of rated torque).

*Why a recursion and not an FFT convolution* (measured on the 2-core
machine while other jobs ran, 1000 channels): the recursion's step costs
190 us as a sparse product (350 us as a broadcast multiply-sum, 510 us as
batched ``matmul``), about 2.5 ms per move of 10 801 samples in all; an
FFT convolution needs at least 11 real FFTs of 2^15 points per move (two
inputs, six impulse responses, three outputs), 450-870 us each, so 5-10
ms per move -- and each move has its own plant inertia, hence its own
impulse responses, which cost a recursion of the same length to compute.

This module holds the drives only: plans come from :mod:`optaccel.planner`
and :mod:`optaccel.comparators`, loads from :mod:`optaccel.dynamics`, and
:mod:`optaccel.experiments` puts them together.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
import scipy.sparse
from scipy.sparse import _sparsetools  # the CSR kernel y += A x, without a temporary per step

from optaccel.dynamics import reflected_inertia
from optaccel.kinematics import inverse_kinematics

__all__ = [
    "STATES",
    "DriveTuning",
    "ServoResponse",
    "nominal_joint_position",
    "drive_tunings",
    "plant_inertia",
    "closed_loop",
    "rest_state",
    "reference_commands",
    "simulate_axes",
    "BATCH_BLOCK_STEPS",
    "BatchResponse",
    "simulate_batch",
]

#: State names of :func:`closed_loop`, in order.
STATES = ("command_speed", "following_error", "integral", "motor_torque", "motor_speed")


@dataclass(frozen=True)
class DriveTuning:
    """Settings and motor data of one servo axis (at the motor shaft, SI).

    Attributes
    ----------
    name : str
        Axis name (one of :data:`optaccel.parameters.AXES`).
    rated_torque_nm : float
        Rated torque [N m]: 100 % of the torque monitor.
    inertia_kgm2 : float
        The drive's inertia setting, which the torque feed-forward assumes
        [kg m^2]: rotor plus the reflected load at the nominal pose.
    rotor_inertia_kgm2 : float
        The motor's own inertia [kg m^2].
    position_gain_per_s : float
        Position-loop gain [1/s].
    velocity_gain_nm_s : float
        Velocity-loop proportional gain [N m s/rad].
    velocity_integral_time_s : float
        Velocity-loop integral time [s].
    current_bandwidth_rad_s : float
        Bandwidth of the closed torque loop [rad/s].
    velocity_feedforward, torque_feedforward : float
        Feed-forward fractions in ``[0, 1]``.
    """

    name: str
    rated_torque_nm: float
    inertia_kgm2: float
    rotor_inertia_kgm2: float
    position_gain_per_s: float
    velocity_gain_nm_s: float
    velocity_integral_time_s: float
    current_bandwidth_rad_s: float
    velocity_feedforward: float = 1.0
    torque_feedforward: float = 1.0

    def __post_init__(self):
        for attribute in ("rated_torque_nm", "inertia_kgm2", "rotor_inertia_kgm2", "position_gain_per_s",
                          "velocity_gain_nm_s", "velocity_integral_time_s", "current_bandwidth_rad_s"):
            value = getattr(self, attribute)
            if not (isinstance(value, (int, float)) and math.isfinite(value) and value > 0):
                raise ValueError(f"drive {self.name!r}: {attribute} must be a finite number > 0, "
                                 f"got {value!r}")
        for attribute in ("velocity_feedforward", "torque_feedforward"):
            value = getattr(self, attribute)
            if not (isinstance(value, (int, float)) and 0.0 <= value <= 1.0):
                raise ValueError(f"drive {self.name!r}: {attribute} must lie in [0, 1], got {value!r}")


def nominal_joint_position(params):
    """The pose where the drives' inertia is set: mid working area.

    Parameters
    ----------
    params : RobotParameters

    Returns
    -------
    ndarray, shape (4,)
        Mean joint position of ``params.required_points`` (the gate move's
        points) [rad, m, m, rad].
    """
    return np.mean(inverse_kinematics(params, np.array(params.required_points)), axis=0)


def drive_tunings(params, *, inertia_setting=1.0):
    """The four drives' settings from the parameters.

    Parameters
    ----------
    params : RobotParameters
    inertia_setting : float
        Each drive's inertia setting relative to the identified one (> 0;
        1: identified correctly), for sensitivity studies.

    Returns
    -------
    tuple of DriveTuning
        In the order of :data:`optaccel.parameters.AXES`; gains from each
        axis's ``servo`` entry, inertia from
        :func:`optaccel.dynamics.reflected_inertia` at
        :func:`nominal_joint_position`.
    """
    if not (isinstance(inertia_setting, (int, float)) and math.isfinite(inertia_setting)
            and inertia_setting > 0):
        raise ValueError(f"inertia_setting must be a finite number > 0, got {inertia_setting!r}")
    inertia = inertia_setting * reflected_inertia(params, nominal_joint_position(params))
    return tuple(
        DriveTuning(name=axis.name, rated_torque_nm=axis.motor.rated_torque_nm,
                    inertia_kgm2=float(inertia[k]), rotor_inertia_kgm2=axis.motor.rotor_inertia_kgm2,
                    position_gain_per_s=axis.servo.position_gain_per_s,
                    velocity_gain_nm_s=axis.servo.velocity_gain_nm_s,
                    velocity_integral_time_s=axis.servo.velocity_integral_time_s,
                    current_bandwidth_rad_s=2.0 * math.pi * axis.servo.current_bandwidth_hz,
                    velocity_feedforward=axis.servo.velocity_feedforward,
                    torque_feedforward=axis.servo.torque_feedforward)
        for k, axis in enumerate(params.axes))


def plant_inertia(inertia_kgm2, acceleration_rad_s2):
    """Constant plant inertia for a move: the acceleration-weighted mean.

    Parameters
    ----------
    inertia_kgm2 : array_like, shape (n, ...)
        Inertia the motor sees along the plan, rotor included [kg m^2]
        (:func:`optaccel.dynamics.reflected_inertia`).
    acceleration_rad_s2 : array_like, shape (n, ...)
        Planned motor acceleration at the same instants [rad/s^2].

    Returns
    -------
    ndarray, shape (...)
        ``sum(J |a|) / sum(|a|)``; the first inertia where the axis does
        not accelerate.
    """
    inertia = np.asarray(inertia_kgm2, dtype=float)
    weight = np.abs(np.asarray(acceleration_rad_s2, dtype=float))
    total = weight.sum(axis=0)
    mean = np.sum(inertia * weight, axis=0) / np.where(total > 0.0, total, 1.0)
    return np.where(total > 0.0, mean, inertia[0])


def closed_loop(tuning, plant_inertia_kgm2=None):
    """One axis's cascade as a python-control state-space system.

    Parameters
    ----------
    tuning : DriveTuning
    plant_inertia_kgm2 : float, optional
        Inertia of the motor and its load in the plant [kg m^2]; default
        the drive's setting ``tuning.inertia_kgm2``.

    Returns
    -------
    control.StateSpace
        Continuous time.  Inputs ``command_acceleration`` [rad/s^2] (the
        smoothed command's acceleration) and ``disturbance`` [N m]; outputs
        ``motor_torque`` [N m], ``following_error`` [rad] (position command
        minus motor position) and ``motor_speed`` [rad/s]; states
        :data:`STATES` (the integral is of the speed error, in rad).
    """
    import control as ct  # imported on first use: python-control takes 2 s to import
    command = ct.ss(0.0, 1.0, 1.0, 0.0, inputs=["command_acceleration"], outputs=["command_speed"],
                    name="command")
    # d/dt (position command - motor position) = command speed - motor speed
    error = ct.ss(0.0, [[1.0, -1.0]], 1.0, 0.0, inputs=["command_speed", "motor_speed"],
                  outputs=["following_error"], name="error")
    position_loop = ct.ss([], [], [], [[tuning.position_gain_per_s, tuning.velocity_feedforward]],
                          inputs=["following_error", "command_speed"], outputs=["speed_command"],
                          name="position_loop")
    speed_error = ct.summing_junction(inputs=["speed_command", "-motor_speed"], output="speed_error",
                                      name="speed_error")
    gain, integral_time = tuning.velocity_gain_nm_s, tuning.velocity_integral_time_s
    feedforward = tuning.torque_feedforward * tuning.inertia_kgm2
    velocity_loop = ct.ss(0.0, [[1.0, 0.0]], gain / integral_time, [[gain, feedforward]],
                          inputs=["speed_error", "command_acceleration"], outputs=["torque_reference"],
                          name="velocity_loop")
    bandwidth = tuning.current_bandwidth_rad_s
    torque_loop = ct.ss(-bandwidth, bandwidth, 1.0, 0.0, inputs=["torque_reference"],
                        outputs=["motor_torque"], name="torque_loop")
    inertia = tuning.inertia_kgm2 if plant_inertia_kgm2 is None else float(plant_inertia_kgm2)
    if not (math.isfinite(inertia) and inertia > 0.0):
        raise ValueError(f"plant_inertia_kgm2 must be a finite number > 0, got {plant_inertia_kgm2!r}")
    motor = ct.ss(0.0, [[1.0 / inertia, -1.0 / inertia]], 1.0, 0.0,
                  inputs=["motor_torque", "disturbance"], outputs=["motor_speed"], name="motor")
    return ct.interconnect(
        [command, error, position_loop, speed_error, velocity_loop, torque_loop, motor],
        inplist=["command_acceleration", "disturbance"],
        outlist=["motor_torque", "following_error", "motor_speed"],
        states=list(STATES), name=f"drive_{tuning.name}")


def rest_state(system, disturbance_nm):
    """State of :func:`closed_loop` at rest under a constant disturbance.

    Parameters
    ----------
    system : control.StateSpace
        From :func:`closed_loop`.
    disturbance_nm : float
        Constant disturbance [N m].

    Returns
    -------
    ndarray, shape (5,)
        Zero command speed and ``A x + B u = 0``: the integral holds the
        load, the motor torque equals it, the following error is zero.
    """
    pin = np.zeros((1, system.nstates))
    pin[0, STATES.index("command_speed")] = 1.0
    lhs = np.vstack([system.A, pin])
    rhs = np.concatenate([-system.B @ np.array([0.0, disturbance_nm]), [0.0]])
    state, *_ = np.linalg.lstsq(lhs, rhs, rcond=None)
    return state


def reference_commands(positions_rad, period_s):
    """The acceleration command a drive makes of the controller's samples.

    Parameters
    ----------
    positions_rad : array_like, shape (m + 1, ...)
        Planned motor position at ``k * period_s``, ``k = 0 .. m`` [rad].
    period_s : float
        Controller period ``T`` [s].

    Returns
    -------
    ndarray, shape (m, ...)
        Acceleration command held over period ``k`` [rad/s^2]: the backward
        difference of the pulse frequency ``(p[k+1] - p[k]) / T`` (zero
        before the first period) -- the moving average over one period
        turns the pulse frequency's steps into these ramps.  The command
        reaches ``(p[k] + p[k+1]) / 2`` at ``(k + 1) T``.
    """
    pulse_frequency = np.diff(np.asarray(positions_rad, dtype=float), axis=0) / period_s
    return np.diff(pulse_frequency, axis=0, prepend=0.0 * pulse_frequency[:1]) / period_s


@dataclass(frozen=True)
class ServoResponse:
    """Simulated response of one axis.

    Arrays share the shape ``(n,)`` of ``time_s``; angles at the motor.

    Attributes
    ----------
    name : str
        Axis name.
    time_s : ndarray
        Time [s], from 0.
    motor_torque_nm : ndarray
        Output of the torque loop [N m].
    torque_pct : ndarray
        ``motor_torque_nm / rated_torque_nm * 100`` (the drive monitor) [%].
    following_error_rad : ndarray
        Position command minus motor position [rad] (the drive's deviation).
    tracking_error_rad : ndarray
        Planned motor position minus motor position [rad] (includes the
        command's lag of half a period).
    motor_speed_rad_s : ndarray
        Motor speed [rad/s].
    motor_position_rad : ndarray
        Motor position [rad].
    rated_torque_nm : float
        The 100 % of ``torque_pct`` [N m].
    """

    name: str
    time_s: np.ndarray = field(repr=False)
    motor_torque_nm: np.ndarray = field(repr=False)
    torque_pct: np.ndarray = field(repr=False)
    following_error_rad: np.ndarray = field(repr=False)
    tracking_error_rad: np.ndarray = field(repr=False)
    motor_speed_rad_s: np.ndarray = field(repr=False)
    motor_position_rad: np.ndarray = field(repr=False)
    rated_torque_nm: float

    @property
    def peak_torque_pct(self):
        """Largest ``|torque_pct|`` [%]."""
        return float(np.max(np.abs(self.torque_pct)))

    @property
    def rms_torque_pct(self):
        """RMS of ``torque_pct`` over the time span [%] (motor heating)."""
        return float(np.sqrt(_time_mean(self.time_s, self.torque_pct ** 2)))

    @property
    def energy_j(self):
        """Positive mechanical work, integral of ``max(torque speed, 0)`` [J]."""
        power = np.maximum(self.motor_torque_nm * self.motor_speed_rad_s, 0.0)
        return float(_time_mean(self.time_s, power) * (self.time_s[-1] - self.time_s[0]))

    @property
    def peak_tracking_error_rad(self):
        """Largest ``|tracking_error_rad|`` [rad]."""
        return float(np.max(np.abs(self.tracking_error_rad)))

    @property
    def peak_torque_rate_pct_s(self):
        """Largest ``|d torque_pct / dt|`` [%/s]: how hard the drive jerks."""
        return float(np.max(np.abs(np.diff(self.torque_pct) / np.diff(self.time_s))))


def _time_mean(time_s, values):
    """Trapezoidal time average of ``values`` over ``time_s``."""
    return float(np.sum(0.5 * (values[1:] + values[:-1]) * np.diff(time_s))
                 / (time_s[-1] - time_s[0]))


def simulate_axes(tunings, planned_position_rad, planned_acceleration_rad_s2, load_torque_nm, *,
                  period_s, substeps=4, plant_inertia_kgm2=None):
    """Simulate drives following planned motor trajectories.

    All axes share one time grid and run as one block-diagonal system.

    Parameters
    ----------
    tunings : sequence of DriveTuning
        One per column of the arrays.
    planned_position_rad : array_like, shape (m * substeps + 1, k)
        Planned motor position at the simulation times ``j * period_s /
        substeps`` [rad]; every ``substeps``-th row is a controller sample.
        End with at least one period at rest: the command lags by half a
        period.
    planned_acceleration_rad_s2 : array_like, shape (m * substeps + 1, k)
        Planned motor acceleration at the same times [rad/s^2]; its share
        ``(plant inertia - rotor inertia) * acceleration`` of the load
        torque is in the loop's plant, the rest of the load is the
        disturbance.
    load_torque_nm : array_like, shape (m * substeps + 1, k)
        Torque the mechanism asks of each motor shaft at the same times,
        evaluated on the plan, rotor excluded
        (:func:`optaccel.dynamics.load_torque`) [N m].
    period_s : float
        Controller period [s].
    substeps : int
        Simulation points per period, >= 1 (inputs held in between; the
        discretisation is exact for held inputs).
    plant_inertia_kgm2 : sequence of float, optional
        Each axis's plant inertia, rotor included [kg m^2]
        (:func:`plant_inertia`); default the drives' settings.

    Returns
    -------
    tuple of ServoResponse
        One per tuning, at the given times; each axis starts at rest in
        equilibrium with its initial load.
    """
    import control as ct  # imported on first use: python-control takes 2 s to import
    tunings = tuple(tunings)
    arrays = [np.asarray(x, dtype=float) for x in
              (planned_position_rad, planned_acceleration_rad_s2, load_torque_nm)]
    if int(substeps) != substeps or substeps < 1:
        raise ValueError(f"substeps must be an integer >= 1, got {substeps!r}")
    if not (isinstance(period_s, (int, float)) and math.isfinite(period_s) and period_s > 0):
        raise ValueError(f"period_s must be a finite number > 0, got {period_s!r}")
    substeps = int(substeps)
    shape = arrays[0].shape
    periods = (shape[0] - 1) // substeps if len(shape) == 2 else 0
    if (len(shape) != 2 or periods < 1 or shape[0] != periods * substeps + 1
            or shape[1] != len(tunings) or any(x.shape != shape for x in arrays)):
        raise ValueError(f"planned position, acceleration and load torque must all have shape "
                         f"(m * {substeps} + 1, {len(tunings)}) with m >= 1, got "
                         f"{[x.shape for x in arrays]}")
    if not all(np.all(np.isfinite(x)) for x in arrays):
        raise ValueError("planned position, acceleration and load torque must be finite")
    planned, acceleration, load = arrays
    inertia = np.array([t.inertia_kgm2 for t in tunings] if plant_inertia_kgm2 is None
                       else plant_inertia_kgm2, dtype=float)
    if inertia.shape != (len(tunings),):
        raise ValueError(f"plant_inertia_kgm2 must have one value per tuning, got shape {inertia.shape}")
    step = period_s / substeps
    samples = planned[::substeps]
    command_acceleration = reference_commands(samples, period_s)
    disturbance = load - acceleration * (inertia - np.array([t.rotor_inertia_kgm2 for t in tunings]))
    # each period's command holds for its substeps; the last point repeats the last period
    held = np.append(np.repeat(np.arange(periods), substeps), periods - 1)
    inputs = np.stack([command_acceleration[held], disturbance], axis=1)  # (n, 2, k)
    systems = [closed_loop(t, j) for t, j in zip(tunings, inertia, strict=True)]
    discrete = ct.append(*(ct.sample_system(s, step, method="zoh") for s in systems))
    initial = np.concatenate([rest_state(s, disturbance[0, k]) for k, s in enumerate(systems)])
    time = np.arange(shape[0]) * step
    response = ct.forced_response(discrete, time, inputs.transpose(2, 1, 0).reshape(-1, shape[0]),
                                  initial_state=initial)
    outputs = response.outputs.reshape(len(tunings), 3, -1)
    states = response.states.reshape(len(tunings), len(STATES), -1)
    results = []
    for k, tuning in enumerate(tunings):
        torque, following_error, speed = outputs[k]
        # position command: the integral of the speed command (linear within a substep)
        speed_command = states[k, STATES.index("command_speed")]
        command = samples[0, k] + np.concatenate(
            [[0.0], np.cumsum(0.5 * (speed_command[1:] + speed_command[:-1]) * step)])
        motor_position = command - following_error
        results.append(ServoResponse(
            name=tuning.name, time_s=time, motor_torque_nm=torque,
            torque_pct=torque / tuning.rated_torque_nm * 100.0,
            following_error_rad=following_error, tracking_error_rad=planned[:, k] - motor_position,
            motor_speed_rad_s=speed, motor_position_rad=motor_position,
            rated_torque_nm=tuning.rated_torque_nm))
    return tuple(results)


@dataclass(frozen=True)
class BatchResponse:
    """Simulated responses of N moves of the same k axes, on one time grid.

    History arrays have the shape ``(N, n, k)`` -- move, sample, axis;
    angles at the motor -- or are None when not kept
    (``histories=False``).  Move ``i`` lasts ``lengths[i]`` samples; after
    its end the histories hold NaN (the batch was padded with rest, which
    the move's own samples do not see).

    Attributes
    ----------
    names : tuple of tuple of str
        Each move's axis names, one per column.
    time_s : ndarray, shape (n,)
        The longest move's time [s], from 0; move ``i``'s own time base is
        ``time_s[:lengths[i]]``.
    lengths : ndarray of int, shape (N,)
        Samples of each move.
    peak_torque_pct : ndarray, shape (N, k)
        Largest ``|torque_pct|`` of each move and axis over its own time [%].
    peak_tracking_error_rad : ndarray, shape (N, k)
        Largest ``|tracking_error_rad|`` likewise [rad].
    rated_torque_nm : ndarray, shape (N, k)
        The 100 % of ``torque_pct`` [N m].
    motor_torque_nm, torque_pct, following_error_rad : ndarray or None
        As in :class:`ServoResponse`.
    tracking_error_rad, motor_speed_rad_s, motor_position_rad : ndarray or None
        As in :class:`ServoResponse`.
    """

    names: tuple
    time_s: np.ndarray = field(repr=False)
    lengths: np.ndarray
    peak_torque_pct: np.ndarray
    peak_tracking_error_rad: np.ndarray
    rated_torque_nm: np.ndarray = field(repr=False)
    motor_torque_nm: np.ndarray | None = field(default=None, repr=False)
    torque_pct: np.ndarray | None = field(default=None, repr=False)
    following_error_rad: np.ndarray | None = field(default=None, repr=False)
    tracking_error_rad: np.ndarray | None = field(default=None, repr=False)
    motor_speed_rad_s: np.ndarray | None = field(default=None, repr=False)
    motor_position_rad: np.ndarray | None = field(default=None, repr=False)

    def response(self, move, axis):
        """One move's one axis as a :class:`ServoResponse` on its own time base.

        Parameters
        ----------
        move : int
            Index of the move.
        axis : int or str
            Column index or axis name.

        Returns
        -------
        ServoResponse
        """
        if self.torque_pct is None:
            raise ValueError("response needs the histories: simulate with histories=True")
        names = self.names[move]
        k = names.index(axis) if isinstance(axis, str) else int(axis)
        n = int(self.lengths[move])
        return ServoResponse(
            name=names[k], time_s=self.time_s[:n],
            **{name: getattr(self, name)[move, :n, k] for name in _HISTORIES},
            rated_torque_nm=float(self.rated_torque_nm[move, k]))


_HISTORIES = ("motor_torque_nm", "torque_pct", "following_error_rad", "tracking_error_rad",
              "motor_speed_rad_s", "motor_position_rad")

#: Time steps simulated per block of :func:`simulate_batch`: its working memory is about
#: ``100 * BATCH_BLOCK_STEPS`` bytes per axis and move (reused block to block).
BATCH_BLOCK_STEPS = 256


def simulate_batch(tunings, planned_position_rad, planned_acceleration_rad_s2, load_torque_nm, *,
                   period_s, substeps=4, plant_inertia_kgm2=None, lengths=None, histories=True):
    """Simulate N moves of k axes at once: :func:`simulate_axes`, vectorised.

    Same model and, to rounding, the same result as :func:`simulate_axes`
    on each move (``tests/test_servo_batch.py``); the module docstring
    says how it is computed.

    Parameters
    ----------
    tunings : sequence of DriveTuning, or nested sequence of shape (N, k)
        The k axes' drives, shared by all moves, or one row per move.
    planned_position_rad : array_like, shape (N, m * substeps + 1, k)
        Planned motor positions at ``j * period_s / substeps`` [rad], as
        for :func:`simulate_axes`.
    planned_acceleration_rad_s2 : array_like, shape (N, m * substeps + 1, k)
        Planned motor accelerations [rad/s^2].
    load_torque_nm : array_like, shape (N, m * substeps + 1, k)
        Load torques along the plan, rotor excluded [N m].
    period_s : float
        Controller period [s].
    substeps : int
        Simulation points per period, >= 1.
    plant_inertia_kgm2 : array_like, shape (N, k), optional
        Each move's and axis's plant inertia, rotor included [kg m^2];
        default the drives' settings.
    lengths : array_like of int, shape (N,), optional
        Each move's own number of samples, ``m_i * substeps + 1`` with
        ``m_i >= 1``; default the whole grid.  A shorter move is padded
        with rest: what its arrays hold beyond its length is not read
        (it must be finite).
    histories : bool
        Keep the time histories (``6 * 8`` bytes per sample, axis and
        move); False keeps only the peaks, for large batches.

    Returns
    -------
    BatchResponse
        Each move starts at rest in equilibrium with its initial load.
    """
    if int(substeps) != substeps or substeps < 1:
        raise ValueError(f"substeps must be an integer >= 1, got {substeps!r}")
    if not (isinstance(period_s, (int, float)) and math.isfinite(period_s) and period_s > 0):
        raise ValueError(f"period_s must be a finite number > 0, got {period_s!r}")
    substeps = int(substeps)
    arrays = [np.asarray(x, dtype=float) for x in
              (planned_position_rad, planned_acceleration_rad_s2, load_torque_nm)]
    shape = arrays[0].shape
    if (len(shape) != 3 or shape[1] < substeps + 1 or (shape[1] - 1) % substeps
            or any(x.shape != shape for x in arrays)):
        raise ValueError(f"planned position, acceleration and load torque must all have shape "
                         f"(N, m * {substeps} + 1, k) with m >= 1, got {[x.shape for x in arrays]}")
    moves, samples, width = shape
    tunings = list(tunings)
    rows_of_tunings = ([tuple(tunings)] * moves if tunings and isinstance(tunings[0], DriveTuning)
                       else [tuple(row) for row in tunings])
    if len(rows_of_tunings) != moves or any(
            len(row) != width or not all(isinstance(t, DriveTuning) for t in row) for row in rows_of_tunings):
        raise ValueError(f"tunings must be {width} DriveTuning or {moves} rows of {width}")
    lengths = np.full(moves, samples) if lengths is None else np.asarray(lengths)
    if (lengths.shape != (moves,) or not np.all(lengths == np.round(lengths))
            or np.any(lengths < substeps + 1) or np.any(lengths > samples)
            or np.any((lengths - 1) % substeps)):
        raise ValueError(f"lengths must be N = {moves} integers m * {substeps} + 1 with m >= 1, "
                         f"at most {samples}, got {lengths!r}")
    if not all(np.all(np.isfinite(x)) for x in arrays):
        raise ValueError("planned position, acceleration and load torque must be finite")
    lengths = lengths.astype(int)
    flat = [t for row in rows_of_tunings for t in row]
    rated = np.array([t.rated_torque_nm for t in flat])
    inertia = (np.array([t.inertia_kgm2 for t in flat]) if plant_inertia_kgm2 is None
               else np.asarray(plant_inertia_kgm2, dtype=float).reshape(-1))
    if inertia.shape != (moves * width,) or not np.all(np.isfinite(inertia) & (inertia > 0)):
        raise ValueError(f"plant_inertia_kgm2 must be {moves} x {width} finite numbers > 0")
    planned, acceleration, load = arrays
    step = period_s / substeps
    channels = moves * width
    # channel c = (move, axis) = divmod(c, width); in a block time runs along the first axis
    matrix = _step_matrix(flat, inertia, step)
    command = reference_commands(planned[:, ::substeps, :].transpose(1, 0, 2).reshape(-1, channels),
                                 period_s)
    periods = command.shape[0]
    share = (inertia - np.array([t.rotor_inertia_kgm2 for t in flat])).reshape(moves, 1, width)
    own = np.repeat(lengths, width)
    out = {name: np.full((moves, samples, width), np.nan) for name in _HISTORIES} if histories else None
    peak_torque, peak_tracking = np.zeros(channels), np.zeros(channels)
    # block[i] = (state, input) at sample start + i, states 0..5 then inputs, channel-minor; reused
    size = len(_BATCH_STATES)
    block = np.empty((BATCH_BLOCK_STEPS + 1, size + 2, channels))
    rows = block.reshape(BATCH_BLOCK_STEPS + 1, -1)
    torque_row, speed_row = STATES.index("motor_torque"), STATES.index("motor_speed")
    for start in range(0, samples - 1, BATCH_BLOCK_STEPS):
        stop = min(start + BATCH_BLOCK_STEPS, samples - 1)      # samples start .. stop
        span, count = slice(start, stop + 1), stop - start
        disturbance = (load[:, span, :] - acceleration[:, span, :] * share).transpose(1, 0, 2).reshape(
            count + 1, channels)
        if start == 0:
            block[0, :size] = 0.0
            # rest in equilibrium with the initial load: the integral holds it, the torque equals it
            block[0, STATES.index("integral")] = disturbance[0] * np.array(
                [t.velocity_integral_time_s / t.velocity_gain_nm_s for t in flat])
            block[0, torque_row] = disturbance[0]
            block[0, size - 1] = planned[:, 0, :].reshape(-1)
        else:
            block[0, :size] = block[BATCH_BLOCK_STEPS, :size]
        block[1:count + 1, :size] = 0.0
        block[:count, size] = command[np.minimum(np.arange(start, stop) // substeps, periods - 1)]
        block[:count, size + 1] = disturbance[:-1]
        for i in range(count):
            # state[j + 1] = Ad state[j] + Bd input[j], scipy's CSR kernel accumulating in place
            _sparsetools.csr_matvec(matrix.shape[0], matrix.shape[1], matrix.indptr, matrix.indices,
                                    matrix.data, rows[i], rows[i + 1])
        states = block[:count + 1]
        torque, position = states[:, torque_row], states[:, size - 1]
        tracking = planned[:, span, :].transpose(1, 0, 2).reshape(count + 1, channels) - position
        first = 0 if start == 0 else 1                         # a block's first sample ends the last one
        if stop >= own.min():
            inside = np.arange(start, stop + 1)[:, None] < own[None, :]
            torque_seen, tracking_seen = np.where(inside, torque, 0.0), np.where(inside, tracking, 0.0)
        else:
            inside, torque_seen, tracking_seen = True, torque, tracking
        peak_torque = np.maximum(peak_torque, np.max(np.abs(torque_seen[first:]), axis=0))
        peak_tracking = np.maximum(peak_tracking, np.max(np.abs(tracking_seen[first:]), axis=0))
        if histories:
            values = {"motor_torque_nm": torque, "torque_pct": torque / rated * 100.0,
                      "following_error_rad": states[:, STATES.index("following_error")],
                      "tracking_error_rad": tracking, "motor_speed_rad_s": states[:, speed_row],
                      "motor_position_rad": position}
            for name, value in values.items():
                out[name][:, span, :] = np.where(inside, value, np.nan).reshape(
                    count + 1, moves, width).transpose(1, 0, 2)
    return BatchResponse(names=tuple(tuple(t.name for t in row) for row in rows_of_tunings),
                         time_s=np.arange(samples) * step,
                         lengths=lengths, peak_torque_pct=(peak_torque / rated * 100.0).reshape(moves, width),
                         peak_tracking_error_rad=peak_tracking.reshape(moves, width),
                         rated_torque_nm=rated.reshape(moves, width), **(out or {}))


#: States of the batch recursion: :data:`STATES` and the motor position (the integral of its speed).
_BATCH_STATES = STATES + ("motor_position",)


def _step_matrix(tunings, inertia, step):
    """One time step of c channels as a sparse matrix: ``[Ad Bd]`` of each, block-diagonal.

    Rows: state ``i`` of channel ``c`` at ``i * c_count + c`` (states
    :data:`_BATCH_STATES`); columns: the same, then the two inputs.  The
    motor position ``p' = speed`` is exact for held inputs like the rest
    and equals the per-move path's command position minus the following
    error (``(command - error)' = speed``).
    """
    a, b = _cascade_matrices(tunings, inertia)
    count = len(tunings)
    full = np.zeros((count, 6, 8))
    full[:, :5, :5], full[:, :5, 6:] = a, b
    full[:, 5, 4] = 1.0
    ad, bd = _zoh(full[:, :, :6], full[:, :, 6:], step)
    blocks = np.concatenate([ad, bd], axis=2)                           # (c, 6, 8)
    rows = np.arange(6)[:, None, None] * count + np.arange(count)[None, None, :]
    cols = np.arange(8)[None, :, None] * count + np.arange(count)[None, None, :]
    matrix = scipy.sparse.csr_matrix(
        (blocks.transpose(1, 2, 0).ravel(), (np.broadcast_to(rows, (6, 8, count)).ravel(),
                                             np.broadcast_to(cols, (6, 8, count)).ravel())),
        shape=(6 * count, 8 * count))
    matrix.eliminate_zeros()
    return matrix


def _cascade_matrices(tunings, inertia):
    """Continuous ``A`` (c, 5, 5) and ``B`` (c, 5, 2) of :func:`closed_loop` for c channels.

    The equations of :func:`closed_loop` written out (state order
    :data:`STATES`, inputs command acceleration and disturbance);
    ``tests/test_servo_batch.py`` checks them against python-control's.
    """
    kp, kvff, kv, ti, bandwidth, feedforward = np.array(
        [[t.position_gain_per_s, t.velocity_feedforward, t.velocity_gain_nm_s, t.velocity_integral_time_s,
          t.current_bandwidth_rad_s, t.torque_feedforward * t.inertia_kgm2] for t in tunings]).T
    zero, one = np.zeros(len(tunings)), np.ones(len(tunings))
    a = np.zeros((len(tunings), 5, 5))
    b = np.zeros((len(tunings), 5, 2))
    b[:, 0, 0] = 1.0                                            # command speed' = command acceleration
    a[:, 1] = np.stack([one, zero, zero, zero, -one], axis=1)   # error' = command speed - speed
    a[:, 2] = np.stack([kvff, kp, zero, zero, -one], axis=1)    # integral' = speed error
    # torque' = bandwidth (kv (speed error + integral / ti) + feed-forward acceleration - torque)
    a[:, 3] = bandwidth[:, None] * np.stack([kv * kvff, kv * kp, kv / ti, -one, -kv], axis=1)
    b[:, 3, 0] = bandwidth * feedforward
    a[:, 4, 3], b[:, 4, 1] = 1.0 / inertia, -1.0 / inertia      # inertia speed' = torque - disturbance
    return a, b


def _zoh(a, b, step):
    """Exact discretisation for held inputs: ``expm([[A, B], [0, 0]] step)``, vectorised.

    Scaling and squaring with a Taylor series of degree 18 after scaling
    to norm 1/2 (truncation below 1e-22, far under rounding).
    """
    count, n, m = b.shape
    augmented = np.zeros((count, n + m, n + m))
    augmented[:, :n, :n], augmented[:, :n, n:] = a * step, b * step
    norm = float(np.max(np.sum(np.abs(augmented), axis=2)))
    squarings = max(0, math.ceil(math.log2(norm / 0.5))) if norm > 0 else 0
    scaled = augmented / 2.0 ** squarings
    identity = np.eye(n + m)
    result = identity + scaled / 18.0
    for order in range(17, 0, -1):
        result = identity + scaled @ result / order
    for _ in range(squarings):
        result = result @ result
    return result[:, :n, :n], result[:, :n, n:]

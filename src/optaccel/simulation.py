# simulation.py - the robot's drives simulated under joint plans, many experiments per batch
"""Simulate the drives of the robot under planned joint profiles.

The experiments (:mod:`optaccel.experiments`) and the studies
(:mod:`optaccel.sensitivity`, :mod:`optaccel.protocol`) describe moves as
dicts of profile kind to the four joints' profiles; this module samples
them, evaluates the load torques along the plan
(:func:`optaccel.dynamics.load_torque`) and runs the drives of the named
axes in batches of :func:`optaccel.servo.simulate_batch`, each experiment on
its own time base.  The axes not named follow their plan exactly (their
load torques still couple).

* :class:`MoveResult` -- one kind's simulated move, with the drives'
  responses.

Nothing here plans or draws.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from optaccel.dynamics import joint_to_motor, load_torque, reflected_inertia, transmission_ratios
from optaccel.parameters import AXES
from optaccel.servo import drive_tunings, plant_inertia, simulate_batch

__all__ = ["JOB_BATCH_SAMPLES", "MoveResult"]


def _sample_then_rest(profile, t):
    """Sample a profile that ends at rest; after its end it holds the end position."""
    inside = np.minimum(t, profile.duration)
    position, velocity, acceleration = profile.sample(inside)
    after = t > profile.duration
    return position, np.where(after, 0.0, velocity), np.where(after, 0.0, acceleration)


@dataclass(frozen=True)
class MoveResult:
    """The robot moved by one kind of profile, as simulated.

    Attributes
    ----------
    kind : str
        One of :data:`optaccel.experiments.KINDS` or :data:`optaccel.experiments.BEYOND_KINDS`.
    time_s : ndarray, shape (n,)
        Simulation time [s]: the move and :data:`optaccel.experiments.SETTLE_S` after it.
    joint_profiles : tuple of Profile
        One per joint (order of :data:`optaccel.parameters.AXES`).
    planned_joints : ndarray, shape (n, 4)
        Planned joint positions [rad, m, m, rad].
    actual_joints : ndarray, shape (n, 4)
        Simulated joint positions; the planned ones for the axes not simulated.
    responses : dict of str to ServoResponse
        The simulated drives, by axis name.
    """

    kind: str
    time_s: np.ndarray
    joint_profiles: tuple
    planned_joints: np.ndarray
    actual_joints: np.ndarray
    responses: dict

    def peak_torque_pct(self, axis):
        """Largest ``|torque %|`` of ``axis`` over the simulation.

        Parameters
        ----------
        axis : str
            A simulated axis.
        """
        return self.responses[axis].peak_torque_pct


def _simulate(params, profiles_by_kind, axes, *, settle_s, substeps, inertia_setting=1.0):
    """Simulate the named axes of the robot under each kind's joint profiles.

    The axes not named follow their plan exactly (their load torques still
    couple).  One job of ``_simulate_jobs``.
    """
    (results,) = _simulate_jobs([(params, profiles_by_kind, axes, inertia_setting)],
                                settle_s=settle_s, substeps=substeps)
    return results


#: Channel-samples (moves x axes x samples) ``_simulate_jobs`` plans and simulates at once:
#: about 200 bytes each with the histories (400 MB), far less without.
JOB_BATCH_SAMPLES = 1 << 21


def _simulate_jobs(jobs, *, settle_s, substeps, histories=True):
    """Simulate many experiments in few batches of :func:`optaccel.servo.simulate_batch`.

    Parameters
    ----------
    jobs : sequence of tuple
        ``(params, profiles_by_kind, axes, inertia_setting)`` each: the
        robot, a dict of kind to its four joint profiles, the axes
        simulated and the drives' inertia setting.
    settle_s, substeps : float, int
        As for :func:`optaccel.experiments.single_axis`.
    histories : bool
        True: each job's result is a dict of kind to :class:`MoveResult`;
        False: a dict of kind to a dict of axis to peak torque [%].

    Returns
    -------
    list
        One result per job, in order.  Each job keeps its own time base:
        its move and ``settle_s`` after it, whatever the batch's longest.
    """
    samples = [_job_samples(job[0], job[1], settle_s=settle_s, substeps=substeps) for job in jobs]
    results = [None] * len(jobs)

    def run(batch):
        # each batch's plans are made just before it runs, so that memory holds one batch's
        planned = {i: _planned_job(*jobs[i], settle_s=settle_s, substeps=substeps) for i in batch}
        _run_batch(jobs, planned, batch, results, substeps=substeps, histories=histories)

    # a batch holds jobs that simulate the same number of axes, up to JOB_BATCH_SAMPLES
    # (four times that without the histories, which hold most of the memory)
    budget = JOB_BATCH_SAMPLES if histories else 4 * JOB_BATCH_SAMPLES
    by_width = {}
    for index, job in enumerate(jobs):
        by_width.setdefault(len(job[2]), []).append(index)
    for width, indices in by_width.items():
        # longest first, and a new batch before padding would simulate over 1.5 x the jobs' own samples
        indices = sorted(indices, key=lambda i: -samples[i])
        batch, rows, size = [], 0, 0
        for index in indices:
            count = width * len(jobs[index][1])
            own = count * samples[index]
            longest = samples[batch[0]] if batch else samples[index]
            if batch and (longest * (rows + count) > 1.5 * (size + own) or longest * (rows + count) > budget):
                run(batch)
                batch, rows, size = [], 0, 0
            batch.append(index)
            rows, size = rows + count, size + own
        run(batch)
    return results


def _job_samples(params, profiles_by_kind, *, settle_s, substeps):
    """Number of samples of a job's time grid (``_planned_job``)."""
    duration = max(p.duration for profiles in profiles_by_kind.values() for p in profiles)
    return math.ceil((duration + settle_s) / params.controller_period_s - 1e-9) * substeps + 1


def _planned_job(params, profiles_by_kind, axes, inertia_setting, *, settle_s, substeps):
    """Plans, motor commands and loads of one job on its own time grid."""
    period = params.controller_period_s
    time = np.arange(_job_samples(params, profiles_by_kind, settle_s=settle_s, substeps=substeps)) * (
        period / substeps)
    columns = [AXES.index(a) for a in axes]
    tunings = drive_tunings(params, inertia_setting=inertia_setting)
    kinds = tuple(profiles_by_kind)
    arrays = {name: [] for name in ("joints", "position", "acceleration", "load", "inertia")}
    for kind in kinds:
        samples = (_sample_then_rest(p, time) for p in profiles_by_kind[kind])
        q, qd, qdd = (np.stack(x, axis=-1) for x in zip(*samples, strict=True))
        motor_acceleration = joint_to_motor(params, qdd)[:, columns]
        arrays["joints"].append(q)
        arrays["position"].append(joint_to_motor(params, q)[:, columns])
        arrays["acceleration"].append(motor_acceleration)
        # at rest after the move the load is constant: evaluated once, at the first sample at rest
        rest = min(int(np.searchsorted(time, max(p.duration for p in profiles_by_kind[kind]), side="right")),
                   time.size - 1)
        load = load_torque(params, q[:rest + 1], qd[:rest + 1], qdd[:rest + 1])[:, columns]
        arrays["load"].append(np.concatenate([load, np.repeat(load[-1:], time.size - rest - 1, axis=0)]))
        # the weighted mean needs the inertia only where an axis accelerates (and the first sample)
        used = np.flatnonzero(np.any(motor_acceleration != 0.0, axis=1) | (np.arange(time.size) == 0))
        arrays["inertia"].append(plant_inertia(reflected_inertia(params, q[used])[:, columns],
                                               motor_acceleration[used]))
    return dict(arrays, kinds=kinds, time=time, samples=time.size, columns=columns, period=period,
                tunings=tuple(tunings[c] for c in columns), ratios=transmission_ratios(params))


def _run_batch(jobs, planned, batch, results, *, substeps, histories):
    """Simulate the jobs ``batch`` (indices) together; store each job's result in ``results``."""
    samples = max(planned[i]["samples"] for i in batch)
    periods = {planned[i]["period"] for i in batch}
    if len(periods) != 1:
        # jobs of different controller periods cannot share a grid: one batch per period
        for period in sorted(periods):
            _run_batch(jobs, planned, [i for i in batch if planned[i]["period"] == period], results,
                       substeps=substeps, histories=histories)
        return
    rows = [(i, kind_index) for i in batch for kind_index in range(len(planned[i]["kinds"]))]

    def padded(name):
        # pad with rest: the last sample (the plan at rest) held to the batch's grid
        out = []
        for i, k in rows:
            values = planned[i][name][k]
            out.append(np.concatenate([values, np.repeat(values[-1:], samples - len(values), axis=0)]))
        return np.stack(out)

    response = simulate_batch([planned[i]["tunings"] for i, _ in rows], padded("position"),
                              padded("acceleration"), padded("load"), period_s=periods.pop(),
                              substeps=substeps, histories=histories,
                              plant_inertia_kgm2=np.stack([planned[i]["inertia"][k] for i, k in rows]),
                              lengths=[planned[i]["samples"] for i, _ in rows])
    for row, (i, k) in enumerate(rows):
        job, plan_ = jobs[i], planned[i]
        kind = plan_["kinds"][k]
        if results[i] is None:
            results[i] = {}
        if not histories:
            results[i][kind] = dict(zip(response.names[row], response.peak_torque_pct[row].tolist(), strict=True))
            continue
        mine = [response.response(row, axis) for axis in range(len(plan_["columns"]))]
        actual = plan_["joints"][k].copy()
        for c, axis_response in zip(plan_["columns"], mine, strict=True):
            actual[:, c] = axis_response.motor_position_rad / plan_["ratios"][c]
        results[i][kind] = MoveResult(kind=kind, time_s=plan_["time"], joint_profiles=tuple(job[1][kind]),
                                      planned_joints=plan_["joints"][k], actual_joints=actual,
                                      responses={r.name: r for r in mine})

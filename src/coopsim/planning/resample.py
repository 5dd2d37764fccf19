"""A plan resampled at another rate, for controllers (``coopsim run --rate-out HZ``).

The plan's samples are kept exactly; between two neighbouring samples ``k`` and ``k+1``
every joint follows the **quintic Hermite polynomial** that matches ``q``, ``qd`` and
``qdd`` at both samples (the same interpolation ROS 2's ``joint_trajectory_controller``
uses between points that carry positions, velocities and accelerations). Velocities
and accelerations are that polynomial's first and second derivatives, so the three stay
consistent with each other and equal the plan's values at every shared time.

- Object position: the same quintic from the plan's object velocity and acceleration;
  object orientation: spherical linear interpolation between the two samples' rotations.
- Joint torques: linear between the two samples.
- Status bits: the OR of both neighbouring samples (a violation is never lost); the
  phase and the grasp flag: those of the sample at or before the time.
- Limits: the quintic can overshoot the plan's accelerations between samples (by half
  again or more where the plan's acceleration switches between two samples, as
  time-optimal scalings do). Every resampled joint's ``qd`` and ``qdd`` (and the mean
  acceleration over each new step) is checked against ``qd_max`` / ``qdd_max``; beyond
  them by more than :data:`LIMIT_TOL`, JOINT_SPEED_LIMIT / JOINT_ACCEL_LIMIT is set in the
  resampled status and :func:`limit_excess` names the worst joint.

The new time grid is ``t[0] + k / rate`` up to ``t[-1]``, and ends with ``t[-1]`` itself
when that is not on the grid.
"""

from __future__ import annotations

import numpy as np

from coopsim.errors import InputError
from coopsim.planning.plan import Plan, RobotTrajectory, joint_accel_ratio
from coopsim.planning.task import MAX_SAMPLES
from coopsim.robots.kinematics import forward_kinematics
from coopsim.spatial import SAMPLE_BLOCK
from coopsim.status import Status

#: Highest ``--rate-out`` accepted (samples per second), as for a task's ``rate``.
MAX_RATE_OUT = 100_000.0
#: Most samples a resampled plan may have (as many as a plan may have).
MAX_RESAMPLED = MAX_SAMPLES
#: Relative margin above ``qd_max`` / ``qdd_max`` before a resampled joint is flagged.
LIMIT_TOL = 0.01


def resample_times(t, rate: float) -> np.ndarray:
    """The time grid of ``rate`` samples per second over ``t``'s span (see the module)."""
    t = np.asarray(t, dtype=float)
    rate = float(rate)
    if not np.isfinite(rate) or rate <= 0:
        raise ValueError(f"the output rate must be a positive number, got {rate:g}")
    if len(t) == 0:
        return t.copy()
    span = float(t[-1] - t[0])
    n = int(np.floor(span * rate + 1e-9)) + 1
    if n > MAX_RESAMPLED:
        raise InputError(f"{rate:g} samples/s over the plan's {span:g} s makes {n} samples, "
                         f"more than the limit of {MAX_RESAMPLED}", "--rate-out")
    grid = t[0] + np.arange(n) / rate
    if t[-1] - grid[-1] > 1e-9 / rate:
        grid = np.append(grid, t[-1])
    else:
        grid[-1] = min(grid[-1], t[-1])
    return grid


class Interval:
    """Where each new time falls among the plan's samples: left sample ``k``, step
    ``h = t[k+1] - t[k]`` and the fraction ``s`` in [0, 1] of the step."""

    def __init__(self, t, tn):
        t = np.asarray(t, dtype=float)
        tn = np.asarray(tn, dtype=float)
        if len(t) < 2:
            self.k = np.zeros(len(tn), dtype=np.int64)
            self.h = np.ones(len(tn))
            self.s = np.zeros(len(tn))
            self.single = True
            return
        self.single = False
        k = np.searchsorted(t, tn, side="right") - 1
        self.k = np.clip(k, 0, len(t) - 2)
        self.h = t[self.k + 1] - t[self.k]
        with np.errstate(invalid="ignore", divide="ignore"):
            s = (tn - t[self.k]) / self.h
        s = np.clip(np.where(self.h > 0, s, 0.0), 0.0, 1.0)
        # a time within 1e-9 of a step of a sample is that sample (round-off of the grids)
        s[s < 1e-9] = 0.0
        s[s > 1.0 - 1e-9] = 1.0
        self.s = s

    def at_or_before(self) -> np.ndarray:
        """Index of the plan sample at or before each new time."""
        if self.single:
            return self.k
        return np.where(self.s >= 1.0, self.k + 1, self.k)


def hermite5(iv: Interval, y, yd, ydd):
    """Quintic Hermite interpolation of ``y`` ``(N, m)`` with derivatives ``yd``, ``ydd``
    at ``iv``'s times: returns value, first and second time derivative, each ``(M, m)``."""
    y, yd, ydd = (np.asarray(a, dtype=float) for a in (y, yd, ydd))
    k = iv.k
    if iv.single:
        return y[k], yd[k], ydd[k]
    s = iv.s[:, None]
    h = iv.h[:, None]
    p0, v0, a0 = y[k], yd[k] * h, ydd[k] * h * h
    p1, v1, a1 = y[k + 1], yd[k + 1] * h, ydd[k + 1] * h * h
    s2 = s * s
    s3 = s2 * s
    s4 = s3 * s
    s5 = s4 * s
    # basis of the quintic Hermite on [0, 1] (value, slope, curvature at both ends)
    H0 = 1 - 10 * s3 + 15 * s4 - 6 * s5
    H1 = s - 6 * s3 + 8 * s4 - 3 * s5
    H2 = 0.5 * (s2 - 3 * s3 + 3 * s4 - s5)
    H3 = 0.5 * (s3 - 2 * s4 + s5)
    H4 = -4 * s3 + 7 * s4 - 3 * s5
    H5 = 10 * s3 - 15 * s4 + 6 * s5
    val = H0 * p0 + H1 * v0 + H2 * a0 + H3 * a1 + H4 * v1 + H5 * p1
    dH0 = -30 * s2 + 60 * s3 - 30 * s4
    dH1 = 1 - 18 * s2 + 32 * s3 - 15 * s4
    dH2 = 0.5 * (2 * s - 9 * s2 + 12 * s3 - 5 * s4)
    dH3 = 0.5 * (3 * s2 - 8 * s3 + 5 * s4)
    dH4 = -12 * s2 + 28 * s3 - 15 * s4
    dH5 = -dH0
    vel = (dH0 * p0 + dH1 * v0 + dH2 * a0 + dH3 * a1 + dH4 * v1 + dH5 * p1) / h
    ddH0 = -60 * s + 180 * s2 - 120 * s3
    ddH1 = -36 * s + 96 * s2 - 60 * s3
    ddH2 = 0.5 * (2 - 18 * s + 36 * s2 - 20 * s3)
    ddH3 = 0.5 * (6 * s - 24 * s2 + 20 * s3)
    ddH4 = -24 * s + 84 * s2 - 60 * s3
    ddH5 = -ddH0
    acc = (ddH0 * p0 + ddH1 * v0 + ddH2 * a0 + ddH3 * a1 + ddH4 * v1 + ddH5 * p1) / (h * h)
    return val, vel, acc


def _linear(iv: Interval, y):
    y = np.asarray(y, dtype=float)
    if iv.single:
        return y[iv.k]
    s = iv.s.reshape((-1,) + (1,) * (y.ndim - 1))
    return (1 - s) * y[iv.k] + s * y[iv.k + 1]


def _slerp_rotations(iv: Interval, R):
    from scipy.spatial.transform import Rotation

    if iv.single:
        return np.asarray(R)[iv.k]
    out = np.empty((len(iv.k), 3, 3))
    rot = Rotation.from_matrix(np.asarray(R))
    q = rot.as_quat()
    q0, q1 = q[iv.k], q[iv.k + 1]
    # the short way between neighbouring samples
    sign = np.where(np.sum(q0 * q1, axis=1) < 0, -1.0, 1.0)[:, None]
    r0 = Rotation.from_quat(q0)
    rel = (r0.inv() * Rotation.from_quat(q1 * sign)).as_rotvec()
    out[:] = (r0 * Rotation.from_rotvec(rel * iv.s[:, None])).as_matrix()
    return out


def _status_or(iv: Interval, status):
    status = np.asarray(status)
    if iv.single:
        return status[iv.k].copy()
    left = np.where(iv.s < 1.0, iv.k, iv.k + 1)
    right = np.where(iv.s > 0, iv.k + 1, iv.k)
    return status[left] | status[right]


def resample_plan(plan: Plan, rate: float) -> Plan:
    """``plan`` at ``rate`` samples per second (see the module for the interpolation).

    The result carries what the exports read (times, phases, object poses, per robot
    ``q``, ``qd``, ``qdd``, tool poses by forward kinematics of the new ``q``, status,
    grasp flags and torques); per-sample data the exports do not use (joint frames,
    targets, error measures) are left empty. A rate equal to the plan's returns
    ``plan`` itself.
    """
    t = np.asarray(plan.t, dtype=float)
    tn = resample_times(t, rate)
    if len(tn) == len(t) and np.allclose(tn, t, rtol=0, atol=1e-12):
        return plan
    iv = Interval(t, tn)
    M = len(tn)
    idx = iv.at_or_before()
    pos, _, _ = hermite5(iv, plan.X_RP[:, :3, 3], plan.V_RP[:, :3], plan.A_RP[:, :3])
    X_RP = np.zeros((M, 4, 4))
    X_RP[:, :3, :3] = _slerp_rotations(iv, plan.X_RP[:, :3, :3])
    X_RP[:, :3, 3] = pos
    X_RP[:, 3, 3] = 1.0
    V_RP = _linear(iv, plan.V_RP)
    A_RP = _linear(iv, plan.A_RP)
    robots = []
    for r, rp in zip(plan.robots, plan.workcell.robots):
        q, qd, qdd = hermite5(iv, r.q, r.qd, r.qdd)
        X_BT = np.empty((M, 4, 4))
        for k0 in range(0, M, SAMPLE_BLOCK):
            sl = slice(k0, min(M, k0 + SAMPLE_BLOCK))
            X_BT[sl] = forward_kinematics(rp.model, q[sl])
        status = _status_or(iv, r.status).astype(r.status.dtype)
        speed, accel = _limit_ratios(tn, qd, qdd, rp.model)
        status[speed.max(axis=1) > 1.0 + LIMIT_TOL] |= int(Status.JOINT_SPEED_LIMIT)
        status[accel.max(axis=1) > 1.0 + LIMIT_TOL] |= int(Status.JOINT_ACCEL_LIMIT)
        robots.append(RobotTrajectory(
            name=r.name, q=q, qd=qd, qdd=qdd, X_BT=X_BT, X_BT_target=X_BT,
            V_BT_target=np.zeros((M, 6)), status=status, placement=rp,
            manipulability=np.full(M, np.nan), grasped=np.asarray(r.grasped)[idx],
            pos_error=np.zeros(M), rot_error=np.zeros(M),
            orientation_off=np.zeros(M), twist_residual=np.zeros(M),
            tau=None if r.tau is None else _linear(iv, r.tau)))
    return Plan(t=tn, phase=np.asarray(plan.phase)[idx], X_RP=X_RP, V_RP=V_RP, A_RP=A_RP,
               robots=robots, workcell=plan.workcell, task_name=plan.task_name,
               report=plan.report, interference=None, dynamics=plan.dynamics,
               phase_spans=plan.phase_spans, time_scaling=plan.time_scaling)



def _limit_ratios(t, qd, qdd, model):
    """``(M, n)`` speed and acceleration ratios to ``model``'s limits (0 where none); the
    acceleration is the larger of ``|qdd|`` and the mean over the step before the sample
    (:func:`coopsim.planning.plan.joint_accel_ratio`), so finite differences of the
    written ``qd`` are covered too."""
    with np.errstate(invalid="ignore", divide="ignore"):
        speed = np.nan_to_num(np.abs(qd) / np.asarray(model.qd_max, dtype=float))
        accel = np.nan_to_num(joint_accel_ratio(t, qd, qdd, model.qdd_max))
    return speed, accel


def limit_excess(plan: Plan, tol: float = LIMIT_TOL) -> list[str]:
    """One line per robot whose joints in ``plan`` (a resampled plan) exceed their speed
    or acceleration limits by more than ``tol``: the robot, the quantity, the worst joint,
    its ratio to the limit and the time; the worst first. Empty when all stay within."""
    lines = []
    for r, rp in zip(plan.robots, plan.workcell.robots):
        if r.qd.size == 0:
            continue
        speed, accel = _limit_ratios(plan.t, r.qd, r.qdd, rp.model)
        for what, ratio in (("speed", speed), ("acceleration", accel)):
            k, j = np.unravel_index(int(np.argmax(ratio)), ratio.shape)
            if ratio[k, j] > 1.0 + tol:
                lines.append((-ratio[k, j], f"resampled {r.name} joint "
                             f"{rp.model.joint_names[j]}: {what} "
                             f"{100 * ratio[k, j]:.0f}% of its limit at t = "
                             f"{plan.t[k]:.3f} s, interpolated between the plan's samples "
                             f"(JOINT_{'SPEED' if what == 'speed' else 'ACCEL'}_LIMIT set "
                             "in the resampled status)"))
    return [line for _, line in sorted(lines, key=lambda x: x[0])]

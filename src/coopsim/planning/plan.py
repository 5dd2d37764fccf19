"""The result of planning a task: one common time base for all robots and phases."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from coopsim.status import Status
from coopsim.planning.workcell import Workcell

#: Phase codes stored per sample in :attr:`Plan.phase`.
PHASES = ("home", "single", "cooperation", "release", "retreat", "return")
PHASE_CODE = {name: i for i, name in enumerate(PHASES)}


@dataclass(eq=False)
class RobotTrajectory:
    """One robot's planned motion over the plan's ``N`` samples (SI units, base frame).

    q, qd, qdd : ``(N, n)`` joint positions, velocities, accelerations
    X_BT : ``(N, 4, 4)`` tool pose from FK of ``q`` (what the robot does)
    X_BT_target : ``(N, 4, 4)`` tool pose the task asks for (equation (1) when grasped)
    V_BT_target : ``(N, 6)`` asked tool twist ``[v; omega]`` in the base frame (eq. (5))
    frames : ``(N, n+1, 4, 4)`` joint frames in the reference frame (drawing, interference)
    status : ``(N,)`` :class:`Status` bits
    manipulability : ``(N,)``
    grasped : ``(N,)`` bool, the robot holds the object at that sample
    pos_error, rot_error : ``(N,)`` |FK(q) - target| (m, rad)
    orientation_off : ``(N,)`` 5-DOF arms: angle of the asked approach off the plane
    twist_residual : ``(N,)`` norm of the part of the asked twist the arm cannot follow
    tau : ``(N, n)`` joint torques (filled by dynamics), or None
    values : worst value per status kind per sample, ``{Status: (N,)}``
    """

    name: str
    q: np.ndarray
    qd: np.ndarray
    qdd: np.ndarray
    X_BT: np.ndarray
    X_BT_target: np.ndarray
    V_BT_target: np.ndarray
    frames: np.ndarray
    status: np.ndarray
    manipulability: np.ndarray
    grasped: np.ndarray
    pos_error: np.ndarray
    rot_error: np.ndarray
    orientation_off: np.ndarray
    twist_residual: np.ndarray
    tau: np.ndarray | None = None
    values: dict = field(default_factory=dict)


@dataclass(eq=False)
class Plan:
    """A planned task.

    t : ``(N,)`` time (s), common to all robots and phases
    phase : ``(N,)`` int codes into :data:`PHASES`
    X_RP : ``(N, 4, 4)`` object pose in the reference frame
    V_RP, A_RP : ``(N, 6)`` object twist ``[v; omega]`` and acceleration in reference
    robots : per robot trajectories, in the workcell's order
    workcell : the workcell planned in
    report : the feasibility report (built by :mod:`coopsim.planning.report`)
    interference : result of the interference check, or None
    dynamics : result of the dynamics evaluation, or None
    time_scaling : the automatic time scaling's report entries (empty without it)
    """

    t: np.ndarray
    phase: np.ndarray
    X_RP: np.ndarray
    V_RP: np.ndarray
    A_RP: np.ndarray
    robots: list[RobotTrajectory]
    workcell: Workcell
    task_name: str = ""
    report: dict = field(default_factory=dict)
    interference: object = None
    dynamics: object = None
    phase_spans: list = field(default_factory=list)   #: (kind, t_start, t_end) per phase
    #: one entry per automatically timed motion (``time_scaling``): method, duration,
    #: binding constraints (see :mod:`coopsim.planning.timescale`)
    time_scaling: list = field(default_factory=list)

    @property
    def n_samples(self) -> int:
        return len(self.t)

    @property
    def phase_names(self) -> list[str]:
        return [PHASES[i] for i in self.phase]

    def joint_frames(self, robot_index: int, lo: int = 0, hi: int | None = None) -> np.ndarray:
        """Joint frames 0..n of robot ``robot_index`` at samples ``lo:hi``, in the
        reference frame: ``(hi - lo, n+1, 4, 4)``.

        The one way the later stages (interference, dynamics, the writers) read joint
        frames, block by block, so that how a plan keeps them (stored, or computed from
        ``q`` on demand) stays a matter of this class.
        """
        return self.robots[robot_index].frames[lo:hi]

    def robot(self, name: str) -> RobotTrajectory:
        for r in self.robots:
            if r.name == name:
                return r
        raise KeyError(name)

    @property
    def feasible(self) -> bool:
        return all(not np.any(r.status) for r in self.robots)

    def set_status(self, robot_index: int, bit: Status, mask, value=None) -> None:
        """OR ``bit`` into robot ``robot_index``'s status where ``mask``; keep worst values."""
        r = self.robots[robot_index]
        mask = np.asarray(mask, dtype=bool)
        r.status[mask] |= int(bit)
        if value is not None:
            r.values[bit] = np.where(mask, value, r.values.get(bit, np.full(len(mask), np.nan)))


def joint_accel_ratio(t, qd, qdd, qdd_max) -> np.ndarray:
    """``(N, n)`` joint accelerations as fractions of ``qdd_max`` (0 where no limit).

    Each sample takes the larger of the sampled acceleration ``|qdd|`` and the mean
    acceleration ``|qd[k] - qd[k-1]| / dt`` over the step that ends at it: the mean never
    exceeds the peak within the step, so it only adds what the samples of ``qdd`` miss
    (an acceleration phase shorter than a sample step, a step of the joint rate).
    """
    a = np.abs(np.asarray(qdd, dtype=float))
    if len(t) > 1:
        dt = np.diff(t)[:, None]
        fd = np.abs(np.diff(qd, axis=0)) / dt
        a = a.copy()
        a[1:] = np.maximum(a[1:], fd)
    return a / np.asarray(qdd_max, dtype=float)

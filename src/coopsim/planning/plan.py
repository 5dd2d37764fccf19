"""The result of planning a task: one common time base for all robots and phases."""

from __future__ import annotations

import ctypes
from dataclasses import dataclass, field

import numpy as np

from coopsim import _native
from coopsim.robots.kinematics import fk_frames
from coopsim.spatial import SAMPLE_BLOCK, for_each_block
from coopsim.status import Status
from coopsim.planning.workcell import RobotPlacement, Workcell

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
    status : ``(N,)`` :class:`Status` bits
    manipulability : ``(N,)``
    grasped : ``(N,)`` bool, the robot holds the object at that sample
    pos_error, rot_error : ``(N,)`` |FK(q) - target| (m, rad)
    orientation_off : ``(N,)`` 5-DOF arms: angle of the asked approach off the plane
    twist_residual : ``(N,)`` norm of the part of the asked twist the arm cannot follow
    tau : ``(N, n)`` joint torques (filled by dynamics), or None
    values : worst value per status kind per sample, ``{Status: (N,)}``, only for the
        kinds that are set somewhere (NaN at the samples where that bit is not set)
    placement : the robot's :class:`~coopsim.planning.workcell.RobotPlacement` (model
        and base pose), from which the joint frames are computed

    The joint frames are not stored (``(n+1) * 128`` bytes per sample, 768 for a 5-joint
    arm, more than everything else of the robot's trajectory together): they are
    computed from ``q`` by forward kinematics where they are needed, a block of samples
    at a time, through :meth:`Plan.joint_frames`. :attr:`frames` computes all of them.
    """

    name: str
    q: np.ndarray
    qd: np.ndarray
    qdd: np.ndarray
    X_BT: np.ndarray
    X_BT_target: np.ndarray
    V_BT_target: np.ndarray
    status: np.ndarray
    manipulability: np.ndarray
    grasped: np.ndarray
    pos_error: np.ndarray
    rot_error: np.ndarray
    orientation_off: np.ndarray
    twist_residual: np.ndarray
    tau: np.ndarray | None = None
    values: dict = field(default_factory=dict)
    placement: RobotPlacement | None = field(default=None, repr=False)

    @property
    def frames(self) -> np.ndarray:
        """All joint frames 0..n ``(N, n+1, 4, 4)`` in the reference frame.

        Costly: computed from ``q`` by forward kinematics on every read and allocated
        whole (``(n+1) * 128`` bytes per sample); read a block with
        :meth:`Plan.joint_frames` instead, or keep the result.
        """
        if self.placement is None:
            raise AttributeError(f"robot {self.name!r}: no placement to compute its joint "
                                 "frames from")
        return joint_frames_in_reference(self.placement, self.q)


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
        frames, block by block: the plan does not store them, they are computed here
        from ``q`` by forward kinematics (the compiled kernel when it is built), walking
        the chain from the robot's base pose in the reference frame.
        """
        return joint_frames_in_reference(self.workcell.robots[robot_index],
                                         self.robots[robot_index].q[lo:hi])

    def joint_frames_at(self, robot_index: int, index) -> np.ndarray:
        """Joint frames of robot ``robot_index`` at the samples ``index`` (an index
        array, e.g. the samples a display shows): ``(len(index), n+1, 4, 4)`` in the
        reference frame (see :meth:`joint_frames`)."""
        return joint_frames_in_reference(self.workcell.robots[robot_index],
                                         self.robots[robot_index].q[np.asarray(index)])

    def joint_frames_view(self, robot_index: int) -> "JointFramesView":
        """A read-only stand-in for robot ``robot_index``'s ``(N, n+1, 4, 4)`` joint
        frames that computes what is sliced from it (``view[lo:hi]``, ``view[k]``,
        ``view[index_array]``) through :meth:`joint_frames`: for code written against
        a stored frames array that reads it a block at a time."""
        return JointFramesView(self, robot_index)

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
        if not mask.any():      # nothing to set: no status change, no value array kept
            return
        r.status[mask] |= int(bit)
        if value is not None:
            r.values[bit] = np.where(mask, value, r.values.get(bit, np.full(len(mask), np.nan)))


class JointFramesView:
    """Robot ``robot_index``'s joint frames in the reference frame, computed from ``q``
    when a part is read (:meth:`Plan.joint_frames_view`); ``np.asarray(view)`` computes
    all of them."""

    ndim = 4
    dtype = np.dtype(float)

    def __init__(self, plan: "Plan", robot_index: int):
        self._plan = plan
        self._i = robot_index
        q = plan.robots[robot_index].q
        n = plan.workcell.robots[robot_index].model.n
        self.shape = (len(q), n + 1, 4, 4) if np.ndim(q) == 2 and q.shape[1] == n \
            else (len(q),) + tuple(np.shape(q)[1:]) + (4, 4)

    def __len__(self) -> int:
        return self.shape[0]

    def __getitem__(self, key):
        if isinstance(key, slice) and key.step in (None, 1):
            lo, hi, _ = key.indices(len(self))
            return self._plan.joint_frames(self._i, lo, max(lo, hi))
        if isinstance(key, tuple):
            return self[key[0]][(slice(None),) + key[1:]]
        idx = np.arange(len(self))[key]
        if np.ndim(idx) == 0:
            return self._plan.joint_frames_at(self._i, [int(idx)])[0]
        return self._plan.joint_frames_at(self._i, idx)

    def __array__(self, dtype=None, copy=None):
        a = self._plan.joint_frames(self._i)
        return a if dtype is None else a.astype(dtype, copy=False)


def joint_frames_in_reference(placement: RobotPlacement, q, out=None) -> np.ndarray:
    """Joint frames 0..n ``(N, n+1, 4, 4)`` of ``placement``'s robot at joint vectors ``q``
    ``(N, n)``, in the reference frame: the chain walked from ``X_RB @ X_base`` (no
    per-sample product), in blocks of :data:`~coopsim.spatial.SAMPLE_BLOCK` samples,
    into ``out`` when given."""
    m = placement.model
    q = np.asarray(q, dtype=float)
    N = len(q)
    args = dict(m.dh_args(), X_base=np.asarray(placement.X_RB, dtype=float) @ m.X_base)
    if out is None:
        if N <= SAMPLE_BLOCK:
            return fk_frames(q, **args)
        out = np.empty((N, m.n + 1, 4, 4))
    for k0 in range(0, N, SAMPLE_BLOCK):
        sl = slice(k0, min(N, k0 + SAMPLE_BLOCK))
        out[sl] = fk_frames(q[sl], **args)
    return out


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


_I64, _I32, _P = ctypes.c_int64, ctypes.c_int32, _native.PTR
#: N, n, k0, k1, t, q, qd, qdd, q_min, q_max, qd_max, qdd_max, jump_tol, excess, ratio,
#: acc, jump, bad (uint8) (see _native/plan_pass.c)
_KIN_CHECKS = [_I64, _I32, _I64, _I64, _P, _P, _P, _P, _P, _P, _P, _P, ctypes.c_double,
               _P, _P, _P, _P, _P]


def kinematic_checks(t, q, qd, qdd, q_min, q_max, qd_max, qdd_max, jump_tol):
    """The worst value over the joints, per sample, of the planner's kinematic checks.

    Returns ``(excess, ratio, acc, jump, bad)``, each ``(N,)``: how far a joint is beyond
    its limits (``max(q_min - q, q - q_max)``), the largest ``|qd| / qd_max``, the largest
    acceleration ratio of :func:`joint_accel_ratio`, the largest step of ``q`` from the
    sample before that the joint rates do not explain (trapezoidal rule:
    ``|q[k] - q[k-1] - dt (qd[k] + qd[k-1]) / 2|``, 0 at the first sample), and whether
    a joint's such gap is above ``jump_tol`` plus the trapezoidal rule's own error for a
    joint within its limits, ``1.02 min(A dt^2 / 4, 2 V dt)`` (``A = qdd_max``,
    ``V = qd_max``; only where both are finite). One pass over the samples: compiled
    (``coopsim_kin_checks``, the same operations, so the same bits) with this numpy twin,
    in blocks of samples on :func:`~coopsim.spatial.for_each_block`'s threads.
    """
    t = np.ascontiguousarray(t, dtype=float)
    q = np.ascontiguousarray(q, dtype=float)
    qd = np.ascontiguousarray(qd, dtype=float)
    qdd = np.ascontiguousarray(qdd, dtype=float)
    N, n = q.shape
    lim = [np.ascontiguousarray(np.broadcast_to(np.asarray(v, dtype=float), (n,)))
           for v in (q_min, q_max, qd_max, qdd_max)]
    q_min, q_max, V, A = lim
    excess, ratio, acc, jump = np.empty(N), np.empty(N), np.empty(N), np.zeros(N)
    bad = np.zeros(N, bool)
    fn = _native.kernel("coopsim_kin_checks", _KIN_CHECKS) if n >= 1 else None
    if fn is not None and not (qd.shape == qdd.shape == (N, n) and t.shape == (N,)):
        fn = None
    P = _native.ptr

    def block(sl):
        if fn is not None:
            fn(N, n, sl.start, sl.stop, P(t), P(q), P(qd), P(qdd), P(q_min), P(q_max), P(V),
               P(A), float(jump_tol), P(excess), P(ratio), P(acc), P(jump), P(bad))
            return
        qb, qdb = q[sl], qd[sl]
        excess[sl] = np.maximum(q_min - qb, qb - q_max).max(axis=1)
        ratio[sl] = (np.abs(qdb) / V).max(axis=1)
        # one sample before the block: the finite differences at its first sample
        lo = max(sl.start - 1, 0)
        p = slice(lo, sl.stop)
        acc_b = joint_accel_ratio(t[p], qd[p], qdd[p], A).max(axis=1)
        acc[sl] = acc_b[sl.start - lo:]
        if sl.stop - lo > 1:
            qp, qdp = q[p], qd[p]
            dt = np.diff(t[p])[:, None]
            gap = np.abs(np.diff(qp, axis=0) - dt * (qdp[1:] + qdp[:-1]) / 2)
            with np.errstate(invalid="ignore"):
                slack = np.minimum(A * dt ** 2 / 4, 2 * V * dt)
            tol = jump_tol + np.where(np.isfinite(A) & np.isfinite(slack), 1.02 * slack, 0.0)
            jump[lo + 1:sl.stop] = gap.max(axis=1)
            bad[lo + 1:sl.stop] = (gap > tol).any(axis=1)
    for_each_block(block, N)
    return excess, ratio, acc, jump, bad

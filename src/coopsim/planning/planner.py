"""The cooperative task planner (sections II and V of the paper).

:func:`plan_phases` turns a :class:`~coopsim.planning.task.Task` into a
:class:`~coopsim.planning.plan.Plan` on one common time base (the first stage of
:func:`coopsim.pipeline.plan_task`):

1. every phase is sampled on the global grid ``t_k = k / rate`` (phase durations are
   rounded up to whole samples; a motion that ends earlier holds its end state);
2. joint-space phases (home, the move to pre-grasp, return) use the paper's S(t) in
   joint space, all joints of a robot finishing together;
3. Cartesian phases (approach, cooperation, retreat) give each tool's pose, twist and
   acceleration in the reference frame (equations (1), (4), (6)), expressed in the
   robot's base (equation (5)); inverse kinematics runs along the whole path at once
   (one branch, chosen at the path's start), joint rates follow through the Jacobian
   (least squares for 5-DOF arms, with the residual of what the arm cannot follow);
4. the kinematic status bits are set per robot and sample (the pipeline's later
   stages, interference and dynamics, add theirs; the report summarises).

Everything is batched over samples: the only Python loops run over phases, robots
and joints.
"""

from __future__ import annotations

import contextlib
import ctypes
import math
import threading
import time
from dataclasses import dataclass

import numpy as np

from coopsim import _native
from coopsim.errors import InfeasibleError, InputError
from coopsim.planning.assemble import robot_trajectory
from coopsim.planning.cooperative import (motion_in_base, tool_motion_from_object,
                                         tool_motion_in_base)
from coopsim.planning.plan import PHASE_CODE, Plan, kinematic_checks
from coopsim.planning import timescale
from coopsim.status import Status
from coopsim.planning.task import DEFAULT_APPROACH, MAX_SAMPLES, Phase, PhaseTiming, Task
from coopsim.robots.ik import inverse_kinematics, solver_for
from coopsim.robots.ik_6r import BRANCHES_6R
from coopsim.robots.ik_rhino import (BRANCHES, first_branches, forced_branches,
                                     is_rhino_like)
from coopsim.robots.kinematics import fk
# joint_rates: importable from here, where earlier versions had it
from coopsim.robots.rates import joint_motion_into, joint_rates, path_rates  # noqa: F401
from coopsim.spatial import (for_each_block, invert_transforms, on_this_thread,
                             signals_to_main_thread, transforms_from)
from coopsim.trajectory.joint import JointMove
from coopsim.trajectory.path import CartesianPath, PathSamples, ViaPoint
from coopsim.trajectory.timelaw import Timing
from coopsim.trajectory.timemap import ChainedTimeMap, RetimedPath, TimedJointMove, TimeMap


def _n_branches(model) -> int:
    """Branches of the model's closed-form IK (Rhino-like: 4; OPW / UR 6R: 8)."""
    return len(BRANCHES) if is_rhino_like(model) else len(BRANCHES_6R)

#: Straight-line approach/retreat speed used when no timing is given (m/s).
DEFAULT_LINEAR_SPEED = 0.05
#: Shortest automatic motion (s).
MIN_MOTION_TIME = 0.5
#: Orientation off the reachable plane tolerated as numerical noise (rad).
ORIENTATION_TOL = 1e-6
#: Largest position error (m) of FK(q) against the tool target accepted as reached.
POSITION_TOL = 1e-6
#: Relative margin above a joint's acceleration limit before JOINT_ACCEL_LIMIT is set
#: (the time scaling meets the limit to its own tolerance).
ACCEL_TOL = 1e-6
#: Default accel/decel fraction of an automatic timing.
ACCEL_FRACTION = 0.25
#: Damping (m) of the joint-rate solve at samples that are out of reach or near singular.
SINGULAR_DAMPING = 0.01
#: A joint step between samples that differs from the integrated joint rates by more than
#: this (rad or m) is a jump in the path: the DISCONTINUITY status bit.
JUMP_TOL = 1e-3
#: Gridpoints per path segment of the automatic time scaling (toppra's constraints hold
#: at gridpoints; between them its piecewise-constant path acceleration leaves a little
#: slack, which this many points keeps within about 1.5 % of the limits); lines, whose
#: joint paths are smoother, get a quarter, and straight joint moves (constant derivatives:
#: nothing happens between gridpoints) :data:`JOINT_GRID`.
SCALING_GRID = 2000
#: A joint whose path derivatives stay below this (rad or m per unit of the path
#: parameter) does not move in a time-scaled motion (its limits do not matter).
MOVE_TOL = 1e-6
JOINT_GRID = 200
#: The time scaling's torque coefficients are computed on every COEFF_STEP-th gridpoint.
COEFF_STEP = 4
#: The reference timing of a segment's geometry: S(u) = u on [0, 1).
_UNIT = Timing(0.0, 1.0, 1.0)
#: A gridpoint at a segment's end is taken this far inside it (S(t) is right-continuous).
_END = 1e-9


@dataclass
class _Seg:
    """Per-robot samples of one phase (local to the phase)."""

    q: np.ndarray
    qd: np.ndarray
    qdd: np.ndarray
    X_BT_target: np.ndarray
    V_BT: np.ndarray
    grasped: np.ndarray
    orientation_off: np.ndarray
    twist_residual: np.ndarray
    unreachable: np.ndarray
    reach_excess: np.ndarray
    # manipulability (N,): the geometry checks of the time scaling and the plan's
    # NEAR_SINGULAR bits (joint frames and Jacobians are per block, never kept)
    manip: np.ndarray
    # the achieved tool poses, FK of q (N, 4, 4), and their position and rotation errors
    # against X_BT_target (N,) each: from the kernels that walk the chain for the rates
    # (a path's) or the twists (a joint motion's, whose target is its own pose: the same
    # array, no error), taken by the plan instead of computing them again
    X_BT: np.ndarray
    pos_error: np.ndarray
    rot_error: np.ndarray


def _timing(pt: PhaseTiming | None, auto_duration: float) -> Timing:
    """The given timing, or an automatic one of ``auto_duration`` (at least
    :data:`MIN_MOTION_TIME`; zero when nothing moves)."""
    if pt is not None and pt.given:
        return Timing(pt.T1, pt.T2, pt.Tf)
    D = max(auto_duration, MIN_MOTION_TIME) if auto_duration > 0 else 0.0
    return Timing(ACCEL_FRACTION * D, (1 - ACCEL_FRACTION) * D, D)


def _joint_move(model, q0, q1, pt: PhaseTiming, speed_fraction) -> JointMove | None:
    """A synchronised joint move q0 -> q1 with the given or automatic timing; None when
    it takes no time."""
    tim = _timing(pt, _joint_auto_duration(model, q0, q1, speed_fraction))
    return JointMove(q0, q1, timing=tim) if tim.Tf > 0 else None


def _joint_auto_duration(model, q0, q1, speed_fraction) -> float:
    """Shortest Tf of S(t) whose peak speed K |dq| = |dq| / ((1 - f) Tf) keeps every
    joint within ``speed_fraction`` of its speed limit (1 rad/s or 0.2 m/s when none)."""
    dq = np.abs(np.asarray(q1) - np.asarray(q0))
    if not np.any(dq > 1e-12):
        return 0.0
    default = np.where(model.is_revolute, 1.0, 0.2)
    v = np.where(np.isfinite(model.qd_max), model.qd_max, default) * speed_fraction
    return float(np.max(dq / (v * (1 - ACCEL_FRACTION))))


def _line_auto_duration(distance: float) -> float:
    return distance / (DEFAULT_LINEAR_SPEED * (1 - ACCEL_FRACTION)) if distance > 1e-12 else 0.0


def _n_steps(duration: float, dt: float) -> int:
    """Whole sample steps covering ``duration``: a motion shorter than one step still
    gets one (it is not skipped; the jump shows as DISCONTINUITY)."""
    if not duration > 0:
        return 0
    return max(1, int(math.ceil(duration / dt - 1e-9)))


#: Poses of the cooperation path the pre-grasp choice looks ahead to (:meth:`_Planner.
#: _lookahead`).
LOOKAHEAD_POSES = 40

#: A cooperation phase of at least this many samples has its object path and tool motions
#: computed ahead on a second thread (:meth:`_Planner._start_prefetch`); a shorter one is
#: not worth the thread.
PREFETCH_MIN = 2048


class _Planner:
    def __init__(self, task: Task, progress=None, on_samples=None):
        self.task = task
        self.on_samples = on_samples
        self.wc = task.workcell
        self.dt = 1.0 / task.rate
        self.progress = progress
        nR = len(self.wc.robots)
        self.segs: list[list[_Seg]] = [[] for _ in range(nR)]
        self.phase_codes: list[np.ndarray] = []
        self.obj: list[tuple] = []          # (X_RP, V_RP, A_RP) per phase
        self.phase_spans: list[tuple[str, float, float]] = []
        self.t_now = 0.0
        self.q_now = [r.q_start.copy() for r in self.wc.robots]
        self.X_RP_now = self.wc.object.X_RP0.copy()
        self.first = True
        self.n_samples = 0
        self.k_phase = 0
        self.time_scaling: list[dict] = []     # the report of each automatically timed motion
        self.scaling_s = 0.0                   # time spent on it (s, wall clock)
        self._last_check = None                # (path, samples, segs, s) of the last check
        self._coop_cache = None
        self._prefetch = None                  # see _start_prefetch
        # leader-follower: the object frame is the leader's tool frame
        self.X_PT = [r.X_PT for r in self.wc.robots]
        self.X_PL = np.eye(4)    # leader tool -> object correction (object in leader frame)
        if task.leader is not None:
            X_PT_lead = self.wc.robot(task.leader).X_PT
            self.X_PT = [invert_transforms(X_PT_lead) @ X for X in self.X_PT]
            self.X_PL = invert_transforms(X_PT_lead)   # object frame in leader-tool frame
        self._pl_identity = bool(np.array_equal(self.X_PL, np.eye(4)))

    # --- sampling ------------------------------------------------------------------
    def _local_times(self, duration: float) -> np.ndarray:
        """The phase's sample times; the plan's sample count is checked against
        :data:`MAX_SAMPLES` first (automatic durations are only known here)."""
        m = _n_steps(duration, self.dt)
        j0 = 0 if self.first else 1
        total = self.n_samples + m + 1 - j0
        if total > MAX_SAMPLES:
            k = self.k_phase
            kind = self.task.phases[k].kind
            raise self.task.error(
                f"this {kind} phase lasts {duration:.6g} s (automatic timings included): at "
                f"{self.task.rate:g} samples/s the plan would have {total:.3g} samples, more "
                f"than the limit of {MAX_SAMPLES}; give shorter durations, a lower rate or a "
                "higher speed_fraction", f"phases[{k}].{kind}")
        self.n_samples = total
        return np.arange(j0, m + 1) * self.dt

    # --- per-robot motions -----------------------------------------------------------
    def _joint_seg(self, i, move: JointMove | None, tau, q_hold) -> _Seg:
        n = len(q_hold)
        N = len(tau)
        if move is None or move.duration <= 0:
            q = np.broadcast_to(q_hold, (N, n)).copy()
            qd = qdd = _const((N, n), 0.0)
        else:
            q, qd, qdd = move.evaluate(tau)
        return self._seg_from_joint(i, q, qd, qdd)

    def _seg_from_joint(self, i, q, qd, qdd, grasped=False) -> _Seg:
        """A joint motion's segment: its tool poses, twists and manipulability are left
        to the plan's assembly (None: :func:`_joint_motion_into_plan`, straight into the
        plan's arrays), the pose being the target and the achieved one (no error)."""
        N = len(q)
        zero = _const(N, 0.0)
        return _Seg(q, qd, qdd, None, None, _const(N, grasped, bool), zero, zero,
                    _const(N, False, bool), zero, None, None, zero, zero)

    def _cartesian_seg(self, i, X_RT, V_RT, A_RT, seed, grasped) -> _Seg:
        """IK along a tool path given in R, joint rates through the Jacobian.

        IK runs along the whole path (one branch, continuous); the rest (FK, Jacobian,
        joint rates, dJ/dt qd) in blocks of samples into arrays allocated once: a
        block's joint frames and Jacobians stay in cache and are not kept."""
        # equations (1), (5) and (6) in the base frame
        X_BT, V_B, A_B = motion_in_base(self.wc.robots[i].X_RB, X_RT, V_RT, A_RT)
        return self._cartesian_seg_base(i, X_BT, V_B, A_B, seed, grasped)

    def _held_seg(self, i, s) -> _Seg:
        """:meth:`_cartesian_seg` of robot ``i`` holding the object along the samples
        ``s`` of its path (equations (1), (4)-(6) in one pass: :func:`~coopsim.planning.
        cooperative.tool_motion_in_base`)."""
        X_BT, V_B, A_B = tool_motion_in_base(self.wc.robots[i].X_RB, s.X, s.V, s.A,
                                             self.X_PT[i])
        return self._cartesian_seg_base(i, X_BT, V_B, A_B, self.q_now[i], grasped=True)

    def _object_motion(self, s):
        """The real object's motion along the path samples ``s`` (path frame -> object
        frame: :attr:`X_PL`); the samples' own arrays where that is the identity (not
        leader-follower)."""
        if self._pl_identity:
            return s.X, s.V, s.A
        return tool_motion_from_object(s.X, s.V, s.A, self.X_PL)

    def _cartesian_seg_base(self, i, X_BT, V_B, A_B, seed, grasped) -> _Seg:
        """:meth:`_cartesian_seg` from the tool's motion in the robot's base."""
        rp = self.wc.robots[i]
        m = rp.model
        res, q = self._ik_path(i, X_BT, seed)
        N, n = q.shape
        unreach = ~np.asarray(res.reachable, dtype=bool)
        qd, qdd = np.empty((N, n)), np.empty((N, n))
        resid, w = np.empty(N), np.empty(N)
        X_ach, pos, rot = np.empty((N, 4, 4)), np.empty(N), np.empty(N)
        X_tgt = np.ascontiguousarray(X_BT, dtype=float)
        dh = m.dh_args()

        def block(sl):
            # where the arm is (near) singular or out of reach, the exact least-squares
            # rates grow without bound: damped there (those samples are flagged anyway);
            # the kernel's chain walk gives the achieved tool poses too (FK's values),
            # and their errors against the targets, a tile at a time while in cache
            path_rates(q[sl], V_B[sl], A_B[sl], unreach[sl], self.task.manipulability_min,
                       SINGULAR_DAMPING, X_tool=m.X_tool, **dh,
                       out=(w[sl], qd[sl], resid[sl], qdd[sl]), X_out=X_ach[sl],
                       errors=(X_tgt[sl], pos[sl], rot[sl]))
        # blocks on both cores (the kernels release the GIL; COOPSIM_THREADS=1: one)
        for_each_block(block, N)
        off = np.asarray(res.orientation_off, dtype=float)
        excess = np.asarray(getattr(res, "reach_excess", np.zeros(N)), dtype=float)
        return _Seg(q, qd, qdd, X_BT, V_B, _const(N, grasped, bool), off, resid, unreach, excess,
                    w, X_ach, pos, rot)

    def _ik_path(self, i, X_BT, seed, lookahead=None, free_start=False):
        """IK along a path of tool poses in the base frame, on one branch throughout.

        A path that continues from the robot's current configuration (``free_start``
        False) starts on the branch nearest ``seed`` and stays continuous with it (no
        2 pi shifts: a limit it cannot keep is reported, not hidden by a jump).
        A free start (the pre-grasp pose, reached by a joint move) picks the branch and
        the 2 pi shifts for which the path and ``lookahead`` (the poses the robot must
        reach later on the same branch) are feasible everywhere - reachable and within
        the joint limits - and, among those, the one nearest ``seed``.
        The numerical solver is warm-started along the path from the seed.
        The targets are computed poses (proper rigid transforms by construction), so the
        closed form skips re-validating them. A Rhino-like arm's result has no pose errors
        (NaN) and ``ok`` False: the closed form's FK check is skipped, the plan's pose
        errors come from the assembly's FK of the final joint values.
        """
        m = self.wc.robots[i].model
        solver = solver_for(m)
        if solver == "numeric":
            allX = X_BT if lookahead is None else np.concatenate([X_BT, lookahead])
            res = inverse_kinematics(m, allX, seed=seed, path=True)
            q = _unwrap_to_seed(res.q, seed, m, shift=free_start)
            return res, q[:len(X_BT)]
        if not free_start:
            # continuing: the branch whose start is nearest the current configuration
            # (a Rhino-like arm: the four branches at the start in one call)
            q_b = first_branches(m, X_BT[0], seed) if solver == "rhino" else None
            if q_b is None:
                q_b = np.concatenate([inverse_kinematics(m, X_BT[:1], seed=seed, branch=b,
                                                         validate=False).q
                                      for b in range(_n_branches(m))])
            d0 = np.sum((_starts_to_seed(q_b, seed, m) - seed) ** 2, axis=1)
            b = int(np.argmin(d0))
            r = forced_branches(m, X_BT, seed, b, check=False) if solver == "rhino" else None
            if r is None:
                r = inverse_kinematics(m, X_BT, seed=seed, branch=b, validate=False)
            return r, _unwrap_to_seed(r.q, seed, m, shift=False)
        allX = X_BT if lookahead is None else np.concatenate([X_BT, lookahead])
        nb, M = _n_branches(m), len(allX)
        # (a Rhino-like arm: every branch along the poses in one call)
        rb = forced_branches(m, np.concatenate([allX] * nb), seed,
                             np.repeat(np.arange(nb), M), check=False) \
            if solver == "rhino" else None
        best = None
        for b in range(nb):
            r = _ik_rows(rb, b * M, (b + 1) * M) if rb is not None else inverse_kinematics(
                m, allX, seed=seed, branch=b, validate=False)
            q = _unwrap_to_seed(r.q, seed, m, shift=free_start)
            d0 = float(np.sum((q[0] - seed) ** 2))
            bad = ~np.asarray(r.reachable) | (np.asarray(r.orientation_off) > ORIENTATION_TOL)
            bad |= ~m.within_limits(q)
            cost = (int(bad.sum()), d0)
            if best is None or cost < best[0]:
                best = (cost, b, r, q)
        _, b, r, q = best
        if len(allX) != len(X_BT):
            r = _ik_rows(rb, b * M, b * M + len(X_BT)) if rb is not None else \
                inverse_kinematics(m, X_BT, seed=seed, branch=b, validate=False)
        return r, q[:len(X_BT)]

    def _ik_point(self, i, X_RT, seed, lookahead=None):
        rp = self.wc.robots[i]
        X_BT = invert_transforms(rp.X_RB) @ X_RT
        res, q = self._ik_path(i, X_BT[None], seed, lookahead, free_start=True)
        return q[0], res

    def _lookahead(self, i, X_RT_g, n=LOOKAHEAD_POSES):
        """Tool poses (base frame) robot ``i`` must reach after the pre-grasp on the same
        branch: the grasp (the end of the approach line) and a coarse sampling of the
        cooperation path."""
        rp = self.wc.robots[i]
        X_R = [X_RT_g[None]]
        X_path = self._coop_samples(n)
        if X_path is not None:
            X_R.append(X_path @ self.X_PT[i])
        return invert_transforms(rp.X_RB) @ np.concatenate(X_R)

    def _coop_samples(self, n):
        """``n`` poses of the cooperation path from the object's current pose (None
        without a cooperation phase); the same for every robot, so sampled once."""
        key = (self.X_RP_now.tobytes(), n)
        if self._coop_cache is None or self._coop_cache[0] != key:
            coop = [ph for ph in self.task.phases if ph.kind == "cooperation"]
            X = path = None
            if coop:
                path = self._object_path(coop[0], unit=bool(coop[0].time_scaling))
                X = path.evaluate(np.linspace(0.0, path.duration, n)).X
            self._coop_cache = (key, X, coop[0] if coop else None, path)
        return self._coop_cache[1]

    def _timed_object_path(self, ph: Phase):
        """:meth:`_object_path` of ``ph`` as the file times it; the path
        :meth:`_coop_samples` built when it is the same (same phase, the object where it
        was then, no time scaling)."""
        c = self._coop_cache
        if (c is not None and c[2] is ph and not ph.time_scaling
                and c[0][0] == self.X_RP_now.tobytes()):
            return c[3]
        return self._object_path(ph)

    def _object_path(self, ph: Phase, X_start=None, unit=False, timings=None, mode=None):
        """The cooperation path; ``unit``: its geometry (stop mode, every moving segment
        on S(u) = u over one unit of u, still ones of no duration); ``timings``: one
        :class:`Timing` per segment instead of the file's."""
        if X_start is None:
            X_start = self.X_RP_now @ invert_transforms(self.X_PL)
        if unit:
            probe = self._object_path(ph, X_start, timings=[_UNIT] * len(ph.vias), mode="stop")
            if not np.any(probe._still):
                return probe        # every segment moves: the probe is the geometry
            timings = [Timing(0, 0, 0) if probe._still[k] else _UNIT
                       for k in range(len(ph.vias))]
            return self._object_path(ph, X_start, timings=timings, mode="stop")
        if timings is not None:
            vias = [ViaPoint(v.X, timing=timings[k], name=v.name, turn=v.turn)
                    for k, v in enumerate(ph.vias)]
        else:
            vias = [ViaPoint(v.X, timing=None if v.timing is None else
                             Timing(v.timing.T1, v.timing.T2, v.timing.Tf),
                             v_max=v.v_max, a_max=v.a_max, w_max=v.w_max,
                             alpha_max=v.alpha_max, name=v.name, turn=v.turn)
                    for v in ph.vias]
        mode = mode or ph.mode
        kw = {}
        if mode == "blend" and ph.blend_time is not None:
            kw["blend_time"] = ph.blend_time
        if mode == "blend" and getattr(ph, "blend_radius", None) is not None:
            kw["blend_radius"] = ph.blend_radius
        return CartesianPath(X_start, vias, mode=mode, rotation=ph.rotation,
                             convention=ph.convention, **kw)


    # --- automatic time scaling ------------------------------------------------------
    def _limits(self, i):
        """Robot ``i``'s speed, acceleration and torque limits for the time scaling (the
        task's speed and torque fractions applied)."""
        m = self.wc.robots[i].model
        return (m.qd_max * self.task.scaling_speed_fraction, m.qdd_max,
                m.tau_max * self.task.torque_fraction)

    def _problem(self, robots, s, q, dq, ddq, X_RP, dX, ddX, grasped) -> timescale.PathProblem:
        """The stacked :class:`~coopsim.planning.timescale.PathProblem` of ``robots``
        (indices) on gridpoints ``s``, with their torque coefficients.

        The coefficients are smooth along the path: they are computed on every
        :data:`COEFF_STEP`-th gridpoint and interpolated linearly in between (the sampled
        check of the result uses the full dynamics at every sample)."""
        from coopsim.dynamics.along_path import path_torque_coefficients
        G = len(s)
        idx = np.unique(np.r_[np.arange(0, G, COEFF_STEP), G - 1])
        sub = lambda a: a[idx]          # noqa: E731
        A, B, C, V = path_torque_coefficients(
            self.wc, sub(X_RP), sub(dX), sub(ddX), [sub(x) for x in q], [sub(x) for x in dq],
            [sub(x) for x in ddq], sub(grasped), robots)
        if len(idx) < G:
            up = lambda a: _interp_columns(s[idx], a, s)    # noqa: E731
            A, B, C, V = ([up(a) for a in X] for X in (A, B, C, V))
        parts = []
        for j, i in enumerate(robots):
            rp = self.wc.robots[i]
            v, a, t = self._limits(i)
            # a joint that moves without an acceleration limit would get speed jumps (the
            # task loader refuses such tasks; this guards plans built in code)
            moving = (np.abs(dq[j]).max(axis=0) > MOVE_TOL) | (np.abs(ddq[j]).max(axis=0)
                                                                > MOVE_TOL)
            free = moving & ~np.isfinite(a)
            if np.any(free):
                raise InputError(
                    f"time_scaling needs an acceleration limit for every joint that moves, "
                    f"and robot {rp.name!r} has none for "
                    f"{', '.join(np.asarray(rp.model.joint_names)[free])}: give max_accel in "
                    "the model or in the robot's entry of the task file", "time_scaling")
            parts.append(timescale.PathProblem(
                s, dq[j], ddq[j], v, a, t, (rp.name,) * rp.model.n, rp.model.joint_names,
                A[j], B[j], C[j], V[j]))
        return timescale.stack(parts)

    def _peaks(self, robots, q, qd, qdd, tau) -> np.ndarray:
        """Sampled peak ratios (speed, acceleration, torque) of ``robots`` over their
        time-scaling limits."""
        out = np.zeros(3)
        for j, i in enumerate(robots):
            for k, (val, lim) in enumerate(zip((qd[j], qdd[j], tau[j]), self._limits(i))):
                if len(val):
                    out[k] = max(out[k], float(timescale._over(np.abs(val), lim).max()))
        return out

    def _check_geometry(self, i, seg: _Seg, what: str, s) -> None:
        """No timing helps a path robot ``i`` cannot reach or that runs through a
        singularity: :class:`InfeasibleError` naming where."""
        name = self.wc.robots[i].name
        L = self.wc.units.length_factor
        lu = self.wc.units.length
        N = len(s)
        first = lambda m: int(np.argmax(m)) if np.any(m) else N      # noqa: E731
        bad = np.asarray(seg.unreachable, bool)
        off = seg.orientation_off > ORIENTATION_TOL
        w = seg.manip
        sing = w < self.task.manipulability_min
        k_bad, k_off, k_sing = first(bad), first(off), first(sing)
        k = min(k_bad, k_off, k_sing)
        if k == N:
            return
        if k == k_sing and k < k_bad:   # a singularity first (e.g. the arm stretched)
            later = ("" if k_bad == N else
                     f"; from s = {s[k_bad]:.3g} the tool pose is out of reach")
            raise InfeasibleError(
                f"{name} cannot follow {what}: at s = {s[k]:.3g} the arm is at a singularity "
                f"(manipulability {w[k]:.3g} below {self.task.manipulability_min:.3g}): the "
                f"joint speeds needed grow without bound{later}")
        if k == k_bad:
            raise InfeasibleError(
                f"{name} cannot follow {what}: at s = {s[k]:.3g} the tool pose is out of "
                f"reach ({seg.reach_excess[k] / L:.3g} {lu} beyond): no timing can help")
        raise InfeasibleError(
            f"{name} cannot follow {what}: at s = {s[k]:.3g} the tool orientation is "
            f"out of reach ({np.degrees(seg.orientation_off[k]):.3g} deg off the arm's "
            "plane): no timing can help")

    def _record(self, motion, method, res, t0, robots, peaks, segment=None, name=None,
                extra=None):
        b = [x.shifted(t0) if np.isfinite(x.t0) else x for x in res.binding]
        if method == "fit":
            # the S(t) fit binds where its worst sample is: time from the law itself
            tim = res.timing
            b = [timescale.Binding(x.robot, x.joint, x.kind, x.s0, x.s1,
                                   t0 + _time_at_s(tim, x.s0), t0 + _time_at_s(tim, x.s1),
                                   x.ratio) for x in res.binding]
        entry = {"motion": motion, "method": method, "robots": [self.wc.robots[i].name
                                                                for i in robots],
                 "segment": segment, "name": name, "t_start": t0, "duration": res.duration,
                 "binding": [x.to_dict() for x in b],
                 "dominant": timescale.dominant(b) if method == "optimal" else
                 (None if not b else {"robot": b[0].robot, "joint": b[0].joint,
                                      "kind": b[0].kind, "time": 0.0}),
                 "peak_ratio": {k: float(v) for k, v in zip(timescale.KINDS, peaks)}
                 if peaks is not None else None}
        if method == "fit":
            entry["accel_fraction"] = res.accel_fraction
        if extra:
            entry.update(extra)
        self.time_scaling.append(entry)

    def _scaling_error(self, exc: InputError, kind: str, key: str) -> InputError:
        """An error of the time scaling (field ``time_scaling``) at the phase's field in
        the task file, with its line; other errors unchanged."""
        if exc.field != "time_scaling" or exc.source:
            return exc
        return self.task.error(exc.message, f"phases[{self.k_phase}].{kind}.{key}")

    def _sample_times(self, D):
        """Sample times of a timed motion of ``D`` s, checked against
        :data:`MAX_SAMPLES` before anything is allocated: the time scaling samples a
        candidate timing at the plan rate, and limits far too low for the motion (e.g.
        ``max_accel: 1e-9``) give timings of millions of samples."""
        steps = D / self.dt if D > 0 else 0.0
        if not steps <= MAX_SAMPLES - self.n_samples:      # NaN and inf included
            raise InputError(
                f"the timing found lasts {D:.6g} s: at {self.task.rate:g} samples/s the "
                f"plan would have {self.n_samples + steps:.3g} samples, more than the "
                f"limit of {MAX_SAMPLES}; check the robots' max_speed / max_accel / "
                "max_torque (too low for this motion?) or lower the rate", "time_scaling")
        return np.arange(_n_steps(D, self.dt) + 1) * self.dt

    def _scaled_joint_move(self, i, q0, q1, method, kind):
        t_start = time.perf_counter()
        try:
            return self._scaled_joint_move_impl(i, q0, q1, method, kind)
        except InputError as exc:
            raise self._scaling_error(exc, kind, "time_scaling") from None
        finally:
            self.scaling_s += time.perf_counter() - t_start

    def _scaled_joint_move_impl(self, i, q0, q1, method, kind):
        """Robot ``i``'s joint move ``q0 -> q1`` timed by ``method`` (fit / optimal)."""
        q0 = np.asarray(q0, float)
        q1 = np.asarray(q1, float)
        if not np.any(np.abs(q1 - q0) > 1e-12):
            return None
        rp = self.wc.robots[i]
        m = rp.model
        G = JOINT_GRID
        s = np.linspace(0.0, 1.0, G)
        q = q0 + s[:, None] * (q1 - q0)
        dq = np.broadcast_to(q1 - q0, q.shape).copy()
        ddq = np.zeros_like(q)
        X_RP = np.broadcast_to(self.X_RP_now, (G, 4, 4))
        z6 = np.zeros((G, 6))
        prob = self._problem([i], s, [q], [dq], [ddq], X_RP, z6, z6,
                             np.zeros((G, len(self.wc.robots)), bool))
        from coopsim.dynamics.rnea import inverse_dynamics
        R_BR = np.asarray(rp.X_RB, float)[:3, :3].T
        g_B = R_BR @ np.asarray(self.wc.gravity, float)

        def make(res):
            return (JointMove(q0, q1, timing=res.timing) if method == "fit"
                    else TimedJointMove(q0, q1, res.timemap))

        def check(res):
            mv = make(res)
            qq, qd, qdd = mv.evaluate(self._sample_times(mv.duration))
            tau = inverse_dynamics(m, qq, qd, qdd, g_B)
            return self._peaks([i], [qq], [qd], [qdd], [tau])

        res, peaks = timescale.solve(prob, method, check)
        self._record(f"{kind} joint move", method, res, self.t_now, [i], peaks)
        return make(res)

    def _scaled_line(self, i, X_RT0, X_RT1, seed, method, kind, t0):
        t_start = time.perf_counter()
        try:
            return self._scaled_line_impl(i, X_RT0, X_RT1, seed, method, kind, t0)
        except InputError as exc:
            raise (self._scaling_error(exc, "single", "approach_time_scaling")
                   if kind == "approach" else
                   self._scaling_error(exc, "retreat", "time_scaling")) from None
        finally:
            self.scaling_s += time.perf_counter() - t_start

    def _scaled_line_impl(self, i, X_RT0, X_RT1, seed, method, kind, t0):
        """Robot ``i``'s straight tool line (approach or retreat, not holding the object)
        timed by ``method``; returns a path with ``duration`` and ``evaluate``."""
        rp = self.wc.robots[i]
        m = rp.model
        geom = CartesianPath(X_RT0, [ViaPoint(X_RT1, timing=_UNIT)], rotation="axis")
        G = SCALING_GRID // 4
        s = np.linspace(0.0, 1.0, G)
        g = geom.evaluate(np.minimum(s, 1.0 - _END))
        seg = self._cartesian_seg(i, g.X, g.V, g.A, seed, grasped=False)
        self._check_geometry(i, seg, f"the {kind} line", s)
        X_RP = np.broadcast_to(self.X_RP_now, (G, 4, 4))
        z6 = np.zeros((G, 6))
        prob = self._problem([i], s, [seg.q], [seg.qd], [seg.qdd], X_RP, z6, z6,
                             np.zeros((G, len(self.wc.robots)), bool))
        from coopsim.dynamics.rnea import inverse_dynamics
        R_BR = np.asarray(rp.X_RB, float)[:3, :3].T
        g_B = R_BR @ np.asarray(self.wc.gravity, float)

        def make(res):
            if method == "fit":
                return CartesianPath(X_RT0, [ViaPoint(X_RT1, timing=res.timing)],
                                     rotation="axis")
            return RetimedPath(geom, res.timemap)

        def check(res):
            p = make(res)
            sp = p.evaluate(self._sample_times(p.duration))
            sg = self._cartesian_seg(i, sp.X, sp.V, sp.A, seed, grasped=False)
            tau = inverse_dynamics(m, sg.q, sg.qd, sg.qdd, g_B)
            return self._peaks([i], [sg.q], [sg.qd], [sg.qdd], [tau])

        res, peaks = timescale.solve(prob, method, check)
        self._record(f"{kind} line", method, res, t0, [i], peaks)
        return make(res)

    def _scaled_object_path(self, ph: Phase):
        t_start = time.perf_counter()
        try:
            return self._scaled_object_path_impl(ph)
        except InputError as exc:
            raise self._scaling_error(exc, "cooperation", "time_scaling") from None
        finally:
            # the last sampled check is the phase's own evaluation (reused): not scaling
            reused = self._last_check[3] if getattr(self, "_last_check", None) else 0.0
            self.scaling_s += time.perf_counter() - t_start - reused

    def _scaled_object_path_impl(self, ph: Phase):
        """The cooperation path timed by ``ph.time_scaling`` for all robots at once:
        ``fit`` gives each segment the S(t) with the shortest Tf, ``optimal`` the
        time-optimal parameterisation (stop mode: each segment from rest to rest; blend
        mode: the whole blended path)."""
        method = ph.time_scaling
        nR = len(self.wc.robots)
        robots = list(range(nR))
        geom = self._object_path(ph, unit=True)
        m = len(geom.timings)
        moving = [k for k in range(m) if not geom._still[k]]
        G = SCALING_GRID
        s = np.linspace(0.0, 1.0, G)
        # geometry of every moving segment, IK along all of them in one pass
        starts = geom.segment_times[:, 0]
        u = np.concatenate([starts[k] + np.minimum(s, 1.0 - _END) for k in moving])
        gs = geom.evaluate(u)
        obj = self._object_motion(gs)
        segs = [self._held_seg(i, gs) for i in robots]
        grasped = np.ones((len(u), nR), bool)
        problems = []
        for j, k in enumerate(moving):
            sl = slice(j * G, (j + 1) * G)
            what = f"the cooperation path (segment {k}{_via_label(ph, k)})"
            for i in robots:
                sub = _Seg(*[getattr(segs[i], f)[sl] for f in _Seg.__dataclass_fields__])
                self._check_geometry(i, sub, what, s)
            problems.append(self._problem(
                robots, s, [segs[i].q[sl] for i in robots], [segs[i].qd[sl] for i in robots],
                [segs[i].qdd[sl] for i in robots], obj[0][sl], obj[1][sl], obj[2][sl],
                grasped[sl]))

        def check_path(path):
            t_check = time.perf_counter()
            tau_t = self._sample_times(path.duration)
            sp = path.evaluate(tau_t)
            ob = self._object_motion(sp)
            q, qd, qdd, segs_t = [], [], [], []
            for i in robots:
                sg = self._held_seg(i, sp)
                segs_t.append(sg)
                q.append(sg.q)
                qd.append(sg.qd)
                qdd.append(sg.qdd)
            from coopsim.dynamics.along_path import joint_torques
            tau = joint_torques(self.wc, ob[0], ob[1], ob[2], q, qd, qdd,
                                np.ones((len(tau_t), nR), bool))
            # the accepted path's samples are the phase's own: phase_cooperation reuses them
            self._last_check = (path, sp, segs_t, time.perf_counter() - t_check)
            return self._peaks(robots, q, qd, qdd, tau)

        t0 = self.t_now
        if method == "fit" or ph.mode == "blend":
            fits = [timescale.fit(p) for p in problems]
            path = self._object_path(ph, timings=_per_segment(m, moving,
                                                              [f.timing for f in fits]))
            peaks = check_path(path)
            for _ in range(timescale.MAX_REFINE):   # stretch until the samples keep the limits
                if np.all(peaks <= 1.0) :
                    break
                f = max(peaks[0], np.sqrt(peaks[1]), np.sqrt(peaks[2])) * (1 + 1e-3)
                fits = [timescale.FitResult(x.timing.scaled(f), x.accel_fraction, x.binding)
                        for x in fits]
                path = self._object_path(ph, timings=_per_segment(
                    m, moving, [x.timing for x in fits]))
                peaks = check_path(path)
            if method == "fit":
                for j, k in enumerate(moving):
                    self._record("cooperation path", "fit", fits[j],
                                 t0 + path.segment_times[k, 0] - path.t0, robots, peaks, k,
                                 ph.vias[k].name)
                return path
            return self._scaled_blend(ph, path, robots, check_path)
        # optimal, stop mode: each moving segment from rest to rest
        maps, results = [], []
        for j, k in enumerate(moving):
            res = timescale.optimal(problems[j])
            maps.append(res.timemap)
            results.append(res)
        scale = np.full(3, timescale.SAFETY)
        for _ in range(timescale.MAX_REFINE + 1):
            path = RetimedPath(geom, ChainedTimeMap(maps, [starts[k] for k in moving]))
            peaks = check_path(path)
            if np.all(peaks <= 1.0):
                break
            scale = np.where(peaks > 1.0, scale / peaks * (1 - 1e-3), scale)
            results = [timescale.optimal(p, tuple(scale)) for p in problems]
            maps = [r.timemap for r in results]
        tstart = path.timemap.t_start
        for j, k in enumerate(moving):
            self._record("cooperation path", "optimal", results[j], t0 + tstart[j], robots,
                         peaks, k, ph.vias[k].name)
        return path

    def _scaled_blend(self, ph, ref, robots, check_path):
        """Time-optimal parameterisation of the whole blended path ``ref`` (its S(t)
        fit timing defines the blends; its time is the path parameter)."""
        nR = len(robots)
        G = SCALING_GRID * len(ref.timings)
        u = np.linspace(ref.t0, ref.t0 + ref.duration, G)
        gs = ref.evaluate(np.minimum(u, ref.t0 + ref.duration * (1 - _END)))
        obj = self._object_motion(gs)
        q, dq, ddq = [], [], []
        for i in robots:
            sg = self._held_seg(i, gs)
            self._check_geometry(i, sg, "the cooperation path", (u - ref.t0) / ref.duration)
            q.append(sg.q)
            dq.append(sg.qd)
            ddq.append(sg.qdd)
        prob = self._problem(robots, u, q, dq, ddq, obj[0], obj[1], obj[2],
                             np.ones((G, nR), bool))

        def check(res):
            return check_path(RetimedPath(ref, res.timemap))

        res, peaks = timescale.solve(prob, "optimal", check)
        self._record("cooperation path (blended)", "optimal", res, self.t_now, robots, peaks)
        return RetimedPath(ref, res.timemap, t0=ref.t0)

    # --- phases ------------------------------------------------------------------------
    def _append(self, kind: str, tau, segs, obj):
        """A phase's samples: per robot a segment or a list of them (one after the
        other), and the object's motion."""
        if self.on_samples is not None and len(tau):
            lo = sum(len(c) for c in self.phase_codes)
            each = [parts if isinstance(parts, list) else [parts] for parts in segs]
            self.on_samples(lo, [_joined([s.q for s in ps]) for ps in each], obj[0],
                            [_joined([s.grasped for s in ps]) for ps in each])
        for i, parts in enumerate(segs):
            for s in parts if isinstance(parts, list) else [parts]:
                self.segs[i].append(s)
                if len(s.q):   # a phase of no samples (a release of 0 s) changes nothing
                    self.q_now[i] = s.q[-1].copy()
        self.phase_codes.append(np.full(len(tau), PHASE_CODE[kind], dtype=np.int8))
        self.obj.append(obj)
        t0 = self.t_now
        if len(tau):
            self.t_now = t0 + tau[-1] if not self.first else tau[-1]
        self.phase_spans.append((kind, t0, self.t_now))
        self.first = False

    def _static_object(self, N):
        # read-only stand-ins (no memory per sample), copied into the plan by _assemble
        zero = _const((N, 6), 0.0)
        return np.broadcast_to(self.X_RP_now.copy(), (N, 4, 4)), zero, zero

    def phase_joint(self, ph: Phase, targets, kind: str, grasped=False):
        if ph.time_scaling:
            moves = [self._scaled_joint_move(i, self.q_now[i], targets[i], ph.time_scaling,
                                             kind) for i in range(len(self.wc.robots))]
        else:
            moves = [_joint_move(rp.model, self.q_now[i], targets[i], ph.timing,
                                 self.task.speed_fraction)
                     for i, rp in enumerate(self.wc.robots)]
        for i, mv in enumerate(moves):
            self._check_move(ph, kind, i, mv, targets[i])
        D = max([mv.duration for mv in moves if mv is not None] + [0.0])
        tau = self._local_times(D)
        segs = [self._joint_seg(i, moves[i], tau, self.q_now[i]) for i in range(len(moves))]
        self._append(kind, tau, segs, self._static_object(len(tau)))

    def _check_move(self, ph: Phase, kind: str, i: int, move, target) -> None:
        """A given zero duration cannot move robot ``i`` if it is not at ``target`` yet."""
        if move is None and np.abs(np.asarray(target) - self.q_now[i]).max() > 1e-12:
            k = self.task.phases.index(ph)
            raise self.task.error(f"a duration of 0 cannot move {self.wc.robots[i].name} from "
                                  "where it is: give a positive duration or leave it out",
                                  f"phases[{k}].{kind}.duration")

    def _zero_duration_line(self, ph: Phase, field: str, where: str) -> None:
        """A given zero duration for a straight line of non-zero length (the approach in
        to the grasp, the retreat): the line cannot be left out silently (the tools would
        jump, unchecked, between its ends), so it is an input error."""
        k = self.task.phases.index(ph)
        raise self.task.error(f"a duration of 0 cannot move the tools {where} (a line of "
                              "non-zero length): give a positive duration, leave it out, "
                              "or make the distance 0", f"phases[{k}].{field}")

    def phase_single(self, ph: Phase):
        """Each robot: joint move home -> pre-grasp, then a straight line in to the grasp;
        robots that finish early wait (hold) until all are at their grasps."""
        plans = []
        for i, rp in enumerate(self.wc.robots):
            X_RT_g = self.X_RP_now @ rp.X_PT
            X_RT_pre = X_RT_g @ transforms_from(None, [0.0, 0.0, -ph.distance])
            look = self._lookahead(i, X_RT_g)
            q_pre, _ = self._ik_point(i, X_RT_pre, self.q_now[i], look)
            if ph.time_scaling:
                move = self._scaled_joint_move(i, self.q_now[i], q_pre, ph.time_scaling,
                                               "single")
            else:
                move = _joint_move(rp.model, self.q_now[i], q_pre, ph.timing,
                                   self.task.speed_fraction)
            self._check_move(ph, "single", i, move, q_pre)
            plans.append([move, None, q_pre, X_RT_g, X_RT_pre])
        for i, pl in enumerate(plans):
            move, _, q_pre, X_RT_g, X_RT_pre = pl
            if ph.approach_time_scaling and ph.distance > 0:
                pl[1] = self._scaled_line(i, X_RT_pre, X_RT_g, q_pre, ph.approach_time_scaling,
                                          "approach", self.t_now + (move.duration if move
                                                                    else 0.0))
            else:
                atim = _timing(ph.approach_timing, _line_auto_duration(ph.distance))
                if not atim.Tf > 0 and ph.distance > 0:
                    self._zero_duration_line(ph, "single.approach_duration", "in to the grasp")
                pl[1] = (CartesianPath(X_RT_pre, [ViaPoint(X_RT_g, timing=atim)],
                                       rotation="axis") if atim.Tf > 0 else None)
        plans = [tuple(pl[:4]) for pl in plans]
        D = max((mv.duration if mv else 0.0) + (pa.duration if pa else 0.0)
                for mv, pa, _, _ in plans)
        tau = self._local_times(D)
        segs = []
        for i, (move, path, q_pre, X_RT_g) in enumerate(plans):
            D1 = move.duration if move else 0.0
            in_move = tau <= D1 + 1e-12
            s1 = self._joint_seg(i, move, tau[in_move], self.q_now[i])
            if path is not None and np.any(~in_move):
                sp = path.evaluate(np.clip(tau[~in_move] - D1, 0.0, path.duration))
                s2 = self._cartesian_seg(i, sp.X, sp.V, sp.A, q_pre, grasped=False)
            else:
                rest = int(np.sum(~in_move))
                zero = _const((rest, len(q_pre)), 0.0)
                s2 = self._seg_from_joint(i, np.broadcast_to(q_pre, (rest, len(q_pre))).copy(),
                                          zero, zero)
            segs.append([s1, s2])     # one after the other (copied once, by _assemble)
        self._append("single", tau, segs, self._static_object(len(tau)))

    def phase_cooperation(self, ph: Phase):
        self._last_check = None
        path = self._scaled_object_path(ph) if ph.time_scaling else self._timed_object_path(ph)
        tau = self._local_times(path.duration)
        lc = self._last_check
        if lc is not None and lc[0] is path:
            # the time scaling's last check sampled exactly this path on this grid
            j0 = len(lc[1].t) - len(tau)
            s = PathSamples(t=tau, X=lc[1].X[j0:], V=lc[1].V[j0:], A=lc[1].A[j0:],
                            segment=lc[1].segment[j0:])
            segs = [_Seg(*[getattr(sg, f)[j0:] for f in _Seg.__dataclass_fields__])
                    for sg in lc[2]]
        elif (pre := self._take_prefetch(ph, path, tau)) is not None:
            s, based = pre              # computed ahead (the same values)
            segs = [self._cartesian_seg_base(i, *based[i], self.q_now[i], grasped=True)
                    for i in range(len(self.wc.robots))]
        else:
            s = path.evaluate(tau)
            segs = [self._held_seg(i, s) for i in range(len(self.wc.robots))]
        # the real object: path frame -> object frame (identity unless leader-follower)
        obj = self._object_motion(s)
        self._append("cooperation", tau, segs, obj)
        self.X_RP_now = obj[0][-1].copy()

    def phase_release(self, ph: Phase):
        D = ph.timing.Tf or 0.0
        tau = self._local_times(D)
        segs = [self._joint_seg(i, None, tau, self.q_now[i]) for i in range(len(self.wc.robots))]
        self._append("release", tau, segs, self._static_object(len(tau)))

    def phase_retreat(self, ph: Phase, distance: float):
        paths = []
        for i, rp in enumerate(self.wc.robots):
            m = rp.model
            X_RT = rp.X_RB @ fk(self.q_now[i][None], X_tool=m.X_tool, **m.dh_args())[0]
            X_RT_back = X_RT @ transforms_from(None, [0.0, 0.0, -distance])
            if ph.time_scaling and distance > 0:
                paths.append(self._scaled_line(i, X_RT, X_RT_back, self.q_now[i],
                                               ph.time_scaling, "retreat", self.t_now))
                continue
            tim = _timing(ph.timing, _line_auto_duration(distance))
            if not tim.Tf > 0 and distance > 0:
                self._zero_duration_line(ph, "retreat.duration", "back from the grasp")
            paths.append(CartesianPath(X_RT, [ViaPoint(X_RT_back, timing=tim)], rotation="axis")
                         if tim.Tf > 0 else None)
        D = max([p.duration for p in paths if p is not None] + [0.0])
        tau = self._local_times(D)
        segs = []
        for i, p in enumerate(paths):
            if p is None:
                segs.append(self._joint_seg(i, None, tau, self.q_now[i]))
            else:
                sp = p.evaluate(np.clip(tau, 0.0, p.duration))
                segs.append(self._cartesian_seg(i, sp.X, sp.V, sp.A, self.q_now[i], False))
        self._append("retreat", tau, segs, self._static_object(len(tau)))

    def run(self) -> Plan:
        # while a stream checks the finished phases on the second core (on_samples), the
        # planner's blocks stay on this thread (on the pool they would only wait for it;
        # the assembly's too: a pool thread's allocator arena costs peak memory, measured
        # 2.02 against 1.9 KiB per sample at 100,000 samples)
        with on_this_thread() if self.on_samples is not None else contextlib.nullcontext():
            self._prefetch = None
            if self.on_samples is not None:
                self._start_prefetch()
            try:
                self._phases()
            finally:
                self._take_prefetch(None, None, None)      # (its thread ended, if unused)
            return self._assemble()

    # --- the cooperation path computed ahead -----------------------------------------
    def _start_prefetch(self) -> None:
        """With a second core (the planner's phases are streamed, ``on_samples``): the
        part of the first cooperation phase that depends on the task alone - its object
        path at the phase's sample times and each robot's tool motion in its base,
        equations (1), (4)-(8) - computed on a thread of its own while this one plans the
        phases before it (the second core waits for the first phase to check until
        then). :meth:`phase_cooperation` takes it where it is for the same path and the
        same times: the same kernels on the same inputs, the same values. Its arrays are
        allocated here, on the planner's thread (a new thread's allocator arena would
        not give their memory back to the planner's: see :meth:`_assemble`)."""
        ph = next((p for p in self.task.phases if p.kind == "cooperation"), None)
        if ph is None or ph.time_scaling or _native.library() is None:
            return
        try:        # the path as the pre-grasp's look-ahead builds and keeps it
            self._coop_samples(LOOKAHEAD_POSES)
        except Exception:          # raised again where the plan needs the path
            return
        path = self._coop_cache[3]
        m = _n_steps(path.duration, self.dt)
        if not PREFETCH_MIN <= m < MAX_SAMPLES:
            return
        tau = np.arange(1, m + 1) * self.dt   # _local_times of a phase that is not first
        s = PathSamples(t=tau, X=np.empty((m, 4, 4)), V=np.empty((m, 6)), A=np.empty((m, 6)),
                        segment=np.empty(m, dtype=np.int64),
                        x=np.empty((m, 6)) if path.rotation == "euler" else None)
        based = [(np.empty((m, 4, 4)), np.empty((m, 6)), np.empty((m, 6)))
                 for _ in self.wc.robots]
        job = {"ph": ph, "path": path, "tau": tau, "s": s, "based": based, "error": None}

        def work():
            signals_to_main_thread()
            try:
                with on_this_thread():
                    path.evaluate(tau, out=s)
                    for i, rp in enumerate(self.wc.robots):
                        tool_motion_in_base(rp.X_RB, s.X, s.V, s.A, self.X_PT[i],
                                            out=based[i])
            except BaseException as exc:     # then the phase computes it itself
                job["error"] = exc

        job["thread"] = threading.Thread(target=work, name="coopsim-prefetch", daemon=True)
        job["thread"].start()
        self._prefetch = job

    def _take_prefetch(self, ph, path, tau):
        """``(samples, per robot (X_BT, V_B, A_B))`` computed ahead for phase ``ph``'s
        ``path`` at times ``tau``, or None (none, another path or other times, an
        error); the thread is joined and the arrays let go either way."""
        job, self._prefetch = self._prefetch, None
        if job is None:
            return None
        job["thread"].join()
        if job["error"] is not None or ph is None or job["ph"] is not ph \
                or job["path"] is not path or not np.array_equal(job["tau"], tau):
            return None
        return job["s"], job["based"]

    def _phases(self) -> None:
        approach = DEFAULT_APPROACH
        for k, ph in enumerate(self.task.phases):
            self.k_phase = k
            if self.progress:
                self.progress(k, len(self.task.phases), ph.kind)
            try:
                approach = self._phase(ph, approach)
            except InputError as exc:
                if exc.source or not self.task.source:
                    raise
                # a motion the planner made for the phase (a joint move, an approach or
                # a retreat line) refused: at the phase's line of the task file
                raise self.task.error(f"{exc.message} ({exc.field})" if exc.field
                                      else exc.message, f"phases[{k}].{ph.kind}") from None

    def _phase(self, ph: Phase, approach: float) -> float:
        """Plan phase ``ph``; returns the approach distance the phases after it use."""
        if ph.kind == "home":
            self.phase_joint(ph, [r.q_home for r in self.wc.robots], "home")
        elif ph.kind == "single":
            approach = ph.distance
            self.phase_single(ph)
        elif ph.kind == "cooperation":
            self.phase_cooperation(ph)
        elif ph.kind == "release":
            self.phase_release(ph)
        elif ph.kind == "retreat":
            self.phase_retreat(ph, approach if ph.distance is None else ph.distance)
        elif ph.kind == "return":
            self.phase_joint(ph, [r.q_home for r in self.wc.robots], "return")
        return approach

    def _assemble(self) -> Plan:
        """The phases one after the other into the plan's arrays, allocated once; each
        phase's own array is let go as soon as it is copied (so that its memory, still
        mapped in, backs the next part of the plan's arrays instead of fresh pages)."""
        lengths = [len(c) for c in self.phase_codes]
        N = sum(lengths)
        t = np.arange(N) * self.dt
        codes, self.phase_codes = self.phase_codes, []
        phase = _gather(codes, N)
        obj = [list(c) for c in zip(*self.obj)] or [[], [], []]
        self.obj = []
        self._last_check = self._coop_cache = None    # may hold views of phase arrays
        X_RP, V_RP, A_RP = (_gather(parts, N) for parts in obj)
        robots = []
        # one robot after the other (each robot on a thread of its own was 10-17% faster
        # at 10,000+ samples, but the second thread's allocator arena raised the peak
        # memory from 1.9 to 2.4 KiB per sample at 100,000: over the target)
        for i in range(len(self.segs)):
            segs, self.segs[i] = self.segs[i], []
            lens = [len(sg.q) for sg in segs]
            deferred = [sg.X_BT_target is None for sg in segs]     # joint motions
            cols = {}
            for f in _Seg.__dataclass_fields__:
                parts = []
                for sg in segs:                # this field of every phase, let go here
                    parts.append(getattr(sg, f))
                    setattr(sg, f, None)
                cols[f] = _gather(parts, N) if f not in _DEFERRED else \
                    _gather_into(parts, lens, N, _DEFERRED[f])
            _joint_motion_into_plan(self.wc.robots[i].model, cols, lens, deferred)
            rt = robot_trajectory(self.wc, i, t, cols["q"], cols["qd"], cols["qdd"],
                                  X_BT_target=cols["X_BT_target"], V_BT_target=cols["V_BT"],
                                  grasped=cols["grasped"],
                                  orientation_off=cols["orientation_off"],
                                  twist_residual=cols["twist_residual"],
                                  manipulability_=cols["manip"], X_BT=cols["X_BT"],
                                  pose_errors=(cols["pos_error"], cols["rot_error"]))
            robots.append((rt, cols["unreachable"], cols["reach_excess"]))
        plan = Plan(t=t, phase=phase, X_RP=X_RP, V_RP=V_RP, A_RP=A_RP,
                    robots=[r for r, _, _ in robots], workcell=self.wc,
                    task_name=self.task.name)
        plan.phase_spans = self.phase_spans
        plan.time_scaling = self.time_scaling
        for i, (rt, unreach, excess) in enumerate(robots):
            set_kinematic_status(plan, i, unreach, excess, self.task.manipulability_min)
        return plan


#: The fields of a joint motion's segment left to the plan's assembly (None in the
#: segment, :meth:`_Planner._seg_from_joint`), with the shape of one sample.
_DEFERRED = {"X_BT_target": (4, 4), "V_BT": (6,), "manip": (), "X_BT": (4, 4)}


def _gather_into(parts: list, lens: list, N: int, shape: tuple) -> np.ndarray:
    """:func:`_gather` of a field that some parts leave to the assembly (None): an array
    of ``N`` samples (float) with each given part copied in at its place (``lens``: every
    part's length) and the others' samples not set yet (:func:`_joint_motion_into_plan`
    fills them). ``parts`` is emptied as it is copied."""
    out = np.empty((N,) + shape)
    k = 0
    for j, m in enumerate(lens):
        p, parts[j] = parts[j], None           # let go once copied
        if p is not None:
            out[k:k + m] = p
        k += m
    parts.clear()
    return out


def _joint_motion_into_plan(model, cols: dict, lens: list, deferred: list) -> None:
    """The tool poses (target and achieved: the same), twists and manipulability of the
    joint motions' samples (``deferred`` per part, of lengths ``lens``) computed from the
    plan's own q and qd straight into the plan's arrays ``cols`` (the kernel of a joint
    motion's segment, :func:`~coopsim.robots.rates.joint_motion_into`: the same values)."""
    q, qd = cols["q"], cols["qd"]
    X, V, w, X_ach = cols["X_BT_target"], cols["V_BT"], cols["manip"], cols["X_BT"]
    dh = model.dh_args()
    lo = 0
    for m, todo in zip(lens, deferred):
        if todo and m:
            def block(sl, lo=lo):
                sl = slice(lo + sl.start, lo + sl.stop)
                joint_motion_into(q[sl], qd[sl], X[sl], V[sl], w[sl], X_tool=model.X_tool,
                                  **dh)
                X_ach[sl] = X[sl]
            for_each_block(block, m)
        lo += m


def _joined(parts: list) -> np.ndarray:
    """One phase's arrays of one robot, one after the other (the one array itself)."""
    return parts[0] if len(parts) == 1 else np.concatenate(parts)


def _gather(parts: list, N: int) -> np.ndarray:
    """Arrays of consecutive samples ``parts`` copied into one array of ``N`` samples.

    ``parts`` is emptied: each part is let go as soon as it is copied (when nothing
    else holds it, its memory is free for what follows)."""
    parts[:] = [np.asarray(p) for p in parts if p is not None]
    first = next((p for p in parts if len(p)), parts[0])
    out = np.empty((N,) + first.shape[1:], dtype=first.dtype)
    del first
    parts.reverse()
    k = 0
    while parts:
        p = parts.pop()
        out[k:k + len(p)] = p
        k += len(p)
    return out


def _interp_columns(x, a, xq):
    """Columns of ``a`` ``(len(x), n)`` linearly interpolated at ``xq``."""
    i = np.clip(np.searchsorted(x, xq, side="right") - 1, 0, len(x) - 2)
    w = ((xq - x[i]) / (x[i + 1] - x[i]))[:, None]
    return a[i] * (1.0 - w) + a[i + 1] * w


def _time_at_s(tim: Timing, s: float) -> float:
    """Time (s from the segment's start) at which S(t) of ``tim`` reaches ``s``."""
    t = np.linspace(0.0, tim.Tf, 4001)
    S, _, _ = tim.profile(t)
    return float(np.interp(s, S, t))


def _per_segment(m: int, moving: list, timings: list) -> list:
    """``m`` segment timings: the given ones for the moving segments, none otherwise."""
    out = [Timing(0.0, 0.0, 0.0)] * m
    for k, tm in zip(moving, timings):
        out[k] = tm
    return out


def _via_label(ph: Phase, k: int) -> str:
    name = ph.vias[k].name
    return f", '{name}'" if name else ""


def set_kinematic_status(plan: Plan, i: int, unreachable, reach_excess, w_min: float) -> None:
    """Set UNREACHABLE, ORIENTATION_OUT_OF_REACH, JOINT_LIMIT, JOINT_SPEED_LIMIT,
    JOINT_ACCEL_LIMIT, NEAR_SINGULAR and DISCONTINUITY for robot ``i`` with their worst
    values per sample."""
    rt = plan.robots[i]
    m = plan.workcell.robots[i].model
    # What the solver reported, and what FK of the accepted joints achieves against the
    # target: a sample the solver took as met but whose pose is off (a numerical solve
    # ending on the wrong roll, say) is flagged all the same, so the status agrees with
    # the pose errors of the report.
    # (the worst values are only computed where a bit is set somewhere)
    far = rt.pos_error > POSITION_TOL
    unreachable = np.asarray(unreachable, bool)
    if far.any():
        unreachable = unreachable | far
        reach_excess = np.where(far, np.maximum(np.asarray(reach_excess, float),
                                                rt.pos_error), reach_excess)
    plan.set_status(i, Status.UNREACHABLE, unreachable, reach_excess)
    off = rt.orientation_off > ORIENTATION_TOL
    turned = off | (rt.rot_error > ORIENTATION_TOL)
    if turned.any():
        plan.set_status(i, Status.ORIENTATION_OUT_OF_REACH, turned,
                        np.where(off, rt.orientation_off, rt.rot_error))
    # the per-joint tables (N, n) of the checks below in one pass over the samples (per
    # sample only the worst value is kept). A step of q that the joint rates do not
    # explain (trapezoidal rule) is a jump. A joint within its limits can still leave a
    # gap: the trapezoidal rule's error for a rate whose slope is at most A is at most
    # A dt^2 / 4 (and for a rate of at most V, 2 V dt), e.g. an acceleration that switches
    # sign between two samples of a time-optimal plan; that much is allowed on top of
    # JUMP_TOL for a joint with an acceleration limit (none without: a URDF's joints keep
    # JUMP_TOL).
    N = len(plan.t)
    excess, ratio, acc, jump, bad = kinematic_checks(plan.t, rt.q, rt.qd, rt.qdd, m.q_min,
                                                     m.q_max, m.qd_max, m.qdd_max, JUMP_TOL)
    plan.set_status(i, Status.JOINT_LIMIT, excess > 1e-9, excess)
    plan.set_status(i, Status.JOINT_SPEED_LIMIT, ratio > 1.0 + 1e-9, ratio)
    plan.set_status(i, Status.JOINT_ACCEL_LIMIT, acc > 1.0 + ACCEL_TOL, acc)
    plan.set_status(i, Status.NEAR_SINGULAR, rt.manipulability < w_min, rt.manipulability)
    if N > 1:
        plan.set_status(i, Status.DISCONTINUITY, bad, jump)




def _ik_rows(res, lo: int, hi: int):
    """The samples ``lo:hi`` of an IK result (copies: the parts of one result for several
    branches do not keep each other's memory)."""
    import dataclasses

    return dataclasses.replace(res, **{
        f.name: getattr(res, f.name)[lo:hi].copy() for f in dataclasses.fields(res)
        if isinstance(getattr(res, f.name), np.ndarray)})


def _const(shape, value, dtype=float) -> np.ndarray:
    """A read-only array of ``shape`` holding ``value`` everywhere (a broadcast view: no
    memory per sample), for a segment's fields that are the same at every sample."""
    return np.broadcast_to(np.array(value, dtype=dtype), shape)


#: N, n, q, rev (uint8), seed, out (see _native/unwrap.c)
_UNWRAP_ARGS = [ctypes.c_int64, ctypes.c_int32, _native.PTR, _native.PTR, _native.PTR,
                _native.PTR]


def _unwrap_to_seed(q, seed, model, shift=True):
    """Make revolute joints continuous along the path, starting nearest ``seed``; with
    ``shift``, then move each joint's whole path by the multiple of 2 pi that fits it
    within the joint limits (nearest the seed among those that fit; unchanged when none
    fits). Returns a new array. The unwrapping is compiled (``coopsim_unwrap_seed``: one
    pass, no temporaries over the path, the same bits) with :func:`_unwrap_numpy` as its
    numpy twin."""
    if seed is None or len(q) == 0:
        return np.array(q, dtype=float)
    fn = _native.kernel("coopsim_unwrap_seed", _UNWRAP_ARGS)
    qc = np.ascontiguousarray(q, dtype=float)
    seed = np.asarray(seed, dtype=float)
    rev = model.is_revolute
    if fn is not None and qc.ndim == 2 and seed.shape == (qc.shape[1],) and \
            1 <= qc.shape[1] <= 64:
        out = np.empty_like(qc)
        sd = np.ascontiguousarray(seed)
        P = _native.ptr
        fn(len(qc), qc.shape[1], P(qc), P(_rev_bytes(rev)), P(sd), P(out))
        q = out
    else:
        q = _unwrap_numpy(qc, seed, rev)
    ks = np.flatnonzero(rev) if shift else ()
    if len(ks):
        # all revolute joints at once, per joint the same comparisons as one at a time
        qk = q[:, ks]
        lo, hi = qk.min(axis=0), qk.max(axis=0)
        q_min = np.asarray(model.q_min, dtype=float)[ks] - 1e-9
        q_max = np.asarray(model.q_max, dtype=float)[ks] + 1e-9
        has = np.zeros(len(ks), bool)
        best, best_sh = np.zeros(len(ks)), np.zeros(len(ks))
        for m in range(-2, 3):
            sh = 2 * np.pi * m
            cost = np.abs(qk[0] + sh - seed[ks])
            # near-ties (a joint at pi from its seed, +pi or -pi up to rounding) go to
            # the lower shift, as exact ties do, whichever solver found the angle; the
            # first shift that fits is taken whatever its cost
            take = (lo + sh >= q_min) & (hi + sh <= q_max) & (~has | (cost < best - 1e-9))
            best = np.where(take, cost, best)
            best_sh = np.where(take, sh, best_sh)
            has |= take
        if has.any():
            q[:, ks[has]] += best_sh[has]
    return q


def _starts_to_seed(Q, seed, model) -> np.ndarray:
    """Each row of ``Q`` ``(k, n)`` as the start of a path unwrapped to ``seed``
    (:func:`_unwrap_to_seed` of that row alone, without shift): all rows in one
    ``np.unwrap`` of the pairs (seed, row), the same operations per element."""
    out = np.array(Q, dtype=float)
    seed = np.asarray(seed, dtype=float)
    rev = np.asarray(model.is_revolute, dtype=bool)
    if len(out) and rev.any():
        pairs = np.stack([np.broadcast_to(seed[rev], (len(out), int(rev.sum()))),
                          out[:, rev]])
        out[:, rev] = np.unwrap(pairs, axis=0)[1]
    return out


def _rev_bytes(rev) -> np.ndarray:
    """The revolute-joint mask as the unwrapping kernel reads it (uint8, C order)."""
    return np.ascontiguousarray(rev, dtype=np.uint8)


def _unwrap_numpy(q, seed, rev):
    """The numpy twin of ``coopsim_unwrap_seed``: a copy of ``q`` ``(N, n)`` with its
    revolute joints (``rev``) unwrapped from ``seed`` ``(n,)`` (np.unwrap)."""
    q = np.array(q, dtype=float)
    seed = np.asarray(seed, dtype=float)
    qr = q[:, rev]
    if len(q) < 2 or np.all(np.abs(np.diff(qr, axis=0)) < np.pi):
        # no step of pi or more inside the path (a continuous solver's, the usual case):
        # np.unwrap's only change is the 2 pi multiple of the step from the seed, the
        # same for the whole path (the same values, without unwrapping every sample)
        first = np.unwrap(np.vstack([seed[rev], qr[:1]]), axis=0)[1]
        q[:, rev] = qr + (first - qr[0])
    else:
        q[:, rev] = np.unwrap(np.vstack([seed[rev], qr]), axis=0)[1:]
    return q


def plan_phases(task: Task, progress=None, timings: dict | None = None,
                on_samples=None) -> Plan:
    """Plan ``task``'s phases: all robots on one time base, kinematic status bits set.

    The first stage of :func:`coopsim.pipeline.plan_task`, which then runs the
    interference check, the dynamics and the report. ``progress(k, n_phases, kind)`` is
    called before each phase; ``timings`` (a dict), when given, receives
    ``time_scaling_s`` if the time scaling ran. ``on_samples(lo, qs, X_RP, grasped)``,
    when given, is called as each phase is done with its samples ``lo:lo + m`` of the
    plan: per robot its joint values ``(m, n)``, the object poses ``(m, 4, 4)`` and per
    robot its grasp flags ``(m,)`` (arrays the plan's arrays are later copied from: not
    to be changed; the interference check streams them,
    :class:`coopsim.interference.stream.SampleStream`).
    """
    planner = _Planner(task, progress, on_samples)
    plan = planner.run()
    if timings is not None and planner.time_scaling:
        timings["time_scaling_s"] = planner.scaling_s
    return plan


def __getattr__(name):
    # ``coopsim.planning.planner.plan_task``, where earlier versions had it: the whole
    # pipeline (phases, interference, dynamics, report) is one layer up, in
    # coopsim.pipeline, imported on first use (docs/architecture.md, "Exceptions").
    if name == "plan_task":
        from coopsim.pipeline import plan_task
        return plan_task
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")

"""Assemble a :class:`Plan` from joint motions (the last step of planning).

Shared by the planner and by anyone who has joint trajectories already (tests,
imported controller logs): it computes every derived per-sample quantity once,
batched over samples.
"""

from __future__ import annotations

import numpy as np

from coopsim.planning.cooperative import twists_in_base
from coopsim.planning.plan import PHASE_CODE, Plan, RobotTrajectory
from coopsim.planning.workcell import Workcell
from coopsim.robots.kinematics import fk, fk_jacobian, manipulability
from coopsim.robots.rates import tool_poses_into
from coopsim.spatial import for_each_block, invert_transforms, pose_errors_into



def finite_difference(y, t) -> np.ndarray:
    """Time derivative of samples ``y`` ``(N, ...)`` on grid ``t`` (second order)."""
    y = np.asarray(y, dtype=float)
    if len(t) < 2:
        return np.zeros_like(y)
    return np.gradient(y, t, axis=0, edge_order=2 if len(t) > 2 else 1)


def robot_trajectory(workcell: Workcell, index: int, t, q, qd=None, qdd=None,
                     X_BT_target=None, V_BT_target=None, grasped=None,
                     orientation_off=None, twist_residual=None, frames_B=None,
                     J=None, manipulability_=None, X_BT=None,
                     pose_errors=None) -> RobotTrajectory:
    """A :class:`RobotTrajectory` from joint positions ``q`` ``(N, n)``.

    Missing velocities/accelerations are finite differences of ``q``; a missing
    target is the achieved pose (no error). ``J`` (Jacobians in the base frame) may be
    passed when the caller has them already, or ``manipulability_`` ``(N,)`` with
    ``V_BT_target``: then only the tool poses are computed (forward kinematics, no
    Jacobian). ``X_BT`` ``(N, 4, 4)``, with ``manipulability_`` and ``V_BT_target``: the
    achieved tool poses, FK of ``q``, when the caller has them already (the planner's,
    from the kernels that walk the chain for a path's joint rates or a joint move's
    twists), used instead of computing them again; ``pose_errors`` ``(pos, rot)``, each
    ``(N,)``, with them and a target: their errors against it (default: computed here
    from them). ``frames_B``
    is not used any more (the joint frames are not stored, see :meth:`Plan.joint_frames`)
    and kept for callers that pass it.
    Everything is computed in blocks of samples into arrays allocated once.
    """
    rp = workcell.robots[index]
    m = rp.model
    q = np.asarray(q, dtype=float)
    N, n = q.shape
    qd = finite_difference(q, t) if qd is None else np.asarray(qd, dtype=float)
    qdd = finite_difference(qd, t) if qdd is None else np.asarray(qdd, dtype=float)
    given_target = X_BT_target is not None
    if given_target:
        X_BT_target = np.asarray(X_BT_target)
        pos_err, rot_err = np.empty(N), np.empty(N)
    known = X_BT is not None
    if known and (manipulability_ is None or V_BT_target is None):
        raise ValueError("robot_trajectory: X_BT is taken with manipulability_ and "
                         "V_BT_target (else the Jacobian's chain walk gives the poses)")
    if known:
        X_BT = np.asarray(X_BT, dtype=float)
        if X_BT.shape != (N, 4, 4):
            raise ValueError(f"robot_trajectory: X_BT must be ({N}, 4, 4), got {X_BT.shape}")
    else:
        X_BT = np.empty((N, 4, 4))
    V = None if V_BT_target is not None else np.empty((N, 6))
    if manipulability_ is not None and V is None:
        w = np.asarray(manipulability_, dtype=float)
        need_J = False
    else:
        w = np.empty(N)
        need_J = True
    # The chain is walked from the robot's base pose in R (X_RB X_base) when the
    # Jacobian is needed (same manipulability: a rotation does not change it), so the
    # twist comes out in R and is turned into B by equation (5).
    dh = m.dh_args()
    dh_R = dict(dh, X_base=rp.X_RB @ m.X_base)
    X_BR = invert_transforms(rp.X_RB)
    # blocks of samples: the per-sample matrices of a block stay in cache, so the cost
    # per sample does not grow with the length of the plan; blocks run on both cores
    # (spatial.for_each_block); the pose errors against the target are computed from a
    # block's tool poses while they are in cache
    def block(sl):
        fk_block(sl)
        if given_target:
            pose_errors_into(X_BT[sl], X_BT_target[sl], pos_err[sl], rot_err[sl])

    def fk_block(sl):
        if not need_J:
            tool_poses_into(q[sl], X_BT[sl], X_tool=m.X_tool, **dh)
            return
        if J is None:
            X_RT, Jb = fk_jacobian(q[sl], X_tool=m.X_tool, **dh_R)
            X_BT[sl] = X_BR @ X_RT
            in_R = True
        else:
            Jb = J[sl]
            X_BT[sl] = fk(q[sl], X_tool=m.X_tool, **dh)
            in_R = False
        w[sl] = manipulability(Jb)
        if V is not None:
            Vb = np.einsum("nij,nj->ni", Jb, qd[sl])
            if in_R:        # [v; w] in R -> in B, equation (5)
                Vb = twists_in_base(rp.X_RB, Vb)
            V[sl] = Vb
    if not known:
        for_each_block(block, N)
    elif given_target and pose_errors is not None:
        pos_err, rot_err = (np.asarray(e, dtype=float) for e in pose_errors)
        if pos_err.shape != (N,) or rot_err.shape != (N,):
            raise ValueError(f"robot_trajectory: pose_errors must be two ({N},) arrays")
    elif given_target:
        for_each_block(lambda sl: pose_errors_into(X_BT[sl], X_BT_target[sl], pos_err[sl],
                                                   rot_err[sl]), N)
    if not given_target:
        X_BT_target = X_BT.copy()
        pos_err, rot_err = np.zeros(N), np.zeros(N)
    V_BT_target = V if V is not None else V_BT_target
    return RobotTrajectory(
        name=rp.name, q=q, qd=qd, qdd=qdd, X_BT=X_BT, X_BT_target=np.asarray(X_BT_target),
        V_BT_target=np.asarray(V_BT_target),
        status=np.zeros(N, dtype=np.uint16), manipulability=w,
        grasped=np.zeros(N, bool) if grasped is None else np.asarray(grasped, bool),
        pos_error=pos_err, rot_error=rot_err,
        orientation_off=np.zeros(N) if orientation_off is None else orientation_off,
        twist_residual=np.zeros(N) if twist_residual is None else twist_residual,
        placement=rp)


def plan_from_joint_motion(workcell: Workcell, t, q_per_robot, phase="home", X_RP=None,
                           grasped=None, task_name: str = "") -> Plan:
    """A Plan from per-robot joint trajectories on one time grid ``t`` ``(N,)``.

    ``phase`` is a phase name for all samples or an ``(N,)`` array of codes.
    ``X_RP`` ``(N, 4, 4)`` defaults to the object resting at its start pose.
    ``grasped`` ``(N, n_robots)`` bool, default False.
    """
    t = np.asarray(t, dtype=float)
    N = len(t)
    if isinstance(phase, str):
        phase = np.full(N, PHASE_CODE[phase], dtype=np.int8)
    if X_RP is None:
        X_RP = np.broadcast_to(workcell.object.X_RP0, (N, 4, 4)).copy()
    robots = []
    for i, q in enumerate(q_per_robot):
        g = None if grasped is None else np.asarray(grasped)[:, i]
        robots.append(robot_trajectory(workcell, i, t, q, grasped=g))
    X_RP = np.asarray(X_RP, dtype=float)
    V = np.concatenate([finite_difference(X_RP[:, :3, 3], t), angular_velocity(X_RP, t)], axis=1)
    return Plan(t=t, phase=np.asarray(phase, dtype=np.int8), X_RP=X_RP, V_RP=V,
                A_RP=finite_difference(V, t), robots=robots, workcell=workcell,
                task_name=task_name)


def angular_velocity(X, t) -> np.ndarray:
    """Angular velocity ``(N, 3)`` in the reference frame of sampled poses ``X`` ``(N, 4, 4)``:
    central differences ``log(R_{k+1} R_{k-1}^T) / (t_{k+1} - t_{k-1})``, one-sided at the
    ends (second order inside, first order at the ends)."""
    from coopsim.spatial import axis_angle_from_matrices

    R = np.asarray(X, dtype=float)[:, :3, :3]
    t = np.asarray(t, dtype=float)
    N = len(R)
    if N < 2:
        return np.zeros((N, 3))
    w = np.empty((N, 3))
    rel = lambda a, b: axis_angle_from_matrices(a @ np.swapaxes(b, 1, 2), continuous=False)  # noqa: E731
    if N > 2:
        w[1:-1] = rel(R[2:], R[:-2]) / (t[2:] - t[:-2])[:, None]
    w[0] = rel(R[1:2], R[0:1])[0] / (t[1] - t[0])
    w[-1] = rel(R[-1:], R[-2:-1])[0] / (t[-1] - t[-2])
    return w

"""Dynamics of a whole plan: object load, its sharing, each robot's joint torques.

:func:`evaluate_dynamics` is the one entry point the planner, the CLI and the
reports use. It fills ``plan.robots[i].tau``, sets :attr:`Status.TORQUE_LIMIT` bits
and stores a :class:`DynamicsResult` on ``plan.dynamics``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from coopsim.dynamics.load import LoadShare, object_wrench, share_load
from coopsim.dynamics.rnea import inverse_dynamics
from coopsim.errors import InputError
from coopsim.units import SI, Units
from coopsim.spatial import SAMPLE_BLOCK, blockwise

#: Samples per block of :func:`evaluate_dynamics` (its working arrays stay in cache, and
#: the results are written into arrays allocated once for the whole plan).
BLOCK = SAMPLE_BLOCK


@dataclass(frozen=True)
class JointPeak:
    """Peak torque of one joint over a plan.

    peak : largest ``|tau|`` (N m or N); time : when it occurs (s); limit : the
    model's ``tau_max`` (``inf`` when not given); ratio : ``peak / limit``.
    """

    robot: str
    joint: str
    peak: float
    time: float
    limit: float

    @property
    def ratio(self) -> float:
        return self.peak / self.limit if np.isfinite(self.limit) else 0.0

    def to_dict(self) -> dict:
        return {"robot": self.robot, "joint": self.joint, "peak": self.peak,
                "time": self.time, "limit": self.limit if np.isfinite(self.limit) else None,
                "ratio": self.ratio if np.isfinite(self.limit) else None}


@dataclass(eq=False)
class DynamicsResult:
    """The dynamics of a plan (SI units).

    t : (N,) time (s)
    object_wrench : (N, 6) wrench ``[f; n]`` the grasps must apply to the object
        (R, moment about the object-frame origin), zero where nobody holds it
    load : :class:`LoadShare` of the grasping robots (``wrench_R`` is what each tool
        applies on the object)
    tau : per robot ``(N, n)`` joint torques, the arm's own dynamics plus its share
    robot_names, joint_names : names, in the workcell's order
    peaks : per robot a list of :class:`JointPeak`, one per joint
    limit_samples : per robot the number of samples over a torque limit
    """

    t: np.ndarray
    object_wrench: np.ndarray
    load: LoadShare
    tau: list
    robot_names: list
    joint_names: list
    peaks: list
    limit_samples: list

    def to_dict(self) -> dict:
        """JSON-ready summary (no per-sample arrays)."""
        W = self.object_wrench
        return {
            "object": {
                "peak_force": float(np.linalg.norm(W[:, :3], axis=1).max(initial=0.0)),
                "peak_moment": float(np.linalg.norm(W[:, 3:], axis=1).max(initial=0.0)),
            },
            "robots": [
                {"name": name,
                 "peak_grasp_force": float(np.linalg.norm(self.load.wrench_R[:, i, :3],
                                                          axis=1).max(initial=0.0)),
                 "torque_limit_samples": int(self.limit_samples[i]),
                 "joints": [p.to_dict() for p in self.peaks[i]]}
                for i, name in enumerate(self.robot_names)],
        }

    def summary_lines(self, units: Units | None = None) -> list[str]:
        """A few report lines; times in ``units.time``, torques in N m (N for sliders)."""
        units = units or SI
        tf = units.time_factor
        d = self.to_dict()
        lines = [f"dynamics: object needs up to {d['object']['peak_force']:.3g} N and "
                 f"{d['object']['peak_moment']:.3g} N m from the grasps"]
        for i, rd in enumerate(d["robots"]):
            parts = []
            for p in self.peaks[i]:
                lim = "" if not np.isfinite(p.limit) else f"/{p.limit:.3g} ({p.ratio:.0%})"
                parts.append(f"{p.joint} {p.peak:.3g}{lim} @ {p.time / tf:.3g} {units.time}")
            line = (f"  {rd['name']}: grasp force up to {rd['peak_grasp_force']:.3g} N; "
                    f"peak |tau| N m: " + ", ".join(parts))
            if rd["torque_limit_samples"]:
                line += f"; OVER LIMIT at {rd['torque_limit_samples']} samples"
            lines.append(line)
        return lines


def _grasp_weights(plan, weights) -> np.ndarray:
    N, k = plan.n_samples, len(plan.robots)
    grasped = np.stack([np.asarray(r.grasped, dtype=bool).reshape(N) for r in plan.robots],
                       axis=1) if k else np.zeros((N, 0), bool)
    if weights is None:
        w = np.ones((N, k))
    else:
        w = np.asarray(weights, dtype=float)
        if w.shape not in ((k,), (N, k)) or not np.all(np.isfinite(w)) or np.any(w < 0):
            raise InputError(f"expected {k} non-negative finite weights (shape ({k},) or "
                             f"({N}, {k})), got shape {w.shape}", "weights")
        w = np.broadcast_to(w, (N, k))
    return np.where(grasped, w, 0.0)


def evaluate_dynamics(plan, weights=None) -> DynamicsResult:
    """Object load, load sharing and every robot's joint torques over ``plan``.

    The object's required wrench (:func:`object_wrench`, from ``plan.X_RP``,
    ``plan.V_RP``, ``plan.A_RP``, the workcell's object and gravity) is shared at
    each sample among the robots that hold it (``plan.robots[i].grasped``) by
    :func:`share_load` (no internal force); where nobody holds it the object load is
    zero. Each robot's torques are :func:`inverse_dynamics` with gravity in its base
    frame and minus its grasp wrench at the tool, including the model's drive
    terms (friction, rotor inertia) when it has them.

    Side effects: sets ``plan.robots[i].tau``, ORs :attr:`Status.TORQUE_LIMIT` where
    ``|tau| > tau_max`` (worst value ``|tau| / tau_max``) and sets ``plan.dynamics``.

    Parameters
    ----------
    plan : Plan
    weights : (k,) or (N, k) array, optional
        Share weights per robot (default equal); a robot not grasping gets 0.

    Returns
    -------
    DynamicsResult
    """
    # Imported here: coopsim.planning (its planner) may import this module.
    from coopsim.status import Status

    wc = plan.workcell
    obj = wc.object
    N = plan.n_samples
    k = len(plan.robots)
    gw = _grasp_weights(plan, weights)
    g_R = np.asarray(wc.gravity, dtype=float)
    X_PT = [rp.X_PT for rp in wc.robots[:k]]
    robots = list(zip(plan.robots, wc.robots))
    R_BR = [np.asarray(rp.X_RB, dtype=float)[:3, :3].T for _, rp in robots]
    joints = [a for rt, _ in robots for a in (rt.q, rt.qd, rt.qdd)]

    def block(X_RP, V_RP, A_RP, gw_b, *qs):
        """Object wrench, its sharing and every robot's torques for a block of samples
        (the whole stage runs block by block, so its working arrays stay in cache)."""
        W = object_wrench(obj.mass, obj.com, obj.inertia, X_RP, V_RP, A_RP, wc.gravity)
        W = np.where(gw_b.any(axis=1)[:, None], W, 0.0)
        ld = share_load(W, X_RP, X_PT, weights=gw_b)
        taus = []
        for i, (rt, rp) in enumerate(robots):
            w_R = ld.wrench_R[:, i]                             # tool on object, in R
            f_tool = np.empty((len(W), 6))
            f_tool[:, :3] = w_R[:, :3] @ -R_BR[i].T             # what the arm feels, in B
            f_tool[:, 3:] = w_R[:, 3:] @ -R_BR[i].T
            taus.append(inverse_dynamics(rp.model, *qs[3 * i:3 * i + 3], R_BR[i] @ g_R,
                                         f_tool=f_tool))
        return (W, ld.wrench_R, ld.wrench_T, ld.internal, ld.residual, ld.grasp_points,
                *taus)

    out = blockwise(block, N, plan.X_RP, plan.V_RP, plan.A_RP, gw, *joints, block=BLOCK)
    W = out[0]
    load = LoadShare(wrench_R=out[1], wrench_T=out[2], internal=out[3], residual=out[4],
                     grasp_points=out[5])
    taus, peaks, over = [], [], []
    for i, (rt, rp) in enumerate(robots):
        m = rp.model
        tau = out[6 + i]
        rt.tau = tau
        taus.append(tau)
        absT = np.abs(tau)
        ratio = absT / m.tau_max                                # 0 where the limit is inf
        worst = ratio.max(axis=1) if m.n else np.zeros(N)
        mask = worst > 1.0
        if np.any(mask):
            plan.set_status(i, Status.TORQUE_LIMIT, mask, value=worst)
        over.append(int(mask.sum()))
        idx = absT.argmax(axis=0) if N else np.zeros(m.n, int)
        peaks.append([JointPeak(rt.name, m.joint_names[j],
                                float(absT[idx[j], j]) if N else 0.0,
                                float(plan.t[idx[j]]) if N else 0.0,
                                float(m.tau_max[j])) for j in range(m.n)])
    result = DynamicsResult(t=np.asarray(plan.t), object_wrench=W, load=load, tau=taus,
                            robot_names=[r.name for r in plan.robots],
                            joint_names=[list(rp.model.joint_names) for rp in wc.robots[:k]],
                            peaks=peaks, limit_samples=over)
    plan.dynamics = result
    return result

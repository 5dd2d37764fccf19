"""The feasibility report of a plan: what is feasible, what is not, when, by how much.

:func:`build_report` returns plain JSON-able data (SI units, radians); rendering in
the file's units is done by :mod:`coopsim.cli.report`.
"""

from __future__ import annotations

import numpy as np

from coopsim.planning.cooperative import constraint_residuals
from coopsim.planning.plan import PHASES, Plan, joint_accel_ratio
from coopsim.status import Status


def _argext(values, fn):
    if len(values) == 0:
        return None, None
    k = int(fn(values))
    return float(values[k]), k


def phase_summary(plan: Plan, i: int, mask) -> dict:
    """Per robot and phase: reachable, smallest joint-limit margin, peak speed against
    its limit, smallest manipulability, worst constraint residual."""
    rt = plan.robots[i]
    m = plan.workcell.robots[i].model
    t = plan.t[mask]
    if not np.any(mask):
        return {}
    q, qd = rt.q[mask], rt.qd[mask]
    margin = np.minimum(q - m.q_min, m.q_max - q)            # (M, n)
    k_s, k_j = np.unravel_index(np.argmin(margin), margin.shape)
    ratio = np.abs(qd) / m.qd_max
    speed = np.abs(qd)
    s_s, s_j = np.unravel_index(np.argmax(ratio if np.any(np.isfinite(m.qd_max)) else speed),
                                ratio.shape)
    w, kw = _argext(rt.manipulability[mask], np.argmin)
    st = rt.status[mask]
    pe, ke = _argext(rt.pos_error[mask], np.argmax)
    re, kr = _argext(rt.rot_error[mask], np.argmax)
    return {
        "reachable": bool(not np.any(st & (Status.UNREACHABLE | Status.ORIENTATION_OUT_OF_REACH))),
        "min_limit_margin": float(margin[k_s, k_j]), "min_limit_margin_joint": int(k_j),
        "min_limit_margin_time": float(t[k_s]),
        "peak_speed": float(speed[s_s, s_j]), "peak_speed_joint": int(s_j),
        "peak_speed_limit": float(m.qd_max[s_j]), "peak_speed_ratio": float(ratio[s_s, s_j]),
        "peak_speed_time": float(t[s_s]),
        "min_manipulability": w, "min_manipulability_time": float(t[kw]),
        "max_pos_error": pe, "max_rot_error": re,
        "max_twist_residual": float(rt.twist_residual[mask].max()),
        "status_bits": int(np.bitwise_or.reduce(st)) if len(st) else 0,
    }


def _worst_joint(plan: Plan, i: int, bit: Status, k: int) -> int | None:
    """The joint (index) with the worst value of ``bit`` at sample ``k`` of robot ``i``:
    furthest beyond its limit (JOINT_LIMIT), with the largest ratio to its speed
    (JOINT_SPEED_LIMIT), acceleration (JOINT_ACCEL_LIMIT) or torque (TORQUE_LIMIT)
    limit, or with the largest jump (DISCONTINUITY); None for the other kinds."""
    rt = plan.robots[i]
    m = plan.workcell.robots[i].model
    if m.n == 0:
        return None
    if bit == Status.JOINT_LIMIT:
        v = np.maximum(m.q_min - rt.q[k], rt.q[k] - m.q_max)
    elif bit == Status.JOINT_SPEED_LIMIT:
        v = np.abs(rt.qd[k]) / m.qd_max
    elif bit == Status.JOINT_ACCEL_LIMIT:
        lo = max(k - 1, 0)
        v = joint_accel_ratio(plan.t[lo:k + 1], rt.qd[lo:k + 1], rt.qdd[lo:k + 1],
                              m.qdd_max)[-1]
    elif bit == Status.TORQUE_LIMIT and rt.tau is not None:
        v = np.abs(np.asarray(rt.tau)[k]) / m.tau_max
    elif bit == Status.DISCONTINUITY and k > 0:
        # the step not explained by the joint rates (as the planner measures the jump)
        dt = plan.t[k] - plan.t[k - 1]
        v = np.abs(rt.q[k] - rt.q[k - 1] - dt * (rt.qd[k] + rt.qd[k - 1]) / 2)
    else:
        return None
    return int(np.argmax(np.nan_to_num(v, nan=-np.inf)))


def _between_hits(plan: Plan, robot: str) -> list:
    """The collisions the interference check found between samples that involve
    ``robot`` (one of its links is in the hit's pair, named ``<robot>.<link>``)."""
    inter = getattr(plan, "interference", None)
    return [ev for ev in (getattr(inter, "between", None) or ())
            if any(str(p).split(".", 1)[0] == robot for p in ev.pair)]


def violations(plan: Plan) -> list[dict]:
    """The first occurrence and the worst value of each status kind per robot.

    Each entry: ``robot``, ``status`` (the bit's name), ``count`` (samples),
    ``first_time`` (s; for COLLISION a hit between samples when it is earlier, then
    ``first_between_samples`` is True), ``first_phase``, ``worst_value`` (SI: m, rad, a ratio or a
    manipulability, see :data:`coopsim.status.STATUS_VALUE_UNITS`),
    ``worst_time`` (s), and for joint kinds ``worst_joint`` / ``worst_joint_name``: the
    joint with the worst value at the worst sample (else None).
    """
    out = []
    for i, rt in enumerate(plan.robots):
        names = plan.workcell.robots[i].model.joint_names
        for bit in Status:
            mask = (rt.status & int(bit)) != 0
            if not np.any(mask):
                continue
            k_first = int(np.argmax(mask))
            vals = rt.values.get(bit)
            worst, k_worst = None, None
            if vals is not None:
                v = np.where(mask, vals, np.nan)
                if np.any(np.isfinite(v)):
                    # NEAR_SINGULAR: worst is the smallest manipulability
                    k_worst = int(np.nanargmin(v) if bit == Status.NEAR_SINGULAR else
                                  np.nanargmax(v))
                    worst = float(v[k_worst])
            j = None if k_worst is None else _worst_joint(plan, i, bit, k_worst)
            t_first, between = float(plan.t[k_first]), False
            if bit == Status.COLLISION:
                # a collision found between samples k and k + 1 marks sample k + 1; its
                # own (interpolated) time is the first one when it is earlier
                for ev in _between_hits(plan, rt.name):
                    if ev.time < t_first:
                        t_first, k_first, between = float(ev.time), int(ev.sample), True
            out.append({"robot": rt.name, "status": bit.name, "count": int(mask.sum()),
                        "first_time": t_first, "first_between_samples": between,
                        "first_phase": PHASES[plan.phase[k_first]],
                        "worst_value": worst,
                        "worst_time": None if k_worst is None else float(plan.t[k_worst]),
                        "worst_joint": j,
                        "worst_joint_name": None if j is None else names[j]})
    out.sort(key=lambda v: v["first_time"])
    return out


#: The summary entries of the interference and dynamics results kept in the report; the
#: per-sample arrays (``t``, ``min_distance``, ``pair``, ``per_robot_min``,
#: ``in_collision``, ``collision_links``, ...) are left out: they would make plan.json
#: grow with the rate (they are in the results themselves, and joints.npz has the plan).
SUMMARY_KEYS = {
    "interference": ("length_unit", "clearance", "margin", "collision_free", "min_clearance",
                     "first_collision", "robot_names", "link_names", "collision_samples",
                     "continuous", "between_samples"),
    "dynamics": ("object", "robots"),
}


def summary_only(d: dict, kind: str) -> dict:
    """The entries of ``d`` (a result's ``to_dict()``) named in ``SUMMARY_KEYS[kind]``."""
    return {k: d[k] for k in SUMMARY_KEYS[kind] if k in d}


def _plain(v):
    """Plain Python values (floats, lists, dicts) of a report entry."""
    if isinstance(v, dict):
        return {k: _plain(x) for k, x in v.items()}
    if isinstance(v, (list, tuple)):
        return [_plain(x) for x in v]
    if isinstance(v, (np.floating, np.integer)):
        return v.item()
    return v


def build_report(plan: Plan, task=None) -> dict:
    """The report as plain data (SI units: m, rad, s, kg, N, N m).

    The interference and dynamics blocks keep only their summary values
    (:func:`summary_only`): per-sample arrays would make ``plan.json`` grow with the rate.
    """
    wc = plan.workcell
    robots = []
    worst_pos, worst_rot = 0.0, 0.0
    for i, rt in enumerate(plan.robots):
        phases = {}
        for code in np.unique(plan.phase):
            phases[PHASES[code]] = phase_summary(plan, i, plan.phase == code)
        g = rt.grasped
        if np.any(g):
            # conditions (2) and (3) on the achieved poses while the object is held
            X_PT = wc.robots[i].X_PT
            pos, rot = constraint_residuals(wc.robots[i].X_RB, plan.X_RP[g], X_PT, rt.X_BT[g])
            worst_pos = max(worst_pos, float(pos.max()))
            worst_rot = max(worst_rot, float(rot.max()))
        robots.append({"name": rt.name, "model": wc.robots[i].model.name, "phases": phases,
                       "status_bits": int(np.bitwise_or.reduce(rt.status))})
    rep = {
        "task": plan.task_name, "feasible": plan.feasible, "n_samples": int(plan.n_samples),
        "leader": None if task is None else task.leader,
        "duration": float(plan.t[-1]) if plan.n_samples else 0.0,
        "rate": float(1.0 / (plan.t[1] - plan.t[0])) if plan.n_samples > 1 else None,
        "phases": [{"phase": k, "start": a, "end": b} for k, a, b in plan.phase_spans],
        "robots": robots, "violations": violations(plan),
        "constraint_residual": {"position": worst_pos, "rotation": worst_rot},
    }
    if getattr(plan, "time_scaling", None):
        rep["time_scaling"] = [_plain(e) for e in plan.time_scaling]
    if plan.interference is not None and hasattr(plan.interference, "to_dict"):
        # the summary alone: converting the per-sample arrays to lists only to drop them
        # cost a tenth of a whole plan's time
        d = (plan.interference.summary_dict() if hasattr(plan.interference, "summary_dict")
             else plan.interference.to_dict())
        rep["interference"] = summary_only(d, "interference")
    if plan.dynamics is not None and hasattr(plan.dynamics, "to_dict"):
        d = plan.dynamics.to_dict()
        rep["dynamics"] = summary_only(d, "dynamics")
    return rep

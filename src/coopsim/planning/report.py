"""The feasibility report of a plan: what is feasible, what is not, when, by how much.

:func:`build_report` returns plain JSON-able data (SI units, radians); rendering in
the file's units is done by :mod:`coopsim.cli.report`.
"""

from __future__ import annotations

import ctypes

import numpy as np

from coopsim import _native
from coopsim.planning.cooperative import constraint_residuals
from coopsim.planning.plan import PHASES, Plan, joint_accel_ratio
from coopsim.status import Status

_I64, _I32, _P = ctypes.c_int64, ctypes.c_int32, _native.PTR
#: N, n, n_codes, phase (int8), q, qd, q_min, q_max, qd_max, use_ratio, w, pos_err,
#: rot_err, twist_residual, status (uint16), count, vals, idx, bits (see _native/plan_pass.c)
_PHASE_SUMMARY = [_I64, _I32, _I32, _P, _P, _P, _P, _P, _P, _I32, _P, _P, _P, _P, _P, _P,
                  _P, _P, _P]
#: N, X_RB, X_PT, X_RP, X_BT, grasped (uint8), out (3,)
_CONSTRAINT_MAX = [_I64, _P, _P, _P, _P, _P, _P]


def _argext(values, fn):
    if len(values) == 0:
        return None, None
    k = int(fn(values))
    return float(values[k]), k


def _reachable(bits: int) -> bool:
    """A phase's status bits (ORed over its samples) hold no unreachable pose."""
    return not bits & (Status.UNREACHABLE | Status.ORIENTATION_OUT_OF_REACH)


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
    bits = int(np.bitwise_or.reduce(st)) if len(st) else 0
    pe, ke = _argext(rt.pos_error[mask], np.argmax)
    re, kr = _argext(rt.rot_error[mask], np.argmax)
    return {
        "reachable": _reachable(bits),
        "min_limit_margin": float(margin[k_s, k_j]), "min_limit_margin_joint": int(k_j),
        "min_limit_margin_time": float(t[k_s]),
        "peak_speed": float(speed[s_s, s_j]), "peak_speed_joint": int(s_j),
        "peak_speed_limit": float(m.qd_max[s_j]), "peak_speed_ratio": float(ratio[s_s, s_j]),
        "peak_speed_time": float(t[s_s]),
        "min_manipulability": w, "min_manipulability_time": float(t[kw]),
        "max_pos_error": pe, "max_rot_error": re,
        "max_twist_residual": float(rt.twist_residual[mask].max()),
        "status_bits": bits,
    }


def _f64(a, shape) -> bool:
    return isinstance(a, np.ndarray) and a.dtype == np.float64 and a.shape == shape and \
        a.flags.c_contiguous


def phase_summaries(plan: Plan, i: int) -> dict:
    """:func:`phase_summary` of robot ``i`` for every phase in the plan, by name, in the
    order of the phase codes: one compiled pass over the samples
    (``coopsim_phase_summary``, which picks the same values as numpy's reductions: equal
    bit for bit), or :func:`phase_summary` per phase (the numpy twin)."""
    rt = plan.robots[i]
    m = plan.workcell.robots[i].model
    fn = _native.kernel("coopsim_phase_summary", _PHASE_SUMMARY)
    phase = plan.phase
    N, n = len(plan.t), m.n
    lim = [np.asarray(v) for v in (m.q_min, m.q_max, m.qd_max)]
    if fn is None or n < 1 or not (
            isinstance(phase, np.ndarray) and phase.dtype == np.int8 and phase.shape == (N,)
            and phase.flags.c_contiguous and _f64(rt.q, (N, n)) and _f64(rt.qd, (N, n))
            and all(_f64(v, (n,)) for v in lim)
            and all(_f64(getattr(rt, k), (N,)) for k in (
                "manipulability", "pos_error", "rot_error", "twist_residual"))
            and isinstance(rt.status, np.ndarray) and rt.status.dtype == np.uint16
            and rt.status.shape == (N,) and rt.status.flags.c_contiguous):
        return _phase_summaries_numpy(plan, i)
    K = len(PHASES)
    count, bits = np.zeros(K, np.int64), np.zeros(K, np.int64)
    vals, idx = np.zeros((K, 6)), np.zeros((K, 5), np.int64)
    use_ratio = bool(np.any(np.isfinite(m.qd_max)))
    P = _native.ptr
    err = fn(N, n, K, P(phase), P(rt.q), P(rt.qd), P(lim[0]), P(lim[1]), P(lim[2]),
             int(use_ratio), P(rt.manipulability), P(rt.pos_error), P(rt.rot_error),
             P(rt.twist_residual), P(rt.status), P(count), P(vals), P(idx), P(bits))
    if err != 0:            # a phase code outside PHASES: the twin (and its errors)
        return _phase_summaries_numpy(plan, i)
    t = plan.t
    out = {}
    for c in np.flatnonzero(count):
        v, (k_m, j_m, k_s, j_s, k_w) = vals[c], idx[c]
        st = int(bits[c])
        speed = abs(rt.qd[k_s, j_s])
        out[PHASES[c]] = {
            "reachable": _reachable(st),
            "min_limit_margin": float(v[0]), "min_limit_margin_joint": int(j_m),
            "min_limit_margin_time": float(t[k_m]),
            "peak_speed": float(speed), "peak_speed_joint": int(j_s),
            "peak_speed_limit": float(m.qd_max[j_s]),
            "peak_speed_ratio": float(speed / m.qd_max[j_s]),
            "peak_speed_time": float(t[k_s]),
            "min_manipulability": float(v[2]), "min_manipulability_time": float(t[k_w]),
            "max_pos_error": float(v[3]), "max_rot_error": float(v[4]),
            "max_twist_residual": float(v[5]),
            "status_bits": st,
        }
    return out


def _phase_summaries_numpy(plan: Plan, i: int) -> dict:
    return {PHASES[code]: phase_summary(plan, i, plan.phase == code)
            for code in np.unique(plan.phase)}


def worst_constraint_residuals(plan: Plan, i: int) -> tuple[float, float] | None:
    """The largest residuals of conditions (2) and (3) (position m, rotation rad) of robot
    ``i``'s achieved tool poses over the samples where it holds the object, or None
    where it never does: compiled (``coopsim_constraint_max``, equal to round-off: its
    sums of products run in another order than numpy's matmul) with
    :func:`~coopsim.planning.cooperative.constraint_residuals` as its numpy twin."""
    rt = plan.robots[i]
    g = np.asarray(rt.grasped)
    if not np.any(g):
        return None
    rp = plan.workcell.robots[i]
    fn = _native.kernel("coopsim_constraint_max", _CONSTRAINT_MAX)
    N = len(g)
    X_RB, X_PT = (np.ascontiguousarray(X, dtype=np.float64) for X in (rp.X_RB, rp.X_PT))
    if fn is not None and g.dtype == np.bool_ and g.shape == (N,) and g.flags.c_contiguous \
            and _f64(plan.X_RP, (N, 4, 4)) and _f64(rt.X_BT, (N, 4, 4)) \
            and X_RB.shape == X_PT.shape == (4, 4):
        out = np.zeros(3)
        P = _native.ptr
        fn(N, P(X_RB), P(X_PT), P(plan.X_RP), P(rt.X_BT), P(g), P(out))
        return float(out[0]), float(out[1])
    pos, rot = constraint_residuals(rp.X_RB, plan.X_RP[g], rp.X_PT, rt.X_BT[g])
    return float(pos.max()), float(rot.max())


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
        set_bits = int(np.bitwise_or.reduce(rt.status)) if len(rt.status) else 0
        for bit in Status:
            if not set_bits & int(bit):     # (no pass over the samples for it)
                continue
            mask = (rt.status & int(bit)) != 0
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


def report_parts_of(plan: Plan, i: int) -> tuple:
    """Robot ``i``'s part of :func:`report_parts`."""
    return phase_summaries(plan, i), worst_constraint_residuals(plan, i)


def report_parts(plan: Plan) -> list:
    """Per robot its phase summaries and its worst constraint residuals: the passes over
    the samples of :func:`build_report`, which may run before the last stage has set its
    status bits (:func:`coopsim.pipeline.plan_task` computes them while its dynamics
    stage finishes on another thread): ``build_report(plan, task, parts)`` then takes
    each phase's status bits again from the plan."""
    # conditions (2) and (3) on the achieved poses while the object is held (the two
    # passes on two threads were no faster: they wait for memory, measured)
    return [report_parts_of(plan, i) for i in range(len(plan.robots))]


def _phase_bits(plan: Plan, i: int) -> dict:
    """Robot ``i``'s status bits ORed over each phase's samples, by phase name."""
    st, phase = np.asarray(plan.robots[i].status), np.asarray(plan.phase)
    if not len(st):
        return {}
    starts = np.r_[0, np.flatnonzero(np.diff(phase)) + 1]   # runs of one phase code
    runs = np.bitwise_or.reduceat(st, starts)
    out: dict = {}
    for code, bits in zip(phase[starts].tolist(), runs.tolist()):
        name = PHASES[code]
        out[name] = out.get(name, 0) | int(bits)
    return out


def build_report(plan: Plan, task=None, parts: list | None = None) -> dict:
    """The report as plain data (SI units: m, rad, s, kg, N, N m).

    The interference and dynamics blocks keep only their summary values
    (:func:`summary_only`): per-sample arrays would make ``plan.json`` grow with the rate.
    ``parts``: :func:`report_parts` of this plan computed earlier (their status bits are
    taken again from the plan: the same report).
    """
    wc = plan.workcell
    robots = []
    worst_pos, worst_rot = 0.0, 0.0
    for i, rt in enumerate(plan.robots):
        if parts is None:
            phases, res = report_parts_of(plan, i)
        else:
            phases, res = parts[i]
            for name, bits in _phase_bits(plan, i).items():
                ph = phases[name]
                ph["status_bits"] = bits
                ph["reachable"] = _reachable(bits)
        if res is not None:
            worst_pos = max(worst_pos, res[0])
            worst_rot = max(worst_rot, res[1])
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

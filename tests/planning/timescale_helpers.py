"""Independent checks of a timed plan: limits from finite differences of the sampled
joint positions and torques from inverse dynamics on those differences."""

import copy

import numpy as np

from coopsim.dynamics.evaluate import evaluate_dynamics
from coopsim.spatial import matrices_from_axis_angle  # noqa: F401  (kept for callers)


def fd_rates(q, dt):
    """Central first and second differences of ``q`` ``(N, n)``; ends one-sided."""
    qd = np.gradient(q, dt, axis=0)
    qdd = np.zeros_like(q)
    qdd[1:-1] = (q[2:] - 2 * q[1:-1] + q[:-2]) / dt ** 2
    return qd, qdd


def _log_vee(R):
    """Rotation vectors of rotation matrices ``(N, 3, 3)``."""
    from scipy.spatial.transform import Rotation
    return Rotation.from_matrix(R).as_rotvec()


def fd_object_motion(X, dt):
    """Object twists and accelerations from differences of its poses ``(N, 4, 4)``:
    velocity of the origin, angular velocity from the relative rotation of neighbours."""
    p = X[:, :3, 3]
    v = np.gradient(p, dt, axis=0)
    a = np.zeros_like(p)
    a[1:-1] = (p[2:] - 2 * p[1:-1] + p[:-2]) / dt ** 2
    R = X[:, :3, :3]
    w = np.zeros_like(p)
    # omega at k from R_{k+1} R_{k-1}^T (spatial angular velocity)
    w[1:-1] = _log_vee(R[2:] @ np.swapaxes(R[:-2], 1, 2)) / (2 * dt)
    w[0], w[-1] = w[1], w[-2]
    al = np.gradient(w, dt, axis=0)
    return np.concatenate([v, w], axis=1), np.concatenate([a, al], axis=1)


def fd_torques(plan):
    """Every robot's torques from inverse dynamics on the finite-difference joint rates
    and object motion of ``plan`` (the planner's own rates are not used)."""
    dt = float(plan.t[1] - plan.t[0])
    p = copy.copy(plan)
    p.robots = [copy.copy(r) for r in plan.robots]
    for r in p.robots:
        r.qd, r.qdd = fd_rates(r.q, dt)
        r.status = r.status.copy()
        r.values = dict(r.values)
    p.V_RP, p.A_RP = fd_object_motion(np.asarray(plan.X_RP), dt)
    res = evaluate_dynamics(p)
    return res.tau


def fd_peak_ratios(plan, speed_fraction=1.0, torque_fraction=1.0):
    """Per robot: the largest |qd|/qd_max, |qdd|/qdd_max, |tau|/tau_max over the plan
    from finite differences (0 where no limit)."""
    dt = float(plan.t[1] - plan.t[0])
    taus = fd_torques(plan)
    out = []
    for rt, rp, tau in zip(plan.robots, plan.workcell.robots, taus):
        m = rp.model
        qd, qdd = fd_rates(rt.q, dt)
        r = []
        for val, lim in ((qd, m.qd_max * speed_fraction), (qdd, m.qdd_max),
                         (tau, m.tau_max * torque_fraction)):
            fin = np.isfinite(lim)
            r.append(float((np.abs(val[:, fin]) / lim[fin]).max()) if np.any(fin) else 0.0)
        out.append(r)
    return np.array(out)


def scaled_text(txt: str, method: str) -> str:
    """A shipped example's task text with every hand timing replaced by
    ``time_scaling: method`` (release dwells kept)."""
    import re
    head, phases = txt.split("\nphases:\n")
    phases = re.sub(r"\n {10}(duration|timing): [^\n]*", "", phases)
    phases = re.sub(r"(\n {6})duration: [^\n#]*", rf"\1time_scaling: {method}", phases)
    phases = re.sub(r"(\n {6})approach_duration: [^\n#]*",
                    rf"\1approach_time_scaling: {method}", phases)

    def brace(m):
        body = re.sub(r"duration: [^,}]*", f"time_scaling: {method}", m.group(2))
        return f"- {m.group(1)}: {{{body}}}"
    phases = re.sub(r"- (home|retreat|return): \{([^}]*)\}", brace, phases)
    phases = re.sub(r"(\n?  - cooperation:\n)", rf"\1      time_scaling: {method}\n", phases)
    return head + "\nphases:\n" + phases

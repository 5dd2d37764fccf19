"""The whole cooperation pipeline side by side (issue 8), the paper's Example 1.

The cooperation phase of ``examples/paper_example1.yaml`` (lift the bar 17 cm, turn it
90 degrees about x; 10 s) at 1 kHz and 10 kHz, computed three ways:

(a) coopsim, batched over samples: object path (equations (7), (8)) -> tool poses and
    twists (equations (1), (4), (5)) -> closed-form IK on one branch -> FK + Jacobian ->
    joint rates ``J^+ V`` (and accelerations) -> the plan assembled as the planner does it
    (rates and object motion known; tool poses by FK, pose errors) -> interference
    distances;
(b) roboticstoolbox-python as a user would assemble it: ``ctraj`` (with the same
    trapezoidal ``S(t)``: rtb's ``trapezoidal`` at peak speed K) for the object path, the
    constraint ``X_BT = inv(X_RB) X_RP X_PT`` in numpy, ``ikine_LM`` with the 5-DOF mask per
    sample warm-started from the previous sample, ``ets().jacob0`` + least squares for the
    rates. Per-sample steps run on a contiguous block of samples (they take milliseconds
    each) and are reported per sample;
(c) a pinocchio per-sample loop for FK + Jacobian (``computeJointJacobians``,
    ``updateFramePlacement``, ``getFrameJacobian``), IK by coopsim.

All three must give the same joint trajectories (and rates): the largest differences
are reported. Then scaling of (a): time and peak memory (tracemalloc, which numpy
reports its buffers to) as samples grow 1k -> 1M and as robots grow 2 -> 16 around one
object.

Run alone: ``python benchmarks/bench_pipeline.py [--quick]``.

``--anchors [--rounds R] [--rate HZ]``: issue 15's comparisons with the anchor tools'
fastest paths, interleaved rounds in one process: the cooperation phase against
roboticstoolbox's C++ ``ETS.ik_LM`` + ``ETS.jacob0`` (warm-started per sample), and the
whole ``plan_task`` against pinocchio's FK + Jacobian + RNEA per-sample loop on the
plan's own trajectories (:func:`anchors`; also part of :func:`run`).

``--plan-task [--runs R] [--sizes 10000,100000,1000000]``: the whole ``plan_task`` of
Example 1 (all phases, interference and dynamics on, as ``coopsim run``), its rate set
so the plan has 10k, 100k and 995k samples, each run in a fresh process: time per sample
and peak RSS growth per sample (``ru_maxrss`` after the run minus before it, in a
process already warmed up on a small plan).

``--assembly [--runs R] [--rate HZ]``: where the whole ``plan_task`` of Example 1 spends
its time outside the phases' own work: the plan's assembly (the phases' arrays copied
into the plan's, the tool poses and their errors, the kinematic status bits) and the
report, per part, wall and CPU time, R repeats in one process after a warm-up
(:func:`assembly_parts`).
"""

from __future__ import annotations

import sys
import time
import tracemalloc
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))

from _harness import (Row, Section, median_time, optional_import, pending,  # noqa: E402
                      skipped)
from bench_kinematics import RTB_MASK_5DOF, RTB_TOL, pin_model, rtb_robot  # noqa: E402

from coopsim.robots import forward_kinematics, load_model  # noqa: E402
from coopsim.planning.assemble import robot_trajectory  # noqa: E402
from coopsim.planning.cooperative import tool_motion_in_base  # noqa: E402
from coopsim.planning.plan import PHASE_CODE, Plan  # noqa: E402
from coopsim.planning.planner import _unwrap_to_seed, joint_rates  # noqa: E402
from coopsim.robots.ik_rhino import forced_branches  # noqa: E402
from coopsim.robots.rates import path_rates  # noqa: E402
from coopsim.robots.kinematics import fk_jacobian  # noqa: E402
from coopsim.spatial import for_each_block, invert_transforms  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
EXAMPLE1 = ROOT / "examples" / "paper_example1.yaml"
GROUP = "pipeline"
A, B, C = "coopsim (a)", "rtb (b)", "pinocchio loop (c)"
STEPS_FK_J = "FK + Jacobian"
SAME_AS_B = "path + poses + IK + rates"
STEPS_AS_B = ("object path (eqs 7, 8)", "tool poses + twists (eqs 1, 4, 5)",
              "IK (closed form, one branch)", STEPS_FK_J, "joint rates (least squares)")


def _wrap(a):
    return (np.asarray(a) + np.pi) % (2 * np.pi) - np.pi


# --- the pieces coopsim's planner is made of ------------------------------------------

def _api():
    """coopsim's planning API, or the name of the first missing piece."""
    need = {"coopsim.planning.planner": ["plan_task"],
            "coopsim.fileio.task_file": ["load_task"],
            "coopsim.planning.cooperative": ["tool_motion_from_object", "twists_in_base"],
            "coopsim.robots.ik": ["inverse_kinematics"],
            "coopsim.trajectory.path": ["CartesianPath", "ViaPoint"],
            "coopsim.trajectory.timelaw": ["Timing"],
            "coopsim.interference.check": ["check_interference"],
            "coopsim.planning.assemble": ["plan_from_joint_motion"]}
    api = {}
    for mod, names in need.items():
        m = optional_import(mod)
        for name in names:
            if m is None or not hasattr(m, name):
                return None, f"{mod}.{name}"
            api[name] = getattr(m, name)
    return api, None


def object_path_from_phase(api, X_start, phase):
    """The cooperation phase's object path, built as the planner builds it."""
    Timing, ViaPoint = api["Timing"], api["ViaPoint"]
    vias = [ViaPoint(v.X, timing=None if v.timing is None else
                     Timing(v.timing.T1, v.timing.T2, v.timing.Tf),
                     v_max=v.v_max, a_max=v.a_max, w_max=v.w_max, alpha_max=v.alpha_max,
                     name=v.name) for v in phase.vias]
    return api["CartesianPath"](X_start, vias, mode=phase.mode, rotation=phase.rotation,
                                convention=phase.convention)


def example1_setup(api):
    """Workcell, cooperation path and the joint configuration at its start.

    The start configurations come from planning the whole task once at its own rate
    (100 Hz), without interference and dynamics.
    """
    task = api["load_task"](EXAMPLE1)
    plan = api["plan_task"](task, interference=False, dynamics=False)
    from coopsim.planning.plan import PHASE_CODE
    # the planner's cooperation samples start one step into the path: its start state is
    # the sample before (grasp reached, object at rest)
    k0 = int(np.argmax(plan.phase == PHASE_CODE["cooperation"])) - 1
    q0 = [r.q[k0].copy() for r in plan.robots]
    phase = next(ph for ph in task.phases if ph.kind == "cooperation")
    path = object_path_from_phase(api, plan.X_RP[k0], phase)
    return task, task.workcell, path, q0


#: Spacing (m) of neighbouring robots along each side of the plate in the robot-scaling
#: runs: the Rhino XR-3's arms (about 0.47 m reach) then work side by side without
#: touching, as a real cell would be laid out.
ROW_SPACING = 0.40


def row_setup(api, n_robots: int, spacing=ROW_SPACING, base_offset=0.44,
              grasp_offset=0.10, height=0.12, lift=0.17):
    """``n_robots`` Rhino arms along both long sides of a plate they lift by ``lift`` in 3 s.

    Half the robots stand on each side, ``spacing`` apart, ``base_offset`` from the
    plate's centre line, each facing it (q1 near 0), tool pointing horizontally toward
    the plate and grasping its edge at ``grasp_offset`` (tool x axis down, as in
    Example 1). The plate grows with the number of robots, so each robot has the same
    neighbours' clearance whatever their number: the cost of a plan should grow
    linearly with the robots (with the same small plate for all, every pair of arms
    would meet and the close pairs would grow quadratically).
    """
    from coopsim.planning.workcell import ObjectSpec, RobotPlacement, Workcell
    model = load_model("rhino_xr3")
    centre = np.array([0.0, 0.0, height])
    per_side = [(n_robots + 1) // 2, n_robots // 2]
    robots = []
    for side, count in zip((1.0, -1.0), per_side):
        for k in range(count):
            x = (k - (count - 1) / 2.0) * spacing
            u = np.array([0.0, side, 0.0])                   # centre line -> robot
            X_RB = np.eye(4)
            X_RB[:3, 0] = -u                                 # base x toward the plate
            X_RB[:3, 1] = np.cross([0.0, 0.0, 1.0], -u)
            X_RB[:3, 3] = centre + [x, 0.0, 0.0] + base_offset * u - [0, 0, height - 0.02]
            X_PT = np.eye(4)
            z_t, x_t = -u, np.array([0.0, 0.0, -1.0])
            X_PT[:3, 0], X_PT[:3, 1], X_PT[:3, 2] = x_t, np.cross(z_t, x_t), z_t
            X_PT[:3, 3] = [x, side * grasp_offset, 0.0]
            q_home = np.array([0.0, -1.0, 1.0, 0.0, 0.0])
            robots.append(RobotPlacement(f"robot{len(robots) + 1}", model, X_RB, X_PT,
                                         q_home, q_home.copy()))
    X0 = np.eye(4)
    X0[:3, 3] = centre
    length = max(per_side[0] - 1, 0) * spacing + 0.2
    obj = ObjectSpec("plate", 1.0 * n_robots, np.eye(3) * 1e-3, "plate",
                     np.array([length, 2 * (grasp_offset - 0.02), 0.03]), X0)
    wc = Workcell(f"{n_robots} robots along a plate", robots, obj)
    X1 = X0.copy()
    X1[2, 3] += lift
    path = api["CartesianPath"](X0, [api["ViaPoint"](X1, timing=api["Timing"](0.75, 2.25, 3.0))])
    return wc, path, [r.q_home for r in robots]


def choose_branch(api, model, X_BT0, seed):
    """The closed-form branch whose solution at the path's first pose is nearest ``seed``
    among the valid ones (as the planner does), or None for a numerical-IK model."""
    ik = api["inverse_kinematics"]
    best = None
    for b in range(4):
        r = ik(model, X_BT0[None], seed=seed, branch=b)
        if r.method != "closed_form":
            return None
        cost = (not bool(r.ok[0]), float(np.sum(_wrap(r.q[0] - seed) ** 2)))
        if best is None or cost < best[0]:
            best = (cost, b)
    return best[1]


def coopsim_pipeline(api, wc, path, t, q0, branches=None, interference=True, timer=None,
                     fk_step=True):
    """(a): the cooperation phase for all robots; returns per-robot ``(q, qd)`` and the plan.

    ``timer(step_name, seconds)`` is called after each step when given. ``fk_step``: also
    the FK + Jacobian step alone (for the pinocchio row of the steps table; the planner
    does not run it, its rates pass computes both again), False for the anchor timing.
    """
    tick = time.perf_counter

    def lap(name, t0):
        if timer is not None:
            timer(name, tick() - t0)
        return tick()

    t0 = tick()
    s = path.evaluate(t)
    t0 = lap("object path (eqs 7, 8)", t0)
    targets, accels = [], []
    for rp in wc.robots:
        # equations (1), (4)-(6) in one pass, as the planner computes a held tool's
        X_BT, V_B, A_B = tool_motion_in_base(rp.X_RB, s.X, s.V, s.A, rp.X_PT)
        targets.append((X_BT, V_B))
        accels.append(A_B)
    t0 = lap("tool poses + twists (eqs 1, 4, 5)", t0)
    if branches is None:
        branches = [choose_branch(api, rp.model, X[0], q) for rp, (X, _), q
                    in zip(wc.robots, targets, q0)]
    qs, oks = [], []
    for rp, (X_BT, _), q, b in zip(wc.robots, targets, q0, branches):
        # as the planner's _ik_path continues a path on its branch: the closed form on
        # that branch without its own FK check (the rates pass below computes the
        # achieved poses and their errors), the joints made continuous from the seed
        res = forced_branches(rp.model, X_BT, q, b, check=False) if b is not None else None
        if res is None:
            kw = {} if b is None else {"branch": b}
            res = api["inverse_kinematics"](rp.model, X_BT, seed=q, validate=False, **kw)
        qs.append(_unwrap_to_seed(res.q, q, rp.model, shift=False))
        oks.append(res.reachable)
    t0 = lap("IK (closed form, one branch)", t0)
    if fk_step:
        for rp, q in zip(wc.robots, qs):
            m = rp.model
            fk_jacobian(q, X_tool=m.X_tool, **m.dh_args())
        t0 = lap(STEPS_FK_J, t0)
    # the rates (and accelerations) as the planner computes them (planner.
    # _cartesian_seg_base): path_rates' one compiled pass (FK, Jacobian, least squares,
    # dJ/dt qd, and the achieved tool poses from its chain walk) in blocks on both cores,
    # and their pose errors against the targets a tile at a time. Its own FK + Jacobian,
    # so with fk_step the step above is counted twice in the total (it is timed alone for
    # the pinocchio comparison)
    rates = []
    for rp, q, (X_BT, V), A in zip(wc.robots, qs, targets, accels):
        m = rp.model
        N, n = q.shape
        w, qd, resid, qdd = np.empty(N), np.empty((N, n)), np.empty(N), np.empty((N, n))
        X_ach, pos, rot = np.empty((N, 4, 4)), np.empty(N), np.empty(N)
        unreach = np.zeros(N, bool)
        X_tgt = np.ascontiguousarray(X_BT, dtype=float)

        def block(sl, q=q, V=V, A=A, m=m, w=w, qd=qd, resid=resid, qdd=qdd, X_ach=X_ach,
                  pos=pos, rot=rot, unreach=unreach, X_tgt=X_tgt):
            path_rates(q[sl], V[sl], A[sl], unreach[sl], 0.0, 0.0, X_tool=m.X_tool,
                       **m.dh_args(), out=(w[sl], qd[sl], resid[sl], qdd[sl]),
                       X_out=X_ach[sl], errors=(X_tgt[sl], pos[sl], rot[sl]))
        for_each_block(block, N)
        rates.append((w, qd, resid, qdd, X_ach, pos, rot))
    qds = [r[1] for r in rates]
    t0 = lap("joint rates (least squares)", t0)
    plan = None
    if interference:
        # the plan as the planner assembles it: the joint rates, the achieved tool poses
        # and their errors and the object's motion known
        N = len(t)
        trajs = [robot_trajectory(wc, i, t, q, qd, qdd, X_BT_target=X_BT, V_BT_target=V,
                                  grasped=np.ones(N, bool), manipulability_=w, X_BT=X_ach,
                                  pose_errors=(pos, rot))
                 for i, (q, (w, qd, _, qdd, X_ach, pos, rot), (X_BT, V))
                 in enumerate(zip(qs, rates, targets))]
        plan = Plan(t=t, phase=np.full(N, PHASE_CODE["cooperation"], np.int8), X_RP=s.X,
                    V_RP=s.V, A_RP=s.A, robots=trajs, workcell=wc)
        t0 = lap("plan assembly", t0)
        api["check_interference"](plan)
        lap("interference distances", t0)
    return qs, qds, targets, plan, branches, oks


# --- (b) roboticstoolbox -------------------------------------------------------------

def rtb_object_path(rtb, path, t):
    """Object poses ``(N, 4, 4)`` with ``ctraj`` per segment, S(t) from ``trapezoidal``."""
    from spatialmath import SE3
    out = np.empty((len(t), 4, 4))
    frames = [path.X_start] + [v.X for v in path.vias]
    t_start = 0.0
    for k, tim in enumerate(path.timings):
        last = k == len(path.timings) - 1
        sel = (t >= t_start) & ((t <= t_start + tim.Tf) if last else (t < t_start + tim.Tf))
        tau = t[sel] - t_start
        K = 2.0 / (tim.Tf + tim.T2 - tim.T1)   # peak speed of S(t), equation (8)
        # trapezoidal() takes the motion's duration from max(t): append the segment's
        # end time so that a grid stopping short of it is still timed over Tf.
        s = rtb.trapezoidal(0.0, 1.0, np.append(tau, tim.Tf), V=K).q[:-1]
        traj = rtb.ctraj(SE3(frames[k], check=False), SE3(frames[k + 1], check=False),
                         s=s)
        out[sel] = np.asarray(traj.A).reshape(-1, 4, 4)
        t_start += tim.Tf
    return out


def rtb_block(robot, X_BT, V_B, q_seed):
    """``ikine_LM`` warm-started sample to sample + ``jacob0`` rates on a block of poses."""
    from spatialmath import SE3
    ets = robot.ets()
    q = np.empty((len(X_BT), len(q_seed)))
    qd = np.empty_like(q)
    ok = np.empty(len(X_BT), dtype=bool)
    prev = np.asarray(q_seed, dtype=float)
    for k in range(len(X_BT)):
        sol = robot.ikine_LM(SE3(X_BT[k], check=False), q0=prev, mask=RTB_MASK_5DOF,
                             tol=RTB_TOL)
        q[k], ok[k] = sol.q, sol.success
        prev = sol.q
        J = ets.jacob0(sol.q)
        qd[k] = np.linalg.lstsq(J, V_B[k], rcond=None)[0]
    return q, qd, ok


# --- (c) pinocchio ----------------------------------------------------------------------

def pin_fk_jacobian_loop(pin, pm, fid, q):
    """Tool poses ``(N, 4, 4)`` and Jacobians ``(N, 6, n)`` by a per-sample loop."""
    data = pm.createData()
    X = np.empty((len(q), 4, 4))
    J = np.empty((len(q), 6, pm.nv))
    rf = pin.LOCAL_WORLD_ALIGNED
    for k in range(len(q)):
        pin.computeJointJacobians(pm, data, q[k])
        X[k] = pin.updateFramePlacement(pm, data, fid).homogeneous
        J[k] = pin.getFrameJacobian(pm, data, fid, rf)
    return X, J


# --- the benchmark --------------------------------------------------------------------

def _steps_rows(case_prefix, tool, n, step_times, n_robots):
    rows = []
    total = 0.0
    for name, sec in step_times.items():
        total += sec
        rows.append(Row(GROUP, f"{case_prefix}: {name}", tool, n, sec / n))
    rows.append(Row(GROUP, f"{case_prefix}: total", tool, n, total / n,
                    note=f"{n_robots} robots; per sample = all robots"))
    return rows


def _timed_pipeline(api, wc, path, t, q0, branches, repeats, interference=True):
    """Median per-step times of the coopsim pipeline over ``repeats`` runs."""
    runs = []
    out = None
    for _ in range(max(1, repeats)):
        steps = {}
        out = None      # the last run's arrays are freed first, so their memory is reused
        out = coopsim_pipeline(api, wc, path, t, q0, branches, interference,
                               timer=lambda k, s: steps.__setitem__(k, s))
        runs.append(steps)
    return {k: float(np.median([r[k] for r in runs])) for k in runs[0]}, out


def run(rates=(1_000, 10_000), n_block: int = 300, repeats: int = 3,
        scale_samples=(1_000, 10_000, 100_000, 1_000_000), scale_robots=(2, 4, 8, 16),
        n_scale_robots: int = 10_000, use_rtb: bool = True, use_pin: bool = True,
        anchor_rounds: int = 3) -> Section:
    """Example 1's cooperation phase through (a), (b), (c), then the scaling runs."""
    sec = Section("Example 1 cooperation phase, per sample (all robots)")
    api, missing = _api()
    if api is None or not EXAMPLE1.exists():
        why = f"{missing} not there yet" if api is None else f"{EXAMPLE1.name} missing"
        sec.rows.append(pending(GROUP, "Example 1 pipeline", A, why))
        return sec
    _, wc, path, q0 = example1_setup(api)
    rtb = optional_import("roboticstoolbox") if use_rtb else None
    pin = optional_import("pinocchio") if use_pin else None
    nR = len(wc.robots)
    for rate in rates:
        pre = f"{rate / 1000:g} kHz"
        t = np.arange(0.0, path.duration + 0.5 / rate, 1.0 / rate)
        n = len(t)
        warm = coopsim_pipeline(api, wc, path, t[:50], q0)   # branch choice + warm-up
        branches = warm[4]
        steps, (qs, qds, targets, plan, _, oks) = _timed_pipeline(api, wc, path, t, q0, branches,
                                                             repeats)
        sec.rows += _steps_rows(pre, A, n, steps, nR)
        same = sum(v for k, v in steps.items() if k in STEPS_AS_B)
        sec.rows.append(Row(GROUP, f"{pre}: {SAME_AS_B}", A, n, same / n,
                            note="the steps (b) has: no plan assembly, no interference"))
        err = max(float(np.max(np.abs(forward_kinematics(rp.model, q) - X_BT)))
                  for rp, q, (X_BT, _) in zip(wc.robots, qs, targets))
        sec.notes.append(f"{pre}: {n:,} samples; coopsim IK reaches the target on "
                         f"{min(float(np.mean(o)) for o in oks):.1%} of samples, FK(q) vs "
                         f"target max {err:.1e} (pose entries, m); min clearance "
                         f"{float(np.min(plan.interference.min_distance)):.4f} m")

        # (c) pinocchio loop for FK + Jacobian over every sample
        if pin is None:
            sec.rows.append(skipped(GROUP, f"{pre}: {STEPS_FK_J}", C,
                                    "pinocchio (PyPI: pin) not importable"))
        else:
            models = [pin_model(rp.model, pin) for rp in wc.robots]
            res_c = []

            def loop_c():
                res_c.clear()
                for (pm, fid), q in zip(models, qs):
                    res_c.append(pin_fk_jacobian_loop(pin, pm, fid, q))
            tc = median_time(loop_c, repeats, warmup=0)
            d_rate = max(float(np.max(np.abs(
                joint_rates(J, V) - qd)))
                for (_, J), (_, V), qd in zip(res_c, targets, qds))
            d_pose = max(float(np.max(np.abs(X - Xt))) for (X, _), (Xt, _)
                         in zip(res_c, targets))
            sec.rows.append(Row(GROUP, f"{pre}: {STEPS_FK_J}", C, n, tc / n, A, d_rate,
                                "rad/s (rates)", note=f"pose vs target {d_pose:.1e}; "
                                "IK by coopsim"))
            sec.target_ratio(f"{pre}: FK + Jacobian >= 5x faster than the pinocchio loop",
                             f"{pre}: {STEPS_FK_J}", C, A, 5)

        # (b) roboticstoolbox: path + constraint on all samples, per-sample steps on a block
        if rtb is None:
            sec.rows.append(skipped(GROUP, f"{pre}: total", B,
                                    "roboticstoolbox-python not importable"))
            continue
        robots = [rtb_robot(rp.model, rtb) for rp in wc.robots]
        X_RP_b = rtb_object_path(rtb, path, t)
        tb_path = median_time(lambda: rtb_object_path(rtb, path, t), 1, warmup=0)
        d_path = float(np.max(np.abs(X_RP_b - plan.X_RP)))

        def constraint():
            return [invert_transforms(rp.X_RB) @ X_RP_b @ rp.X_PT for rp in wc.robots]
        tb_con = median_time(constraint, repeats)
        X_BT_b = constraint()
        k0 = n // 3                          # a block inside the turn
        blk = slice(k0, min(n, k0 + n_block))
        m_blk = blk.stop - blk.start
        diffs_q, diffs_qd, oks = [], [], []
        t0 = time.perf_counter()
        for rb, X_BT, (_, V_B), q, qd in zip(robots, X_BT_b, targets, qs, qds):
            qb, qdb, ok = rtb_block(rb, X_BT[blk], V_B[blk], q[blk.start])
            diffs_q.append(float(np.max(np.abs(_wrap(qb - q[blk])))))
            diffs_qd.append(float(np.max(np.abs(qdb - qd[blk]))))
            oks.append(float(np.mean(ok)))
        tb_block = time.perf_counter() - t0
        per_b = tb_path / n + tb_con / n + tb_block / m_blk
        sec.rows.append(Row(GROUP, f"{pre}: object path (eqs 7, 8)", B, n, tb_path / n, A,
                            d_path, "(pose entries, m)", note="ctraj + trapezoidal"))
        sec.rows.append(Row(GROUP, f"{pre}: tool poses + twists (eqs 1, 4, 5)", B, n,
                            tb_con / n, A, note="numpy constraint composition"))
        sec.rows.append(Row(GROUP, f"{pre}: IK + rates (ikine_LM + jacob0)", B, m_blk,
                            tb_block / m_blk, None, max(diffs_q), "rad (q)",
                            note=f"block of {m_blk} samples warm-started; rates max diff "
                                 f"{max(diffs_qd):.1e} rad/s; success {min(oks):.0%}"))
        sec.rows.append(Row(GROUP, f"{pre}: {SAME_AS_B}", B, m_blk, per_b, A,
                            max(diffs_q), "rad (q)", note="path + constraint + IK + rates"))
        sec.target_ratio(f"{pre}: >= 100x faster per sample than rtb (b), same steps",
                         f"{pre}: {SAME_AS_B}", B, A, 100)
        b_row, a_tot = sec.rows[-1], sec.row(f"{pre}: total", A)
        x = b_row.per_item / a_tot.per_item
        sec.notes.append(f"{pre}: rtb (b) per sample / whole coopsim pipeline (a) including "
                         f"plan assembly and interference, which (b) lacks: {x:.3g}x")

    if anchor_rounds and (rtb is not None or pin is not None):
        # issue 15: the anchor tools' fastest paths (rtb's C++ ETS, pinocchio's loop)
        anc = anchors(rates[0], anchor_rounds, use_rtb=rtb is not None,
                      use_pin=pin is not None, out=lambda line: None)
        sec.rows += anc.rows
        sec.targets += anc.targets
        sec.notes += [f"anchors at {rates[0]:g} Hz: " + x for x in anc.notes]
    if scale_samples:
        rows = scaling_samples(api, wc, path, q0, scale_samples)
        sec.rows += rows
        sec.targets.append(growth_target(
            "linear growth in samples (cost per added sample, last step / step before "
            f"<= {GROWTH_TOLERANCE:g})",
            [(r.n, r.per_item) for r in rows if r.per_item is not None], "samples",
            min_total=GROWTH_MIN_SECONDS))
    if scale_robots:
        rows = scaling_robots(api, scale_robots, n_scale_robots)
        sec.rows += rows
        sec.targets.append(growth_target(
            "linear growth in robots (cost per added robot, last step / step before "
            f"<= {GROWTH_TOLERANCE:g})",
            [(r.extra["robots"], r.per_item / r.extra["robots"]) for r in rows
             if r.per_item is not None], "robots", min_total=GROWTH_MIN_SECONDS))
    sec.notes.append("x faster on a pipeline row = that tool's time per sample / coopsim's for "
                     "the same step; rtb's IK + rates are per sample of a warm-started block.")
    return sec


#: Linear growth: the cost of each added unit (sample, robot) over the last step of sizes
#: may exceed that over the step before by at most this factor (the machine's
#: run-to-run noise). Fixed costs make small sizes dearer per unit without making the
#: growth any less linear, so the marginal cost is compared, not the cost per unit.
GROWTH_TOLERANCE = 1.3

#: The growth targets are judged only when the largest run takes at least this long (s).
GROWTH_MIN_SECONDS = 0.5


def growth_target(text, points, unit, min_total=None):
    """A :class:`Target`: does the total cost grow linearly at the largest sizes?

    ``points`` are ``(size, cost per unit)``. The marginal cost of the last step,
    ``(T(n_k) - T(n_{k-1})) / (n_k - n_{k-1})`` with ``T = size * cost per unit``, must be
    at most :data:`GROWTH_TOLERANCE` times that of the step before (a cost growing like
    ``n^2`` doubles its marginal cost with every doubling of ``n``).
    """
    from _harness import Target
    points = sorted(points)
    if len(points) < 3:
        return Target(text, "not measured", None)
    if min_total is not None and points[-1][0] * points[-1][1] < min_total:
        return Target(text, f"not judged: the largest run took under {min_total:g} s "
                            "(a quick run's sizes are too small to tell growth from noise)",
                      None)
    T = [(n, n * c) for n, c in points]
    marg = [(T[k][1] - T[k - 1][1]) / (T[k][0] - T[k - 1][0]) for k in range(1, len(T))]
    x = marg[-1] / marg[-2]
    per = ", ".join(f"{n:,}: {c * 1e6:.3g} us" for n, c in points)
    steps = ", ".join(f"{T[k][0]:,}->{T[k + 1][0]:,}: {m * 1e6:.3g} us"
                      for k, m in enumerate(marg))
    return Target(text, f"{x:.2f}x; per {unit[:-1]} {per}; per added {unit[:-1]} {steps}",
                  x <= GROWTH_TOLERANCE)


def _measure(api, wc, path, t, q0, branches):
    """(first-run seconds, repeat-run seconds (median of 3), peak traced MiB) of the pipeline.

    The first run pays for memory this process has not used before; on a virtual
    machine that first touch is costly (measured here: about 3 ms per MiB the VM had
    never touched, 0.2 ms per MiB once it had), so it grows with the plan's peak memory
    on top of the computation. The repeat run (memory already mapped, as in a process
    that plans again and again) shows the computation's own growth. Peak memory is
    traced in a third run (tracemalloc, to which numpy reports its buffers).
    """
    t0 = time.perf_counter()
    coopsim_pipeline(api, wc, path, t, q0, branches)
    first = time.perf_counter() - t0
    # the median of three repeats (one when a run takes more than a few seconds)
    runs = []
    for _ in range(3 if first < 3.0 else 1):
        t0 = time.perf_counter()
        coopsim_pipeline(api, wc, path, t, q0, branches)
        runs.append(time.perf_counter() - t0)
    repeat = float(np.median(runs))
    return first, repeat, _traced_peak(api, wc, path, t, q0, branches)


def _traced_peak(api, wc, path, t, q0, branches):
    """Peak traced memory (MiB) of one pipeline run (tracemalloc, to which numpy reports
    its buffers)."""
    tracemalloc.start()
    try:
        coopsim_pipeline(api, wc, path, t, q0, branches)
        return tracemalloc.get_traced_memory()[1] / 2**20
    finally:
        tracemalloc.stop()


#: Largest peak memory (MiB) a scaling run may be predicted to need before it is skipped
#: (the machine's memory is shared with other work).
MEMORY_BUDGET_MIB = 6 * 1024


def scaling_samples(api, wc, path, q0, sizes, budget_mib=MEMORY_BUDGET_MIB):
    rows = []
    branches = coopsim_pipeline(api, wc, path, np.linspace(0, path.duration, 20), q0)[4]
    per_sample_mib = None
    for n in sizes:
        if per_sample_mib is not None and per_sample_mib * n > budget_mib:
            rows.append(skipped("scaling", "samples (Example 1, 2 robots)", A,
                                f"{n:,} samples not run: predicted peak "
                                f"{per_sample_mib * n / 1024:.1f} GiB > budget "
                                f"{budget_mib / 1024:.0f} GiB"))
            rows[-1].n = n
            continue
        t = np.linspace(0.0, path.duration, n)
        first, secs, peak = _measure(api, wc, path, t, q0, branches)
        rows.append(Row("scaling", "samples (Example 1, 2 robots)", A, n, secs / n,
                        note=f"repeat run {secs:.3g} s; first run {first / n * 1e6:.3g} us "
                             f"per sample; peak {peak:.0f} MiB "
                             f"({peak * 2**20 / n / 1024:.2f} KiB/sample)",
                        extra={"seconds": secs, "first_seconds": first, "peak_mib": peak}))
        per_sample_mib = peak / n
    return rows


#: Interleaved rounds of the robot-scaling runs (see :func:`scaling_robots`).
ROBOT_ROUNDS = 5


def scaling_robots(api, counts, n_samples, rounds=ROBOT_ROUNDS):
    """The pipeline for each robot count in ``counts``: first run, then ``rounds``
    repeat runs taken in turns over all counts (one run of each count per round, so that
    a slow spell of the shared machine slows every count alike rather than one), their
    median reported; peak memory from a traced run."""
    setups = []
    for k in counts:
        wc, path, q0 = row_setup(api, k)
        t = np.linspace(0.0, path.duration, n_samples)
        branches = coopsim_pipeline(api, wc, path, t[:20], q0)[4]
        t0 = time.perf_counter()
        coopsim_pipeline(api, wc, path, t, q0, branches)
        setups.append((k, wc, path, t, q0, branches, time.perf_counter() - t0))
    times = {k: [] for k in counts}
    for _ in range(max(1, rounds)):
        for k, wc, path, t, q0, branches, _ in setups:
            t0 = time.perf_counter()
            coopsim_pipeline(api, wc, path, t, q0, branches)
            times[k].append(time.perf_counter() - t0)
    rows = []
    for k, wc, path, t, q0, branches, first in setups:
        secs = float(np.median(times[k]))
        peak = _traced_peak(api, wc, path, t, q0, branches)
        steps = {}
        oks = coopsim_pipeline(api, wc, path, t, q0, branches,
                               timer=lambda s, v: steps.__setitem__(s, v))[5]
        inter = steps.get("interference distances", 0.0)
        share = inter / sum(steps.values())       # both from the same (step-timed) run
        spread = f"{min(times[k]) / n_samples / k * 1e6:.3g}-{max(times[k]) / n_samples / k * 1e6:.3g}"
        rows.append(Row("scaling", f"robots along a plate ({n_samples:,} samples)", A,
                        n_samples, secs / n_samples,
                        note=f"{k} robots: {secs:.3g} s, {secs / n_samples / k * 1e6:.3g} us "
                             f"per sample per robot (rounds {spread}, first run "
                             f"{first / n_samples / k * 1e6:.3g}), interference {share:.0%}; "
                             f"peak {peak:.0f} MiB; IK reached "
                             f"{min(float(np.mean(o)) for o in oks):.0%}",
                        extra={"robots": k, "seconds": secs, "first_seconds": first,
                               "peak_mib": peak, "interference_s": inter}))
    return rows


def main(quick: bool = False) -> Section:
    from _harness import print_section
    kw = dict(rates=(200,), n_block=20, repeats=1, scale_samples=(300, 600, 1_000),
              scale_robots=(2, 3, 4), n_scale_robots=300, anchor_rounds=1) if quick else {}
    sec = run(**kw)
    print_section(sec)
    return sec


# --- the whole plan_task, as `coopsim run` does it, at growing sample counts -----------

#: Sample counts of the whole-pipeline scaling (``--plan-task``); the largest stays just
#: under the planner's limit (planning.task.MAX_SAMPLES, 1,000,000: phases are rounded
#: up to whole samples, so asking for exactly 1M gives a few more).
PLAN_TASK_SIZES = (10_000, 100_000, 995_000)


def _example1_at(n_samples: int):
    """Example 1's task with its rate set so that the whole plan has ``n_samples``."""
    import dataclasses

    from coopsim.fileio.task_file import load_task
    task = load_task(EXAMPLE1)
    probe = _plan_task(dataclasses.replace(task, rate=task.rate), False, False)
    duration = float(probe.t[-1])
    return dataclasses.replace(task, rate=(n_samples - 1) / duration)


def _plan_task(task, interference=True, dynamics=True):
    from coopsim import plan_task
    return plan_task(task, interference=interference, dynamics=dynamics)


def _child(n_samples: int) -> None:
    """One measurement in a fresh process: warm up at a small size, then time the whole
    plan_task (interference and dynamics on) at ``n_samples`` and print one line:
    samples, seconds, peak RSS growth over the warmed-up process (bytes), stage times."""
    import json
    import resource

    _plan_task(_example1_at(2_000))                     # imports, caches, first touches
    task = _example1_at(n_samples)
    rss0 = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024
    t0 = time.perf_counter()
    c0 = time.process_time()
    plan = _plan_task(task)
    secs = time.perf_counter() - t0
    cpu = time.process_time() - c0        # all threads of the process
    rss1 = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024
    print(json.dumps({"n": len(plan.t), "seconds": secs, "cpu_seconds": cpu,
                      "peak_rss_growth": rss1 - rss0,
                      "peak_rss": rss1, "timings": plan.report["timings"]}))


def plan_task_scaling(sizes=PLAN_TASK_SIZES, runs: int = 3) -> list[dict]:
    """Each size ``runs`` times, each run in its own process (peak RSS is per process);
    sizes interleaved so that a change of machine load hits all of them alike."""
    import json
    import os
    import subprocess

    out = []
    for r in range(runs):
        for n in sizes:
            load = os.getloadavg()[0]
            res = subprocess.run([sys.executable, __file__, "--child", str(n)],
                                 capture_output=True, text=True)
            if res.returncode:
                raise RuntimeError(f"{n:,} samples failed: {res.stderr[-2000:]}")
            row = json.loads(res.stdout.strip().splitlines()[-1])
            row["load"] = load
            row["asked"] = n
            row["run"] = r
            out.append(row)
            print(f"run {r}: {row['n']:>9,} samples  {row['seconds']:8.2f} s  "
                  f"{row['seconds'] / row['n'] * 1e6:6.1f} us/sample wall, "
                  f"{row['cpu_seconds'] / row['n'] * 1e6:6.1f} CPU  peak RSS +"
                  f"{row['peak_rss_growth'] / row['n']:7.0f} B/sample  (load {load:.1f})  "
                  + "  ".join(f"{k} {v:.2f}" for k, v in row["timings"].items()),
                  flush=True)
    print("\nper size: us/sample wall and CPU (min-max; CPU is all threads, the measure "
          "that a loaded machine's waits do not change), peak RSS growth B/sample (min-max)")
    base = cbase = None
    for n in sizes:
        rows = [r for r in out if r["asked"] == n]
        us = [r["seconds"] / r["n"] * 1e6 for r in rows]
        cus = [r["cpu_seconds"] / r["n"] * 1e6 for r in rows]
        mem = [r["peak_rss_growth"] / r["n"] for r in rows]
        base = base or min(us)
        cbase = cbase or min(cus)
        print(f"{n:>9,}: wall {min(us):6.1f}-{max(us):6.1f} us/sample "
              f"(x{min(us) / base:.2f} of the smallest size's best), CPU "
              f"{min(cus):6.1f}-{max(cus):6.1f} (x{min(cus) / cbase:.2f}), "
              f"{min(mem):6.0f}-{max(mem):6.0f} B/sample")
    return out


#: The parts of the plan's assembly and report timed by ``--assembly``: (module, name).
ASSEMBLY_PARTS = (("coopsim.planning.planner", "_gather"),
                  ("coopsim.planning.planner", "robot_trajectory"),
                  ("coopsim.planning.planner", "set_kinematic_status"),
                  ("coopsim.pipeline", "build_report"))


def assembly_parts(rate: float = 10_000.0, runs: int = 3) -> list[dict]:
    """Example 1's whole ``plan_task`` at ``rate`` (10 kHz: 275,001 samples), ``runs``
    times in this process after a warm-up at the file's rate; the assembly
    (``_Planner._assemble``) and the report (``build_report``) and the parts of
    :data:`ASSEMBLY_PARTS` timed by wrapping them: wall (``perf_counter``) and CPU of the
    process (``process_time``, all threads; a wait for a core is not in it, page faults
    are). One line per run and the range over the runs."""
    import dataclasses
    import functools
    import importlib
    import os

    from coopsim.fileio.task_file import load_task
    from coopsim.planning.planner import _Planner
    import coopsim.pipeline as pipeline

    acc: dict = {}

    def timed(fn, key):
        @functools.wraps(fn)
        def call(*a, **k):
            t0, c0 = time.perf_counter(), time.process_time()
            try:
                return fn(*a, **k)
            finally:
                w, c = acc.get(key, (0.0, 0.0))
                acc[key] = (w + time.perf_counter() - t0, c + time.process_time() - c0)
        return call

    saved = [(_Planner, "_assemble", _Planner._assemble)]
    _Planner._assemble = timed(_Planner._assemble, "assembly")
    for mod, name in ASSEMBLY_PARTS:
        m = importlib.import_module(mod)
        saved.append((m, name, getattr(m, name)))
        setattr(m, name, timed(getattr(m, name), "report" if name == "build_report" else name))
    try:
        task = load_task(EXAMPLE1)
        pipeline.plan_task(task)                                # warm-up
        task = dataclasses.replace(task, rate=rate)
        out = []
        plan = None
        for r in range(runs):
            plan = None             # the previous run's plan freed first (see "Fresh memory")
            acc.clear()
            load = os.getloadavg()[0]
            plan = pipeline.plan_task(task)
            row = {"n": plan.n_samples, "load": load, **acc}
            row["both"] = tuple(a + b for a, b in zip(acc["assembly"], acc["report"]))
            out.append(row)
            print(f"run {r}: {plan.n_samples:,} samples, load {load:.2f}: assembly + report "
                  f"{row['both'][0]:.3f} s wall ({row['both'][1]:.3f} CPU) | " + "  ".join(
                      f"{k} {w:.3f} ({c:.3f})" for k, (w, c) in acc.items()), flush=True)
    finally:
        for obj, name, fn in saved:
            setattr(obj, name, fn)
    print("\nover the runs, wall (CPU) s, min-max:")
    for k in ("both", "assembly", "report") + tuple(n for _, n in ASSEMBLY_PARTS[:3]):
        w = [r[k][0] for r in out]
        c = [r[k][1] for r in out]
        print(f"  {k:22s} {min(w):.3f}-{max(w):.3f}  ({min(c):.3f}-{max(c):.3f})")
    return out


# --- the anchor tools' fastest paths (issue 15), side by side in one process ----------

#: Samples per slice of rtb's loop in the anchors' cooperation comparison (:func:`anchors`).
RTB_SLICE = 1000


def rtb_fast_phase(robot, X_BT, V_B, q_seed):
    """roboticstoolbox's fastest path for the cooperation phase of one robot: the C++
    ``ETS.ik_LM`` (5-DOF mask, ``RTB_TOL``) warm-started from the previous sample, the
    C++ ``ETS.jacob0`` per sample, the joint rates ``J^+ V`` as one batched numpy
    pseudo-inverse. Returns ``(q (N, n), qd (N, n), success (N,))``."""
    ets = robot.ets()
    mask = np.asarray(RTB_MASK_5DOF, dtype=float)
    N, n = len(X_BT), len(q_seed)
    q = np.empty((N, n))
    J = np.empty((N, 6, n))
    ok = np.empty(N, dtype=bool)
    prev = np.asarray(q_seed, dtype=float)
    ik, jac = ets.ik_LM, ets.jacob0
    for k in range(N):
        sol = ik(X_BT[k], q0=prev, mask=mask, tol=RTB_TOL)
        q[k], ok[k] = sol.q, sol.success     # an IKSolution (rtb >= 1.5)
        prev = q[k]
        J[k] = jac(prev)
    qd = np.einsum("nij,nj->ni", np.linalg.pinv(J), V_B)
    return q, qd, ok


def pin_plan_loop(pin, setups, plan):
    """pinocchio's per-sample loop on a plan's joint trajectories, every robot:
    ``forwardKinematics`` + ``computeJointJacobians`` + ``rnea`` (the issue's anchor)."""
    fk, jj, rnea = pin.forwardKinematics, pin.computeJointJacobians, pin.rnea
    for (pm, data, _), r in zip(setups, plan.robots):
        q, qd, qdd = r.q, r.qd, r.qdd
        for k in range(len(q)):
            fk(pm, data, q[k])
            jj(pm, data, q[k])
            rnea(pm, data, q[k], qd[k], qdd[k])


def anchors(rate: float = 1_000.0, rounds: int = 3, use_rtb: bool = True,
            use_pin: bool = True, out=print) -> Section:
    """The two anchor comparisons of issue 15, interleaved in ``rounds`` rounds:

    1. Example 1's cooperation phase at ``rate``: coopsim (a) whole (path, tool poses,
       closed-form IK, the rates with their own FK + Jacobian, plan assembly,
       interference) against
       roboticstoolbox's fastest path (:func:`rtb_fast_phase`) on every sample; target
       coopsim >= 50x faster per sample.
    2. The whole ``plan_task`` of Example 1 (all phases, interference and dynamics, as
       ``coopsim run``) at ``rate`` against pinocchio's FK + Jacobian + RNEA loop on the
       plan's own joint trajectories; target coopsim >= 2x faster per sample.

    Each round prints one line per comparison (both times and the ratio) with the load.
    """
    import dataclasses
    import os

    from rnea_vs_pinocchio import pinocchio_model

    sec = Section(f"Anchor tools' fastest paths, Example 1 at {rate:g} Hz")
    api, missing = _api()
    if api is None:
        sec.rows.append(pending(GROUP, "anchors", A, f"{missing} not there yet"))
        return sec
    rtb = optional_import("roboticstoolbox") if use_rtb else None
    pin = optional_import("pinocchio") if use_pin else None
    task, wc, path, q0 = example1_setup(api)
    t = np.arange(0.0, path.duration + 0.5 / rate, 1.0 / rate)
    n = len(t)
    branches = coopsim_pipeline(api, wc, path, t[:50], q0)[4]
    qs, qds, targets = coopsim_pipeline(api, wc, path, t, q0, branches)[:3]
    task_r = dataclasses.replace(task, rate=rate)
    plan = api["plan_task"](task_r)
    N = len(plan.t)
    robots = [rtb_robot(rp.model, rtb) for rp in wc.robots] if rtb else []
    setups = []
    if pin:
        for rp in wc.robots:
            pm, X_JT = pinocchio_model(pin, rp.model)
            setups.append((pm, pm.createData(), X_JT))
    times = {k: [] for k in ("coop coopsim", "coop rtb", "plan coopsim", "plan pin")}
    loads = []
    diff_q = diff_qd = diff_x = float("nan")
    ok_rtb = float("nan")
    # the cooperation phase: rtb's warm-started loop over slices of about RTB_SLICE
    # samples (the phase in order, each slice seeded with the previous one's last q),
    # each slice followed by one whole coopsim phase, so that both tools are timed in the
    # same windows of a few tenths of a second: the host's speed moves by up to 2x
    # between windows of seconds, and one rtb pass over the whole phase (about 2 s)
    # would meet different host states than coopsim's 30 ms (rounds of 2026-12-17:
    # rtb 80-195 us per sample from round to round, in the same process)
    slices = np.array_split(np.arange(n), max(1, n // RTB_SLICE))
    for r in range(rounds):
        loads.append(os.getloadavg()[0])
        t_coop, t_rtb, res = [], [], [[] for _ in robots]
        prev = [np.asarray(q, dtype=float) for q in q0]
        for sl in slices if rtb else slices[:1]:
            t_coop.append(median_time(
                lambda: coopsim_pipeline(api, wc, path, t, q0, branches, fk_step=False), 1,
                warmup=0) / n)
            if rtb:
                t0 = time.perf_counter()
                for j, (rb, (X_BT, V_B)) in enumerate(zip(robots, targets)):
                    res[j].append(rtb_fast_phase(rb, X_BT[sl], V_B[sl], prev[j]))
                t_rtb.append((time.perf_counter() - t0) / len(sl))
                prev = [part[-1][0][-1] for part in res]
        times["coop coopsim"].append(float(np.median(t_coop)))
        if rtb:
            times["coop rtb"].append(float(np.median(t_rtb)))
            res = [tuple(np.concatenate([part[k] for part in parts]) for k in range(3))
                   for parts in res]
            diff_q = max(float(np.max(np.abs(_wrap(qb - q)))) for (qb, _, _), q
                         in zip(res, qs))
            diff_qd = max(float(np.max(np.abs(qdb - qd))) for (_, qdb, _), qd
                          in zip(res, qds))
            ok_rtb = min(float(np.mean(okb)) for (_, _, okb) in res)
        times["plan coopsim"].append(median_time(lambda: api["plan_task"](task_r), 1,
                                                 warmup=0) / N)
        if pin:
            times["plan pin"].append(median_time(lambda: pin_plan_loop(pin, setups, plan), 1,
                                                 warmup=0) / N)
        line = f"round {r + 1}/{rounds} (load {loads[-1]:.1f}): cooperation phase " \
               f"coopsim {times['coop coopsim'][-1] * 1e6:.2f} us/sample"
        if rtb:
            line += (f", rtb ik_LM + jacob0 {times['coop rtb'][-1] * 1e6:.1f} us/sample "
                     f"({times['coop rtb'][-1] / times['coop coopsim'][-1]:.1f}x)")
        line += f"; plan_task {times['plan coopsim'][-1] * 1e6:.2f} us/sample"
        if pin:
            line += (f", pinocchio FK + J + RNEA loop {times['plan pin'][-1] * 1e6:.2f} "
                     f"us/sample ({times['plan pin'][-1] / times['plan coopsim'][-1]:.2f}x)")
        out(line)
    if pin:     # the same trajectories: pinocchio's tool poses against the plan's
        pm, data, X_JT = setups[0]
        r0 = plan.robots[0]
        ks = np.linspace(0, N - 1, 200).astype(int)
        X_pin = []
        for k in ks:
            pin.forwardKinematics(pm, data, r0.q[k])
            X_pin.append(data.oMi[pm.njoints - 1].homogeneous @ X_JT)
        diff_x = float(np.max(np.abs(np.array(X_pin) - r0.X_BT[ks])))
    med = {k: float(np.median(v)) if v else None for k, v in times.items()}
    sec.rows.append(Row(GROUP, "cooperation phase", A, n, med["coop coopsim"],
                        note="path, poses, IK, rates (FK + J in the pass), assembly, "
                             "interference"))
    if rtb:
        sec.rows.append(Row(GROUP, "cooperation phase", "rtb ETS.ik_LM + jacob0", n,
                            med["coop rtb"], A, diff_q, "rad (q)",
                            note=f"warm-started per sample, C++; rates {diff_qd:.1e} rad/s; "
                                 f"success {ok_rtb:.0%}"))
        sec.target_ratio("cooperation phase >= 50x faster than rtb's fastest path",
                         "cooperation phase", "rtb ETS.ik_LM + jacob0", A, 50)
    sec.rows.append(Row(GROUP, "whole plan_task", A, N, med["plan coopsim"],
                        note="all phases, interference, dynamics"))
    if pin:
        sec.rows.append(Row(GROUP, "whole plan_task", "pinocchio FK + J + RNEA loop", N,
                            med["plan pin"], A, diff_x, "(pose entries, m)",
                            note="the plan's q, qd, qdd"))
        sec.target_ratio("whole plan_task >= 2x faster than the pinocchio loop",
                         "whole plan_task", "pinocchio FK + J + RNEA loop", A, 2)
    sec.notes.append(f"{rounds} interleaved rounds, load {min(loads):.1f}-{max(loads):.1f}; "
                     "ratio ranges: " + ", ".join(
                         f"{a}/{b} {min(x / y for x, y in zip(times[a], times[b])):.2f}-"
                         f"{max(x / y for x, y in zip(times[a], times[b])):.2f}x"
                         for a, b in (("coop rtb", "coop coopsim"), ("plan pin", "plan coopsim"))
                         if times[a]))
    return sec


if __name__ == "__main__":
    from _harness import exit_on_help
    exit_on_help(__doc__)
    if "--child" in sys.argv:
        _child(int(sys.argv[sys.argv.index("--child") + 1]))
    elif "--anchors" in sys.argv:
        from _harness import print_section
        rounds = int(sys.argv[sys.argv.index("--rounds") + 1]) if "--rounds" in sys.argv \
            else 3
        rate = float(sys.argv[sys.argv.index("--rate") + 1]) if "--rate" in sys.argv \
            else 1_000.0
        print_section(anchors(rate, rounds))
    elif "--assembly" in sys.argv:
        runs = int(sys.argv[sys.argv.index("--runs") + 1]) if "--runs" in sys.argv else 3
        rate = float(sys.argv[sys.argv.index("--rate") + 1]) if "--rate" in sys.argv \
            else 10_000.0
        assembly_parts(rate, runs)
    elif "--plan-task" in sys.argv:
        runs = int(sys.argv[sys.argv.index("--runs") + 1]) if "--runs" in sys.argv else 3
        sizes = (tuple(int(v) for v in sys.argv[sys.argv.index("--sizes") + 1].split(","))
                 if "--sizes" in sys.argv else PLAN_TASK_SIZES)
        plan_task_scaling(sizes, runs)
    else:
        main(quick="--quick" in sys.argv)

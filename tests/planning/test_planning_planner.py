"""The cooperative planner on the shipped examples and on constructed tasks."""

from pathlib import Path

import numpy as np
import pytest

from coopsim.fileio.task_file import load_task_text
from coopsim.planning.plan import PHASE_CODE, PHASES
from coopsim.planning.planner import plan_task
from coopsim.status import Status
from coopsim.robots.kinematics import forward_kinematics
from coopsim.spatial import axis_angle_from_matrices, invert_transforms

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"


def _plan(name, rate=None, **kw):
    text = (EXAMPLES / name).read_text()
    if rate is not None:
        text = text.replace("rate: 100", f"rate: {rate}")
    task = load_task_text(text, str(EXAMPLES / name), base_dir=EXAMPLES)
    return task, plan_task(task, **kw)


@pytest.fixture(scope="module", params=["paper_example1.yaml", "paper_example2.yaml",
                                        "three_robots.yaml"])
def planned(request):
    return _plan(request.param, interference=False, dynamics=False)


def test_examples_are_feasible_and_on_one_time_base(planned):
    task, plan = planned
    assert plan.feasible, plan.report["violations"]
    dt = np.diff(plan.t)
    assert np.allclose(dt, 1.0 / task.rate, atol=1e-12)
    # phases contiguous and in the task's order
    order = [PHASE_CODE[p.kind] for p in task.phases]
    seen = [c for k, c in enumerate(plan.phase) if k == 0 or c != plan.phase[k - 1]]
    assert seen == [c for c in order if np.any(plan.phase == c)]
    for r in plan.robots:
        assert r.q.shape == (plan.n_samples, 5)


def test_tool_pose_from_fk_matches_equation_1_while_holding(planned):
    """FK of the planned joints, composed with the base, equals X_RP @ X_PT to 1e-9 m."""
    task, plan = planned
    for i, r in enumerate(plan.robots):
        rp = task.workcell.robots[i]
        g = r.grasped
        assert g.sum() == np.sum(plan.phase == PHASE_CODE["cooperation"])
        X_RT_fk = rp.X_RB @ forward_kinematics(rp.model, r.q[g])
        X_RT_obj = plan.X_RP[g] @ rp.X_PT
        assert np.abs(X_RT_fk[:, :3, 3] - X_RT_obj[:, :3, 3]).max() < 1e-9
        assert np.abs(X_RT_fk[:, :3, :3] - X_RT_obj[:, :3, :3]).max() < 1e-9
    assert plan.report["constraint_residual"]["position"] < 1e-9
    assert plan.report["constraint_residual"]["rotation"] < 1e-9


def test_joint_velocities_reproduce_the_tool_twists_of_equation_5(planned):
    """J(q) qd equals the asked base-frame tool twist, and that twist equals finite
    differences of the FK tool poses (independent of equations (4)-(5))."""
    task, plan = planned
    from coopsim.robots.kinematics import geometric_jacobian
    dt = plan.t[1] - plan.t[0]
    for i, r in enumerate(plan.robots):
        m = task.workcell.robots[i].model
        g = np.nonzero(r.grasped)[0][1:-1]
        J = geometric_jacobian(m, r.q[g])
        assert np.abs(np.einsum("nij,nj->ni", J, r.qd[g]) - r.V_BT_target[g]).max() < 1e-9
        X = forward_kinematics(m, r.q)
        v_fd = (X[g + 1, :3, 3] - X[g - 1, :3, 3]) / (2 * dt)
        w_fd = axis_angle_from_matrices(X[g + 1, :3, :3] @ np.swapaxes(X[g - 1, :3, :3], 1, 2),
                                        continuous=False) / (2 * dt)
        # central differences are O(h^2) where the motion is smooth and off by up to
        # h |a| / 4 where S(t)'s acceleration jumps (at T1, T2 of each segment)
        acc = np.abs(np.gradient(r.V_BT_target, dt, axis=0)[g]).max()
        tol = dt * acc / 2 + 1e-6
        assert np.abs(v_fd - r.V_BT_target[g, :3]).max() < tol
        assert np.abs(w_fd - r.V_BT_target[g, 3:]).max() < tol


def test_joint_rates_against_finite_differences():
    """qd and qdd of every phase against central differences of q, at 1 kHz."""
    task, plan = _plan("paper_example1.yaml", rate=1000, interference=False, dynamics=False)
    dt = plan.t[1] - plan.t[0]
    for r in plan.robots:
        qd_fd = (r.q[2:] - r.q[:-2]) / (2 * dt)
        qdd_fd = (r.qd[2:] - r.qd[:-2]) / (2 * dt)
        # the S(t) acceleration jumps at T1/T2 of each segment: skip those few samples
        jump = np.abs(np.diff(r.qdd, axis=0)).max(axis=1)
        smooth = (jump[1:] < 1e-2) & (jump[:-1] < 1e-2)
        assert np.abs(qd_fd - r.qd[1:-1])[smooth].max() < 1e-5
        # at an acceleration jump the difference is bounded by h |jump of qdd| / 4
        assert np.abs(qd_fd - r.qd[1:-1]).max() < dt * np.abs(np.diff(r.qdd, axis=0)).max() / 4 + 1e-6
        assert np.abs(qdd_fd - r.qdd[1:-1])[smooth].max() < 1e-3
        assert smooth.mean() > 0.95
        # no branch flip: consecutive samples close (joint speed limit 60-90 deg/s)
        assert np.abs(np.diff(r.q, axis=0)).max() < np.radians(90) * dt * 1.01


def test_leader_follower_gives_the_same_follower_motion():
    """Leader mode: the path is robot1's tool frame. The equivalent object-path task uses
    the leader's tool frame as object frame: object start = X_RP0 @ X_PT1, grasps
    inv(X_PT1) @ X_PTi, the same via poses."""
    src = (EXAMPLES / "paper_example1.yaml").read_text().replace("rate: 100", "rate: 50")
    leader_task = load_task_text(src.replace("rate: 50", "rate: 50\nleader: robot1"), "lead.yaml",
                                 base_dir=EXAMPLES)
    obj_task = load_task_text(src, "obj.yaml", base_dir=EXAMPLES)
    # the leader's path: robot1's tool frame at the object task's via poses
    wc = obj_task.workcell
    X_PT1 = wc.robots[0].X_PT.copy()
    for a, b in zip(leader_task.phases, obj_task.phases):
        for va, vb in zip(a.vias, b.vias):
            va.X = vb.X @ X_PT1
    # the equivalent object-path task: object frame := robot1's tool frame
    wc.object.X_RP0 = wc.object.X_RP0 @ X_PT1
    for rp in wc.robots:
        rp.X_PT = invert_transforms(X_PT1) @ rp.X_PT
    for ph in obj_task.phases:
        for v in ph.vias:
            v.X = v.X @ X_PT1
    p_lead = plan_task(leader_task, interference=False, dynamics=False)
    p_obj = plan_task(obj_task, interference=False, dynamics=False)
    assert p_lead.feasible and p_obj.feasible
    assert p_lead.n_samples == p_obj.n_samples
    for ra, rb in zip(p_lead.robots, p_obj.robots):
        assert np.abs(ra.q - rb.q).max() < 1e-9
        assert np.abs(ra.qd - rb.qd).max() < 1e-9
    # the leader task reports the real object (robot1's tool composed with inv(grasp))
    X_RT1 = p_lead.workcell.robots[0].X_RB @ forward_kinematics(
        p_lead.workcell.robots[0].model, p_lead.robots[0].q)
    g = p_lead.robots[0].grasped
    X_RP_real = X_RT1[g] @ invert_transforms(load_task_text(src, "o.yaml", base_dir=EXAMPLES)
                                             .workcell.robots[0].X_PT)
    assert np.abs(p_lead.X_RP[g] - X_RP_real).max() < 1e-9


def _variant(old, new, name="paper_example1.yaml", rate=50):
    src = (EXAMPLES / name).read_text().replace("rate: 100", f"rate: {rate}")
    assert old in src
    return load_task_text(src.replace(old, new), "variant.yaml", base_dir=EXAMPLES)


def test_unreachable_via_is_reported_with_time_and_excess():
    task = _variant("translate: [0, 14, 17]", "translate: [0, 14, 57]")
    plan = plan_task(task, interference=False, dynamics=False)
    assert not plan.feasible
    v = [x for x in plan.report["violations"] if x["status"] == "UNREACHABLE"]
    assert v and v[0]["first_phase"] == "cooperation"
    i = [r.name for r in plan.robots].index(v[0]["robot"])
    r, m = plan.robots[i], task.workcell.robots[i].model
    k = np.nonzero(r.status & Status.UNREACHABLE)[0]
    assert v[0]["first_time"] == pytest.approx(plan.t[k[0]])
    # independent evidence from FK alone: the nearest configuration stretches the arm
    # toward the target; the asked wrist point is the asked tool point less the achieved
    # wrist-to-tool offset, and it lies beyond the shoulder's reach a2 + a3 by the excess
    from coopsim.robots.kinematics import joint_frames
    F = joint_frames(m, r.q[k])
    shoulder, wrist = F[:, 1, :3, 3], F[:, 3, :3, 3]
    tool = forward_kinematics(m, r.q[k])[:, :3, 3]
    asked_wrist = r.X_BT_target[k, :3, 3] - (tool - wrist)
    excess = np.linalg.norm(asked_wrist - shoulder, axis=1) - (m.a[1] + m.a[2])
    assert np.allclose(r.values[Status.UNREACHABLE][k], excess, atol=1e-9)
    assert v[0]["worst_value"] == pytest.approx(excess.max(), abs=1e-9)
    assert np.all(np.abs(r.q[k, 2]) < 1e-6)              # elbow straight


def test_cooperation_without_single_phase_is_flagged_as_a_jump():
    """Without the single-operation phase the robots are not at their grasps when the
    cooperation starts: the joint path jumps there, and the plan says so."""
    src = (EXAMPLES / "paper_example1.yaml").read_text().replace("rate: 100", "rate: 50")
    i0, i1 = src.index("  - single:"), src.index("  - cooperation:")
    task = load_task_text(src[:i0] + src[i1:], "nosingle.yaml", base_dir=EXAMPLES)
    plan = plan_task(task, interference=False, dynamics=False)
    assert not plan.feasible
    t_coop = plan.t[np.argmax(plan.phase == PHASE_CODE["cooperation"])]
    for r in plan.robots:
        k = np.nonzero(r.status & Status.DISCONTINUITY)[0]
        assert len(k) >= 1 and plan.t[k[0]] == pytest.approx(t_coop)
        step = np.abs(r.q[k[0]] - r.q[k[0] - 1])
        assert r.values[Status.DISCONTINUITY][k[0]] == pytest.approx(step.max(), rel=1e-3)
    for v in plan.report["violations"]:
        if v["status"] == "DISCONTINUITY":
            r = plan.robot(v["robot"])
            k0 = int(np.argmin(np.abs(plan.t - v["worst_time"])))
            assert v["worst_joint"] == int(np.argmax(np.abs(r.q[k0] - r.q[k0 - 1])))
    # a feasible plan has no such bit: the shipped example is continuous everywhere
    ok = plan_task(load_task_text(src, "ex1.yaml", base_dir=EXAMPLES), interference=False,
                   dynamics=False)
    assert ok.feasible


def test_rates_stay_bounded_where_the_arm_is_out_of_reach():
    task = _variant("translate: [0, 14, 17]", "translate: [0, 14, 57]")
    plan = plan_task(task, interference=False, dynamics=False)
    for r in plan.robots:
        assert np.all(np.isfinite(r.qd)) and np.all(np.isfinite(r.qdd))
        bad = (r.status & (Status.UNREACHABLE | Status.NEAR_SINGULAR)) != 0
        # damped least squares: bounded by |V| / (2 * damping) per joint
        from coopsim.planning.planner import SINGULAR_DAMPING
        bound = np.linalg.norm(r.V_BT_target[bad], axis=1) / (2 * SINGULAR_DAMPING)
        assert np.all(np.abs(r.qd[bad]).max(axis=1) <= bound + 1e-9)


def test_zero_duration_that_must_move_is_an_input_error():
    from coopsim.errors import InputError
    task = _variant("  - home: {duration: 2.0}", "  - home: {duration: 0}")
    with pytest.raises(InputError, match=r"phases\[0\]\.home\.duration: a duration of 0 "
                                         r"cannot move robot1"):
        plan_task(task, interference=False, dynamics=False)


def test_turn_about_a_wrong_axis_leaves_the_5dof_plane():
    """Turning Example 1's bar about y instead of x tilts the tool axes out of the
    arms' vertical planes: ORIENTATION_OUT_OF_REACH with the angle off."""
    task = _variant("rotate: {axis: [1, 0, 0], angle: 90}", "rotate: {axis: [0, 1, 0], angle: 30}")
    plan = plan_task(task, interference=False, dynamics=False)
    v = {(x["robot"], x["status"]): x for x in plan.report["violations"]}
    assert ("robot2", "ORIENTATION_OUT_OF_REACH") in v
    x = v[("robot2", "ORIENTATION_OUT_OF_REACH")]
    # independent: the asked approach vector against the vertical plane through the base
    # axis and the asked tool point, in robot2's base frame
    r = plan.robots[1]
    p, a = r.X_BT_target[:, :3, 3], r.X_BT_target[:, :3, 2]
    n = np.stack([-p[:, 1], p[:, 0], np.zeros(len(p))], axis=1)
    n /= np.linalg.norm(n, axis=1, keepdims=True)
    off = np.arcsin(np.abs(np.einsum("ij,ij->i", n, a)))
    assert x["worst_value"] == pytest.approx(off.max(), abs=1e-9)
    assert x["worst_value"] > np.radians(25)
    assert x["first_time"] == pytest.approx(plan.t[np.argmax(off > 1e-6)])


def test_too_fast_motion_sets_the_speed_bit_with_ratio():
    task = _variant("timing: {T1: 0.75, T2: 2.25, Tf: 3.0}", "timing: {T1: 0.1, T2: 0.2, Tf: 0.3}")
    plan = plan_task(task, interference=False, dynamics=False)
    bad = [x for x in plan.report["violations"] if x["status"] == "JOINT_SPEED_LIMIT"]
    assert bad
    for x in bad:
        i = [r.name for r in plan.robots].index(x["robot"])
        r, m = plan.robots[i], task.workcell.robots[i].model
        ratio = (np.abs(r.qd) / m.qd_max).max()
        assert x["worst_value"] == pytest.approx(ratio)
        assert ratio > 1


def test_report_phase_summaries_match_the_arrays(planned):
    task, plan = planned
    for i, rr in enumerate(plan.report["robots"]):
        r, m = plan.robots[i], task.workcell.robots[i].model
        for name, s in rr["phases"].items():
            mk = plan.phase == PHASES.index(name)
            margin = np.minimum(r.q[mk] - m.q_min, m.q_max - r.q[mk]).min()
            assert s["min_limit_margin"] == pytest.approx(margin)
            assert s["min_manipulability"] == pytest.approx(r.manipulability[mk].min())
            assert s["reachable"]


def test_joint_rates_long_batch_matches_per_sample_least_squares():
    # longer than one block of samples, with per-sample damping: every sample equals its
    # own least-squares (or damped) solution computed independently
    from coopsim.planning.planner import joint_rates
    from coopsim.spatial import SAMPLE_BLOCK
    rng = np.random.default_rng(7)
    N = SAMPLE_BLOCK + 5
    J = rng.normal(size=(N, 6, 5))
    V = rng.normal(size=(N, 6))
    lam = np.where(np.arange(N) % 3 == 0, 0.05, 0.0)
    qd = joint_rates(J, V, damping=lam)
    for k in (0, 1, SAMPLE_BLOCK - 1, SAMPLE_BLOCK, N - 1):
        A = np.vstack([J[k], lam[k] * np.eye(5)])
        b = np.concatenate([V[k], np.zeros(5)])
        np.testing.assert_allclose(qd[k], np.linalg.lstsq(A, b, rcond=None)[0], atol=1e-12)


def test_unwrap_to_seed_equals_numpy_unwrap():
    """_unwrap_to_seed (no shift) is np.unwrap of the path after its seed, for paths
    with and without steps of pi or more (its shortcut for continuous paths)."""
    from coopsim.planning.planner import _unwrap_to_seed
    from coopsim.robots import load_model
    m = load_model("rhino_xr3")
    rng = np.random.default_rng(7)
    for _ in range(300):
        N = int(rng.integers(1, 40))
        q = np.cumsum(rng.normal(scale=rng.choice([0.05, 1.0, 3.0]), size=(N, m.n)), axis=0)
        if rng.random() < 0.5:
            q = (q + np.pi) % (2 * np.pi) - np.pi          # wrapped: jumps of about 2 pi
        seed = rng.uniform(-7, 7, size=m.n)
        ref = q.copy()
        ref[:, m.is_revolute] = np.unwrap(np.vstack([seed[m.is_revolute],
                                                     q[:, m.is_revolute]]), axis=0)[1:]
        np.testing.assert_allclose(_unwrap_to_seed(q, seed, m, shift=False), ref, atol=1e-12)

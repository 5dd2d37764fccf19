"""Dynamics over a plan: load sharing among grasping robots, torques, limits, report."""

import dataclasses
import json

import numpy as np
import pytest

from coopsim.dynamics.evaluate import evaluate_dynamics
from coopsim.dynamics.load import object_wrench
from coopsim.dynamics.rnea import inverse_dynamics
from coopsim.errors import InputError
from coopsim.units import Units
from coopsim.planning.assemble import plan_from_joint_motion
from coopsim.status import Status
from coopsim.robots.kinematics import geometric_jacobian
from dynamics_helpers import G0, LC1, LC2, L1, M1, M2, planar_in_vertical_plane, symmetric_pair


def _static_pair_plan(mass=2.0, n=5, grasped=None):
    wc, q = symmetric_pair(mass)
    t = np.linspace(0.0, 1.0, n)
    Q = np.tile(q, (n, 1))
    g = np.ones((n, 2), bool) if grasped is None else grasped
    plan = plan_from_joint_motion(wc, t, [Q, Q], phase="cooperation", grasped=g)
    return plan, wc, Q


def _free_arm(rp, rt, gravity):
    R_BR = rp.X_RB[:3, :3].T
    return inverse_dynamics(rp.model, rt.q, rt.qd, rt.qdd, R_BR @ gravity)


def test_symmetric_robots_each_carry_half_the_weight():
    mass = 2.0
    plan, wc, Q = _static_pair_plan(mass)
    res = evaluate_dynamics(plan)
    half = mass * G0 / 2
    np.testing.assert_allclose(res.load.wrench_R[:, 0], np.tile([0, 0, half, 0, 0, 0], (5, 1)),
                               atol=1e-10)
    np.testing.assert_allclose(res.load.wrench_R[:, 1], res.load.wrench_R[:, 0], atol=1e-10)
    # The second arm is the first turned about the vertical axis: same torques.
    np.testing.assert_allclose(plan.robots[0].tau, plan.robots[1].tau, atol=1e-10)
    for rp, rt in zip(wc.robots, plan.robots):
        # Statics: pushing up with half the weight costs J^T [f_B; 0] more torque.
        f_B = rp.X_RB[:3, :3].T @ np.array([0, 0, half])
        J = geometric_jacobian(rp.model, rt.q)
        extra = np.einsum("nji,j->ni", J[:, :3], f_B)
        np.testing.assert_allclose(rt.tau, _free_arm(rp, rt, wc.gravity) + extra, atol=1e-10)
        assert np.abs(extra).max() > 0.5        # the load matters at this size
    assert plan.dynamics is res


def test_tool_wrenches_sum_to_object_wrench_while_moving():
    plan, wc, Q = _static_pair_plan(mass=1.5, n=6)
    rng = np.random.default_rng(0)
    plan.V_RP = rng.normal(size=(6, 6))
    plan.A_RP = rng.normal(scale=3.0, size=(6, 6))
    res = evaluate_dynamics(plan)
    obj = wc.object
    W = object_wrench(obj.mass, obj.com, obj.inertia, plan.X_RP, plan.V_RP, plan.A_RP,
                      wc.gravity)
    np.testing.assert_allclose(res.object_wrench, W)
    w = res.load.wrench_R
    p = np.stack([plan.X_RP[:, :3, :3] @ rp.X_PT[:3, 3] for rp in wc.robots], axis=1)
    total = np.concatenate([w[..., :3].sum(1), (w[..., 3:] + np.cross(p, w[..., :3])).sum(1)],
                           axis=1)
    np.testing.assert_allclose(total, W, atol=1e-10)
    # Each arm's extra torque is J^T of the wrench its tool applies (base coordinates).
    for i, (rp, rt) in enumerate(zip(wc.robots, plan.robots)):
        R_BR = rp.X_RB[:3, :3].T
        w_B = np.concatenate([w[:, i, :3] @ R_BR.T, w[:, i, 3:] @ R_BR.T], axis=1)
        J = geometric_jacobian(rp.model, rt.q)
        np.testing.assert_allclose(rt.tau - _free_arm(rp, rt, wc.gravity),
                                   np.einsum("nji,nj->ni", J, w_B), atol=1e-9)


def test_no_load_where_nobody_grasps_and_one_robot_alone_carries_all():
    grasped = np.array([[False, False], [True, False], [True, True], [False, True]])
    plan, wc, Q = _static_pair_plan(mass=2.0, n=4, grasped=grasped)
    res = evaluate_dynamics(plan)
    np.testing.assert_allclose(res.object_wrench[0], 0.0)
    np.testing.assert_allclose(res.load.wrench_R[0], 0.0)
    for rp, rt in zip(wc.robots, plan.robots):
        np.testing.assert_allclose(rt.tau[0], _free_arm(rp, rt, wc.gravity)[0], atol=1e-12)
    # Alone, robot 1 holds the whole weight (and the moment of it about its grasp).
    np.testing.assert_allclose(res.load.wrench_R[1, 0, :3], [0, 0, 2.0 * G0], atol=1e-10)
    np.testing.assert_allclose(res.load.wrench_R[1, 1], 0.0, atol=1e-14)
    np.testing.assert_allclose(res.load.wrench_R[3, 0], 0.0, atol=1e-14)
    np.testing.assert_allclose(res.load.wrench_R[2, :, 2], [G0, G0], atol=1e-10)


def _planar_static_plan(limit0):
    wc = planar_in_vertical_plane(tau_max=[limit0, 100.0])
    q1 = np.array([-1.2, -0.7, -0.3, 0.0, 0.2, 0.45, 0.9, 1.4])
    Q = np.stack([q1, np.zeros_like(q1)], axis=1)
    t = np.arange(len(q1)) * 0.1
    plan = plan_from_joint_motion(wc, t, [Q], phase="home")
    plan.robots[0].qd[:] = 0.0        # static snapshots
    plan.robots[0].qdd[:] = 0.0
    return plan, q1, t


def test_torque_limit_bits_and_peaks():
    K = (M1 * LC1 + M2 * (L1 + LC2)) * G0       # shoulder gravity torque, arm horizontal
    limit = K * np.cos(0.5)
    plan, q1, t = _planar_static_plan(limit)
    res = evaluate_dynamics(plan)
    np.testing.assert_allclose(plan.robots[0].tau[:, 0], K * np.cos(q1), atol=1e-10)
    over = np.abs(q1) < 0.5
    assert over.sum() == 4                      # -0.3, 0, 0.2, 0.45
    np.testing.assert_array_equal((plan.robots[0].status & Status.TORQUE_LIMIT) != 0, over)
    np.testing.assert_array_equal(plan.robots[0].status & ~Status.TORQUE_LIMIT, 0)
    vals = plan.robots[0].values[Status.TORQUE_LIMIT]
    np.testing.assert_allclose(vals[over], np.cos(q1[over]) / np.cos(0.5), rtol=1e-10)
    assert np.all(np.isnan(vals[~over]))
    p0, p1 = res.peaks[0]
    assert (p0.joint, p0.time, p0.limit) == ("shoulder", pytest.approx(0.3), limit)
    assert p0.peak == pytest.approx(K)
    assert p0.ratio == pytest.approx(1 / np.cos(0.5))
    assert p1.peak == pytest.approx(M2 * LC2 * G0)
    assert res.limit_samples == [4]
    assert not plan.feasible


def test_no_status_when_within_limits():
    plan, _, _ = _planar_static_plan(limit0=100.0)
    evaluate_dynamics(plan)
    assert plan.feasible and Status.TORQUE_LIMIT not in plan.robots[0].values


def test_report_dict_and_lines():
    K = (M1 * LC1 + M2 * (L1 + LC2)) * G0
    plan, _, _ = _planar_static_plan(K * np.cos(0.5))
    res = evaluate_dynamics(plan)
    d = json.loads(json.dumps(res.to_dict()))          # JSON-ready
    j0, j1 = d["robots"][0]["joints"]
    assert j0["peak"] == pytest.approx(K) and j0["time"] == pytest.approx(0.3)
    assert j1["limit"] == 100.0 and d["robots"][0]["torque_limit_samples"] == 4
    lines = res.summary_lines(Units(time="ms"))
    assert lines[0].startswith("dynamics: object needs up to 0 N")
    assert "arm:" in lines[1] and f"shoulder {K:.3g}/" in lines[1]
    assert "@ 300 ms" in lines[1] and "OVER LIMIT at 4 samples" in lines[1]


def test_free_arm_without_limits_has_none_in_dict():
    plan, wc, _ = _static_pair_plan()
    d = evaluate_dynamics(plan).to_dict()
    # the shipped Rhino: motor torque (assumed 25 mN m) times the waist's 262:1 reduction
    assert d["robots"][0]["joints"][0]["limit"] == pytest.approx(0.025 * 262)
    rp = wc.robots[0]
    wc.robots[0] = dataclasses.replace(rp, model=dataclasses.replace(
        rp.model, tau_max=np.full(rp.model.n, np.inf)))
    d = evaluate_dynamics(plan).to_dict()
    assert d["robots"][0]["joints"][0]["limit"] is None   # a model without limits
    assert d["robots"][1]["peak_grasp_force"] == pytest.approx(G0)


def test_bad_weights():
    plan, _, _ = _static_pair_plan()
    with pytest.raises(InputError, match=r"weights: expected 2 non-negative finite weights"):
        evaluate_dynamics(plan, weights=[1.0, -1.0])


def test_blocks_give_the_unblocked_result(monkeypatch):
    """The stage runs block by block: with blocks of 7 samples the torques, wrenches and
    status bits equal one unblocked computation by other code (along_path.joint_torques:
    object wrench, load sharing and RNEA on all samples at once)."""
    import coopsim.dynamics.evaluate as ev
    from coopsim.dynamics.along_path import joint_torques
    mass, n = 1.5, 40
    g = np.ones((n, 2), bool)
    g[10:17, 1] = False                       # one robot lets go for a while
    g[25:31] = False                          # nobody holds it
    plan, wc, Q = _static_pair_plan(mass=mass, n=n, grasped=g)
    rng = np.random.default_rng(4)
    plan.V_RP = rng.normal(size=(n, 6))
    plan.A_RP = rng.normal(scale=3.0, size=(n, 6))
    for rt in plan.robots:
        rt.qd = rng.normal(size=rt.q.shape)
        rt.qdd = rng.normal(size=rt.q.shape)
    monkeypatch.setattr(ev, "BLOCK", 7)
    res = evaluate_dynamics(plan)
    expected = joint_torques(wc, plan.X_RP, plan.V_RP, plan.A_RP,
                             [rt.q for rt in plan.robots], [rt.qd for rt in plan.robots],
                             [rt.qdd for rt in plan.robots], g)
    for rt, tau in zip(plan.robots, expected):
        np.testing.assert_allclose(rt.tau, tau, rtol=1e-12, atol=1e-12)
    assert np.all(res.load.wrench_R[25:31] == 0.0)
    np.testing.assert_allclose(res.load.wrench_R[10:17, 1], 0.0, atol=1e-12)
    assert np.abs(res.load.wrench_R[10:17, 0]).max() > 1.0   # the other carries it all
    obj = wc.object
    W = object_wrench(obj.mass, obj.com, obj.inertia, plan.X_RP, plan.V_RP, plan.A_RP,
                      wc.gravity)
    np.testing.assert_allclose(res.object_wrench[:25], W[:25], rtol=1e-12, atol=1e-12)

"""Assembling a Plan from joint motions: derived quantities against independent values."""

from pathlib import Path

import numpy as np

from coopsim.fileio.task_file import load_task
from coopsim.planning.assemble import angular_velocity, plan_from_joint_motion
from coopsim.spatial import matrices_from_axis_angle, transforms_from

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"


def test_object_angular_velocity_of_a_known_spin():
    """Spin about a fixed axis at 0.7 rad/s with angular acceleration 0.2 rad/s^2."""
    t = np.linspace(0.0, 2.0, 401)
    axis = np.array([1.0, 2.0, -0.5]) / np.linalg.norm([1.0, 2.0, -0.5])
    ang = 0.7 * t + 0.1 * t ** 2
    X = transforms_from(matrices_from_axis_angle(ang[:, None] * axis), np.zeros(3))
    w = angular_velocity(X, t)
    expected = (0.7 + 0.2 * t)[:, None] * axis
    assert np.abs(w[1:-1] - expected[1:-1]).max() < 1e-6
    assert np.abs(w - expected).max() < 2e-3          # one-sided at the ends

    wc = load_task(EXAMPLES / "paper_example1.yaml").workcell
    q = [np.tile(r.q_home, (len(t), 1)) for r in wc.robots]
    plan = plan_from_joint_motion(wc, t, q, X_RP=X)
    assert np.abs(plan.V_RP[1:-1, 3:] - expected[1:-1]).max() < 1e-6
    assert np.abs(plan.A_RP[5:-5, 3:] - 0.2 * axis).max() < 1e-4


def test_achieved_tool_poses_given_are_taken_as_computed():
    """robot_trajectory's X_BT (and pose_errors): the achieved poses a caller has already
    (the planner's, from its kernels) are taken instead of FK again, and the errors
    against the target are computed from them unless given: the same trajectory as the
    call without them (checked against FK of q and a target the arm misses)."""
    from coopsim.planning.assemble import robot_trajectory
    from coopsim.robots.kinematics import fk
    from coopsim.spatial import pose_errors

    wc = load_task(EXAMPLES / "paper_example1.yaml").workcell
    m = wc.robots[0].model
    rng = np.random.default_rng(7)
    N = 3000
    q = rng.uniform(m.q_min, m.q_max, size=(N, m.n))
    t = np.arange(N) * 1e-3
    X = fk(q, X_tool=m.X_tool, **m.dh_args())
    target = X.copy()
    miss = np.zeros(N, bool)
    miss[700:1000] = miss[2000:2990] = True
    target[miss, :3, 3] += rng.normal(scale=0.01, size=(int(miss.sum()), 3))
    kw = dict(X_BT_target=target, V_BT_target=np.zeros((N, 6)), manipulability_=np.ones(N))
    zero = np.zeros_like(q)
    b = robot_trajectory(wc, 0, t, q, zero, zero, **kw)             # FK here
    a = robot_trajectory(wc, 0, t, q, zero, zero, X_BT=X.copy(), **kw)
    pos, rot = pose_errors(X, target)
    c = robot_trajectory(wc, 0, t, q, zero, zero, X_BT=X.copy(), pose_errors=(pos, rot),
                         **kw)
    for r in (a, b, c):
        np.testing.assert_array_equal(r.X_BT, X)
    np.testing.assert_array_equal(a.pos_error, b.pos_error)
    np.testing.assert_array_equal(a.rot_error, b.rot_error)
    np.testing.assert_array_equal(c.pos_error, pos)
    np.testing.assert_allclose(c.pos_error, b.pos_error, rtol=0, atol=1e-15)
    assert np.all(b.pos_error[~miss] == 0) and np.all(b.pos_error[miss] > 1e-4)
    # poses given that are not FK of q are taken as given (the caller's promise)
    d = robot_trajectory(wc, 0, t, q, zero, zero, X_BT=target, **kw)
    np.testing.assert_array_equal(d.X_BT, target)
    assert not d.pos_error.any()
    # without their manipulability and twists the poses are not taken silently
    import pytest
    with pytest.raises(ValueError, match="X_BT"):
        robot_trajectory(wc, 0, t, q, zero, zero, X_BT=X, X_BT_target=target)


def test_plans_achieved_tool_poses_are_forward_kinematics_of_their_joints():
    """Every sample of a planned task (joint phases, whose poses the planner takes from
    their targets, and Cartesian ones): the tool pose is FK of the plan's q."""
    from coopsim.pipeline import plan_task
    from coopsim.robots.kinematics import fk

    plan = plan_task(load_task(EXAMPLES / "paper_example1.yaml"), dynamics=False,
                     interference=False)
    for r, rp in zip(plan.robots, plan.workcell.robots):
        m = rp.model
        np.testing.assert_allclose(r.X_BT, fk(r.q, X_tool=m.X_tool, **m.dh_args()),
                                   rtol=0, atol=1e-14)


def test_joint_motions_poses_twists_and_manipulability_in_the_plan():
    """The joint motions' samples of a planned task (home, the move to the pre-grasp,
    release, return), whose poses, twists and manipulability the assembly computes into
    the plan's arrays: target and achieved pose FK of q, the twist J qd, the
    manipulability of J, each against fk_jacobian and twist_manipulability on those
    samples; the Cartesian samples keep their own targets."""
    from coopsim.pipeline import plan_task
    from coopsim.planning.plan import PHASE_CODE
    from coopsim.robots.kinematics import fk_jacobian
    from coopsim.robots.rates import twist_manipulability

    plan = plan_task(load_task(EXAMPLES / "paper_example1.yaml"), dynamics=False,
                     interference=False)
    codes = [PHASE_CODE[k] for k in ("home", "release", "return")]
    for r, rp in zip(plan.robots, plan.workcell.robots):
        m = rp.model
        joint = np.isin(plan.phase, codes)
        # the single phase's joint move: its samples whose target is their own pose
        single = plan.phase == PHASE_CODE["single"]
        assert joint.sum() > 500 and single.sum() > 500
        X, J = fk_jacobian(r.q[joint], X_tool=m.X_tool, **m.dh_args())
        V, w = twist_manipulability(J, r.qd[joint])
        np.testing.assert_array_equal(r.X_BT_target[joint], X)
        np.testing.assert_array_equal(r.X_BT[joint], X)
        np.testing.assert_array_equal(r.V_BT_target[joint], V)
        np.testing.assert_array_equal(r.manipulability[joint], w)
        assert not r.pos_error[joint].any() and not r.rot_error[joint].any()
        coop = plan.phase == PHASE_CODE["cooperation"]
        # a path's targets are its own (the IK's), not FK of q: the errors small, not 0
        assert np.abs(r.X_BT_target[coop] - r.X_BT[coop]).max() < 1e-9
        assert r.pos_error[coop].max() < 1e-9

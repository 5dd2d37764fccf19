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


def test_tool_poses_taken_from_a_joint_motions_target_equal_forward_kinematics():
    """robot_trajectory's fk_of_q: where the target is the tool pose of q itself (the
    planner's joint motions) it is taken as the achieved pose; elsewhere FK and the
    errors against the target as without it. Checked against FK of q and against the
    same call without the flag, on runs of known and unknown samples of every length."""
    from coopsim.planning.assemble import robot_trajectory
    from coopsim.robots.kinematics import fk

    wc = load_task(EXAMPLES / "paper_example1.yaml").workcell
    m = wc.robots[0].model
    rng = np.random.default_rng(7)
    N = 3000
    q = rng.uniform(m.q_min, m.q_max, size=(N, m.n))
    t = np.arange(N) * 1e-3
    X = fk(q, X_tool=m.X_tool, **m.dh_args())
    target = X.copy()
    known = np.zeros(N, bool)
    known[:700] = known[1000:1001] = known[2990:] = True
    # where the pose is not known, a target the arm misses (a shifted pose)
    target[~known, :3, 3] += rng.normal(scale=0.01, size=(int((~known).sum()), 3))
    kw = dict(X_BT_target=target, V_BT_target=np.zeros((N, 6)), manipulability_=np.ones(N))
    a = robot_trajectory(wc, 0, t, q, np.zeros_like(q), np.zeros_like(q), fk_of_q=known,
                         **kw)
    b = robot_trajectory(wc, 0, t, q, np.zeros_like(q), np.zeros_like(q), **kw)
    np.testing.assert_array_equal(a.X_BT, X)
    np.testing.assert_array_equal(a.X_BT, b.X_BT)
    np.testing.assert_array_equal(a.pos_error, b.pos_error)
    np.testing.assert_array_equal(a.rot_error, b.rot_error)
    assert np.all(a.pos_error[known] == 0) and np.all(a.pos_error[~known] > 1e-4)
    # none known, all known: the same as without
    for flags in (np.zeros(N, bool), np.ones(N, bool)):
        c = robot_trajectory(wc, 0, t, q, np.zeros_like(q), np.zeros_like(q),
                             fk_of_q=flags, **dict(kw, X_BT_target=X))
        np.testing.assert_array_equal(c.X_BT, X)
        assert not c.pos_error.any()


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

"""Damped-least-squares IK: round trips (PUMA 560), masks, limits, paths, batch = loop."""

from dataclasses import replace

import numpy as np
import pytest

from coopsim.errors import InputError
from coopsim.robots import forward_kinematics, geometric_jacobian, load_model, manipulability
from coopsim.robots.ik_numeric import ik_dls
from coopsim.spatial import pose_errors
from robots_helpers import stanford_arm


@pytest.fixture(scope="module")
def puma():
    return load_model("puma560")


def test_puma_round_trip_10000(puma):
    rng = np.random.default_rng(21)
    q = rng.uniform(puma.q_min, puma.q_max, (10_000, 6))
    X = forward_kinematics(puma, q)
    seed = q + rng.uniform(-0.1, 0.1, q.shape)   # a nearby start, as along a path
    r = ik_dls(puma, X, seed=seed)
    assert r.converged.all() and r.ok.all()
    dp, dr = pose_errors(forward_kinematics(puma, r.q), X)     # independent of the solver
    assert dp.max() < 1e-9 and dr.max() < 1e-9
    assert r.pos_error.max() <= 1e-12 and r.rot_error.max() <= 1e-12
    assert puma.within_limits(r.q).all()


def test_far_seeds_mostly_converge_and_restarts_help(puma):
    rng = np.random.default_rng(22)
    q = rng.uniform(puma.q_min, puma.q_max, (400, 6))
    X = forward_kinematics(puma, q)
    r = ik_dls(puma, X, seed=q + rng.uniform(-0.3, 0.3, q.shape))
    assert r.converged.mean() >= 0.99
    plain = ik_dls(puma, X)                          # from the middle of the limits
    more = ik_dls(puma, X, restarts=4)
    assert more.converged.sum() > plain.converged.sum()
    dp, dr = pose_errors(forward_kinematics(puma, more.q[more.ok]), X[more.ok])
    assert dp.max() < 1e-9 and dr.max() < 1e-9


def test_position_axis_mask_on_a_5dof_arm():
    rhino = load_model("rhino_xr3")
    rng = np.random.default_rng(23)
    q = rng.uniform(rhino.q_min, rhino.q_max, (2000, 5))
    X = forward_kinematics(rhino, q)
    X_rolled = X.copy()           # the roll about the tool axis is free with this mask
    c, s = np.cos(0.7), np.sin(0.7)
    X_rolled[:, :3, :2] = X[:, :3, :2] @ np.array([[c, -s], [s, c]])
    r = ik_dls(rhino, X_rolled, seed=q + rng.uniform(-0.1, 0.1, q.shape), mask="position+axis")
    assert r.converged.all()
    X_got = forward_kinematics(rhino, r.q)
    np.testing.assert_allclose(X_got[:, :3, 3], X[:, :3, 3], atol=1e-9)
    cosang = np.einsum("ni,ni->n", X_got[:, :3, 2], X[:, :3, 2])
    assert np.all(np.arccos(np.clip(cosang, -1, 1)) < 1e-7)    # arccos: ~sqrt(eps) floor
    assert r.rot_error.max() <= 1e-12 and r.mask == "position+axis"


def test_prismatic_arm_full_pose():
    m = stanford_arm()
    rng = np.random.default_rng(24)
    q = rng.uniform(m.q_min + 0.05, m.q_max - 0.05, (500, 6))
    X = forward_kinematics(m, q)
    r = ik_dls(m, X, seed=q + rng.uniform(-0.05, 0.05, q.shape))
    assert r.converged.all()
    dp, dr = pose_errors(forward_kinematics(m, r.q), X)
    assert dp.max() < 1e-9 and dr.max() < 1e-9


def test_unreachable_target_reported(puma):
    X = forward_kinematics(puma, np.zeros(6))
    X[0, :3, 3] = [3.0, 0.0, 0.0]        # far beyond the PUMA's ~0.9 m reach
    r = ik_dls(puma, X, mask="position", max_iter=200)
    assert not r.ok[0] and not r.reachable[0] and not r.converged[0]
    # the least-squares optimum is the arm stretched towards the point: the excess is the
    # distance from the target to the furthest reachable point on that line (< 3 m)
    assert 1.5 < r.reach_excess[0] < 3.0
    assert r.reach_excess[0] == pytest.approx(r.pos_error[0])


def test_joint_limits_clamp_and_report(puma):
    q = np.array([[0.3, 0.8, -1.0, 0.4, 0.9, 0.2]])
    X = forward_kinematics(puma, q)
    r = ik_dls(puma, X, seed=[3.0, 0.8, -1.0, 0.4, 0.9, 0.2])    # seed beyond the waist limit
    assert r.ok[0] and r.within_limits[0]
    narrow = replace(puma, q_max=np.r_[0.1, puma.q_max[1:]])     # waist cannot reach 0.3
    r2 = ik_dls(narrow, X, seed=q - [0.4, 0, 0, 0, 0, 0])
    assert not r2.ok[0] and r2.within_limits[0]
    assert r2.q[0, 0] <= 0.1 + 1e-12


def test_path_mode_stays_on_one_branch(puma):
    s = np.linspace(0.0, 1.0, 3000)[:, None]
    qa = np.array([0.2, -0.4, -0.5, 0.3, 0.6, 0.1])
    qb = np.array([1.5, 0.3, -0.9, -0.6, 1.2, 2.0])
    q_path = qa + s * (qb - qa) + 0.2 * np.sin(6 * s)
    assert manipulability(geometric_jacobian(puma, q_path)).min() > 1e-3   # no singularity
    X = forward_kinematics(puma, q_path)
    r = ik_dls(puma, X, seed=qa, path=True)
    assert r.converged.all()
    np.testing.assert_allclose(r.q, q_path, atol=1e-8)
    assert np.abs(np.diff(r.q, axis=0)).max() < 0.01


def test_batch_equals_loop(puma):
    rng = np.random.default_rng(25)
    q = rng.uniform(-1.5, 1.5, (20, 6))
    X = forward_kinematics(puma, q)
    seed = q + rng.uniform(-0.2, 0.2, q.shape)
    batch = ik_dls(puma, X, seed=seed)
    for k in range(20):
        one = ik_dls(puma, X[k], seed=seed[k])
        np.testing.assert_allclose(one.q[0], batch.q[k], atol=1e-12)
        assert one.iterations[0] == batch.iterations[k]


def test_bad_parameters(puma):
    with pytest.raises(InputError, match="^mask: unknown task mask 'pose': use one of full"):
        ik_dls(puma, np.eye(4), mask="pose")
    with pytest.raises(InputError, match="^tol: tol must be a positive number, got 0"):
        ik_dls(puma, np.eye(4), tol=0)
    with pytest.raises(InputError, match="max_iter must be at least 1"):
        ik_dls(puma, np.eye(4), max_iter=0)
    with pytest.raises(InputError, match=r"^seed: expected shape \(N, 6\) joint vectors"):
        ik_dls(puma, np.eye(4), seed=np.zeros(5))


def test_five_dof_default_meets_the_roll_and_flags_an_unreachable_one():
    """Regression: the 5-DOF numeric solve left the roll about the tool axis off by pi.
    A Rhino's reachable set is position + approach in its plane + roll (5 constraints):
    the numeric default meets them like the closed form; an orientation off that set is
    not reported as met."""
    from coopsim.robots.ik import inverse_kinematics

    rhino = load_model("rhino_xr3")
    q = np.radians([[20, -40, 60, 10, 30], [-50, -70, 80, -30, 170], [90, -60, 60, 0, 0]])
    X = forward_kinematics(rhino, q)
    seed = q.copy()
    seed[:, 4] += np.pi          # start the roll half a turn away
    n = inverse_kinematics(rhino, X, seed=seed, method="numeric")
    c = inverse_kinematics(rhino, X, seed=q)       # closed form
    assert n.ok.all() and c.ok.all()
    Xn = forward_kinematics(rhino, n.q)
    np.testing.assert_allclose(Xn, X, atol=1e-9)   # FK o IK: full pose, roll included
    d = np.angle(np.exp(1j * (n.q - c.q)))
    np.testing.assert_allclose(d, 0.0, atol=1e-8)
    # an orientation the arm cannot reach: the approach turned out of the arm's vertical
    # plane (a turn about the horizontal radial axis through the tool point)
    from scipy.spatial.transform import Rotation
    p = X[0, :3, 3]
    radial = np.array([p[0], p[1], 0.0]) / np.hypot(p[0], p[1])
    Xb = X[:1].copy()
    Xb[0, :3, :3] = Rotation.from_rotvec(0.4 * radial).as_matrix() @ X[0, :3, :3]
    b = inverse_kinematics(rhino, Xb, seed=q[:1], method="numeric")
    _, rot = pose_errors(forward_kinematics(rhino, b.q), Xb)
    assert not b.ok[0] and rot[0] > 0.1      # the pose FK gives misses the orientation
    # the tool axis could not be met: rot_error is the angle between the tool z axes
    z, zb = forward_kinematics(rhino, b.q)[0, :3, 2], Xb[0, :3, 2]
    assert b.rot_error[0] == pytest.approx(np.arccos(np.clip(z @ zb, -1, 1)), abs=1e-7)
    assert b.rot_error[0] > 1e-3

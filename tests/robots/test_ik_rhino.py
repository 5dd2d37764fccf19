"""Closed-form IK of the Rhino XR-3: round trips per branch, off-plane and out-of-reach
targets reported with the right amounts, batch = loop."""

from dataclasses import replace

import numpy as np
import pytest

from coopsim.errors import InputError
from coopsim.robots import forward_kinematics, joint_frames, load_model
from coopsim.robots.ik_rhino import BRANCHES, is_rhino_like, rhino_ik, rhino_ik_kernel
from coopsim.spatial import matrices_from_axis_angle, pose_errors
from robots_helpers import rot_x, rot_z, tx, tz


@pytest.fixture(scope="module")
def rhino():
    return load_model("rhino_xr3")


@pytest.fixture(scope="module")
def random_targets(rhino):
    rng = np.random.default_rng(11)
    q = rng.uniform(rhino.q_min, rhino.q_max, (50_000, 5))
    return q, forward_kinematics(rhino, q)


def test_is_rhino_like(rhino):
    assert is_rhino_like(rhino)
    assert not is_rhino_like(load_model("puma560"))
    assert not is_rhino_like(replace(rhino, alpha=rhino.alpha * np.array([-1, 1, 1, 1, 1])))
    assert not is_rhino_like(replace(rhino, d=rhino.d + np.array([0, 0.01, 0, 0, 0])))
    assert not is_rhino_like(replace(rhino, convention="modified"))


@pytest.mark.parametrize("b", range(4))
def test_round_trip_per_branch(rhino, random_targets, b):
    q, X = random_targets
    r = rhino_ik(rhino, X, branch=BRANCHES[b])
    assert np.all(r.branch == b)
    assert r.ok.sum() >= 10_000                      # at least 10,000 solved on this branch
    assert np.all(r.pos_error[r.ok] < 1e-9) and np.all(r.rot_error[r.ok] < 1e-9)
    # an independent check of the solver's own error figures
    dp, dr = pose_errors(forward_kinematics(rhino, r.q[r.ok]), X[r.ok])
    assert dp.max() < 1e-9 and dr.max() < 1e-9
    # elbow up means q3 > 0 (the elbow above the shoulder-wrist line): branch b's sign
    assert np.all(np.sign(r.q[r.ok, 2]) * (1 if b % 2 == 0 else -1) >= 0)


def test_seeded_solution_returns_the_configuration(rhino, random_targets):
    q, X = random_targets
    r = rhino_ik(rhino, X, seed=q)
    assert r.ok.all()
    dq = np.abs(r.q - q).max(axis=1)
    # exact up to the conditioning near the stretched elbow (arccos near 1)
    assert np.mean(dq < 1e-9) > 0.999 and dq.max() < 1e-5


def test_all_kernel_branches_reproduce_the_target(rhino, random_targets):
    q, X = random_targets
    qb, reach, within, excess, off = rhino_ik_kernel(
        X[:2000, :3, :3], X[:2000, :3, 3], rhino.d[0], rhino.a[1], rhino.a[2], rhino.a[3],
        rhino.d[4], rhino.theta, rhino.q_min, rhino.q_max, np.zeros(2000))
    assert qb.shape == (2000, 4, 5) and reach.shape == within.shape == (2000, 4)
    assert np.all(off < 1e-9)
    for b in range(4):
        good = reach[:, b] & within[:, b]
        dp, dr = pose_errors(forward_kinematics(rhino, qb[good, b]), X[:2000][good])
        assert dp.max() < 1e-9 and dr.max() < 1e-9
        assert rhino.within_limits(qb[good, b]).all()


def test_no_seed_picks_first_valid_branch(rhino, random_targets):
    q, X = random_targets
    r = rhino_ik(rhino, X[:500])
    r0 = rhino_ik(rhino, X[:500], branch=0)
    np.testing.assert_array_equal(r.branch[r0.ok], 0)


def test_general_rhino_structure_with_base_tool_offsets(rhino):
    m = replace(rhino, theta=np.array([0.1, -0.2, 0.3, 0.05, -0.4]),
                a=rhino.a + np.array([0, 0, 0, 0, 0.01]),
                alpha=rhino.alpha + np.array([0, 0, 0, 0, 0.3]),
                X_base=tz(0.02) @ rot_z(np.pi / 3), X_tool=tz(0.04) @ rot_x(0.2) @ tx(0.01))
    assert is_rhino_like(m)
    q = np.random.default_rng(12).uniform(m.q_min, m.q_max, (10_000, 5))
    X = forward_kinematics(m, q)
    r = rhino_ik(m, X, seed=q)
    assert r.ok.all()
    assert r.pos_error.max() < 1e-9 and r.rot_error.max() < 1e-9


@pytest.mark.parametrize("delta_deg", [0.01, 1.0, 10.0, 45.0, 80.0])
def test_off_plane_orientation_reports_the_angle(rhino, delta_deg):
    rng = np.random.default_rng(13)
    q = rng.uniform(np.maximum(rhino.q_min, -2), np.minimum(rhino.q_max, 2), (200, 5))
    X = forward_kinematics(rhino, q)
    r3 = X[:, :3, 2]
    m = np.stack([-np.sin(q[:, 0]), np.cos(q[:, 0]), np.zeros(len(q))], axis=1)  # plane normal
    u = np.cross(r3, m)
    u /= np.linalg.norm(u, axis=1, keepdims=True)   # in the plane, perpendicular to r3
    delta = np.radians(delta_deg)
    X_off = X.copy()
    X_off[:, :3, :3] = matrices_from_axis_angle(u * delta) @ X[:, :3, :3]
    r = rhino_ik(rhino, X_off, seed=q)
    assert not r.ok.any()
    np.testing.assert_allclose(r.orientation_off, delta, atol=1e-12)
    assert r.reachable.all()
    # q realises the projected orientation: same point, approach vector back in the plane
    X_got = forward_kinematics(rhino, r.q)
    np.testing.assert_allclose(X_got[:, :3, 3], X[:, :3, 3], atol=1e-9)
    np.testing.assert_allclose(X_got[:, :3, 2], r3, atol=1e-9)
    assert np.all(r.rot_error >= delta - 1e-9)


def test_plane_tolerance_is_a_parameter(rhino):
    X = forward_kinematics(rhino, [0.3, -0.5, 0.8, 0.2, 0.1])
    m = np.array([-np.sin(0.3), np.cos(0.3), 0.0])
    u = np.cross(X[0, :3, 2], m)
    X[0, :3, :3] = matrices_from_axis_angle(u / np.linalg.norm(u) * 1e-4) @ X[0, :3, :3]
    assert not rhino_ik(rhino, X).ok[0]
    assert rhino_ik(rhino, X, plane_tol=1e-3, accept_tol=1e-3).ok[0]


@pytest.mark.parametrize("delta", [1e-6, 0.001, 0.05, 0.3])
def test_unreachable_reports_the_excess_distance(rhino, delta):
    rng = np.random.default_rng(14)
    n = 50
    q = np.zeros((n, 5))                  # stretched arm (q2 = q3 = q4 = 0), any waist/roll
    q[:, 0] = rng.uniform(-3, 3, n)
    q[:, 4] = rng.uniform(-3, 3, n)
    X = forward_kinematics(rhino, q)
    f = joint_frames(rhino, q)
    d = f[:, 3, :3, 3] - f[:, 1, :3, 3]   # shoulder (frame 1) to wrist pitch axis (frame 3)
    np.testing.assert_allclose(np.linalg.norm(d, axis=1), rhino.a[1] + rhino.a[2], atol=1e-12)
    X_far = X.copy()
    X_far[:, :3, 3] += delta * d / np.linalg.norm(d, axis=1, keepdims=True)
    r = rhino_ik(rhino, X_far, seed=q)
    assert not r.ok.any() and not r.reachable.any()
    np.testing.assert_allclose(r.reach_excess, delta, rtol=1e-6, atol=1e-12)
    # nearest solution: the stretched arm pointing at the target
    np.testing.assert_allclose(r.q, q, atol=1e-6)
    np.testing.assert_allclose(r.pos_error, delta, rtol=1e-6)


def test_reachable_targets_have_zero_excess(rhino, random_targets):
    q, X = random_targets
    r = rhino_ik(rhino, X[:1000], seed=q[:1000])
    assert np.all(r.reach_excess == 0.0) and np.all(r.orientation_off < 1e-9)


def test_singular_waist(rhino):
    # target on the base axis, approach vertical: any waist angle works, the seed's is kept
    X = np.eye(4)
    X[:3, :3] = np.diag([1.0, -1.0, -1.0])          # tool axis down
    X[:3, 3] = [0.0, 0.0, 0.25]
    for q1 in (-1.0, 0.4):
        r = rhino_ik(rhino, X, seed=[q1, 0, 0, 0, 0])
        assert r.ok[0] and r.q[0, 0] == pytest.approx(q1)
        assert r.pos_error[0] < 1e-9 and r.rot_error[0] < 1e-9
    # on the axis with a horizontal approach vector: the plane must contain it
    Xh = np.eye(4)
    # approach along (cos .7, sin .7, 0): 90 deg about y (z -> x), then 0.7 about z
    Xh[:3, :3] = rot_z(0.7)[:3, :3] @ matrices_from_axis_angle([0.0, np.pi / 2, 0.0])
    Xh[:3, 3] = [0.0, 0.0, 0.45]
    r = rhino_ik(rhino, Xh)
    assert r.ok[0] and r.pos_error[0] < 1e-9 and r.rot_error[0] < 1e-9
    assert np.isclose(np.cos(r.q[0, 0] - 0.7) ** 2, 1.0)


def test_joint_limits_respected_and_reported(rhino, random_targets):
    q, X = random_targets
    tight = replace(rhino, q_min=np.radians([-180, -150, 0, -150, -180]),
                    q_max=np.radians([180, 60, 165, 150, 180]))
    r = rhino_ik(tight, X[:5000], seed=q[:5000])
    assert tight.within_limits(r.q[r.ok]).all()
    assert r.ok.mean() > 0.3               # the elbow-up twin serves where q3 < 0 is barred
    assert np.all(r.q[r.ok, 2] >= -1e-9)
    assert np.all(r.within_limits == tight.within_limits(r.q))
    assert not r.ok[~r.within_limits].any()


def test_wrapping_toward_seed(rhino):
    # roll limits are +-270 deg: a seed near +250 deg gets 250 deg, not -110 deg
    q = np.radians([[10, -30, 40, 20, 250]])
    X = forward_kinematics(rhino, q)
    np.testing.assert_allclose(rhino_ik(rhino, X, seed=q).q, q, atol=1e-9)
    q_alt = q.copy()
    q_alt[0, 4] -= 2 * np.pi
    np.testing.assert_allclose(rhino_ik(rhino, X, seed=q_alt).q, q_alt, atol=1e-9)


def test_batch_equals_loop(rhino, random_targets):
    q, X = random_targets
    seed = q[:40] + 0.1
    batch = rhino_ik(rhino, X[:40], seed=seed)
    for k in range(40):
        one = rhino_ik(rhino, X[k], seed=seed[k])
        np.testing.assert_allclose(one.q[0], batch.q[k], atol=1e-14)
        assert one.branch[0] == batch.branch[k] and one.ok[0] == batch.ok[k]


def test_bad_input(rhino):
    with pytest.raises(InputError, match="unknown branch 'up': use one of front_up"):
        rhino_ik(rhino, np.eye(4), branch="up")
    with pytest.raises(InputError, match=r"branch must be a name .* or an index 0-3, got 7"):
        rhino_ik(rhino, np.eye(4), branch=7)
    with pytest.raises(InputError, match="does not have the Rhino XR-3 structure"):
        rhino_ik(load_model("puma560"), np.eye(4))
    X = np.broadcast_to(forward_kinematics(rhino, np.zeros(5)), (5000, 4, 4)).copy()
    X[4500, :3, 0] *= -1
    with pytest.raises(InputError, match=r"^X_BT\[4500\]: determinant -1\.000: a reflection"):
        rhino_ik(rhino, X)
    with pytest.raises(InputError, match=r"seed must have shape \(5,\) or \(5000, 5\)"):
        rhino_ik(rhino, X, seed=np.zeros((3, 5)))


def test_validation_switch_changes_nothing_on_valid_input(rhino, random_targets):
    q, X = random_targets
    a = rhino_ik(rhino, X[:5000], seed=q[:5000])
    b = rhino_ik(rhino, X[:5000], seed=q[:5000], validate=False)
    np.testing.assert_array_equal(a.q, b.q)
    np.testing.assert_array_equal(a.ok, b.ok)

"""Homogeneous transforms: build, compose, invert, apply (against hand-worked values)."""

import numpy as np
import pytest

from coopsim.spatial import (apply_transforms, compose, invert_transforms, pose_errors,
                             rotation_angle_between, transforms_from,
                             transforms_from_pos_rot)


def rot_z(t):
    c, s = np.cos(t), np.sin(t)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1.0]])


def random_transforms(rng, N):
    from scipy.spatial.transform import Rotation
    return transforms_from(Rotation.random(N, random_state=rng).as_matrix(),
                           rng.normal(size=(N, 3)))


def test_transforms_from_places_blocks_and_broadcasts():
    X = transforms_from(rot_z(0.3), [1.0, 2.0, 3.0])
    assert X.shape == (4, 4)
    np.testing.assert_array_equal(X[:3, :3], rot_z(0.3))
    np.testing.assert_array_equal(X[:3, 3], [1, 2, 3])
    np.testing.assert_array_equal(X[3], [0, 0, 0, 1])
    Xb = transforms_from(rot_z(0.3), np.arange(12.0).reshape(4, 3))
    assert Xb.shape == (4, 4, 4)
    np.testing.assert_array_equal(Xb[2, :3, 3], [6, 7, 8])
    np.testing.assert_array_equal(transforms_from(), np.eye(4))


def test_apply_hand_computed():
    # 90 deg about z then shift (1, 0, 0): point (1, 0, 0) -> (1, 1, 0)
    X = transforms_from(rot_z(np.pi / 2), [1.0, 0.0, 0.0])
    np.testing.assert_allclose(apply_transforms(X, [1.0, 0.0, 0.0]), [1.0, 1.0, 0.0],
                               atol=1e-15)


def test_compose_is_left_to_right_and_matches_point_chaining():
    rng = np.random.default_rng(0)
    X_AB, X_BC = random_transforms(rng, 50), random_transforms(rng, 50)
    pts = rng.normal(size=(50, 3))
    X_AC = compose(X_AB, X_BC)
    np.testing.assert_allclose(apply_transforms(X_AC, pts),
                               apply_transforms(X_AB, apply_transforms(X_BC, pts)), atol=1e-12)
    np.testing.assert_array_equal(compose(), np.eye(4))


def test_invert_against_general_inverse_and_identity():
    rng = np.random.default_rng(1)
    X = random_transforms(rng, 100)
    Xi = invert_transforms(X)
    np.testing.assert_allclose(Xi, np.linalg.inv(X), atol=1e-12)
    np.testing.assert_allclose(X @ Xi, np.broadcast_to(np.eye(4), X.shape), atol=1e-12)


def test_transforms_from_pos_rot_kinds_agree():
    p = [0.1, 0.2, 0.3]
    X_e = transforms_from_pos_rot(p, [np.pi / 2, 0, 0], "euler")
    X_a = transforms_from_pos_rot(p, [0, 0, np.pi / 2], "axis")
    X_q = transforms_from_pos_rot(p, [0, 0, np.sin(np.pi / 4), np.cos(np.pi / 4)], "quat")
    X_m = transforms_from_pos_rot(p, rot_z(np.pi / 2), "matrix")
    for X in (X_e, X_a, X_q):
        np.testing.assert_allclose(X, X_m, atol=1e-15)


def test_transforms_from_pos_rot_bad_kind():
    with pytest.raises(ValueError, match="unknown rotation kind 'euler2'"):
        transforms_from_pos_rot([0, 0, 0], [0, 0, 0], "euler2")


def test_rotation_angle_and_pose_errors():
    angles = np.array([0.0, 1e-9, 0.5, np.pi / 2, 3.0, np.pi])
    R = np.stack([rot_z(t) for t in angles])
    np.testing.assert_allclose(rotation_angle_between(np.eye(3), R), angles, atol=1e-15)
    Xa = transforms_from(np.eye(3), [0.0, 0.0, 0.0])
    Xb = transforms_from(rot_z(0.25), [3.0, 4.0, 0.0])
    dp, dr = pose_errors(Xa, Xb)
    assert dp == pytest.approx(5.0) and dr == pytest.approx(0.25)


def test_cross3_is_np_cross_bit_for_bit():
    from coopsim.spatial import cross3
    rng = np.random.default_rng(7)
    for sa, sb in [((50, 3), (50, 3)), ((7, 5, 3), (7, 5, 3)), ((7, 1, 3), (7, 5, 3)),
                   ((3,), (9, 3)), ((3,), (3,))]:
        a, b = rng.normal(size=sa), rng.normal(size=sb)
        assert np.array_equal(cross3(a, b), np.cross(a, b))
    assert np.array_equal(cross3([1, 0, 0], [0, 1, 0]), [0, 0, 1])

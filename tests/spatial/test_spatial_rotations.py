"""Rotation parameterisations: round trips, continuity, the Euler-rate map."""

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from coopsim.spatial import (DEFAULT_EULER, axis_angle_from_matrices, euler_from_matrices,
                             euler_rate_matrices, matrices_from_axis_angle,
                             matrices_from_euler, matrices_from_quaternions,
                             quaternions_from_matrices, skew)

CONVENTIONS = ["ZYX", "XYZ", "ZYZ", "ZXZ", "xyz", "zyx", "zxz"]


def Rx(t):
    c, s = np.cos(t), np.sin(t)
    return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])


def Ry(t):
    c, s = np.cos(t), np.sin(t)
    return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def Rz(t):
    c, s = np.cos(t), np.sin(t)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def test_default_is_intrinsic_zyx_hand_built():
    assert DEFAULT_EULER == "ZYX"
    a, b, c = 0.3, -0.7, 1.1
    np.testing.assert_allclose(matrices_from_euler([a, b, c]), Rz(a) @ Ry(b) @ Rx(c),
                               atol=1e-15)
    # extrinsic xyz with the same angles is the same matrix (reverse reading)
    np.testing.assert_allclose(matrices_from_euler([c, b, a], "xyz"), Rz(a) @ Ry(b) @ Rx(c),
                               atol=1e-15)


@pytest.mark.parametrize("conv", CONVENTIONS)
def test_euler_round_trip(conv):
    R = Rotation.random(500, random_state=3).as_matrix()
    e = euler_from_matrices(R, conv, continuous=False)
    np.testing.assert_allclose(matrices_from_euler(e, conv), R, atol=1e-12)


def test_axis_angle_and_quaternion_round_trips():
    R = Rotation.random(500, random_state=4).as_matrix()
    r = axis_angle_from_matrices(R, continuous=False)
    assert np.all(np.linalg.norm(r, axis=1) <= np.pi + 1e-12)
    np.testing.assert_allclose(matrices_from_axis_angle(r), R, atol=1e-12)
    q = quaternions_from_matrices(R, continuous=False)
    np.testing.assert_allclose(np.linalg.norm(q, axis=1), 1.0, atol=1e-15)
    np.testing.assert_allclose(matrices_from_quaternions(q), R, atol=1e-12)
    # a hand value: 90 deg about z is [0, 0, sin45, cos45] (scalar last)
    q1 = quaternions_from_matrices(Rz(np.pi / 2))
    np.testing.assert_allclose(np.abs(q1), [0, 0, np.sqrt(0.5), np.sqrt(0.5)], atol=1e-15)
    np.testing.assert_allclose(matrices_from_quaternions(2.0 * q1), Rz(np.pi / 2), atol=1e-15)


def test_zero_quaternion_rejected():
    with pytest.raises(ValueError, match="zero quaternion cannot be normalised"):
        matrices_from_quaternions([0, 0, 0, 0])


def test_continuity_of_converted_sequences():
    # a yaw sweep over 3 turns: raw Euler/axis-angle jump by 2*pi, quaternions flip sign
    t = np.linspace(0.0, 6 * np.pi, 721)
    R = np.stack([Rz(a) @ Rx(0.2) for a in t])
    e = euler_from_matrices(R)
    assert np.max(np.abs(np.diff(e, axis=0))) < 0.1
    np.testing.assert_allclose(e[:, 0] - e[0, 0], t - t[0], atol=1e-9)  # unwrapped yaw
    raw = euler_from_matrices(R, continuous=False)
    assert np.max(np.abs(np.diff(raw, axis=0))) > 6.0  # the jumps that were removed
    q = quaternions_from_matrices(R)
    assert np.all(np.einsum("ij,ij->i", q[1:], q[:-1]) > 0)
    r = axis_angle_from_matrices(np.stack([Rz(a) for a in np.linspace(0, 3 * np.pi, 301)]))
    assert np.max(np.linalg.norm(np.diff(r, axis=0), axis=1)) < 0.1
    np.testing.assert_allclose(matrices_from_axis_angle(r)[-1], Rz(3 * np.pi), atol=1e-12)


@pytest.mark.parametrize("conv", CONVENTIONS)
def test_euler_rate_matrices_against_finite_differences(conv):
    rng = np.random.default_rng(5)
    ang = rng.uniform(-1.2, 1.2, (20, 3))
    rate = rng.normal(size=(20, 3))
    h = 1e-6
    Rp = matrices_from_euler(ang + h * rate, conv)
    Rm = matrices_from_euler(ang - h * rate, conv)
    R = matrices_from_euler(ang, conv)
    W = (Rp - Rm) / (2 * h) @ np.swapaxes(R, 1, 2)          # Rdot R^T = [omega]x (fixed frame)
    omega_fd = np.stack([W[:, 2, 1], W[:, 0, 2], W[:, 1, 0]], axis=1)
    omega = np.einsum("nij,nj->ni", euler_rate_matrices(ang, conv), rate)
    np.testing.assert_allclose(omega, omega_fd, atol=1e-8)


def test_skew_is_cross_product():
    rng = np.random.default_rng(6)
    a, b = rng.normal(size=(10, 3)), rng.normal(size=(10, 3))
    np.testing.assert_allclose(np.einsum("nij,nj->ni", skew(a), b), np.cross(a, b), atol=1e-15)


@pytest.mark.parametrize("bad", ["ZZX", "XYW", "ZyX", "ZY", 3])
def test_bad_convention(bad):
    with pytest.raises(ValueError, match="unknown Euler convention"):
        matrices_from_euler([0, 0, 0], bad)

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


# --- the conversions are coopsim's own (no scipy.spatial at import): checked against
# --- scipy's Rotation, an independent implementation, on random, special and edge cases

ALL_CONVENTIONS = [a + b + c for a in "XYZ" for b in "XYZ" for c in "XYZ"
                   if a != b and b != c]
ALL_CONVENTIONS += [c.lower() for c in ALL_CONVENTIONS]      # 12 intrinsic + 12 extrinsic


def _special_matrices():
    """Identity, half turns about coordinate and skew axes, tiny and near-pi angles,
    gimbal-lock poses: the branches of each conversion."""
    axes = np.array([[1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 0], [1, -1, 1], [0, -1, -1]],
                    dtype=float)
    axes /= np.linalg.norm(axes, axis=1, keepdims=True)
    angles = [0.0, 1e-12, 1e-8, 1e-4, 9e-4, 1.1e-3, 0.5, np.pi / 2, 3.0, np.pi - 1e-9,
              np.pi]
    rv = np.concatenate([ax * t for ax in axes for t in angles]).reshape(-1, 3)
    R = Rotation.from_rotvec(rv).as_matrix()
    lock = np.stack([Rz(0.3) @ Ry(np.pi / 2) @ Rx(0.2), Rz(-1.0) @ Ry(-np.pi / 2),
                     Rz(0.4) @ Rx(0.0) @ Rz(0.5), Rz(0.4) @ Ry(np.pi) @ Rz(-0.3)])
    return np.concatenate([R, lock])


@pytest.mark.parametrize("conv", ALL_CONVENTIONS)
def test_matrices_from_euler_equal_scipy(conv):
    rng = np.random.default_rng(11)
    ang = rng.uniform(-4, 4, (300, 3))
    np.testing.assert_allclose(matrices_from_euler(ang, conv),
                               Rotation.from_euler(conv, ang).as_matrix(), atol=2e-15)


@pytest.mark.parametrize("conv", ALL_CONVENTIONS)
def test_euler_from_matrices_equal_scipy(conv):
    import warnings

    R = np.concatenate([Rotation.random(400, random_state=12).as_matrix(),
                        _special_matrices()])
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")      # scipy's gimbal-lock warning
        ref = Rotation.from_matrix(R).as_euler(conv)
    e = euler_from_matrices(R, conv, continuous=False)
    # the same angles; where an angle is near +-pi the two may sit on either side
    diff = (e - ref + np.pi) % (2 * np.pi) - np.pi
    assert np.max(np.abs(diff)) < 1e-9, conv
    # back to the matrices: exact away from gimbal lock; within the lock test's 1e-7
    # where the second angle is that close to 0 or pi (the third is then set to 0)
    np.testing.assert_allclose(matrices_from_euler(e[:400], conv), R[:400], atol=1e-12)
    np.testing.assert_allclose(matrices_from_euler(e, conv), R, atol=2e-7)


def test_quaternions_and_rotvecs_equal_scipy():
    R = np.concatenate([Rotation.random(1000, random_state=13).as_matrix(),
                        _special_matrices()])
    np.testing.assert_allclose(quaternions_from_matrices(R, continuous=False),
                               Rotation.from_matrix(R).as_quat(), atol=1e-15, rtol=0)
    r = axis_angle_from_matrices(R, continuous=False)
    ref = Rotation.from_matrix(R).as_rotvec()
    # at exactly pi the axis' sign is free: compare the rotations there
    at_pi = np.abs(np.linalg.norm(ref, axis=1) - np.pi) < 1e-6
    np.testing.assert_allclose(r[~at_pi], ref[~at_pi], atol=1e-12, rtol=0)
    np.testing.assert_allclose(matrices_from_axis_angle(r), R, atol=1e-12)
    rng = np.random.default_rng(14)
    rv = np.concatenate([rng.normal(size=(500, 3)) * 2.0,
                         rng.normal(size=(100, 3)) * 1e-4, np.zeros((1, 3))])
    np.testing.assert_allclose(matrices_from_axis_angle(rv),
                               Rotation.from_rotvec(rv).as_matrix(), atol=2e-15)
    quat = rng.normal(size=(500, 4)) * 3.0
    np.testing.assert_allclose(matrices_from_quaternions(quat),
                               Rotation.from_quat(quat).as_matrix(), atol=2e-15)


def test_rotvec_small_angle_series_is_accurate():
    # below 1e-3 rad both directions use Taylor series: compare with the closed forms
    # in extended precision (np.longdouble) around the switch-over
    t = np.array([1e-9, 1e-6, 5e-4, 9.99e-4, 1.001e-3, 2e-3])
    u = np.array([2.0, -1.0, 2.0]) / 3.0
    R = matrices_from_axis_angle(t[:, None] * u)
    tl = t.astype(np.longdouble)
    expected_sin = np.sin(tl)
    np.testing.assert_allclose(R[:, 2, 1] - R[:, 1, 2],
                               (2 * expected_sin * u[0]).astype(float), rtol=1e-13, atol=0)
    r = axis_angle_from_matrices(R, continuous=False)
    np.testing.assert_allclose(np.linalg.norm(r, axis=1), t, rtol=1e-9)


def test_batch_shapes_and_bad_shapes():
    R = Rotation.random(24, random_state=15).as_matrix().reshape(2, 3, 4, 3, 3)
    assert quaternions_from_matrices(R, continuous=False).shape == (2, 3, 4, 4)
    assert axis_angle_from_matrices(R, continuous=False).shape == (2, 3, 4, 3)
    e = euler_from_matrices(R, continuous=False)
    assert e.shape == (2, 3, 4, 3)
    np.testing.assert_allclose(matrices_from_euler(e), R, atol=1e-12)
    assert matrices_from_euler(np.zeros((0, 3))).shape == (0, 3, 3)
    assert euler_from_matrices(np.zeros((0, 3, 3))).shape == (0, 3)
    np.testing.assert_allclose(matrices_from_axis_angle([0.0, 0.0, 0.0]), np.eye(3))
    for fn, bad in ((matrices_from_euler, np.zeros(4)),
                    (euler_from_matrices, np.eye(4)),
                    (matrices_from_axis_angle, np.zeros((2, 2))),
                    (matrices_from_quaternions, np.zeros(3))):
        with pytest.raises(ValueError, match="expected .* of shape"):
            fn(bad)


def test_rotations_module_does_not_import_scipy_spatial():
    import subprocess
    import sys

    code = ("import sys, coopsim.spatial; "
            "print(sorted(m for m in sys.modules if m.startswith('scipy')))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True).stdout.strip()
    assert out == "[]", out

"""Tests of straight-line interpolation between frames, equation (7)."""

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from coopsim.errors import InputError
from coopsim.spatial import (euler_from_matrices, euler_rate_matrices, matrices_from_axis_angle,
                             matrices_from_euler, transforms_from)
from coopsim.trajectory import Timing, cartesian_line, euler_rate_matrices_dot, s_profile
from coopsim.trajectory.cartesian import (euler_alternative, euler_chain, euler_parameters,
                                          rotation_chain_kinematics)

from traj_helpers import fd_derivative, fd_twist

CONVENTIONS = ["ZYX", "XYZ", "ZYZ", "YXY", "zyx", "xyz", "zxz", "yzx"]


def _frame(angles, p, conv="ZYX"):
    return transforms_from(matrices_from_euler(angles, conv), p)


@pytest.mark.parametrize("conv", CONVENTIONS)
def test_euler_chain_matches_spatial(conv):
    th = np.random.default_rng(1).uniform(-3, 3, (20, 3))
    R, E = euler_chain(th, conv)
    np.testing.assert_allclose(R, Rotation.from_euler(conv, th).as_matrix(), atol=1e-14)
    np.testing.assert_allclose(E, euler_rate_matrices(th, conv), atol=1e-14)


@pytest.mark.parametrize("conv", CONVENTIONS)
def test_euler_rate_matrices_dot_against_finite_differences(conv):
    t = np.linspace(0.0, 1.0, 7)
    a0, a1 = np.array([0.3, -0.4, 1.2]), np.array([-0.8, 0.5, 0.7])
    angles = lambda tt: a0 + np.sin(tt)[:, None] * a1  # noqa: E731
    rates = np.cos(t)[:, None] * a1
    Ed = euler_rate_matrices_dot(angles(t), rates, conv)
    fd = fd_derivative(lambda tt: euler_rate_matrices(angles(tt), conv), t)
    np.testing.assert_allclose(Ed, fd, atol=1e-8)


@pytest.mark.parametrize("conv", CONVENTIONS)
def test_euler_alternative_is_the_same_rotation(conv):
    th = np.random.default_rng(2).uniform(-3, 3, (10, 3))
    np.testing.assert_allclose(matrices_from_euler(euler_alternative(th, conv), conv),
                               matrices_from_euler(th, conv), atol=1e-14)


def test_euler_parameters_take_the_short_way():
    # yaw 170 deg to yaw -170 deg: 20 deg the short way, not 340 deg
    ref = np.radians([170.0, 10.0, -5.0])
    R2 = matrices_from_euler(np.radians([-170.0, 10.0, -5.0]))
    th = euler_parameters(R2, reference=ref)
    np.testing.assert_allclose(np.degrees(th), [190.0, 10.0, -5.0], atol=1e-9)
    np.testing.assert_allclose(matrices_from_euler(th), R2, atol=1e-14)
    # the other branch is nearer: (a + pi, pi - b, c + pi) of the principal angles
    ref = np.radians([170.0, 170.0, 170.0])
    R3 = matrices_from_euler(np.radians([-10.0, 10.0, -10.0]))
    th = euler_parameters(R3, reference=ref)
    np.testing.assert_allclose(np.degrees(th), [170.0, 170.0, 170.0], atol=1e-9)


def test_euler_line_is_equation_7():
    a1, a2 = np.array([0.2, -0.3, 0.4]), np.array([1.1, 0.5, -0.6])
    p1, p2 = np.array([0.1, 0.2, 0.3]), np.array([0.6, -0.1, 0.5])
    tm = Timing(0.4, 1.2, 2.0)
    t = np.linspace(0.0, 2.0, 201)
    X, _, _ = cartesian_line(_frame(a1, p1), _frame(a2, p2), t, tm)
    S = s_profile(t, 0.4, 1.2, 2.0)[0][:, None]
    x1, x2 = np.concatenate([p1, a1]), np.concatenate([p2, a2])
    expected = x1 * (1 - S) + x2 * S
    got = np.concatenate([X[:, :3, 3], euler_from_matrices(X[:, :3, :3], "ZYX")], axis=1)
    np.testing.assert_allclose(got, expected, atol=1e-12)


def test_axis_line_turns_about_one_fixed_axis():
    u = np.array([1.0, 2.0, -2.0]) / 3.0
    R1 = matrices_from_euler([0.3, 0.2, -0.1])
    R2 = R1 @ matrices_from_axis_angle(u * np.pi / 2)
    X1, X2 = transforms_from(R1, [0, 0, 0]), transforms_from(R2, [0.2, 0, 0])
    t = np.linspace(0.0, 3.0, 301)
    X, V, _ = cartesian_line(X1, X2, t, Timing(1.0, 2.0, 3.0), rotation="axis")
    rel = Rotation.from_matrix(R1.T @ X[:, :3, :3]).as_rotvec()
    S = s_profile(t, 1.0, 2.0, 3.0)[0]
    np.testing.assert_allclose(rel, S[:, None] * u * np.pi / 2, atol=1e-12)
    # the angular velocity stays along the fixed axis R1 u (in the reference frame)
    w = V[:, 3:]
    np.testing.assert_allclose(np.cross(w, R1 @ u), 0.0, atol=1e-12)


def test_euler_line_wanders_off_the_axis():
    # the same 90 deg turn about a skew axis: Euler interpolation is not about one axis
    u = np.array([1.0, 2.0, -2.0]) / 3.0
    R2 = matrices_from_axis_angle(u * np.pi / 2)
    t = np.linspace(0.0, 3.0, 31)
    X, _, _ = cartesian_line(np.eye(4), transforms_from(R2), t, Timing(1.0, 2.0, 3.0))
    rv = Rotation.from_matrix(X[1:-1, :3, :3]).as_rotvec()
    off_axis = np.linalg.norm(np.cross(rv / np.linalg.norm(rv, axis=1)[:, None], u), axis=1)
    assert off_axis.max() > 0.05
    np.testing.assert_allclose(X[-1, :3, :3], R2, atol=1e-12)  # but it ends at the goal


@pytest.mark.parametrize("rotation", ["euler", "axis"])
@pytest.mark.parametrize("conv", ["ZYX", "zxz"])
def test_line_twist_and_acceleration_against_finite_differences(rotation, conv):
    X1 = _frame([0.4, -0.6, 0.9], [0.1, 0.0, 0.2])
    X2 = _frame([-0.5, 0.7, 1.6], [0.4, 0.3, -0.1])
    tm = Timing(0.5, 1.5, 2.5)
    t = np.linspace(0.05, 2.45, 97)
    t = t[np.min(np.abs(t[:, None] - np.array([0.5, 1.5])), axis=1) > 1e-3]
    line = lambda tt: cartesian_line(X1, X2, tt, tm, rotation, conv)  # noqa: E731
    X, V, A = line(t)
    np.testing.assert_allclose(V, fd_twist(lambda tt: line(tt)[0], t), atol=1e-8)
    np.testing.assert_allclose(A, fd_derivative(lambda tt: line(tt)[1], t), atol=1e-7)


def test_rotation_chain_kinematics_against_finite_differences():
    rng = np.random.default_rng(3)
    R0 = matrices_from_euler([0.1, 0.2, 0.3])
    axes = rng.normal(size=(1, 3, 3))
    t = np.linspace(0.0, 1.0, 9)

    def chain(tt):
        s = np.stack([np.sin(tt), tt**2, np.cos(2 * tt)], axis=1)
        sd = np.stack([np.cos(tt), 2 * tt, -2 * np.sin(2 * tt)], axis=1)
        sdd = np.stack([-np.sin(tt), 2 + 0 * tt, -4 * np.cos(2 * tt)], axis=1)
        return rotation_chain_kinematics(R0, np.repeat(axes, len(tt), 0), s, sd, sdd)

    R, w, alpha = chain(t)
    X = lambda tt: transforms_from(chain(tt)[0])  # noqa: E731
    np.testing.assert_allclose(w, fd_twist(X, t)[:, 3:], atol=1e-8)
    np.testing.assert_allclose(alpha, fd_derivative(lambda tt: chain(tt)[1], t), atol=1e-7)


def test_line_bad_input():
    with pytest.raises(InputError, match=r"^rotation: unknown rotation option 'quat'"):
        cartesian_line(np.eye(4), np.eye(4), [0.0], Timing(1, 1, 2), rotation="quat")
    with pytest.raises(InputError, match=r"^convention: unknown Euler convention 'ZZX'"):
        cartesian_line(np.eye(4), np.eye(4), [0.0], Timing(1, 1, 2), convention="ZZX")
    with pytest.raises(InputError, match=r"^X1: expected one pose of shape \(4, 4\)"):
        cartesian_line(np.stack([np.eye(4)] * 2), np.eye(4), [0.0], Timing(1, 1, 2))

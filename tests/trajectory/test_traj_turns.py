"""Turns of 180 degrees or more (ViaPoint.turn): the path turns the way and the angle
given, with either rotation option; checked against the rotation at mid-path, the angle
integrated from the angular velocity, and finite differences of the sampled frames."""

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from coopsim.errors import InputError
from coopsim.spatial import matrices_from_axis_angle
from coopsim.trajectory.path import CartesianPath, ViaPoint

TIMING = (0.5, 1.5, 2.0)          # symmetric: S = 0.5 at t = 1


def _frames(angle_deg, axis, R0=None):
    R0 = np.eye(3) if R0 is None else R0
    a = np.asarray(axis, float) / np.linalg.norm(axis)
    w = a * np.radians(angle_deg)
    X0 = np.eye(4)
    X0[:3, :3] = R0
    X0[:3, 3] = [0.1, 0.2, 0.3]
    X1 = X0.copy()
    X1[:3, :3] = matrices_from_axis_angle(w) @ R0
    return X0, X1, w


def _path(angle_deg, rotation, axis=(1, 0, 0), R0=None, turn=True):
    X0, X1, w = _frames(angle_deg, axis, R0)
    return CartesianPath(X0, [ViaPoint(X1, timing=TIMING, turn=w if turn else None)],
                         rotation=rotation), X0, X1, w


def _omega_integral(path, axis, n=4001):
    """The angle turned about ``axis`` (reference frame) and the whole angle turned, both
    integrated from the path's angular velocity."""
    t = np.linspace(0.0, path.duration, n)
    s = path.evaluate(t)
    a = np.asarray(axis, float) / np.linalg.norm(axis)
    along = s.V[:, 3:] @ a
    total = np.trapezoid(np.linalg.norm(s.V[:, 3:], axis=1), t)
    return np.trapezoid(along, t), total, s


@pytest.mark.parametrize("rotation", ["axis", "euler"])
def test_200_degrees_turns_200_and_is_at_100_mid_path(rotation):
    path, X0, X1, _ = _path(200.0, rotation)
    s = path.evaluate(np.array([0.0, 1.0, 2.0]))
    np.testing.assert_allclose(s.X[-1], X1, atol=1e-12)
    rel = Rotation.from_matrix(X0[:3, :3].T @ s.X[1, :3, :3]).as_rotvec()
    np.testing.assert_allclose(rel, [np.radians(100.0), 0, 0], atol=1e-9)   # +100 deg
    along, total, _ = _omega_integral(path, (1, 0, 0))
    assert along == pytest.approx(np.radians(200.0), rel=1e-5)
    assert total == pytest.approx(np.radians(200.0), rel=1e-5)


def test_without_the_turn_the_same_frames_take_the_short_way():
    path, X0, X1, _ = _path(200.0, "axis", turn=False)
    along, _, _ = _omega_integral(path, (1, 0, 0))
    assert along == pytest.approx(np.radians(-160.0), rel=1e-5)


@pytest.mark.parametrize("rotation", ["axis", "euler"])
def test_360_degrees_is_a_full_turn_that_ends_where_it_started(rotation):
    path, X0, X1, _ = _path(360.0, rotation, axis=(0, 0, 1))
    assert not path._still[0]
    s = path.evaluate(np.array([0.0, 1.0, 2.0]))
    np.testing.assert_allclose(s.X[-1], X0, atol=1e-12)
    np.testing.assert_allclose(s.X[1, :3, :3], matrices_from_axis_angle(
        np.array([0, 0, np.pi])), atol=1e-9)                 # half way round at mid-path
    along, total, _ = _omega_integral(path, (0, 0, 1))
    assert along == pytest.approx(2 * np.pi, rel=1e-5)
    assert total == pytest.approx(2 * np.pi, rel=1e-5)


def test_negative_and_multiple_turns_about_a_skew_axis_from_a_turned_frame():
    R0 = matrices_from_axis_angle(np.array([0.3, -0.5, 0.8]))
    axis = (1.0, 2.0, -0.5)
    path, X0, X1, w = _path(-540.0, "axis", axis=axis, R0=R0)
    s = path.evaluate(np.array([2.0]))
    np.testing.assert_allclose(s.X[0], X1, atol=1e-12)
    along, total, _ = _omega_integral(path, axis)
    assert along == pytest.approx(np.radians(-540.0), rel=1e-5)   # about a fixed axis
    assert total == pytest.approx(np.radians(540.0), rel=1e-5)


def test_euler_turn_about_a_skew_axis_ends_right_and_winds_on():
    R0 = matrices_from_axis_angle(np.array([0.2, 0.1, -0.3]))
    path, X0, X1, _ = _path(360.0, "euler", axis=(0.3, 0.4, 1.0), R0=R0)
    s = path.evaluate(np.array([2.0]))
    np.testing.assert_allclose(s.X[0], X1, atol=1e-10)
    # the Euler angles change (by whole turns: the same frame again), not a stand-still
    d = path.points[1, 3:] - path.points[0, 3:]
    assert np.abs(d).sum() > np.pi
    _, total, _ = _omega_integral(path, (0.3, 0.4, 1.0))
    assert total > 1.5 * np.pi


@pytest.mark.parametrize("rotation", ["axis", "euler"])
def test_twists_of_a_turn_match_finite_differences(rotation):
    path, *_ = _path(300.0, rotation, axis=(0.2, -1.0, 0.4),
                     R0=matrices_from_axis_angle(np.array([0.4, 0.2, 0.1])))
    dt = 1e-5
    t = np.linspace(0.1, 1.9, 37) + 0.013      # away from the ramps' switching times
    a, b, c = (path.evaluate(t + k * dt) for k in (-1, 0, 1))
    dR = (c.X[:, :3, :3] - a.X[:, :3, :3]) / (2 * dt)
    W = dR @ np.swapaxes(b.X[:, :3, :3], 1, 2)
    w_fd = np.stack([W[:, 2, 1], W[:, 0, 2], W[:, 1, 0]], axis=1)
    np.testing.assert_allclose(b.V[:, 3:], w_fd, atol=1e-6)
    al_fd = (c.V[:, 3:] - a.V[:, 3:]) / (2 * dt)
    np.testing.assert_allclose(b.A[:, 3:], al_fd, atol=1e-5)


def test_a_turn_that_does_not_join_the_frames_is_refused():
    X0, X1, w = _frames(200.0, (1, 0, 0))
    with pytest.raises(InputError, match=r"^vias\[0\]\.turn: the turn does not take the "
                                         r"previous frame to this one"):
        CartesianPath(X0, [ViaPoint(X1, timing=TIMING, turn=-w)], rotation="axis")
    with pytest.raises(InputError, match=r"^vias\[0\]\.turn: expected a rotation vector"):
        CartesianPath(X0, [ViaPoint(X1, timing=TIMING, turn=np.zeros(2))])

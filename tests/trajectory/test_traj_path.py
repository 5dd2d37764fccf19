"""Tests of paths through via points (stop and blend modes)."""

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from coopsim.errors import InputError
from coopsim.spatial import matrices_from_axis_angle, matrices_from_euler, transforms_from
from coopsim.trajectory import CartesianPath, Timing, ViaPoint, s_profile, time_grid

from traj_helpers import away_from, fd_derivative, fd_twist


def _frame(angles, p):
    return transforms_from(matrices_from_euler(angles), p)


X0 = _frame([0.0, 0.0, 0.0], [0.0, 0.0, 0.0])
VIAS = [
    ViaPoint(_frame([0.5, 0.2, -0.3], [0.3, 0.0, 0.1]), v_max=0.2, a_max=0.5, w_max=0.5,
             alpha_max=1.0, name="A"),
    ViaPoint(_frame([1.0, -0.2, 0.3], [0.3, 0.3, 0.1]), timing=(0.5, 1.5, 2.0)),
    ViaPoint(_frame([1.4, 0.1, 0.2], [0.0, 0.3, 0.3]), timing=Timing(0.6, 1.4, 2.0)),
]


def _switch_times(path):
    """Every instant where some segment's acceleration jumps."""
    out = []
    for (start, _), tm in zip(path.segment_times, path.timings):
        out += [start, start + tm.T1, start + tm.T2, start + tm.Tf]
    return out


@pytest.mark.parametrize("mode", ["stop", "blend"])
@pytest.mark.parametrize("rotation", ["euler", "axis"])
def test_twist_and_acceleration_against_finite_differences(mode, rotation):
    path = CartesianPath(X0, VIAS, mode=mode, rotation=rotation)
    t = np.linspace(path.t0 + 0.01, path.t_end - 0.01, 613)
    s = path.evaluate(t)
    np.testing.assert_allclose(s.V, fd_twist(lambda tt: path.evaluate(tt).X, t), atol=1e-8)
    ok = away_from(t, _switch_times(path), 1e-4)
    fd_acc = fd_derivative(lambda tt: path.evaluate(tt).V, t)
    np.testing.assert_allclose(s.A[ok], fd_acc[ok], atol=1e-7)


@pytest.mark.parametrize("rotation", ["euler", "axis"])
def test_stop_mode_rests_exactly_at_each_via(rotation):
    path = CartesianPath(X0, VIAS, mode="stop", rotation=rotation)
    s = path.evaluate(path.via_times)
    for k, via in enumerate(VIAS):
        np.testing.assert_allclose(s.X[k], via.X, atol=1e-12)
    np.testing.assert_allclose(s.V, 0.0, atol=1e-12)  # at rest (up to rounding of times)
    np.testing.assert_allclose(path.duration, sum(tm.Tf for tm in path.timings))
    # segments back to back
    np.testing.assert_allclose(path.segment_times[1:, 0], path.segment_times[:-1, 1])


@pytest.mark.parametrize("rotation", ["euler", "axis"])
def test_blend_mode_does_not_stop_and_cuts_the_corner(rotation):
    stop = CartesianPath(X0, VIAS, mode="stop", rotation=rotation)
    blend = CartesianPath(X0, VIAS, mode="blend", rotation=rotation)
    # duration shortened by the overlaps, each capped by the adjacent ramps
    caps = [min(a.decel_time, b.accel_time) for a, b in zip(blend.timings, blend.timings[1:])]
    np.testing.assert_allclose(blend.blend_times, caps)
    assert blend.duration == pytest.approx(stop.duration - sum(caps))
    t = time_grid(blend.duration, 1000.0)
    s = blend.evaluate(t)
    speed = np.linalg.norm(s.V, axis=1)
    assert speed[1:-1].min() > 0  # never at rest between start and end
    assert np.abs(np.diff(s.V, axis=0)).max() < 2e-3  # continuous velocity at 1 kHz
    for k in range(len(VIAS) - 1):  # intermediate via points are not reached
        assert np.linalg.norm(s.X[:, :3, 3] - VIAS[k].X[:3, 3], axis=1).min() > 1e-3
    np.testing.assert_allclose(s.X[-1], VIAS[-1].X, atol=1e-12)  # the last one is


def test_blend_time_is_capped_and_radius_bounds_the_deviation():
    bt = CartesianPath(X0, VIAS, mode="blend", blend_time=0.2)
    np.testing.assert_allclose(bt.blend_times, [0.2, 0.2])
    big = CartesianPath(X0, VIAS, mode="blend", blend_time=10.0)
    np.testing.assert_allclose(big.blend_times,
                               CartesianPath(X0, VIAS, mode="blend").blend_times)
    r = 0.01
    br = CartesianPath(X0, VIAS, mode="blend", blend_radius=r)
    s = br.evaluate(time_grid(br.duration, 1000.0))
    for k in range(len(VIAS) - 1):
        via_t = br.segment_times[k, 1]
        # the blend begins when the incoming segment still has r to go, at most
        b = br.blend_times[k]
        start_b = br.evaluate([via_t - b]).X[0, :3, 3]
        assert np.linalg.norm(start_b - VIAS[k].X[:3, 3]) <= r * (1 + 1e-9)
        d = np.linalg.norm(s.X[:, :3, 3] - VIAS[k].X[:3, 3], axis=1).min()
        assert 0 < d <= 2 * r


def test_axis_option_stays_on_the_axis_through_90_degree_vias():
    u = np.array([0.0, 0.6, 0.8])
    R0 = matrices_from_euler([0.2, -0.1, 0.4])
    start = transforms_from(R0, [0.0, 0.0, 0.0])
    vias = [ViaPoint(transforms_from(R0 @ matrices_from_axis_angle(u * k * np.pi / 2),
                                     [0.1 * k, 0, 0]), timing=(0.5, 1.5, 2.0))
            for k in (1, 2, 3)]
    for mode in ("stop", "blend"):
        path = CartesianPath(start, vias, mode=mode, rotation="axis")
        s = path.sample(200.0)
        rel = Rotation.from_matrix(np.swapaxes(R0, -1, -2) @ s.X[:, :3, :3])
        q = rel.as_quat()  # a rotation about u has its vector part along u
        np.testing.assert_allclose(np.cross(q[:, :3], u), 0.0, atol=1e-12)
        np.testing.assert_allclose(np.cross(s.V[:, 3:], R0 @ u), 0.0, atol=1e-12)
        np.testing.assert_allclose(np.cross(s.A[:, 3:], R0 @ u), 0.0, atol=1e-12)
    stop = CartesianPath(start, vias, mode="stop", rotation="axis")
    t = np.linspace(0.0, 2.0, 41)
    ang = np.linalg.norm(Rotation.from_matrix(
        R0.T @ stop.evaluate(t).X[:, :3, :3]).as_rotvec(), axis=1)
    np.testing.assert_allclose(ang, s_profile(t, 0.5, 1.5, 2.0)[0] * np.pi / 2, atol=1e-12)


def test_euler_option_reproduces_equation_7_on_the_parameters():
    path = CartesianPath(X0, VIAS, mode="stop", rotation="euler")
    t = np.linspace(path.t0, path.t_end, 301)
    s = path.evaluate(t)
    x_pts = path.points
    for k, (start, end) in enumerate(path.segment_times):
        inside = (t >= start) & (t < end)
        tm = path.timings[k]
        S = s_profile(t[inside] - start, tm.T1, tm.T2, tm.Tf)[0][:, None]
        expected = x_pts[k] * (1 - S) + x_pts[k + 1] * S
        np.testing.assert_allclose(s.x[inside], expected, atol=1e-12)
        np.testing.assert_array_equal(s.segment[inside], k)
    # the parameter vector really describes the poses
    np.testing.assert_allclose(s.X[:, :3, :3], matrices_from_euler(s.x[:, 3:]), atol=1e-12)
    np.testing.assert_allclose(s.X[:, :3, 3], s.x[:, :3], atol=0)


def test_limits_respected_on_the_sampled_path():
    v_max, a_max, w_max, alpha_max = 0.2, 0.5, 0.3, 0.4
    vias = [ViaPoint(_frame([0.9, 0.1, -0.2], [0.5, 0.1, 0.0]), v_max=v_max, a_max=a_max,
                     w_max=w_max, alpha_max=alpha_max),
            ViaPoint(_frame([0.9, 0.1, -0.2], [0.52, 0.1, 0.0]), v_max=v_max, a_max=a_max,
                     w_max=w_max, alpha_max=alpha_max)]
    for rotation in ("axis", "euler"):
        path = CartesianPath(X0, vias, rotation=rotation)
        s = path.sample(2000.0)
        v = np.linalg.norm(s.V[:, :3], axis=1)
        w = np.linalg.norm(s.V[:, 3:], axis=1)
        a = np.linalg.norm(s.A[:, :3], axis=1)
        assert v.max() <= v_max * (1 + 1e-9)
        assert a.max() <= a_max * (1 + 1e-9)
        assert w.max() <= w_max * (1 + 1e-9)
        if rotation == "axis":  # exact for the equivalent axis
            alpha = np.linalg.norm(s.A[:, 3:], axis=1)
            assert alpha.max() <= alpha_max * (1 + 1e-9)
            # the first segment is limited by a rotation or position limit it reaches
            first = s.segment == 0
            assert max(v[first].max() / v_max, w[first].max() / w_max,
                       a[first].max() / a_max, alpha[first].max() / alpha_max) \
                == pytest.approx(1.0, rel=1e-3)


def test_zero_length_segments_wait_and_rotate_in_place():
    X1 = _frame([0.0, 0.0, 0.0], [0.2, 0.0, 0.0])
    X2 = _frame([0.7, 0.0, 0.0], [0.2, 0.0, 0.0])  # pure rotation
    vias = [ViaPoint(X1, timing=(0.5, 0.5, 1.0)),
            ViaPoint(X1, timing=(0.5, 1.5, 2.0)),        # wait 2 s
            ViaPoint(X1, v_max=1.0, a_max=1.0),          # no motion: zero duration
            ViaPoint(X2, w_max=1.0, alpha_max=2.0)]      # rotation limits only
    for mode in ("stop", "blend"):
        path = CartesianPath(X0, vias, mode=mode, rotation="axis")
        assert path.timings[2] == Timing(0.0, 0.0, 0.0)
        np.testing.assert_allclose(path.segment_times[1], [1.0, 3.0])  # waits never blend
        t = np.linspace(1.0, 3.0, 50)
        s = path.evaluate(t)
        np.testing.assert_allclose(s.X, np.broadcast_to(X1, s.X.shape), atol=1e-15)
        np.testing.assert_array_equal(s.V, 0.0)
        rot = path.evaluate(np.linspace(3.0, path.t_end, 50))
        np.testing.assert_allclose(rot.X[:, :3, 3], np.broadcast_to([0.2, 0, 0], (50, 3)))
        np.testing.assert_allclose(rot.X[-1], X2, atol=1e-12)
        np.testing.assert_array_equal(rot.V[:, :3], 0.0)


def test_batch_equals_single_samples_and_clamps_outside():
    path = CartesianPath(X0, VIAS, mode="blend", rotation="axis", t0=2.0)
    t = np.array([0.0, 2.0, 3.3, 4.4, 5.7, path.t_end, path.t_end + 5])
    batch = path.evaluate(t)
    for i, ti in enumerate(t):
        one = path.evaluate(ti)
        np.testing.assert_array_equal(one.X[0], batch.X[i])
        np.testing.assert_array_equal(one.V[0], batch.V[i])
        np.testing.assert_array_equal(one.A[0], batch.A[i])
    np.testing.assert_allclose(batch.X[0], X0, atol=0)
    np.testing.assert_allclose(batch.X[-1], VIAS[-1].X, atol=1e-12)
    np.testing.assert_array_equal(batch.V[[0, -2, -1]], 0.0)
    np.testing.assert_array_equal(batch.segment[[0, -1]], [0, 2])


def _via(**kw):
    kw.setdefault("X", _frame([0.1, 0, 0], [0.1, 0, 0]))
    return ViaPoint(**kw)


@pytest.mark.parametrize("vias, kwargs, match", [
    ([_via(timing=(1, 2, 3)), _via(timing=(1, 2, 3)), _via(timing=(1, 4, 3))], {},
     r"^vias\[2\]\.timing\.T2: start of deceleration 4 s is after the end Tf = 3 s"),
    ([_via(timing=(1, 2, 3)), _via(timing=(-1, 2, 3))], {},
     r"^vias\[1\]\.timing\.T1: -1 s is negative"),
    ([_via(timing=(0, 0, 0))], {},
     r"^vias\[0\]\.timing\.Tf: zero duration for a segment that moves 0\.1 m"),
    ([_via(X=np.diag([1.0, 1.0, -1.0, 1.0]), timing=(1, 2, 3))], {},
     r"^vias\[0\]\.X: determinant -1\.000: a reflection"),
    ([_via(timing=(1, 2, 3)), _via(X=_frame([0.3, 0, 0], [0.2, 0, 0]))], {},
     r"^vias\[1\]: segment moves but has neither a timing nor limits"),
    ([_via(v_max=1.0, w_max=1.0, alpha_max=1.0)], {},
     r"^vias\[0\]\.a_max: needed with v_max"),
    ([_via(v_max=-1.0, a_max=1.0)], {}, r"^vias\[0\]\.v_max: -1 must be > 0"),
    ([_via(timing=(1, 2, 3), a_max=1.0)], {}, r"^vias\[0\]\.timing: give a timing or limits"),
    ([_via(a_max=1.0)], {}, r"^vias\[0\]: rotation moves 0\.1 rad but neither w_max nor"),
    ([_via(alpha_max=1.0)], {}, r"^vias\[0\]: position moves 0\.1 m but neither v_max nor"),
    ([_via(timing=(1, 2, 3))], dict(mode="smooth"), r"^mode: unknown via mode 'smooth'"),
    ([_via(timing=(1, 2, 3))], dict(rotation="quat"), r"^rotation: unknown rotation option"),
    ([_via(timing=(1, 2, 3))], dict(convention="ABC"), r"^convention: unknown Euler"),
    ([_via(timing=(1, 2, 3))], dict(blend_time=0.1),
     r"^blend_time: only used with mode='blend'"),
    ([_via(timing=(1, 2, 3))], dict(mode="blend", blend_time=0.1, blend_radius=0.1),
     r"^blend_radius: give blend_time or blend_radius, not both"),
    ([_via(timing=(1, 2, 3))], dict(mode="blend", blend_time=0.0),
     r"^blend_time: 0 must be > 0"),
    ([], {}, r"^vias: need at least one via point"),
    (["not a via"], {}, r"^vias\[0\]: expected a ViaPoint, got str"),
])
def test_bad_input(vias, kwargs, match):
    with pytest.raises(InputError, match=match):
        CartesianPath(X0, vias, **kwargs)


def test_bad_start_and_times():
    with pytest.raises(InputError, match=r"^X_start: expected one pose of shape \(4, 4\)"):
        CartesianPath(np.stack([X0, X0]), [_via(timing=(1, 2, 3))])
    path = CartesianPath(X0, [_via(timing=(1, 2, 3))])
    with pytest.raises(InputError, match=r"^t: expected a 1-D array of times"):
        path.evaluate(np.zeros((2, 2)))
    with pytest.raises(InputError, match=r"^t: non-finite entry nan"):
        path.evaluate([0.0, np.nan])

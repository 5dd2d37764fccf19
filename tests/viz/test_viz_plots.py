"""Plots (joints, object) and the animation export."""

from __future__ import annotations

import os

import numpy as np
import pytest
from matplotlib.image import imread
from viz_plans import make_plan

from coopsim.errors import InputError
from coopsim.units import Units
from coopsim.viz import phase_spans, plot_joints, plot_object, write_animation


def _lines(fig, prefix):
    return {ln.get_gid(): ln for ax in fig.axes for ln in ax.get_lines()
            if (ln.get_gid() or "").startswith(prefix)}


def _assert_nontrivial_png(path, min_bytes=20_000):
    assert path.exists() and path.stat().st_size > min_bytes
    img = imread(path)[..., :3]
    q = np.rint(img * 255).astype(int)
    colours = np.unique(q[..., 0] << 16 | q[..., 1] << 8 | q[..., 2])
    assert len(colours) > 50, "the image is nearly blank"
    assert sorted(os.listdir(path.parent)) == [path.name]           # no temporary left


def test_phase_spans_hand_computed():
    t = np.arange(6.0)
    phase = np.array([0, 0, 1, 1, 1, 2])
    assert phase_spans(t, phase) == [(0.0, 2.0, 0), (2.0, 5.0, 1), (5.0, 5.0, 2)]
    assert phase_spans([], []) == []


def test_plot_joints_draws_limits_in_degrees(plan2, rhino, tmp_path):
    out = tmp_path / "joints.png"
    fig = plot_joints(plan2, out)
    _assert_nontrivial_png(out)
    lim = _lines(fig, "limit:")
    assert len(lim) == 2 * 2 * rhino.n                               # min/max, 2 robots
    for j, name in enumerate(rhino.joint_names):
        # the workcell's angle unit is deg: the model's limits in degrees
        y = lim[f"limit:robot1:{name}:min"].get_ydata()
        np.testing.assert_allclose(y, np.degrees(rhino.q_min[j]))
        np.testing.assert_allclose(lim[f"limit:robot2:{name}:max"].get_ydata(),
                                   np.degrees(rhino.q_max[j]))
    # published values of the model file: waist -180..180 deg, shoulder max 60 deg
    np.testing.assert_allclose(lim["limit:robot1:waist:min"].get_ydata(), -180.0)
    np.testing.assert_allclose(lim["limit:robot1:shoulder:max"].get_ydata(), 60.0)
    speed = _lines(fig, "speed_limit:")
    np.testing.assert_allclose(speed["speed_limit:robot1:tool_roll:+"].get_ydata(), 90.0)
    np.testing.assert_allclose(speed["speed_limit:robot1:waist:-"].get_ydata(), -60.0)
    # the data curves are the joint angles in degrees
    ax = fig.axes[0]
    curve = [ln for ln in ax.get_lines() if ln.get_label() == "waist"][0]
    np.testing.assert_allclose(curve.get_ydata(), np.degrees(plan2.robots[0].q[:, 0]))
    # phases shaded: cooperation over [2.0, 3.4] s of the 4 s plan
    coop = [p for p in ax.patches if p.get_gid() == "phase:cooperation"]
    assert len(coop) == 1
    x0, x1 = coop[0].get_extents().transformed(ax.transData.inverted()).intervalx
    assert x0 == pytest.approx(2.0, abs=0.02) and x1 == pytest.approx(3.4, abs=0.02)
    assert len(fig.axes) == 4                                        # 2 rows x 2 robots


def test_plot_joints_radians_and_torque_row(rhino, tmp_path):
    plan = make_plan(rhino, 2, duration=2.0, rate=50.0, units=Units())   # rad workcell
    plan.robots[0].tau = np.tile(np.linspace(-1, 1, rhino.n), (len(plan.t), 1))
    fig = plot_joints(plan, tmp_path / "j.png")
    assert len(fig.axes) == 6                                        # a torque row
    lim = _lines(fig, "limit:")
    np.testing.assert_allclose(lim["limit:robot1:elbow:max"].get_ydata(), rhino.q_max[2])
    assert "joint position [rad]" == fig.axes[0].get_ylabel()
    torque_ax = fig.axes[4]
    assert torque_ax.get_ylabel() == "joint torque [N m]"
    np.testing.assert_allclose(torque_ax.get_lines()[0].get_ydata(), -1.0)


def test_plot_object_in_file_units(plan2, tmp_path):
    out = tmp_path / "object.png"
    fig = plot_object(plan2, out)
    _assert_nontrivial_png(out)
    pos = _lines(fig, "position:")
    z = pos["position:z"].get_ydata()
    # the bar starts 10 cm high and is lifted 17 cm (viz_plans.make_plan)
    assert z[0] == pytest.approx(10.0) and z[-1] == pytest.approx(27.0)
    np.testing.assert_allclose(pos["position:x"].get_ydata(), 65.0)
    ori = _lines(fig, "orientation:")
    assert set(ori) == {"orientation:roll", "orientation:pitch", "orientation:yaw"}
    np.testing.assert_allclose(ori["orientation:yaw"].get_ydata(), 0.0, atol=1e-9)
    assert fig.axes[0].get_ylabel() == "object position [cm]"


def test_plot_object_orientation_degrees(rhino, tmp_path):
    plan = make_plan(rhino, 2, duration=1.0, rate=20.0)
    ang = np.linspace(0, np.pi / 2, len(plan.t))                       # turn 90 deg about x
    c, s = np.cos(ang), np.sin(ang)
    plan.X_RP[:, 1, 1], plan.X_RP[:, 1, 2], plan.X_RP[:, 2, 1], plan.X_RP[:, 2, 2] = c, -s, s, c
    fig = plot_object(plan, tmp_path / "o.png")
    roll = _lines(fig, "orientation:roll")["orientation:roll"].get_ydata()
    np.testing.assert_allclose(roll, np.degrees(ang), atol=1e-9)


def test_write_gif(rhino, tmp_path):
    from PIL import Image

    plan = make_plan(rhino, 2, duration=1.0, rate=50.0)
    plan.robots[0].status[10:20] = 4
    out = write_animation(plan, tmp_path / "anim.gif", fps=5, progress=True, size=(320, 240))
    assert out.read_bytes()[:6] in (b"GIF89a", b"GIF87a")
    with Image.open(out) as im:
        assert im.n_frames == 6                                      # 1 s at 5 frames/s, + 1
    assert sorted(os.listdir(tmp_path)) == ["anim.gif"]


def test_animation_errors(plan2, tmp_path, monkeypatch):
    with pytest.raises(InputError, match=r"path: unknown animation format '\.avi'"):
        write_animation(plan2, tmp_path / "a.avi")
    with pytest.raises(InputError, match=r"fps: expected a finite number"):
        write_animation(plan2, tmp_path / "a.gif", fps=0)
    # no ffmpeg anywhere (neither imageio-ffmpeg's nor one on the PATH): a one-line error
    import imageio_ffmpeg

    def no_binary():
        raise RuntimeError("No ffmpeg exe could be found")
    monkeypatch.setattr(imageio_ffmpeg, "get_ffmpeg_exe", no_binary)
    monkeypatch.setenv("PATH", "/nonexistent")
    with pytest.raises(InputError, match=r"mp4: writing \.mp4 needs ffmpeg"):
        write_animation(plan2, tmp_path / "a.mp4")
    assert os.listdir(tmp_path) == []


def test_envelope_keeps_every_extreme_and_short_curves_whole():
    from coopsim.viz.plots import envelope
    t = np.linspace(0.0, 10.0, 11)
    assert envelope(t, t ** 2)[0] is t or np.array_equal(envelope(t, t ** 2)[0], t)
    N = 275_001
    t = np.linspace(0.0, 27.5, N)
    y = np.sin(t)
    y[123_457] = 5.0           # a one-sample spike
    y[200_001] = -7.0
    y[150_000] = np.nan
    te, ye = envelope(t, y, bins=1000)
    assert len(te) <= 2 * 1000 + N % 1000 + 2 and np.all(np.diff(te) > 0)
    assert 5.0 in ye and -7.0 in ye
    assert te[0] == t[0] and te[-1] == t[-1]
    # within each run the drawn range is the data's range (no peak lost)
    k = N // 1000
    for b in (0, 123_457 // k, 999):
        run = slice(b * k, (b + 1) * k)
        sel = (te >= t[run][0]) & (te <= t[run][-1])
        assert np.nanmax(ye[sel]) == np.nanmax(y[run]) and np.nanmin(ye[sel]) == np.nanmin(y[run])

"""The animation: real-time frame timing, the viewer's shaded scene, a fitted camera."""

from __future__ import annotations

import numpy as np
import pytest
from matplotlib.colors import rgb_to_hsv
from viz_plans import make_plan

from coopsim.status import Status
from coopsim.viz._data import viewer_data
from coopsim.viz.animation import _Renderer, frame_times, gif_delays_ms, write_animation


def _hue_mask(img, color, tol_deg=10.0):
    hsv = rgb_to_hsv(np.asarray(img, float)[..., :3] / 255.0)
    h0 = rgb_to_hsv(np.array([int(color[i:i + 2], 16) for i in (1, 3, 5)]) / 255.0)[0]
    dh = np.abs((hsv[..., 0] - h0 + 0.5) % 1.0 - 0.5) * 360.0
    return (dh < tol_deg) & (hsv[..., 1] > 0.35) & (hsv[..., 2] > 0.15)


@pytest.mark.parametrize("duration,fps", [(4.0, 15.0), (2.37, 10.0), (1.0, 7.0)])
def test_frame_count_is_duration_times_fps_and_the_gif_plays_in_real_time(rhino, tmp_path,
                                                                           duration, fps):
    from PIL import Image

    plan = make_plan(rhino, 2, duration=duration, rate=50.0)
    out = write_animation(plan, tmp_path / "a.gif", fps=fps, progress=False, size=(240, 180))
    n = int(np.floor(duration * fps + 1e-9)) + 1
    with Image.open(out) as im:
        assert im.n_frames == n
        delays = []
        for k in range(im.n_frames):
            im.seek(k)
            delays.append(im.info["duration"])
    # frame k starts at k / fps (within the format's 10 ms steps, not drifting)
    starts = np.r_[0, np.cumsum(delays)[:-1]] / 1000.0
    np.testing.assert_allclose(starts, np.arange(n) / fps, atol=0.0051)
    assert all(d % 10 == 0 for d in delays)


def test_gif_delays_add_up_to_real_time():
    for fps in (15.0, 24.0, 29.97, 7.0):
        d = np.array(gif_delays_ms(200, fps))
        np.testing.assert_allclose(np.cumsum(d) / 1000.0, np.arange(1, 201) / fps, atol=0.0051)


def test_a_sparse_plan_holds_each_sample_for_its_time(rhino):
    """At 4 samples/s and 10 frames/s, frame k shows the last sample at or before k / 10."""
    plan = make_plan(rhino, 2, duration=2.0, rate=4.0)
    r = _Renderer(plan, 10.0, (200, 150), "iso")
    assert len(r.times) == 21
    t = np.asarray(plan.t)
    want = np.array([np.flatnonzero(t <= tk + 1e-9)[-1] for tk in r.times])
    np.testing.assert_array_equal(np.asarray(viewer_data(plan, 10.0)["sample_index"])[r.index],
                                  want)
    np.testing.assert_allclose(frame_times(plan.t, 10.0), np.arange(21) / 10.0)


def test_frames_show_the_shaded_robots_and_red_when_flagged(rhino):
    plan = make_plan(rhino, 2, duration=2.0, rate=50.0)
    plan.set_status(0, Status.JOINT_LIMIT, plan.t >= 1.0)
    r = _Renderer(plan, 10.0, (640, 480), "iso")
    d = r.d
    ok = np.asarray(r.frame(0))
    H = ok.shape[0] - r.strip_h                         # the scene above the timeline
    for rb in d["robots"]:
        m = _hue_mask(ok[:H], rb["color"])
        assert m.sum() > 1500, rb["name"]
        # shaded, not flat: many brightness levels of the robot's hue
        assert len(np.unique(ok[:H][m].sum(axis=1) // 8)) > 8, rb["name"]
    bad = np.asarray(r.frame(15))                       # t = 1.5 s: robot1 flagged
    red = _hue_mask(bad[:H], "#e0162b", 8)
    assert red.sum() > 1500
    # drawn red instead (its dark base plate keeps the robot's hue, as in the viewer)
    n_ok = _hue_mask(ok[:H], d["robots"][0]["color"]).sum()
    assert _hue_mask(bad[:H], d["robots"][0]["color"]).sum() < 0.3 * n_ok
    assert _hue_mask(bad[:H], d["robots"][1]["color"]).sum() > 1500
    # the timeline lane of robot1 shows the joint-limit colour after t = 1 s
    lane = bad[ok.shape[0] - r.strip_h:]
    assert _hue_mask(lane, "#ff7f0e", 6).sum() > 20


@pytest.mark.parametrize("view", ["front", "side", "top", "iso"])
def test_the_camera_fits_the_cells_bounding_box(rhino, view):
    plan = make_plan(rhino, 3, duration=1.0, rate=20.0)
    W, H = 400, 300
    r = _Renderer(plan, 5.0, (W, H), view)
    b = np.asarray(r.d["bounds"])
    corners = np.array([[x, y, z] for x in b[[0, 3]] for y in b[[1, 4]] for z in b[[2, 5]]])
    # independent projection: world -> camera rows -> pinhole
    C = (corners - r.cam.eye) @ r.cam.R.T
    assert np.all(C[:, 2] > 0)
    f = r.cam.f
    x = r.cam.cx + f * C[:, 0] / C[:, 2]
    y = r.cam.cy - f * C[:, 1] / C[:, 2]
    S = r.S
    assert np.all((x >= 0) & (x <= W * S))
    assert np.all((y >= 0) & (y <= (H - r.strip_h) * S))
    # and fills it: the box spans at least half the picture's width or height
    assert max(np.ptp(x) / (W * S), np.ptp(y) / ((H - r.strip_h) * S)) > 0.5


def test_a_symmetric_discs_turn_shows(rhino):
    """A cylinder turning about its own axis, nothing else moving: only the orientation
    marks (stripe, top tick) change the picture, so the turn is visible."""
    plan = make_plan(rhino, 2, duration=1.0, rate=10.0, shape="cylinder")
    for r in plan.robots:                                # the arms stand still
        r.q[:] = r.q[0]
    a = np.linspace(0, np.pi / 2, len(plan.t))
    c, s = np.cos(a), np.sin(a)
    X = plan.X_RP
    X[:, :3, :3] = np.eye(3)
    X[:, 0, 0], X[:, 0, 1], X[:, 1, 0], X[:, 1, 1] = c, -s, s, c
    X[:, :3, 3] = X[0, :3, 3]
    plan.interference = None
    r = _Renderer(plan, 10.0, (800, 600), "top")
    first, last = np.asarray(r.frame(0), int), np.asarray(r.frame(10), int)
    H = first.shape[0] - r.strip_h
    scene = np.abs(first[40:H] - last[40:H]).max(axis=-1) > 30     # below the caption
    assert scene.sum() > 40
    # and without the marks the two pictures would be the same: the change is on the disc
    ys, xs = np.nonzero(scene)
    centre = r.cam.project(X[0, :3, 3])
    assert np.hypot(xs.mean() - centre[0] / r.S, ys.mean() + 40 - centre[1] / r.S) < 40

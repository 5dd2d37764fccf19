"""``.mp4`` through the ffmpeg that imageio-ffmpeg ships: no system ffmpeg needed; the
file decodes to one frame per shown sample."""

from __future__ import annotations

import shutil

import numpy as np
import pytest
from viz_plans import make_plan

from coopsim.errors import InputError
from coopsim.viz import _ffmpeg
from coopsim.viz._data import display_indices
from coopsim.viz.animation import write_animation

imageio_ffmpeg = pytest.importorskip("imageio_ffmpeg")


def test_ffmpeg_comes_from_imageio_ffmpeg_not_the_path(monkeypatch):
    monkeypatch.setenv("PATH", "/nonexistent")
    assert shutil.which("ffmpeg") is None
    exe = _ffmpeg.ffmpeg_exe()
    assert exe == imageio_ffmpeg.get_ffmpeg_exe()


def test_mp4_is_written_and_decodes_to_every_shown_frame(rhino, tmp_path, monkeypatch):
    monkeypatch.setenv("PATH", "/nonexistent")        # no system ffmpeg to fall back on
    plan = make_plan(rhino, 2, duration=0.6, rate=50.0)
    out = write_animation(plan, tmp_path / "a.mp4", fps=10.0, progress=False, size=(320, 240))
    data = out.read_bytes()
    assert data[4:8] == b"ftyp"                       # an ISO media file
    reader = imageio_ffmpeg.read_frames(str(out))
    meta = next(reader)
    frames = list(reader)
    assert len(frames) == len(display_indices(plan.t, 10.0))
    assert meta["fps"] == pytest.approx(10.0)
    w, h = meta["size"]
    img = np.frombuffer(frames[0], np.uint8).reshape(h, w, 3)
    assert img.std() > 5                              # a picture, not a blank frame
    assert not list(tmp_path.glob(".*"))              # no temporary left


def test_without_any_ffmpeg_the_error_says_what_to_install(monkeypatch):
    def no_binary():
        raise RuntimeError("No ffmpeg exe could be found. Install ffmpeg on your system")
    monkeypatch.setattr(imageio_ffmpeg, "get_ffmpeg_exe", no_binary)
    monkeypatch.setenv("PATH", "/nonexistent")
    with pytest.raises(InputError, match="needs ffmpeg.*imageio-ffmpeg"):
        _ffmpeg.ffmpeg_exe()

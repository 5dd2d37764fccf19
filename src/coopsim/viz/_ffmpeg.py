"""Where the ffmpeg program for ``.mp4`` comes from: the ``imageio-ffmpeg`` package.

imageio-ffmpeg (a dependency of coopsim) ships an ffmpeg executable in its wheel, so
``coopsim run --mp4`` works after a plain ``pip install`` with no system ffmpeg; an
``ffmpeg`` on the ``PATH`` is used only when that package has none for the platform.
"""

from __future__ import annotations

import os
import shutil

from coopsim.errors import InputError


def ffmpeg_exe() -> str:
    """Path of a runnable ffmpeg.

    Raises
    ------
    InputError
        Neither imageio-ffmpeg's executable nor an ``ffmpeg`` on the PATH exists.
    """
    why = ""
    try:
        import imageio_ffmpeg
    except ImportError:
        why = "the imageio-ffmpeg package is not installed"
    else:
        try:
            exe = imageio_ffmpeg.get_ffmpeg_exe()
        except RuntimeError as exc:    # no binary for this platform
            why = str(exc).splitlines()[0] if str(exc) else "imageio-ffmpeg has no ffmpeg"
        else:
            if exe and os.access(exe, os.X_OK):
                return exe
            why = f"imageio-ffmpeg's ffmpeg is not runnable ({exe})"
    exe = shutil.which("ffmpeg")
    if exe:
        return exe
    raise InputError(f"writing .mp4 needs ffmpeg: {why}, and no ffmpeg is on the PATH; "
                     "pip install imageio-ffmpeg, or write a .gif", field="mp4")

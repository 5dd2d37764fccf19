"""Time grids on which trajectories are evaluated."""

from __future__ import annotations

import math

import numpy as np

from coopsim.errors import InputError

__all__ = ["DEFAULT_RATE", "time_grid"]

#: Default sampling rate of planned trajectories (Hz).
DEFAULT_RATE = 100.0

#: A last step shorter than this fraction of the sampling period is merged into the
#: previous one (avoids a near-duplicate end sample from rounding).
_MERGE_FRACTION = 1e-6


def time_grid(duration, rate=DEFAULT_RATE, t0=0.0) -> np.ndarray:
    """Sample times ``t0, t0 + 1/rate, ...`` ending exactly at ``t0 + duration``.

    Parameters
    ----------
    duration : float
        Length of the grid (s), finite and >= 0. ``0`` gives the single sample ``[t0]``.
    rate : float
        Sampling rate (Hz), finite and > 0 (e.g. 100 or 1000).
    t0 : float
        First sample time (s).

    Returns
    -------
    t : ndarray, shape (N,)
        Strictly increasing times (s). Samples are ``t0 + k / rate`` (computed by
        multiplication, so no drift accumulates); the last one is set to exactly
        ``t0 + duration``. When the duration is not a multiple of the period the
        last step is shorter than ``1 / rate``.

    Raises
    ------
    InputError
        Bad ``duration``, ``rate`` or ``t0``.
    """
    vals = {}
    for name, v in (("duration", duration), ("rate", rate), ("t0", t0)):
        try:
            x = float(v)
        except (TypeError, ValueError):
            raise InputError(f"expected a number, got {v!r}", name) from None
        if not math.isfinite(x):
            raise InputError(f"{x} is not finite", name)
        vals[name] = x
    duration, rate, t0 = vals["duration"], vals["rate"], vals["t0"]
    if duration < 0:
        raise InputError(f"{duration:g} s is negative, expected >= 0", "duration")
    if rate <= 0:
        raise InputError(f"{rate:g} Hz must be > 0", "rate")
    steps = duration * rate
    n = math.ceil(steps - _MERGE_FRACTION)  # number of intervals
    n = max(n, 1 if duration > 0 else 0)
    t = t0 + np.arange(n + 1) / rate
    t[-1] = t0 + duration
    return t

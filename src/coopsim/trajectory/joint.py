"""Joint-space moves under the same time law (equation (8)).

A :class:`JointMove` interpolates ``q(t) = q0 + (q1 - q0) S(t)``: every joint uses
the same S(t), so all joints start and finish together and the joint-space path is
a straight line. With limits, the timing is the fastest one under which every
joint respects its own ``qd_max`` and ``qdd_max`` (:func:`timing_from_limits` with
one length per joint), i.e. the slowest joint sets the pace.

:class:`JointSequence` puts moves and waits back to back on a common time grid.
"""

from __future__ import annotations

import ctypes
import math

import numpy as np

from coopsim import _native
from coopsim.errors import InputError
from coopsim.spatial import check_finite
from coopsim.trajectory.sampling import DEFAULT_RATE, time_grid
from coopsim.trajectory.timelaw import Timing, check_rates, s_profile_kernel, timing_from_limits

__all__ = ["JointMove", "JointSequence", "joint_wait"]

#: Largest joint mismatch (rad or m) accepted between consecutive moves of a sequence.
CONTINUITY_TOL = 1e-9

# JointMove.evaluate is also compiled (``coopsim_joint_move``, ``_native/path.c``): the
# same operations in the same order as the numpy lines (the reference and the fallback),
# equal bit for bit.
_P = _native.PTR
_MOVE_ARGS = [ctypes.c_int64, _P, ctypes.c_int64, _P, _P, _P, _P, _P, _P]


def _joint_vector(q, name: str, n: int | None = None) -> np.ndarray:
    arr = check_finite(q, name)
    if arr.ndim != 1 or (n is not None and arr.shape != (n,)):
        want = "(n,)" if n is None else f"({n},)"
        raise InputError(f"expected shape {want}, got shape {arr.shape}", name)
    return arr


def _limit_vector(value, name: str, n: int) -> np.ndarray | None:
    if value is None:
        return None
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise InputError(f"expected numbers, got {value!r}", name) from None
    if arr.ndim == 0:
        arr = np.full(n, float(arr))
    if arr.shape != (n,):
        raise InputError(f"expected shape ({n},), got shape {arr.shape}", name)
    bad = np.isnan(arr) | (arr <= 0)
    if np.any(bad):
        i = int(np.argmax(bad))
        raise InputError(f"joint {i}: {arr[i]:g} must be > 0", name)
    return arr


class JointMove:
    """Synchronised joint-space move ``q0 -> q1`` timed by equation (8).

    Parameters
    ----------
    q0, q1 : array_like, shape (n,)
        Start and end joint positions (rad, or m for prismatic joints).
    timing : Timing or (T1, T2, Tf), optional
        Explicit time law (s). Give either this or the limits.
    qd_max, qdd_max : array_like, shape (n,) or float, optional
        Joint speed and acceleration limits (> 0); ``qdd_max`` is required with
        limits (without it the speeds would jump).
    min_duration : float
        Lower bound on the duration with limits (s), see :func:`timing_from_limits`.

    Attributes
    ----------
    timing : Timing
    duration : float
        ``timing.Tf`` (s); 0 for a move without motion and without an explicit timing.
    """

    def __init__(self, q0, q1, timing=None, qd_max=None, qdd_max=None,
                 min_duration: float = 0.0):
        self.q0 = _joint_vector(q0, "q0")
        self.q1 = _joint_vector(q1, "q1", self.q0.size)
        n = self.q0.size
        self.dq = self.q1 - self.q0
        qd = _limit_vector(qd_max, "qd_max", n)
        qdd = _limit_vector(qdd_max, "qdd_max", n)
        lengths = np.abs(self.dq)
        moves = bool(np.any(lengths > 0))
        if timing is not None:
            if qd is not None or qdd is not None:
                raise InputError("give a timing or limits, not both", "timing")
            self.timing = Timing.coerce(timing, "timing")
            if self.timing.Tf == 0 and moves:
                raise InputError("zero duration for a move that changes the joints",
                                 "timing.Tf")
            if moves:
                check_rates(self.timing, lengths, "timing.Tf",
                            f"a joint move of up to {float(lengths.max()):.6g}")
        elif not moves:
            self.timing = timing_from_limits(0.0, min_duration=min_duration)
        elif qdd is None:
            raise InputError("the move needs a timing or joint limits (qdd_max, "
                             "optionally qd_max)", "qdd_max")
        else:
            self.timing = timing_from_limits(lengths, qd, qdd, min_duration=min_duration,
                                             names=("q1 - q0", "qd_max", "qdd_max"))
        self.duration = self.timing.Tf

    @property
    def n(self) -> int:
        """Number of joints."""
        return self.q0.size

    def evaluate(self, t):
        """Joint positions, speeds and accelerations at times ``t`` (s from the start).

        Parameters
        ----------
        t : array_like, shape (N,)
            Clamped: before 0 the move rests at ``q0``, after ``duration`` at ``q1``.

        Returns
        -------
        q, qd, qdd : ndarray, shape (N, n)
        """
        t = np.atleast_1d(check_finite(t, "t"))
        if t.ndim != 1:
            raise InputError(f"expected a 1-D array of times, got shape {t.shape}", "t")
        fn = _native.kernel("coopsim_joint_move", _MOVE_ARGS)
        if fn is not None:
            return self._evaluate_native(fn, t)
        S, Sd, Sdd = self.timing.profile(t)
        return (self.q0 + S[:, None] * self.dq, Sd[:, None] * self.dq,
                Sdd[:, None] * self.dq)

    def _evaluate_native(self, fn, t):
        """:meth:`evaluate` by the compiled kernel, one call."""
        tc = np.ascontiguousarray(t, dtype=np.float64)
        q0 = np.ascontiguousarray(self.q0, dtype=np.float64)
        dq = np.ascontiguousarray(self.dq, dtype=np.float64)
        N, n = len(tc), q0.size
        if dq.shape != (n,):
            raise ValueError(f"q0 has {n} joints, dq shape {dq.shape}")
        law = np.array([self.timing.T1, self.timing.T2, self.timing.Tf])
        q, qd, qdd = np.empty((N, n)), np.empty((N, n)), np.empty((N, n))
        p = _native.ptr
        err = fn(N, p(tc), n, p(q0), p(dq), p(law), p(q), p(qd), p(qdd))
        if err != 0:
            raise RuntimeError(f"coopsim native joint-move kernel failed (code {err})")
        return q, qd, qdd


def joint_wait(q, duration: float) -> JointMove:
    """A move that holds ``q`` ``(n,)`` for ``duration`` seconds (> 0)."""
    try:
        d = float(duration)
    except (TypeError, ValueError):
        raise InputError(f"expected a number, got {duration!r}", "duration") from None
    if not math.isfinite(d) or d <= 0:
        raise InputError(f"{d:g} s must be finite and > 0", "duration")
    return JointMove(q, q, timing=Timing.symmetric(d, 0.5 * d))


class JointSequence:
    """Joint moves (and waits) back to back, evaluated on one time grid.

    Parameters
    ----------
    moves : sequence of JointMove
        Each must start where the previous one ends (within ``CONTINUITY_TOL``)
        and have the same number of joints.
    t0 : float
        Start time of the first move (s).

    Attributes
    ----------
    start_times : ndarray, shape (m,)
        Absolute start time of each move (s).
    duration : float
        Sum of the moves' durations (s).
    """

    def __init__(self, moves, t0: float = 0.0):
        moves = list(moves)
        if not moves:
            raise InputError("need at least one move", "moves")
        for k, mv in enumerate(moves):
            if not isinstance(mv, JointMove):
                raise InputError(f"expected a JointMove, got {type(mv).__name__}",
                                 f"moves[{k}]")
            if k and mv.n != moves[0].n:
                raise InputError(f"{mv.n} joints, moves[0] has {moves[0].n}",
                                 f"moves[{k}].q0")
            if k:
                gap = float(np.max(np.abs(mv.q0 - moves[k - 1].q1)))
                if gap > CONTINUITY_TOL:
                    raise InputError(f"does not start where moves[{k - 1}] ends "
                                     f"(max difference {gap:.3g})", f"moves[{k}].q0")
        self.moves = tuple(moves)
        self.t0 = float(t0)
        durations = np.array([mv.duration for mv in moves])
        self.start_times = self.t0 + np.concatenate([[0.0], np.cumsum(durations)[:-1]])
        self.duration = float(durations.sum())

    def time_grid(self, rate: float = DEFAULT_RATE) -> np.ndarray:
        """Sample times over the whole sequence at ``rate`` (Hz)."""
        return time_grid(self.duration, rate, self.t0)

    def evaluate(self, t):
        """``(q, qd, qdd, index)`` at absolute times ``t`` ``(N,)``.

        Each sample is evaluated by the latest move started at or before it
        (``index`` ``(N,)``); a move boundary belongs to the move that starts there.
        Outside the sequence it rests at the first/last joint positions.
        """
        t = np.atleast_1d(check_finite(t, "t"))
        if t.ndim != 1:
            raise InputError(f"expected a 1-D array of times, got shape {t.shape}", "t")
        m = len(self.moves)
        idx = np.clip(np.searchsorted(self.start_times, t, side="right") - 1, 0, m - 1)
        T1 = np.array([mv.timing.T1 for mv in self.moves])
        T2 = np.array([mv.timing.T2 for mv in self.moves])
        Tf = np.array([mv.timing.Tf for mv in self.moves])
        q0 = np.stack([mv.q0 for mv in self.moves])
        dq = np.stack([mv.dq for mv in self.moves])
        S, Sd, Sdd = s_profile_kernel(t - self.start_times[idx], T1[idx], T2[idx], Tf[idx])
        d = dq[idx]
        return q0[idx] + S[:, None] * d, Sd[:, None] * d, Sdd[:, None] * d, idx

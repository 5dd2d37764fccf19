"""Object paths through via points: straight Cartesian segments under the time law.

A :class:`CartesianPath` starts at ``X_start`` and visits each :class:`ViaPoint` in
turn; segment ``k`` runs from the previous frame to ``vias[k].X`` along a straight
line in ``[p; rotation parameters]`` (equation (7)) timed by its own S(t)
(equation (8)).

A segment turns the shortest way between its frames (at most pi), unless its via gives
the turn itself (``ViaPoint.turn``, a rotation vector: what a relative ``rotate`` of
pi or more in a task file becomes): then it turns that way by that angle, a full turn
included.

Both via modes are one formula: the parameter vector is a superposition of the
segments' displacements, each weighted by its own clamped time law,

.. math:: x(t) = x_0 + \\sum_k \\Delta x_k \\, S_k(t - t_k),

(for the equivalent-axis option the rotation is the product
``R_0 exp(S_1 r_1) exp(S_2 r_2) ...``).

``mode="stop"`` (the paper's): segment ``k + 1`` starts when segment ``k`` ends,
so the motion decelerates to rest exactly at each via point and accelerates out
of it.

``mode="blend"``: segment ``k + 1`` starts ``b_k`` seconds before segment ``k``
ends, overlapping segment ``k``'s deceleration with ``k + 1``'s acceleration.
The velocity changes linearly from one segment's cruise to the next (a
parabolic blend in parameter space), never stops, and the via point itself is
*not* reached (the path cuts the corner); every blend shortens the total
duration by ``b_k``. ``b_k`` is at most ``min(decel time of k, accel time of
k + 1)`` (default: that maximum); ``blend_time`` asks for a shorter one,
``blend_radius`` (m) picks ``b_k`` so that the blend starts when the incoming
segment is ``blend_radius`` from the via point and ends when the outgoing one
is that far past it (then the path passes within ``2 * blend_radius`` of the
via point, ``sqrt(2) * blend_radius`` at a right-angle corner). Segments that do
not move (waits) are never blended: the path stops for them.

At most two segments are active at any time, so every sample is evaluated with
two gathered time laws: the whole grid at once, no loop over samples or segments.
"""

from __future__ import annotations

import ctypes
import math
from dataclasses import dataclass

import numpy as np

from coopsim import _native
from coopsim.errors import InputError
from coopsim.spatial import (DEFAULT_EULER, blockwise, check_finite, check_transform,
                             euler_from_matrices, for_each_block, is_out_array,
                             matrices_from_axis_angle, transforms_from)
from coopsim.trajectory.cartesian import (_chain_order, _wrap_near, axis_parameters,
                                          check_convention, check_rotation_option,
                                          euler_alternative,
                                          euler_kinematics, nearest_euler_branch,
                                          rotation_chain_kinematics)
from coopsim.trajectory.sampling import DEFAULT_RATE, time_grid
from coopsim.trajectory.timelaw import Timing, check_rates, s_profile_kernel, timing_from_limits

__all__ = ["ViaPoint", "PathSamples", "CartesianPath", "VIA_MODES"]

#: Via-point modes of :class:`CartesianPath`.
VIA_MODES = ("stop", "blend")

#: A segment whose position and rotation both change less than this (m, rad) does
#: not move: it is a wait (or a zero-duration no-op) and is never blended.
STILL_TOL = 1e-12


@dataclass(frozen=True)
class ViaPoint:
    """A frame to pass through and how to time the segment that reaches it.

    Parameters
    ----------
    X : array_like, shape (4, 4)
        Pose of the object frame in the reference frame (m).
    timing : Timing or (T1, T2, Tf), optional
        Explicit time law of the segment ending here (s).
    v_max, a_max : float, optional
        Limits on the speed (m/s) and acceleration (m/s^2) of the frame origin.
    w_max, alpha_max : float, optional
        Limits on the rotation speed (rad/s) and acceleration (rad/s^2).
    name : str, optional
        Label for messages and plots.
    turn : array_like, shape (3,), optional
        The rotation vector (rad, in the reference frame) the segment turns through:
        ``R_k = exp([turn]) R_{k-1}``. Without it a segment takes the shortest relative
        rotation (at most pi); with it, a turn of pi or more (a half turn, a full turn
        of 2 pi that ends where it started) goes the way and the angle written.

    Give either ``timing`` or limits. With limits, the segment gets the fastest
    symmetric time law within all of them (:func:`timing_from_limits`); a speed
    limit needs its acceleration limit. An acceleration limit alone gives a
    triangular speed profile.
    """

    X: np.ndarray
    timing: Timing | tuple | dict | None = None
    v_max: float | None = None
    a_max: float | None = None
    w_max: float | None = None
    alpha_max: float | None = None
    name: str | None = None
    turn: np.ndarray | None = None


#: A via's ``turn`` must take the previous frame to the via's frame within this (rad).
TURN_TOL = 1e-6
#: Largest turn of one segment (rad): ten full turns.
MAX_TURN = 20.0 * math.pi
#: Largest step (rad) when following a turn's Euler angles continuously.
_TURN_STEP = np.radians(2.0)


def _turn_vector(via: ViaPoint, R_prev, R_next, k: int) -> np.ndarray | None:
    """``via.turn`` checked against the frames it joins (None without one)."""
    if via.turn is None:
        return None
    w = check_finite(np.asarray(via.turn, dtype=float), f"vias[{k}].turn")
    if w.shape != (3,):
        raise InputError(f"expected a rotation vector of 3 values, got shape {w.shape}",
                         f"vias[{k}].turn")
    if np.linalg.norm(w) > MAX_TURN * (1 + 1e-12):
        raise InputError(f"a turn of {np.degrees(np.linalg.norm(w)):.6g} deg is more than "
                         f"{np.degrees(MAX_TURN):.0f} deg (ten full turns)", f"vias[{k}].turn")
    err = float(np.abs(matrices_from_axis_angle(w) @ R_prev - R_next).max())
    if err > TURN_TOL:
        raise InputError(f"the turn does not take the previous frame to this one (off by "
                         f"{err:.3g})", f"vias[{k}].turn")
    return w


def _euler_along_turn(theta0, R_prev, w, convention: str) -> np.ndarray:
    """Euler angles at the end of the turn ``exp(u [w]) R_prev`` (u from 0 to 1), followed
    continuously from ``theta0``: a turn of more than pi winds the angles on (a full turn
    about the reference's x axis adds 2 pi to the roll of ``ZYX``) instead of taking the
    nearest angles of the end frame."""
    n = max(2, int(np.ceil(np.linalg.norm(w) / _TURN_STEP)) + 1)
    th = np.asarray(theta0, dtype=float)
    Rs = matrices_from_axis_angle(np.linspace(0.0, 1.0, n)[1:, None] * w) @ R_prev
    # both Euler triples of every step at once; then each step's nearest to the one before
    # (what euler_parameters does with a reference, one step at a time)
    one = euler_from_matrices(Rs, convention, continuous=False)
    other = euler_alternative(one, convention)
    for a, b in zip(one, other):
        c1, c2 = _wrap_near(a, th), _wrap_near(b, th)
        th = c2 if np.linalg.norm(c2 - th) < np.linalg.norm(c1 - th) - 1e-12 else c1
    return th


@dataclass(frozen=True)
class PathSamples:
    """A path evaluated on a time grid.

    Attributes
    ----------
    t : ndarray, shape (N,)
        Times (s).
    X : ndarray, shape (N, 4, 4)
        Object poses ``X_RP`` in the reference frame (m).
    V : ndarray, shape (N, 6)
        Twists ``[v; omega]`` in the reference frame (m/s, rad/s).
    A : ndarray, shape (N, 6)
        Accelerations ``[a; alpha]`` in the reference frame (m/s^2, rad/s^2).
    segment : ndarray of int, shape (N,)
        Index of the latest segment started at each sample (0-based; during a
        blend, the incoming segment; before the start 0, after the end the last).
    x : ndarray, shape (N, 6) or None
        The interpolated parameter vector ``[p; Euler angles]`` (``rotation="euler"``
        only, else None).
    """

    t: np.ndarray
    X: np.ndarray
    V: np.ndarray
    A: np.ndarray
    segment: np.ndarray
    x: np.ndarray | None = None

    def __len__(self) -> int:
        return len(self.t)


def _positive_limit(value, field_name: str) -> float | None:
    if value is None:
        return None
    try:
        x = float(value)
    except (TypeError, ValueError):
        raise InputError(f"expected a number, got {value!r}", field_name) from None
    if math.isnan(x) or x <= 0:
        raise InputError(f"{x:g} must be > 0", field_name)
    return x


@dataclass(frozen=True)
class _Segments:
    """Padded per-segment arrays (index 0 is a null segment before the first)."""

    start: np.ndarray      # (m+1,) absolute start times
    T1: np.ndarray         # (m+1,)
    T2: np.ndarray
    Tf: np.ndarray
    x_base: np.ndarray     # (m+1, 6) parameter vector at each segment's start
    dx: np.ndarray         # (m+1, 6) displacement of each segment
    R_base: np.ndarray     # (m+1, 3, 3) rotation at each segment's start
    r: np.ndarray          # (m+1, 3) equivalent-axis rotation vector of each segment

    def table(self) -> np.ndarray:
        """The rows ``[start, T1, T2, Tf, x_base (6), dx (6), R_base (9), r (3)]``
        ``(m+1, 28)`` of the compiled kernel (``_native/path.c``)."""
        n = len(self.start)
        return np.ascontiguousarray(np.concatenate(
            [self.start[:, None], self.T1[:, None], self.T2[:, None], self.Tf[:, None],
             self.x_base, self.dx, self.R_base.reshape(n, 9), self.r], axis=1))


# The whole evaluation is also compiled (``coopsim_path_eval``, ``_native/path.c``, all
# times in one call: it needs no temporaries, so no blocks): :meth:`CartesianPath.evaluate`
# calls it when the compiled kernels are there; ``_evaluate_block`` is the reference and
# the fallback. The segment index, the parameter vector and the positions agree bit for
# bit; the rotations and angular rates too where numpy's BLAS fuses its 3 x 3 products in
# index order (OpenBLAS on x86-64 with FMA), else to rounding (the file says why).
_P = _native.PTR
_PATH_ARGS = [ctypes.c_int64, _P, ctypes.c_int64, _P, ctypes.c_int64, _P, _P, _P, _P, _P,
              _P]
_ROTATION_CODES = {"euler": 0, "axis": 1}


class CartesianPath:
    """Straight-line object path through via points, equations (7) and (8).

    Parameters
    ----------
    X_start : array_like, shape (4, 4)
        Start pose in the reference frame (m).
    vias : sequence of ViaPoint
        At least one. Segment ``k`` ends at ``vias[k].X`` and is timed by
        ``vias[k]``'s timing or limits.
    mode : {"stop", "blend"}
        ``"stop"``: rest at every via point (reached exactly). ``"blend"``: pass
        near them without stopping (not reached; shorter duration). See the
        module docstring.
    rotation : {"euler", "axis"}
        Rotation parameters interpolated: Euler angles (the paper's) or the
        equivalent axis (fixed-axis geodesic per segment).
    convention : str
        Euler convention (scipy: uppercase intrinsic), default ``"ZYX"``.
    blend_time : float, optional
        Requested overlap (s) of consecutive segments in ``"blend"`` mode, capped
        per via point by the available ramps.
    blend_radius : float, optional
        Alternative to ``blend_time``: distance (m) from the via point at which
        blending starts/ends, measured on the position.
    t0 : float
        Start time (s) of the path.

    Limits and the Euler option: the rotation "length" used with ``w_max`` /
    ``alpha_max`` is the equivalent-axis angle for ``"axis"`` (exact: ``|omega| =
    angle * dS/dt``) and the 1-norm of the Euler-angle change for ``"euler"``,
    which bounds ``|omega|`` but only the ``E theta''`` part of ``alpha``.

    Raises
    ------
    InputError
        Naming the field, e.g. ``"vias[2].timing.T2"`` or ``"vias[0].a_max"``.
    """

    def __init__(self, X_start, vias, mode: str = "stop", rotation: str = "euler",
                 convention: str = DEFAULT_EULER, blend_time: float | None = None,
                 blend_radius: float | None = None, t0: float = 0.0):
        if mode not in VIA_MODES:
            raise InputError(f"unknown via mode {mode!r}: use 'stop' or 'blend'", "mode")
        self.mode = mode
        self.rotation = check_rotation_option(rotation)
        self.convention = check_convention(convention)
        if blend_time is not None and blend_radius is not None:
            raise InputError("give blend_time or blend_radius, not both", "blend_radius")
        if (blend_time is not None or blend_radius is not None) and mode != "blend":
            raise InputError(f"only used with mode='blend', got mode={mode!r}",
                             "blend_time" if blend_time is not None else "blend_radius")
        self.blend_time = _positive_limit(blend_time, "blend_time")
        # a radius of 0 blends nothing: the path stops at each via as in "stop" mode
        self.blend_radius = (None if blend_radius is None else
                             0.0 if blend_radius == 0 else
                             _positive_limit(blend_radius, "blend_radius"))
        try:
            self.t0 = float(t0)
        except (TypeError, ValueError):
            raise InputError(f"expected a number, got {t0!r}", "t0") from None
        if not math.isfinite(self.t0):
            raise InputError(f"{self.t0} is not finite", "t0")

        X0 = check_transform(X_start, "X_start")
        if X0.shape != (4, 4):
            raise InputError(f"expected one pose of shape (4, 4), got shape {X0.shape}",
                             "X_start")
        vias = list(vias)
        if not vias:
            raise InputError("need at least one via point", "vias")
        frames = [X0]
        for k, via in enumerate(vias):
            if not isinstance(via, ViaPoint):
                raise InputError(f"expected a ViaPoint, got {type(via).__name__}",
                                 f"vias[{k}]")
            Xk = check_transform(via.X, f"vias[{k}].X")
            if Xk.shape != (4, 4):
                raise InputError(f"expected one pose of shape (4, 4), got shape {Xk.shape}",
                                 f"vias[{k}].X")
            frames.append(Xk)
        self.X_start = X0
        self.vias = tuple(vias)
        frames = np.stack(frames)
        self._frames = frames
        m = len(vias)

        # Parameter vectors at the path points.
        p = frames[:, :3, 3]
        R = frames[:, :3, :3]
        turns = [_turn_vector(v, R[k], R[k + 1], k) for k, v in enumerate(vias)]
        if self.rotation == "euler":
            # every via's principal angles in one conversion, then each made nearest the
            # previous one (as euler_parameters with a reference)
            raw = euler_from_matrices(R, self.convention, continuous=False)
            theta = [raw[0]]
            for k in range(1, m + 1):
                w = turns[k - 1]
                theta.append(nearest_euler_branch(raw[k], theta[-1], self.convention)
                             if w is None else
                             _euler_along_turn(theta[-1], R[k - 1], w, self.convention))
            theta = np.stack(theta)
            r = np.zeros((m, 3))
        else:
            theta = np.zeros((m + 1, 3))
            r = axis_parameters(R[:-1], R[1:])
            for k, w in enumerate(turns):
                if w is not None:      # the turn as written, in the previous frame
                    r[k] = R[k].T @ w
        x_pts = np.concatenate([p, theta], axis=1)
        dx = np.diff(x_pts, axis=0)
        len_pos = np.linalg.norm(dx[:, :3], axis=1)
        len_rot = (np.abs(dx[:, 3:]).sum(axis=1) if self.rotation == "euler"
                   else np.linalg.norm(r, axis=1))
        self.points = x_pts  # (m+1, 6); the rotation part is only meaningful for "euler"

        timings = [self._segment_timing(k, vias[k], len_pos[k], len_rot[k])
                   for k in range(m)]
        self.timings = tuple(timings)
        still = (len_pos < STILL_TOL) & (len_rot < STILL_TOL)
        self._still = still

        # Start times: back to back ("stop") or overlapping by the blends.
        blends = np.zeros(max(m - 1, 0))
        if self.mode == "blend":
            for k in range(m - 1):
                blends[k] = self._blend(k, timings, len_pos, still)
        self.blend_times = blends
        Tf = np.array([tm.Tf for tm in timings])
        starts = np.empty(m)
        starts[0] = self.t0
        for k in range(1, m):
            starts[k] = starts[k - 1] + Tf[k - 1] - blends[k - 1]
        ends = starts + Tf
        self.segment_times = np.stack([starts, ends], axis=1)
        self.t_end = float(ends.max())
        self.duration = self.t_end - self.t0

        pad = lambda a, v: np.concatenate([np.asarray([v], dtype=float), a])  # noqa: E731
        self._seg = _Segments(
            start=pad(starts, self.t0),
            T1=pad(np.array([tm.T1 for tm in timings]), 0.0),
            T2=pad(np.array([tm.T2 for tm in timings]), 0.0),
            Tf=pad(Tf, 0.0),
            x_base=np.concatenate([x_pts[:1], x_pts[:-1]], axis=0),
            dx=np.concatenate([np.zeros((1, 6)), dx], axis=0),
            R_base=np.concatenate([R[:1], R[:-1]], axis=0),
            r=np.concatenate([np.zeros((1, 3)), r], axis=0),
        )
        self._table = self._seg.table()
        # the Euler chain for the kernel: angle indices outermost first, each angle's axis
        self._euler_code = np.array(
            _chain_order(self.convention) + ["XYZ".index(a) for a in self.convention.upper()],
            dtype=np.int64)

    # -- construction helpers -------------------------------------------------
    def _segment_timing(self, k: int, via: ViaPoint, len_pos: float, len_rot: float) -> Timing:
        f = f"vias[{k}]"
        lim = {name: _positive_limit(getattr(via, name), f"{f}.{name}")
               for name in ("v_max", "a_max", "w_max", "alpha_max")}
        has_limits = any(v is not None for v in lim.values())
        moves = len_pos >= STILL_TOL or len_rot >= STILL_TOL
        if via.timing is not None:
            if has_limits:
                raise InputError("give a timing or limits, not both", f"{f}.timing")
            timing = Timing.coerce(via.timing, f"{f}.timing")
            if timing.Tf == 0 and moves:
                raise InputError(f"zero duration for a segment that moves {len_pos:.6g} m "
                                 f"and {len_rot:.6g} rad", f"{f}.timing.Tf")
            if moves:
                check_rates(timing, (len_pos, len_rot), f"{f}.timing.Tf",
                            f"a segment that moves {len_pos:.6g} m and {len_rot:.6g} rad")
            return timing
        if not moves:
            return Timing(0.0, 0.0, 0.0)
        if not has_limits:
            raise InputError("segment moves but has neither a timing nor limits "
                             "(v_max, a_max, w_max, alpha_max)", f)
        for v_name, a_name in (("v_max", "a_max"), ("w_max", "alpha_max")):
            if lim[v_name] is not None and lim[a_name] is None:
                raise InputError(f"needed with {v_name} (without it the speed would jump)",
                                 f"{f}.{a_name}")
        if len_pos >= STILL_TOL and lim["a_max"] is None:
            raise InputError(f"position moves {len_pos:.6g} m but neither v_max nor a_max "
                             "is given", f)
        if len_rot >= STILL_TOL and lim["alpha_max"] is None:
            raise InputError(f"rotation moves {len_rot:.6g} rad but neither w_max nor "
                             "alpha_max is given", f)
        inf = np.inf
        return timing_from_limits(
            [len_pos, len_rot],
            [lim["v_max"] or inf, lim["w_max"] or inf],
            [lim["a_max"] or inf, lim["alpha_max"] or inf],
            names=(f, f"{f}.v_max", f"{f}.a_max"))

    def _blend(self, k: int, timings, len_pos, still) -> float:
        """Overlap (s) of segment ``k``'s end with segment ``k + 1``'s start."""
        if still[k] or still[k + 1]:
            return 0.0
        a, b = timings[k], timings[k + 1]
        cap = min(a.decel_time, b.accel_time)
        if cap <= 0:
            return 0.0
        if self.blend_time is not None:
            return min(self.blend_time, cap)
        if self.blend_radius is not None:
            # In a ramp of length D, the distance covered in the b seconds next to
            # the rest end is L K b^2 / (2 D); solve for the distance = radius.
            cands = [cap]
            for tm, L, D in ((a, len_pos[k], a.decel_time), (b, len_pos[k + 1], b.accel_time)):
                if L >= STILL_TOL:
                    cands.append(math.sqrt(2.0 * D * self.blend_radius / (tm.K * L)))
            return min(cands)
        return cap

    # -- evaluation -------------------------------------------------------------
    @property
    def via_times(self) -> np.ndarray:
        """End time (s) of each segment, where via point ``k`` is reached in ``"stop"`` mode."""
        return self.segment_times[:, 1].copy()

    def time_grid(self, rate: float = DEFAULT_RATE) -> np.ndarray:
        """Sample times over the whole path at ``rate`` (Hz), see :func:`time_grid`."""
        return time_grid(self.duration, rate, self.t0)

    def sample(self, rate: float = DEFAULT_RATE) -> PathSamples:
        """:meth:`evaluate` on :meth:`time_grid`."""
        return self.evaluate(self.time_grid(rate))

    def evaluate(self, t, out=None) -> PathSamples:
        """Poses, twists and accelerations at times ``t``.

        Parameters
        ----------
        t : array_like, shape (N,)
            Absolute times (s); before ``t0`` the path rests at ``X_start``, after
            the end at the last via point.
        out : PathSamples, optional
            Arrays to write into (``X`` ``(N, 4, 4)``, ``V``, ``A`` ``(N, 6)``,
            ``segment`` ``(N,)`` int64, ``x`` ``(N, 6)`` for the Euler rotation, else
            None; C-contiguous float64), used by the compiled kernel (for a caller that
            allocates them on another thread); the numpy body makes its own.

        Returns
        -------
        PathSamples
        """
        t = check_finite(t, "t")
        if t.ndim > 1:
            raise InputError(f"expected a 1-D array of times, got shape {t.shape}", "t")
        t = np.atleast_1d(t)
        fn = _native.kernel("coopsim_path_eval", _PATH_ARGS)
        if fn is not None:
            return self._evaluate_native(fn, t, out)
        X, V, A, seg, x = blockwise(self._evaluate_block, len(t), t)
        return PathSamples(t=t, X=X, V=V, A=A, segment=seg,
                           x=x if self.rotation == "euler" else None)

    def _evaluate_native(self, fn, t, out=None) -> PathSamples:
        """:meth:`evaluate` by the compiled kernel: all times in one call, written straight
        into the outputs (``out``'s arrays when given)."""
        tc = np.ascontiguousarray(t, dtype=np.float64)
        N = len(tc)
        euler = self.rotation == "euler"
        if out is None:
            X, V, A = np.empty((N, 4, 4)), np.empty((N, 6)), np.empty((N, 6))
            seg = np.empty(N, dtype=np.int64)
            x = np.empty((N, 6)) if euler else None
        else:
            X, V, A, seg, x = out.X, out.V, out.A, out.segment, out.x
            if not (is_out_array(X, (N, 4, 4)) and is_out_array(V, (N, 6))
                    and is_out_array(A, (N, 6)) and is_out_array(seg, (N,), np.int64)
                    and (not euler or is_out_array(x, (N, 6)))):
                raise ValueError(f"out: expected C-contiguous arrays for {N} samples")
            x = x if euler else None
        p = _native.ptr
        t0, X0, V0, A0, s0 = p(tc), p(X), p(V), p(A), p(seg)
        x0 = p(x) if euler else None
        m, tab, rot, eul = len(self.timings), p(self._table), _ROTATION_CODES[self.rotation], \
            p(self._euler_code)
        errs = []

        def block(sl):
            # samples sl, every pointer moved to the first (a sample's pose depends on its
            # time alone: the kernel reuses a value only where its inputs are the same bits)
            k, n = sl.start, sl.stop - sl.start
            err = fn(n, t0 + 8 * k, m, tab, rot, eul, X0 + 128 * k, V0 + 48 * k, A0 + 48 * k,
                     s0 + 8 * k, None if x0 is None else x0 + 48 * k)
            if err != 0:
                errs.append(err)
        # long paths in blocks on both cores (the kernel releases the GIL)
        for_each_block(block, N)
        if errs:
            raise RuntimeError(f"coopsim native path kernel failed (code {errs[0]})")
        return PathSamples(t=t, X=X, V=V, A=A, segment=seg, x=x)

    def _evaluate_block(self, t):
        """:meth:`evaluate` on one block of times: ``(X, V, A, segment, x)`` (``x`` holds
        zeros for the equivalent-axis rotation)."""
        sg = self._seg
        m = len(self.timings)
        ib = np.clip(np.searchsorted(sg.start[1:], t, side="right"), 1, m)
        ia = ib - 1
        Sa, Sda, Sdda = s_profile_kernel(t - sg.start[ia], sg.T1[ia], sg.T2[ia], sg.Tf[ia])
        Sb, Sdb, Sddb = s_profile_kernel(t - sg.start[ib], sg.T1[ib], sg.T2[ib], sg.Tf[ib])
        dxa, dxb = sg.dx[ia], sg.dx[ib]
        x = sg.x_base[ia] + dxa * Sa[:, None] + dxb * Sb[:, None]
        xd = dxa * Sda[:, None] + dxb * Sdb[:, None]
        xdd = dxa * Sdda[:, None] + dxb * Sddb[:, None]
        if self.rotation == "euler":
            X, V, A = euler_kinematics(x, xd, xdd, self.convention)
            x_out = x
        else:
            axes = np.stack([sg.r[ia], sg.r[ib]], axis=1)
            s = np.stack([Sa, Sb], axis=1)
            sd = np.stack([Sda, Sdb], axis=1)
            sdd = np.stack([Sdda, Sddb], axis=1)
            Rm, omega, alpha = rotation_chain_kinematics(sg.R_base[ia], axes, s, sd, sdd)
            X = transforms_from(Rm, x[:, :3])
            V = np.concatenate([xd[:, :3], omega], axis=1)
            A = np.concatenate([xdd[:, :3], alpha], axis=1)
            x_out = np.zeros((len(t), 0))
        return X, V, A, (ib - 1).astype(int), x_out


def cartesian_line(X1, X2, t, timing: Timing, rotation: str = "euler",
                   convention: str = DEFAULT_EULER):
    """Straight line from frame ``X1`` to ``X2`` under the time law, equation (7).

    ``x(t) = x1 (1 - S(t)) + x2 S(t)`` on ``[p; Euler angles]`` (``rotation="euler"``,
    the second frame's angles chosen nearest to the first's), or the position part
    so and ``R(t) = R1 exp(S(t) log(R1^T R2))`` (``rotation="axis"``). ``S`` is
    equation (8) with ``timing``.

    Parameters
    ----------
    X1, X2 : array_like, shape (4, 4)
        Start and end poses in the reference frame (m).
    t : array_like, shape (N,)
        Times (s) from the start of the line; clamped to the ends outside ``[0, Tf]``.
    timing : Timing
    rotation : {"euler", "axis"}
    convention : str
        Euler convention (``rotation="euler"`` only).

    Returns
    -------
    X : ndarray, shape (N, 4, 4)
    V : ndarray, shape (N, 6)
        Twists ``[v; omega]`` in the reference frame (m/s, rad/s).
    A : ndarray, shape (N, 6)
        Accelerations ``[a; alpha]`` (m/s^2, rad/s^2).
    """
    X1 = check_transform(X1, "X1")
    if X1.shape != (4, 4):
        raise InputError(f"expected one pose of shape (4, 4), got {X1.shape}", "X1")
    path = CartesianPath(X1, [ViaPoint(X2, timing=timing)], mode="stop", rotation=rotation,
                         convention=convention)
    s = path.evaluate(t)
    return s.X, s.V, s.A

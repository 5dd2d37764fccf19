"""The paper's time law S(t) (equation (8)) and timing from velocity limits.

S(t) runs from 0 to 1 over one interpolation segment: constant acceleration on
``[0, T1]``, constant speed ``K`` on ``[T1, T2]``, constant deceleration on
``[T2, Tf]``, with ``K = 2 / (Tf + T2 - T1)`` so that ``S(Tf) = 1``.

Everything here is batched: ``t`` may be any array, and the timing values may be
arrays broadcasting against it (one timing per sample), which is how a path with
many segments evaluates every sample in one call.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from coopsim.errors import InputError

__all__ = ["Timing", "s_profile", "s_profile_kernel", "timing_from_limits",
           "check_timing"]


def _scalar(value, field: str) -> float:
    """A finite or infinite float; NaN and non-numbers raise :class:`InputError`."""
    try:
        x = float(value)
    except (TypeError, ValueError):
        raise InputError(f"expected a number, got {value!r}", field) from None
    if math.isnan(x):
        raise InputError("is NaN, expected a number", field)
    return x


def check_timing(T1, T2, Tf, allow_zero: bool = False) -> tuple[float, float, float]:
    """Validate one segment's switching times; return them as floats (seconds).

    Requires ``0 <= T1 <= T2 <= Tf`` and ``Tf > 0``, all finite. With
    ``allow_zero``, the zero-duration segment ``T1 = T2 = Tf = 0`` is accepted too.

    Raises
    ------
    InputError
        With field ``"T1"``, ``"T2"`` or ``"Tf"``, e.g. ``"T2: start of deceleration 3 s is after the end Tf = 2 s, ..."``.
    """
    vals = {"T1": _scalar(T1, "T1"), "T2": _scalar(T2, "T2"), "Tf": _scalar(Tf, "Tf")}
    for name, x in vals.items():
        if not math.isfinite(x):
            raise InputError(f"{x} s is not finite", name)
        if x < 0:
            raise InputError(f"{x:g} s is negative, expected >= 0", name)
    T1, T2, Tf = vals["T1"], vals["T2"], vals["Tf"]
    if Tf == 0 and not allow_zero:
        raise InputError("duration 0 s must be > 0", "Tf")
    if T1 > T2:
        raise InputError(f"end of acceleration {T1:g} s is after start of deceleration "
                         f"T2 = {T2:g} s, expected T1 <= T2", "T1")
    if T2 > Tf:
        raise InputError(f"start of deceleration {T2:g} s is after the end Tf = {Tf:g} s, "
                         "expected T2 <= Tf", "T2")
    return T1, T2, Tf


def s_profile_kernel(t, T1, T2, Tf):
    """Equation (8) without validation: ``(S, Sd, Sdd)`` for broadcast arrays.

    The hot kernel behind :func:`s_profile`; ``T1``, ``T2``, ``Tf`` may be arrays
    (one timing per sample). A zero-duration timing (``Tf = 0``) is a step:
    ``S = 1`` for ``t >= 0``. See :func:`s_profile` for the conventions.
    """
    t = np.asarray(t, dtype=float)
    T1 = np.asarray(T1, dtype=float)
    T2 = np.asarray(T2, dtype=float)
    Tf = np.asarray(Tf, dtype=float)
    t, T1, T2, Tf = np.broadcast_arrays(t, T1, T2, Tf)
    denom = Tf + T2 - T1
    K = np.divide(2.0, denom, out=np.zeros_like(denom), where=denom > 0)
    Td = Tf - T2  # deceleration time
    accel = np.divide(K, T1, out=np.zeros_like(K), where=T1 > 0)
    decel = np.divide(K, Td, out=np.zeros_like(K), where=Td > 0)

    # Time spent so far in each phase; the sum of the three phase integrals is S.
    tau1 = np.clip(t, 0.0, T1)
    tau2 = np.clip(t, T1, T2) - T1
    tau3 = np.clip(t, T2, Tf) - T2
    # [0, T1]: K t^2 / (2 T1); [T1, T2]: + K (t - T1), i.e. K t - K T1 / 2;
    # [T2, Tf]: + K (t - T2) - K (t - T2)^2 / (2 (Tf - T2)), i.e. the third line of (8)
    S = 0.5 * accel * tau1**2 + K * (tau2 + tau3) - 0.5 * decel * tau3**2
    # Right-continuous phases: a switching instant belongs to the phase it starts.
    in_accel = t < T1
    outside = (t < 0.0) | (t >= Tf)
    Sd = np.where(in_accel, accel * tau1, K - decel * tau3)
    Sdd = np.where(in_accel, accel, np.where(t < T2, 0.0, -decel))
    S = np.where(t >= Tf, 1.0, S)  # exactly 1 at rest at the end
    Sd = np.where(outside, 0.0, Sd)
    Sdd = np.where(outside, 0.0, Sdd)
    return S, Sd, Sdd


def s_profile(t, T1, T2, Tf):
    """The paper's time law S(t), equation (8), with analytical derivatives.

    .. math::

        S(t) = \\begin{cases}
            K t^2 / (2 T_1) & 0 \\le t \\le T_1 \\\\
            K t - K T_1 / 2 & T_1 \\le t \\le T_2 \\\\
            -K (t - T_2)^2 / (2 (T_f - T_2)) + K t - K T_1 / 2 & T_2 \\le t \\le T_f
        \\end{cases}, \\qquad K = \\frac{2}{T_f + T_2 - T_1}

    (the printed third line's ``K t_1 / 2`` is read as ``K T_1 / 2``; with it
    ``S(T_f) = 1``).

    Parameters
    ----------
    t : array_like, shape (...)
        Times (s) from the start of the segment.
    T1, T2, Tf : float
        End of acceleration, start of deceleration, end of the segment (s);
        ``0 <= T1 <= T2 <= Tf``, ``Tf > 0``.

    Returns
    -------
    S, Sd, Sdd : ndarray, shape (...)
        ``S`` (dimensionless), ``dS/dt`` (1/s), ``d2S/dt2`` (1/s^2). Before 0,
        ``S = 0``; from ``Tf`` on, ``S = 1``; the derivatives are 0 outside
        ``[0, Tf)``. At a switching instant the value of the phase starting there
        is returned (right-continuous), so at ``Tf`` the segment is at rest.
        ``T1 = 0`` (no acceleration phase) makes the speed jump from 0 to ``K`` at
        0, ``T2 = Tf`` makes it jump from ``K`` to 0 at ``Tf``; both are allowed.

    Raises
    ------
    InputError
        Bad timing, naming ``"T1"``, ``"T2"`` or ``"Tf"``.
    """
    T1, T2, Tf = check_timing(T1, T2, Tf)
    return s_profile_kernel(t, T1, T2, Tf)


@dataclass(frozen=True)
class Timing:
    """Switching times of one segment of the time law (s), see :func:`s_profile`.

    ``T1`` end of acceleration, ``T2`` start of deceleration, ``Tf`` duration.
    ``Timing(0, 0, 0)`` is a zero-duration segment (a step from S = 0 to S = 1);
    it is what :func:`timing_from_limits` returns for a zero length.
    """

    T1: float
    T2: float
    Tf: float

    def __post_init__(self):
        T1, T2, Tf = check_timing(self.T1, self.T2, self.Tf, allow_zero=True)
        object.__setattr__(self, "T1", T1)
        object.__setattr__(self, "T2", T2)
        object.__setattr__(self, "Tf", Tf)

    @classmethod
    def symmetric(cls, Tf: float, ramp: float) -> "Timing":
        """Equal acceleration and deceleration times ``ramp`` (s): ``(ramp, Tf - ramp, Tf)``."""
        return cls(ramp, Tf - ramp, Tf)

    @classmethod
    def coerce(cls, value, field: str = "timing") -> "Timing":
        """A :class:`Timing` from a Timing, a ``(T1, T2, Tf)`` sequence or a mapping.

        Errors carry ``field`` as prefix, e.g. ``"vias[2].timing.T2"``.
        """
        try:
            if isinstance(value, Timing):
                return value
            if isinstance(value, dict):
                missing = {"T1", "T2", "Tf"} - set(value)
                if missing:
                    raise InputError(f"missing {', '.join(sorted(missing))}")
                return cls(value["T1"], value["T2"], value["Tf"])
            vals = list(value)
            if len(vals) != 3:
                raise InputError(f"expected (T1, T2, Tf), got {len(vals)} values")
            return cls(*vals)
        except InputError as exc:
            raise exc.with_context(field) from None
        except TypeError:
            raise InputError(f"expected a Timing or (T1, T2, Tf), got {value!r}",
                             field) from None

    @property
    def K(self) -> float:
        """Peak speed of S (1/s): ``2 / (Tf + T2 - T1)``; 0 for a zero duration."""
        d = self.Tf + self.T2 - self.T1
        return 2.0 / d if d > 0 else 0.0

    @property
    def accel_time(self) -> float:
        """Duration of the acceleration phase (s), ``T1``."""
        return self.T1

    @property
    def decel_time(self) -> float:
        """Duration of the deceleration phase (s), ``Tf - T2``."""
        return self.Tf - self.T2

    def profile(self, t):
        """``(S, Sd, Sdd)`` at times ``t`` (s) from the segment start, equation (8)."""
        return s_profile_kernel(t, self.T1, self.T2, self.Tf)

    def scaled(self, factor: float) -> "Timing":
        """All times multiplied by ``factor`` >= 0 (speeds / factor, accelerations / factor^2)."""
        return Timing(self.T1 * factor, self.T2 * factor, self.Tf * factor)


def check_rates(timing: Timing, lengths, field: str, what: str) -> None:
    """InputError (at ``field``) where ``timing`` is so short for a motion of
    ``lengths`` (m or rad each) that its peak speed or acceleration, or their squares
    and products (what rates, accelerations and torques are made of), are not finite
    numbers: a duration of 1e-300 s for a metre, nothing a plan could hold (without it
    the plan's values would be infinite or NaN). ``what`` names the motion."""
    ramps = [float(r) for r in (timing.T1, timing.Tf - timing.T2) if r > 0]
    for length in np.ravel(np.asarray(lengths, dtype=float)):
        v = float(length) * float(timing.K)        # Python floats: inf, not a warning
        a = v / min(ramps) if ramps else 0.0
        if not (math.isfinite(v * v) and math.isfinite(a * v) and math.isfinite(a * a)):
            raise InputError(f"a duration of {timing.Tf:g} s is too short for {what}: its "
                             "speed and acceleration would not be finite numbers", field)


def _limit_array(value, name: str, n: int) -> np.ndarray:
    if value is None:
        return np.full(n, np.inf)
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise InputError(f"expected numbers, got {value!r}", name) from None
    arr = np.broadcast_to(arr, (n,)) if arr.ndim <= 1 and arr.size in (1, n) else arr
    if arr.shape != (n,):
        raise InputError(f"expected {n} values (one per length), got shape "
                         f"{np.shape(value)}", name)
    if np.any(np.isnan(arr)):
        raise InputError(f"NaN at index {int(np.argmax(np.isnan(arr)))}", name)
    if np.any(arr <= 0):
        i = int(np.argmax(arr <= 0))
        raise InputError(f"{arr[i]:g} at index {i} must be > 0", name)
    return arr


def timing_from_limits(length, v_max=None, a_max=None, min_duration: float = 0.0,
                       names: tuple[str, str, str] = ("length", "v_max", "a_max")) -> Timing:
    """Fastest symmetric time law moving ``length`` within ``v_max`` and ``a_max``.

    One quantity: accelerate at ``a_max`` up to ``v_max``, cruise, decelerate at
    ``a_max`` (trapezoidal speed); when ``length < v_max^2 / a_max`` the cruise
    vanishes and the profile is triangular with peak speed ``sqrt(length a_max)``.

    Several quantities moved by the same S(t) (e.g. a position length in m and a
    rotation angle in rad, or every joint of a move): pass arrays. The result is the
    fastest common timing under which *every* quantity respects its own limits. It
    is at least as slow as the slowest quantity alone (equal to it when one
    quantity's limits dominate both speed and acceleration). Simply taking the
    longest single timing is not enough: its shorter ramps can exceed another
    quantity's acceleration limit.

    With ``d = Tf - T1`` (``1/K``) and ``Ta = T1 = Tf - T2``, quantity ``i``
    needs ``L_i / d <= v_i`` and ``L_i / (d Ta) <= a_i``; the minimum of
    ``Tf = d + Ta`` is at ``d = max(max_i L_i / v_i, sqrt(P))``, ``Ta = P / d``
    with ``P = max_i L_i / a_i``.

    Parameters
    ----------
    length : float or array_like, shape (m,)
        Distances to travel, >= 0 (m, rad, or any unit matching the limits).
    v_max, a_max : float or array_like, shape (m,), optional
        Speed and acceleration limits, > 0, ``inf`` or None for no limit. Without
        an acceleration limit (``a_max`` None/inf) the ramps have zero length and
        the speed jumps at start and end.
    min_duration : float
        Lower bound on ``Tf`` (s). A faster law is stretched uniformly (speeds
        divided by the stretch factor, accelerations by its square), so limits
        still hold. A zero length gives ``Timing(0, 0, 0)`` (a zero-duration
        segment) unless ``min_duration > 0``, which gives a wait of that length
        with half-length ramps.
    names : (str, str, str)
        Field names used in error messages.

    Returns
    -------
    Timing

    Raises
    ------
    InputError
        Negative/NaN lengths, non-positive limits, or a length > 0 with neither
        limit finite.
    """
    n_len, n_v, n_a = names
    try:
        L = np.atleast_1d(np.asarray(length, dtype=float))
    except (TypeError, ValueError):
        raise InputError(f"expected numbers, got {length!r}", n_len) from None
    if L.ndim != 1:
        raise InputError(f"expected a number or a 1-D array, got shape {L.shape}", n_len)
    if not np.all(np.isfinite(L)):
        raise InputError(f"non-finite value {L[~np.isfinite(L)][0]}", n_len)
    if np.any(L < 0):
        raise InputError(f"{L[L < 0][0]:g} is negative, expected >= 0", n_len)
    v = _limit_array(v_max, n_v, L.size)
    a = _limit_array(a_max, n_a, L.size)
    md = _scalar(min_duration, "min_duration")
    if not math.isfinite(md) or md < 0:
        raise InputError(f"{md:g} s must be finite and >= 0", "min_duration")

    moving = L > 0
    unlimited = moving & np.isinf(v) & np.isinf(a)
    if np.any(unlimited):
        i = int(np.argmax(unlimited))
        raise InputError(f"length {L[i]:g} at index {i} moves with neither a finite "
                         f"{n_v} nor a finite {n_a}", n_len)
    if not np.any(moving):
        return Timing(0.0, 0.0, 0.0) if md == 0 else Timing(0.5 * md, 0.5 * md, md)

    d_speed = float(np.max(np.where(moving, L / v, 0.0)))
    P = float(np.max(np.where(moving, L / a, 0.0)))
    d = max(d_speed, math.sqrt(P))
    Ta = P / d
    Tf = d + Ta
    if Tf < md:
        scale = md / Tf
        d, Ta, Tf = d * scale, Ta * scale, md
    # T2 = Tf - Ta; guard against rounding making T1 a hair above T2 (triangular case)
    T2 = max(Tf - Ta, Ta)
    return Timing(Ta, T2, max(Tf, T2))

"""Tests of the time law, equation (8), and of timing from limits."""

import math

import numpy as np
import pytest

from coopsim.errors import InputError
from coopsim.trajectory import Timing, s_profile, timing_from_limits

TIMINGS = [(1.0, 2.0, 3.0), (0.5, 3.0, 4.0), (1.2, 1.2, 2.4), (0.0, 2.0, 3.0),
           (1.0, 3.0, 3.0), (0.3, 0.9, 1.7)]


def printed_equation_8(t, T1, T2, Tf):
    """The three lines of equation (8) as printed (third line's typo read as K T1 / 2)."""
    K = 2.0 / (Tf + T2 - T1)
    if t <= T1:
        return K * t**2 / (2 * T1)
    if t <= T2:
        return K * t - K * T1 / 2
    return -K * (t - T2) ** 2 / (2 * (Tf - T2)) + K * t - K * T1 / 2


@pytest.mark.parametrize("timing", TIMINGS)
def test_end_values(timing):
    S, Sd, Sdd = s_profile(np.array([0.0, timing[2]]), *timing)
    assert S[0] == 0.0
    assert S[1] == 1.0
    assert Sd[1] == 0.0 and Sdd[1] == 0.0


@pytest.mark.parametrize("timing", TIMINGS)
def test_matches_printed_equation(timing):
    t = np.linspace(0.0, timing[2], 401)[1:-1]
    expected = [printed_equation_8(ti, *timing) for ti in t]
    S, _, _ = s_profile(t, *timing)
    np.testing.assert_allclose(S, expected, rtol=0, atol=1e-14)


@pytest.mark.parametrize("timing", [(1.0, 2.0, 3.0), (0.5, 3.0, 4.0), (1.2, 1.2, 2.4)])
def test_continuity_at_switching_times(timing):
    T1, T2, _ = timing
    eps = 1e-9
    for Ts in (T1, T2):
        S, Sd, _ = s_profile(np.array([Ts - eps, Ts + eps]), *timing)
        assert abs(S[1] - S[0]) < 10 * eps
        assert abs(Sd[1] - Sd[0]) < 1e-6


@pytest.mark.parametrize("timing", TIMINGS)
def test_peak_speed_is_K(timing):
    T1, T2, Tf = timing
    K = 2.0 / (Tf + T2 - T1)
    t = np.linspace(0.0, Tf, 20001)
    _, Sd, _ = s_profile(t, *timing)
    assert Sd.max() == pytest.approx(K, rel=1e-12)
    assert Timing(*timing).K == pytest.approx(K, rel=1e-15)
    # the cruise, when there is one, is at exactly K
    cruise = (t > T1) & (t < T2)
    if cruise.any():
        np.testing.assert_allclose(Sd[cruise], K, rtol=1e-14)


@pytest.mark.parametrize("timing", [(1.0, 2.0, 3.0), (0.5, 3.0, 4.0), (1.2, 1.2, 2.4)])
def test_derivatives_against_finite_differences(timing):
    T1, T2, Tf = timing
    h = 1e-5
    t = np.linspace(0.0, Tf, 997)[1:-1]
    t = t[(np.abs(t - T1) > 2 * h) & (np.abs(t - T2) > 2 * h)]
    S, Sd, Sdd = s_profile(t, *timing)
    Sp, Sdp, _ = s_profile(t + h, *timing)
    Sm, Sdm, _ = s_profile(t - h, *timing)
    np.testing.assert_allclose(Sd, (Sp - Sm) / (2 * h), atol=1e-9)
    np.testing.assert_allclose(Sdd, (Sdp - Sdm) / (2 * h), atol=1e-8)


def test_triangular_profile():
    # T1 = T2: accelerate for half, decelerate for half; peak 2 / Tf at the middle
    S, Sd, Sdd = s_profile(np.array([0.5, 1.0, 1.5]), 1.0, 1.0, 2.0)
    np.testing.assert_allclose(S, [0.125, 0.5, 0.875])
    assert Sd[1] == pytest.approx(1.0)
    np.testing.assert_allclose(Sdd, [1.0, -1.0, -1.0])


def test_clamps_outside_the_segment():
    S, Sd, Sdd = s_profile(np.array([-5.0, -1e-12, 3.0 + 1e-12, 100.0]), 1.0, 2.0, 3.0)
    np.testing.assert_array_equal(S, [0.0, 0.0, 1.0, 1.0])
    np.testing.assert_array_equal(Sd, 0.0)
    np.testing.assert_array_equal(Sdd, 0.0)


def test_zero_ramps_make_the_speed_jump():
    K = 2.0 / (3.0 + 2.0 - 0.0)
    _, Sd, Sdd = s_profile(np.array([-1e-9, 0.0]), 0.0, 2.0, 3.0)
    assert Sd[0] == 0.0 and Sd[1] == pytest.approx(K)  # T1 = 0: jump at the start
    K = 2.0 / (3.0 + 3.0 - 1.0)
    _, Sd, _ = s_profile(np.array([3.0 - 1e-9, 3.0]), 1.0, 3.0, 3.0)
    assert Sd[0] == pytest.approx(K) and Sd[1] == 0.0  # T2 = Tf: jump at the end


def test_keeps_the_shape_of_t():
    S, Sd, Sdd = s_profile(np.full((2, 3), 1.5), 1.0, 2.0, 3.0)
    assert S.shape == Sd.shape == Sdd.shape == (2, 3)
    assert np.ndim(s_profile(1.5, 1.0, 2.0, 3.0)[0]) == 0


@pytest.mark.parametrize("args, match", [
    ((1.0, 2.0, 0.0), r"^Tf: duration 0 s must be > 0"),
    ((0.0, 0.0, -1.0), r"^Tf: -1 s is negative"),
    ((2.5, 2.0, 3.0), r"^T1: end of acceleration 2.5 s is after start of deceleration"),
    ((1.0, 3.5, 3.0), r"^T2: start of deceleration 3.5 s is after the end Tf = 3 s"),
    ((-0.5, 2.0, 3.0), r"^T1: -0.5 s is negative"),
    ((1.0, float("nan"), 3.0), r"^T2: is NaN"),
    ((1.0, 2.0, float("inf")), r"^Tf: inf s is not finite"),
    ((1.0, "two", 3.0), r"^T2: expected a number, got 'two'"),
])
def test_bad_timing(args, match):
    with pytest.raises(InputError, match=match):
        s_profile(0.5, *args)
    if args[2] != 0.0:  # Timing accepts only the all-zero zero-duration case
        with pytest.raises(InputError, match=match):
            Timing(*args)


def test_timing_zero_duration_is_a_step():
    tm = Timing(0, 0, 0)
    S, Sd, _ = tm.profile(np.array([-1.0, 0.0, 1.0]))
    np.testing.assert_array_equal(S, [0.0, 1.0, 1.0])
    np.testing.assert_array_equal(Sd, 0.0)
    assert tm.K == 0.0


def test_timing_coerce_prefixes_the_field():
    assert Timing.coerce((1, 2, 3)) == Timing(1.0, 2.0, 3.0)
    assert Timing.coerce({"T1": 1, "T2": 2, "Tf": 3}) == Timing(1.0, 2.0, 3.0)
    with pytest.raises(InputError, match=r"^seg\.timing\.T2: start of deceleration 4 s"):
        Timing.coerce((1, 4, 3), "seg.timing")
    with pytest.raises(InputError, match=r"^timing: expected \(T1, T2, Tf\), got 2 values"):
        Timing.coerce((1, 2))
    with pytest.raises(InputError, match=r"^timing: missing Tf"):
        Timing.coerce({"T1": 1, "T2": 2})


def _sampled_extremes(timing, length):
    t = np.linspace(0.0, timing.Tf, 40001)
    S, Sd, Sdd = timing.profile(t)
    return S[-1], np.max(np.abs(length * Sd)), np.max(np.abs(length * Sdd))


def test_limits_trapezoidal_hand_computed():
    # 1 m at 0.5 m/s, 1 m/s^2: 0.5 s ramps covering 0.125 m each, 0.75 m cruise in 1.5 s
    tm = timing_from_limits(1.0, 0.5, 1.0)
    assert (tm.T1, tm.T2, tm.Tf) == pytest.approx((0.5, 2.0, 2.5))
    end, v, a = _sampled_extremes(tm, 1.0)
    assert end == 1.0
    assert v == pytest.approx(0.5, rel=1e-12)
    assert a == pytest.approx(1.0, rel=1e-12)


def test_limits_triangular_when_no_cruise():
    # 0.1 m with v_max 1, a_max 1: v_max is never reached, peak sqrt(0.1) m/s
    tm = timing_from_limits(0.1, 1.0, 1.0)
    assert tm.T1 == pytest.approx(tm.T2)
    assert tm.Tf == pytest.approx(2 * math.sqrt(0.1))
    _, v, a = _sampled_extremes(tm, 0.1)
    assert v == pytest.approx(math.sqrt(0.1), rel=1e-4)
    assert v < 1.0
    assert a == pytest.approx(1.0, rel=1e-12)


def test_limits_combined_respect_every_quantity():
    # position 1 m (v 10, a 1) alone: triangular, Tf = 2 s, 1 s ramps.
    # rotation 1 rad (w 0.5, alpha 100) alone: Tf = 2.005 s with 5 ms ramps, which
    # would accelerate the position at 100 m/s^2. Common: d = 2, Ta = 0.5, Tf = 2.5.
    single = [timing_from_limits(1.0, 10.0, 1.0), timing_from_limits(1.0, 0.5, 100.0)]
    assert single[1].Tf == pytest.approx(2.005)
    _, _, a_pos_with_rot_timing = _sampled_extremes(single[1], 1.0)
    assert a_pos_with_rot_timing > 50  # why "the longest single timing" is not enough
    tm = timing_from_limits([1.0, 1.0], [10.0, 0.5], [1.0, 100.0])
    assert (tm.T1, tm.T2, tm.Tf) == pytest.approx((0.5, 2.0, 2.5))
    assert tm.Tf >= max(s.Tf for s in single)
    ratios = []
    for L, v_max, a_max in ((1.0, 10.0, 1.0), (1.0, 0.5, 100.0)):
        _, v, a = _sampled_extremes(tm, L)
        assert v <= v_max * (1 + 1e-12) and a <= a_max * (1 + 1e-12)
        ratios += [v / v_max, a / a_max]
    assert max(ratios) == pytest.approx(1.0)  # some limit is reached: not slower than needed


def test_limits_one_dominating_quantity_gives_its_own_timing():
    big = timing_from_limits(2.0, 0.5, 1.0)
    both = timing_from_limits([2.0, 0.1], [0.5, 1.0], [1.0, 5.0])
    assert (both.T1, both.T2, both.Tf) == pytest.approx((big.T1, big.T2, big.Tf))


def test_limits_zero_length_and_min_duration():
    assert timing_from_limits(0.0, 1.0, 1.0) == Timing(0.0, 0.0, 0.0)
    assert timing_from_limits(0.0, 1.0, 1.0, min_duration=2.0) == Timing(1.0, 1.0, 2.0)
    tm = timing_from_limits(1.0, 0.5, 1.0, min_duration=5.0)  # stretched from 2.5 s
    assert tm.Tf == pytest.approx(5.0)
    end, v, a = _sampled_extremes(tm, 1.0)
    assert end == 1.0
    assert v == pytest.approx(0.25, rel=1e-9)  # speed / 2
    assert a == pytest.approx(0.25, rel=1e-9)  # acceleration / 4


def test_limits_without_acceleration_limit_jump():
    tm = timing_from_limits(1.0, v_max=0.5)
    assert (tm.T1, tm.T2, tm.Tf) == pytest.approx((0.0, 2.0, 2.0))


@pytest.mark.parametrize("kwargs, match", [
    (dict(length=-1.0, v_max=1.0, a_max=1.0), r"^length: -1 is negative"),
    (dict(length=float("nan"), v_max=1.0, a_max=1.0), r"^length: non-finite value nan"),
    (dict(length=1.0, v_max=0.0, a_max=1.0), r"^v_max: 0 at index 0 must be > 0"),
    (dict(length=[1.0, 2.0], v_max=1.0, a_max=[1.0, -2.0]),
     r"^a_max: -2 at index 1 must be > 0"),
    (dict(length=[1.0, 2.0], v_max=[1.0, 1.0, 1.0], a_max=1.0),
     r"^v_max: expected 2 values \(one per length\)"),
    (dict(length=1.0, v_max=float("nan"), a_max=1.0), r"^v_max: NaN at index 0"),
    (dict(length=1.0), r"^length: length 1 at index 0 moves with neither a finite v_max"),
    (dict(length=1.0, v_max=1.0, a_max=1.0, min_duration=-1.0),
     r"^min_duration: -1 s must be finite and >= 0"),
])
def test_limits_bad_input(kwargs, match):
    with pytest.raises(InputError, match=match):
        timing_from_limits(**kwargs)

"""Tests of the time grid."""

import numpy as np
import pytest

from coopsim.errors import InputError
from coopsim.trajectory import DEFAULT_RATE, time_grid


def test_whole_number_of_steps():
    t = time_grid(1.0, 100.0)
    assert len(t) == 101
    assert t[0] == 0.0 and t[-1] == 1.0
    np.testing.assert_allclose(np.diff(t), 0.01, rtol=1e-9)


def test_one_kilohertz_with_a_fractional_end():
    t = time_grid(2.0005, 1000.0, t0=3.0)
    assert t[0] == 3.0
    assert t[-1] == 3.0 + 2.0005  # exactly the end time t0 + duration
    assert len(t) == 2002
    steps = np.diff(t)
    np.testing.assert_allclose(steps[:-1], 1e-3, rtol=1e-9)
    assert 0 < steps[-1] < 1e-3


def test_default_rate_and_zero_duration():
    t = time_grid(0.5)
    assert len(t) == round(0.5 * DEFAULT_RATE) + 1
    np.testing.assert_array_equal(time_grid(0.0, t0=2.0), [2.0])


def test_no_near_duplicate_end_sample():
    # 0.3 * 10 = 3.0000000000000004 in floating point: still 3 steps, not 4
    t = time_grid(0.3, 10.0)
    assert len(t) == 4
    assert t[-1] == 0.3


@pytest.mark.parametrize("args, match", [
    ((-1.0,), r"^duration: -1 s is negative"),
    ((1.0, 0.0), r"^rate: 0 Hz must be > 0"),
    ((float("nan"),), r"^duration: nan is not finite"),
    ((1.0, 100.0, "x"), r"^t0: expected a number, got 'x'"),
])
def test_bad_input(args, match):
    with pytest.raises(InputError, match=match):
        time_grid(*args)

"""Tests of synchronised joint-space moves."""

import numpy as np
import pytest

from coopsim.errors import InputError
from coopsim.trajectory import JointMove, JointSequence, Timing, joint_wait, time_grid

from traj_helpers import fd_derivative


def test_limits_slowest_joint_sets_the_pace():
    # joint 0: 1 rad at 0.5 rad/s, 1 rad/s^2 alone takes 2.5 s (0.5 s ramps);
    # joint 1: 0.5 rad at 1 rad/s, 1 rad/s^2 alone takes 1.41 s. Together: joint 0's.
    mv = JointMove([0.0, 0.0, 0.2], [1.0, -0.5, 0.2], qd_max=[0.5, 1.0, 1.0],
                   qdd_max=[1.0, 1.0, 1.0])
    assert (mv.timing.T1, mv.timing.T2, mv.timing.Tf) == pytest.approx((0.5, 2.0, 2.5))
    t = time_grid(mv.duration, 1000.0)
    q, qd, qdd = mv.evaluate(t)
    assert np.abs(qd).max(axis=0) == pytest.approx([0.5, 0.25, 0.0])
    assert np.abs(qdd).max(axis=0) == pytest.approx([1.0, 0.5, 0.0])
    np.testing.assert_allclose(q[-1], [1.0, -0.5, 0.2])
    # every joint finishes together: all still moving just before the end
    assert np.all(np.abs(qd[-2, :2]) > 0)


def test_against_finite_differences_and_straight_line():
    mv = JointMove([0.1, -0.2], [0.9, 0.4], timing=(0.3, 0.8, 1.2))
    t = np.linspace(0.01, 1.19, 119)
    t = t[np.min(np.abs(t[:, None] - np.array([0.3, 0.8])), axis=1) > 1e-4]
    q, qd, qdd = mv.evaluate(t)
    np.testing.assert_allclose(qd, fd_derivative(lambda tt: mv.evaluate(tt)[0], t), atol=1e-8)
    np.testing.assert_allclose(qdd, fd_derivative(lambda tt: mv.evaluate(tt)[1], t), atol=1e-7)
    # q - q0 always parallel to q1 - q0 (a straight line in joint space)
    d = q - [0.1, -0.2]
    np.testing.assert_allclose(d[:, 0] * 0.6 - d[:, 1] * 0.8, 0.0, atol=1e-15)


def test_no_motion_and_waits():
    still = JointMove([0.3, 0.3], [0.3, 0.3], qd_max=1.0, qdd_max=1.0)
    assert still.duration == 0.0
    w = joint_wait([0.3, 0.3], 2.0)
    assert w.duration == 2.0
    q, qd, _ = w.evaluate(np.linspace(0, 2, 5))
    np.testing.assert_array_equal(q, 0.3)
    np.testing.assert_array_equal(qd, 0.0)


def test_sequence_on_a_common_grid():
    a = JointMove([0.0, 0.0], [1.0, 0.5], timing=(0.5, 1.5, 2.0))
    w = joint_wait([1.0, 0.5], 1.0)
    b = JointMove([1.0, 0.5], [0.0, 1.0], qd_max=1.0, qdd_max=2.0)
    seq = JointSequence([a, w, b], t0=1.0)
    np.testing.assert_allclose(seq.start_times, [1.0, 3.0, 4.0])
    assert seq.duration == pytest.approx(3.0 + b.duration)
    t = seq.time_grid(1000.0)
    q, qd, qdd, idx = seq.evaluate(t)
    # each piece equals the move evaluated on its own local time
    for k, mv in enumerate(seq.moves):
        sel = idx == k
        ref = mv.evaluate(t[sel] - seq.start_times[k])
        np.testing.assert_allclose(q[sel], ref[0], atol=1e-15)
        np.testing.assert_allclose(qd[sel], ref[1], atol=1e-15)
    assert np.abs(np.diff(q, axis=0)).max() < 2e-3  # continuous positions
    np.testing.assert_allclose(q[-1], [0.0, 1.0])


@pytest.mark.parametrize("args, kwargs, match", [
    (([0, 0], [1, 1, 1]), dict(timing=(1, 1, 2)), r"^q1: expected shape \(2,\), got shape \(3,\)"),
    (([0, np.nan], [1, 1]), dict(timing=(1, 1, 2)), r"^q0: non-finite entry nan"),
    (([0, 0], [1, 1]), dict(timing=(1, 1, 2), qdd_max=1.0), r"^timing: give a timing or limits"),
    (([0, 0], [1, 1]), {}, r"^qdd_max: the move needs a timing or joint limits"),
    (([0, 0], [1, 1]), dict(qd_max=1.0), r"^qdd_max: the move needs a timing"),
    (([0, 0], [1, 1]), dict(qdd_max=[1.0, 0.0]), r"^qdd_max: joint 1: 0 must be > 0"),
    (([0, 0], [1, 1]), dict(qd_max=[1.0, 1.0, 1.0], qdd_max=1.0),
     r"^qd_max: expected shape \(2,\), got shape \(3,\)"),
    (([0, 0], [1, 1]), dict(timing=(1, 3, 2)), r"^timing\.T2: start of deceleration 3 s"),
    (([0, 0], [1, 1]), dict(timing=(0, 0, 0)), r"^timing\.Tf: zero duration for a move"),
])
def test_move_bad_input(args, kwargs, match):
    with pytest.raises(InputError, match=match):
        JointMove(*args, **kwargs)


def test_sequence_bad_input():
    a = JointMove([0.0, 0.0], [1.0, 0.5], timing=(0.5, 1.5, 2.0))
    with pytest.raises(InputError, match=r"^moves\[1\]\.q0: does not start where moves\[0\] "
                                         r"ends \(max difference 0\.5\)"):
        JointSequence([a, joint_wait([1.0, 0.0], 1.0)])
    with pytest.raises(InputError, match=r"^moves\[1\]\.q0: 3 joints, moves\[0\] has 2"):
        JointSequence([a, joint_wait([1.0, 0.5, 0.0], 1.0)])
    with pytest.raises(InputError, match=r"^moves: need at least one move"):
        JointSequence([])
    with pytest.raises(InputError, match=r"^duration: -1 s must be finite and > 0"):
        joint_wait([0.0], -1.0)
    assert Timing(0, 0, 0) == JointMove([1.0], [1.0], qdd_max=1.0).timing

"""The compiled joint move (``coopsim_joint_move``, ``_native/path.c``) against its numpy
twin (``JointMove.evaluate`` with ``COOPSIM_NATIVE=0``): the same operations in the same
order, so equal bit for bit, on random moves and timings (no acceleration or deceleration
phase, zero durations, limits), at times before the start, after the end, at and next to
every switching instant, repeated and unsorted."""

import numpy as np
import pytest

from coopsim.trajectory import JointMove, Timing, joint_wait


def _twins(mv, t, monkeypatch):
    monkeypatch.setenv("COOPSIM_NATIVE", "1")
    a = mv.evaluate(t)
    monkeypatch.setenv("COOPSIM_NATIVE", "0")
    b = mv.evaluate(t)
    for u, v in zip(a, b):
        assert u.shape == v.shape and u.dtype == v.dtype
        np.testing.assert_array_equal(u, v)
    return a


def _times(rng, tm: Timing):
    switch = np.array([0.0, tm.T1, tm.T2, tm.Tf])
    return np.concatenate([rng.uniform(-1.0, tm.Tf + 1.0, 300), np.linspace(-0.5, tm.Tf + 0.5, 301),
                           switch, np.nextafter(switch, np.inf), np.nextafter(switch, -np.inf),
                           np.full(4, tm.Tf)])


@pytest.mark.usefixtures("native_on")
@pytest.mark.parametrize("seed", range(20))
def test_random_moves(seed, monkeypatch):
    rng = np.random.default_rng(seed)
    n = int(rng.integers(1, 8))
    q0 = rng.uniform(-3.0, 3.0, n)
    q1 = q0 + rng.uniform(-2.0, 2.0, n) * (rng.random(n) < 0.8)
    if seed % 3:
        Tf = rng.uniform(0.2, 4.0)
        T1 = 0.0 if seed % 5 == 1 else rng.uniform(0.0, Tf / 2)
        T2 = Tf if seed % 5 == 2 else Tf - rng.uniform(0.0, Tf / 2)
        mv = JointMove(q0, q1, timing=(T1, T2, Tf))
    else:
        mv = JointMove(q0, q1, qd_max=rng.uniform(0.5, 2.0, n), qdd_max=rng.uniform(1.0, 4.0, n))
    q, qd, qdd = _twins(mv, _times(rng, mv.timing), monkeypatch)
    assert q.shape == qd.shape == qdd.shape == (len(_times(rng, mv.timing)), n)


@pytest.mark.usefixtures("native_on")
def test_still_moves_waits_and_shapes(monkeypatch):
    rng = np.random.default_rng(5)
    still = JointMove([0.3, -0.1], [0.3, -0.1], qd_max=1.0, qdd_max=1.0)   # Tf = 0: a step
    assert still.timing == Timing(0.0, 0.0, 0.0)
    _twins(still, np.array([-1.0, -0.0, 0.0, 1e-300, 2.0]), monkeypatch)
    _twins(joint_wait([1.0, 2.0, 3.0], 1.5), _times(rng, Timing(0.75, 0.75, 1.5)), monkeypatch)
    mv = JointMove([0.0, 1.0], [1.0, 0.0], timing=(0.2, 0.8, 1.0))
    for t in (np.zeros(0), 0.5, [1.0], np.linspace(0.0, 1.0, 101)[::4]):
        q, _, _ = _twins(mv, t, monkeypatch)
        assert q.shape == (np.atleast_1d(t).size, 2)
    # a view of the joint vectors (not contiguous) is read as the values it shows
    q0 = np.array([[0.0, 9.0], [1.0, 9.0]])[:, 0]
    _twins(JointMove(q0, q0 + 1.0, timing=(0.1, 0.2, 0.3)), np.linspace(0, 0.3, 7), monkeypatch)

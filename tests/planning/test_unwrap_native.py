"""The planner's unwrapping of joint paths to a seed: the compiled kernel
(``_native/unwrap.c``) against its numpy twin bit for bit, and both against np.unwrap of
the whole path (independent of either's shortcut)."""

from types import SimpleNamespace

import numpy as np
import pytest

from coopsim.planning.planner import _unwrap_numpy, _unwrap_to_seed

pytestmark = [pytest.mark.usefixtures("native_on"),
              pytest.mark.filterwarnings("ignore:invalid value:RuntimeWarning")]

_REV = np.array([True, True, False, True, True])


def _model(rev=_REV, lo=-3.0, hi=3.0):
    n = len(rev)
    return SimpleNamespace(is_revolute=np.asarray(rev), q_min=np.full(n, lo),
                           q_max=np.full(n, hi))


def _paths():
    rng = np.random.default_rng(7)
    N, n = 1500, 5
    smooth = np.cumsum(rng.normal(0, 0.01, (N, n)), axis=0) + rng.uniform(-9, 9, n)
    yield "continuous", smooth, rng.uniform(-9, 9, n)
    wrapped = np.angle(np.exp(1j * np.cumsum(rng.normal(0, 0.3, (N, n)), axis=0)))
    yield "wrapped", wrapped, rng.uniform(-4, 4, n)
    jumps = smooth.copy()
    jumps[500:, 0] += 3 * np.pi          # a jump of more than pi on a revolute joint
    jumps[900:, 2] += 10.0               # on the prismatic joint: kept
    yield "jumps", jumps, smooth[0]
    ties = np.zeros((6, n))
    ties[:, 0] = [0.0, np.pi, 0.0, -np.pi, 2 * np.pi, np.pi]   # steps of exactly pi
    ties[:, 1] = -0.0
    yield "ties", ties, np.array([np.pi, -np.pi, 0.0, np.pi, 3 * np.pi])
    nan = smooth[:50].copy()
    nan[20, 3] = np.nan
    yield "nan", nan, smooth[0]
    inf = smooth[:10].copy()
    inf[4, 1] = np.inf
    yield "inf", inf, smooth[0]
    yield "one", smooth[:1], smooth[0] + 7.0


@pytest.mark.parametrize("name,q,seed", list(_paths()), ids=[p[0] for p in _paths()])
def test_unwrap_kernel_equals_numpy_and_np_unwrap(monkeypatch, name, q, seed):
    m = _model()
    got = _unwrap_to_seed(q, seed, m, shift=False)
    monkeypatch.setenv("COOPSIM_NATIVE", "0")
    want = _unwrap_to_seed(q, seed, m, shift=False)
    np.testing.assert_array_equal(got, want)
    assert got is not q and np.shares_memory(got, q) is False
    np.testing.assert_array_equal(got[:, ~_REV], q[:, ~_REV])
    # np.unwrap of [seed; path] itself: equal to the last bits where the path has a step
    # of pi or more (then the kernel does the same per-sample sum), else to rounding
    ref = np.unwrap(np.vstack([seed[_REV], q[:, _REV]]), axis=0)[1:]
    fin = np.isfinite(ref)
    np.testing.assert_allclose(got[:, _REV][fin], ref[fin], rtol=0, atol=1e-12)
    assert np.array_equal(np.isnan(got[:, _REV]), np.isnan(ref))


def test_unwrap_kernel_with_shift_and_numpy_twin_directly(monkeypatch):
    rng = np.random.default_rng(1)
    q = np.angle(np.exp(1j * np.cumsum(rng.normal(0, 0.05, (300, 5)), axis=0)))
    seed = q[0] + 2 * np.pi * np.array([2, -2, 0, 1, -1]) + 0.1
    m = _model(lo=-2 * np.pi, hi=2 * np.pi)
    got = _unwrap_to_seed(q, seed, m, shift=True)
    monkeypatch.setenv("COOPSIM_NATIVE", "0")
    want = _unwrap_to_seed(q, seed, m, shift=True)
    np.testing.assert_array_equal(got, want)
    np.testing.assert_array_equal(_unwrap_numpy(q, seed, _REV)[:, ~_REV], q[:, ~_REV])
    # every revolute joint ends within its limits, a whole 2 pi multiple from the input
    k = (got - q)[:, _REV] / (2 * np.pi)
    np.testing.assert_allclose(k, np.rint(k), atol=1e-9)
    assert np.all(got[:, _REV] >= -2 * np.pi - 1e-9) and np.all(got[:, _REV] <= 2 * np.pi + 1e-9)


def _shift_one_joint_at_a_time(q, seed, model):
    """The 2 pi shift of each revolute joint's whole path, written out per joint (the
    planner's rule: the first multiple in -2..2 that fits the limits, a later one only
    when it is nearer the seed by more than 1e-9)."""
    q = q.copy()
    for k in np.nonzero(model.is_revolute)[0]:
        lo, hi = q[:, k].min(), q[:, k].max()
        best = None
        for m in range(-2, 3):
            sh = 2 * np.pi * m
            if lo + sh >= model.q_min[k] - 1e-9 and hi + sh <= model.q_max[k] + 1e-9:
                cost = abs(q[0, k] + sh - seed[k])
                if best is None or cost < best[0] - 1e-9:
                    best = (cost, sh)
        if best is not None:
            q[:, k] += best[1]
    return q


@pytest.mark.parametrize("case", range(40))
def test_shift_equals_the_rule_per_joint(case):
    rng = np.random.default_rng(100 + case)
    n = 5
    q = np.angle(np.exp(1j * np.cumsum(rng.normal(0, 0.2, (int(rng.integers(1, 60)), n)),
                                       axis=0)))
    seed = q[0] + 2 * np.pi * rng.integers(-2, 3, n) + rng.choice([0.0, np.pi, -np.pi], n)
    lim = rng.choice([np.pi, 1.5 * np.pi, 2 * np.pi, 3 * np.pi, 1.0], n)
    m = SimpleNamespace(is_revolute=_REV, q_min=-lim, q_max=lim)
    got = _unwrap_to_seed(q, seed, m, shift=True)
    want = _shift_one_joint_at_a_time(_unwrap_to_seed(q, seed, m, shift=False), seed, m)
    np.testing.assert_array_equal(got, want)


def test_starts_of_several_branches_at_once_equal_each_unwrapped_alone():
    # the planner's branch choice: every branch's first configuration unwrapped to the
    # seed in one call, as _unwrap_to_seed gives each row alone (no shift), bit for bit;
    # angles near pi from the seed and exact ties among them
    from coopsim.planning.planner import _starts_to_seed
    rng = np.random.default_rng(11)
    m = _model()
    seed = rng.uniform(-4, 4, 5)
    Q = rng.uniform(-12, 12, (64, 5))
    Q[:8] = seed + np.pi                               # the tie: +pi
    Q[8:16] = seed - np.pi
    Q[16:24] = seed + np.pi * (1 + 1e-15)
    got = _starts_to_seed(Q, seed, m)
    for k in range(len(Q)):
        np.testing.assert_array_equal(got[k], _unwrap_to_seed(Q[k:k + 1], seed, m,
                                                              shift=False)[0])
    assert np.all(np.abs(got - seed)[:, _REV] <= np.pi + 1e-12)
    np.testing.assert_array_equal(got[:, ~_REV], Q[:, ~_REV])   # prismatic: as given

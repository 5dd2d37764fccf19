"""blockwise: the same result as one call, for any batch length and output kind."""

import numpy as np
import pytest

from coopsim.spatial import SAMPLE_BLOCK, blockwise


def _kernel(a, b):
    return a * 2.0 + b[:, :1], (a.sum(axis=1) > 0), np.cumsum(b, axis=1)


@pytest.mark.parametrize("n", [0, 1, 6, 7, 8, 9, 23])
def test_tuple_outputs_equal_one_call(n):
    rng = np.random.default_rng(n)
    a, b = rng.normal(size=(n, 3)), rng.normal(size=(n, 4))
    ref = _kernel(a, b)
    got = blockwise(_kernel, n, a, b, block=4)
    assert len(got) == 3
    for r, g in zip(ref, got):
        assert g.shape == r.shape and g.dtype == r.dtype
        np.testing.assert_array_equal(g, r)


def test_single_output_and_blocks_seen():
    seen = []

    def fn(x):
        seen.append(len(x))
        return x[:, None] * np.ones((1, 2))
    x = np.arange(10.0)
    out = blockwise(fn, 10, x, block=4)
    assert seen == [4, 4, 2]          # blocks, not samples, and none past the end
    np.testing.assert_array_equal(out, np.stack([x, x], axis=1))


def test_small_batch_is_one_call():
    seen = []
    blockwise(lambda x: seen.append(len(x)) or x, 5, np.zeros(5), block=8)
    assert seen == [5]
    assert SAMPLE_BLOCK >= 1024


def test_path_evaluate_large_batch_matches_single_samples():
    # a batch longer than one block gives, sample for sample, what a one-sample call gives
    from coopsim.trajectory.path import CartesianPath, ViaPoint
    X0 = np.eye(4)
    X1 = np.eye(4)
    X1[:3, 3] = [0.3, -0.1, 0.2]
    X1[:3, :3] = [[0, -1, 0], [1, 0, 0], [0, 0, 1]]
    for rotation in ("euler", "axis"):
        path = CartesianPath(X0, [ViaPoint(X1, v_max=0.5, a_max=1.0, w_max=1.0,
                                           alpha_max=2.0)], rotation=rotation)
        t = np.linspace(0.0, path.duration, 2 * SAMPLE_BLOCK + 3)
        s = path.evaluate(t)
        for k in (0, SAMPLE_BLOCK - 1, SAMPLE_BLOCK, SAMPLE_BLOCK + 1, len(t) - 1):
            one = path.evaluate(t[k:k + 1])
            np.testing.assert_allclose(s.X[k], one.X[0], atol=1e-15)
            np.testing.assert_allclose(s.V[k], one.V[0], atol=1e-15)
            np.testing.assert_allclose(s.A[k], one.A[0], atol=1e-15)
            assert s.segment[k] == one.segment[0]
        assert (s.x is None) == (rotation == "axis")

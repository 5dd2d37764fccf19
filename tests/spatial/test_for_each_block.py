"""spatial.for_each_block: every block once, on a pool of threads, errors raised."""

import threading

import numpy as np
import pytest

from coopsim.spatial import for_each_block, threads


@pytest.mark.parametrize("k", ["1", "2", "3"])
def test_every_block_is_run_once(k, monkeypatch):
    monkeypatch.setenv("COOPSIM_THREADS", k)
    assert threads() == int(k)
    n = 1000
    out = np.zeros(n, int)
    names = set()

    def fn(sl):
        out[sl] += np.arange(sl.start, sl.stop)
        names.add(threading.current_thread().name)
    for_each_block(fn, n, block=64)
    np.testing.assert_array_equal(out, np.arange(n))
    if k == "1":
        assert names == {threading.current_thread().name}


def test_an_error_in_a_block_is_raised_and_nested_calls_run_inline(monkeypatch):
    monkeypatch.setenv("COOPSIM_THREADS", "2")

    def bad(sl):
        if sl.start == 128:
            raise ValueError("block 128")
    with pytest.raises(ValueError, match="block 128"):
        for_each_block(bad, 512, block=64)
    out = np.zeros(256)

    def outer(sl):                     # a block that itself runs blocks: no deadlock
        def inner(s2):
            out[sl][s2] += 1.0
        for_each_block(inner, sl.stop - sl.start, block=8)
    for_each_block(outer, 256, block=64)
    assert np.all(out == 1.0)


def test_a_bad_setting_means_one_thread(monkeypatch):
    monkeypatch.setenv("COOPSIM_THREADS", "many")
    assert threads() == 1
    monkeypatch.setenv("COOPSIM_THREADS", "0")
    assert threads() == 1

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


@pytest.mark.parametrize("value", ["many", "abc", "-1", "0", "1.5", "1000", "65"])
def test_a_bad_setting_is_warned_about_once_and_means_the_default(value, monkeypatch):
    import os
    import warnings

    from coopsim import _native
    monkeypatch.setattr(_native, "_warned_settings", set())
    monkeypatch.setenv("COOPSIM_THREADS", value)
    default = min(2, os.cpu_count() or 1)
    with warnings.catch_warnings(record=True) as seen:
        warnings.simplefilter("always")
        assert [threads() for _ in range(3)] == [default] * 3
    assert [str(w.message) for w in seen] == [
        f"COOPSIM_THREADS={value}: not a whole number from 1 to 64, using {default}"]
    assert seen[0].category is _native.SettingWarning


@pytest.mark.parametrize("value, n", [("", None), ("1", 1), ("64", 64), (" 2 ", 2)])
def test_good_settings_are_taken_silently(value, n, monkeypatch):
    import os
    import warnings

    monkeypatch.setenv("COOPSIM_THREADS", value)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert threads() == (min(2, os.cpu_count() or 1) if n is None else n)


def test_a_forked_child_runs_blocks_after_the_parent_used_the_pool(monkeypatch):
    """A process forked after the pool's threads started (a multiprocessing worker, a
    fuzzer's) has none of them: it must make its own pool, not wait forever on the
    parent's queue."""
    import multiprocessing

    from coopsim.spatial import _blocks

    monkeypatch.setenv("COOPSIM_THREADS", "2")
    assert _blocks.run_blocks(lambda x: x * x, [1, 2, 3]) == [1, 4, 9]    # pool made here
    assert _blocks._pool
    ctx = multiprocessing.get_context("fork")
    out = ctx.Queue()

    def child():
        seen = []
        _blocks.for_each_block(lambda sl: seen.append(sl.start), 10, block=3)
        out.put((_blocks.run_blocks(lambda x: x + 1, [1, 2, 3]), sorted(seen)))
    p = ctx.Process(target=child)
    p.start()
    p.join(20)
    if p.is_alive():
        p.kill()
        pytest.fail("the forked child hung on the parent's pool")
    assert p.exitcode == 0
    assert out.get(timeout=5) == ([2, 3, 4], [0, 3, 6, 9])

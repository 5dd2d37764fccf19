"""spatial.for_each_block: every block once, on a pool of threads, errors raised."""

import threading
import time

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


@pytest.mark.parametrize("n, block", [(11001, 8192), (8193, 8192), (27501, 8192),
                                      (100000, 8192), (150, 100), (10, 3), (16384, 8192)])
def test_blocks_on_two_threads_are_even_and_cover_every_sample_once(monkeypatch, n, block):
    monkeypatch.setenv("COOPSIM_THREADS", "2")
    seen = np.zeros(n, dtype=int)
    sizes = []

    def fn(sl):
        seen[sl] += 1
        sizes.append(sl.stop - sl.start)
    for_each_block(fn, n, block=block)
    assert np.all(seen == 1)
    assert max(sizes) <= block
    nb = -(-n // block)
    assert len(sizes) == -(-nb // 2) * 2            # as many as before, even
    # equal sizes but for the last block (the rest), each at most the even share rounded
    # up to the kernels' tiles of 64 samples (where that is not more than asked)
    sizes.sort(reverse=True)
    assert len(set(sizes[:-1])) <= 1 and sizes[-1] <= sizes[0]
    even = -(-n // len(sizes))
    assert sizes[0] <= max(even, min(block, -(-even // 64) * 64))


def test_one_thread_keeps_the_blocks_asked_for(monkeypatch):
    monkeypatch.setenv("COOPSIM_THREADS", "1")
    sizes = []
    for_each_block(lambda sl: sizes.append(sl.stop - sl.start), 11001, block=8192)
    assert sizes == [8192, 2809]


@pytest.mark.skipif(not hasattr(__import__("signal"), "pthread_sigmask"), reason="POSIX only")
def test_pool_threads_leave_ctrl_c_and_sigterm_to_the_main_thread(monkeypatch):
    import signal

    from coopsim.spatial import _blocks

    monkeypatch.setenv("COOPSIM_THREADS", "2")
    main = threading.get_ident()

    def mask(_):
        time.sleep(0.01)                  # long enough for the pool's thread to take some
        return threading.get_ident(), signal.pthread_sigmask(signal.SIG_BLOCK, [])
    seen = _blocks.run_blocks(mask, range(8))
    workers = [m for ident, m in seen if ident != main]
    assert workers                                  # the pool's thread ran some of them
    assert all({signal.SIGINT, signal.SIGTERM} <= set(m) for m in workers)
    # the caller's own mask is untouched
    assert signal.SIGINT not in signal.pthread_sigmask(signal.SIG_BLOCK, [])


# --- the pool's threads: they wait on their core a while, then sleep -------------------

def _meet(pool_run):
    """Two items that each wait (10 s at most) for the other to start: they finish only
    when two threads run them at once. Returns the threads that ran them."""
    started = [threading.Event(), threading.Event()]

    def item(i):
        started[i].set()
        assert started[1 - i].wait(10), "the other item never ran beside this one"
        return threading.get_ident()
    return pool_run(item, [0, 1])


def test_the_caller_and_a_pool_thread_run_blocks_at_once(monkeypatch):
    from coopsim.spatial import _blocks

    monkeypatch.setenv("COOPSIM_THREADS", "2")
    ran = _meet(_blocks.run_blocks)
    assert len(set(ran)) == 2 and threading.get_ident() in ran


@pytest.mark.parametrize("native", ["1", "0"])
def test_a_pool_thread_that_fell_asleep_is_woken_for_new_blocks(native, monkeypatch):
    """After its time of waiting on the core (here 1 ms) a pool thread sleeps; new work
    wakes it. Without the compiled kernels (COOPSIM_NATIVE=0) it sleeps at once."""
    from coopsim import _native
    from coopsim.spatial import _blocks

    monkeypatch.setenv("COOPSIM_NATIVE", native)
    pool = _blocks._HotPool(2)
    try:
        assert (pool.spin is None) == (native == "0" or _native.library() is None)
        pool.ns = 1_000_000
        for _ in range(3):
            assert len(set(_meet(pool.run))) == 2
            time.sleep(0.05)                        # long past the 1 ms: asleep
            assert pool.sleeping == 1
    finally:
        pool.close()
    assert not any(t.is_alive() for t in pool.threads)
    assert pool.run(lambda x: x + 1, [1, 2]) == [2, 3]          # on the caller now


def test_errors_of_several_blocks_raise_the_first_in_order_after_all_ran(monkeypatch):
    from coopsim.spatial import _blocks

    monkeypatch.setenv("COOPSIM_THREADS", "2")
    done = []

    def fn(i):
        time.sleep(0.002)
        done.append(i)
        if i in (3, 1):
            raise KeyError(f"item {i}")
        return i
    with pytest.raises(KeyError, match="item 1"):
        _blocks.run_blocks(fn, range(6))
    assert sorted(done) == list(range(6))


def test_several_callers_share_the_pool_without_losing_a_block(monkeypatch):
    monkeypatch.setenv("COOPSIM_THREADS", "2")
    errors = []

    def caller(c):
        try:
            for rep in range(30):
                out = np.zeros(700, int)

                def fn(sl):
                    out[sl] += np.arange(sl.start, sl.stop) + c
                for_each_block(fn, 700, block=64)
                assert np.array_equal(out, np.arange(700) + c)
        except BaseException as exc:          # pragma: no cover - reported below
            errors.append(exc)
    ts = [threading.Thread(target=caller, args=(c,)) for c in range(4)]
    for t in ts:
        t.start()
    for t in ts:
        t.join(60)
    assert not any(t.is_alive() for t in ts), "a caller hung"
    assert not errors, errors


def test_the_compiled_wait_returns_on_a_change_or_after_its_time(native_on):
    from coopsim.spatial import _blocks

    spin = _blocks._spin_kernel()
    word = np.zeros(1, dtype=np.int64)
    p = word.ctypes.data
    assert spin(p, 5, 10**9) == 0                      # not the value seen: at once
    t0 = time.perf_counter()
    assert spin(p, 0, 20_000_000) == 0                 # unchanged: after its 20 ms
    assert time.perf_counter() - t0 >= 0.019
    assert spin(p, 0, 0) == 0

    def later():
        time.sleep(0.03)
        word[0] = 7
    t = threading.Thread(target=later)
    t.start()
    t0 = time.perf_counter()
    assert spin(p, 0, 10 * 10**9) == 7                 # another thread's store, seen
    assert time.perf_counter() - t0 < 5.0
    t.join()


def test_ctrl_c_in_a_block_of_the_caller_stops_the_call_and_wins_over_block_errors(
        monkeypatch):
    """A KeyboardInterrupt (Ctrl-C, or SIGTERM as the command raises it) in a block the
    caller runs: no block starts after it, the pool's running blocks end first, and it
    is what the call raises, not an earlier block's error."""
    from coopsim.spatial import _blocks

    monkeypatch.setenv("COOPSIM_THREADS", "2")
    main = threading.get_ident()
    started, running = [], [0]
    lock = threading.Lock()

    def fn(i):
        with lock:
            started.append(i)
            running[0] += 1
        try:
            if threading.get_ident() == main:
                time.sleep(0.01)
                raise KeyboardInterrupt
            time.sleep(0.05)
            raise ValueError(f"block {i}")             # an error of the pool's thread
        finally:
            with lock:
                running[0] -= 1
    with pytest.raises(KeyboardInterrupt):
        _blocks.run_blocks(fn, range(40))
    assert running[0] == 0                             # nothing still writing
    assert len(started) < 40                           # the rest never started


@pytest.mark.skipif(not hasattr(__import__("signal"), "setitimer"), reason="POSIX only")
def test_an_interrupt_while_waiting_for_the_pool_lets_its_blocks_end_first(monkeypatch):
    """A signal whose handler raises while the caller waits for the pool's blocks: the
    blocks not started are dropped and the running ones end (they write into the
    caller's arrays) before the call raises."""
    import signal

    from coopsim.spatial import _blocks

    monkeypatch.setenv("COOPSIM_THREADS", "2")
    main = threading.get_ident()
    running = [0]
    lock = threading.Lock()
    pool_started = threading.Event()

    def fn(i):
        with lock:
            running[0] += 1
        try:
            if threading.get_ident() != main:
                pool_started.set()
                time.sleep(0.4)                        # the caller waits for this one
            else:
                assert pool_started.wait(10)           # (so that the pool has one)
        finally:
            with lock:
                running[0] -= 1

    def stop(signum, frame):
        raise KeyboardInterrupt
    old = signal.signal(signal.SIGALRM, stop)
    try:
        signal.setitimer(signal.ITIMER_REAL, 0.15)
        t0 = time.perf_counter()
        with pytest.raises(KeyboardInterrupt):
            _blocks.run_blocks(fn, range(3))
        waited = time.perf_counter() - t0
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, old)
    assert running[0] == 0
    assert waited >= 0.35                              # the pool's block ended first

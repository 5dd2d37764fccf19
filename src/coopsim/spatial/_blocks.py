"""Evaluating a batch kernel over blocks of samples.

numpy kernels on large batches are memory-bound: each elementwise step streams its
whole operands through main memory. Run on blocks of a few thousand samples, the
temporaries of a block stay in the CPU cache and the cost per sample stays flat as the
batch grows (measured in BENCHMARKS.md). This is the loop over blocks, not over samples.
"""

from __future__ import annotations

import os
import threading

import numpy as np

#: Samples per block: 8,192 samples of a (4, 4) pose are 1 MiB, a few such temporaries
#: fit the L2/L3 cache of current CPUs.
SAMPLE_BLOCK = 8192


def blockwise(fn, n: int, *arrays, block: int = SAMPLE_BLOCK):
    """``fn(*(a[sl] for a in arrays))`` over consecutive blocks ``sl`` of ``n`` samples.

    Every array in ``arrays`` has the sample axis first (length ``n``); ``fn`` returns an
    array or a tuple of arrays, each with the block's samples first. The results are
    written into arrays of ``n`` samples allocated from the first block's shapes and
    dtypes. With ``n <= block`` this is just ``fn(*arrays)``.
    """
    if n <= block:
        return fn(*arrays)
    first = fn(*(a[:block] for a in arrays))
    single = not isinstance(first, tuple)
    parts = (first,) if single else first
    outs = tuple(np.empty((n,) + p.shape[1:], dtype=p.dtype) for p in parts)
    for o, p in zip(outs, parts):
        o[:block] = p
    for k0 in range(block, n, block):
        sl = slice(k0, min(n, k0 + block))
        res = fn(*(a[sl] for a in arrays))
        for o, p in zip(outs, (res,) if single else res):
            o[sl] = p
    return outs[0] if single else outs


#: Environment variable: how many threads run blocks of samples at once (default: 2, or
#: 1 on a single-core machine). The compiled kernels are called through ctypes, which
#: releases the GIL for the call, and numpy releases it inside its array loops, so two
#: blocks do run at the same time on two cores.
THREADS_ENV = "COOPSIM_THREADS"

_pool: dict = {}
_inside = threading.local()


def _forget_pool() -> None:
    """In a child process made by ``fork``: the parent's pool threads do not exist there,
    so its executors would queue work that nobody runs (a forked worker would wait
    forever); the child makes its own on first use."""
    _pool.clear()


if hasattr(os, "register_at_fork"):
    os.register_at_fork(after_in_child=_forget_pool)


#: Most threads ``COOPSIM_THREADS`` may ask for.
MAX_THREADS = 64


class on_this_thread:
    """``with on_this_thread():`` the blocks of :func:`for_each_block` and
    :func:`run_blocks` called on this thread run here, one after the other (for a thread
    whose second core is busy with other work: its blocks would only wait for it)."""

    def __enter__(self):
        self.before = getattr(_inside, "pool", False)
        _inside.pool = True
        return self

    def __exit__(self, *exc):
        _inside.pool = self.before
        return False


def threads() -> int:
    """Threads used by :func:`for_each_block` (``COOPSIM_THREADS``, a whole number from
    1 to :data:`MAX_THREADS`; unset or empty: ``min(2, cores)``, which is also what any
    other value gets, with a warning once per process)."""
    v = os.environ.get(THREADS_ENV, "")
    default = min(2, os.cpu_count() or 1)
    if not v.strip():
        return default
    try:
        n = int(v)
    except ValueError:
        n = 0
    if 1 <= n <= MAX_THREADS:
        return n
    from coopsim._native import warn_setting
    warn_setting(THREADS_ENV, v, f"not a whole number from 1 to {MAX_THREADS}", default)
    return default


def run_blocks(fn, items) -> list:
    """``[fn(x) for x in items]`` on :func:`threads` threads (the same pool as
    :func:`for_each_block`; inline with one thread, one item, or inside a pool thread).
    The results come in the order of ``items``; an exception in any call is raised here,
    after the running calls end."""
    items = list(items)
    k = threads()
    if k == 1 or len(items) < 2 or getattr(_inside, "pool", False):
        return [fn(x) for x in items]
    from concurrent.futures import wait

    futures = [_executor(k).submit(fn, x) for x in items]
    wait(futures)
    return [f.result() for f in futures]


def _executor(k: int):
    ex = _pool.get(k)
    if ex is None:
        from concurrent.futures import ThreadPoolExecutor
        ex = _pool[k] = ThreadPoolExecutor(max_workers=k, thread_name_prefix="coopsim-block",
                                           initializer=_mark_pool_thread)
    return ex


def for_each_block(fn, n: int, block: int = SAMPLE_BLOCK) -> None:
    """``fn(sl)`` for the consecutive blocks ``sl`` of ``n`` samples, on :func:`threads`
    threads when there is more than one block (``fn`` writes its block's results into
    arrays allocated by the caller; blocks must not depend on each other). An
    exception in any block is raised here, after the running blocks end."""
    k = threads()
    inline = k == 1 or getattr(_inside, "pool", False)
    if not inline and n > block:
        # as many blocks as before, rounded up to a multiple of the threads, of equal
        # sizes (a multiple of 64 samples where larger, the compiled kernels' tiles; never
        # larger than asked): 11,001 samples on two threads are two blocks of 5,504 and
        # 5,497, not 8,192 and 2,809 (the first thread's block would be the time of the
        # whole call)
        nb = -(-n // block)
        nb = -(-nb // k) * k
        even = -(-n // nb)
        tiles = -(-even // 64) * 64
        block = tiles if tiles <= block else even
    slices = [slice(k0, min(n, k0 + block)) for k0 in range(0, n, block)]
    if inline or len(slices) < 2:
        for sl in slices:         # (inside a pool thread: inline, never a nested wait)
            fn(sl)
        return
    from concurrent.futures import wait

    futures = [_executor(k).submit(fn, sl) for sl in slices]
    wait(futures)
    for f in futures:
        f.result()


def signals_to_main_thread() -> None:
    """Block SIGINT and SIGTERM on the calling thread (one of coopsim's worker threads):
    the system then delivers them to the main thread, where Python runs its handlers.
    Delivered to a worker, they would leave a blocking call of the main thread (a sleep,
    a wait for the workers) running until it returns: Ctrl-C or a ``kill`` would seem to
    be ignored."""
    import signal

    if hasattr(signal, "pthread_sigmask"):
        signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT, signal.SIGTERM})


def _mark_pool_thread() -> None:
    signals_to_main_thread()
    _inside.pool = True

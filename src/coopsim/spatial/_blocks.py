"""Evaluating a batch kernel over blocks of samples.

numpy kernels on large batches are memory-bound: each elementwise step streams its
whole operands through main memory. Run on blocks of a few thousand samples, the
temporaries of a block stay in the CPU cache and the cost per sample stays flat as the
batch grows (measured in BENCHMARKS.md). This is the loop over blocks, not over samples.
"""

from __future__ import annotations

import functools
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
    so its pools would post blocks that nobody takes but the caller (and a lock held at
    the fork would stay held); the child makes its own on first use."""
    global _pool_lock
    _pool.clear()
    _pool_lock = threading.Lock()         # (held by another thread at the fork, maybe)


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


@functools.cache
def _cores() -> int:
    """``os.cpu_count()``, read once (it reads the system's CPU list each call, about
    35 us on a virtual machine, and :func:`threads` is asked before every batch)."""
    return os.cpu_count() or 1


def threads() -> int:
    """Threads used by :func:`for_each_block` (``COOPSIM_THREADS``, a whole number from
    1 to :data:`MAX_THREADS`; unset or empty: ``min(2, cores)``, which is also what any
    other value gets, with a warning once per process)."""
    v = os.environ.get(THREADS_ENV, "")
    default = min(2, _cores())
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
    The results come in the order of ``items``; an exception in any call is raised here
    (the first in the order of ``items``), after the running calls end."""
    items = list(items)
    k = threads()
    if k == 1 or len(items) < 2 or getattr(_inside, "pool", False):
        return [fn(x) for x in items]
    return _hot_pool(k).run(fn, items)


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
    _hot_pool(k).run(fn, slices)


#: How long (s) a pool thread that has run out of blocks waits for the next one on its
#: core (:func:`coopsim._native` ``coopsim_spin_while``, the GIL released) before it
#: sleeps, and how long a caller waits so for the blocks the pool's threads still run.
#: A pipeline's stages hand out blocks a few milliseconds apart: this keeps the second
#: core awake between them (a halted virtual core takes 0.1 to over 1 ms to wake, see
#: ``_native/pool.c``), and costs at most this much CPU after the last block.
SPIN_S = 0.005


def _spin_kernel():
    """``coopsim_spin_while(word, seen, max_ns)`` or None (no compiled kernels, or
    ``COOPSIM_NATIVE=0``: the pool's threads then sleep at once, as any pool)."""
    import ctypes

    from coopsim import _native
    return _native.kernel("coopsim_spin_while",
                          [_native.PTR, ctypes.c_int64, ctypes.c_int64], ctypes.c_int64)


class _Batch:
    """One call's items: claimed one at a time by whichever thread is free (the caller
    and the pool's threads), so a pool thread that wakes late takes fewer of them
    instead of holding the caller up; results and errors kept in the items' order."""

    def __init__(self, fn, items):
        self.fn, self.items, self.n = fn, items, len(items)
        self.results = [None] * len(items)
        self.errors = [None] * len(items)
        self.lock = threading.Lock()
        self.next = 0
        self.left = len(items)
        self.finished = np.zeros(1, dtype=np.int64)     # items done (read by the spin)
        self.event = threading.Event()
        self.stop = None              # an interrupt in one of the caller's items

    def claim(self) -> int:
        """The next item's index, or -1 when every item is taken."""
        with self.lock:
            i = self.next
            if i >= self.n:
                return -1
            self.next = i + 1
            return i

    def work(self, i: int) -> None:
        try:
            self.results[i] = self.fn(self.items[i])
        except Exception as exc:                # raised by the caller (run), in order
            self.errors[i] = exc
        except BaseException as exc:
            # Ctrl-C or SIGTERM (the command raises KeyboardInterrupt) in a block the
            # caller runs: no further item starts, and run() raises it first
            self.stop = exc
            self.cancel()
        finally:
            self._done(1)

    def cancel(self) -> None:
        """Take the items not yet claimed out of the batch: they will not run."""
        with self.lock:
            untaken = self.n - self.next
            self.next = self.n
        if untaken:
            self._done(untaken)

    def _done(self, n: int) -> None:
        with self.lock:
            self.left -= n
            self.finished[0] += n
            last = self.left == 0
        if last:
            self.event.set()


class _HotPool:
    """``k - 1`` worker threads; the caller of :meth:`run` is the k-th. Workers wait
    :data:`SPIN_S` on their core for new work (the compiled ``coopsim_spin_while``), then
    sleep on a condition variable."""

    def __init__(self, k: int):
        self.spin = _spin_kernel()
        self.ns = int(SPIN_S * 1e9)
        self.posted = np.zeros(1, dtype=np.int64)      # changed whenever work is posted
        self.active: list = []                          # batches with items left
        self.cond = threading.Condition(threading.Lock())
        self.sleeping = 0
        self.closed = False
        self.threads = []
        for j in range(k - 1):
            t = threading.Thread(target=self._worker, name=f"coopsim-block_{j}", daemon=True)
            t.start()
            self.threads.append(t)

    def _take(self):
        """A batch with an item left and that item's index, or (None, -1)."""
        while self.active:
            try:
                b = self.active[0]
            except IndexError:
                break
            i = b.claim()
            if i >= 0:
                return b, i
            try:
                self.active.remove(b)
            except ValueError:
                pass
        return None, -1

    def _worker(self):
        _mark_pool_thread()
        ptr = self.posted.ctypes.data
        while not self.closed:
            seen = int(self.posted[0])
            b, i = self._take()
            if b is not None:
                b.work(i)
                continue
            if self.spin is not None and self.spin(ptr, seen, self.ns) != seen:
                continue                                # new work while waiting
            with self.cond:
                self.sleeping += 1
                while not self.active and not self.closed:
                    self.cond.wait()
                self.sleeping -= 1

    def close(self) -> None:
        """End the pool's threads once they finish their blocks (a pool made apart from
        the process's own, :func:`_hot_pool`; calls after this run on the caller)."""
        self.closed = True
        self.posted[0] += 1
        with self.cond:
            self.cond.notify_all()
        for t in self.threads:
            t.join()

    def run(self, fn, items) -> list:
        if self.closed:
            return [fn(x) for x in items]
        b = _Batch(fn, items)
        self.active.append(b)
        self.posted[0] += 1
        if self.sleeping:
            with self.cond:
                self.cond.notify_all()
        try:
            before = getattr(_inside, "pool", False)
            _inside.pool = True              # blocks run here call their blocks inline
            try:
                while b.stop is None:
                    i = b.claim()
                    if i < 0:
                        break
                    b.work(i)
            finally:
                _inside.pool = before
            self._forget(b)                  # every item taken (the workers may be asleep)
            if b.left:
                self._wait(b)
        except BaseException as exc:
            # interrupted while taking or waiting (a signal arrives on this thread): the
            # items not started are dropped, the running ones end before this returns
            # (they write into the caller's arrays), then the interrupt goes on
            b.cancel()
            self._forget(b)
            while b.left:
                try:
                    b.event.wait()
                except BaseException:        # a second Ctrl-C: the blocks still end first
                    pass
            raise exc
        stop, errors, results = b.stop, b.errors, b.results
        b.errors = b.stop = None             # no cycle through the raised traceback
        if stop is not None:
            raise stop
        for e in errors:
            if e is not None:
                raise e
        return results

    def _forget(self, b: _Batch) -> None:
        try:
            self.active.remove(b)
        except ValueError:
            pass

    def _wait(self, b: _Batch) -> None:
        """Until the items the workers still run end: on this core a while (the compiled
        spin), then asleep."""
        n = b.n
        if self.spin is not None:
            ptr = b.finished.ctypes.data
            seen = int(b.finished[0])
            while seen < n:
                now = self.spin(ptr, seen, self.ns)
                if now == seen:
                    break
                seen = now
        b.event.wait()


def _hot_pool(k: int) -> _HotPool:
    pool = _pool.get(k)
    if pool is None:
        with _pool_lock:
            pool = _pool.get(k)
            if pool is None:
                pool = _pool[k] = _HotPool(k)
    return pool


_pool_lock = threading.Lock()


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

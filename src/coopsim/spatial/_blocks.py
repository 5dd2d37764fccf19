"""Evaluating a batch kernel over blocks of samples.

numpy kernels on large batches are memory-bound: each elementwise step streams its
whole operands through main memory. Run on blocks of a few thousand samples, the
temporaries of a block stay in the CPU cache and the cost per sample stays flat as the
batch grows (measured in BENCHMARKS.md). This is the loop over blocks, not over samples.
"""

from __future__ import annotations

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

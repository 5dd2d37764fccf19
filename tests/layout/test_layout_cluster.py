"""The local cluster's workers: forked from a server that preloaded coopsim, SIGINT
ignored (Ctrl-C reaches only the search), one BLAS thread each."""

import multiprocessing
import os

import pytest

from coopsim.layout import engine

pytest.importorskip("distributed")

#: evaluated in a worker with builtins only, so that running it imports nothing there
PROBE = ("(__import__('signal').getsignal(__import__('signal').SIGINT) == "
         "__import__('signal').SIG_IGN, 'coopsim.interference.check' in "
         "__import__('sys').modules, __import__('os').environ.get('OPENBLAS_NUM_THREADS'))")


@pytest.mark.skipif("forkserver" not in multiprocessing.get_all_start_methods(),
                    reason="no forkserver on this platform")
def test_local_workers_start_preloaded_and_ignore_sigint():
    before = {k: os.environ.get(k) for k in engine._ONE_THREAD}
    with engine.dask_client(None, 1) as client:
        (ignored, preloaded, blas), = client.run(eval, PROBE).values()
        assert ignored and preloaded and blas == "1"
        assert len(engine._check_workers(client)) == 1
    # this process's environment is as it was
    assert {k: os.environ.get(k) for k in engine._ONE_THREAD} == before

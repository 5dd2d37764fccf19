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


@pytest.mark.parametrize("setting", [None, "2"])
def test_workers_that_fill_the_cores_plan_on_one_thread_unless_told(setting, monkeypatch):
    """As many worker processes as cores: each plans with one block thread
    (COOPSIM_THREADS=1 in the workers), unless the user set COOPSIM_THREADS."""
    if setting is None:
        monkeypatch.delenv("COOPSIM_THREADS", raising=False)
    else:
        monkeypatch.setenv("COOPSIM_THREADS", setting)
    n = os.cpu_count() or 1
    with engine.dask_client(None, n) as client:
        seen = client.run(lambda: (__import__("os").environ.get("COOPSIM_THREADS"),
                                   __import__("coopsim.spatial", fromlist=["threads"])
                                   .threads()))
    assert len(seen) == n
    if setting is None:
        assert set(seen.values()) == {("1", 1)}
    else:
        # not set by the search: the workers' own environment (the user's value, or none
        # where the server they fork from started before it was set)
        assert {env for env, _ in seen.values()} <= {"2", None}
    assert os.environ.get("COOPSIM_THREADS") == setting        # this process: untouched


def test_a_worker_started_again_plans_on_one_thread_too(monkeypatch):
    """The one-thread setting is a worker plugin: a worker the nanny starts again (after
    a crash, past its memory limit) gets it as well."""
    monkeypatch.delenv("COOPSIM_THREADS", raising=False)
    n = os.cpu_count() or 1
    probe = lambda: (__import__("os").getpid(),                          # noqa: E731
                     __import__("os").environ.get("COOPSIM_THREADS"))
    with engine.dask_client(None, n) as client:
        before = client.run(probe)
        client.restart()
        client.wait_for_workers(n, timeout=60)
        after = client.run(probe)
    assert {env for _, env in before.values()} == {"1"}
    assert {env for _, env in after.values()} == {"1"}
    # new worker processes
    assert not {pid for pid, _ in before.values()} & {pid for pid, _ in after.values()}

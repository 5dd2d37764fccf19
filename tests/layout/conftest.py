"""A local Dask cluster (two single-threaded worker processes on 127.0.0.1) shared by
the search tests, and helpers to start a scheduler and workers as separate processes."""

import json
import logging
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

distributed = pytest.importorskip("distributed")

DATA = Path(__file__).resolve().parent.parent / "data"
SEARCH_TASK = DATA / "search_task.yaml"


@pytest.fixture(scope="session")
def dask_client():
    from distributed import Client, LocalCluster
    cluster = LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                           dashboard_address=None, silence_logs=logging.ERROR)
    client = Client(cluster)
    yield client
    client.close()
    cluster.close()


class DaskProcesses:
    """A ``dask scheduler`` and ``dask worker`` processes (no nanny: the worker process
    is the one that computes, so its pid is the one a result names), on 127.0.0.1."""

    def __init__(self, tmp_path: Path, n_workers: int):
        self.file = tmp_path / "scheduler.json"
        self.procs = []
        env = dict(os.environ, PYTHONUNBUFFERED="1")
        self.log = open(tmp_path / "dask.log", "w")
        self.scheduler = self._start([sys.executable, "-m", "distributed.cli.dask_scheduler",
                                      "--host", "127.0.0.1", "--port", "0", "--no-dashboard",
                                      "--scheduler-file", str(self.file)], env)
        deadline = time.monotonic() + 60
        while not self.file.exists() or not self.file.read_text().strip():
            if time.monotonic() > deadline or self.scheduler.poll() is not None:
                raise RuntimeError("the Dask scheduler did not start")
            time.sleep(0.1)
        self.address = json.loads(self.file.read_text())["address"]
        self.workers = [self._start([sys.executable, "-m", "distributed.cli.dask_worker",
                                     self.address, "--nthreads", "1", "--no-nanny",
                                     "--host", "127.0.0.1", "--no-dashboard"], env)
                        for _ in range(n_workers)]

    def _start(self, cmd, env):
        p = subprocess.Popen(cmd, stdout=self.log, stderr=subprocess.STDOUT, env=env)
        self.procs.append(p)
        return p

    def wait_for_workers(self, client, n, timeout=60):
        deadline = time.monotonic() + timeout
        while len(client.scheduler_info()["workers"]) < n:
            if time.monotonic() > deadline:
                raise RuntimeError("the Dask workers did not connect")
            time.sleep(0.1)

    def close(self):
        for p in reversed(self.procs):
            if p.poll() is None:
                p.send_signal(signal.SIGTERM)
        for p in self.procs:
            try:
                p.wait(timeout=20)
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait()
        self.log.close()


@pytest.fixture
def dask_processes(tmp_path):
    procs = []

    def start(n_workers=2):
        d = DaskProcesses(tmp_path, n_workers)
        procs.append(d)
        return d
    yield start
    for d in procs:
        d.close()

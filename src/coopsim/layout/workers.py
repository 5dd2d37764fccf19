"""What a search sets up in the local cluster's worker processes, as a
``dask.distributed`` worker plugin (this module imports distributed: only a search
that starts a cluster imports it, :func:`coopsim.layout.engine.dask_client`)."""

from __future__ import annotations

import os

from distributed import WorkerPlugin

from coopsim.spatial import THREADS_ENV


class OneBlockThread(WorkerPlugin):
    """Each worker plans with one block thread (``COOPSIM_THREADS=1``): where the
    processes already fill the cores, a second block thread per process would wait on
    its core (:mod:`coopsim.spatial._blocks`) for time the other processes need. A
    plugin, so that a worker the nanny starts again (after a crash, past its memory
    limit) gets it too."""

    name = "coopsim-one-block-thread"

    def setup(self, worker) -> None:
        os.environ[THREADS_ENV] = "1"

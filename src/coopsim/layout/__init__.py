"""Layout search: where the robots, the object and the grasps should be, and how fast.

``coopsim search TASK --vary VAR=LO:HI[:STEP] ... -o DIR`` and :func:`search` plan many
variants of one task file (offsets of the object's start pose, of the robots' bases and
grasps, a scale of the timings) on Dask, and keep the one with the largest smallest
margin (or the shortest feasible duration). See docs/search.md.

Modules: :mod:`~coopsim.layout.variables` (the ``--vary`` specs, grids and samples),
:mod:`~coopsim.layout.template` (the task file read once; a candidate applied to it),
:mod:`~coopsim.layout.evaluate` (plan one candidate; margins and objectives),
:mod:`~coopsim.layout.engine` (the Dask driver), :mod:`~coopsim.layout.yamledit`
(``best.yaml``: the file's text edited in place), :mod:`~coopsim.layout.outputs`
(results.csv, best.yaml, search.png).
"""

from coopsim.layout.engine import SearchResult, search  # noqa: F401
from coopsim.layout.variables import Variable, parse_vary  # noqa: F401

__all__ = ["SearchResult", "Variable", "parse_vary", "search"]

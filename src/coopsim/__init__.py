"""coopsim: planning and graphic simulation of cooperating robots.

Layers (see docs/architecture.md):

- :mod:`coopsim.spatial` - batched rotations and homogeneous transforms
- :mod:`coopsim.robots` - robot models (DH), kinematics, inverse kinematics
- :mod:`coopsim.trajectory` - the paper's time law S(t), Cartesian and joint paths
- :mod:`coopsim.planning` - workcell, tasks, the cooperative planner, the Plan
- :mod:`coopsim.interference` - capsule distances and collision checks
- :mod:`coopsim.dynamics` - object load sharing, inverse dynamics, drive signals
- :mod:`coopsim.fileio` - units, YAML schemas, exports
- :mod:`coopsim.viz` - 3D viewer and plots
- :mod:`coopsim.layout` - layout search on Dask (``coopsim search``)
- :mod:`coopsim.cli` - the ``coopsim`` command
"""

__version__ = "0.1.0"

from coopsim.errors import CoopsimError, InputError  # noqa: E402,F401

# The Python API in one place (see README.md, "A short tour"), imported on first use
# (PEP 562): ``import coopsim`` and ``coopsim --version`` do not pay for numpy, scipy,
# pydantic and matplotlib until a function is called.
_LAZY = {
    "load_plan_json": "coopsim.fileio.export",
    "write_exports": "coopsim.fileio.export",
    "example_file": "coopsim.fileio.examples",
    "load_model": "coopsim.fileio.model_file",
    "load_task": "coopsim.fileio.task_file",
    "load_task_text": "coopsim.fileio.task_file",
    "write_outputs": "coopsim.outputs",
    "plan_task": "coopsim.pipeline",
    "search": "coopsim.layout.engine",
    "write_search_outputs": "coopsim.layout.outputs",
}

__all__ = ["CoopsimError", "InputError", *_LAZY, "__version__"]


def __getattr__(name):
    mod = _LAZY.get(name)
    if mod is None:
        raise AttributeError(f"module 'coopsim' has no attribute {name!r}")
    import importlib

    value = getattr(importlib.import_module(mod), name)
    globals()[name] = value
    return value


def __dir__():
    return sorted(set(globals()) | set(__all__))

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

# The Python API in one place (see README.md, "A short tour").
from coopsim.fileio.export import load_plan_json, write_exports  # noqa: E402,F401
from coopsim.fileio.model_file import load_model  # noqa: E402,F401
from coopsim.fileio.task_file import load_task, load_task_text  # noqa: E402,F401
from coopsim.outputs import write_outputs  # noqa: E402,F401
from coopsim.planning.planner import plan_task  # noqa: E402,F401
from coopsim.layout.engine import search  # noqa: E402,F401
from coopsim.layout.outputs import write_search_outputs  # noqa: E402,F401

__all__ = ["CoopsimError", "InputError", "load_plan_json", "write_exports", "write_outputs", "load_model",
           "load_task", "load_task_text", "plan_task", "search", "write_search_outputs",
           "__version__"]

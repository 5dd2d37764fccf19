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
- :mod:`coopsim.cli` - the ``coopsim`` command
"""

__version__ = "0.1.0"

from coopsim.errors import CoopsimError, InputError  # noqa: E402,F401

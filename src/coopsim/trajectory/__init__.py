"""Object and joint trajectories: the paper's time law S(t) and straight-line paths.

- :mod:`~coopsim.trajectory.timelaw` - equation (8) ``s_profile``, :class:`Timing`,
  :func:`timing_from_limits`
- :mod:`~coopsim.trajectory.cartesian` - equation (7)'s rotation parameters,
  Euler-angle or equivalent-axis rotation, analytical twists and accelerations
- :mod:`~coopsim.trajectory.path` - :class:`CartesianPath` through :class:`ViaPoint`
  s, ``"stop"`` or ``"blend"`` at via points; :func:`cartesian_line`, one segment
- :mod:`~coopsim.trajectory.joint` - :class:`JointMove`, :class:`JointSequence`
- :mod:`~coopsim.trajectory.sampling` - :func:`time_grid`, ``DEFAULT_RATE``

See docs/trajectories.md.
"""

from coopsim.trajectory.cartesian import (ROTATION_OPTIONS, euler_kinematics, euler_parameters,
                                          euler_rate_matrices_dot,
                                          rotation_chain_kinematics)
from coopsim.trajectory.joint import JointMove, JointSequence, joint_wait
from coopsim.trajectory.path import (VIA_MODES, CartesianPath, PathSamples, ViaPoint,
                                     cartesian_line)
from coopsim.trajectory.sampling import DEFAULT_RATE, time_grid
from coopsim.trajectory.timelaw import Timing, s_profile, s_profile_kernel, timing_from_limits

__all__ = [
    "ROTATION_OPTIONS", "cartesian_line", "euler_kinematics", "euler_parameters",
    "euler_rate_matrices_dot", "rotation_chain_kinematics", "JointMove", "JointSequence",
    "joint_wait", "VIA_MODES", "CartesianPath", "PathSamples", "ViaPoint", "DEFAULT_RATE",
    "time_grid", "Timing", "s_profile", "s_profile_kernel", "timing_from_limits",
]

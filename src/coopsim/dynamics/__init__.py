"""Object load sharing, batched inverse dynamics (RNEA) and drive-level signals.

- :mod:`coopsim.dynamics.load` - the object's required wrench, grasp matrix, load sharing
- :mod:`coopsim.dynamics.rnea` - recursive Newton-Euler joint torques, drive terms
- :mod:`coopsim.dynamics.evaluate` - all of it over a plan (:func:`evaluate_dynamics`)
- :mod:`coopsim.dynamics.drives` - motor angles, speeds, torques, encoder counts, CSV
"""

from coopsim.dynamics.drives import (CONTROLLER_COUNT_FACTOR, drive_signals,
                                     joint_drive_signals, write_drives_csv)
from coopsim.dynamics.evaluate import DynamicsResult, JointPeak, evaluate_dynamics
from coopsim.dynamics.load import LoadShare, grasp_matrix, object_wrench, share_load
from coopsim.dynamics.rnea import drive_torques, inverse_dynamics, rnea

__all__ = ["CONTROLLER_COUNT_FACTOR", "drive_signals", "joint_drive_signals",
           "write_drives_csv", "DynamicsResult", "JointPeak", "evaluate_dynamics",
           "LoadShare", "grasp_matrix", "object_wrench", "share_load", "drive_torques",
           "inverse_dynamics", "rnea"]

"""Robot models (the paper's ROBOT/JOINT/LINK) and their batched kinematics."""

from coopsim.fileio.model_file import builtin_models, load_model
from coopsim.robots.kinematics import (fk, fk_frames, forward_kinematics, geometric_jacobian,
                                       jacobian, jacobian_from_frames, joint_frames,
                                       manipulability)
from coopsim.robots.model import PRISMATIC, REVOLUTE, RobotModel

__all__ = ["builtin_models", "load_model", "fk", "fk_frames", "forward_kinematics",
           "geometric_jacobian", "jacobian", "jacobian_from_frames", "joint_frames",
           "manipulability", "PRISMATIC", "REVOLUTE", "RobotModel"]

"""Robot models (the paper's ROBOT/JOINT/LINK) and their batched kinematics."""

from coopsim.robots.kinematics import (fk, fk_frames, fk_jacobian, forward_kinematics, geometric_jacobian,
                                       jacobian, jacobian_from_frames, joint_frames,
                                       manipulability)
from coopsim.robots.model import PRISMATIC, REVOLUTE, RobotModel
from coopsim.robots.ik import IKResult, inverse_kinematics
from coopsim.robots.ik_rhino import BRANCHES, is_rhino_like, rhino_ik


def __getattr__(name):
    # the numerical IK is imported on first use (PEP 562): it is the one IK that needs
    # scipy, and a task of closed-form arms should not pay for importing it
    if name == "ik_dls":
        from coopsim.robots.ik_numeric import ik_dls
        return ik_dls
    raise AttributeError(f"module 'coopsim.robots' has no attribute {name!r}")


def load_model(name_or_path, base_link=None, tip_link=None, package_dirs=None,
               base_dir=None, *, geometry=None) -> RobotModel:
    """Load a robot model from a shipped name (``"rhino_xr3"``, ``"puma560"``), a YAML
    model file or a URDF / xacro file (one chain from ``base_link`` to ``tip_link``)."""
    from coopsim.fileio.model_file import load_model as _load  # file I/O layer, imported late
    return _load(name_or_path, base_link, tip_link, package_dirs, base_dir, geometry=geometry)


def builtin_models() -> dict:
    """Shipped model files by name."""
    from coopsim.fileio.model_file import builtin_models as _b
    return _b()


__all__ = ["builtin_models", "load_model", "fk", "fk_frames", "fk_jacobian", "forward_kinematics",
           "geometric_jacobian", "jacobian", "jacobian_from_frames", "joint_frames",
           "manipulability", "PRISMATIC", "REVOLUTE", "RobotModel",
           "IKResult", "inverse_kinematics", "ik_dls", "BRANCHES", "is_rhino_like", "rhino_ik"]

"""Batched spatial math: rotations, homogeneous transforms, validation.

Shapes: ``(..., 3, 3)`` rotations, ``(..., 4, 4)`` transforms, ``(..., 3)`` vectors.
A single pose is the empty-batch case.
"""

from coopsim.spatial._blocks import (SAMPLE_BLOCK, THREADS_ENV, blockwise, for_each_block,
                                     on_this_thread, run_blocks, signals_to_main_thread,
                                     threads)
from coopsim.spatial._checks import (ORTHONORMAL_TOL, check_finite, check_joint_vectors,
                                     check_rotation, check_shape, check_transform,
                                     is_out_array)
from coopsim.spatial._rotations import (DEFAULT_EULER, axis_angle_from_matrices,
                                        euler_from_matrices, euler_rate_matrices,
                                        matrices_from_axis_angle, matrices_from_euler,
                                        matrices_from_quaternions, quaternions_from_matrices,
                                        skew, unwrap_angles)
from coopsim.spatial._transforms import (apply_transforms, compose, cross3, invert_transforms,
                                         pose_errors, pose_errors_into, rotation_angle_between,
                                         transforms_from, transforms_from_pos_rot)

__all__ = [
    "SAMPLE_BLOCK", "THREADS_ENV", "blockwise", "for_each_block", "on_this_thread",
    "run_blocks", "signals_to_main_thread", "threads",
    "ORTHONORMAL_TOL", "check_finite", "check_joint_vectors", "check_rotation", "check_shape",
    "check_transform", "is_out_array", "DEFAULT_EULER", "axis_angle_from_matrices",
    "euler_from_matrices",
    "euler_rate_matrices", "matrices_from_axis_angle", "matrices_from_euler",
    "matrices_from_quaternions", "quaternions_from_matrices", "skew", "unwrap_angles",
    "apply_transforms", "compose", "cross3", "invert_transforms", "pose_errors",
    "pose_errors_into",
    "rotation_angle_between", "transforms_from", "transforms_from_pos_rot",
]

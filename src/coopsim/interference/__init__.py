"""coopsim.interference: capsule geometry, batched distance kernels, plan interference check."""

from coopsim.interference.check import ClearanceEvent, InterferenceResult, check_interference
from coopsim.interference.distance import (capsule_box_distance, capsule_capsule_distance,
                                           capsule_plane_distance,
                                           closest_points_segment_segment, point_aabb_distance,
                                           point_box_distance, points_to_box_frame_components,
                                           segment_aabb_distance,
                                           segment_aabb_distance_components,
                                           segment_box_distance, segment_distance_sq_components,
                                           segment_segment_distance)
from coopsim.interference.geometry import (CapsuleLayout, ObjectGeometry, capsule_layout,
                                           object_geometry, robot_capsules, tool_offset)

__all__ = [
    "ClearanceEvent", "InterferenceResult", "check_interference",
    "capsule_box_distance", "capsule_capsule_distance", "capsule_plane_distance",
    "closest_points_segment_segment", "point_aabb_distance", "point_box_distance",
    "points_to_box_frame_components", "segment_aabb_distance",
    "segment_aabb_distance_components", "segment_box_distance", "segment_distance_sq_components",
    "segment_segment_distance",
    "CapsuleLayout", "ObjectGeometry", "capsule_layout", "object_geometry", "robot_capsules",
    "tool_offset",
]

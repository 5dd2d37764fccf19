"""Per-robot, per-sample status bits of a plan."""

from __future__ import annotations

from enum import IntFlag


class Status(IntFlag):
    """Why a sample of a robot's plan is not feasible (0 = feasible)."""

    UNREACHABLE = 1                #: position outside the arm's workspace (IK has no solution)
    ORIENTATION_OUT_OF_REACH = 2   #: 5-DOF arm: approach vector off its reachable plane
    JOINT_LIMIT = 4                #: a joint outside its limits
    JOINT_SPEED_LIMIT = 8          #: a joint faster than its speed limit
    NEAR_SINGULAR = 16             #: manipulability below the threshold
    COLLISION = 32                 #: clearance below the configured minimum (interference)
    TORQUE_LIMIT = 64              #: a joint torque above its limit (dynamics)
    DISCONTINUITY = 128            #: the joint path jumps between two samples
    JOINT_ACCEL_LIMIT = 256        #: a joint accelerating faster than its acceleration limit


#: Units of the "worst value" reported for each status kind.
STATUS_VALUE_UNITS = {
    Status.UNREACHABLE: "length",            # distance out of reach
    Status.ORIENTATION_OUT_OF_REACH: "angle",  # angle off the reachable plane
    Status.JOINT_LIMIT: "joint",             # amount beyond the limit
    Status.JOINT_SPEED_LIMIT: "ratio",       # |qd| / qd_max
    Status.NEAR_SINGULAR: "none",            # manipulability
    Status.COLLISION: "length",              # penetration below clearance
    Status.TORQUE_LIMIT: "ratio",            # |tau| / tau_max
    Status.DISCONTINUITY: "joint",           # size of the jump not explained by qd
    Status.JOINT_ACCEL_LIMIT: "ratio",       # |qdd| / qdd_max
}


def status_names(bits: int) -> list[str]:
    """Names of the bits set in ``bits``."""
    return [s.name for s in Status if bits & s]

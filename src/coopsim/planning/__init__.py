"""Workcell, tasks, the cooperative planner and its result (the Plan)."""

from coopsim.planning.plan import PHASE_CODE, PHASES, Plan, RobotTrajectory
from coopsim.status import Status, status_names
from coopsim.planning.workcell import Obstacle, ObjectSpec, RobotPlacement, Workcell

__all__ = ["PHASE_CODE", "PHASES", "Plan", "RobotTrajectory", "Status", "status_names",
           "Obstacle", "ObjectSpec", "RobotPlacement", "Workcell"]

"""The paper's WORKCELL (Table 2): robots placed in a reference frame, one object.

Frame names follow Drake's monogram notation: ``X_RB`` base in reference, ``X_PT``
grasp (tool in object), ``X_RP`` object in reference.
All values SI / radians; ``units`` are the file's declared units (for reports).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from coopsim.units import SI, Units
from coopsim.robots.model import RobotModel


@dataclass(eq=False)
class RobotPlacement:
    """One robot of the workcell.

    name : unique name in the workcell
    model : its kinematic/dynamic model
    X_RB : ``(4, 4)`` base frame in the reference frame
    X_PT : ``(4, 4)`` grasp: tool frame in the object frame (constant while grasped)
    q_home : ``(n,)`` home configuration
    q_start : ``(n,)`` configuration at the start of the task (defaults to home)
    color : display colour for the viewer (``#rrggbb``) or None for automatic
    """

    name: str
    model: RobotModel
    X_RB: np.ndarray
    X_PT: np.ndarray
    q_home: np.ndarray
    q_start: np.ndarray
    color: str | None = None


@dataclass(eq=False)
class MeshShape:
    """A closed triangle mesh in its own frame (SI): ``vertices`` ``(V, 3)`` (m), ``faces``
    ``(F, 3)`` vertex indices, ``source`` the file it came from (for messages)."""

    vertices: np.ndarray
    faces: np.ndarray
    source: str = ""

    def __post_init__(self):
        # read-only copies (the caller's arrays are not touched), as a model's kinematic
        # arrays: what the interference check derives from a mesh (its convex hull, the
        # pair tables kept between checks) stays true for as long as the mesh lives
        for name, dtype in (("vertices", float), ("faces", np.int64)):
            v = np.array(getattr(self, name), dtype=dtype)
            v.setflags(write=False)
            setattr(self, name, v)

    @property
    def lower(self) -> np.ndarray:
        return self.vertices.min(axis=0)

    @property
    def upper(self) -> np.ndarray:
        return self.vertices.max(axis=0)


@dataclass(eq=False)
class ObjectSpec:
    """The carried rigid object.

    shape : ``"box"`` (size = [lx, ly, lz]), ``"plate"`` (size = [lx, ly, thickness]),
        ``"cylinder"`` (size = [radius, length], axis along the object's z) or ``"mesh"``
        (``mesh``, in the object frame; size = the extents of its bounding box)
    com : ``(3,)`` centre of mass in the object frame
    inertia : ``(3, 3)`` about the centre of mass, in the object frame (kg m^2)
    X_RP0 : ``(4, 4)`` start pose in the reference frame
    """

    name: str
    mass: float
    inertia: np.ndarray
    shape: str
    size: np.ndarray
    X_RP0: np.ndarray
    com: np.ndarray = field(default_factory=lambda: np.zeros(3))
    mesh: MeshShape | None = None


@dataclass(eq=False)
class Obstacle:
    """A static obstacle: a box (pose of its centre in the reference frame, half extents)
    or a mesh (``mesh`` in the frame ``X_RO``; ``half_extents`` then those of its
    bounding box, whose centre need not be the frame's origin)."""

    name: str
    X_RO: np.ndarray
    half_extents: np.ndarray
    mesh: MeshShape | None = None


@dataclass(eq=False)
class Workcell:
    """Robots, object, environment. ``floor_z`` is None when there is no floor check."""

    name: str
    robots: list[RobotPlacement]
    object: ObjectSpec
    gravity: np.ndarray = field(default_factory=lambda: np.array([0.0, 0.0, -9.81]))
    floor_z: float | None = 0.0
    obstacles: list[Obstacle] = field(default_factory=list)
    units: Units = SI
    source: str = ""

    def robot(self, name: str) -> RobotPlacement:
        for r in self.robots:
            if r.name == name:
                return r
        raise KeyError(name)

    @property
    def robot_names(self) -> list[str]:
        return [r.name for r in self.robots]

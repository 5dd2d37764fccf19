"""A task: the phases a workcell runs through, in order (the paper's section V).

Phases: ``home`` (each robot from its current configuration to home), ``single``
(each robot alone from home to a pre-grasp pose backed off along its tool axis, then a
straight line in to the grasp; robots wait for each other), ``cooperation`` (the object
path), ``release`` (grippers open: a dwell), ``retreat`` (straight line back along
each tool axis) and ``return`` (joint move back home).
All values SI / radians.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from coopsim.planning.workcell import Workcell

#: Most samples a plan may have (its phases' durations, automatic ones included, times
#: the rate). The task loader checks the durations a file gives; the planner checks
#: every phase's sample count, automatic timings included, before it allocates them.
#: Memory: about 10 kB per sample for two 5-joint robots with interference and
#: dynamics (measured: example 1 at 36,000 samples/s), so about 10 GB at the limit.
MAX_SAMPLES = 1_000_000

#: Back-off of the pre-grasp pose (and of the retreat) along the tool axis when none is
#: given (m).
DEFAULT_APPROACH = 0.05


@dataclass
class PhaseTiming:
    """Timing of one motion: explicit ``T1 <= T2 <= Tf`` (s), or ``None`` for automatic."""

    T1: float | None = None
    T2: float | None = None
    Tf: float | None = None

    @classmethod
    def from_duration(cls, duration: float, accel_fraction: float = 0.25) -> "PhaseTiming":
        return cls(accel_fraction * duration, (1 - accel_fraction) * duration, duration)

    @property
    def given(self) -> bool:
        return self.Tf is not None


@dataclass
class ViaSpec:
    """One via point of the cooperation path: the target pose and its segment's timing.

    ``X`` is the pose (object frame in reference, or the leader's tool frame in
    leader-follower mode). Timing: ``timing`` (times) or limits (``v_max`` m/s, ``a_max``
    m/s^2, ``w_max`` rad/s, ``alpha_max`` rad/s^2).
    """

    X: np.ndarray
    timing: PhaseTiming | None = None
    v_max: float | None = None
    a_max: float | None = None
    w_max: float | None = None
    alpha_max: float | None = None
    name: str | None = None
    #: a relative ``rotate`` of pi or more: its rotation vector (rad, reference frame),
    #: so that the path turns the way and the angle written (:class:`ViaPoint`'s ``turn``)
    turn: np.ndarray | None = None


@dataclass
class Phase:
    """One phase of a task.

    kind : one of ``home, single, cooperation, release, retreat, return``
    timing : the phase's motion timing (for ``single``: the joint move to pre-grasp)
    approach_timing : ``single``: timing of the straight line in to the grasp
    distance : ``single``/``retreat``: the back-off along the tool axis (m)
    vias, mode, rotation, convention, blend_time : ``cooperation`` path options
    blend_radius : ``cooperation``, ``mode: blend``: blends sized by distance (m) instead
        of ``blend_time`` (:class:`~coopsim.trajectory.path.CartesianPath`)
    time_scaling : ``"fit"`` or ``"optimal"``: the phase's motion (the joint move of
        ``single``, the path of ``cooperation``, the line of ``retreat``) is timed
        automatically from the robots' limits (None: by its timing)
    approach_time_scaling : ``single``: the same for the straight line in to the grasp
    """

    kind: str
    timing: PhaseTiming = field(default_factory=PhaseTiming)
    approach_timing: PhaseTiming = field(default_factory=PhaseTiming)
    distance: float = DEFAULT_APPROACH
    vias: list[ViaSpec] = field(default_factory=list)
    mode: str = "stop"
    rotation: str = "euler"
    convention: str = "ZYX"
    blend_time: float | None = None
    time_scaling: str | None = None
    blend_radius: float | None = None
    approach_time_scaling: str | None = None


@dataclass
class Task:
    """A workcell and the phases to run in it.

    rate : samples per second of the plan's common time base
    leader : name of the leading robot (leader-follower variant) or None (object path)
    speed_fraction : automatic joint-move timing uses this fraction of each speed limit
    manipulability_min : NEAR_SINGULAR threshold
    scaling_speed_fraction, torque_fraction : the automatic time scaling keeps the joint
        speeds within this fraction of their limits, the torques within that one
        (1: the full limits)
    """

    name: str
    workcell: Workcell
    phases: list[Phase]
    rate: float = 100.0
    leader: str | None = None
    speed_fraction: float = 0.5
    manipulability_min: float = 1e-4
    source: str = ""
    #: the line of a field path in the task file (``phases[2].retreat.duration``), when
    #: loaded from one; the planner's errors name it
    locate: Callable[[str], int | None] | None = field(default=None, repr=False,
                                                      compare=False)
    scaling_speed_fraction: float = 1.0
    torque_fraction: float = 1.0

    def error(self, message: str, path: str):
        """An :class:`~coopsim.errors.InputError` at ``path`` of the task file."""
        from coopsim.errors import InputError
        line = self.locate(path) if self.locate is not None else None
        return InputError(message, path, self.source or None, line)

"""A plan whose carried bar touches, in turn, the floor, an obstacle and a robot.

Two Rhino arms as in viz_plans.make_plan; the bar is not carried (its poses are set
here): it dips to 5 mm above z = 0 (into the floor: its half height is 15 mm) for
0.4 <= t < 0.8 s, it sits inside a box obstacle for 1.6 <= t < 2.0 s and at robot1's
waist for 2.8 <= t < 3.2 s; elsewhere it hangs 30 cm high in free space, drifting
1 cm/s along x (the check takes the object's first and last poses as resting on
something, not as touching the floor).
"""

from __future__ import annotations

import numpy as np
from viz_plans import joint_motion, make_workcell, phases_for

from coopsim.planning.assemble import plan_from_joint_motion
from coopsim.planning.workcell import Obstacle
from coopsim.spatial import transforms_from

FREE = (0.30, 0.025, 0.30)            # far from every body
FLOOR = (0.30, 0.025, 0.005)          # its lower face 10 mm below z = 0
OBSTACLE_AT = (0.30, -0.40, 0.20)     # the box obstacle's centre
ROBOT = (0.65, 0.455, 0.15)           # robot1's waist column (its base at 0.65, 0.455)
SPANS = {"floor": (0.4, 0.8), "obstacle": (1.6, 2.0), "robot": (2.8, 3.2)}


def object_plan(model, rate=50.0, duration=4.0):
    wc = make_workcell(model, 2)
    wc.obstacles = [Obstacle(name="crate", X_RO=transforms_from(np.eye(3), OBSTACLE_AT),
                             half_extents=np.array([0.05, 0.05, 0.05]))]
    t = np.linspace(0.0, duration, int(round(duration * rate)) + 1)
    qs = [joint_motion(model, t, k) for k in range(2)]
    X_RP = np.broadcast_to(transforms_from(np.eye(3), FREE), (len(t), 4, 4)).copy()
    X_RP[:, 0, 3] += 0.01 * t       # drifting: only the first and last poses are at rest
    for name, p in (("floor", FLOOR), ("obstacle", OBSTACLE_AT), ("robot", ROBOT)):
        lo, hi = SPANS[name]
        X_RP[(t >= lo) & (t < hi), :3, 3] = p
    return plan_from_joint_motion(wc, t, qs, phase=phases_for(t), X_RP=X_RP,
                                  task_name="the bar touches things")


def free(t):
    """Samples where the bar hangs in free space."""
    out = np.ones(len(t), dtype=bool)
    for lo, hi in SPANS.values():
        out &= ~((t >= lo) & (t < hi))
    return out


def expected_bits(t):
    bits = np.zeros(len(t), dtype=int)
    for name, bit in (("floor", 1), ("obstacle", 2), ("robot", 4)):
        lo, hi = SPANS[name]
        bits[(t >= lo) & (t < hi)] |= bit
    return bits

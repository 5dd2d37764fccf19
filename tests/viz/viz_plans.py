"""Test plans for the viewer and plots: Rhino XR-3 arms placed like the paper's Example 1.

Bases (Table 3, robot 1's printed reflection corrected as in examples/paper_example1.yaml): a 180° turn
about z at (65.0, 45.5, 2.0) cm and (65.0, -40.5, 2.0) cm; a third arm for the size test
stands between them, further back. The joint motions are smooth and inside the limits;
the object (a 30 cm bar) is lifted 17 cm, like Example 1.
"""

from __future__ import annotations

import numpy as np

from coopsim.units import Units
from coopsim.planning import PHASE_CODE, ObjectSpec, RobotPlacement, Workcell
from coopsim.planning.assemble import plan_from_joint_motion
from coopsim.spatial import transforms_from

RZ180 = np.diag([-1.0, -1.0, 1.0])
BASES = [(0.65, 0.455, 0.02), (0.65, -0.405, 0.02), (0.95, 0.025, 0.02)]
GRASPS = [transforms_from(np.array([[0, 1, 0], [0, 0, -1], [-1, 0, 0]], float), [0, 0.11, 0]),
          transforms_from(np.array([[0, -1, 0], [-1, 0, 0], [0, 0, -1]], float),
                          [0, -0.13, -0.01])]


def make_workcell(model, n_robots=2, names=None, colors=None, units=None,
                  shape="box") -> Workcell:
    names = names or [f"robot{i + 1}" for i in range(n_robots)]
    colors = colors or [None] * n_robots
    robots = [RobotPlacement(name=names[i], model=model, X_RB=transforms_from(RZ180, BASES[i]),
                             X_PT=GRASPS[i % 2], q_home=np.zeros(model.n),
                             q_start=np.zeros(model.n), color=colors[i])
              for i in range(n_robots)]
    size = np.array([0.03, 0.30, 0.03]) if shape == "box" else np.array([0.02, 0.30])
    obj = ObjectSpec(name="bar", mass=0.5, inertia=np.eye(3) * 1e-3, shape=shape, size=size,
                     X_RP0=transforms_from(np.eye(3), [0.65, 0.025, 0.10]))
    return Workcell(name="example1-like", robots=robots, object=obj, floor_z=0.0,
                    units=units or Units(length="cm", angle="deg"))


def joint_motion(model, t, k):
    """Smooth motion inside the limits: waist, shoulder and elbow swing (rad)."""
    T = max(float(t[-1]), 1e-9)
    s = 0.5 - 0.5 * np.cos(np.pi * t / T)            # 0 -> 1, zero speed at both ends
    q = np.zeros((len(t), model.n))
    sign = 1 if k % 2 == 0 else -1
    q[:, 0] = sign * np.radians(50) * s
    q[:, 1] = -np.radians(30) - np.radians(40) * s
    q[:, 2] = np.radians(20) + np.radians(60) * s
    q[:, 3] = np.radians(10) * np.sin(2 * np.pi * t / T)
    return q


def phases_for(t):
    """home | single | cooperation | release by quarters of the task."""
    T = float(t[-1])
    codes = np.full(len(t), PHASE_CODE["home"], np.int8)
    codes[t >= 0.25 * T] = PHASE_CODE["single"]
    codes[t >= 0.5 * T] = PHASE_CODE["cooperation"]
    codes[t >= 0.85 * T] = PHASE_CODE["release"]
    return codes


def make_plan(model, n_robots=2, duration=4.0, rate=100.0, **wc_kw):
    wc = make_workcell(model, n_robots, **wc_kw)
    t = np.linspace(0.0, duration, int(round(duration * rate)) + 1)
    qs = [joint_motion(model, t, k) for k in range(n_robots)]
    X_RP = np.broadcast_to(wc.object.X_RP0, (len(t), 4, 4)).copy()
    X_RP[:, 2, 3] += 0.17 * (0.5 - 0.5 * np.cos(np.pi * t / duration))
    return plan_from_joint_motion(wc, t, qs, phase=phases_for(t), X_RP=X_RP,
                                  task_name="lift the bar")

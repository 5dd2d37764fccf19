"""Timings found by the time scaling are checked against the plan's sample cap before
they are sampled: limits far too low for a motion must give one clear error, not
unbounded memory (a tester's max_accel: 1e-9 took 9 GB before the cap was reached)."""

from __future__ import annotations

import pytest

from coopsim.errors import InputError
from coopsim.fileio.task_file import load_task
from coopsim.pipeline import plan_task

TASK = """\
name: tiny accel
units: {length: m, angle: deg, mass: kg, time: s}
rate: 20
workcell:
  floor_z: 0.0
  robots:
    - name: left
      model: ur5e
      base: {position: [-0.55, 0, 0], euler: [0, 0, 0]}
      grasp: {position: [-0.22, 0, 0.03], euler: [0, 180, 0]}
      home: [0, -90, -100, 100, -90, 0]
      max_accel: ACCEL
    - name: right
      model: ur5e
      base: {position: [0.55, 0, 0], euler: [180, 0, 0]}
      grasp: {position: [0.22, 0, 0.03], euler: [180, 180, 0]}
      home: [0, -90, -100, 100, -90, 0]
      max_accel: ACCEL
  object: {name: tray, shape: box, size: [0.50, 0.34, 0.03], mass: 2.0,
           pose: {position: [0, 0, 0.25]}}
phases:
  - single: SINGLE
  - cooperation:
      time_scaling: optimal
      vias:
        - translate: [0, 0, 0.20]
"""


@pytest.mark.parametrize("single,field", [
    ("{approach: 0.08, time_scaling: fit}", "phases[0].single.time_scaling"),
    ("{approach: 0.08, duration: 2, approach_time_scaling: fit}",
     "phases[0].single.approach_time_scaling"),
])
def test_a_timing_beyond_the_sample_cap_is_refused_before_it_is_sampled(tmp_path, single,
                                                                        field):
    p = tmp_path / "t.yaml"
    p.write_text(TASK.replace("ACCEL", "1e-9").replace("SINGLE", single))
    with pytest.raises(InputError) as e:
        plan_task(load_task(p), interference=False, dynamics=False)
    msg = str(e.value)
    assert "\n" not in msg and msg.startswith(f"{p}:") and field in msg
    assert "more than the limit of 1000000" in msg and "max_accel" in msg


def test_the_same_task_with_sensible_limits_plans(tmp_path):
    p = tmp_path / "t.yaml"
    p.write_text(TASK.replace("ACCEL", "90").replace(
        "SINGLE", "{approach: 0.08, time_scaling: fit}"))
    plan = plan_task(load_task(p), interference=False, dynamics=False)
    assert plan.n_samples < 1000


def test_a_time_optimal_plan_with_high_acceleration_limits_is_not_a_discontinuity(tmp_path):
    """At 100 samples/s a time-optimal plan switches its accelerations between samples;
    the step the joint rates do not explain stays within A dt^2 / 4, which is no jump
    (a tester's max_accel: 5000 deg/s^2 plan was flagged DISCONTINUITY with every
    sampled speed and acceleration within 99.5 % of its limit)."""
    import numpy as np

    from coopsim.status import Status

    p = tmp_path / "t.yaml"
    p.write_text(TASK.replace("ACCEL", "5000").replace("rate: 20", "rate: 100").replace(
        "SINGLE", "{approach: 0.08, time_scaling: fit, approach_time_scaling: optimal}"))
    task = load_task(p)
    plan = plan_task(task, interference=False, dynamics=False)
    for r, rp in zip(plan.robots, task.workcell.robots):
        model = rp.model
        assert not np.any(r.status & int(Status.DISCONTINUITY))
        # the plan really is within its limits: finite differences of the sampled rates
        qdd = np.diff(r.qd, axis=0) / np.diff(plan.t)[:, None]
        assert np.max(np.abs(qdd) / model.qdd_max) < 1.05
    # and the allowance is what makes the difference: the largest gap exceeds JUMP_TOL
    from coopsim.planning.planner import JUMP_TOL
    gaps = [np.max(np.abs(np.diff(r.q, axis=0) - np.diff(plan.t)[:, None]
                          * (r.qd[1:] + r.qd[:-1]) / 2)) for r in plan.robots]
    assert max(gaps) > JUMP_TOL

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

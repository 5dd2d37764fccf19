"""Interference along the shipped examples, planned by the cooperative planner: no
collision anywhere, and the minimum clearance is reported at its own sample."""

from pathlib import Path

import numpy as np
import pytest

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"

from coopsim.fileio import task_file
from coopsim.planning import planner


def _plan(name):
    path = EXAMPLES / name
    return planner.plan_task(task_file.load_task(path), dynamics=False)


@pytest.mark.parametrize("name", ["paper_example1.yaml", "paper_example2.yaml",
                                  "three_robots.yaml", "mesh_fixture.yaml"])
def test_paper_example_is_collision_free(name):
    plan = _plan(name)
    res = plan.interference
    assert res is not None and res.min_clearance is not None
    # the reported minimum is the smallest per-sample distance, at its own sample
    k = res.min_clearance.sample
    assert res.min_clearance.value == np.min(res.min_distance)
    assert res.min_clearance.time == plan.t[k]
    print(f"{name}: " + "; ".join(res.summary_lines(plan.workcell.units)))
    assert res.first_collision is None, res.summary_lines(plan.workcell.units)
    assert res.min_clearance.value > 0
    assert not any(np.any(r.status & 32) for r in plan.robots)

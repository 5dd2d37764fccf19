"""``coopsim view plan.json`` shows what ``coopsim run`` shows: the viewer data of a saved
plan equals that of the planned one (lanes, per-link collisions, the closest pair)."""

from __future__ import annotations

import numpy as np
import pytest
from viz_plans import make_plan

from coopsim.fileio.export import load_plan_json, write_plan_json_file
from coopsim.interference import check_interference
from coopsim.status import Status
from coopsim.viz import viewer_data


def test_saved_plan_keeps_lanes_collisions_and_the_closest_pair(rhino, tmp_path):
    plan = make_plan(rhino, 3, duration=3.0, rate=40.0)
    d0 = check_interference(plan, continuous=False).min_distance
    clearance = round(float(np.median(d0)), 3)      # about half the samples in collision
    inter = check_interference(plan, clearance=clearance, continuous=False)
    assert inter.in_collision.any()                  # some links are flagged
    plan.set_status(1, Status.JOINT_SPEED_LIMIT, plan.t > 2.0)
    write_plan_json_file(plan, tmp_path / "plan.json")
    saved = load_plan_json(tmp_path / "plan.json")
    a, b = viewer_data(plan), viewer_data(saved)
    for ra, rb in zip(a["robots"], b["robots"]):
        assert ra["status"] == rb["status"]
        assert ra["collision"] == rb["collision"] and any(ra["collision"])
    ia, ib = a["interference"], b["interference"]
    assert ib is not None
    assert ia["pair"] == ib["pair"] and ia["pair_names"] == ib["pair_names"]
    assert ia["below"] == ib["below"] and any(ia["below"])
    assert ib["threshold"] == pytest.approx(ia["threshold"]) and ia["threshold"] == clearance
    # float32 in the file: distances and witness points to a few micrometres
    np.testing.assert_allclose(np.array(ib["min_distance"], float),
                               np.array(ia["min_distance"], float), atol=2e-6)
    np.testing.assert_allclose(ib["witness"], ia["witness"], atol=2e-6)
    assert ib["has_witness"] == ia["has_witness"] and all(ia["has_witness"])

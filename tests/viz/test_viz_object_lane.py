"""The object's own lane: the samples where the carried object is below the collision
threshold against the floor, an obstacle or a robot, by kind."""

from __future__ import annotations

import numpy as np
import pytest
from object_plans import expected_bits, free, object_plan

from coopsim.interference import check_interference
from coopsim.viz import viewer_data
from coopsim.viz._data import bin_starts, or_bins
from coopsim.viz._object_lane import object_lane_data, object_violations


@pytest.fixture(scope="module")
def plan(rhino):
    p = object_plan(rhino)
    check_interference(p, continuous=False)
    return p


def test_each_kind_where_the_object_is_put(plan):
    bits = object_violations(plan)
    np.testing.assert_array_equal(bits, expected_bits(plan.t))


def test_kinds_follow_the_threshold(rhino):
    """With a clearance of 12 cm the bar at its free spot (30 cm high, 1.5 cm half
    height: 28.5 cm above the floor) is still clear of the floor; with 30 cm it is not
    (but for the first and last samples, where the check takes it as resting)."""
    p = object_plan(rhino)
    check_interference(p, clearance=0.12, continuous=False)
    bits = object_violations(p)
    hang = free(p.t)
    assert not np.any(bits[hang] & 1)
    check_interference(p, clearance=0.30, continuous=False)
    hang[[0, -1]] = False
    assert np.all(object_violations(p)[hang] & 1)
    assert not np.any(object_violations(p)[[0, -1]] & 1)


def test_the_object_shows_while_a_deeper_pair_is_the_closest(rhino):
    """The floor hit of the bar (10 mm deep) stays on its lane when a deeper pair is the
    cell's closest: the bar is put into robot1's waist 30 mm deep and also into the
    floor at the same samples."""
    p = object_plan(rhino)
    sel = (p.t >= 0.4) & (p.t < 0.8)
    p.X_RP[sel, :3, 3] = (0.65, 0.455, 0.005)     # robot1's waist, at the floor
    inter = check_interference(p, continuous=False)
    names = [inter.pair_names[k] for k in inter.pair[sel]]
    assert all("floor" not in n for n in names), names     # never the closest pair
    bits = object_violations(p)
    assert np.all(bits[sel] == 1 | 4)


def test_no_check_no_lane(rhino):
    p = object_plan(rhino)
    assert object_violations(p) is None and object_lane_data(p, [0, 1]) is None


def test_viewer_data_ors_the_samples_each_shown_one_stands_for(rhino):
    p = object_plan(rhino, rate=200.0)     # 200 samples/s shown at 30
    check_interference(p, continuous=False)
    d = viewer_data(p)
    shown = np.asarray(d["sample_index"])
    lane = object_lane_data(p, shown)
    want = or_bins(expected_bits(p.t), bin_starts(shown, len(p.t)))
    assert lane["bits"] == want.tolist()
    assert [k["name"] for k in lane["kinds"]] == ["floor", "obstacle", "robot"]
    assert lane["first"] == pytest.approx({"floor": 0.4, "obstacle": 1.6, "robot": 2.8})


def test_a_saved_plan_gives_the_same_lane(plan, tmp_path):
    from coopsim.fileio.export import load_plan_json, write_plan_json_file
    f = tmp_path / "plan.json"
    write_plan_json_file(plan, f)
    back = load_plan_json(f)
    np.testing.assert_array_equal(object_violations(back), object_violations(plan))

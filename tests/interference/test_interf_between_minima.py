"""A collision found only between samples is the smallest distance of the plan: in
``min_clearance``, the robot's smallest distance, its category's minimum, the report,
plan.json and a layout search's clearance margin (tests/data/between_samples_wall.yaml:
rate 1, a thin wall robot 1's tool crosses between the samples at 0 and 1 s)."""

import json
import math
from pathlib import Path

import numpy as np
import pytest

from coopsim.fileio.task_file import load_task
from coopsim.interference import check_interference
from coopsim.layout import evaluate as ev
from coopsim.layout.template import load_template
from coopsim.layout.variables import parse_vary
from coopsim.pipeline import plan_task
from coopsim.planning.assemble import plan_from_joint_motion

DATA = Path(__file__).resolve().parent.parent / "data"
WALL_TASK = DATA / "between_samples_wall.yaml"
CM = 0.01


@pytest.fixture(scope="module")
def task():
    return load_task(WALL_TASK)


@pytest.fixture(scope="module")
def plan(task):
    return plan_task(task, dynamics=False)


def _deepest_hit(itf):
    assert itf.between, "the thin wall is hit between samples"
    return min(itf.between, key=lambda e: e.value)


def test_the_wall_is_hit_only_between_samples(plan, task):
    itf = plan.interference
    hit = _deepest_hit(itf)
    assert hit.pair == ("robot1.tool_roll", "obstacle:wall")
    assert (hit.sample, hit.time) == (0, 0.5)
    assert hit.value < -1.5 * CM
    # every sample is clear (per-sample arrays stay per sample)
    assert float(itf.min_distance.min()) > 0.2 * CM
    assert float(itf.per_robot_min[0].min()) > 0.2 * CM
    # independent evidence: the configuration halfway, checked as a sample of its own
    wc = task.workcell
    t = np.array([0.0, 0.5, 1.0])
    qs = [np.stack([rt.q[0], 0.5 * (rt.q[0] + rt.q[1]), rt.q[1]]) for rt in plan.robots]
    mid = check_interference(plan_from_joint_motion(wc, t, qs), continuous=False)
    assert mid.min_distance[1] == pytest.approx(hit.value, abs=1e-9)
    assert mid.pair_name_at(1) == hit.pair


def test_minima_include_the_hit_between_samples(plan):
    itf = plan.interference
    hit = _deepest_hit(itf)
    mc = itf.min_clearance
    assert mc.value <= hit.value < 0
    assert mc.between and (mc.time, mc.sample, mc.pair) == (hit.time, hit.sample, hit.pair)
    r1 = itf.robot_min[itf.robot_names.index("robot1")]
    assert r1.value <= hit.value and r1.between and r1.time == hit.time
    # robot 2 is not in that collision: its smallest distance is its samples' one
    r2 = itf.robot_min[itf.robot_names.index("robot2")]
    assert not r2.between and r2.value == float(itf.per_robot_min[1].min()) > 0
    env = itf.categories["environment"]
    assert env.value <= hit.value and env.between
    # the other categories hold no wall pair: unchanged, at the samples
    assert all(not itf.categories[c].between for c in ("robot-robot", "self"))
    assert itf.worst_collision == hit


def test_report_lines_and_plan_json_give_the_hit(plan, tmp_path):
    lines = plan.interference.summary_lines(plan.workcell.units)
    assert lines[0].startswith("interference: minimum clearance -1.571 cm at t = 0.5 s "
                               "between robot1.tool_roll and obstacle:wall")
    assert ("  robot1: smallest distance -1.571 cm at t = 0.5 s (between samples 0 and 1)"
            in lines)
    assert any(x.startswith("  clearance environment -1.571 cm at t = 0.50 s") for x in lines)
    rep = plan.report["interference"]
    assert rep["min_clearance"]["value"] == pytest.approx(plan.interference.between[0].value)
    assert rep["min_clearance"]["value"] < -0.015
    assert rep["min_clearance"]["time"] == 0.5
    assert rep["min_clearance"]["between_samples"] == [0, 1]
    json.dumps(rep)                                  # plain data


def test_cli_run_prints_and_writes_the_hit_as_the_minimum(tmp_path):
    from coopsim.cli.main import main
    import contextlib
    import io

    out = io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(io.StringIO()):
        rc = main(["run", str(WALL_TASK), "-o", str(tmp_path / "out"), "--no-view"])
    assert rc == 1
    text = " ".join(out.getvalue().split())
    assert "minimum clearance -1.571 cm at t = 0.5 s" in text
    assert "robot1: smallest distance -1.571 cm at t = 0.5 s (between samples 0 and 1)" in text
    data = json.loads((tmp_path / "out" / "plan.json").read_text())
    mc = data["report"]["interference"]["min_clearance"]
    unit = data["report"]["interference"]["length_unit"]
    value_cm = mc["value"] * {"m": 100.0, "cm": 1.0, "mm": 0.1}[unit]
    assert value_cm == pytest.approx(-1.5707, abs=1e-3)
    assert mc["time"] == 0.5


@pytest.mark.parametrize("first_only", [True, False])
def test_search_row_has_a_negative_clearance_margin(first_only, monkeypatch):
    monkeypatch.setattr(ev, "FIRST_VIOLATION_ONLY", first_only)
    template = load_template(WALL_TASK)
    variables = parse_vary(["robot2.base.x=0:1:1"], template.robot_names)
    settings = ev.Settings()
    row = ev.evaluate(template, variables, [0.0], None, settings)
    assert not row["feasible"] and row["violation"] == "COLLISION"
    assert row["min_clearance"] < -0.015                        # m
    want = row["min_clearance"] / settings.clearance_scale       # about -0.314
    assert row["clearance_margin"] == pytest.approx(want)
    assert row["clearance_margin"] < -0.3
    assert row["objective"] <= row["clearance_margin"]
    assert math.isfinite(row["objective"])


def test_the_first_violation_is_the_hit_between_samples(plan):
    # the COLLISION bit is on sample 1 (1 s); the collision itself is at 0.5 s
    from coopsim.planning.report import violations
    col = [v for v in violations(plan) if v["status"] == "COLLISION"]
    assert [v["robot"] for v in col] == ["robot1"]
    hit = _deepest_hit(plan.interference)
    assert col[0]["first_time"] == pytest.approx(hit.time) and col[0]["first_time"] < 1.0
    assert col[0]["first_between_samples"] is True

"""Screening shortcuts give the rows of the full plan: the continuous check stopped at
the first violation known and no witness points (``plan_task(...,
first_violation_only=True)``)."""

import math
from pathlib import Path

import pytest

from coopsim.layout import evaluate as ev
from coopsim.layout.template import candidate_task, load_template, template_from_text
from coopsim.layout.variables import grid, parse_vary
from coopsim.pipeline import plan_task

DATA = Path(__file__).resolve().parent.parent / "data"
SEARCH_TASK = DATA / "search_task.yaml"
#: the test task with a thin plate across the lift: most candidates collide with it
PLATE = SEARCH_TASK.read_text().replace(
    "  object:\n",
    "  obstacles:\n    - {name: plate, pose: {position: [65, 0, 15]}, size: [8, 60, 0.2]}\n"
    "  object:\n", 1)
VARY = ["robot1.base.y=-8:0:2", "object.z=-2:2:4"]


def _rows(template, variables, rate, flag, monkeypatch):
    monkeypatch.setattr(ev, "FIRST_VIOLATION_ONLY", flag)
    return ev.evaluate_batch(template, variables, grid(variables), rate, ev.Settings(), 0,
                             "grid")


def _same(a, b):
    return a == b or (isinstance(a, float) and math.isnan(a) and math.isnan(b))


@pytest.mark.parametrize("plate, rate", [(False, 10.0), (True, 2.0)])
def test_rows_with_the_continuous_check_stopped_early_equal_the_full_ones(plate, rate,
                                                                          monkeypatch):
    template = (template_from_text(PLATE, "plate.yaml", DATA) if plate
                else load_template(SEARCH_TASK))
    variables = parse_vary(VARY, template.robot_names)
    full = _rows(template, variables, rate, False, monkeypatch)
    fast = _rows(template, variables, rate, True, monkeypatch)
    assert len(full) == len(fast) == 10
    for a, b in zip(full, fast):
        assert a.keys() == b.keys()
        for key in a:
            if key != "worker":
                assert _same(a[key], b[key]), (a["values"], key, a[key], b[key])
    assert any(r["feasible"] for r in full) != plate    # the plate blocks every candidate
    assert any(not r["feasible"] for r in full)


def test_the_screen_skips_work_only_after_a_violation():
    template = load_template(SEARCH_TASK)
    variables = parse_vary(VARY, template.robot_names)
    skipped = 0
    for x in grid(variables):
        task = candidate_task(template, variables, x, 10.0)
        a = plan_task(task, report=False)
        b = plan_task(task, report=False, first_violation_only=True)
        na, nb = a.interference.n_between_evaluated, b.interference.n_between_evaluated
        # no witness points for a screened plan; the plan's own are those of a full check
        assert b.interference.witness is None and a.interference.witness.shape[1:] == (2, 3)
        if a.feasible:                       # nothing known to stop at: the full check
            assert na == nb and b.feasible
        else:
            assert nb <= na and not b.feasible
            skipped += nb < na
    assert skipped >= 5

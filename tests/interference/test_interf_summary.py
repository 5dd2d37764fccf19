"""The interference summary a report keeps is made without converting the per-sample
arrays; it must equal the summary entries of the full ``to_dict()``."""

from pathlib import Path

import pytest

from coopsim import plan_task
from coopsim.fileio.task_file import load_task
from coopsim.planning.report import SUMMARY_KEYS, summary_only

EXAMPLE1 = Path(__file__).resolve().parents[2] / "examples" / "paper_example1.yaml"


@pytest.mark.parametrize("clearance", [0.0, 0.3])   # 0.3 m: collisions all along
def test_summary_dict_equals_the_summary_of_to_dict(clearance):
    plan = plan_task(load_task(EXAMPLE1), dynamics=False, clearance=clearance)
    res = plan.interference
    assert (res.first_collision is None) == (clearance == 0.0)
    for units in (None, plan.workcell.units):
        fast = res.summary_dict(units)
        assert fast == summary_only(res.to_dict(units), "interference")
        assert set(fast) == set(SUMMARY_KEYS["interference"])
    assert plan.report["interference"] == summary_only(res.to_dict(), "interference")

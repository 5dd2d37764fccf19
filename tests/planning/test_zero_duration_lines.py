"""A straight line of non-zero length given a duration of 0 (the approach in to the
grasp, the retreat) is an input error naming the line and the field: left out, the tools
would jump between its ends with the move between them never planned or checked."""

from pathlib import Path

import numpy as np
import pytest

from coopsim.errors import InputError
from coopsim.fileio.task_file import load_task_text
from coopsim.pipeline import plan_task

EX = Path(__file__).resolve().parents[2] / "src" / "coopsim" / "examples"
TEXT = (EX / "paper_example1.yaml").read_text()


def _task(old, new):
    assert TEXT.count(old) == 1
    return load_task_text(TEXT.replace(old, new), "t.yaml", EX)


def _line(old):
    return TEXT[:TEXT.index(old)].count("\n") + 1


@pytest.mark.parametrize("old, new, field", [
    ("retreat: {distance: 3.0, duration: 2.0}", "retreat: {distance: 3.0, duration: 0}",
     "phases[4].retreat.duration"),
    ("approach_duration: 2.0", "approach_duration: 0", "phases[1].single.approach_duration"),
])
def test_a_zero_duration_line_is_an_input_error(old, new, field):
    with pytest.raises(InputError) as err:
        plan_task(_task(old, new), interference=False, dynamics=False)
    msg = str(err.value)
    assert f"t.yaml:{_line(old)}: {field}: a duration of 0" in msg, msg
    assert "\n" not in msg


@pytest.mark.parametrize("old, new", [
    ("retreat: {distance: 3.0, duration: 2.0}", "retreat: {distance: 0, duration: 0}"),
    ("approach: 5.0 ", "approach: 0   "),
])
def test_no_line_no_duration_is_fine(old, new):
    if "approach" in old:
        text = TEXT.replace("approach_duration: 2.0", "approach_duration: 0")
        task = load_task_text(text.replace(old, new), "t.yaml", EX)
    else:
        task = _task(old, new)
    plan = plan_task(task, interference=False, dynamics=False)
    assert np.all(np.isfinite(plan.t))
    # the tools stand still where the line would have been: no jump between samples
    for r in plan.robots:
        assert np.abs(np.diff(r.q, axis=0)).max() < 0.05

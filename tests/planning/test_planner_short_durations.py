"""Durations so short that a motion's speed and acceleration are not finite numbers: a
one-line error at the phase's line of the task file (before: a plan of infinite and NaN
values, refused later by the dynamics without a file or line), for the cooperation
path's vias and for the motions the planner makes itself (joint moves, approach and
retreat lines); short durations whose rates are still numbers are planned."""

from pathlib import Path

import numpy as np
import pytest

import coopsim
from coopsim.errors import InputError
from coopsim.trajectory import CartesianPath, ViaPoint
from coopsim.trajectory.joint import JointMove
from coopsim.trajectory.timelaw import Timing, check_rates

EXAMPLE1 = Path(__file__).resolve().parents[2] / "examples" / "paper_example1.yaml"


def _example1_with(old, new):
    text = EXAMPLE1.read_text()
    assert text.count(old) == 1
    return text.replace(old, new)


@pytest.mark.parametrize("old,new,phase,line", [
    ("home: {duration: 2.0}", "home: {duration: 1.0e-300}", "phases[0].home", 68),
    ("approach_duration: 2.0", "approach_duration: 1.0e-300", "phases[1].single", 69),
    ("retreat: {distance: 3.0, duration: 2.0}", "retreat: {distance: 3.0, duration: 1.0e-300}",
     "phases[4].retreat", 85),
    ("return: {duration: 5.0}", "return: {duration: 1.0e-300}", "phases[5].return", 86),
])
def test_a_motion_too_short_for_finite_rates_is_an_error_at_its_phase(old, new, phase, line):
    text = _example1_with(old, new)
    assert text.splitlines()[line - 1].lstrip().startswith("- " + phase.split(".")[1])
    task = coopsim.load_task_text(text, "short.yaml")
    with pytest.raises(InputError) as info:
        coopsim.plan_task(task)
    msg = str(info.value)
    assert msg.startswith(f"short.yaml:{line}: {phase}: a duration of 1e-300 s is too short")
    assert "\n" not in msg and "not be finite numbers" in msg


@pytest.mark.parametrize("tf", ["1.0e-300", "1.0e-200"])
def test_a_cooperation_via_too_short_is_an_error_at_its_line(tf):
    text = _example1_with("timing: {T1: 0.75, T2: 2.25, Tf: 3.0}",
                          f"timing: {{T1: 0.0, T2: {tf}, Tf: {tf}}}")
    line = next(i + 1 for i, ln in enumerate(text.splitlines()) if tf in ln)
    with pytest.raises(InputError) as info:       # refused as the file is read
        coopsim.plan_task(coopsim.load_task_text(text, "short.yaml"))
    assert str(info.value).startswith(f"short.yaml:{line}: phases[2].cooperation.vias[0]")
    assert "too short" in str(info.value)


def test_check_rates_tells_finite_rates_from_overflowing_ones():
    ok = Timing(1e-30, 2e-30, 3e-30)           # short, but every rate a number
    check_rates(ok, [5.0, 0.0], "Tf", "a metre")
    for tiny in (1e-300, 1e-150, 1e-100):
        with pytest.raises(InputError, match="too short for a metre") as info:
            check_rates(Timing(tiny / 3, 2 * tiny / 3, tiny), [1.0], "vias[0].timing.Tf",
                        "a metre")
        assert info.value.field == "vias[0].timing.Tf"
    check_rates(Timing(0.0, 0.0, 1e-300), [0.0], "Tf", "no motion")   # nothing moves
    check_rates(Timing(0.0, 1.0, 1.0), [2.0], "Tf", "a jump")         # speed jumps: fine


def test_paths_and_joint_moves_refuse_what_check_rates_refuses():
    X0 = np.eye(4)
    X1 = np.eye(4)
    X1[0, 3] = 5.0
    with pytest.raises(InputError) as info:
        CartesianPath(X0, [ViaPoint(X1, timing=(1e-301, 2e-301, 3e-301))])
    assert info.value.field == "vias[0].timing.Tf"
    CartesianPath(X0, [ViaPoint(X1, timing=(1e-30, 2e-30, 3e-30))])  # planned as given
    with pytest.raises(InputError) as info:
        JointMove(np.zeros(5), np.full(5, 3.0), timing=(1e-301, 2e-301, 3e-301))
    assert info.value.field == "timing.Tf"
    JointMove(np.zeros(5), np.zeros(5), timing=(1e-301, 2e-301, 3e-301))   # no motion

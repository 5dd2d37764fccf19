"""Degenerate but valid timings give a correct plan, and work is bounded before it is
allocated (automatic timings included): reproducers of crashes and silent skips."""

from pathlib import Path

import numpy as np
import pytest

from coopsim.errors import InputError
from coopsim.fileio.task_file import load_task_text
from coopsim.planning.planner import plan_task
from coopsim.status import Status
from coopsim.planning.task import MAX_SAMPLES
from coopsim.robots.kinematics import fk

DATA = Path(__file__).resolve().parent.parent / "data"
BASE = (DATA / "two_rhinos.yaml").read_text()
RETREAT = "retreat: {distance: 3.0, duration: 2.0}"


def plan_of(text, **kw):
    return plan_task(load_task_text(text, "t.yaml", DATA), interference=False,
                     dynamics=False, **kw)


def phase_samples(plan, kind):
    from coopsim.planning.plan import PHASE_CODE
    return np.flatnonzero(plan.phase == PHASE_CODE[kind])


def tool_positions(plan, i):
    rp = plan.workcell.robots[i]
    m = rp.model
    return (rp.X_RB @ fk(plan.robots[i].q, X_tool=m.X_tool, **m.dh_args()))[:, :3, 3]


def test_release_of_zero_seconds_is_a_plan_without_release_samples():
    ref = plan_of(BASE)
    plan = plan_of(BASE.replace("release: {duration: 0.5}", "release: {duration: 0}"))
    assert len(phase_samples(plan, "release")) == 0
    assert plan.n_samples == ref.n_samples - len(phase_samples(ref, "release"))
    # the retreat starts where cooperation ended: the same joint path as without a dwell
    np.testing.assert_allclose(plan.robots[0].q[phase_samples(plan, "retreat")],
                               ref.robots[0].q[phase_samples(ref, "retreat")], atol=1e-9)


def test_retreat_of_zero_distance_does_not_move():
    plan = plan_of(BASE.replace(RETREAT, "retreat: {distance: 0}"))
    assert len(phase_samples(plan, "retreat")) == 0
    ref = plan_of(BASE)
    # return starts from where the cooperation phase left the arms
    k = phase_samples(plan, "return")[0] - 1
    k_ref = phase_samples(ref, "cooperation")[-1]
    np.testing.assert_allclose(plan.robots[1].q[k], ref.robots[1].q[k_ref], atol=1e-9)


@pytest.mark.parametrize("phase, old, new", [
    ("retreat", RETREAT, "retreat: {distance: 3.0, duration: 1.0e-12}"),
    ("home", "home: {duration: 2.0}", "home: {duration: 1.0e-12}"),
])
def test_a_move_shorter_than_a_sample_is_made_and_flagged_not_skipped(phase, old, new):
    plan = plan_of(BASE.replace(old, new))
    idx = phase_samples(plan, phase)
    # rounded up to one sample step (the first phase also holds the sample at t = 0)
    assert len(idx) == (2 if phase == "home" else 1)
    if phase == "home":
        np.testing.assert_allclose(plan.robots[0].q[idx[-1]],
                                   plan.workcell.robots[0].q_home, atol=1e-9)
    else:   # 3 cm back along the tool axis, in one sample
        p = tool_positions(plan, 0)
        assert np.linalg.norm(p[idx[-1]] - p[idx[0] - 1]) == pytest.approx(0.03, abs=1e-6)
    assert not plan.feasible
    assert plan.robots[0].status[idx[-1]] & Status.DISCONTINUITY


def test_tiny_rate_is_refused_with_its_line():
    with pytest.raises(InputError, match=r"t\.yaml:5: rate: rate 1e-12 samples/s is below"):
        load_task_text(BASE.replace("rate: 20", "rate: 1.0e-12"), "t.yaml", DATA)


@pytest.mark.parametrize("old, new, field", [
    ("single: {approach: 5.0, duration: 5.0, approach_duration: 2.0}",
     "single: {approach: 1.0e7, duration: 5.0}", "phases[1].single"),
    ("home: {duration: 2.0}\n", "home: {}\n", "phases[0].home"),
])
def test_automatic_timings_are_bounded_before_allocation(old, new, field):
    text = BASE.replace(old, new)
    if field == "phases[0].home":
        text = text.replace("rate: 20", "rate: 20\nspeed_fraction: 1.0e-9")
    task = load_task_text(text, "t.yaml", DATA)
    with pytest.raises(InputError) as ei:
        plan_task(task, interference=False, dynamics=False)
    e = ei.value
    assert e.field == field and e.source == "t.yaml"
    assert e.line == text.splitlines().index(
        next(s for s in text.splitlines() if s.strip().startswith(f"- {field.split('.')[1]}"))) + 1
    assert f"more than the limit of {MAX_SAMPLES}" in e.message


def test_zero_duration_on_a_moving_phase_names_its_line():
    text = BASE.replace("home: {duration: 2.0}", "home: {duration: 0}")
    with pytest.raises(InputError) as ei:
        plan_of(text)
    assert ei.value.field == "phases[0].home.duration"
    assert ei.value.line == text.splitlines().index("  - home: {duration: 0}") + 1

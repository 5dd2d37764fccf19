"""The report built from passes over the samples made before the last status bits were
set (``build_report(plan, task, parts)``, as the pipeline does while its dynamics stage
finishes): the same report as one built at the end."""

from pathlib import Path

import numpy as np

import coopsim
from coopsim.pipeline import plan_task
from coopsim.planning.plan import PHASE_CODE
from coopsim.planning.report import build_report, report_parts
from coopsim.status import Status


def _task():
    return coopsim.load_task(Path(coopsim.__file__).parent / "examples" / "paper_example1.yaml")


def test_parts_taken_before_later_status_bits_give_the_same_report():
    task = _task()
    plan = plan_task(task, report=False)
    parts = report_parts(plan)
    # bits set after the parts: two phases of robot 0, one of them not a kinematic bit,
    # the other making the phase unreachable
    coop = np.flatnonzero(plan.phase == PHASE_CODE["cooperation"])
    ret = np.flatnonzero(plan.phase == PHASE_CODE["return"])
    mask = np.zeros(plan.n_samples, bool)
    mask[coop[10:20]] = True
    plan.set_status(0, Status.TORQUE_LIMIT, mask, np.full(plan.n_samples, 1.5))
    mask[:] = False
    mask[ret[-1]] = True
    plan.set_status(0, Status.UNREACHABLE, mask, np.full(plan.n_samples, 0.01))
    got, want = build_report(plan, task, parts), build_report(plan, task)
    assert repr(got) == repr(want)
    phases = got["robots"][0]["phases"]
    assert phases["cooperation"]["status_bits"] == int(Status.TORQUE_LIMIT)
    assert phases["cooperation"]["reachable"] and not phases["return"]["reachable"]
    assert got["robots"][1]["phases"]["cooperation"]["status_bits"] == 0
    assert not got["feasible"]

"""The pipeline's stages together: with two threads the dynamics stage runs beside the
interference check (``coopsim.pipeline``); the plan is the one of one thread, every
status bit and value, torque and report entry; an error of either stage is raised."""

import dataclasses
from pathlib import Path

import numpy as np
import pytest

import coopsim
from coopsim.errors import InputError
from coopsim.pipeline import plan_task
from coopsim.status import Status


def _violating_task(fraction=1 / 3):
    """Example 1 with torque limits a fraction of its peaks (TORQUE_LIMIT bits) for a plan
    checked with a clearance that the arms' close passes break (COLLISION bits)."""
    task = coopsim.load_task(Path(coopsim.__file__).parent / "examples" / "paper_example1.yaml")
    task = dataclasses.replace(task, rate=200.0)
    peaks = [np.abs(r.tau).max(axis=0) for r in plan_task(task, report=False).robots]
    wc = task.workcell
    robots = [dataclasses.replace(rp, model=dataclasses.replace(
        rp.model, tau_max=np.where(p > 0, p * fraction, np.inf))) for rp, p in zip(wc.robots, peaks)]
    return dataclasses.replace(task, workcell=dataclasses.replace(wc, robots=robots))


def _plan(task, threads, monkeypatch, **kw):
    monkeypatch.setenv("COOPSIM_THREADS", threads)
    return plan_task(task, clearance=0.03, **kw)


def test_dynamics_beside_interference_gives_the_one_thread_plan(monkeypatch):
    task = _violating_task()
    a, b = (_plan(task, k, monkeypatch) for k in ("1", "2"))
    both = 0
    for ra, rb in zip(a.robots, b.robots):
        np.testing.assert_array_equal(ra.status, rb.status)
        np.testing.assert_array_equal(ra.tau, rb.tau)
        assert ra.values.keys() == rb.values.keys()
        for key in ra.values:
            np.testing.assert_array_equal(ra.values[key], rb.values[key], err_msg=str(key))
        both += int(np.any((ra.status & Status.TORQUE_LIMIT) != 0)
                    and np.any((ra.status & Status.COLLISION) != 0))
    assert both >= 1                      # the case this test is about: both stages' bits
    assert {Status.TORQUE_LIMIT, Status.COLLISION} <= set(a.robots[0].values) | set(
        a.robots[1].values)
    ra, rb = (dict(p.report) for p in (a, b))
    ra.pop("timings"), rb.pop("timings")
    assert repr(ra) == repr(rb)
    assert repr(a.dynamics.to_dict()) == repr(b.dynamics.to_dict())
    np.testing.assert_array_equal(a.dynamics.object_wrench, b.dynamics.object_wrench)
    assert b.report["timings"]["dynamics_s"] > 0


def test_a_status_bit_the_planner_set_keeps_its_value(monkeypatch):
    """A bit the dynamics stage sets where a value of the same kind exists keeps the
    other samples' values (as Plan.set_status does on one thread)."""
    task = _violating_task(0.8)
    free = np.flatnonzero((_plan(task, "1", monkeypatch).robots[0].status
                           & Status.TORQUE_LIMIT) == 0)[:3]   # samples within the limits
    assert len(free) == 3
    plans = {}
    for k in ("1", "2"):
        monkeypatch.setenv("COOPSIM_THREADS", k)
        base = plan_task(task, interference=False, dynamics=False, report=False)
        mask = np.zeros(base.n_samples, bool)
        mask[free] = True
        base.set_status(0, Status.TORQUE_LIMIT, mask, np.full(base.n_samples, 7.0))
        monkeypatch.setattr("coopsim.pipeline.plan_phases", lambda *a, **kw: base)
        plans[k] = plan_task(task, clearance=0.03)
        monkeypatch.undo()
    va, vb = (plans[k].robots[0].values[Status.TORQUE_LIMIT] for k in ("1", "2"))
    np.testing.assert_array_equal(va, vb)
    np.testing.assert_array_equal(va[free], 7.0)
    assert np.isfinite(va).sum() > 3              # and the stage's own values
    np.testing.assert_array_equal(plans["1"].robots[0].status, plans["2"].robots[0].status)


@pytest.mark.parametrize("threads", ["1", "2"])
def test_an_error_of_the_dynamics_stage_is_raised(threads, monkeypatch):
    def broken(self, share, lo):
        raise InputError("broken on purpose", "object.mass")
    monkeypatch.setattr("coopsim.dynamics.evaluate.DynamicsRun._block", broken)
    monkeypatch.setenv("COOPSIM_THREADS", threads)
    task = coopsim.load_task(Path(coopsim.__file__).parent / "examples" / "paper_example1.yaml")
    with pytest.raises(InputError, match="broken on purpose"):
        plan_task(task)


def test_an_interference_error_wins_and_the_dynamics_thread_ends(monkeypatch):
    import threading

    def broken(plan, **kw):
        raise InputError("interference broken", "plan")
    monkeypatch.setattr("coopsim.interference.check.check_interference", broken)
    monkeypatch.setenv("COOPSIM_THREADS", "2")
    task = coopsim.load_task(Path(coopsim.__file__).parent / "examples" / "paper_example1.yaml")
    with pytest.raises(InputError, match="interference broken"):
        plan_task(task)
    assert not [t for t in threading.enumerate()
                if t.name in ("coopsim-dynamics", "coopsim-interference")]


@pytest.mark.parametrize("threads", ["1", "2"])
def test_progress_is_called_on_the_callers_thread_in_stage_order(threads, monkeypatch):
    import threading

    monkeypatch.setenv("COOPSIM_THREADS", threads)
    task = coopsim.load_task(Path(coopsim.__file__).parent / "examples" / "paper_example1.yaml")
    calls, blocks = [], []
    me = threading.current_thread()
    plan = plan_task(task, progress=lambda k, n, kind: calls.append(
                         (kind, threading.current_thread() is me)),
                     stage_progress=lambda stage, d, n: blocks.append(
                         (stage, d, n, threading.current_thread() is me)))
    late = [c for c in calls if c[0] in ("interference", "dynamics", "report")]
    assert late == [("interference", True), ("dynamics", True), ("report", True)]
    assert all(c[1] for c in calls) and all(b[3] for b in blocks)
    inter = [b for b in blocks if b[0] == "interference"]
    assert inter and inter[-1][1:3] == (plan.n_samples, plan.n_samples)
    dyn = [b for b in blocks if b[0] == "dynamics"]
    assert bool(dyn) == (threads == "1")          # beside interference: not reported

"""The dynamics stage's blocks shared by several workers (``DynamicsRun``): whatever
worker takes which block, in whatever order, the result is the one of one thread (the
torques, the load, each joint's peak and its time, with ties going to the first sample,
the TORQUE_LIMIT bits and values), and an error is the one of the first block."""

from __future__ import annotations

import dataclasses
import importlib
import threading
from pathlib import Path

import numpy as np
import pytest

import coopsim
from coopsim.errors import InputError
from coopsim.planning.planner import plan_phases
from coopsim.status import Status

ev = importlib.import_module("coopsim.dynamics.evaluate")
EXAMPLES = Path(coopsim.__file__).parent / "examples"


def _plan(fraction=None):
    """Example 1 at 200 Hz; with ``fraction`` its torque limits a fraction of the peaks."""
    task = dataclasses.replace(coopsim.load_task(EXAMPLES / "paper_example1.yaml"), rate=200.0)
    if fraction is not None:
        p0 = plan_phases(task)
        ev.evaluate_dynamics(p0)
        wc = task.workcell
        robots = [dataclasses.replace(rp, model=dataclasses.replace(
            rp.model, tau_max=np.abs(r.tau).max(axis=0) * fraction))
            for rp, r in zip(wc.robots, p0.robots)]
        task = dataclasses.replace(task, workcell=dataclasses.replace(wc, robots=robots))
    return plan_phases(task)


def _same(a, pa, b, pb):
    for x, y in zip(a.tau, b.tau):
        np.testing.assert_array_equal(x, y)
    np.testing.assert_array_equal(a.object_wrench, b.object_wrench)
    np.testing.assert_array_equal(a.load.wrench_R, b.load.wrench_R)
    assert repr(a.peaks) == repr(b.peaks)
    assert a.limit_samples == b.limit_samples and a.wrench_peaks == b.wrench_peaks
    assert repr(a.to_dict()) == repr(b.to_dict())
    for ra, rb in zip(pa.robots, pb.robots):
        np.testing.assert_array_equal(ra.status, rb.status)
        assert ra.values.keys() == rb.values.keys()
        for key in ra.values:
            np.testing.assert_array_equal(ra.values[key], rb.values[key])


def _scheduled(run, schedule):
    """Each list of ``schedule`` is one worker's blocks (their first samples), in order:
    the workers run one after the other on this thread."""
    for blocks in schedule:
        todo = list(blocks)
        run._take = lambda: todo.pop(0) if todo else None
        run.work()
    run._take = lambda: None


@pytest.mark.parametrize("order", ["reversed", "interleaved"])
def test_blocks_in_any_order_on_several_workers_give_the_one_thread_result(
        order, monkeypatch):
    monkeypatch.setattr(ev, "BLOCK", 64)                 # many blocks
    ref_plan = _plan(0.9)
    ref = ev.evaluate_dynamics(ref_plan)
    assert sum(ref.limit_samples) > 0                    # TORQUE_LIMIT bits in the case
    # the joints standing still at the start hold equal torques over several blocks: a
    # peak there is a tie, which goes to the first sample whichever worker found it
    plan = _plan(0.9)
    N = plan.n_samples
    starts = list(range(0, N, 64))
    if order == "reversed":
        schedule = [starts[::-1][: len(starts) // 2], starts[::-1][len(starts) // 2:]]
    else:
        schedule = [starts[1::2][::-1], starts[0::2][::-1], []]
    run = ev.DynamicsRun(plan)
    _scheduled(run, schedule)
    _same(run.finish(), plan, ref, ref_plan)
    assert len(run._shares) >= len(schedule)


def test_two_threads_at_once_give_the_one_thread_result(monkeypatch):
    monkeypatch.setattr(ev, "BLOCK", 32)
    ref_plan = _plan(0.9)
    ref = ev.evaluate_dynamics(ref_plan)
    plan = _plan(0.9)
    run = ev.DynamicsRun(plan)
    th = threading.Thread(target=run.work)
    th.start()
    run.work()
    th.join()
    _same(run.finish(), plan, ref, ref_plan)


def test_a_tie_between_workers_goes_to_the_first_sample(monkeypatch):
    # a robot standing still holds the same torque at every sample: the peak is at
    # sample 0 whatever order the blocks ran in
    monkeypatch.setattr(ev, "BLOCK", 16)
    plan = _plan()
    N = plan.n_samples
    for rt in plan.robots:                     # every sample as the first, no load
        for name in ("q", "qd", "qdd"):
            a = getattr(rt, name)
            a[:] = a[0]
        rt.grasped[:] = False
    run = ev.DynamicsRun(plan)
    _scheduled(run, [list(range(0, N, 16))[::-1]] + [[]])
    res = run.finish()
    for pk in res.peaks:
        assert all(j.time == 0.0 for j in pk)


def test_the_first_blocks_error_is_raised(monkeypatch):
    monkeypatch.setattr(ev, "BLOCK", 64)
    plan = _plan()
    real = ev.DynamicsRun._block

    def broken(self, share, lo):
        if lo in (128, 320):
            raise InputError(f"broken at {lo}", "robots[0].q")
        return real(self, share, lo)
    monkeypatch.setattr(ev.DynamicsRun, "_block", broken)
    run = ev.DynamicsRun(plan)
    _scheduled(run, [[320, 256], [192, 128, 64], [0]])
    with pytest.raises(InputError, match="broken at 128"):
        run.finish()
    # on one worker the blocks after an error are not taken
    run = ev.DynamicsRun(plan)
    run.work()
    assert run._next == 192
    with pytest.raises(InputError, match="broken at 128"):
        run.finish()


def test_finish_does_the_blocks_no_worker_took():
    plan = _plan()
    ref_plan = _plan()
    ref = ev.evaluate_dynamics(ref_plan)
    run = ev.DynamicsRun(plan)
    _same(run.finish(), plan, ref, ref_plan)


def test_an_empty_plan_has_a_result():
    plan = _plan()
    sl = slice(0, 0)
    plan = dataclasses.replace(
        plan, t=plan.t[sl], phase=plan.phase[sl], X_RP=plan.X_RP[sl], V_RP=plan.V_RP[sl],
        A_RP=plan.A_RP[sl],
        robots=[dataclasses.replace(r, q=r.q[sl], qd=r.qd[sl], qdd=r.qdd[sl],
                                    grasped=r.grasped[sl], status=r.status[sl])
                for r in plan.robots])
    res = ev.DynamicsRun(plan).finish()
    assert res.limit_samples == [0, 0] and all(len(t) == 0 for t in res.tau)
    assert not any(np.any(r.status & Status.TORQUE_LIMIT) for r in plan.robots)

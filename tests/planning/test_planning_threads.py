"""The kinematics stage and the interference check on one thread and on two
(COOPSIM_THREADS): the same plan and result, bit for bit (each block of samples is
computed alike, whichever thread runs it)."""

import dataclasses
from pathlib import Path

import numpy as np

import coopsim
from coopsim.pipeline import plan_task
from coopsim.spatial import SAMPLE_BLOCK


def test_two_threads_give_the_same_plan_as_one(monkeypatch):
    task = coopsim.load_task(Path(coopsim.__file__).parent / "examples" / "paper_example1.yaml")
    task = dataclasses.replace(task, rate=2000.0)      # several blocks in the long phases
    plans = {}
    for k in ("1", "2"):
        monkeypatch.setenv("COOPSIM_THREADS", k)
        plans[k] = plan_task(task, interference=False, dynamics=False, report=False)
    a, b = plans["1"], plans["2"]
    assert a.n_samples > 3 * SAMPLE_BLOCK
    for ra, rb in zip(a.robots, b.robots):
        for f in ("q", "qd", "qdd", "X_BT", "V_BT_target", "manipulability", "pos_error",
                  "rot_error", "twist_residual", "status"):
            np.testing.assert_array_equal(getattr(ra, f), getattr(rb, f), err_msg=f)


def test_interference_on_two_threads_gives_the_one_thread_result(native_on, monkeypatch):
    """The interference check's blocks on two threads (where the compiled kernel does
    every pair) against one: every array of the result, the COLLISION bits and values,
    the category minima (the first smallest sample and pair), the progress calls."""
    from coopsim.interference import blocks
    from coopsim.interference.check import check_interference
    task = coopsim.load_task(Path(coopsim.__file__).parent / "examples" / "paper_example1.yaml")
    task = dataclasses.replace(task, rate=500.0)
    base = plan_task(task, interference=False, dynamics=False, report=False)
    monkeypatch.setattr(blocks, "SAMPLE_BLOCK", 256)     # many blocks, several per chunk
    monkeypatch.setattr(blocks, "MIN_BLOCK", 64)
    seen, results = {}, {}
    for k in ("1", "2"):
        monkeypatch.setenv("COOPSIM_THREADS", k)
        plan = dataclasses.replace(base, robots=[dataclasses.replace(
            r, status=r.status.copy(), values={}) for r in base.robots])
        calls = []
        results[k] = check_interference(plan, progress=lambda d, n: calls.append((d, n)))
        seen[k] = (plan, calls)
    a, b = results["1"], results["2"]
    for k in ("1", "2"):          # after each block, in order, up to all samples
        done = [d for d, _ in seen[k][1]]
        assert len(done) > 8 and done == sorted(done) and seen[k][1][-1] == (base.n_samples,
                                                                             base.n_samples)
    fields = [f for f, v in vars(a).items() if isinstance(v, np.ndarray)]
    assert "min_distance" in fields
    for f in fields:
        np.testing.assert_array_equal(getattr(a, f), getattr(b, f), err_msg=f)
    for f in ("min_clearance", "robot_min", "first_collision", "worst_collision",
              "categories", "collision_links"):
        assert repr(getattr(a, f)) == repr(getattr(b, f)), f
    assert len(a.categories) >= 3            # robot-robot, floor, object among them
    for ra, rb in zip(seen["1"][0].robots, seen["2"][0].robots):
        np.testing.assert_array_equal(ra.status, rb.status)
        assert ra.values.keys() == rb.values.keys()
        for key in ra.values:
            np.testing.assert_array_equal(ra.values[key], rb.values[key])

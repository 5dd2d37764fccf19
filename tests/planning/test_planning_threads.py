"""The kinematics stage on one thread and on two (COOPSIM_THREADS): the same plan, bit
for bit (each block of samples is computed alike, whichever thread runs it)."""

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

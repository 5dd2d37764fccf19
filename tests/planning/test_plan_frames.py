"""Plan.joint_frames: the joint frames of a block of samples equal FK of q in R."""

from pathlib import Path

import numpy as np

import coopsim
from coopsim.pipeline import plan_task
from coopsim.robots.kinematics import joint_frames


def test_joint_frames_block_equals_fk_of_q_in_the_reference_frame():
    task = coopsim.load_task(Path(coopsim.__file__).parent / "examples" / "paper_example1.yaml")
    plan = plan_task(task, interference=False, dynamics=False, report=False)
    lo, hi = 7, 31
    for i, rob in enumerate(plan.workcell.robots):
        got = plan.joint_frames(i, lo, hi)
        q = plan.robots[i].q[lo:hi]
        want = rob.X_RB @ joint_frames(rob.model, q)
        assert got.shape == (hi - lo, rob.model.n + 1, 4, 4)
        np.testing.assert_allclose(got, want, atol=1e-12)
    assert plan.joint_frames(0).shape[0] == plan.n_samples

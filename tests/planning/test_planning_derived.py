"""The plan's derived per-robot arrays (joint frames in R, tool poses, manipulability,
pose errors) are computed once, in blocks, from the joint trajectories: they must equal
an independent recomputation from ``q`` with the model-level kinematics."""

from pathlib import Path

import numpy as np
import pytest

from coopsim import plan_task
from coopsim.fileio.task_file import load_task
from coopsim.robots.kinematics import forward_kinematics, geometric_jacobian, joint_frames
from coopsim.spatial import pose_errors

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"


@pytest.mark.parametrize("name", ["paper_example1.yaml", "two_ur5e_tray.yaml"])
def test_derived_arrays_equal_recomputation_from_q(name):
    plan = plan_task(load_task(EXAMPLES / name), interference=False, dynamics=False)
    for i, rt in enumerate(plan.robots):
        rp = plan.workcell.robots[i]
        m = rp.model
        X_BT = forward_kinematics(m, rt.q)
        np.testing.assert_allclose(rt.X_BT, X_BT, atol=1e-12)
        frames_R = rp.X_RB @ joint_frames(m, rt.q)
        np.testing.assert_allclose(rt.frames, frames_R, atol=1e-12)
        J = geometric_jacobian(m, rt.q)
        Jt = np.swapaxes(J, -1, -2)
        M = J @ Jt if m.n >= 6 else Jt @ J          # Yoshikawa's measure, by hand
        w = np.sqrt(np.clip(np.linalg.det(M), 0.0, None))
        np.testing.assert_allclose(rt.manipulability, w, rtol=1e-9, atol=1e-12)
        pos, rot = pose_errors(X_BT, rt.X_BT_target)
        np.testing.assert_allclose(rt.pos_error, pos, atol=1e-12)
        np.testing.assert_allclose(rt.rot_error, rot, atol=1e-7)

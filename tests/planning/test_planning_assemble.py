"""Assembling a Plan from joint motions: derived quantities against independent values."""

from pathlib import Path

import numpy as np

from coopsim.fileio.task_file import load_task
from coopsim.planning.assemble import angular_velocity, plan_from_joint_motion
from coopsim.spatial import matrices_from_axis_angle, transforms_from

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"


def test_object_angular_velocity_of_a_known_spin():
    """Spin about a fixed axis at 0.7 rad/s with angular acceleration 0.2 rad/s^2."""
    t = np.linspace(0.0, 2.0, 401)
    axis = np.array([1.0, 2.0, -0.5]) / np.linalg.norm([1.0, 2.0, -0.5])
    ang = 0.7 * t + 0.1 * t ** 2
    X = transforms_from(matrices_from_axis_angle(ang[:, None] * axis), np.zeros(3))
    w = angular_velocity(X, t)
    expected = (0.7 + 0.2 * t)[:, None] * axis
    assert np.abs(w[1:-1] - expected[1:-1]).max() < 1e-6
    assert np.abs(w - expected).max() < 2e-3          # one-sided at the ends

    wc = load_task(EXAMPLES / "paper_example1.yaml").workcell
    q = [np.tile(r.q_home, (len(t), 1)) for r in wc.robots]
    plan = plan_from_joint_motion(wc, t, q, X_RP=X)
    assert np.abs(plan.V_RP[1:-1, 3:] - expected[1:-1]).max() < 1e-6
    assert np.abs(plan.A_RP[5:-5, 3:] - 0.2 * axis).max() < 1e-4

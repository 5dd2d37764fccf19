"""Fitted URDF link capsules in the interference check: the continuous check's motion
bounds hold for points of capsules placed anywhere on a link, and the self check of a
real UR5 (example-robot-data) is clear at usual poses and catches a folded elbow."""

import os
import site
import sys
from pathlib import Path

import numpy as np
import pytest

from coopsim.fileio.model_file import load_model
from coopsim.interference import capsule_layout, check_interference
from coopsim.interference.continuous import lever_arms, link_motion
from coopsim.planning import ObjectSpec, RobotPlacement, Workcell
from coopsim.planning.assemble import plan_from_joint_motion
from coopsim.robots import joint_frames
from coopsim.spatial import transforms_from


def test_motion_bounds_hold_for_points_of_fitted_capsules():
    m = load_model("ur5e")                       # shipped URDF: capsules fitted to primitives
    lay = capsule_layout(m)
    fit = [c for c in range(lay.n_capsules) if lay.kind[c] == "fit"]
    assert len(fit) == 6
    L = lever_arms(m, lay)
    rng = np.random.default_rng(4)
    q0 = rng.uniform(-3, 3, (200, 6))
    q1 = q0 + rng.normal(scale=0.05, size=q0.shape)
    bound = link_motion(m, L, np.stack([q0, q1], axis=1).reshape(-1, 6))[::2]
    F0, F1 = joint_frames(m, q0), joint_frames(m, q1)
    u = rng.normal(size=(16, 3))
    u /= np.linalg.norm(u, axis=1, keepdims=True)
    for c in fit:
        j = lay.link[c]
        pts = []
        for s in np.linspace(0, 1, 5):              # points on the capsule's surface
            a = lay.local_p[c] + s * (lay.local_q[c] - lay.local_p[c])
            pts.append(a + lay.radius[c] * u)
        P = np.concatenate(pts)
        w0 = P @ F0[:, j + 1, :3, :3].transpose(0, 2, 1) + F0[:, j + 1, None, :3, 3]
        w1 = P @ F1[:, j + 1, :3, :3].transpose(0, 2, 1) + F1[:, j + 1, None, :3, 3]
        moved = np.linalg.norm(w1 - w0, axis=2).max(axis=1)
        assert np.all(moved <= bound[:, j] + 1e-12), (c, (moved - bound[:, j]).max())


SUB = Path("cmeel.prefix/share/example-robot-data/robots")


def _ur5():
    for p in [*site.getsitepackages(), site.getusersitepackages(), *sys.path]:
        f = Path(p) / SUB / "ur_description/urdf/ur5_robot.urdf"
        if f.is_file():
            return load_model(f, tip_link="tool0")
    if os.environ.get("CI"):
        pytest.fail("example-robot-data missing under CI (it is in the test extra)")
    pytest.skip("example-robot-data not installed (pip install example-robot-data): the "
                "UR5 self-collision test is not run")


def _check(model, q):
    robots = [RobotPlacement("ur5", model, np.eye(4), np.eye(4), np.zeros(6), np.zeros(6),
                             None)]
    far = transforms_from(np.eye(3), [3, 3, 3])
    obj = ObjectSpec("part", 1.0, np.eye(3) * 1e-3, "box", np.array([0.02] * 3), far)
    wc = Workcell("cell", robots, obj, floor_z=None)
    t = np.linspace(0, 1, len(q))
    return check_interference(plan_from_joint_motion(wc, t, [q], X_RP=np.tile(far, (len(q), 1, 1))),
                              continuous=False)


def test_ur5_self_check_clear_at_usual_poses_and_catches_a_folded_elbow():
    m = _ur5()
    usual = np.array([[0, 0, 0, 0, 0, 0], [0, -1.57, 1.57, -1.57, -1.57, 0],
                      [0.5, -1.0, -2.0, 1.0, 1.57, 0.3], [0, -1.57, 2.5, -1.57, -1.57, 0]])
    r = _check(m, usual)
    assert not np.any(r.in_collision), r.first_collision
    folded = np.array([[0, -1.57, 3.0, -1.57, -1.57, 0]])   # forearm back on the upper arm
    r = _check(m, folded)
    assert r.in_collision[0, 0]
    a, b = r.first_collision.pair
    assert a.startswith("ur5.") and b.startswith("ur5.")      # a self-collision pair

"""URDFs written by others load and plan: the UR5 and the Franka Panda of
example-robot-data (PyPI; pinocchio's robot descriptions). The package is in the
``test`` extra, so CI runs this; elsewhere the test skips, saying why."""

import os
import site
import sys
from pathlib import Path

import numpy as np
import pytest

from coopsim.fileio.urdf import load_urdf
from coopsim.robots import fk_jacobian, forward_kinematics, joint_frames
from coopsim.robots.chain import link_frames_from_kernel
from coopsim.robots.ik import inverse_kinematics
from coopsim.robots.ik_6r import analytic_family
from coopsim.spatial import pose_errors

SUB = Path("cmeel.prefix/share/example-robot-data/robots")


def _robots_dir():
    for p in [*site.getsitepackages(), site.getusersitepackages(), *sys.path]:
        d = Path(p) / SUB
        if d.is_dir():
            return d
    return None


ROBOTS = _robots_dir()
UR5 = None if ROBOTS is None else ROBOTS / "ur_description/urdf/ur5_robot.urdf"
PANDA = None if ROBOTS is None else ROBOTS / "panda_description/urdf/panda.urdf"


@pytest.fixture(autouse=True)
def need_erd():
    if ROBOTS is None:
        if os.environ.get("CI"):
            pytest.fail("example-robot-data missing under CI (it is in the test extra)")
        pytest.skip("example-robot-data not installed (pip install example-robot-data): "
                    "the real-URDF tests are not run")


def _check_fk_against_yourdfpy(m, path, tip, rng):
    import yourdfpy
    y = yourdfpy.URDF.load(str(path), load_meshes=False, build_collision_scene_graph=False)
    q = rng.uniform(np.maximum(m.q_min, -3), np.minimum(m.q_max, 3), (20, m.n))
    X = forward_kinematics(m, q)
    L = link_frames_from_kernel(joint_frames(m, q), m.X_link)
    for k in range(len(q)):
        y.update_cfg({**{j: 0.0 for j in y.actuated_joint_names}, **dict(zip(m.joint_names, q[k]))})
        np.testing.assert_allclose(X[k], y.get_transform(tip, m.link_names[0]), atol=1e-12)
        for i, ln in enumerate(m.link_names[1:]):
            np.testing.assert_allclose(L[k, i], y.get_transform(ln, m.link_names[0]), atol=1e-12)


def test_ur5_loads_with_its_limits_inertias_and_closed_form_ik():
    with pytest.raises(Exception, match="give tip_link"):
        load_urdf(UR5)                       # ee_link and tool0 both hang off wrist_3
    m = load_urdf(UR5, tip_link="tool0")
    assert m.joint_names == ("shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint",
                             "wrist_1_joint", "wrist_2_joint", "wrist_3_joint")
    assert np.all(m.link_mass > 0) and np.isclose(m.link_mass[1], 8.393)
    assert np.all(np.isfinite(m.qd_max)) and np.all(np.isfinite(m.tau_max))
    _check_fk_against_yourdfpy(m, UR5, "tool0", np.random.default_rng(0))
    assert analytic_family(m)["family"] == "ur"
    rng = np.random.default_rng(1)
    q = rng.uniform(-3, 3, (2000, 6))
    r = inverse_kinematics(m, forward_kinematics(m, q), seed=q + 1e-4)
    assert r.method == "closed_form" and r.ok.mean() > 0.99
    pe, re = pose_errors(forward_kinematics(m, r.q[r.ok]), forward_kinematics(m, q[r.ok]))
    assert pe.max() < 1e-10 and re.max() < 1e-10


def test_panda_loads_redundant_numeric_ik():
    m = load_urdf(PANDA, tip_link="panda_hand_tcp")    # the fingers branch off the hand
    assert m.n == 7 and m.joint_names[0] == "panda_joint1"
    _check_fk_against_yourdfpy(m, PANDA, "panda_hand_tcp", np.random.default_rng(2))
    assert analytic_family(m) is None
    rng = np.random.default_rng(3)
    q = rng.uniform(m.q_min * 0.8, m.q_max * 0.8, (200, 7))
    X, J = fk_jacobian(q, X_tool=m.X_tool, **m.dh_args())
    r = inverse_kinematics(m, X, seed=q + 0.05)
    assert r.method == "numeric" and r.ok.mean() > 0.95
    assert "panda_leftfinger" in m.notes                 # off the chain, not in the dynamics


TASK = """\
name: UR5 and Panda carry a box (URDFs of example-robot-data)
units: {{length: m, angle: deg, mass: kg, time: s}}
rate: 50
workcell:
  floor_z: null
  robots:
    - name: ur5
      model: {ur5}
      tip_link: tool0
      base: {{position: [-0.55, 0, 0], euler: [0, 0, 0]}}
      grasp: {{position: [-0.12, 0, 0.03], euler: [0, 180, 0]}}
      home: [0, -90, 90, -90, -90, 0]        # ROS base_link: turned half a turn from DH
    - name: panda
      model: {panda}
      tip_link: panda_hand_tcp
      base: {{position: [0.55, 0, 0], euler: [180, 0, 0]}}
      grasp: {{position: [0.12, 0, 0.03], euler: [0, 180, 0]}}
      home: [0, -30, 0, -150, 0, 120, 45]
  object: {{name: box, shape: box, size: [0.3, 0.2, 0.05], mass: 1.0,
            pose: {{position: [0, 0, 0.30]}}}}
phases:
  - single: {{approach: 0.06, duration: 3.0, approach_duration: 1.5}}
  - cooperation:
      vias:
        - {{name: lifted, translate: [0, 0, 0.15], duration: 2.0}}
        - {{name: shifted, translate: [0, 0.08, 0], duration: 2.0}}
  - release: {{duration: 0.5}}
"""


def test_ur5_and_panda_plan_a_task(tmp_path):
    from coopsim.fileio.task_file import load_task
    from coopsim.planning.planner import plan_task
    p = tmp_path / "task.yaml"
    p.write_text(TASK.format(ur5=UR5, panda=PANDA))
    task = load_task(p)
    plan = plan_task(task)
    assert plan.feasible, plan.report["violations"]
    coop = next(ph for ph in plan.phase_spans if ph[0] == "cooperation")
    held = (plan.t > coop[1]) & (plan.t < coop[2])
    assert held.sum() > 10
    for rp, tr in zip(task.workcell.robots, plan.robots):
        X = rp.X_RB @ forward_kinematics(rp.model, tr.q[held])
        np.testing.assert_allclose(X, plan.X_RP[held] @ rp.X_PT, atol=1e-7)

"""A URDF base link's collision shapes take part in the interference check: a capsule
fitted around them (or the side file's), fixed in joint frame 0, checked like the base
pedestal: against obstacles, the object and other robots, never against the robot's
own first link or the floor it stands on."""

from __future__ import annotations

import numpy as np
import pytest

from coopsim.fileio.urdf import load_urdf
from coopsim.interference import check_interference
from coopsim.interference.geometry import capsule_layout, robot_capsules
from coopsim.planning import ObjectSpec, RobotPlacement, Workcell
from coopsim.planning.assemble import plan_from_joint_motion
from coopsim.planning.workcell import Obstacle
from coopsim.robots.kinematics import joint_frames
from coopsim.spatial import transforms_from

LIMIT = '<limit lower="-3" upper="3" velocity="1" effort="10"/>'
BASE_SHAPE = ('<collision><origin xyz="0 0 0.05"/><geometry><box size="0.4 0.4 0.1"/>'
              '</geometry></collision>')


def arm_urdf(base_shape=BASE_SHAPE) -> str:
    """Two joints on a 40 x 40 x 10 cm base plate; the first link's cylinder stands on
    the plate (touching it), the second reaches out 30 cm at 40 cm height."""
    return f"""<robot name="arm">
  <link name="base_link">{base_shape}</link>
  <link name="l1"><collision><origin xyz="0 0 0.15"/><geometry>
    <cylinder radius="0.05" length="0.3"/></geometry></collision></link>
  <link name="l2"><collision><origin xyz="0.15 0 0" rpy="0 1.5707963267948966 0"/>
    <geometry><cylinder radius="0.04" length="0.3"/></geometry></collision></link>
  <joint name="j1" type="revolute"><parent link="base_link"/><child link="l1"/>
    <origin xyz="0 0 0.1"/><axis xyz="0 0 1"/>{LIMIT}</joint>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/>
    <origin xyz="0 0 0.3"/><axis xyz="0 1 0"/>{LIMIT}</joint>
</robot>"""


def load(tmp_path, text, name="arm.urdf"):
    p = tmp_path / name
    p.write_text(text)
    return load_urdf(p)


def plan_with(model, obstacles=(), n=21, floor_z=0.0):
    rp = RobotPlacement(name="arm", model=model, X_RB=np.eye(4), X_PT=np.eye(4),
                        q_home=np.zeros(2), q_start=np.zeros(2))
    obj = ObjectSpec(name="bar", mass=0.5, inertia=np.eye(3) * 1e-3, shape="box",
                     size=np.array([0.03, 0.3, 0.03]),
                     X_RP0=transforms_from(np.eye(3), [2.0, 2.0, 1.0]))    # far away
    wc = Workcell(name="cell", robots=[rp], object=obj, floor_z=floor_z,
                  obstacles=list(obstacles))
    t = np.linspace(0.0, 2.0, n)
    q = np.stack([np.linspace(0.0, 1.0, n), np.linspace(0.0, -0.3, n)], axis=1)
    X_RP = np.broadcast_to(obj.X_RP0, (n, 4, 4)).copy()
    X_RP[:, 0, 3] += 0.01 * t
    return plan_from_joint_motion(wc, t, [q], X_RP=X_RP, task_name="base test")


CRATE = Obstacle(name="crate", X_RO=transforms_from(np.eye(3), [0.2, 0.0, 0.05]),
                 half_extents=np.array([0.05, 0.05, 0.05]))     # 5 cm into the plate


def test_the_base_plate_is_one_fitted_capsule_in_frame_0_enclosing_it(tmp_path):
    m = load(tmp_path, arm_urdf())
    caps = m.extras["base_capsules"]
    assert len(caps) == 1
    lay = capsule_layout(m)
    base = [c for c in range(lay.n_capsules) if lay.kind[c] == "base"]
    assert len(base) == 1 and lay.capsule_name(base[0]) == "base"
    # placed from joint frame 0 at any configuration: the plate's 8 corners inside it
    q = np.array([[0.0, 0.0], [1.3, -0.7]])
    p, qq = robot_capsules(m, joint_frames(m, q), lay)
    np.testing.assert_allclose(p[0, base[0]], p[1, base[0]])          # it does not move
    corners = np.array([[x, y, z] for x in (-0.2, 0.2) for y in (-0.2, 0.2) for z in (0, 0.1)])
    a, b, r = p[0, base[0]], qq[0, base[0]], lay.radius[base[0]]
    u = (b - a) / max(np.linalg.norm(b - a), 1e-300)
    s = np.clip((corners - a) @ u, 0, np.linalg.norm(b - a))
    dist = np.linalg.norm(corners - (a + s[:, None] * u), axis=1)
    assert np.all(dist <= r + 1e-12)
    assert r < 0.3                       # and not needlessly wide (the half diagonal is 0.283)


def test_an_obstacle_touching_only_the_base_is_a_collision(tmp_path):
    inter = check_interference(plan_with(load(tmp_path, arm_urdf()), [CRATE]),
                               continuous=False)
    assert not inter.collision_free
    names = {inter.pair_names[k] for k in inter.pair}
    assert names == {("arm.base", "obstacle:crate")}
    assert np.all(inter.min_distance < 0)            # at every sample
    assert np.all(inter.collision_links[0][:, 0])    # counted as link 0
    # without the base's collision shape the same cell is free
    bare = check_interference(plan_with(load(tmp_path, arm_urdf(""), "bare.urdf"), [CRATE]),
                              continuous=False)
    assert bare.collision_free and bare.min_distance.min() > 0.04


def test_the_base_never_collides_with_its_first_link_or_the_floor(tmp_path):
    """The plate touches the first link's cylinder and stands on the floor (its lower
    face at z = 0, 2 mm below a floor at z = 0.002): neither is a collision."""
    m = load(tmp_path, arm_urdf())
    inter = check_interference(plan_with(m, floor_z=0.002), continuous=False)
    assert inter.collision_free, [inter.pair_names[k] for k in inter.pair]
    assert all("base" not in a and "base" not in b for a, b in inter.pair_names
               if "floor" in (a, b) or "l1" in (a, b) or "j1" in (a, b))


def test_the_side_file_replaces_or_removes_the_base_shape(tmp_path):
    (tmp_path / "arm.geometry.yaml").write_text("links:\n  base_link: none\n")
    m = load(tmp_path, arm_urdf())
    assert m.extras["base_capsules"] == ()
    assert check_interference(plan_with(m, [CRATE]), continuous=False).collision_free
    (tmp_path / "arm.geometry.yaml").write_text(
        "links:\n  base_link: {from: [0, 0, 0.05], to: [0.3, 0, 0.05], radius: 0.02}\n")
    m = load(tmp_path, arm_urdf())
    assert len(m.extras["base_capsules"]) == 1
    lay = capsule_layout(m)
    c = lay.kind.index("base")
    p, q = robot_capsules(m, joint_frames(m, np.array([[0.4, 0.2]])), lay)
    # points in the base link's frame, here the reference frame
    np.testing.assert_allclose([p[0, c], q[0, c]], [[0, 0, 0.05], [0.3, 0, 0.05]],
                               atol=1e-12)
    assert lay.radius[c] == pytest.approx(0.02)
    inter = check_interference(plan_with(m, [CRATE]), continuous=False)
    assert inter.min_distance.min() == pytest.approx(-0.07, abs=1e-9)   # 5 cm box, 2 cm radius

"""URDF link geometry: capsules fitted to collision shapes (in the right frames, checked
against yourdfpy's link transforms), package:// resolution through each source, the
missing-mesh warning and fallback, the geometry side file and its errors, and the
interference check with URDF geometry against capsules along the joints."""

import warnings
from pathlib import Path

import numpy as np
import pytest

from coopsim.errors import InputError
from coopsim.fileio.model_file import load_model
from coopsim.fileio.urdf import DEFAULT_LINK_RADIUS, load_urdf
from coopsim.fileio.urdf_geometry import GeometryWarning, resolve_mesh_path
from coopsim.interference import capsule_layout, check_interference, robot_capsules
from coopsim.planning.assemble import plan_from_joint_motion
from coopsim.planning.workcell import ObjectSpec, Obstacle, RobotPlacement, Workcell
from coopsim.robots import joint_frames
from coopsim.robots.chain import link_frames_from_kernel

trimesh = pytest.importorskip("trimesh")


def arm_urdf(upper_collision="", fore_collision="", extra_links="", extra_joints=""):
    """A 2-joint arm: shoulder turns about z at the base, elbow about y 0.4 m up; the
    forearm reaches 0.3 m along x to the tip."""
    return f"""<?xml version="1.0"?>
<robot name="arm">
  <link name="base"/>
  <link name="upper">{upper_collision}
    <inertial><mass value="2"/><inertia ixx="0.01" iyy="0.01" izz="0.01"/></inertial>
  </link>
  <link name="fore">{fore_collision}
    <inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01"/></inertial>
  </link>
  <link name="tip"/>{extra_links}
  <joint name="shoulder" type="revolute"><parent link="base"/><child link="upper"/>
    <origin xyz="0 0 0.1"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" velocity="1" effort="10"/></joint>
  <joint name="elbow" type="revolute"><parent link="upper"/><child link="fore"/>
    <origin xyz="0 0 0.4"/><axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" velocity="1" effort="10"/></joint>
  <joint name="tipj" type="fixed"><parent link="fore"/><child link="tip"/>
    <origin xyz="0.3 0 0"/></joint>{extra_joints}
</robot>
"""


def collision(shape, xyz="0 0 0", rpy="0 0 0"):
    return (f'\n    <collision><origin xyz="{xyz}" rpy="{rpy}"/><geometry>{shape}</geometry>'
            f'</collision>')


def write(tmp_path, text, name="arm.urdf"):
    p = tmp_path / name
    p.parent.mkdir(parents=True, exist_ok=True)
    p.write_text(text)
    return p


def seg_dist(x, p, q):
    d = q - p
    L2 = float(d @ d)
    t = np.zeros(len(x)) if L2 == 0 else np.clip((x - p) @ d / L2, 0.0, 1.0)
    return np.linalg.norm(x - (p + t[:, None] * d), axis=1)


def _fit_caps(model, q):
    lay = capsule_layout(model)
    p, qq = robot_capsules(model, joint_frames(model, q), lay)
    return lay, p, qq


def test_primitive_shapes_give_enclosing_capsules_in_the_link_frames(tmp_path):
    import yourdfpy
    # upper arm: a box off to the side of the joint line; forearm: a cylinder along x
    text = arm_urdf(collision('<box size="0.08 0.06 0.38"/>', xyz="0.05 0 0.2"),
                    collision('<cylinder radius="0.03" length="0.3"/>', xyz="0.15 0 0",
                              rpy="0 1.5707963267948966 0")
                    + collision('<sphere radius="0.05"/>'))
    path = write(tmp_path, text)
    m = load_urdf(path)
    assert m.extras["along_joints"] == (False, False)
    y = yourdfpy.URDF.load(str(path), load_meshes=False)
    rng = np.random.default_rng(1)
    q = rng.uniform(-2, 2, (5, 2))
    lay, P, Q = _fit_caps(m, q)
    assert lay.kind == ("fit", "fit")
    box = trimesh.creation.box(extents=[0.08, 0.06, 0.38])
    cyl = trimesh.creation.cylinder(radius=0.03, height=0.3, sections=128)
    for k in range(len(q)):
        y.update_cfg({"shoulder": q[k, 0], "elbow": q[k, 1]})
        Xu = y.get_transform("upper", "base")
        Xf = y.get_transform("fore", "base")
        pts_u = box.sample(2000) + [0.05, 0, 0.2]
        pts_u = pts_u @ Xu[:3, :3].T + Xu[:3, 3]
        assert seg_dist(pts_u, P[k, 0], Q[k, 0]).max() <= lay.radius[0] + 1e-9
        c = cyl.sample(2000)
        c = c[:, [2, 1, 0]] * [1, 1, -1] + [0.15, 0, 0]        # Ry(pi/2): z -> x
        s = trimesh.creation.icosphere(radius=0.05).vertices
        pts_f = np.concatenate([c, s]) @ Xf[:3, :3].T + Xf[:3, 3]
        assert seg_dist(pts_f, P[k, 1], Q[k, 1]).max() <= lay.radius[1] + 1e-9
    # not much bigger: the box's capsule about as wide as the half diagonal of its
    # 0.08 x 0.06 section, the forearm's as its sphere
    assert lay.radius[0] == pytest.approx(0.05, rel=1e-6)
    assert lay.radius[1] == pytest.approx(0.05, rel=1e-3)
    assert np.linalg.norm(Q[0, 0] - P[0, 0]) == pytest.approx(0.38, abs=1e-6)
    # the model's drawing radius follows the fit
    np.testing.assert_allclose(m.link_radius, lay.radius, rtol=1e-9)


def test_links_without_collision_keep_capsules_along_their_joints(tmp_path):
    m = load_urdf(write(tmp_path, arm_urdf()))
    assert m.extras["along_joints"] == (True, True)
    lay = capsule_layout(m)
    assert "fit" not in lay.kind
    np.testing.assert_allclose(m.link_radius, DEFAULT_LINK_RADIUS)


def _stl(path, extents=(0.1, 0.1, 0.3), offset=(0, 0, 0)):
    path.parent.mkdir(parents=True, exist_ok=True)
    box = trimesh.creation.box(extents=extents)
    box.apply_translation(offset)
    box.export(str(path))
    return box


def test_package_urls_resolve_through_package_dirs_env_and_parent_folders(tmp_path,
                                                                         monkeypatch):
    monkeypatch.delenv("ROS_PACKAGE_PATH", raising=False)
    shared = tmp_path / "pkgs"
    box = _stl(shared / "mypkg" / "meshes" / "upper.stl", offset=(0, 0, 0.2))
    mesh = collision('<mesh filename="package://mypkg/meshes/upper.stl"/>')
    urdf = write(tmp_path / "elsewhere", arm_urdf(mesh))

    def loaded(**kw):
        with warnings.catch_warnings():
            warnings.simplefilter("error", GeometryWarning)
            return load_urdf(urdf, **kw)

    # 1. package_dirs
    m = loaded(package_dirs=[shared])
    assert m.extras["along_joints"][0] is False
    lay, P, Q = _fit_caps(m, np.zeros((1, 2)))
    V = box.vertices + [0, 0, 0.1]                    # upper link frame at z = 0.1
    assert seg_dist(V, P[0, 0], Q[0, 0]).max() <= lay.radius[0] + 1e-9
    assert lay.radius[0] == pytest.approx(np.hypot(0.05, 0.05), rel=1e-6)
    # 2. ROS_PACKAGE_PATH
    with pytest.warns(GeometryWarning):
        assert load_urdf(urdf).extras["along_joints"][0] is True
    monkeypatch.setenv("ROS_PACKAGE_PATH", f"/nonexistent:{shared}")
    assert loaded().extras["along_joints"][0] is False
    monkeypatch.delenv("ROS_PACKAGE_PATH")
    # 3. the URDF's parent folders: mypkg/urdf/arm.urdf with mypkg/meshes/...
    urdf2 = write(shared / "mypkg" / "urdf", arm_urdf(mesh))
    assert load_urdf(urdf2).extras["along_joints"][0] is False
    # and a folder holding the package, above the URDF
    urdf3 = write(shared / "robots" / "deep", arm_urdf(mesh))
    assert load_urdf(urdf3).extras["along_joints"][0] is False
    # relative and file:// names
    assert resolve_mesh_path("../pkgs/mypkg/meshes/upper.stl", urdf, []) is not None
    assert resolve_mesh_path(f"file://{shared}/mypkg/meshes/upper.stl", urdf, []) \
        == shared / "mypkg" / "meshes" / "upper.stl"
    assert resolve_mesh_path("package://otherpkg/meshes/upper.stl", urdf, [shared]) is None


def test_missing_mesh_warns_once_naming_it_and_the_link_falls_back(tmp_path):
    name = "package://nopkg/meshes/gone.stl"
    text = arm_urdf(collision(f'<mesh filename="{name}"/>'),
                    collision(f'<mesh filename="{name}"/>')
                    + collision('<box size="0.1 0.1 0.1"/>'))
    path = write(tmp_path, text)
    with pytest.warns(GeometryWarning) as rec:
        m = load_urdf(path)
    msgs = [str(w.message) for w in rec if issubclass(w.category, GeometryWarning)]
    assert len(msgs) == 1, msgs
    assert name in msgs[0] and "arm.urdf" in msgs[0] and "'upper'" in msgs[0]
    assert m.extras["along_joints"] == (True, True)
    lay = capsule_layout(m)
    assert "fit" not in lay.kind and lay.kind.count("d") == 2
    # kinematics and dynamics are unaffected
    ref = load_urdf(write(tmp_path, arm_urdf(), "plain.urdf"))
    np.testing.assert_array_equal(m.joint_T, ref.joint_T)
    np.testing.assert_array_equal(m.link_mass, ref.link_mass)


def test_side_file_overrides_links_and_none_removes_them(tmp_path):
    text = arm_urdf(collision('<box size="0.08 0.06 0.38"/>', xyz="0.05 0 0.2"),
                    collision('<sphere radius="0.05"/>'))
    path = write(tmp_path, text)
    (tmp_path / "arm.geometry.yaml").write_text(
        "units: {length: mm}\n"
        "links:\n"
        "  upper: {from: [0, 0, 0], to: [0, 0, 400], radius: 30}\n"
        "  fore: none\n")
    m = load_urdf(path)
    assert m.extras["geometry_file"].endswith("arm.geometry.yaml")
    lay, P, Q = _fit_caps(m, np.array([[0.3, 0.2]]))
    assert lay.kind == ("fit",)                       # the forearm has no geometry left
    F = joint_frames(m, np.array([[0.3, 0.2]]))
    Lu = link_frames_from_kernel(F, m.X_link)[0, 0]
    np.testing.assert_allclose(P[0, 0], Lu[:3, 3], atol=1e-12)
    np.testing.assert_allclose(Q[0, 0], Lu[:3, 3] + 0.4 * Lu[:3, 2], atol=1e-12)
    assert lay.radius[0] == pytest.approx(0.03)
    # a list of capsules, and the file given explicitly
    other = tmp_path / "custom.yaml"
    other.write_text("links:\n  fore:\n    - {from: [0, 0, 0], to: [0.3, 0, 0], radius: 0.02}\n"
                     "    - {from: [0.3, 0, 0], to: [0.3, 0, 0], radius: 0.04}\n")
    m2 = load_urdf(path, geometry=other)
    lay2 = capsule_layout(m2)
    assert lay2.kind == ("fit", "fit", "fit") and list(lay2.link) == [0, 1, 1]


@pytest.mark.parametrize("body,line,needle", [
    ("links:\n  elbowx: none\n", 2, "links.elbowx: 'elbowx' is not a link of the chain"),
    ("links:\n  upper: {from: [0, 0], to: [0, 0, 1], radius: 0.1}\n", 2,
     "links.upper.from: expected a point [x, y, z]"),
    ("links:\n  upper:\n    - {from: [0, 0, 0], to: [0, 0, 1], radius: -1}\n", 3,
     "links.upper[0].radius: radius must be > 0"),
    ("links:\n  upper: {from: [0, 0, 0], radius: 0.1}\n", 2, "missing 'to'"),
    ("links:\n  upper: {from: [0, 0, 0], to: [0, 0, .nan], radius: 0.1}\n", 2,
     "links.upper.to[2]: non-finite"),
    ("links:\n  upper: {from: [0, 0, 0], to: [0, 0, 1], radius: 0.1, r: 2}\n", 2,
     "unknown field 'r'"),
    ("link:\n  upper: none\n", 1, "unknown field 'link'"),
    ("links:\n  upper: capsule\n", 2, "expected a capsule"),
    ("units: {length: furlong}\nlinks:\n  upper: none\n", 1, "units.length"),
])
def test_side_file_errors_are_one_line_with_file_line_field(tmp_path, body, line, needle):
    path = write(tmp_path, arm_urdf())
    (tmp_path / "arm.geometry.yaml").write_text(body)
    with pytest.raises(InputError) as exc:
        load_urdf(path)
    msg = str(exc.value)
    assert "\n" not in msg
    assert f"arm.geometry.yaml:{line}: " in msg and needle in msg, msg


# --- interference with URDF geometry --------------------------------------------------

def _X(p):
    X = np.eye(4)
    X[:3, 3] = p
    return X


def _clearance(model, obstacle_center, half, q):
    robot = RobotPlacement("arm", model, np.eye(4), _X((9, 9, 9)), np.zeros(2), np.zeros(2))
    obj = ObjectSpec("part", 1.0, np.eye(3) * 1e-3, "box", np.array([0.02, 0.02, 0.02]),
                     _X((5, 5, 5)))
    wc = Workcell("cell", [robot], obj, floor_z=None,
                  obstacles=[Obstacle("post", _X(obstacle_center), np.array(half))])
    N = len(q)
    t = np.linspace(0, 1, N)
    X = np.tile(_X((5, 5, 5)), (N, 1, 1))
    plan = plan_from_joint_motion(wc, t, [q], X_RP=X)
    return check_interference(plan, continuous=False)


def test_urdf_geometry_catches_a_collision_capsules_along_joints_miss(tmp_path):
    # a paddle on the upper arm: a 0.5 m box sticking out along x at z 0.3 (link frame)
    paddle = collision('<box size="0.5 0.04 0.04"/>', xyz="0.3 0 0.3")
    with_geo = load_urdf(write(tmp_path, arm_urdf(paddle)))
    plain = load_urdf(write(tmp_path, arm_urdf(), "plain.urdf"))
    q = np.zeros((3, 2))
    # a post at x = 0.45 m: the paddle reaches to x = 0.55; the joint line is at x = 0
    post, half = (0.45, 0.0, 0.4), (0.03, 0.03, 0.05)
    hit = _clearance(with_geo, post, half, q)
    miss = _clearance(plain, post, half, q)
    assert np.all(hit.in_collision) and not np.any(miss.in_collision)
    assert hit.collision_links[0][:, 0].all()            # the upper arm
    # capsules along the joints: nearest is the forearm (x 0..0.3 at z 0.5, radius 0.04)
    # to the post's top edge (x 0.42, z 0.45): hypot(0.12, 0.05) - 0.04
    assert float(np.min(miss.min_distance)) == pytest.approx(np.hypot(0.12, 0.05) - 0.04,
                                                             abs=1e-9)
    assert float(np.min(hit.min_distance)) < 0.0


def test_urdf_geometry_no_false_alarm_where_default_capsules_collide(tmp_path):
    # a thin rod upper arm (radius 1 cm): a post 2.5 cm from its axis is clear of it,
    # but inside the default 4 cm capsule along the joints
    rod = collision('<cylinder radius="0.01" length="0.4"/>', xyz="0 0 0.2")
    with_geo = load_urdf(write(tmp_path, arm_urdf(rod)))
    plain = load_urdf(write(tmp_path, arm_urdf(), "plain.urdf"))
    q = np.zeros((3, 2))
    post, half = (0.035, 0.0, 0.3), (0.01, 0.01, 0.02)   # near face 2.5 cm from the axis
    ok = _clearance(with_geo, post, half, q)
    bad = _clearance(plain, post, half, q)
    assert float(np.min(ok.min_distance)) == pytest.approx(0.015, abs=2e-3)
    assert float(np.min(bad.min_distance)) < 0.0
    assert not np.any(ok.in_collision) and np.all(bad.in_collision)


def test_load_model_geometry_and_package_dirs_relative_to_base_dir(tmp_path):
    shared = tmp_path / "pkgs"
    _stl(shared / "mypkg" / "meshes" / "upper.stl", offset=(0, 0, 0.2))
    write(tmp_path / "robots", arm_urdf(
        collision('<mesh filename="package://mypkg/meshes/upper.stl"/>')))
    (tmp_path / "geo.yaml").write_text("links:\n  fore: none\n")
    m = load_model(tmp_path / "robots" / "arm.urdf", package_dirs=["../pkgs"],
                   base_dir=tmp_path / "robots")
    assert m.extras["along_joints"][0] is False
    m = load_model("robots/arm.urdf", package_dirs=["pkgs"], base_dir=tmp_path,
                   geometry="geo.yaml")
    assert m.extras["along_joints"] == (False, False)
    assert len(m.extras["link_capsules"][1]) == 0


def test_task_file_geometry_entry_relative_to_the_task_file(tmp_path):
    import shutil

    from coopsim.fileio.model_file import resolve_model_path
    from coopsim.fileio.task_file import load_task
    root = Path(__file__).resolve().parents[2]
    urdf = resolve_model_path("ur5e")
    (tmp_path / "robots").mkdir()
    shutil.copy(urdf, tmp_path / "robots" / "ur5e.urdf")
    (tmp_path / "geo").mkdir()
    (tmp_path / "geo" / "thin.yaml").write_text(
        "links:\n  link3: {from: [0, 0, 0], to: [0, 0, 0.1], radius: 0.01}\n  link6: none\n")
    text = (root / "examples" / "two_ur5e_tray.yaml").read_text()
    text = text.replace("      model: ur5e\n", "      model: robots/ur5e.urdf\n"
                        "      geometry: geo/thin.yaml\n", 1)
    (tmp_path / "task.yaml").write_text(text)
    task = load_task(tmp_path / "task.yaml")
    left, right = (rp.model for rp in task.workcell.robots)
    assert left.extras["geometry_file"].endswith("thin.yaml")
    assert right.extras["geometry_file"] is None
    assert left.extras["link_capsules"][2][0][2] == pytest.approx(0.01)
    assert left.extras["link_capsules"][5] == ()
    # a side file that is not there: one line naming the task file's field
    (tmp_path / "task.yaml").write_text(text.replace("geo/thin.yaml", "geo/none.yaml"))
    with pytest.raises(InputError) as exc:
        load_task(tmp_path / "task.yaml")
    assert "workcell.robots[0].geometry: geometry file" in str(exc.value)
    assert "none.yaml" in str(exc.value) and "\n" not in str(exc.value)
    # and one whose name is too long for the file system to look up
    (tmp_path / "task.yaml").write_text(text.replace("geo/thin.yaml", "geo/" + "9" * 400))
    with pytest.raises(InputError) as exc:
        load_task(tmp_path / "task.yaml")
    assert "workcell.robots[0].geometry: geometry file" in str(exc.value)
    assert "not found" in str(exc.value) and "\n" not in str(exc.value)


def test_unreadable_collision_mesh_warns_and_falls_back(tmp_path):
    (tmp_path / "bad.stl").write_bytes(b"solid x\nthis is not an stl\n")
    path = write(tmp_path, arm_urdf(collision('<mesh filename="bad.stl"/>')))
    with pytest.warns(GeometryWarning, match="bad.stl"):
        m = load_urdf(path)
    assert m.extras["along_joints"][0] is True


def test_a_mesh_name_too_long_for_the_file_system_warns_as_missing(tmp_path):
    """A mesh name longer than a file name may be (the fuzzer's: an OSError from the
    look-up) is a mesh not found: the warning, and the link's capsule from the joints."""
    name = "9" * 400
    for form in (name, f"file:///{name}", f"package://pkg/{name}"):
        path = write(tmp_path, arm_urdf(collision(f'<mesh filename="{form}"/>')))
        with pytest.warns(GeometryWarning, match="not found"):
            m = load_urdf(path)
        assert m.extras["along_joints"][0] is True
        assert resolve_mesh_path(form, path, [tmp_path]) is None

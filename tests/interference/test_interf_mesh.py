"""Meshes in the interference check: a mesh part and a mesh fixture (their convex hulls),
against hand-computed distances, dense point sampling of the hull and the viewer data."""

from pathlib import Path

import numpy as np
import pytest
from scipy.spatial import ConvexHull

from coopsim.fileio.model_file import load_model
from coopsim.fileio.task_file import load_task
from coopsim.interference import check_interference
from coopsim.planning.assemble import plan_from_joint_motion
from coopsim.status import Status
from coopsim.planning.workcell import MeshShape, ObjectSpec, Obstacle, RobotPlacement, Workcell

RHINO = load_model("rhino_xr3")
EXAMPLES = Path(__file__).resolve().parents[2] / "examples"


def _stand():
    """The shipped T stand (cm in the file), in metres: foot 16 x 8 x 2, post 4 x 8 to 9.4."""
    return load_task(EXAMPLES / "mesh_fixture.yaml").workcell.obstacles[0].mesh


def _X(p=(0.0, 0.0, 0.0)):
    X = np.eye(4)
    X[:3, 3] = p
    return X


def _cell(obj, obstacles=(), floor_z=None, base=None):
    robot = RobotPlacement("robot1", RHINO, _X((0.0, -3.0, 0.0)) if base is None else base,
                           _X((9.0, 9.0, 9.0)), np.zeros(5), np.zeros(5))
    return Workcell("mesh", [robot], obj, floor_z=floor_z, obstacles=list(obstacles))


def _box_object(size=(0.03, 0.3, 0.03)):
    return ObjectSpec("bar", 1.0, np.eye(3) * 1e-3, "box", np.array(size), _X((0, 0, 3)))


def _mesh_obstacle(mesh, p):
    lo, hi = mesh.lower, mesh.upper
    return Obstacle("stand", _X(p), (hi - lo) / 2.0, mesh)


def test_bar_swept_over_a_mesh_stand_hits_it_at_the_right_time():
    # the stand's post top is at z = 9.4 cm, x in [-2, 2] cm (foot [-8, 8]); a bar
    # (3 cm thick, long along y) moves along x at z = 10 cm centre (underside 8.5 cm):
    # it reaches the hull (the post top, then the slope down to the foot's ends, which the
    # hull fills) when its leading face passes the hull at underside height 8.5 cm
    stand = _stand()
    wc = _cell(_box_object(), [_mesh_obstacle(stand, (0.5, 0.0, 0.0))])
    N = 201
    t = np.linspace(0.0, 2.0, N)
    X = np.tile(np.eye(4), (N, 1, 1))
    X[:, 0, 3] = 0.2 + 0.3 * t           # 0.2 -> 0.8 m
    X[:, 2, 3] = 0.10
    plan = plan_from_joint_motion(wc, t, [np.zeros((N, 5))], X_RP=X)
    res = check_interference(plan, continuous=False)
    # the hull's slope: from (8, 2) to (2, 9.4) cm in x-z: at z = 8.5 cm, x = 2 + (9.4 -
    # 8.5) * 6 / 7.4 cm from the post's axis
    x_hit = 0.5 - (0.02 + 0.009 * 6 / 7.4) - 0.015
    first = int(np.argmax(X[:, 0, 3] > x_hit + 1e-12))
    assert res.first_collision.pair == ("object", "obstacle:stand")
    assert res.first_collision.sample == first
    # straight over the post (bar centred on it): 10 - 1.5 - 9.4 = -0.9 cm deep (the STL
    # holds float32: the post's top is 9.4 cm to 4e-9 m)
    k = int(np.argmin(np.abs(X[:, 0, 3] - 0.5)))
    assert res.min_distance[k] == pytest.approx(0.085 - stand.upper[2], abs=1e-11)
    assert np.all(plan.robots[0].status[res.min_distance < 0] & Status.COLLISION)


def _hull_points(V, rng, per_face=300):
    """Dense points on the surface of the convex hull of ``V`` (and its vertices)."""
    hull = ConvexHull(V)
    pts = [rng.dirichlet(np.ones(3), per_face) @ V[s] for s in hull.simplices]
    return np.concatenate(pts + [V])


def _point_segment(P, a, b):
    d = b - a
    s = np.clip((P - a) @ d / max(d @ d, 1e-30), 0.0, 1.0)
    return np.linalg.norm(P - (a + s[:, None] * d), axis=1)


def test_links_against_a_mesh_fixture_against_point_sampling():
    # the arm at q = 0 and lowered step by step over the stand: every link's distance to
    # the stand's hull, sampled densely, against the check's smallest environment value
    from coopsim.interference.geometry import capsule_layout, robot_capsules
    from coopsim.robots.kinematics import joint_frames
    stand = _stand()
    at = np.array([0.42, 0.0, 0.0])
    ob = _mesh_obstacle(stand, at)
    rng = np.random.default_rng(5)
    P = _hull_points(stand.vertices, rng) + at
    lay = capsule_layout(RHINO)
    hit = False
    for dz in (0.0, -0.05, -0.10, -0.15):
        wc = _cell(_box_object(), [ob], base=_X((0.0, 0.0, dz)))
        plan = plan_from_joint_motion(wc, np.arange(2.0), [np.zeros((2, 5))])
        res = check_interference(plan)
        p, q = robot_capsules(RHINO, _X((0.0, 0.0, dz)) @ joint_frames(RHINO, np.zeros((1, 5))),
                              lay)
        dense = min(_point_segment(P, p[0, c], q[0, c]).min() - lay.radius[c]
                    for c in range(lay.n_capsules) if not lay.self_only[c])
        env = res.categories["environment"]
        assert env.value <= dense + 1e-9                    # no closer point was missed
        if dense > 0:
            assert dense - env.value <= 2e-3                # the sampling's spacing
        else:
            hit = True
            assert env.value < 0 and res.first_collision.pair[1] == "obstacle:stand"
    assert hit


def test_mesh_object_distances_against_point_sampling_of_its_hull():
    # a mesh part (the shipped chamfered plate) at random poses near a box obstacle and
    # over the floor: the reported distances are the hull's (sampled densely, no closer)
    task = load_task(EXAMPLES / "mesh_fixture.yaml")
    part = task.workcell.object
    rng = np.random.default_rng(3)
    crate = Obstacle("crate", _X((0.0, 0.0, 0.05)), np.array([0.05, 0.05, 0.05]))
    wc = _cell(part, [crate], floor_z=-0.2)
    N = 40
    from scipy.spatial.transform import Rotation
    X = np.tile(np.eye(4), (N, 1, 1))
    X[:, :3, :3] = Rotation.random(N, random_state=4).as_matrix()
    X[:, :3, 3] = rng.uniform([-0.3, -0.3, 0.05], [0.3, 0.3, 0.4], (N, 3))
    plan = plan_from_joint_motion(wc, np.arange(float(N)), [np.zeros((N, 5))], X_RP=X)
    res = check_interference(plan, continuous=False, self_collision=False)
    P = _hull_points(part.mesh.vertices, rng)
    for k in range(1, N - 1):             # (at its first and last pose the part rests)
        W = P @ X[k, :3, :3].T + X[k, :3, 3]
        floor = W[:, 2].min() + 0.2
        local = np.abs(W - [0.0, 0.0, 0.05]) - 0.05
        box = np.sqrt((np.maximum(local, 0) ** 2).sum(axis=1)).min()
        inside = np.all(local < 0, axis=1).any()
        dense = min(floor, box)
        got = res.min_distance[k]
        assert got <= dense + 1e-9                           # never farther than a sample
        if not inside and box > 0.005:
            assert dense - got <= 0.004                      # and about as close
        if inside:
            assert got < 0                                   # no false negative


def test_viewer_data_and_plan_json_carry_the_meshes(tmp_path):
    from coopsim.fileio.export import load_plan_json, write_exports
    from coopsim.planning.planner import plan_task
    from coopsim.viz._data import viewer_data
    plan = plan_task(load_task(EXAMPLES / "mesh_fixture.yaml"), dynamics=False)
    data = viewer_data(plan)
    o, ob = data["object"], data["obstacles"][0]
    assert o["shape"] == "mesh" and len(o["mesh"]["faces"]) == 3 * 28
    assert len(ob["mesh"]["vertices"]) % 3 == 0 and max(ob["mesh"]["faces"]) < \
        len(ob["mesh"]["vertices"]) // 3
    write_exports(plan, tmp_path)
    back = load_plan_json(tmp_path / "plan.json")
    m0, m1 = plan.workcell.object.mesh, back.workcell.object.mesh
    np.testing.assert_allclose(m1.vertices, m0.vertices, atol=1e-12)
    np.testing.assert_array_equal(m1.faces, m0.faces)
    assert back.workcell.obstacles[0].mesh is not None
    # a damaged mesh in plan.json is refused with one line naming the field
    import json
    from coopsim.errors import InputError
    d = json.loads((tmp_path / "plan.json").read_text())
    d["workcell"]["obstacles"][0]["mesh"]["faces"][0][0] = 10 ** 6
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps(d))
    with pytest.raises(InputError, match=r"workcell.obstacles\[0\].mesh.faces: faces must be"):
        load_plan_json(bad)
    res = check_interference(back)
    assert res.first_collision is None
    assert res.min_clearance.value == pytest.approx(plan.interference.min_clearance.value)


def test_shipped_mesh_example_is_feasible_and_measures_the_stand():
    from coopsim.planning.planner import plan_task
    plan = plan_task(load_task(EXAMPLES / "mesh_fixture.yaml"), dynamics=False)
    res = plan.interference
    assert res.first_collision is None
    assert ("object", "obstacle:stand") in res.pair_names
    # the part moves off its stand: just after it starts, 1 mm above the post
    env = res.categories["environment"]
    assert env.pair == ("object", "obstacle:stand")
    assert 0.001 <= env.value < 0.0011
    assert isinstance(plan.workcell.object.mesh, MeshShape)

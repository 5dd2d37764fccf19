"""URDF visual meshes in the viewer: in the link frames (checked against yourdfpy),
shared between robots of one URDF, decimated to the page budget, carried by plan.json
for ``coopsim view``, a two-UR5 page under 5 MB, and drawn by a real browser."""

from __future__ import annotations

import base64
import os
import re
import site
import sys
from pathlib import Path

import numpy as np
import pytest

from coopsim.fileio.export import load_plan_json, write_plan_json_file
from coopsim.fileio.urdf import load_urdf
from coopsim.fileio.urdf_geometry import decimate, robot_meshes, visual_meshes
from coopsim.planning import ObjectSpec, RobotPlacement, Workcell
from coopsim.planning.assemble import plan_from_joint_motion
from coopsim.robots import joint_frames
from coopsim.spatial import transforms_from
from coopsim.viz import viewer_data, write_viewer

trimesh = pytest.importorskip("trimesh")

SUB = Path("cmeel.prefix/share/example-robot-data/robots")


def _robots_dir():
    for p in [*site.getsitepackages(), site.getusersitepackages(), *sys.path]:
        if (Path(p) / SUB).is_dir():
            return Path(p) / SUB
    return None


ROBOTS = _robots_dir()


def _need_erd():
    if ROBOTS is None:
        if os.environ.get("CI"):
            pytest.fail("example-robot-data missing under CI (it is in the test extra)")
        pytest.skip("example-robot-data not installed (pip install example-robot-data): the "
                    "UR5 mesh tests are not run")


def _ur5():
    _need_erd()
    return load_urdf(ROBOTS / "ur_description/urdf/ur5_robot.urdf", tip_link="tool0")


def _decode(m):
    qv = np.frombuffer(base64.b64decode(m["vertices"]), "<u2").reshape(-1, 3)
    V = np.asarray(m["lo"]) + qv * np.asarray(m["step"])
    F = np.frombuffer(base64.b64decode(m["faces"]), "<u2" if m["index_bytes"] == 2
                      else "<u4").reshape(-1, 3)
    return V, F


def _two_arm_plan(model, duration=20.0, rate=100.0):
    n = model.n
    robots = [RobotPlacement(nm, model, transforms_from(np.eye(3), [0, y, 0]), np.eye(4),
                             np.zeros(n), np.zeros(n), None)
              for nm, y in (("left", 0.5), ("right", -0.5))]
    obj = ObjectSpec("tray", 1.0, np.eye(3) * 1e-3, "box", np.array([0.3, 0.2, 0.02]),
                     transforms_from(np.eye(3), [0.5, 0, 0.3]))
    wc = Workcell("two arms", robots, obj, floor_z=0.0)
    t = np.linspace(0.0, duration, int(duration * rate) + 1)
    s = 0.5 - 0.5 * np.cos(np.pi * t / duration)
    q = [np.outer(s, np.linspace(0.3, 1.2, n)) * sg - [0, 1.2, 0, 1.2, 0, 0][:n]
         for sg in (1, -1)]
    X = np.tile(transforms_from(np.eye(3), [0.5, 0, 0.3]), (len(t), 1, 1))
    return plan_from_joint_motion(wc, t, q, X_RP=X)


def _arm_with_visuals(tmp_path):
    """A 2-joint arm whose forearm has a box mesh (STL) and a cylinder as visuals."""
    mesh = trimesh.creation.box(extents=[0.3, 0.05, 0.05])
    mesh.apply_translation([0.15, 0, 0])
    (tmp_path / "meshes").mkdir()
    mesh.export(str(tmp_path / "meshes" / "fore.stl"))
    text = """<robot name="arm">
  <link name="base"><visual><geometry><cylinder radius="0.1" length="0.05"/></geometry>
  </visual></link>
  <link name="upper"/>
  <link name="fore"><visual><origin xyz="0 0 0.02"/><geometry>
    <mesh filename="meshes/fore.stl"/></geometry></visual></link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="upper"/>
    <origin xyz="0 0 0.1"/><axis xyz="0 0 1"/><limit lower="-3" upper="3" velocity="1" effort="1"/></joint>
  <joint name="j2" type="revolute"><parent link="upper"/><child link="fore"/>
    <origin xyz="0 0 0.4"/><axis xyz="0 1 0"/><limit lower="-3" upper="3" velocity="1" effort="1"/></joint>
</robot>"""
    p = tmp_path / "arm.urdf"
    p.write_text(text)
    return load_urdf(p), mesh


def test_visual_meshes_sit_in_their_link_frames(tmp_path):
    import yourdfpy
    m, mesh = _arm_with_visuals(tmp_path)
    got = visual_meshes(m)
    assert [k for k, _, _ in got] == [0, 2]           # base link, forearm (link 1)
    y = yourdfpy.URDF.load(str(tmp_path / "arm.urdf"), load_meshes=False)
    q = np.array([[0.7, -0.4]])
    F = joint_frames(m, q)[0]
    y.update_cfg({"j1": 0.7, "j2": -0.4})
    k, V, _ = got[1]
    world = V @ F[k, :3, :3].T + F[k, :3, 3]
    X = y.get_transform("fore", "base")
    expect = (mesh.vertices + [0, 0, 0.02]) @ X[:3, :3].T + X[:3, 3]
    # (an STL stores each triangle's corners: compare the sets of points)
    dist = np.linalg.norm(world[:, None] - expect[None], axis=2)
    assert dist.min(axis=1).max() < 1e-6 and dist.min(axis=0).max() < 1e-6
    k0, V0, _ = got[0]
    world0 = V0 @ F[0, :3, :3].T + F[0, :3, 3]
    assert abs(np.abs(world0[:, 2]).max() - 0.025) < 1e-12       # the base cylinder at z=0


def test_missing_visual_mesh_warns_and_its_link_is_drawn_as_capsules(tmp_path):
    from coopsim.fileio.urdf_geometry import GeometryWarning
    m, _ = _arm_with_visuals(tmp_path)
    (tmp_path / "meshes" / "fore.stl").unlink()
    with pytest.warns(GeometryWarning, match="fore.stl"):
        got = visual_meshes(m)
    assert [k for k, _, _ in got] == [0]


def test_decimation_keeps_the_budget_and_the_shape():
    sphere = trimesh.creation.icosphere(subdivisions=5, radius=0.1)     # 20,480 faces
    V, F = decimate(sphere.vertices, sphere.faces, 2000)
    assert 500 < len(F) <= 2000
    assert F.min() >= 0 and F.max() < len(V)
    # every vertex kept near the sphere; the decimated surface still covers it
    r = np.linalg.norm(V, axis=1)
    assert np.abs(r - 0.1).max() < 0.01
    dirs = sphere.vertices / 0.1
    assert (dirs @ (V / r[:, None]).T).max(axis=1).min() > 0.98


def test_two_ur5_page_shares_meshes_and_stays_under_5_mb(tmp_path):
    m = _ur5()
    plan = _two_arm_plan(m)
    d = viewer_data(plan)
    assert len(d["mesh_sets"]) == 1                   # one copy for both arms
    assert [r["meshes"]["set"] for r in d["robots"]] == [0, 0]
    frames = d["robots"][0]["meshes"]["frames"]
    assert frames == [0, 1, 2, 3, 4, 5, 6]
    faces = sum(mm["n_faces"] for mm in d["mesh_sets"][0])
    assert 10_000 < faces <= 150_000
    full = visual_meshes(m)                           # 95,694 triangles: not decimated
    for mm, (k, V0, F0) in zip(d["mesh_sets"][0], full):
        V, F = _decode(mm)
        assert mm["frame"] == k and len(V) == mm["n_vertices"] and F.max() < len(V)
        # quantised to 1/65535 of the mesh's box: within half a step of the original
        assert np.abs(V - V0).max() <= 0.5 * max(mm["step"]) + 1e-12
        np.testing.assert_array_equal(F, F0)
    # the poses are the joint frames at the shown samples
    M = d["n_shown"]
    P = np.frombuffer(base64.b64decode(d["robots"][1]["meshes"]["poses"]), "<f4") \
        .reshape(M, len(frames), 3, 4)
    Fr = plan.robots[1].frames[d["sample_index"]]
    np.testing.assert_allclose(P, Fr[:, frames, :3, :4], atol=1e-4)
    html = write_viewer(plan, tmp_path / "viewer.html")
    size = html.stat().st_size
    assert size < 5_000_000, size
    # plan.json carries the meshes: coopsim view draws the same
    write_plan_json_file(plan, tmp_path / "plan.json")
    back = load_plan_json(tmp_path / "plan.json")
    d2 = viewer_data(back)
    assert len(d2["mesh_sets"]) == 1
    for a, b in zip(d["mesh_sets"][0], d2["mesh_sets"][0]):
        assert a["frame"] == b["frame"] and a["n_faces"] == b["n_faces"]
        np.testing.assert_allclose(_decode(a)[0], _decode(b)[0], atol=2e-5)
        np.testing.assert_array_equal(_decode(a)[1], _decode(b)[1])
    np.testing.assert_allclose(
        np.frombuffer(base64.b64decode(d2["robots"][0]["meshes"]["poses"]), "<f4"),
        np.frombuffer(base64.b64decode(d["robots"][0]["meshes"]["poses"]), "<f4"), atol=2e-4)


def test_page_budget_decimates_large_meshes():
    m = _ur5()
    keys, sets = robot_meshes([m, m], budget=20_000)
    assert keys == [0, 0] and len(sets) == 1
    assert sum(len(F) for _, _, F in sets[0]) <= 20_000
    full = visual_meshes(m)
    for (k, V, _), (k2, V2, _) in zip(sets[0], full):
        assert k == k2
        lo, hi = V2.min(axis=0), V2.max(axis=0)
        # inside the original's box (quadric decimation places merged vertices at the
        # quadric's optimum, which may stand a little outside: 1 % of the mesh's size)
        tol = 0.01 * float(np.max(hi - lo))
        assert np.all(V >= lo - tol) and np.all(V <= hi + tol)


def test_browser_draws_the_link_meshes(tmp_path):
    from test_viz_browser import _rgb, run_chromium
    m = _ur5()
    plan = _two_arm_plan(m, duration=2.0, rate=50.0)
    for r in plan.robots:
        r.status[:] = 0
    html = write_viewer(plan, tmp_path / "viewer.html")
    # the same page without meshes: capsules only
    d = viewer_data(plan)
    plain = tmp_path / "plain.html"
    text = html.read_text()
    plain.write_text(text.replace('"mesh_sets":[[', '"mesh_sets_off":[['))
    shots = [tmp_path / "mesh.png", tmp_path / "plain.png"]
    doms = run_chromium([(html.as_uri(), shots[0]), (plain.as_uri(), shots[1])])
    assert re.search(r'data-link-meshes="14"', doms[0]), "the 2 x 7 link meshes are not drawn"
    assert re.search(r'data-link-meshes="0"', doms[1])
    assert "data-error" not in doms[0]
    a, b = _rgb(shots[0]), _rgb(shots[1])
    # the meshes change the picture (they are not hidden behind the capsules)
    assert np.abs(a - b).max(axis=2).__gt__(0.1).sum() > 2000
    assert len(d["robots"]) == 2


def test_plan_json_stores_shared_meshes_once_and_checks_them(tmp_path):
    import json

    from coopsim.errors import InputError
    m, _ = _arm_with_visuals(tmp_path)
    plan = _two_arm_plan(m, duration=1.0, rate=20.0)
    write_plan_json_file(plan, tmp_path / "plan.json")
    d = json.loads((tmp_path / "plan.json").read_text())
    r0, r1 = d["workcell"]["robots"]
    assert [v["frame"] for v in r0["visual_meshes"]] == [0, 2]
    assert r1["visual_meshes_of"] == 0 and "visual_meshes" not in r1
    back = load_plan_json(tmp_path / "plan.json")
    a, b = (viewer_data(back)["robots"][i]["meshes"]["set"] for i in (0, 1))
    assert a == b == 0
    for bad, field in ((5, "visual_meshes_of"), (True, "visual_meshes_of")):
        r1["visual_meshes_of"] = bad
        (tmp_path / "bad.json").write_text(json.dumps(d))
        with pytest.raises(InputError, match=rf"robots\[1\]\.{field}"):
            load_plan_json(tmp_path / "bad.json")
    r1["visual_meshes_of"] = 0
    r0["visual_meshes"][0]["frame"] = 9
    (tmp_path / "bad.json").write_text(json.dumps(d))
    with pytest.raises(InputError, match=r"visual_meshes\[0\]\.frame"):
        load_plan_json(tmp_path / "bad.json")
    r0["visual_meshes"][0]["frame"] = 0
    r0["visual_meshes"][0]["faces"] = {"dtype": "<i4", "shape": [1, 3],
                                       "base64": "AAAAAAEAAAD/AAAA"}
    (tmp_path / "bad.json").write_text(json.dumps(d))
    with pytest.raises(InputError, match="faces must be indices"):
        load_plan_json(tmp_path / "bad.json")

"""Exports of a plan: trajectory.csv, plan.json, joints.npz agree with the Plan (in the
file's units), plan.json is strict JSON and round-trips, files are written all or nothing."""

import csv
import dataclasses
import io
import json
import os
from pathlib import Path

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

import coopsim
from coopsim.errors import InputError
from coopsim.fileio import export
from coopsim.fileio.export import (atomic_write, joints_npz, load_plan_json, plan_to_json,
                                   trajectory_csv, write_exports)
from coopsim.fileio.task_file import load_task_text
from coopsim.planning.assemble import plan_from_joint_motion
from coopsim.planning.plan import PHASES
from coopsim.planning.planner import plan_task
from coopsim.planning.report import build_report

EXAMPLES = Path(coopsim.__file__).resolve().parent / "examples"
CM = 0.01
DATA = Path(__file__).resolve().parents[1] / "data"


@pytest.fixture(scope="module")
def plan():
    """The paper's Example 1 at 20 samples/s (lengths in cm)."""
    text = (EXAMPLES / "paper_example1.yaml").read_text()
    assert "\nrate: 100" in text
    task = load_task_text(text.replace("\nrate: 100", "\nrate: 20"), "ex1.yaml", EXAMPLES)
    return plan_task(task)


def _strict_json(text):
    """plan.json parsed as strict JSON, its base64 arrays (version 2) decoded."""
    from coopsim.fileio.planjson import expand_arrays

    def bad(name):
        raise AssertionError(f"plan.json holds {name}, which is not JSON")
    return expand_arrays(json.loads(text, parse_constant=bad))


def _rows(plan):
    rows = list(csv.reader(io.StringIO(trajectory_csv(plan))))
    return rows[0], rows[1:]


def test_trajectory_columns_exactly(plan):
    header, _ = _rows(plan)
    expected = ["t", "phase", "object.x", "object.y", "object.z",
                "object.qx", "object.qy", "object.qz", "object.qw"]
    for robot in ("robot1", "robot2"):
        expected += [f"{robot}.q{k}" for k in range(1, 6)] + [f"{robot}.status"]
    assert header == expected


def test_trajectory_values_agree_with_plan(plan):
    header, rows = _rows(plan)
    assert len(rows) == plan.n_samples
    col = {name: k for k, name in enumerate(header)}
    num = np.array([[float(v) for k, v in enumerate(r) if k != col["phase"]] for r in rows])
    c = {name: (k if k < col["phase"] else k - 1) for name, k in col.items() if name != "phase"}
    np.testing.assert_allclose(num[:, c["t"]], plan.t, atol=1e-6)
    assert [r[col["phase"]] for r in rows] == [PHASES[k] for k in plan.phase]
    # object position in the file's length unit (cm)
    pos = num[:, [c["object.x"], c["object.y"], c["object.z"]]]
    np.testing.assert_allclose(pos * CM, plan.X_RP[:, :3, 3], rtol=1e-9, atol=1e-12)
    quat = num[:, [c["object.qx"], c["object.qy"], c["object.qz"], c["object.qw"]]]
    np.testing.assert_allclose(np.linalg.norm(quat, axis=1), 1.0, atol=1e-8)
    np.testing.assert_allclose(Rotation.from_quat(quat).as_matrix(), plan.X_RP[:, :3, :3],
                               atol=1e-8)
    for r in plan.robots:
        q = num[:, [c[f"{r.name}.q{k}"] for k in range(1, 6)]]
        np.testing.assert_allclose(q, r.q, rtol=1e-11, atol=1e-12)      # rad
        np.testing.assert_array_equal(num[:, c[f"{r.name}.status"]], r.status)
    # the plan really moves: the object is lifted 17 cm during cooperation
    assert pos[:, 2].max() - pos[0, 2] == pytest.approx(17.0, abs=1e-6)


def test_plan_json_is_strict_and_complete(plan):
    d = _strict_json(plan_to_json(plan))
    assert {"workcell", "units", "report", "t", "phase", "object", "robots"} <= d.keys()
    assert d["units"]["length"] == "cm" and d["units"]["angle"] == "rad"
    assert d["report"]["feasible"] is True
    wc = d["workcell"]
    assert [r["name"] for r in wc["robots"]] == ["robot1", "robot2"]
    # Table 3 (corrected) robot 1 base, in cm as the file wrote it
    np.testing.assert_allclose(wc["robots"][0]["X_RB"],
                               [[-1, 0, 0, 65.0], [0, -1, 0, 45.5], [0, 0, 1, 2.0],
                                [0, 0, 0, 1]], atol=1e-12)
    np.testing.assert_allclose(wc["robots"][0]["joints"][0]["d"], 26.04)   # Rhino d1, cm
    np.testing.assert_allclose(d["object"]["position"], plan.X_RP[:, :3, 3] / CM, atol=1e-9)
    for rd, r in zip(d["robots"], plan.robots):
        np.testing.assert_allclose(rd["q"], r.q, atol=0)
        assert rd["status"] == r.status.tolist()


def test_plan_json_without_speed_limits_is_still_strict_json():
    # a model without joint speed limits (the PUMA 560's taken away): the report holds inf,
    # written as null
    task = load_task_text("""
units: {length: m, angle: deg}
workcell:
  robots:
    - {name: p, model: puma560, base: identity, grasp: identity, home: [0, 0, 0, 0, 0, 0]}
  object: {shape: box, size: [0.1, 0.1, 0.1], mass: 1, pose: {position: [0.5, 0, 0.3]}}
phases:
  - cooperation: {vias: [{translate: [0, 0, 0.05], duration: 1}]}
""")
    rp = task.workcell.robots[0]
    inf = np.full(6, np.inf)
    task.workcell.robots[0] = dataclasses.replace(rp, model=dataclasses.replace(
        rp.model, qd_max=inf, qdd_max=inf, tau_max=inf))
    t = np.linspace(0.0, 1.0, 11)
    p = plan_from_joint_motion(task.workcell, t, [np.outer(t, np.full(6, 0.1))])
    p.report = build_report(p)
    assert p.report["robots"][0]["phases"]["home"]["peak_speed_limit"] == np.inf
    d = _strict_json(plan_to_json(p))
    assert d["report"]["robots"][0]["phases"]["home"]["peak_speed_limit"] is None
    for key in ("qd_max", "qdd_max", "tau_max"):
        assert all(j[key] is None for j in d["workcell"]["robots"][0]["joints"])


def test_load_plan_json_round_trip(plan, tmp_path):
    path = atomic_write(tmp_path / "plan.json", plan_to_json(plan))
    back = load_plan_json(path)
    np.testing.assert_allclose(back.t, plan.t, atol=0)
    np.testing.assert_array_equal(back.phase, plan.phase)
    np.testing.assert_allclose(back.X_RP, plan.X_RP, atol=1e-12)
    assert back.task_name == plan.task_name
    for rb, r, rp in zip(back.robots, plan.robots, plan.workcell.robots):
        assert rb.name == r.name
        np.testing.assert_array_equal(rb.q, r.q)
        np.testing.assert_array_equal(rb.status, r.status)
        # tool poses recomputed by forward kinematics from the stored DH data
        np.testing.assert_allclose(rb.X_BT, r.X_BT, atol=1e-12)
    for wb, wp in zip(back.workcell.robots, plan.workcell.robots):
        np.testing.assert_allclose(wb.X_RB, wp.X_RB, atol=1e-15)
        np.testing.assert_allclose(wb.X_PT, wp.X_PT, atol=1e-15)


def test_load_plan_json_rejects_other_files(tmp_path):
    p = tmp_path / "other.json"
    p.write_text('{"format": "something"}')
    with pytest.raises(InputError, match=r"not a coopsim plan") as ei:
        load_plan_json(p)
    assert ei.value.source == str(p)
    p.write_text("{not json")
    with pytest.raises(InputError, match="not valid JSON"):
        load_plan_json(p)


def test_joints_npz_has_per_robot_arrays(plan):
    with np.load(io.BytesIO(joints_npz(plan))) as z:
        np.testing.assert_array_equal(z["t"], plan.t)
        np.testing.assert_array_equal(z["X_RP"], plan.X_RP)
        assert list(z["phase_names"]) == list(PHASES)
        for r in plan.robots:
            np.testing.assert_array_equal(z[f"{r.name}.q"], r.q)
            np.testing.assert_array_equal(z[f"{r.name}.qd"], r.qd)
            np.testing.assert_array_equal(z[f"{r.name}.status"], r.status)
            assert z[f"{r.name}.X_BT"].shape == (plan.n_samples, 4, 4)


# --- all or nothing ------------------------------------------------------------------

def _listing(folder):
    return sorted(p.name for p in Path(folder).iterdir())


def test_write_exports_writes_every_file_with_normal_permissions(plan, tmp_path):
    files = write_exports(plan, tmp_path / "out")
    assert sorted(f.name for f in files) == ["joints.npz", "plan.json", "trajectory.csv"]
    assert _listing(tmp_path / "out") == ["joints.npz", "plan.json", "trajectory.csv"]
    assert (tmp_path / "out" / "trajectory.csv").read_text() == trajectory_csv(plan)
    mask = os.umask(0o022)
    os.umask(mask)
    for f in files:   # not the private 0600 of a temporary file
        assert f.stat().st_mode & 0o777 == 0o666 & ~mask


def test_extra_writer_sees_the_target_suffix(plan, tmp_path):
    from coopsim.viz.plots import plot_joints
    seen = []

    def writer(path):
        seen.append(Path(path).suffix)
        plot_joints(plan, path)     # matplotlib picks the format from the name
    write_exports(plan, tmp_path, {"joints.png": writer})
    assert seen == [".png"]
    assert (tmp_path / "joints.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert "joints.png" in _listing(tmp_path)


@pytest.mark.parametrize("fail", ["npz", "extra"])
def test_failure_midway_leaves_nothing_behind(plan, tmp_path, monkeypatch, fail):
    (tmp_path / "trajectory.csv").write_text("old content\n")
    if fail == "npz":
        def boom(plan):
            raise RuntimeError("disk on fire")
        monkeypatch.setattr(export, "npz_arrays", boom)
        extra = None
    else:
        def boom(path):
            Path(path).write_text("half a fi")        # a partly written file, then failure
            raise RuntimeError("disk on fire")
        extra = {"notes.txt": lambda p: Path(p).write_text("fine"), "bad.txt": boom}
    with pytest.raises(RuntimeError, match="disk on fire"):
        write_exports(plan, tmp_path, extra)
    assert _listing(tmp_path) == ["trajectory.csv"]          # no target, no temporary
    assert (tmp_path / "trajectory.csv").read_text() == "old content\n"


def test_atomic_write_text_and_bytes(tmp_path):
    atomic_write(tmp_path / "a.txt", "héllo")
    atomic_write(tmp_path / "b.bin", b"\x00\x01")
    assert (tmp_path / "a.txt").read_text(encoding="utf-8") == "héllo"
    assert (tmp_path / "b.bin").read_bytes() == b"\x00\x01"
    assert _listing(tmp_path) == ["a.txt", "b.bin"]


# --- units: plan.json in the file's unit (report SI), joints.npz SI --------------------

SLIDER_TASK = (DATA / "puma_slider_task.yaml").read_text(encoding="utf-8")


def slider_plan():
    """A PUMA 560 whose third joint is made prismatic (0 .. 0.5 m, 0.25 m/s), in a task
    whose length unit is cm; the slider moves 0.1 -> 0.3 m in 1 s."""
    import dataclasses
    task = load_task_text(SLIDER_TASK)
    rp = task.workcell.robots[0]
    m = rp.model
    types = list(m.joint_types)
    types[2] = "prismatic"
    q_min, q_max, qd_max = m.q_min.copy(), m.q_max.copy(), m.qd_max.copy()
    q_min[2], q_max[2], qd_max[2] = 0.0, 0.5, 0.25
    rp.model = dataclasses.replace(m, joint_types=tuple(types), q_min=q_min, q_max=q_max,
                                   qd_max=qd_max)
    rp.q_home = np.array([0.0, 0.0, 0.2, 0.0, 0.0, 0.0])
    rp.q_start = np.array([0.0, 0.0, 0.1, 0.0, 0.0, 0.0])
    t = np.linspace(0.0, 1.0, 11)
    q = np.zeros((11, 6))
    q[:, 2] = 0.1 + 0.2 * t
    p = plan_from_joint_motion(task.workcell, t, [q])
    p.report = build_report(p)
    return p


def test_plan_json_prismatic_joint_values_are_in_the_file_length_unit():
    p = slider_plan()
    d = _strict_json(plan_to_json(p))
    assert d["units"]["length"] == "cm"
    assert d["units"]["report"] == "SI: m, rad, s, kg, N, N m"
    rd, wr = d["robots"][0], d["workcell"]["robots"][0]
    j3 = wr["joints"][2]
    assert j3["type"] == "prismatic"
    assert (j3["q_min"], j3["q_max"]) == pytest.approx((0.0, 50.0))    # 0.5 m = 50 cm
    assert j3["qd_max"] == pytest.approx(0.25)             # the rate limits SI: 0.25 m/s
    assert wr["q_home"][2] == pytest.approx(20.0) and wr["q_start"][2] == pytest.approx(10.0)
    q3 = np.array(rd["q"])[:, 2]
    np.testing.assert_allclose(q3, 10.0 + 20.0 * p.t, rtol=1e-12)      # 0.1 + 0.2 t m
    np.testing.assert_allclose(np.array(rd["qd"])[5:8, 2], 20.0, rtol=1e-9)   # cm/s
    # revolute joints stay in rad
    np.testing.assert_allclose(wr["joints"][1]["q_max"], np.radians(225.0), rtol=1e-12)
    # the report is SI: the smallest limit margin of the home phase, 0.1 m of the slider
    home = d["report"]["robots"][0]["phases"]["home"]
    assert home["min_limit_margin"] == pytest.approx(0.1)
    assert home["min_limit_margin_joint"] == 2


def test_load_plan_json_round_trips_a_prismatic_joint(tmp_path):
    p = slider_plan()
    back = load_plan_json(atomic_write(tmp_path / "plan.json", plan_to_json(p)))
    m, mb = p.workcell.robots[0].model, back.workcell.robots[0].model
    np.testing.assert_allclose(mb.q_min, m.q_min, rtol=1e-12)
    np.testing.assert_allclose(mb.q_max, m.q_max, rtol=1e-12)
    np.testing.assert_allclose(mb.qd_max, m.qd_max, rtol=1e-12)
    np.testing.assert_allclose(back.workcell.robots[0].q_home, [0, 0, 0.2, 0, 0, 0],
                               rtol=1e-12)
    np.testing.assert_allclose(back.workcell.robots[0].q_start, [0, 0, 0.1, 0, 0, 0],
                               rtol=1e-12)
    np.testing.assert_allclose(back.robots[0].q, p.robots[0].q, rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(back.robots[0].X_BT, p.robots[0].X_BT, atol=1e-12)


def test_trajectory_csv_prismatic_joint_in_the_file_length_unit():
    p = slider_plan()
    header, rows = _rows(p)
    k = header.index("p.q3")
    np.testing.assert_allclose([float(r[k]) for r in rows], 10.0 + 20.0 * p.t, rtol=1e-11)


def test_joints_npz_says_it_is_si(plan):
    with np.load(io.BytesIO(joints_npz(plan))) as z:
        units = str(z["units"])
        assert z["units"].dtype.kind == "U" and z["units"].shape == ()
        np.testing.assert_array_equal(z["robot1.q"], plan.robots[0].q)    # rad, not deg
        np.testing.assert_array_equal(z["X_RP"], plan.X_RP)               # m, not cm
    assert units.startswith("SI: m, rad, s")


# --- trajectory.csv: the vectorised writer gives the text of the row-by-row one ---------

def _trajectory_csv_by_rows(plan):
    """The former row-by-row writer (revolute joints), the reference for the text."""
    L = plan.workcell.units.length_factor
    quat = export.quaternions_from_matrices(plan.X_RP[:, :3, :3])
    blocks = [plan.X_RP[:, :3, 3] / L, quat]
    for r in plan.robots:
        blocks += [r.q, r.status[:, None].astype(float)]
    data = np.hstack(blocks)
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(export.trajectory_columns(plan))
    names = np.array(PHASES)[plan.phase]
    nq = [r.q.shape[1] for r in plan.robots]
    for k in range(plan.n_samples):
        row = [f"{plan.t[k]:.6f}", names[k]]
        vals = data[k]
        row += [f"{v:.10g}" for v in vals[:7]]
        j = 7
        for n in nq:
            row += [f"{v:.12g}" for v in vals[j:j + n]] + [str(int(vals[j + n]))]
            j += n + 1
        w.writerow(row)
    return buf.getvalue()


def test_trajectory_csv_text_equals_the_row_by_row_writer(plan):
    status = plan.robots[0].status.copy()
    plan.robots[0].status[3] = 4 | 32          # some status bits, to see them written
    try:
        text = trajectory_csv(plan)
        assert text == _trajectory_csv_by_rows(plan)
        header, rows = _rows(plan)
        assert rows[3][header.index("robot1.status")] == "36"
    finally:
        plan.robots[0].status[:] = status


# --- the report holds summaries only ------------------------------------------------------

class _FakeInterference:
    """Stands for an interference result: summaries and per-sample arrays."""

    def __init__(self, N):
        self.N = N

    def to_dict(self):
        N = self.N
        return {"length_unit": "m", "clearance": 0.0, "margin": 0.0, "collision_free": True,
                "min_clearance": {"value": 0.01, "time": 0.5, "sample": 3,
                                  "pair": ["robot1.tool", "robot2.tool"]},
                "first_collision": None, "robot_names": ["p"], "link_names": [["a", "tool"]],
                "collision_samples": [0],
                "pair_names": [["p.a", "p.tool"]], "t": np.linspace(0, 1, N).tolist(),
                "min_distance": [0.1] * N, "pair": [0] * N, "per_robot_min": [[0.1] * N],
                "in_collision": [[False] * N], "collision_links": [[[False] * 7] * N]}


class _FakeDynamics:
    def __init__(self, N):
        self.N = N

    def to_dict(self):
        return {"object": {"peak_force": 1.0, "peak_moment": 0.1},
                "robots": [{"name": "p", "peak_grasp_force": 1.0, "torque_limit_samples": 0,
                            "joints": [{"joint": f"j{k}", "peak": 1.0} for k in range(6)]}],
                "tau": [np.zeros((self.N, 6)).tolist()]}


@pytest.mark.parametrize("N", [21, 1001])
def test_report_keeps_only_summaries_of_interference_and_dynamics(N):
    task = load_task_text(SLIDER_TASK)
    t = np.linspace(0.0, 1.0, N)
    p = plan_from_joint_motion(task.workcell, t, [np.zeros((N, 6))])
    p.interference, p.dynamics = _FakeInterference(N), _FakeDynamics(N)
    rep = build_report(p)
    assert set(rep["interference"]) == {"length_unit", "clearance", "margin",
                                        "collision_free", "min_clearance", "first_collision",
                                        "robot_names", "link_names", "collision_samples"}
    assert set(rep["dynamics"]) == {"object", "robots"}
    # the size of those blocks does not grow with the number of samples
    size = len(json.dumps(rep["interference"])) + len(json.dumps(rep["dynamics"]))
    assert size < 1500


def test_report_of_example1_is_small(plan):
    """Example 1 with interference and dynamics: the report is a few kB, with no
    per-sample list in its interference and dynamics blocks."""
    assert plan.interference is not None and plan.dynamics is not None
    d = _strict_json(plan_to_json(plan))
    assert len(json.dumps(d["report"])) < 20_000

    def longest_list(v):
        if isinstance(v, dict):
            return max((longest_list(x) for x in v.values()), default=0)
        if isinstance(v, list):
            return max([len(v)] + [longest_list(x) for x in v])
        return 0
    for key in ("interference", "dynamics"):
        assert longest_list(d["report"][key]) < plan.n_samples


# --- errors name the target, not the temporary ---------------------------------------

def test_unwritable_target_error_names_the_target(tmp_path):
    (tmp_path / "file").write_text("x")
    target = tmp_path / "file" / "v.html"          # its "folder" is a regular file
    with pytest.raises(OSError) as ei:
        atomic_write(target, "<html>")
    assert ei.value.filename == str(target)
    assert ".tmp" not in str(ei.value)
    assert _listing(tmp_path) == ["file"]


def test_plan_json_holds_no_folder_of_this_machine(tmp_path):
    """model_source and the workcell's source name files, never this machine's folders:
    a shipped model as coopsim/robots/models/<file>, a user's file by its name."""
    from coopsim.fileio.export import public_source
    from coopsim.fileio.task_file import load_task
    from coopsim.planning.planner import plan_task
    src = (EXAMPLES / "paper_example1.yaml").read_text().replace("rate: 100", "rate: 10")
    task_file = tmp_path / "deep" / "my_task.yaml"
    task_file.parent.mkdir()
    task_file.write_text(src)
    plan = plan_task(load_task(task_file), interference=False, dynamics=False)
    text = plan_to_json(plan)
    for folder in (str(tmp_path), str(Path.home()), str(Path(coopsim.__file__).parent)):
        assert folder not in text
    d = json.loads(text)
    assert d["workcell"]["source"] == "my_task.yaml"
    assert {r["model_source"] for r in d["workcell"]["robots"]} == \
        {"coopsim/robots/models/rhino_xr3.yaml"}
    assert public_source("") == ""
    assert public_source(str(tmp_path / "a" / "m.yaml")) == "m.yaml"


# --- plan.json version 2: compact arrays ---------------------------------------------

def test_plan_json_v2_is_compact_exact_for_positions_and_keeps_collision_links(tmp_path):
    """Version 2 stores arrays base64-encoded: at least 2.5x smaller than the list form
    (version 1); q, t and object poses exact (float64), rates float32 (relative 6e-8);
    the per-link collision data comes back for the viewer. Version 1 files still load."""
    import base64

    from coopsim.fileio.planjson import decode_array
    from coopsim.fileio.task_file import load_task
    from coopsim.planning.planner import plan_task
    task = load_task(EXAMPLES / "paper_example1.yaml")
    plan = plan_task(task)
    v2, v1 = plan_to_json(plan), plan_to_json(plan, version=1)
    assert len(v1) > 2.5 * len(v2)
    d = json.loads(v2)
    assert d["version"] == 3 and "tool_position" not in d["robots"][0]   # v2 arrays, SI limits
    q = d["robots"][0]["q"]
    assert q["dtype"] == "<f8" and q["shape"] == list(plan.robots[0].q.shape)
    raw = base64.b64decode(q["base64"])                 # independent decoding
    np.testing.assert_array_equal(np.frombuffer(raw, "<f8").reshape(q["shape"]),
                                  plan.robots[0].q)
    qd = decode_array(d["robots"][0]["qd"])
    np.testing.assert_allclose(qd, plan.robots[0].qd, rtol=1e-6, atol=1e-7)
    for version, text in ((2, v2), (1, v1)):
        back = load_plan_json(atomic_write(tmp_path / f"p{version}.json", text))
        np.testing.assert_array_equal(back.t, plan.t)
        for rb, r in zip(back.robots, plan.robots):
            np.testing.assert_array_equal(rb.q, r.q)
            np.testing.assert_array_equal(rb.status, r.status)
    back = load_plan_json(tmp_path / "p2.json")
    assert back.interference is not None
    for got, want in zip(back.interference.collision_links, plan.interference.collision_links):
        np.testing.assert_array_equal(got, want)


def test_collision_links_survive_for_the_viewer(tmp_path):
    """A plan with links in collision: coopsim view's data marks the same links as the
    plan's own viewer data (not whole robots)."""
    from coopsim.fileio.task_file import load_task
    from coopsim.planning.planner import plan_task
    from coopsim.viz import viewer_data
    src = (DATA / "puma_slider_task.yaml")
    plan = plan_task(load_task(src))
    assert any(np.any(c) for c in plan.interference.collision_links)
    back = load_plan_json(atomic_write(tmp_path / "plan.json", plan_to_json(plan)))
    a, b = viewer_data(plan), viewer_data(back)
    for ra, rb in zip(a["robots"], b["robots"]):
        assert ra["collision"] is not None and ra["collision"] == rb["collision"]
        assert any(ra["collision"]) and min(c for c in ra["collision"] if c) > 0


def test_trajectory_csv_in_many_blocks_equals_the_row_by_row_writer(plan, monkeypatch):
    """Blocks of 7 rows: the same text, and no quaternion sign flip between blocks."""
    from coopsim.fileio import csvblock
    monkeypatch.setattr(csvblock, "BLOCK_ROWS", 7)
    monkeypatch.setattr(csvblock.write_blocks, "__defaults__", (None, 7))
    text = trajectory_csv(plan)
    assert text == _trajectory_csv_by_rows(plan)
    rows = list(csv.reader(io.StringIO(text)))[1:]
    quat = np.array([r[5:9] for r in rows], dtype=float)
    assert np.all(np.einsum("ij,ij->i", quat[1:], quat[:-1]) > 0)


def test_large_npz_is_stored_uncompressed_and_reads_back(tmp_path, monkeypatch):
    import zipfile
    arrays = {"t": np.arange(5000.0), "q": np.random.default_rng(0).normal(size=(5000, 5))}
    monkeypatch.setattr(export, "NPZ_COMPRESS_MAX_BYTES", 10_000)
    export.write_npz(tmp_path / "big.npz", arrays)
    monkeypatch.setattr(export, "NPZ_COMPRESS_MAX_BYTES", 10_000_000)
    export.write_npz(tmp_path / "small.npz", arrays)
    kinds = {p: {i.compress_type for i in zipfile.ZipFile(tmp_path / p).infolist()}
             for p in ("big.npz", "small.npz")}
    assert kinds == {"big.npz": {zipfile.ZIP_STORED}, "small.npz": {zipfile.ZIP_DEFLATED}}
    for p in ("big.npz", "small.npz"):
        z = np.load(tmp_path / p)
        assert np.array_equal(z["q"], arrays["q"]) and np.array_equal(z["t"], arrays["t"])


def test_plan_json_arrays_written_in_blocks_equal_one_block(plan, monkeypatch):
    """plan.json's arrays are computed (scaled to the file's units, converted) and
    base64-encoded a block of rows at a time: with blocks of 7 rows (block ends that
    cut base64 groups of 3 bytes, and the quaternions' sign carried across blocks) the
    file is byte for byte the one written in a single block, and its arrays decode to
    the plan's values (independently scaled here)."""
    from coopsim.fileio import planjson
    from coopsim.spatial import matrices_from_quaternions

    one = plan_to_json(plan)
    monkeypatch.setattr(planjson, "ROW_BLOCK", 7)
    assert plan.n_samples > 7 * 20
    assert plan_to_json(plan) == one
    d = _strict_json(one)
    np.testing.assert_allclose(np.asarray(d["object"]["position"]) * CM, plan.X_RP[:, :3, 3],
                               rtol=1e-15, atol=1e-16)
    Q = np.asarray(d["object"]["quaternion_xyzw"])
    assert np.all(np.sum(Q[1:] * Q[:-1], axis=1) >= 0)          # no sign flip anywhere
    np.testing.assert_allclose(matrices_from_quaternions(Q), plan.X_RP[:, :3, :3], atol=1e-12)
    for rd, r in zip(d["robots"], plan.robots):
        np.testing.assert_array_equal(np.asarray(rd["q"]), r.q)        # Rhino: all revolute
        np.testing.assert_allclose(np.asarray(rd["qd"]), r.qd, rtol=1e-6, atol=1e-7)

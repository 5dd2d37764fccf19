"""ROS 2 exports: the rosbag2 read back with rosbags agrees with the plan (values, times,
joint names, topics); the hand-made CDR bytes equal rosbags' own serialiser; the YAML
parses into the message's fields; the controller CSV holds the plan's set points."""

import csv
import io
from pathlib import Path

import numpy as np
import pytest
import yaml

import coopsim
from coopsim.errors import InputError
from coopsim.fileio import ros
from coopsim.fileio.task_file import load_task_text
from coopsim.outputs import write_outputs
from coopsim.planning.planner import plan_task

rosbags = pytest.importorskip("rosbags")
from rosbags.rosbag2 import Reader  # noqa: E402
from rosbags.typesys import Stores, get_typestore  # noqa: E402

EXAMPLES = Path(coopsim.__file__).resolve().parent / "examples"
TS = get_typestore(Stores.ROS2_HUMBLE)


@pytest.fixture(scope="module")
def plan():
    """The paper's Example 1 at 20 samples/s, with dynamics (torques -> effort)."""
    text = (EXAMPLES / "paper_example1.yaml").read_text()
    task = load_task_text(text.replace("\nrate: 100", "\nrate: 20"), "ex1.yaml", EXAMPLES)
    return plan_task(task, interference=False)


@pytest.fixture(scope="module")
def written(plan, tmp_path_factory):
    out = tmp_path_factory.mktemp("ros")
    files = write_outputs(plan, out, outputs=["ros"])
    return out, files


def _message(arrs):
    """The same message built from rosbags' own classes."""
    Point = TS.types["trajectory_msgs/msg/JointTrajectoryPoint"]
    Duration = TS.types["builtin_interfaces/msg/Duration"]
    Header = TS.types["std_msgs/msg/Header"]
    Time = TS.types["builtin_interfaces/msg/Time"]
    JT = TS.types[ros.MSGTYPE]
    pts = [Point(positions=np.array(arrs["positions"][k], dtype=np.float64),
                 velocities=np.array(arrs["velocities"][k], dtype=np.float64),
                 accelerations=np.array(arrs["accelerations"][k], dtype=np.float64),
                 effort=np.array(arrs["effort"][k], dtype=np.float64),
                 time_from_start=Duration(sec=int(arrs["sec"][k]),
                                          nanosec=int(arrs["nanosec"][k])))
           for k in range(len(arrs["sec"]))]
    return JT(header=Header(stamp=Time(sec=0, nanosec=0), frame_id=""),
              joint_names=list(arrs["joint_names"]), points=pts)


def _arrays(N, n, ne, names, seed=0):
    rng = np.random.default_rng(seed)
    t = np.arange(N) * 0.013 + rng.uniform(0, 1e-3)
    sec, nsec = ros._duration(t)
    return {"joint_names": names, "positions": rng.normal(size=(N, n)),
            "velocities": rng.normal(size=(N, n)), "accelerations": rng.normal(size=(N, n)),
            "effort": rng.normal(size=(N, ne)), "sec": sec, "nanosec": nsec}


@pytest.mark.parametrize("N", [0, 1, 2, 3, 7])
@pytest.mark.parametrize("n,effort", [(1, True), (1, False), (5, True), (5, False),
                                      (6, False), (7, True)])
@pytest.mark.parametrize("names", [("a",), ("joint_1x",), ("waist", "shoulder", "ab")])
def test_cdr_bytes_equal_rosbags_serialiser(N, n, effort, names):
    jn = [f"{names[k % len(names)]}{k}" for k in range(n)]
    arrs = _arrays(N, n, n if effort else 0, jn, seed=N * 31 + n)
    ours = ros.joint_trajectory_cdr(arrs)
    theirs = bytes(TS.serialize_cdr(_message(arrs), ros.MSGTYPE))
    assert ours == theirs


def test_cdr_of_many_points_in_several_blocks_deserialises(monkeypatch):
    monkeypatch.setattr(ros, "BLOCK", 3)          # blocks of 48 points: several
    arrs = _arrays(301, 5, 0, [f"j{k}" for k in range(5)], seed=4)
    msg = TS.deserialize_cdr(ros.joint_trajectory_cdr(arrs), ros.MSGTYPE)
    assert len(msg.points) == 301
    assert np.array_equal(np.array([p.positions for p in msg.points]), arrs["positions"])
    assert np.array_equal(np.array([p.time_from_start.nanosec for p in msg.points]),
                          arrs["nanosec"])
    assert all(len(p.effort) == 0 for p in msg.points)


def test_duration_splits_seconds_and_nanoseconds():
    sec, nsec = ros._duration([0.0, 0.5, 1.0, 2.999999999, 12.25])
    assert sec.tolist() == [0, 0, 1, 2, 12]
    assert nsec.tolist() == [0, 500_000_000, 0, 999_999_999, 250_000_000]


def test_ros_names_are_valid_and_unique():
    assert ros.ros_names(["robot1", "robot 1", "robot_1", "2nd", "arm/left"]) == [
        "robot1", "robot_1", "robot_1_2", "r2nd", "arm_left"]


def test_bag_read_back_agrees_with_the_plan(plan, written):
    out, files = written
    bag = out / "ros" / "bag"
    assert sorted(p.name for p in bag.iterdir()) == sorted(ros.BAG_FILES)
    got = {}
    with Reader(bag) as reader:
        topics = {c.topic: c.msgtype for c in reader.connections}
        assert topics == {f"/{r.name}/joint_trajectory": ros.MSGTYPE for r in plan.robots}
        for conn, stamp, raw in reader.messages():
            got[conn.topic] = TS.deserialize_cdr(raw, conn.msgtype)
    for r, rp in zip(plan.robots, plan.workcell.robots):
        msg = got[f"/{r.name}/joint_trajectory"]
        assert list(msg.joint_names) == list(rp.model.joint_names)
        assert len(msg.points) == plan.n_samples
        P = np.array([p.positions for p in msg.points])
        V = np.array([p.velocities for p in msg.points])
        A = np.array([p.accelerations for p in msg.points])
        E = np.array([p.effort for p in msg.points])
        assert np.array_equal(P, r.q) and np.array_equal(V, r.qd)
        assert np.array_equal(A, r.qdd) and np.array_equal(E, r.tau)
        t = np.array([p.time_from_start.sec + p.time_from_start.nanosec * 1e-9
                      for p in msg.points])
        assert np.allclose(t, plan.t - plan.t[0], rtol=0, atol=1e-9)
        assert msg.header.stamp.sec == 0 and msg.header.frame_id == ""


def test_yaml_parses_into_the_message_and_matches(plan, written):
    out, _ = written
    for r, rp in zip(plan.robots, plan.workcell.robots):
        text = (out / "ros" / f"{r.name}_joint_trajectory.yaml").read_text()
        d = yaml.safe_load(text)
        assert set(d) == {"header", "joint_names", "points"}
        assert d["header"] == {"stamp": {"sec": 0, "nanosec": 0}, "frame_id": ""}
        assert d["joint_names"] == list(rp.model.joint_names)
        assert len(d["points"]) == plan.n_samples
        assert set(d["points"][0]) == {"positions", "velocities", "accelerations", "effort",
                                       "time_from_start"}
        for key, ref in (("positions", r.q), ("velocities", r.qd),
                         ("accelerations", r.qdd), ("effort", r.tau)):
            got = np.array([p[key] for p in d["points"]], dtype=float)
            assert np.allclose(got, ref, rtol=1e-11, atol=1e-300), key
        tfs = [p["time_from_start"] for p in d["points"]]
        t = np.array([x["sec"] + x["nanosec"] * 1e-9 for x in tfs])
        assert np.allclose(t, plan.t - plan.t[0], rtol=0, atol=1e-9)
        assert all(isinstance(x["sec"], int) and 0 <= x["nanosec"] < 10**9 for x in tfs)
        # what ros2 topic pub does with it: fill the message's fields from the mapping
        JT = TS.types[ros.MSGTYPE]
        Point = TS.types["trajectory_msgs/msg/JointTrajectoryPoint"]
        assert set(d) <= set(JT.__dataclass_fields__)
        assert set(d["points"][0]) <= set(Point.__dataclass_fields__)


def test_yaml_writes_nan_as_a_yaml_float(plan):
    import dataclasses
    r = plan.robots[0]
    q = r.q.copy()
    q[1, 2] = np.nan
    p2 = dataclasses.replace(plan, robots=[dataclasses.replace(r, q=q)] + plan.robots[1:])
    buf = io.StringIO()
    ros.write_joint_trajectory_yaml(p2, 0, buf)
    d = yaml.safe_load(buf.getvalue())
    assert np.isnan(d["points"][1]["positions"][2])
    assert d["points"][1]["positions"][1] == pytest.approx(q[1, 1], rel=1e-11)


def test_controller_csv_holds_the_plan(plan, written):
    out, _ = written
    for r, rp in zip(plan.robots, plan.workcell.robots):
        rows = list(csv.reader((out / "ros" / f"{r.name}_joints.csv").open()))
        n = rp.model.n
        names = list(rp.model.joint_names)
        assert rows[0] == (["t"] + [f"{j}.position" for j in names]
                           + [f"{j}.velocity" for j in names]
                           + [f"{j}.acceleration" for j in names]
                           + [f"{j}.effort" for j in names])
        tab = np.array(rows[1:], dtype=float)
        assert tab.shape == (plan.n_samples, 1 + 4 * n)
        assert np.allclose(tab[:, 0], plan.t - plan.t[0], atol=1e-9)
        for k, ref in enumerate((r.q, r.qd, r.qdd, r.tau)):
            assert np.allclose(tab[:, 1 + k * n:1 + (k + 1) * n], ref, rtol=1e-11,
                               atol=1e-300)


def test_ros_files_are_listed_and_nothing_else_is_left(plan, written):
    out, files = written
    rel = sorted(p.relative_to(out).as_posix() for p in files)
    expected = sorted([f"ros/bag/{f}" for f in ros.BAG_FILES]
                      + [f"ros/{r.name}_joint_trajectory.yaml" for r in plan.robots]
                      + [f"ros/{r.name}_joints.csv" for r in plan.robots])
    assert rel == expected
    left = sorted(p.relative_to(out).as_posix() for p in out.rglob("*"))
    assert left == sorted(expected + ["ros", "ros/bag"])


def test_writing_twice_replaces_the_bag(plan, tmp_path):
    write_outputs(plan, tmp_path, outputs=["ros"])
    write_outputs(plan, tmp_path, outputs=["ros"])
    with Reader(tmp_path / "ros" / "bag") as reader:
        assert reader.message_count == len(plan.robots)


def test_without_rosbags_the_error_says_how_to_install(monkeypatch, plan, tmp_path):
    import builtins

    real = builtins.__import__

    def fake(name, *a, **kw):
        if name.startswith("rosbags"):
            raise ImportError("no rosbags")
        return real(name, *a, **kw)
    monkeypatch.setattr(builtins, "__import__", fake)
    with pytest.raises(InputError, match=r"coopsim\[ros\]"):
        write_outputs(plan, tmp_path / "o", outputs=["csv", "ros"])
    assert not (tmp_path / "o").exists() or not any((tmp_path / "o").iterdir())


def test_a_killed_writers_bag_folder_is_removed(plan, tmp_path):
    import subprocess
    import sys
    dead = subprocess.run([sys.executable, "-c", "import os; print(os.getpid())"],
                          capture_output=True, text=True).stdout.strip()
    stale = tmp_path / "ros" / f".bag.{dead}.abc123" / "bag"
    stale.mkdir(parents=True)
    (stale / "bag.db3").write_bytes(b"half")
    mine = tmp_path / "ros" / f".bag.{__import__('os').getpid()}.keep"
    mine.mkdir()
    write_outputs(plan, tmp_path, outputs=["ros"])
    assert not stale.parent.exists() and mine.exists()

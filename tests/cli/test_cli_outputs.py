"""``coopsim run --outputs ros``, ``--rate-out`` and ``--rate`` through the command."""

import contextlib
import csv
import io

import numpy as np
import pytest

from coopsim.cli.main import EXIT_BAD_INPUT, EXIT_OK, main


def run_cli(args):
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            rc = main(args)
        except SystemExit as exc:
            rc = exc.code
    return rc, out.getvalue(), err.getvalue()


FAST = ["--no-interference", "--no-dynamics"]


def _times(path):
    with open(path, newline="") as fh:
        return np.array([float(r[0]) for r in list(csv.reader(fh))[1:]])


def test_run_writes_the_ros_folder_at_the_output_rate(tmp_path):
    pytest.importorskip("rosbags")
    from rosbags.rosbag2 import Reader
    from rosbags.typesys import Stores, get_typestore
    rc, out, err = run_cli(["run", "paper_example1", "-o", str(tmp_path), "--rate", "20",
                            "--outputs", "csv,ros", "--rate-out", "50", *FAST])
    assert rc == EXIT_OK and "error" not in err and "warning" not in err, err
    assert "ros/bag/metadata.yaml" in out and "ros/robot1_joint_trajectory.yaml" in out
    t = _times(tmp_path / "trajectory.csv")
    assert np.allclose(np.diff(t[:-1]), 0.02, atol=2e-6)       # 50 Hz, not the plan's 20
    ts = get_typestore(Stores.ROS2_HUMBLE)
    with Reader(tmp_path / "ros" / "bag") as reader:
        msgs = {c.topic: ts.deserialize_cdr(raw, c.msgtype)
                for c, _, raw in reader.messages()}
    assert set(msgs) == {"/robot1/joint_trajectory", "/robot2/joint_trajectory"}
    m = msgs["/robot1/joint_trajectory"]
    assert len(m.points) == len(t)
    tfs = np.array([p.time_from_start.sec + 1e-9 * p.time_from_start.nanosec
                    for p in m.points])
    assert np.allclose(tfs, t - t[0], atol=2e-6)
    from coopsim.robots import load_model
    assert list(m.joint_names) == list(load_model("rhino_xr3").joint_names)
    ctl = _times(tmp_path / "ros" / "robot1_joints.csv")
    assert np.allclose(ctl, t - t[0], atol=2e-6)


def test_rate_overrides_the_task_files_rate(tmp_path):
    rc, _, err = run_cli(["run", "paper_example1", "-o", str(tmp_path), "--rate", "10",
                          "--outputs", "csv", *FAST])
    assert rc == EXIT_OK, err
    t = _times(tmp_path / "trajectory.csv")
    assert np.allclose(np.diff(t), 0.1, atol=2e-6)


@pytest.mark.parametrize("flag,value", [("--rate-out", "0"), ("--rate-out", "nan"),
                                        ("--rate", "1e6"), ("--rate", "x")])
def test_bad_rates_are_one_line_usage_errors(flag, value, tmp_path):
    rc, _, err = run_cli(["run", "paper_example1", "-o", str(tmp_path), flag, value])
    assert rc == EXIT_BAD_INPUT
    assert len(err.splitlines()) == 1 and f"argument {flag}" in err


def test_ros_without_rosbags_fails_before_planning(tmp_path, monkeypatch):
    from coopsim.errors import InputError
    from coopsim.fileio import ros
    import coopsim.planning.planner as planner

    def missing():
        raise InputError("the ROS exports need the rosbags library: pip install "
                         "'coopsim[ros]'", "outputs")
    monkeypatch.setattr(ros, "_rosbags", missing)
    monkeypatch.setattr(planner, "plan_task", lambda *a, **k: pytest.fail("planned"))
    out = tmp_path / "out"
    rc, _, err = run_cli(["run", "paper_example1", "-o", str(out), "--outputs", "ros", "-q"])
    assert rc == EXIT_BAD_INPUT and "coopsim[ros]" in err and len(err.splitlines()) == 1
    assert not out.exists()


def test_too_many_resampled_samples_fail_before_planning(tmp_path, monkeypatch):
    import coopsim.planning.planner as planner
    monkeypatch.setattr(planner, "plan_task", lambda *a, **k: pytest.fail("planned"))
    out = tmp_path / "out"
    rc, _, err = run_cli(["run", "paper_example1", "-o", str(out), "--rate-out", "100000",
                          "-q"])
    assert rc == EXIT_BAD_INPUT and len(err.splitlines()) == 1
    assert "--rate-out" in err and "more than the limit" in err
    assert not out.exists()


def test_too_many_resampled_samples_after_planning_is_bad_input(tmp_path):
    from coopsim.errors import InputError
    from coopsim.planning.resample import resample_times
    with pytest.raises(InputError, match="--rate-out"):
        resample_times(np.array([0.0, 20.0]), 100_000.0)


def test_disk_estimate_counts_the_output_rate():
    from coopsim.outputs import estimate_output_bytes
    base = estimate_output_bytes(1_000_000, 10)
    assert estimate_output_bytes(1_000_000, 10, n_out=1_000_000) == base
    more = estimate_output_bytes(1_000_000, 10, n_out=10_000_000)
    # csv, npz, drives grow tenfold, plan.json does not
    assert 7 * base < more < 8 * base


def test_a_yaml_too_long_for_one_argument_is_noted(tmp_path):
    pytest.importorskip("rosbags")
    rc, _, err = run_cli(["run", "paper_example1", "-o", str(tmp_path / "a"), "--outputs",
                          "ros", "--no-interference", "--no-dynamics"])
    assert rc == EXIT_OK
    assert "longer than one command-line argument" in err and "--rate-out" in err
    # at 2 points per second the YAML fits: no note
    rc, _, err = run_cli(["run", "paper_example1", "-o", str(tmp_path / "b"), "--outputs",
                          "ros", "--rate-out", "2", "--no-interference", "--no-dynamics"])
    assert rc == EXIT_OK and "command-line argument" not in err
    assert (tmp_path / "b" / "ros" / "robot1_joint_trajectory.yaml").stat().st_size < 131072


def test_run_warns_once_and_flags_the_status_when_resampling_overshoots(tmp_path):
    from pathlib import Path
    task = Path(__file__).resolve().parents[1] / "data" / "two_ur5e_bang_bang.yaml"
    out = tmp_path / "out"
    rc, _, err = run_cli(["run", str(task), "-o", str(out), "--outputs", "csv",
                          "--rate-out", "1000", "--no-interference", "--no-dynamics"])
    assert rc == EXIT_OK, err
    warn = [line for line in err.splitlines() if "warning: resampled" in line]
    assert len(warn) == 1, err
    assert "acceleration" in warn[0] and "% of its limit at t =" in warn[0]
    # a warning that matters: also with -q, as the only line
    rc, stdout, err_q = run_cli(["run", str(task), "-o", str(tmp_path / "q"), "--outputs",
                                 "csv", "--rate-out", "1000", "--no-interference",
                                 "--no-dynamics", "-q"])
    assert rc == EXIT_OK and stdout == ""
    assert err_q.splitlines() == ["coopsim: warning: " + warn[0].split("warning: ", 1)[1]]
    with open(out / "trajectory.csv", newline="") as fh:
        rows = list(csv.reader(fh))
    col = rows[0].index("left.status")
    status = np.array([int(float(r[col])) for r in rows[1:]])
    assert np.any(status & 256)             # JOINT_ACCEL_LIMIT in the resampled status


def _home_duration_zero(tmp_path):
    """Example 1 with a home phase of duration 0: loads, then fails in planning (the arm
    is not at home), an input error."""
    from coopsim.fileio.examples import EXAMPLES_DIR

    text = (EXAMPLES_DIR / "paper_example1.yaml").read_text()
    assert text.count("- home: {duration: 2.0}") == 1
    p = tmp_path / "home0.yaml"
    p.write_text(text.replace("- home: {duration: 2.0}", "- home: {duration: 0}"))
    return p


def test_an_input_error_found_in_planning_leaves_no_output_folder(tmp_path):
    task = _home_duration_zero(tmp_path)
    out = tmp_path / "new" / "out"
    rc, _, err = run_cli(["run", str(task), "-o", str(out), *FAST])
    assert rc == EXIT_BAD_INPUT
    assert "home.duration" in err and len(err.strip().splitlines()[-1]) > 0
    assert not (tmp_path / "new").exists()          # neither the folder nor its parent


def test_an_input_error_in_planning_keeps_an_existing_folder_and_its_files(tmp_path):
    task = _home_duration_zero(tmp_path)
    out = tmp_path / "out"
    out.mkdir()
    (out / "keep.txt").write_text("mine")
    rc, _, _ = run_cli(["run", str(task), "-o", str(out), *FAST])
    assert rc == EXIT_BAD_INPUT
    assert sorted(p.name for p in out.iterdir()) == ["keep.txt"]
    empty = tmp_path / "empty"
    empty.mkdir()
    rc, _, _ = run_cli(["run", str(task), "-o", str(empty), *FAST])
    assert rc == EXIT_BAD_INPUT and empty.is_dir()    # not this run's: left as it was

"""The report's standard output closed early (``| head -1``, quitting ``less``) or
failing (``> /dev/full``), and output folders that a file stands in the way of."""

import contextlib
import io
import re
import os
import subprocess
import sys
from pathlib import Path

import pytest

from coopsim.cli.main import EXIT_BAD_INPUT, EXIT_INFEASIBLE, EXIT_OK, main

#: paper_example1 at 10 samples/s plans feasible in about a second; with a required
#: clearance of 50 cm between every pair of bodies it is infeasible.
FEASIBLE, INFEASIBLE = ["--rate", "10"], ["--rate", "10", "--clearance", "50"]


def run_closed_pipe(args, read_first_line=False):
    """The command as a subprocess whose standard output is a pipe that nobody reads:
    its read end is closed before the command writes (every write to it fails with
    EPIPE, deterministically), or after the first line was read."""
    cmd = [sys.executable, "-m", "coopsim.cli.main", *args]
    if read_first_line:
        proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
        first = proc.stdout.readline()
        proc.stdout.close()
        err = proc.stderr.read().decode()
        return proc.wait(timeout=120), first.decode(), err
    r, w = os.pipe()
    os.close(r)
    try:
        res = subprocess.run(cmd, stdout=w, stderr=subprocess.PIPE, timeout=120)
    finally:
        os.close(w)
    return res.returncode, "", res.stderr.decode()


def only_progress(err: str) -> bool:
    """stderr holds progress lines only (``HH:MM:SS coopsim: ...``): no error, no
    warning (``-q`` would print nothing, not even the report)."""
    return all(re.match(r"^\d\d:\d\d:\d\d coopsim: (?!warning)", ln)
               for ln in err.splitlines())


@pytest.mark.parametrize("rate, status", [(FEASIBLE, EXIT_OK),
                                          (INFEASIBLE, EXIT_INFEASIBLE)])
def test_run_into_a_closed_pipe_writes_the_files_and_exits_with_the_plans_status(
        tmp_path, rate, status):
    out = tmp_path / "out"
    rc, _, err = run_closed_pipe(["run", "paper_example1", *rate, "-o", str(out),
                                  "--outputs", "npz,csv"])
    assert rc == status, err
    assert only_progress(err), err
    assert sorted(p.name for p in out.iterdir()) == ["joints.npz", "trajectory.csv"]
    assert (out / "trajectory.csv").stat().st_size > 0


def test_run_piped_into_head_keeps_the_files(tmp_path):
    out = tmp_path / "out"
    rc, first, err = run_closed_pipe(["run", "paper_example1", *FEASIBLE, "-o",
                                      str(out), "--outputs", "npz,csv"],
                                     read_first_line=True)
    assert rc == EXIT_OK, err
    assert first.startswith("Paper example 1")
    assert "Traceback" not in err and "error" not in err, err
    assert sorted(p.name for p in out.iterdir()) == ["joints.npz", "trajectory.csv"]


@pytest.mark.parametrize("rate, status", [(FEASIBLE, EXIT_OK),
                                          (INFEASIBLE, EXIT_INFEASIBLE)])
def test_check_into_a_closed_pipe_exits_with_the_plans_status(rate, status):
    rc, _, err = run_closed_pipe(["check", "paper_example1", *rate, "--no-dynamics"])
    assert rc == status and only_progress(err), err


@pytest.mark.skipif(not os.path.exists("/dev/full"), reason="no /dev/full")
def test_a_full_standard_output_is_named(tmp_path):
    with open("/dev/full", "w") as full:
        res = subprocess.run([sys.executable, "-m", "coopsim.cli.main", "run",
                              "paper_example1", *FEASIBLE, "-o", str(tmp_path / "x"),
                              "--outputs", "csv", "--no-interference", "--no-dynamics"],
                             stdout=full, stderr=subprocess.PIPE, timeout=120)
    err = res.stderr.decode()
    assert res.returncode == EXIT_BAD_INPUT, err
    assert [ln for ln in err.splitlines() if not only_progress(ln)] == [
        "coopsim: error: the standard output (the report): No space left on device"]


def run_cli(args):
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        rc = main(args)
    return rc, out.getvalue(), err.getvalue()


@pytest.fixture
def no_planning(monkeypatch):
    """Planning fails the test: the checks below must come before it."""
    import coopsim.pipeline

    def plan_task(*a, **kw):
        raise AssertionError("planned although the output folder cannot be written")
    monkeypatch.setattr(coopsim.pipeline, "plan_task", plan_task)


def test_an_output_folder_that_is_a_file_is_refused_before_planning(tmp_path, no_planning):
    f = tmp_path / "afile"
    f.write_text("mine")
    rc, out, err = run_cli(["run", "-q", "paper_example1", "-o", str(f)])
    assert rc == EXIT_BAD_INPUT
    assert err.splitlines() == [f"coopsim: error: {f}: the output folder is a file"]
    assert f.read_text() == "mine" and out == ""
    rc, _, err = run_cli(["run", "-q", "paper_example1", "-o", str(f / "sub")])
    assert rc == EXIT_BAD_INPUT
    assert err.splitlines() == [f"coopsim: error: {f}: a file is in the way of the output "
                                f"folder {f / 'sub'}"]


@pytest.mark.parametrize("where", [Path("ros"), Path("ros") / "bag"])
def test_a_file_where_the_ros_folders_go_is_refused_before_planning(tmp_path, no_planning,
                                                                     where):
    pytest.importorskip("rosbags")
    f = tmp_path / where
    f.parent.mkdir(parents=True, exist_ok=True)
    f.write_text("mine")
    rc, _, err = run_cli(["run", "-q", "paper_example1", "-o", str(tmp_path),
                          "--outputs", "csv,ros"])
    assert rc == EXIT_BAD_INPUT
    assert err.splitlines() == [f"coopsim: error: {f}: a file is in the way of a folder "
                                "the outputs are written into"]
    assert f.read_text() == "mine" and not (tmp_path / "trajectory.csv").exists()


def test_a_fractional_rate_is_printed_as_given():
    rc, out, err = run_cli(["check", "paper_example1", "--rate", "12.5",
                            "--no-interference", "--no-dynamics"])
    assert rc == EXIT_OK, err
    assert " at 12.5 Hz" in " ".join(out.split())

"""``-q``: nothing on stdout or stderr but errors and the warnings that matter, with the
exit status unchanged (0 feasible, 1 infeasible, 2 bad input); and a closed standard
error (the progress display's pipe) that ends nothing."""

import contextlib
import io
import os
import subprocess
import sys
import warnings

import pytest
from rich.console import Console

from coopsim.cli.main import (EXIT_BAD_INPUT, EXIT_INFEASIBLE, EXIT_OK, _matters, main)
from coopsim.cli.progress import StageProgress
from coopsim.fileio.urdf_geometry import GeometryWarning

#: paper_example1 at 10 samples/s plans feasible; with 50 cm clearance it is infeasible.
FEASIBLE, INFEASIBLE = ["--rate", "10"], ["--rate", "10", "--clearance", "50"]


def run_cli(args):
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        rc = main(args)
    return rc, out.getvalue(), err.getvalue()


@pytest.mark.parametrize("rate, status", [(FEASIBLE, EXIT_OK),
                                          (INFEASIBLE, EXIT_INFEASIBLE)])
def test_run_quiet_prints_nothing_and_keeps_the_status(tmp_path, rate, status):
    out = tmp_path / "out"
    rc, stdout, stderr = run_cli(["run", "-q", "paper_example1", *rate, "-o", str(out),
                                  "--outputs", "csv,json", "--samples-only"])
    assert (rc, stdout, stderr) == (status, "", "")
    assert sorted(p.name for p in out.iterdir()) == ["plan.json", "trajectory.csv"]
    # without -q the same run prints its report and where the files went
    rc2, stdout2, _ = run_cli(["run", "paper_example1", *rate, "-o", str(tmp_path / "b"),
                               "--outputs", "csv", "--samples-only"])
    assert rc2 == status and "Wrote 1 files" in stdout2 and len(stdout2.splitlines()) > 10


def test_check_quiet_prints_nothing():
    rc, stdout, stderr = run_cli(["check", "-q", "paper_example1", *INFEASIBLE,
                                  "--no-dynamics", "--samples-only"])
    assert (rc, stdout, stderr) == (EXIT_INFEASIBLE, "", "")


def test_quiet_bad_input_is_one_error_line(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: x\nrate: -3\n")
    rc, stdout, stderr = run_cli(["run", "-q", str(bad), "-o", str(tmp_path / "o")])
    assert rc == EXIT_BAD_INPUT and stdout == ""
    assert len(stderr.splitlines()) == 1 and stderr.startswith("coopsim: error: ")
    assert "bad.yaml" in stderr


def test_only_coopsims_own_warnings_matter():
    from coopsim.fileio.frames import FrameWarning
    assert _matters(GeometryWarning) and _matters(FrameWarning)
    assert not _matters(RuntimeWarning) and not _matters(UserWarning)
    assert not _matters(DeprecationWarning)


@pytest.fixture
def warning_stage(monkeypatch):
    """The planner warns twice: a missing mesh (matters) and a numpy edge case (not)."""
    import coopsim.pipeline
    real = coopsim.pipeline.plan_task

    def plan_task(*a, **kw):
        warnings.warn("robot.urdf:12: link 'base': mesh base.dae not found", GeometryWarning)
        warnings.warn("invalid value encountered in divide", RuntimeWarning)
        return real(*a, **kw)
    monkeypatch.setattr(coopsim.pipeline, "plan_task", plan_task)


def test_quiet_keeps_the_warnings_that_matter(warning_stage):
    rc, stdout, stderr = run_cli(["check", "-q", "paper_example1", *FEASIBLE,
                                  "--no-interference", "--no-dynamics"])
    assert rc == EXIT_OK and stdout == ""
    assert stderr.splitlines() == ["coopsim: warning: robot.urdf:12: link 'base': mesh "
                                   "base.dae not found"]
    rc, stdout, stderr = run_cli(["check", "paper_example1", *FEASIBLE,
                                  "--no-interference", "--no-dynamics"])
    warned = [ln for ln in stderr.splitlines() if "warning:" in ln]
    assert len(warned) == 2 and "invalid value" in warned[1]      # both without -q


def test_a_warning_of_the_exports_prints_with_quiet():
    buf = io.StringIO()
    sp = StageProgress(Console(file=buf, width=200), "quiet")
    sp.note("a note")
    sp.info("a detail")
    sp.warn("robot1.q2 at 137% of its max_accel at 3.2 s")
    sp.close()
    assert buf.getvalue() == "coopsim: warning: robot1.q2 at 137% of its max_accel at 3.2 s\n"


def _run_with_closed(stream, args):
    """The command as a subprocess whose ``stream`` ("stdout", "stderr" or "both") is a
    pipe whose read end is closed before the command writes: every write fails with
    EPIPE. The other stream is captured."""
    cmd = [sys.executable, "-m", "coopsim.cli.main", *args]
    r, w = os.pipe()
    os.close(r)
    kw = {"stdout": subprocess.PIPE, "stderr": subprocess.PIPE}
    for name in (("stdout", "stderr") if stream == "both" else (stream,)):
        kw[name] = w
    try:
        res = subprocess.run(cmd, timeout=300, **kw)
    finally:
        os.close(w)
    return (res.returncode, (res.stdout or b"").decode(), (res.stderr or b"").decode())


@pytest.mark.parametrize("rate, status", [(FEASIBLE, EXIT_OK),
                                          (INFEASIBLE, EXIT_INFEASIBLE)])
def test_a_closed_standard_error_ends_nothing(tmp_path, rate, status):
    out = tmp_path / "out"
    rc, stdout, _ = _run_with_closed("stderr", ["run", "paper_example1", *rate, "-v",
                                                "-o", str(out), "--outputs", "npz,csv"])
    assert rc == status
    assert "Traceback" not in stdout and "Paper example 1" in stdout
    assert "Wrote 2 files" in stdout
    assert sorted(p.name for p in out.iterdir()) == ["joints.npz", "trajectory.csv"]


def test_both_streams_closed_end_with_the_plans_status(tmp_path):
    out = tmp_path / "out"
    rc, _, _ = _run_with_closed("both", ["run", "paper_example1", *INFEASIBLE, "-o",
                                         str(out), "--outputs", "csv"])
    assert rc == EXIT_INFEASIBLE
    assert (out / "trajectory.csv").stat().st_size > 0


def test_a_closed_standard_error_keeps_the_bad_input_status(tmp_path):
    rc, stdout, _ = _run_with_closed("stderr", ["check", str(tmp_path / "missing.yaml")])
    assert rc == EXIT_BAD_INPUT and stdout == ""

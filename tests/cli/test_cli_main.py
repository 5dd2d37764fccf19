"""The ``coopsim`` command: exit status 0 / 1 / 2, one-line errors, the files of ``run``,
``view``, ``info``, ``demo``; in-process for speed, and as a real subprocess."""

import contextlib
import re
import csv
import io
import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml

import coopsim
from coopsim.cli.main import EXIT_BAD_INPUT, EXIT_INFEASIBLE, EXIT_OK, main
from coopsim.fileio.export import load_plan_json
from coopsim.fileio.task_file import load_task
from coopsim.planning.planner import plan_task

DATA = Path(__file__).resolve().parent.parent / "data"
EXAMPLES = Path(coopsim.__file__).resolve().parent / "examples"
BASE_TASK = (DATA / "two_rhinos.yaml").read_text()
BAD_CASES = yaml.safe_load((DATA / "bad_tasks.yaml").read_text())
RUN_FILES = ["drives.csv", "joints.npz", "joints.png", "object.png", "plan.json",
             "trajectory.csv", "viewer.html"]
CM = 0.01


def run_cli(args):
    """``main(args)`` in-process; return (exit status, stdout, stderr)."""
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            rc = main(args)
        except SystemExit as exc:       # argparse: --version, usage errors
            rc = exc.code
    return rc, out.getvalue(), err.getvalue()


def only_progress(err: str) -> bool:
    """stderr holds progress lines only (``HH:MM:SS coopsim: ...``): no error, no
    warning (``-q`` would print nothing, not even the report)."""
    return all(re.match(r"^\d\d:\d\d:\d\d coopsim: (?!warning)", ln)
               for ln in err.splitlines())


def assert_one_line_error(err: str, *parts: str):
    assert "Traceback" not in err
    lines = err.splitlines()
    assert len(lines) == 1, err
    assert lines[0].startswith("coopsim: error: ")
    for part in parts:
        assert part in lines[0]


def first_nonzero_status_time(trajectory_csv: Path) -> float:
    with open(trajectory_csv, newline="") as fh:
        rows = list(csv.reader(fh))
    status_cols = [k for k, name in enumerate(rows[0]) if name.endswith(".status")]
    return next(float(r[0]) for r in rows[1:] if any(int(r[k]) for k in status_cols))


# --- runs of the shipped examples, each planned once ---------------------------------

@pytest.fixture(scope="module")
def shipped_runs(tmp_path_factory):
    runs = {}
    for name in ("paper_example1", "paper_example2"):
        out = tmp_path_factory.mktemp(name)
        rc, stdout, stderr = run_cli(["run", str(EXAMPLES / f"{name}.yaml"), "-o", str(out)])
        runs[name] = {"rc": rc, "out": out, "stdout": stdout, "stderr": stderr}
    return runs


@pytest.mark.parametrize("name", ["paper_example1", "paper_example2"])
def test_run_shipped_example_is_feasible_and_writes_every_file(shipped_runs, name):
    r = shipped_runs[name]
    assert r["rc"] == EXIT_OK, r["stdout"][-2000:] + r["stderr"]
    assert only_progress(r["stderr"]), r["stderr"]
    assert sorted(p.name for p in r["out"].iterdir()) == RUN_FILES     # and no temporaries
    assert "Feasible" in r["stdout"]
    assert f"Wrote {len(RUN_FILES)} files to {r['out']}" in r["stdout"]
    for png in ("joints.png", "object.png"):
        assert (r["out"] / png).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    html = (r["out"] / "viewer.html").read_text(encoding="utf-8")
    assert html.lstrip().lower().startswith("<!doctype html")


def test_check_three_robots_is_feasible():
    rc, out, err = run_cli(["check", str(EXAMPLES / "three_robots.yaml")])
    assert rc == EXIT_OK and only_progress(err), err
    assert "Feasible" in out


def test_run_trajectory_csv_agrees_with_python_api(shipped_runs):
    out = shipped_runs["paper_example1"]["out"]
    plan = plan_task(load_task(EXAMPLES / "paper_example1.yaml"))
    with open(out / "trajectory.csv", newline="") as fh:
        rows = list(csv.reader(fh))
    header, body = rows[0], rows[1:]
    assert header == (["t", "phase", "object.x", "object.y", "object.z", "object.qx",
                       "object.qy", "object.qz", "object.qw"]
                      + [f"robot1.q{k}" for k in range(1, 6)] + ["robot1.status"]
                      + [f"robot2.q{k}" for k in range(1, 6)] + ["robot2.status"])
    assert len(body) == plan.n_samples
    col = {name: k for k, name in enumerate(header)}

    def column(name):
        return np.array([float(r[col[name]]) for r in body])

    np.testing.assert_allclose(column("t"), plan.t, atol=1e-6)
    for axis, k in (("x", 0), ("y", 1), ("z", 2)):         # cm in the file
        np.testing.assert_allclose(column(f"object.{axis}") * CM, plan.X_RP[:, k, 3],
                                   rtol=1e-9, atol=1e-12)
    quat = np.stack([column(f"object.q{a}") for a in "xyzw"], axis=1)
    np.testing.assert_allclose(np.linalg.norm(quat, axis=1), 1.0, atol=1e-8)
    for r in plan.robots:
        q = np.stack([column(f"{r.name}.q{k}") for k in range(1, 6)], axis=1)
        np.testing.assert_allclose(q, r.q, rtol=1e-11, atol=1e-12)
        np.testing.assert_array_equal(column(f"{r.name}.status"), 0)


def test_run_plan_json_joints_npz_and_view(shipped_runs, tmp_path):
    out = shipped_runs["paper_example2"]["out"]
    text = (out / "plan.json").read_text()

    def no_constants(name):
        raise AssertionError(f"plan.json holds {name}")
    d = json.loads(text, parse_constant=no_constants)
    assert {"workcell", "units", "report"} <= d.keys()
    assert d["units"]["length"] == "cm"
    assert d["report"]["feasible"] is True and d["report"]["violations"] == []
    with np.load(out / "joints.npz") as z:
        npz = {k: z[k] for k in z.files}
    assert {"robot1.q", "robot2.q", "robot1.status", "robot2.status", "t"} <= npz.keys()
    back = load_plan_json(out / "plan.json")
    for r in back.robots:
        np.testing.assert_array_equal(r.q, npz[f"{r.name}.q"])
    np.testing.assert_array_equal(back.t, npz["t"])
    rc, stdout, err = run_cli(["view", str(out / "plan.json"), "-o", str(tmp_path / "v.html")])
    assert (rc, err) == (EXIT_OK, "")
    assert (tmp_path / "v.html").read_text(encoding="utf-8").lower().lstrip().startswith(
        "<!doctype html")


def test_run_drives_csv_has_one_row_per_sample(shipped_runs):
    out = shipped_runs["paper_example1"]["out"]
    with open(out / "drives.csv", newline="") as fh:
        rows = list(csv.reader(fh))
    with open(out / "trajectory.csv", newline="") as fh:
        n = sum(1 for _ in fh) - 1
    assert rows[0][0] == "t"
    assert any(c.startswith("robot1.") and c.endswith(".counts") for c in rows[0])
    assert len(rows) - 1 == n


# --- infeasible: exit 1, files still written -------------------------------------------

def infeasible_task(tmp_path) -> Path:
    """A valid task whose first via point lifts the bar 60 cm: out of the arms' reach."""
    old = "translate: [0, 14, 17]"
    assert BASE_TASK.count(old) == 1
    p = tmp_path / "too_high.yaml"
    p.write_text(BASE_TASK.replace(old, "translate: [0, 14, 60]"))
    return p


def test_run_infeasible_exits_1_reports_first_violation_and_writes_files(tmp_path):
    task = infeasible_task(tmp_path)
    out = tmp_path / "out"
    rc, stdout, err = run_cli(["run", str(task), "-o", str(out), "--no-view"])
    assert rc == EXIT_INFEASIBLE, stdout[-2000:] + err
    assert only_progress(err), err
    assert sorted(p.name for p in out.iterdir()) == [f for f in RUN_FILES
                                                     if f != "viewer.html"]
    assert "Infeasible" in stdout
    # the first violation: the first sample with any status bit set, read from the CSV
    t_first = first_nonzero_status_time(out / "trajectory.csv")
    report = json.loads((out / "plan.json").read_text())["report"]
    assert report["feasible"] is False
    first = report["violations"][0]
    assert first["first_time"] == pytest.approx(t_first, abs=1e-6)
    assert first["first_phase"] == "cooperation"
    row = next(line for line in stdout.splitlines()
               if first["robot"] in line and first["status"] in line)
    assert f"{t_first:.3f}" in row


# --- bad input: exit 2, one line --------------------------------------------------------

@pytest.mark.parametrize("case", BAD_CASES, ids=[c["id"] for c in BAD_CASES])
def test_check_bad_task_exits_2_with_one_line(case, tmp_path):
    assert BASE_TASK.count(case["old"]) == 1
    p = tmp_path / "bad.yaml"
    p.write_text(BASE_TASK.replace(case["old"], case["new"]))
    rc, out, err = run_cli(["check", str(p), "-q"])
    assert rc == EXIT_BAD_INPUT
    assert out == ""
    parts = [str(p), case["message"]] + ([case["field"]] if case["field"] else [])
    assert_one_line_error(err, *parts)
    # file:line, then the field: "coopsim: error: bad.yaml:12: workcell.robots[0].base: ..."
    text = BASE_TASK.replace(case["old"], case["new"])
    lines = text.splitlines()
    start = 0 if case.get("after") is None else next(
        i for i, s in enumerate(lines) if case["after"] in s) + 1
    line = next(i for i in range(start, len(lines)) if case["line"] in lines[i]) + 1
    where = f"coopsim: error: {p}:{line}: " + (f"{case['field']}: " if case["field"] else "")
    assert err.startswith(where), err


def test_the_bad_input_catalogue_has_at_least_100_classes_with_a_field():
    ids = [c["id"] for c in BAD_CASES]
    assert len(set(ids)) == len(ids)
    assert len({(c["field"], c["message"]) for c in BAD_CASES if c["field"]}) >= 100


@pytest.mark.parametrize("what", ["missing", "directory"])
def test_check_unreadable_file_exits_2(tmp_path, what):
    p = tmp_path / "nope.yaml" if what == "missing" else tmp_path
    rc, out, err = run_cli(["check", str(p)])
    assert rc == EXIT_BAD_INPUT
    assert_one_line_error(err, str(p), "file not found" if what == "missing" else
                          "is a directory")


def test_run_bad_task_writes_nothing(tmp_path):
    p = tmp_path / "bad.yaml"
    p.write_text(BASE_TASK.replace("model: rhino_xr3", "model: rhino_xr9", 1))
    rc, _, err = run_cli(["run", str(p), "-o", str(tmp_path / "out"), "-q"])
    assert rc == EXIT_BAD_INPUT
    assert_one_line_error(err, "workcell.robots[0].model", "rhino_xr9")
    assert not (tmp_path / "out").exists()


def test_as_a_subprocess_bad_input_exits_2_without_traceback(tmp_path):
    p = tmp_path / "bad.yaml"
    p.write_text(BASE_TASK.replace("mass: 0.5", "mass: -0.5"))
    res = subprocess.run([sys.executable, "-m", "coopsim.cli.main", "check", str(p)],
                         capture_output=True, text=True, timeout=120)
    assert res.returncode == 2
    assert res.stdout == ""
    assert_one_line_error(res.stderr, f"{p}:", "workcell.object.mass",
                          "mass must be positive")


def test_as_a_subprocess_infeasible_exits_1(tmp_path):
    res = subprocess.run([sys.executable, "-m", "coopsim.cli.main", "check",
                          str(infeasible_task(tmp_path)), "--no-dynamics"],
                         capture_output=True, text=True, timeout=120)
    assert res.returncode == 1, res.stderr
    assert only_progress(res.stderr), res.stderr
    assert "Infeasible" in res.stdout


# --- info, demo, version, usage ------------------------------------------------------------

@pytest.mark.parametrize("model, values", [
    ("rhino_xr3", ["26.04", "22.86", "0.95", "16.83", "-90"]),     # cm and degrees
    ("puma560", ["0.4318", "0.15005", "0.0203", "-90"]),            # m and degrees
])
def test_info_prints_the_dh_table_in_file_units(model, values):
    rc, out, err = run_cli(["info", model])
    assert (rc, err) == (EXIT_OK, "")
    assert "Denavit-Hartenberg" in out
    for v in values:
        assert v in out


def test_info_unknown_model_exits_2():
    rc, out, err = run_cli(["info", "nonexistent"])
    assert rc == EXIT_BAD_INPUT
    assert_one_line_error(err, "unknown model 'nonexistent'")


def test_demo_writes_the_files(tmp_path):
    rc, out, err = run_cli(["demo", "-o", str(tmp_path / "demo"), "-q"])
    assert (rc, err) == (EXIT_OK, "")
    assert sorted(p.name for p in (tmp_path / "demo").iterdir()) == RUN_FILES


def test_version():
    rc, out, err = run_cli(["--version"])
    assert rc == 0
    from coopsim._native import kind
    assert out.strip() == f"coopsim {coopsim.__version__} ({kind()} kernels)"
    assert kind() in ("compiled", "numpy")


@pytest.mark.parametrize("args", [["frobnicate"], [], ["run"], ["check", "a.yaml", "--bogus"]])
def test_usage_error_exits_2(args):
    rc, out, err = run_cli(args)
    assert rc == EXIT_BAD_INPUT
    assert "Traceback" not in err
    assert err.splitlines()[-1].startswith("coopsim: error: ")


# --- all or nothing --------------------------------------------------------------------

@pytest.fixture(scope="module")
def low_rate_plan():
    return plan_task(load_task(DATA / "two_rhinos.yaml"))


def test_write_outputs_failure_midway_leaves_no_file(low_rate_plan, tmp_path, monkeypatch):
    import coopsim.viz.plots as plots

    def boom(plan, path):
        Path(path).write_bytes(b"\x89PNG half")
        raise RuntimeError("renderer crashed")
    monkeypatch.setattr(plots, "plot_object", boom)
    (tmp_path / "plan.json").write_text("{}")
    with pytest.raises(RuntimeError, match="renderer crashed"):
        coopsim.write_outputs(low_rate_plan, tmp_path, view=False)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["plan.json"]
    assert (tmp_path / "plan.json").read_text() == "{}"


def test_write_outputs_writes_what_the_readme_table_lists(low_rate_plan, tmp_path):
    files = coopsim.write_outputs(low_rate_plan, tmp_path / "out")
    assert sorted(f.name for f in files) == RUN_FILES
    assert sorted(p.name for p in (tmp_path / "out").iterdir()) == RUN_FILES
    readme = (Path(__file__).resolve().parents[2] / "README.md").read_text()
    table = [line for line in readme.splitlines() if line.startswith("| `")]
    for name in RUN_FILES:
        assert any(f"`{name}`" in line for line in table), name
    files = coopsim.write_outputs(low_rate_plan, tmp_path / "few", view=False, plots=False,
                                  drives=False)
    assert sorted(f.name for f in files) == ["joints.npz", "plan.json", "trajectory.csv"]


# --- the output folder: default, checked before planning ----------------------------------

def test_run_default_output_folder_is_in_the_current_folder(tmp_path, monkeypatch):
    task = tmp_path / "tasks" / "lift.yaml"
    task.parent.mkdir()
    task.write_text(BASE_TASK)
    work = tmp_path / "work"
    work.mkdir()
    monkeypatch.chdir(work)
    rc, out, err = run_cli(["run", str(task), "-q", "--no-view", "--no-interference"])
    assert (rc, err) == (EXIT_OK, "")
    assert (work / "lift-out" / "plan.json").exists()
    assert sorted(p.name for p in task.parent.iterdir()) == ["lift.yaml"]   # nothing there


def test_run_help_names_the_default_output_folder():
    rc, out, _ = run_cli(["run", "--help"])
    assert rc == 0
    assert "./<file stem>-out" in out


@pytest.mark.parametrize("where", ["under_a_file", "sys"])
def test_run_unwritable_output_folder_fails_before_planning(tmp_path, monkeypatch, where):
    import coopsim.planning.planner as planner

    def no_planning(*a, **k):
        raise AssertionError("planned before checking the output folder")
    monkeypatch.setattr(planner, "plan_task", no_planning)
    if where == "sys":
        if not Path("/sys/kernel").is_dir():
            pytest.skip("no /sys")
        out = Path("/sys/coopsim-out")
    else:
        (tmp_path / "file").write_text("x")
        out = tmp_path / "file" / "out"
    rc, stdout, err = run_cli(["run", str(DATA / "two_rhinos.yaml"), "-o", str(out), "-q"])
    assert rc == EXIT_BAD_INPUT
    assert stdout == ""
    assert_one_line_error(err, str(out))


def test_view_unwritable_target_names_the_target(shipped_runs, tmp_path):
    plan_json = shipped_runs["paper_example1"]["out"] / "plan.json"
    (tmp_path / "file").write_text("x")
    target = tmp_path / "file" / "v.html"
    rc, out, err = run_cli(["view", str(plan_json), "-o", str(target)])
    assert rc == EXIT_BAD_INPUT
    assert_one_line_error(err, f"{target}: ")
    assert ".tmp" not in err and ".v.html." not in err


@pytest.mark.parametrize("option", ["--clearance", "--margin"])
@pytest.mark.parametrize("value", ["-1", "-0.5", "nan", "abc"])
def test_negative_clearance_or_margin_exits_2(option, value):
    rc, out, err = run_cli(["check", str(DATA / "two_rhinos.yaml"), f"{option}={value}", "-q"])
    assert rc == EXIT_BAD_INPUT
    assert out == ""
    assert f"argument {option}" in err.splitlines()[-1]


def test_check_says_whether_the_motion_between_samples_was_checked():
    task = str(EXAMPLES / "paper_example2.yaml")
    rc, out, _ = run_cli(["check", task, "--no-dynamics"])
    assert rc == EXIT_OK and "no collision, also between samples" in out
    rc, out, _ = run_cli(["check", task, "--no-dynamics", "--samples-only"])
    assert rc == EXIT_OK and "no collision at the samples (not checked between)" in out


def _huge_pages_after_command(env_value):
    """numpy's huge-page setting in a fresh interpreter that runs the command
    (``coopsim info rhino_xr3``), with ``NUMPY_MADVISE_HUGEPAGE`` set to ``env_value``
    (None: unset); numpy is imported by the command, after it starts."""
    import os
    import subprocess
    import sys
    probe = ("import atexit, sys\n"
             "sys.argv = ['coopsim', 'info', 'rhino_xr3']\n"
             "import coopsim.cli.main as m\n"
             "assert 'numpy' not in sys.modules\n"
             "def show():\n"
             "    import numpy\n"
             "    sys.stderr.write('HUGE=%s\\n' % numpy._core.multiarray._get_madvise_hugepage())\n"
             "atexit.register(show)\n"
             "sys.exit(m.main())\n")
    env = dict(os.environ)
    env.pop("NUMPY_MADVISE_HUGEPAGE", None)
    if env_value is not None:
        env["NUMPY_MADVISE_HUGEPAGE"] = env_value
    res = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True,
                         env=env, timeout=300)
    assert res.returncode == 0, res.stderr
    return [ln for ln in res.stderr.splitlines() if ln.startswith("HUGE=")][-1]


def test_the_command_asks_numpy_for_no_huge_pages_unless_the_user_chose():
    import numpy
    if not hasattr(numpy._core.multiarray, "_get_madvise_hugepage"):
        pytest.skip("this numpy has no huge-page setting")
    assert _huge_pages_after_command(None) == "HUGE=False"
    assert _huge_pages_after_command("0") == "HUGE=False"
    import platform
    if platform.system() == "Linux":                   # numpy honours it on Linux only
        assert _huge_pages_after_command("1") == "HUGE=True"

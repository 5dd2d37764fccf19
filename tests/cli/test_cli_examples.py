"""The shipped examples from any folder: ``coopsim examples`` lists and copies them, and
``run`` / ``check`` take an example's name; the repository holds them once."""

import contextlib
import hashlib
import io
import re
import os
import subprocess
from pathlib import Path

import pytest

import coopsim
from coopsim.cli.main import EXIT_BAD_INPUT, EXIT_OK, main
from coopsim.fileio.examples import example_file, example_files

ROOT = Path(__file__).resolve().parents[2]
PKG_EXAMPLES = Path(coopsim.__file__).resolve().parent / "examples"
NAMES = sorted(p.stem for p in PKG_EXAMPLES.glob("*.yaml"))
PAPER = {"paper_example1", "paper_example2", "three_robots"}     # at least these


def run_cli(args):
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            rc = main(args)
        except SystemExit as exc:
            rc = exc.code
    return rc, out.getvalue(), err.getvalue()


def only_progress(err: str) -> bool:
    """stderr holds progress lines only (``HH:MM:SS coopsim: ...``): no error, no
    warning (``-q`` would print nothing, not even the report)."""
    return all(re.match(r"^\d\d:\d\d:\d\d coopsim: (?!warning)", ln)
               for ln in err.splitlines())


def test_examples_lists_every_shipped_file_with_its_summary():
    rc, out, err = run_cli(["examples"])
    assert (rc, err) == (EXIT_OK, "")
    shipped = NAMES
    assert PAPER <= set(shipped)
    for name in shipped:
        assert f"{name}.yaml" in out
    # the summary is the file's first comment paragraph
    first = (PKG_EXAMPLES / "three_robots.yaml").read_text().splitlines()[0].lstrip("# ")
    assert first.split(":")[0] in out


def test_examples_copy_copies_byte_for_byte_and_refuses_to_overwrite(tmp_path):
    dest = tmp_path / "new" / "ex"
    rc, out, err = run_cli(["examples", "--copy", str(dest)])
    assert (rc, err) == (EXIT_OK, "")
    assert sorted(p.name for p in dest.glob("*.yaml")) == [f"{n}.yaml" for n in NAMES]
    for sub in (p for p in PKG_EXAMPLES.iterdir() if p.is_dir() and p.name != "__pycache__"):
        for f in sub.iterdir():                   # meshes the examples refer to
            if f.name == "__pycache__":           # an installed package's bytecode
                continue
            assert (dest / sub.name / f.name).read_bytes() == f.read_bytes()
    # no bytecode copied, whether or not the installed package has any
    assert not list(dest.rglob("__pycache__")) and not list(dest.rglob("*.pyc"))
    for p in PKG_EXAMPLES.glob("*.yaml"):
        assert (dest / p.name).read_bytes() == p.read_bytes()
    (dest / "three_robots.yaml").write_text("# mine\n")
    rc, out, err = run_cli(["examples", "--copy", str(dest)])
    assert rc == EXIT_BAD_INPUT
    assert len(err.splitlines()) == 1 and "already there" in err and "--force" in err
    assert (dest / "three_robots.yaml").read_text() == "# mine\n"     # nothing copied
    rc, _, err = run_cli(["examples", "--copy", str(dest), "--force"])
    assert (rc, err) == (EXIT_OK, "")
    assert (dest / "three_robots.yaml").read_bytes() == \
        (PKG_EXAMPLES / "three_robots.yaml").read_bytes()


@pytest.mark.parametrize("arg", ["paper_example2", "paper_example2.yaml"])
def test_check_takes_a_shipped_examples_name_from_any_folder(tmp_path, monkeypatch, arg):
    monkeypatch.chdir(tmp_path)
    rc, out, err = run_cli(["check", arg])
    assert rc == EXIT_OK and only_progress(err), err
    assert "Feasible" in out


def test_a_local_file_wins_over_the_shipped_example(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    Path("paper_example1.yaml").write_text("name: [unclosed\n")
    rc, out, err = run_cli(["check", "paper_example1.yaml", "-q"])
    assert rc == EXIT_BAD_INPUT
    assert err.startswith("coopsim: error: paper_example1.yaml")


def test_an_unknown_name_is_not_found_and_the_error_lists_the_examples(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    rc, out, err = run_cli(["check", "paper_example9", "-q"])
    assert rc == EXIT_BAD_INPUT
    assert len(err.splitlines()) == 1 and "file not found" in err
    for name in NAMES:
        assert name in err
    # a path with folders is never taken for an example
    rc, _, err = run_cli(["check", "elsewhere/paper_example1.yaml", "-q"])
    assert rc == EXIT_BAD_INPUT and "file not found" in err


def test_run_by_name_writes_into_the_current_folder(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    rc, out, err = run_cli(["run", "three_robots", "-q", "--no-view"])
    assert (rc, err) == (EXIT_OK, ""), err
    assert (tmp_path / "three_robots-out" / "trajectory.csv").is_file()


def test_example_file_api_and_its_error():
    assert example_file("paper_example1") == PKG_EXAMPLES / "paper_example1.yaml"
    assert example_file("three_robots.yaml") == PKG_EXAMPLES / "three_robots.yaml"
    assert [p.stem for p in example_files()] == NAMES
    with pytest.raises(coopsim.InputError, match="no shipped example 'nope'.*paper_example1"):
        example_file("nope")
    with pytest.raises(coopsim.InputError):
        example_file("../robots/models/puma560")


def test_the_repository_holds_each_example_once():
    """examples/ is a link to the package's folder (the installed copy), not a second copy
    of the files: no tracked file outside src/coopsim/examples has an example's bytes."""
    link = ROOT / "examples"
    assert link.is_symlink()
    assert link.resolve() == PKG_EXAMPLES.resolve()
    try:
        tracked = subprocess.run(["git", "-C", str(ROOT), "ls-files", "-s"], check=True,
                                 capture_output=True, text=True).stdout.splitlines()
    except (OSError, subprocess.CalledProcessError):
        pytest.skip("not a git checkout")
    modes = {line.split("\t")[1]: line.split()[0] for line in tracked}
    assert modes["examples"] == "120000"              # git stores the link, not the files
    digests = {hashlib.sha256(p.read_bytes()).hexdigest(): p for p in PKG_EXAMPLES.glob("*.yaml")}
    for path in modes:
        f = ROOT / path
        if path.startswith("src/coopsim/examples/") or not f.is_file() or f.is_symlink():
            continue
        if f.suffix in (".yaml", ".yml"):
            assert hashlib.sha256(f.read_bytes()).hexdigest() not in digests, path


def test_the_examples_name_resolution_never_leaves_the_examples_folder(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    from coopsim.fileio.examples import resolve_task_file
    for arg in ("../paper_example1", ".hidden", "", os.sep + "paper_example1.yaml"):
        assert resolve_task_file(arg) == arg


# --- checks before planning: nothing planned, no folder left behind -----------------

def _no_planning(monkeypatch):
    import coopsim.planning.planner as planner

    def fail(*a, **k):
        raise AssertionError("planned although a check before planning had to fail")
    monkeypatch.setattr(planner, "plan_task", fail)


def test_mp4_without_ffmpeg_fails_before_planning_and_creates_no_folder(tmp_path,
                                                                       monkeypatch):
    from coopsim.viz import _ffmpeg

    def missing():
        raise coopsim.InputError("writing .mp4 needs ffmpeg: none here", "mp4")
    monkeypatch.setattr(_ffmpeg, "ffmpeg_exe", missing)
    _no_planning(monkeypatch)
    out = tmp_path / "out"
    rc, stdout, err = run_cli(["run", "paper_example1", "-o", str(out), "--mp4", "-q"])
    assert rc == EXIT_BAD_INPUT
    assert len(err.splitlines()) == 1 and "needs ffmpeg" in err
    assert "Feasible" not in stdout
    assert not out.exists()


def test_too_little_disk_space_fails_before_planning(tmp_path, monkeypatch):
    import shutil as _shutil

    import coopsim.outputs as outputs
    real = _shutil.disk_usage
    monkeypatch.setattr(outputs.shutil, "disk_usage",
                        lambda p: real(p)._replace(free=1000))
    _no_planning(monkeypatch)
    out = tmp_path / "deep" / "out"
    rc, stdout, err = run_cli(["run", "paper_example1", "-o", str(out), "-q"])
    assert rc == EXIT_BAD_INPUT
    assert len(err.splitlines()) == 1 and "not enough disk space" in err and str(out) in err
    assert not (tmp_path / "deep").exists()


def test_disk_estimate_grows_with_the_plan_and_covers_what_is_written(tmp_path):
    from coopsim.outputs import estimate_output_bytes
    from coopsim.planning.planner import plan_task
    rc, _, err = run_cli(["run", "paper_example1", "-o", str(tmp_path), "-q"])
    assert rc == EXIT_OK, err
    written = sum(p.stat().st_size for p in tmp_path.iterdir())
    plan = plan_task(coopsim.load_task(example_file("paper_example1")), interference=False,
                     dynamics=False)
    est = estimate_output_bytes(plan.n_samples, 10)
    assert written <= est <= 20 * written + 10_000_000
    assert estimate_output_bytes(2 * plan.n_samples, 10) > est


# --- --outputs: what coopsim run writes ----------------------------------------------

def test_outputs_selects_exactly_the_files_named(tmp_path):
    rc, out, err = run_cli(["run", "paper_example1", "-o", str(tmp_path),
                            "--outputs", "csv,json"])
    assert rc == EXIT_OK and only_progress(err), err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["plan.json", "trajectory.csv"]
    assert "Wrote 2 files" in out


def test_outputs_default_plus_flags_and_no_view():
    from coopsim.cli.main import _parser, selected_outputs
    from coopsim.outputs import DEFAULT_OUTPUTS
    p = _parser()
    assert selected_outputs(p.parse_args(["run", "x.yaml"])) == list(DEFAULT_OUTPUTS)
    a = p.parse_args(["run", "x.yaml", "--outputs", "default,npz", "--gif", "--no-view"])
    assert selected_outputs(a) == [k for k in DEFAULT_OUTPUTS if k != "view"] + ["gif"]
    assert {"mp4", "ros"} <= set(selected_outputs(p.parse_args(["run", "x.yaml",
                                                                "--outputs", "all"])))


@pytest.mark.parametrize("bad", ["csv,pdf", ",", "VIEWER"])
def test_unknown_outputs_are_a_one_line_usage_error(bad):
    rc, out, err = run_cli(["run", "paper_example1", "--outputs", bad])
    assert rc == EXIT_BAD_INPUT
    assert err.splitlines()[-1].startswith("coopsim: error: argument --outputs")


def test_examples_copy_leaves_out_bytecode(tmp_path, monkeypatch):
    """An installed package has __pycache__ beside the examples' scripts (pip compiles
    them): the copy is the examples only."""
    import shutil
    from coopsim.fileio import examples as E
    fake = tmp_path / "pkg"
    shutil.copytree(E.EXAMPLES_DIR, fake, ignore=shutil.ignore_patterns("__pycache__"))
    (fake / "meshes" / "__pycache__").mkdir()
    (fake / "meshes" / "__pycache__" / "make_meshes.cpython-311.pyc").write_bytes(b"x")
    monkeypatch.setattr(E, "EXAMPLES_DIR", fake)
    E.copy_examples(tmp_path / "out")
    assert (tmp_path / "out" / "meshes" / "make_meshes.py").exists()
    assert not (tmp_path / "out" / "meshes" / "__pycache__").exists()

"""Outputs are all or nothing, checks that can fail at commit time included; errors
name the output file (a full disk too); temporaries of killed runs are removed."""

import errno
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from coopsim.cli.main import EXIT_BAD_INPUT, main
from coopsim.fileio import export
from coopsim.fileio.export import AtomicFileSet, clean_stale_temporaries

DATA = Path(__file__).resolve().parent.parent / "data"


def dead_pid() -> int:
    p = subprocess.Popen([sys.executable, "-c", "pass"])
    p.wait()
    return p.pid


def test_a_directory_in_place_of_an_output_is_found_before_any_file_is_replaced(tmp_path):
    (tmp_path / "a.txt").write_text("old a")
    (tmp_path / "c.txt").mkdir()
    fs = AtomicFileSet()
    fs.write_text(tmp_path / "a.txt", "new a")
    fs.write_text(tmp_path / "b.txt", "new b")
    fs.write_text(tmp_path / "c.txt", "new c")
    with pytest.raises(IsADirectoryError) as ei:
        fs.commit()
    assert ei.value.filename == str(tmp_path / "c.txt")
    assert (tmp_path / "a.txt").read_text() == "old a"
    assert not (tmp_path / "b.txt").exists()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a.txt", "c.txt"]   # no temporaries


def test_a_rename_failing_half_way_puts_back_the_files_already_replaced(tmp_path, monkeypatch):
    for n in ("a", "b", "c"):
        (tmp_path / f"{n}.txt").write_text(f"old {n}")
    fs = AtomicFileSet()
    for n in ("a", "b", "c"):
        fs.write_text(tmp_path / f"{n}.txt", f"new {n}")
    real = os.replace
    calls = []

    def flaky(src, dst):
        calls.append(dst)
        if str(dst).endswith("c.txt") and str(src).endswith(".tmp.txt"):
            raise OSError(errno.EIO, "Input/output error")
        return real(src, dst)
    monkeypatch.setattr(export.os, "replace", flaky)
    with pytest.raises(OSError) as ei:
        fs.commit()
    assert ei.value.filename == str(tmp_path / "c.txt")
    for n in ("a", "b", "c"):
        assert (tmp_path / f"{n}.txt").read_text() == f"old {n}"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a.txt", "b.txt", "c.txt"]


def test_run_with_a_directory_named_viewer_html_replaces_nothing(tmp_path):
    out = tmp_path / "out"
    out.mkdir()
    (out / "plan.json").write_text("old")
    (out / "viewer.html").mkdir()
    rc = main(["run", str(DATA / "two_rhinos.yaml"), "-o", str(out), "-q", "--no-dynamics",
               "--no-interference"])
    assert rc == EXIT_BAD_INPUT
    assert (out / "plan.json").read_text() == "old"
    assert sorted(p.name for p in out.iterdir()) == ["plan.json", "viewer.html"]


def test_a_full_disk_names_the_file(tmp_path, monkeypatch, capsys):
    class Full:
        def __init__(self, *a, **k):
            pass

        def __enter__(self):
            return self

        def __exit__(self, *a):
            return False

        def write(self, data):
            raise OSError(errno.ENOSPC, "No space left on device")
    monkeypatch.setattr(export, "open", Full, raising=False)
    fs = AtomicFileSet()
    with pytest.raises(OSError) as ei:
        fs.write_text(tmp_path / "trajectory.csv", "t\n")
    fs.abort()
    assert ei.value.filename == str(tmp_path / "trajectory.csv")
    assert ei.value.errno == errno.ENOSPC
    # a writer of its own (matplotlib, the viewer) failing the same way
    fs = AtomicFileSet()

    def writer(path):
        raise OSError(errno.ENOSPC, "No space left on device", path)
    with pytest.raises(OSError) as ei:
        fs.write_with(tmp_path / "joints.png", writer)
    fs.abort()
    assert ei.value.filename == str(tmp_path / "joints.png")
    assert list(tmp_path.iterdir()) == []


def test_stale_temporaries_of_dead_writers_are_removed_others_kept(tmp_path):
    dead = dead_pid()
    stale = tmp_path / f".trajectory.csv.{dead}.ab12cd34.tmp.csv"
    stale_bak = tmp_path / f".plan.json.{dead}.zz99yy88.bak"
    live = tmp_path / f".plan.json.{os.getpid()}.ab12cd34.tmp.json"
    mine = tmp_path / ".hidden.notes"
    for p in (stale, stale_bak, live, mine):
        p.write_text("x")
    removed = clean_stale_temporaries(tmp_path)
    assert sorted(removed) == sorted([stale, stale_bak])
    assert live.exists() and mine.exists()


def test_a_killed_run_leaves_nothing_that_survives_the_next_run(tmp_path):
    """SIGKILL while writing, then a normal run into the same folder: no temporaries."""
    out = tmp_path / "out"
    code = (
        "import os, signal, coopsim.fileio.export as e\n"
        "fs = e.AtomicFileSet()\n"
        f"fs.write_text({str(out / 'trajectory.csv')!r}, 'partial')\n"
        f"fs.write_text({str(out / 'plan.json')!r}, 'partial')\n"
        "os.kill(os.getpid(), signal.SIGKILL)\n")
    r = subprocess.run([sys.executable, "-c", code])
    assert r.returncode == -signal.SIGKILL
    assert len([p for p in out.iterdir() if p.name.startswith(".")]) == 2
    export._cleaned.discard(str(out.resolve()))
    rc = main(["run", str(DATA / "two_rhinos.yaml"), "-o", str(out), "-q", "--no-dynamics",
               "--no-interference", "--no-view"])
    assert rc in (0, 1)
    assert [p.name for p in out.iterdir() if p.name.startswith(".")] == []


@pytest.mark.parametrize("existed", [False, True])
def test_sigterm_while_running_removes_the_temporaries(tmp_path, existed):
    out = tmp_path / "out"
    if existed:
        out.mkdir()
    code = (
        "import sys, time, coopsim.fileio.export as e, coopsim.cli.main as m\n"
        "def slow(plan, out, **kw):\n"
        "    fs = e.AtomicFileSet()\n"
        "    fs.write_text(out / 'plan.json', 'partial')\n"
        "    try:\n"
        "        print('writing', flush=True); time.sleep(60)\n"
        "    except BaseException:\n"
        "        fs.abort(); raise\n"
        "import coopsim.outputs\n"
        "coopsim.outputs.write_outputs = slow\n"
        "import coopsim.cli.main\n"
        f"sys.argv = ['coopsim', 'run', {str(DATA / 'two_rhinos.yaml')!r}, '-o', {str(out)!r},"
        " '-q', '--no-dynamics', '--no-interference']\n"
        "sys.exit(m.main())\n")
    p = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, text=True)
    for line in p.stdout:       # the report first, then the writer starts
        if line.strip() == "writing":
            break
    p.send_signal(signal.SIGTERM)
    p.wait(30)
    assert p.returncode == 130
    if existed:                 # the user's folder stays, with nothing of this run
        assert list(out.iterdir()) == []
    else:                       # the folder this run made goes with it
        assert not out.exists()


def test_clearance_nan_is_one_line(capsys):
    with pytest.raises(SystemExit) as ei:
        main(["check", str(DATA / "two_rhinos.yaml"), "--clearance", "nan"])
    assert ei.value.code == EXIT_BAD_INPUT
    err = capsys.readouterr().err
    assert err.splitlines() == ["coopsim: error: argument --clearance: must be a finite "
                                "number >= 0, got nan (see coopsim check --help)"]

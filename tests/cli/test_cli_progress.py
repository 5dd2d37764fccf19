"""Progress and log lines of ``coopsim run``: off a terminal one timestamped line per
stage on stderr (phases, interference, dynamics, report, each file), ``-q`` none,
``-v`` more; the display itself on a (fake) terminal."""

import contextlib
import io
import re

import pytest
from rich.console import Console

from coopsim.cli.main import EXIT_OK, main
from coopsim.cli.progress import StageProgress

STAMP = re.compile(r"^\d\d:\d\d:\d\d coopsim: ")


def run_cli(args):
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        rc = main(args)
    return rc, out.getvalue(), err.getvalue()


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    base = ["run", "paper_example1", "--rate", "20", "--outputs", "csv,json,drives",
            "--samples-only"]
    got = {}
    for key, extra in (("plain", []), ("quiet", ["-q"]), ("verbose", ["-v"])):
        out = tmp_path_factory.mktemp(key)
        got[key] = run_cli(base + ["-o", str(out)] + extra)
    return got


def test_off_a_terminal_every_stage_is_one_timestamped_line(runs):
    rc, out, err = runs["plain"]
    assert rc == EXIT_OK
    lines = err.splitlines()
    assert lines and all(STAMP.match(ln) for ln in lines), err
    text = [STAMP.sub("", ln) for ln in lines]
    phases = [t for t in text if t.startswith("planning phase ")]
    assert phases[0] == "planning phase 1/6: home" and len(phases) == 6
    i = text.index
    assert (i(phases[-1]) < i("interference check") < i("dynamics") < i("report")
            < i("writing trajectory.csv (1/3)") < i("writing plan.json (2/3)")
            < i("writing drives.csv (3/3)"))
    assert "Feasible" in out and "coopsim:" not in out      # stdout keeps the report


def test_quiet_prints_no_progress_or_log_line(runs):
    rc, out, err = runs["quiet"]
    assert rc == EXIT_OK and err == ""


def test_verbose_prints_more(runs):
    plain = runs["plain"][2].splitlines()
    rc, out, err = runs["verbose"]
    lines = err.splitlines()
    assert rc == EXIT_OK and len(lines) > len(plain)
    assert all(STAMP.match(ln) for ln in lines)
    text = "\n".join(lines)
    assert re.search(r"interference check: \d+\.\d\d s", text)       # stage durations
    assert re.search(r"wrote .*trajectory\.csv \(\d+\.\d (kB|MB)\)", text)
    assert "planned 551 samples; kinematics" in text
    assert re.search(r"total \d+\.\d\d s$", text)


def test_errors_still_print_with_quiet(tmp_path):
    rc, out, err = run_cli(["check", str(tmp_path / "missing.yaml"), "-q"])
    assert rc == 2 and err.startswith("coopsim: error: ") and len(err.splitlines()) == 1


def test_terminal_display_is_one_live_bar_across_stages():
    buf = io.StringIO()
    con = Console(file=buf, force_terminal=True, width=100)
    sp = StageProgress(con, "rich")
    for k in range(3):
        sp.planning(k, 3, "single")
    sp.planning(3, 3, "interference")
    assert sp._rich is not None and sp._rich.tasks[0].completed == 3
    assert sp._rich.tasks[0].total == 6
    sp.planning(3, 3, "report")
    assert sp._rich.tasks[0].completed == 5
    sp.pause()
    sp.files("trajectory.csv", 0, 2)
    sp.files("plan.json", 1, 2)
    assert sp._rich.tasks[0].description == "writing plan.json (2/2)"
    sp.files("done", 2, 2)
    sp.close()
    assert sp._rich is None
    assert "writing" in buf.getvalue()      # drawn on the terminal


def test_plain_lines_use_the_clock():
    import datetime as dt
    buf = io.StringIO()
    now = [dt.datetime(2026, 1, 2, 5, 1, 1).timestamp()]
    sp = StageProgress(Console(file=buf, width=200), "plain", verbose=True,
                       clock=lambda: now[0])
    sp.planning(0, 1, "home")
    now[0] += 1.5
    sp.files("done", 0, 0)
    lines = buf.getvalue().splitlines()
    assert lines == ["05:01:01 coopsim: planning phase 1/1: home",
                     "05:01:02 coopsim: planning phase 1/1: home: 1.50 s"]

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
    assert rc == EXIT_OK and err == "" and out == ""     # not the report either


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


# --- time remaining within a stage: stage_progress(stage, done, total) -----------------

class FakeClock:
    def __init__(self, t=1_700_000_000.0):
        self.t = t

    def __call__(self):
        return self.t


def test_plain_lines_within_a_stage_come_at_a_bounded_rate_with_the_time_left():
    buf = io.StringIO()
    clock = FakeClock()
    sp = StageProgress(Console(file=buf, width=200), "plain", clock=clock)
    sp.planning(1, 1, "interference")
    # 1,000 blocks of 100 samples, one every 0.05 s: 50 s of stage
    for k in range(1, 1001):
        clock.t += 0.05
        sp.stage("interference", 100 * k, 100_000)
    sp.planning(1, 1, "dynamics")
    text = [STAMP.sub("", ln) for ln in buf.getvalue().splitlines()]
    assert text[0] == "interference check" and text[-1] == "dynamics"
    inner = text[1:-1]
    # one line per 10 s of the 50 s stage, none for the last block
    assert len(inner) == 4, inner
    got = [re.fullmatch(r"interference check: (\d+)%, about (\d+) s left", ln) for ln in inner]
    assert all(got), inner
    pct = [int(g.group(1)) for g in got]
    left = [int(g.group(2)) for g in got]
    assert pct == [20, 40, 60, 80]
    assert all(abs(l - e) <= 1 for l, e in zip(left, [40, 30, 20, 10])), left


def test_a_short_stage_prints_no_progress_line():
    buf = io.StringIO()
    clock = FakeClock()
    sp = StageProgress(Console(file=buf, width=200), "plain", clock=clock)
    sp.planning(1, 1, "dynamics")
    for k in range(1, 11):
        clock.t += 0.5
        sp.stage("dynamics", k, 10)
    sp.close()
    assert [STAMP.sub("", ln) for ln in buf.getvalue().splitlines()] == ["dynamics"]


def test_quiet_stage_progress_prints_nothing():
    buf = io.StringIO()
    clock = FakeClock()
    sp = StageProgress(Console(file=buf, width=200), "quiet", clock=clock)
    sp.planning(0, 1, "interference")
    for k in range(100):
        clock.t += 5
        sp.stage("interference", k, 100)
    sp.close()
    assert buf.getvalue() == ""


def test_terminal_shows_a_bar_within_the_stage_and_removes_it_after():
    buf = io.StringIO()
    con = Console(file=buf, force_terminal=True, width=120)
    sp = StageProgress(con, "rich")
    sp.planning(0, 1, "single")
    sp.planning(1, 1, "interference")
    sp.stage("interference", 0, 5000)
    sp.stage("interference", 2500, 5000)
    tasks = sp._rich.tasks
    assert len(tasks) == 2
    assert tasks[1].description.strip() == "interference check"
    assert (tasks[1].completed, tasks[1].total) == (2500, 5000)
    assert tasks[0].completed == 1          # the whole run's bar stays where it was
    sp.planning(1, 1, "dynamics")
    assert len(sp._rich.tasks) == 1 and sp._rich.tasks[0].description == "dynamics"
    sp.stage("dynamics", 1, 4)
    assert sp._rich.tasks[1].description.strip() == "dynamics"
    sp.close()
    assert sp._rich is None


def test_bad_hook_values_are_ignored():
    buf = io.StringIO()
    sp = StageProgress(Console(file=buf, width=200), "plain", clock=FakeClock())
    for done, total in ((1, 0), (float("nan"), 10), ("x", 10), (5, -1)):
        sp.stage("interference", done, total)
    assert buf.getvalue() == ""


@pytest.fixture
def fake_stage(monkeypatch):
    """The interference stage reports 4 blocks of samples through the pipeline's hook
    (as the stages do once they call it), 4 s apart on the display's clock."""
    import coopsim.interference.check as check
    import coopsim.pipeline as pipeline
    real_check, real_plan = check.check_interference, pipeline.plan_task
    seen = {}
    monkeypatch.setattr(StageProgress, "plain_interval", 0.0)

    def plan_task(task, *a, stage_progress=None, **kw):
        seen["hook"] = stage_progress

        def fake_check(plan, *args, **kws):
            out = real_check(plan, *args, **kws)
            for k in range(1, 5 if stage_progress else 1):
                stage_progress("interference", k * plan.n_samples // 4, plan.n_samples)
            return out
        monkeypatch.setattr(check, "check_interference", fake_check)
        return real_plan(task, *a, stage_progress=stage_progress, **kw)
    monkeypatch.setattr(pipeline, "plan_task", plan_task)
    return seen


def test_the_cli_hands_the_stage_hook_to_plan_task(fake_stage, tmp_path):
    rc, out, err = run_cli(["check", "paper_example1", "--rate", "10", "--samples-only",
                            "--no-dynamics"])
    assert rc == EXIT_OK and callable(fake_stage["hook"])
    text = [STAMP.sub("", ln) for ln in err.splitlines()]
    i = text.index("interference check")
    inner = text[i + 1:text.index("report")]
    assert [ln.split(":")[0] for ln in inner] == ["interference check"] * 3, text
    assert [ln.split(": ")[1].split("%")[0] for ln in inner] == ["25", "50", "75"]
    rc, out, err = run_cli(["check", "-q", "paper_example1", "--rate", "10",
                            "--samples-only", "--no-dynamics"])
    assert (rc, out, err) == (EXIT_OK, "", "")

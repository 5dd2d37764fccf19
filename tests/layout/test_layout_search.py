"""The search on Dask: a task infeasible as given made feasible; grid rows equal plans
made by hand; a scheduler with worker processes gives the same rows as the local
cluster, also when a worker is killed mid-search; Ctrl-C keeps the rows done; exit
status and files of ``coopsim search``."""

import contextlib
import csv
import io
import math
import os
import signal
from pathlib import Path

import numpy as np
import pytest

from coopsim.cli.main import EXIT_BAD_INPUT, EXIT_INFEASIBLE, EXIT_OK, main
from coopsim.errors import InputError
from coopsim.fileio.task_file import load_task, load_task_text
from coopsim.layout import search
from coopsim.layout.evaluate import MARGIN_COLUMNS
from coopsim.layout.outputs import PARTIAL, PartialLog, write_search_outputs
from coopsim.layout.template import load_template, template_from_text
from coopsim.layout.variables import parse_vary
from coopsim.planning.planner import plan_task

DATA = Path(__file__).resolve().parent.parent / "data"
SEARCH_TASK = DATA / "search_task.yaml"

TEXT = SEARCH_TASK.read_text()
#: the grid of the placement tests: robot1's base back toward the bar (only -5 and -4
#: are feasible: closer collides, farther runs out of speed, reach or limits)
VARY_Y = "robot1.base.y=-8:0:1"
COMPARED = ("values", "feasible", *MARGIN_COLUMNS, "objective", "duration_s", "violation",
            "violation_robot", "violation_time_s", "min_clearance", "rate", "stage", "method",
            "index")


def run_cli(args):
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            rc = main(args)
        except SystemExit as exc:
            rc = exc.code
    return rc, out.getvalue(), err.getvalue()


def same(a, b):
    if isinstance(a, float) and isinstance(b, float) and math.isnan(a) and math.isnan(b):
        return True
    return a == b


def assert_same_rows(rows_a, rows_b):
    assert len(rows_a) == len(rows_b)
    for ra, rb in zip(rows_a, rows_b):
        for key in COMPARED:
            assert same(ra.get(key), rb.get(key)), (key, ra.get(key), rb.get(key))


def scheduler_of(client):
    return client.scheduler.address


@pytest.fixture(scope="module")
def local_y(dask_client):
    """The placement grid, once, on the local cluster."""
    return search(SEARCH_TASK, [VARY_Y], client=dask_client)


def test_infeasible_task_becomes_feasible_and_best_yaml_runs(dask_client, tmp_path):
    assert not plan_task(load_task(SEARCH_TASK)).feasible          # as given
    out = tmp_path / "search"
    rc, stdout, err = run_cli(["search", str(SEARCH_TASK), "--vary", VARY_Y, "-o", str(out),
                               "--scheduler", scheduler_of(dask_client)])
    assert rc == EXIT_OK, err
    assert sorted(p.name for p in out.iterdir()) == ["best.yaml", "results.csv", "search.png"]
    flat = " ".join(stdout.split())   # piped: lines wrap at 80 columns
    assert "Top 9 of 9 candidates" in flat and "Best (candidate 4" in flat
    assert "screened at 10 samples/s; the best 2 re-planned at the file's 20 samples/s" in flat
    rows = list(csv.DictReader(open(out / "results.csv")))
    assert [float(r["robot1.base.y"]) for r in rows] == list(range(-8, 1))
    assert [r["feasible"] for r in rows].count("true") == 2
    best = out / "best.yaml"
    assert "- [ 0, -1, 0, 45.5]   # 4 cm too far" in best.read_text()
    rc, _, err = run_cli(["run", str(best), "-o", str(tmp_path / "run"), "-q", "--no-view"])
    assert rc == EXIT_OK, err


def margins_by_hand(plan, task):
    """The margins of docs/search.md, computed here from the plan's arrays."""
    lim, spd, tq, w = [], [], [], []
    for rt, rp in zip(plan.robots, plan.workcell.robots):
        m = rp.model
        half = (m.q_max - m.q_min) / 2
        lim.append(np.min(np.minimum(rt.q - m.q_min, m.q_max - rt.q) / half))
        spd.append(1 - np.max(np.abs(rt.qd) / m.qd_max))
        if np.any(np.isfinite(m.tau_max)):
            tq.append(1 - np.max(np.abs(rt.tau) / m.tau_max))
        w.append(np.min(rt.manipulability))
    wmin, thr = min(w), task.manipulability_min
    d = plan.interference.min_clearance.value
    return {"limit_margin": min(lim), "speed_margin": min(spd),
            "torque_margin": min(tq) if tq else math.nan,
            "manipulability_margin": 1 - thr / wmin if wmin >= thr else (wmin - thr) / thr,
            "clearance_margin": min(1.0, d / 0.05)}


def test_grid_rows_equal_plans_made_by_hand(dask_client):
    res = search(SEARCH_TASK, ["robot1.base.y=-5:-3:1", "object.x=-1:0:1"], exact=2,
                 client=dask_client)
    assert len(res.rows) == 6
    assert [r["stage"] for r in res.rows].count("exact") == 2
    for r in res.rows:
        y, x = r["values"]
        text = TEXT.replace("[ 0, -1, 0, 49.5]", f"[ 0, -1, 0, {49.5 + y!r}]").replace(
            "pose: {position: [65, -6, 7]}", f"pose: {{position: [{65 + x!r}, -6, 7]}}")
        text = text.replace("rate: 20 ", f"rate: {r['rate']:g} ")
        task = load_task_text(text, "by-hand.yaml", DATA)
        plan = plan_task(task)
        assert r["feasible"] == plan.feasible
        assert r["duration_s"] == plan.t[-1]
        want = margins_by_hand(plan, task)
        for key, val in want.items():
            if math.isnan(val):
                assert math.isnan(r[key])
            else:
                assert r[key] == pytest.approx(val, rel=1e-12, abs=1e-12), key
        if plan.feasible:
            assert r["objective"] == pytest.approx(min(v for v in want.values()
                                                       if not math.isnan(v)), abs=1e-12)
            assert r["violation"] == ""
        else:
            first = plan.report["violations"][0]
            assert (r["violation"], r["violation_robot"], r["violation_time_s"]) == (
                first["status"], first["robot"], first["first_time"])
            assert r["objective"] < 0
    best = max((r for r in res.rows if r["stage"] == "exact" and r["feasible"]),
               key=lambda r: r["objective"])
    assert res.best is best and best["values"] == [-4.0, 0.0]


def test_scheduler_with_two_worker_processes_gives_the_same_rows(local_y, dask_processes):
    from distributed import Client
    d = dask_processes(2)
    with Client(d.address, timeout="30s") as client:
        d.wait_for_workers(client, 2)
    res = search(SEARCH_TASK, [VARY_Y], scheduler=d.address, batch_size=1)
    assert_same_rows(res.rows, local_y.rows)
    pids = {str(p.pid) for p in d.workers}
    used = {r["worker"].rsplit(":", 1)[1] for r in res.rows}
    assert used <= pids and len(used) == 2
    assert res.best["values"] == local_y.best["values"]


def test_a_worker_killed_mid_search_loses_no_row(local_y, dask_processes):
    from distributed import Client
    d = dask_processes(2)
    with Client(d.address, timeout="30s") as client:
        d.wait_for_workers(client, 2)
    victim = d.workers[0]
    killed = []

    def kill_after_first(rows):
        if not killed:
            os.kill(victim.pid, signal.SIGKILL)
            killed.append(len(rows))
    res = search(SEARCH_TASK, [VARY_Y], scheduler=d.address, batch_size=1,
                 on_rows=kill_after_first)
    assert killed and victim.wait(timeout=30) == -signal.SIGKILL
    assert_same_rows(res.rows, local_y.rows)
    assert [r["index"] for r in res.rows] == list(range(9))
    assert not res.interrupted


def test_interrupt_keeps_rows_done_and_writes_them(dask_client, tmp_path, monkeypatch):
    import coopsim.layout.engine as engine
    real = engine.run_search

    def interrupted(*a, **kw):
        def stop(done, total, *rest):
            if done >= 3:
                raise KeyboardInterrupt
        kw["progress"] = stop
        return real(*a, **kw)
    monkeypatch.setattr(engine, "run_search", interrupted)
    out = tmp_path / "o"
    rc, stdout, err = run_cli(["search", str(SEARCH_TASK), "--vary", VARY_Y, "-o", str(out),
                               "--scheduler", scheduler_of(dask_client), "-q"])
    assert rc == 130
    assert "interrupted" in err and "of 9 candidates done" in err
    rows = list(csv.DictReader(open(out / "results.csv")))
    assert 3 <= len(rows) < 9
    assert not (out / PARTIAL).exists() and not (out / "best.yaml").exists()


def test_partial_file_while_running(dask_client, tmp_path):
    seen = []

    def look(done, total, *rest):
        seen.append((tmp_path / PARTIAL).read_text().count("\n"))
    t = load_template(SEARCH_TASK)
    log = PartialLog(tmp_path, parse_vary([VARY_Y], t.robot_names), (t.units, t.workcell_units))
    res = search(t, [VARY_Y], client=dask_client, on_rows=log, progress=look, batch_size=3)
    log.close(remove=False)
    assert seen[0] == 1 + 3 and seen[2] == 1 + 9       # header + rows so far
    files = write_search_outputs(res, tmp_path)
    assert {f.name for f in files} == {"results.csv", "best.yaml", "search.png"}


def test_no_feasible_candidate_exit_1(dask_client, tmp_path):
    out = tmp_path / "none"
    rc, stdout, err = run_cli(["search", str(SEARCH_TASK), "--vary", "robot1.base.y=6:8:2",
                               "-o", str(out), "--scheduler", scheduler_of(dask_client),
                               "--no-plot"])
    assert rc == EXIT_INFEASIBLE, err
    assert "No candidate is feasible" in stdout
    assert sorted(p.name for p in out.iterdir()) == ["results.csv"]


@pytest.mark.parametrize("args, words", [
    (["--vary", "robot9.base.x=0:1:1"], ["unknown robot 'robot9'", "robot1, robot2"]),
    (["--vary", "robot1.base.roll=0:1:1"], ["unknown field 'roll'"]),
    (["--vary", "object.x=3:1:1"], ["LO (3) is greater than HI (1)"]),
    (["--vary", "object.x=0:1:0"], ["STEP must be positive"]),
    (["--vary", "object.x=0:1000:0.001", "--vary", "object.y=0:10:1"],
     ["more than the limit"]),
    (["--vary", "object.x=0:1"], ["no STEP"]),
    ([], ["at least one --vary"]),
    (["--vary", "duration_scale=0.1:3000:1000"], ["duration_scale=3000", "more than the limit"]),
    (["--vary", "robot1.base.x=0:300000:1"], ["300001 points", "more than the limit"]),
    (["--vary", "robot1.base.x=0:3", "--samples", "300000"], ["--samples must be within"]),
])
def test_bad_vary_is_one_line_exit_2(tmp_path, args, words):
    rc, _, err = run_cli(["search", str(SEARCH_TASK), *args, "-o", str(tmp_path / "x" / "y")])
    assert rc == EXIT_BAD_INPUT
    assert "Traceback" not in err and len(err.strip().splitlines()) == 1, err
    for w in words:
        assert w in err
    assert not (tmp_path / "x").exists()         # no folder, no results.partial.csv
    # into a folder of an earlier search: its files as they were, nothing added
    old = tmp_path / "old"
    old.mkdir()
    (old / "results.csv").write_text("earlier\n")
    rc, _, _ = run_cli(["search", str(SEARCH_TASK), *args, "-o", str(old)])
    assert rc == EXIT_BAD_INPUT
    assert [p.name for p in old.iterdir()] == ["results.csv"]
    assert (old / "results.csv").read_text() == "earlier\n"


def test_a_task_every_candidate_refuses_alike_is_bad_input(dask_client, tmp_path):
    """A file `coopsim run` refuses (exit 2) in planning, whatever the base: the search
    says that one line and exits 2, not "no candidate is feasible" (exit 1)."""
    text = SEARCH_TASK.read_text()
    assert text.count("- home: {duration: 2.0}") == 1
    bad = tmp_path / "home0.yaml"
    bad.write_text(text.replace("- home: {duration: 2.0}", "- home: {duration: 0}"))
    rc, _, run_err = run_cli(["run", str(bad), "-o", str(tmp_path / "run")])
    assert rc == EXIT_BAD_INPUT
    out = tmp_path / "s"
    rc, stdout, err = run_cli(["search", str(bad), "--vary", "robot1.base.y=-6:-3:1", "-o",
                               str(out), "--scheduler", scheduler_of(dask_client)])
    assert rc == EXIT_BAD_INPUT, err
    assert err.strip().splitlines() == [run_err.strip().splitlines()[-1]]
    assert "home.duration" in err and "No candidate is feasible" not in stdout
    assert not out.exists()


def test_only_one_input_error_shared_by_every_candidate_is_raised():
    from coopsim.layout.engine import _raise_common_input_error

    def row(kind, msg=""):
        return {"violation": kind, "message": msg}
    with pytest.raises(InputError, match="^f.yaml:3: x: bad$"):
        _raise_common_input_error([row("INPUT_ERROR", "f.yaml:3: x: bad")] * 3)
    for rows in ([row("INPUT_ERROR", "a"), row("INPUT_ERROR", "b")],      # differ
                 [row("INPUT_ERROR", "a"), row("JOINT_LIMIT")],           # one planned
                 [row("INPUT_ERROR", "a"), row("")],                      # one feasible
                 []):
        _raise_common_input_error(rows)                                   # no error


def test_duration_objective_takes_the_shortest_feasible_timing(dask_client):
    text = TEXT.replace("[ 0, -1, 0, 49.5]", "[ 0, -1, 0, 45.5]")
    t = template_from_text(text, "fast.yaml", DATA)
    res = search(t, ["duration_scale=0.6:1.4:0.2"], objective="duration", client=dask_client)
    feas = [r for r in res.rows if r["feasible"]]
    assert res.best is not None and res.best["stage"] == "exact"
    assert res.best["duration_s"] == min(r["duration_s"] for r in feas)
    assert res.best["objective"] == -res.best["duration_s"]
    # faster than the best is too fast for the joints' speed limits
    for r in res.rows:
        if r["values"][0] < res.best["values"][0]:
            assert not r["feasible"] and r["speed_margin"] < 0


def test_samples_and_refinement(dask_client):
    res = search(SEARCH_TASK, ["robot1.base.y=-7:-2"], samples=4, seed=1, refine=1,
                 refine_evals=8, client=dask_client)
    grid_rows = [r for r in res.rows if r["method"] == "lhs"]
    ref = [r for r in res.rows if r["method"] == "refine"]
    assert len(grid_rows) == 4 and 1 <= len(ref) <= 8
    assert all(-7 <= r["values"][0] <= -2 for r in res.rows)
    seed_row = max(grid_rows, key=lambda r: (r["feasible"], r.get("screen_objective")
                                             or r["objective"]))
    scr = [r.get("screen_objective", r["objective"]) if r["stage"] == "exact" else r["objective"]
           for r in ref]
    seed_obj = seed_row.get("screen_objective", seed_row["objective"]) \
        if seed_row["stage"] == "exact" else seed_row["objective"]
    assert max(scr) >= seed_obj
    again = search(SEARCH_TASK, ["robot1.base.y=-7:-2"], samples=4, seed=1, refine=1,
                   refine_evals=8, client=dask_client)
    assert_same_rows(res.rows, again.rows)


def test_local_cluster_with_port_8787_taken_prints_no_warning(tmp_path):
    """Another process holding the dashboard port 8787 (a running Dask cluster, Jupyter
    proxies): the search's own local cluster starts on a free port, and stderr carries
    no "Port 8787 is already in use" warning (distributed prints it in four lines)."""
    import socket
    import warnings
    holder = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
    try:
        holder.bind(("127.0.0.1", 8787))
        holder.listen(1)
    except OSError:   # held by someone else already: taken all the same
        pass
    try:
        with warnings.catch_warnings(record=True) as seen:
            warnings.simplefilter("always")   # a warning is shown even if seen before
            rc, stdout, err = run_cli(["search", str(SEARCH_TASK), "--vary",
                                       "robot1.base.y=-5:-4:1", "--exact", "1",
                                       "--workers", "1", "-o", str(tmp_path / "s"), "-q",
                                       "--no-plot"])
    finally:
        holder.close()
    assert rc == EXIT_OK, err
    assert stdout.strip() == "", stdout            # -q: the result is in the files
    assert (tmp_path / "s" / "best.yaml").is_file()
    assert "8787" not in err and "warning" not in err.lower() and "Perhaps" not in err, err
    assert err.strip() == "", err
    # nor was one raised and passed on elsewhere
    assert not [w for w in seen if "8787" in str(w.message)], [str(w.message) for w in seen]


def test_cli_warnings_are_one_line(monkeypatch, tmp_path):
    """A warning raised while a command runs is one line on stderr, not Python's
    file:line / source / message block."""
    import warnings

    import coopsim.cli.main as cli

    def noisy(args, console):
        warnings.warn("Port 8787 is already in use.\nPerhaps you already have a cluster "
                      "running?\nHosting the HTTP server on port 1234 instead", UserWarning)
        return EXIT_OK
    monkeypatch.setattr(cli, "cmd_examples", noisy)
    with warnings.catch_warnings():
        warnings.simplefilter("always")
        rc, _, err = run_cli(["examples"])
    assert rc == EXIT_OK
    lines = err.strip().splitlines()
    assert lines == ["coopsim: warning: Port 8787 is already in use. Perhaps you already "
                     "have a cluster running? Hosting the HTTP server on port 1234 instead"]


FASTEST = Path(__file__).resolve().parents[2] / "examples" / "paper_example1_fastest.yaml"


def test_duration_objective_with_time_scaling_takes_the_shortest_plan(dask_client, tmp_path):
    """Example 1 timed by coopsim (time_scaling: optimal in every moving phase), the bar
    started 2 cm lower, where it is, or 2 cm higher: the durations come from the time
    scaling, so they differ per candidate; 2 cm higher, robot1 cannot reach the end of
    its retreat line at all (no timing). The search with the duration objective keeps
    the shortest plan, which equals the plan of the file edited by hand, and best.yaml
    runs."""
    from coopsim.errors import InfeasibleError
    from coopsim.layout import engine

    text = FASTEST.read_text()
    pose = "pose: {position: [65, -6, 7]}"
    assert pose in text
    # by hand: each candidate's own file planned at the file's rate (100 samples/s)
    by_hand = {}
    for dz in (-2, 0, 2):
        t = load_task_text(text.replace(pose, f"pose: {{position: [65, -6, {7 + dz}]}}"),
                           "by-hand.yaml", FASTEST.parent)
        try:
            plan = plan_task(t)
        except InfeasibleError as exc:
            by_hand[dz] = str(exc)
            continue
        assert plan.time_scaling                    # timed by the time scaling
        by_hand[dz] = (plan.feasible, float(plan.t[-1]))
    assert isinstance(by_hand[2], str) and by_hand[2].startswith("robot1 ")
    assert by_hand[-2][0] and by_hand[0][0]
    assert by_hand[-2][1] < by_hand[0][1]           # the lower start is faster

    out = tmp_path / "fast"
    rc, stdout, err = run_cli(["search", str(FASTEST), "--vary", "object.z=-2:2:2",
                               "--objective", "duration", "-o", str(out),
                               "--scheduler", scheduler_of(dask_client), "-q"])
    assert rc == EXIT_OK, err
    rows = list(csv.DictReader(open(out / "results.csv")))
    assert [float(r["object.z"]) for r in rows] == [-2.0, 0.0, 2.0]
    # screened at the time-scaling rate, where Example 1's fast motions are not flagged
    assert {float(r["rate"]) for r in rows if r["stage"] == "screen"} <= {
        engine.TIME_SCALING_SCREEN_RATE}
    high = rows[2]
    assert (high["feasible"], high["violation"], high["violation_robot"]) == (
        "false", "NO_TIMING", "robot1")
    assert high["message"] == by_hand[2]
    exact = {float(r["object.z"]): r for r in rows if r["stage"] == "exact"}
    assert -2.0 in exact
    for dz, r in exact.items():
        assert r["feasible"] == "true"
        assert float(r["duration"]) == pytest.approx(by_hand[int(dz)][1], abs=1e-9)   # s
    assert stdout.strip() == "", stdout            # -q: the result is in the files
    best = out / "best.yaml"
    assert "pose: {position: [65, -6, 5]}" in best.read_text() or \
        "[65, -6, 5" in best.read_text()
    rc, _, err = run_cli(["run", str(best), "-o", str(tmp_path / "run"), "-q", "--no-view"])
    assert rc == EXIT_OK, err
    plan = plan_task(load_task(best))
    assert plan.feasible and float(plan.t[-1]) == pytest.approx(by_hand[-2][1], abs=1e-9)


def test_a_bad_setting_is_one_warning_of_the_command_not_one_per_worker(tmp_path):
    """COOPSIM_THREADS / COOPSIM_NATIVE values coopsim does not know: the command says
    each once, on one line; the worker processes (same environment) do not repeat them
    in Python's multi-line form."""
    import subprocess
    import sys

    env = dict(os.environ, COOPSIM_THREADS="abc", COOPSIM_NATIVE="yes")
    p = subprocess.run([sys.executable, "-m", "coopsim.cli.main", "search", str(SEARCH_TASK),
                        "--vary", "robot1.base.y=-5:-4:1", "-o", str(tmp_path / "s"),
                        "--workers", "1", "-q", "--no-plot"],
                       env=env, capture_output=True, text=True, timeout=300)
    assert p.returncode == EXIT_OK, p.stderr
    lines = p.stderr.strip().splitlines()
    assert sorted(lines) == sorted([
        "coopsim: warning: COOPSIM_NATIVE=yes: not 0 (the numpy kernels) or 1 (the "
        "compiled ones), using 1",
        f"coopsim: warning: COOPSIM_THREADS=abc: not a whole number from 1 to 64, using "
        f"{min(2, os.cpu_count() or 1)}"]), p.stderr

"""Smoke tests of the benchmark scripts: they run on tiny inputs in the test environment.

roboticstoolbox-python and pinocchio are installed only in the benchmark environment
(.venv-bench); here the comparison parts must skip cleanly. No timing is asserted:
only that the scripts run, report what they skipped, and compute right results.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest

BENCH = Path(__file__).resolve().parents[2] / "benchmarks"
sys.path.insert(0, str(BENCH))

import _harness as h  # noqa: E402
import bench_kinematics as bk  # noqa: E402
import bench_pipeline as bp  # noqa: E402
import run_all  # noqa: E402

from coopsim.robots import forward_kinematics, load_model  # noqa: E402

TINY_KIN = dict(n=300, n_loop=10, n_slow=5, n_ik_numeric=40, n_ik_rtb=5, repeats=1)
TINY_PIPE = dict(rates=(100,), n_block=5, repeats=1, scale_samples=(200,),
                 scale_robots=(2,), n_scale_robots=100)


# --- harness ---------------------------------------------------------------------------

def test_median_time_is_the_median_of_the_repeats(monkeypatch):
    # fake clock: the warm-up call takes 1 s (long: one call per repeat), then the
    # repeats 5, 1, 3 s -> median 3
    ticks = iter([0, 1, 10, 15, 20, 21, 30, 33])
    monkeypatch.setattr(h.time, "perf_counter", lambda: next(ticks))
    calls = []
    assert h.median_time(lambda: calls.append(1), repeats=3, warmup=1) == 3
    assert len(calls) == 4


def test_median_time_repeats_short_calls_inside_a_repeat(monkeypatch):
    # a warm-up call of 1 ms: each repeat makes MIN_REPEAT_S / 1 ms calls and reports
    # the time per call
    inner = round(h.MIN_REPEAT_S / 1e-3)
    ticks = iter([0.0, 1e-3] + [v for k in range(3) for v in (k, k + inner * 2e-3)])
    monkeypatch.setattr(h.time, "perf_counter", lambda: next(ticks))
    calls = []
    assert h.median_time(lambda: calls.append(1), repeats=3, warmup=1) == pytest.approx(2e-3)
    assert len(calls) == 1 + 3 * inner


def test_ratio_is_baseline_tool_time_over_coopsim_time():
    rows = [h.Row("g", "FK", "coopsim", 10, 2e-7),
            h.Row("g", "FK", "other", 10, 1e-6, baseline="coopsim"),
            h.Row("g", "J", "other", 10, 1e-6, baseline="coopsim")]  # no coopsim J row
    assert h.ratios(rows) == {1: pytest.approx(5.0)}
    cells = h.table_cells(rows)
    assert cells[1][4] == "5x" and cells[2][4] == ""


@pytest.mark.parametrize("seconds, text", [(2.5e-7, "250 ns"), (1.5e-6, "1.5 us"),
                                           (0.0123, "12.3 ms"), (2.0, "2 s"),
                                           (None, "-")])
def test_fmt_time_units(seconds, text):
    assert h.fmt_time(seconds) == text


def test_max_abs_diff_rejects_different_shapes():
    assert h.max_abs_diff([1.0, 2.0], [1.5, 1.0]) == 1.0
    with pytest.raises(ValueError, match=r"shapes differ: \(2,\) vs \(3,\)"):
        h.max_abs_diff([1.0, 2.0], [1.0, 2.0, 3.0])


def test_targets_report_met_not_met_and_not_measured():
    sec = h.Section("s", [h.Row("g", "FK", "coopsim", 1, 2e-7),
                          h.Row("g", "FK", "pin", 1, 6e-7)])
    sec.target_at_most("fast", "FK", "coopsim", 3e-7)
    sec.target_ratio("4x pin", "FK", "pin", "coopsim", 4)
    sec.target_at_most("missing", "IK", "coopsim", 3e-7)
    assert [t.met for t in sec.targets] == [True, False, None]
    assert h.target_lines(sec)[1] == "NOT MET: 4x pin (measured 3x)"


def test_markdown_block_replaces_only_between_markers(tmp_path):
    f = tmp_path / "B.md"
    f.write_text("# Title\n\nreading before\n\n<!-- results:start -->\nold\n"
                 "<!-- results:end -->\n\nreading after\n")
    run_all.write_markdown(f, "new table\n")
    text = f.read_text()
    assert "old" not in text and "new table" in text
    assert text.startswith("# Title\n\nreading before") and text.endswith("reading after\n")
    g = tmp_path / "fresh.md"
    run_all.write_markdown(g, "x\n")
    assert g.read_text() == "# Benchmarks\n\n<!-- results:start -->\nx\n<!-- results:end -->\n"


# --- the same arm in the other tools (checked only where they are installed) -----------

def test_rhino_zero_pose_matches_the_data_sheet():
    # data sheet: at q = 0 the tool tip is at (46.67, 0, 9.21) cm, tool axis straight down
    X = forward_kinematics(load_model("rhino_xr3"), np.zeros((1, 5)))[0]
    assert np.allclose(X[:3, 3], [0.4667, 0.0, 0.0921], atol=5e-5)
    assert np.allclose(X[:3, 2], [0, 0, -1], atol=1e-12)


@pytest.mark.parametrize("name", ["rhino_xr3", "puma560"])
def test_pinocchio_arm_built_from_dh_gives_the_same_poses(name):
    pin = pytest.importorskip("pinocchio")
    m = load_model(name)
    q = np.random.default_rng(1).uniform(m.q_min, m.q_max, (20, m.n))
    pm, fid = bk.pin_model(m, pin)
    assert np.allclose(bk.pin_fk_loop(pm, fid, q, pin), forward_kinematics(m, q), atol=1e-12)
    J = np.stack([np.column_stack([(forward_kinematics(m, q[k:k + 1] + 1e-7 * e)[0, :3, 3]
                                    - forward_kinematics(m, q[k:k + 1] - 1e-7 * e)[0, :3, 3])
                                   / 2e-7 for e in np.eye(m.n)]) for k in range(3)])
    assert np.allclose(bk.pin_jacobian_loop(pm, fid, q[:3], pin)[:, :3], J, atol=1e-6)


def test_rtb_robot_built_from_dh_gives_the_same_poses():
    rtb = pytest.importorskip("roboticstoolbox")
    m = load_model("rhino_xr3")
    q = np.random.default_rng(2).uniform(m.q_min, m.q_max, (20, m.n))
    robot = bk.rtb_robot(m, rtb)
    assert np.allclose(bk.rtb_fkine(robot, q), forward_kinematics(m, q), atol=1e-12)
    assert np.allclose(bk.rtb_ets_fkine(robot.ets(), q), forward_kinematics(m, q), atol=1e-12)


# --- the scripts run on tiny inputs ------------------------------------------------------

def test_kinematics_runs_and_skips_missing_tools():
    sec = bk.run(**TINY_KIN, use_rtb=False, use_pin=False)
    fk = sec.row(bk.FK, bk.COOPSIM)
    assert fk.status == "ok" and fk.per_item > 0 and fk.n == 300
    skipped = [r for r in sec.rows if r.status == "skipped"]
    assert {r.tool for r in skipped} >= {"pinocchio loop", "rtb DHRobot.fkine",
                                         "rtb ikine_LM"}
    assert all("not importable" in r.note for r in skipped)
    assert [t.met for t in sec.targets][2:] == [None, None]   # ratios not measurable


def test_kinematics_ik_rows_check_fk_of_the_answer():
    sec = bk.run(**TINY_KIN, use_rtb=False, use_pin=False)
    for tool in (bk.CLOSED, bk.NUMERIC):
        r = sec.row(bk.IK, tool)
        if r.status == "pending":
            continue
        # targets are FK of known configurations, so FK of the answer must meet them
        assert r.max_diff < 1e-8, (tool, r.max_diff)


def test_pipeline_reports_pending_when_planner_api_is_missing(monkeypatch):
    monkeypatch.setattr(bp, "_api", lambda: (None, "coopsim.planning.planner.plan_task"))
    sec = bp.run(**TINY_PIPE)
    assert [r.status for r in sec.rows] == ["pending"]
    assert "plan_task not there yet" in sec.rows[0].note


def _api_or_skip():
    api, missing = bp._api()
    if api is None or not bp.EXAMPLE1.exists():
        pytest.skip(f"planner pieces not there yet: {missing or bp.EXAMPLE1.name}")
    return api


def test_pipeline_runs_on_tiny_inputs_without_rtb_and_pinocchio():
    api = _api_or_skip()
    duration = bp.example1_setup(api)[2].duration
    sec = bp.run(**TINY_PIPE, use_rtb=False, use_pin=False)
    total = sec.row("0.1 kHz: total", bp.A)
    # 100 samples per second from t = 0 to the path's end, both ends included
    assert total.status == "ok" and total.n == round(duration * 100) + 1
    steps = {r.case[len("0.1 kHz: "):]: r.per_item for r in sec.rows
             if r.tool == bp.A and r.case.startswith("0.1 kHz:")}
    whole = steps.pop("total")
    same_as_b = steps.pop(bp.SAME_AS_B)
    assert whole == pytest.approx(sum(steps.values()))
    assert same_as_b == pytest.approx(sum(steps[k] for k in bp.STEPS_AS_B))
    assert whole > same_as_b
    assert {r.tool for r in sec.rows if r.status == "skipped"} == {bp.B, bp.C}
    assert [r.group for r in sec.rows].count("scaling") == 2


@pytest.mark.parametrize("n_robots", [2, 5, 8])
def test_row_workcell_is_reachable_and_clear(n_robots):
    api = _api_or_skip()
    wc, path, q0 = bp.row_setup(api, n_robots)
    assert len(wc.robots) == n_robots
    t = np.linspace(0.0, path.duration, 7)
    qs, _, targets, plan, _, oks = bp.coopsim_pipeline(api, wc, path, t, q0)
    for rp, q, (X_BT, _), ok in zip(wc.robots, qs, targets, oks):
        p, r3 = X_BT[:, :3, 3], X_BT[:, :3, 2]
        # grasp 0.10 m from the plate's centre line, base 0.44 m from it: 0.34 m ahead
        assert np.allclose(p[:, 0], 0.34, atol=1e-12) and np.allclose(p[:, 1], 0, atol=1e-12)
        # data sheet: reachable only if the approach lies in the vertical plane through
        # the base axis and the tool point: -S1 r3_x + C1 r3_y = 0 with q1 = atan2(py, px)
        q1 = np.arctan2(p[:, 1], p[:, 0])
        assert np.allclose(-np.sin(q1) * r3[:, 0] + np.cos(q1) * r3[:, 1], 0, atol=1e-12)
        assert np.all(ok)
        assert np.allclose(forward_kinematics(rp.model, q), X_BT, atol=1e-9)
    # neighbours side by side do not touch: the layout is a sensible cell. At the samples:
    # with 7 samples robot1's tool pitch goes from 178.5 to -172.4 degrees between the
    # 4th and the 5th (the IK's branch wraps), a 351-degree turn that the continuous
    # check rightly sees sweeping the hand through the waist
    from coopsim.interference import check_interference
    assert check_interference(plan, continuous=False).collision_free
    assert "robot-robot" in plan.interference.categories
    assert plan.interference.categories["robot-robot"].value > 0
    bases = np.array([rp.X_RB[:3, 3] for rp in wc.robots])
    gaps = np.linalg.norm(bases[:, None] - bases[None], axis=-1) + np.eye(n_robots) * 9
    assert gaps.min() >= min(bp.ROW_SPACING, 0.88) - 1e-12


def test_rtb_object_path_matches_coopsim_path():
    rtb = pytest.importorskip("roboticstoolbox")
    api = _api_or_skip()
    _, _, path, _ = bp.example1_setup(api)
    t = np.arange(0.0, path.duration + 1e-9, 0.01)
    assert np.allclose(bp.rtb_object_path(rtb, path, t), path.evaluate(t).X, atol=1e-12)


def test_run_other_captures_output_and_errors(tmp_path, monkeypatch):
    (tmp_path / "fake_ok.py").write_text("def main(quick=False):\n    print('quick', quick)\n")
    (tmp_path / "fake_bad.py").write_text("def main():\n    raise RuntimeError('boom')\n")
    monkeypatch.setattr(run_all, "HERE", tmp_path)
    monkeypatch.syspath_prepend(str(tmp_path))
    assert run_all.run_other("fake_ok", quick=True) == ("ok", "quick True\n")
    status, out = run_all.run_other("fake_bad", quick=False)
    assert status == "error" and "RuntimeError: boom" in out
    assert run_all.run_other("fake_missing", quick=True) == ("missing", "")


def test_run_all_writes_markdown_with_machine_and_tables(tmp_path):
    out = tmp_path / "BENCH.md"
    assert run_all.main(["--quick", "--only", "kinematics", "--no-rtb", "--no-pin",
                         "--write-md", str(out)]) == 0
    text = out.read_text()
    assert "- Machine: " in text and "cores" in text and "numpy " in text
    assert "| FK tool pose | coopsim batch | 2,000 |" in text
    assert "SKIPPED: pinocchio (PyPI: pin) not importable" in text


def test_planning_and_other_scripts_run_quick(capsys):
    import bench_planning
    med = bench_planning.main(quick=True)
    out = capsys.readouterr().out
    assert "feasible=True" in out and "plan_task in all" in out
    # the steps are parts of the whole (with two threads the dynamics stage runs while
    # the interference check does: the two overlap, each within the time after planning)
    assert med["kinematics_s"] + max(med["interference_s"], med["dynamics_s"]) \
        <= med["total_s"] * 1.2
    assert "bench_planning" in run_all.OTHER_SCRIPTS


def test_growth_target_flags_superlinear_cost():
    # T = 5e-3 + 1e-5 n: linear with a fixed cost, dearer per sample when small
    lin = [(n, (5e-3 + 1e-5 * n) / n) for n in (1_000, 10_000, 100_000, 1_000_000)]
    flat = bp.growth_target("t", lin, "samples")
    assert flat.met is True and flat.measured.startswith("1.00x")
    # T = 1e-6 n^2: each doubling doubles the cost of an added unit
    quad = [(n, 1e-6 * n) for n in (2, 4, 8, 16)]
    steep = bp.growth_target("t", quad, "robots")
    assert steep.met is False and steep.measured.startswith("2.00x")
    assert "per added robot 2->4" in steep.measured
    assert bp.growth_target("t", lin[:2], "samples").met is None
    # too short a largest run (a quick run) is not judged
    short = bp.growth_target("t", lin, "samples", min_total=100.0)
    assert short.met is None and "not judged" in short.measured


def test_search_benchmark_in_process_part_runs():
    """The search benchmark's single-core part on two candidates (its Dask parts are the
    search itself, tested in tests/layout)."""
    import bench_search
    from coopsim.layout.template import load_template
    from coopsim.layout.variables import grid, parse_vary
    t = load_template(bench_search.EXAMPLE)
    vs = parse_vary(bench_search.QUICK_GRID, t.robot_names)
    X = grid(vs)
    assert len(X) == 4 * 4 * 3
    rate, t_load, t_plan = bench_search.in_process(vs, t, X[:2], repeats=1)
    assert rate > 0 and 0 < t_load and 0 < t_plan
    assert "bench_search" in run_all.OTHER_SCRIPTS


def test_cli_benchmark_runs_the_real_command():
    import bench_cli
    times = bench_cli.wall_times(["--version"], 1)
    assert len(times) == 1 and times[0] > 0
    assert bench_cli.import_seconds(["--version"]) > 0


def test_time_scaling_benchmark_runs_and_splits_plan_task(capsys):
    import bench_time_scaling as bts
    med = bts.main(quick=True)
    out = capsys.readouterr().out
    assert "time-scaling step" in out and "quick run" in out
    assert 0 < med["scaling_cpu"] < med["total_cpu"]
    assert med["rest_cpu"] > 0

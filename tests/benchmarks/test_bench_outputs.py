"""Smoke test of benchmarks/bench_outputs.py on a tiny plan: it times every default
file and reads the peak memory (no timing is asserted)."""

import sys
from pathlib import Path

BENCH = Path(__file__).resolve().parents[2] / "benchmarks"
sys.path.insert(0, str(BENCH))

import bench_outputs  # noqa: E402
import run_all  # noqa: E402


def test_write_once_times_every_default_file():
    from coopsim.outputs import DEFAULT_OUTPUTS
    plan, secs = bench_outputs.plan_example(20.0)
    assert plan.n_samples == 551 and secs > 0
    r = bench_outputs.write_once(plan)
    assert set(r["times"]) == {"trajectory.csv", "plan.json", "joints.npz", "joints.png",
                               "object.png", "drives.csv", "viewer.html"}
    assert len(DEFAULT_OUTPUTS) == 6
    assert all(v >= 0 for v in r["times"].values()) and r["total"] >= max(r["times"].values())
    assert r["sizes"]["trajectory.csv"] > 10_000
    # the kernel's high-water mark after a reset: at least what is resident now
    if r["peak"] > 0:
        assert r["peak"] >= 0.5 * r["rss_before"]


def test_run_all_runs_it():
    assert "bench_outputs" in run_all.OTHER_SCRIPTS

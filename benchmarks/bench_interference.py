"""Benchmark: capsule-pair distances per second and the interference check of Example 1.

Run: ``python benchmarks/bench_interference.py`` (``--quick`` for a short run). Prints
medians of several repeats (the machine is shared and noisy). Measures, asserts nothing.
"""

from __future__ import annotations

import statistics
import sys
import time
from pathlib import Path

import numpy as np

from coopsim.interference.distance import segment_distance_sq_components

ROOT = Path(__file__).resolve().parents[1]
EXAMPLE1 = ROOT / "examples" / "paper_example1.yaml"


def _median(fn, repeats):
    fn()
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def bench_kernel(M: int, repeats: int) -> float:
    """Segment-pair (capsule-pair) distances per second on ``M`` random pairs."""
    rng = np.random.default_rng(0)
    p1, d1, p2, d2 = (rng.normal(size=(3, M)) for _ in range(4))
    r = rng.uniform(0.01, 0.05, size=(2, M))

    def run():
        np.sqrt(segment_distance_sq_components(p1, d1, p2, d2)) - r[0] - r[1]
    dt = _median(run, repeats)
    print(f"capsule-pair distances: {M} pairs in {dt * 1e3:.1f} ms = {M / dt / 1e6:.1f} M/s")
    return M / dt


def bench_example1(repeats: int) -> float | None:
    """Wall time (s) of ``check_interference`` on the planned Example 1, or None."""
    try:
        from coopsim.fileio.task_file import load_task
        from coopsim.interference import check_interference
        from coopsim.planning.planner import plan_task
    except ImportError as exc:
        print(f"example 1: skipped ({exc})")
        return None
    if not EXAMPLE1.exists():
        print(f"example 1: skipped ({EXAMPLE1} not found)")
        return None
    plan = plan_task(load_task(EXAMPLE1), interference=False, dynamics=False)
    n_pairs = []

    def run():
        n_pairs.append(check_interference(plan).n_pairs_checked)
    dt = _median(run, repeats)
    print(f"example 1: check_interference on {plan.n_samples} samples, {n_pairs[-1]} capsule "
          f"pairs per sample: {dt * 1e3:.1f} ms")
    return dt


def main(quick: bool = False) -> dict:
    repeats = 3 if quick else 7
    M = 200_000 if quick else 2_000_000
    return {"pairs_per_s": bench_kernel(M, repeats), "example1_check_s": bench_example1(repeats)}


if __name__ == "__main__":
    main(quick="--quick" in sys.argv[1:])

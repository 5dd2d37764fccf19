"""Benchmark: capsule-pair distances per second and the interference check of Example 1.

Run: ``python benchmarks/bench_interference.py`` (``--quick`` for a short run). Prints
medians of several repeats (the machine is shared and noisy). Measures, asserts nothing.

Figures:

* the bare segment-segment kernel (:func:`segment_distance_sq_components`) on random
  capsule pairs, in million pairs per second;
* :func:`check_interference` on Example 1's cooperation phase (two Rhino XR-3 arms,
  the plan assembled as in ``bench_pipeline.py``) at 1 kHz and 10 kHz, per sample;
* the peak memory (tracemalloc, which numpy reports its buffers to) of the check alone
  at 100,000 samples, the plan being built before tracing starts.
"""

from __future__ import annotations

import statistics
import sys
import time
import tracemalloc
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))

from coopsim.interference.distance import segment_distance_sq_components  # noqa: E402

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
    print(f"capsule-pair distances (bare kernel): {M} pairs in {dt * 1e3:.1f} ms = "
          f"{M / dt / 1e6:.1f} M/s")
    return M / dt


def _example1():
    """``(workcell, path, q0, branches, api)`` of Example 1's cooperation phase, or None."""
    try:
        import bench_pipeline as bp
    except ImportError as exc:
        print(f"example 1: skipped ({exc})")
        return None
    api, missing = bp._api()
    if api is None or not EXAMPLE1.exists():
        print(f"example 1: skipped ({missing or EXAMPLE1.name + ' missing'})")
        return None
    _, wc, path, q0 = bp.example1_setup(api)
    branches = bp.coopsim_pipeline(api, wc, path, np.linspace(0.0, path.duration, 50), q0,
                                   interference=False)[4]
    return bp, api, wc, path, q0, branches


def _plan(setup, t):
    """The cooperation-phase plan on times ``t`` (as the pipeline benchmark builds it)."""
    bp, api, wc, path, q0, branches = setup
    qs = bp.coopsim_pipeline(api, wc, path, t, q0, branches, interference=False)[0]
    grasped = np.ones((len(t), len(wc.robots)), dtype=bool)
    return api["plan_from_joint_motion"](wc, t, qs, phase="cooperation",
                                         X_RP=path.evaluate(t).X, grasped=grasped)


def bench_example1(repeats: int, rates=(1_000, 10_000), n_memory: int = 100_000) -> dict:
    """Time per sample of ``check_interference`` at each rate; peak memory at ``n_memory``."""
    out = {}
    setup = _example1()
    if setup is None:
        return out
    from coopsim.interference import check_interference
    path = setup[3]
    for rate in rates:
        t = np.arange(0.0, path.duration + 0.5 / rate, 1.0 / rate)
        plan = _plan(setup, t)
        res = []

        def run(plan=plan, res=res):
            res.append(check_interference(plan))
        dt = _median(run, repeats)
        r = res[-1]
        print(f"example 1 at {rate / 1000:g} kHz: check_interference on {len(t)} samples, "
              f"{r.n_pairs_checked} capsule pairs per sample: {dt * 1e3:.1f} ms = "
              f"{dt / len(t) * 1e6:.2f} us per sample; min clearance "
              f"{r.min_clearance.value:.5f} m")
        out[f"{rate}Hz_s_per_sample"] = dt / len(t)
        del plan, res
    if n_memory:
        t = np.linspace(0.0, path.duration, n_memory)
        plan = _plan(setup, t)
        tracemalloc.start()
        try:
            t0 = time.perf_counter()
            check_interference(plan)
            dt = time.perf_counter() - t0
            peak = tracemalloc.get_traced_memory()[1]
        finally:
            tracemalloc.stop()
        print(f"example 1, {n_memory} samples: check_interference peak memory "
              f"{peak / 2**20:.1f} MiB ({peak / n_memory:.0f} B per sample), "
              f"{dt / n_memory * 1e6:.2f} us per sample (traced run)")
        out["peak_bytes"] = peak
    return out


def main(quick: bool = False) -> dict:
    repeats = 3 if quick else 7
    M = 200_000 if quick else 2_000_000
    rates = (100,) if quick else (1_000, 10_000)
    n_memory = 5_000 if quick else 100_000
    out = {"pairs_per_s": bench_kernel(M, repeats)}
    out.update(bench_example1(repeats, rates, n_memory))
    return out


if __name__ == "__main__":
    main(quick="--quick" in sys.argv[1:])

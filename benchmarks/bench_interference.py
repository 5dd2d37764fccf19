"""Benchmark: capsule-pair distances per second and the interference check of Example 1.

Run: ``python benchmarks/bench_interference.py`` (``--quick`` for a short run). Prints
medians of several repeats (the machine is shared and noisy). Measures, asserts nothing.

Figures:

* the bare segment-segment kernel (:func:`segment_distance_sq_components`) on random
  capsule pairs, in million pairs per second;
* the exact solid kernels (box-box, capsule-box with overlap depths, capsule-cylinder,
  and the coal call for a cylinder's overlap depth), distances per second;
* the check on each shipped example as ``coopsim run`` does it, at the samples only
  and with the motion between them (continuous, the default), per sample;
* :func:`check_interference` on Example 1's cooperation phase (two Rhino XR-3 arms,
  the plan assembled as in ``bench_pipeline.py``) at 1 kHz and 10 kHz, per sample, at
  the samples only and continuous;
* the peak memory (tracemalloc, which numpy reports its buffers to) of the check alone
  at 100,000 samples, the plan being built before tracing starts.

``--examples [--rate 10000] [--repeats 3]``: the interference stage on every shipped
example at that rate (:func:`bench_examples`; Example 1 at 10 kHz has 275,001 samples).

``--stage [--sizes 200,27000,275000] [--repeats 3]``: the interference stage as ``coopsim
run`` runs it on Example 1's whole plan at those sizes, the compiled kernel and the numpy
twin interleaved in one process, CPU and wall time (:func:`bench_stage`); at 200 samples
the whole call (the fixed cost a layout-search candidate pays).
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
        for continuous in (False, True):
            res = []

            def run(plan=plan, res=res, continuous=continuous):
                res.append(check_interference(plan, continuous=continuous))
            dt = _median(run, repeats)
            r = res[-1]
            how = "samples and between" if continuous else "samples only"
            print(f"example 1 at {rate / 1000:g} kHz ({how}): check_interference on "
                  f"{len(t)} samples, {r.n_pairs_checked} pairs per sample: "
                  f"{dt * 1e3:.1f} ms = {dt / len(t) * 1e6:.2f} us per sample; min clearance "
                  f"{r.min_clearance.value:.5f} m; {r.n_between_evaluated} configurations "
                  f"evaluated between samples")
            key = "" if continuous else "_samples_only"
            out[f"{rate}Hz_s_per_sample{key}"] = dt / len(t)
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


def bench_shipped(repeats: int) -> dict:
    """The check as ``coopsim run`` does it on each shipped example (its own rate), at the
    samples only and with the motion between them."""
    from coopsim.fileio.task_file import load_task
    from coopsim.interference import check_interference
    from coopsim.planning.planner import plan_task
    out = {}
    for name in ("paper_example1", "paper_example2", "three_robots"):
        plan = plan_task(load_task(ROOT / "examples" / f"{name}.yaml"), interference=False,
                         dynamics=False)
        N = len(plan.t)
        per = {}
        for continuous in (False, True):
            res = []

            def run(plan=plan, res=res, continuous=continuous):
                res.append(check_interference(plan, continuous=continuous))
            per[continuous] = _median(run, repeats) / N
        r = res[-1]
        print(f"{name} ({N} samples): check {per[False] * 1e6:.2f} us per sample at the "
              f"samples, {per[True] * 1e6:.2f} with the motion between them "
              f"({per[True] / per[False]:.2f}x, {r.n_between_evaluated} configurations "
              f"evaluated between samples)")
        out[f"{name}_s_per_sample_samples_only"] = per[False]
        out[f"{name}_s_per_sample"] = per[True]
    return out


def bench_solids(M: int, repeats: int) -> dict:
    """Exact solid distances per second: box-box, capsule-box (half overlapping: the
    separating-axis depth), capsule-cylinder apart (golden section), and the coal call
    used for a cylinder's penetration depth."""
    from scipy.spatial.transform import Rotation

    from coopsim.interference.distance import segment_aabb_distance_components
    from coopsim.interference.solids import (box_box_distance, capsule_cylinder_penetration,
                                             segment_cylinder_distance)
    rng = np.random.default_rng(1)
    out = {}
    R = Rotation.random(M, random_state=2).as_matrix()
    c = rng.uniform(-0.4, 0.4, (M, 3))
    hA, hB = np.array([0.1, 0.05, 0.2]), np.array([0.15, 0.1, 0.08])
    p = rng.uniform(-0.3, 0.3, (3, M))
    q = rng.uniform(-0.3, 0.3, (3, M))
    cases = {
        "box_box": lambda: box_box_distance(R, c, hA, hB),
        "capsule_box": lambda: segment_aabb_distance_components(p, q, hB),
        "capsule_cylinder": lambda: segment_cylinder_distance(p * 2, q * 2, 0.12, 0.15),
    }
    for name, fn in cases.items():
        dt = _median(fn, repeats)
        print(f"{name.replace('_', '-')} distances: {M} in {dt * 1e3:.1f} ms = "
              f"{M / dt / 1e6:.2f} M/s")
        out[f"{name}_per_s"] = M / dt
    m = min(M, 2000)
    X = np.tile(np.eye(4), (m, 1, 1))
    u = rng.normal(size=(m, 3))
    a = p[:, :m].T
    b = a + 0.2 * u / np.linalg.norm(u, axis=1)[:, None]     # links: one length
    dt = _median(lambda: capsule_cylinder_penetration(a, b, 0.02, X, 0.12, 0.3), repeats)
    print(f"capsule-cylinder through coal (overlap depth): {m} in {dt * 1e3:.1f} ms = "
          f"{m / dt / 1e3:.0f} k/s")
    out["coal_capsule_cylinder_per_s"] = m / dt
    return out


def _task_at(n_samples: int):
    """Example 1's whole task (every phase) with its rate set so that the plan has
    ``n_samples``, planned without interference and dynamics: ``(plan, seconds)``."""
    import dataclasses

    from coopsim.fileio.task_file import load_task
    from coopsim.planning.planner import plan_task
    task = load_task(EXAMPLE1)
    probe = plan_task(task, interference=False, dynamics=False)
    task = dataclasses.replace(task, rate=(n_samples - 1) / float(probe.t[-1]))
    return plan_task(task, interference=False, dynamics=False)


def bench_stage(sizes=(200, 27_000, 275_000), repeats: int = 3) -> dict:
    """The interference stage as ``coopsim run`` runs it (``check_interference`` with the
    check between samples) on Example 1's whole plan at each size, the compiled kernel
    and its numpy twin side by side in this process (``COOPSIM_NATIVE`` switched per
    call, interleaved): CPU time (``time.process_time``) and wall time per sample, the
    median and range of ``repeats``; at 200 samples the whole call (its fixed cost)."""
    import os

    from coopsim import _native
    from coopsim.interference import check_interference
    out = {}
    for n in sizes:
        plan = _task_at(n)
        N = len(plan.t)
        rows = {"1": [], "0": []}
        reps = repeats if N > 1000 else max(repeats, 21)
        check_interference(plan)                                  # first touches
        for _ in range(reps):
            for mode in ("1", "0"):
                os.environ["COOPSIM_NATIVE"] = mode
                c0, w0 = time.process_time(), time.perf_counter()
                check_interference(plan)
                rows[mode].append((time.process_time() - c0, time.perf_counter() - w0))
        os.environ.pop("COOPSIM_NATIVE", None)
        load = os.getloadavg()[0]
        for mode, name in (("1", _native.kind()), ("0", "numpy")):
            cpu = sorted(r[0] for r in rows[mode])
            wall = sorted(r[1] for r in rows[mode])
            unit, scale = ("ms per call", 1e3) if N <= 1000 else ("us per sample", 1e6 / N)
            print(f"stage, example 1 at {N} samples ({name if mode == '1' else 'numpy'}): "
                  f"CPU {statistics.median(cpu) * scale:.2f} ({cpu[0] * scale:.2f}-"
                  f"{cpu[-1] * scale:.2f}) {unit}, wall {statistics.median(wall) * scale:.2f} "
                  f"({wall[0] * scale:.2f}-{wall[-1] * scale:.2f}), load {load:.1f}",
                  flush=True)
            out[f"stage_{N}_{'native' if mode == '1' else 'numpy'}_cpu_s"] = \
                statistics.median(cpu)
        c1 = statistics.median(r[0] for r in rows["1"])
        c0 = statistics.median(r[0] for r in rows["0"])
        print(f"  compiled / numpy CPU time at {N} samples: {c0 / c1:.2f}x faster")
        del plan
    return out


def bench_examples(rate: float = 10_000.0, repeats: int = 3) -> dict:
    """The interference stage as ``plan_task`` runs it (``check_interference`` with the
    check between samples and the witness points asked for, not read) on every shipped
    example at ``rate``: the plan built once without interference, then ``repeats``
    timed checks after one untimed; wall time, the range over the runs, and the load."""
    import dataclasses
    import os

    from coopsim.fileio.task_file import load_task
    from coopsim.interference import check_interference
    from coopsim.pipeline import plan_task
    out = {}
    for path in sorted((ROOT / "examples").glob("*.yaml")):
        task = dataclasses.replace(load_task(path), rate=float(rate))
        plan = plan_task(task, interference=False, dynamics=False, report=False)
        N = len(plan.t)
        check_interference(plan)
        times = []
        for _ in range(repeats):
            t0 = time.perf_counter()
            check_interference(plan)
            times.append(time.perf_counter() - t0)
        times.sort()
        print(f"stage, {path.name} at {N} samples: {statistics.median(times):.3f} s "
              f"({times[0]:.3f}-{times[-1]:.3f}) = {times[0] / N * 1e6:.2f}-"
              f"{times[-1] / N * 1e6:.2f} us per sample, load {os.getloadavg()[0]:.1f}",
              flush=True)
        out[f"examples_{path.stem}_s"] = statistics.median(times)
        del plan
    return out


def main(quick: bool = False) -> dict:
    repeats = 3 if quick else 7
    M = 200_000 if quick else 2_000_000
    rates = (100,) if quick else (1_000, 10_000)
    n_memory = 5_000 if quick else 100_000
    out = {"pairs_per_s": bench_kernel(M, repeats)}
    out.update(bench_solids(M // 10, repeats))
    out.update(bench_shipped(repeats))
    out.update(bench_example1(repeats, rates, n_memory))
    return out


if __name__ == "__main__":
    from _harness import exit_on_help
    exit_on_help(__doc__)
    if "--stage" in sys.argv[1:]:
        # python bench_interference.py --stage [--sizes 200,27000,275000] [--repeats 3]
        args = sys.argv[1:]
        sizes = (tuple(int(v) for v in args[args.index("--sizes") + 1].split(","))
                 if "--sizes" in args else (200, 27_000, 275_000))
        reps = int(args[args.index("--repeats") + 1]) if "--repeats" in args else 3
        bench_stage(sizes, reps)
    elif "--examples" in sys.argv[1:]:
        # python bench_interference.py --examples [--rate 10000] [--repeats 3]
        args = sys.argv[1:]
        rate = float(args[args.index("--rate") + 1]) if "--rate" in args else 10_000.0
        reps = int(args[args.index("--repeats") + 1]) if "--repeats" in args else 3
        bench_examples(rate, reps)
    else:
        main(quick="--quick" in sys.argv[1:])

"""Benchmark: the automatic time scaling of Example 1 (``paper_example1_fastest.yaml``:
``time_scaling: optimal`` on every motion, all constraints: joint speeds, accelerations,
torques with the shared load) at 1 kHz, against the rest of ``plan_task``.

Run: ``python benchmarks/bench_time_scaling.py``. Prints the median of several runs of
the time-scaling step (geometry of every path, torque coefficients, the S(t) fit and
TOPP-RA, the sampled checks at the plan rate other than the phase's own evaluation,
which the plan reuses) and of everything else ``plan_task`` does (the phases' inverse
kinematics and status bits, interference, dynamics, report). Issue 16 asks the first to
cost less than the second. Both in CPU time of this process (``time.process_time``, with
one BLAS thread), so that other work on a shared machine does not enter the figures; the
wall times are printed too.
"""

from __future__ import annotations

import contextlib
import os
import statistics
import time
from pathlib import Path

EXAMPLE = Path(__file__).resolve().parents[1] / "examples" / "paper_example1_fastest.yaml"
REPEATS = 5


def main(quick: bool = False, rate: int = 1000) -> dict[str, float]:
    try:
        from threadpoolctl import threadpool_limits
    except ImportError:                       # only the bench environment has it
        threadpool_limits = None
    import coopsim.planning.planner as planner
    from coopsim.fileio.task_file import load_task_text

    rate = 100 if quick else rate
    text = EXAMPLE.read_text().replace("rate: 100 ", f"rate: {rate} ")
    task = load_task_text(text, str(EXAMPLE), base_dir=EXAMPLE.parent)
    runs = {"scaling_cpu": [], "rest_cpu": [], "total_cpu": [], "total_wall": []}
    with (threadpool_limits(1) if threadpool_limits else contextlib.nullcontext()):
        plan = _runs(planner, task, quick, runs)
    med = {k: statistics.median(v) for k, v in runs.items()}
    n = plan.n_samples
    print(f"Example 1 fastest (time_scaling: optimal everywhere) at {rate} Hz: {n} samples, "
          f"{plan.t[-1]:.2f} s of motion, feasible={plan.feasible}, "
          f"{len(plan.time_scaling)} motions timed")
    print(f"  time-scaling step            {med['scaling_cpu'] * 1e3:8.1f} ms CPU")
    print(f"  rest of plan_task            {med['rest_cpu'] * 1e3:8.1f} ms CPU")
    print(f"  plan_task in all             {med['total_cpu'] * 1e3:8.1f} ms CPU, "
          f"{med['total_wall'] * 1e3:8.1f} ms wall")
    ok = med["scaling_cpu"] < med["rest_cpu"]
    print(f"  target (issue 16): time scaling < rest of plan_task: "
          f"{'met' if ok else 'NOT met'} (ratio {med['scaling_cpu'] / med['rest_cpu']:.2f})"
          + ("" if not quick else " [quick run: 100 Hz, not judged]"))
    return med


def _runs(planner, task, quick, runs):
    clock = planner.time.perf_counter
    planner.time.perf_counter = time.process_time        # the planner's own split, in CPU
    try:
        planner.plan_task(task)                          # warm-up (imports toppra)
        for _ in range(2 if quick else REPEATS):
            w0, c0 = time.perf_counter(), time.process_time()
            plan = planner.plan_task(task)
            cpu, wall = time.process_time() - c0, time.perf_counter() - w0
            ts = plan.report["timings"]["time_scaling_s"]
            runs["scaling_cpu"].append(ts)
            runs["rest_cpu"].append(cpu - ts)
            runs["total_cpu"].append(cpu)
            runs["total_wall"].append(wall)
    finally:
        planner.time.perf_counter = clock
    return plan


if __name__ == "__main__":
    from _harness import exit_on_help
    exit_on_help(__doc__)
    os.environ.setdefault("OMP_NUM_THREADS", "1")
    main()

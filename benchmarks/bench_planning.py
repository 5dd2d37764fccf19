"""Benchmark: plan the paper's Example 1, the whole task (all six phases), at 1 kHz.

Run: ``python benchmarks/bench_planning.py``. Prints the median of several runs of
``plan_task`` split into its steps (kinematic planning with the status bits,
interference, dynamics), per task and per sample. Issue 4 asks the kinematic planning
of Example 1 at 1 kHz to take well under a second.
"""

from __future__ import annotations

import statistics
import time
from pathlib import Path

from coopsim.fileio.task_file import load_task_text
from coopsim.planning.planner import plan_task

EXAMPLE = Path(__file__).resolve().parents[1] / "examples" / "paper_example1.yaml"
REPEATS = 5


def main(quick: bool = False, rate: int = 1000) -> dict[str, float]:
    rate = 50 if quick else rate
    text = EXAMPLE.read_text().replace("rate: 100", f"rate: {rate}")
    task = load_task_text(text, str(EXAMPLE), base_dir=EXAMPLE.parent)
    plan_task(task)  # warm-up
    runs = {"kinematics_s": [], "interference_s": [], "dynamics_s": [], "total_s": []}
    n = 0
    for _ in range(2 if quick else REPEATS):
        t0 = time.perf_counter()
        plan = plan_task(task)
        runs["total_s"].append(time.perf_counter() - t0)
        for k, v in plan.report["timings"].items():
            runs[k].append(v)
        n = plan.n_samples
    med = {k: statistics.median(v) for k, v in runs.items()}
    print(f"Example 1, whole task at {rate} Hz: {n} samples, {plan.t[-1]:.2f} s of motion, "
          f"feasible={plan.feasible}")
    for k, label in (("kinematics_s", "kinematic planning + status bits"),
                     ("interference_s", "interference check"),
                     ("dynamics_s", "dynamics (load sharing, RNEA, torque bits)"),
                     ("total_s", "plan_task in all")):
        print(f"  {label:45s} {med[k] * 1e3:8.1f} ms  ({med[k] / n * 1e6:6.2f} us/sample)")
    return med


if __name__ == "__main__":
    from _harness import exit_on_help
    exit_on_help(__doc__)
    main()

"""The dynamics stage of ``plan_task`` on the paper's Example 1 (issue 15).

Example 1 (``examples/paper_example1.yaml``, two Rhino XR-3 arms, interference and
dynamics on, as ``coopsim run`` does) at 1 kHz and 10 kHz:

- ``plan_task`` CPU time per sample and the share of it spent in
  ``evaluate_dynamics`` (the planner's own ``timings["dynamics_s"]``, CPU clock);
- side by side in this process, on the plan's own joint trajectories: the dynamics
  stage with today's kernels (compiled RNEA, load sharing solved once per grasp set)
  against the previous way (numpy RNEA, one pseudo-inverse per sample), and its parts.

Run alone: ``python benchmarks/bench_dynamics.py [--quick] [--repeats R]``.
"""

from __future__ import annotations

import argparse
import contextlib
import importlib
import os
import statistics
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
EXAMPLE = ROOT / "examples" / "paper_example1.yaml"


def _task(rate):
    from coopsim.fileio.task_file import load_task_text
    text = EXAMPLE.read_text().replace("rate: 100 ", f"rate: {rate} ")
    return load_task_text(text, str(EXAMPLE), base_dir=EXAMPLE.parent)


def _cpu(fn, repeats):
    out = []
    for _ in range(repeats):
        c0 = time.process_time()
        fn()
        out.append(time.process_time() - c0)
    return out


@contextlib.contextmanager
def _previous_way():
    """The dynamics stage as it was before the compiled RNEA and the per-grasp-set load
    sharing: numpy RNEA (on compiled joint frames) and the per-sample pseudo-inverse."""
    load = importlib.import_module("coopsim.dynamics.load")
    rnea = importlib.import_module("coopsim.dynamics.rnea")
    ev = importlib.import_module("coopsim.dynamics.evaluate")
    saved = (getattr(rnea, "_native_rnea", None), ev.share_load)
    if saved[0] is not None:
        rnea._native_rnea = lambda *a, **k: None
    if hasattr(load, "share_load_per_sample"):
        ev.share_load = load.share_load_per_sample
    try:
        yield
    finally:
        if saved[0] is not None:
            rnea._native_rnea = saved[0]
        ev.share_load = saved[1]


def main(quick: bool = False, repeats: int = 5) -> None:
    import numpy as np

    import coopsim.planning.planner as planner
    from coopsim import _native
    ev = importlib.import_module("coopsim.dynamics.evaluate")
    rnea = importlib.import_module("coopsim.dynamics.rnea")

    print(f"kernels: {_native.status()}")
    print(f"load: {os.getloadavg()[0]:.2f} {os.getloadavg()[1]:.2f} {os.getloadavg()[2]:.2f}")
    rates = (100,) if quick else (1000, 10000)
    clock = planner.time.perf_counter
    planner.time.perf_counter = time.process_time        # the planner's split, in CPU
    try:
        for rate in rates:
            task = _task(rate)
            plan = planner.plan_task(task)                 # warm-up
            N = plan.n_samples
            tot, dyn = [], []
            for _ in range(repeats):
                c0 = time.process_time()
                plan = planner.plan_task(task)
                tot.append(time.process_time() - c0)
                dyn.append(plan.report["timings"]["dynamics_s"])
            share = [d / t for d, t in zip(dyn, tot)]
            print(f"Example 1 at {rate} Hz: {N} samples, feasible={plan.feasible}")
            print(f"  plan_task      {min(tot) / N * 1e6:7.2f}-{max(tot) / N * 1e6:7.2f} us/sample"
                  f" CPU (median {statistics.median(tot):.3f} s)")
            print(f"  dynamics stage {min(dyn) / N * 1e6:7.2f}-{max(dyn) / N * 1e6:7.2f} us/sample"
                  f", share {min(share):.1%}-{max(share):.1%} of plan_task")
            # side by side on this plan: the stage now and the previous way
            now = _cpu(lambda: ev.evaluate_dynamics(plan), repeats)
            with _previous_way():
                before = _cpu(lambda: ev.evaluate_dynamics(plan), repeats)
            print(f"  evaluate_dynamics now {statistics.median(now) / N * 1e6:7.2f} us/sample,"
                  f" previous way {statistics.median(before) / N * 1e6:7.2f} us/sample"
                  f" (ratio {statistics.median(before) / statistics.median(now):.1f}x)")
            # the parts, per robot-sample
            for rt, rp in zip(plan.robots, plan.workcell.robots):
                m = rp.model
                args = (m, rt.q, rt.qd, rt.qdd, np.array([0.0, 0.0, -9.81]))
                t_c = statistics.median(_cpu(lambda: rnea.inverse_dynamics(*args), repeats))
                with _previous_way():
                    t_n = statistics.median(_cpu(lambda: rnea.inverse_dynamics(*args), repeats))
                print(f"  {rt.name}: inverse_dynamics compiled {t_c / N * 1e9:7.0f} ns/sample,"
                      f" numpy {t_n / N * 1e9:7.0f} ns/sample ({t_n / t_c:.1f}x)")
            obj = plan.workcell.object
            W = ev.object_wrench(obj.mass, obj.com, obj.inertia, plan.X_RP, plan.V_RP,
                                 plan.A_RP, plan.workcell.gravity)
            gw = ev._grasp_weights(plan, None)
            X_PT = [rp.X_PT for rp in plan.workcell.robots]
            load = importlib.import_module("coopsim.dynamics.load")
            t_new = statistics.median(_cpu(lambda: load.share_load(W, plan.X_RP, X_PT,
                                                                   weights=gw), repeats))
            if hasattr(load, "share_load_per_sample"):
                t_old = statistics.median(_cpu(lambda: load.share_load_per_sample(
                    W, plan.X_RP, X_PT, weights=gw), repeats))
                print(f"  share_load per grasp set {t_new / N * 1e9:7.0f} ns/sample, "
                      f"per-sample pseudo-inverse {t_old / N * 1e9:7.0f} ns/sample "
                      f"({t_old / t_new:.1f}x)")
            else:
                print(f"  share_load {t_new / N * 1e9:7.0f} ns/sample")
    finally:
        planner.time.perf_counter = clock
    print(f"load after: {os.getloadavg()[0]:.2f}")


if __name__ == "__main__":
    os.environ.setdefault("OMP_NUM_THREADS", "1")
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--repeats", type=int, default=5)
    a = ap.parse_args()
    sys.exit(main(a.quick, a.repeats))

"""The dynamics stage of ``plan_task`` on the paper's Example 1 (issue 15).

Example 1 (``examples/paper_example1.yaml``, two Rhino XR-3 arms) planned at 1 kHz and
10 kHz (27,501 and 275,001 samples), then, side by side in this process on that plan
(interleaved rounds, CPU time):

- ``evaluate_dynamics`` with the compiled kernels (object load and sharing:
  ``_native/load_share.c``; RNEA with drive terms: ``_native/rnea.c``), blocks of
  ``evaluate.BLOCK`` samples;
- the same with ``COOPSIM_NATIVE=0`` (the numpy twins);
- the memory the stage allocates (``tracemalloc`` peak during one run, and what it keeps:
  the result arrays), per sample;
- when pinocchio is importable (``.venv-bench``): for the same two robots and the
  plan's own joint trajectories and tool wrenches, a Python loop of ``pin.rnea`` per
  sample (external forces built beforehand), and of ``forwardKinematics`` +
  ``computeJointJacobians`` + ``rnea`` (the per-sample loop the whole-pipeline target
  of issue 15 is set against), on a slice of the samples; the torques are checked
  against coopsim's (friction off, rotor inertia as pinocchio's armature).

Run alone: ``python benchmarks/bench_dynamics.py [--quick] [--repeats R] [--rates 1000,10000]``.
"""

from __future__ import annotations

import argparse
import contextlib
import gc
import importlib
import os
import statistics
import sys
import time
import tracemalloc
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
EXAMPLE = ROOT / "examples" / "paper_example1.yaml"
sys.path.insert(0, str(Path(__file__).resolve().parent))


def _task(rate):
    from coopsim.fileio.task_file import load_task_text
    text = EXAMPLE.read_text().replace("rate: 100 ", f"rate: {rate} ")
    return load_task_text(text, str(EXAMPLE), base_dir=EXAMPLE.parent)


@contextlib.contextmanager
def _switch(value):
    from coopsim import _native
    old = os.environ.get(_native.ENV_SWITCH)
    os.environ[_native.ENV_SWITCH] = value
    try:
        yield
    finally:
        if old is None:
            del os.environ[_native.ENV_SWITCH]
        else:
            os.environ[_native.ENV_SWITCH] = old


def _clear(plan):
    plan.dynamics = None
    for r in plan.robots:
        r.tau = None
    gc.collect()


def _stage_cpu(ev, plan):
    _clear(plan)
    c0 = time.process_time()
    ev.evaluate_dynamics(plan)
    return time.process_time() - c0


def _stage_memory(ev, plan):
    """(peak, kept) bytes allocated by one run of the stage (tracemalloc: numpy arrays
    are traced)."""
    _clear(plan)
    tracemalloc.start()
    base = tracemalloc.get_traced_memory()[0]
    ev.evaluate_dynamics(plan)
    cur, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    return peak - base, cur - base


def _pinocchio_rows(pin, plan, n_loop, repeats):
    """Per-sample times of pinocchio loops over the plan's first ``n_loop`` samples of
    cooperation (both robots), and the largest torque difference to coopsim's."""
    import numpy as np

    from coopsim.dynamics.rnea import inverse_dynamics
    from rnea_vs_pinocchio import pinocchio_rnea, pinocchio_setup

    grasped = np.all([r.grasped for r in plan.robots], axis=0)
    idx = np.flatnonzero(grasped)[:n_loop]
    if not len(idx):
        idx = np.arange(min(n_loop, plan.n_samples))
    wR = plan.dynamics.load.wrench_R
    g_R = np.asarray(plan.workcell.gravity, dtype=float)
    setups, diff = [], 0.0
    for i, (rt, rp) in enumerate(zip(plan.robots, plan.workcell.robots)):
        R_BR = np.asarray(rp.X_RB, dtype=float)[:3, :3].T
        f = -np.concatenate([wR[idx, i, :3] @ R_BR.T, wR[idx, i, 3:] @ R_BR.T], axis=1)
        q, qd, qdd = rt.q[idx], rt.qd[idx], rt.qdd[idx]
        g = R_BR @ g_R
        pm, data, fexts = pinocchio_setup(pin, rp.model, q, g, f)
        tau_pin = pinocchio_rnea(pin, pm, data, q, qd, qdd, fexts)
        tau = inverse_dynamics(rp.model, q, qd, qdd, g, f_tool=f, friction=False)
        diff = max(diff, float(np.abs(tau - tau_pin).max()))
        setups.append((pm, data, fexts, q, qd, qdd))

    def rnea_loop():
        for pm, data, fexts, q, qd, qdd in setups:
            pinocchio_rnea(pin, pm, data, q, qd, qdd, fexts)

    def fk_jac_rnea_loop():
        for pm, data, fexts, q, qd, qdd in setups:
            for k in range(len(q)):
                pin.forwardKinematics(pm, data, q[k])
                pin.computeJointJacobians(pm, data, q[k])
                pin.rnea(pm, data, q[k], qd[k], qdd[k], fexts[k])

    out = {}
    for name, fn in (("rnea", rnea_loop), ("fk+jac+rnea", fk_jac_rnea_loop)):
        ts = []
        for _ in range(repeats):
            c0 = time.process_time()
            fn()
            ts.append((time.process_time() - c0) / len(idx))
        out[name] = ts
    return out, diff, len(idx)


def main(quick: bool = False, repeats: int = 5, rates=(1000, 10000)) -> None:
    from coopsim import _native
    from coopsim.planning.planner import plan_phases

    ev = importlib.import_module("coopsim.dynamics.evaluate")
    print(f"kernels: {_native.status()}; block {ev.BLOCK} samples")
    print(f"load: {' '.join(f'{v:.2f}' for v in os.getloadavg())}")
    if quick:
        rates, repeats = (100,), min(repeats, 2)
    try:
        import pinocchio as pin
    except ImportError:
        pin = None
    for rate in rates:
        plan = plan_phases(_task(rate))
        N = plan.n_samples
        ev.evaluate_dynamics(plan)                          # warm-up
        comp, nump = [], []
        for _ in range(repeats):                            # interleaved rounds
            comp.append(_stage_cpu(ev, plan) / N * 1e6)
            with _switch("0"):
                nump.append(_stage_cpu(ev, plan) / N * 1e6)
        peak, kept = _stage_memory(ev, plan)
        print(f"Example 1 at {rate} Hz: {N:,} samples, load {os.getloadavg()[0]:.1f}")
        print(f"  evaluate_dynamics compiled {min(comp):6.2f}-{max(comp):6.2f} us/sample "
              f"(median {statistics.median(comp):.2f}), numpy twins "
              f"{min(nump):6.2f}-{max(nump):6.2f} (median {statistics.median(nump):.2f}, "
              f"{statistics.median(nump) / statistics.median(comp):.1f}x)")
        print(f"  memory of the stage: peak {peak / N:5.0f} B/sample, kept (results) "
              f"{kept / N:5.0f} B/sample")
        if pin is None:
            print("  pinocchio loops: skipped (pinocchio, PyPI pin, not importable)")
            continue
        ev.evaluate_dynamics(plan)
        loops, diff, n_loop = _pinocchio_rows(pin, plan, 500 if quick else 3000, repeats)
        for name, ts in loops.items():
            us = [t * 1e6 for t in ts]
            print(f"  pinocchio {name:11s} loop, both robots: {min(us):6.2f}-{max(us):6.2f}"
                  f" us/sample (median {statistics.median(us):.2f}, {n_loop} samples; "
                  f"coopsim's whole stage is {statistics.median(us) / statistics.median(comp):.1f}x"
                  f" faster)")
        print(f"  torques vs pinocchio (friction off): max |diff| {diff:.2e} N m")
    print(f"load after: {os.getloadavg()[0]:.2f}")


if __name__ == "__main__":
    os.environ.setdefault("OMP_NUM_THREADS", "1")
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--rates", default="1000,10000")
    a = ap.parse_args()
    sys.exit(main(a.quick, a.repeats, tuple(int(r) for r in a.rates.split(","))))

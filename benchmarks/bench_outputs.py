"""Writing the outputs of a long plan: ``coopsim run``'s default files of the paper's
Example 1 at 10 kHz (275,001 samples), timed apart from planning.

Target (issue: outputs that scale): all default outputs (trajectory.csv, plan.json,
joints.npz, drives.csv, joints.png, object.png, viewer.html) written in <= 10 s with
<= 1 GB peak memory. Reported: the time of each file, the total, the peak resident
memory while writing (the kernel's high-water mark, reset after planning through
``/proc/self/clear_refs``) and how much of it the plan itself holds. Planning time is
printed too, but is not part of the target. The CPU time of the writing is printed
beside the wall time: on a loaded machine the wall time includes the waits for a core.

    python benchmarks/bench_outputs.py [--quick] [--rate HZ] [--repeats K] [--plan FILE]

``--quick``: 1 kHz. ``--plan FILE``: a pickled plan to reuse (written when missing), to
time the writers again without planning again.
"""

from __future__ import annotations

import argparse
import os
import pickle
import statistics
import sys
import tempfile
import time
from pathlib import Path

TARGET_S = 10.0
TARGET_PEAK_BYTES = 1 << 30


def _status_kib(key: str) -> int:
    with open("/proc/self/status") as fh:
        for line in fh:
            if line.startswith(key + ":"):
                return int(line.split()[1])
    return -1


def reset_peak() -> bool:
    """Reset the peak resident size (VmHWM) to the current one; False if not possible."""
    try:
        with open("/proc/self/clear_refs", "w") as fh:
            fh.write("5")
        return True
    except OSError:
        return False


def plan_example(rate: float):
    import coopsim
    from coopsim.fileio.examples import example_file

    task = coopsim.load_task(example_file("paper_example1"))
    import dataclasses
    task = dataclasses.replace(task, rate=float(rate))
    t0 = time.perf_counter()
    plan = coopsim.plan_task(task)
    return plan, time.perf_counter() - t0


def write_once(plan, outputs=None) -> dict:
    """Write the default outputs into a temporary folder; per-file seconds, total,
    peak memory (bytes) while writing, sizes."""
    from coopsim.outputs import DEFAULT_OUTPUTS, write_outputs

    times = {}
    state = {"name": None, "t": None}

    def progress(stage, done, total):
        now = time.perf_counter()
        if state["name"] is not None:
            times[state["name"]] = now - state["t"]
        state["name"], state["t"] = (None, None) if stage == "done" else (stage, now)

    with tempfile.TemporaryDirectory(prefix="bench-outputs-") as out:
        rss0 = _status_kib("VmRSS") * 1024
        reset_ok = reset_peak()
        t0 = time.perf_counter()
        c0 = time.process_time()
        files = write_outputs(plan, out, outputs=list(outputs or DEFAULT_OUTPUTS),
                              progress=progress)
        total = time.perf_counter() - t0
        cpu = time.process_time() - c0
        peak = _status_kib("VmHWM") * 1024 if reset_ok else -1
        sizes = {Path(f).name: Path(f).stat().st_size for f in files}
    return {"times": times, "total": total, "cpu": cpu, "peak": peak, "rss_before": rss0,
            "sizes": sizes}


def main(quick: bool = False, rate: float | None = None, repeats: int | None = None,
         plan_file: str | None = None) -> None:
    rate = rate or (1000.0 if quick else 10000.0)
    repeats = repeats or (1 if quick else 3)
    plan = None
    if plan_file and Path(plan_file).exists():
        with open(plan_file, "rb") as fh:
            plan = pickle.load(fh)
        print(f"plan read from {plan_file}: {plan.n_samples} samples")
    if plan is None:
        plan, secs = plan_example(rate)
        print(f"planned Example 1 at {rate:g} Hz: {plan.n_samples} samples in {secs:.1f} s "
              f"(not part of the target)")
        if plan_file:
            with open(plan_file, "wb") as fh:
                pickle.dump(plan, fh)
    runs = [write_once(plan) for _ in range(repeats)]
    try:
        load = os.getloadavg()[0]
    except OSError:
        load = float("nan")
    names = list(runs[0]["times"])
    print(f"writing the default outputs, {repeats} run(s), load {load:.1f}:")
    for nm in names:
        ts = [r["times"].get(nm, float("nan")) for r in runs]
        print(f"  {nm:15s} {min(ts):6.2f}-{max(ts):6.2f} s  "
              f"{runs[0]['sizes'].get(nm, 0) / 1e6:7.1f} MB")
    tot = [r["total"] for r in runs]
    peaks = [r["peak"] for r in runs]
    print(f"  total           {min(tot):6.2f}-{max(tot):6.2f} s (median "
          f"{statistics.median(tot):.2f}); target <= {TARGET_S:g} s: "
          f"{'met' if statistics.median(tot) <= TARGET_S else 'NOT met'}")
    cpus = [r["cpu"] for r in runs]
    print(f"  CPU time        {min(cpus):6.2f}-{max(cpus):6.2f} s (this process; on a "
          f"shared machine the wall time above also holds the waits for a core)")
    if min(peaks) > 0:
        held = runs[0]["rss_before"]
        print(f"  peak memory while writing {max(peaks) / 2**30:.2f} GiB (the plan and "
              f"the interpreter hold {held / 2**30:.2f} GiB before writing); target <= "
              f"1 GiB: {'met' if max(peaks) <= TARGET_PEAK_BYTES else 'NOT met'}")
    else:
        print("  peak memory: /proc/self/clear_refs not writable here, not measured")


if __name__ == "__main__":
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--rate", type=float, default=None)
    ap.add_argument("--repeats", type=int, default=None)
    ap.add_argument("--plan", default=None)
    a = ap.parse_args()
    main(quick=a.quick, rate=a.rate, repeats=a.repeats, plan_file=a.plan)
    sys.exit(0)

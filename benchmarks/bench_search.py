"""Benchmark: layout search throughput on the paper's Example 1 at the screening rate.

Run: ``python benchmarks/bench_search.py [--quick]``. Measures candidates screened per
second (10 samples/s, every check on: reach, limits, interference, torques):

1. one core, in this process (``layout.evaluate.evaluate_batch``, no Dask), with the
   time split into loading the candidate's task and planning it;
2. a local Dask cluster of one worker process (``coopsim.search``), screening only;
3. a local Dask cluster with one worker per core;
4. the whole search of a 1,000-candidate grid on all cores, wall time from the call to
   the result (cluster start, screening, the exact re-plan of the best at the file's
   100 samples/s).

Side by side in one run (alternating, best of 3 each; ``--compare`` runs only these):

5. the screen's shortcut: CPU time per candidate with the continuous check stopped at
   the first violation known (``plan_task(..., first_violation_only=True)``, the
   default) and with the full continuous check (the rows are compared: identical);
6. a local cluster of one worker per core started, its workers ready to plan (coopsim
   imported), and closed: workers forked from a preloaded forkserver (the default)
   and spawned as distributed does by default, each in a fresh process;
7. the whole 1,000-candidate search (4. above) before and after both changes, each in
   a fresh process (not with ``--quick``).

Targets (issue 17): at least 20 candidates per second per core; the 1,000-candidate
grid in under a minute on a 2-core machine.
"""

from __future__ import annotations

import os
import statistics
import time
from pathlib import Path

import numpy as np

EXAMPLE = Path(__file__).resolve().parents[1] / "examples" / "paper_example1.yaml"
#: a 10 x 10 x 10 grid around the file's layout (most candidates are infeasible, as in a
#: real search: the feasible region of Example 1 is small)
GRID = ["robot1.base.x=-4.5:4.5:1", "object.y=-4.5:4.5:1", "object.z=-0.9:0.9:0.2"]
QUICK_GRID = ["robot1.base.x=-1.5:1.5:1", "object.y=-1.5:1.5:1", "object.z=-0.2:0.2:0.2"]
SCREEN_RATE = 10.0


def in_process(variables, template, X, repeats=3):
    """Candidates per second on one core, no Dask: (rate, load s, plan s) per candidate."""
    from coopsim.layout.evaluate import Settings, evaluate_batch
    from coopsim.layout.template import candidate_task
    from coopsim.planning.planner import plan_task

    settings = Settings()
    evaluate_batch(template, variables, X[:2], SCREEN_RATE, settings, 0, "grid")   # warm-up
    rates, cpu = [], []
    for _ in range(repeats):
        t0, c0 = time.perf_counter(), time.process_time()
        evaluate_batch(template, variables, X, SCREEN_RATE, settings, 0, "grid")
        rates.append(len(X) / (time.perf_counter() - t0))
        cpu.append((time.process_time() - c0) / len(X))
    t_load, t_plan = [], []
    for x in X[: min(len(X), 40)]:
        t0 = time.perf_counter()
        task = candidate_task(template, variables, x, SCREEN_RATE)
        t1 = time.perf_counter()
        plan_task(task)
        t2 = time.perf_counter()
        t_load.append(t1 - t0)
        t_plan.append(t2 - t1)
    in_process.cpu_s = min(cpu)      # CPU time per candidate (less sensitive to load)
    return statistics.median(rates), statistics.median(t_load), statistics.median(t_plan)


def shortcut_side_by_side(variables, template, X, repeats=3):
    """CPU ms per candidate with and without the screen's shortcut (alternating), and
    whether the rows are identical."""
    import math

    from coopsim.layout import evaluate as ev

    settings = ev.Settings()
    cpu = {True: [], False: []}
    rows = {}
    for _ in range(repeats):
        for flag in (False, True):
            ev.FIRST_VIOLATION_ONLY = flag
            c0 = time.process_time()
            rows[flag] = ev.evaluate_batch(template, variables, X, SCREEN_RATE, settings, 0,
                                           "grid")
            cpu[flag].append((time.process_time() - c0) / len(X) * 1e3)
    ev.FIRST_VIOLATION_ONLY = True

    def same(a, b):
        return a == b or (isinstance(a, float) and math.isnan(a) and math.isnan(b))
    ident = all(same(a[k], b[k]) for a, b in zip(rows[False], rows[True]) for k in a
                if k != "worker")
    return cpu, ident


def _cluster_once(fork: bool) -> tuple[float, float]:
    """(start + workers ready, close) wall seconds of a local cluster, in this process."""
    from coopsim.layout import engine

    engine.FORK_WORKERS = fork

    def ready():
        import coopsim.layout.evaluate  # noqa: F401 - what a batch imports first
        import coopsim.pipeline  # noqa: F401
        return os.getpid()
    t0 = time.perf_counter()
    with engine.dask_client(None, os.cpu_count() or 1) as client:
        engine._check_workers(client)
        client.run(ready)
        t1 = time.perf_counter()
    return t1 - t0, time.perf_counter() - t1


def cluster_side_by_side(repeats=3):
    """Cluster start and close, forked vs spawned workers, alternating fresh processes."""
    import subprocess
    import sys
    out = {True: [], False: []}
    for _ in range(repeats):
        for fork in (False, True):
            res = subprocess.run([sys.executable, __file__, "--cluster-once", str(int(fork))],
                                 capture_output=True, text=True, check=True)
            start, close = map(float, res.stdout.split()[-2:])
            out[fork].append((start, close))
    return out


def _set_shortcut(flag: bool):
    from coopsim.layout import evaluate as ev
    ev.FIRST_VIOLATION_ONLY = flag


def _grid_once(new: bool) -> float:
    """Wall seconds of the whole 1,000-candidate search on all cores, cluster start and
    close included: with this round's two changes (``new``) or without both (workers
    spawned, the full continuous check), in this process."""
    from coopsim.layout import engine, search
    from coopsim.layout.template import load_template

    template = load_template(EXAMPLE)
    engine.FORK_WORKERS = new
    t0 = time.perf_counter()
    with engine.dask_client(None, os.cpu_count() or 1) as client:
        client.run(_set_shortcut, new)
        res = search(template, GRID, client=client, exact=1)
    wall = time.perf_counter() - t0
    assert len(res.rows) >= 1000
    return wall


def grid_side_by_side(repeats=2):
    """The whole grid search, before / after this round's changes, alternating fresh
    processes."""
    import subprocess
    import sys
    out = {True: [], False: []}
    for _ in range(repeats):
        for new in (False, True):
            res = subprocess.run([sys.executable, __file__, "--grid-once", str(int(new))],
                                 capture_output=True, text=True, check=True)
            out[new].append(float(res.stdout.split()[-1]))
    return out


def on_dask(template, variables, workers):
    """Screening throughput on a local cluster of ``workers`` processes (candidates/s
    from the first to the last screened row) and the whole search's wall time."""
    from coopsim.layout import search

    stamps = []

    def progress(done, total, feasible, best, stage):
        if stage == "screen":
            stamps.append((time.perf_counter(), done))
    t0 = time.perf_counter()
    res = search(template, variables, workers=workers, progress=progress, exact=1)
    wall = time.perf_counter() - t0
    (ta, na), (tb, nb) = stamps[0], stamps[-1]
    # from the first batch back to its start: the first batch's rows took as long per
    # row as the rest, on average
    rate = (nb - na) / (tb - ta) if tb > ta else float("nan")
    return rate, wall, res


def _load() -> str:
    try:
        return " ".join(f"{x:.1f}" for x in os.getloadavg())
    except OSError:
        return "unknown"


def compare(quick: bool = False) -> dict:
    """The side-by-side figures (5 and 6 of the module notes)."""
    from coopsim.layout.template import load_template
    from coopsim.layout.variables import grid, parse_vary

    template = load_template(EXAMPLE)
    variables = parse_vary(GRID, template.robot_names)
    X = grid(variables)
    X = X[np.random.default_rng(1).choice(len(X), 20 if quick else 60, replace=False)]
    print(f"side by side; load average at start {_load()}")
    n_rep = 1 if quick else 3
    cpu, ident = shortcut_side_by_side(variables, template, X, n_rep)
    print(f"  CPU ms per candidate ({len(X)} grid candidates, {n_rep} passes each, "
          "alternating): "
          f"full continuous check {min(cpu[False]):.1f} (runs "
          f"{', '.join(f'{c:.1f}' for c in cpu[False])}), stopped at the first violation "
          f"{min(cpu[True]):.1f} (runs {', '.join(f'{c:.1f}' for c in cpu[True])}); "
          f"rows identical: {ident}")
    cl = cluster_side_by_side(n_rep)
    for fork in (False, True):
        print(f"  local cluster of {os.cpu_count()} workers, {'forked' if fork else 'spawned'}: "
              "start to ready " + ", ".join(f"{a:.2f}" for a, _ in cl[fork]) + " s; close "
              + ", ".join(f"{b:.2f}" for _, b in cl[fork]) + " s")
    grid_s = None
    if not quick:
        grid_s = grid_side_by_side()
        print("  whole 1,000-candidate search, 2 cores, cluster start and close included: "
              "before (spawned workers, full continuous check) "
              + ", ".join(f"{w:.1f}" for w in grid_s[False]) + " s; after "
              + ", ".join(f"{w:.1f}" for w in grid_s[True]) + " s")
    print(f"  load average at end {_load()}")
    return {"cpu_ms": cpu, "rows_identical": ident, "cluster_s": cl, "grid_s": grid_s}


def main(quick: bool = False) -> dict:
    from coopsim.layout.template import load_template
    from coopsim.layout.variables import grid, parse_vary

    template = load_template(EXAMPLE)
    variables = parse_vary(QUICK_GRID if quick else GRID, template.robot_names)
    X = grid(variables)
    cores = os.cpu_count() or 1
    out = {}
    print(f"Example 1 ({template.task.rate:g} samples/s in the file), candidates screened at "
          f"{SCREEN_RATE:g} samples/s with interference and dynamics; grid "
          f"{' x '.join(str(v.grid_count()) for v in variables)} = {len(X)} candidates; "
          f"{cores} cores; load average at start {_load()}")
    sub = X[: 20 if quick else 100]
    r1, tl, tp = in_process(variables, template, sub, repeats=1 if quick else 3)
    out["one_core_in_process"] = r1
    print(f"  one core, in process (no Dask)        {r1:7.1f} candidates/s "
          f"(load {tl * 1e3:.1f} ms + plan {tp * 1e3:.1f} ms per candidate; "
          f"{in_process.cpu_s * 1e3:.1f} ms CPU time each, {1 / in_process.cpu_s:.1f}/s)")
    out["one_core_cpu_rate"] = 1 / in_process.cpu_s
    r_one, wall_one, _ = on_dask(template, variables if quick else
                                 parse_vary(QUICK_GRID, template.robot_names), 1)
    out["one_worker"] = r_one
    print(f"  Dask, 1 worker process                {r_one:7.1f} candidates/s")
    r_all, wall_all, res = on_dask(template, variables, cores)
    out["all_workers"] = r_all
    out["grid_wall_s"] = wall_all
    n_feas = sum(r["feasible"] for r in res.rows)
    print(f"  Dask, {cores} worker processes             {r_all:7.1f} candidates/s "
          f"({r_all / cores:.1f} per core)")
    print(f"  whole search of {len(X)} candidates on {cores} workers: {wall_all:.1f} s "
          f"(cluster start, screen, exact re-plan; {n_feas} feasible, best "
          f"{np.round(res.best['values'], 3).tolist() if res.best else None})")
    print(f"  load average at end {_load()} (other processes on the machine slow every "
          "figure above; on a shared machine compare runs at similar load)")
    per_core = r_one
    print(f"  target >= 20 candidates/s per core: {'met' if per_core >= 20 else 'NOT met'} "
          f"({per_core:.1f} on one worker)")
    if not quick:
        print(f"  target 1,000-candidate grid < 60 s on this machine: "
              f"{'met' if wall_all < 60 else 'NOT met'} ({wall_all:.1f} s)")
    return out


if __name__ == "__main__":
    from _harness import exit_on_help
    exit_on_help(__doc__)
    import sys
    if "--grid-once" in sys.argv:
        print(_grid_once(sys.argv[sys.argv.index("--grid-once") + 1] == "1"))
    elif "--cluster-once" in sys.argv:
        fork = sys.argv[sys.argv.index("--cluster-once") + 1] == "1"
        print(*_cluster_once(fork))
    elif "--compare" in sys.argv:
        compare(quick="--quick" in sys.argv)
    else:
        main(quick="--quick" in sys.argv)
        compare(quick="--quick" in sys.argv)

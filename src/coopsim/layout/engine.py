"""The search driver on Dask: candidates screened, refined, the best planned exactly.

1. **Screen**: every candidate (grid, Latin hypercube or random samples) is planned at
   the screening rate (default 10 samples/s, never above the file's) with the checks
   that matter: reach, joint and speed limits, interference, torques. Candidates go to
   the workers in batches; the parsed task is scattered to every worker once.
2. **Refine** (``refine > 0``): a bounded Nelder-Mead (``scipy.optimize.minimize``)
   from each of the best ``refine`` candidates, each run on one worker, its
   evaluations added as candidates of method ``refine``.
3. **Exact**: the best candidates are planned again at the file's own rate; only a
   candidate feasible there is a result (``best``).

By default the work runs on a local ``dask.distributed`` cluster (one single-threaded
worker process per core, on 127.0.0.1); ``scheduler="tcp://host:port"`` uses a running
scheduler and its workers as they are. Every candidate's value depends only on the
candidate (fixed seeds, no shared state), so the rows are the same wherever they run;
a worker lost mid-search has its work re-run elsewhere by Dask; an interrupt (Ctrl-C)
stops the search and keeps the rows done.
"""

from __future__ import annotations

import contextlib
import logging
import math
import os
import signal
import threading
import time
from dataclasses import dataclass, field

import numpy as np

from coopsim.errors import InputError
from coopsim.layout.evaluate import (OBJECTIVES, Settings, evaluate, evaluate_batch,
                                     objective_margin, rank_key)
from coopsim.layout.template import TaskTemplate, candidate_task, load_template
from coopsim.layout.variables import MAX_CANDIDATES, Variable, grid, parse_vary, sample
from coopsim.spatial import THREADS_ENV

#: Screening rate when none is given (samples/s), or the file's rate when lower.
DEFAULT_SCREEN_RATE = 10.0
#: Screening rate of a task with automatic time scaling when none is given: its
#: time-optimal motions switch between acceleration limits, and at 10 samples/s the
#: DISCONTINUITY check (joint steps against the integrated joint rates) flags steps that
#: finer samples show to be smooth (Example 1 timed by coopsim: every candidate at 10 and
#: 25 samples/s, none at 50).
TIME_SCALING_SCREEN_RATE = 50.0
#: Candidates planned at the file's rate per round of the exact stage, and most rounds.
DEFAULT_EXACT = 5
EXACT_ROUNDS = 4
#: Evaluations per refinement run when none is given.
DEFAULT_REFINE_EVALS = 40


@dataclass(eq=False)
class SearchResult:
    """What a search found.

    variables : the :class:`~coopsim.layout.variables.Variable` list, in the order given
    rows : one dict per candidate, in candidate order (``index``); keys as the columns of
        results.csv (``values`` holds the variables' values)
    best : the best row planned at the file's rate and feasible there, or None
    template : the task file searched
    screen_rate, exact_rate : the two rates used (samples/s)
    settings : how candidates were planned and scored
    interrupted : stopped before the end (Ctrl-C); ``rows`` holds what was done
    n_planned : candidates the search meant to screen
    workers : the Dask workers' addresses
    elapsed_s : wall time of the search
    """

    variables: list
    rows: list
    best: dict | None
    template: TaskTemplate
    screen_rate: float
    exact_rate: float
    settings: Settings
    interrupted: bool = False
    n_planned: int = 0
    workers: list = field(default_factory=list)
    elapsed_s: float = 0.0
    method: str = "grid"

    @property
    def feasible(self) -> bool:
        return self.best is not None

    def ranked(self) -> list[dict]:
        """Rows best first: planned exactly before screened only, then :func:`rank_key`."""
        return sorted(self.rows, key=lambda r: (r["stage"] == "exact" and r["feasible"],)
                      + rank_key(r), reverse=True)


#: What the local cluster's worker processes start with. They are forked from one server
#: process that imported these once (multiprocessing's "forkserver" start method),
#: instead of each starting a new interpreter that imports distributed, numpy, scipy and
#: coopsim again (distributed's default, "spawn"): the workers are ready sooner and the
#: cluster closes in a fraction of a second instead of seconds (BENCHMARKS.md, issue 17).
#: The server inherits this process's SIGINT disposition when it starts (ignored, see
#: dask_client), and so do the workers forked from it.
WORKER_PRELOAD = ("distributed", "numpy", "scipy.optimize", "scipy.spatial.transform",
                  "coopsim.layout.engine", "coopsim.pipeline", "coopsim.interference.check",
                  "coopsim.dynamics.evaluate")
#: False: start the local cluster's workers as distributed does by default (for
#: comparisons).
FORK_WORKERS = True
#: One thread per BLAS / OpenMP pool in the worker processes (as distributed sets for the
#: processes it spawns): the server they fork from imports numpy first.
_ONE_THREAD = ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS")


@contextlib.contextmanager
def _forked_workers():
    """Within: distributed starts its worker processes from a forkserver that preloads
    :data:`WORKER_PRELOAD` (where the platform has one; else as distributed does)."""
    import multiprocessing

    if not FORK_WORKERS or "forkserver" not in multiprocessing.get_all_start_methods():
        yield
        return
    import dask
    from distributed.utils import get_mp_context

    saved = {k: os.environ.get(k) for k in _ONE_THREAD}
    try:
        with dask.config.set({"distributed.worker.multiprocessing-method": "forkserver"}):
            # distributed sets its own preload list on first use: ours replaces it (it
            # takes effect when the server starts, i.e. with the first cluster)
            get_mp_context().set_forkserver_preload(list(WORKER_PRELOAD))
            os.environ.update({k: "1" for k in _ONE_THREAD})
            yield
    finally:
        for k, v in saved.items():
            if v is None:
                os.environ.pop(k, None)
            else:
                os.environ[k] = v


@contextlib.contextmanager
def dask_client(scheduler: str | None = None, workers: int | None = None):
    """A ``dask.distributed`` client: of the running scheduler at ``scheduler``, or of a
    new local cluster of ``workers`` single-threaded processes (default: one per core),
    closed on exit."""
    try:
        from distributed import Client, LocalCluster
    except ImportError:  # pragma: no cover - the extra is part of the test install
        raise InputError("coopsim search needs dask.distributed: pip install "
                         "'coopsim[search]'") from None
    if scheduler:
        try:
            client = Client(scheduler, timeout="20s")
        except OSError as exc:
            raise InputError(f"--scheduler {scheduler}: cannot connect: {exc}") from None
        try:
            yield client
        finally:
            client.close()
        return
    n = workers or os.cpu_count() or 1
    if n < 1:
        raise InputError(f"--workers must be at least 1, got {n}")
    # The worker processes are started with SIGINT ignored (they inherit it, and Python
    # then installs no KeyboardInterrupt handler of its own): a Ctrl-C in the terminal,
    # sent to the whole process group, reaches only this process, which stops the
    # search and closes the cluster cleanly instead of every worker dying with a
    # traceback.
    restore = None
    if threading.current_thread() is threading.main_thread():
        restore = signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        # no dashboard; the scheduler still serves its health and metrics routes over
        # HTTP, which distributed puts on port 8787 unless told otherwise (and warns, in
        # four lines, when another cluster holds that port): a free port instead
        with _forked_workers():
            cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True,
                                   host="127.0.0.1", dashboard_address=None,
                                   silence_logs=logging.ERROR,
                                   scheduler_kwargs={"dashboard_address": "127.0.0.1:0"})
    finally:
        if restore is not None:
            signal.signal(signal.SIGINT, restore)
    client = Client(cluster)
    try:
        if n >= (os.cpu_count() or 1) and not os.environ.get(THREADS_ENV, "").strip():
            # the processes fill the cores: each plans on one thread (COOPSIM_THREADS=1),
            # as each does BLAS (layout.workers.OneBlockThread)
            from coopsim.layout.workers import OneBlockThread
            client.register_plugin(OneBlockThread())
        yield client
    finally:
        client.close()
        cluster.close()


def default_screen_rate(task) -> float:
    """:data:`DEFAULT_SCREEN_RATE`, or :data:`TIME_SCALING_SCREEN_RATE` when a phase of
    ``task`` is timed automatically (before the cap at the file's rate)."""
    timed = any(ph.time_scaling or getattr(ph, "approach_time_scaling", None)
                for ph in task.phases)
    return TIME_SCALING_SCREEN_RATE if timed else DEFAULT_SCREEN_RATE


def _worker_versions():
    import coopsim
    from coopsim._native import kind, settings_warned_elsewhere
    settings_warned_elsewhere()    # check_search has said a bad one here, on one line
    return coopsim.__version__, kind()


def _check_workers(client) -> list[str]:
    """The workers' addresses; refuse workers without coopsim, or with another version
    or kernel kind than here (their results would differ)."""
    deadline = time.monotonic() + 30.0
    while not client.scheduler_info().get("workers"):
        if time.monotonic() > deadline:
            raise InputError("the Dask scheduler has no workers (start some with "
                             "`dask worker <scheduler address>`)")
        time.sleep(0.2)
    mine = _worker_versions()
    try:
        theirs = client.run(_worker_versions)
    except Exception as exc:  # noqa: BLE001 - e.g. coopsim not importable there
        raise InputError(f"the Dask workers cannot run coopsim: {type(exc).__name__}: {exc}") \
            from None
    for addr, ver in theirs.items():
        if tuple(ver) != mine:
            raise InputError(f"Dask worker {addr} runs coopsim {ver[0]} ({ver[1]} kernels), "
                             f"this machine {mine[0]} ({mine[1]} kernels): install the same "
                             "version everywhere")
    return sorted(theirs)


def _batch_size(n: int, n_workers: int) -> int:
    """Enough batches for load balancing and a live progress bar (about 8 per worker),
    few enough that the per-task overhead is small."""
    return int(min(64, max(1, math.ceil(n / (8 * max(1, n_workers))))))


class _Stop(Exception):
    pass


def _gather(client, futures, on_rows):
    """Wait for ``futures`` (each a list of rows), passing each list to ``on_rows`` as it
    arrives; on an interrupt cancel what is left and re-raise."""
    from distributed import as_completed
    try:
        for fut in as_completed(futures):
            on_rows(fut.result())
    except KeyboardInterrupt:
        client.cancel(futures)
        raise


def _refine_run(template, variables, x0, settings, rate, max_evals, first_index):
    """One bounded Nelder-Mead from ``x0``; every evaluation is a row (run on a worker)."""
    from scipy.optimize import minimize

    lo = np.array([v.lo for v in variables])
    hi = np.array([v.hi for v in variables])
    span = np.where(hi > lo, hi - lo, 1.0)
    x0 = np.clip(np.asarray(x0, dtype=float), lo, hi)
    rows = []
    memo = {}

    def f(u):
        x = np.clip(lo + u * span, lo, hi)
        key = tuple(np.round(x, 12))
        if key in memo:
            return memo[key]
        row = evaluate(template, variables, x, rate, settings)
        row.update(index=first_index + len(rows), method="refine")
        rows.append(row)
        # minimised: every feasible candidate below every infeasible one, which are led
        # toward feasibility by their (negative) margin objective
        if row["feasible"]:
            val = -row["objective"]
        else:
            val = 1e6 - float(np.clip(objective_margin(row), -1e5, 0.0))
        memo[key] = val
        return val

    u0 = (x0 - lo) / span
    # initial simplex: a tenth of each range around the start, inside the bounds
    step = 0.1
    simplex = [u0]
    for j in range(len(variables)):
        u = u0.copy()
        u[j] = u[j] + step if u[j] + step <= 1.0 else u[j] - step
        simplex.append(u)
    minimize(f, u0, method="Nelder-Mead", bounds=[(0.0, 1.0)] * len(variables),
             options={"maxfev": max_evals, "initial_simplex": np.array(simplex),
                      "xatol": 1e-4, "fatol": 1e-6})
    return rows


def search(task, vary, *, samples: int | None = None, sampler: str = "lhs", seed: int = 0,
           refine: int = 0, refine_evals: int = DEFAULT_REFINE_EVALS, objective: str = "margin",
           screen_rate: float | None = None, exact: int = DEFAULT_EXACT,
           clearance: float = 0.0, margin: float = 0.0, clearance_scale: float | None = None,
           interference: bool = True, dynamics: bool = True, scheduler: str | None = None,
           workers: int | None = None, client=None, batch_size: int | None = None,
           progress=None, on_rows=None) -> SearchResult:
    """Search offsets of a task file's layout for the most feasible candidate.

    Parameters
    ----------
    task : path of a task file, or a :class:`~coopsim.layout.template.TaskTemplate`
    vary : ``["robot1.base.x=-8:0:1", ...]`` (see :mod:`coopsim.layout.variables`) or
        :class:`~coopsim.layout.variables.Variable` objects; values in the file's units
    samples : sample this many candidates (``sampler`` ``"lhs"`` or ``"random"``, from
        ``seed``) instead of the full grid (which needs a STEP for every variable)
    refine : run a bounded Nelder-Mead from the best ``refine`` screened candidates, at
        most ``refine_evals`` evaluations each
    objective : ``"margin"`` (the largest smallest margin) or ``"duration"`` (the
        shortest feasible plan)
    screen_rate : samples/s of the screening plans (default 10, or 50 for a task with
        automatic time scaling; at most the file's rate)
    exact : candidates re-planned at the file's rate per round (best first)
    clearance, margin, clearance_scale : as ``coopsim run --clearance/--margin``, in the
        file's length unit; ``clearance_scale`` (default 5 cm) is the clearance above the
        required one that counts as a full margin
    scheduler : address of a running Dask scheduler (default: a local cluster of
        ``workers`` processes, one per core when None); ``client``: a Dask client to use
    progress : ``progress(done, total, n_feasible, best_objective, stage)`` after each
        batch; ``on_rows(rows)`` receives every batch of result rows as it arrives

    Returns
    -------
    SearchResult
    """
    t_start = time.perf_counter()
    checked = check_search(task, vary, samples=samples, sampler=sampler, seed=seed,
                           refine=refine, refine_evals=refine_evals, objective=objective,
                           screen_rate=screen_rate, exact=exact, clearance=clearance,
                           margin=margin, clearance_scale=clearance_scale,
                           interference=interference, dynamics=dynamics)
    return run_search(checked, scheduler=scheduler, workers=workers, client=client,
                      batch_size=batch_size, progress=progress, on_rows=on_rows,
                      t_start=t_start)


@dataclass(eq=False)
class CheckedSearch:
    """A search whose input :func:`check_search` has validated: what
    :func:`run_search` plans (``X``: the screening candidates, one row each)."""

    template: TaskTemplate
    variables: list
    settings: Settings
    X: np.ndarray
    method: str
    screen_rate: float
    exact_rate: float
    refine: int
    refine_evals: int
    exact: int


def check_search(task, vary, *, samples: int | None = None, sampler: str = "lhs",
                 seed: int = 0, refine: int = 0, refine_evals: int = DEFAULT_REFINE_EVALS,
                 objective: str = "margin", screen_rate: float | None = None,
                 exact: int = DEFAULT_EXACT, clearance: float = 0.0, margin: float = 0.0,
                 clearance_scale: float | None = None, interference: bool = True,
                 dynamics: bool = True) -> CheckedSearch:
    """Everything of a search that can be checked before it runs (arguments as
    :func:`search`'s): the options, the candidates (how many), the ranges' corners
    against the file's own checks. Raises :class:`~coopsim.errors.InputError`; the
    command calls it before it creates the output folder."""
    template = task if isinstance(task, TaskTemplate) else load_template(task)
    variables = (list(vary) if vary and all(isinstance(v, Variable) for v in vary)
                 else parse_vary(vary, template.robot_names))
    if objective not in OBJECTIVES:
        raise InputError(f"--objective must be one of {', '.join(OBJECTIVES)}, got {objective!r}")
    for name, val in (("exact", exact), ("refine", refine)):
        if not isinstance(val, int) or val < 0:
            raise InputError(f"--{name} must be a whole number >= 0, got {val!r}")
    if exact < 1:
        raise InputError("--exact must be at least 1: only a candidate planned at the file's "
                         "rate is a result")
    if refine and not 1 <= refine_evals <= 10_000:
        raise InputError(f"--refine-evals must be within 1 and 10000, got {refine_evals}")
    L = template.workcell_units.length_factor
    settings = Settings(objective, clearance * L, margin * L,
                        0.05 if clearance_scale is None else clearance_scale * L,
                        interference, dynamics)
    if not settings.clearance_scale > 0:
        raise InputError(f"--clearance-scale must be positive, got {clearance_scale}")
    exact_rate = float(template.task.rate)
    if screen_rate is None:
        screen_rate = min(default_screen_rate(template.task), exact_rate)
    if not (math.isfinite(screen_rate) and screen_rate > 0):
        raise InputError(f"--screen-rate must be positive, got {screen_rate}")
    screen_rate = min(float(screen_rate), exact_rate)
    if samples is None:
        if any(v.step is None for v in variables):
            v = next(v for v in variables if v.step is None)
            raise InputError(f"--vary {v.name}: no STEP: give LO:HI:STEP for every variable "
                             "(a grid) or --samples N")
        X = grid(variables)
        method = "grid"
    else:
        X = sample(variables, int(samples), sampler, seed)
        method = sampler
    if len(X) + refine * (refine_evals if refine else 0) > MAX_CANDIDATES:
        raise InputError(f"the search would plan more than {MAX_CANDIDATES} candidates")
    _check_bounds(template, variables)
    _check_settings()
    return CheckedSearch(template, variables, settings, X, method, screen_rate, exact_rate,
                         refine, refine_evals, exact)


def run_search(checked: CheckedSearch, *, scheduler: str | None = None,
               workers: int | None = None, client=None, batch_size: int | None = None,
               progress=None, on_rows=None, t_start: float | None = None) -> SearchResult:
    """Run a search :func:`check_search` validated (the other arguments as
    :func:`search`'s)."""
    t_start = time.perf_counter() if t_start is None else t_start
    template, variables, settings, X = (checked.template, checked.variables,
                                        checked.settings, checked.X)
    method, screen_rate, exact_rate = checked.method, checked.screen_rate, checked.exact_rate
    refine, refine_evals, exact = checked.refine, checked.refine_evals, checked.exact

    with contextlib.ExitStack() as stack:
        if client is None:
            client = stack.enter_context(dask_client(scheduler, workers))
        worker_addrs = _check_workers(client)
        result = SearchResult(variables, [], None, template, screen_rate, exact_rate, settings,
                              n_planned=len(X), workers=worker_addrs, method=method)
        rows_by_index: dict[int, dict] = {}
        # progress is counted per stage: screen, refine, exact
        state = {"done": 0, "total": len(X), "stage": "screen"}

        def take(rows):
            for r in rows:
                r["stage"] = "exact" if r["rate"] == exact_rate else "screen"
                old = rows_by_index.get(r["index"])
                if old is not None and old is not r:     # re-planned at the file's rate
                    r["screen_objective"] = old.get("objective")
                    r["screen_feasible"] = old.get("feasible")
                state["done"] += 1
                rows_by_index[r["index"]] = r
            if on_rows is not None:
                on_rows(rows)
            if progress is not None:
                feas = [r for r in rows_by_index.values() if r["feasible"]]
                best = max((r["objective"] for r in feas), default=None)
                progress(state["done"], state["total"], len(feas), best, state["stage"])

        try:
            # the task goes to every worker once; batches refer to it
            tmpl = client.scatter(template, broadcast=True, hash=False)
            bs = batch_size or _batch_size(len(X), len(worker_addrs))
            futs = [client.submit(evaluate_batch, tmpl, variables, X[a:a + bs], screen_rate,
                                  settings, a, method, pure=False)
                    for a in range(0, len(X), bs)]
            _gather(client, futs, take)
            _raise_common_input_error(rows_by_index.values())
            if refine:
                seeds = sorted(rows_by_index.values(), key=rank_key, reverse=True)[:refine]
                state.update(stage="refine", done=0, total=len(seeds) * refine_evals)
                futs = [client.submit(_refine_run, tmpl, variables, r["values"], settings,
                                      screen_rate, refine_evals,
                                      len(X) + k * refine_evals, pure=False)
                        for k, r in enumerate(seeds)]

                def take_refine(rows):
                    state["total"] -= refine_evals - len(rows)
                    take(rows)
                _gather(client, futs, take_refine)
            result.best = _exact_stage(client, tmpl, variables, rows_by_index, exact, settings,
                                       screen_rate, exact_rate, take, state)
        except KeyboardInterrupt:
            result.interrupted = True
            best_exact = [r for r in rows_by_index.values()
                          if r.get("stage") == "exact" and r["feasible"]]
            result.best = max(best_exact, key=rank_key) if best_exact else None
        result.rows = [rows_by_index[k] for k in sorted(rows_by_index)]
    result.elapsed_s = time.perf_counter() - t_start
    return result


def _check_settings() -> None:
    """Read COOPSIM_NATIVE and COOPSIM_THREADS here, so that a value coopsim does not
    know is one warning of the command (the workers, which inherit the environment,
    do not repeat it: :func:`coopsim._native.settings_warned_elsewhere`)."""
    from coopsim import _native
    from coopsim.spatial import threads

    _native.switched_off()
    threads()


def _raise_common_input_error(rows) -> None:
    """Raise the one :class:`~coopsim.errors.InputError` every screened candidate met,
    when each met the same one: the task as given is refused whatever the variables
    are (``coopsim run`` of the file exits 2 with that line), so the search is an
    input error too, not "no candidate is feasible"."""
    messages = {r["message"] if r["violation"] == "INPUT_ERROR" else None for r in rows}
    if len(messages) == 1 and None not in messages:
        raise InputError(messages.pop())


def _exact_stage(client, tmpl, variables, rows_by_index, exact, settings, screen_rate,
                 exact_rate, take, state):
    """Plan the best candidates again at the file's rate, ``exact`` at a time, until one
    is feasible there (at most :data:`EXACT_ROUNDS` rounds while screened-feasible
    candidates remain). Returns the best exactly feasible row or None."""
    if screen_rate == exact_rate:        # screening was exact
        feas = [r for r in rows_by_index.values() if r["feasible"]]
        return max(feas, key=rank_key) if feas else None
    ranked = sorted(rows_by_index.values(), key=rank_key, reverse=True)
    # one row per distinct candidate (a refinement may revisit a grid point)
    seen, order = set(), []
    for r in ranked:
        key = tuple(np.round(r["values"], 12))
        if key not in seen:
            seen.add(key)
            order.append(r)
    # the screened-feasible candidates, best first; when none is, the best few anyway
    # (the screening rate may have flagged what the file's rate does not)
    feasible = [r for r in order if r["feasible"]]
    rounds = ([feasible[k:k + exact] for k in range(0, len(feasible), exact)][:EXACT_ROUNDS]
              if feasible else [order[:exact]])
    for chunk in rounds:
        state.update(stage="exact", done=0, total=len(chunk))
        futs = [client.submit(_exact_one, tmpl, variables, r["values"], settings, r["index"],
                              r["method"], pure=False) for r in chunk]
        _gather(client, futs, take)
        feas = [rows_by_index[r["index"]] for r in chunk if rows_by_index[r["index"]]["feasible"]]
        if feas:
            return max(feas, key=rank_key)
    return None


def _exact_one(template, variables, values, settings, index, method):
    row = evaluate(template, variables, values, None, settings)
    row.update(index=index, method=method)
    return [row]


def _check_bounds(template, variables):
    """Load the candidates at the corners of the ranges (all LO, all HI) at the file's
    rate, so that a range the file's own checks refuse (e.g. a duration scale that makes
    too many samples) is one line now, not a failed candidate later."""
    for corner in ("lo", "hi"):
        vals = [getattr(v, corner) for v in variables]
        try:
            candidate_task(template, variables, vals)
        except InputError as exc:
            spec = ", ".join(f"{v.name}={x:g}" for v, x in zip(variables, vals))
            raise InputError(f"with {spec}: {exc}") from None

"""Shared helpers of the benchmark scripts: timing, result rows, machine facts, tables.

Benchmarks are scripts, not tests: they measure, they do not assert. The machine
they run on is shared and noisy, so every figure is the median of several repeats
and comparisons are reported as ratios measured side by side in one process.
"""

from __future__ import annotations

import contextlib
import gc
import importlib
import math
import os
import platform
import statistics
import time
from dataclasses import dataclass, field
from datetime import date

import numpy as np


def optional_import(name: str):
    """The module ``name``, or None when it cannot be imported (tool not installed)."""
    try:
        return importlib.import_module(name)
    except Exception:  # noqa: BLE001 - a broken install counts as missing, too
        return None


#: A timed repeat lasts at least this long (s): short calls are repeated inside it (as
#: ``timeit`` does), so that the state a repeat starts from (caches cold after the
#: garbage collection before it) is a small part of what is timed.
MIN_REPEAT_S = 0.02


def median_time(fn, repeats: int = 5, warmup: int = 1) -> float:
    """Median wall time (s) of one ``fn()`` call over ``repeats`` timed repeats, after
    ``warmup`` calls.

    The garbage collector runs before and is paused during each repeat, so that a
    collection started by an unrelated allocation does not land in one repeat only. A
    call shorter than :data:`MIN_REPEAT_S` (timed in the last warm-up call) is made
    several times per repeat and the time divided by that count.
    """
    inner = 1
    for k in range(warmup):
        t0 = time.perf_counter()
        fn()
        if k == warmup - 1:
            inner = max(1, math.ceil(MIN_REPEAT_S / max(time.perf_counter() - t0, 1e-9)))
    times = []
    for _ in range(max(1, repeats)):
        gc.collect()
        gc.disable()
        try:
            t0 = time.perf_counter()
            for _ in range(inner):
                fn()
            times.append((time.perf_counter() - t0) / inner)
        finally:
            gc.enable()
    return statistics.median(times)


@dataclass
class Row:
    """One measured (or skipped / pending) line of a results table.

    group : table the row belongs to, e.g. ``"kinematics"``
    case : what is computed, e.g. ``"FK"``
    tool : who computes it, e.g. ``"coopsim batch"`` or ``"pinocchio loop"``
    n : number of items (configurations, samples) timed per call
    per_item : median seconds per item, None when not measured
    baseline : ``tool`` of the row this one is compared with (ratio = its time / ours)
    max_diff : largest difference to the reference result (same units as ``diff_unit``)
    diff_unit : unit/meaning of ``max_diff``
    status : ``"ok"``, ``"skipped"`` (tool missing) or ``"pending"`` (code not written yet)
    note : free text (targets, reasons)
    extra : more measured numbers for the row (e.g. peak memory)
    """

    group: str
    case: str
    tool: str
    n: int = 0
    per_item: float | None = None
    baseline: str | None = None
    max_diff: float | None = None
    diff_unit: str = ""
    status: str = "ok"
    note: str = ""
    extra: dict = field(default_factory=dict)


def skipped(group, case, tool, reason) -> Row:
    return Row(group, case, tool, status="skipped", note=reason)


def pending(group, case, tool, reason) -> Row:
    return Row(group, case, tool, status="pending", note=reason)


def ratios(rows: list[Row]) -> dict[int, float]:
    """``{index: time of the coopsim row of the same case / this row's time}``.

    For a comparison row (``baseline`` set) the ratio is baseline-tool time over the
    coopsim time: how many times faster coopsim is per item.
    """
    out = {}
    for i, r in enumerate(rows):
        if r.baseline is None or r.per_item is None:
            continue
        for b in rows:
            if (b.group == r.group and b.case == r.case and b.tool == r.baseline
                    and b.per_item):
                out[i] = r.per_item / b.per_item
    return out


def fmt_time(seconds: float | None) -> str:
    """A per-item time with a unit that keeps 3 significant digits."""
    if seconds is None:
        return "-"
    for unit, f in (("s", 1.0), ("ms", 1e-3), ("us", 1e-6), ("ns", 1e-9)):
        if seconds >= f or unit == "ns":
            return f"{seconds / f:.3g} {unit}"
    return "-"  # pragma: no cover


def fmt_diff(value: float | None, unit: str) -> str:
    if value is None:
        return "-"
    return f"{value:.2e} {unit}".strip()


# --- machine facts ---------------------------------------------------------------

def cpu_model() -> str:
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine()


def blas_info() -> list[str]:
    """BLAS libraries numpy/scipy loaded, with the kernel (architecture) they run."""
    tp = optional_import("threadpoolctl")
    if tp is None:
        return ["threadpoolctl not installed: BLAS kernel unknown"]
    import scipy.linalg  # noqa: F401 - load scipy's BLAS too, so it is listed
    del scipy
    lines = []
    for info in tp.threadpool_info():
        if info.get("user_api") != "blas":
            continue
        lines.append(f"{info.get('internal_api')} {info.get('version')} kernel "
                     f"{info.get('architecture', '?')}, {info.get('num_threads')} threads "
                     f"({os.path.basename(info.get('filepath', ''))})")
    return lines or ["no BLAS library reported"]


# --- elementary transforms, for building the other tools' models from a DH table ----

def rot_z(t):
    """Rotation about z by ``t`` (rad) as a 4 x 4 transform."""
    c, s = np.cos(t), np.sin(t)
    X = np.eye(4)
    X[:2, :2] = [[c, -s], [s, c]]
    return X


def rot_x(t):
    """Rotation about x by ``t`` (rad) as a 4 x 4 transform."""
    c, s = np.cos(t), np.sin(t)
    X = np.eye(4)
    X[1:3, 1:3] = [[c, -s], [s, c]]
    return X


def trans(x=0.0, y=0.0, z=0.0):
    """Translation as a 4 x 4 transform."""
    X = np.eye(4)
    X[:3, 3] = (x, y, z)
    return X


@contextlib.contextmanager
def numpy_kernels():
    """Run coopsim's numpy kernels inside the block, even when the compiled ones exist."""
    from coopsim._native import ENV_SWITCH
    old = os.environ.get(ENV_SWITCH)
    os.environ[ENV_SWITCH] = "0"
    try:
        yield
    finally:
        if old is None:
            os.environ.pop(ENV_SWITCH, None)
        else:
            os.environ[ENV_SWITCH] = old


def versions() -> dict[str, str]:
    import scipy

    import coopsim
    from coopsim._native import kind
    out = {"python": platform.python_version(), "numpy": np.__version__,
           "scipy": scipy.__version__,
           "coopsim": f"{coopsim.__version__} ({kind()} kernels)"}
    for label, mod in (("roboticstoolbox-python", "roboticstoolbox"),
                       ("spatialmath-python", "spatialmath"), ("pinocchio (pin)", "pinocchio")):
        m = optional_import(mod)
        out[label] = getattr(m, "__version__", "?") if m is not None else "not installed"
    return out


def machine_info() -> dict:
    env = {k: os.environ[k] for k in ("OPENBLAS_CORETYPE", "OPENBLAS_L2_SIZE",
                                       "OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS",
                                       "MALLOC_MMAP_THRESHOLD_", "MALLOC_TRIM_THRESHOLD_",
                                       "NUMPY_MADVISE_HUGEPAGE")
           if k in os.environ}
    return {"date": date.today().isoformat(), "cpu": cpu_model(),
            "cores": os.cpu_count(), "platform": platform.platform(),
            "versions": versions(), "blas": blas_info(),
            "env": env or "OPENBLAS_CORETYPE / OPENBLAS_L2_SIZE not set"}


# --- tables ------------------------------------------------------------------------

COLUMNS = ("case", "tool", "n", "per item", "x faster", "max diff", "status / note")


def table_cells(rows: list[Row]) -> list[tuple[str, ...]]:
    """The table's cells as strings; ``x faster`` = baseline time / coopsim time."""
    rat = ratios(rows)
    cells = []
    for i, r in enumerate(rows):
        ratio = f"{rat[i]:.3g}x" if i in rat else ""
        note = r.note if r.status == "ok" else f"{r.status.upper()}: {r.note}"
        cells.append((r.case, r.tool, f"{r.n:,}" if r.n else "-", fmt_time(r.per_item),
                      ratio, fmt_diff(r.max_diff, r.diff_unit), note))
    return cells


def rich_table(title: str, rows: list[Row]):
    from rich.table import Table
    t = Table(title=title, show_lines=False)
    for c in COLUMNS:
        t.add_column(c, justify="right" if c in ("n", "per item", "x faster") else "left",
                     overflow="fold")
    for cells in table_cells(rows):
        t.add_row(*cells)
    return t


def markdown_table(rows: list[Row]) -> str:
    lines = ["| " + " | ".join(COLUMNS) + " |",
             "|" + "|".join("---" for _ in COLUMNS) + "|"]
    for cells in table_cells(rows):
        lines.append("| " + " | ".join(c.replace("|", "/") for c in cells) + " |")
    return "\n".join(lines)


def max_abs_diff(a, b) -> float:
    """Largest absolute element difference of two arrays of the same shape."""
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    if a.shape != b.shape:
        raise ValueError(f"shapes differ: {a.shape} vs {b.shape}")
    return float(np.max(np.abs(a - b))) if a.size else 0.0


@dataclass
class Target:
    """A speed target and whether this run met it (None: could not be measured)."""

    text: str
    measured: str
    met: bool | None


@dataclass
class Section:
    """One benchmark script's results: a table, the targets, free notes."""

    title: str
    rows: list[Row] = field(default_factory=list)
    targets: list[Target] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)

    def row(self, case: str, tool: str) -> Row | None:
        for r in self.rows:
            if r.case == case and r.tool == tool:
                return r
        return None

    def target_at_most(self, text, case, tool, limit_s):
        r = self.row(case, tool)
        if r is None or r.per_item is None:
            self.targets.append(Target(text, "not measured", None))
        else:
            self.targets.append(Target(text, fmt_time(r.per_item), r.per_item <= limit_s))

    def target_ratio(self, text, case, tool, baseline, at_least, as_cost=False):
        """Target met when ``tool``'s time / ``baseline``'s time >= ``at_least`` (how
        many times faster ``baseline`` is). ``as_cost``: print the inverse, the
        baseline's time as a multiple of the tool's (for "within 1.5x of" targets)."""
        r, b = self.row(case, tool), self.row(case, baseline)
        if r is None or b is None or r.per_item is None or b.per_item is None:
            self.targets.append(Target(text, "not measured", None))
        else:
            x = r.per_item / b.per_item
            shown = f"{1 / x:.3g}x the time" if as_cost else f"{x:.3g}x"
            self.targets.append(Target(text, shown, x >= at_least))


def target_lines(section: Section) -> list[str]:
    word = {True: "MET", False: "NOT MET", None: "NOT MEASURED"}
    return [f"{word[t.met]}: {t.text} (measured {t.measured})" for t in section.targets]


def print_section(sec) -> None:
    """Print a :class:`Section`'s table, its target lines and notes (scripts' ``main``)."""
    from rich.console import Console

    con = Console(width=max(Console().width, 150))
    con.print(rich_table(sec.title, sec.rows))
    for line in target_lines(sec) + sec.notes:
        con.print(line)


def exit_on_help(doc) -> None:
    """``-h`` / ``--help`` on a script without argparse: print its docstring (what it
    measures, its modes) and exit, instead of running the benchmark."""
    import sys
    if any(a in ("-h", "--help") for a in sys.argv[1:]):
        print((doc or "").strip() or "no description")
        raise SystemExit(0)

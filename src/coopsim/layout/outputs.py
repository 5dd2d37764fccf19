"""The files of a search: results.csv, best.yaml, search.png (one all-or-nothing set).

While a search runs, its rows are appended to ``results.partial.csv`` as they arrive
(a log, clearly named, that survives a crash); the final files are written together
at the end (also after an interrupt, with the rows done) and the partial file is then
removed.
"""

from __future__ import annotations

import csv
import io
import math
from pathlib import Path

import numpy as np

from coopsim.fileio.export import AtomicFileSet
from coopsim.layout.evaluate import MARGIN_COLUMNS

PARTIAL = "results.partial.csv"
#: Columns after the variables'. Lengths and times in the task file's units.
COLUMNS = ("feasible", *MARGIN_COLUMNS, "objective", "violation", "violation_robot",
           "violation_time", "duration", "min_clearance", "stage", "rate", "method",
           "screen_feasible", "screen_objective", "candidate", "worker", "message")


def _cell(v) -> str:
    if v is None:
        return ""
    if isinstance(v, (bool, np.bool_)):
        return "true" if v else "false"
    if isinstance(v, (float, np.floating)):
        return "" if math.isnan(v) else repr(float(v))
    return str(v)


def header(variables) -> list[str]:
    return [v.name for v in variables] + list(COLUMNS)


def row_cells(row: dict, variables, units) -> list[str]:
    """One results.csv line: the row's values in the file's units (``units``: the
    task's and the workcell's :class:`~coopsim.units.Units`, for times and
    lengths)."""
    T, L = units[0].time_factor, units[1].length_factor
    vals = {
        **{c: row.get(c) for c in COLUMNS},
        "violation_time": row.get("violation_time_s", math.nan) / T,
        "duration": row.get("duration_s", math.nan) / T,
        "min_clearance": row.get("min_clearance", math.nan) / L,
        "candidate": row.get("index"),
    }
    return [_cell(x) for x in row["values"]] + [_cell(vals[c]) for c in COLUMNS]


def csv_text(rows, variables, units) -> str:
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(header(variables))
    for r in rows:
        w.writerow(row_cells(r, variables, units))
    return buf.getvalue()


class PartialLog:
    """``results.partial.csv`` in ``out``: rows appended (and flushed) as they arrive."""

    def __init__(self, out, variables, units):
        self.path = Path(out) / PARTIAL
        self.variables, self.units = variables, units
        self.fh = open(self.path, "w", newline="", encoding="utf-8")
        self.w = csv.writer(self.fh, lineterminator="\n")
        self.w.writerow(header(variables))
        self.fh.flush()

    def __call__(self, rows):
        for r in rows:
            self.w.writerow(row_cells(r, self.variables, self.units))
        self.fh.flush()

    def close(self, remove: bool) -> None:
        self.fh.close()
        if remove:
            self.path.unlink(missing_ok=True)


def write_search_outputs(result, out, plot: bool = True) -> list[Path]:
    """Write results.csv, best.yaml (when a candidate is feasible at the file's rate;
    plus best-workcell.yaml for a task with a separate workcell file) and search.png
    into ``out``, whole or not at all. Returns the paths written."""
    from coopsim.layout.yamledit import best_files

    out = Path(out)
    units = (result.template.units, result.template.workcell_units)
    fs = AtomicFileSet()
    try:
        fs.write_text(out / "results.csv", csv_text(result.rows, result.variables, units))
        if result.best is not None:
            for name, text in best_files(result.template, result.variables,
                                         result.best["values"], out).items():
                fs.write_text(out / name, text)
        if plot and result.rows:
            from coopsim.layout.plot import plot_search
            plot_search(result, fs.path_for(out / "search.png"))
        return fs.commit()
    except BaseException:
        fs.abort()
        raise

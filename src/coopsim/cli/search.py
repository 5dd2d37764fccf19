"""``coopsim search``: the layout search on the command line (see docs/search.md)."""

from __future__ import annotations

import argparse
import math
from pathlib import Path

from coopsim.errors import InputError

TOP = 10


def _whole_number(lo: int):
    """An argparse type: a whole number of at least ``lo``."""
    def parse(text: str) -> int:
        try:
            v = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"not a whole number: {text!r}") from None
        if v < lo:
            raise argparse.ArgumentTypeError(f"must be at least {lo}, got {v}")
        return v
    return parse


_positive_int = _whole_number(1)
_count = _whole_number(0)


def _positive(text: str) -> float:
    try:
        v = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a number: {text!r}") from None
    if not (math.isfinite(v) and v > 0):
        raise argparse.ArgumentTypeError(f"must be a finite number > 0, got {text}")
    return v


def add_parser(sub, non_negative) -> None:
    s = sub.add_parser("search", help="search base, object and grasp offsets (and timing) for "
                                      "the most feasible layout, on Dask")
    s.add_argument("file", help="task file (YAML), or a shipped example's name")
    s.add_argument("--vary", action="append", metavar="VAR=LO:HI[:STEP]", default=[],
                   help="a variable and its range, in the file's units (repeat for more): "
                        "object.x|y|z|roll|pitch|yaw, ROBOT.base.x|y|z|yaw, "
                        "ROBOT.grasp.x|y|z, duration_scale; LO:HI:STEP includes both ends")
    s.add_argument("-o", "--out", default=None,
                   help="output folder (default: ./<file stem>-search)")
    s.add_argument("--samples", type=_positive_int, default=None,
                   help="sample N candidates in the ranges instead of the full grid")
    s.add_argument("--sampler", choices=("lhs", "random"), default="lhs",
                   help="sampling: Latin hypercube (default) or uniform random")
    s.add_argument("--seed", type=int, default=0, help="seed of the sampling (default 0)")
    s.add_argument("--refine", type=_count, default=0, metavar="K",
                   help="then a bounded Nelder-Mead from each of the K best candidates")
    s.add_argument("--refine-evals", type=_positive_int, default=40, metavar="N",
                   help="evaluations per refinement run (default 40)")
    s.add_argument("--objective", choices=("margin", "duration"), default="margin",
                   help="margin: the largest smallest margin (default); duration: the "
                        "shortest feasible plan")
    s.add_argument("--screen-rate", type=_positive, default=None, metavar="HZ",
                   help="samples per second of the screening plans (default 10, 50 with "
                        "time scaling; at most the file's rate)")
    s.add_argument("--exact", type=_positive_int, default=5, metavar="N",
                   help="best candidates re-planned at the file's rate per round (default 5)")
    s.add_argument("--clearance", type=non_negative, default=0.0,
                   help="required clearance between bodies, file length unit (>= 0)")
    s.add_argument("--margin", type=non_negative, default=0.0,
                   help="extra safety margin, file length unit (>= 0)")
    s.add_argument("--clearance-scale", type=_positive, default=None,
                   help="clearance above the required one that counts as a full margin, "
                        "file length unit (default 5 cm)")
    s.add_argument("--no-interference", action="store_true", help="skip interference")
    s.add_argument("--no-dynamics", action="store_true", help="skip dynamics")
    s.add_argument("--scheduler", default=None, metavar="tcp://HOST:PORT",
                   help="a running Dask scheduler (default: a local cluster)")
    s.add_argument("--workers", type=_positive_int, default=None,
                   help="local cluster: worker processes (default: one per core)")
    s.add_argument("--no-plot", action="store_true", help="do not write search.png")
    s.add_argument("-q", "--quiet", action="store_true", help="print nothing but errors and the "
                   "warnings that matter, as for run (the files are still written)")


def _fmt(v, digits=3) -> str:
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return "-"
    if isinstance(v, bool):
        return "yes" if v else "no"
    if isinstance(v, float):
        return f"{v:.{digits}f}" if abs(v) < 1e4 else f"{v:.3g}"
    return str(v)


#: Console width from which the top-10 table shows every margin in its own column.
WIDE = 120


def _smallest(row, margins) -> list[str]:
    vals = [(row[f"{m}_margin"], m) for m in margins
            if not math.isnan(row[f"{m}_margin"])]
    if not vals:
        return ["-"]
    v, m = min(vals)
    return [f"{_SHORT.get(m, m)} {_fmt(v)}"]


#: Margin column headings of the top-10 table.
_SHORT = {"clearance": "clear", "manipulability": "manip"}


def top_table(result, n: int = TOP, width: int | None = None):
    """The best ``n`` candidates (exact ones first) as a rich table. Narrower than
    :data:`WIDE` columns (``width``, e.g. a piped report's 80) the five margins are one
    column, the smallest of them and its name; results.csv has them all."""
    from rich.table import Table

    from coopsim.layout.evaluate import MARGINS

    from rich import box

    tu = result.template.units.time
    # light borders and short margin headings, so that the table of a one- or two-variable
    # search fits 80 columns (a piped report's width); results.csv has the full names
    t = Table(title=f"Top {min(n, len(result.rows))} of {len(result.rows)} candidates "
                    f"(objective: {result.settings.objective})", title_justify="left",
              box=box.SIMPLE_HEAD, pad_edge=False, padding=(0, 1))
    t.add_column("#", justify="right")
    for v in result.variables:
        t.add_column(v.name, justify="right", overflow="fold")
    t.add_column("ok")
    compact = width is not None and width < WIDE
    if compact:
        t.add_column("smallest margin", justify="right")
    else:
        for m in MARGINS:
            t.add_column(_SHORT.get(m, m), justify="right")
    t.add_column("objective", justify="right")
    t.add_column("first violation", overflow="fold")
    t.add_column("planned at")
    for r in result.ranked()[:n]:
        viol = "-" if not r["violation"] else " ".join(
            x for x in (r["violation"], r["violation_robot"]) if x)
        if r["violation"] and math.isfinite(r["violation_time_s"]):
            viol += f" at {r['violation_time_s'] / result.template.units.time_factor:.2f} {tu}"
        stage = f"{r['rate']:g}/s {r['stage']}"
        style = "bold green" if r is result.best else None
        t.add_row(str(r["index"]), *[_fmt(x, 4) for x in r["values"]],
                  "[green]yes[/green]" if r["feasible"] else "[red]no[/red]",
                  *(_smallest(r, MARGINS) if compact else
                    [_fmt(r[f"{m}_margin"]) for m in MARGINS]), _fmt(r["objective"], 4), viol,
                  stage, style=style)
    return t


class _Bar:
    """A rich progress bar: candidates done, feasible so far, best so far, ETA."""

    def __init__(self, console):
        from rich.progress import (BarColumn, MofNCompleteColumn, Progress, TextColumn,
                                   TimeElapsedColumn, TimeRemainingColumn)
        self.prog = Progress(TextColumn("{task.description}"), BarColumn(),
                             MofNCompleteColumn(), TextColumn("{task.fields[info]}"),
                             TimeElapsedColumn(), TextColumn("ETA"), TimeRemainingColumn(),
                             console=console, transient=True)
        self.tasks = {}

    def __enter__(self):
        self.prog.__enter__()
        return self

    def __exit__(self, *exc):
        return self.prog.__exit__(*exc)

    def __call__(self, done, total, feasible, best, stage):
        if stage not in self.tasks:
            for tid in self.tasks.values():
                self.prog.update(tid, visible=False)
            names = {"screen": "screening", "refine": "refining", "exact": "exact re-plan"}
            self.tasks[stage] = self.prog.add_task(names.get(stage, stage), total=total,
                                                   info="")
        best_txt = "-" if best is None else f"{best:.4f}"
        self.prog.update(self.tasks[stage], completed=done, total=total,
                         info=f"feasible {feasible}  best {best_txt}")


def cmd_search(args, console, err) -> int:
    from coopsim.cli.common import (EXIT_INFEASIBLE, EXIT_OK, ensure_writable_dir,
                                    remove_created)
    from coopsim.layout.engine import check_search, run_search
    from coopsim.layout.outputs import PartialLog, write_search_outputs
    from coopsim.layout.template import load_template
    from coopsim.layout.variables import parse_vary
    from coopsim.fileio.examples import resolve_task_file

    template = load_template(resolve_task_file(args.file))   # or a shipped example's name
    if not args.vary:
        raise InputError("give at least one --vary VAR=LO:HI[:STEP] (see coopsim search -h)")
    variables = parse_vary(args.vary, template.robot_names)
    # every check that needs no plan before the output folder is made (docs/search.md)
    checked = check_search(template, variables, samples=args.samples, sampler=args.sampler,
                           seed=args.seed, refine=args.refine, refine_evals=args.refine_evals,
                           objective=args.objective, screen_rate=args.screen_rate,
                           exact=args.exact, clearance=args.clearance, margin=args.margin,
                           clearance_scale=args.clearance_scale,
                           interference=not args.no_interference,
                           dynamics=not args.no_dynamics)
    out = Path(args.out) if args.out else Path.cwd() / f"{Path(args.file).stem}-search"
    created = ensure_writable_dir(out)
    try:
        log = PartialLog(out, variables, (template.units, template.workcell_units))
    except BaseException:
        remove_created(created)
        raise
    show = not args.quiet and console.is_terminal
    kw = dict(scheduler=args.scheduler, workers=args.workers, on_rows=log)
    ok = False
    try:
        if show:
            with _Bar(console) as bar:
                result = run_search(checked, progress=bar, **kw)
        else:
            result = run_search(checked, **kw)
        files = write_search_outputs(result, out, plot=not args.no_plot)
        ok = True
    except InputError:
        # found while searching (a scheduler that cannot be reached, a task every
        # candidate refuses alike): as one found before, nothing of this run is left
        log.close(remove=True)
        remove_created(created)
        raise
    finally:
        log.close(remove=ok)        # (a second close is a no-op)
    console.print(top_table(result, width=console.width))
    _summary(result, files, out, console)
    if result.interrupted:
        err.print(f"coopsim: interrupted: {len(result.rows)} of {result.n_planned} candidates "
                  "done; results.csv holds them")
        return 130
    return EXIT_OK if result.feasible else EXIT_INFEASIBLE


def _summary(result, files, out, console) -> None:
    n = len(result.rows)
    n_feas = sum(1 for r in result.rows if r["feasible"])
    n_exact = sum(1 for r in result.rows if r["stage"] == "exact")
    if result.interrupted and not n_exact:
        how = f"screened at {result.screen_rate:g} samples/s, interrupted before the exact re-plan"
    elif result.screen_rate < result.exact_rate:
        how = (f"screened at {result.screen_rate:g} samples/s; the best {n_exact} re-planned at "
               f"the file's {result.exact_rate:g} samples/s")
    else:
        how = f"all planned at the file's {result.exact_rate:g} samples/s"
    console.print(f"{n} candidates ({result.method}{', refined' if any(r['method'] == 'refine' for r in result.rows) else ''}) on "
                  f"{len(result.workers)} Dask workers in {result.elapsed_s:.1f} s: {how}; "
                  f"{n_feas} feasible.")
    if result.best is not None:
        b = result.best
        vals = ", ".join(f"{v.name} = {x:g}" for v, x in zip(result.variables, b["values"]))
        console.print(f"[bold green]Best[/bold green] (candidate {b['index']}, feasible at "
                      f"{b['rate']:g} samples/s): {vals}; objective {b['objective']:.4f}. "
                      f"Run it: coopsim run {out / 'best.yaml'}")
    elif result.interrupted:
        console.print("[bold yellow]Interrupted[/bold yellow]: no candidate was confirmed at the "
                      "file's rate, so no best.yaml.")
    else:
        console.print("[bold red]No candidate is feasible[/bold red] at the file's rate.")
    console.print(f"Wrote {len(files)} files to {out}/: "
                  + ", ".join(sorted(f.name for f in files)))

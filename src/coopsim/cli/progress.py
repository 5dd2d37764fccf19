"""One progress display across every stage of ``coopsim run`` / ``check``.

Stages: each phase of the planner, the interference check, the dynamics, the report,
then each output file. Three modes, all on standard error (standard output keeps the
report):

- a terminal: one rich display (spinner, stage, bar, elapsed time, time remaining),
  removed when done; with ``-v`` each finished stage stays as a line with its duration;
- not a terminal (a pipe, a log file, CI): one plain line per stage,
  ``HH:MM:SS coopsim: <stage>``; with ``-v`` also each stage's duration and the sizes
  of the files written;
- ``-q``: nothing (errors and the warnings of :meth:`StageProgress.warn` are still
  printed).

Within a long stage (the interference check, the dynamics) the stage reports its blocks
of samples through ``plan_task(..., stage_progress=)`` (:meth:`StageProgress.stage`):
on a terminal a second bar under the first, with the time remaining of that stage;
off a terminal a line ``HH:MM:SS coopsim: interference check: 41%, about 14 s left``
at most every :attr:`StageProgress.plain_interval` seconds (none for a stage that ends
sooner).

The planner and the writers only call ``callback(...)`` functions
(:meth:`StageProgress.planning`, :meth:`StageProgress.stage`,
:meth:`StageProgress.files`), so they know nothing of the display.
"""

from __future__ import annotations

import time
from datetime import datetime

#: Stages after the planner's phases, in their order.
LATE_STAGES = ("interference", "dynamics", "report")
_LABELS = {"interference": "interference check", "dynamics": "dynamics",
           "report": "report", "resampling": "resampling for --rate-out"}


def _size(n: int) -> str:
    for unit in ("B", "kB", "MB", "GB"):
        if n < 1000 or unit == "GB":
            return f"{n:.0f} {unit}" if unit == "B" else f"{n:.1f} {unit}"
        n /= 1000
    return f"{n} B"


def _eta(seconds: float) -> str:
    seconds = max(0.0, seconds)
    if seconds < 60:
        return f"{seconds:.0f} s"
    if seconds < 3600:
        return f"{seconds // 60:.0f} min {seconds % 60:02.0f} s"
    return f"{seconds // 3600:.0f} h {seconds % 3600 // 60:02.0f} min"


class StageProgress:
    """The display; ``mode`` is ``"rich"``, ``"plain"`` or ``"quiet"``."""

    #: Off a terminal, the least time (s) between two lines of progress within a stage.
    plain_interval = 10.0

    def __init__(self, err_console, mode: str, verbose: bool = False, clock=time.time):
        self.err = err_console
        self.mode = mode
        self.verbose = verbose
        self.clock = clock
        self._rich = None
        self._task = None
        self._stage = None
        self._t_stage = None
        self._t_start = clock()
        self._n_phases = None
        self._sub = None          # the rich task of the bar within a stage
        self._sub_stage = None    # the stage it (or the plain lines) belongs to
        self._t_sub = None        # when that stage's first block was reported
        self._t_line = None       # when its last plain line was printed
        self._done0 = 0.0         # how much was done at that first report

    @classmethod
    def for_args(cls, args, err_console) -> "StageProgress":
        if getattr(args, "quiet", False):
            mode = "quiet"
        elif err_console.is_terminal:
            mode = "rich"
        else:
            mode = "plain"
        return cls(err_console, mode, verbose=getattr(args, "verbose", False))

    # --- output ---------------------------------------------------------------------

    def _line(self, text: str) -> None:
        if self.mode == "plain":
            stamp = datetime.fromtimestamp(self.clock()).strftime("%H:%M:%S")
            self.err.print(f"{stamp} coopsim: {text}", markup=False, highlight=False,
                           soft_wrap=True)
        elif self.mode == "rich":
            self.err.print(f"coopsim: {text}", markup=False, highlight=False,
                           soft_wrap=True)

    def _finish_stage(self) -> None:
        self._end_sub()
        if self._stage is not None and self.verbose:
            self._line(f"{self._stage}: {self.clock() - self._t_stage:.2f} s")
        self._stage = None

    def _start(self, label: str, done: float, total: float) -> None:
        self._finish_stage()
        self._stage = label
        self._t_stage = self.clock()
        if self.mode == "plain":
            self._line(label)
        elif self.mode == "rich":
            if self._rich is None:
                from rich.progress import (BarColumn, Progress, SpinnerColumn, TextColumn,
                                           TimeElapsedColumn, TimeRemainingColumn)
                self._rich = Progress(SpinnerColumn(), TextColumn("{task.description}"),
                                      BarColumn(), TextColumn("{task.percentage:>3.0f}%"),
                                      TimeElapsedColumn(), TimeRemainingColumn(),
                                      console=self.err, transient=True)
                self._rich.start()
                self._task = self._rich.add_task(label, total=total)
            self._rich.update(self._task, description=label, completed=done, total=total)

    def _end_sub(self) -> None:
        if self._sub is not None and self._rich is not None:
            self._rich.remove_task(self._sub)
        self._sub = self._sub_stage = self._t_sub = self._t_line = None

    def note(self, text: str) -> None:
        """A line worth seeing without ``-v`` (not with ``-q``)."""
        if self.mode != "quiet":
            self._line(text)

    def warn(self, text: str) -> None:
        """A warning that matters (an export beyond a limit): printed also with ``-q``,
        as one line ``coopsim: warning: ...``."""
        if self.mode == "quiet":
            self.err.print(f"coopsim: warning: {text}", markup=False, highlight=False,
                           soft_wrap=True)
        elif self.mode == "rich" and self._rich is not None:
            self._rich.console.print(f"coopsim: warning: {text}", markup=False,
                                     highlight=False, soft_wrap=True)
        else:
            self._line(f"warning: {text}")

    def info(self, text: str) -> None:
        """A detail line, shown with ``-v`` only."""
        if self.verbose:
            if self.mode == "rich" and self._rich is not None:
                self._rich.console.print(f"coopsim: {text}", markup=False, highlight=False)
            else:
                self._line(text)

    # --- callbacks ------------------------------------------------------------------

    def planning(self, k: int, n: int, kind: str) -> None:
        """``plan_task``'s ``progress(k, n_phases, kind)``."""
        self._n_phases = n
        total = n + len(LATE_STAGES)
        if kind in LATE_STAGES:
            done = n + LATE_STAGES.index(kind)
            label = _LABELS[kind]
        else:
            done = k
            label = f"planning phase {k + 1}/{n}: {kind}"
        self._start(label, done, total)

    def stage(self, stage: str, done: float, total: float) -> None:
        """``plan_task``'s ``stage_progress(stage, done, total)``: ``done`` of ``total``
        (samples, blocks: any unit) of ``stage`` are done."""
        if self.mode == "quiet":
            return
        try:
            done, total = float(done), float(total)
        except (TypeError, ValueError):
            return
        if not total > 0 or done != done:
            return
        done = min(max(done, 0.0), total)
        now = self.clock()
        if self._sub_stage != stage:
            self._end_sub()
            self._sub_stage, self._t_sub, self._t_line = stage, now, now
            self._done0 = done
            if self._t_stage is not None and self._stage is not None:
                self._t_line = self._t_stage    # the stage's own line was the last one
        label = _LABELS.get(stage, stage)
        if self.mode == "rich":
            if self._rich is None:
                return
            if self._sub is None:
                self._sub = self._rich.add_task(f"  {label}", total=total)
            self._rich.update(self._sub, completed=done, total=total)
            return
        # plain: a line at most every plain_interval seconds, never for the last block
        if done >= total or now - self._t_line < self.plain_interval:
            return
        self._t_line = now
        text = f"{label}: {100 * done / total:.0f}%"
        if done > self._done0 and now > self._t_sub:   # the rate since the first block
            rate = (done - self._done0) / (now - self._t_sub)
            text += f", about {_eta((total - done) / rate)} left"
        self._line(text)

    def files(self, stage: str, done: int, total: int) -> None:
        """``write_outputs``' ``progress(stage, done, total)``."""
        if stage == "done":
            self._finish_stage()
            return
        if stage in _LABELS:
            self._start(_LABELS[stage], 0, max(total, 1))
            return
        self._start(f"writing {stage} ({done + 1}/{total})", done, total)

    def written(self, files) -> None:
        """With ``-v``: every file written and its size."""
        for f in files:
            try:
                size = f.stat().st_size
            except OSError:
                continue
            self.info(f"wrote {f} ({_size(size)})")

    def close(self) -> None:
        self._finish_stage()
        if self._rich is not None:
            self._rich.stop()
            self._rich = None
        if self.verbose and self.mode != "quiet":
            self._line(f"total {self.clock() - self._t_start:.2f} s")

    def pause(self) -> None:
        """Stop the live display (before the report is printed)."""
        self._finish_stage()
        if self._rich is not None:
            self._rich.stop()
            self._rich = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False

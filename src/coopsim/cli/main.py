"""The ``coopsim`` command.

    coopsim run FILE [-o DIR]   plan, report, write exports and the 3D view
                                (default DIR: ./<file stem>-out in the current folder)
    coopsim check FILE          validate and plan, report, no exports
    coopsim demo [-o DIR]       the paper's Example 1 into ./coopsim-demo/
    coopsim info MODEL          a robot model's tables (a shipped name, YAML or URDF file)
    coopsim view PLAN.json      write a 3D viewer from a saved plan
    coopsim export-urdf FILE -o CELL.urdf
                                the task's whole workcell as one URDF
    coopsim search FILE --vary VAR=LO:HI[:STEP] ... [-o DIR]
                                search layout offsets on Dask (docs/search.md)
    coopsim examples [--copy DIR]   list (or copy) the shipped example task files

FILE may name a shipped example (``paper_example1`` or ``paper_example1.yaml``) when no
such file exists. Imports are lazy: ``coopsim --version`` loads neither numpy nor rich.

Exit status: 0 feasible (search: a feasible candidate found), 1 planned but infeasible
(or, with time_scaling, a motion no timing can make feasible: the reason, no plan), 2 bad
input (or an output that
cannot be written), 3 an internal error (a bug; COOPSIM_DEBUG=1 shows the traceback).
A closed standard output (``| head -1``) drops the rest of the report only: the files
are written and the status stays the plan's. A closed standard error (the progress
display's pipe) likewise drops the progress and log lines only. ``-q`` prints nothing
on either stream except errors and the warnings that matter (see :func:`_matters`).
"""

from __future__ import annotations

import argparse
import os
import sys
import warnings

from coopsim.errors import InfeasibleError, InputError, printable

from coopsim.cli.common import (EXIT_BAD_INPUT, EXIT_INFEASIBLE, EXIT_INTERNAL,  # noqa: F401
                                EXIT_OK, ensure_writable_dir, remove_created)


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # usage errors are bad input: one line, exit 2
        sys.stderr.write(f"coopsim: error: {printable(message, 400)} (see {self.prog} "
                         "--help)\n")
        raise SystemExit(EXIT_BAD_INPUT)


def _non_negative(text: str) -> float:
    """argparse type: a finite number >= 0."""
    import math

    try:
        v = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a number: {text!r}") from None
    if not math.isfinite(v) or v < 0:
        raise argparse.ArgumentTypeError(f"must be a finite number >= 0, got {text}")
    return v


def _rate_arg(text: str) -> float:
    """argparse type of ``--rate`` / ``--rate-out``: samples per second, within the
    bounds a task file's ``rate`` has."""
    import math

    try:
        v = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a number: {text!r}") from None
    lo, hi = 1.0, 100_000.0      # coopsim.fileio.task_file.MIN_RATE / MAX_RATE
    if not math.isfinite(v) or not lo <= v <= hi:
        raise argparse.ArgumentTypeError(f"must be a rate within [{lo:g}, {hi:g}] samples "
                                         f"per second, got {text}")
    return v


def _outputs_arg(text: str):
    """argparse type of ``--outputs``."""
    from coopsim.outputs import parse_outputs
    try:
        return parse_outputs(text)
    except ValueError as exc:
        raise argparse.ArgumentTypeError(str(exc)) from None


def selected_outputs(args) -> list[str]:
    """The outputs of ``coopsim run``: ``--outputs`` (or the default set), plus ``--gif``
    / ``--mp4``, minus ``viewer.html`` with ``--no-view``."""
    from coopsim.outputs import DEFAULT_OUTPUTS
    chosen = list(getattr(args, "outputs", None) or DEFAULT_OUTPUTS)
    for flag in ("gif", "mp4"):
        if getattr(args, flag, False) and flag not in chosen:
            chosen.append(flag)
    if getattr(args, "no_view", False) and "view" in chosen:
        chosen.remove("view")
    return chosen


def _parser() -> argparse.ArgumentParser:
    p = _Parser(prog="coopsim", description="Plan and simulate cooperating robots carrying "
                                            "one rigid object.")
    p.add_argument("--version", action=_VersionAction)
    sub = p.add_subparsers(dest="cmd", required=True, parser_class=_Parser)
    for name, hlp in (("run", "plan, report, write exports and the 3D view"),
                      ("check", "validate and plan, report, no exports")):
        s = sub.add_parser(name, help=hlp)
        s.add_argument("file", help="task file (YAML), or a shipped example's name "
                                    "(coopsim examples)")
        if name == "run":
            s.add_argument("-o", "--out", default=None,
                           help="output folder (default: ./<file stem>-out in the current "
                                "folder)")
            s.add_argument("--gif", action="store_true", help="also write animation.gif")
            s.add_argument("--mp4", action="store_true",
                           help="also write animation.mp4 (ffmpeg from imageio-ffmpeg)")
            s.add_argument("--no-view", action="store_true", help="do not write viewer.html")
            s.add_argument("--outputs", type=_outputs_arg, default=None, metavar="LIST",
                           help="what to write, comma-separated from csv, npz, json, "
                                "drives, plots, view, gif, mp4, ros ('default' = csv,npz,"
                                "json,drives,plots,view; 'all'); --gif / --mp4 add to it")
            s.add_argument("--rate-out", type=_rate_arg, default=None, metavar="HZ",
                           help="samples per second of trajectory.csv, joints.npz, "
                                "drives.csv and ros/ (quintic Hermite resampling from "
                                "q, qd, qdd; default: the plan's rate)")
        s.add_argument("--rate", type=_rate_arg, default=None, metavar="HZ",
                       help="plan at this many samples per second instead of the task "
                            "file's rate")
        s.add_argument("--clearance", type=_non_negative, default=0.0,
                       help="required clearance between bodies, in the file's length unit "
                            "(>= 0)")
        s.add_argument("--margin", type=_non_negative, default=0.0,
                       help="extra safety margin, in the file's length unit (>= 0)")
        s.add_argument("--no-interference", action="store_true", help="skip interference")
        s.add_argument("--samples-only", action="store_true",
                       help="check interference at the samples only, not between them")
        s.add_argument("--no-dynamics", action="store_true", help="skip dynamics")
        s.add_argument("-q", "--quiet", action="store_true",
                       help="print nothing but errors and the warnings that matter "
                            "(a missing mesh, a repaired rotation, exports beyond a "
                            "limit); the exit status still says feasible (0), "
                            "infeasible (1), bad input (2)")
        s.add_argument("-v", "--verbose", action="store_true",
                       help="more detail: each stage's duration, the planner's timings, "
                            "every file written with its size")
    from coopsim.cli.search import add_parser as add_search_parser
    add_search_parser(sub, _non_negative)
    s = sub.add_parser("demo", help="the paper's Example 1, end to end")
    s.add_argument("-o", "--out", default="coopsim-demo")
    s.add_argument("-q", "--quiet", action="store_true")
    s = sub.add_parser("info", help="print a robot model's tables")
    s.add_argument("model", help="shipped model name (rhino_xr3, puma560, ...), a YAML model "
                   "file or a URDF / xacro file")
    s.add_argument("--base-link", help="URDF: the chain's first link (default: the root)")
    s.add_argument("--tip-link", help="URDF: the chain's last link (default: the single leaf)")
    s.add_argument("--package-dir", action="append", dest="package_dirs", metavar="DIR",
                   help="URDF: a folder holding package://NAME/... resources (repeatable)")
    s = sub.add_parser("examples", help="list the shipped example task files, or copy them")
    s.add_argument("--copy", metavar="DIR", default=None,
                   help="copy every example into DIR (created if missing)")
    s.add_argument("--force", action="store_true",
                   help="with --copy: overwrite files of the same name in DIR")
    s = sub.add_parser("export-urdf", help="write the task's workcell as one URDF")
    s.add_argument("file", help="task file")
    s.add_argument("-o", "--out", default="cell.urdf", help="URDF file (default cell.urdf)")
    s = sub.add_parser("view", help="write a 3D viewer from a saved plan.json")
    s.add_argument("plan", help="plan.json written by coopsim run")
    s.add_argument("-o", "--out", default=None, help="viewer file (default: viewer.html "
                                                     "next to the plan)")
    return p


def _version() -> str:
    # coopsim/__init__ and coopsim._native import neither numpy nor the API modules
    from coopsim import __version__
    from coopsim._native import kind
    return f"coopsim {__version__} ({kind()} kernels)"


class _VersionAction(argparse.Action):
    """``--version``: the text is built only when asked (it loads the kernel library)."""

    def __init__(self, option_strings, dest=argparse.SUPPRESS, default=argparse.SUPPRESS,
                 help="show the version and which kernels run, then exit"):
        super().__init__(option_strings, dest=dest, default=default, nargs=0, help=help)

    def __call__(self, parser, namespace, values, option_string=None):
        sys.stdout.write(_version() + "\n")
        parser.exit()


def _plan_with_progress(task, args, console, stages=None):
    from coopsim.pipeline import plan_task

    L = task.workcell.units.length_factor
    kw = dict(interference=not getattr(args, "no_interference", False),
              dynamics=not getattr(args, "no_dynamics", False),
              clearance=getattr(args, "clearance", 0.0) * L,
              margin=getattr(args, "margin", 0.0) * L,
              continuous=not getattr(args, "samples_only", False))
    if stages is None or stages.mode == "quiet":
        return plan_task(task, **kw)
    stages.info(f"{task.name}: {len(task.workcell.robots)} robots, {len(task.phases)} "
                f"phases, {task.rate:g} samples/s")
    plan = plan_task(task, progress=stages.planning, stage_progress=stages.stage, **kw)
    stages.pause()
    timings = (plan.report or {}).get("timings") or {}
    if timings:
        stages.info("planned " + f"{plan.n_samples} samples; " + ", ".join(
            f"{k.removesuffix('_s')} {v:.2f} s" for k, v in timings.items()))
    return plan


def default_out_dir(task_file) -> "Path":
    """``./<file stem>-out`` in the current folder (not next to the task file, which may
    be inside the installed package)."""
    from pathlib import Path

    return Path.cwd() / f"{Path(task_file).stem}-out"


def cmd_plan(args, console, write: bool, out_default=None) -> int:
    from pathlib import Path

    from coopsim.fileio.examples import resolve_task_file
    from coopsim.fileio.task_file import load_task

    task_file = resolve_task_file(args.file)
    try:
        task = load_task(task_file)
    except InputError as exc:
        if not Path(task_file).exists() and str(exc).endswith("file not found"):
            from coopsim.fileio.examples import not_found_hint
            raise InputError(f"file not found ({not_found_hint()})", None,
                             args.file) from None
        raise
    if getattr(args, "rate", None) is not None:
        import dataclasses
        task = dataclasses.replace(task, rate=float(args.rate))
    out = None
    outputs = selected_outputs(args) if write else []
    if write:   # what can fail after planning is checked before planning
        from coopsim.outputs import check_disk_space, check_outputs_possible
        out = Path(args.out) if args.out else (out_default or default_out_dir(args.file))
        check_outputs_possible(gif="gif" in outputs, mp4="mp4" in outputs,
                               ros="ros" in outputs)
        from coopsim.outputs import check_rate_out
        check_rate_out(task, getattr(args, "rate_out", None))
        check_disk_space(out, task=task, outputs=outputs,   # before creating `out`
                         rate_out=getattr(args, "rate_out", None))
    created = ensure_writable_dir(out) if write else []
    try:    # an error before a file is written leaves no folder this run created
        return _plan_and_write(task, args, console, write, out, outputs)
    except BaseException:
        remove_created(created)
        raise


def _plan_and_write(task, args, console, write, out, outputs) -> int:
    from rich.console import Console

    from coopsim.cli.report import print_report

    if write:
        from coopsim.outputs import check_output_folders
        check_output_folders(out, outputs)
    from coopsim.cli.progress import StageProgress
    stages = StageProgress.for_args(args, error_console(Console))
    try:
        plan = _plan_with_progress(task, args, console, stages)
        print_report(plan, console)
        if write:
            from coopsim.outputs import check_disk_space, write_outputs
            check_disk_space(out, plan=plan, outputs=outputs,
                             rate_out=getattr(args, "rate_out", None))
            notes = []
            files = write_outputs(plan, out, outputs=outputs, progress=stages.files,
                                  rate_out=getattr(args, "rate_out", None), notes=notes)
            stages.pause()
            stages.written(files)
            if notes:   # one line, the worst; the others are in the status bits
                stages.warn(notes[0] + (
                    f" (and {len(notes) - 1} more)" if len(notes) > 1 else ""))
            _note_long_yaml(files, stages)
    finally:
        stages.close()
    if write:
        console.print(f"Wrote {len(files)} files to {out}/: "
                      + ", ".join(sorted(_relative(f, out) for f in files)))
    return EXIT_OK if plan.feasible else EXIT_INFEASIBLE


def _note_long_yaml(files, stages) -> None:
    """Say when a JointTrajectory YAML is too long for ``ros2 topic pub "$(cat FILE)"``
    (one command-line argument holds at most 128 KiB on Linux)."""
    from coopsim.fileio.ros import ARG_MAX_BYTES
    long = [f for f in files if f.name.endswith("_joint_trajectory.yaml")
            and f.stat().st_size > ARG_MAX_BYTES]
    if long:
        stages.note(f"{long[0].name} and the other trajectory YAML files are longer than "
                    "one command-line argument may be (128 KiB): send them with ros2 bag "
                    "play ros/bag, or write fewer points with --rate-out (docs/outputs.md)"
                    if len(long) > 1 else
                    f"{long[0].name} is longer than one command-line argument may be "
                    "(128 KiB): send it with ros2 bag play ros/bag, or write fewer points "
                    "with --rate-out (docs/outputs.md)")


def _relative(path, folder) -> str:
    """``path`` inside ``folder`` as ``ros/bag/metadata.yaml`` (else its name)."""
    from pathlib import Path
    try:
        return Path(path).relative_to(folder).as_posix()
    except ValueError:
        return Path(path).name


def cmd_info(args, console) -> int:
    from coopsim.cli.info import print_model_info
    from coopsim.fileio.model_file import load_model

    print_model_info(load_model(args.model, args.base_link, args.tip_link,
                                args.package_dirs), console)
    return EXIT_OK


def cmd_examples(args, console) -> int:
    from coopsim.fileio.examples import copy_examples, example_files, example_summary

    if args.copy is None:
        for p in example_files():
            console.print(f"[bold]{p.name}[/bold]  {example_summary(p)}", highlight=False)
        console.print(f"Run one by name (coopsim run {example_files()[0].stem}) or copy them "
                      "to edit: coopsim examples --copy DIR", markup=False, highlight=False)
        return EXIT_OK
    done = copy_examples(args.copy, overwrite=args.force)
    console.print(f"Copied {len(done)} examples to {args.copy}/: "
                  + ", ".join(p.name for p in done), markup=False, highlight=False)
    return EXIT_OK


def cmd_view(args, console) -> int:
    from pathlib import Path

    from coopsim.fileio.export import AtomicFileSet, load_plan_json
    from coopsim.viz import write_viewer

    plan = load_plan_json(args.plan)
    out = Path(args.out) if args.out else Path(args.plan).with_name("viewer.html")
    with AtomicFileSet() as fs:     # an error names `out`, not a temporary file
        fs.write_with(out, lambda tmp: write_viewer(plan, tmp))
    console.print(f"Wrote {out}")
    return EXIT_OK


def cmd_export_urdf(args, console) -> int:
    from pathlib import Path

    from coopsim.fileio.examples import resolve_task_file
    from coopsim.fileio.export import AtomicFileSet
    from coopsim.fileio.task_file import load_task
    from coopsim.fileio.urdf_write import cell_urdf

    task = load_task(resolve_task_file(args.file))      # or a shipped example's name
    text = cell_urdf(task.workcell, task.name)
    out = Path(args.out)
    with AtomicFileSet() as fs:
        with open(fs.path_for(out), "w", encoding="utf-8") as fh:
            fh.write(text)
    console.print(f"Wrote {out}: {len(task.workcell.robots)} robots on their bases, "
                  f"{task.workcell.object.name} at its start pose")
    return EXIT_OK


def cmd_demo(args, console) -> int:
    from coopsim.fileio.examples import EXAMPLES_DIR

    ex = EXAMPLES_DIR / "paper_example1.yaml"
    console.print(f"[bold]coopsim demo[/bold]: the paper's Example 1 ({ex.name}): two Rhino "
                  "XR-3 arms lift a 30 cm bar 17 cm, then turn it 90 degrees.")
    args.file = str(ex)
    return cmd_plan(args, console, write=True)


def _terminate(signum, frame):
    """SIGTERM (``kill``, a CI timeout): unwind like Ctrl-C, so that half-written
    outputs are removed (their temporaries are deleted on the way out)."""
    raise KeyboardInterrupt


def _no_huge_pages() -> None:
    """Ask numpy (imported after this) not to mark its large arrays for transparent huge
    pages, unless the user's environment says otherwise (``NUMPY_MADVISE_HUGEPAGE``).
    Where the kernel then compacts memory on the first touch of such an array (THP
    ``defrag`` set to ``madvise``, a common default), a plan's fresh arrays stall for
    milliseconds per MiB: plans of 10 kHz ran about 30% slower in a fresh process, and
    unevenly (BENCHMARKS.md, "Huge pages"). Results do not change."""
    os.environ.setdefault("NUMPY_MADVISE_HUGEPAGE", "0")


#: glibc ``mallopt`` parameters (malloc.h) and the values the command sets for itself.
_M_TRIM_THRESHOLD, _M_MMAP_THRESHOLD = -1, -3
#: Freed memory kept at the top of the heap at most before it is given back: -1, never
#: (glibc's mallopt: "disables trimming completely"; a threshold of 1 GiB, say, made the
#: cooperation pipeline at 1,000,000 samples 1.7-2.3x slower per added sample than at
#: 100,000: each run's freed gigabytes given back, then faulted in again).
KEEP_FREED = -1
#: Allocations from this size on are mapped on their own (and unmapped when freed):
#: above a plan's arrays (a 10 kHz plan's poses are 35 MiB; at 32 MiB, glibc's default
#: largest, those were faulted in again at every plan: 5-25% slower).
MMAP_FROM = 1 << 30


def _keep_freed_memory() -> bool:
    """Ask glibc's malloc to keep the memory a stage frees for the next stage's arrays,
    instead of giving it back to the system at once and faulting fresh pages in again
    (a plan's arrays are freed and allocated again many times: with glibc's defaults a
    1 kHz plan faults in about 25 MiB of fresh pages; ``coopsim run`` at 10 kHz took
    0.74-1.0x the time with this, BENCHMARKS.md "The command's malloc").
    Only for the command's own process, only where the C library is glibc, and never
    over the user's own settings (any ``MALLOC_*`` variable or ``GLIBC_TUNABLES``).
    Results do not change. True when set."""
    if os.environ.get("GLIBC_TUNABLES") or any(k.startswith("MALLOC_") for k in os.environ):
        return False
    try:
        if not os.confstr("CS_GNU_LIBC_VERSION").startswith("glibc"):
            return False
    except (ValueError, OSError, AttributeError):      # not glibc (musl, macOS, Windows)
        return False
    import ctypes

    try:
        mallopt = ctypes.CDLL(None).mallopt
    except (OSError, AttributeError):
        return False
    mallopt.argtypes, mallopt.restype = (ctypes.c_int, ctypes.c_int), ctypes.c_int
    return bool(mallopt(_M_MMAP_THRESHOLD, MMAP_FROM)) and \
        bool(mallopt(_M_TRIM_THRESHOLD, KEEP_FREED))


def _blas_threads_without_signals() -> None:
    """Import numpy with SIGINT and SIGTERM blocked on this thread, so that the threads
    its BLAS library starts at load time inherit them blocked: the system then delivers
    Ctrl-C and ``kill`` to the main thread, which Python's handlers need (delivered to a
    BLAS thread, they left a sleep or a wait of the main thread running to its end).
    coopsim's own worker threads block them themselves
    (:func:`coopsim.spatial.signals_to_main_thread`)."""
    import signal

    if not hasattr(signal, "pthread_sigmask") or "numpy" in sys.modules:
        return
    old = signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT, signal.SIGTERM})
    try:
        import numpy  # noqa: F401
    finally:
        signal.pthread_sigmask(signal.SIG_SETMASK, old)


def main(argv=None) -> int:
    if (sys.argv[1:] if argv is None else list(argv)) == ["--version"]:
        sys.stdout.write(_version() + "\n")   # the common case, without building the parser
        return EXIT_OK
    if argv is None:    # the command itself (not a call from Python code)
        _no_huge_pages()
        _keep_freed_memory()
        try:
            import signal
            signal.signal(signal.SIGTERM, _terminate)
        except (ValueError, OSError):   # not the main thread
            pass
    args = _parser().parse_args(argv)
    if argv is None and args.cmd != "examples":     # past the usage errors, and the
        _blas_threads_without_signals()              # one command without numpy
    from rich.console import Console   # after parsing: --version and usage errors skip it

    # the terminal's width (or COLUMNS); piped or redirected, rich's 80 columns, which
    # the report fits (tables fold their cells, long lines wrap between words)
    console = _report_console(Console)
    quiet = bool(getattr(args, "quiet", False))
    if quiet:       # -q: no report, no summary lines (errors go to `err`)
        console.quiet = True
    err = error_console(Console)

    # a library's warning (a dask port notice, a numpy edge case) is one line on stderr,
    # not the file:line, source line and multi-line text Python prints by default
    def show(message, category, *rest, **kw):
        if not quiet or _matters(category):
            err.print(f"coopsim: warning: {_first_line(message)}", markup=False,
                      highlight=False, soft_wrap=True)

    with warnings.catch_warnings():
        warnings.showwarning = show
        return _dispatch(args, console, err)


def _matters(category) -> bool:
    """Whether a warning is printed also with ``-q``: coopsim's own warnings (a mesh
    that cannot be found, so a link falls back to capsules: ``GeometryWarning``; a
    rotation of the task file replaced by the nearest one: ``FrameWarning``) change
    what is planned from what the files say. Other libraries' warnings (numpy edge
    cases, a Dask port notice) do not, and are left out. (The exports beyond a joint
    limit after ``--rate-out`` are printed too, by ``StageProgress.warn``.)"""
    return isinstance(category, type) and category.__module__.startswith("coopsim.")


def error_console(Console):
    """The console on the standard error (errors, warnings, the progress display).

    When its reader goes away (``coopsim run ... 2>&1 >/dev/null | head -1``, a log
    viewer closed), the progress and log lines are dropped and the run goes on: the
    files are written and the exit status is the plan's, as for a closed standard
    output. rich's default would exit with status 1 ("infeasible" here)."""

    class ErrorConsole(Console):
        def on_broken_pipe(self) -> None:
            self.quiet = True
            _silence(sys.stderr)

    return ErrorConsole(stderr=True)


#: What a failed write to the standard output is called in an error message.
STDOUT_NAME = "the standard output (the report)"


class _ReportStream:
    """The standard output (looked up at each write, as rich does), with an error that
    is not a broken pipe (a full disk: ``> /dev/full``) naming it."""

    def _stream(self):
        return sys.stdout

    def write(self, text):
        try:
            return self._stream().write(text)
        except BrokenPipeError:
            raise
        except OSError as exc:
            raise _stdout_error(exc) from None

    def flush(self):
        try:
            self._stream().flush()
        except BrokenPipeError:
            raise
        except OSError as exc:
            raise _stdout_error(exc) from None

    def __getattr__(self, name):     # isatty, fileno, encoding, ... of the real stream
        return getattr(self._stream(), name)


def _stdout_error(exc: OSError) -> OSError:
    _silence_stdout()    # what is still buffered must not fail again at exit
    return OSError(exc.errno, exc.strerror or str(exc), STDOUT_NAME)


def _silence_stdout() -> None:
    """Point the standard output's descriptor at /dev/null (the Python documentation's
    pattern for a closed pipe, see the note on SIGPIPE in the signal module's page)."""
    _silence(sys.stdout)


def _silence(stream) -> None:
    """Point ``stream``'s descriptor at /dev/null, so that what is still buffered does
    not fail again (Python would exit 120 when flushing it at exit)."""
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, stream.fileno())
        os.close(devnull)
    except (OSError, ValueError, AttributeError):   # no descriptor (a StringIO): no-op
        pass


def _report_console(Console):
    """The console of the report on the standard output.

    A reader that stops early (``coopsim run ... | head -1``, quitting ``less``) closes
    the pipe: the rest of the report is dropped, but the command goes on (the output
    files are still written) and exits with the plan's own status. rich's default would
    exit with status 1, which means "infeasible" here."""

    class ReportConsole(Console):
        def on_broken_pipe(self) -> None:
            self.quiet = True      # nothing more is printed
            _silence_stdout()

    return ReportConsole(file=_ReportStream())


def _first_line(message) -> str:
    lines = [ln.strip() for ln in str(message).splitlines() if ln.strip()]
    text = " ".join(lines) if lines else type(message).__name__
    return printable(text, 300)


def _dispatch(args, console, err) -> int:
    try:
        if args.cmd in ("run", "check"):
            return cmd_plan(args, console, write=args.cmd == "run")
        if args.cmd == "demo":
            return cmd_demo(args, console)
        if args.cmd == "info":
            return cmd_info(args, console)
        if args.cmd == "view":
            return cmd_view(args, console)
        if args.cmd == "export-urdf":
            return cmd_export_urdf(args, console)
        if args.cmd == "search":
            from coopsim.cli.search import cmd_search
            return cmd_search(args, console, err)
        if args.cmd == "examples":
            return cmd_examples(args, console)
    except InputError as exc:
        err.print(f"coopsim: error: {exc}", markup=False, highlight=False, soft_wrap=True)
        return EXIT_BAD_INPUT
    except InfeasibleError as exc:   # no timing makes the motion feasible: no plan at all
        err.print(f"coopsim: infeasible: {exc}", markup=False, highlight=False,
                  soft_wrap=True)
        return EXIT_INFEASIBLE
    except OSError as exc:   # e.g. an output folder that cannot be written, a full disk
        where = f"{printable(exc.filename)}: " if getattr(exc, "filename", None) else ""
        err.print(f"coopsim: error: {where}{printable(exc.strerror or exc)}", markup=False,
                  highlight=False, soft_wrap=True)
        return EXIT_BAD_INPUT
    except KeyboardInterrupt:
        err.print("coopsim: interrupted")
        return 130
    except Exception as exc:  # noqa: BLE001 - a bug: one line, traceback only on request
        if os.environ.get("COOPSIM_DEBUG"):
            raise
        err.print(f"coopsim: internal error: {type(exc).__name__}: {printable(exc, 400)} "
                  "(this is a bug in coopsim; set COOPSIM_DEBUG=1 for the traceback)",
                  markup=False, highlight=False, soft_wrap=True)
        return EXIT_INTERNAL
    return EXIT_BAD_INPUT


if __name__ == "__main__":
    sys.exit(main())

"""Start-up and whole-process times of the ``coopsim`` command (what a user waits for).

Each command runs as a separate process, repeated, and the median wall time is printed
(the first run is a warm-up: it fills the file cache) with the load average beside it.
Targets (issue 15): ``coopsim --version`` <= 100 ms and ``coopsim check
examples/paper_example1.yaml`` <= 0.6 s. The check is reported with its import share
(``-X importtime``), the largest imports, and the planner's own stage times from one
run in this process, so that what is left to cut can be read off.

The processes run as an installed package does: with its bytecode compiled (``pip``
compiles it at install time, and Python writes it on first import). Where the
environment sets ``PYTHONDONTWRITEBYTECODE`` and the package is an editable install,
every start would compile each module from source again (0.1-0.2 s of a ``check``); so
the script compiles coopsim's and the site-packages' modules once (``compileall``) and
runs the commands without that variable.

    python benchmarks/bench_cli.py [--quick]
"""

from __future__ import annotations

import os
import shutil
import statistics
import subprocess
import sys
import time
from pathlib import Path

VERSION_TARGET_S = 0.100
CHECK_TARGET_S = 0.6


def _coopsim() -> list[str]:
    exe = Path(sys.executable).with_name("coopsim")
    if exe.exists():
        return [str(exe)]
    found = shutil.which("coopsim")
    return [found] if found else [sys.executable, "-m", "coopsim.cli.main"]


def _installed_env() -> dict:
    """The environment of the timed processes, after compiling the bytecode of coopsim
    and of the site-packages once (what an installed package has)."""
    import compileall
    import sysconfig

    import coopsim
    for d in {Path(coopsim.__file__).parent, Path(sysconfig.get_paths()["purelib"])}:
        compileall.compile_dir(str(d), quiet=1, workers=0)
    env = dict(os.environ)
    env.pop("PYTHONDONTWRITEBYTECODE", None)
    return env


_ENV: dict = {}


def _env() -> dict:
    if not _ENV:
        _ENV.update(_installed_env())
    return _ENV


def wall_times(args, repeats: int) -> list[float]:
    cmd = _coopsim() + list(args)
    env = _env()
    subprocess.run(cmd, capture_output=True, check=False, env=env)        # warm-up
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        r = subprocess.run(cmd, capture_output=True, check=False, env=env)
        times.append(time.perf_counter() - t0)
        if r.returncode not in (0, 1):
            raise RuntimeError(f"{' '.join(cmd)} failed: {r.stderr.decode()[-500:]}")
    return times


def import_times(args) -> tuple[float, list[tuple[float, str]]]:
    """Seconds spent importing modules in one run (sum of the top-level ``-X importtime``
    entries) and the eight packages whose own modules took longest (each module's self
    time, summed per top-level package: scipy's share, not numpy's under it)."""
    cmd = [sys.executable, "-X", "importtime", "-m", "coopsim.cli.main", *args]
    err = subprocess.run(cmd, capture_output=True, text=True, env=_env()).stderr
    total = 0
    by_package: dict[str, int] = {}
    for line in err.splitlines():
        if line.startswith("import time:") and "|" in line:
            self_us, cum_us, name = line.removeprefix("import time:").split("|")
            if not cum_us.strip().isdigit():
                continue                        # the header line
            if not name.startswith("  "):
                total += int(cum_us)
            top = name.strip().split(".")[0]
            by_package[top] = by_package.get(top, 0) + int(self_us)
    biggest = sorted(((v / 1e6, k) for k, v in by_package.items()), reverse=True)[:8]
    return total / 1e6, biggest


def import_seconds(args) -> float:
    """Seconds spent importing modules in one run (sum of the top-level -X importtime)."""
    return import_times(args)[0]


def stage_times() -> dict:
    """The planner's stage times (s) of ``check paper_example1`` in this process (after
    one warm-up plan, so imports are not in them)."""
    import time as _time

    from coopsim import load_task, plan_task
    from coopsim.fileio.examples import resolve_task_file
    task = load_task(resolve_task_file("paper_example1"))
    plan_task(task)
    t0 = _time.perf_counter()
    task = load_task(resolve_task_file("paper_example1"))
    t_load = _time.perf_counter() - t0
    plan = plan_task(task)
    return {"load_task_s": t_load, **plan.report["timings"]}


def _load() -> str:
    return f"load {os.getloadavg()[0]:.1f}"


def main(quick: bool = False) -> None:
    n = 5 if quick else 21
    load0 = _load()
    v = wall_times(["--version"], n)
    med = statistics.median(v)
    print(f"coopsim --version: median {1e3 * med:.0f} ms over {n} runs "
          f"(min {1e3 * min(v):.0f}, max {1e3 * max(v):.0f}; {load0}); target <= "
          f"{1e3 * VERSION_TARGET_S:.0f} ms: {'met' if med <= VERSION_TARGET_S else 'NOT met'}")
    m = 3 if quick else 7
    load0 = _load()
    c = wall_times(["check", "paper_example1", "-q"], m)
    med = statistics.median(c)
    imp, biggest = import_times(["check", "paper_example1", "-q"])
    print(f"coopsim check paper_example1 -q: median {med:.2f} s over {m} runs (min "
          f"{min(c):.2f}, max {max(c):.2f}; {load0}); target <= {CHECK_TARGET_S:g} s: "
          f"{'met' if med <= CHECK_TARGET_S else 'NOT met'}")
    print(f"  imports (one -X importtime run) {imp:.2f} s, largest: "
          + ", ".join(f"{k} {s:.2f}" for s, k in biggest))
    print("  planner stages (this process, after a warm-up): " + ", ".join(
        f"{k.removesuffix('_s')} {v:.3f} s" for k, v in stage_times().items()))

if __name__ == "__main__":
    from _harness import exit_on_help
    exit_on_help(__doc__)
    main(quick="--quick" in sys.argv)

"""Start-up and whole-process times of the ``coopsim`` command (what a user waits for).

Each command runs as a separate process, repeated, and the median wall time is printed
(the first run is a warm-up: it fills the file cache). Targets: ``coopsim --version``
<= 100 ms; ``coopsim check paper_example1`` is reported with its import share
(``-X importtime``), which lazy imports keep to what the check really uses.

    python benchmarks/bench_cli.py [--quick]
"""

from __future__ import annotations

import shutil
import statistics
import subprocess
import sys
import time
from pathlib import Path

VERSION_TARGET_S = 0.100


def _coopsim() -> list[str]:
    exe = Path(sys.executable).with_name("coopsim")
    if exe.exists():
        return [str(exe)]
    found = shutil.which("coopsim")
    return [found] if found else [sys.executable, "-m", "coopsim.cli.main"]


def wall_times(args, repeats: int) -> list[float]:
    cmd = _coopsim() + list(args)
    subprocess.run(cmd, capture_output=True, check=False)        # warm-up
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        r = subprocess.run(cmd, capture_output=True, check=False)
        times.append(time.perf_counter() - t0)
        if r.returncode not in (0, 1):
            raise RuntimeError(f"{' '.join(cmd)} failed: {r.stderr.decode()[-500:]}")
    return times


def import_seconds(args) -> float:
    """Seconds spent importing modules in one run (sum of the top-level -X importtime)."""
    cmd = [sys.executable, "-X", "importtime", "-m", "coopsim.cli.main", *args]
    err = subprocess.run(cmd, capture_output=True, text=True).stderr
    total = 0
    for line in err.splitlines():
        if line.startswith("import time:") and "|" in line:
            parts = line.split("|")
            name = parts[2]
            if not name.startswith("  ") and parts[1].strip().isdigit():
                total += int(parts[1])
    return total / 1e6


def main(quick: bool = False) -> None:
    n = 5 if quick else 21
    v = wall_times(["--version"], n)
    med = statistics.median(v)
    print(f"coopsim --version: median {1e3 * med:.0f} ms over {n} runs "
          f"(min {1e3 * min(v):.0f}, max {1e3 * max(v):.0f}); target <= "
          f"{1e3 * VERSION_TARGET_S:.0f} ms: {'met' if med <= VERSION_TARGET_S else 'NOT met'}")
    m = 3 if quick else 7
    c = wall_times(["check", "paper_example1", "-q"], m)
    print(f"coopsim check paper_example1 -q: median {statistics.median(c):.2f} s over {m} "
          f"runs, of which imports {import_seconds(['check', 'paper_example1', '-q']):.2f} s")


if __name__ == "__main__":
    main(quick="--quick" in sys.argv)

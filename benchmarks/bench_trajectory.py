"""Benchmark: evaluate a multi-segment Cartesian object path on 100,000 samples.

Run: ``python benchmarks/bench_trajectory.py``. Prints the median of several runs
for each via mode and rotation option (the machine is shared and noisy).
"""

from __future__ import annotations

import statistics
import time

import numpy as np

from coopsim.spatial import matrices_from_euler, transforms_from
from coopsim.trajectory import CartesianPath, ViaPoint

N_SAMPLES = 100_000
REPEATS = 5


def _path(mode: str, rotation: str) -> CartesianPath:
    rng = np.random.default_rng(0)
    vias = [ViaPoint(transforms_from(matrices_from_euler(rng.uniform(-1, 1, 3)),
                                     rng.uniform(-0.3, 0.3, 3)),
                     v_max=0.2, a_max=0.5, w_max=0.5, alpha_max=1.0)
            for _ in range(10)]
    return CartesianPath(np.eye(4), vias, mode=mode, rotation=rotation)


def main() -> dict[str, float]:
    results = {}
    for mode in ("stop", "blend"):
        for rotation in ("euler", "axis"):
            path = _path(mode, rotation)
            t = np.linspace(path.t0, path.t_end, N_SAMPLES)
            path.evaluate(t)  # warm-up
            times = []
            for _ in range(REPEATS):
                start = time.perf_counter()
                path.evaluate(t)
                times.append(time.perf_counter() - start)
            best = statistics.median(times)
            key = f"{mode}/{rotation}"
            results[key] = best
            print(f"CartesianPath.evaluate {key:12s} 10 segments, {N_SAMPLES} samples: "
                  f"{best * 1e3:7.1f} ms")
    return results


if __name__ == "__main__":
    from _harness import exit_on_help
    exit_on_help(__doc__)
    main()

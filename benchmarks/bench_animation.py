"""Animation export time for ``examples/three_robots.yaml`` (target: <= 10 s per file).

Plans the example once (not timed), then writes ``animation.gif`` and ``animation.mp4``
(800 x 600, 15 frames/s, as ``coopsim run --gif/--mp4`` does) several times and prints
each run's wall time, the frame count and the time per frame.

    python benchmarks/bench_animation.py [--repeats N]
"""

from __future__ import annotations

import argparse
import os
import tempfile
import time
from pathlib import Path

TARGET_S = 10.0


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeats", type=int, default=3)
    args = ap.parse_args()
    import coopsim
    from coopsim.viz.animation import frame_times, write_animation

    plan = coopsim.plan_task(coopsim.load_task(coopsim.example_file("three_robots")))
    n = len(frame_times(plan.t, 15.0))
    print(f"three_robots: {plan.t[-1]:.2f} s, {n} frames at 15 frames/s")
    with tempfile.TemporaryDirectory() as tmp:
        for ext in ("gif", "mp4"):
            times, cpu = [], []
            for _ in range(args.repeats):
                t0, c0 = time.perf_counter(), os.times()
                out = write_animation(plan, Path(tmp) / f"animation.{ext}", progress=False)
                c1 = os.times()
                times.append(time.perf_counter() - t0)
                # this process and the ffmpeg it ran (a loaded machine stretches the wall)
                cpu.append(sum(c1[:4]) - sum(c0[:4]))
            size = out.stat().st_size / 1e6
            ok = "ok" if max(times) <= TARGET_S else "OVER"
            print(f"{ext}: {', '.join(f'{x:.2f}' for x in times)} s "
                  f"({min(times) / n * 1e3:.1f}-{max(times) / n * 1e3:.1f} ms/frame, "
                  f"{size:.1f} MB; CPU {', '.join(f'{x:.2f}' for x in cpu)} s) "
                  f"target {TARGET_S:.0f} s: {ok}")


if __name__ == "__main__":
    main()

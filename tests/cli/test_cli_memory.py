"""The command keeps freed memory for its next arrays (cli.main._keep_freed_memory):
glibc's malloc asked not to give freed memory back at once, never over the user's own
malloc settings. Checked by what the process's resident memory does after freeing."""

import os
import subprocess
import sys

import pytest

glibc = pytest.mark.skipif(
    not sys.platform.startswith("linux") or not hasattr(os, "confstr")
    or not (os.confstr("CS_GNU_LIBC_VERSION") or "").startswith("glibc"),
    reason="glibc's malloc only")

# what _keep_freed_memory returned, then two measures of what freed memory does
PROBE = """
import sys
import numpy as np
from coopsim.cli import main as m
tuned = m._keep_freed_memory() if sys.argv[1] == "tune" else None

def rss():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * 4096 / 2**20

# a 40 MiB array (a 10 kHz plan's poses are 35 MiB) made and freed 8 times, first
# (no freed memory in the heap yet that could hold it): the pages faulted in per time
# after the first (MiB)
import resource
big = np.ones(5 << 20)
del big
f0 = resource.getrusage(resource.RUSAGE_SELF).ru_minflt
for _ in range(8):
    big = np.ones(5 << 20)
    del big
faulted = (resource.getrusage(resource.RUSAGE_SELF).ru_minflt - f0) * 4096 / 2**20 / 8
# then 64 arrays of 1 MiB made and freed: the resident memory given back (MiB)
keep = [np.zeros(1 << 17) for _ in range(4)]
arrays = [np.ones(1 << 17) for _ in range(64)]
full = rss()
del arrays
given = full - rss()
print(tuned, given, faulted)
"""


def _probe(mode, **env):
    e = {k: v for k, v in os.environ.items()
         if not k.startswith("MALLOC_") and k != "GLIBC_TUNABLES"}
    e["NUMPY_MADVISE_HUGEPAGE"] = "0"      # as the command: pages counted at 4 KiB
    e.update(env)
    out = subprocess.run([sys.executable, "-c", PROBE, mode], env=e, capture_output=True,
                         text=True, check=True).stdout.split()
    return out[0], float(out[1]), float(out[2])


@glibc
def test_freed_memory_is_kept_by_the_command_and_given_back_otherwise():
    tuned, given, faulted = _probe("tune")
    assert tuned == "True"
    assert given < 8                  # the 64 MiB freed stay in the process
    assert faulted < 4                # a large array's pages reused, not faulted again
    _, given, faulted = _probe("none")         # glibc's defaults: returned at once
    assert given > 48
    assert faulted > 30               # mapped on its own: faulted in every time


@glibc
@pytest.mark.parametrize("env", [{"MALLOC_TRIM_THRESHOLD_": "0"}, {"MALLOC_ARENA_MAX": "2"},
                                 {"GLIBC_TUNABLES": "glibc.malloc.trim_threshold=0"}])
def test_the_users_own_malloc_settings_are_left_alone(env):
    tuned, given, _ = _probe("tune", **env)
    assert tuned == "False"
    if "ARENA" not in next(iter(env)):          # trim threshold 0: returned at once
        assert given > 48


def test_the_command_sets_it_and_a_call_from_python_does_not(monkeypatch):
    from coopsim.cli import main as m

    calls = []
    monkeypatch.setattr(m, "_keep_freed_memory", lambda: calls.append(1) or True)
    monkeypatch.setattr(m, "_no_huge_pages", lambda: None)
    assert m.main(["examples"]) == 0             # from Python: the caller's process
    assert calls == []
    monkeypatch.setattr(sys, "argv", ["coopsim", "examples"])
    assert m.main() == 0                         # the command itself
    assert calls == [1]


@pytest.mark.skipif(not os.path.exists("/proc/self/task"), reason="Linux /proc only")
def test_the_commands_other_threads_block_ctrl_c_and_sigterm():
    # the command's first numpy import with SIGINT / SIGTERM blocked: the BLAS threads
    # started at load time inherit the mask; the main thread keeps them
    code = """
import os, sys, threading
from coopsim.cli import main as m
m._blas_threads_without_signals()
import numpy as np
np.ones((300, 300)) @ np.ones((300, 300))          # BLAS threads at work
from coopsim.interference.stream import SampleStream
main_id = threading.get_native_id()
for t in os.listdir("/proc/self/task"):
    with open(f"/proc/self/task/{t}/status") as f:
        blk = int(next(l for l in f if l.startswith("SigBlk")).split()[1], 16)
    print(int(t) == main_id, bool(blk & (1 << 1)), bool(blk & (1 << 14)))
"""
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True).stdout.splitlines()
    rows = [line.split() for line in out if line.strip()]
    main_rows = [r for r in rows if r[0] == "True"]
    others = [r for r in rows if r[0] == "False"]
    assert main_rows == [["True", "False", "False"]]
    assert all(r[1:] == ["True", "True"] for r in others)

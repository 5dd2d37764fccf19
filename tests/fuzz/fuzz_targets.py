"""Targets with known faults, to test the fuzzer's own machinery (fuzz/fuzz.py --target)."""

import time


def faulty(kind, text, plan, workdir):
    """A crash, a hang, a memory blow-up or a bad message, chosen by a word in the text."""
    if "boom" in text:
        raise ZeroDivisionError("boom")
    if "spin" in text:
        while True:      # pure Python: the worker's timer stops it
            pass
    if "sleep" in text:
        time.sleep(3600)
    if "nap" in text:        # waits (a loaded machine's wall time), computes nothing
        time.sleep(0.5)
    if "eat" in text:        # like a plan asking for 497 GiB: refused by the limit at once
        import numpy as np
        return "plan", str(np.empty(2 ** 37).size)
    return "input_error", "case.yaml:1: fine"

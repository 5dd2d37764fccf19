"""The cooperation path computed ahead on a second thread (planner._Planner.
_start_prefetch): used where it is for the same path and times, the plan the same bit for
bit as without it; left where it is not, or after an error, and its thread always ends."""

import dataclasses
import threading
from pathlib import Path

import numpy as np
import pytest

import coopsim
from coopsim import _native
from coopsim.planning import planner as planner_mod
from coopsim.planning.planner import plan_phases

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"
needs_kernel = pytest.mark.skipif(_native.library() is None, reason="compiled kernels not built")

_ARRAYS = ("q", "qd", "qdd", "X_BT", "V_BT", "X_BT_target", "V_BT_target", "status",
           "grasped", "manipulability")


def _task(name="paper_example1.yaml", rate=100.0):
    return dataclasses.replace(coopsim.load_task(EXAMPLES / name), rate=rate)


def _leader_task():
    text = (EXAMPLES / "paper_example1.yaml").read_text()
    return dataclasses.replace(
        coopsim.load_task_text(text.replace("\nphases:", "\nleader: robot1\nphases:", 1),
                               "lead.yaml"), rate=100.0)


@pytest.fixture
def taken(monkeypatch):
    """Every prefetch start and what each phase took: ``{"started": n, "used": [...]}``."""
    monkeypatch.setattr(planner_mod, "PREFETCH_MIN", 1)
    seen = {"started": 0, "used": []}
    real_start, real_take = planner_mod._Planner._start_prefetch, planner_mod._Planner._take_prefetch

    def start(self):
        real_start(self)
        seen["started"] += self._prefetch is not None

    def take(self, ph, path, tau):
        got = real_take(self, ph, path, tau)
        if ph is not None:
            seen["used"].append(got is not None)
        return got
    monkeypatch.setattr(planner_mod._Planner, "_start_prefetch", start)
    monkeypatch.setattr(planner_mod._Planner, "_take_prefetch", take)
    return seen


def _same_plans(a, b):
    for f in ("t", "phase", "X_RP", "V_RP", "A_RP"):
        np.testing.assert_array_equal(getattr(a, f), getattr(b, f), err_msg=f)
    for x, y in zip(a.robots, b.robots):
        for f in _ARRAYS:
            u, v = getattr(x, f, None), getattr(y, f, None)
            if u is None or v is None:
                assert u is None and v is None, f
            else:
                np.testing.assert_array_equal(u, v, err_msg=f)


def _left_to_the_phase(taken):
    """Example 1 planned without a stream and with one: the path computed ahead was
    started but not taken (the phase computed its own), the same plan."""
    task = _task()
    a = plan_phases(task)
    b = plan_phases(task, on_samples=lambda *args: None)
    assert taken["started"] == 1 and taken["used"] == [False, False]
    _same_plans(a, b)


@needs_kernel
@pytest.mark.parametrize("make", [lambda: _task(), lambda: _task("paper_example2.yaml"),
                                  lambda: _task("two_ur5e_tray.yaml"), _leader_task],
                         ids=["example1", "example2", "two_ur5e", "leader"])
def test_the_path_computed_ahead_gives_the_plan_without_it(make, taken):
    task = make()
    a = plan_phases(task)                                      # no stream: no prefetch
    assert taken == {"started": 0, "used": [False]}
    b = plan_phases(task, on_samples=lambda *args: None)
    assert taken["started"] == 1 and taken["used"] == [False, True]
    _same_plans(a, b)
    assert not any(t.name == "coopsim-prefetch" for t in threading.enumerate())


@needs_kernel
def test_a_short_cooperation_or_a_timed_one_is_not_computed_ahead(taken, monkeypatch):
    monkeypatch.setattr(planner_mod, "PREFETCH_MIN", 10 ** 6)
    plan_phases(_task(), on_samples=lambda *args: None)
    assert taken == {"started": 0, "used": [False]}
    monkeypatch.setattr(planner_mod, "PREFETCH_MIN", 1)
    task = _task("paper_example1_fastest.yaml", rate=50.0)      # time scaling: its own path
    assert any(ph.time_scaling for ph in task.phases if ph.kind == "cooperation")
    a = plan_phases(task, on_samples=lambda *args: None)
    assert taken["started"] == 0
    _same_plans(a, plan_phases(task))


@needs_kernel
def test_other_times_are_not_taken(taken, monkeypatch):
    """The times computed ahead are those of a phase that is not the plan's first; other
    times (here: made so) leave the phase to compute its own, the same plan."""
    real = planner_mod._Planner._local_times

    def shifted(self, duration):
        tau = real(self, duration)
        return tau + 1e-9 * (self.task.phases[self.k_phase].kind == "cooperation")
    monkeypatch.setattr(planner_mod._Planner, "_local_times", shifted)
    _left_to_the_phase(taken)


@needs_kernel
def test_an_error_on_the_prefetch_thread_leaves_the_phase_to_compute_it(taken, monkeypatch):
    real = planner_mod.tool_motion_in_base

    def failing(*args, out=None):
        if out is not None:                                    # the thread's calls only
            raise RuntimeError("kernel failed")
        return real(*args)
    monkeypatch.setattr(planner_mod, "tool_motion_in_base", failing)
    _left_to_the_phase(taken)


@needs_kernel
def test_the_thread_ends_when_an_earlier_phase_fails(taken, monkeypatch):
    def boom(self, *args, **kw):
        raise coopsim.InputError("no way", "phases[1]")
    monkeypatch.setattr(planner_mod._Planner, "phase_single", boom)
    with pytest.raises(coopsim.InputError, match="no way"):
        plan_phases(_task(), on_samples=lambda *args: None)
    assert taken["started"] == 1
    assert not any(t.name == "coopsim-prefetch" for t in threading.enumerate())

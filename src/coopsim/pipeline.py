"""The pipeline of ``coopsim run``: the stages over one plan, in order.

1. :func:`coopsim.planning.planner.plan_phases` - every phase on one time base:
   trajectories, equations (1)-(6), inverse kinematics, joint rates, kinematic status
   bits; the time scaling of ``timing: fit`` / ``optimal`` phases runs inside it (it
   needs torques along the path, from :mod:`coopsim.dynamics.along_path`);
2. :func:`coopsim.interference.check.check_interference` - clearances and COLLISION
   bits;
3. :func:`coopsim.dynamics.evaluate.evaluate_dynamics` - object load, load sharing,
   joint torques and TORQUE_LIMIT bits;
4. :func:`coopsim.planning.report.build_report` - the feasibility report.

With two threads (:func:`coopsim.spatial.threads`) the stages overlap, and the plan is
the one of one thread:

* while stage 1 makes each phase, the phases it has finished are checked for
  interference at their samples on a second thread
  (:class:`coopsim.interference.stream.SampleStream`, fed by ``plan_phases``'
  ``on_samples``); stage 2 uses what it found where it is provably the plan's and does
  the rest (the check between samples, the result);
* stage 3 starts on a thread of its own when stage 1 ends, and the caller's thread
  joins it when stage 2 is done, the two taking its blocks in turn
  (:class:`coopsim.dynamics.evaluate.DynamicsRun`); it works on a stand-in of the
  plan whose status bits are merged after both (:class:`_SideDynamics`); the report's
  passes over the samples (:func:`coopsim.planning.report.report_parts`) run on the
  caller's thread before it joins in, and the report takes each phase's status bits
  again once the dynamics' are merged.

The progress callbacks are called on the caller's thread only: the samples checked
while planning are reported at once, and the dynamics stage is announced when
interference is done, without its blocks.

This is the one module that runs planning, interference and dynamics together: it sits
a layer above all three (docs/architecture.md), so none of them imports another's
stage.
"""

from __future__ import annotations

import dataclasses
import math
import threading
import time

import numpy as np

from coopsim.planning.plan import Plan
from coopsim.planning.planner import plan_phases
from coopsim.planning.report import build_report, report_parts
from coopsim.planning.task import Task
from coopsim.spatial import signals_to_main_thread, threads

__all__ = ["plan_task"]


class _SideDynamics:
    """The dynamics stage of ``plan`` on a thread of its own, started at once; the
    caller's thread joins in (:meth:`help`) when its own stage is done, the two sharing
    the blocks (:class:`~coopsim.dynamics.evaluate.DynamicsRun`). It works on a stand-in
    of the plan whose robots share every array but their status bits and values (the
    interference stage sets its own bits on the plan meanwhile); :meth:`finish` ORs the
    dynamics' bits into the plan and stores its results there, as a run on this thread
    would have."""

    def __init__(self, plan: Plan):
        from coopsim.dynamics.evaluate import DynamicsRun

        self.plan = plan
        self.proxy = dataclasses.replace(plan, robots=[
            dataclasses.replace(rt, status=np.zeros_like(rt.status), values={})
            for rt in plan.robots])
        self.error = None
        self.run = None
        self.seconds = 0.0
        self.t0 = time.perf_counter()
        # its checks and result arrays here, on the caller's thread: its allocator reuses
        # the memory the planner's phases gave back (a new thread's would not: measured
        # 0.1 KiB per sample more peak memory); an error is raised after the interference
        # check, as on one thread
        try:
            self.run = DynamicsRun(self.proxy)
        except Exception as exc:
            self.error = exc
        self.thread = threading.Thread(target=self._work, name="coopsim-dynamics",
                                       daemon=True)
        self.thread.start()

    def _work(self) -> None:
        # first let the caller's thread have the interpreter lock back: it waits for it
        # in start() and would otherwise wait until this thread's first compiled call
        # (measured: 1.4 ms at the end of planning)
        signals_to_main_thread()
        time.sleep(0)
        if self.run is not None:
            self.run.work()

    def help(self) -> None:
        """Take the blocks of the dynamics stage left, on the caller's thread."""
        if self.run is not None:
            self.run.work()

    def wait(self) -> None:
        self.thread.join()

    def finish(self) -> None:
        self.wait()
        if self.error is not None:
            raise self.error
        self.run.finish()                       # the first block's error, if any
        self.seconds = time.perf_counter() - self.t0
        for rt, side in zip(self.plan.robots, self.proxy.robots):
            rt.tau = side.tau
            if not np.any(side.status):
                continue
            rt.status |= side.status
            for bit, v in side.values.items():      # as Plan.set_status keeps them
                old = rt.values.get(bit)
                rt.values[bit] = v if old is None else \
                    np.where((side.status & int(bit)) != 0, v, old)
        self.plan.dynamics = self.proxy.dynamics


def within(stage_progress, stage: str):
    """``progress(done, total)`` for one stage, forwarded to ``stage_progress`` (or None)."""
    if stage_progress is None:
        return None
    return lambda done, total: stage_progress(stage, done, total)


def plan_task(task: Task, interference: bool = True, dynamics: bool = True,
              progress=None, clearance: float = 0.0, margin: float = 0.0,
              continuous: bool = True, report: bool = True,
              stage_progress=None, first_violation_only: bool = False) -> Plan:
    """Plan ``task``: all phases, all robots, one time base; returns the :class:`Plan`.

    ``interference`` runs the interference check (COLLISION bits), ``dynamics`` the
    inverse dynamics (torques, TORQUE_LIMIT bits). ``progress(k, n_phases, kind)`` is
    called before each phase, then as ``progress(n_phases, n_phases, stage)`` before each
    later stage (``"interference"``, ``"dynamics"``, ``"report"``). ``continuous`` also
    checks interference between the samples (``interference.continuous``).
    ``plan.report["timings"]`` holds each stage's wall time (s; with two threads the
    stages overlap: the interference samples checked while planning count in
    ``kinematics_s``, and ``dynamics_s`` runs from the end of planning to the last
    dynamics block, beside ``interference_s``). ``report=False`` leaves
    ``plan.report`` empty (a caller that needs only the violations,
    :func:`coopsim.planning.report.violations`, skips the summaries).
    ``stage_progress(stage, done, total)``, if given, is called by the interference and
    dynamics stages as their blocks of samples are done (``stage`` as above), so that a
    display can show the time left within a stage (on two threads, where the dynamics
    runs beside the interference check, by the interference check only).
    ``first_violation_only`` (a layout search's candidates): the continuous check looks
    between samples only up to the first violation already known (the planner's, or a
    sample in collision), so a between-sample hit after it may be missed; the plan's
    feasibility, its first violation and every value at the samples are those of the
    full check; the minima over the plan (``plan.interference.min_clearance``,
    ``robot_min``, ``categories``) hold only the hits found, so a deeper hit after the
    first violation is not in them. Such a plan has no witness points
    (``plan.interference.witness`` None).
    """
    t0 = time.perf_counter()
    scaling: dict = {}
    # with two threads the samples of each finished phase are checked for interference
    # on the second while the planner makes the next (interference.stream); the check
    # below then uses them where they are the plan's
    stream = None
    if interference and threads() > 1:
        from coopsim.interference.stream import SampleStream

        stream = SampleStream(task.workcell, clearance, margin,
                              witnesses=not first_violation_only)
    try:
        plan = plan_phases(task, progress, scaling,
                           on_samples=None if stream is None else stream.feed)
    except BaseException:
        if stream is not None:
            stream.close()
        raise
    timings = {"kinematics_s": time.perf_counter() - t0, **scaling}  # scaling is part of it
    n_ph = len(task.phases)
    # dynamics beside interference: the two stages read the same finished kinematics and
    # write different things, so with two threads the dynamics stage starts on the second
    # while the interference check runs on this one (its kernels release the GIL), which
    # then takes the dynamics' blocks left
    side = parts = None
    if interference and dynamics and threads() > 1:
        side = _SideDynamics(plan)
    if interference:
        from coopsim.interference.check import check_interference

        if progress:
            progress(n_ph, n_ph, "interference")
        t1 = time.perf_counter()
        until = None
        if first_violation_only:
            bad = [np.flatnonzero(rt.status) for rt in plan.robots]
            ks = [int(b[0]) for b in bad if len(b)]
            until = float(plan.t[min(ks)]) if ks else math.inf
        try:
            check_interference(plan, clearance=clearance, margin=margin,
                               continuous=continuous, continuous_until=until,
                               witnesses=not first_violation_only,
                               progress=within(stage_progress, "interference"),
                               early=stream)
            timings["interference_s"] = time.perf_counter() - t1
            if side is not None:
                if report:
                    # the report's passes over the samples while the dynamics' thread
                    # works (its status bits are taken again at the end: the same report)
                    parts = report_parts(plan)
                side.help()             # the dynamics' blocks left, beside its thread
        finally:
            if stream is not None:
                stream.close()          # (taken already, unless the check failed early)
            if side is not None:
                side.wait()
    if side is not None:
        # the display's dynamics stage is what is left of it once interference is done
        # (its blocks are not reported: the progress callbacks run on this thread only)
        if progress:
            progress(n_ph, n_ph, "dynamics")
        side.finish()
        timings["dynamics_s"] = side.seconds
    elif dynamics:
        from coopsim.dynamics.evaluate import evaluate_dynamics

        if progress:
            progress(n_ph, n_ph, "dynamics")
        t1 = time.perf_counter()
        evaluate_dynamics(plan, progress=within(stage_progress, "dynamics"))
        timings["dynamics_s"] = time.perf_counter() - t1
    if not report:
        return plan
    if progress:
        progress(n_ph, n_ph, "report")
    plan.report = build_report(plan, task, parts)
    plan.report["timings"] = timings
    return plan

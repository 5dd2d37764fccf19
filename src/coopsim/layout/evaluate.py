"""Evaluate one candidate: plan it, measure its margins, score it.

Margins are normalised so that 0 is "at the limit", 1 is "comfortable" and a negative
value is a violation (each is at most 1):

================  ==================================================================
``limit``         smallest distance of any joint to its nearest limit, as a share of
                  half its range (1: every joint at the middle of its range)
``clearance``     (smallest distance between bodies - required clearance - margin)
                  / clearance scale, at most 1 (no interference check: empty); the
                  smallest distance includes the collisions found between samples
                  (``InterferenceResult.min_clearance``)
``manipulability`` 1 - threshold / smallest manipulability (0 at the NEAR_SINGULAR
                  threshold, -1 at a singularity; empty when the threshold is 0)
``speed``         1 - highest |qd| / qd_max (empty when no joint has a speed limit)
``torque``        1 - highest |tau| / tau_max (empty without dynamics or torque limits)
================  ==================================================================

Objectives (:data:`OBJECTIVES`, larger is better): ``margin``, the smallest of the
margins; ``duration``, minus the plan's duration (for a search over
``duration_scale``, or any timing that changes the plan's length). An infeasible
candidate always ranks below a feasible one (:func:`rank_key`); its ``margin``
objective is negative, also where the violation has no margin above (UNREACHABLE,
ORIENTATION_OUT_OF_REACH, DISCONTINUITY: minus the worst value, normalised), so that an
optimiser is led toward feasibility.
"""

from __future__ import annotations

import math
import os
import socket
from dataclasses import dataclass

import numpy as np

from coopsim.errors import InfeasibleError, InputError
from coopsim.pipeline import plan_task
from coopsim.planning.report import violations
from coopsim.status import Status

#: Plan candidates with ``plan_task(..., first_violation_only=True)`` (False: the full
#: continuous check, for comparisons; the rows are the same, except an infeasible
#: candidate's ``min_clearance`` / ``clearance_margin`` when a collision between samples
#: after its first violation is deeper than every one before: it is not looked for).
FIRST_VIOLATION_ONLY = True

MARGINS = ("limit", "clearance", "manipulability", "speed", "torque")
MARGIN_COLUMNS = tuple(f"{m}_margin" for m in MARGINS)
#: Normalisation of the violations that have no margin (SI: m, rad).
ANGLE_SCALE = math.pi / 4


@dataclass(frozen=True)
class Settings:
    """How candidates are planned and scored (SI units).

    objective : a key of :data:`OBJECTIVES`
    clearance, margin : required gap and safety allowance (m), as ``coopsim run``
    clearance_scale : a clearance this much above the required one counts as a full
        margin (1); also the length that normalises an out-of-reach distance (m)
    interference, dynamics : run those checks (both on by default: they matter)
    """

    objective: str = "margin"
    clearance: float = 0.0
    margin: float = 0.0
    clearance_scale: float = 0.05
    interference: bool = True
    dynamics: bool = True


def worker_name() -> str:
    """``host:pid`` of this process (the ``worker`` column)."""
    return f"{socket.gethostname()}:{os.getpid()}"


def plan_margins(plan, task, settings: Settings) -> dict:
    """The normalised margins of a plan (``*_margin`` columns, NaN where not defined)
    and the raw values behind them (``min_clearance`` m)."""
    limit, speed, torque, manip = math.inf, math.inf, math.inf, math.inf
    for rt, rp in zip(plan.robots, plan.workcell.robots):
        m = rp.model
        half = (m.q_max - m.q_min) / 2.0
        ok = np.isfinite(half) & (half > 0)
        if np.any(ok) and len(rt.q):
            marg = np.minimum(rt.q[:, ok] - m.q_min[ok], m.q_max[ok] - rt.q[:, ok]) / half[ok]
            limit = min(limit, float(marg.min()))
        sl = np.isfinite(m.qd_max)
        if np.any(sl) and len(rt.qd):
            speed = min(speed, 1.0 - float((np.abs(rt.qd[:, sl]) / m.qd_max[sl]).max()))
        tl = np.isfinite(m.tau_max)
        if rt.tau is not None and np.any(tl) and len(rt.tau):
            torque = min(torque, 1.0 - float((np.abs(np.asarray(rt.tau)[:, tl])
                                              / m.tau_max[tl]).max()))
        if len(rt.manipulability):
            manip = min(manip, float(np.min(rt.manipulability)))
    w_min = task.manipulability_min
    out = {"limit_margin": limit if math.isfinite(limit) else math.nan,
           "clearance_margin": math.nan,
           "manipulability_margin": _manipulability_margin(manip, w_min),
           "speed_margin": speed if math.isfinite(speed) else math.nan,
           "torque_margin": torque if math.isfinite(torque) else math.nan,
           "min_clearance": math.nan}
    itf = plan.interference
    if itf is not None and itf.min_clearance is not None:
        d = float(itf.min_clearance.value)
        req = settings.clearance + settings.margin
        out["min_clearance"] = d
        out["clearance_margin"] = min(1.0, (d - req) / settings.clearance_scale)
    return out


def _manipulability_margin(w: float, w_min: float) -> float:
    """1 - w_min / w above the threshold, (w - w_min) / w_min below it (down to -1 at a
    singularity): continuous, 0 at the threshold."""
    if not w_min > 0 or not math.isfinite(w):
        return math.nan
    return 1.0 - w_min / w if w >= w_min else (w - w_min) / w_min


def _penalty(violations, settings: Settings) -> float:
    """Largest normalised worst value of the violations that have no margin."""
    pen = 0.0
    for v in violations:
        w = v.get("worst_value")
        if w is None or not math.isfinite(w):
            w = 1.0
        if v["status"] == Status.UNREACHABLE.name:
            pen = max(pen, w / settings.clearance_scale)
        elif v["status"] in (Status.ORIENTATION_OUT_OF_REACH.name, Status.DISCONTINUITY.name):
            pen = max(pen, w / ANGLE_SCALE)
    return pen


def objective_margin(row: dict) -> float:
    vals = [row[c] for c in MARGIN_COLUMNS if not math.isnan(row[c])]
    obj = min(vals) if vals else 0.0
    if not row["feasible"]:
        obj = min(obj, -row.get("_penalty", 0.0), -1e-9)
    return obj


def objective_duration(row: dict) -> float:
    return -row["duration_s"]


#: name -> function of a result row (larger is better). A new objective only needs an
#: entry here: the rows carry the margins, the feasibility and the duration.
OBJECTIVES = {"margin": objective_margin, "duration": objective_duration}


def rank_key(row: dict):
    """Sort key, best first when sorted in descending order: feasible before infeasible,
    then the objective, then (ties) the smallest margin."""
    obj = row["objective"]
    return (bool(row["feasible"]), -math.inf if math.isnan(obj) else obj,
            objective_margin(row))


def evaluate(template, variables, values, rate: float | None, settings: Settings) -> dict:
    """Plan one candidate at ``rate`` (None: the file's) and return its result row:
    ``values``, ``feasible``, the margins, ``objective``, ``duration_s``, the first
    violation (``violation``, ``violation_robot``, ``violation_time_s``), ``rate``,
    ``worker``."""
    from coopsim import _native
    from coopsim.layout.template import candidate_task

    _native.settings_warned_elsewhere()    # the command said a bad one, on one line
    row = {"values": [float(x) for x in values], "worker": worker_name()}
    # the rate planned at (a row without a plan says it too: its stage follows from it)
    at = float(template.task.rate) if rate is None else float(rate)
    try:
        task = candidate_task(template, variables, values, rate)
        # no report: its summaries are not used here, only the violations (the same
        # function the report calls); a row holds only the first violation, so the
        # continuous check stops at the first one known (the row is that of the full plan)
        plan = plan_task(task, interference=settings.interference, dynamics=settings.dynamics,
                         clearance=settings.clearance, margin=settings.margin, report=False,
                         first_violation_only=FIRST_VIOLATION_ONLY)
    except InputError as exc:
        # a candidate the file's checks refuse (e.g. too many samples at this scale)
        return _failed_row(row, "INPUT_ERROR", "", exc, at, 1e3, settings)
    except InfeasibleError as exc:
        # the automatic time scaling found no timing (a path out of reach, through a
        # singularity...): no plan, as `coopsim run` exits 1 then
        robot = next((n for n in template.robot_names if str(exc).startswith(n + " ")), "")
        return _failed_row(row, "NO_TIMING", robot, exc, at, NO_TIMING_PENALTY, settings)
    row.update(plan_margins(plan, task, settings))
    viol = violations(plan)
    first = viol[0] if viol else None
    row.update(feasible=bool(plan.feasible), duration_s=float(plan.t[-1]) if len(plan.t) else 0.0,
               violation=first["status"] if first else "",
               violation_robot=first["robot"] if first else "",
               violation_time_s=first["first_time"] if first else math.nan,
               rate=float(task.rate), message="", _penalty=_penalty(viol, settings))
    row["objective"] = OBJECTIVES[settings.objective](row)
    return row


#: The margin objective of a candidate for which no timing exists (minus this): below
#: every planned candidate's in practice, above a candidate the file's checks refuse.
NO_TIMING_PENALTY = 1e2


def _failed_row(row, kind, robot, exc, rate, penalty, settings: Settings) -> dict:
    """``row`` of a candidate that has no plan: ``violation`` ``kind``, the error's text
    in ``message``, no margins or duration."""
    row.update({c: math.nan for c in MARGIN_COLUMNS}, feasible=False, min_clearance=math.nan,
               duration_s=math.nan, violation=kind, violation_robot=robot,
               violation_time_s=math.nan, rate=rate, message=str(exc), _penalty=penalty)
    row["objective"] = -penalty if settings.objective == "margin" else -math.inf
    return row


def evaluate_batch(template, variables, batch, rate, settings: Settings, first_index: int,
                   method: str) -> list[dict]:
    """Evaluate candidates ``batch`` ``(m, k)``, numbered from ``first_index``: one
    unit of work sent to a worker."""
    rows = []
    for j, values in enumerate(np.asarray(batch, dtype=float)):
        row = evaluate(template, variables, values, rate, settings)
        row.update(index=first_index + j, method=method)
        rows.append(row)
    return rows

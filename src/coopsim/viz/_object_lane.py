"""The object's own lane of the viewer's timeline: where the carried object itself is
closer than the collision threshold (``clearance + margin``) to the floor, to an
obstacle or to a robot's link, per kind.

The interference check (:func:`coopsim.interference.check.check_interference`) keeps,
per sample, only the closest pair of the whole cell, so an object touching the floor
while two links touch each other more deeply would not show. Here the object's pairs
are evaluated again, by the same check, on reduced cells that hold only the object's
pairs of one kind:

- ``floor``: the object and the floor (no obstacle; one robot, lifted far out of the
  way, since the check needs one);
- ``obstacle``: the object and every obstacle (no floor; that robot likewise);
- ``robot``: per robot, that robot alone with the object (no floor, no obstacle, no
  self pairs; the grasp rule of the check leaves out the gripper that holds it).

Only the samples where the cell's smallest distance is below the threshold are
evaluated again (elsewhere no pair of the object can be below it), so the cost grows
with the colliding samples, not with the plan. Each shown sample's kinds are the OR
over the plan samples it stands for (as the robots' lanes). Collisions that the
continuous check finds only between samples are on the robots' lanes, not here.
"""

from __future__ import annotations

import dataclasses

import numpy as np

#: The kinds, their bit in a shown sample's mask and their colour on the lane.
KINDS = (("floor", 1, "#2f9e44"), ("obstacle", 2, "#1f77b4"), ("robot", 4, "#8f0030"))


def _rows(a, idx, N):
    """``a[idx]`` of an ``(N, 6)`` array; zeros when the plan has none."""
    a = None if a is None else np.asarray(a, dtype=float)
    if a is None or a.ndim != 2 or a.shape[0] != N:
        return np.zeros((len(idx), 6))
    return a[idx]


#: How far (m) the one robot of the floor and obstacle cells is lifted out of the way
#: (the check needs a robot; a kilometre above the cell it is nobody's closest pair).
AWAY = 1000.0


def _sub_plan(plan, idx, robots, away=False, **workcell_changes):
    """``plan`` at the samples ``idx`` with only the robots ``robots`` (indices; lifted
    by :data:`AWAY` when ``away``) and the workcell changed by ``workcell_changes``;
    fresh status arrays (the check sets bits)."""
    from coopsim.planning.plan import Plan

    trs = []
    for i in robots:
        tr = plan.robots[i]
        trs.append(dataclasses.replace(
            tr, q=np.asarray(tr.q)[idx],
            grasped=np.asarray(tr.grasped, dtype=bool)[idx],
            status=np.zeros(len(idx), dtype=np.asarray(tr.status).dtype),
            values={}))
    wc = dataclasses.replace(plan.workcell, robots=[plan.workcell.robots[i] for i in robots],
                             **workcell_changes)
    sub = Plan(t=np.asarray(plan.t, dtype=float)[idx], phase=np.asarray(plan.phase)[idx],
               X_RP=np.asarray(plan.X_RP)[idx], V_RP=_rows(plan.V_RP, idx, len(plan.t)),
               A_RP=_rows(plan.A_RP, idx, len(plan.t)), robots=trs, workcell=wc,
               task_name=plan.task_name)
    if away:
        # the joint frames (computed from q) lifted, not the base: a lifted base would
        # give the robot a pedestal down to the floor through the cell
        computed = sub.joint_frames

        def lifted(i, lo=0, hi=None):
            fr = np.array(computed(i, lo, hi), dtype=float)
            fr[..., 2, 3] += AWAY
            return fr

        sub.joint_frames = lifted
    return sub


def object_violations(plan) -> np.ndarray | None:
    """``(N,)`` int per plan sample: the OR of the :data:`KINDS` bits where the object is
    below the collision threshold; None when no interference check ran (or a saved plan
    without its distances)."""
    from coopsim.interference.check import check_interference
    from coopsim.viz._data import saved_distances

    got = saved_distances(plan)
    if got is None:
        return None
    md, thr = got
    N = len(plan.t)
    bits = np.zeros(N, dtype=np.int64)
    idx = np.flatnonzero(md < thr)
    if not idx.size:
        return bits
    # the check takes the object as resting where its pose is its first or last one:
    # the plan's first and last samples go along so that this stays so
    ev = np.unique(np.concatenate([[0, N - 1], idx]))
    keep = np.isin(ev, idx)
    wc = plan.workcell
    cells = []
    if wc.floor_z is not None:
        cells.append((1, [0], True, dict(obstacles=[])))
    if wc.obstacles:
        cells.append((2, [0], True, dict(floor_z=None)))
    for i in range(len(wc.robots)):
        cells.append((4, [i], False, dict(floor_z=None, obstacles=[])))
    for bit, robots, away, changes in cells:
        sub = _sub_plan(plan, ev, robots, away, **changes)
        res = check_interference(sub, clearance=thr, margin=0.0, self_collision=False,
                                 continuous=False)
        hit = (np.asarray(res.min_distance) < thr) & keep
        bits[ev[hit]] |= bit
    return bits


def object_lane_data(plan, shown: np.ndarray) -> dict | None:
    """The object lane of the viewer data: per shown sample (``shown``, indices into the
    plan) the OR of the kinds over the samples it stands for, the kinds (name, bit,
    colour) and, per kind, the first time (s) it occurs. None without a check."""
    from coopsim.viz._data import bin_starts, or_bins

    bits = object_violations(plan)
    if bits is None:
        return None
    shown = np.asarray(shown, dtype=np.int64)
    lane = or_bins(bits, bin_starts(shown, len(bits)))
    t = np.asarray(plan.t, dtype=float)
    first = {}
    for name, bit, _ in KINDS:
        k = np.flatnonzero(bits & bit)
        if k.size:
            first[name] = round(float(t[k[0]]), 6)
    return {"kinds": [{"name": n, "bit": b, "color": c} for n, b, c in KINDS],
            "bits": lane.tolist(), "first": first}

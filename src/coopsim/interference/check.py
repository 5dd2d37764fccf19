"""Interference check along a whole plan, batched over all samples.

What is checked at every sample (geometry from :mod:`coopsim.interference.geometry`:
links and tools as capsules, the base pedestal, the object as a box or an exact
cylinder, obstacles as boxes, the floor as a plane):

* every robot against every other robot, all link (and tool, and pedestal) pairs;
* every robot against the carried object, except the gripper (the last link and
  the tool capsule) while the robot holds the object (``grasped``) and while it
  approaches or leaves its grasp: when the tool point is closer to the grasp point
  (origin of ``X_RP @ X_PT``) than the gripper's length (last link plus tool
  capsule), the fingers are expected to touch the object;
* every robot against the static obstacles, all its links from the first (waist)
  on and its pedestal; against the floor plane all links but the first and the
  pedestal (they stand on it);
* the carried object against the floor and every obstacle. While the object rests
  at its start or its end pose (its pose equal to the plan's first or last one)
  those pairs count only when they penetrate (distance < 0): that is the object on
  its table or fixture before it is picked up and after it is put down. A hit of
  the object counts for every robot (they all carry it);
* every robot against itself: pairs of non-adjacent links only, and only when the
  links between them are longer than the two radii; links joined through a shorter
  chain (a compact wrist) touch at the joint by construction, and the far part of
  the outer one is checked instead (folded wrists, see the geometry module).

Distances are exact signed distances (negative: minus the penetration depth, the
shortest translation that separates the two bodies): capsule pairs and capsule -
plane in closed form, capsule - box by the separating axis theorem when they
overlap (:func:`~coopsim.interference.distance.segment_aabb_depth`), the object's
solids by :mod:`coopsim.interference.solids`.

Collision rule: ``clearance`` is the required minimum gap between surfaces and
``margin`` an extra safety allowance on top of it; a sample is in COLLISION for the
robots of a pair when that pair's distance is below ``clearance + margin``. The
status value stored is the penetration ``(clearance + margin) - distance`` (m).

How it is computed
------------------
The pair columns (which capsule against which capsule, box or plane) are listed
once per plan. The samples are then processed in blocks of :data:`~coopsim.interference.blocks.SAMPLE_BLOCK`
(fewer when there are many pairs, see :data:`~coopsim.interference.blocks.PAIR_BLOCK`): the capsule end points
of a block are gathered once into component-major ``(3, samples x capsules)``
arrays and each kind of pair is evaluated for the whole block in one vectorised
call, in this order: floor (all pairs, exact), self pairs (all, exact), the
carried object when it is a cylinder, robot against robot, the object when it is
a box, obstacles, then the object against the floor and each obstacle. Only the
block's reductions are kept, so the memory used does not grow with the plan beyond
the result arrays.

Bound-first culling: before the exact distance of a pair is computed at a sample,
a cheap lower bound ``lb`` of it is formed: for robot pairs the distance between
the two robots' bounding spheres, then for each capsule pair the distance between
the capsules' bounding spheres (midpoint, half length plus radius); for a box the
distance from the capsule segment's bounding box (in the box frame) to the box,
minus the radius; for the cylinder object the same bounds with the capsule that
encloses it. The exact distance is computed unless

    lb > (smallest exact distance found so far for each robot of the pair) and
    lb > (smallest exact distance found so far in the pair's category over the plan) and
    lb >= clearance + margin

(with a :data:`CULL_SLACK` allowance for rounding). A pair skipped that way is
farther than a distance already found for each of its robots and in its category,
and is not in collision, so it can change none of the outputs: ``min_distance``,
``pair`` (ties go to the lowest column, as in a dense argmin), ``per_robot_min``,
``in_collision``, ``collision_links`` and the per-category minima ``categories``
are exactly those of evaluating every pair at every sample (the tests compare with
such a dense reference). Only the distances of skipped pairs are never known; the
result does not hold them.

The compiled kernel (:mod:`coopsim.interference.native`) also bounds each pair by its
distance at an earlier sample of the block minus how far its two parts have moved
since (a link's height above the floor likewise), and lets a pair sleep while the
block's motion cannot bring it down to what the outputs need; the floor pairs too.
Blocks that run at the same time on two threads share their category minima as
they find them (each block's own are folded in afterwards), so that a block on a
thread of its own culls by the category term from its first samples on.

Categories (:data:`CATEGORIES`): ``"robot-robot"`` links of two different robots,
``"robot-object"`` a robot against the carried object, ``"environment"`` the floor
and the obstacles (against robots or the object), ``"self"`` two links of one robot. So that the category term
culls from the first block on, each culled kind is evaluated in two passes: first
the entries the other terms (and the running category minimum) keep, plus the entry
of smallest bound; then the remaining entries whose bound is not above the category
minimum those gave.
"""

from __future__ import annotations

import math

import numpy as np

from coopsim import _native
from coopsim.errors import InputError
from coopsim.interference import blocks, native
from coopsim.interference.blocks import CategoryMinima, evaluate_samples
from coopsim.interference.continuous import (lever_arms, object_bound, object_motion, refine,
                                             robot_motion)
from coopsim.interference.pairs import KIND_CATEGORY, pair_table
from coopsim.interference.result import CATEGORIES, ClearanceEvent, InterferenceResult
from coopsim.interference.witness import witness_points
from coopsim.spatial import for_each_block
from coopsim.status import Status

__all__ = ["CATEGORIES", "ClearanceEvent", "InterferenceResult", "check_interference", "blocks"]


def _check_threshold(value, name):
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise InputError(f"expected a length in metres, got {value!r}", name) from None
    if not math.isfinite(v) or v < 0:
        raise InputError(f"must be a finite length >= 0 m, got {value!r}", name)
    return v


#: Entries of two object poses that differ by at most this count as the same pose (the
#: object at rest, see the module notes).
REST_TOL = 1e-12


def object_at_rest(X_RP, first=None, last=None) -> np.ndarray:
    """``(N,)`` bool: the object rests at its start or end pose, every entry of its pose
    ``X_RP`` ``(N, 4, 4)`` within :data:`REST_TOL` of the plan's first or of its last (in
    one compiled pass where the kernels are built, the same result). ``first`` and
    ``last`` give those two poses when ``X_RP`` is only a part of the plan (default: its
    own first and last)."""
    X_RP = np.ascontiguousarray(X_RP, dtype=float)
    N = len(X_RP)
    fn = native.rest_kernel()
    if fn is not None and X_RP.shape == (N, 4, 4):
        ends = [None if e is None else np.ascontiguousarray(e, dtype=float)
                for e in (first, last)]
        if all(e is None or e.shape == (4, 4) for e in ends):
            out = np.zeros(N, dtype=np.bool_)
            P = _native.ptr
            rc = fn(N, P(X_RP), *(None if e is None else P(e) for e in ends), REST_TOL,
                    P(out))
            if rc != 0:
                raise RuntimeError(f"rest kernel failed ({rc})")
            return out
    rest = np.zeros(N, dtype=bool)
    if N:
        ends = (X_RP[0] if first is None else first, X_RP[-1] if last is None else last)
        for lo in range(0, N, blocks.SAMPLE_BLOCK):     # bounded temporaries
            Xb = X_RP[lo:lo + blocks.SAMPLE_BLOCK]
            for X0 in ends:
                rest[lo:lo + len(Xb)] |= np.all(np.abs(Xb - X0) <= REST_TOL, axis=(1, 2))
    return rest


def check_interference(plan, clearance: float = 0.0, margin: float = 0.0,
                       self_collision: bool = True,
                       continuous: bool = True,
                       continuous_until: float | None = None,
                       witnesses: bool = True, progress=None,
                       early=None) -> InterferenceResult:
    """Check a plan for interference at all its samples and mark collisions.

    The samples are processed in blocks of at most :data:`~coopsim.interference.blocks.SAMPLE_BLOCK` (fewer when
    there are many pairs: at most :data:`~coopsim.interference.blocks.PAIR_BLOCK` pair-samples per block), so the
    memory used stays bounded whatever the plan's length. Within a block, pairs
    that a cheap lower bound shows to be farther apart than what is already known
    are not evaluated exactly; every reported value is still exact (see the module
    notes).

    Where the compiled kernels are built (and ``COOPSIM_NATIVE`` is not ``0``), the
    primitive pairs (capsules against capsules, the floor, boxes) run in one compiled
    pass per block (:mod:`coopsim.interference.native`) with the same results.

    Parameters
    ----------
    plan : Plan
        Uses ``plan.joint_frames(i, lo, hi)`` ``(hi - lo, n+1, 4, 4)`` (reference frame),
        read block by block,
        ``plan.robots[i].grasped`` ``(N,)``, ``plan.X_RP`` ``(N, 4, 4)`` and the
        workcell's models, object, floor and obstacles.
    clearance : float
        Required minimum gap between surfaces (m).
    margin : float
        Extra safety allowance added to ``clearance`` (m).
    self_collision : bool
        Also check each robot against itself.
    continuous : bool
        Also find collisions between samples (:mod:`coopsim.interference.continuous`):
        joints linear in time between samples, the object along the line and the
        shortest rotation between its poses.
    continuous_until : float, optional
        Check between samples only the intervals that start at or before this time (s),
        or before the first sample in collision if that is earlier: for a caller that
        needs only the plan's first violation, known to be at that time (a layout
        search screening candidates). The intervals checked get the same hits as in a
        full check (each interval is refined on its own); hits after them are not
        looked for, so ``between``, the COLLISION bits after that time and the minima
        over the plan (``min_clearance``, ``robot_min``, ``categories``, which include
        the hits found) may miss some. None (default): every interval.
    witnesses : bool
        Also find each sample's witness points (``result.witness``, for the viewer and
        plan.json; those that come from coal, of pairs with a box, a cylinder or a mesh,
        when ``result.witness`` is first read); False leaves it None.
    progress : callable, optional
        ``progress(done, total)``: called after each block of samples with the samples
        checked so far and the plan's number of samples (the last call has
        ``done == total``; the check between samples, when on, follows it).
    early : SampleStream, optional
        The samples already checked while the plan was made
        (:class:`~coopsim.interference.stream.SampleStream`, fed by the planner): used
        where they are provably the plan's (the same result), the rest checked here.

    Returns
    -------
    InterferenceResult
        Also stored on ``plan.interference``. Its minima over the plan
        (``min_clearance``, ``robot_min``, ``categories``) include the hits between
        samples; its per-sample arrays do not. Samples below ``clearance + margin``
        get :attr:`Status.COLLISION` on the robots involved, with the penetration
        ``(clearance + margin) - distance`` (m) as value.

    Raises
    ------
    InputError
        Negative or non-finite ``clearance``/``margin``; frames of the wrong shape.
    """
    clearance = _check_threshold(clearance, "clearance")
    margin = _check_threshold(margin, "margin")
    thr = clearance + margin
    wc = plan.workcell
    t = np.asarray(plan.t, dtype=float)
    N = len(t)
    if len(plan.robots) != len(wc.robots):
        raise InputError(f"plan has {len(plan.robots)} robot trajectories, workcell has "
                         f"{len(wc.robots)} robots", "plan.robots")
    for i, (rp, tr) in enumerate(zip(wc.robots, plan.robots)):
        shape = np.shape(tr.q)                   # the joint frames are computed from q
        if shape != (N, rp.model.n):
            raise InputError(f"expected joint values of shape ({N}, {rp.model.n}), got "
                             f"shape {shape}", f"plan.robots[{i}].q")
    # the capsule layouts, the object's shape and the pair columns (kept between checks
    # of the same cell: pairs.pair_table)
    tab0 = pair_table(wc, self_collision)
    # joint frames block by block (checked per block by blocks._frames_block); the
    # plan's own (from q) through PlanFrames, which the compiled kernel computes itself
    frames = getattr(plan, "joint_frames", None)
    if frames is None:
        frames = blocks.frame_source([tr.frames for tr in plan.robots])
    else:
        frames = _frames_as_checked(plan, frames)
    X_RP = np.asarray(plan.X_RP, dtype=float)
    if X_RP.shape != (N, 4, 4):
        raise InputError(f"expected object poses of shape ({N}, 4, 4), got shape {X_RP.shape}",
                         "plan.X_RP")
    grasped = [np.asarray(tr.grasped, dtype=bool) for tr in plan.robots]
    if early is not None:
        early.prepare(plan)         # its thread compares what it checked with the plan
    motion = given = None
    if continuous and continuous_until is None and N > 1 and tab0.P:
        # the rest flags and the motion bounds between all the samples (no
        # continuous_until: every interval is refined), in one pass of blocks on the
        # pool's threads (with a stream, while its thread finishes); with them, where the
        # compiled kernel takes a box object's floor distances, those
        rest, motion, given = _rest_and_motion(tab0, plan, N, X_RP)
    else:
        rest = object_at_rest(X_RP)
    pre = None if early is None else early.take(plan, thr, self_collision, witnesses, rest)
    if pre is None:
        tab = tab0
        cat = CategoryMinima(tab.P)
        best_col = np.full(N, tab.P, dtype=int)
        witness = np.full((N, 2, 3), np.nan) if witnesses else None
        witnessed = np.zeros(N, dtype=bool)         # by the compiled kernel, where it ran
        min_distance, pair, per_robot_min, collision_links = evaluate_samples(
            tab, frames, X_RP, grasped, rest, thr, cat, best_col, progress=progress,
            witness=witness, witnessed=witnessed, object_floor=given)
    else:
        tab, cat = pre.tab, pre.cat
        min_distance, pair, per_robot_min, collision_links, best_col, witness, witnessed = \
            _after_stream(pre, tab, frames, X_RP, grasped, rest, thr, cat, N, progress)
    fill = None
    if witnesses:
        # the rest of the witness points (coal's nearest points, pairs with a box, a
        # cylinder or a mesh) on first read: from the frames and poses checked here
        col = np.where(witnessed, tab.P, best_col)
        frames_now = frames

        def fill():
            return witness_points(tab, frames_now, X_RP, col, out=witness)
    hits, n_between = [], 0
    n_c = N                                  # samples whose intervals are refined
    if continuous_until is not None and N:
        hit_k = np.flatnonzero(np.any(per_robot_min < thr, axis=0))
        until = float(continuous_until)
        if len(hit_k):
            until = min(until, float(t[hit_k[0]]))
        # intervals k with t[k] <= until: samples 0 .. (their count)
        n_c = min(N, int(np.count_nonzero(t[:-1] <= until)) + 1)
    if continuous and tab.P and n_c > 1:
        qs = [np.asarray(tr.q, dtype=float)[:n_c] for tr in plan.robots]
        if motion is None or n_c != N:
            motion = _motion_bounds(tab0, plan, n_c, X_RP)

        names = np.empty(len(tab.pair_names) + 1, dtype=object)   # the last: no pair
        for c, nm in enumerate(tab.pair_names):         # tuples: one element each
            names[c] = nm

        def evaluate(fr, X, g, r):
            d, p, m, lk = evaluate_samples(tab, fr, X, g, r, thr, CategoryMinima(tab.P))
            return d, names[p], m, lk

        hits, n_between = refine(t[:n_c], wc.robots, qs, X_RP[:n_c],
                                 [g[:n_c] for g in grasped], rest[:n_c], thr,
                                 per_robot_min[:, :n_c], motion, evaluate)
    result = _finish(plan, t, tab, min_distance, pair, per_robot_min, collision_links,
                     clearance, margin, thr, cat, hits, n_between, continuous)
    if fill is not None:
        result.witness_later(fill)
    return result


def _levers(tab):
    """Per robot its links' lever arms (:func:`~coopsim.interference.continuous.
    lever_arms`), once per table (tables are kept: pairs.pair_table)."""
    levers = tab.derived.get("lever_arms")
    if levers is None:
        levers = tab.derived["lever_arms"] = [lever_arms(m, lay) for m, lay
                                              in zip(tab.models, tab.layouts)]
    return levers


def _motion_bounds(tab, plan, n, X_RP):
    """The motion bounds between the first ``n`` samples (:mod:`~coopsim.interference.
    continuous`): per robot its links' (stacked), the object's."""
    levers = _levers(tab)
    rob = np.stack([robot_motion(m, L, np.asarray(tr.q, dtype=float)[:n])
                    for m, L, tr in zip(tab.models, levers, plan.robots)])
    return rob, object_motion(X_RP[:n], tab.obj.extent)


def _rest_and_motion(tab, plan, n, X_RP):
    """:func:`object_at_rest` of the ``n`` poses and :func:`_motion_bounds` between
    them, in blocks of samples on the pool's threads: each sample's rest flag and each
    interval's bounds depend on that sample (and the plan's first and last pose) or on
    the interval's two samples only, so the blocks give the same bits as one pass.
    Returns ``(rest, motion, floor)``: ``floor`` ``(n,)`` a box object's distances to
    the floor (as :func:`~coopsim.interference.blocks._object_floor` gives them) where
    the compiled kernel takes them (its object - floor column), else None. Compiled: the
    rest flags, the object's steps and those distances in one pass over the poses
    (``coopsim_interf_object_pass``, each pose read once)."""
    levers = _levers(tab)
    X_RP = np.ascontiguousarray(X_RP[:n], dtype=float)
    qs = [np.ascontiguousarray(np.asarray(tr.q, dtype=float)[:n]) for tr in plan.robots]
    first, last = X_RP[0], X_RP[-1]
    rest = np.empty(n, dtype=bool)
    rob = np.empty((len(qs), n - 1))
    obj = np.empty(n - 1)
    fused = native.object_pass_kernel()
    floor = None
    if fused is not None:
        nat = blocks.native_plan(tab)
        if nat is not None and nat.given_group is not None and tab.obj.kind == "box":
            floor = np.empty(n)
        h = np.ascontiguousarray(tab.obj.half_extents, dtype=float) if floor is not None \
            else None
        dp, cs = np.empty(n - 1), np.empty(n - 1)
        P = _native.ptr
        px, pf, pl, pr, pd, pc = P(X_RP), P(first), P(last), P(rest), P(dp), P(cs)
        ph, pg = (P(h), P(floor)) if floor is not None else (None, None)
        fz = 0.0 if tab.floor_z is None else float(tab.floor_z)

    def block(sl):
        lo, hi = sl.start, sl.stop
        top = min(hi, n - 1)          # intervals lo .. top - 1 (the last sample starts none)
        if fused is not None:
            rc = fused(hi - lo, max(0, top - lo), px + 128 * lo, pf, pl, REST_TOL, pr + lo,
                       pd + 8 * lo, pc + 8 * lo, ph, fz, None if pg is None else pg + 8 * lo)
            if rc != 0:
                raise RuntimeError(f"object pass kernel failed ({rc})")
        else:
            rest[lo:hi] = object_at_rest(X_RP[lo:hi], first, last)
        if lo < n - 1:
            for r, (m, L, q) in enumerate(zip(tab.models, levers, qs)):
                rob[r, lo:top] = robot_motion(m, L, q[lo:top + 1])
            if fused is not None:
                obj[lo:top] = object_bound(dp[lo:top], cs[lo:top], tab.obj.extent)
            else:
                obj[lo:top] = object_motion(X_RP[lo:top + 1], tab.obj.extent)
    for_each_block(block, n)
    return rest, (rob, obj), floor


def _after_stream(pre, tab, frames, X_RP, grasped, rest, thr, cat, N, progress):
    """The plan's per-sample arrays: samples ``0:pre.m`` from the stream ``pre``
    (:class:`~coopsim.interference.stream.StreamedSamples`, its jobs' arrays), the
    others evaluated here; each array joined once."""
    m = pre.m
    if progress is not None:
        progress(m, N)
    if m < N:
        best_col = np.full(N - m, tab.P, dtype=int)
        witness = np.full((N - m, 2, 3), np.nan) if pre.has_witness else None
        witnessed = np.zeros(N - m, dtype=bool)
        fr = (PlanFrames(frames.placements, [q[m:] for q in frames.qs])
              if isinstance(frames, PlanFrames) else
              (lambda i, lo, hi: frames(i, m + lo, m + hi)))
        d, p, r, lk = evaluate_samples(
            tab, fr, X_RP[m:], [g[m:] for g in grasped], rest[m:], thr, cat, best_col,
            progress=None if progress is None else (lambda done, total: progress(m + done, N)),
            witness=witness, witnessed=witnessed, offset=m)
        pre.append(d, p, r, lk, best_col, witness, witnessed)
    return pre.joined()


def _frames_as_checked(plan, frames):
    """``frames(i, lo, hi)`` of the configurations checked now: the plan's own
    :meth:`~coopsim.planning.plan.Plan.joint_frames` read from the joint values it holds
    now (a later change of ``plan.robots[i].q`` does not change them, :class:`PlanFrames`),
    any other source as it is."""
    from coopsim.planning.plan import Plan
    if getattr(frames, "__func__", None) is Plan.joint_frames \
            and getattr(frames, "__self__", None) is plan:
        return PlanFrames(list(plan.workcell.robots), [tr.q for tr in plan.robots])
    return frames


class PlanFrames:
    """``frames(i, lo, hi)``: robot ``i``'s joint frames at samples ``lo:hi`` from the
    joint values ``qs[i]`` (:func:`~coopsim.planning.plan.joint_frames_in_reference`, what
    :meth:`~coopsim.planning.plan.Plan.joint_frames` gives). :meth:`fk_rows` hands the
    compiled interference kernel the same forward kinematics (the compiled FK kernel's
    tables, the same base frame), so that it computes the frames itself, a few samples
    at a time in cache (``_native/interf.c``): the same bits, without writing a block's
    frames to memory and reading them back."""

    def __init__(self, placements, qs):
        from coopsim.planning.plan import joint_frames_in_reference
        self._frames = joint_frames_in_reference
        self.placements = placements
        self.qs = qs
        self._fk = None
        self._tables()        # now, before any pool thread reads them (one set of arrays)

    def __call__(self, i, lo, hi):
        return self._frames(self.placements[i], self.qs[i][lo:hi])

    def _tables(self):
        """Per robot ``(q (N, n) float64, (table, X_base), mode, addresses)`` for the
        compiled kernel (mode 0: none, its frames from :meth:`__call__`), built once."""
        if self._fk is None:
            from coopsim.robots.kinematics import _native_chain_table, _native_table
            out = []
            for pl, q in zip(self.placements, self.qs):
                m = pl.model
                # as joint_frames_in_reference and fk_frames pass them
                args = dict(m.dh_args(), X_base=np.asarray(pl.X_RB, dtype=float) @ m.X_base)
                q = np.ascontiguousarray(q, dtype=np.float64)
                n = len(args["a"])
                nat, mode = None, 0
                if q.ndim == 2 and q.shape[1] == n == m.n:
                    if args.get("T") is not None:
                        nat, mode = _native_chain_table(n, args["T"], args["is_revolute"],
                                                        args["X_base"]), 3
                    else:
                        nat = _native_table(n, args["a"], args["alpha"], args["d"],
                                            args["theta"], args["is_revolute"],
                                            args["X_base"])
                        mode = 2 if args.get("modified") else 1
                ptr = _native.ptr       # (not .ctypes.data: some 3 us each)
                out.append((q, nat, mode if nat else 0,
                            (ptr(q), q.strides[0], ptr(nat[0]), ptr(nat[1])) if nat
                            else None))
            self._fk = out
        return self._fk

    def fk_rows(self, lo, hi):
        """``(n_r, 4)`` int64: per robot the addresses of its joint values at sample
        ``lo``, of its FK table and base frame, and its mode (0: frames from
        :meth:`__call__`); the arrays live as long as this object."""
        rows = np.zeros((len(self.placements), 4), dtype=np.int64)
        for i, (q, nat, mode, addr) in enumerate(self._tables()):
            if mode and 0 <= lo <= hi <= len(q):
                rows[i] = (addr[0] + lo * addr[1], addr[2], addr[3], mode)
        return rows


def _finish(plan, t, tab, min_distance, pair, per_robot_min, collision_links, clearance,
            margin, thr, cat, hits=(), n_between=0, continuous=False):
    """Collision flags, status bits, events; the result (also stored on the plan)."""
    N = len(t)
    in_collision = per_robot_min < thr
    value = np.where(in_collision, thr - per_robot_min, -np.inf)
    between = []
    for h in hits:
        ks = h.k if h.frac < 0.5 else h.k + 1           # the sample nearest to the hit
        for i in np.flatnonzero(h.robots):
            in_collision[i, ks] = True
            value[i, ks] = max(value[i, ks], thr - h.distance[i])
            if h.links[i] is not None:
                collision_links[i][ks] |= h.links[i]
        between.append(ClearanceEvent(h.value, h.time, h.k, tuple(h.pair), between=True))
    for i in range(len(tab.layouts)):
        mask = in_collision[i]
        if np.any(mask):
            plan.set_status(i, Status.COLLISION, mask, value=value[i])
    pair_names = tab.pair_names

    def event(k):
        return ClearanceEvent(float(min_distance[k]), float(t[k]), int(k), pair_names[pair[k]])

    min_clearance = None
    if N and np.any(np.isfinite(min_distance)):
        min_clearance = event(int(np.argmin(min_distance)))
    first_collision = None
    any_hit = min_distance < thr
    worst_collision = None
    if np.any(any_hit):
        first_collision = event(int(np.argmax(any_hit)))
        worst_collision = min_clearance          # deepest penetration: smallest distance
    if between:
        b_first = between[0]
        if first_collision is None or b_first.time < first_collision.time:
            first_collision = b_first
        b_worst = min(between, key=lambda e: e.value)
        if worst_collision is None or b_worst.value < worst_collision.value:
            worst_collision = b_worst
        # the smallest distance over the plan is the worst case: a hit between samples
        # closer than every sample is it (on a tie the sample, the earlier, is kept)
        if min_clearance is None or b_worst.value < min_clearance.value:
            min_clearance = b_worst
    categories = {}
    for c, name in enumerate(CATEGORIES):
        k = int(cat.sample[c])
        if k >= 0 and math.isfinite(cat.value[c]):
            categories[name] = ClearanceEvent(float(cat.value[c]), float(t[k]), k,
                                              pair_names[tab.col_pair[cat.col[c]]])
    if between:
        # a hit's pair (the closest one there) lowers its category's minimum; a hit that
        # is only a bound names no pair, so no category
        cat_of = {}
        for g in tab.groups:
            for col in g.cols:
                cat_of[tab.col_names[int(col)]] = CATEGORIES[KIND_CATEGORY[g.kind]]
        for ev in between:
            name = cat_of.get(tuple(ev.pair))
            if name is not None and (name not in categories
                                     or ev.value < categories[name].value):
                categories[name] = ev
    robot_min = _robot_minima(t, min_distance, pair, pair_names, per_robot_min, hits)
    result = InterferenceResult(
        t=t, min_distance=min_distance, pair=pair, pair_names=pair_names,
        robot_names=tab.names, per_robot_min=per_robot_min, in_collision=in_collision,
        collision_links=collision_links,
        link_names=[list(lay.link_names) for lay in tab.layouts],
        min_clearance=min_clearance, first_collision=first_collision, clearance=clearance,
        margin=margin, n_pairs_checked=tab.P, worst_collision=worst_collision,
        categories=categories, continuous=bool(continuous), between=between,
        n_between_evaluated=int(n_between), robot_min=robot_min)
    plan.interference = result
    return result


def _robot_minima(t, min_distance, pair, pair_names, per_robot_min, hits):
    """Per robot the :class:`ClearanceEvent` of its smallest distance over the plan (None
    when none of its pairs was checked): at the samples (``per_robot_min``, first sample
    on a tie) or at a hit between samples where it is in collision (``hit.distance``),
    whichever is smaller. Its pair is the closest pair there when that one is the
    robot's (its distance equals the robot's), else ``()`` (a sample keeps the robot's
    smallest distance, not its pair)."""
    out = []
    for i, row in enumerate(per_robot_min):
        ev = None
        if len(row) and np.any(np.isfinite(row)):
            k = int(np.argmin(row))
            p = int(pair[k])
            same = p >= 0 and float(min_distance[k]) == float(row[k])
            ev = ClearanceEvent(float(row[k]), float(t[k]), k, pair_names[p] if same else ())
        for h in hits:
            d = float(h.distance[i])
            if h.robots[i] and math.isfinite(d) and (ev is None or d < ev.value):
                ev = ClearanceEvent(d, h.time, h.k, tuple(h.pair) if d == h.value else (),
                                    between=True)
        out.append(ev)
    return out

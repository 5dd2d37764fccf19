"""Continuous checking: collisions between two samples, found with a guarantee.

Motion between samples
----------------------
Between samples ``k`` and ``k + 1`` every joint moves linearly in time (what a
controller does with the streamed trajectory) and the object's pose moves along
the straight line between its positions and the shortest rotation between its
orientations.

Motion bounds
-------------
Over a fraction ``w`` of an interval no point of a body moves farther than
``w`` times its bound for the whole interval:

* a point ``x`` of link ``j`` moves with ``|dx/dt| <= sum_i |dq_i/dt| |x - a_i|``
  over the revolute joints ``i <= j`` (``a_i`` a point of joint i's axis), plus the
  speeds of the prismatic ones; ``|x - a_i|`` is at most the path length along the
  links from the start of link ``i`` (whose path holds a point of the axis, in
  either DH convention) to the far end of link ``j``, plus its radius: the lever
  arm ``L[i, j]``, fixed for the model (a link with capsules of its own, fitted to a
  URDF's shapes, adds the farthest reach of its capsules from its joint frame's
  origin instead of its radius, or the path to its start plus their reach from there,
  whichever is less). So link ``j`` moves at most
  ``delta_j = sum_i |q_i(k+1) - q_i(k)| L[i, j]`` (a prismatic joint: its step);
* a point of the object moves at most ``|dp| + theta rho``: its origin's step plus
  the rotation angle times ``rho``, the largest distance of a point of the solid
  from the object origin.

Conservative advancement
------------------------
A pair at distance ``d_a`` and ``d_b`` at the ends of a (sub)interval, whose two
bodies together move at most ``D`` over it, is nowhere in it closer than
``(d_a + d_b - D) / 2`` (the distance changes no faster than the bodies move). The
check does this per robot with the robot's smallest distance at each end (over all
its pairs, the culled ones included: they are farther) and the largest ``D`` of its
pairs (its fastest link plus the fastest other body: a link of any robot or the
object). Intervals where that bound falls below ``clearance + margin`` for a robot
that is clear at both ends are halved: the midpoints of all of them are evaluated
together (one batched check of the interpolated configurations) and each half is
tested again with half the motion, until the bound clears the threshold, a
midpoint is in collision (a hit between samples, at that interpolated time) or
:data:`MAX_DEPTH` halvings are done. An interval still open then is reported as a
hit at its midpoint with the bound as its value (the distance cannot be shown to
stay above the threshold there; this needs a pair grazing the threshold within
``2^-MAX_DEPTH`` of the interval's motion).
"""

from __future__ import annotations

import ctypes
from dataclasses import dataclass

import numpy as np

from coopsim import _native

from coopsim.interference.geometry import tool_offset
from coopsim.robots.kinematics import fk_frames

#: Halvings of an interval at most.
MAX_DEPTH = 16

#: Intervals whose midpoints are evaluated together at most (bounds the memory).
CHUNK = 4096

#: Open intervals at most for which the next halving's midpoints are evaluated ahead,
#: in the same batched check (:func:`_cached_midpoints`).
AHEAD_MAX = 128


@dataclass(frozen=True)
class BetweenHit:
    """A collision found between samples ``k`` and ``k + 1`` at time ``time``.

    robots : ``(n_robots,)`` bool, the robots in collision there
    distance : ``(n_robots,)`` each robot's smallest distance there (m)
    links : per robot ``(n + 1,)`` bool, its links in collision
    value, pair : the smallest distance there and its pair
    bound : True when the interval could not be resolved (``value`` is the bound)
    """

    k: int
    frac: float
    time: float
    robots: np.ndarray
    distance: np.ndarray
    links: list
    value: float
    pair: tuple
    bound: bool = False


def lever_arms(model, layout) -> np.ndarray:
    """``(n, n + 1)`` lever arms ``L[i, j]`` (m) of joint ``i`` on link ``j`` (the last
    column: the tool), 0 for ``i > j``; see the module notes."""
    n = model.n
    a, d = np.abs(np.asarray(model.a, dtype=float)), np.abs(np.asarray(model.d, dtype=float))
    path = a + d
    rev = np.asarray(model.is_revolute, dtype=bool)
    for i in np.flatnonzero(~rev):           # a prismatic piece grows by q at most
        path[i] = a[i] + d[i] + max(abs(model.q_min[i]), abs(model.q_max[i]))
    path = np.append(path, tool_offset(model))
    radius = np.array([layout.link_radius(j) for j in range(n + 1)])
    start = np.full(n + 1, np.inf)
    if layout.reach is not None:     # capsules of their own: the far end plus their reach,
        radius = np.maximum(radius, layout.reach)       # or the start plus theirs from it
        start = layout.reach_start
    L = np.zeros((n, n + 1))
    for i in range(n):
        for j in range(i, n + 1):
            L[i, j] = min(path[i:j + 1].sum() + radius[j], path[i:j].sum() + start[j])
    return L


def link_motion(model, L, q) -> np.ndarray:
    """``(N - 1, n + 1)``: how far any point of each link (and the tool) moves between
    consecutive samples of ``q`` ``(N, n)`` at most (m).

    The sums run in a fixed order, the revolute joints' terms ``|dq_i| L[i, j]`` one
    after the other in joint order, then each prismatic joint's step, so that the
    compiled twin (:func:`robot_motion`) gives the same bits."""
    q = np.asarray(q, dtype=float)
    dq = np.abs(np.diff(q, axis=0))
    rev = np.asarray(model.is_revolute, dtype=bool)
    out = np.zeros((len(dq), model.n + 1))
    for i in np.flatnonzero(rev):
        out += dq[:, i:i + 1] * L[i]
    for i in np.flatnonzero(~rev):        # a translation moves links i.. and the tool
        out[:, i:] += dq[:, i:i + 1]
    return out


def robot_motion(model, L, q) -> np.ndarray:
    """``(N - 1,)``: how far any point of the robot's links moves between consecutive
    samples of ``q`` at most (m): the largest of :func:`link_motion`'s columns, in one
    compiled pass where the kernels are built (the same bits)."""
    q = np.ascontiguousarray(q, dtype=float)
    fn = _motion_kernel("coopsim_interf_motion")
    if fn is None or q.ndim != 2 or q.shape[1] != model.n or not 0 <= model.n <= 64:
        return link_motion(model, L, q).max(axis=1, initial=-np.inf)
    out = np.empty(max(0, len(q) - 1))
    Lc = np.ascontiguousarray(L, dtype=float)
    rev = np.ascontiguousarray(model.is_revolute, dtype=np.uint8)
    _run(fn, len(q), model.n, _native.ptr(q), _native.ptr(Lc), _native.ptr(rev),
         _native.ptr(out))
    return out


def object_motion(X_RP, rho) -> np.ndarray:
    """``(N - 1,)``: how far any point of the object (within ``rho`` of its origin) moves
    between consecutive poses ``X_RP`` ``(N, 4, 4)`` at most (m). The step and the
    rotation's cosine in one compiled pass where the kernels are built (the same bits)."""
    X_RP = np.asarray(X_RP, dtype=float)
    fn = _motion_kernel("coopsim_interf_object_motion")
    if fn is None or X_RP.ndim != 3 or X_RP.shape[1:] != (4, 4):
        dp = np.linalg.norm(np.diff(X_RP[:, :3, 3], axis=0), axis=1)
        R_rel = np.einsum("nji,njk->nik", X_RP[:-1, :3, :3], X_RP[1:, :3, :3])
        cos = np.clip((np.trace(R_rel, axis1=1, axis2=2) - 1.0) / 2.0, -1.0, 1.0)
    else:
        X = np.ascontiguousarray(X_RP)
        dp, cos = np.empty(max(0, len(X) - 1)), np.empty(max(0, len(X) - 1))
        _run(fn, len(X), _native.ptr(X), _native.ptr(dp), _native.ptr(cos))
    return object_bound(dp, cos, rho)


def object_bound(dp, cos, rho) -> np.ndarray:
    """:func:`object_motion` from its parts: the origin's steps ``dp`` plus the rotation
    angles (of their cosines ``cos``) times ``rho``."""
    return dp + np.arccos(cos) * rho


_P, _I64, _I32 = _native.PTR, ctypes.c_int64, ctypes.c_int32
_MOTION_ARGS = {"coopsim_interf_motion": [_I64, _I32, _P, _P, _P, _P],
                "coopsim_interf_object_motion": [_I64, _P, _P, _P],
                "coopsim_interf_open_intervals": [_I64, _I32, _P, _P, _P, _I64,
                                                  ctypes.c_double, _P]}
_MOTION_RESTYPE = {"coopsim_interf_open_intervals": ctypes.c_int64}


def _motion_kernel(name):
    """The compiled motion bound ``name``, or None (not built, off, another version)."""
    from coopsim.interference import native
    if native._kernel() is None:
        return None
    return _native.kernel(name, _MOTION_ARGS[name], _MOTION_RESTYPE.get(name, ctypes.c_int))


def _run(fn, *args):
    rc = fn(*args)
    if rc != 0:
        raise RuntimeError(f"motion bound kernel failed ({rc})")


def _object_at(X_RP, k, frac):
    """Object poses between samples ``k`` and ``k + 1`` at fractions ``frac``."""
    X0, X1 = X_RP[k], X_RP[k + 1]
    step = _partial_rotation(np.einsum("nji,njk->nik", X0[:, :3, :3], X1[:, :3, :3]), frac)
    X = np.zeros((len(k), 4, 4))
    X[:, :3, :3] = X0[:, :3, :3] @ step
    X[:, :3, 3] = X0[:, :3, 3] + frac[:, None] * (X1[:, :3, 3] - X0[:, :3, 3])
    X[:, 3, 3] = 1.0
    return X


def _partial_rotation(R, frac):
    """Rotations by fractions ``frac`` ``(n,)`` of the rotations ``R`` ``(n, 3, 3)``, about
    their own axes (the shortest way: angle in [0, pi]): ``exp(frac log R)``.

    The unit quaternion of ``R`` (from its largest component, Shepperd's method), its
    angle ``2 atan2(|v|, w)`` with ``w >= 0``, then Rodrigues' formula for the fraction
    of it. (What ``scipy.spatial.transform.Rotation`` gives through rotation vectors,
    without its per-call overhead; tests compare the two.)
    """
    R = np.asarray(R, dtype=float)
    tr = np.trace(R, axis1=1, axis2=2)
    d = np.stack([tr, R[:, 0, 0], R[:, 1, 1], R[:, 2, 2]], axis=1)
    c = np.argmax(d, axis=1)
    q = np.empty((len(R), 4))                       # (w, x, y, z)
    for case in range(4):
        m = c == case
        if not np.any(m):
            continue
        Rm = R[m]
        if case == 0:
            s = 2.0 * np.sqrt(1.0 + d[m, 0])
            q[m] = np.stack([0.25 * s, (Rm[:, 2, 1] - Rm[:, 1, 2]) / s,
                             (Rm[:, 0, 2] - Rm[:, 2, 0]) / s,
                             (Rm[:, 1, 0] - Rm[:, 0, 1]) / s], axis=1)
        else:
            i = case - 1
            j, k = (i + 1) % 3, (i + 2) % 3
            s = 2.0 * np.sqrt(np.maximum(1.0 + 2.0 * d[m, case] - tr[m], 0.0))
            v = np.empty((int(m.sum()), 4))
            v[:, 0] = (Rm[:, k, j] - Rm[:, j, k]) / s
            v[:, 1 + i] = 0.25 * s
            v[:, 1 + j] = (Rm[:, j, i] + Rm[:, i, j]) / s
            v[:, 1 + k] = (Rm[:, k, i] + Rm[:, i, k]) / s
            q[m] = v
    q *= np.where(q[:, :1] < 0.0, -1.0, 1.0)         # w >= 0: the shortest rotation
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    sv = np.linalg.norm(q[:, 1:], axis=1)
    angle = 2.0 * np.arctan2(sv, q[:, 0]) * np.asarray(frac, dtype=float)
    u = q[:, 1:] / np.where(sv > 0.0, sv, 1.0)[:, None]
    sn, cs = np.sin(angle), np.cos(angle)
    K = np.zeros((len(R), 3, 3))
    K[:, 0, 1], K[:, 0, 2], K[:, 1, 2] = -u[:, 2], u[:, 1], -u[:, 0]
    K[:, 1, 0], K[:, 2, 0], K[:, 2, 1] = u[:, 2], -u[:, 1], u[:, 0]
    return np.eye(3) + sn[:, None, None] * K + (1.0 - cs)[:, None, None] * (K @ K)


def refine(t, placements, qs, X_RP, grasped, rest, thr, per_robot_min, motion, evaluate):
    """Hits between samples (:class:`BetweenHit`), by conservative advancement.

    Parameters
    ----------
    t : (N,) sample times; placements : the workcell's robots; qs : per robot ``(N, n)``
    X_RP : (N, 4, 4); grasped : per robot (N,) bool; rest : (N,) bool
    thr : clearance + margin (m)
    per_robot_min : (n_robots, N) each robot's smallest distance at the samples
    motion : ``(robot_motion (n_robots, N - 1), object_motion (N - 1,))``: the largest
        motion of any point of each robot's links, and of the object, per interval
    evaluate : ``evaluate(frames, X_RP, grasped, rest)`` -> ``(min_distance, pair_names,
        per_robot_min, collision_links)`` on a batch of configurations

    Returns
    -------
    hits : list of BetweenHit, in time order; n_evaluated : midpoints the halvings
        needed (those evaluated ahead and then not needed are not counted)
    """
    N = len(t)
    n_r = len(placements)
    hits, n_eval = [], 0
    if N < 2 or n_r == 0:
        return hits, n_eval
    rob, obj = motion
    # the intervals open over their whole length (the first pass), then their values only
    k = _open_intervals(rob, obj, per_robot_min, thr)
    if not len(k):
        return hits, n_eval
    D = _motion_at(rob, obj, k)                  # each robot's D of the intervals k
    a, b = np.zeros(len(k)), np.ones(len(k))
    ma, mb = per_robot_min[:, k], per_robot_min[:, k + 1]
    dh = [dict(rp.model.dh_args(), X_base=rp.X_RB @ rp.model.X_base) for rp in placements]
    first = {}                                   # interval -> fraction of its first hit
    memo = {}                                    # (interval, fraction) -> evaluated values
    for depth in range(MAX_DEPTH + 1):
        if depth == 0:                   # the open intervals, whole: their values again
            lb = 0.5 * (ma + mb - D)
        else:
            lb = 0.5 * (ma + mb - (b - a)[None, :] * D)
        need = (lb < thr) & (ma >= thr) & (mb >= thr)
        open_ = np.flatnonzero(need.any(axis=0))
        if not len(open_):
            break
        k, a, b, ma, mb, need, lb, D = (k[open_], a[open_], b[open_], ma[:, open_],
                                        mb[:, open_], need[:, open_], lb[:, open_],
                                        D[:, open_])
        mid = 0.5 * (a + b)
        if depth == MAX_DEPTH:                   # unresolved: report the bound
            for e in range(len(k)):
                r = need[:, e]
                hits.append(BetweenHit(int(k[e]), float(mid[e]), _time(t, k[e], mid[e]), r,
                                       np.where(r, lb[:, e], np.inf), [None] * n_r,
                                       float(lb[r, e].min()),
                                       (placements[int(np.argmax(r))].name, "(bound)"), True))
            break
        dmin, pairs, mm, links = _cached_midpoints(placements, dh, qs, X_RP, grasped, rest,
                                                   k, mid, evaluate, memo,
                                                   depth < MAX_DEPTH - 1, a, b)
        n_eval += len(k)
        new = (mm < thr) & (ma >= thr) & (mb >= thr)         # a new collision in between
        hit = new.any(axis=0)
        for e in np.flatnonzero(hit):
            r = new[:, e]
            hits.append(BetweenHit(int(k[e]), float(mid[e]), _time(t, k[e], mid[e]), r,
                                   np.where(r, mm[:, e], np.inf),
                                   [lk[e] if r[i] else None for i, lk in enumerate(links)],
                                   float(dmin[e]), pairs[e]))
        for e in np.flatnonzero(hit):
            first[k[e]] = min(first.get(k[e], 1.0), mid[e])
        # go on only where an earlier hit in the same interval may still be found
        go = np.flatnonzero(~hit & (a < np.array([first.get(x, 2.0) for x in k])))
        k = np.concatenate([k[go], k[go]])
        D = np.concatenate([D[:, go], D[:, go]], axis=1)
        a, b = np.concatenate([a[go], mid[go]]), np.concatenate([mid[go], b[go]])
        ma = np.concatenate([ma[:, go], mm[:, go]], axis=1)
        mb = np.concatenate([mm[:, go], mb[:, go]], axis=1)
    # one hit per interval: the earliest found (a bound only where no hit was found)
    best = {}
    for h in sorted(hits, key=lambda h: (h.bound, h.time)):
        best.setdefault(h.k, h)
    return sorted(best.values(), key=lambda h: h.time), n_eval


def _motion_at(rob, obj, k):
    """``(n_r, len(k))``: each robot's motion bound ``D`` over the intervals ``k``, its
    fastest link plus the fastest other body (a link of any robot, or the object): the
    values of ``rob + max(max_r rob, obj)`` at those intervals, computed there only."""
    rk = rob[:, k]
    return rk + np.maximum(rk.max(axis=0), obj[k])[None, :]


def _open_intervals(rob, obj, per_robot_min, thr):
    """The intervals (indices, in order) that :func:`refine`'s first pass opens: some
    robot clear at both ends whose bound over the whole interval, ``(m_a + m_b - D) /
    2``, is below ``thr``. In one compiled pass where the kernels are built
    (``coopsim_interf_open_intervals``: the same operations, so the same intervals),
    without the passes of numpy's temporaries over every interval."""
    n_r, N1 = rob.shape
    m = per_robot_min
    fn = _motion_kernel("coopsim_interf_open_intervals")
    if fn is not None and n_r and m.shape == (n_r, N1 + 1) and m.dtype == np.float64 \
            and m.strides[1] == 8 and m.strides[0] % 8 == 0 \
            and (n_r == 1 or m.strides[0] >= 8 * (N1 + 1)):
        rob_c = np.ascontiguousarray(rob, dtype=np.float64)
        obj_c = np.ascontiguousarray(obj, dtype=np.float64)
        idx = np.empty(N1, dtype=np.int64)
        base = m.__array_interface__["data"][0]          # a view's own first element
        cnt = fn(N1, n_r, _native.ptr(rob_c), _native.ptr(obj_c), base,
                 m.strides[0] // 8, float(thr), _native.ptr(idx))
        if cnt < 0:
            raise RuntimeError(f"open intervals kernel failed ({cnt})")
        return idx[:cnt]
    D = rob + np.maximum(rob.max(axis=0), obj)[None, :]
    ma, mb = m[:, :-1], m[:, 1:]
    lb = 0.5 * (ma + mb - D)
    need = (lb < thr) & (ma >= thr) & (mb >= thr)
    return np.flatnonzero(need.any(axis=0))


def _keys(k, frac):
    """An exact int64 key of each (interval, fraction): the fractions are multiples of
    2^-(MAX_DEPTH + 2) (midpoints of halvings, and those of the next halving)."""
    return (np.asarray(k, dtype=np.int64) << 21) + np.rint(
        np.asarray(frac) * float(1 << 20)).astype(np.int64)


def _cached_midpoints(placements, dh, qs, X_RP, grasped, rest, k, mid, evaluate, memo,
                      ahead, a, b):
    """:func:`_midpoints` at fractions ``mid`` of intervals ``k``, taken from ``memo``
    where evaluated before. When few are missing (at most :data:`AHEAD_MAX`) and
    ``ahead``, the midpoints of both halves of each missing one are evaluated in the same
    call and kept in ``memo``, for the next halving: a batched check costs mostly its
    fixed overhead at such sizes, and a configuration's values do not depend on what else
    is in its batch, so the result is that of evaluating each halving on its own.

    ``memo`` holds the entries evaluated ahead by the previous call, as arrays sorted by
    :func:`_keys` (an entry not taken by the next halving is never asked for again)."""
    n_r = len(placements)
    M = len(k)
    q = _keys(k, mid)
    dmin, pairs = np.empty(M), np.empty(M, dtype=object)
    mm = np.empty((n_r, M))
    links = [np.empty((M, rp.model.n + 1), dtype=bool) for rp in placements]
    found = np.zeros(M, dtype=bool)
    have = memo.get("keys")
    if have is not None and len(have):
        pos = np.minimum(np.searchsorted(have, q), len(have) - 1)
        found = have[pos] == q
        src = pos[found]
        dmin[found], pairs[found], mm[:, found] = (memo["d"][src], memo["p"][src],
                                                   memo["m"][:, src])
        for i in range(n_r):
            links[i][found] = memo["lk"][i][src]
    memo.clear()
    todo = np.flatnonzero(~found)
    if len(todo):
        kk, ff = k[todo], mid[todo]
        n_todo = len(todo)
        if ahead and n_todo <= AHEAD_MAX:
            aa, bb = a[todo], b[todo]
            kk = np.concatenate([kk, kk, kk])
            ff = np.concatenate([ff, 0.5 * (aa + ff), 0.5 * (ff + bb)])
        d, p, m, lk = _midpoints(placements, dh, qs, X_RP, grasped, rest, kk, ff, evaluate)
        dmin[todo], pairs[todo], mm[:, todo] = d[:n_todo], p[:n_todo], m[:, :n_todo]
        for i in range(n_r):
            links[i][todo] = lk[i][:n_todo]
        if len(kk) > n_todo:                      # the next halving's, sorted by key
            keys = _keys(kk[n_todo:], ff[n_todo:])
            order = np.argsort(keys)
            sel = n_todo + order
            memo.update(keys=keys[order], d=d[sel], p=p[sel], m=m[:, sel],
                        lk=[x[sel] for x in lk])
    return dmin, pairs, mm, links


def _midpoints(placements, dh, qs, X_RP, grasped, rest, k, mid, evaluate):
    """``evaluate`` at fractions ``mid`` of intervals ``k``, :data:`CHUNK` at a time (the
    joint frames of a chunk are all that is held)."""
    n_r = len(placements)
    M = len(k)
    dmin, pairs = np.empty(M), np.empty(M, dtype=object)
    mm = np.empty((n_r, M))
    links = [np.empty((M, rp.model.n + 1), dtype=bool) for rp in placements]
    for lo in range(0, M, CHUNK):
        sl = slice(lo, min(M, lo + CHUNK))
        kk, ff = k[sl], mid[sl]
        frames = []
        for i in range(n_r):
            q = qs[i][kk] + ff[:, None] * (qs[i][kk + 1] - qs[i][kk])
            frames.append(fk_frames(q, **dh[i]))
        X = _object_at(X_RP, kk, ff)
        g = [grasped[i][kk] | grasped[i][kk + 1] for i in range(n_r)]
        d, p, m, lk = evaluate(frames, X, g, rest[kk] & rest[kk + 1])
        dmin[sl], pairs[sl], mm[:, sl] = d, _objects(p), m
        for i in range(n_r):
            links[i][sl] = lk[i]
    return dmin, pairs, mm, links


def _objects(seq):
    """``seq`` (pair names: tuples, or None) as a 1-d object array, one element each."""
    if isinstance(seq, np.ndarray) and seq.ndim == 1 and seq.dtype == object:
        return seq
    out = np.empty(len(seq), dtype=object)
    for e, x in enumerate(seq):
        out[e] = x
    return out


def _time(t, k, frac):
    return float(t[k] + frac * (t[k + 1] - t[k]))

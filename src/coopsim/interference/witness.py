"""Witness points: where the closest pair of each sample is closest.

:func:`witness_points` takes the pair column that gave each sample's smallest
distance (from :func:`~coopsim.interference.blocks.evaluate_samples`) and returns, per
sample, the point on each of the two bodies whose distance is that smallest distance
(for an overlap, the two points whose gap is the penetration depth). The samples are
processed in blocks and, within a block, per pair group in one vectorised call:

* capsule - capsule (robot - robot, self): the closest points of the two segments
  (Ericson's closed form, :func:`~coopsim.interference.distance.closest_points_segment_segment`)
  moved by each radius towards the other segment;
* capsule - floor: the lower end of the segment, its radius below it, and that point
  on the floor;
* the carried object against the floor: its lowest point (a box's lowest corner, a
  cylinder's lowest rim point, a mesh's lowest vertex) and that point on the floor;
* the rest (a capsule against a box, the cylinder or the mesh object, a box or mesh
  obstacle; the object against an obstacle): coal's nearest points of the signed
  distance, one GJK / EPA call per sample whose closest pair is of that kind, as the
  check itself computes those distances (:mod:`coopsim.interference.solids`).
"""

from __future__ import annotations

import numpy as np

from coopsim.interference.distance import closest_points_segment_segment
from coopsim.interference.geometry import _affine, robot_capsules
from coopsim.interference.solids import (_coal, broadcast_poses, coal_shape, deepest_overlap,
                                         distance_request, epa_failures, segment_pose,
                                         solve_again, transforms)

def nearest_points_coal(shape_a, X_a, shape_b, X_b):
    """Signed distance and nearest points of coal shapes at poses ``(E, 4, 4)`` (or one
    ``(4, 4)`` broadcast): ``(d (E,), a (E, 3), b (E, 3))`` in the poses' frame (m).
    Where coal's penetration solver fails (``solids.epa_failures``) the entry is solved
    again as the distances are; if that fails too, its points are NaN (no witness: what
    coal gives then lies anywhere, once seen at 1e307 m) and its distance the deepest
    overlap the shapes allow."""
    coal = _coal()
    X_a, X_b = broadcast_poses(X_a, X_b)
    E = len(X_a)
    req = distance_request(coal)
    res = coal.DistanceResult()
    d = np.empty(E)
    a = np.empty((E, 3))
    b = np.empty((E, 3))
    Ta, Tb = transforms(coal, X_a), transforms(coal, X_b)
    for e in range(E):
        res.clear()
        d[e] = coal.distance(shape_a, Ta(e), shape_b, Tb(e), req, res)
        a[e] = res.getNearestPoint1()
        b[e] = res.getNearestPoint2()
    bad = epa_failures(d, shape_a, shape_b)
    if len(bad):
        deepest = deepest_overlap(shape_a, shape_b)
        for e in bad:
            de = solve_again(coal, shape_a, X_a[e], shape_b, X_b[e], req, res, deepest)
            if de is None:
                d[e], a[e], b[e] = -deepest, np.nan, np.nan
            else:
                d[e], a[e], b[e] = de, res.getNearestPoint1(), res.getNearestPoint2()
    return d, a, b


def _capsules_vs_shape(p, q, r, shape, X_shape):
    """Nearest points of capsules ``([p, q], r)`` ``(E, 3)`` to a coal shape at ``X_shape``."""
    X_cap, L = segment_pose(p, q)
    X_s = np.broadcast_to(np.asarray(X_shape, dtype=float), (len(L), 4, 4))
    r = np.broadcast_to(np.asarray(r, dtype=float), (len(L),))
    a = np.empty((len(L), 3))
    b = np.empty((len(L), 3))
    keys = np.round(np.stack([r, L], axis=1), 12)
    uniq, inv = np.unique(keys, axis=0, return_inverse=True)
    for u, (ru, Lu) in enumerate(uniq):
        sel = np.flatnonzero(inv.ravel() == u)
        cap = coal_shape("capsule", radius=ru, length=Lu)
        X_b = X_shape if np.ndim(X_shape) == 2 else X_s[sel]     # one pose: kept broadcast
        _, a[sel], b[sel] = nearest_points_coal(cap, X_cap[sel], shape, X_b)
    return a, b


def _unit(v):
    n = np.linalg.norm(v, axis=-1, keepdims=True)
    return v / np.where(n > 0, n, 1.0), n[..., 0]


def _across(gap, d1, d2):
    """Unit vectors from segment 1's closest point to segment 2's: along ``gap`` where the
    segments are apart; where their axes meet, across both (``d1 x d2``), or across the
    first when they are parallel (the direction of the depth ``r1 + r2``)."""
    u, n = _unit(gap)
    meet = n <= 1e-12 * np.maximum(1.0, np.linalg.norm(d1, axis=-1))
    if np.any(meet):
        c, nc = _unit(np.cross(d1[meet], d2[meet]))
        a = np.where(np.linalg.norm(d1[meet], axis=-1, keepdims=True) > 0, d1[meet], d2[meet])
        helper = np.where(np.abs(a[:, :1]) < 0.9 * np.linalg.norm(a, axis=-1, keepdims=True),
                          [[1.0, 0.0, 0.0]], [[0.0, 1.0, 0.0]])
        p, npn = _unit(np.cross(a, helper))
        c = np.where((nc > 1e-12)[:, None], c, p)
        c = np.where((np.maximum(nc, npn) > 0)[:, None], c, [[0.0, 0.0, 1.0]])
        u[meet] = c
    return u


def _pose(R, o):
    R = np.asarray(R, dtype=float)
    o = np.asarray(o, dtype=float)
    X = np.zeros(R.shape[:-2] + (4, 4))
    X[..., :3, :3], X[..., :3, 3], X[..., 3, 3] = R, o, 1.0
    return X


def _object_lowest(obj, X):
    """The carried object's lowest point at poses ``X`` ``(E, 4, 4)`` (m)."""
    R, o = X[:, :3, :3], X[:, :3, 3]
    if obj.kind == "box":
        s = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)],
                     float) * obj.half_extents                            # (8, 3)
        pts = np.einsum("nij,kj->nki", R, s) + o[:, None]
        return pts[np.arange(len(X)), np.argmin(pts[..., 2], axis=1)]
    if obj.kind == "mesh":
        pts = np.einsum("nij,kj->nki", R, obj.vertices) + o[:, None]
        return pts[np.arange(len(X)), np.argmin(pts[..., 2], axis=1)]
    # cylinder: the lower cap's centre, then the radius along the downward direction in
    # the cap's plane (none when the axis is vertical: then any point of the cap is lowest)
    z = R[:, :, 2]
    half = float(obj.q[2])
    c = o - half * np.sign(z[:, 2:3] + (z[:, 2:3] == 0)) * z
    down = np.array([0.0, 0.0, -1.0]) + z[:, 2:3] * z
    n = np.linalg.norm(down, axis=1, keepdims=True)
    u = np.where(n > 1e-12, down / np.where(n > 1e-12, n, 1.0), 0.0)
    return c + obj.radius * u


def witness_points(tab, frames, X_RP, col, out=None) -> np.ndarray:
    """Per sample the two witness points of its closest pair.

    Parameters
    ----------
    tab : PairTable
        The check's pair table.
    frames : list of (N, n+1, 4, 4) ndarray, or callable
        Per robot its joint frames (reference frame), or ``frames(i, lo, hi)`` giving
        robot ``i``'s at samples ``lo:hi``.
    X_RP : (N, 4, 4) ndarray
        Object poses.
    col : (N,) int ndarray
        Column of each sample's closest pair (``tab.P``: none).
    out : (N, 2, 3) ndarray, optional
        Written in place at the samples with a column (the others are left as they are);
        without it a new array, NaN where no pair was checked.

    Returns
    -------
    (N, 2, 3) ndarray
        Point on the pair's first body and on its second (``pair_names`` order), in the
        reference frame (m); NaN where no pair was checked. Their distance is the
        sample's ``|min_distance|``.
    """
    N = len(X_RP)
    if out is None:
        out = np.full((N, 2, 3), np.nan)
    col = np.asarray(col, dtype=int)
    from coopsim.interference import blocks     # its block size (tests shrink it)

    source = blocks.frame_source(frames)
    step = max(1, int(blocks.SAMPLE_BLOCK))
    for lo in range(0, N, step):
        hi = min(lo + step, N)
        c = col[lo:hi]
        ks = np.flatnonzero(c < tab.P)
        if not len(ks):
            continue
        # only the samples asked for (with the compiled kernel most have theirs already)
        if len(ks) == hi - lo:                   # every sample: the block as it is
            _block(tab, [np.asarray(source(i, lo, hi), dtype=float)
                         for i in range(len(tab.layouts))], X_RP[lo:hi], c, out[lo:hi])
            continue
        sub = np.full((len(ks), 2, 3), np.nan)
        _block(tab, [np.asarray(source(i, lo, hi), dtype=float)[ks]
                     for i in range(len(tab.layouts))], X_RP[lo:hi][ks], c[ks], sub)
        out[lo + ks] = sub
    return out


def _block(tab, frames, X, col, out):
    b = len(X)
    P = np.zeros((b, tab.Kc, 3))
    Q = np.zeros((b, tab.Kc, 3))
    for i, lay in enumerate(tab.layouts):
        if lay.n_capsules:
            sl = slice(tab.offsets[i], tab.offsets[i + 1])
            P[:, sl], Q[:, sl] = robot_capsules(tab.models[i], frames[i], lay)
    obj = tab.obj
    if tab.object_capsule:
        P[:, -1] = _affine(X, obj.p)
        Q[:, -1] = _affine(X, obj.q)
    for g in tab.groups:
        loc = np.searchsorted(g.cols, col)
        loc = np.minimum(loc, len(g.cols) - 1)
        k = np.flatnonzero(g.cols[loc] == col)
        if not len(k):
            continue
        loc = loc[k]
        if g.kind in ("self", "robots"):
            I, J = g.caps[loc], g.other[loc]
            c1, c2, _, _, dist = closest_points_segment_segment(P[k, I], Q[k, I], P[k, J],
                                                                Q[k, J])
            u = _across(c2 - c1, Q[k, I] - P[k, I], Q[k, J] - P[k, J])
            out[k, 0] = c1 + tab.radius[I][:, None] * u
            out[k, 1] = c2 - tab.radius[J][:, None] * u
        elif g.kind == "plane":
            I = g.caps[loc]
            p, q = P[k, I], Q[k, I]
            e = np.where((p[:, 2] <= q[:, 2])[:, None], p, q)
            out[k, 0] = e - tab.radius[I][:, None] * np.array([0.0, 0.0, 1.0])
            out[k, 1] = np.column_stack([e[:, :2], np.full(len(k), tab.floor_z)])
        elif g.kind == "objenv" and g.box is None:                 # the object - floor
            low = _object_lowest(obj, X[k])
            out[k, 0] = low
            out[k, 1] = np.column_stack([low[:, :2], np.full(len(k), tab.floor_z)])
        elif g.kind == "objenv":                                   # object - obstacle
            Rb, ob, hb = g.box
            other = g.extra.get("mesh")
            other = coal_shape("box", half_extents=hb) if other is None else other
            _, a, bb = nearest_points_coal(tab.coal_object(), X[k], other, _pose(Rb, ob))
            out[k, 0], out[k, 1] = a, bb
        else:                                 # a capsule against the object or a box
            I = g.caps[loc]
            p, q, r = P[k, I], Q[k, I], tab.radius[I]
            if g.kind == "object":
                shape, Xs = tab.coal_object(), X[k]
            else:
                Rb, ob, hb = g.box
                shape = g.extra.get("mesh")
                shape = coal_shape("box", half_extents=hb) if shape is None else shape
                Xs = _pose(Rb, ob)
            out[k, 0], out[k, 1] = _capsules_vs_shape(p, q, r, shape, Xs)

"""Evaluation of every pair over blocks of samples: bound-first culling, the exact
kernels per kind of pair, the block's running minima (see
:mod:`coopsim.interference.check` for the rules)."""

from __future__ import annotations

import math

import numpy as np

from coopsim.interference.distance import (point_aabb_distance, points_to_box_frame_components,
                                           segment_aabb_distance,
                                           segment_aabb_distance_components,
                                           segment_distance_sq_components)
from coopsim import _native as _native_lib
from coopsim.errors import InputError
from coopsim.interference import native
from coopsim.interference.geometry import _affine, robot_capsules
from coopsim.interference.pairs import KIND_CATEGORY
from coopsim.interference.result import CATEGORIES
from coopsim.spatial import run_blocks, threads
from coopsim.interference.solids import (box_box_distance, box_plane_distance,
                                         capsule_cylinder_penetration, capsule_shape_distance,
                                         coal_shape, cylinder_plane_distance,
                                         segment_cylinder_distance, signed_distance_coal)

#: Samples per block: the check works through the plan this many samples at a time, so
#: its intermediates stay bounded (a few MiB) whatever the plan's length.
SAMPLE_BLOCK = 8192

#: Pair-samples per block at most: with many pairs (many robots) a block has fewer
#: samples, ``min(SAMPLE_BLOCK, PAIR_BLOCK // pairs)``, counting the pairs a block holds
#: densely (all but the robot-robot capsule pairs, plus one bound per pair of robots);
#: the robot-robot capsule pairs left after the bounds run in chunks of this many.
PAIR_BLOCK = 1 << 18

#: Samples per block at least (unless SAMPLE_BLOCK is smaller): a block costs a few
#: numpy calls per robot whatever its length, so blocks that shrank with the number of
#: pairs would make that overhead grow with the square of the robots.
MIN_BLOCK = 512

#: Threads only for plans of at least this many samples (on two threads, blocks of 1,024
#: or more).
THREAD_MIN_SAMPLES = 2048

#: A pair is skipped only when its lower bound exceeds what it is compared with by more
#: than this (m): far above the rounding of the bounds and of the exact kernels.
CULL_SLACK = 1e-9


class CategoryMinima:
    """Running smallest distance of each category over the plan (all blocks so far).

    Per category (:data:`CATEGORIES`): ``value`` (m), the first ``sample`` (plan index)
    reaching it and the lowest ``col`` there; ``sample`` -1 while none was found.
    """

    def __init__(self, P):
        n = len(CATEGORIES)
        self.value = np.full(n, np.inf)
        self.sample = np.full(n, -1, dtype=int)
        self.col = np.full(n, P, dtype=int)

    def offer(self, c, v, k, col):
        """Fold the candidate ``v`` at plan sample ``k``, column ``col`` into category ``c``."""
        if (v, k, col) < (self.value[c], self.sample[c] if self.sample[c] >= 0 else math.inf,
                          self.col[c]):
            self.value[c], self.sample[c], self.col[c] = v, k, col

    def fold(self, other: "CategoryMinima") -> None:
        """Fold the minima ``other`` found (another block's, say) into these: the
        smallest (value, sample, column) of each category, whichever came first."""
        for c in np.flatnonzero(other.sample >= 0):
            self.offer(int(c), float(other.value[c]), int(other.sample[c]),
                       int(other.col[c]))


class _BlockState:
    """Running minima of one block of ``b`` samples starting at plan sample ``lo``;
    the category minima ``cat`` are those of the whole plan, updated in place."""

    def __init__(self, tab, b, thr, links, cat, lo):
        self.tab, self.b, self.thr = tab, b, thr
        self.cat, self.lo = cat, lo
        self.best = np.full(b, np.inf)
        self.best_col = np.full(b, tab.P, dtype=int)
        self.rmin = np.full((len(tab.layouts), b), np.inf)
        self.links = links                   # per robot (b, n + 1) bool views
        self.witness = self.wcol = None      # from the compiled kernel (_check_block)

    def merge(self, gm, gc):
        """Fold a group's per-sample minimum ``gm`` at column ``gc`` into the best."""
        upd = (gm < self.best) | ((gm == self.best) & (gc < self.best_col))
        np.copyto(self.best, gm, where=upd)
        np.copyto(self.best_col, gc, where=upd)

    def hits(self, k, cols):
        """Mark the links of pair columns ``cols`` at block samples ``k`` in collision."""
        tab = self.tab
        for r_of, l_of in ((tab.col_ra, tab.col_la), (tab.col_rb, tab.col_lb)):
            r, lk = r_of[cols], l_of[cols]
            for i in np.unique(r[r >= 0]):
                sel = r == i
                self.links[i][k[sel], lk[sel]] = True

    def dense(self, g, D):
        """All ``(b, p)`` distances of group ``g``."""
        if D.size:
            # row-major argmin: the first sample, then the lowest column (cols ascend)
            k, loc = divmod(int(np.argmin(D)), D.shape[1])
            self.cat.offer(KIND_CATEGORY[g.kind], float(D[k, loc]), self.lo + k,
                           int(g.cols[loc]))
        a = np.argmin(D, axis=1)
        self.merge(D[np.arange(self.b), a], g.cols[a])
        for r, loc in g.owners:
            np.minimum(self.rmin[r], D[:, loc].min(axis=1), out=self.rmin[r])
        hit = D < self.thr
        if hit.any():
            k, c = np.nonzero(hit)
            self.hits(k, g.cols[c])

    def sparse(self, k, cols, v, c):
        """Distances ``v`` at block samples ``k`` of columns ``cols`` (the rest culled),
        all of category ``c``."""
        if not len(v):
            return
        tab, b = self.tab, self.b
        m = float(v.min())
        if m <= self.cat.value[c]:
            eq = np.flatnonzero(v == m)
            i = eq[np.lexsort((cols[eq], k[eq]))[0]]           # first sample, lowest column
            self.cat.offer(c, m, self.lo + int(k[i]), int(cols[i]))
        gm = np.full(b, np.inf)
        np.minimum.at(gm, k, v)
        eq = v == gm[k]
        gc = np.full(b, tab.P, dtype=int)
        np.minimum.at(gc, k[eq], cols[eq])
        self.merge(gm, gc)
        flat = self.rmin.reshape(-1)
        np.minimum.at(flat, tab.col_ra[cols] * b + k, v)
        rb = tab.col_rb[cols]
        two = rb >= 0
        if np.any(two):
            np.minimum.at(flat, rb[two] * b + k[two], v[two])
        hit = v < self.thr
        if np.any(hit):
            self.hits(k[hit], cols[hit])

    def needed(self, lb, ra, rb, k):
        """Entries whose lower bound ``lb`` the per-sample terms do not rule out (see
        module notes; the category term is :meth:`two_passes`' second pass).

        ``ra`` ``(E,)`` robot of each entry, ``rb`` the other robot or None.
        """
        lbs = lb - CULL_SLACK
        flat = self.rmin.reshape(-1)
        need = lbs < self.thr
        need |= lbs <= flat[ra * self.b + k]
        if rb is not None:
            need |= lbs <= flat[rb * self.b + k]
        return need

    def two_passes(self, lb, need, run, c):
        """Evaluate (``run(indices)``) the entries ``need`` and the one of smallest bound
        ``lb``, then those left whose bound is not above category ``c``'s minimum (over
        the plan so far, now including the first pass's: the first pass leaves it
        finite, so the second stays small even in the first block)."""
        if not len(lb):
            return
        need[np.argmin(lb)] = True
        run(np.flatnonzero(need))
        more = lb - CULL_SLACK <= self.cat.value[c]
        more &= ~need
        if np.any(more):
            run(np.flatnonzero(more))


def _take(X, idx):
    """Columns ``idx`` of a component-major ``(3, M)`` array (``np.take`` on axis 1 runs
    several times faster than the equivalent ``X[:, idx]``)."""
    return np.take(X, idx, axis=1)


def _cc_exact(A, Dv, radius, fi, fj, ci, cj):
    """Signed capsule distances of flat capsule-sample indices ``fi``, ``fj`` ``(E,)``."""
    d2 = segment_distance_sq_components(_take(A, fi), _take(Dv, fi), _take(A, fj), _take(Dv, fj))
    return np.sqrt(d2) - radius[ci] - radius[cj]


def _cc_culled(st, g, A, Dv, Mid, ext, k, loc):
    """Capsule pairs of group ``g`` at entries ``(k, loc)``: bound first, exact if needed."""
    tab = st.tab
    c = KIND_CATEGORY[g.kind]
    I, J = g.caps[loc], g.other[loc]
    fi, fj = k * tab.Kc + I, k * tab.Kc + J
    dm = _take(Mid, fi)
    dm -= _take(Mid, fj)
    dist = np.sqrt(np.einsum("ij,ij->j", dm, dm))      # between the capsules' midpoints
    cols = g.cols[loc]
    rb = tab.col_rb[cols] if g.kind == "robots" else None
    lb = dist - ext[fi] - ext[fj]
    need = st.needed(lb, tab.col_ra[cols], rb, k)

    def run(sel):
        if g.kind == "object" and tab.obj.kind == "mesh":
            d = _mesh_exact(st, A, Dv, fi[sel], I[sel], k[sel])
        elif g.kind == "object":
            d = _cylinder_exact(st, A, Dv, fi[sel], I[sel], k[sel])
        else:
            d = _cc_exact(A, Dv, tab.radius, fi[sel], fj[sel], I[sel], J[sel])
        st.sparse(k[sel], cols[sel], d, c)

    st.two_passes(lb, need, run, c)


def _cylinder_exact(st, A, Dv, fi, ci, k):
    """Signed distances of robot capsules (flat indices ``fi``, capsules ``ci``) to the
    cylinder object at block samples ``k``: golden section while apart, coal where a
    capsule enters it (:mod:`coopsim.interference.solids`)."""
    tab = st.tab
    X = st.X[k]
    R, o = X[:, :3, :3], X[:, :3, 3]
    p = _take(A, fi)
    q = p + _take(Dv, fi)
    Pp = points_to_box_frame_components(p, R, o)       # R^T (x - o): the object frame
    Qp = points_to_box_frame_components(q, R, o)
    radius, half = tab.obj.radius, float(tab.obj.q[2])
    d = segment_cylinder_distance(Pp, Qp, radius, half) - tab.radius[ci]
    bad = np.flatnonzero(d < 0.0)
    if len(bad):
        d[bad] = capsule_cylinder_penetration(p[:, bad].T, q[:, bad].T, tab.radius[ci[bad]],
                                              X[bad], radius, 2.0 * half)
    return d


def _mesh_exact(st, A, Dv, fi, ci, k):
    """Signed distances of robot capsules to the mesh object (its hull) through coal."""
    tab = st.tab
    p = _take(A, fi)
    q = p + _take(Dv, fi)
    return capsule_shape_distance(p.T, q.T, tab.radius[ci], tab.coal_object(), st.X[k])


def _object_floor(st, X):
    """``(b,)`` the object's distances to the floor at the block's samples (inf where it
    rests and does not penetrate, :func:`_resting`)."""
    tab, obj = st.tab, st.tab.obj
    if obj.kind == "box":
        fn = native.box_floor_kernel()
        if fn is not None and X.shape == (len(X), 4, 4) \
                and np.shape(st.rest) == (len(X),):
            # box_plane_distance and _resting in one compiled pass (the same bits), the
            # GIL released: the blocks of two threads do not wait for each other here
            X = np.ascontiguousarray(X, dtype=float)
            h = np.ascontiguousarray(obj.half_extents, dtype=float)
            rest = np.ascontiguousarray(st.rest, dtype=np.bool_)
            D = np.empty(len(X))
            P = _native_lib.ptr
            rc = fn(len(X), P(X), P(h), float(tab.floor_z), P(rest), P(D))
            if rc != 0:
                raise RuntimeError(f"box floor kernel failed ({rc})")
            return D
    R, o = X[:, :3, :3], X[:, :3, 3]
    if obj.kind == "box":
        D = box_plane_distance(R, o, obj.half_extents, tab.floor_z)
    elif obj.kind == "mesh":                     # the lowest vertex (of the hull)
        D = (R[:, 2, :] @ obj.vertices.T).min(axis=1) + o[:, 2] - tab.floor_z
    else:
        D = cylinder_plane_distance(R, o, obj.radius, float(obj.q[2]), tab.floor_z)
    return _resting(st, D)


def _objenv(st, g, X):
    """The object against the floor or one obstacle at every sample of the block."""
    tab, obj = st.tab, st.tab.obj
    R, o = X[:, :3, :3], X[:, :3, 3]
    half = None if obj.kind == "box" else float(obj.q[2])
    if g.box is None:                                            # the floor
        st.dense(g, _object_floor(st, X)[:, None])
        return
    Rb, ob, hb = g.box
    Rrel = np.einsum("ji,njk->nik", Rb, R)                        # object in the box frame
    crel = (o - ob) @ Rb
    # a lower bound first (box: the bounding spheres; cylinder: the exact distance of its
    # enclosing capsule); the exact value only where it leaves an output open: below
    # the threshold, a robot's minimum (the pair counts for every robot) or the
    # category's minimum so far
    mesh = g.extra.get("mesh")
    if obj.kind == "box":
        lb = (np.linalg.norm(crel, axis=1) - np.linalg.norm(obj.half_extents)
              - np.linalg.norm(hb))
    elif obj.kind == "mesh":                     # the bounding sphere to the (bounding) box
        cs = crel + Rrel @ obj.p
        lb = point_aabb_distance(cs, hb) - obj.radius
    else:
        a = crel - half * Rrel[:, :, 2]
        b = crel + half * Rrel[:, :, 2]
        lb = segment_aabb_distance(a, b, hb) - obj.radius
    c = KIND_CATEGORY[g.kind]
    limit = np.maximum(np.maximum(st.rmin.max(axis=0), st.thr), st.cat.value[c])
    need = np.flatnonzero(lb - CULL_SLACK <= limit)
    D = np.full(len(X), np.inf)
    if len(need) and obj.kind == "box" and mesh is None:
        D[need] = box_box_distance(Rrel[need], crel[need], obj.half_extents, hb)
    elif len(need):
        Xo = np.zeros((len(need), 4, 4))
        Xo[:, :3, :3], Xo[:, :3, 3], Xo[:, 3, 3] = Rrel[need], crel[need], 1.0
        other = coal_shape("box", half_extents=hb) if mesh is None else mesh
        D[need] = signed_distance_coal(tab.coal_object(), Xo, other, np.eye(4))
    st.dense(g, _resting(st, D)[:, None])


def _resting(st, D):
    """``D`` without the samples where the object rests at its start or end pose and
    does not penetrate (its supports: a part on a table, on a fixture); see the module
    notes."""
    return np.where(st.rest & (D >= 0.0), np.inf, D)


def _box_culled(st, g, P, Q, R, o, skip):
    """Capsules of group ``g`` against a box: AABB-gap bound first, exact if needed.

    ``R`` ``(b, 3, 3)`` or ``(3, 3)``, ``o`` ``(b, 3)`` or ``(3,)`` box pose; ``skip``
    ``(b, p)`` bool entries not checked (gripper at its grasp), or None.
    """
    tab = st.tab
    h = g.box[2]
    caps = g.caps
    if R.ndim == 3:                       # one pose per sample: broadcast over the capsules
        R, o = R[:, None], o[:, None]
    Pb = points_to_box_frame_components(np.take(P, caps, axis=2), R, o)
    Qb = points_to_box_frame_components(np.take(Q, caps, axis=2), R, o)
    # distance from the segment's bounding box to the box; when they overlap the
    # segment may meet the box, and nothing is ruled out
    gap = np.zeros(Pb.shape[1:])
    for ax in range(3):
        lo = np.minimum(Pb[ax], Qb[ax]) - h[ax]
        hi = -h[ax] - np.maximum(Pb[ax], Qb[ax])
        np.maximum(lo, hi, out=lo)
        np.maximum(lo, 0.0, out=lo)
        gap += lo * lo
    np.sqrt(gap, out=gap)
    lb = np.where(gap > 0.0, gap, -np.inf) - tab.radius[caps]
    b, p = lb.shape
    k = np.repeat(np.arange(b), p)
    loc = np.tile(np.arange(p), b)
    lb = lb.reshape(-1)
    Pb, Qb = Pb.reshape(3, -1), Qb.reshape(3, -1)
    if skip is not None:                  # entries not checked take no part at all
        keep = np.flatnonzero(~skip.reshape(-1))
        k, loc, lb, Pb, Qb = k[keep], loc[keep], lb[keep], _take(Pb, keep), _take(Qb, keep)
    c = KIND_CATEGORY[g.kind]
    need = st.needed(lb, tab.col_ra[g.cols[loc]], None, k)

    mesh = g.extra.get("mesh")

    def run(sel):
        if mesh is not None:                 # a mesh obstacle: its hull, in this frame
            d = capsule_shape_distance(_take(Pb, sel).T, _take(Qb, sel).T,
                                       tab.radius[caps[loc[sel]]], mesh, np.eye(4))
            st.sparse(k[sel], g.cols[loc[sel]], d, c)
            return
        d = segment_aabb_distance_components(_take(Pb, sel), _take(Qb, sel), h)
        st.sparse(k[sel], g.cols[loc[sel]], d - tab.radius[caps[loc[sel]]], c)

    st.two_passes(lb, need, run, c)


def _robot_pairs(st, g, P, Q, A, Dv, Mid, ext):
    """Robot-robot capsule pairs: per-robot bounding spheres first, then per pair."""
    tab, b = st.tab, st.b
    n_r = len(tab.layouts)
    C = np.empty((3, b, n_r))
    Rad = np.empty((b, n_r))
    for i in range(n_r):
        sl = slice(tab.offsets[i], tab.offsets[i + 1])
        if sl.start == sl.stop:
            C[:, :, i] = 0.0
            Rad[:, i] = -np.inf
            continue
        pts = np.concatenate([P[:, :, sl], Q[:, :, sl]], axis=2)     # (3, b, 2 K_i)
        c = 0.5 * (pts.min(axis=2) + pts.max(axis=2))
        C[:, :, i] = c
        pts -= c[:, :, None]
        Rad[:, i] = np.sqrt(np.einsum("ijk,ijk->jk", pts, pts).max(axis=1))
        Rad[:, i] += tab.radius[sl].max()
    ri, rj, start, count = (g.extra[x] for x in ("ri", "rj", "start", "count"))
    dc = C[:, :, ri] - C[:, :, rj]
    lb = np.sqrt(np.einsum("ijk,ijk->jk", dc, dc)) - Rad[:, ri] - Rad[:, rj]   # (b, pairs)
    lbs = lb - CULL_SLACK
    c = KIND_CATEGORY[g.kind]
    need = (lbs < st.thr) | (lbs <= st.rmin[ri].T) | (lbs <= st.rmin[rj].T)

    def run(sel):
        # in chunks of at most PAIR_BLOCK capsule pairs, so that a block of samples in
        # which many robots are close together still needs bounded memory (the order of
        # evaluation changes no result: ties are broken by sample and column)
        cum = np.cumsum(count[np.unravel_index(sel, lb.shape)[1]])
        cuts = np.searchsorted(cum, np.arange(PAIR_BLOCK, int(cum[-1]), PAIR_BLOCK),
                               side="right") if len(cum) else []
        for part in np.split(sel, cuts):
            if not len(part):
                continue
            k, q = np.unravel_index(part, lb.shape)   # (sample, robot pair) left
            cnt = count[q]
            E = int(cnt.sum())
            first = np.cumsum(cnt) - cnt
            loc = np.arange(E) + np.repeat(start[q] - first, cnt)
            _cc_culled(st, g, A, Dv, Mid, ext, np.repeat(k, cnt), loc)

    st.two_passes(lb.reshape(-1), need.reshape(-1), run, c)


def _grasp_skips(tab, groups, fr, X, grasped, lo, hi):
    """Per robot whose gripper a group skips: ``(b,)`` bool, not checked against the
    object at block samples ``lo:hi`` (:meth:`PairTable.grasp_skip`)."""
    out = {}
    for g in groups:
        if g.grip is None:
            continue
        for i in np.unique(g.grip[g.grip >= 0]):
            if int(i) not in out:
                out[int(i)] = tab.grasp_skip(i, fr[i], X, grasped[i][lo:hi])
    return out


def _check_block(tab, lo, hi, frames, X_RP, grasped, thr, links, cat, rest, native=None,
                 witness=False, counts=None, offset=0, bound=None, object_floor=None):
    """Evaluate every group on samples ``lo:hi``; returns the block's state (the
    category minima ``cat`` updated in place, naming plan samples ``offset + lo`` on).
    ``frames(i, lo, hi)`` gives robot ``i``'s joint frames; ``native`` the compiled kernel's tables
    (:class:`~coopsim.interference.native.NativePlan`) or None; with it and ``witness``,
    ``st.witness`` ``(b, 2, 3)`` holds the witness points of the samples ``st.witnessed``
    whose closest pair the kernel found (capsule pairs and the floor): ``witness`` True,
    or the caller's rows of such an array (NaN on entry), which the kernel then writes
    into directly (no array of the block's own to fill and copy). ``object_floor``
    ``(M,)``, optional: the object's distances to the floor at the samples of
    ``X_RP``, :func:`_object_floor`'s values computed ahead for the whole plan (the
    kernel's object - floor column reads them; None: computed here)."""
    b = hi - lo
    Kc = tab.Kc
    # a source that gives the compiled kernel its FK tables (fk_rows, the plan's own
    # joint frames, see check.PlanFrames): those robots' frames are computed in the
    # kernel, a few samples at a time in cache, never written out here
    fk_rows = getattr(frames, "fk_rows", None) if native is not None else None
    fk = fk_rows(lo, hi) if fk_rows is not None else None
    fr = [None if fk is not None and fk[i, 3] > 0
          else _frames_block(frames, i, lo, hi, tab.models[i].n)
          for i in range(len(tab.layouts))]
    X = X_RP[lo:hi]
    st = _BlockState(tab, b, thr, [c[lo:hi] for c in links], cat, offset + lo)
    st.X = X
    st.rest = rest[lo:hi]
    groups = tab.groups
    if native is not None:
        # every group of primitive pairs in one compiled pass (the object on the floor
        # among them, its distances given: _object_floor's), then the rest in numpy (the
        # order changes speed only, never the result)
        done = {id(g) for g in native.groups}
        rest_groups = [g for g in groups if id(g) not in done]
        given = None if native.given_group is None else \
            _object_floor(st, X) if object_floor is None else object_floor[lo:hi]
        # the grippers' grasp skips come from the kernel (pairs.grasp_skip, the same bits)
        skip = np.zeros((max(1, len(tab.layouts)), b), dtype=np.uint8)
        want = any(g.kind != "objenv" for g in rest_groups)
        P = np.empty((3, b, Kc)) if want else None
        Q = np.empty((3, b, Kc)) if want else None
        W = witness if isinstance(witness, np.ndarray) else \
            np.full((b, 2, 3), np.nan) if witness else None
        wcol = np.full(b, -1, dtype=np.int64) if W is not None else None
        native.run(st, fr, X, [g[lo:hi] for g in grasped], skip, CULL_SLACK, P, Q, W, wcol,
                   np.ascontiguousarray(given, dtype=float) if given is not None else None,
                   counts, fk, bound)
        st.witness, st.wcol = W, wcol
        if not rest_groups:
            return st
        skips = {int(i): skip[i].view(bool) for i in np.flatnonzero(native.grip_on)}
        groups = rest_groups
        Dv = Q - P if want else None
    else:
        skips = _grasp_skips(tab, tab.groups, fr, X, grasped, lo, hi)
        P = np.empty((3, b, Kc))
        Q = np.empty((3, b, Kc))
        Dv = np.empty((3, b, Kc))
        for i, lay in enumerate(tab.layouts):
            if not lay.n_capsules:
                continue
            sl = slice(tab.offsets[i], tab.offsets[i + 1])
            p, q = robot_capsules(tab.models[i], fr[i], lay)
            P[:, :, sl] = p.transpose(2, 0, 1)
            Q[:, :, sl] = q.transpose(2, 0, 1)
            Dv[:, :, sl] = (q - p).transpose(2, 0, 1)
        if tab.object_capsule:
            op = _affine(X, tab.obj.p)
            oq = _affine(X, tab.obj.q)
            P[:, :, -1], Q[:, :, -1], Dv[:, :, -1] = op.T, oq.T, (oq - op).T
    if P is not None:
        A, Dvf = P.reshape(3, -1), Dv.reshape(3, -1)
    Mid = ext = None
    for g in groups:
        if g.kind == "plane":
            D = (np.minimum(np.take(P[2], g.caps, axis=1), np.take(Q[2], g.caps, axis=1))
                 - tab.floor_z
                 - tab.radius[g.caps])
            st.dense(g, D)
        elif g.kind == "self":
            p = len(g.cols)
            k = np.repeat(np.arange(b), p)
            fi = k * Kc + np.tile(g.caps, b)
            fj = k * Kc + np.tile(g.other, b)
            d2 = segment_distance_sq_components(_take(A, fi), _take(Dvf, fi), _take(A, fj),
                                                _take(Dvf, fj))
            st.dense(g, np.sqrt(d2).reshape(b, p) - tab.radius[g.caps] - tab.radius[g.other])
        elif g.kind == "objenv":
            _objenv(st, g, X)
        else:
            skip = None
            if g.grip is not None:
                skip = np.zeros((b, len(g.cols)), dtype=bool)
                for i in np.unique(g.grip[g.grip >= 0]):
                    skip[:, g.grip == i] = skips[int(i)][:, None]
            if g.kind in ("object", "robots") and Mid is None and g.other is not None:
                Mid = (P + 0.5 * Dv).reshape(3, -1)
                ext = (0.5 * np.sqrt(np.einsum("ijk,ijk->jk", Dv, Dv))
                       + tab.radius).reshape(-1)
            if g.kind == "robots":
                _robot_pairs(st, g, P, Q, A, Dvf, Mid, ext)
            elif g.kind == "object" and g.other is not None:
                p = len(g.cols)
                k = np.repeat(np.arange(b), p)
                loc = np.tile(np.arange(p), b)
                keep = ~skip.reshape(-1)
                _cc_culled(st, g, A, Dvf, Mid, ext, k[keep], loc[keep])
            elif g.kind == "object":
                _box_culled(st, g, P, Q, X[:, :3, :3], X[:, :3, 3], skip)
            else:
                R, o, _ = g.box
                _box_culled(st, g, P, Q, R, o, None)
    return st


def _frames_block(frames, i, lo, hi, n):
    """Robot ``i``'s joint frames at samples ``lo:hi`` from ``frames(i, lo, hi)``, checked."""
    fr = np.asarray(frames(i, lo, hi), dtype=float)
    if fr.shape != (hi - lo, n + 1, 4, 4):
        raise InputError(f"expected joint frames of shape ({hi - lo}, {n + 1}, 4, 4), got "
                         f"shape {fr.shape}", f"plan.robots[{i}].frames")
    return fr


def frame_source(frames):
    """``frames(i, lo, hi)``: a callable as it is, or per robot arrays ``(M, n+1, 4, 4)``."""
    if callable(frames):
        return frames
    return lambda i, lo, hi: frames[i][lo:hi]


def evaluate_samples(tab, frames, X_RP, grasped, rest, thr, cat, best_col=None,
                     progress=None, native="auto", witness=None, witnessed=None,
                     offset=0, threaded=True, block=None, object_floor=None):
    """Every pair at every sample of ``frames`` (per robot ``(M, n+1, 4, 4)``, or a callable
    ``frames(i, lo, hi)`` giving robot ``i``'s frames at samples ``lo:hi``), in blocks:
    ``(min_distance, pair, per_robot_min, collision_links)``; ``cat`` updated. When given,
    ``best_col`` ``(M,)`` int receives each sample's closest column (``tab.P``: none),
    which :func:`coopsim.interference.witness.witness_points` takes; ``progress(done,
    total)`` is called after each block with the samples done. ``native``: the compiled
    kernel's tables (``"auto"``: :func:`coopsim.interference.native.plan_for`, None when the
    compiled kernels are off; ``None``: numpy only). With the kernel, ``witness``
    ``(M, 2, 3)`` (NaN on entry) and ``witnessed`` ``(M,)`` bool, when given, receive the
    witness points of the samples whose closest pair the kernel found (the other rows
    are left NaN, for :func:`~coopsim.interference.witness.witness_points`). ``offset``: the plan sample of
    the first of these samples (the category minima name plan samples);
    ``threaded=False`` keeps every block on the calling thread; ``block`` the samples per
    block at most (None: :data:`SAMPLE_BLOCK`); ``object_floor`` ``(M,)``, optional, the
    object's distances to the floor at the samples as :func:`_object_floor` gives them
    (with ``rest``), computed ahead (:func:`coopsim.interference.check._rest_and_motion`):
    the compiled kernel's object - floor column reads them instead."""
    frames = frame_source(frames)
    if isinstance(native, str):
        native = native_plan(tab) if native == "auto" else None
    M = len(X_RP)
    n_r = len(tab.layouts)
    min_distance = np.full(M, np.inf)
    pair = np.full(M, -1, dtype=int)
    per_robot_min = np.full((n_r, M), np.inf)
    collision_links = [np.zeros((M, lay.n_links), dtype=bool) for lay in tab.layouts]
    if tab.P:
        step = max(1, SAMPLE_BLOCK if block is None else block)
        in_kernel = native is not None and {id(g) for g in tab.groups} <= \
            {id(g) for g in native.groups}
        if not in_kernel:
            # numpy's temporaries grow with the pairs: fewer samples per block with many
            # (the compiled kernel's with its tiles of 64 samples only)
            step = max(1, min(step, max(MIN_BLOCK, PAIR_BLOCK // max(1, tab.P_dense))))
        # threads only where the compiled kernel does every group (the numpy and coal
        # distances of cylinders and meshes hold the GIL: there a second thread only
        # waits for it, measured slower) and the plan has THREAD_MIN_SAMPLES or more (the
        # pool's threads take the blocks as they come free and wait on their core
        # between calls, spatial._blocks, so two blocks of a short plan gain too); the
        # compiled kernel's blocks hold few temporaries (its tiles of 64 samples), so
        # two in flight need little more memory than one
        n_thr = threads() if in_kernel and threaded else 1
        if M < THREAD_MIN_SAMPLES:
            n_thr = 1
        if n_thr > 1:
            # as many blocks as one thread has, rounded up to a multiple of the threads,
            # of equal sizes (at least MIN_BLOCK): each block costs its numpy set-up on
            # the GIL, which the other thread's block then waits for
            nb = -(-M // step)
            nb = -(-nb // n_thr) * n_thr
            step = max(1, min(step, max(MIN_BLOCK, -(-M // nb))))
        starts = list(range(0, M, step))
        # the category minima found so far by any block (the compiled kernel culls against
        # them: a block on a thread of its own starts with its own minima at inf)
        bound = np.array(cat.value, dtype=np.float64) if native is not None else None

        def one(lo, own):
            """Block ``lo``; ``own``: on a pool thread, with category minima and pair
            counts of its own (folded into the plan's after the block)."""
            hi = min(lo + step, M)
            c = CategoryMinima(tab.P) if own else cat
            counts = np.zeros(2, dtype=np.int64) if own else None
            # the kernel writes the witness points straight into the caller's rows where
            # it can (C order, float64), else into an array of the block's own
            rows = None if witness is None else witness[lo:hi]
            direct = rows is not None and native is not None and \
                rows.dtype == np.float64 and rows.flags.c_contiguous and rows.flags.writeable
            st = _check_block(tab, lo, hi, frames, X_RP, grasped, thr, collision_links, c,
                              rest, native, rows if direct else witness is not None, counts,
                              offset, bound, object_floor)
            fin = np.isfinite(st.best)
            if witness is not None and getattr(st, "wcol", None) is not None:
                ok = (st.wcol == st.best_col) & fin
                # the kernel's witness points where it found the closest pair, NaN
                # elsewhere: the few rows it wrote there and then found closer pairs for
                # set back; from the block's own array, the caller's rows put into it and
                # then one plain copy (a masked copy of every row costs several times more)
                keep = np.flatnonzero(~ok)
                if direct:
                    rows[keep] = np.nan
                else:
                    st.witness[keep] = witness[lo + keep]
                    witness[lo:hi] = st.witness
                witnessed[lo:hi] = ok
            min_distance[lo:hi] = st.best
            pair[lo:hi] = np.where(fin, tab.col_pair[st.best_col], -1)
            per_robot_min[:, lo:hi] = st.rmin
            if best_col is not None:
                best_col[lo:hi] = np.where(fin, st.best_col, tab.P)
            return c, counts
        if n_thr < 2 or len(starts) < 2:
            for lo in starts:
                one(lo, False)
                if progress is not None:
                    progress(min(lo + step, M), M)
        else:
            # the compiled kernel releases the GIL: blocks on the pool's threads, a few at
            # a time (progress between them). Each block keeps its own category minima
            # (the smallest (value, sample, column), the same whatever the order) and
            # writes only its own samples, so the result is the one-thread result.
            for k0 in range(0, len(starts), 2 * n_thr):
                chunk = starts[k0:k0 + 2 * n_thr]
                for lo, (c, counts) in zip(chunk, run_blocks(lambda lo: one(lo, True), chunk)):
                    cat.fold(c)
                    native.counts += counts
                    if progress is not None:
                        progress(min(lo + step, M), M)
    elif best_col is not None:
        best_col[:] = tab.P
    if progress is not None and (not tab.P or not M):
        progress(M, M)
    return min_distance, pair, per_robot_min, collision_links


def native_plan(tab):
    """The compiled kernel's tables for ``tab`` (built once per table), or None when the
    compiled kernels are not built or are off (``COOPSIM_NATIVE=0``, read at each call)."""
    if _native_lib.library() is None:
        return None
    if not hasattr(tab, "_native_plan"):
        tab._native_plan = native.plan_for(tab)
    return tab._native_plan

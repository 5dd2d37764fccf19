"""Batched distance kernels between segments, capsules, boxes and planes.

All functions are plain functions on arrays with no hidden state. Points are
``(..., 3)`` arrays (m); leading dimensions broadcast against each other. Distances
between solids are *signed*: negative values mean the solids overlap (for
capsules, ``-overlap`` of the radii; see each function for what is reported
inside a box).

Why a hand-written kernel: no well-kept library in the project's dependencies
(numpy, scipy) computes segment-segment distances; ``scipy.spatial.distance``
works on points only. The kernel :func:`segment_distance_sq_components` is the
closest-point algorithm of Ericson, *Real-Time Collision Detection* (2005),
section 5.1.9, written branch-free: it works on component-major ``(3, M)``
arrays in cache-sized blocks with in-place ufuncs, so no large temporaries
are allocated.
"""

from __future__ import annotations

import numpy as np

from coopsim.errors import InputError

#: Samples per block of the segment kernel (fits the temporaries in L2 cache).
BLOCK = 8192

#: Relative tolerance below which two segments count as parallel:
#: ``a e - b^2 <= PARALLEL_TOL * a e`` (``sin^2`` of the angle between them).
PARALLEL_TOL = 1e-12

#: Squared length (m^2) below which a segment counts as a point.
DEGENERATE_SQ = 1e-24

# Box edges in the box frame, for a box of half extents 1: (12, 3) start, (12, 3) end.
_SIGNS = np.array([[-1.0, -1.0], [-1.0, 1.0], [1.0, -1.0], [1.0, 1.0]])


def _unit_box_edges():
    starts, ends = [], []
    for k in range(3):
        others = [j for j in range(3) if j != k]
        for sa, sb in _SIGNS:
            p = np.zeros(3)
            p[others[0]], p[others[1]] = sa, sb
            a, b = p.copy(), p.copy()
            a[k], b[k] = -1.0, 1.0
            starts.append(a)
            ends.append(b)
    return np.array(starts), np.array(ends)


_EDGE_START, _EDGE_END = _unit_box_edges()


def _vec(a, name):
    arr = np.asarray(a, dtype=float)
    if arr.ndim < 1 or arr.shape[-1] != 3:
        raise InputError(f"expected points of shape (..., 3), got shape {arr.shape}", name)
    return arr


# --- segment - segment -------------------------------------------------------------

def _dot3(u, v, out, tmp):
    """``out = u . v`` for component-major ``(3, m)`` blocks, in place."""
    np.multiply(u[0], v[0], out=out)
    np.multiply(u[1], v[1], out=tmp)
    out += tmp
    np.multiply(u[2], v[2], out=tmp)
    out += tmp
    return out


def _workspace(m):
    """Scratch arrays of one block: ``r (3, m)``, ten ``(m,)`` floats, one ``(m,)`` bool."""
    return (np.empty((3, m)),) + tuple(np.empty(m) for _ in range(10)) + (np.empty(m, bool),)


def _closest_params(b, c, e, f, den, ok, inv_a, inv_e, s, t, tmp):
    """Parameters ``s``, ``t`` of the closest points of two segments, in place.

    ``s`` on the infinite lines, ``(b f - c e) / den`` (0 where ``ok`` is False: parallel
    or degenerate), clamped to [0, 1]; then the best ``t`` for that ``s``, clamped; then
    the best ``s`` for that ``t``, clamped (Ericson, Real-Time Collision Detection, 5.1.9).
    ``den`` may be the same array as ``t`` (it is read before ``t`` is written).
    """
    np.multiply(b, f, out=s)
    np.multiply(c, e, out=tmp)
    s -= tmp
    np.divide(s, den, out=s, where=ok)
    s *= ok
    np.clip(s, 0.0, 1.0, out=s)
    np.multiply(b, s, out=t)
    t += f
    t *= inv_e
    np.clip(t, 0.0, 1.0, out=t)
    np.multiply(b, t, out=s)
    s -= c
    s *= inv_a
    np.clip(s, 0.0, 1.0, out=s)


def _block_sq(p1, d1, p2, d2, out, ws, s_out=None, t_out=None):
    """Squared distance of one block: inputs ``(3, m)``, ``out`` ``(m,)``, scratch ``ws``."""
    m = out.shape[0]
    r, a, e, b, c, f, s, t, tmp, inv_a, inv_e, ok = (w[..., :m] for w in ws)
    np.subtract(p1, p2, out=r)
    _dot3(d1, d1, a, tmp)
    _dot3(d2, d2, e, tmp)
    _dot3(d1, d2, b, tmp)
    _dot3(d1, r, c, tmp)
    _dot3(d2, r, f, tmp)
    inv_a.fill(0.0)
    np.divide(1.0, a, out=inv_a, where=a > DEGENERATE_SQ)
    inv_e.fill(0.0)
    np.divide(1.0, e, out=inv_e, where=e > DEGENERATE_SQ)
    # s on the infinite lines, (b f - c e) / (a e - b^2); 0 when parallel or degenerate
    np.multiply(a, e, out=tmp)
    np.multiply(b, b, out=t)
    np.subtract(tmp, t, out=t)                    # t <- denominator
    tmp *= PARALLEL_TOL
    np.greater(t, tmp, out=ok)
    _closest_params(b, c, e, f, t, ok, inv_a, inv_e, s, t, tmp)
    # |r + s d1 - t d2|^2
    for k in range(3):
        np.multiply(s, d1[k], out=tmp)
        r[k] += tmp
        np.multiply(t, d2[k], out=tmp)
        r[k] -= tmp
    _dot3(r, r, out, tmp)
    if s_out is not None:
        s_out[...] = s
        t_out[...] = t
    return out


def segment_distance_sq_components(p1, d1, p2, d2, s_out=None, t_out=None) -> np.ndarray:
    """Squared segment-segment distances on component-major arrays (the hot kernel).

    Segment 1 is ``p1 + s d1``, segment 2 is ``p2 + t d2``, ``s, t`` in ``[0, 1]``.

    Parameters
    ----------
    p1, d1, p2, d2 : (3, M) ndarray
        Start points and direction vectors (end - start), component-major (m).
    s_out, t_out : (M,) ndarray, optional
        If given, receive the parameters of the closest points.

    Returns
    -------
    (M,) ndarray
        Squared distances (m^2).

    Notes
    -----
    Robust for parallel, crossing, skew, touching and zero-length segments: a
    zero-length segment gets parameter 0; parallel segments (``sin^2`` of their
    angle below :data:`PARALLEL_TOL`) start from ``s = 0``, which still gives the
    exact distance after the two clamped refinements. Accuracy: exact up to
    rounding, except that a nearly parallel pair (``sin^2`` below the tolerance)
    is treated as parallel, which can overstate its distance by at most
    ``sqrt(PARALLEL_TOL) * (L1 + L2)`` (1e-6 m per metre of segment length).
    """
    M = p1.shape[1]
    out = np.empty(M)
    ws = _workspace(min(M, BLOCK))
    for lo in range(0, M, BLOCK):
        sl = slice(lo, min(lo + BLOCK, M))
        _block_sq(p1[:, sl], d1[:, sl], p2[:, sl], d2[:, sl], out[sl], ws,
                  None if s_out is None else s_out[sl], None if t_out is None else t_out[sl])
    return out


def _components(*arrays):
    """Broadcast ``(..., 3)`` arrays and return their shape and ``(3, M)`` copies (always
    copies: the callers subtract in place, and for one point ``(1, 3) -> (3, 1)`` is
    already contiguous, so ``ascontiguousarray`` would hand back the caller's array)."""
    b = np.broadcast_arrays(*arrays)
    shape = b[0].shape[:-1]
    return shape, [np.array(x.reshape(-1, 3).T, order="C") for x in b]


def segment_segment_distance(p1, q1, p2, q2) -> np.ndarray:
    """Distance between segments ``[p1, q1]`` and ``[p2, q2]`` (all ``(..., 3)``, m).

    Returns
    -------
    (...) ndarray
        Euclidean distance (m), 0 when the segments cross or touch.
    """
    p1, q1, p2, q2 = (_vec(x, n) for x, n in ((p1, "p1"), (q1, "q1"), (p2, "p2"), (q2, "q2")))
    shape, (P1, Q1, P2, Q2) = _components(p1, q1, p2, q2)
    Q1 -= P1
    Q2 -= P2
    return np.sqrt(segment_distance_sq_components(P1, Q1, P2, Q2)).reshape(shape)


def closest_points_segment_segment(p1, q1, p2, q2):
    """Closest points of segments ``[p1, q1]`` and ``[p2, q2]`` (``(..., 3)``, m).

    Returns
    -------
    c1, c2 : (..., 3) ndarray
        Closest points on segment 1 and 2 (one of possibly many pairs when parallel).
    s, t : (...) ndarray
        Their parameters: ``c1 = p1 + s (q1 - p1)``, ``c2 = p2 + t (q2 - p2)``.
    distance : (...) ndarray
        ``|c1 - c2|`` (m).
    """
    p1, q1, p2, q2 = (_vec(x, n) for x, n in ((p1, "p1"), (q1, "q1"), (p2, "p2"), (q2, "q2")))
    shape, (P1, Q1, P2, Q2) = _components(p1, q1, p2, q2)
    Q1 -= P1
    Q2 -= P2
    M = P1.shape[1]
    s, t = np.empty(M), np.empty(M)
    d2 = segment_distance_sq_components(P1, Q1, P2, Q2, s, t)
    c1 = (P1 + s * Q1).T.reshape(shape + (3,))
    c2 = (P2 + t * Q2).T.reshape(shape + (3,))
    return c1, c2, s.reshape(shape), t.reshape(shape), np.sqrt(d2).reshape(shape)


def capsule_capsule_distance(p1, q1, r1, p2, q2, r2) -> np.ndarray:
    """Signed distance between capsules (segment ``[p, q]`` swept by a ball of radius ``r``).

    Parameters
    ----------
    p1, q1, p2, q2 : (..., 3) ndarray
        Segment end points (m).
    r1, r2 : float or (...) ndarray
        Radii (m).

    Returns
    -------
    (...) ndarray
        ``|segment 1 - segment 2| - r1 - r2`` (m); negative when they overlap.
    """
    return segment_segment_distance(p1, q1, p2, q2) - np.asarray(r1) - np.asarray(r2)


# --- planes --------------------------------------------------------------------------

def capsule_plane_distance(p, q, r, normal, offset) -> np.ndarray:
    """Signed distance of capsules to the half space ``normal . x <= offset``.

    The plane is ``normal . x = offset`` (``normal`` need not be unit length); the
    solid side is the one the normal points away from (a floor has normal +z).

    Parameters
    ----------
    p, q : (..., 3) ndarray
        Segment end points (m).
    r : float or (...) ndarray
        Capsule radii (m).
    normal : (3,) or (..., 3) ndarray
    offset : float or (...) ndarray
        Plane offset (m) along the unit normal times ``|normal|``.

    Returns
    -------
    (...) ndarray
        ``min(n . p, n . q) - offset - r`` with the unit normal (m); negative below.
    """
    p, q, normal = _vec(p, "p"), _vec(q, "q"), _vec(normal, "normal")
    norm = np.linalg.norm(normal, axis=-1)
    if np.any(norm == 0):
        raise InputError("plane normal has zero length", "normal")
    n = normal / norm[..., None]
    off = np.asarray(offset, dtype=float) / norm
    dp = np.einsum("...i,...i->...", p, n)
    dq = np.einsum("...i,...i->...", q, n)
    return np.minimum(dp, dq) - off - np.asarray(r)


# --- boxes ---------------------------------------------------------------------------

def _to_box_frame(points, X_WB):
    """Points ``(..., 3)`` in world to the box frame given its pose ``(..., 4, 4)``."""
    X = np.asarray(X_WB, dtype=float)
    if X.shape[-2:] != (4, 4):
        raise InputError(f"expected box poses of shape (..., 4, 4), got shape {X.shape}", "X_WB")
    R = X[..., :3, :3]
    o = X[..., :3, 3]
    return np.einsum("...ji,...j->...i", R, points - o)     # R^T (x - o)


def _half_extents(h):
    h = np.asarray(h, dtype=float)
    if h.shape[-1:] != (3,) or np.any(h < 0) or not np.all(np.isfinite(h)):
        raise InputError(f"half extents must be 3 finite values >= 0, got {h.tolist()}",
                         "half_extents")
    return h


def point_aabb_distance(p, h) -> np.ndarray:
    """Signed distance of points ``(..., 3)`` to the box ``|x_k| <= h_k`` (m).

    Outside: Euclidean distance to the box. Inside: minus the distance to the
    nearest face.
    """
    d = np.abs(p) - h
    outside = np.sqrt(np.sum(np.maximum(d, 0.0) ** 2, axis=-1))
    inside = np.minimum(np.max(d, axis=-1), 0.0)
    return outside + inside


def point_box_distance(p, X_WB, half_extents) -> np.ndarray:
    """Signed distance of points to oriented boxes.

    Parameters
    ----------
    p : (..., 3) ndarray
        Points in the world frame W (m).
    X_WB : (..., 4, 4) ndarray
        Pose of the box centre frame B in W.
    half_extents : (3,) or (..., 3) ndarray
        Half side lengths along the box axes (m).

    Returns
    -------
    (...) ndarray
        Distance to the box surface (m), negative inside (minus the depth below the
        nearest face).
    """
    p = _vec(p, "p")
    return point_aabb_distance(_to_box_frame(p, X_WB), _half_extents(half_extents))


def _segment_meets_aabb(p, d, h):
    """``(...)`` bool: segment ``p + s d``, ``s`` in [0, 1], meets the box ``|x| <= h``.

    Slab clipping (Liang-Barsky) on each axis.
    """
    lo = np.zeros(p.shape[:-1])
    hi = np.ones(p.shape[:-1])
    ok = np.ones(p.shape[:-1], dtype=bool)
    with np.errstate(divide="ignore", invalid="ignore"):
        for k in range(3):
            pk, dk, hk = p[..., k], d[..., k], h[..., k]
            flat = np.abs(dk) <= 1e-300
            t1 = (-hk - pk) / dk
            t2 = (hk - pk) / dk
            tmin = np.where(flat, -np.inf, np.minimum(t1, t2))
            tmax = np.where(flat, np.inf, np.maximum(t1, t2))
            ok &= ~flat | (np.abs(pk) <= hk)
            lo = np.maximum(lo, tmin)
            hi = np.minimum(hi, tmax)
    return ok & (lo <= hi)


def segment_aabb_distance(p, q, h) -> np.ndarray:
    """Distance of segments ``[p, q]`` ``(..., 3)`` to the box ``|x_k| <= h_k`` (m).

    Exact: when the segment misses the box, the closest pair is an end point and
    the box, or the segment and one of the 12 box edges (a closest pair with both
    points inside the segment and a face needs the segment parallel to the face,
    and then the same distance is reached at an end point or over an edge).
    When the segment meets the box the result is minus the exact penetration depth:
    the shortest translation that separates them (:func:`segment_aabb_depth`).
    """
    p, q = np.broadcast_arrays(p, q)
    h = np.broadcast_to(h, p.shape)
    d = q - p
    meets = _segment_meets_aabb(p, d, h)
    dp = point_aabb_distance(p, h)
    dq = point_aabb_distance(q, h)
    ends = np.minimum(dp, dq)
    shape = p.shape[:-1]
    e0 = _EDGE_START * h[..., None, :]                       # (..., 12, 3)
    e1 = _EDGE_END * h[..., None, :]
    edge = segment_segment_distance(p[..., None, :], q[..., None, :], e0, e1).min(axis=-1)
    out = np.minimum(ends, edge).reshape(shape)
    if not np.any(meets):
        return out
    depth = segment_aabb_depth(np.moveaxis(p, -1, 0), np.moveaxis(q, -1, 0),
                               np.moveaxis(h, -1, 0))
    return np.where(meets.reshape(shape), -depth.reshape(shape), out)


def segment_box_distance(p, q, X_WB, half_extents) -> np.ndarray:
    """Distance of segments ``[p, q]`` (world, ``(..., 3)``) to oriented boxes.

    ``X_WB`` ``(..., 4, 4)`` box centre pose, ``half_extents`` ``(3,)`` or ``(..., 3)``
    (m). See :func:`segment_aabb_distance` for the value when they meet.
    """
    p, q = _vec(p, "p"), _vec(q, "q")
    h = _half_extents(half_extents)
    return segment_aabb_distance(_to_box_frame(p, X_WB), _to_box_frame(q, X_WB), h)


def capsule_box_distance(p, q, r, X_WB, half_extents) -> np.ndarray:
    """Signed distance of capsules ``([p, q], r)`` to oriented boxes (m).

    ``segment_box_distance(p, q, X_WB, half_extents) - r``: exact while they are
    apart; when the segment meets the box see :func:`segment_aabb_distance`.
    """
    return segment_box_distance(p, q, X_WB, half_extents) - np.asarray(r)


# --- component-major box kernels (hot path of the interference check) -----------------

def points_to_box_frame_components(x, R, o):
    """Points in world, component-major ``(3, ...)``, to a box frame: ``R^T (x - o)``.

    Parameters
    ----------
    x : (3, ...) ndarray
        Points in the world frame W (m), component first.
    R : (3, 3) or (..., 3, 3) ndarray
        Box orientation ``R_WB``; leading dimensions broadcast against ``x[0]``.
    o : (3,) or (..., 3) ndarray
        Box centre ``p_WoBo_W`` (m).

    Returns
    -------
    (3, ...) ndarray
        The points in the box frame B (m).
    """
    v = [x[j] - o[..., j] for j in range(3)]
    out = np.empty((3,) + np.broadcast_shapes(v[0].shape, R[..., 0, 0].shape))
    for i in range(3):
        np.multiply(R[..., 0, i], v[0], out=out[i])
        out[i] += R[..., 1, i] * v[1]
        out[i] += R[..., 2, i] * v[2]
    return out


def _point_aabb_block(x, h, out, tmp, inside):
    """Signed point-box distance of ``x`` ``(3, m)`` (see :func:`point_aabb_distance`)."""
    out.fill(0.0)
    for k in range(3):
        np.abs(x[k], out=tmp)
        tmp -= h[k]
        if k == 0:
            inside[...] = tmp
        else:
            np.maximum(inside, tmp, out=inside)
        np.maximum(tmp, 0.0, out=tmp)
        tmp *= tmp
        out += tmp
    np.sqrt(out, out=out)
    np.minimum(inside, 0.0, out=inside)
    out += inside
    return out


def _segment_aabb_block(p, q, h, out):
    """:func:`segment_aabb_distance_components` on one block ``(3, m)``, ``m <= BLOCK``."""
    m = out.shape[0]
    d = q - p
    # does the segment meet the box (slab clipping, as _segment_meets_aabb)
    lo, hi, ok = np.zeros(m), np.ones(m), np.ones(m, dtype=bool)
    with np.errstate(divide="ignore", invalid="ignore"):
        for k in range(3):
            pk, dk, hk = p[k], d[k], h[k]
            flat = np.abs(dk) <= 1e-300
            t1 = (-hk - pk) / dk
            t2 = (hk - pk) / dk
            ok &= ~flat | (np.abs(pk) <= hk)
            np.maximum(lo, np.where(flat, -np.inf, np.minimum(t1, t2)), out=lo)
            np.minimum(hi, np.where(flat, np.inf, np.maximum(t1, t2)), out=hi)
    meets = ok & (lo <= hi)
    tmp, inside, ends = np.empty(m), np.empty(m), np.empty(m)
    _point_aabb_block(p, h, ends, tmp, inside)
    dq = _point_aabb_block(q, h, np.empty(m), tmp, inside)
    np.minimum(ends, dq, out=ends)
    # the 12 edges: an edge along axis k is p2 + t d2 with p2 = corner (-h_k on axis k)
    # and d2 = 2 h_k e_k. The arithmetic is that of _block_sq with those d2 (products
    # with the zero components of d2 are exact zeros), so the values equal
    # segment_segment_distance against the edges bit for bit, at about half the work.
    a = _dot3(d, d, np.empty(m), tmp)
    inv_a = np.zeros(m)
    np.divide(1.0, a, out=inv_a, where=a > DEGENERATE_SQ)
    best = np.full(m, np.inf)
    r = np.empty((3, m))
    c, f, s, t, den, b, sq = (np.empty(m) for _ in range(7))
    okp = np.empty(m, dtype=bool)
    for k in range(3):
        i, j = [x for x in range(3) if x != k]
        L = 2.0 * h[k]
        e = L * L
        inv_e = 1.0 / e if e > DEGENERATE_SQ else 0.0
        np.multiply(d[k], L, out=b)
        np.multiply(a, e, out=tmp)
        np.multiply(b, b, out=den)
        np.subtract(tmp, den, out=den)
        tmp *= PARALLEL_TOL
        np.greater(den, tmp, out=okp)
        for si, sj in _SIGNS:
            np.subtract(p[i], si * h[i], out=r[i])
            np.subtract(p[j], sj * h[j], out=r[j])
            np.subtract(p[k], -h[k], out=r[k])
            _dot3(d, r, c, tmp)
            np.multiply(r[k], L, out=f)
            _closest_params(b, c, e, f, den, okp, inv_a, inv_e, s, t, tmp)
            for x in range(3):
                np.multiply(s, d[x], out=tmp)
                r[x] += tmp
            np.multiply(t, L, out=tmp)
            r[k] -= tmp
            _dot3(r, r, sq, tmp)
            np.minimum(best, sq, out=best)
    np.sqrt(best, out=best)
    np.minimum(ends, best, out=out)
    if np.any(meets):
        sel = np.flatnonzero(meets)
        out[sel] = -segment_aabb_depth(p[:, sel], q[:, sel], h)
    return out


def segment_aabb_distance_components(p, q, h) -> np.ndarray:
    """Distance of segments to the box ``|x_k| <= h_k``, component-major (the hot kernel).

    The same value as :func:`segment_aabb_distance` (exact while apart; when the
    segment meets the box, minus the exact penetration depth), on
    ``(3, M)`` arrays in blocks of :data:`BLOCK`, with the 12 box-edge distances
    written out for axis-aligned edges.

    Parameters
    ----------
    p, q : (3, M) ndarray
        Segment end points in the box frame (m), component-major.
    h : (3,) ndarray
        Half extents (m), each >= 0.

    Returns
    -------
    (M,) ndarray
        Distances (m), <= 0 when the segment meets the box.
    """
    h = np.asarray(h, dtype=float)
    M = p.shape[1]
    out = np.empty(M)
    for lo in range(0, M, BLOCK):
        sl = slice(lo, min(lo + BLOCK, M))
        _segment_aabb_block(p[:, sl], q[:, sl], h, out[sl])
    return out


def segment_aabb_depth(p, q, h) -> np.ndarray:
    """Penetration depth of segments that meet the box ``|x_k| <= h_k`` (m, >= 0).

    The shortest translation that separates the segment from the box. By the
    separating axis theorem for two convex polytopes it is the smallest overlap of
    their projections over the face normals of their Minkowski difference: the box
    axes ``e_k`` and the three ``d x e_k`` (``d`` the segment direction; a parallel
    one adds nothing). On an axis ``u`` the overlap is ``h_B(u) - min u.x`` or
    ``max u.x + h_B(u)`` over the segment, the smaller, with ``h_B(u) = sum h_k |u_k|``.
    Exact; for a segment that does not meet the box the value is meaningless.

    Parameters
    ----------
    p, q : (3, M) ndarray
        Segment end points in the box frame (m), component-major.
    h : (3,) or (3, M) ndarray
        Half extents (m).
    """
    h = np.asarray(h, dtype=float)
    p = np.asarray(p, dtype=float)
    q = np.asarray(q, dtype=float)
    d = q - p
    depth = np.full(p.shape[1:], np.inf)
    for k in range(3):
        lo, hi = np.minimum(p[k], q[k]), np.maximum(p[k], q[k])
        np.minimum(depth, np.minimum(h[k] - lo, hi + h[k]), out=depth)
    dd = np.sqrt(np.einsum("i...,i...->...", d, d))
    for k in range(3):
        # u = d x e_k (unnormalised): components (0, d_z, -d_y) for k = 0, etc.
        u = np.zeros_like(d)
        i, j = (k + 1) % 3, (k + 2) % 3
        u[i] = d[j]
        u[j] = -d[i]
        nu = np.sqrt(u[i] ** 2 + u[j] ** 2)
        ok = nu > 1e-9 * dd
        with np.errstate(divide="ignore", invalid="ignore"):
            hb = (h[i] * np.abs(u[i]) + h[j] * np.abs(u[j])) / nu
            up = np.abs(u[i] * p[i] + u[j] * p[j]) / nu
            cand = np.where(ok, hb - up, np.inf)
        np.minimum(depth, cand, out=depth)
    return np.maximum(depth, 0.0)

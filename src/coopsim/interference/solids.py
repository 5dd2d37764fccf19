"""Exact signed distances of the carried object's solids: boxes and cylinders.

Signed distance of two solids: the distance between them while apart, minus the
penetration depth (the shortest translation that separates them) while they
overlap. Every function here is exact up to rounding, or to the stated tolerance
of an iterative step; none returns a bound.

* box - plane, cylinder - plane: closed form (the lowest point of the solid).
* box - box: apart, the smallest of the 12 edge-to-box distances of each box
  against the other and the 8 corner-to-box distances (the closest features of two
  disjoint convex polytopes are one of those pairs); overlapping, the separating
  axis theorem over the 15 axes (3 + 3 face normals, 9 edge cross products), whose
  smallest overlap is the penetration depth of two polytopes.
* segment - cylinder (capsule - cylinder): the signed distance to a convex solid is
  a convex function along the segment, so its minimum over the segment is found by
  golden-section search (:data:`GOLDEN_STEPS` steps leave the parameter within
  ``0.618^64 ~ 4e-14`` of the minimiser). While that minimum is >= 0 it is the exact
  distance; a segment that enters the cylinder is handed to :func:`penetration`.
* penetration depth of a capsule or a box against a cylinder, and every distance to a
  mesh (its convex hull): ``coal`` (the maintained continuation of FCL),
  whose GJK/EPA uses the cylinder's exact support function. It is called per pair,
  so only for the few entries found overlapping (and for cylinder - box, after an
  exact capsule bound): a collision is already known there; the call only measures
  how deep. For meshes it is the exact distance itself, called only where a cheap
  bound (bounding sphere or box) leaves the result open: GJK on a convex polytope
  ends exactly in a few iterations, where a batched numpy kernel would need every
  hull triangle against every capsule (a hundred segment-triangle distances per pair,
  more than one GJK call) and EPA for the depths anyway.
"""

from __future__ import annotations

import numpy as np

from coopsim.interference.distance import (_EDGE_END, _EDGE_START, point_aabb_distance,
                                           segment_aabb_distance_components)

#: Golden-section steps of the segment - cylinder minimisation.
GOLDEN_STEPS = 64

#: GJK / EPA tolerances given to coal (m).
COAL_TOLERANCE = 1e-12

_GR = (np.sqrt(5.0) - 1.0) / 2.0
_CORNERS = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)],
                    dtype=float)


# --- planes ---------------------------------------------------------------------------

def box_plane_distance(R, o, h, floor_z):
    """Signed distance of boxes (pose ``R`` ``(N, 3, 3)``, centre ``o`` ``(N, 3)``, half
    extents ``h`` ``(3,)``) above the floor ``z = floor_z`` (m): the lowest corner's
    height, ``o_z - sum_k h_k |R_zk|``."""
    h = np.asarray(h, dtype=float)
    a = np.abs(R[:, 2, :])
    # the three products summed here, not by a matrix-vector product: BLAS would run
    # long blocks on threads of its own, which then spin on the core the pipeline's
    # other thread needs
    return o[:, 2] - ((a[:, 0] * h[0] + a[:, 1] * h[1]) + a[:, 2] * h[2]) - floor_z


def cylinder_plane_distance(R, o, radius, half_length, floor_z):
    """Signed distance of cylinders (axis = the frame's z, pose ``R``, ``o``) above the
    floor: ``o_z - H |a_z| - r sqrt(1 - a_z^2)`` with ``a = R e_z``."""
    az = np.clip(R[:, 2, 2], -1.0, 1.0)
    return o[:, 2] - half_length * np.abs(az) - radius * np.sqrt(1.0 - az * az) - floor_z


# --- box - box ------------------------------------------------------------------------

def box_box_distance(R, c, hA, hB):
    """Signed distance between box A and box B, in B's frame.

    Parameters
    ----------
    R : (N, 3, 3) ndarray
        Orientation of A in B (columns: A's axes).
    c : (N, 3) ndarray
        Centre of A in B (m).
    hA, hB : (3,) ndarray
        Half extents (m).

    Returns
    -------
    (N,) ndarray
        Distance (m) apart, minus the penetration depth overlapping.
    """
    R = np.asarray(R, dtype=float)
    c = np.asarray(c, dtype=float)
    hA, hB = np.asarray(hA, dtype=float), np.asarray(hB, dtype=float)
    N = len(c)
    # separating axis theorem: overlap of the projections on the 15 axes
    axes = [R[:, :, i] for i in range(3)] + [np.broadcast_to(np.eye(3)[k], (N, 3))
                                             for k in range(3)]
    for i in range(3):
        for k in range(3):
            axes.append(np.cross(R[:, :, i], np.eye(3)[k]))
    overlap = np.full(N, np.inf)
    for u in axes:
        n = np.linalg.norm(u, axis=1)
        ok = n > 1e-9
        un = u / np.where(ok, n, 1.0)[:, None]
        rA = np.abs(np.einsum("nij,ni->nj", R, un)) @ hA     # |u . a_i| h_i
        rB = np.abs(un) @ hB
        ov = rA + rB - np.abs(np.einsum("ni,ni->n", un, c))
        overlap = np.where(ok, np.minimum(overlap, ov), overlap)
    inside = overlap > 0.0
    # apart: edges of A against B, corners of B against A (and A's corners are on
    # A's edges), in each other's frames
    e0 = np.einsum("nij,kj->ink", R, _EDGE_START * hA) + c.T[:, :, None]   # (3, N, 12)
    e1 = np.einsum("nij,kj->ink", R, _EDGE_END * hA) + c.T[:, :, None]
    dist = segment_aabb_distance_components(e0.reshape(3, -1), e1.reshape(3, -1),
                                            hB).reshape(N, 12).min(axis=1)
    corners = np.einsum("nji,nkj->nki", R, _CORNERS * hB - c[:, None])    # R^T (x - c)
    np.minimum(dist, point_aabb_distance(corners, hA).min(axis=1), out=dist)
    return np.where(inside, -overlap, np.maximum(dist, 0.0))


# --- cylinders ------------------------------------------------------------------------

def point_cylinder_distance(x, radius, half_length):
    """Signed distance of points ``x`` ``(3, ...)`` (cylinder frame: axis z, centred) to
    the solid cylinder of ``radius`` and half length (m); negative inside."""
    rho = np.sqrt(x[0] * x[0] + x[1] * x[1]) - radius
    dz = np.abs(x[2]) - half_length
    out = np.sqrt(np.maximum(rho, 0.0) ** 2 + np.maximum(dz, 0.0) ** 2)
    return out + np.minimum(np.maximum(rho, dz), 0.0)


def _along(p, d, s, radius, half_length):
    """Signed cylinder distance of the points ``p + s d`` (components of ``(3, M)``)."""
    x = p[0] + s * d[0]
    y = p[1] + s * d[1]
    z = np.abs(p[2] + s * d[2])
    rho = np.sqrt(x * x + y * y)
    rho -= radius
    z -= half_length
    inside = np.minimum(np.maximum(rho, z), 0.0)
    np.maximum(rho, 0.0, out=rho)
    np.maximum(z, 0.0, out=z)
    rho *= rho
    z *= z
    rho += z
    np.sqrt(rho, out=rho)
    rho += inside
    return rho


def segment_cylinder_distance(p, q, radius, half_length):
    """Smallest signed point distance of segments ``[p, q]`` ``(3, M)`` (cylinder frame)
    to a solid cylinder: the exact segment - cylinder distance when >= 0 (see the
    module notes); negative when the segment enters the cylinder (then it is the
    deepest point's depth, not the penetration depth)."""
    p = np.asarray(p, dtype=float)
    q = np.asarray(q, dtype=float)
    out, rest = _segment_cylinder_closed_form(p, q, radius, half_length)
    if len(rest):
        out[rest] = _segment_cylinder_golden(p[:, rest], q[:, rest], radius, half_length)
    return out


def _segment_cylinder_closed_form(p, q, radius, half_length):
    """The segments whose distance to the cylinder is reached on a flat face or on the
    lateral surface, in closed form; ``(distances (M,), indices of the others)``.

    The cylinder is the slab ``|z| <= H`` cut by the infinite cylinder ``rho <= R``, so
    its distance is at least the larger of the distances to those two. It equals the
    slab's when the segment's point nearest the slab (an end point, by convexity)
    stands over the disc (``rho <= R``), and the infinite cylinder's when the segment's
    point nearest the axis lies within the slab: then that point is that far from the
    cylinder itself. The rest (nearest to a rim, or overlapping) are left open.
    """
    M = p.shape[1]
    out = np.full(M, np.nan)
    # flat faces: the end point of smaller |z| (the segment is off the slab)
    zp, zq = np.abs(p[2]), np.abs(q[2])
    same_side = p[2] * q[2] > 0.0
    use_p = zp <= zq
    zn = np.where(use_p, zp, zq)
    rn = np.where(use_p, np.hypot(p[0], p[1]), np.hypot(q[0], q[1]))
    face = same_side & (zn > half_length) & (rn <= radius)
    out[face] = zn[face] - half_length
    # lateral surface: the point nearest the axis
    d = q - p
    dd = d[0] * d[0] + d[1] * d[1]
    with np.errstate(divide="ignore", invalid="ignore"):
        s = np.clip(np.where(dd > 1e-24, -(p[0] * d[0] + p[1] * d[1]) / dd, 0.0), 0.0, 1.0)
    # an axis-parallel segment: every point is as near the axis; take the one of least |z|
    flat = dd <= 1e-24
    with np.errstate(divide="ignore", invalid="ignore"):
        sz = np.clip(np.where(np.abs(d[2]) > 0.0, -p[2] / d[2], 0.0), 0.0, 1.0)
    s = np.where(flat, sz, s)
    x, y, z = p[0] + s * d[0], p[1] + s * d[1], p[2] + s * d[2]
    rho = np.hypot(x, y)
    side = ~face & (np.abs(z) <= half_length) & (rho > radius)
    out[side] = rho[side] - radius
    return out, np.flatnonzero(~(face | side))


def _segment_cylinder_golden(p, q, radius, half_length):
    """The golden-section minimum of the signed distance along segments (module notes)."""
    d = q - p
    M = p.shape[1]
    a, b = np.zeros(M), np.ones(M)
    x1 = np.full(M, 1.0 - _GR)
    x2 = np.full(M, _GR)
    f1 = _along(p, d, x1, radius, half_length)
    f2 = _along(p, d, x2, radius, half_length)
    for _ in range(GOLDEN_STEPS):
        left = f1 <= f2                   # the minimum is in [a, x2]: x1 becomes the new x2
        np.copyto(b, x2, where=left)
        np.copyto(a, x1, where=~left)
        np.copyto(x2, x1, where=left)
        np.copyto(f2, f1, where=left)
        np.copyto(x1, x2, where=~left)
        np.copyto(f1, f2, where=~left)
        # the new point: a + (1 - gr)(b - a) on the left, a + gr (b - a) on the right
        nx = b - a
        nx *= np.where(left, 1.0 - _GR, _GR)
        nx += a
        fn = _along(p, d, nx, radius, half_length)
        np.copyto(x1, nx, where=left)
        np.copyto(f1, fn, where=left)
        np.copyto(x2, nx, where=~left)
        np.copyto(f2, fn, where=~left)
    ends = np.minimum(_along(p, d, np.zeros(M), radius, half_length),
                      _along(p, d, np.ones(M), radius, half_length))
    return np.minimum(np.minimum(f1, f2), ends)


# --- penetration depth through coal ---------------------------------------------------

def _coal():
    import coal                            # a core dependency; imported where needed
    return coal


def _transform(coal, X):
    """The coal transform of pose ``X`` ``(4, 4)`` (its rotation and translation as they
    are, in one constructor call)."""
    T = coal.Transform3s(X[:3, :3], X[:3, 3])
    return T


def coal_shape(kind, **size):
    """A coal collision shape: ``"capsule"`` (radius, length), ``"cylinder"`` (radius,
    length), ``"box"`` (half_extents), ``"convex"`` (vertices ``(V, 3)``, faces ``(F, 3)``)
    or ``"sphere"`` (radius). Lengths are full lengths along the shape's z axis."""
    coal = _coal()
    if kind == "capsule":
        return coal.Capsule(float(size["radius"]), float(size["length"]))
    if kind == "cylinder":
        return coal.Cylinder(float(size["radius"]), float(size["length"]))
    if kind == "box":
        return coal.Box(*(2.0 * np.asarray(size["half_extents"], dtype=float)))
    if kind == "sphere":
        return coal.Sphere(float(size["radius"]))
    if kind == "convex":
        pts = coal.StdVec_Vec3s()
        for v in np.asarray(size["vertices"], dtype=float):
            pts.append(np.ascontiguousarray(v))
        return coal.Convex.convexHull(pts, False, "")        # the convex hull (qhull)
    raise ValueError(f"unknown shape kind {kind!r}")


def transforms(coal, X):
    """``transform(e)``: the coal transform of pose ``X[e]`` of ``(E, 4, 4)`` poses, built
    once when every pose is the same array entry (a pose broadcast to the count)."""
    if X.ndim == 3 and len(X) and X.strides[0] == 0:
        T = _transform(coal, X[0])
        return lambda e: T
    return lambda e: _transform(coal, X[e])


def broadcast_poses(X_a, X_b):
    """Poses ``(E, 4, 4)`` of two shapes, one ``(4, 4)`` pose broadcast to the other's
    count."""
    X_a, X_b = np.asarray(X_a, dtype=float), np.asarray(X_b, dtype=float)
    E = max(X_a.shape[0] if X_a.ndim == 3 else 1, X_b.shape[0] if X_b.ndim == 3 else 1)
    return np.broadcast_to(X_a, (E, 4, 4)), np.broadcast_to(X_b, (E, 4, 4))


def distance_request(coal):
    """coal's request for signed distances at :data:`COAL_TOLERANCE` (GJK, then EPA for
    penetrations), as every coal call of the interference check makes it."""
    req = coal.DistanceRequest()
    req.enable_signed_distance = True
    req.gjk_tolerance = COAL_TOLERANCE
    req.epa_tolerance = COAL_TOLERANCE
    req.gjk_max_iterations = 256
    req.epa_max_iterations = 256
    return req


def signed_distance_coal(shape_a, X_a, shape_b, X_b):
    """Signed distances (m) of coal shapes at poses ``X_a``, ``X_b`` ``(E, 4, 4)`` (or one
    ``(4, 4)`` pose broadcast): one GJK / EPA call per entry."""
    coal = _coal()
    X_a, X_b = broadcast_poses(X_a, X_b)
    E = len(X_a)
    req = distance_request(coal)
    res = coal.DistanceResult()
    out = np.empty(E)
    Ta, Tb = transforms(coal, X_a), transforms(coal, X_b)
    for e in range(E):
        res.clear()
        out[e] = coal.distance(shape_a, Ta(e), shape_b, Tb(e), req, res)
    bad = epa_failures(out, shape_a, shape_b)
    if len(bad):
        deepest = deepest_overlap(shape_a, shape_b)
        for e in bad:
            d = solve_again(coal, shape_a, X_a[e], shape_b, X_b[e], req, res, deepest)
            out[e] = -deepest if d is None else d
    return out


# EPA can fail on degenerate contacts and return a non-physical depth (once seen:
# -1.8e308, with nearest points as far out): no two shapes overlap deeper than the
# smaller one's bounding diameter. Such entries are solved again with the second shape
# moved by 1 nm (what a degenerate contact needs); the callers decide what a second
# failure gives (the distances: that bound, a collision reported no shallower than it
# can be; the witness points: none).
def epa_failures(d, shape_a, shape_b) -> np.ndarray:
    """Entries of coal's signed distances ``d`` that are not a physical depth (not finite,
    or deeper than the two shapes can overlap)."""
    bad = ~np.isfinite(d)
    if np.any(d < -1.0):
        bad |= d < -deepest_overlap(shape_a, shape_b)
    return np.flatnonzero(bad)


def deepest_overlap(shape_a, shape_b) -> float:
    """The deepest two shapes can overlap: the smaller one's bounding diameter (m)."""
    return 2.0 * min(_bounding_radius(shape_a), _bounding_radius(shape_b))


def solve_again(coal, shape_a, X_a, shape_b, X_b, req, res, deepest):
    """coal's signed distance of one entry whose first solution failed, with the second
    shape moved by 1 nm; None if that fails too (``res`` holds its nearest points)."""
    X = np.array(X_b)
    X[:3, 3] += 1e-9
    res.clear()
    d = coal.distance(shape_a, _transform(coal, X_a), shape_b, _transform(coal, X), req, res)
    return d if np.isfinite(d) and d >= -deepest else None


def _bounding_radius(shape) -> float:
    """Radius of a coal shape's bounding sphere about its frame's origin (m)."""
    shape.computeLocalAABB()
    return float(shape.aabb_radius)


def segment_pose(p, q):
    """Poses ``(E, 4, 4)`` whose z axis runs along segments ``p -> q`` ``(E, 3)``, origin at
    the midpoint (a coal capsule's frame), and the segments' lengths ``(E,)``."""
    p, q = np.asarray(p, dtype=float), np.asarray(q, dtype=float)
    d = q - p
    L = np.linalg.norm(d, axis=1)
    z = np.where(L[:, None] > 1e-12, d / np.where(L > 1e-12, L, 1.0)[:, None], [0.0, 0.0, 1.0])
    helper = np.where(np.abs(z[:, :1]) < 0.9, [[1.0, 0.0, 0.0]], [[0.0, 1.0, 0.0]])
    x = np.cross(helper, z)
    x /= np.linalg.norm(x, axis=1)[:, None]
    y = np.cross(z, x)
    X = np.zeros((len(p), 4, 4))
    X[:, :3, 0], X[:, :3, 1], X[:, :3, 2] = x, y, z
    X[:, :3, 3] = 0.5 * (p + q)
    X[:, 3, 3] = 1.0
    return X, L


def capsule_cylinder_penetration(p, q, r, X_cyl, radius, length):
    """Signed distances (m) of capsules ``([p, q], r)`` ``(E, 3)`` world to cylinders at
    ``X_cyl`` ``(E, 4, 4)`` through coal (used where they overlap)."""
    return capsule_shape_distance(p, q, r, coal_shape("cylinder", radius=radius,
                                                      length=length), X_cyl)


def capsule_shape_distance(p, q, r, shape, X_shape):
    """Signed distances (m) of capsules ``([p, q], r)`` ``(E, 3)`` to a coal ``shape`` at
    ``X_shape`` ``(E, 4, 4)`` or ``(4, 4)``, one GJK / EPA call each."""
    X_cap, L = segment_pose(p, q)
    cyl = shape
    X_cyl = np.broadcast_to(np.asarray(X_shape, dtype=float), (len(L), 4, 4))
    r = np.broadcast_to(np.asarray(r, dtype=float), (len(L),))
    out = np.empty(len(L))
    # one coal capsule per distinct (radius, length) pair
    keys = np.round(np.stack([r, L], axis=1), 12)
    uniq, inv = np.unique(keys, axis=0, return_inverse=True)
    for u, (ru, Lu) in enumerate(uniq):
        sel = np.flatnonzero(inv.ravel() == u)
        shape = coal_shape("capsule", radius=ru, length=Lu)
        out[sel] = signed_distance_coal(shape, X_cap[sel], cyl, X_cyl[sel])
    return out

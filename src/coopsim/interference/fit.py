"""Capsules fitted around point sets and primitive shapes (a robot link's collision shapes).

A capsule is a segment ``p``-``q`` swept by a ball of radius ``r``. :func:`fit_capsule`
finds, for a set of balls (points are balls of radius 0), a capsule that encloses all
of them and is small: for each candidate axis direction ``u`` (the point set's three
principal axes, the three axes of its frame, and any axis the caller adds, e.g. a
cylinder's own) the balls' centres are projected onto the plane normal to ``u``; the
smallest circle around the projections gives the axis line and the radius
``r = max(rho_k + R_k)``; the segment then runs exactly as far as needed along ``u``:
a ball at axial position ``t_k`` and distance ``rho_k`` from the axis lies in the
capsule when the segment reaches ``t_k - s_k`` or ``t_k + s_k`` with
``s_k = sqrt((r - R_k)^2 - rho_k^2)``, so the ends are ``t_hi = max(t_k - s_k)`` and
``t_lo = min(t_k + s_k)`` (equal ends when ``t_lo > t_hi``: a sphere). The candidate
of least volume ``pi r^2 L + 4/3 pi r^3`` is kept.

Primitive shapes become such sets exactly enclosing them: a box its 8 corners, a
sphere one ball, a cylinder the vertices of the two rim polygons *circumscribed* about
its end circles (so the polygons' hull contains the cylinder; 180 sides, 0.015 % wider),
a mesh its vertices (the capsule, being convex, then encloses the mesh's convex hull).
A cylinder is also two balls of its radius at its end centres (``"cylinder_ends"``):
their hull is the capsule along the cylinder's own axis, so that form gives the exact
radius along that axis, while the rim polygons fit better along other axes; callers
fit both and keep the smaller capsule.
"""

from __future__ import annotations

import math

import numpy as np

#: Sides of the polygons circumscribed about a cylinder's end circles.
CYLINDER_SIDES = 180


def capsule_volume(p, q, r) -> float:
    """Volume (m^3) of the capsule ``p``-``q`` with radius ``r``."""
    L = float(np.linalg.norm(np.asarray(q, float) - np.asarray(p, float)))
    return math.pi * r * r * L + 4.0 / 3.0 * math.pi * r ** 3


def _circle2(a, b):
    cx, cy = 0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])
    return cx, cy, math.hypot(a[0] - cx, a[1] - cy)


def _circle3(a, b, c):
    ax, ay = a
    bx, by = b
    cx, cy = c
    d = 2.0 * (ax * (by - cy) + bx * (cy - ay) + cx * (ay - by))
    if abs(d) < 1e-300:                      # collinear: the widest pair
        return max((_circle2(a, b), _circle2(a, c), _circle2(b, c)), key=lambda cr: cr[2])
    ux = ((ax * ax + ay * ay) * (by - cy) + (bx * bx + by * by) * (cy - ay)
          + (cx * cx + cy * cy) * (ay - by)) / d
    uy = ((ax * ax + ay * ay) * (cx - bx) + (bx * bx + by * by) * (ax - cx)
          + (cx * cx + cy * cy) * (bx - ax)) / d
    return ux, uy, math.hypot(ax - ux, ay - uy)


def smallest_circle(P) -> tuple[np.ndarray, float]:
    """Centre and radius of the smallest circle enclosing the 2D points ``P`` ``(m, 2)``
    (Welzl's algorithm, iterative, on the points' convex hull in a fixed shuffled order)."""
    P = np.asarray(P, dtype=float)
    if len(P) == 0:
        return np.zeros(2), 0.0
    P = np.unique(np.round(P, 12), axis=0)
    if len(P) > 8:
        try:
            from scipy.spatial import ConvexHull
            P = P[ConvexHull(P).vertices]
        except Exception:                    # degenerate (collinear) set: keep all points
            pass
    P = P[np.random.default_rng(0).permutation(len(P))]
    tol = 1e-12 * (1.0 + float(np.abs(P).max()))
    pts = [(float(x), float(y)) for x, y in P]

    def out(p, c):
        return math.hypot(p[0] - c[0], p[1] - c[1]) > c[2] + tol

    c = (pts[0][0], pts[0][1], 0.0)
    for i in range(1, len(pts)):
        if not out(pts[i], c):
            continue
        c = (pts[i][0], pts[i][1], 0.0)
        for j in range(i):
            if not out(pts[j], c):
                continue
            c = _circle2(pts[i], pts[j])
            for k in range(j):
                if out(pts[k], c):
                    c = _circle3(pts[i], pts[j], pts[k])
    return np.array([c[0], c[1]]), float(c[2])


def _basis(u):
    u = u / np.linalg.norm(u)
    a = np.array([1.0, 0.0, 0.0]) if abs(u[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    e1 = np.cross(u, a)
    e1 /= np.linalg.norm(e1)
    return u, e1, np.cross(u, e1)


def _fit_along(C, R, u):
    u, e1, e2 = _basis(np.asarray(u, dtype=float))
    t = C @ u
    xy = np.stack([C @ e1, C @ e2], axis=1)
    c2, _ = smallest_circle(xy)
    rho = np.linalg.norm(xy - c2, axis=1)
    r = float(np.max(rho + R))
    s = np.sqrt(np.maximum((r - R) ** 2 - rho ** 2, 0.0))
    need_hi, need_lo = float(np.max(t - s)), float(np.min(t + s))
    if need_lo > need_hi:                    # every ball fits in one sphere of radius r
        t_lo = t_hi = 0.5 * (need_lo + need_hi)
    else:                                    # the segment must reach both
        t_lo, t_hi = need_lo, need_hi
    o = c2[0] * e1 + c2[1] * e2
    p, q = o + t_lo * u, o + t_hi * u
    # the radius is nudged so rounding never leaves a vertex outside
    return p, q, r * (1.0 + 1e-12) + 1e-15


def fit_capsule(points, radii=None, axes=()) -> tuple[np.ndarray, np.ndarray, float]:
    """A small capsule ``(p, q, r)`` enclosing balls ``(points[k], radii[k])`` (see the
    module notes).

    Parameters
    ----------
    points : (m, 3) array_like
        Ball centres (m), m >= 1.
    radii : (m,) array_like, optional
        Ball radii (default 0: points).
    axes : sequence of (3,) array_like
        Extra candidate axis directions.
    """
    C = np.asarray(points, dtype=float).reshape(-1, 3)
    if len(C) == 0:
        raise ValueError("no points to fit a capsule to")
    R = np.zeros(len(C)) if radii is None else np.asarray(radii, dtype=float).reshape(-1)
    cand = [np.eye(3)[k] for k in range(3)]
    if len(C) >= 2:
        X = C - C.mean(axis=0)
        _, _, Vt = np.linalg.svd(X, full_matrices=False)
        cand += list(Vt)
    cand += [np.asarray(a, dtype=float) for a in axes if np.linalg.norm(a) > 0]
    best = None
    for u in cand:
        p, q, r = _fit_along(C, R, u)
        vol = capsule_volume(p, q, r)
        if best is None or vol < best[0] - 1e-15:
            best = (vol, p, q, r)
    return best[1], best[2], best[3]


def primitive_balls(kind: str, X=None, *, size=None, radius=None, length=None, vertices=None):
    """Balls ``(centres (m, 3), radii (m,), axes)`` exactly enclosing one shape placed by
    ``X`` (4 x 4, default identity): ``"box"`` (full ``size``), ``"sphere"`` (``radius``),
    ``"cylinder"`` (``radius``, ``length``, axis z; its rim polygons), ``"cylinder_ends"``
    (the same cylinder as two balls at its end centres), ``"mesh"`` (``vertices``).
    ``axes`` are the shape's own axis directions to try (in the frame of ``X``)."""
    X = np.eye(4) if X is None else np.asarray(X, dtype=float)
    axes = []
    if kind == "box":
        h = 0.5 * np.asarray(size, dtype=float)
        P = np.array(np.meshgrid([-1, 1], [-1, 1], [-1, 1], indexing="ij")).reshape(3, -1).T * h
        R = np.zeros(len(P))
        axes = [X[:3, k] for k in range(3)]
    elif kind == "sphere":
        P, R = np.zeros((1, 3)), np.array([float(radius)])
    elif kind == "cylinder":
        m = CYLINDER_SIDES
        a = 2.0 * np.pi * np.arange(m) / m
        rc = float(radius) / math.cos(math.pi / m)           # circumscribed polygon
        ring = np.stack([rc * np.cos(a), rc * np.sin(a), np.zeros(m)], axis=1)
        h = 0.5 * float(length)
        P = np.concatenate([ring + [0, 0, -h], ring + [0, 0, h]])
        R = np.zeros(len(P))
        axes = [X[:3, 2]]
    elif kind == "cylinder_ends":
        h = 0.5 * float(length)
        P = np.array([[0.0, 0.0, -h], [0.0, 0.0, h]])
        R = np.full(2, float(radius))
        axes = [X[:3, 2]]
    elif kind == "mesh":
        P = np.asarray(vertices, dtype=float).reshape(-1, 3)
        if len(P) > 64:
            try:
                from scipy.spatial import ConvexHull
                P = P[ConvexHull(P).vertices]
            except Exception:                # flat or degenerate: keep the vertices
                pass
        R = np.zeros(len(P))
    else:
        raise ValueError(f"unknown shape {kind!r}")
    return P @ X[:3, :3].T + X[:3, 3], R, axes

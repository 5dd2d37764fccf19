"""Capsules fitted around shapes enclose them and are not much bigger than the smallest
capsule one can write down by hand for each shape."""

import math

import numpy as np
import pytest

from coopsim.interference.fit import (capsule_volume, fit_capsule, primitive_balls,
                                      smallest_circle)
from coopsim.robots.chain import transform


def _seg_dist(x, p, q):
    d = q - p
    L2 = float(d @ d)
    t = np.zeros(len(x)) if L2 == 0 else np.clip((x - p) @ d / L2, 0.0, 1.0)
    return np.linalg.norm(x - (p + t[:, None] * d), axis=1)


def _surface_samples(kind, X, rng, **kw):
    """Points on the exact surface of a shape (independent of the fitting's sampling)."""
    n = 4000
    if kind == "box":
        h = 0.5 * np.asarray(kw["size"])
        P = rng.uniform(-1, 1, (n, 3)) * h
        ax = rng.integers(0, 3, n)
        P[np.arange(n), ax] = np.sign(rng.uniform(-1, 1, n)) * h[ax]
    elif kind == "sphere":
        v = rng.normal(size=(n, 3))
        P = kw["radius"] * v / np.linalg.norm(v, axis=1, keepdims=True)
    elif kind == "cylinder":
        a = rng.uniform(0, 2 * np.pi, n)
        z = rng.uniform(-0.5, 0.5, n) * kw["length"]
        z[: n // 4] = np.sign(z[: n // 4]) * kw["length"] / 2    # rims
        P = np.stack([kw["radius"] * np.cos(a), kw["radius"] * np.sin(a), z], axis=1)
    return P @ X[:3, :3].T + X[:3, 3]


POSES = [np.eye(4), transform([0.1, -0.2, 0.3], [0.4, -1.1, 2.0]),
         transform([0, 0, 0.05], [np.pi / 2, 0, 0])]


@pytest.mark.parametrize("X", POSES)
@pytest.mark.parametrize("kind,kw,ref", [
    # reference: the capsule along the obvious axis, written by hand
    ("cylinder", {"radius": 0.05, "length": 0.4},
     math.pi * 0.05 ** 2 * 0.4 + 4 / 3 * math.pi * 0.05 ** 3),
    ("sphere", {"radius": 0.07}, 4 / 3 * math.pi * 0.07 ** 3),
    # box 0.1 x 0.06 x 0.5 along z: radius the half diagonal of the 0.1 x 0.06 section,
    # the corners on the rims: the segment is the box's length
    ("box", {"size": [0.1, 0.06, 0.5]},
     math.pi * (0.5 * math.hypot(0.1, 0.06)) ** 2 * 0.5
     + 4 / 3 * math.pi * (0.5 * math.hypot(0.1, 0.06)) ** 3),
])
def test_fitted_capsule_encloses_primitive_and_is_tight(kind, kw, ref, X):
    rng = np.random.default_rng(3)
    C, R, axes = primitive_balls(kind, X, **kw)
    p, q, r = fit_capsule(C, R, axes)
    S = _surface_samples(kind, X, rng, **kw)
    assert _seg_dist(S, p, q).max() <= r + 1e-12
    vol = capsule_volume(p, q, r)
    # the circumscribed 180-gon of a cylinder is 0.015 % wider
    assert vol <= 1.001 * ref, (vol, ref)


def test_fitted_capsule_of_a_mesh_encloses_every_vertex():
    trimesh = pytest.importorskip("trimesh")
    rng = np.random.default_rng(5)
    m = trimesh.creation.cylinder(radius=0.04, height=0.3, sections=64)
    X = transform([0.2, 0.0, -0.1], [0.3, 0.2, -0.7])
    V = m.vertices @ X[:3, :3].T + X[:3, 3]
    C, R, axes = primitive_balls("mesh", vertices=V)
    p, q, r = fit_capsule(C, R, axes)
    assert _seg_dist(V, p, q).max() <= r + 1e-12
    S = trimesh.sample.sample_surface(m, 3000, seed=1)[0] @ X[:3, :3].T + X[:3, 3]
    assert _seg_dist(S, p, q).max() <= r + 1e-12
    ref = math.pi * 0.04 ** 2 * 0.3 + 4 / 3 * math.pi * 0.04 ** 3
    assert capsule_volume(p, q, r) <= 1.02 * ref
    # its axis follows the cylinder's (the principal axis of the vertices)
    u = (q - p) / np.linalg.norm(q - p)
    assert abs(u @ X[:3, 2]) > 1 - 1e-6
    # an irregular blob: every vertex enclosed
    pts = rng.normal(size=(300, 3)) * [0.3, 0.05, 0.08]
    p, q, r = fit_capsule(pts)
    assert _seg_dist(pts, p, q).max() <= r + 1e-12


def test_smallest_circle_matches_brute_force():
    rng = np.random.default_rng(9)
    for _ in range(20):
        P = rng.normal(size=(int(rng.integers(1, 40)), 2))
        c, r = smallest_circle(P)
        assert np.linalg.norm(P - c, axis=1).max() <= r + 1e-9
        # no circle through 2 or 3 of the points that encloses all is smaller
        best = np.inf
        n = len(P)
        for i in range(n):
            for j in range(i, n):
                cc = 0.5 * (P[i] + P[j])
                rr = np.linalg.norm(P[i] - cc)
                if np.linalg.norm(P - cc, axis=1).max() <= rr + 1e-9:
                    best = min(best, rr)
        for i in range(min(n, 12)):
            for j in range(i + 1, min(n, 12)):
                for k in range(j + 1, min(n, 12)):
                    A = np.array([P[j] - P[i], P[k] - P[i]]) * 2
                    if abs(np.linalg.det(A)) < 1e-12:
                        continue
                    b = np.array([P[j] @ P[j] - P[i] @ P[i], P[k] @ P[k] - P[i] @ P[i]])
                    cc = np.linalg.solve(A, b)
                    rr = np.linalg.norm(P[i] - cc)
                    if np.linalg.norm(P - cc, axis=1).max() <= rr + 1e-9:
                        best = min(best, rr)
        if n <= 12:
            assert r <= best + 1e-9

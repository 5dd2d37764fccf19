"""Decimation of the viewer's URDF meshes: quadric error decimation when
fast-simplification is installed and reaches the count, vertex clustering otherwise;
never more triangles than asked for."""

from __future__ import annotations

import sys

import numpy as np
import pytest

trimesh = pytest.importorskip("trimesh")

from coopsim.fileio.urdf_geometry import (decimate, decimate_clustering,  # noqa: E402
                                          decimate_quadric)

R = 0.1


def sphere():
    m = trimesh.creation.icosphere(subdivisions=5, radius=R)       # 20,480 triangles
    return np.asarray(m.vertices), np.asarray(m.faces)


def radial_error(W, G):
    """Largest distance of the decimated surface from the sphere (points spread over
    it by area, and its vertices)."""
    m = trimesh.Trimesh(W, G, process=False)
    P = np.concatenate([m.sample(5000, seed=3), W])
    return float(np.abs(np.linalg.norm(P, axis=1) - R).max())


@pytest.mark.parametrize("k", [5000, 2048, 300])
def test_never_more_triangles_than_asked(k):
    V, F = sphere()
    W, G = decimate(V, F, k)
    assert 0.9 * k <= len(G) <= k
    assert G.min() >= 0 and G.max() < len(W)


def test_quadric_decimation_keeps_a_sphere_closer_than_clustering():
    pytest.importorskip("fast_simplification")
    V, F = sphere()
    assert decimate_quadric(V, F, 2048) is not None
    q = radial_error(*decimate(V, F, 2048))
    c = radial_error(*decimate_clustering(V, F, 2048))
    # the chords of 2,048 faces alone sag about 1 mm; both stay near it, quadric closer
    assert q < 0.6 * c and q < 2e-3, (q, c)


def test_without_the_package_it_is_vertex_clustering(monkeypatch):
    monkeypatch.setitem(sys.modules, "fast_simplification", None)     # import fails
    V, F = sphere()
    assert decimate_quadric(V, F, 2048) is None
    W, G = decimate(V, F, 2048)
    W2, G2 = decimate_clustering(V, F, 2048)
    np.testing.assert_array_equal(G, G2)
    np.testing.assert_array_equal(W, W2)


def test_a_small_mesh_is_returned_as_it_is():
    V, F = sphere()
    W, G = decimate(V, F, len(F))
    assert W is not None and len(G) == len(F)
    np.testing.assert_array_equal(G, F)

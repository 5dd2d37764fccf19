"""Exact signed distances of boxes, capsules and cylinders against coal (GJK / EPA, an
independent implementation) and dense point sampling, over random scenes."""

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from coopsim.interference.distance import segment_aabb_depth, segment_aabb_distance
from coopsim.interference.solids import (box_box_distance, box_plane_distance,
                                         capsule_cylinder_penetration, coal_shape,
                                         cylinder_plane_distance, point_cylinder_distance,
                                         segment_cylinder_distance, segment_pose,
                                         signed_distance_coal)

coal = pytest.importorskip("coal")
AGREE = 1e-9          # m: exact kernels against coal run at a 1e-12 tolerance


def _poses(R, c):
    X = np.tile(np.eye(4), (len(c), 1, 1))
    X[:, :3, :3], X[:, :3, 3] = R, c
    return X


def test_box_box_against_coal_apart_and_overlapping():
    rng = np.random.default_rng(1)
    N = 400
    R = Rotation.random(N, random_state=2).as_matrix()
    c = rng.uniform(-0.4, 0.4, (N, 3))
    hA, hB = np.array([0.1, 0.05, 0.2]), np.array([0.15, 0.1, 0.08])
    d = box_box_distance(R, c, hA, hB)
    ref = signed_distance_coal(coal_shape("box", half_extents=hA), _poses(R, c),
                               coal_shape("box", half_extents=hB), np.eye(4))
    assert 50 < np.sum(d < 0) < 350                       # both kinds are there
    np.testing.assert_allclose(d, ref, rtol=0, atol=AGREE)


def test_box_box_face_to_face_and_edge_to_edge_by_hand():
    h = np.array([0.5, 0.5, 0.5])
    # unit cubes 1.5 apart centre to centre along x: 0.5 gap
    assert box_box_distance(np.eye(3)[None], np.array([[1.5, 0, 0]]), h, h)[0] == \
        pytest.approx(0.5)
    # overlapping by 0.2 along x, less than along the other axes
    assert box_box_distance(np.eye(3)[None], np.array([[0.8, 0.1, 0]]), h, h)[0] == \
        pytest.approx(-0.2)
    # A turned 45 degrees about z and z-shifted by 45 degrees about x: edge to edge
    Rz = Rotation.from_euler("z", 45, degrees=True).as_matrix()
    # A's vertical edge at x = c - 0.5 sqrt2 faces B's face x = 0.5
    d = box_box_distance(Rz[None], np.array([[2.0, 0, 0]]), h, h)[0]
    assert d == pytest.approx(2.0 - 0.5 * np.sqrt(2) - 0.5)


def test_capsule_box_depth_against_coal():
    rng = np.random.default_rng(3)
    N = 300
    h = np.array([0.15, 0.1, 0.08])
    p = rng.uniform(-0.3, 0.3, (N, 3))
    q = rng.uniform(-0.3, 0.3, (N, 3))
    r = 0.02
    d = segment_aabb_distance(p, q, h) - r
    X, L = segment_pose(p, q)
    ref = np.array([signed_distance_coal(coal_shape("capsule", radius=r, length=L[k]),
                                         X[k:k + 1], coal_shape("box", half_extents=h),
                                         np.eye(4))[0] for k in range(N)])
    assert 50 < np.sum(d < 0) < 250
    np.testing.assert_allclose(d, ref, rtol=0, atol=AGREE)


def test_segment_box_depth_is_the_smallest_way_out():
    # no direction of a dense set separates the segment from the box with a shorter move
    # than the depth (that it is reached is the coal comparison above)
    rng = np.random.default_rng(4)
    h = np.array([0.2, 0.1, 0.05])
    dirs = rng.normal(size=(4000, 3))
    dirs /= np.linalg.norm(dirs, axis=1)[:, None]
    for _ in range(20):
        p = rng.uniform(-0.15, 0.15, 3)
        q = p + rng.normal(size=3) * 0.2
        if segment_aabb_distance(p, q, h) >= 0:
            continue
        depth = segment_aabb_depth(p[:, None], q[:, None], h)[0]
        # the segment's support against the box's: separation needed along each u
        need = (np.abs(dirs) @ h - np.minimum(dirs @ p, dirs @ q))
        assert 0 < depth <= need.min() + 1e-12        # never more than a sampled way out


def test_capsule_cylinder_against_coal():
    rng = np.random.default_rng(5)
    N = 300
    radius, length, r = 0.12, 0.3, 0.02
    p = rng.uniform(-0.5, 0.5, (N, 3))
    q = rng.uniform(-0.5, 0.5, (N, 3))
    d = segment_cylinder_distance(p.T, q.T, radius, length / 2) - r
    apart = d >= 0
    d[~apart] = capsule_cylinder_penetration(p[~apart], q[~apart], r,
                                             np.tile(np.eye(4), (np.sum(~apart), 1, 1)),
                                             radius, length)
    X, L = segment_pose(p, q)
    ref = np.array([signed_distance_coal(coal_shape("capsule", radius=r, length=L[k]),
                                         X[k:k + 1], coal_shape("cylinder", radius=radius,
                                                                length=length),
                                         np.eye(4))[0] for k in range(N)])
    assert 30 < np.sum(~apart) < 270
    # apart: the golden-section minimum is exact and independent of coal
    np.testing.assert_allclose(d[apart], ref[apart], rtol=0, atol=AGREE)
    np.testing.assert_allclose(d[~apart], ref[~apart], rtol=0, atol=AGREE)


def test_segment_cylinder_has_no_false_negative_against_point_sampling():
    rng = np.random.default_rng(6)
    radius, half = 0.1, 0.05
    s = np.linspace(0.0, 1.0, 2001)[:, None]
    for _ in range(60):
        p = rng.uniform(-0.3, 0.3, 3)
        q = rng.uniform(-0.3, 0.3, 3)
        pts = p + s * (q - p)
        dense = point_cylinder_distance(pts.T, radius, half).min()
        d = segment_cylinder_distance(p[:, None], q[:, None], radius, half)[0]
        assert d <= dense + 1e-12                       # never farther than a sample
        assert dense - d <= np.linalg.norm(q - p) / 2000  # and as close as the spacing


def test_point_cylinder_hand_computed():
    x = np.array([[0.0, 0.3, 0.0, 0.13, 0.05], [0, 0, 0, 0, 0], [0.0, 0.0, 0.2, 0.14, 0.0]])
    d = point_cylinder_distance(x, 0.1, 0.1)
    np.testing.assert_allclose(d, [-0.1, 0.2, 0.1, 0.05, -0.05], atol=1e-15)


def test_planes_against_coal_halfspace_and_hand_values():
    rng = np.random.default_rng(7)
    N = 200
    R = Rotation.random(N, random_state=8).as_matrix()
    o = rng.uniform(-0.2, 0.4, (N, 3))
    h = np.array([0.1, 0.2, 0.05])
    floor = coal.Halfspace(np.array([0.0, 0.0, 1.0]), 0.02)
    ref = signed_distance_coal(coal_shape("box", half_extents=h), _poses(R, o), floor,
                               np.eye(4))
    np.testing.assert_allclose(box_plane_distance(R, o, h, 0.02), ref, rtol=0, atol=AGREE)
    ref = signed_distance_coal(coal_shape("cylinder", radius=0.1, length=0.3), _poses(R, o),
                               floor, np.eye(4))
    np.testing.assert_allclose(cylinder_plane_distance(R, o, 0.1, 0.15, 0.02), ref, rtol=0,
                               atol=AGREE)

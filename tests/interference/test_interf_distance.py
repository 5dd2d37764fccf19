"""Distance kernels against analytic cases, brute-force sampling and a QP solver."""

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from coopsim.errors import InputError
from coopsim.interference.distance import (PARALLEL_TOL, capsule_box_distance, capsule_capsule_distance,
                                           capsule_plane_distance,
                                           closest_points_segment_segment, point_box_distance,
                                           points_to_box_frame_components,
                                           segment_aabb_distance,
                                           segment_aabb_distance_components,
                                           segment_box_distance, segment_segment_distance)

SQ2 = np.sqrt(2.0)

# (p1, q1, p2, q2, distance) worked out by hand
ANALYTIC = [
    # parallel, overlapping in projection: the perpendicular gap
    ([0, 0, 0], [1, 0, 0], [0.5, 1, 0], [2, 1, 0], 1.0),
    # anti-parallel, overlapping
    ([0, 0, 0], [1, 0, 0], [2, 0, 3], [0.5, 0, 3], 3.0),
    # collinear, apart: end to end
    ([0, 0, 0], [1, 0, 0], [3, 0, 0], [4, 0, 0], 2.0),
    # parallel, not overlapping in projection: end to end diagonal
    ([0, 0, 0], [1, 0, 0], [2, 1, 0], [3, 1, 0], SQ2),
    # crossing
    ([-1, 0, 0], [1, 0, 0], [0, -1, 0], [0, 1, 0], 0.0),
    # skew, closest points inside both
    ([-1, 0, 0], [1, 0, 0], [0, -1, 1], [0, 1, 1], 1.0),
    # skew, clamped at the end of segment 1: (1,0,0) to (2,0,1)
    ([-1, 0, 0], [1, 0, 0], [2, -1, 1], [2, 1, 1], SQ2),
    # touching at an end point, and T-junction
    ([0, 0, 0], [1, 0, 0], [1, 0, 0], [1, 1, 0], 0.0),
    ([0, 0, 0], [2, 0, 0], [1, 0, 0], [1, 1, 0], 0.0),
    # degenerate: point-point, point-segment inside and beyond the end, both orders
    ([1, 2, 3], [1, 2, 3], [1, 2, 5], [1, 2, 5], 2.0),
    ([0.5, 1, 0], [0.5, 1, 0], [0, 0, 0], [1, 0, 0], 1.0),
    ([0, 0, 0], [1, 0, 0], [0.5, 1, 0], [0.5, 1, 0], 1.0),
    ([2, 1, 0], [2, 1, 0], [0, 0, 0], [1, 0, 0], SQ2),
    ([0, 0, 0], [1, 0, 0], [2, 1, 0], [2, 1, 0], SQ2),
    # a point on the segment
    ([0.3, 0, 0], [0.3, 0, 0], [0, 0, 0], [1, 0, 0], 0.0),
]


@pytest.mark.parametrize("p1,q1,p2,q2,expected", ANALYTIC)
def test_segment_segment_analytic(p1, q1, p2, q2, expected):
    d = segment_segment_distance(p1, q1, p2, q2)
    assert d.shape == ()
    assert d == pytest.approx(expected, abs=1e-12)
    # symmetric in the two segments and in the direction of each
    assert segment_segment_distance(p2, q2, p1, q1) == pytest.approx(expected, abs=1e-12)
    assert segment_segment_distance(q1, p1, q2, p2) == pytest.approx(expected, abs=1e-12)


def test_closest_points_skew():
    c1, c2, s, t, d = closest_points_segment_segment([-1, 0, 0], [1, 0, 0], [0, -1, 1],
                                                     [0, 1, 1])
    np.testing.assert_allclose(c1, [0, 0, 0], atol=1e-12)
    np.testing.assert_allclose(c2, [0, 0, 1], atol=1e-12)
    assert (s, t, d) == pytest.approx((0.5, 0.5, 1.0))


def _random_segments(rng, M, scale=1.0):
    p1, q1, p2, q2 = (rng.normal(size=(M, 3)) * scale for _ in range(4))
    # some nearly parallel, some exactly parallel, some zero length
    k = M // 5
    q2[:k] = p2[:k] + (q1[:k] - p1[:k]) * rng.uniform(-2, 2, size=(k, 1))
    q2[k:2 * k] = p2[k:2 * k] + (q1[k:2 * k] - p1[k:2 * k]) + 1e-9 * rng.normal(size=(k, 3))
    q1[2 * k:2 * k + 3] = p1[2 * k:2 * k + 3]
    return p1, q1, p2, q2


def _point_segment(x, p, u):
    uu = u @ u
    s = 0.0 if uu == 0 else np.clip((x - p) @ u / uu, 0.0, 1.0)
    return np.linalg.norm(p + s * u - x)


def _square_minimum(p1, u, p2, v):
    candidates = [_point_segment(p1, p2, v), _point_segment(p1 + u, p2, v),
                  _point_segment(p2, p1, u), _point_segment(p2 + v, p1, u)]
    G = np.array([[u @ u, -(u @ v)], [-(u @ v), v @ v]])
    if abs(np.linalg.det(G)) > 1e-9 * (u @ u) * (v @ v):
        s, t = np.linalg.solve(G, [-(u @ (p1 - p2)), v @ (p1 - p2)])
        if 0 <= s <= 1 and 0 <= t <= 1:
            candidates.append(np.linalg.norm(p1 + s * u - p2 - t * v))
    return min(candidates)


def test_segment_segment_brute_force_and_exact_minimum():
    rng = np.random.default_rng(1)
    p1, q1, p2, q2 = _random_segments(rng, 60)
    d = segment_segment_distance(p1, q1, p2, q2)
    n = 401
    s = np.linspace(0.0, 1.0, n)
    for k in range(len(d)):
        a = p1[k] + s[:, None] * (q1[k] - p1[k])
        b = p2[k] + s[:, None] * (q2[k] - p2[k])
        brute = np.min(np.linalg.norm(a[:, None] - b[None], axis=-1))
        u, v = q1[k] - p1[k], q2[k] - p2[k]
        lengths = np.linalg.norm(u) + np.linalg.norm(v)
        step = lengths / (n - 1)
        # documented accuracy: exact, except nearly parallel pairs (sin^2 of the angle
        # below PARALLEL_TOL) may exceed the distance by sqrt(PARALLEL_TOL) (L1 + L2)
        sin2 = np.linalg.norm(np.cross(u, v)) ** 2 / max((u @ u) * (v @ v), 1e-300)
        tol = 1e-12 + (np.sqrt(PARALLEL_TOL) * lengths if sin2 < PARALLEL_TOL else 0.0)
        assert d[k] <= brute + tol
        assert brute - d[k] <= step / 2 + 1e-12

        # independent exact value: the convex quadratic |r + s u - t v|^2 on the unit
        # square has its minimum at the interior stationary point or on an edge, and
        # on an edge it is an end point's distance to the other segment
        assert d[k] == pytest.approx(_square_minimum(p1[k], u, p2[k], v), abs=tol + 1e-11)


def test_batch_matches_single_evaluations_and_broadcasts():
    rng = np.random.default_rng(2)
    p1, q1, p2, q2 = _random_segments(rng, 20000)      # more than one kernel block
    d = segment_segment_distance(p1, q1, p2, q2)
    single = [float(segment_segment_distance(*(x[k] for x in (p1, q1, p2, q2))))
              for k in range(0, 20000, 997)]
    np.testing.assert_allclose(d[::997], single, rtol=0, atol=1e-15)
    # one segment against many
    d2 = segment_segment_distance(p1[:1], q1[:1], p2.reshape(100, 200, 3),
                                  q2.reshape(100, 200, 3))
    assert d2.shape == (100, 200)
    ref = segment_segment_distance(np.repeat(p1[:1], 20000, 0), np.repeat(q1[:1], 20000, 0),
                                   p2, q2)
    np.testing.assert_array_equal(d2.ravel(), ref)


def test_closest_points_lie_on_segments_and_give_distance():
    rng = np.random.default_rng(3)
    p1, q1, p2, q2 = _random_segments(rng, 500)
    c1, c2, s, t, d = closest_points_segment_segment(p1, q1, p2, q2)
    assert np.all((s >= 0) & (s <= 1) & (t >= 0) & (t <= 1))
    np.testing.assert_allclose(c1, p1 + s[:, None] * (q1 - p1), atol=1e-12)
    np.testing.assert_allclose(np.linalg.norm(c1 - c2, axis=-1), d, atol=1e-12)


def test_capsule_capsule_is_segment_distance_minus_radii():
    d = capsule_capsule_distance([-1, 0, 0], [1, 0, 0], 0.3, [0, -1, 1], [0, 1, 1], 0.2)
    assert d == pytest.approx(0.5)
    d = capsule_capsule_distance([-1, 0, 0], [1, 0, 0], 0.6, [0, -1, 1], [0, 1, 1], 0.6)
    assert d == pytest.approx(-0.2)


def test_bad_point_shape_names_the_argument():
    with pytest.raises(InputError, match=r"q2: expected points of shape \(\.\.\., 3\)"):
        segment_segment_distance([0, 0, 0], [1, 0, 0], [0, 0, 0], [1, 0])


# --- planes ----------------------------------------------------------------------------

def test_capsule_plane_analytic_and_brute_force():
    # floor z = 0.1, capsule from z = 0.5 to z = 0.3, radius 0.05 -> 0.15
    assert capsule_plane_distance([0, 0, 0.5], [1, 2, 0.3], 0.05, [0, 0, 1], 0.1) == \
        pytest.approx(0.15)
    # a tilted plane x + y = 1 written with a non-unit normal: 2x + 2y = 2
    assert capsule_plane_distance([3, 0, 0], [3, 3, 0], 0.0, [2, 2, 0], 2.0) == \
        pytest.approx(2 / SQ2)
    rng = np.random.default_rng(4)
    p, q = rng.normal(size=(50, 3)), rng.normal(size=(50, 3))
    r = rng.uniform(0, 0.2, 50)
    n = rng.normal(size=3)
    off = 0.3
    d = capsule_plane_distance(p, q, r, n, off)
    s = np.linspace(0, 1, 1001)
    pts = p[:, None] + s[None, :, None] * (q - p)[:, None]
    brute = (pts @ (n / np.linalg.norm(n))).min(axis=1) - off / np.linalg.norm(n) - r
    np.testing.assert_allclose(d, brute, atol=1e-12)   # linear: the minimum is at an end


def test_plane_zero_normal_is_rejected():
    with pytest.raises(InputError, match="normal: plane normal has zero length"):
        capsule_plane_distance([0, 0, 0], [1, 0, 0], 0.1, [0, 0, 0], 0.0)


# --- boxes -----------------------------------------------------------------------------

H = np.array([1.0, 2.0, 3.0])


def _pose(R, p):
    X = np.eye(4)
    X[:3, :3] = R
    X[:3, 3] = p
    return X


BOX_CASES = [
    # parallel above the top face, inside its outline
    ([-0.5, 0, 4], [0.5, 0, 4], 1.0),
    # along y, beside the edge x = 1, z = 3
    ([2, -5, 4], [2, 5, 4], SQ2),
    # towards a corner, ending short of it: (2, 3, 4) to the corner (1, 2, 3)
    ([3, 4, 5], [2, 3, 4], np.sqrt(3.0)),
    # crossing the box along z through its centre: the shortest way out is 1 along x
    # (penetration depth 1, the half extent across the segment)
    ([0, 0, -10], [0, 0, 10], -1.0),
    # crossing it diagonally in the plane z = 0 through (0.5, 0, 0): out along the
    # normal of the plane spanned by the segment and z, (1, 1, 0) / sqrt 2: the box
    # reaches (1 + 2) / sqrt 2 that way, the segment lies at 0.5 / sqrt 2
    ([-4.5, -5, 0], [5.5, 5, 0], -2.5 / SQ2),
    # the line x + y = 3 touches the vertical edge x = 1, y = 2
    ([2, 1, 0], [0, 3, 0], 0.0),
    # end point inside, 0.5 below the top face (depth 0.5 from the nearest face)
    ([0.5, 0, 2.5], [0.5, 0, 8], -0.5),
]


@pytest.mark.parametrize("p,q,expected", BOX_CASES)
def test_segment_box_analytic(p, q, expected):
    assert segment_box_distance(p, q, np.eye(4), H) == pytest.approx(expected, abs=1e-12)


def test_segment_passing_an_edge_diagonally():
    # the line x + y = 3.5 at z = 0 passes the vertical edge (1, 2) at distance 0.5/sqrt(2)
    d = segment_box_distance([3.5, 0, 0], [0, 3.5, 0], np.eye(4), H)
    assert d == pytest.approx(0.5 / SQ2, abs=1e-12)


def test_point_box_inside_outside():
    d = point_box_distance(np.array([[0, 0, 0], [0.5, 0, 0], [3, 0, 0], [2, 3, 4]]),
                           np.eye(4), H)
    np.testing.assert_allclose(d, [-1.0, -0.5, 2.0, np.sqrt(3.0)], atol=1e-12)


def _brute_segment_aabb(p, q, h, n=20001):
    s = np.linspace(0, 1, n)
    pts = p + s[:, None] * (q - p)
    return np.min(np.linalg.norm(pts - np.clip(pts, -h, h), axis=-1))


def test_segment_box_brute_force_random_poses():
    rng = np.random.default_rng(5)
    R = Rotation.random(40, random_state=6).as_matrix()
    o = rng.normal(size=(40, 3))
    X = np.array([_pose(Ri, oi) for Ri, oi in zip(R, o)])
    p_B = rng.normal(size=(40, 3)) * 3
    q_B = p_B + rng.normal(size=(40, 3)) * 2
    # the same segments in the world frame
    p_W = np.einsum("nij,nj->ni", R, p_B) + o
    q_W = np.einsum("nij,nj->ni", R, q_B) + o
    d = segment_box_distance(p_W, q_W, X, H)
    for k in range(40):
        brute = _brute_segment_aabb(p_B[k], q_B[k], H)
        step = np.linalg.norm(q_B[k] - p_B[k]) / 20000
        if brute > step:                      # apart: exact distance
            assert d[k] <= brute + 1e-12
            assert brute - d[k] <= step / 2 + 1e-12
        else:                                 # meets: zero or minus an end point depth
            assert d[k] <= 1e-12


def test_capsule_box_subtracts_radius_and_broadcasts_poses():
    X = np.broadcast_to(_pose(np.eye(3), [10, 0, 0]), (5, 2, 4, 4))
    p = np.broadcast_to(np.array([10.0, 0, 5]), (5, 2, 3))
    d = capsule_box_distance(p, p + [1, 0, 0], 0.25, X, H)
    assert d.shape == (5, 2)
    np.testing.assert_allclose(d, 2.0 - 0.25)


def test_box_bad_half_extents():
    with pytest.raises(InputError, match="half_extents: half extents must be 3 finite values"):
        segment_box_distance([0, 0, 0], [1, 0, 0], np.eye(4), [1, -1, 1])


# --- component-major box kernels ---------------------------------------------------------

def test_component_box_kernel_equals_the_tested_segment_box_distance():
    rng = np.random.default_rng(11)
    M = 3000
    h = np.array([0.3, 0.05, 0.2])
    p = rng.uniform(-0.8, 0.8, size=(M, 3))
    q = p + rng.normal(size=(M, 3)) * rng.uniform(0.0, 0.6, size=(M, 1))
    q[:50] = p[:50]                                  # points
    q[50:100, 1:] = p[50:100, 1:]                    # parallel to the box's x edges
    p[100:150] = q[100:150] * 0.1                    # one end inside the box
    q[150:200] = rng.uniform(-1, 1, size=(50, 3)) * h   # wholly inside
    p[150:200] = rng.uniform(-1, 1, size=(50, 3)) * h
    ref = segment_aabb_distance(p, q, h)
    got = segment_aabb_distance_components(np.ascontiguousarray(p.T), np.ascontiguousarray(q.T),
                                           h)
    assert got.shape == (M,)
    np.testing.assert_allclose(got, ref, rtol=0, atol=1e-15)
    assert np.any(got < 0) and np.any(got > 0.1)
    # flat box (a plate of zero thickness): still the same distance
    h0 = np.array([0.3, 0.2, 0.0])
    np.testing.assert_allclose(
        segment_aabb_distance_components(np.ascontiguousarray(p.T), np.ascontiguousarray(q.T),
                                         h0), segment_aabb_distance(p, q, h0), rtol=0,
        atol=1e-15)


def test_component_box_kernel_hand_computed():
    # unit cube half extents 1; segment parallel to the z edge at x = y = 2: distance sqrt(2)
    p = np.array([[2.0], [2.0], [-0.5]])
    q = np.array([[2.0], [2.0], [0.5]])
    assert segment_aabb_distance_components(p, q, np.ones(3))[0] == pytest.approx(SQ2)
    # passing the x = 1, z = 1 edge diagonally (line x + z = 3.5 in y = 0): closest to the
    # edge at (1.75, 0, 1.75), distance 1.5 / sqrt(2)
    p = np.array([[2.5], [0.0], [1.0]])
    q = np.array([[1.0], [0.0], [2.5]])
    assert segment_aabb_distance_components(p, q, np.ones(3))[0] == pytest.approx(1.5 / SQ2)


def test_points_to_box_frame_components_is_the_inverse_pose():
    rng = np.random.default_rng(12)
    rot = Rotation.random(40, random_state=13)
    o = rng.normal(size=(40, 3))
    x = rng.normal(size=(40, 5, 3))
    got = points_to_box_frame_components(np.moveaxis(x, -1, 0), rot.as_matrix()[:, None],
                                         o[:, None])
    ref = np.stack([rot[k].inv().apply(x[k] - o[k]) for k in range(40)])
    np.testing.assert_allclose(np.moveaxis(got, 0, -1), ref, atol=1e-14)
    # one pose for all points
    got1 = points_to_box_frame_components(np.moveaxis(x, -1, 0), rot[0].as_matrix(), o[0])
    np.testing.assert_allclose(np.moveaxis(got1, 0, -1), rot[0].inv().apply(
        (x - o[0]).reshape(-1, 3)).reshape(x.shape), atol=1e-14)


def test_segment_distance_of_one_segment_pair_leaves_its_inputs_alone():
    # (1, 3) inputs: the kernel's (3, 1) copies used to be views of the caller's arrays,
    # and its in-place subtraction changed them
    from coopsim.interference.distance import segment_segment_distance
    P = np.array([[[0.0, 0.0, 0.0], [1.0, 1.0, 0.0]]])
    Q = np.array([[[1.0, 0.0, 0.0], [1.0, 2.0, 0.0]]])
    keep = (P.copy(), Q.copy())
    d1 = segment_segment_distance(P[:, 0], Q[:, 0], P[:, 1], Q[:, 1])
    d2 = segment_segment_distance(P[:, 0], Q[:, 0], P[:, 1], Q[:, 1])
    np.testing.assert_array_equal(P, keep[0])
    np.testing.assert_array_equal(Q, keep[1])
    assert d1[0] == d2[0] == 1.0

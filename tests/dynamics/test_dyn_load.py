"""The object's required wrench, the grasp matrix and load sharing."""

import numpy as np
import pytest
from scipy.linalg import null_space
from scipy.spatial.transform import Rotation

from coopsim.dynamics.load import grasp_matrix, object_wrench, share_load
from coopsim.errors import InputError
from coopsim.spatial import transforms_from

G = np.array([0.0, 0.0, -9.81])
MASS = 1.7
COM = np.array([0.05, -0.02, 0.01])
INERTIA = np.array([[0.02, 0.001, -0.002], [0.001, 0.05, 0.003], [-0.002, 0.003, 0.04]])


def _rz(a):
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def _rx(b):
    c, s = np.cos(b), np.sin(b)
    return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])


def _motion(t):
    """Object path R(t) = Rz(a) Rx(b), p(t), with omega and alpha worked by hand.

    omega = a' z + b' Rz(a) x;  alpha = a'' z + b'' Rz(a) x + a' b' z x Rz(a) x.
    """
    t = np.atleast_1d(np.asarray(t, dtype=float))
    a, da, dda = 0.7 * np.sin(1.3 * t), 0.91 * np.cos(1.3 * t), -1.183 * np.sin(1.3 * t)
    b, db, ddb = 0.4 * t ** 2, 0.8 * t, 0.8 * np.ones_like(t)
    p = np.stack([0.3 * t, np.sin(t), 0.2 * t ** 3], axis=1)
    v = np.stack([0.3 * np.ones_like(t), np.cos(t), 0.6 * t ** 2], axis=1)
    acc = np.stack([np.zeros_like(t), -np.sin(t), 1.2 * t], axis=1)
    R = np.array([_rz(ai) @ _rx(bi) for ai, bi in zip(a, b)])
    z = np.array([0.0, 0.0, 1.0])
    xa = np.stack([np.cos(a), np.sin(a), np.zeros_like(a)], axis=1)   # Rz(a) x
    w = da[:, None] * z + db[:, None] * xa
    al = dda[:, None] * z + ddb[:, None] * xa + (da * db)[:, None] * np.cross(z, xa)
    X = transforms_from(R, p)
    return X, np.concatenate([v, w], axis=1), np.concatenate([acc, al], axis=1)


def _momenta(t):
    """Linear momentum and angular momentum about the reference origin (N, 3) each."""
    X, V, _ = _motion(t)
    R, p = X[:, :3, :3], X[:, :3, 3]
    c = np.einsum("nij,j->ni", R, COM)
    v_c = V[:, :3] + np.cross(V[:, 3:], c)
    P = MASS * v_c
    I_R = R @ INERTIA @ np.swapaxes(R, 1, 2)
    L = np.cross(p + c, P) + np.einsum("nij,nj->ni", I_R, V[:, 3:])
    return P, L, p + c


def test_object_wrench_static_hand_values():
    X = transforms_from(_rz(np.pi / 2), [1.0, 2.0, 3.0])[None]
    W = object_wrench(2.0, [0.1, 0.0, 0.0], np.eye(3) * 0.01, X, np.zeros((1, 6)),
                      np.zeros((1, 6)), G)
    # com rotated by 90 deg about z: c = (0, 0.1, 0); f = 2 * 9.81 up; n = c x f.
    np.testing.assert_allclose(W[0], [0, 0, 19.62, 0.1 * 19.62, 0, 0], atol=1e-12)


def test_object_wrench_against_momentum_derivative():
    t = np.linspace(0.1, 2.0, 12)
    X, V, A = _motion(t)
    W = object_wrench(MASS, COM, INERTIA, X, V, A, G)
    h = 1e-5
    (P1, L1, _), (P0, L0, _) = _momenta(t + h), _momenta(t - h)
    dP, dL = (P1 - P0) / (2 * h), (L1 - L0) / (2 * h)
    _, _, r_c = _momenta(t)
    p = X[:, :3, 3]
    # dP/dt = f + m g;  dL/dt (about the reference origin) = n + p x f + r_c x m g.
    f_expected = dP - MASS * G
    n_expected = dL - np.cross(p, W[:, :3]) - np.cross(r_c, MASS * G)
    np.testing.assert_allclose(W[:, :3], f_expected, atol=1e-7)
    np.testing.assert_allclose(W[:, 3:], n_expected, atol=1e-7)
    assert np.abs(W[:, 3:]).max() > 0.05      # rotation terms matter in this motion


def test_object_wrench_batch_equals_single():
    t = np.linspace(0.0, 1.0, 5)
    X, V, A = _motion(t)
    W = object_wrench(MASS, COM, INERTIA, X, V, A, G)
    for k in range(5):
        np.testing.assert_allclose(W[k], object_wrench(MASS, COM, INERTIA, X[k], V[k], A[k],
                                                       G)[0], rtol=1e-14)


def _grasps(rng, k):
    R = Rotation.random(k, random_state=rng).as_matrix()
    return [transforms_from(R[i], rng.normal(scale=0.3, size=3)) for i in range(k)]


def test_grasp_matrix_maps_tool_wrenches_to_object_wrench():
    rng = np.random.default_rng(0)
    p = rng.normal(size=(4, 3, 3))
    w = rng.normal(size=(4, 3, 6))
    G6 = grasp_matrix(p)
    W = np.einsum("nij,nj->ni", G6, w.reshape(4, 18))
    f = w[..., :3].sum(axis=1)
    n = (w[..., 3:] + np.cross(p, w[..., :3])).sum(axis=1)
    np.testing.assert_allclose(W, np.concatenate([f, n], axis=1), atol=1e-12)


@pytest.mark.parametrize("k", [1, 2, 3])
def test_shares_sum_to_object_wrench(k):
    rng = np.random.default_rng(k)
    t = np.linspace(0.0, 1.5, 8)
    X, V, A = _motion(t)
    W = object_wrench(MASS, COM, INERTIA, X, V, A, G)
    X_PT = _grasps(rng, k)
    share = share_load(W, X, X_PT)
    p = np.stack([X[:, :3, :3] @ Xg[:3, 3] for Xg in X_PT], axis=1)
    f_sum = share.wrench_R[..., :3].sum(axis=1)
    n_sum = (share.wrench_R[..., 3:] + np.cross(p, share.wrench_R[..., :3])).sum(axis=1)
    np.testing.assert_allclose(np.concatenate([f_sum, n_sum], axis=1), W, atol=1e-10)
    np.testing.assert_allclose(share.residual, 0.0, atol=1e-10)
    np.testing.assert_allclose(share.flange_wrench_R, -share.wrench_R)
    if k > 1:   # minimum norm: orthogonal to the null space (no internal force)
        for n in range(len(t)):
            Z = null_space(share.G[n])
            np.testing.assert_allclose(Z.T @ share.wrench_R[n].ravel(), 0.0, atol=1e-10)


def test_wrench_in_tool_frame_is_rotated_reference_wrench():
    rng = np.random.default_rng(5)
    X, V, A = _motion(np.array([0.3, 0.9]))
    W = object_wrench(MASS, COM, INERTIA, X, V, A, G)
    X_PT = _grasps(rng, 2)
    s = share_load(W, X, X_PT)
    for i, Xg in enumerate(X_PT):
        R_RT = X[:, :3, :3] @ Xg[:3, :3]
        np.testing.assert_allclose(np.einsum("nij,nj->ni", R_RT, s.wrench_T[:, i, :3]),
                                   s.wrench_R[:, i, :3], atol=1e-12)
        np.testing.assert_allclose(np.einsum("nij,nj->ni", R_RT, s.wrench_T[:, i, 3:]),
                                   s.wrench_R[:, i, 3:], atol=1e-12)


def test_two_symmetric_grasps_each_carry_half_the_weight():
    X = transforms_from(_rz(0.4), [0.2, 0.1, 0.5])[None]
    W = object_wrench(3.0, np.zeros(3), np.diag([0.1, 0.2, 0.2]), X, np.zeros((1, 6)),
                      np.zeros((1, 6)), G)
    X_PT = [transforms_from(_rx(np.pi / 2), [0.25, 0, 0]),
            transforms_from(_rx(-np.pi / 2), [-0.25, 0, 0])]
    s = share_load(W, X, X_PT)
    half = np.array([0, 0, 3.0 * 9.81 / 2, 0, 0, 0])
    np.testing.assert_allclose(s.wrench_R[0], [half, half], atol=1e-12)


def test_weighted_share_minimises_weighted_norm():
    rng = np.random.default_rng(8)
    X, V, A = _motion(np.linspace(0.2, 1.0, 4))
    W = object_wrench(MASS, COM, INERTIA, X, V, A, G)
    X_PT = _grasps(rng, 3)
    wts = np.array([2.0, 1.0, 0.5])
    s = share_load(W, X, X_PT, weights=wts)
    D_inv = np.repeat(1.0 / wts, 6)
    for n in range(4):
        w = s.wrench_R[n].ravel()
        np.testing.assert_allclose(share_load(W[n], X[n], X_PT, weights=wts).wrench_R[0],
                                   s.wrench_R[n], atol=1e-12)
        np.testing.assert_allclose(s.G[n] @ w, W[n], atol=1e-10)
        # Optimality of min w^T D^-1 w on G w = W: D^-1 w orthogonal to null(G).
        np.testing.assert_allclose(null_space(s.G[n]).T @ (D_inv * w), 0.0, atol=1e-10)


def test_zero_weight_carries_nothing():
    rng = np.random.default_rng(9)
    X, V, A = _motion(np.array([0.5, 1.0]))
    W = object_wrench(MASS, COM, INERTIA, X, V, A, G)
    X_PT = _grasps(rng, 2)
    s = share_load(W, X, X_PT, weights=np.array([[1.0, 0.0], [0.0, 1.0]]))
    np.testing.assert_allclose(s.wrench_R[0, 1], 0.0, atol=1e-14)
    np.testing.assert_allclose(s.wrench_R[1, 0], 0.0, atol=1e-14)
    alone = share_load(W, X, X_PT[:1])          # a single grasp: the unique solution
    np.testing.assert_allclose(s.wrench_R[0, 0], alone.wrench_R[0, 0], atol=1e-10)


def test_internal_force_is_projected_and_adds_no_net_wrench():
    X = transforms_from(np.eye(3), [0.0, 0.0, 0.4])[None]
    W = object_wrench(2.0, np.zeros(3), np.eye(3) * 0.01, X, np.zeros((1, 6)),
                      np.zeros((1, 6)), G)
    X_PT = [transforms_from(np.eye(3), [0.2, 0, 0]), transforms_from(np.eye(3), [-0.2, 0, 0])]
    squeeze = np.array([-5.0, 0, 0, 0, 0, 0, 5.0, 0, 0, 0, 0, 0])   # both push inwards
    s = share_load(W, X, X_PT, internal=squeeze)
    np.testing.assert_allclose(s.internal[0].ravel(), squeeze, atol=1e-12)  # in null(G)
    np.testing.assert_allclose(s.residual, 0.0, atol=1e-10)
    np.testing.assert_allclose(s.wrench_R[0, :, 0], [-5.0, 5.0], atol=1e-12)
    lift = np.zeros(12)
    lift[2] = 7.0                      # partly a net force: that part is projected away
    s2 = share_load(W, X, X_PT, internal=lift)
    np.testing.assert_allclose(s2.residual, 0.0, atol=1e-10)
    # Orthogonal projection onto null(G): the kept part is in null(G), the dropped
    # part orthogonal to it.
    Z = null_space(s2.G[0])
    kept = s2.internal[0].ravel()
    np.testing.assert_allclose(s2.G[0] @ kept, 0.0, atol=1e-12)
    np.testing.assert_allclose(Z.T @ (lift - kept), 0.0, atol=1e-12)
    assert np.linalg.norm(kept) > 1.0


def test_bad_input_messages():
    X = np.eye(4)[None]
    z = np.zeros((1, 6))
    with pytest.raises(InputError, match=r"object.mass: must be a non-negative number"):
        object_wrench(-1.0, np.zeros(3), np.eye(3), X, z, z, G)
    with pytest.raises(InputError, match=r"V_RP: expected 2 samples like X_RP"):
        object_wrench(1.0, np.zeros(3), np.eye(3), np.stack([np.eye(4)] * 2), z, z, G)
    with pytest.raises(InputError, match=r"object.inertia: expected shape \(\.\.\., 3, 3\)"):
        object_wrench(1.0, np.zeros(3), np.eye(2), X, z, z, G)
    with pytest.raises(InputError, match=r"weights: weights must not be negative"):
        share_load(z, X, [np.eye(4)], weights=[-1.0])
    with pytest.raises(InputError, match=r"weights: expected shape \(2,\) or \(1, 2\)"):
        share_load(z, X, [np.eye(4)] * 2, weights=[1.0, 1.0, 1.0])
    with pytest.raises(InputError, match=r"X_PT\[1\]: determinant -1.000"):
        share_load(z, X, [np.eye(4), np.diag([1.0, 1.0, -1.0, 1.0])])
    with pytest.raises(InputError, match=r"p: expected shape \(N, k, 3\)"):
        grasp_matrix(np.zeros((2, 3)))


# --- the per-grasp-set solution equals the per-sample pseudo-inverse ---------------

def _random_poses(rng, N):
    X = np.tile(np.eye(4), (N, 1, 1))
    X[:, :3, :3] = Rotation.random(N, random_state=rng).as_matrix()
    X[:, :3, 3] = rng.uniform(-2.0, 2.0, (N, 3))
    return X


@pytest.mark.parametrize("k", [1, 2, 3, 4])
@pytest.mark.parametrize("weights", ["none", "row", "sets", "per_sample"])
def test_per_grasp_set_solution_equals_per_sample_pseudo_inverse(k, weights):
    from coopsim.dynamics.load import share_load_per_sample
    rng = np.random.default_rng(10 * k + len(weights))
    N = 500
    X = _random_poses(rng, N)
    W = rng.normal(scale=50.0, size=(N, 6))
    X_PT = _grasps(rng, k)
    if weights == "none":
        wts = None
    elif weights == "row":
        wts = rng.uniform(0.2, 3.0, k)
    elif weights == "sets":           # phases: who holds the object, runs of samples
        opts = np.array([rng.uniform(0.5, 2.0, k), np.zeros(k), np.ones(k),
                         (np.arange(k) == 0).astype(float)])
        wts = opts[np.repeat(rng.integers(0, 4, 20), N // 20)]
    else:                             # a different weight row at every sample
        wts = rng.uniform(0.0, 2.0, (N, k))
    internal = rng.normal(size=6 * k) if weights == "row" else None
    a = share_load(W, X, X_PT, weights=wts, internal=internal)
    b = share_load_per_sample(W, X, X_PT, weights=wts, internal=internal)
    for name in ("wrench_R", "wrench_T", "internal", "residual", "G"):
        x, y = getattr(a, name), getattr(b, name)
        assert x.shape == y.shape
        scale = max(1.0, np.abs(y).max())
        np.testing.assert_allclose(x, y, rtol=0, atol=1e-10 * scale, err_msg=name)
    if weights == "sets":
        assert np.any(a.residual > 1.0)      # samples where nobody carries the load

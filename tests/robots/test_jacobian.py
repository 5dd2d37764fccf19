"""Geometric Jacobian against finite differences; manipulability against sqrt(det)."""

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from coopsim.robots import forward_kinematics, geometric_jacobian, load_model, manipulability
from robots_helpers import make_arm, modified_arm, stanford_arm


def fd_jacobian(m, q, h=1e-6):
    """Central differences: v = dp/dq, omega from dR R^T."""
    N, n = q.shape
    J = np.zeros((N, 6, n))
    for j in range(n):
        dq = np.zeros(n)
        dq[j] = h
        Xp, Xm = forward_kinematics(m, q + dq), forward_kinematics(m, q - dq)
        J[:, :3, j] = (Xp[:, :3, 3] - Xm[:, :3, 3]) / (2 * h)
        dR = Rotation.from_matrix(Xp[:, :3, :3] @ np.swapaxes(Xm[:, :3, :3], 1, 2)).as_rotvec()
        J[:, 3:, j] = dR / (2 * h)
    return J


@pytest.mark.parametrize("arm", ["rhino_xr3", "puma560", "stanford", "modified"])
def test_jacobian_against_finite_differences(arm):
    m = {"stanford": stanford_arm, "modified": modified_arm}.get(arm, lambda: load_model(arm))()
    rng = np.random.default_rng(7)
    lo, hi = np.maximum(m.q_min, -2.5), np.minimum(m.q_max, 2.5)
    q = rng.uniform(lo + 0.01, hi - 0.01, (30, m.n))
    np.testing.assert_allclose(geometric_jacobian(m, q), fd_jacobian(m, q), atol=2e-8)


def test_batch_equals_loop_jacobian():
    m = load_model("puma560")
    q = np.random.default_rng(8).uniform(-2, 2, (32, 6))
    batch = geometric_jacobian(m, q)
    loop = np.stack([geometric_jacobian(m, qi)[0] for qi in q])
    np.testing.assert_allclose(batch, loop, rtol=0, atol=1e-15)


def test_manipulability_planar_two_link_hand_value():
    L1, L2 = 0.5, 0.3
    m = make_arm(a=[L1, L2], alpha=[0, 0], d=[0, 0])
    t2 = np.linspace(-3, 3, 13)
    q = np.stack([np.full_like(t2, 0.7), t2], axis=1)
    J = geometric_jacobian(m, q)[:, :2, :]          # planar velocity rows (2 x 2)
    np.testing.assert_allclose(manipulability(J), L1 * L2 * np.abs(np.sin(t2)), atol=1e-8)


def test_manipulability_against_singular_values():
    for m in (load_model("puma560"), load_model("rhino_xr3")):
        q = np.random.default_rng(9).uniform(-2, 2, (20, m.n))
        J = geometric_jacobian(m, q)
        # product of singular values = sqrt(det(J J^T)) (n >= 6) or sqrt(det(J^T J)) (n < 6)
        ref = np.prod(np.linalg.svd(J, compute_uv=False), axis=1)
        np.testing.assert_allclose(manipulability(J), ref, rtol=1e-9, atol=1e-15)


def test_puma_wrist_singularity_has_zero_manipulability():
    m = load_model("puma560")
    J = geometric_jacobian(m, [0.3, 0.5, -0.4, 0.2, 0.0, 0.1])   # q5 = 0: z4 parallel to z6
    assert manipulability(J)[0] < 1e-7   # sqrt of a determinant at rounding level

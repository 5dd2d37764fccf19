"""``jacobian_dot_qd`` over more samples than one block of it: every sample equals the
derivative of ``J(q(t)) qd`` by central differences (qdd = 0), and the blocks join
without a seam (each sample equals its own one-sample call)."""

import numpy as np
import pytest

from coopsim.robots import load_model
from coopsim.robots.kinematics import (_BIAS_BLOCK, fk_frames, geometric_jacobian,
                                       jacobian_dot_qd)


@pytest.mark.parametrize("name", ["rhino_xr3", "puma560"])
def test_bias_over_several_blocks_matches_differences(name):
    m = load_model(name)
    N = 2 * _BIAS_BLOCK + 37
    rng = np.random.default_rng(1)
    q = rng.uniform(-1.5, 1.5, (N, m.n))
    qd = rng.uniform(-1.0, 1.0, (N, m.n))
    bias = jacobian_dot_qd(fk_frames(q, **m.dh_args()), m.X_tool, m.is_revolute, qd,
                           m.modified)
    assert bias.shape == (N, 6)
    ks = np.r_[0, _BIAS_BLOCK - 1, _BIAS_BLOCK, 2 * _BIAS_BLOCK, N - 1,
               rng.integers(0, N, 20)]
    h = 1e-6
    Jp = geometric_jacobian(m, q[ks] + h * qd[ks])
    Jm = geometric_jacobian(m, q[ks] - h * qd[ks])
    fd = np.einsum("nij,nj->ni", (Jp - Jm) / (2 * h), qd[ks])
    np.testing.assert_allclose(bias[ks], fd, atol=1e-6)
    for k in ks[:5]:
        one = jacobian_dot_qd(fk_frames(q[k:k + 1], **m.dh_args()), m.X_tool,
                              m.is_revolute, qd[k:k + 1], m.modified)
        np.testing.assert_allclose(bias[k], one[0], rtol=0, atol=1e-15)

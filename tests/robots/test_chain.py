"""General chains (URDF arms) in the kinematics kernels: DH models and the URDFs written
from them give the same poses, Jacobians and torques; FK equals yourdfpy's own link
transforms; Jacobians equal finite differences; compiled and numpy kernels agree."""

import os

import numpy as np
import pytest

from coopsim import _native
from coopsim.dynamics.rnea import rnea
from coopsim.fileio.urdf import load_urdf
from coopsim.fileio.urdf_write import model_urdf
from coopsim.robots import (fk_jacobian, forward_kinematics, joint_frames, load_model)
from coopsim.robots import kinematics as K
from coopsim.robots.chain import axis_alignment, link_frames_from_kernel, matrix_rpy, rpy_matrix
from urdf_helpers import random_q, random_urdf

yourdfpy = pytest.importorskip("yourdfpy")


def _write(tmp_path, text, name="arm.urdf"):
    p = tmp_path / name
    p.write_text(text)
    return p


@pytest.mark.parametrize("name", ["rhino_xr3", "puma560"])
@pytest.mark.parametrize("native", ["1", "0"])
def test_dh_model_and_its_urdf_agree(tmp_path, monkeypatch, name, native):
    monkeypatch.setenv(_native.ENV_SWITCH, native)
    dh = load_model(name)
    u = load_urdf(_write(tmp_path, model_urdf(dh)))
    assert u.is_chain and u.joint_names == dh.joint_names and u.n == dh.n
    np.testing.assert_array_equal(u.q_min, dh.q_min)
    rng = np.random.default_rng(3)
    q = rng.uniform(dh.q_min, dh.q_max, (500, dh.n))
    np.testing.assert_allclose(forward_kinematics(u, q), forward_kinematics(dh, q), rtol=0,
                               atol=1e-12)
    X1, J1 = fk_jacobian(q, X_tool=dh.X_tool, **dh.dh_args())
    X2, J2 = fk_jacobian(q, X_tool=u.X_tool, **u.dh_args())
    np.testing.assert_allclose(J2, J1, rtol=0, atol=1e-12)
    np.testing.assert_allclose(X2, X1, rtol=0, atol=1e-12)
    qd, qdd = rng.normal(size=q.shape), rng.normal(size=q.shape)
    g = np.array([0.0, 0.0, -9.81])
    kw = dict(gravity_base=g)
    t1 = rnea(q, qd, qdd, mass=dh.link_mass, com=dh.link_com, inertia=dh.link_inertia,
              X_tool=dh.X_tool, **kw, **dh.dh_args())
    t2 = rnea(q, qd, qdd, mass=u.link_mass, com=u.link_com, inertia=u.link_inertia,
              X_tool=u.X_tool, **kw, **u.dh_args())
    assert np.abs(t1).max() > 1.0          # the arm has real dynamics
    np.testing.assert_allclose(t2, t1, rtol=0, atol=1e-10)


@pytest.mark.parametrize("seed", range(8))
@pytest.mark.parametrize("native", ["1", "0"])
def test_fk_and_link_frames_equal_yourdfpy(tmp_path, monkeypatch, seed, native):
    monkeypatch.setenv(_native.ENV_SWITCH, native)
    rng = np.random.default_rng(seed)
    text, links, moving = random_urdf(rng, int(rng.integers(2, 8)))
    p = _write(tmp_path, text)
    m = load_urdf(p)
    assert m.joint_names == tuple(moving)
    y = yourdfpy.URDF.load(str(p), load_meshes=False)
    q = random_q(m, rng, 25)
    X = forward_kinematics(m, q)
    L = link_frames_from_kernel(joint_frames(m, q), m.X_link)
    for k in range(len(q)):
        y.update_cfg(dict(zip(m.joint_names, q[k])))
        np.testing.assert_allclose(X[k], y.get_transform("tip", "base_link"), rtol=0,
                                   atol=1e-12)
        for i, ln in enumerate(m.link_names[1:]):
            np.testing.assert_allclose(L[k, i], y.get_transform(ln, "base_link"), rtol=0,
                                       atol=1e-12)


@pytest.mark.parametrize("seed", range(6))
def test_chain_jacobian_equals_finite_differences(tmp_path, seed):
    rng = np.random.default_rng(100 + seed)
    text, _, _ = random_urdf(rng, int(rng.integers(2, 8)))
    m = load_urdf(_write(tmp_path, text))
    q = random_q(m, rng, 10)
    X, J = fk_jacobian(q, X_tool=m.X_tool, **m.dh_args())
    h = 1e-6
    for j in range(m.n):
        dq = np.zeros(m.n)
        dq[j] = h
        Xp, Xm = forward_kinematics(m, q + dq), forward_kinematics(m, q - dq)
        v = (Xp[:, :3, 3] - Xm[:, :3, 3]) / (2 * h)
        dR = (Xp[:, :3, :3] - Xm[:, :3, :3]) / (2 * h)
        W = dR @ np.swapaxes(X[:, :3, :3], 1, 2)          # skew(omega)
        w = np.stack([W[:, 2, 1], W[:, 0, 2], W[:, 1, 0]], axis=1)
        np.testing.assert_allclose(J[:, :3, j], v, rtol=0, atol=1e-8)
        np.testing.assert_allclose(J[:, 3:, j], w, rtol=0, atol=1e-8)


@pytest.fixture
def need_native(monkeypatch):
    if not _native.available():
        if os.environ.get("CI"):
            pytest.fail("compiled kernels missing under CI: " + _native.status())
        pytest.skip(_native.status())


@pytest.mark.parametrize("N", [0, 1, 7, 8, 9, 63, 64, 65, 129, 1000])
def test_compiled_chain_kernels_equal_numpy(tmp_path, monkeypatch, need_native, N):
    rng = np.random.default_rng(N)
    text, _, _ = random_urdf(rng, 7)
    m = load_urdf(_write(tmp_path, text))
    q = random_q(m, rng, N)
    called = []
    real = K._native_kernel
    monkeypatch.setattr(K, "_native_kernel", lambda nm: called.append(nm) or real(nm))

    def both(fn):
        monkeypatch.setenv(_native.ENV_SWITCH, "1")
        a = fn()
        monkeypatch.setenv(_native.ENV_SWITCH, "0")
        b = fn()
        return a, b

    for fn in (lambda: forward_kinematics(m, q), lambda: joint_frames(m, q),
               lambda: fk_jacobian(q, X_tool=m.X_tool, return_frames=True, **m.dh_args())):
        a, b = both(fn)
        for x, y in zip(a if isinstance(a, tuple) else (a,), b if isinstance(b, tuple) else (b,)):
            assert x.shape == y.shape
            np.testing.assert_allclose(x, y, rtol=0, atol=2e-15 * 8)
    assert {"coopsim_chain_fk", "coopsim_chain_fk_frames", "coopsim_chain_fk_jacobian"} \
        <= set(called)


def test_chain_result_independent_of_place_in_batch(tmp_path, need_native, monkeypatch):
    """The compiled kernel's blocks: a sample gives the same bits alone and in a batch."""
    monkeypatch.setenv(_native.ENV_SWITCH, "1")
    rng = np.random.default_rng(5)
    m = load_urdf(_write(tmp_path, random_urdf(rng, 6)[0]))
    q = random_q(m, rng, 200)
    X = forward_kinematics(m, q)
    for k in (0, 63, 64, 199):
        np.testing.assert_array_equal(forward_kinematics(m, q[k:k + 1])[0], X[k])


@pytest.mark.parametrize("axis", [[0, 0, 1], [0, 1, 0], [1, 0, 0], [0, 0, -1], [0, -1, 0],
                                  [-1, 0, 0], [0.3, -0.4, 0.5], [0, 0.6, -0.8], [1e-9, 0, -1]])
def test_axis_alignment_is_a_rotation_onto_the_axis(axis):
    u = np.asarray(axis, float) / np.linalg.norm(axis)
    A = axis_alignment(u)
    np.testing.assert_allclose(A @ [0, 0, 1], u, atol=1e-15)
    np.testing.assert_allclose(A.T @ A, np.eye(3), atol=1e-15)
    assert np.isclose(np.linalg.det(A), 1.0)


def test_rpy_round_trip():
    rng = np.random.default_rng(0)
    for _ in range(200):
        rpy = rng.uniform([-np.pi, -np.pi / 2, -np.pi], [np.pi, np.pi / 2, np.pi])
        np.testing.assert_allclose(rpy_matrix(matrix_rpy(rpy_matrix(rpy))), rpy_matrix(rpy),
                                   atol=1e-14)
    # gimbal lock
    R = rpy_matrix([0.3, np.pi / 2, 0.0])
    np.testing.assert_allclose(rpy_matrix(matrix_rpy(R)), R, atol=1e-14)
